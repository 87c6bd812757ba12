/* A quick look at batch speed per SIMD level against the scalar f32
 * function, on an L1-resident array, for the exact forms and then the fast
 * ones. Medians of repeated runs, reported as evaluations per second and as
 * the ratio to scalar measured in the same run.
 *   bench_lobe_quick [N]          (default n = 50)
 * On an AVX-512 CPU it then times the fast schlick kernel built up one step
 * at a time (copy, clamp, denominator, estimate, Newton step) next to the
 * stream multiply: what each part costs per 16 floats on this core; and
 * exact schlick-mod built up the same way next to the loop a user writes.
 * The full benchmark against peers is `glint bench`. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <time.h>

#include "timing.h"
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HAVE_LADDER 1
#endif

#include "glint/lobe.h"

#define COUNT 4096
#define RUNS 15


static volatile float sink;

static int fast; /* time the fast forms */

static void run(const glint_model *m, int level, const float *in, float *out, float n,
                long reps)
{
    for (long r = 0; r < reps; r++) {
        if (level < 0) /* scalar: one call per element, as a caller's loop would */
            for (int i = 0; i < COUNT; i++)
                out[i] = m->f32(m, in[i], n);
        else if (fast)
            glint_model_batch_fast_simd((glint_simd)level, m, in, n, out, COUNT);
        else
            glint_model_batch_simd((glint_simd)level, m, in, n, out, COUNT);
    }
}

#if HAVE_LADDER
/* The fast schlick kernel at AVX-512 (n <= 2^24) built up one step at a
 * time, each step a loop of its own: what each part costs per 16 floats.
 * Beside them, four multiplies alone: as many operations as the estimate's
 * route puts on the FMA/multiply pipes (fma, mul, fnmadd, fmadd); and the
 * route the library takes at AVX-512, the denominator divided by VDIVPS. */
enum {
    STEP_COPY, STEP_MUL, STEP_MUL4, STEP_CLAMP, STEP_DENOM, STEP_ESTIMATE, STEP_NEWTON,
    STEP_DIVIDE, STEP_COUNT
};
static const char *const step_name[STEP_COUNT] = {
    "load, store (a copy)",
    "load, mul, store (the stream multiply)",
    "load, 4 dependent muls, store",
    "+ clamp: max, min",
    "+ denominator: fma",
    "+ x rcp14(d): rcp14, mul (2^-14 relative)",
    "+ Newton step: fnmadd, fmadd (AVX2's route)",
    "+ denominator, then vdivps (= schlick fast)",
};
#define STEP(k)                                                                 \
    __attribute__((target("avx512f"), noinline)) static void step_##k(          \
        const float *in, float *out, size_t count, float n)                    \
    {                                                                           \
        __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);         \
        __m512 vn = _mm512_set1_ps(n), vm = _mm512_set1_ps(1.0f - n);          \
        for (size_t i = 0; i + 16 <= count; i += 16) {                          \
            __m512 v = _mm512_loadu_ps(in + i);                                 \
            if (k == STEP_MUL || k == STEP_MUL4)                                \
                v = _mm512_mul_ps(v, vn);                                       \
            if (k == STEP_MUL4) {                                               \
                v = _mm512_mul_ps(v, vm);                                       \
                v = _mm512_mul_ps(v, vn);                                       \
                v = _mm512_mul_ps(v, vm);                                       \
            }                                                                   \
            if (k >= STEP_CLAMP)                                                \
                v = _mm512_min_ps(one, _mm512_max_ps(zero, v));                 \
            if (k >= STEP_DENOM) {                                              \
                __m512 d = _mm512_fmadd_ps(v, vm, vn);                          \
                if (k == STEP_DIVIDE) {                                         \
                    d = _mm512_div_ps(v, d);                                    \
                } else if (k >= STEP_ESTIMATE) {                                \
                    __m512 r = _mm512_rcp14_ps(d);                              \
                    __m512 q0 = _mm512_mul_ps(v, r);                            \
                    d = k >= STEP_NEWTON                                        \
                            ? _mm512_fmadd_ps(_mm512_fnmadd_ps(d, q0, v), r, q0) \
                            : q0;                                               \
                }                                                               \
                v = d;                                                          \
            }                                                                   \
            _mm512_storeu_ps(out + i, v);                                       \
        }                                                                       \
    }
STEP(0)
STEP(1)
STEP(2)
STEP(3)
STEP(4)
STEP(5)
STEP(6)
STEP(7)
typedef void (*step_fn)(const float *, float *, size_t, float);
static const step_fn steps[STEP_COUNT] = {step_0, step_1, step_2, step_3,
                                          step_4, step_5, step_6, step_7};
