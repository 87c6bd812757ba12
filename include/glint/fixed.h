/* glint/fixed.h — the lobes in integer arithmetic, for hardware and for
 * processors without floating point.
 *
 * Formats. c is Q0.16: the integer c stands for c / 65536, so 65536 is 1.0;
 * it is passed as int32_t so that the domain rules hold: c <= 0 gives 0 for
 * the rational forms and lut256 (back-facing: no highlight; pow-trunc at
 * c = 0 is its formula there), c >= 65536 is taken as 65536 (saturating).
 * The result is Q0.16 too, an integer in [0, 65536], and c = 65536 gives
 * exactly 65536 in every form. n is an integer exponent in [1, 4096]: the
 * hot functions take any uint32_t and clamp it into that range (no
 * division by zero, no overflow, for any input); glint_q16_lobe_prepare refuses
 * others. Every form uses integer operations only (multiply, add, shift,
 * compare, and in the divide variant one integer division); intermediate
 * values fit in 64 bits, and each step's width is stated below so that
 * hardware can size its datapath. Results are rounded to nearest, ties
 * up.
 *
 * The rational forms, with x = 65536 - c (1 - c in Q0.16):
 *   schlick      N = c,        D = c + n x
 *   schlick-mod  N = 2^17 c,   D = 2^17 c + n x (3 2^16 + c)
 *   schlick2     N = 2^17 c,   D = 2^17 c + 2^17 n x + n (n - 1) x^2
 * so that f = N / D exactly (the stable forms of the float models,
 * c / (c + n (1 - c) (1.5 + 0.5 c)) and c / (c + n (1 - c) (1 + 0.5 (n - 1)
 * (1 - c)))); N <= D, D >= 65536 for n >= 1; D < 2^29, 2^46, 2^57. The
 * result is q = round(2^16 N / D), computed one of two ways:
 *   GLINT_FIXED_DIVIDE  one integer division: q = floor((2^17 N + D) / (2 D)),
 *                       the correctly rounded quotient (hardware: a
 *                       17-step restoring division of 2^16 N by D, then
 *                       q0 + (2 rem >= D)). Error <= 0.5 LSB against the
 *                       exact rational value.
 *   GLINT_FIXED_NEWTON  a reciprocal from a 256-entry table and one Newton
 *                       step, then a multiply; no division. With s the
 *                       position of D's leading one and k = s - 23:
 *                         M  = D >> k (D << -k when k < 0), in [2^23, 2^24)
 *                         N' = N >> k (N << -k), so N' <= M
 *                         r0 = GLINT_FIXED_RECIP_TABLE[(M >> 15) & 255], 12 bits:
 *                              round(4096 / (1 + (i + 0.5) / 256)), 1/m at the
 *                              interval's midpoint
 *                         E  = 2^36 - M r0          (2 - m r0, Q1.35)
 *                         R1 = (r0 E) >> 27         (1/m, Q0.20)
 *                         q  = (N' R1 + 2^26) >> 27
 *                       Newton's step never overshoots (m r1 = 1 - (1 -
 *                       m r0)^2 <= 1), so q <= 65536. Error: measured over
 *                       every c and every n in [1, 4096], at most 0.79 LSB
 *                       (0.7925, schlick, n = 145, c = 65520); the stated
 *                       bound, which the tests assert, is 1 LSB.
 *
 * pow-trunc, max(0, 1 - a (1 - c))^m with m = 2^j (j squarings), a >= 0:
 *   A = round(65536 a) (Q16.16, so a < 65536), t = (A x + 2^15) >> 16,
 *   b = max(0, 65536 - t), then j times b = (b b + 2^15) >> 16. lyon is
 *   m = 4, a = n / 4 (A exact). Error against the f64 formula: A and t
 *   are each within 0.5 LSB, and each squaring doubles the error and adds
 *   0.5, so at most 1.5 2^j - 0.5 LSB (5.5 for lyon; measured 3.34).
 *
 * lut256, the hardware baseline: a 256-entry table of c^n, rebuilt for each
 * n, indexed by the top 8 bits of c, with linear interpolation on the low 8.
 * Entry i holds v_i = round(2^w (i / 256)^n) and the delta
 * d_i = v_(i+1) - v_i (v_256 = 2^w), each w bits wide (w in [8, 24]; 16
 * by default; the PICA200's tables are w = 12), so the table holds
 * 256 * 2 w bits. q = (256 v_i + d_i (c & 255) + 2^(w - 9)) >> (w - 8)
 * (no rounding term for w = 8); c >= 65536 gives 65536. Against the
 * interpolation of the exact c^n: each entry is within half of its LSB, so
 * q within 0.5 2^(16 - w) + 0.5 LSB of Q0.16 (1 for w = 16, 8.5 for w = 12).
 * The last delta, 2^w - v_255, is 2^w itself once v_255 rounds to 0 (n above
 * about 178 (w + 1)): that one entry needs w + 1 bits.
 *
 *     #include <glint/fixed.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         glint_fixed_form form = {.kind = GLINT_FIXED_SCHLICK_MOD,
 *                                  .divider = GLINT_FIXED_NEWTON};
 *         glint_q16_lobe lobe;
 *         glint_error err;
 *         if (glint_q16_lobe_prepare(&form, 100, &lobe, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);
 *             return 1;
 *         }
 *         int32_t c[4] = {65536, 65000, 60000, -5};  // 1.0, 0.992, 0.916, back-facing
 *         uint32_t spec[4];
 *         glint_q16_lobe_batch(&lobe, c, spec, 4);
 *         for (int i = 0; i < 4; i++)
 *             printf("%d -> %u (%.6f; without preparing: %u)\n", c[i], spec[i],
 *                    spec[i] / 65536.0, glint_schlick_mod_q16(c[i], 100));
 *         return 0;
 *     }
 *
 * Nothing here allocates or prints; every function is safe from any
 * thread. How far these forms are from their f64 formulas and from cos^n:
 * glint_fixed_measure in glint/analysis.h.
 */
