/* glint/lobe.h — the specular lobe cos^n and its cheap approximations.
 *
 * A model f(c; n) takes c = cos γ (N·H in the Blinn model) and the specular
 * exponent n. A model is an object, glint_model: its name, its formula as
 * printed and as computed, where it comes from, what one evaluation costs,
 * its parameters with their values, its colour in plots, and its f64, f32
 * and batch f32 forms. The built-in table (glint_model_count, glint_model_at,
 * glint_model_find) has the reference cos^n, the approximations with
 * hand-written SIMD kernels (schlick, schlick-mod, sg, schlick2), the
 * published approximations written as formulas (ue4-mobile, lyon,
 * kuijk-blake) and the parameterised families that `glint fit` tunes
 * (schlick-mod-k, sg-a, pow-trunc). Any formula of glint/formula.h is a
 * model too (glint_model_parse): "mine = c / (k n (1 - c^2) + n - n c + c) ;
 * k = 0.5"; so is scaled:MODEL, MODEL(c; s n). glint_model_resolve reads
 * any of these, and names of the caller's own models.
 *
 *     #include <glint/lobe.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         float cos_nh[5] = {1.0f, 0.99f, 0.95f, 0.9f, -0.2f}, spec[5];
 *         const glint_model *m = glint_model_find("schlick");
 *         glint_error err;
 *         if (glint_model_batch_checked(m, cos_nh, 50.0f, spec, 5, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);
 *             return 1;
 *         }
 *         glint_model *mine;                         // a formula: the caller's to free
 *         if (glint_model_parse("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5",
 *                               &mine, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);   // err.position: where it went wrong
 *             return 1;
 *         }
 *         for (int i = 0; i < 5; i++)                    // same bits as m->f32
 *             printf("%g -> %g (mine %g, reference %g)\n", cos_nh[i], spec[i],
 *                    mine->f64(mine, cos_nh[i], 50.0), glint_phong_f64(cos_nh[i], 50.0));
 *         glint_model_free(mine);
 *         return 0;
 *     }
 *
 * Domain, the same in every form (f64, f32, batch, every SIMD level) and
 * for every model, formulas included (they see c only after it):
 *   c < 0 gives 0 (back-facing: no highlight), c > 1 is taken as 1, NaN gives
 *   NaN; -0 counts as 0. n must be finite and > 0. The hot functions
 *   (m->f64, m->f32, m->batch, glint_<model>_f64/_f32/_batch) do not check
 *   n; the *_checked entry points do, for n that comes from users.
 *
 * Formula models (built-in formula rows and glint_model_parse's) compile
 * their formula once (docs/FORMULA.md, "How a formula is evaluated"): their
 * f32 scalar form and their batch form at every SIMD level give the same
 * bits, and their f32 error against their f64 form depends on the formula:
 * `glint models --errors -m MODEL` measures it.
 *
 * Batch functions take any alignment and any count (0 included). `out` may
 * be the same array as `cos` (in place) but must not otherwise overlap it.
 * They allocate nothing and keep no state; they are safe from any thread.
 *
 * Implementation error. Each f32 form of a row is within m->ulp->bound ULP
 * (GLINT_LOBE_ULP_TABLE) of the same formula evaluated in f64 at the same
 * float inputs, in units in the last place of the f32 result (2^-149 below
 * FLT_MIN). The scalar f32 function and the batch function at every SIMD
 * level perform the same IEEE operations in the same order, without FMA or
 * reciprocal estimates, so they give identical bits and one bound covers
 * them all. The bounds assume the default floating-point environment (round
 * to nearest, subnormals kept: under flush-to-zero, results that would be
 * subnormal are 0). `glint models --errors` prints the table, docs/METRICS.md
 * derives each bound, and tests/test_ulp.c asserts them over the floats c
 * in [0, 1] (every one for the kernel rows). The model error (each
 * approximation against cos^n) is another thing: see glint/analysis.h.
 *
 * Fast forms (m->batch_fast, glint_model_batch_fast_simd): for throughput
 * where a few ULP do not matter (shading into 8- or 16-bit images). Same
 * domain rules; results finite in [0, 1] for every c that is not NaN and
 * every n, and exactly 1 at c = 1. Within m->fast_ulp->bound ULP
 * (GLINT_LOBE_FAST_ULP_TABLE) of the f64 formula for 2^-126 <= n <= 2^100,
 * under round to nearest without flush-to-zero. They use FMA and, at AVX2
 * and NEON, reciprocal estimates, whose bits are implementation-defined:
 * results may differ between levels and between CPU vendors, within the
 * bound. At the portable and SSE2 levels, and for the models without fast
 * kernels, the fast form is the exact one. docs/METRICS.md, "The fast
 * forms", derives the bounds.
 */
