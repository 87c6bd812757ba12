"""metrics, error_table, fit and q16 against the glint command line (and, for
some, against numbers computed here)."""
import numpy as np
import pytest

import glint
import glint_ref as ref

pytestmark = pytest.mark.skipif(not ref.have_binary(),
                                reason=f"no glint binary at {ref.GLINT_BINARY}")

# the CLI's json prints %.9g
RTOL = 1e-8
ATOL = 1e-15


def _cli_error(models, ns):
    args = ["error"]
    for m in models:
        args += ["-m", m]
    args += ["-n", *[str(n) for n in ns]]
    return ref.cli_json(*args)


# ---- metrics -------------------------------------------------------------------

CASES = [("schlick", 10), ("schlick-mod", 100), ("sg", 1), ("schlick2", 1000),
         ("ue4-mobile", 50), ("lyon", 5), ("kuijk-blake", 200), ("phong", 20),
         ("schlick-mod-k", 7.5), ("pow-trunc", 33)]


@pytest.mark.parametrize("name,n", CASES)
def test_metrics_vs_cli(name, n):
    got = glint.metrics(name, n)
    assert isinstance(got, dict)
    assert list(got) == list(ref.METRICS)
    (row,) = _cli_error([name], [n])
    for k in ref.METRICS:
        assert isinstance(got[k], float)
        assert got[k] == pytest.approx(row[k], rel=RTOL, abs=ATOL), k
    # a Model gives the same as its name
    assert glint.metrics(glint.model(name), n) == got


def test_metrics_independent():
    """A few metrics recomputed here on a dense grid of angles."""
    g = np.radians(np.linspace(0, 90, 200001))
    c = np.cos(g)
    for name, n in [("schlick", 10), ("schlick-mod", 100), ("sg", 30)]:
        f = ref.reference(name, c, n)
        r = c ** n
        got = glint.metrics(name, n)
        assert got["max_abs"] == pytest.approx(np.abs(f - r).max(), rel=1e-4)
        e = np.trapz(f * np.sin(g), g) / np.trapz(r * np.sin(g), g)
        assert got["energy_ratio"] == pytest.approx(e, rel=1e-4)
        rms = np.sqrt(np.trapz((f - r) ** 2 * np.sin(g), g))
        assert got["rms"] == pytest.approx(rms, rel=1e-3)
        half = np.degrees(g[np.argmax(f <= 0.5)])
        assert got["half_width_deg"] == pytest.approx(half, abs=1e-3)
    p = glint.metrics("phong", 10)
    assert p["max_abs"] == 0 and p["energy_ratio"] == pytest.approx(1, rel=1e-6)
    assert p["half_width_deg"] == pytest.approx(np.degrees(np.arccos(0.5 ** 0.1)),
                                                abs=1e-5)


def test_metrics_formula_model():
    m = glint.model("c / (k n (1 - c^2) + n - n c + c) ; k = 0.5")
    a = glint.metrics(m, 100)
    b = glint.metrics("schlick-mod", 100)
    for k in ref.METRICS:
        assert a[k] == pytest.approx(b[k], rel=1e-7, abs=1e-12)


@pytest.mark.parametrize("n", [0, -3, float("inf"), float("nan")])
def test_metrics_domain(n):
    with pytest.raises(glint.DomainError):
        glint.metrics("schlick", n)


# ---- error_table -------------------------------------------------------------------

def test_error_table_layout():
    t = glint.error_table(["schlick", glint.model("sg")], ns=[3, 30])
    assert isinstance(t, np.ndarray) and t.ndim == 1 and len(t) == 4
    assert t.dtype.names == ("model", "n") + ref.METRICS
    assert t.dtype["model"].kind in "UO"
    assert t.dtype["n"] == np.float64
    for k in ref.METRICS:
        assert t.dtype[k] == np.float64
    assert list(t["model"]) == ["schlick", "schlick", "sg", "sg"]   # model-major
    assert list(t["n"]) == [3.0, 30.0, 3.0, 30.0]


