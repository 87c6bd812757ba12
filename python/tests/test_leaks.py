"""Leaks: every public function called many times (the error paths too) with
the process's RSS flat, and the reference counts of what goes in unchanged.

Debian 12 has python3-dbg (a debug interpreter, with sys.gettotalrefcount)
but no NumPy built for it, so these tests run on the ordinary interpreter:
RSS from /proc/self/statm and sys.getrefcount of the objects passed in."""
import gc
import os
import sys

import numpy as np
import pytest

import glint

pytestmark = pytest.mark.skipif(not os.path.exists("/proc/self/statm"),
                                reason="needs /proc/self/statm (Linux)")

PAGE = os.sysconf("SC_PAGE_SIZE")
ITER = 100_000
LIMIT = 4 << 20          # RSS growth allowed after the warm-up: 4 MiB


def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def flat(fn, iterations=ITER, warmup=None):
    """Runs fn() warmup times, then iterations times; the RSS growth over
    the second run."""
    warmup = warmup if warmup is not None else max(iterations // 10, 10)
    for _ in range(warmup):
        fn()
    gc.collect()
    before = rss()
    for _ in range(iterations):
        fn()
    gc.collect()
    return rss() - before


def _raises(fn, exc):
    def call():
        try:
            fn()
        except exc:
            pass
        else:
            raise AssertionError(f"{fn} did not raise {exc}")
    return call


M = glint.model("schlick-mod")
C32 = np.linspace(-0.1, 1.1, 16, dtype=np.float32)
C64 = C32.astype(np.float64)
OUT32 = np.empty_like(C32)
SGA = glint.model("sg-a")
Q16_C = np.arange(0, 65537, 4096, dtype=np.uint32)

# (name, call, iterations): the slow ones fewer times, each with its reason
CALLS = [
    ("call f32", lambda: M(C32, 10), ITER),
    ("call f64", lambda: M(C64, 10), ITER),
    ("call f32 out", lambda: M(C32, 10, out=OUT32), ITER),
    ("call fast", lambda: M(C32, 10, fast=True), ITER),
    ("call f16", lambda: M(C32.astype(np.float16), 10), ITER),
    ("call int", lambda: M(np.arange(4), 10), ITER),
    ("call list", lambda: M([0.1, 0.5, 0.9], 10), ITER),
    ("call 2-D strided", lambda: M(C64.reshape(4, 4)[:, ::2], 10), ITER),
    ("call 0-d", lambda: M(np.array(0.5, dtype=np.float32), 10), ITER),
    ("call scalar", lambda: M(0.5, 10), ITER),
    ("models", lambda: glint.models(), ITER),
    ("model name", lambda: glint.model("schlick"), ITER),
    ("model formula", lambda: glint.model("c / (k n (1 - c^2) + n - n c + c) ; k = 0.5"),
     ITER),
    ("model copy params", lambda: glint.model(SGA, a=0.5),
     ITER),
    ("with_params", lambda: glint.model("schlick-mod-k").with_params(k=0.4), ITER),
    ("attributes", lambda: (M.name, M.formula, M.stable, M.citation, M.kind, M.params,
                            M.ops, M.ulp_bound, M.fast_ulp_bound), ITER),
    # metrics take about 30 us each: 100,000 (with the warm-up) would be 3.5 s
    ("metrics", lambda: glint.metrics(M, 10), 30_000),
    # a sweep of 2 rows, its structured array built in Python: about 0.35 ms
    ("error_table", lambda: glint.error_table([M, "sg"], ns=[10]), 2_000),
    # a fit: about 3 ms each (a leak per fit is the refcount test's to find)
    ("fit", lambda: glint.fit("schlick-mod-k", 100).fitted(), 300),
    ("q16 int", lambda: glint.q16("schlick", 10, 30000), ITER),
    ("q16 array", lambda: glint.q16(M, 10, Q16_C), ITER),
    # every input, 65537 of them: about 0.12 ms
    ("q16 all", lambda: glint.q16("lut256", 10, divider="q16-newton"), 5_000),
    # the error paths
    ("FormulaError", _raises(lambda: glint.model("c / (n - "), glint.FormulaError), ITER),
    ("UnknownModelError", _raises(lambda: glint.model("nope"), glint.UnknownModelError),
     ITER),
    ("InvalidError", _raises(lambda: glint.model("schlick", zz=1), glint.InvalidError),
     ITER),
    ("DomainError call", _raises(lambda: M(C32, -1), glint.DomainError), ITER),
    ("DomainError scalar", _raises(lambda: M(0.5, 0), glint.DomainError), ITER),
    ("TypeError call", _raises(lambda: M(None, 10), TypeError), ITER),
    ("TypeError dtype", _raises(lambda: M(np.array([1j]), 10), TypeError), ITER),
    ("out wrong shape", _raises(lambda: M(C32, 10, out=C32[:3].copy()), ValueError), ITER),
    ("fast f64", _raises(lambda: M(C64, 10, fast=True), ValueError), ITER),
    ("metrics TypeError", _raises(lambda: glint.metrics(3, 10), TypeError), ITER),
    # the refused model is sampled before it is refused: about 0.9 ms a call
    ("NotFiniteError", _raises(lambda: glint.metrics("c / (1 - c)", 10),
                               glint.NotFiniteError), 1_000),
    ("q16 refused", _raises(lambda: glint.q16("schlick", 0, 5), ValueError), ITER),
    # a 16 x 12 picture of the sphere: about 8 ms (a leaked mesh or image
    # buffer would show even so)
    ("render ok", lambda: _render_small(), 200),
    ("render", _raises(lambda: glint.render("/nonexistent.obj", M, 10, size=(4, 4)),
                       (glint.UnsupportedError, glint.FileError)), 10_000),
]


def _render_small():
    try:
        glint.render("sphere", M, 10, size=(16, 12), samples=1)
    except glint.UnsupportedError:
        pass


@pytest.mark.parametrize("name,call,iterations", CALLS, ids=[c[0] for c in CALLS])
def test_rss_flat(name, call, iterations):
    grown = flat(call, iterations)
    assert grown < LIMIT, f"{name}: RSS grew by {grown / 1e6:.1f} MB over {iterations} calls"


def test_refcounts():
    c = np.linspace(0, 1, 64, dtype=np.float32)
    out = np.empty_like(c)
    c64 = c.astype(np.float64)
    m = glint.model("schlick-mod-k", k=0.45)
    n = float(10.5)          # a float object of its own
    spec = "".join(["c / (", "n - "])   # a string of its own, not a constant
    name = "".join(["schl", "ick"])
    models = [m, name]
    before = [sys.getrefcount(x) for x in (c, out, c64, m, n, spec, name, models)]
    for _ in range(10_000):
        m(c, n, out=out)
        m(c, n)
        m(c64, n)
        m(c, n, fast=True)
        m(out, n, out=out)
        glint.model(name)
        glint.model(m, k=0.4)
        glint.q16(name, 10, 5)
        try:
            glint.model(spec)
        except glint.FormulaError as e:
            assert e.spec == spec
        try:
            m(c, -n)
        except glint.DomainError:
            pass
        try:
            m(c64, n, out=out)
        except (TypeError, ValueError):
            pass
    for _ in range(300):
        glint.metrics(m, n)
        glint.error_table(models, ns=[n])
    gc.collect()
    after = [sys.getrefcount(x) for x in (c, out, c64, m, n, spec, name, models)]
    assert after == before, list(zip(("c", "out", "c64", "model", "n", "spec", "name",
                                      "models"), before, after))


def test_refcount_of_results():
    """A result array has no extra references (one for the name, one for
    getrefcount's argument), nor does a returned out."""
    c = np.linspace(0, 1, 64, dtype=np.float32)
    r = M(c, 10)
    assert sys.getrefcount(r) == 2
    out = np.empty_like(c)
    before = sys.getrefcount(out)
    r2 = M(c, 10, out=out)
    assert r2 is out and sys.getrefcount(out) == before + 1
    del r2
    assert sys.getrefcount(out) == before
    q = glint.q16("schlick", 10)
    assert sys.getrefcount(q) == 2
    mm = glint.model("schlick")
    assert sys.getrefcount(mm) == 2
    d = glint.metrics("schlick", 10)
    assert sys.getrefcount(d) == 2