#ifndef GLINT_LOBE_H
#define GLINT_LOBE_H

#include <stddef.h>
#include <stdint.h>

#include "glint/export.h"
#include "glint/formula.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The rows of the table with hand-written kernels, in table order; phong
 * (c^n) is the reference lobe. Other models have id GLINT_MODEL_NONE. */
typedef enum glint_model_id {
    GLINT_MODEL_NONE = -1,
    GLINT_MODEL_PHONG = 0,   /* c^n                                       */
    GLINT_MODEL_SCHLICK,     /* c / (n - n c + c)                         */
    GLINT_MODEL_SCHLICK_MOD, /* c / (0.5 n (1 - c^2) + n - n c + c)       */
    GLINT_MODEL_SG,          /* exp(n (c - 1))                            */
    GLINT_MODEL_SCHLICK2,    /* c / (n - n c + c + 0.5 n (n - 1)(1 - c)^2) */
    GLINT_MODEL_COUNT        /* how many have kernels */
} glint_model_id;

#define GLINT_MODEL_REFERENCE GLINT_MODEL_PHONG

/* The documented maximum error, in ULP, of the C library's powf, expf and
 * acosf, which phong's f32 form and the formula rows call. glibc's manual
 * (section "Known Maximum Errors in Math Functions", generated from its
 * sysdeps/x86_64/fpu/libm-test-ulps) lists 1 ulp for each of them on x86_64;
 * that figure is used for every glibc. Any other C library gets 4 ULP: a
 * stated, conservative figure, not a documented one. */
#if defined(__GLIBC__)
#define GLINT_LIBM_MAX_ULP 1.0
#else
#define GLINT_LIBM_MAX_ULP 4.0
#endif

/* model name, max ULP, worst c, worst n, f32 result there, f64 value there
 * (all measured on the reference machine, glibc 2.36), then the stated bound
 * (what the tests assert; docs/METRICS.md, "Implementation error", derives
 * each). The one copy of these figures: the model table, `glint models
 * --errors` (whose output the README shows) and the tests read them here. Every float in [0, 1] was measured; the tests sweep the formula
 * rows at every 64th float (their forms call expf, acosf per element): see
 * tests/test_ulp.c. The bounds:
 *   phong        powf's documented error, plus 0.001 for the f64 reference
 *   schlick      1 + 3 (three roundings before the division's)
 *   schlick-mod  1 + 5
 *   sg           1 + 1.30 (the argument's and the polynomial's rounding)
 *   schlick2     1 + 8 (n - 1 rounded counts once)
 *   ue4-mobile   3 |x| for the exp argument x, |x| <= 87.34 where the result
 *                is normal, plus twice expf's documented error
 *   lyon         the measured maximum plus 10 %: no C library call, so the
 *                figure is reproducible; no useful derivation exists (the
 *                base cancels to 0 at the lobe's end)
 *   kuijk-blake  the measured maximum plus 25 %, scaled by the C library's
 *                acosf bound over glibc's: the error is acosf's, magnified
 *                by the cancellation of acos(c) - b at the lobe's end */
#define GLINT_LOBE_ULP_TABLE(X)                                                          \
    X("phong", 0.5370, 0.976028979f, 1000.0f, 2.90209957e-11f,                           \
      2.9020994744581632e-11, GLINT_LIBM_MAX_ULP + 0.001)                                \
    X("schlick", 3.2723, 0.487580687f, 1000.0f, 0.000950622023f,                         \
      0.00095062221355615316, 4.0)                                                       \
    X("schlick-mod", 3.9291, 0.283384889f, 1000.0f, 0.000240821042f,                     \
      0.00024082098492234614, 6.0)                                                       \
    X("sg", 1.1843, 0.00896873325f, 50.0f, 3.02015637e-22f,                              \
      3.0201566727154654e-22, 2.3)                                                       \
    X("schlick2", 5.8963, 0.487989873f, 1000.0f, 3.71211945e-06f,                        \
      3.7121181102865884e-06, 9.0)                                                       \
    X("ue4-mobile", 135.9365, 0.140221864f, 100.0f, 2.34922096e-38f,                     \
      2.3492400123898989e-38, 262.1 + 2.0 * GLINT_LIBM_MAX_ULP)                          \
    X("lyon", 526254080.0, 0.200000018f, 5.0f, 1.26217745e-29f, 2.4960052079258577e-31,  \
      1.1 * 526254080.0)                                                                 \
    X("kuijk-blake", 15848491.2791, 0.952234268f, 100.0f, 1.2129588e-14f,                \
      5.4174908988521161e-15, 1.25 * GLINT_LIBM_MAX_ULP * 15848491.2791)

