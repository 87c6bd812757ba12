"""Formulas and their errors; every exception type, its bases and its code;
TypeError/ValueError for bad Python arguments."""
import math

import numpy as np
import pytest

import glint

# glint_result_name() of each result (src/common/error.c)
CODES = {
    glint.DomainError: "domain error",
    glint.UnknownModelError: "unknown model",
    glint.UnsupportedError: "unsupported",
    glint.InvalidError: "invalid argument",
    glint.FileError: "input/output error",
    glint.FormulaError: "syntax error",
    glint.NotFiniteError: "not finite",
}
BASES = {
    glint.FormulaError: (ValueError,),
    glint.UnknownModelError: (LookupError,),
    glint.DomainError: (ValueError,),
    glint.InvalidError: (ValueError,),
    glint.NotFiniteError: (ArithmeticError,),
    glint.UnsupportedError: (NotImplementedError,),
    glint.FileError: (OSError,),
}


def test_hierarchy():
    assert issubclass(glint.Error, Exception)
    for cls, bases in BASES.items():
        assert issubclass(cls, glint.Error), cls
        for b in bases:
            assert issubclass(cls, b), (cls, b)


def _check(exc, cls):
    assert type(exc) is cls
    assert isinstance(exc, glint.Error)
    assert exc.code == CODES[cls], (cls, getattr(exc, "code", "<no code>"))
    assert str(exc)


def _caret_line(text, spec, position):
    """The line after the one that holds spec: spaces, then '^' under spec's
    position (the spec line may be indented)."""
    lines = text.split("\n")
    for i, line in enumerate(lines[:-1]):
        j = line.find(spec.rstrip())
        if j >= 0 and line.rstrip() == line[:j] + spec.rstrip():
            caret = lines[i + 1]
            return caret, j
    raise AssertionError(f"no line with the spec in {text!r}")


@pytest.mark.parametrize("spec,position", [
    ("c / (n - ", 9),        # the end of the text
    ("c / (n - q)", 9),      # an unknown name
    ("c^n ; k = 0.5", 6),    # a parameter defined but not used
    ("mine = c / (n - ", 16),  # an offset into the spec as given
    ("c / (k n) ; k = ", 16),
    ("c / (n - n c + c", None),
    ("c ** n", None),
    ("mine = ", None),
    ("", None),
])
def test_formula_errors(spec, position):
    with pytest.raises(glint.FormulaError) as info:
        glint.model(spec)
    e = info.value
    _check(e, glint.FormulaError)
    assert isinstance(e, ValueError)
    assert e.spec == spec
    assert isinstance(e.position, int) and 0 <= e.position <= len(spec)
    if position is not None:
        assert e.position == position
    text = str(e)
    assert "%" not in text, f"printf residue in {text!r}"
    if spec:
        caret, indent = _caret_line(text, spec, e.position)
        assert caret == " " * (indent + e.position) + "^", repr(text)


def test_formula_error_message_matches_cli():
    import glint_ref as ref
    if not ref.have_binary():
        pytest.skip("no glint binary")
    p = ref.cli("eval", "-m", "c / (n - q)", "-n", "10", "--cos", "0.5", check=False)
    assert p.returncode != 0
    with pytest.raises(glint.FormulaError) as info:
        glint.model("c / (n - q)")
    first = str(info.value).split("\n")[0]
    assert first in p.stderr


def _render_missing_file():
    glint.render("/nonexistent/dir/mesh.obj", "schlick", 10, size=(8, 8))


REACH = [
    ("unknown", lambda: glint.model("no-such-model"), glint.UnknownModelError),
    ("unknown-scaled", lambda: glint.model("scaled:no-such-model"),
     glint.UnknownModelError),
    ("domain-call", lambda: glint.model("schlick")(0.5, -1), glint.DomainError),
    ("domain-metrics", lambda: glint.metrics("schlick", math.nan), glint.DomainError),
    # inf at c = 1
    ("not-finite", lambda: glint.metrics("c / (1 - c)", 10), glint.NotFiniteError),
    # no such parameter
    ("invalid", lambda: glint.model("schlick", zz=1.0), glint.InvalidError),
    ("formula", lambda: glint.model("c / ("), glint.FormulaError),
]


@pytest.mark.parametrize("what,call,cls", REACH, ids=[r[0] for r in REACH])
def test_error_reachable(what, call, cls):
    with pytest.raises(cls) as i:
        call()
    _check(i.value, cls)
    for b in BASES[cls]:
        assert isinstance(i.value, b)


