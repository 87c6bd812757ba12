#!/usr/bin/env bash
# src/shader/fixed_gates.h is what scripts/fixed-gates.sh measures now (the
# script's --check: measured into OUT, in the build folder, and compared,
# unless the table's key shows that nothing it depends on has changed).
#   test_fixed_gates.sh GLINT SOURCE_DIR OUT
"$2/scripts/fixed-gates.sh" --check "$1" "$2/src/shader/fixed_gates.h" "$3"