/* model name, stated bound (ULP, what the tests assert), max measured, worst
 * c, worst n (AVX-512 and AVX2 of the reference machine; see the fast
 * forms above). The rows with kernels only: the others' fast form is their exact
 * one. */
#define GLINT_LOBE_FAST_ULP_TABLE(X)                                                     \
    X("phong", GLINT_LIBM_MAX_ULP + 0.001, 0.5370, 0.976028979f, 1000.0f)                \
    X("schlick", 2.5700, 1.4996, 0.99987787f, 2.0f)                                      \
    X("schlick-mod", 3.5700, 2.7298, 0.0145338597f, 5.0f)                                \
    X("sg", 1.7200, 1.0883, 0.00880225748f, 50.0f)                                       \
    X("schlick2", 5.5700, 4.2253, 0.486236542f, 1000.0f)

/* The per-model hot functions' shapes. */
typedef double (*glint_lobe_f64_fn)(double cos, double n);
typedef float (*glint_lobe_f32_fn)(float cos, float n);
typedef void (*glint_lobe_batch_fn)(const float *cos, float n, float *out, size_t count);

/* Operations per evaluation, with subexpressions of n alone hoisted out
 * (they are computed once per batch). A transcendental (pow, exp) counts
 * as one. The domain clamp is not counted. */
typedef struct glint_op_count {
    unsigned mul, add, div, transcendental;
} glint_op_count;

/* The measured implementation error of a model's f32 forms (see above). */
typedef struct glint_ulp_error {
    double max_ulp;  /* largest error found, in ULP of the f32 result */
    float worst_cos; /* an input where it occurs */
    float worst_n;
    float got;   /* the f32 result there */
    double want; /* the f64 formula there */
    double bound; /* the stated bound (ULP) the tests assert; NaN where none is stated */
} glint_ulp_error;

/* The fast forms' error (see above), from GLINT_LOBE_FAST_ULP_TABLE. */
typedef struct glint_fast_error {
    double bound;    /* ULP: derived from the documented estimate errors; tested */
    double measured; /* the largest error found on the reference machine */
    float worst_cos, worst_n;
} glint_fast_error;

/* A parameter of a model and its value: a number, or a definition in n
 * and the parameters before it ("n / m"), evaluated for each n. */
#define GLINT_MODEL_MAX_PARAMS GLINT_FORMULA_MAX_PARAMS
typedef struct glint_model_param {
    char name[GLINT_FORMULA_NAME_SIZE];
    double value;     /* the value when expr is NULL (NaN otherwise) */
    const char *expr; /* the definition as text, or NULL */
    double lo, hi;    /* the range a fit keeps it in (-inf and inf unless stated) */
    int log_scale;    /* 1: positive, and a fit steps in ln p (an exponent scale) */
} glint_model_param;

typedef struct glint_model glint_model;
typedef double (*glint_model_f64_fn)(const glint_model *m, double cos, double n);
typedef float (*glint_model_f32_fn)(const glint_model *m, float cos, float n);
typedef void (*glint_model_batch_fn)(const glint_model *m, const float *cos, float n,
                                     float *out, size_t count);

/* Flags */
#define GLINT_MODEL_TABLE 1u  /* a row of the built-in table: static, never freed */
#define GLINT_MODEL_FAMILY 2u /* a parameterised row for fitting, left out of the
                                 default lists (its published values are other rows) */

/* Call the forms through their pointers: m->f64(m, c, n).
 *
 * Who frees what: the table's rows are static and never freed; a model that
 * glint makes (glint_model_resolve, _parse, _scaled, _copy, glint_model_fixed)
 * is the caller's, freed once with glint_model_release (or glint_model_free).
 * A model may be copied by value to evaluate it at other parameter values
 * (set a copy's params[i].value and params[i].expr = NULL): the copy is valid
 * while the original lives and owns nothing. Releasing such a copy, of a made
 * model or of a row, frees nothing and is refused (GLINT_ERR_INVALID): the
 * original stays valid, and is released itself. For a copy that owns itself,
 * glint_model_copy. */
