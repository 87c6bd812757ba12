"""Helpers for the glint tests: independent NumPy float64 formulas of every
model of the table (written from `glint models`' output, not from the
module), the glint command line, and ULP arithmetic.

Nothing here asks the module under test for a number."""
import json
import os
import subprocess

import numpy as np

GLINT_BINARY = os.environ.get("GLINT_BINARY", "/work/main/build/glint")

#: the table's rows, in `glint models`' order
TABLE = ["phong", "schlick", "schlick-mod", "sg", "schlick2", "ue4-mobile",
         "lyon", "kuijk-blake"]
FAMILIES = ["schlick-mod-k", "sg-a", "pow-trunc"]
ALL = TABLE + FAMILIES
KINDS = {"phong": "reference", "schlick": "kernel", "schlick-mod": "kernel",
         "sg": "kernel", "schlick2": "kernel", "ue4-mobile": "formula",
         "lyon": "formula", "kuijk-blake": "formula",
         "schlick-mod-k": "family", "sg-a": "family", "pow-trunc": "family"}
METRICS = ("epi_max_rel", "att_max_abs", "tail_max", "max_abs", "rms",
           "energy_ratio", "half_width_deg", "extent_deg")
DEFAULT_NS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)


# ---- the formulas, in float64, for c in [0, 1] ------------------------------
# Written without cancellation where that is cheap (t = 1 - c is exact for
# c >= 0.5), so that they are accurate to a few ulp where the value is not
# tiny.

def _phong(c, n):
    return c ** n


def _schlick(c, n):
    t = 1.0 - c
    return c / (c + n * t)


def _schlick_mod_k(c, n, k=0.5):
    # c / (k n (1 - c^2) + n - n c + c), 1 - c^2 = t (1 + c)
    t = 1.0 - c
    return c / (c + n * t + k * n * t * (1.0 + c))


def _sg_a(c, n, a=0.0):
    return np.exp(-(n + a) * (1.0 - c))


def _schlick2(c, n):
    t = 1.0 - c
    return c / (c + n * t + 0.5 * n * (n - 1.0) * t * t)


def _pow_trunc(c, n, m=4.0, a=None):
    if a is None:
        a = n / m
    return np.maximum(0.0, 1.0 - a * (1.0 - c)) ** m


def _kuijk_blake(c, n):
    a = (n + 5.6) / (n * (0.09 * n + 5.2))
    b = (n + 65.0) / (5.0 * n + 31.7)
    g = np.arccos(c)
    return np.where(g < a, 1.0 - g * g / (a * b),
                    np.where(g < b, (g - b) ** 2 / (b * (b - a)), 0.0))


FORMULAS = {
    "phong": _phong,
    "schlick": _schlick,
    "schlick-mod": lambda c, n: _schlick_mod_k(c, n, 0.5),
    "sg": lambda c, n: _sg_a(c, n, 0.0),
    "schlick2": _schlick2,
    "ue4-mobile": lambda c, n: _sg_a(c, n, 0.775),
    "lyon": lambda c, n: _pow_trunc(c, n, 4.0, n / 4.0),
    "kuijk-blake": _kuijk_blake,
    # the families at their default parameters
    "schlick-mod-k": lambda c, n: _schlick_mod_k(c, n, 0.5),
    "sg-a": lambda c, n: _sg_a(c, n, 0.775),
    "pow-trunc": lambda c, n: _pow_trunc(c, n, 4.0, n / 4.0),
}


def reference(name, c, n):
    """FORMULAS[name] with glint's domain rules: c < 0 gives 0, c > 1 counts
    as 1, NaN gives NaN."""
    c = np.asarray(c, dtype=np.float64)
    with np.errstate(all="ignore"):
        cc = np.clip(np.where(np.isnan(c), 0.5, c), 0.0, 1.0)
        v = np.asarray(FORMULAS[name](cc, float(n)), dtype=np.float64)
        v = np.where(c < 0, 0.0, v)
        v = np.where(np.isnan(c), np.nan, v)
    return v


# ---- ULP ---------------------------------------------------------------------

def ulp_f32(w):
    """The spacing of floats at |w| (w float64): 2^(e-23) for |w| in
    [2^e, 2^(e+1)), 2^-149 below FLT_MIN (as docs/METRICS.md defines it)."""
    w = np.abs(np.asarray(w, dtype=np.float64))
    _, e = np.frexp(w)  # w = m 2^e, m in [0.5, 1)
    u = np.ldexp(1.0, e - 24)
    return np.where(w < 2.0 ** -126, 2.0 ** -149, u)


def ulp_error(got32, want64):
    """|got - want| in ULP of the f32 result (of want's binade)."""
    got = np.asarray(got32, dtype=np.float64)
    want = np.asarray(want64, dtype=np.float64)
    return np.abs(got - want) / ulp_f32(want)


# ---- the command line --------------------------------------------------------

def cli(*args, check=True):
    p = subprocess.run([GLINT_BINARY, *map(str, args)], capture_output=True,
                       text=True, timeout=120)
    if check and p.returncode != 0:
        raise AssertionError(f"glint {' '.join(map(str, args))} failed "
                             f"({p.returncode}): {p.stderr}")
    return p


def cli_json(*args):
    return json.loads(cli(*args, "--format", "json").stdout)


def cli_eval(model, n, cosines, *extra):
    """`glint eval -m MODEL -n N --cos C... EXTRA`: one list of the printed
    fields per cosine."""
    args = ["eval", "-m", model, "-n", repr(float(n)), *extra, "--cos"]
    args += [repr(float(c)) for c in cosines]
    out = cli(*args).stdout.split("\n")
    return [line.split() for line in out if line.strip()]


def have_binary():
    return os.access(GLINT_BINARY, os.X_OK)
