"""glint from Python: the specular lobe cos^n of the Blinn/Phong model and its
cheap approximations, on NumPy arrays, with glint's C library underneath.

    >>> import numpy as np, glint
    >>> m = glint.model("schlick-mod")
    >>> c = np.linspace(0, 1, 5, dtype=np.float32)
    >>> m(c, 50)                       # float32: the batch form, at the best SIMD level
    >>> glint.metrics(m, 50)["max_abs"]
    >>> glint.fit("schlick-mod-k", 100).params   # the seed paper's k, refitted

Every model glint knows (glint.models()), scaled:NAME, or any formula in c and
n ("c / (k n (1 - c^2) + n - n c + c) ; k = 0.5"). The interface, with its
types, is in __init__.pyi; docs/PYTHON.md describes it.
"""
from dataclasses import dataclass, field

import numpy as np

from ._glint import (METRICS, SIMD, DomainError, Error, FileError, FormulaError, HAS_RENDER,
                     InvalidError, Model, NotFiniteError, UnknownModelError, UnsupportedError,
                     __version__, _fit, _q16, _sweep, metrics, model, models)

try:
    from ._glint import _render
except ImportError:  # a build without the render layer
    _render = None

__all__ = ["METRICS", "SIMD", "Error", "FormulaError", "UnknownModelError", "DomainError",
           "InvalidError", "NotFiniteError", "UnsupportedError", "FileError", "Model", "models",
           "model", "metrics", "error_table", "FitResult", "fit", "q16", "render"]


def error_table(models, ns=None, *, threads=0):
    """The metrics of each model at each n, as `glint error` computes them: a
    structured array with one row per (model, n), model-major, and the fields
    model (str), n and the eight metrics (float64). ns=None: glint's default
    exponents, 1 2 5 10 20 50 100 200 500 1000. threads=0: one per core."""
    resolved = [m if isinstance(m, Model) else model(m) for m in models]
    if not isinstance(threads, int) or isinstance(threads, bool) or threads < 0:
        raise ValueError(f"glint: threads must be a whole number >= 0, not {threads!r}")
    exponents, values = _sweep(resolved, ns, threads)
    width = max([len(m.name) for m in resolved] + [1])
    dtype = [("model", f"U{width}"), ("n", "f8")] + [(k, "f8") for k in METRICS]
    table = np.zeros(values.shape[0] * values.shape[1], dtype=dtype)
    table["model"] = np.repeat([m.name for m in resolved], len(exponents))
    table["n"] = np.tile(exponents, len(resolved))
    for k, name in enumerate(METRICS):
        table[name] = values[:, :, k].ravel()
    return table


@dataclass(frozen=True)
class FitResult:
    """What glint.fit found: the parameters that minimise the metric at n."""
    model: Model
    n: float
    metric: str
    params: dict
    value: float
    published_params: dict
    published_value: float
    metrics: dict = field(repr=False)
    at_bound: bool
    flat: bool

    def fitted(self):
        """The model with the fitted parameters."""
        return self.model.with_params(**self.params)


def fit(m, n, metric="max_abs", params=None):
    """Fits m's parameters (those named in params, else all) at exponent n to
    minimise the metric, as `glint fit` does. One parameter: a bracketing walk
    and golden section search; several: NLopt's Subplex."""
    resolved = m if isinstance(m, Model) else model(m)
    if not isinstance(metric, str):
        raise TypeError(f"glint: metric is a name (one of {', '.join(METRICS)}), not {metric!r}")
    got = _fit(resolved, n, metric, params)
    return FitResult(model=resolved, n=float(n), metric=metric, **got)


def q16(m, n, c=None, *, divider="q16"):
    """The integer form of a model in Q0.16 (65536 is 1.0; glint/fixed.h): m a
    model with one (schlick, schlick-mod, schlick2, lyon, pow-trunc) or
    'lut256' / 'lut256:W'; n a whole number in [1, 4096]; divider 'q16' (one
    division) or 'q16-newton'. c None: every input 0..65536 (uint32 array of
    65537); an int: an int; an integer array: a uint32 array of its shape.
    c < 0 gives 0, c > 65536 counts as 65536."""
    if not isinstance(divider, str):
        raise TypeError(f"glint: divider is 'q16' or 'q16-newton', not {divider!r}")
    return _q16(m, n, c, divider)


def render(scene, m, n, size=(640, 480), *, samples=1):
    """glint render's picture of a scene (teapot, sphere, chart, ...) or a mesh
    file, its highlight the model at n: an H x W x 3 uint8 array (sRGB), the
    same pixels as `glint render SCENE -m M -n N --size WxH --ssaa S`."""
    if _render is None:
        e = UnsupportedError("glint: this module was built without the render layer "
                             "(a glint build without its tools)")
        e.code = "unsupported"
        raise e
    try:
        width, height = size
    except (TypeError, ValueError):
        raise TypeError(f"glint: size is (width, height), not {size!r}") from None
    return _render(scene, m, n, int(width), int(height), int(samples))
