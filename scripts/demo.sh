#!/usr/bin/env bash
# make demo: the model table, every model evaluated across a highlight, the
# error study at n = 100, a fit, a formula of one's own, and the report with
# every figure, and the explorer.
#   demo.sh GLINT_BINARY [REPORT_DIR]
set -euo pipefail
glint=${1:-build/glint}
report=${2:-glint-report}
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
echo
echo "\$ glint error -n 100"
"$glint" error -n 100
echo
echo "\$ glint fit -m schlick-mod-k -n 10 100 1000   (the paper's k = 0.5, refitted for max_abs)"
"$glint" fit -m schlick-mod-k -n 10 100 1000
echo
mine='mine = c / (k n (1 - c^2) + n - n c + c)'
echo "\$ glint error -m '$mine' --param k=0.44 -m schlick-mod -n 100   (your own lobe: any formula is a model)"
"$glint" error -m "$mine" --param k=0.44 -m schlick-mod -n 100 | tail -n 3
echo
echo "\$ glint report -o $report"
page=$("$glint" report -o "$report")
echo
echo "\$ glint compare sphere -n 50 -o $report/compare-sphere-n50.png"
"$glint" compare sphere -n 50 -o "$report/compare-sphere-n50.png"
echo
echo "The report: $(cd "$(dirname "$page")" && pwd)/index.html"
echo "(every figure as PNG and SVG, the tables as CSV and Markdown; it opens from the file system)"
if [ -f "$report/explorer/index.html" ]; then
    echo "The explorer, beside it: $(cd "$report/explorer" && pwd)/index.html"
    echo "(the same models, measured and lit as you move n; glint explore -o DIR writes it alone)"
else
    "$glint" explore -o "$report/explorer" || true # says why this glint has no explorer
fi
