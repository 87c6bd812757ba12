"""Every model's forms against independent NumPy formulas (glint_ref), the
domain rules, shapes, out=, dtypes and the fast form."""
import math

import numpy as np
import pytest

import glint
import glint_ref as ref

NS = (1, 10, 100, 1000)
# and exponents that are not whole numbers (n < 1 too)
NS_ODD = (0.5, 2.5, 37.3)
# a dense grid of c in [0, 1] plus the edges and the points just inside them
GRID = np.unique(np.concatenate([
    np.linspace(0.0, 1.0, 10001),
    [0.0, 5e-324, 1e-300, 1e-12, 1e-6, 1 - 1e-6, 1 - 1e-12,
     np.nextafter(1.0, 0.0), 1.0],
    1.0 - np.logspace(-15, -1, 200),
]))
GRID32 = np.unique(GRID.astype(np.float32))

RTOL = 1e-11   # where the value is not tiny: a few hundred f64 roundings
ATOL = 1e-14   # the absolute floor for the values near 0 (cancellation)


def _model(name):
    return glint.model(name)


# ---- the table ----------------------------------------------------------------

def test_models_order_and_kinds():
    names = [m.name for m in glint.models()]
    assert names == ref.ALL
    assert [m.name for m in glint.models(families=False)] == ref.TABLE
    for m in glint.models():
        assert isinstance(m, glint.Model)
        assert m.kind == ref.KINDS[m.name], m.name


def test_models_attributes_vs_cli():
    rows = {r["name"]: r for r in ref.cli_json("models")}
    bounds = {r["model"]: r for r in ref.cli_json("models", "--errors")}
    for m in glint.models():
        row = rows[m.name]
        assert m.formula == row["formula"]
        assert m.kind == row["kind"]
        assert isinstance(m.stable, str) and m.stable
        assert m.citation == row["origin"]
        assert m.ops == {k: row[k] for k in ("mul", "add", "div", "transcendental")}
        assert isinstance(m.params, dict)
        if m.name in bounds:
            assert m.ulp_bound == pytest.approx(bounds[m.name]["bound"], rel=1e-9)
            # the formula rows have no fast form of their own (the CLI prints
            # their exact form's figure): None there
            if m.kind in ("reference", "kernel"):
                assert m.fast_ulp_bound == pytest.approx(bounds[m.name]["fast_bound"],
                                                         rel=1e-9)
            else:
                assert m.fast_ulp_bound is None
    assert glint.model("schlick-mod-k").params == {"k": 0.5}
    assert glint.model("sg-a").params == {"a": 0.775}
    pt = glint.model("pow-trunc").params
    assert pt["m"] == 4.0 and isinstance(pt["a"], str) and "n" in pt["a"]
    assert glint.model("schlick").params == {}


def test_module_constants():
    assert tuple(glint.METRICS) == ref.METRICS
    assert isinstance(glint.SIMD, str) and glint.SIMD
    assert isinstance(glint.__version__, str) and glint.__version__


# ---- float64 against the independent formulas ---------------------------------

@pytest.mark.parametrize("name", ref.ALL)
@pytest.mark.parametrize("n", NS + NS_ODD)
def test_f64_against_formula(name, n):
    m = _model(name)
    got = m(GRID, n)
    assert got.dtype == np.float64 and got.shape == GRID.shape
    want = ref.reference(name, GRID, n)
    err = np.abs(got - want)
    tol = RTOL * np.abs(want) + ATOL
    bad = err > tol
    assert not bad.any(), (
        f"{name} n={n}: {bad.sum()} points off, worst c={GRID[np.argmax(err - tol)]!r} "
        f"got {got[np.argmax(err - tol)]!r} want {want[np.argmax(err - tol)]!r}")
    # the scalar path is the same f64 form
    for c in (0.0, 0.25, 0.5, 0.9, 0.999, 1.0):
        v = m(c, n)
        assert type(v) is float
        assert v == pytest.approx(float(ref.reference(name, c, n)), rel=RTOL, abs=ATOL)
        assert v == float(m(np.array([c]), n)[0])


