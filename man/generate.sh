#!/usr/bin/env bash
# Writes glint.1 from the program's own help: help2man takes glint --help
# and --version (name, description, the command list); each command's
# glint CMD --help becomes a subsection of COMMANDS, and glint help formula
# the section FORMULA LANGUAGE (man/help2roff.awk); man/glint.h2m holds the
# rest (synopsis, exit status, copyright). Nothing is written on failure.
#   generate.sh GLINT OUTPUT
set -euo pipefail
glint=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

commands=$("$glint" --help | awk '/^commands:$/ { f = 1; next } f && /^$/ { exit } f { print $1 }')
[ -n "$commands" ] || { echo "generate.sh: no commands in '$glint --help'" >&2; exit 1; }
{
    cat "$here/glint.h2m"
    echo
    echo "[COMMANDS]"
    echo ".nh"
    for c in $commands; do
        echo ".SS \"glint $c\""
        "$glint" "$c" --help | awk -f "$here/help2roff.awk"
    done
    echo
    echo "[FORMULA LANGUAGE]"
    echo ".nh"
    "$glint" help formula | awk -f "$here/help2roff.awk"
} >"$tmp/glint.h2m"
"${HELP2MAN:-help2man}" --no-info --section=1 --include="$tmp/glint.h2m" --output="$tmp/glint.1" "$glint"
mv "$tmp/glint.1" "$out"
