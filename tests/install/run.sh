#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds tests/install/consumer.c
# against the installed copy: with pkg-config (shared and static) and with
# CMake's find_package (both targets), and runs each; with the tools, the
# installed glint and its man page too.
#   run.sh BUILD_DIR THIS_DIR [TOOLS]   TOOLS: ON (default) or OFF (the library alone)
set -eu
build=$1
here=$2
tools=${3:-ON}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
pcdir=$(dirname "$(find "$prefix" -name glint.pc -print -quit)")
libdir=$(dirname "$pcdir")
[ -f "$pcdir/glint.pc" ] || { echo "FAIL: glint.pc not installed"; exit 1; }
# The public headers: every one of the source tree's, and glint.h names
# each of them (its list of what is public and stable); and the licence.
# render.h is the exception: its call is the tools' render layer's
# (libglint_render_image.a, for the Python module), not libglint's, so it
# is not installed.
headers=$(cd "$here/../../include/glint" && ls -- *.h | grep -vx render.h) # version.h comes from version.h.in
for f in $headers version.h; do
    [ -f "$prefix/include/glint/$f" ] || { echo "FAIL: include/glint/$f not installed"; exit 1; }
done
[ ! -e "$prefix/include/glint/render.h" ] ||
    { echo "FAIL: include/glint/render.h installed: its call is not in libglint"; exit 1; }
for f in "$prefix"/include/glint/*.h; do
    grep -q "^ \*   glint/$(basename "$f") " "$prefix/include/glint/glint.h" ||
        { echo "FAIL: glint.h does not list glint/$(basename "$f") as public"; exit 1; }
done
grep -q '^MIT License' "$prefix/share/doc/glint/LICENSE" || { echo "FAIL: share/doc/glint/LICENSE"; exit 1; }
# The library alone installs no program; with the tools, glint and glint.1.
if [ "$tools" = ON ]; then
    [ -f "$prefix/bin/glint" ] || { echo "FAIL: bin/glint not installed"; exit 1; }
    # the man page, when the build made one (GLINT_MAN)
    if [ -f "$build/glint.1" ]; then
        cmp -s "$build/glint.1" "$prefix/share/man/man1/glint.1" ||
            { echo "FAIL: share/man/man1/glint.1 not installed"; exit 1; }
    fi
else
    [ ! -e "$prefix/bin" ] || { echo "FAIL: the library alone installed $(ls "$prefix/bin")"; exit 1; }
    [ ! -e "$prefix/share/man" ] || { echo "FAIL: the library alone installed a man page"; exit 1; }
fi

# the soname: major.minor while the major version is 0 (glint.h)
version=$(sed -n 's/^#define GLINT_VERSION_STRING "\(.*\)"$/\1/p' "$prefix/include/glint/version.h")
soname=libglint.so.${version%%.*}
[ "${version%%.*}" = 0 ] && soname=libglint.so.$(cut -d. -f1-2 <<<"$version")
readelf -d "$libdir/libglint.so" | grep -q "Library soname: \[$soname\]" ||
    { echo "FAIL: libglint.so's soname is not $soname (version '$version')"; exit 1; }

cc=${CC:-cc}
# The library alone may be built where pkg-config is not installed: then
# only the find_package consumer below is built, and this says so.
if command -v pkg-config >/dev/null; then
    export PKG_CONFIG_PATH="$pcdir"
    [ "$(pkg-config --variable=license_file glint)" -ef "$prefix/share/doc/glint/LICENSE" ] ||
        { echo "FAIL: glint.pc's license_file"; exit 1; }
    grep -qx 'License: MIT' "$pcdir/glint.pc" || { echo "FAIL: glint.pc has no License field"; exit 1; }
    # (-lm: the consumer's own acos, exp and log)
    # shellcheck disable=SC2046
    $cc -std=c11 -Wall -Werror -o "$work/pc_shared" "$here/consumer.c" $(pkg-config --cflags --libs glint) -lm
    LD_LIBRARY_PATH="$libdir" "$work/pc_shared"
    LD_LIBRARY_PATH="$libdir" ldd "$work/pc_shared" | grep -q "$libdir/libglint.so" ||
        { echo "FAIL: not linked to the installed libglint.so"; exit 1; }
    # shellcheck disable=SC2046
    $cc -std=c11 -Wall -Werror -o "$work/pc_static" "$here/consumer.c" $(pkg-config --cflags glint) \
        "$libdir/libglint.a" $(pkg-config --static --libs-only-l glint | sed 's/-lglint//')
    "$work/pc_static"
    how="pkg-config and find_package consumers"
else
    echo "install: no pkg-config on this machine: the pkg-config consumer is not built"
    how="find_package consumers (no pkg-config here)"
fi

cmake -S "$here" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/cmake" >"$work/build.log"
LD_LIBRARY_PATH="$libdir" "$work/cmake/consumer_shared"
"$work/cmake/consumer_static"

# The names 0.2 renamed: a program that calls them fails to build where
# deprecation is an error, warns for each (naming the new name) otherwise,
# and links and runs against the installed library (LC_ALL=C: plain quotes).
dep=(-std=c11 -Wall -I"$prefix/include" "$here/deprecated.c")
if $cc "${dep[@]}" -Werror=deprecated-declarations -c -o "$work/deprecated.o" 2>"$work/werror.log"; then
    echo "FAIL: the 0.1 names compiled with -Werror=deprecated-declarations"; exit 1
fi
LC_ALL=C $cc "${dep[@]}" -o "$work/deprecated" -L"$libdir" -lglint 2>"$work/deprecated.log" ||
    { cat "$work/deprecated.log"; echo "FAIL: the 0.1 names did not build"; exit 1; }
for pair in glint_q16_prepare:glint_q16_lobe_prepare glint_lobe_q16:glint_q16_lobe_eval \
    glint_lobe_q16_batch:glint_q16_lobe_batch glint_q16_formula:glint_q16_lobe_formula \
    glint_fixed_divider_format:glint_fixed_divider_name \
    glint_fixed_format_parse:glint_fixed_divider_parse; do
    grep -q "'${pair%%:*}' is deprecated: use ${pair#*:}" "$work/deprecated.log" ||
        { echo "FAIL: no deprecation warning for ${pair%%:*}"; exit 1; }
done
LD_LIBRARY_PATH="$libdir" "$work/deprecated"

if [ "$tools" = ON ]; then
    "$prefix/bin/glint" eval -m schlick-mod -n 10 --cos 0.9 | grep -qx 0.315789474 ||
        { echo "FAIL: installed glint"; exit 1; }
    # the explorer's page is built into glint: the installed one writes the
    # same files as the build's (or, built without it, fails as it does)
    if "$build/glint" explore -o "$work/explorer-build" >/dev/null 2>&1; then
        (cd "$work" && "$prefix/bin/glint" explore -o explorer-installed) >/dev/null ||
            { echo "FAIL: the installed glint explore"; exit 1; }
        diff -r "$work/explorer-build" "$work/explorer-installed" >/dev/null ||
            { echo "FAIL: the installed glint explore wrote another page"; exit 1; }
    elif "$prefix/bin/glint" explore -o "$work/explorer-installed" >/dev/null 2>&1; then
        echo "FAIL: the installed glint explore succeeded where the build's failed"; exit 1
    fi
fi
echo "install: $how built and ran"
