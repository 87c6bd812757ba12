#!/usr/bin/env bash
# Nothing under src/ uses cli/: no source includes a header of cli/, and no
# library built from src/ needs a cli_ symbol (nm lists none undefined).
# The includes between the folders of src/ are the arrows that
# docs/ARCHITECTURE.md's layer table states, both ways: none unstated, and
# none stated that no include makes.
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

# ---- the layer table's arrows ----
doc=${src%/src}/docs/ARCHITECTURE.md
# "layer: used used ..." for each row of a folder under src/
stated=$(awk -F' [|] ' '/^## Layers/ { on = 1 } on && /^## / && !/^## Layers/ { on = 0 }
    on && /^[|] / && $2 ~ /^src\// {
        name = substr($1, 3); uses = $4; sub(/ [|]$/, "", uses); gsub(/,/, "", uses)
        if (uses == "—") uses = ""
        print name ":" uses }' "$doc")
[ -n "$stated" ] || fail "$doc: no layer table with folders under src/ found"
# the header files of each folder, by name (some are included by name alone,
# through the build's include folders)
declare -A owner
for f in "$src"/*/*.h "$src"/*/*.inc; do owner[$(basename "$f")]=$(basename "$(dirname "$f")"); done
# the public headers count as the layer that implements them (render.h:
# render's glint_render_image)
public_layer() {
    case $1 in
    result | version | glint | export) echo common ;;
    formula) echo formula ;;
    lobe | fixed) echo lobe ;;
    analysis) echo analysis ;;
    render) echo render ;;
    *) echo "public:$1" ;;
    esac
}
actual=$(for f in "$src"/*/*.c "$src"/*/*.h "$src"/*/*.inc; do
    layer=$(basename "$(dirname "$f")")
    grep -ho '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"][^">]*[">]' "$f" |
        sed 's/.*include[[:space:]]*[<"]//; s/[">]$//' | while read -r inc; do
        case $inc in
        ../*/*) used=${inc#../}; used=${used%%/*} ;;
        glint/*) h=${inc#glint/}; used=$(public_layer "${h%.h}") ;;
        */*) continue ;;
        *) used=${owner[$inc]:-}; [ -n "$used" ] || continue ;;
        esac
        [ "$used" != "$layer" ] && echo "$layer $used ${f#"$src"/}"
    done
done | sort -u)
arrows=$(cut -d' ' -f1,2 <<<"$actual" | sort -u)
while read -r layer used; do
    row=$(grep "^$layer:" <<<"$stated")
    files=$(awk -v l="$layer" -v u="$used" '$1 == l && $2 == u { print $3 }' <<<"$actual" | head -3 | tr '\n' ' ')
    if [ -z "$row" ]; then
        fail "src/$layer/ has no row in the layer table of docs/ARCHITECTURE.md"
    elif ! grep -qw -- "$used" <<<"${row#*:}"; then
        fail "src/$layer/ includes $used's headers (${files% }), which its row in docs/ARCHITECTURE.md does not state"
    fi
done <<<"$arrows"
while IFS=: read -r layer uses; do
    for used in $uses; do
        grep -qx "$layer $used" <<<"$arrows" ||
            fail "docs/ARCHITECTURE.md states that $layer uses $used, and no file of src/$layer/ includes $used's headers"
    done
done <<<"$stated"

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "layering: $# libraries, no cli/ below cli/; $(wc -l <<<"$arrows") arrows between the folders of src/, each stated in docs/ARCHITECTURE.md"
