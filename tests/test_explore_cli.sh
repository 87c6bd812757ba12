#!/usr/bin/env bash
# glint explore as a user runs it: the page's files written byte for byte
# as they are in the source tree (and the module as the build linked it),
# nothing else, nothing left behind by a failure; wrong use refused; and a
# glint built without the page says why and writes nothing.
#   test_explore_cli.sh GLINT GLINT_WITHOUT_PAGE SOURCE_DIR BUILT WASM_JS PAGE_FILES
# BUILT: ON when this build has the page; WASM_JS: the module the build
# made; PAGE_FILES: the page's files, comma-separated, from SOURCE_DIR.
set -u
glint=$1
nopage=$2
src=$3
built=$4
wasm=$5
IFS=, read -r -a page_files <<<"$6"
. "$(dirname "$0")/lib.sh"

mkdir -p "$tmp/w"
# nothing beside the folders a check expects
left_beside() { ls -A "$tmp/w" | grep -vxE "${1:-}" ; }

# ---- wrong use: exit 2, nothing written, with or without the page ----
for g in "$glint" "$nopage"; do
    for args in "--bogus" "-o" "extra" "-o '' " "--state"; do
        eval "set -- $args"
        (cd "$tmp/w" && "$g" explore "$@" >"$tmp/stdout" 2>"$tmp/stderr")
        rc=$?
        [ "$rc" -eq 2 ] || fail "explore $args: exit $rc, want 2 ($(cat "$tmp/stderr"))"
        [ -s "$tmp/stdout" ] && fail "explore $args printed on stdout"
        grep -q "Try 'glint explore --help'" "$tmp/stderr" || fail "explore $args: $(cat "$tmp/stderr")"
    done
    [ -z "$(ls -A "$tmp/w")" ] || fail "a refused explore wrote: $(ls -A "$tmp/w")"
done
"$glint" explore --help >"$tmp/stdout" 2>&1 || fail "explore --help: exit $?"
grep -q '^usage: glint explore \[-o DIR\]' "$tmp/stdout" || fail "explore --help: $(head -1 "$tmp/stdout")"
"$glint" help | grep -qE '^  explore +the explorer' || fail "glint help does not list explore"

# ---- a glint built without the page: exit 1, why, nothing written ----
(cd "$tmp/w" && "$nopage" explore >"$tmp/stdout" 2>"$tmp/stderr")
rc=$?
[ "$rc" -eq 1 ] || fail "explore without the page: exit $rc, want 1"
grep -q '^glint explore: this glint was built with GLINT_EXPLORER=OFF, without the explorer.s page: configure with -DGLINT_EXPLORER=ON (emscripten is needed: scripts/deps.sh installs it)' "$tmp/stderr" ||
    fail "explore without the page: $(cat "$tmp/stderr")"
[ -s "$tmp/stdout" ] && fail "explore without the page printed on stdout"
"$nopage" explore -o "$tmp/w/np" >/dev/null 2>&1
[ -z "$(ls -A "$tmp/w")" ] || fail "explore without the page wrote: $(ls -A "$tmp/w")"

if [ "$built" != ON ]; then
    # this build has no page: the command says why, as above
    run explore -o "$tmp/w/x"
    [ "$rc" -eq 1 ] || fail "explore in a build without the page: exit $rc"
    grep -q "without" <<<"$err" || fail "explore in a build without the page: $err"
    [ -z "$(ls -A "$tmp/w")" ] || fail "explore in a build without the page wrote files"
    finish "explore cli (this build has no page)"
fi

# ---- the page ----
dir="$tmp/w/page"
expect_out "$dir/index.html" explore -o "$dir/"
# exactly the page's files and the module, byte for byte
want=$(for f in "${page_files[@]}"; do echo "${f#explorer/}"; done; echo glint-wasm.js)
got=$(cd "$dir" && find . -type f | sed 's|^\./||')
[ "$(sort <<<"$want")" = "$(sort <<<"$got")" ] || fail "explore wrote '$(echo $got)', want '$(echo $want)'"
for f in "${page_files[@]}"; do
    cmp -s "$src/$f" "$dir/${f#explorer/}" || fail "$dir/${f#explorer/} differs from $f"
done
cmp -s "$wasm" "$dir/glint-wasm.js" || fail "glint-wasm.js differs from the build's"
[ -z "$(find "$dir" -name '.*')" ] || fail "hidden files in the page: $(find "$dir" -name '.*')"
# the page loads the module and its script from beside it, and nothing
# from elsewhere
page="$dir/index.html"
grep -q '<script src="glint-wasm.js"></script>' "$page" || fail "index.html does not load glint-wasm.js"
grep -q '<script src="explorer.js"></script>' "$page" || fail "index.html does not load explorer.js"
# every script of the page, as a classic script (file:// loads no modules),
# page.js first and explorer.js, which starts the page, last
scripts=$(grep -oE '<script src="[^"]+"></script>' "$page" | sed -E 's/^<script src="(.*)"><\/script>$/\1/')
for f in "${page_files[@]}"; do
    case "$f" in
    *.js) grep -qx "${f#explorer/}" <<<"$scripts" || fail "index.html does not load ${f#explorer/}" ;;
    esac
done
[ "$(sed -n 2p <<<"$scripts")" = page.js ] || fail "index.html loads $(sed -n 2p <<<"$scripts") after the module, not page.js"
[ "$(tail -n 1 <<<"$scripts")" = explorer.js ] || fail "index.html loads $(tail -n 1 <<<"$scripts") last, not explorer.js"
grep -q 'type="module"' "$page" && fail "index.html loads a module script"
for ref in $(grep -oE '(href|src)="[^"#]+"' "$page" | sed -E 's/^(href|src)="(.*)"$/\2/' | sort -u); do
    case "$ref" in
    *://* | //*) fail "the page fetches from outside: $ref" ;;
    *) [ -s "$dir/$ref" ] || fail "index.html references '$ref', which is not in the page" ;;
    esac
