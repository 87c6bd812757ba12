#!/usr/bin/env bash
# src/shader/fixed_gates.h is what scripts/fixed-gates.sh measures now: the
# table regenerated into the build folder, compared number for number.
#   test_fixed_gates.sh GLINT SOURCE_DIR OUT
glint=$1 src=$2 out=$3
"$src/scripts/fixed-gates.sh" "$glint" "$out" || { echo "FAIL: scripts/fixed-gates.sh failed"; exit 1; }
if ! diff -u "$src/src/shader/fixed_gates.h" "$out"; then
    echo "FAIL: the gate counts changed (above: - stored, + measured). If the change is"
    echo "meant, update the stored table: scripts/fixed-gates.sh build/glint"
    echo "(it writes src/shader/fixed_gates.h), and docs/BENCHMARKS.md's \"Gate cost\"."
    exit 1
fi
echo "fixed gates: the stored table is the measured one"