def test_error_table_vs_cli():
    names = ["schlick", "schlick-mod", "lyon", "kuijk-blake"]
    t = glint.error_table(names)    # ns=None: the default exponents
    rows = _cli_error(names, ref.DEFAULT_NS)
    assert len(t) == len(rows) == len(names) * len(ref.DEFAULT_NS)
    assert list(t["n"][:10]) == list(map(float, ref.DEFAULT_NS))
    for got, want in zip(t, rows):
        assert got["model"] == want["model"]
        assert got["n"] == want["n"]
        for k in ref.METRICS:
            assert got[k] == pytest.approx(want[k], rel=RTOL, abs=ATOL), (want, k)
    # threads change nothing
    t1 = glint.error_table(names, threads=1)
    t2 = glint.error_table(names, threads=2)
    for k in ref.METRICS:
        np.testing.assert_array_equal(t1[k], t[k])
        np.testing.assert_array_equal(t2[k], t[k])


def test_error_table_refusals():
    with pytest.raises(glint.DomainError):
        glint.error_table(["schlick"], ns=[10, 0])
    with pytest.raises(glint.UnknownModelError):
        glint.error_table(["schlick", "no-such-model"])
    t = glint.error_table([], ns=[1])
    assert len(t) == 0


# ---- fit ----------------------------------------------------------------------------

def test_fit_schlick_mod_k():
    (want,) = ref.cli_json("fit", "-m", "schlick-mod-k", "-n", "100")
    r = glint.fit("schlick-mod-k", 100)
    assert isinstance(r, glint.FitResult)
    assert r.n == 100 and r.metric == "max_abs"
    assert r.model.name == "schlick-mod-k"
    assert set(r.params) == {"k"}
    assert r.params["k"] == pytest.approx(want["k"], rel=RTOL)
    assert r.params["k"] == pytest.approx(0.437, abs=1e-3)
    assert r.value == pytest.approx(want["value"], rel=RTOL)
    assert r.value == pytest.approx(0.1012, abs=1e-4)
    assert r.published_params == {"k": 0.5}
    assert r.published_value == pytest.approx(want["published_value"], rel=RTOL)
    assert r.at_bound is bool(want["at_bound"]) and r.flat is False
    assert list(r.metrics) == list(ref.METRICS)
    assert r.metrics["max_abs"] == pytest.approx(r.value, rel=1e-12)
    f = r.fitted()
    assert isinstance(f, glint.Model) and f.params["k"] == r.params["k"]
    # the fitted model's metric is the fit's value, and is computed here too
    assert glint.metrics(f, 100)["max_abs"] == pytest.approx(r.value, rel=1e-9)
    c = np.cos(np.radians(np.linspace(0, 90, 100001)))
    mine = np.abs(ref._schlick_mod_k(c, 100.0, r.params["k"]) - c ** 100).max()
    assert r.value == pytest.approx(mine, rel=1e-4)
    # the fit is better than the paper's k = 0.5
    assert r.value < r.published_value


@pytest.mark.parametrize("model,n,metric,fitp", [
    ("schlick-mod-k", 10, "max_abs", ["k"]),
    ("schlick-mod-k", 1000, "rms", None),
    ("sg-a", 50, "rms", ["a"]),
    ("pow-trunc", 100, "max_abs", ["a"]),
    # two parameters at once: NLopt's Subplex, as glint fit
    ("c / (k n (1 - c^2) + j n (1 - c) + c) ; k = 0.5, j = 1", 100, "max_abs", None),
])
def test_fit_vs_cli(model, n, metric, fitp):
    args = ["fit", "-m", model, "-n", str(n), "--metric", metric]
    for p in fitp or []:
        args += ["--fit", p]
    (want,) = ref.cli_json(*args)
    r = glint.fit(glint.model(model), n, metric=metric, params=fitp)
    assert r.metric == metric
    fitted = {k for k in want if k not in ("model", "n", "metric", "value", "published_value",
                                           "at_bound") and not k.startswith("published_")}
    assert set(r.params) == fitted
    for p in r.params:
        assert r.params[p] == pytest.approx(want[p], rel=RTOL)
        assert r.published_params[p] == pytest.approx(want["published_" + p], rel=RTOL)
    if fitp:
        assert list(r.params) == fitp
    assert r.value == pytest.approx(want["value"], rel=RTOL, abs=ATOL)
    assert r.published_value == pytest.approx(want["published_value"], rel=RTOL,
                                              abs=ATOL)
    assert r.at_bound is bool(want["at_bound"])