#ifndef GLINT_FIXED_H
#define GLINT_FIXED_H

#include <stddef.h>
#include <stdint.h>

#include "glint/export.h"
#include "glint/lobe.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GLINT_Q16_ONE 65536
#define GLINT_FIXED_MIN_EXPONENT 1u
#define GLINT_FIXED_MAX_EXPONENT 4096u
#define GLINT_FIXED_MAX_POW_SQUARINGS 8 /* pow-trunc's m up to 256 */
#define GLINT_FIXED_MIN_ENTRY_BITS 8u
#define GLINT_FIXED_MAX_ENTRY_BITS 24u
#define GLINT_FIXED_DEFAULT_ENTRY_BITS 16u

/* The forms, one row each: enum id, name, what it computes. */
#define GLINT_FIXED_KINDS(X)                                                       \
    X(SCHLICK, "schlick", "c / (c + n (1 - c))")                                   \
    X(SCHLICK_MOD, "schlick-mod", "c / (c + n (1 - c) (1.5 + 0.5 c))")             \
    X(SCHLICK2, "schlick2", "c / (c + n (1 - c) (1 + 0.5 (n - 1) (1 - c)))")       \
    X(POW_TRUNC, "pow-trunc", "max(0, 1 - a (1 - c))^m, m = 2^j")                  \
    X(LUT256, "lut256", "256-entry table of c^n, linear interpolation")

typedef enum glint_fixed_kind {
#define GLINT__FIXED_KIND_ENUM(ID, name, what) GLINT_FIXED_##ID,
    GLINT_FIXED_KINDS(GLINT__FIXED_KIND_ENUM)
#undef GLINT__FIXED_KIND_ENUM
    GLINT_FIXED_KIND_COUNT
} glint_fixed_kind;

/* How the rational forms divide (see above). */
typedef enum glint_fixed_divider { GLINT_FIXED_DIVIDE = 0, GLINT_FIXED_NEWTON } glint_fixed_divider;

/* An integer form. Zero is the default everywhere: schlick, divide,
 * pow-trunc's m = 4 and a = n / m, lut256's w = 16. */
