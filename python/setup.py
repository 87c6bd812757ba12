"""Builds glint's Python module over the C library of a glint build.

    cmake -S . -B build && cmake --build build      # the library (and glint)
    python3 -m venv --system-site-packages .venv   # Debian's NumPy, setuptools
    .venv/bin/pip install --no-build-isolation --no-index ./python

The build folder is ../build beside this file, or GLINT_BUILD_DIR; its
python/glint-build.json (written by CMake) names the headers, the static
library and what it links. No package index is needed: setuptools and
NumPy are the system's (python3-setuptools, python3-numpy).
"""
import json
import os

import numpy
from setuptools import Extension, setup

here = os.path.dirname(os.path.abspath(__file__))
build_dir = os.path.abspath(os.environ.get("GLINT_BUILD_DIR", os.path.join(here, "..", "build")))
described = os.path.join(build_dir, "python", "glint-build.json")
if not os.path.exists(described):
    raise SystemExit(
        f"glint: no {described}: build the library first "
        f"(cmake -S . -B build && cmake --build build), or set GLINT_BUILD_DIR to the build folder")
with open(described, encoding="utf-8") as f:
    build = json.load(f)
for archive in build["archives"]:
    if not os.path.exists(archive):
        raise SystemExit(f"glint: {archive} is missing: run cmake --build {build_dir} first")

setup(
    name="glint",
    version=build["version"],
    description="The specular lobe cos^n and its cheap approximations, on NumPy arrays",
    packages=["glint"],
    package_data={"glint": ["__init__.pyi", "py.typed"]},
    ext_modules=[
        Extension(
            "glint._glint",
            sources=[os.path.join("src", "glintmodule.c")],
            include_dirs=build["include"] + [numpy.get_include()],
            extra_objects=build["archives"],
            libraries=build["libraries"],
            define_macros=[("GLINT_PY_RENDER", "1")] if build["render"] else [],
            extra_compile_args=["-std=c11", "-Wall", "-Wextra", "-fno-fast-math", "-ffp-contract=off"],
        )
    ],
    python_requires=">=3.9",
)
