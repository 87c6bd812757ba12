#!/usr/bin/env bash
# Nothing under src/ uses cli/: no source includes a header of cli/, and no
# library built from src/ needs a cli_ symbol (nm lists none undefined).
# And the glint binary does not load OSMesa (and libLLVM with it) at
# start-up: the OpenGL peer opens it when it draws.
#   test_layering.sh SOURCE_DIR GLINT LIBRARY.a...
set -u
src=$1/src
glint=$2
shift 2
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

needed=$(readelf -d "$glint" 2>/dev/null | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
[ -n "$needed" ] || fail "readelf lists no NEEDED libraries of $glint"
heavy=$(grep -iE '^lib(OSMesa|LLVM)' <<<"$needed")
[ -z "$heavy" ] || fail "$glint loads at start-up: $(tr '\n' ' ' <<<"$heavy")"

# #include "../../cli/x.h", "cli/x.h", or a cli header by its own name
hits=$(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^">]*/)?(cli/[^">]*|cli\.h|render_cli\.h)[">]' "$src")
[ -z "$hits" ] || fail "sources under src/ include cli/ headers:
$hits"

[ $# -gt 0 ] || fail "no libraries given"
for lib in "$@"; do
    [ -s "$lib" ] || { fail "no library $lib"; continue; }
    syms=$(nm --undefined-only "$lib" 2>/dev/null | awk '{ print $NF }' | grep -E '^cli_' | sort -u)
    [ -z "$syms" ] || fail "$(basename "$lib") needs cli/'s $(tr '\n' ' ' <<<"$syms")"
    nm --defined-only "$lib" >/dev/null 2>&1 || fail "nm cannot read $lib"
done

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "layering: $# libraries, no cli/ below cli/"