static step_fn step;

/* Exact schlick-mod at AVX-512 built up the same way, four vectors an
 * iteration as the library's loop, beside the loop a user writes (the
 * printed formula in plain C, vectorised by the compiler for this target):
 * what the kernel costs, then its domain rules each way. */
enum {
    MOD_NAIVE, MOD_KERNEL, MOD_CHECK, MOD_RULES, MOD_OLD_RULES, MOD_LIB_EXACT, MOD_LIB_FAST,
    MOD_COUNT
};
static const char *const mod_name[MOD_COUNT] = {
    "the naive loop: c / (0.5 n (1 - c^2) + n - n c + c)",
    "the exact kernel alone (inputs in [0, 1])",
    "+ the range check of four vectors (the library)",
    "every vector: min before, vfixupimmps after",
    "every vector: max, min, then cmp, masked div, cmp, blend",
    "m->batch (the library's exact form)",
    "m->batch_fast (the library's fast form)",
};
__attribute__((target("avx512f"), noinline)) static void mod_naive(const float *c, float *y,
                                                                   size_t count, float n)
{
    for (size_t i = 0; i < count; i++)
        y[i] = c[i] / (0.5f * n * (1.0f - c[i] * c[i]) + n - n * c[i] + c[i]);
}
/* the exact kernel: c / (c + n (1 - c) (1.5 + 0.5 c)), its operations in order */
__attribute__((target("avx512f"))) static inline __m512 mod_kernel(__m512 x, __m512 vn)
{
    __m512 one = _mm512_set1_ps(1.0f);
    __m512 u = _mm512_mul_ps(vn, _mm512_sub_ps(one, x));
    __m512 w = _mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(0.5f), x), _mm512_set1_ps(1.5f));
    return _mm512_div_ps(x, _mm512_add_ps(x, _mm512_mul_ps(u, w)));
}
#define MOD_STEP(k)                                                             \
    __attribute__((target("avx512f"), noinline)) static void mod_##k(          \
        const float *in, float *out, size_t count, float n)                    \
    {                                                                           \
        __m512 vn = _mm512_set1_ps(n), one = _mm512_set1_ps(1.0f);             \
        __m512 zero = _mm512_setzero_ps();                                     \
        __m512i table = _mm512_set1_epi32(0x08080811), top = _mm512_set1_epi32(0x3F800000); \
        for (size_t i = 0; i + 64 <= count; i += 64) {                          \
            __m512 c[4], r[4];                                                  \
            for (int j = 0; j < 4; j++)                                         \
                c[j] = _mm512_loadu_ps(in + i + 16 * j);                        \
            int clean = 1;                                                      \
            if (k == MOD_CHECK) {                                               \
                __m512i m = _mm512_max_epu32(                                   \
                    _mm512_max_epu32(_mm512_castps_si512(c[0]), _mm512_castps_si512(c[1])), \
                    _mm512_max_epu32(_mm512_castps_si512(c[2]), _mm512_castps_si512(c[3]))); \
                clean = _mm512_cmple_epu32_mask(m, top) == 0xFFFF;              \
            }                                                                   \
            for (int j = 0; j < 4; j++) {                                       \
                if (k == MOD_RULES || !clean) {                                 \
                    r[j] = mod_kernel(_mm512_min_ps(c[j], one), vn);            \
                    r[j] = _mm512_fixupimm_ps(r[j], c[j], table, 0);            \
                } else if (k == MOD_OLD_RULES) {                                \
                    __m512 x = _mm512_min_ps(_mm512_max_ps(c[j], zero), one);   \
                    r[j] = _mm512_maskz_mov_ps(                                 \
                        _mm512_cmp_ps_mask(c[j], zero, _CMP_GE_OQ), mod_kernel(x, vn)); \
                    r[j] = _mm512_mask_mov_ps(r[j], _mm512_cmp_ps_mask(c[j], c[j], _CMP_UNORD_Q), \
                                              c[j]);                            \
                } else {                                                        \
                    r[j] = mod_kernel(c[j], vn);                                \
                }                                                               \
            }                                                                   \
            for (int j = 0; j < 4; j++)                                         \
                _mm512_storeu_ps(out + i + 16 * j, r[j]);                       \
        }                                                                       \
    }
