/* Exhaustive check of the fast batch forms: every float c in [0, 1] for one
 * exponent n, every model with a fast kernel (phong's fast form is its exact
 * one, which test_ulp covers), at every SIMD level this machine supports
 * that has fast kernels (AVX2, AVX-512, NEON: the levels from AVX2 on; the
 * others run the exact forms, which test_batch_fast holds to the exact
 * bits), against the model's f64 formula at the same float inputs.
 *
 *   test_ulp_fast N [MODEL]        assert the stated bound
 *                                  (GLINT_LOBE_FAST_ULP_TABLE), results
 *                                  finite in [0, 1], and f(1) = 1
 *   test_ulp_fast --print [MODEL]  measure at the exponents below and print
 *                                  the worst per model, over the levels
 *
 * The bits are not compared between levels: reciprocal estimates differ by
 * level and CPU vendor, within their documented error. GLINT_TEST_STRIDE=K
 * checks every K-th float instead (the sanitizer pass does). */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "glint/lobe.h"
#include "testutil.h"

#define CHUNK 8192
#define LAST_BITS 0x3F800000u /* 1.0f */

static const float print_exponents[] = {0.5f, 1, 2, 5, 10, 50, 100, 1000};

typedef struct sweep {
    double max_ulp;
    float worst_cos, got;
    double want;
    glint_simd worst_level;
    unsigned long long checked, failures;
} sweep;

static void fail_report(unsigned long long *failures, const char *what, glint_simd level,
                        const char *model, float n, float c, float got, double want)
{
    if ((*failures)++ < 10)
        fprintf(stderr, "FAIL %s: %s %s n=%.9g c=%.9g: got %.9g want %.17g\n", what,
                glint_simd_name(level), model, (double)n, (double)c, (double)got, want);
}

static void run_sweep(const glint_model *m, float n, unsigned stride, double bound, sweep *s)
{
    static float c[CHUNK], got[CHUNK];
    static double want[CHUNK], inv_ulp[CHUNK], err[CHUNK];
    memset(s, 0, sizeof *s);
    s->max_ulp = -1.0;
    uint64_t bits = 0;
    while (bits <= LAST_BITS) {
        size_t k = 0;
        for (; k < CHUNK && bits <= LAST_BITS; k++, bits += stride)
            c[k] = test_float_from_bits((unsigned)bits);
        if (bits > LAST_BITS && c[k - 1] != 1.0f && k < CHUNK)
            c[k++] = 1.0f; /* a sampled sweep still checks c = 1 */
        for (size_t i = 0; i < k; i++) {
            want[i] = m->f64(m, (double)c[i], (double)n);
            inv_ulp[i] = test_float_inv_ulp(want[i]);
        }
        for (int level = GLINT_SIMD_AVX2; level < GLINT_SIMD_COUNT; level++) {
            if (!glint_simd_supported((glint_simd)level))
                continue;
            glint_model_batch_fast_simd((glint_simd)level, m, c, n, got, k);
            /* the common case in straight loops; each input again only when
             * something is wrong or a new worst is in the chunk */
            double chunk_max = 0.0;
            int outside = 0;
            for (size_t i = 0; i < k; i++) {
                err[i] = fabs((double)got[i] - want[i]) * inv_ulp[i];
                chunk_max = err[i] > chunk_max ? err[i] : chunk_max;
                outside |= !(got[i] >= 0.0f && got[i] <= 1.0f);
            }
            if (c[k - 1] == 1.0f)
                outside |= got[k - 1] != 1.0f;
            if (!outside && chunk_max <= s->max_ulp)
                continue;
            for (size_t i = 0; i < k; i++) {
                float g = got[i];
                double w = want[i], e = err[i];
                if (!(g >= 0.0f && g <= 1.0f)) {
                    fail_report(&s->failures, "outside [0, 1]", (glint_simd)level, m->name,
                                n, c[i], g, w);
                    continue;
                }
                if (e > s->max_ulp) {
                    s->max_ulp = e;
                    s->worst_cos = c[i];
                    s->got = g;
                    s->want = w;
                    s->worst_level = (glint_simd)level;
                }
                if (!(e <= bound))
                    fail_report(&s->failures, "ULP bound", (glint_simd)level, m->name, n,
                                c[i], g, w);
                if (c[i] == 1.0f && g != 1.0f)
                    fail_report(&s->failures, "f(1) != 1", (glint_simd)level, m->name, n,
                                c[i], g, w);
            }
        }
        s->checked += k;
    }
}

