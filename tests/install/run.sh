#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds tests/install/consumer.c
# against the installed copy: with pkg-config (shared and static) and with
# CMake's find_package (both targets), and runs each, and the installed glint.
#   run.sh BUILD_DIR THIS_DIR
set -eu
build=$1
here=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
pcdir=$(dirname "$(find "$prefix" -name glint.pc -print -quit)")
libdir=$(dirname "$pcdir")
[ -f "$pcdir/glint.pc" ] || { echo "FAIL: glint.pc not installed"; exit 1; }
for f in include/glint/glint.h include/glint/lobe.h include/glint/result.h include/glint/version.h bin/glint; do
    [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done

export PKG_CONFIG_PATH="$pcdir"
cc=${CC:-cc}
# shellcheck disable=SC2046
$cc -std=c11 -Wall -Werror -o "$work/pc_shared" "$here/consumer.c" $(pkg-config --cflags --libs glint)
LD_LIBRARY_PATH="$libdir" "$work/pc_shared"
LD_LIBRARY_PATH="$libdir" ldd "$work/pc_shared" | grep -q "$libdir/libglint.so" || { echo "FAIL: not linked to the installed libglint.so"; exit 1; }
# shellcheck disable=SC2046
$cc -std=c11 -Wall -Werror -o "$work/pc_static" "$here/consumer.c" $(pkg-config --cflags glint) \
    "$libdir/libglint.a" $(pkg-config --static --libs-only-l glint | sed 's/-lglint//')
"$work/pc_static"

cmake -S "$here" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/cmake" >"$work/build.log"
LD_LIBRARY_PATH="$libdir" "$work/cmake/consumer_shared"
"$work/cmake/consumer_static"

"$prefix/bin/glint" eval -m schlick-mod -n 10 --cos 0.9 | grep -qx 0.315789474 ||
    { echo "FAIL: installed glint"; exit 1; }
echo "install: pkg-config and find_package consumers built and ran"
