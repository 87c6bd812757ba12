/* fixed_export.h — the integer forms (glint/fixed.h) as C99 and as
 * Verilog-2001, step for step the arithmetic of the library, so that all
 * three agree bit for bit.
 *
 * C: one function using <stdint.h> only and no floating point, the same
 * clamping as the library; the newton variant has no division at all
 * (its reciprocal table is a static const array), the divide variant one
 * 64-bit division. Verilog: a synthesisable module with c a 17-bit
 * unsigned port (> 65536 saturates), n a 13-bit port (0 counts as 1,
 * > 4096 as 4096) and q a 17-bit output; combinational, or pipelined with
 * a clock, one result a cycle and glint_fixed_export_latency cycles from
 * c to q. The divider is a restoring division, the reciprocal a case ROM.
 *
 * Forms that need a constant for one n get it from `n`: in C, lut256's
 * table; in both, a pow-trunc model's A when its a is not n / m (lyon and
 * the default pow-trunc take n at run time, A = n << (16 - j)). An a that
 * does not depend on n is one A for every n: such a form has no n. In
 * Verilog, lut256's table is a memory outside the module: the module puts
 * out the 8-bit address and takes the entry's value and delta.
 */
#ifndef GLINT_FIXED_EXPORT_H
#define GLINT_FIXED_EXPORT_H

#include <stddef.h>
#include <stdint.h>

#include "glint/fixed.h"
#include "glint/result.h"

typedef enum glint_fixed_lang { GLINT_FIXED_LANG_C = 0, GLINT_FIXED_LANG_VERILOG } glint_fixed_lang;

/* 1 when the form needs an n to bake in that language. */
int glint_fixed_export_needs_n(const glint_fixed_form *form, glint_fixed_lang lang);

/* The function's or module's name: "glint_schlick_mod_q16_newton",
 * "glint_lyon_q16", "glint_lut256_12_q16"; the pipelined module ends in
 * "_pipe". */
void glint_fixed_export_name(const glint_fixed_form *form, glint_fixed_lang lang, int pipelined,
                             char *buf, size_t size);

/* Cycles from c to q of the pipelined module (0 for the combinational). */
unsigned glint_fixed_export_latency(const glint_fixed_form *form, int pipelined);

/* The form as source text (malloc'ed, the caller's to free). n: the n to
 * bake where one is needed (else ignored); GLINT_ERR_DOMAIN when one is
 * needed and n is outside [1, 4096], or pipelined with C. */
glint_result glint_fixed_export(const glint_fixed_form *form, glint_fixed_lang lang, int pipelined,
                                uint32_t n, char **out, glint_error *err);

#endif
