#!/usr/bin/env bash
# glint.1 against the program: rendered (groff, plain ASCII, no hyphenation
# breaks), the page's COMMANDS section must hold, for every command that
# glint --help lists, a subsection with the words of glint CMD --help in
# their order, every option among them; FORMULA LANGUAGE the words of
# glint help formula; the header glint --version.
#   test_man.sh GLINT GLINT.1
set -u
glint=$1
page=$2
. "$(dirname "$0")/lib.sh"

command -v groff >/dev/null || { fail "groff is missing (scripts/deps.sh installs groff-base)"; finish man; }
groff -man -Tascii -P-cbou -rLL=250n "$page" >"$tmp/page" 2>"$tmp/groff.err" ||
    fail "groff cannot render $page: $(cat "$tmp/groff.err")"
[ -s "$tmp/groff.err" ] && fail "groff warns: $(cat "$tmp/groff.err")"

version=$("$glint" --version)
grep -q "^$version " "$tmp/page" || fail "the page's footer does not name '$version'"

# section NAME: the rendered lines of a top-level section (a line in capitals
# at the margin) up to the next one
section() {
    awk -v want="$1" '/^[A-Z][A-Z ]*$/ { on = ($0 == want); next } on' "$tmp/page"
}
# subsection TITLE: within COMMANDS, from the line '   TITLE' to the next
# subsection
subsection() {
    section COMMANDS | awk -v want="   $1" '/^   [^ ]/ { on = ($0 == want); next } on'
}
words() { tr -s '[:space:]' '\n' | sed '/^$/d'; }

commands=$("$glint" --help | awk '/^commands:$/ { f = 1; next } f && /^$/ { exit } f { print $1 }')
[ "$(wc -w <<<"$commands")" -ge 10 ] || fail "glint --help lists only: $commands"
section DESCRIPTION >"$tmp/description"
for c in $commands; do
    grep -qE "^ +$c( |$)" "$tmp/description" || fail "DESCRIPTION's command list lacks $c"
    subsection "glint $c" >"$tmp/sub"
    [ -s "$tmp/sub" ] || { fail "no subsection 'glint $c' in COMMANDS"; continue; }
    "$glint" "$c" --help >"$tmp/help"
    # every option of the help, by name, in the command's own subsection
    for opt in $(grep -oE '^ {1,6}(-[A-Za-z0-9], )?--?[A-Za-z0-9][A-Za-z0-9-]*' "$tmp/help" |
        grep -oE -- '--?[A-Za-z0-9][A-Za-z0-9-]*'); do
        grep -qE -- "(^|[^A-Za-z0-9-])$opt([^A-Za-z0-9-]|$)" "$tmp/sub" ||
            fail "glint $c: option $opt is not in the man page"
    done
    if ! diff <(words <"$tmp/help") <(words <"$tmp/sub") >"$tmp/diff"; then
        fail "glint $c: the man page differs from --help (< help, > page):"
        head -20 "$tmp/diff"
    fi
done
section "FORMULA LANGUAGE" | words >"$tmp/formula.page"
"$glint" help formula | words >"$tmp/formula.help"
diff "$tmp/formula.help" "$tmp/formula.page" >"$tmp/diff" ||
    { fail "FORMULA LANGUAGE differs from 'glint help formula':"; head -20 "$tmp/diff"; }
section "EXIT STATUS" | grep -qE '^ +2 +a usage error' || fail "EXIT STATUS: no status 2"
finish man