static int fast_model(const glint_model *m) { return m->id != GLINT_MODEL_PHONG; }

static int print_table(unsigned stride, const char *only)
{
    printf("/* measured with stride %u */\n", stride);
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        if (!fast_model(m) || (only && strcmp(only, m->name) != 0))
            continue;
        sweep worst = {.max_ulp = -1.0};
        float worst_n = 0;
        for (size_t j = 0; j < sizeof print_exponents / sizeof print_exponents[0]; j++) {
            sweep s;
            run_sweep(m, print_exponents[j], stride, INFINITY, &s);
            fprintf(stderr, "%-12s n=%-5g max %.4f ULP at c=%.9g (%s)\n", m->name,
                    (double)print_exponents[j], s.max_ulp, (double)s.worst_cos,
                    glint_simd_name(s.worst_level));
            if (s.max_ulp > worst.max_ulp) {
                worst = s;
                worst_n = print_exponents[j];
            }
        }
        printf("X(%s, bound %.4f, %.4f, %.9gf, %.9gf) /* %s: got %.9g want %.17g */\n",
               m->name, m->fast_ulp->bound, ceil(worst.max_ulp * 1e4) / 1e4,
               (double)worst.worst_cos, (double)worst_n, glint_simd_name(worst.worst_level),
               (double)worst.got, worst.want);
    }
    return 0;
}

int main(int argc, char **argv)
{
    unsigned stride = test_stride("GLINT_TEST_STRIDE");
    if (argc >= 2 && argc <= 3 && strcmp(argv[1], "--print") == 0)
        return print_table(stride, argc == 3 ? argv[2] : NULL);
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: test_ulp_fast N [MODEL] | test_ulp_fast --print [MODEL]\n");
        return 2;
    }
    float n = strtof(argv[1], NULL);
    int failed = 0, found = 0;
    int levels = 0;
    printf("levels with fast kernels:");
    for (int level = GLINT_SIMD_AVX2; level < GLINT_SIMD_COUNT; level++)
        if (glint_simd_supported((glint_simd)level)) {
            printf(" %s", glint_simd_name((glint_simd)level));
            levels++;
        }
    if (!levels) {
        printf(" none here (the fast forms are the exact ones: test_ulp checks them)\n");
        return 0;
    }
    printf("\n");
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        if (!fast_model(m) || (argc == 3 && strcmp(argv[2], m->name) != 0))
            continue;
        found = 1;
        sweep s;
        run_sweep(m, n, stride, m->fast_ulp->bound, &s);
        char how[64] = "every float in [0, 1]";
        if (stride > 1)
            snprintf(how, sizeof how, "SAMPLED: every %u-th float in [0, 1]", stride);
        printf("%-12s n=%-6g %s, %llu inputs, max %.4f ULP (bound %.4f) at c=%.9g (%s): %s\n",
               m->name, (double)n, how, s.checked, s.max_ulp, m->fast_ulp->bound,
               (double)s.worst_cos, glint_simd_name(s.worst_level), s.failures ? "FAIL" : "ok");
        if (s.failures) {
            printf("  %llu failing checks\n", s.failures);
            failed = 1;
        }
    }
    if (!found) {
        fprintf(stderr, "test_ulp_fast: unknown model '%s'\n", argv[2]);
        return 2;
    }
    return failed;
}
