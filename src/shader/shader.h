/* shader.h — models as shader source, generated from their formulas.
 *
 * Every model is a formula (the table's rows included: their stable form,
 * the one glint's kernels compute without cancellation); its tree is
 * emitted as GLSL (4.50 or ES 3.00) or HLSL with the domain rules of
 * every other form: NaN gives NaN, c < 0 gives 0, c > 1 counts as 1. The
 * rules are selects, not branches: where the formula carries a NaN c
 * through (glint_shader_carries_nan), c > 1 counts as 1 before it and c < 0
 * gives 0 after it; else c is clamped into [0, 1] before it and NaN and
 * c < 0 are tested after it. min, max and clamp are glint's (min(a, b) is
 * a < b ? a : b), as selects with their operands in temporaries: GLSL and
 * HLSL leave NaN in theirs undefined.
 * Parameters become constants (a number) or locals (a definition in n);
 * whole powers become products, as glint computes them (pow() of a
 * negative base is undefined in every one of these languages), and other
 * whole powers of a base that can be negative the power of its magnitude
 * with its sign.
 * scaled:MODEL emits MODEL's function and one that calls it at s n.
 *
 *     char *src = NULL;
 *     glint_error err;
 *     if (glint_shader_emit(glint_model_find("schlick"), GLINT_SHADER_GLSL, 0, &src, &err)
 *         == GLINT_OK) {
 *         fputs(src, stdout);
 *         free(src);
 *     }
 *
 * The returned text is malloc'ed and the caller's to free.
 */
#ifndef GLINT_SHADER_H
#define GLINT_SHADER_H

#include <stddef.h>

#include "glint/lobe.h"
#include "glint/result.h"

/* GLSL: 4.50 core; GLSL_ES: ES 3.00 (WebGL 2, OpenGL ES 3); WGSL: WebGPU's
 * (f32 literals, select() for ?:, no isnan: c != c). */
typedef enum glint_shader_lang {
    GLINT_SHADER_GLSL = 0,
    GLINT_SHADER_HLSL,
    GLINT_SHADER_GLSL_ES,
    GLINT_SHADER_WGSL
} glint_shader_lang;

/* The model as a function `float glint_NAME(float c, float n)` (NAME with
 * every run of characters other than letters and digits as one '_'; a
 * formula without a name is glint_lobe), or with full set a complete
 * program: for GLSL a vertex and a fragment shader (separated by a line
 * "// ---- fragment ----"), for HLSL both entry points (vs_main, ps_main)
 * in one file, with the inputs and the lighting of glint render. The
 * function is the same text in GLSL and GLSL ES (an ES fragment shader
 * must declare a default float precision before it); the ES program
 * starts each stage with "#version 300 es" and declares highp. WGSL's
 * function is `fn glint_NAME(c: f32, n: f32) -> f32`, the same tree (its
 * ?: as select(f, t, cond)); WGSL lets an implementation assume no NaN or
 * infinity, so for finite c the rules c < 0 and c > 1 hold and the NaN
 * test (c != c) may be folded away. Its program is one module: vs_main
 * (@vertex) and fs_main (@fragment), the inputs in one uniform buffer
 * whose layout its comment gives. */
glint_result glint_shader_emit(const glint_model *model, glint_shader_lang lang, int full,
                               char **out, glint_error *err);

/* As glint_shader_emit, with notes (when not NULL) set to what the source
 * may not compute as glint does, a line each starting with the model's
 * name (malloc'ed, the caller's to free; NULL when there is nothing to
 * say): a power left to pow() whose base can be negative for some c in
 * [0, 1] (pow is undefined there in GLSL and HLSL; glint's is C's), and a
 * constant float cannot hold (beyond its range, or below its normal
 * range). A power with a possibly negative base and a whole exponent
 * known here (a number, or made of numbers and parameters that are
 * numbers) is emitted as the power of its magnitude, with the base's sign
 * for an odd exponent, so that it is C's pow. */
glint_result glint_shader_emit_noted(const glint_model *model, glint_shader_lang lang, int full,
                                     char **out, char **notes, glint_error *err);

/* The model's function without glint's domain rules: its c clamped into
 * [0, 1] (clamp(c, 0.0, 1.0)) and the formula, nothing else; the same
 * name as glint_shader_emit's function. What the rules cost is the
 * difference between the two. GLSL (and GLSL ES) and HLSL. */
glint_result glint_shader_emit_bare(const glint_model *model, glint_shader_lang lang, char **out,
                                    glint_error *err);

/* 1 when the model's formula (a scaled model's: its base's) carries a NaN
 * c through: its emitted value is NaN whenever c is, for every n and
 * parameter value, as far as the tree shows (c, and the operations of a
 * NaN operand; a comparison with a NaN operand is false; glint's
 * max(a, b) and min(a, b) give b, clamp(x, lo, hi) hi; a product with a
 * constant 0 and x^0 do not). Its function then needs no NaN test: c > 1
 * counts as 1 before the formula and c < 0 gives 0 after it. 0 for a model
 * without a formula, or NULL. */
int glint_shader_carries_nan(const glint_model *model);

/* The shader function's name for a model: "glint_schlick_mod". */
void glint_shader_function_name(const glint_model *model, char *buf, size_t size);

#endif