struct glint_model {
    glint_model_id id;   /* a row with hand-written kernels, else GLINT_MODEL_NONE */
    const char *name;    /* the CLI name: "schlick-mod"; a formula's text if unnamed */
    const char *formula; /* as printed (for display and citation): "c / (0.5 n (1 - c^2) + n - n c + c)" */
    const char *stable;  /* as computed, without cancellation: "c / (c + n (1 - c) (1.5 + 0.5 c))" */
    const char *origin;  /* citation ("" for a user's formula) */
    glint_op_count ops;
    uint32_t color; /* 0xRRGGBB, the model's colour in every plot */
    unsigned flags;
    size_t param_count;
    glint_model_param params[GLINT_MODEL_MAX_PARAMS];
    glint_model_f64_fn f64;     /* the reference: what the metrics use */
    glint_model_f32_fn f32;     /* the same bits as batch */
    glint_model_batch_fn batch; /* the best SIMD level of this CPU */
    glint_model_batch_fn batch_fast; /* the fast form (= batch where there is none) */
    const glint_ulp_error *ulp;       /* from GLINT_LOBE_ULP_TABLE; NULL: not measured */
    const glint_fast_error *fast_ulp; /* from GLINT_LOBE_FAST_ULP_TABLE; NULL: none */
    const void *impl; /* private to glint */
};

/* ---- the table ---- */

/* Rows in table order: the reference, the kernel rows, the formula rows,
 * then the families. Rows are static; the caller never frees them. */
GLINT_API size_t glint_model_count(void);
GLINT_API const glint_model *glint_model_at(size_t index); /* NULL past the end */
GLINT_API const glint_model *glint_model_get(glint_model_id id); /* NULL if out of range */
GLINT_API const glint_model *glint_model_find(const char *name); /* NULL if unknown */
GLINT_API const glint_model *glint_model_reference(void);       /* phong */
/* As glint_model_find, with a message that lists the valid names. */
GLINT_API glint_result glint_model_lookup(const char *name, const glint_model **model,
                                          glint_error *err);

/* ---- models of one's own ---- */

/* A value for a parameter by name (glint_model_parse_with). */
typedef struct glint_param_value {
    const char *name;
    double value;
} glint_param_value;

/* A model's name looked up among the caller's own models (those of files
 * the caller read, say): the model, or NULL when it has none of that name. */
typedef const glint_model *(*glint_model_lookup_fn)(const char *name, void *ctx);

/* How glint_model_resolve reads a name and what it gives; zero for none. */
typedef struct glint_model_resolve_desc {
    const glint_param_value *values; /* as glint_model_parse_with's */
    size_t value_count;
    glint_model_lookup_fn lookup; /* asked before the table; NULL: the table only */
    void *lookup_ctx;
    /* words after the message for a name that neither the lookup nor the
     * table has: "; or a formula in c and n" (NULL: none) */
    const char *unknown_hint;
    int always_owned; /* 1: a row or the lookup's model copied, so that out->owned is set */
} glint_model_resolve_desc;

/* What glint_model_resolve gives. */
typedef struct glint_model_resolved {
    const glint_model *model; /* the model: a row, the lookup's, or owned */
    glint_model *owned;       /* model when the caller must release it; NULL: borrowed */
    int formula;              /* 1: the text was read as a formula, else as a name */
} glint_model_resolved;

/* A model from text, read once for every caller:
 *   NAME          the lookup's model of that name (as it is: values do not
 *                 apply), else the table's row (a copy with the values that
 *                 apply, when some do); a word of letters, digits and _-.:
 *                 that names neither is GLINT_ERR_UNKNOWN_MODEL, with a
 *                 message that lists the table's names (and unknown_hint)
 *   scaled:NAME   NAME(c; s n) of that model (lookup first, then the table),
 *                 s = 1 unless a value gives it; GLINT_ERR_UNKNOWN_MODEL
 *   otherwise     a formula, as glint_model_parse_with reads it
 * out->owned is the caller's to release. A name is looked up without the
 * blanks around it. The other errors are glint_model_parse_with's. */
GLINT_API glint_result glint_model_resolve(const char *spec, const glint_model_resolve_desc *desc,
                                           glint_model_resolved *out, glint_error *err);