done
grep -lE 'https?://' "$dir"/*.html "$dir"/*.css 2>/dev/null | grep -q . && fail "an address of another host in the page"

# again: an earlier explorer is replaced whole (a file it no longer has, a
# temporary of a killed run go); the default folder's name
: >"$dir/.index.html.12345-0000abcd.tmp"
rm "$dir/explorer.css" && echo old >"$dir/index.html"
expect_out "$dir/index.html" explore -o "$dir"
cmp -s "$src/explorer/index.html" "$page" || fail "the replaced page's index.html is the old one"
[ -z "$(find "$dir" -name '.*')" ] || fail "a temporary was kept: $(find "$dir" -name '.*')"
[ -z "$(left_beside page)" ] || fail "left beside the page: $(left_beside page)"
(cd "$tmp/w" && "$glint" explore >"$tmp/stdout" 2>"$tmp/stderr") || fail "explore: $(cat "$tmp/stderr")"
[ "$(cat "$tmp/stdout")" = glint-explorer/index.html ] || fail "explore's default: $(cat "$tmp/stdout")"
cmp -s "$wasm" "$tmp/w/glint-explorer/glint-wasm.js" || fail "the default folder's module"
rm -rf "$tmp/w/glint-explorer"

# --state: the page's address with the state after '#', the bytes an
# address may not hold as they are encoded (worked out here)
mkdir -p "$tmp/w/a b"
run explore -o "$tmp/w/a b/p" --state '#m=schlick-mod&f=mine = c^k ; k = 0.5&n=100'
path=$(realpath "$tmp/w/a b/p/index.html" | sed 's/ /%20/g')
[ "$rc" -eq 0 ] || fail "explore --state: exit $rc: $err"
[ "$out" = "file://$path#m=schlick-mod&f=mine%20=%20c%5Ek%20;%20k%20=%200.5&n=100" ] ||
    fail "explore --state: '$out'"
rm -rf "$tmp/w/a b"

# ---- refusals: exit 1, the folder as it was, nothing beside it ----
after_error() { [ -z "$(left_beside 'page|mine|file|ro')" ] || fail "glint $*: left $(left_beside 'page|mine|file|ro')"; }
mkdir "$tmp/w/mine" && echo keep >"$tmp/w/mine/notes.txt"
expect_error 1 "'$tmp/w/mine' holds 'notes.txt', which is not an explorer's file" explore -o "$tmp/w/mine"
[ "$(ls -A "$tmp/w/mine")" = notes.txt ] && [ "$(cat "$tmp/w/mine/notes.txt")" = keep ] ||
    fail "explore into a folder of other files touched it"
: >"$tmp/w/file"
expect_error 1 "'$tmp/w/file' exists and is not a folder" explore -o "$tmp/w/file"
expect_error 1 "give the folder to write by its name" explore -o "$tmp/w/."
(cd "$dir" && "$glint" explore -o ../page >"$tmp/stdout" 2>"$tmp/stderr")
[ $? -eq 1 ] && grep -q "holds the current folder" "$tmp/stderr" ||
    fail "explore into the current folder: $(cat "$tmp/stderr")"
cmp -s "$wasm" "$dir/glint-wasm.js" || fail "explore into the current folder touched it"
# a link to a folder: the folder is written, the link stays
ln -s page "$tmp/w/link"
expect_out "$tmp/w/link/index.html" explore -o "$tmp/w/link"
[ -L "$tmp/w/link" ] && cmp -s "$wasm" "$dir/glint-wasm.js" || fail "explore through a link"
rm "$tmp/w/link"
expect_error 1 "cannot write '/proc/glint-explorer'" explore -o /proc/glint-explorer
if [ "$(id -u)" -ne 0 ]; then
    mkdir "$tmp/w/ro" && chmod 555 "$tmp/w/ro"
    expect_error 1 "cannot write '$tmp/w/ro/x': Permission denied" explore -o "$tmp/w/ro/x"
    [ -z "$(ls -A "$tmp/w/ro")" ] || fail "explore into a read-only folder left files"
    chmod 755 "$tmp/w/ro"
fi
# A run that fails halfway: a file size limit (a real EFBIG from write,
# SIGXFSZ ignored) lets the page's small files through and stops the
# module. The earlier page stays exactly as it was; a new folder is not
# created; no temporary is left.
( cd "$dir" && sha256sum -- * ) >"$tmp/before"
limit=$(( $(stat -c %s "$wasm") / 2048 ))
halfway() {
    (trap '' XFSZ; ulimit -f "$limit"; exec "$glint" explore -o "$1") >"$tmp/stdout" 2>"$tmp/stderr"
}
halfway "$dir"
rc=$?
[ "$rc" -eq 1 ] || fail "explore that fails halfway: exit $rc, want 1"
grep -q "'$dir/glint-wasm.js'.*File too large" "$tmp/stderr" || fail "explore that fails halfway: $(cat "$tmp/stderr")"
[ -s "$tmp/stdout" ] && fail "explore that fails halfway printed on stdout"
( cd "$dir" && sha256sum -- * ) | cmp -s - "$tmp/before" || fail "explore that fails halfway changed the earlier page"
halfway "$tmp/w/fresh"
[ $? -eq 1 ] || fail "fresh explore that fails halfway: want exit 1"
[ -e "$tmp/w/fresh" ] && fail "fresh explore that fails halfway created its folder"
after_error "explore halfway"

finish "explore cli"
