"""glint from Python: the specular lobe cos^n and its cheap approximations,
on NumPy arrays (the C library's public API underneath)."""
from typing import Mapping, Sequence, overload

import numpy as np
import numpy.typing as npt

__version__: str
#: The eight metrics, in docs/METRICS.md's order (glint error's columns).
METRICS: tuple[str, ...]
#: The SIMD level the float32 batch form runs at on this CPU ("avx2", ...).
SIMD: str

class Error(Exception):
    """A failure glint reports; str() is glint's message."""
    #: glint's result name: "domain error", "syntax error", ...
    code: str

class FormulaError(Error, ValueError):
    """A formula or model spec that does not parse. str() has glint's message,
    the spec and a caret under the place it names."""
    spec: str
    #: 0-based offset into spec of the place the message names
    position: int

class UnknownModelError(Error, LookupError): ...
class DomainError(Error, ValueError): ...
class InvalidError(Error, ValueError): ...
class NotFiniteError(Error, ArithmeticError): ...
class UnsupportedError(Error, NotImplementedError): ...
class FileError(Error, OSError): ...

class Model:
    """A lobe f(c; n). Immutable; safe to share between threads."""
    name: str
    #: as printed
    formula: str
    #: as computed (without cancellation)
    stable: str
    citation: str
    #: "reference", "kernel", "formula", "family" (rows of the table), "user" or "scaled"
    kind: str
    #: each parameter's value, or its definition in n as text
    params: dict[str, float | str]
    #: operations per evaluation: mul, add, div, transcendental
    ops: dict[str, int]
    #: the stated bound (ULP) of the f32 forms against the f64 form; None where none is stated
    ulp_bound: float | None
    #: the fast form's stated bound; None where the model has no fast form
    fast_ulp_bound: float | None

    @overload
    def __call__(self, c: float, n: float, *, fast: bool = ...) -> float: ...
    @overload
    def __call__(self, c: npt.ArrayLike, n: float, *, out: np.ndarray | None = ...,
                 fast: bool = ...) -> np.ndarray: ...
    def with_params(self, **params: float) -> "Model": ...

def models(*, families: bool = True) -> list[Model]: ...
def model(spec: str | Model, **params: float) -> Model: ...
def metrics(m: Model | str, n: float) -> dict[str, float]: ...
def error_table(models: Sequence[Model | str], ns: Sequence[float] | None = None, *,
                threads: int = 0) -> np.ndarray: ...

class FitResult:
    model: Model
    n: float
    metric: str
    params: dict[str, float]
    value: float
    published_params: dict[str, float]
    published_value: float
    metrics: dict[str, float]
    at_bound: bool
    flat: bool
    def fitted(self) -> Model: ...

def fit(m: Model | str, n: float, metric: str = "max_abs",
        params: Sequence[str] | None = None) -> FitResult: ...

@overload
def q16(m: Model | str, n: int, c: int, *, divider: str = ...) -> int: ...
@overload
def q16(m: Model | str, n: int, c: npt.ArrayLike | None = ..., *,
        divider: str = ...) -> np.ndarray: ...

def render(scene: str, m: Model | str, n: float, size: tuple[int, int] = (640, 480), *,
           samples: int = 1) -> np.ndarray: ...