typedef struct glint_fixed_form {
    glint_fixed_kind kind;
    glint_fixed_divider divider; /* the rational kinds only */
    unsigned pow_squarings;      /* pow-trunc: j, m = 2^j, 0..8; 0 with pow_m_set 0: j = 2 */
    int pow_m_set;               /* 1: pow_squarings is meant as given (j = 0: m = 1) */
    /* pow-trunc's a: a_model's parameter "a" at n when a_model is set (a
     * pow-trunc model of the table, a copy, or lyon: its definition a = n / m
     * evaluated per n); else a_scale n / m (a_scale 0: 1, Lyon's a). */
    const glint_model *a_model;
    double a_scale;
    unsigned entry_bits; /* lut256: w, 8..24; 0: 16 */
} glint_fixed_form;

/* The reciprocal table of GLINT_FIXED_NEWTON: 256 entries of 12 bits. */
#define GLINT_FIXED_RECIP_BITS 12u
GLINT_API const uint16_t *glint_fixed_recip_table(void);

/* A form ready for one n: the constants and, for lut256, the table.
 * Filled by glint_q16_lobe_prepare; a plain value (copy it freely). */
typedef struct glint_q16_lobe {
    glint_fixed_kind kind;
    glint_fixed_divider divider;
    uint32_t n;
    unsigned pow_squarings; /* pow-trunc: j */
    uint32_t pow_a;         /* pow-trunc: A = round(65536 a) */
    double a;               /* pow-trunc: a itself (for the f64 formula) */
    unsigned entry_bits;    /* lut256: w */
    uint32_t value[256], delta[256]; /* lut256: the table */
} glint_q16_lobe;

/* GLINT_ERR_DOMAIN for n outside [1, 4096], a pow-trunc a that is not
 * finite, negative or >= 65536, m that is not 2^j for j in 0..8, or w
 * outside 8..24; GLINT_ERR_INVALID for NULL pointers or an unknown kind. */
GLINT_API glint_result glint_q16_lobe_prepare(const glint_fixed_form *form, uint32_t n,
                                              glint_q16_lobe *out, glint_error *err);
/* 1 when the form's result depends on n: every form but a pow-trunc whose a
 * is a number (or defined without n), which is the same lobe at every n. */
GLINT_API int glint_fixed_form_uses_exponent(const glint_fixed_form *form);

/* The form at one input / over an array (out may not overlap c unless it
 * is the same array reinterpreted: it is read before it is written). */
GLINT_API uint32_t glint_q16_lobe_eval(const glint_q16_lobe *lobe, int32_t c);
GLINT_API void glint_q16_lobe_batch(const glint_q16_lobe *lobe, const int32_t *c, uint32_t *out,
                                    size_t count);

/* The rational forms without preparing (n clamped into [1, 4096]). */
GLINT_API uint32_t glint_schlick_q16(int32_t c, uint32_t n);
GLINT_API uint32_t glint_schlick_mod_q16(int32_t c, uint32_t n);
GLINT_API uint32_t glint_schlick2_q16(int32_t c, uint32_t n);
GLINT_API uint32_t glint_schlick_q16_newton(int32_t c, uint32_t n);
GLINT_API uint32_t glint_schlick_mod_q16_newton(int32_t c, uint32_t n);
GLINT_API uint32_t glint_schlick2_q16_newton(int32_t c, uint32_t n);
/* pow-trunc with A = round(65536 a) and m = 2^squarings (squarings clamped
 * to 0..8). */
GLINT_API uint32_t glint_pow_trunc_q16(int32_t c, uint32_t a_q16, unsigned squarings);

/* The numerator and denominator of a rational form at (c, n), as above
 * (c and n clamped as the forms clamp them): for exact checks. */
GLINT_API void glint_fixed_rational(glint_fixed_kind kind, int32_t c, uint32_t n, uint64_t *num,
                                    uint64_t *den);

/* The f64 formula that a prepared form implements, at c in [0, 1] (c
 * clamped): the rational model, pow-trunc with its unrounded a, and for
 * lut256 the linear interpolation of the exact c^n at the 257 knots. The
 * implementation error is 65536 times the difference from this. */
