#!/usr/bin/env bash
# Builds tests/subproject, a parent project that adds glint's source tree
# with add_subdirectory (and configures it once more with FetchContent), and checks what glint did to it: the parent's build
# type untouched, the library only (no tools, no tests), glint's flags
# (-ffp-contract=off, the warnings, -Werror) on glint's own sources and on
# none of the parent's, glint's files installed in glint's own folders, and
# the parent's program linked to glint and run.
#   run.sh GLINT_SOURCE_DIR
set -eu
src=$1
here="$src/tests/subproject"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# GLINT_WERROR=ON: were glint's flags to leak, parent.c would not compile.
# PkgConfig hidden: the library alone needs none of the tools' packages.
cmake -S "$here" -B "$work/b" -DGLINT_SOURCE_DIR="$src" -DGLINT_WERROR=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; echo "FAIL: configure"; exit 1; }
cmake --build "$work/b" -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; echo "FAIL: build"; exit 1; }

fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
grep -q '^CMAKE_BUILD_TYPE:[A-Z]*=$' "$work/b/CMakeCache.txt" ||
    fail "the cache's build type: $(grep '^CMAKE_BUILD_TYPE' "$work/b/CMakeCache.txt")"
grep -qx 'GLINT_TOOLS:BOOL=OFF' "$work/b/CMakeCache.txt" || fail "GLINT_TOOLS is not OFF by default"
grep -qx 'GLINT_TESTS:BOOL=OFF' "$work/b/CMakeCache.txt" || fail "GLINT_TESTS is not OFF by default"
[ ! -e "$work/b/glint/glint" ] || fail "the glint command was built"

# One compile command per source: glint's carry its flags, the parent's not.
cmds="$work/b/compile_commands.json"
grep '"command":' "$cmds" >"$work/commands"
[ "$(grep -vc 'parent\.c' "$work/commands")" -ge 10 ] || fail "only $(grep -vc 'parent\.c' "$work/commands") compile commands for glint"
parent=$(grep -c 'parent\.c' "$work/commands" || true)
[ "$parent" -eq 2 ] || fail "$parent compile commands for parent.c, want 2"
for flag in -ffp-contract=off -Wconversion -Werror -Wall; do
    if grep 'parent\.c' "$work/commands" | grep -q -- " $flag "; then fail "parent.c is compiled with $flag"; fi
    n=$(grep -v 'parent\.c' "$work/commands" | grep -c -- " $flag " || true)
    total=$(grep -vc 'parent\.c' "$work/commands")
    [ "$n" -eq "$total" ] || fail "$flag on $n of glint's $total sources"
done

# Installed with the parent: glint's files in glint's folders, none in the parent's.
cmake --install "$work/b" --prefix "$work/p" >"$work/install.log" || fail "install"
[ -f "$work/p/share/doc/glint/LICENSE" ] || fail "glint's LICENSE is not in share/doc/glint"
[ ! -e "$work/p/share/doc/glint_parent" ] || fail "glint installed into the parent's doc folder"
[ -f "$work/p/include/glint/glint.h" ] || fail "glint's headers were not installed"

"$work/b/parent" || fail "the parent's program (shared glint)"
"$work/b/parent_static" || fail "the parent's program (static glint)"

# The same through FetchContent: configured only (the compile commands are
# written then), the same checks of the cache and the flags.
cmake -S "$here" -B "$work/f" -DGLINT_SOURCE_DIR="$src" -DGLINT_WERROR=ON -DGLINT_PARENT_FETCHCONTENT=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    >"$work/configure-f.log" 2>&1 || { cat "$work/configure-f.log"; fail "configure with FetchContent"; }
grep -q '^CMAKE_BUILD_TYPE:[A-Z]*=$' "$work/f/CMakeCache.txt" || fail "FetchContent: the cache's build type"
grep -qx 'GLINT_TOOLS:BOOL=OFF' "$work/f/CMakeCache.txt" || fail "FetchContent: GLINT_TOOLS is not OFF"
grep '"command":' "$work/f/compile_commands.json" >"$work/commands-f"
[ "$(grep -vc 'parent\.c' "$work/commands-f")" -ge 10 ] || fail "FetchContent: too few compile commands for glint"
if grep 'parent\.c' "$work/commands-f" | grep -qE -- ' -(ffp-contract=off|Wconversion|Werror|Wall) '; then
    fail "FetchContent: parent.c gets glint's flags"
fi
[ "$(grep -v 'parent\.c' "$work/commands-f" | grep -c -- ' -Wconversion ')" -eq \
    "$(grep -vc 'parent\.c' "$work/commands-f")" ] || fail "FetchContent: glint's sources lack its flags"

[ "$fails" -eq 0 ] || exit 1
echo "subproject: library only, build type untouched, glint's flags on glint's sources alone"
echo "subproject: the same through FetchContent"
