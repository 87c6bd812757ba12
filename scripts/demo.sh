#!/usr/bin/env bash
# make demo: the model table, then every model evaluated across a highlight.
#   demo.sh GLINT_BINARY
set -euo pipefail
glint=${1:-build/glint}
n=50
angles="0 2 4 6 8 10 15 20 30 45 60"

echo "\$ glint models"
"$glint" models
echo
echo "\$ glint eval -m MODEL -n $n --angle $angles   (one column per model)"
models=$("$glint" models --format csv | tail -n +2 | cut -d, -f1)
# one column file per model, pasted side by side
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tr ' ' '\n' <<<"$angles" >"$tmp/0"
header="angle"
i=0
for m in $models; do
    i=$((i + 1))
    "$glint" eval -m "$m" -n "$n" --angle $angles >"$tmp/$i"
    header="$header $m"
done
files=("$tmp/0")
for j in $(seq 1 $i); do files+=("$tmp/$j"); done
{ echo "$header"; paste -d' ' "${files[@]}"; } | awk '
    NR == 1 { printf "%6s", $1; for (k = 2; k <= NF; k++) printf "  %12s", $k; print ""; next }
    { printf "%6s", $1; for (k = 2; k <= NF; k++) printf "  %12.6g", $k; print "" }'
echo
echo "(c^n is phong, the reference; 'glint models --errors' shows the f32 error table)"
