"""glint.render against `glint render` (the PNG read back), where the module
was built with the render layer; skipped where it raises UnsupportedError."""
import numpy as np
import pytest

import glint
import glint_ref as ref


def _render_or_skip(*args, **kw):
    try:
        return glint.render(*args, **kw)
    except glint.UnsupportedError as e:
        pytest.skip(f"this build has no renderer: {e}")


def _read_png(path):
    image = pytest.importorskip("matplotlib.image")
    a = image.imread(str(path))        # float32 in [0, 1] for an 8-bit PNG
    return np.rint(a[..., :3] * 255).astype(np.uint8)


@pytest.mark.skipif(not ref.have_binary(), reason="no glint binary")
@pytest.mark.parametrize("scene,model,n", [("sphere", "schlick-mod", 50),
                                           ("teapot", "phong", 20)])
def test_render_vs_cli(tmp_path, scene, model, n):
    got = _render_or_skip(scene, model, n, size=(64, 48), samples=2)
    assert isinstance(got, np.ndarray)
    assert got.shape == (48, 64, 3) and got.dtype == np.uint8
    out = tmp_path / "r.png"
    ref.cli("render", scene, "-m", model, "-n", n, "--size", "64x48",
            "--ssaa", 2, "-o", out)   # samples=2: 2 x 2 a pixel
    np.testing.assert_array_equal(got, _read_png(out))
    assert got.max() > got.min()       # not a blank picture
    # the defaults are glint render's: one sample a pixel
    ref.cli("render", scene, "-m", model, "-n", n, "--size", "64x48", "-o", out)
    np.testing.assert_array_equal(_render_or_skip(scene, model, n, size=(64, 48)),
                                  _read_png(out))


def test_render_refusals():
    _render_or_skip("sphere", "schlick", 10, size=(8, 8))
    with pytest.raises(glint.DomainError):
        glint.render("sphere", "schlick", -1, size=(8, 8))
    with pytest.raises((ValueError, glint.Error)):
        glint.render("sphere", "schlick", 10, size=(0, 8))
    with pytest.raises(TypeError):
        glint.render("sphere", "schlick", 10, size=8)
    with pytest.raises((glint.FileError, glint.UnknownModelError)):
        glint.render("/nonexistent/mesh.obj", "schlick", 10, size=(8, 8))