@pytest.mark.parametrize("name", ref.ALL)
@pytest.mark.parametrize("n", NS + NS_ODD)
def test_f32_within_ulp_bound(name, n):
    m = _model(name)
    got = m(GRID32, n)
    assert got.dtype == np.float32 and got.shape == GRID32.shape
    # the same model's f64 form at the same float inputs (n too: the f32
    # form takes n as a float)
    n32 = float(np.float32(n))
    want = m(GRID32.astype(np.float64), n32)
    bound = m.ulp_bound
    if bound is not None:
        u = ref.ulp_error(got, want)
        assert u.max() <= bound, (
            f"{name} n={n}: {u.max()} ULP > {bound} at c={GRID32[np.argmax(u)]!r}")
    # and, loosely, against the independent formula at the float inputs
    indep = ref.reference(name, GRID32.astype(np.float64), n32)
    np.testing.assert_allclose(got.astype(np.float64), indep, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("name", ["phong", "schlick", "schlick-mod", "sg", "schlick2",
                                  "ue4-mobile", "lyon", "kuijk-blake", "pow-trunc"])
def test_f32_bits_match_cli(name):
    """float32 batch results are the C library's f32 bits: `glint eval --f32`
    prints %.9g, which identifies a float."""
    rng = np.random.default_rng(7)
    c = np.concatenate([rng.random(150).astype(np.float32),
                        np.float32([0, 1, 0.5, 1e-30, 0.999999])])
    for n in (3, 100):
        lines = ref.cli_eval(name, n, c, "--f32")
        want = np.array([float(x[0]) for x in lines]).astype(np.float32)
        got = _model(name)(c, n)
        np.testing.assert_array_equal(got, want)
        lines64 = ref.cli_eval(name, n, c.astype(np.float64))
        want64 = np.array([float(x[0]) for x in lines64])
        np.testing.assert_allclose(_model(name)(c.astype(np.float64), n), want64,
                                   rtol=1e-8, atol=1e-300)


# ---- domain ---------------------------------------------------------------------

DOMAIN_C = np.array([-np.inf, -2.0, -1.0, -0.5, -1e-300, 0.0, 1.0,
                     1.0 + 1e-9, 2.0, 1e300, np.inf, np.nan])


@pytest.mark.parametrize("name", ref.ALL)
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_domain(name, dtype):
    m = _model(name)
    with np.errstate(all="ignore"):
        c = DOMAIN_C.astype(dtype)
        got = m(c, 10)
    at1 = m(np.array([1.0], dtype=dtype), 10)[0]
    at0 = m(np.array([0.0], dtype=dtype), 10)[0]
    assert at1 == pytest.approx(1.0, abs=1e-6)
    for ci, gi in zip(c, got):
        if np.isnan(ci):
            assert np.isnan(gi), (name, ci, gi)
        elif ci < 0:
            assert gi == 0.0, (name, ci, gi)
        elif ci > 1:
            assert gi == at1, (name, ci, gi)
        elif ci == 0:
            assert gi == at0
    # the scalar path
    if dtype is np.float64:
        assert m(-0.5, 10) == 0.0
        assert m(-math.inf, 10) == 0.0
        assert m(3.0, 10) == m(1.0, 10)
        assert m(math.inf, 10) == m(1.0, 10)
        assert math.isnan(m(math.nan, 10))
    # c = -0.0 is not < 0: it is f(0) (exp(-n) for sg)
    assert m(np.array([-0.0], dtype=dtype), 10)[0] == at0


@pytest.mark.parametrize("n", [0, -1, -0.0, math.inf, -math.inf, math.nan])
def test_n_domain(n):
    m = _model("schlick")
    with pytest.raises(glint.DomainError):
        m(0.5, n)
    with pytest.raises(glint.DomainError):
        m(np.linspace(0, 1, 5), n)
    with pytest.raises(glint.DomainError):
        m(np.linspace(0, 1, 5, dtype=np.float32), n)
    with pytest.raises(ValueError):
        m(np.linspace(0, 1, 5, dtype=np.float32), n)


# ---- shapes and out= ---------------------------------------------------------

@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_shapes(dtype):
    m = _model("schlick-mod")
    base = np.linspace(-0.2, 1.2, 7 * 11).astype(dtype).reshape(7, 11)
    flat = m(base.ravel(), 20)

    def expect(a):
        return m(np.ascontiguousarray(a).ravel(), 20).reshape(a.shape)

    r2 = m(base, 20)
    assert r2.shape == (7, 11) and r2.dtype == dtype
    np.testing.assert_array_equal(r2.ravel(), flat)
    for view in (base[:, ::3], base[::2, 1::2], base.T, base[::-1, ::-2],
                 base[3], base[:, 4], base[2:2]):
        r = m(view, 20)
        assert r.shape == view.shape and r.dtype == dtype
        np.testing.assert_array_equal(r, expect(view))
    # 0-d
    z = np.array(0.7, dtype=dtype)
    r0 = m(z, 20)
    assert np.shape(r0) == () and np.asarray(r0).dtype == dtype
    assert float(r0) == m(np.array([0.7], dtype=dtype), 20)[0]
    # empty
    e = m(np.zeros((0, 3), dtype=dtype), 20)
    assert e.shape == (0, 3) and e.dtype == dtype
    # 3-D
    cube = np.linspace(0, 1, 24).astype(dtype).reshape(2, 3, 4)
    np.testing.assert_array_equal(m(cube, 20), expect(cube))


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_out(dtype):
    m = _model("schlick")
    c = np.linspace(0, 1, 1001).astype(dtype)
    want = m(c, 10)
    out = np.full_like(c, -7)
    r = m(c, 10, out=out)
    assert r is out
    np.testing.assert_array_equal(out, want)
    # 2-D
    c2 = c[:1000].reshape(10, 100)
    out2 = np.empty((10, 100), dtype=dtype)
    assert m(c2, 10, out=out2) is out2
    np.testing.assert_array_equal(out2.ravel(), want[:1000])
    # in place
    cc = c.copy()
    assert m(cc, 10, out=cc) is cc
    np.testing.assert_array_equal(cc, want)
    # 0-d out
    o0 = np.empty((), dtype=dtype)
    assert m(np.array(0.5, dtype=dtype), 10, out=o0) is o0
    assert o0[()] == m(np.array([0.5], dtype=dtype), 10)[0]


def test_out_refused():
    m = _model("schlick")
    c32 = np.linspace(0, 1, 100, dtype=np.float32)
    c64 = c32.astype(np.float64)
    with pytest.raises((TypeError, ValueError)):
        m(c32, 10, out=np.empty(100, dtype=np.float64))      # wrong dtype
    with pytest.raises((TypeError, ValueError)):
        m(c64, 10, out=np.empty(100, dtype=np.float32))
    with pytest.raises((TypeError, ValueError)):
        m(c32, 10, out=np.empty(100, dtype=np.int32))
    with pytest.raises(ValueError):
        m(c32, 10, out=np.empty(99, dtype=np.float32))       # wrong shape
    with pytest.raises(ValueError):
        m(c32, 10, out=np.empty((10, 10), dtype=np.float32))
    with pytest.raises(ValueError):
        m(c32[::2], 10, out=np.empty(100, dtype=np.float32)[::2])   # not contiguous
    ro = np.empty(100, dtype=np.float32)
    ro.flags.writeable = False
    with pytest.raises(ValueError):
        m(c32, 10, out=ro)                                    # read-only
    with pytest.raises((TypeError, ValueError)):
        m(c32, 10, out=[0.0] * 100)                           # not an array
    # float16 input: result float32, out must be float32
    h = c32.astype(np.float16)
    o = np.empty(100, dtype=np.float32)
    assert m(h, 10, out=o) is o
    with pytest.raises((TypeError, ValueError)):
        m(h, 10, out=np.empty(100, dtype=np.float16))


# ---- dtypes ------------------------------------------------------------------------

def test_dtype_conversions():
    m = _model("sg")
    c = np.linspace(0, 1, 33)
    h = c.astype(np.float16)
    rh = m(h, 10)
    assert rh.dtype == np.float32
    np.testing.assert_array_equal(rh, m(h.astype(np.float32), 10))
    for dt in (np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16,
               np.uint32, np.uint64):
        a = np.array([-3, -1, 0, 1, 2], dtype=np.int64)
        if np.issubdtype(dt, np.unsignedinteger):
            a = np.array([0, 1, 2, 200], dtype=np.int64)
        a = a.astype(dt)
        r = m(a, 10)
        assert r.dtype == np.float64, dt
        np.testing.assert_array_equal(r, m(a.astype(np.float64), 10))
    b = np.array([False, True, True])
    rb = m(b, 10)
    assert rb.dtype == np.float64
    np.testing.assert_array_equal(rb, [m(0.0, 10), 1.0, 1.0])
    # lists and tuples: np.asarray, so float64
    rl = m([0.0, 0.5, 1.0], 10)
    assert isinstance(rl, np.ndarray) and rl.dtype == np.float64
    np.testing.assert_array_equal(rl, m(np.array([0.0, 0.5, 1.0]), 10))
    rt = m(((0.1, 0.2), (0.3, 0.4)), 10)
    assert rt.shape == (2, 2) and rt.dtype == np.float64
    # a Python int is a number
    assert type(m(1, 10)) is float and m(1, 10) == 1.0


def test_byte_order_and_fortran_order():
    m = _model("schlick2")
    c = np.linspace(-0.1, 1.1, 60, dtype=np.float32)
    want = m(c, 30)
    for dt in (">f4", ">f8"):
        sw = c.astype(dt)
        try:
            got = m(sw, 30)
        except (TypeError, ValueError):
            continue          # refused is within the contract; garbage is not
        if np.dtype(dt).itemsize == 4:
            np.testing.assert_array_equal(got, want)
        else:
            np.testing.assert_array_equal(got, m(c.astype(np.float64), 30))
    f = np.asfortranarray(c.reshape(6, 10))
    np.testing.assert_array_equal(m(f, 30), want.reshape(6, 10))
    with pytest.raises(ValueError):
        m(c.reshape(6, 10), 30, out=np.asfortranarray(np.empty((6, 10), np.float32)))


@pytest.mark.parametrize("bad", [
    np.array([0.5 + 0j, 1.0]),
    np.array([0.5, 1.0], dtype=np.complex64),
    np.array([0.5, 1.0], dtype=object),
    np.array(["0.5", "1"]),
    np.array([b"0.5"]),
])
def test_dtype_refused(bad):
    with pytest.raises(TypeError):
        _model("schlick")(bad, 10)


def test_longdouble():
    # float128/longdouble is not in the contract's list; it must not crash
    m = _model("schlick")
    try:
        r = m(np.array([0.5], dtype=np.longdouble), 10)
    except (TypeError, ValueError):
        return
    assert r.shape == (1,)


# ---- the fast form --------------------------------------------------------------

@pytest.mark.parametrize("name", ref.ALL)
@pytest.mark.parametrize("n", NS)
def test_fast(name, n):
    m = _model(name)
    got = m(GRID32, n, fast=True)
    if m.fast_ulp_bound is None:
        # no fast kernels: the fast form is the exact one (lobe.h), bit for bit
        np.testing.assert_array_equal(got, m(GRID32, n))
        with np.errstate(all="ignore"):
            d = DOMAIN_C.astype(np.float32)
            np.testing.assert_array_equal(m(d, n, fast=True), m(d, n))
        return
    assert got.dtype == np.float32 and got.shape == GRID32.shape
    want = m(GRID32.astype(np.float64), n)
    u = ref.ulp_error(got, want)
    assert u.max() <= m.fast_ulp_bound, (name, n, u.max(), GRID32[np.argmax(u)])
    # the domain rules hold for the fast form too
    with np.errstate(all="ignore"):
        d = m(DOMAIN_C.astype(np.float32), n, fast=True)
    assert np.isnan(d[-1]) and (d[:4] == 0).all()   # d[4]: -1e-300 is -0.0f
    assert d[6] == 1.0 and d[10] == 1.0
    out = np.empty_like(GRID32)
    assert m(GRID32, n, fast=True, out=out) is out
    np.testing.assert_array_equal(out, got)


def test_fast_float64_refused():
    m = _model("schlick")
    with pytest.raises(ValueError):
        m(np.linspace(0, 1, 10), 10, fast=True)
    with pytest.raises(ValueError):
        m([0.1, 0.2], 10, fast=True)   # a list is float64


# ---- model(): specs, params, copies --------------------------------------------

def test_model_specs():
    c = np.linspace(0, 1, 2001)
    f = glint.model("c / (k n (1 - c^2) + n - n c + c) ; k = 0.5")
    np.testing.assert_allclose(f(c, 37), ref.reference("schlick-mod", c, 37),
                               rtol=RTOL, atol=ATOL)
    assert f.params == {"k": 0.5}
    assert f.kind == "user"
    f3 = glint.model("c / (k n (1 - c^2) + n - n c + c) ; k = 0.5", k=0.3)
    np.testing.assert_allclose(f3(c, 37), ref._schlick_mod_k(c, 37.0, 0.3),
                               rtol=RTOL, atol=ATOL)
    mine = glint.model("mine = c / (n - n c + c)")
    assert mine.name == "mine"
    np.testing.assert_allclose(mine(c, 12), ref.reference("schlick", c, 12),
                               rtol=RTOL, atol=ATOL)
    # scaled: MODEL(c; s n), s = 1 as published
    s = glint.model("scaled:schlick")
    assert s.kind == "scaled"
    np.testing.assert_allclose(s(c, 12), ref.reference("schlick", c, 12),
                               rtol=RTOL, atol=ATOL)
    s2 = glint.model("scaled:schlick", s=2.5)
    np.testing.assert_allclose(s2(c, 12), ref.reference("schlick", c, 30),
                               rtol=RTOL, atol=ATOL)


def test_model_params_and_copies():
    c = np.linspace(0, 1, 2001)
    k = glint.model("schlick-mod-k", k=0.437)
    assert k.params == {"k": 0.437}
    np.testing.assert_allclose(k(c, 100), ref._schlick_mod_k(c, 100.0, 0.437),
                               rtol=RTOL, atol=ATOL)
    base = glint.model("schlick-mod-k")
    k2 = glint.model(base, k=0.2)
    assert k2 is not base and k2.params == {"k": 0.2} and base.params == {"k": 0.5}
    np.testing.assert_allclose(k2(c, 50), ref._schlick_mod_k(c, 50.0, 0.2),
                               rtol=RTOL, atol=ATOL)
    k3 = base.with_params(k=0.9)
    assert k3.params == {"k": 0.9} and base.params == {"k": 0.5}
    np.testing.assert_allclose(k3(c, 5), ref._schlick_mod_k(c, 5.0, 0.9),
                               rtol=RTOL, atol=ATOL)
    a = glint.model("sg-a", a=0.0)
    np.testing.assert_allclose(a(c, 20), ref.reference("sg", c, 20), rtol=RTOL,
                               atol=ATOL)
    p = glint.model("pow-trunc", m=8, a=3.0)
    np.testing.assert_allclose(p(c, 20), ref._pow_trunc(c, 20.0, 8.0, 3.0),
                               rtol=RTOL, atol=ATOL)
    same = glint.model(base)
    assert same.params == base.params
    np.testing.assert_array_equal(same(c, 10), base(c, 10))


def test_model_immutable():
    m = glint.model("schlick")
    with pytest.raises((AttributeError, TypeError)):
        m.name = "other"
    with pytest.raises((AttributeError, TypeError)):
        m.ulp_bound = 1.0
