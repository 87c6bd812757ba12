/* glint/lobe.h — the specular lobe cos^n and its cheap approximations.
 *
 * Every model f(c; n) takes c = cos γ (N·H in the Blinn model) and the
 * specular exponent n. All models live in one table (glint_model_get,
 * glint_model_find); each row carries the name, the formula as text, where it
 * comes from, what one evaluation costs, its f64 reference, its f32 function,
 * its batch f32 function and the measured error of the f32 forms.
 *
 *     #include <glint/lobe.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         float cos_nh[5] = {1.0f, 0.99f, 0.95f, 0.9f, -0.2f}, spec[5];
 *         const glint_model *m = glint_model_find("schlick");
 *         glint_error err;
 *         if (glint_lobe_batch_checked(m->id, cos_nh, 50.0f, spec, 5, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);
 *             return 1;
 *         }
 *         for (int i = 0; i < 5; i++)                    // same bits as m->f32
 *             printf("%g -> %g (reference %g)\n", cos_nh[i], spec[i],
 *                    glint_phong_f64(cos_nh[i], 50.0));
 *         return 0;
 *     }
 *
 * Domain, the same in every form (f64, f32, batch, every SIMD level):
 *   c < 0 gives 0 (back-facing: no highlight), c > 1 is taken as 1, NaN gives
 *   NaN; -0 counts as 0. n must be finite and > 0. The hot functions
 *   (glint_<model>_f64/_f32/_batch, glint_lobe_*) do not check n; the
 *   *_checked entry points do, for n that comes from users.
 *
 * Batch functions take any alignment and any count (0 included). `out` may
 * be the same array as `cos` (in place) but must not otherwise overlap it.
 * They allocate nothing and keep no state; they are safe from any thread.
 *
 * Implementation error. Each f32 form is compared with the same formula
 * evaluated in f64 at the same (float) inputs, in units in the last place of
 * the f32 result (for results below FLT_MIN the ulp is 2^-149). The scalar f32
 * function and the batch function at every SIMD level perform the same IEEE
 * operations in the same order, without FMA or reciprocal approximations, so
 * they give identical bits; one bound covers them all. The bounds assume the
 * default floating-point environment (round to nearest, subnormals kept: a
 * caller that sets flush-to-zero gets 0 where results would be subnormal). Measured over every
 * float c in [0, 1] for n in {1, 2, 5, 10, 50, 100, 1000} (tests/test_ulp.c
 * asserts it; `test_ulp --print` measures it again):
 *
 *   model        max ULP  worst c        worst n  f32 there        f64 there
 *   phong        0.537    0.976028979    1000     2.90209957e-11   2.9020994744581632e-11
 *   schlick      3.272    0.487580687    1000     0.000950622023   0.00095062221355615316
 *   schlick-mod  3.929    0.283384889    1000     0.000240821042   0.00024082098492234614
 *   sg           1.184    0.00896873325  50       3.02015637e-22   3.0201566727154654e-22
 *   schlick2     5.896    0.487989873    1000     3.71211945e-06   3.7121181102865884e-06
 *
 * phong's f32 form is the C library's powf; its row is glibc 2.36's. The
 * rational forms lose most where c < 0.5 and 1 - c is rounded, on values
 * far below what an 8-bit image can show; sg carries 1 - c and n (1 - c)
 * exactly and stays near 1 ULP.
 *
 * The same numbers, machine-readable, are GLINT_LOBE_ULP_TABLE below; the
 * model table, `glint models --errors` and the tests read them from there.
 * The model error (each approximation against cos^n) is a different thing:
 * see the analysis layer.
 *
 * Fast forms (glint_lobe_batch_fast, glint_lobe_batch_fast_simd): for
 * throughput where a few ULP do not matter (shading into 8- or 16-bit
 * images). Same domain rules; results finite in [0, 1] for every c that is
 * not NaN and every n, and exactly 1 at c = 1. At the AVX-512 level the rational models divide by
 * VRCP14PS's estimate r of 1/d (documented |relative error| < 2^-14) and one
 * Newton step on the quotient with FMA, q0 = c r, q = q0 + r (c - d q0); at
 * AVX2 RCPPS's estimate (documented <= 1.5 2^-12) gets one Newton step of its
 * own first (then below 3.3 2^-24, so that c = 1 still gives 1), then the
 * same step on the quotient. Their denominators use FMA (schlick's is the
 * single FMA n + c (1 - n) for 0.5 <= n <= 2^24, where 1 - n is exact). sg's
 * fast form takes n t exactly by one FMA instead of Dekker's splits, reduces
 * by FMA, evaluates Taylor's degree-7 polynomial by 7 FMAs and, at AVX-512,
 * scales by VSCALEFPS. phong's fast form is its exact one. The portable and
 * SSE2 levels have no FMA: there the fast forms are the exact ones (same bits,
 * GLINT_LOBE_ULP_TABLE's bounds). Reciprocal estimates are
 * implementation-defined within their documented bound, so bits may differ
 * between levels and between CPU vendors; the bounds below hold for all.
 *
 * The bounds are derived, then checked by measurement (tests/test_ulp_fast.c:
 * every float c in [0, 1] at each level with fast kernels, n in {0.5, 1, 50,
 * 1000}). With u = 2^-24, a result off by a relative rho before its last
 * rounding is within 0.5 + rho / u ULP. Quotients: rho = e_d + e_r (e_r + u),
 * e_r the estimate's error after its Newton steps (2^-14 at AVX-512: 0.0625
 * ULP; 3.3 2^-24 at AVX2: below 1e-6 ULP) and e_d the denominator's: schlick
 * u (2u for n < 0.5 or n > 2^24), schlick-mod 3u, schlick2 5u, counting the
 * rounding of 1 - c below c = 0.5. sg: 0.5u from the reduced argument (n t
 * itself is exact to 2^-40 relative), 0.12u Taylor's truncation on
 * |r| <= ln2/2, 0.59u the Horner steps, relative to exp(r) >= 0.707. The
 * stated bounds are these, rounded up (schlick's covers every n; for
 * 0.5 <= n <= 2^24 it is 1.57); measured (worst over AVX-512 and AVX2 on the
 * project's AMD EPYC, n in {0.5, 1, 2, 5, 10, 50, 100, 1000}):
 *
 *     model        bound   measured  worst c          worst n  level
 *     phong        0.537   0.537     (its exact form)
 *     schlick      2.57    1.514     0.99987632       2        avx512
 *     schlick-mod  3.57    2.730     0.0145338597     5        avx2
 *     sg           1.72    1.089     0.00880225748    50       avx2
 *     schlick2     5.57    4.226     0.486236542      1000     avx2
 *
 * Bounds assume round to nearest and no flush-to-zero, and n <= 2^100: for n
 * near FLT_MAX, where results fall below 2^-126 anyway, the estimate of 1/d
 * is itself subnormal (VRCP14PS) or flushed to 0 (RCPPS, which then gives 0).
 * n >= 2^-126: for a subnormal n, 1/d overflows at c = 0. Machine-readable:
 * GLINT_LOBE_FAST_ULP_TABLE.
 */
