/* fixed_gates.h — the gate cost of the integer forms' Verilog, written by
 * scripts/fixed-gates.sh (Yosys 0.23, 'synth -top NAME; stat', generic
 * gates; do not edit: run the script). One row a form: label
 * (glint_fixed_form_label; lyon is pow-trunc m = 4, a = n / 4), format
 * ("q16" | "q16-newton"), combinational cells, pipelined cells, pipeline
 * latency (cycles), multipliers ($mul before techmap), dividers, table bits
 * (ROM: the reciprocal table; lut256: 256 * 2 w, a memory outside the
 * module, whose cells are the datapath alone).
 * key: 2f0ffe778bb54dc2840ef279b4e14369627aeaf2501d0f901ce83d65904eaf21
 */
#ifndef GLINT_FIXED_GATES_H
#define GLINT_FIXED_GATES_H

#define GLINT_FIXED_GATES(X) \
    X("schlick", "q16", 7571, 8706, 11, 1, 1, 0) \
    X("schlick", "q16-newton", 9776, 9877, 6, 4, 0, 3072) \
    X("schlick-mod", "q16", 14579, 16263, 12, 2, 1, 0) \
    X("schlick-mod", "q16-newton", 13237, 13431, 7, 5, 0, 3072) \
    X("schlick2", "q16", 19511, 21586, 12, 2, 1, 0) \
    X("schlick2", "q16-newton", 15850, 16282, 7, 5, 0, 3072) \
    X("lyon", "q16", 4635, 4745, 4, 3, 0, 0) \
    X("lut256", "q16", 877, 882, 2, 1, 0, 8192) \
    X("lut256:12", "q16", 672, 682, 2, 1, 0, 6144)

#endif
