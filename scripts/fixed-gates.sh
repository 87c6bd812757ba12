#!/usr/bin/env bash
# The gate cost of the integer forms' Verilog (glint shader --lang verilog),
# as src/shader/fixed_gates.h: each module synthesised by Yosys to generic
# gates ('synth -top NAME; stat': the cell count, combinational and
# pipelined), multipliers counted before techmap ($mul cells after 'proc;
# opt; wreduce'), dividers by design (one restoring divider in each q16
# rational form), table bits (the reciprocal ROM, 256 x 12; lut256's
# memory, 256 x 2 w).
#   scripts/fixed-gates.sh GLINT [OUT]   OUT defaults to src/shader/fixed_gates.h
#   scripts/fixed-gates.sh --check GLINT STORED OUT
#       0 when STORED is what the script measures now, else the difference
#       and 1. The table carries a key, the SHA-256 of what the numbers are
#       a function of (the 18 modules' text, the Yosys version, this
#       script) and of the rows themselves: when the key of the stored rows
#       with today's inputs is the stored key, Yosys (deterministic) would
#       give the same numbers and is not run again (GLINT_GATES_FULL=1 runs
#       it anyway); otherwise the table is measured into OUT and compared.
# JOBS (default 2) syntheses at once.
set -euo pipefail
check=0
if [ "${1:-}" = --check ]; then
    check=1
    shift
    stored=${2:?usage: scripts/fixed-gates.sh --check GLINT STORED OUT}
    out=${3:?usage: scripts/fixed-gates.sh --check GLINT STORED OUT}
fi
glint=${1:?usage: scripts/fixed-gates.sh GLINT [OUT]}
root=$(cd "$(dirname "$0")/.." && pwd)
[ $check = 1 ] || out=${2:-$root/src/shader/fixed_gates.h}
self=$root/scripts/fixed-gates.sh
command -v yosys >/dev/null || { echo "fixed-gates.sh: yosys is missing (scripts/deps.sh installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# label | model | format | dividers | table bits
rows="schlick|schlick|q16|1|0
schlick|schlick|q16-newton|0|3072
schlick-mod|schlick-mod|q16|1|0
schlick-mod|schlick-mod|q16-newton|0|3072
schlick2|schlick2|q16|1|0
schlick2|schlick2|q16-newton|0|3072
lyon|lyon|q16|0|0
lut256|lut256|q16|0|8192
lut256:12|lut256:12|q16|0|6144"

i=0
while IFS='|' read -r label model format div bits; do
    i=$((i + 1))
    "$glint" shader -m "$model" --fixed "$format" --lang verilog >"$work/$i.comb.v"
    "$glint" shader -m "$model" --fixed "$format" --lang verilog --pipelined >"$work/$i.pipe.v"
done <<<"$rows"

# key ROWS_FILE: the SHA-256 of the inputs and the rows
key() {
    local i=0
    {
        while [ $i -lt "$(wc -l <<<"$rows")" ]; do
            i=$((i + 1))
            cat "$work/$i.comb.v" "$work/$i.pipe.v"
        done
        yosys -V
        cat "$self"
        grep '^    X(' "$1" | sed 's/ \\$//'
    } | sha256sum | cut -d' ' -f1
}

if [ $check = 1 ] && [ "${GLINT_GATES_FULL:-0}" != 1 ] && [ -f "$stored" ]; then
    want=$(sed -n 's/^ \* key: \([0-9a-f]*\)$/\1/p' "$stored")
    if [ -n "$want" ] && [ "$(key "$stored")" = "$want" ]; then
        echo "fixed-gates.sh: the stored table was measured from these very modules with this"
        echo "Yosys ($(yosys -V)): not synthesised again (GLINT_GATES_FULL=1 does)"
        exit 0
    fi
    echo "fixed-gates.sh: the modules, Yosys or the table changed: measuring"
fi

synth() { # FILE: its cell count into FILE.cells, $mul count into FILE.mul
    local f=$1 top
    top=$(sed -n 's/^module \([a-z0-9_]*\) (.*/\1/p' "$f")
    yosys -q -p "read_verilog $f; synth -top $top; tee -q -o $f.stat stat" >/dev/null
    sed -n 's/^ *Number of cells: *\([0-9]*\)$/\1/p' "$f.stat" | tail -1 >"$f.cells"
    yosys -q -p "read_verilog $f; hierarchy -top $top; proc; opt; wreduce; tee -q -o $f.coarse stat" >/dev/null
    { grep -E '^ *\$mul +[0-9]+$' "$f.coarse" || echo "x 0"; } | awk '{ print $2 }' >"$f.mul"
}
export -f synth
ls "$work"/*.v | xargs -P "${JOBS:-2}" -I{} bash -c 'synth {}'

version=$(yosys -V | sed -n 's/^Yosys \([0-9.+]*\).*/\1/p')
{
    echo "/* fixed_gates.h — the gate cost of the integer forms' Verilog, written by"
    echo " * scripts/fixed-gates.sh (Yosys $version, 'synth -top NAME; stat', generic"
    echo " * gates; do not edit: run the script). One row a form: label"
    echo " * (glint_fixed_form_label; lyon is pow-trunc m = 4, a = n / 4), format"
    echo " * (\"q16\" | \"q16-newton\"), combinational cells, pipelined cells, pipeline"
    echo " * latency (cycles), multipliers (\$mul before techmap), dividers, table bits"
    echo " * (ROM: the reciprocal table; lut256: 256 * 2 w, a memory outside the"
    echo " * module, whose cells are the datapath alone)."
    echo " * key: KEY"
    echo " */"
    echo "#ifndef GLINT_FIXED_GATES_H"
    echo "#define GLINT_FIXED_GATES_H"
    echo ""
    echo "#define GLINT_FIXED_GATES(X) \\"
    i=0
    total=$(wc -l <<<"$rows")
    while IFS='|' read -r label model format div bits; do
        i=$((i + 1))
        lat=$(sed -n 's/.* q \([0-9]*\) clocks after.*/\1/p' "$work/$i.pipe.v")
        line="    X(\"$label\", \"$format\", $(cat "$work/$i.comb.v.cells"), $(cat "$work/$i.pipe.v.cells"), $lat, $(cat "$work/$i.comb.v.mul"), $div, $bits)"
        if [ "$i" -lt "$total" ]; then echo "$line \\"; else echo "$line"; fi
    done <<<"$rows"
    echo ""
    echo "#endif"
} >"$work/gates.h"
sed -i "s/^ \* key: KEY$/ * key: $(key "$work/gates.h")/" "$work/gates.h"
mv "$work/gates.h" "$out"
if [ $check = 1 ]; then
    if ! diff -u "$stored" "$out"; then
        echo "FAIL: the gate counts differ (above: - stored, + measured). If the change is"
        echo "meant, update the stored table: scripts/fixed-gates.sh build/glint (it writes"
        echo "src/shader/fixed_gates.h), and docs/BENCHMARKS.md's \"Gate cost\"."
        exit 1
    fi
    echo "fixed-gates.sh: the stored table is the measured one"
fi