#ifndef GLINT_LOBE_H
#define GLINT_LOBE_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The models, in table order. phong (c^n) is the reference lobe. */
typedef enum glint_model_id {
    GLINT_MODEL_PHONG = 0,   /* c^n                                       */
    GLINT_MODEL_SCHLICK,     /* c / (n - n c + c)                         */
    GLINT_MODEL_SCHLICK_MOD, /* c / (0.5 n (1 - c^2) + n - n c + c)       */
    GLINT_MODEL_SG,          /* exp(n (c - 1))                            */
    GLINT_MODEL_SCHLICK2,    /* c / (n - n c + c + 0.5 n (n - 1)(1 - c)^2) */
    GLINT_MODEL_COUNT
} glint_model_id;

#define GLINT_MODEL_REFERENCE GLINT_MODEL_PHONG

/* model id, max ULP, worst c, worst n, f32 result there, f64 value there */
#define GLINT_LOBE_ULP_TABLE(X)                                                          \
    X(GLINT_MODEL_PHONG, 0.5370, 0.976028979f, 1000.0f, 2.90209957e-11f,                 \
      2.9020994744581632e-11)                                                            \
    X(GLINT_MODEL_SCHLICK, 3.2723, 0.487580687f, 1000.0f, 0.000950622023f,               \
      0.00095062221355615316)                                                            \
    X(GLINT_MODEL_SCHLICK_MOD, 3.9291, 0.283384889f, 1000.0f, 0.000240821042f,           \
      0.00024082098492234614)                                                            \
    X(GLINT_MODEL_SG, 1.1843, 0.00896873325f, 50.0f, 3.02015637e-22f,                    \
      3.0201566727154654e-22)                                                            \
    X(GLINT_MODEL_SCHLICK2, 5.8963, 0.487989873f, 1000.0f, 3.71211945e-06f,              \
      3.7121181102865884e-06)

/* model id, stated bound (ULP, what the tests assert), max measured, worst c,
 * worst n (both levels of the reference machine; see the fast forms above) */
#define GLINT_LOBE_FAST_ULP_TABLE(X)                                                     \
    X(GLINT_MODEL_PHONG, 0.5370, 0.5370, 0.976028979f, 1000.0f)                          \
    X(GLINT_MODEL_SCHLICK, 2.5700, 1.5133, 0.99987632f, 2.0f)                            \
    X(GLINT_MODEL_SCHLICK_MOD, 3.5700, 2.7298, 0.0145338597f, 5.0f)                      \
    X(GLINT_MODEL_SG, 1.7200, 1.0883, 0.00880225748f, 50.0f)                             \
    X(GLINT_MODEL_SCHLICK2, 5.5700, 4.2253, 0.486236542f, 1000.0f)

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
} glint_ulp_error;

