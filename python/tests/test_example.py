"""examples/lobes.py runs and writes a PNG."""
import os
import struct
import subprocess
import sys
import zlib

import pytest

pytest.importorskip("matplotlib")

EXAMPLE = os.path.join(os.path.dirname(__file__), os.pardir, "examples", "lobes.py")


def _png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "no PNG signature"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13
    width, height = struct.unpack(">II", data[16:24])
    crc = struct.unpack(">I", data[29:33])[0]
    assert crc == zlib.crc32(data[12:29]) & 0xFFFFFFFF
    assert data.endswith(b"IEND\xaeB`\x82")
    return width, height


@pytest.mark.parametrize("args,name", [([], "lobes.png"), (["--n", "50"], "n50.png")])
def test_example_writes_png(tmp_path, args, name):
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    cmd = [sys.executable, os.path.abspath(EXAMPLE), *args]
    if name != "lobes.png":
        cmd.append(str(tmp_path / name))
    p = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    out = tmp_path / name
    assert out.exists()
    data = out.read_bytes()
    width, height = _png_size(data)
    assert 300 <= width <= 4000 and 200 <= height <= 4000
    assert 10_000 < len(data) < 5_000_000


def test_example_bad_n(tmp_path):
    p = subprocess.run([sys.executable, os.path.abspath(EXAMPLE), "--n", "-1",
                        str(tmp_path / "x.png")], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120,
                       env=dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl")))
    assert p.returncode != 0
    assert "DomainError" in p.stderr