GLINT_API double glint_q16_lobe_formula(const glint_q16_lobe *lobe, double c);

/* Names. "schlick-mod", "lut256" (w = 16) and "lut256:W", "pow-trunc" with
 * the model's parameters; the divider is "q16" (divide) or "q16-newton". */
GLINT_API const char *glint_fixed_kind_name(glint_fixed_kind kind);
GLINT_API const char *glint_fixed_divider_name(glint_fixed_divider divider);
/* "q16" or "q16-newton" to a divider; GLINT_ERR_DOMAIN naming the valid
 * ones for anything else. */
GLINT_API glint_result glint_fixed_divider_parse(const char *format, glint_fixed_divider *out,
                                                 glint_error *err);
/* The form's label for tables: "schlick-mod", "schlick-mod (newton)",
 * "lut256:12", "pow-trunc m=4". */
GLINT_API void glint_fixed_form_label(const glint_fixed_form *form, char *buf, size_t size);

/* The integer form of a model: schlick, schlick-mod and schlick2 (rows of
 * the table or copies: by id), lyon (pow-trunc m = 4, a = n / 4) and
 * pow-trunc (its parameter m, which must be 2^j with j in 0..8, and its a
 * evaluated at each n: the model must outlive the form). GLINT_ERR_UNSUPPORTED
 * naming the model and the forms that exist for any other model. */
GLINT_API glint_result glint_fixed_form_of(const glint_model *model, glint_fixed_divider divider,
                                           glint_fixed_form *out, glint_error *err);
/* "lut256" or "lut256:W" to a form; GLINT_ERR_UNKNOWN_MODEL when name is
 * not a lut256 name, GLINT_ERR_DOMAIN for a bad W. */
GLINT_API glint_result glint_fixed_lut_parse(const char *name, glint_fixed_form *out,
                                             glint_error *err);

/* A model whose forms are the integer form: f64, f32 and batch round c to
 * the nearest Q0.16 input (NaN gives NaN, as every model), round n to the
 * nearest integer clamped into [1, 4096], evaluate, and return q / 65536:
 * what a renderer shades with when its highlight is the integer form.
 * Named "LABEL q16" (or "LABEL q16-newton"). The caller's to free
 * (glint_model_free); form->a_model must outlive it. The form must prepare
 * (glint_q16_lobe_prepare) but for a pow-trunc a that depends on n, which is
 * checked at each n: where it is out of range the model gives NaN. */
GLINT_API glint_result glint_model_fixed(const glint_fixed_form *form, glint_model **out,
                                         glint_error *err);
/* The form of a model made by glint_model_fixed, or NULL. */
GLINT_API const glint_fixed_form *glint_model_fixed_form(const glint_model *m);

/* The names of 0.1, kept through 0.2 and gone in 0.3: each calls the
 * function its message names, with the same arguments and result. */
GLINT_DEPRECATED("use glint_q16_lobe_prepare")
GLINT_API glint_result glint_q16_prepare(const glint_fixed_form *form, uint32_t n,
                                         glint_q16_lobe *out, glint_error *err);
GLINT_DEPRECATED("use glint_q16_lobe_eval")
GLINT_API uint32_t glint_lobe_q16(const glint_q16_lobe *lobe, int32_t c);
GLINT_DEPRECATED("use glint_q16_lobe_batch")
GLINT_API void glint_lobe_q16_batch(const glint_q16_lobe *lobe, const int32_t *c, uint32_t *out,
                                    size_t count);
GLINT_DEPRECATED("use glint_q16_lobe_formula")
GLINT_API double glint_q16_formula(const glint_q16_lobe *lobe, double c);
GLINT_DEPRECATED("use glint_fixed_divider_name")
GLINT_API const char *glint_fixed_divider_format(glint_fixed_divider divider);
GLINT_DEPRECATED("use glint_fixed_divider_parse")
GLINT_API glint_result glint_fixed_format_parse(const char *format, glint_fixed_divider *out,
                                                glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