def test_render_errors():
    # UnsupportedError where the build lacks the renderer, FileError for a
    # mesh file that is not there otherwise
    try:
        _render_missing_file()
    except glint.UnsupportedError as e:
        assert isinstance(e, NotImplementedError)
        _check(e, glint.UnsupportedError)
    except glint.FileError as e:
        assert isinstance(e, OSError)
        _check(e, glint.FileError)
    else:
        raise AssertionError("render of a missing file did not raise")


def test_unknown_parameters():
    for spec in ("schlick", "schlick-mod-k", "sg-a", "c / (k n (1 - c^2) + n - n c + c) ; k = 0.5"):
        with pytest.raises(glint.InvalidError):
            glint.model(spec, zz=0.5)
        with pytest.raises(glint.InvalidError):
            glint.model(glint.model(spec), zz=0.5)
        with pytest.raises(glint.InvalidError):
            glint.model(spec).with_params(zz=0.5)
    with pytest.raises((TypeError, ValueError)):
        glint.model("schlick-mod-k", k="half")
    with pytest.raises((TypeError, ValueError)):
        glint.model("schlick-mod-k", k=None)


def test_type_errors():
    m = glint.model("schlick")
    c = np.linspace(0, 1, 8)
    for bad in ((None, 10), ("0.5", 10), ({}, 10), (object(), 10)):
        with pytest.raises(TypeError):
            m(*bad)
    for bad_n in ("x", None, [10], np.array([1.0, 2.0]), 1 + 2j):
        with pytest.raises(TypeError):
            m(c, bad_n)
        with pytest.raises(TypeError):
            m(0.5, bad_n)
    with pytest.raises(TypeError):
        m(c)                      # n missing
    with pytest.raises(TypeError):
        m(c, 10, 3)               # out is keyword-only
    with pytest.raises(TypeError):
        m(c, 10, bogus=1)
    with pytest.raises(TypeError):
        glint.metrics(3, 10)
    with pytest.raises(TypeError):
        glint.metrics(None, 10)
    with pytest.raises(TypeError):
        glint.metrics("schlick", "ten")
    with pytest.raises(TypeError):
        glint.model(3)
    with pytest.raises(TypeError):
        glint.model(None)
    with pytest.raises(TypeError):
        glint.error_table([3], ns=[1])
    with pytest.raises((TypeError, ValueError)):
        glint.error_table(["schlick"], ns=["a"])
    with pytest.raises((TypeError, ValueError)):
        glint.error_table(["schlick"], threads=-1)
    with pytest.raises(TypeError):
        glint.fit(3, 10)
    with pytest.raises(TypeError):
        glint.fit("schlick-mod-k", 10, metric=3)
    with pytest.raises(TypeError):
        glint.q16(None, 10, 5)
    with pytest.raises(TypeError):
        glint.q16("schlick", 10, 5, divider=3)
    with pytest.raises(TypeError):
        glint.q16("schlick", "10", 5)
    with pytest.raises(TypeError):
        glint.models(True)        # families is keyword-only


def test_fit_errors():
    with pytest.raises((glint.Error, ValueError)):
        glint.fit("schlick", 10)          # nothing to fit
    with pytest.raises(ValueError):
        glint.fit("schlick-mod-k", 10, metric="bogus")


def test_errors_do_not_poison_later_calls():
    for _ in range(3):
        with pytest.raises(glint.FormulaError):
            glint.model("c / (")
        with pytest.raises(TypeError):
            glint.model("schlick")(None, 10)
    assert glint.model("schlick")(1.0, 10) == 1.0


def _overcommit_heuristic():
    try:
        with open("/proc/sys/vm/overcommit_memory") as f:
            return f.read().strip() in ("0", "2")
    except OSError:
        return False


@pytest.mark.skipif(not _overcommit_heuristic(),
                    reason="a 16 TiB allocation must fail at once (overcommit 0 or 2)")
def test_out_of_memory():
    """A result too large to allocate: MemoryError, not a crash."""
    m = glint.model("schlick")
    huge = np.broadcast_to(np.float32(0.5), (1 << 42,))
    with pytest.raises(MemoryError):
        m(huge, 10)
    with pytest.raises(MemoryError):
        m(np.broadcast_to(np.float16(0.5), (1 << 42,)), 10)   # converted to float32
    assert m(np.float32([0.5]), 10)[0] == m(np.float32([0.5]), 10)[0]
