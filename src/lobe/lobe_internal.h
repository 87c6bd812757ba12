/* Private to the lobe layer: the kernel rows of the model list (the SIMD
 * kernels are instantiated from them), the per-level batch tables, and the
 * formula models' implementation. */
#ifndef GLINT_LOBE_INTERNAL_H
#define GLINT_LOBE_INTERNAL_H

#include "../formula/program.h"
#include "builtins.h"
#include "glint/fixed.h"
#include "glint/lobe.h"

/* X(ID, fname, ...): the K rows of GLINT__BUILTINS, in glint_model_id
 * order. fname names the public functions glint_<fname>_f32/_batch and the
 * kernels glint__k_<fname> (exact) and glint__kf_<fname> (fast). */
#define GLINT__IGNORE_ROW(...)
#define GLINT__MODELS(X) GLINT__BUILTINS(X, GLINT__IGNORE_ROW)

/* One table of batch functions per SIMD level, indexed by model id. */
typedef glint_lobe_batch_fn glint__batch_table[GLINT_MODEL_COUNT];

extern const glint__batch_table glint__batch_portable;
#if GLINT_HAVE_X86_SIMD
extern const glint__batch_table glint__batch_sse2;
extern const glint__batch_table glint__batch_avx2;
extern const glint__batch_table glint__batch_avx512;
/* The fast forms (kernels_fast.inc); the other levels use their exact ones. */
extern const glint__batch_table glint__batch_fast_avx2;
extern const glint__batch_table glint__batch_fast_avx512;
#endif
#if GLINT_HAVE_NEON
extern const glint__batch_table glint__batch_neon;
extern const glint__batch_table glint__batch_fast_neon; /* FMA and FRECPE */
#endif

/* The table of a level (NULL when not compiled in), and of the best level
 * this CPU supports (resolved once). */
const glint__batch_table *glint__batch_level(glint_simd level);
const glint__batch_table *glint__batch_fast_level(glint_simd level);
const glint__batch_table *glint__batch_best(void);
const glint__batch_table *glint__batch_fast_best(void);
/* A compiled formula's block loops at a level (NULL when not compiled in),
 * and at the best one. */
glint__block_f32_fn glint__block_f32_level(glint_simd level);
glint__block_f32_fn glint__block_f32_best(void);
glint__block_f64_fn glint__block_f64_best(void);

/* 1 if m is one of the table's own rows (models.c). */
int glint__model_is_row(const glint_model *m);

/* ---- formula models (formula_model.c) ---- */

/* A compiled formula with its definitions and the text they came from:
 * immutable once built, shared by a model and its copies. */
typedef struct glint__core glint__core;

typedef enum glint__impl_kind {
    GLINT__IMPL_FORMULA = 1,
    GLINT__IMPL_SCALED,
    GLINT__IMPL_FIXED /* glint_model_fixed: an integer form (fixed.c) */
} glint__impl_kind;

/* What glint_model.impl points to for models that are not kernel rows. */
typedef struct glint__model_impl {
    glint__impl_kind kind;
    glint__core *core;  /* FORMULA */
    glint_model *base;  /* SCALED: owned */
    glint_fixed_form fixed; /* FIXED */
} glint__model_impl;

/* A model the caller owns, zeroed, with `strings_size` bytes for its texts
 * (freed with it by glint_model_free); NULL when out of memory. */
glint_model *glint__model_new(glint__model_impl **impl, size_t strings_size, char **strings);

/* Builds a table row from its formula: the stable text, its parameters
 * ("m = 4, a = n / m") and their bounds ("a >= 0, m >= 1"). Fills the
 * row's params, ops, impl and forms; the core and impl are allocated for
 * the life of the process. */
glint_result glint__formula_row_build(glint_model *row, const char *stable, const char *params,
                                      const char *bounds, glint_error *err);

/* What names a scaled model: "scaled:schlick". */
#define GLINT__SCALED_PREFIX "scaled:"

/* spec read as a formula (glint_model_resolve has ruled out a name), with
 * the caller's values: a model the caller owns. */
glint_result glint__model_parse_formula(const char *spec, const glint_param_value *values,
                                       size_t value_count, glint_model **out, glint_error *err);

/* The forms of a formula model (impl kind FORMULA), for the table's rows. */
double glint__formula_f64(const glint_model *m, double cos, double n);
float glint__formula_f32(const glint_model *m, float cos, float n);
void glint__formula_batch(const glint_model *m, const float *cos, float n, float *out,
                          size_t count);
/* The batch form of a formula or scaled model at one level. */
void glint__impl_batch_at(const glint_model *m, glint_simd level, int fast, const float *cos,
                          float n, float *out, size_t count);

#endif
