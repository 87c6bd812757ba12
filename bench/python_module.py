"""The Python module against the C library's batch call, in one process.

    GLINT_BUILD_DIR=build build/pyvenv/bin/python bench/python_module.py [--reps R] [--size N]

For each model: m(c, 50) on a contiguous float32 array of N values (1M by
default) through the module, and glint_model_batch_checked on the same
arrays through ctypes from the build's libglint.so (the same library code:
the module links libglint.a, built from the same objects). The two run
alternately, R rounds of each, and the medians are compared: the ratio
module / C. ctypes costs about a microsecond a call, under 1 % of a
million-value batch. Then the module's cost per call where there is
nothing to compute: a 1-element float32 array, a Python float (the f64
form), and a 1-element float64 array. Prints a Markdown table.
"""
import argparse
import ctypes
import os
import statistics
import sys
import time

import numpy as np

import glint


def c_library():
    build = os.environ.get("GLINT_BUILD_DIR", os.path.join(os.path.dirname(__file__), "..", "build"))
    lib = ctypes.CDLL(os.path.join(build, "libglint.so"))
    lib.glint_model_find.restype = ctypes.c_void_p
    lib.glint_model_find.argtypes = [ctypes.c_char_p]
    lib.glint_model_batch_checked.restype = ctypes.c_int
    lib.glint_model_batch_checked.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_float,
                                              ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
    lib.glint_simd_best.restype = ctypes.c_int
    lib.glint_simd_name.restype = ctypes.c_char_p
    lib.glint_simd_name.argtypes = [ctypes.c_int]
    return lib


def median_time(fn, reps):
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=41)
    ap.add_argument("--size", type=int, default=1 << 20)
    ap.add_argument("-m", "--model", action="append")
    args = ap.parse_args()
    lib = c_library()
    simd = lib.glint_simd_name(lib.glint_simd_best()).decode()
    if simd != glint.SIMD:
        sys.exit(f"the module runs at {glint.SIMD}, libglint.so at {simd}: not comparable")
    rng = np.random.default_rng(1)
    c = rng.random(args.size, dtype=np.float32)
    out_py = np.empty_like(c)
    out_c = np.empty_like(c)
    err = ctypes.create_string_buffer(512)
    names = args.model or ["phong", "schlick", "schlick-mod", "sg", "schlick2", "ue4-mobile", "lyon"]
    print(f"glint {glint.__version__}, {glint.SIMD}; {args.size} float32 values, n = 50, "
          f"median of {args.reps} calls each, alternating\n")
    print("| model | module m(c, 50) | C batch call | module / C |")
    print("|---|---:|---:|---:|")
    for name in names:
        m = glint.model(name)
        cm = lib.glint_model_find(name.encode())
        if not cm:
            sys.exit(f"libglint.so has no model {name}")
        cp, op = c.ctypes.data, out_c.ctypes.data

        def py_call():
            m(c, 50, out=out_py)

        def c_call():
            if lib.glint_model_batch_checked(cm, cp, 50.0, op, args.size, err) != 0:
                raise RuntimeError("glint_model_batch_checked failed")

        py_call(), c_call()
        if not np.array_equal(out_py, out_c, equal_nan=True):
            sys.exit(f"{name}: the module and the C call differ")
        tp, tc = [], []
        for _ in range(args.reps):  # alternate, so that both see the same machine
            tp.append(median_time(py_call, 1))
            tc.append(median_time(c_call, 1))
        p, q = statistics.median(tp), statistics.median(tc)
        print(f"| {name} | {p * 1e3:.3f} ms | {q * 1e3:.3f} ms | {p / q:.3f} |")

    m = glint.model("schlick")
    one32 = np.array([0.5], dtype=np.float32)
    out32 = np.empty_like(one32)
    one64 = np.array([0.5])
    calls = 200000
    print(f"\nper call, schlick, n = 50 (mean of {calls} calls, best of 5 runs):\n")
    print("| call | time |")
    print("|---|---:|")
    for label, fn in [("m(one_float32, 50, out=out)", lambda: m(one32, 50, out=out32)),
                      ("m(one_float32, 50)", lambda: m(one32, 50)),
                      ("m(0.5, 50) (a Python float: the f64 form)", lambda: m(0.5, 50)),
                      ("m(one_float64, 50)", lambda: m(one64, 50))]:
        best = min(median_time(lambda: [fn() for _ in range(calls)], 1) for _ in range(5))
        print(f"| `{label}` | {best / calls * 1e9:.0f} ns |")


if __name__ == "__main__":
    main()