def test_fit_refusals():
    with pytest.raises(glint.DomainError):
        glint.fit("schlick-mod-k", 0)
    with pytest.raises(ValueError):
        glint.fit("schlick-mod-k", 100, metric="no-such-metric")
    with pytest.raises((ValueError, LookupError)):
        glint.fit("schlick-mod-k", 100, params=["zz"])
    with pytest.raises(glint.UnknownModelError):
        glint.fit("no-such-model", 100)


# ---- q16 ------------------------------------------------------------------------

Q16_FORMS = ["schlick", "schlick-mod", "schlick2", "lyon", "pow-trunc", "lut256",
             "lut256:12"]
RNG = np.random.default_rng(16)
Q16_C = np.unique(np.concatenate([[0, 1, 2, 255, 256, 32768, 65535, 65536],
                                  RNG.integers(0, 65537, 400)])).astype(np.uint32)


def _cli_q16(form, n, cs, divider):
    lines = ref.cli_eval(form, n, np.asarray(cs, dtype=np.float64) / 65536.0,
                         "--fixed", divider)
    return np.array([int(x[1]) for x in lines], dtype=np.int64)


@pytest.mark.parametrize("form", Q16_FORMS)
@pytest.mark.parametrize("divider", ["q16", "q16-newton"])
def test_q16_vs_cli(form, divider):
    for n in (1, 10, 100, 4096):
        want = _cli_q16(form, n, Q16_C, divider)
        got = glint.q16(form, n, Q16_C, divider=divider)
        assert isinstance(got, np.ndarray) and got.dtype == np.uint32
        assert got.shape == Q16_C.shape
        np.testing.assert_array_equal(got.astype(np.int64), want, err_msg=f"n={n}")
        allc = glint.q16(form, n, divider=divider)
        assert allc.dtype == np.uint32 and allc.shape == (65537,)
        np.testing.assert_array_equal(allc[Q16_C], got)
        one = glint.q16(form, n, int(Q16_C[5]), divider=divider)
        assert type(one) is int and one == int(want[5])


@pytest.mark.parametrize("form,lsb", [("schlick", 0.5), ("schlick-mod", 0.5),
                                      ("schlick2", 0.5), ("lyon", 4.5)])
def test_q16_against_formula(form, lsb):
    """The integer forms against the formula in f64, in LSB of Q0.16 (with
    some room over glint's stated implementation error)."""
    c = np.arange(65537)
    for n in (2, 10, 300):
        want = ref.reference(form, c / 65536.0, n) * 65536.0
        for divider, room in (("q16", 0.5), ("q16-newton", 1.0)):
            got = glint.q16(form, n, divider=divider).astype(np.float64)
            assert np.abs(got - want).max() <= lsb + room, (form, n, divider)


def test_q16_model_object_and_shapes():
    m = glint.model("schlick-mod")
    c2 = Q16_C[:12].reshape(3, 4)
    r = glint.q16(m, 10, c2)
    assert r.shape == (3, 4) and r.dtype == np.uint32
    np.testing.assert_array_equal(r.ravel(), glint.q16("schlick-mod", 10, c2.ravel()))
    assert glint.q16("schlick", 10, 65536) == 65536
    assert glint.q16("schlick", 10, 0) == 0
    # the brief's example: glint eval -m schlick -n 10 --cos 0.5 --fixed q16
    assert glint.q16("schlick", 10, 32768) == 5958


def test_q16_refusals():
    for n in (0, 4097, -1):
        with pytest.raises(ValueError):
            glint.q16("schlick", n, 100)
    with pytest.raises((ValueError, TypeError)):
        glint.q16("schlick", 10.5, 100)
    with pytest.raises((glint.UnsupportedError, ValueError, LookupError)):
        glint.q16("sg", 10, 100)          # no integer form
    with pytest.raises(glint.UnknownModelError):
        glint.q16("no-such-model", 10, 100)
    with pytest.raises(ValueError):
        glint.q16("schlick", 10, 100, divider="q17")
    # c past 65536 or below 0 is not in the contract: refused, or clamped
    for c in (65537, -1):
        try:
            v = glint.q16("schlick", 10, c)
        except (ValueError, OverflowError):
            continue
        assert v == (65536 if c > 0 else 0)
    with pytest.raises((TypeError, ValueError)):
        glint.q16("schlick", 10, np.array([0.5]))