/* A model from text, the caller's to free (glint_model_resolve with
 * always_owned; glint_model_free):
 *   NAME                 a copy of the table's row (scaled:NAME: NAME(c; s n), s = 1)
 *   FORMULA              a formula in c and n, named by its text
 *   NAME = FORMULA       a named formula
 *   ... ; P = V, Q = W   with parameters: numbers, or definitions in n and the
 *                        parameters before ("; m = 4, a = n / m"); ';' or ','
 *                        between them
 * The formula language is glint/formula.h's. GLINT_ERR_SYNTAX, with
 * err->position in spec, for text that does not parse, a formula that does
 * not use c, a parameter without a value or one defined but not used, and
 * the limits of glint/formula.h (GLINT_FORMULA_MAX_NODES counts the formula
 * and its definitions together); GLINT_ERR_UNKNOWN_MODEL for a NAME or
 * scaled:NAME of a NAME not in the table. */
GLINT_API glint_result glint_model_parse(const char *spec, glint_model **out, glint_error *err);
/* The same, with values for parameters (they replace the spec's own and give
 * those it lacks; values for names the formula does not use are ignored):
 * what `--param k=0.5` does on the command line. Each value must be finite. */
GLINT_API glint_result glint_model_parse_with(const char *spec, const glint_param_value *values,
                                              size_t value_count, glint_model **out,
                                              glint_error *err);
/* base(c; s n), named "scaled:NAME", with its parameter s (> 0, fitted in ln s)
 * at 1. The base is copied: it need not outlive the result. */
GLINT_API glint_result glint_model_scaled(const glint_model *base, glint_model **out,
                                          glint_error *err);
/* A copy the caller owns (of a row too), for glint_model_set_param. */
GLINT_API glint_result glint_model_copy(const glint_model *m, glint_model **out, glint_error *err);
/* Sets parameter `name` to a number (a definition is replaced).
 * GLINT_ERR_INVALID for a name the model lacks or a table row (copy it
 * first), GLINT_ERR_DOMAIN for a value that is not finite. */
GLINT_API glint_result glint_model_set_param(glint_model *m, const char *name, double value,
                                             glint_error *err);
/* The index of parameter `name`, or -1. */
GLINT_API int glint_model_param_index(const glint_model *m, const char *name);
/* 1 when parameter i's value depends on n: its definition uses n, or a
 * parameter whose value does; 0 for a number (and for an i out of range). */
GLINT_API int glint_model_param_uses_exponent(const glint_model *m, size_t i);
/* Every parameter's value at exponent n (definitions evaluated). */
GLINT_API void glint_model_param_values(const glint_model *m, double n, double *values);
/* The parameters as text, "k = 0.5, a = n / m": a definition as written,
 * a number as %.9g; "" for none; cut short to fit size (> 0). */
GLINT_API void glint_model_params_text(const glint_model *m, char *buf, size_t size);
/* Frees a model glint made (see struct glint_model). GLINT_OK for NULL and
 * a table row too (nothing to free); GLINT_ERR_INVALID, freeing nothing,
 * for a copy by value or a model of the caller's own making. */
GLINT_API glint_result glint_model_release(glint_model *m, glint_error *err);
/* glint_model_release without its result. */
GLINT_API void glint_model_free(glint_model *m);

/* The f64 form over an array (for measuring the f32 forms against it): a
 * formula's compiled list run over blocks of doubles, else m->f64 element
 * by element; the same values as m->f64. out may be cos. */
GLINT_API void glint_model_batch_f64(const glint_model *m, const double *cos, double n,
                                     double *out, size_t count);

/* GLINT_OK when the model's f64 and f32 forms are finite at exponent n on
 * every 1/1024th of [0, 1] (a lobe a renderer can shade), else
 * GLINT_ERR_NOT_FINITE naming the model, n and the first such cosine. */
GLINT_API glint_result glint_model_check_finite(const glint_model *m, double n,
                                                glint_error *err);

/* The tree a model computes (its stable form), and the definition of
 * parameter i (NULL when it is a number): for shader export. NULL for
 * models that are not formulas (scaled:NAME: see glint_model_scaled_base). */
GLINT_API const glint_formula *glint_model_formula(const glint_model *m);
GLINT_API const glint_formula *glint_model_param_formula(const glint_model *m, size_t i);
/* scaled:NAME's NAME, or NULL for other models. */
GLINT_API const glint_model *glint_model_scaled_base(const glint_model *m);
/* 1 for a model whose forms are hand-written kernels (id != NONE). */
GLINT_API int glint_model_has_kernels(const glint_model *m);

