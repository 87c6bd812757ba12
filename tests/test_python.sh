#!/usr/bin/env bash
# The Python module as a user installs it (python/README.md): a virtual
# environment with the system's NumPy, setuptools and pytest, the module
# built from the source tree by pip without build isolation or an index,
# then its pytest suite (python/tests) against this build's glint.
#   test_python.sh SOURCE_DIR BUILD_DIR GLINT_BINARY
set -euo pipefail
src=$1 build=$2 glint=$3
venv=$build/pyvenv
python=${GLINT_PYTHON:-/usr/bin/python3}
if [ ! -x "$venv/bin/python" ]; then
    "$python" -m venv --system-site-packages "$venv"
fi
# a fresh copy of the module each time: the C library may have changed
GLINT_BUILD_DIR=$build "$venv/bin/pip" install --quiet --no-build-isolation --no-index \
    --force-reinstall --no-deps "$src/python"
"$venv/bin/python" -c "import glint" || { echo "FAIL: import glint in $venv"; exit 1; }
cd "$build"   # not the source tree, so that the installed glint is the one imported
GLINT_BINARY=$glint exec "$venv/bin/python" -m pytest -q -p no:cacheprovider "$src/python/tests"
