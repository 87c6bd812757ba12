#!/usr/bin/env python3
"""The seed paper's Fig. 5: the reference lobe cos^n, Schlick's function and
its modification (schlick-mod) against the angle between N and H, at one n.

    python3 lobes.py [--n N] [OUTPUT.png]      (default n = 10, lobes.png)
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import glint  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("output", nargs="?", default="lobes.png", help="the PNG to write")
    ap.add_argument("--n", type=float, default=10.0, help="the specular exponent (10)")
    args = ap.parse_args(argv)

    gamma = np.linspace(0.0, 90.0, 901)           # degrees
    c = np.cos(np.radians(gamma))
    curves = [("phong", "cos$^n\\gamma$ (reference)", "k", "-"),
              ("schlick", "Schlick", "tab:blue", "--"),
              ("schlick-mod", "modified Schlick (schlick-mod)", "tab:red", "-.")]

    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for name, label, colour, style in curves:
        ax.plot(gamma, glint.model(name)(c, args.n), style, color=colour, label=label)
    ax.set_xlim(0, 90)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("angle $\\gamma$ between N and H (degrees)")
    ax.set_ylabel("$f(\\cos\\gamma;\\, n)$")
    ax.set_title(f"The specular lobe and its approximations, n = {args.n:g}")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, format="png")
    plt.close(fig)
    print(args.output)


if __name__ == "__main__":
    main()