/* Plot colours for models that are not rows of the table, distinct from the
 * table's: the i-th of them (cycling). */
GLINT_API uint32_t glint_model_palette(size_t i);

/* Per-model hot functions (no check of n). */
GLINT_API double glint_phong_f64(double cos, double n);
GLINT_API double glint_schlick_f64(double cos, double n);
GLINT_API double glint_schlick_mod_f64(double cos, double n);
GLINT_API double glint_sg_f64(double cos, double n);
GLINT_API double glint_schlick2_f64(double cos, double n);

GLINT_API float glint_phong_f32(float cos, float n);
GLINT_API float glint_schlick_f32(float cos, float n);
GLINT_API float glint_schlick_mod_f32(float cos, float n);
GLINT_API float glint_sg_f32(float cos, float n);
GLINT_API float glint_schlick2_f32(float cos, float n);

GLINT_API void glint_phong_batch(const float *cos, float n, float *out, size_t count);
GLINT_API void glint_schlick_batch(const float *cos, float n, float *out, size_t count);
GLINT_API void glint_schlick_mod_batch(const float *cos, float n, float *out, size_t count);
GLINT_API void glint_sg_batch(const float *cos, float n, float *out, size_t count);
GLINT_API void glint_schlick2_batch(const float *cos, float n, float *out, size_t count);

/* For n that comes from users: GLINT_ERR_DOMAIN unless n is finite and > 0
 * (the _f32 form also requires that n converts to a finite float > 0). */
GLINT_API glint_result glint_lobe_check_exponent(double n, glint_error *err);
GLINT_API glint_result glint_lobe_check_exponent_f32(double n, glint_error *err);

/* The forms with n checked (and the pointers): GLINT_ERR_DOMAIN for a bad
 * n, GLINT_ERR_INVALID for a NULL model or array. */
GLINT_API glint_result glint_model_f64_checked(const glint_model *m, double cos, double n,
                                               double *out, glint_error *err);
GLINT_API glint_result glint_model_f32_checked(const glint_model *m, float cos, float n,
                                               float *out, glint_error *err);
GLINT_API glint_result glint_model_batch_checked(const glint_model *m, const float *cos, float n,
                                                 float *out, size_t count, glint_error *err);

/* SIMD levels of the batch functions. The portable level is plain C and is
 * always there; the others are compiled when the build has GLINT_SIMD on and
 * targets their architecture: the x86-64 levels, used when the CPU (and OS)
 * supports them (AVX2 also needs FMA), and NEON on AArch64, where every core
 * has it. All give identical bits (the exact forms; the fast ones do not). */
typedef enum glint_simd {
    GLINT_SIMD_PORTABLE = 0,
    GLINT_SIMD_SSE2,
    GLINT_SIMD_AVX2,
    GLINT_SIMD_AVX512,
    GLINT_SIMD_NEON, /* AArch64 Advanced SIMD */
    GLINT_SIMD_COUNT
} glint_simd;

GLINT_API const char *glint_simd_name(glint_simd level); /* "portable", "sse2", ..., "neon" */
GLINT_API int glint_simd_supported(glint_simd level);    /* compiled in and usable here */
GLINT_API glint_simd glint_simd_best(void);              /* what the batch functions use */
/* A model's batch form at a given level: GLINT_ERR_UNSUPPORTED where the
 * level cannot run here, GLINT_ERR_INVALID for a NULL model or array. */
GLINT_API glint_result glint_model_batch_simd(glint_simd level, const glint_model *m,
                                              const float *cos, float n, float *out,
                                              size_t count);

/* The fast forms (see the top of this header; m->batch_fast is the best
 * level's), at a given level as glint_model_batch_simd. Same calling rules
 * as the exact batch functions; n must be finite and >= 2^-126 (unchecked;
 * the bounds need n <= 2^100). Models without fast kernels run their exact
 * form. */
GLINT_API glint_result glint_model_batch_fast_simd(glint_simd level, const glint_model *m,
                                                   const float *cos, float n, float *out,
                                                   size_t count);

/* cos of an angle in degrees, exact at multiples of 90 (cos 90° is 0, not
 * 6e-17), so that angle inputs hit the domain edges where users expect. */
GLINT_API double glint_cos_deg(double degrees);

#ifdef __cplusplus
}
#endif

#endif