MOD_STEP(1)
MOD_STEP(2)
MOD_STEP(3)
MOD_STEP(4)
static void mod_lib(const float *in, float *out, size_t count, float n)
{
    const glint_model *m = glint_model_get(GLINT_MODEL_SCHLICK_MOD);
    m->batch(m, in, n, out, count);
}
static void mod_lib_fast(const float *in, float *out, size_t count, float n)
{
    const glint_model *m = glint_model_get(GLINT_MODEL_SCHLICK_MOD);
    m->batch_fast(m, in, n, out, count);
}
static const step_fn mod_steps[MOD_COUNT] = {mod_naive, mod_1, mod_2, mod_3, mod_4, mod_lib,
                                             mod_lib_fast};
#endif

static void run_any(const glint_model *m, int level, const float *in, float *out, float n,
                    long reps)
{
#if HAVE_LADDER
    if (!m) {
        step_fn volatile call = step;
        for (long r = 0; r < reps; r++) {
            call(in, out, COUNT, n);
            __asm__ volatile("" : : "r"(out) : "memory");
        }
        return;
    }
#endif
    run(m, level, in, out, n, reps);
}

/* seconds per evaluation: median over RUNS runs of about 20 ms each */
static double time_it(const glint_model *m, int level, const float *in, float *out, float n)
{
    long reps = 1;
    for (;;) {
        double t0 = now();
        run_any(m, level, in, out, n, reps);
        if (now() - t0 > 0.02 || reps > (1L << 30))
            break;
        reps *= 2;
    }
    double t[RUNS];
    for (int k = 0; k < RUNS; k++) {
        double t0 = now();
        run_any(m, level, in, out, n, reps);
        t[k] = (now() - t0) / ((double)reps * COUNT);
        sink = out[k];
    }
    return median(t, RUNS);
}

int main(int argc, char **argv)
{
    float n = argc > 1 ? strtof(argv[1], NULL) : 50.0f;
    static float in[COUNT], out[COUNT];
    for (int i = 0; i < COUNT; i++)
        in[i] = (float)i / COUNT;
    for (fast = 0; fast < 2; fast++) {
        printf("%s%s forms: %d floats (L1), n = %g; Geval/s, and x scalar in parentheses\n",
               fast ? "\n" : "", fast ? "fast" : "exact", COUNT, (double)n);
        printf("%-12s %16s", "model", "scalar");
        for (int l = 0; l < GLINT_SIMD_COUNT; l++)
            if (glint_simd_supported((glint_simd)l))
                printf(" %16s", glint_simd_name((glint_simd)l));
        printf("\n");
        for (size_t r = 0; r < glint_model_count(); r++) {
            const glint_model *m = glint_model_at(r);
            if ((m->flags & GLINT_MODEL_FAMILY) || (fast && !glint_model_has_kernels(m)))
                continue; /* the families are other rows; formulas have no fast form */
            double scalar = time_it(m, -1, in, out, n);
            printf("%-12s %9.3f (1.0x)", m->name, 1e-9 / scalar);
            for (int l = 0; l < GLINT_SIMD_COUNT; l++) {
                if (!glint_simd_supported((glint_simd)l))
                    continue;
                double t = time_it(m, l, in, out, n);
                printf(" %9.3f (%4.1fx)", 1e-9 / t, scalar / t);
            }
            printf("\n");
        }
    }
#if HAVE_LADDER
    if (__builtin_cpu_supports("avx512f")) {
        printf("\nschlick fast at avx512 built up step by step (%d floats): Geval/s, "
               "x the stream multiply\n", COUNT);
        double rate[STEP_COUNT];
        for (int k = 0; k < STEP_COUNT; k++) {
            step = steps[k];
            rate[k] = 1e-9 / time_it(NULL, 0, in, out, n);
        }
        for (int k = 0; k < STEP_COUNT; k++)
            printf("  %-48s %8.3f  %5.2fx\n", step_name[k], rate[k], rate[k] / rate[STEP_MUL]);

        /* in turns with the naive loop, the median of the ratios of rounds */
        printf("\nschlick-mod exact at avx512 built up step by step (%d floats, four vectors "
               "an\niteration): Geval/s, x the naive loop (timed in turns with it)\n", COUNT);
        enum { ROUNDS = 5 };
        for (int k = 0; k < MOD_COUNT; k++) {
            double ratio[ROUNDS], r = 0;
            for (int q = 0; q < ROUNDS; q++) {
                step = mod_steps[MOD_NAIVE];
                double naive = time_it(NULL, 0, in, out, n);
                step = mod_steps[k];
                double t = time_it(NULL, 0, in, out, n);
                ratio[q] = naive / t;
                r = q == ROUNDS / 2 ? 1e-9 / t : r;
            }
            printf("  %-56s %8.3f  %5.2fx\n", mod_name[k], r, median(ratio, ROUNDS));
        }
    }
#endif
    return 0;
}
