/* fixed_gates.h — the gate cost of each integer form's Verilog module
 * (glint/fixed.h), synthesised to generic gates; `glint models --fixed`
 * prints it.
 *
 * One row per form: label (glint_fixed_form_label), format ("q16" |
 * "q16-newton"), combinational cells, pipelined cells, pipeline latency
 * (cycles), multipliers, dividers, table bits (ROM: the reciprocal table;
 * lut256: 256 * 2 w).
 *
 * NOT YET MEASURED: every count below is 0, a stand-in with the rows and
 * the shape of the measured table, until the synthesis (docs/BENCHMARKS.md,
 * "Gate cost") writes it; `glint models --fixed` prints a row whose cells
 * are 0 as not measured.
 */
#ifndef GLINT_FIXED_GATES_H
#define GLINT_FIXED_GATES_H

#define GLINT_FIXED_GATES(X)                      \
    X("schlick", "q16", 0, 0, 0, 0, 0, 0)         \
    X("schlick", "q16-newton", 0, 0, 0, 0, 0, 0)  \
    X("schlick-mod", "q16", 0, 0, 0, 0, 0, 0)     \
    X("schlick-mod", "q16-newton", 0, 0, 0, 0, 0, 0) \
    X("schlick2", "q16", 0, 0, 0, 0, 0, 0)        \
    X("schlick2", "q16-newton", 0, 0, 0, 0, 0, 0) \
    X("lyon", "q16", 0, 0, 0, 0, 0, 0)            \
    X("lut256", "q16", 0, 0, 0, 0, 0, 0)          \
    X("lut256:12", "q16", 0, 0, 0, 0, 0, 0)

#endif
