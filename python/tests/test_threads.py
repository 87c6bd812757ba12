"""Several threads at once: the same results as one thread, and the GIL
released during the long C calls (a Python thread makes progress while
one runs)."""
import sys
import threading
import time

import numpy as np
import pytest

import glint

RNG = np.random.default_rng(42)
C32 = RNG.random(1_000_000, dtype=np.float32) * 1.2 - 0.1
C64 = C32.astype(np.float64)
JOBS = [("schlick", C32, 10), ("schlick-mod", C64, 100), ("sg", C32, 1000),
        ("phong", C64, 37), ("kuijk-blake", C32, 50), ("lyon", C64, 8),
        ("schlick2", C32, 5), ("ue4-mobile", C64, 300)]


def _run_threads(fn, count):
    results = [None] * count
    errors = []
    start = threading.Barrier(count)

    def body(i):
        try:
            start.wait()
            results[i] = fn(i)
        except BaseException as e:  # report it in the main thread
            errors.append(e)

    threads = [threading.Thread(target=body, args=(i,)) for i in range(count)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not errors, errors
    return results


def test_batch_threads_match_serial():
    models = {name: glint.model(name) for name, _, _ in JOBS}
    serial = [models[name](c, n) for name, c, n in JOBS]
    serial_fast = models["schlick"](C32, 10, fast=True)

    def job(i):
        out = []
        for r in range(3):
            name, c, n = JOBS[(i + r) % len(JOBS)]
            out.append(((i + r) % len(JOBS), models[name](c, n)))
        out.append((-1, models["schlick"](C32, 10, fast=True)))
        return out

    for res in _run_threads(job, 8):
        for k, got in res:
            want = serial_fast if k < 0 else serial[k]
            np.testing.assert_array_equal(got, want)


def test_shared_out_arrays_threads():
    """Each thread writes into its own out= (and one in place)."""
    m = glint.model("schlick-mod")
    want = m(C32, 20)

    def job(i):
        if i == 0:
            c = C32.copy()
            return m(c, 20, out=c)
        out = np.empty_like(C32)
        m(C32, 20, out=out)
        return out

    for got in _run_threads(job, 4):
        np.testing.assert_array_equal(got, want)


def test_analysis_threads_match_serial():
    cases = [("schlick", 10), ("schlick-mod", 100), ("sg", 3), ("kuijk-blake", 1000),
             ("lyon", 20), ("schlick2", 500)]
    serial_metrics = [glint.metrics(m, n) for m, n in cases]
    serial_fit = glint.fit("schlick-mod-k", 100)
    serial_q16 = glint.q16("schlick-mod", 77)
    serial_table = glint.error_table(["schlick", "sg"], ns=[2, 20, 200])

    def job(i):
        out = {"metrics": [glint.metrics(m, n) for m, n in cases]}
        out["fit"] = glint.fit("schlick-mod-k", 100)
        out["q16"] = glint.q16("schlick-mod", 77)
        out["table"] = glint.error_table(["schlick", "sg"], ns=[2, 20, 200], threads=1)
        return out

    for res in _run_threads(job, 4):
        assert res["metrics"] == serial_metrics
        assert res["fit"].params == serial_fit.params
        assert res["fit"].value == serial_fit.value
        np.testing.assert_array_equal(res["q16"], serial_q16)
        for k in glint.METRICS:
            np.testing.assert_array_equal(res["table"][k], serial_table[k])


def _progress_during(call):
    """How many times a pure-Python loop in this thread went round while
    call() ran in another thread, and how long call() took."""
    done = threading.Event()
    span = []

    def worker():
        t0 = time.perf_counter()
        call()
        span.append(time.perf_counter() - t0)
        done.set()

    count = 0
    t = threading.Thread(target=worker)
    t.start()
    while not done.is_set():
        count += 1
    t.join()
    return count, span[0]


def _own_rate():
    """How many turns a second the progress loop makes alone, for 0.1 s."""
    t0 = time.perf_counter()
    k = 0
    while time.perf_counter() - t0 < 0.1:
        k += 1
    return k / (time.perf_counter() - t0)


def test_gil_released_during_batch():
    """With the GIL held by the C call, the Python loop here could not run
    while it lasts (beyond one switch interval, made 0.1 ms here); released,
    it runs at something like its own rate (on a shared core, half)."""
    big = np.random.default_rng(3).random(8_000_000)   # float64: phong's pow, slow
    m = glint.model("phong")
    m(big[:1000], 37)
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        # the loop's own rate, alone
        rate = _own_rate()
        best = 0.0
        for _ in range(3):
            count, took = _progress_during(lambda: m(big, 37))
            best = max(best, count / (rate * took))
            if best > 0.1:
                break
    finally:
        sys.setswitchinterval(old)
    assert best > 0.1, f"the Python thread ran {best:.1%} of its rate during the call"


def test_gil_released_during_error_table():
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        rate = _own_rate()

        def table():
            # one C call (glint's sweep) of about 0.3 s
            glint.error_table(["schlick", "schlick-mod", "sg", "kuijk-blake"],
                              ns=list(range(1, 400)), threads=1)

        count, took = _progress_during(table)
    finally:
        sys.setswitchinterval(old)
    if took < 0.05:
        pytest.skip(f"error_table took only {took:.3f} s: too short to tell")
    assert count / (rate * took) > 0.1


def test_gil_released_during_render():
    try:
        glint.render("sphere", "schlick", 10, size=(4, 4), samples=1)
    except glint.UnsupportedError:
        pytest.skip("this build has no renderer")
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        rate = _own_rate()
        out = []
        count, took = _progress_during(
            lambda: out.append(glint.render("teapot", "schlick-mod", 50, size=(3840, 2880),
                                            samples=3)))
    finally:
        sys.setswitchinterval(old)
    assert out[0].shape == (2880, 3840, 3)
    if took < 0.05:
        pytest.skip(f"the render took only {took:.3f} s: too short to tell")
    assert count / (rate * took) > 0.1


def test_render_threads_match_serial():
    try:
        want = glint.render("sphere", "schlick-mod", 30, size=(48, 32), samples=2)
    except glint.UnsupportedError:
        pytest.skip("this build has no renderer")
    for got in _run_threads(lambda i: glint.render("sphere", "schlick-mod", 30,
                                                   size=(48, 32), samples=2), 3):
        np.testing.assert_array_equal(got, want)
