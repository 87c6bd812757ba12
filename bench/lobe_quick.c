/* A quick look at batch speed per SIMD level against the scalar f32
 * function, on an L1-resident array, for the exact forms and then the fast
 * ones. Medians of repeated runs, reported as evaluations per second and as
 * the ratio to scalar measured in the same run.
 *   bench_lobe_quick [N]          (default n = 50)
 * On an AVX-512 CPU it then times the fast schlick kernel built up one step
 * at a time (copy, clamp, denominator, estimate, Newton step) next to the
 * stream multiply: what each part costs per 16 floats on this core. The full
 * benchmark against peers is `glint bench`. */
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
 * Beside them, four multiplies alone: as many operations as the kernel
 * puts on the FMA/multiply pipes (fma, mul, fnmadd, fmadd). */
enum {
    STEP_COPY, STEP_MUL, STEP_MUL4, STEP_CLAMP, STEP_DENOM, STEP_ESTIMATE, STEP_NEWTON,
    STEP_COUNT
};
static const char *const step_name[STEP_COUNT] = {
    "load, store (a copy)",
    "load, mul, store (the stream multiply)",
    "load, 4 dependent muls, store",
    "+ clamp: max, min",
    "+ denominator: fma",
    "+ x rcp14(d): rcp14, mul (2^-14 relative)",
    "+ Newton step: fnmadd, fmadd (= schlick fast)",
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
                if (k >= STEP_ESTIMATE) {                                       \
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
typedef void (*step_fn)(const float *, float *, size_t, float);
static const step_fn steps[STEP_COUNT] = {step_0, step_1, step_2, step_3,
                                          step_4, step_5, step_6};
static step_fn step;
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
    }
#endif
    return 0;
}