/* The fast forms' error (see above), from GLINT_LOBE_FAST_ULP_TABLE. */
typedef struct glint_fast_error {
    double bound;    /* ULP: derived from the documented estimate errors; tested */
    double measured; /* the largest error found on the reference machine */
    float worst_cos, worst_n;
} glint_fast_error;

typedef struct glint_model {
    glint_model_id id;
    const char *name;    /* the CLI name: "schlick-mod" */
    const char *formula; /* ASCII: "c / (0.5 n (1 - c^2) + n - n c + c)" */
    const char *origin;  /* citation */
    glint_op_count ops;
    uint32_t color; /* 0xRRGGBB, the model's colour in every plot */
    glint_lobe_f64_fn f64;
    glint_lobe_f32_fn f32;
    glint_lobe_batch_fn batch; /* the best SIMD level of this CPU */
    const glint_ulp_error *ulp; /* from GLINT_LOBE_ULP_TABLE */
    const glint_fast_error *fast_ulp; /* from GLINT_LOBE_FAST_ULP_TABLE */
} glint_model;

/* The table. Rows are static; the caller never frees them. */
GLINT_API const glint_model *glint_model_get(glint_model_id id); /* NULL if out of range */
GLINT_API const glint_model *glint_model_find(const char *name); /* NULL if unknown */

/* As glint_model_find, with a message that lists the valid names. */
GLINT_API glint_result glint_model_lookup(const char *name, const glint_model **model,
                                          glint_error *err);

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

/* By id (no check of n; an id out of range gives NaN / writes NaN). */
GLINT_API double glint_lobe_f64(glint_model_id id, double cos, double n);
GLINT_API float glint_lobe_f32(glint_model_id id, float cos, float n);
GLINT_API void glint_lobe_batch(glint_model_id id, const float *cos, float n, float *out,
                                size_t count);

/* For n that comes from users: GLINT_ERR_DOMAIN unless n is finite and > 0
 * (the _f32 form also requires that n converts to a finite float > 0). */
GLINT_API glint_result glint_lobe_check_exponent(double n, glint_error *err);
GLINT_API glint_result glint_lobe_check_exponent_f32(double n, glint_error *err);

GLINT_API glint_result glint_lobe_f64_checked(glint_model_id id, double cos, double n,
                                              double *out, glint_error *err);
GLINT_API glint_result glint_lobe_f32_checked(glint_model_id id, float cos, float n,
                                              float *out, glint_error *err);
GLINT_API glint_result glint_lobe_batch_checked(glint_model_id id, const float *cos, float n,
                                                float *out, size_t count, glint_error *err);

/* SIMD levels of the batch functions. The portable level is plain C and is
 * always there; the x86 levels are compiled when the build has GLINT_SIMD on
 * and used when the CPU (and OS) supports them (AVX2 also needs FMA). All
 * give identical bits (the exact forms; the fast ones do not). */
typedef enum glint_simd {
    GLINT_SIMD_PORTABLE = 0,
    GLINT_SIMD_SSE2,
    GLINT_SIMD_AVX2,
    GLINT_SIMD_AVX512,
    GLINT_SIMD_COUNT
} glint_simd;

GLINT_API const char *glint_simd_name(glint_simd level); /* "portable", "sse2", ... */
GLINT_API int glint_simd_supported(glint_simd level);    /* compiled in and usable here */
GLINT_API glint_simd glint_simd_best(void);              /* what the batch functions use */
GLINT_API glint_result glint_lobe_batch_simd(glint_simd level, glint_model_id id,
                                             const float *cos, float n, float *out,
                                             size_t count);

/* The fast forms (see the top of this header): at the best level of this
 * CPU, and at a given one (GLINT_ERR_UNSUPPORTED where it cannot run, as
 * glint_lobe_batch_simd). Same calling rules as the exact batch functions;
 * n must be finite and >= 2^-126 (unchecked; the bounds need n <= 2^100).
 * An id out of range writes NaN. */
GLINT_API void glint_lobe_batch_fast(glint_model_id id, const float *cos, float n, float *out,
                                     size_t count);
GLINT_API glint_result glint_lobe_batch_fast_simd(glint_simd level, glint_model_id id,
                                                  const float *cos, float n, float *out,
                                                  size_t count);

/* cos of an angle in degrees, exact at multiples of 90 (cos 90° is 0, not
 * 6e-17), so that angle inputs hit the domain edges where users expect. */
GLINT_API double glint_cos_deg(double degrees);

#ifdef __cplusplus
}
#endif

#endif
