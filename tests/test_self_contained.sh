#!/usr/bin/env bash
# The repository documents itself: no file in it may point at a design
# document or a folder outside it (a specification file that is not in the
# tree, or a sibling "shared" folder). The documentation lives in docs/.
# And it holds no leftovers: no tracked file is a log, a temporary or a
# reject, or matches the ignore rules (a build folder, an output folder).
# Usage: test_self_contained.sh SOURCE_DIR
set -u
src=${1:?usage: test_self_contained.sh SOURCE_DIR}
cd "$src" || exit 2

# Spelled in pieces, so that this file does not match itself.
names=("DESIGN"".md" "..""/shared")

# The files of the repository: tracked and new ones (not those git ignores,
# such as build folders) in a checkout; every file but .git's otherwise.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    list() { git ls-files -z --cached --others --exclude-standard; }
else
    list() { find . -path ./.git -prune -o -type f -print0; }
fi

failures=0
count=$(list | tr -cd '\0' | wc -c)
[ "$count" -gt 50 ] || { echo "FAIL: only $count files found under $src"; exit 1; }
for name in "${names[@]}"; do
    hits=$(list | xargs -0 grep -I -n -F -- "$name" 2>/dev/null)
    if [ -n "$hits" ]; then
        echo "FAIL: files mention '$name' (point at docs/ instead):"
        echo "$hits"
        failures=$((failures + 1))
    fi
done
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    stray=$( (git ls-files -ci --exclude-standard; git ls-files | grep -E '\.(log|tmp|orig|rej)$') | sort -u)
    if [ -n "$stray" ]; then
        echo "FAIL: tracked files that are leftovers (logs, temporaries, or ignored by .gitignore):"
        echo "$stray"
        failures=$((failures + 1))
    fi
fi
[ "$failures" -eq 0 ] && echo "ok: $count files, none points outside the repository, none a leftover"
exit "$failures"
