/* Exhaustive check of the f32 implementation error: every float c in [0, 1]
 * (0x00000000 .. 0x3F800000, 1 065 353 217 values) for one exponent n and
 * every row of the table with a stated error (or the one named), against
 * the model's f64 form.
 *
 *   test_ulp N [MODEL]     assert the stated bound (GLINT_LOBE_ULP_TABLE's last
 *                          column), printing the measured maximum beside it
 *   test_ulp --print [MODEL]  measure every model (or one) at every documented
 *                          n and print the rows of the table
 *
 * For each input it also asserts: the result is in [0, 1]; the scalar f32
 * function and the batch function at every SIMD level this machine supports
 * give the same bits as the portable level; the f32 values are monotone in c
 * within twice the bound; schlick at n = 1 returns c exactly.
 * GLINT_TEST_STRIDE=K checks every K-th float instead (the sanitizer pass
 * does, to stay in time), GLINT_TEST_PHONG_STRIDE=K only for phong, whose f32
 * form is the C library's powf and costs five powf calls per input here (CI
 * checks every 16th float of it), GLINT_TEST_FORMULA_STRIDE=K only for the
 * formula rows, whose forms are compiled formulas with the C library's
 * exp and acos per element (CI checks every 64th float of them),
 * GLINT_TEST_SCALAR_STRIDE=K the scalar function against the batch at every
 * K-th input checked (the scalar form is the portable level's kernel one
 * element at a time; it costs a call per input, a quarter of the sweep, so
 * CI checks every 16th). Each line on stdout says what was checked.
 *
 * The bounds must keep the test able to fail: each is checked to lie at or
 * above the maximum measured on the reference machine and below twice it,
 * so that a form twice as wrong as measured fails. Rows whose f32 form calls
 * the C library (phong, the formula rows) are held to that only under glibc,
 * whose documented accuracy their bounds were set from. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "glint/lobe.h"
#include "testutil.h"

#define CHUNK 8192
#define LAST_BITS 0x3F800000u /* 1.0f */

typedef struct sweep {
    double max_ulp;
    float worst_cos, got;
    double want;
    unsigned long long checked, failures;
} sweep;

static void fail_report(unsigned long long *failures, const char *what, const char *model,
                       float n, float c, float got, double want)
{
    if ((*failures)++ < 10)
        fprintf(stderr, "FAIL %s: %s n=%.9g c=%.9g: got %.9g want %.17g\n", what, model,
                (double)n, (double)c, (double)got, want);
}

static unsigned scalar_stride = 1;

static void run_sweep(const glint_model *m, float n, unsigned stride, double bound, sweep *s)
{
    static float c[CHUNK], got[CHUNK], other[CHUNK];
    static double want[CHUNK], cd[CHUNK];
    memset(s, 0, sizeof *s);
    s->max_ulp = -1.0;
    float prev = -1.0f;
    int identity = m->id == GLINT_MODEL_SCHLICK && n == 1.0f; /* schlick(c; 1) = c */
    uint64_t bits = 0;
    while (bits <= LAST_BITS) {
        size_t k = 0;
        for (; k < CHUNK && bits <= LAST_BITS; k++, bits += stride)
            c[k] = test_float_from_bits((unsigned)bits);

        glint_model_batch_simd(GLINT_SIMD_PORTABLE, m, c, n, got, k);
        for (size_t i = 0; i < k; i++)
            cd[i] = (double)c[i];
        glint_model_batch_f64(m, cd, (double)n, want, k); /* m->f64's values */

        for (int level = GLINT_SIMD_PORTABLE + 1; level < GLINT_SIMD_COUNT; level++) {
            if (!glint_simd_supported((glint_simd)level))
                continue;
            glint_model_batch_simd((glint_simd)level, m, c, n, other, k);
            if (memcmp(other, got, k * sizeof *got) != 0)
                for (size_t i = 0; i < k; i++)
                    if (memcmp(&other[i], &got[i], sizeof *got) != 0)
                        fail_report(&s->failures, glint_simd_name((glint_simd)level), m->name,
                                    n, c[i], other[i], (double)got[i]);
        }

        for (size_t i = 0; i < k; i++) {
            float g = got[i];
            double w = want[i];
            /* the fast form of test_ulp_error: both are finite in [0, 1] */
            double e = fabs((double)g - w) * test_float_inv_ulp(w);
            if (e > s->max_ulp) {
                s->max_ulp = e;
                s->worst_cos = c[i];
                s->got = g;
                s->want = w;
            }
            if (!(e <= bound))
                fail_report(&s->failures, "ULP bound", m->name, n, c[i], g, w);
            if (!(g >= 0.0f && g <= 1.0f))
                fail_report(&s->failures, "outside [0, 1]", m->name, n, c[i], g, w);
            if (g < prev && (double)(prev - g) > 2.0 * bound * test_float_ulp(prev))
                fail_report(&s->failures, "not monotone", m->name, n, c[i], g, (double)prev);
            if (identity && g != c[i])
                fail_report(&s->failures, "schlick n=1 != c", m->name, n, c[i], g, c[i]);
            prev = g;
        }
        for (size_t i = 0; i < k; i += scalar_stride) {
            float scalar = m->f32(m, c[i], n);
            if (memcmp(&scalar, &got[i], sizeof scalar) != 0)
                fail_report(&s->failures, "scalar != batch", m->name, n, c[i], scalar,
                            (double)got[i]);
        }
        s->checked += k;
    }
}

/* A stated bound covers the documented measurement and is less than twice
 * it (see the top). */
static int bound_is_tight(const glint_model *m)
{
    const glint_ulp_error *u = m->ulp;
    /* the forms that call the C library, held to it under glibc only */
    int exempt = m->id == GLINT_MODEL_PHONG || !glint_model_has_kernels(m);
#if defined(__GLIBC__)
    exempt = 0;
#endif
    if (u->bound >= u->max_ulp && (exempt || u->bound < 2.0 * u->max_ulp))
        return 1;
    printf("%-12s FAIL: stated bound %.4f ULP against %.4f measured: it must cover the "
           "measurement and stay below twice it\n",
           m->name, u->bound, u->max_ulp);
    return 0;
}

static int print_table(unsigned stride, const char *only)
{
    printf("/* measured with stride %u */\n", stride);
    for (size_t r = 0; r < glint_model_count(); r++) {
        const glint_model *m = glint_model_at(r);
        if (only ? strcmp(only, m->name) != 0 : !m->ulp)
            continue;
        sweep worst = {.max_ulp = -1.0};
        float worst_n = 0;
        for (size_t j = 0; j < TEST_ULP_EXPONENT_COUNT; j++) {
            sweep s;
            run_sweep(m, test_ulp_exponents[j], stride, INFINITY, &s);
            fprintf(stderr, "%-12s n=%-5g max %.4f ULP at c=%.9g\n", m->name,
                    (double)test_ulp_exponents[j], s.max_ulp, (double)s.worst_cos);
            if (s.max_ulp > worst.max_ulp) {
                worst = s;
                worst_n = test_ulp_exponents[j];
            }
        }
        /* rounded up: the bound must hold at the worst input itself */
        printf("X(\"%s\", %.4f, %.9gf, %.9gf, %.9gf, %.17g, BOUND) /* stated now: %.4f */\n",
               m->name, ceil(worst.max_ulp * 1e4) / 1e4, (double)worst.worst_cos,
               (double)worst_n, (double)worst.got, worst.want, m->ulp ? m->ulp->bound : NAN);
    }
    return 0;
}

int main(int argc, char **argv)
{
    unsigned stride = test_stride("GLINT_TEST_STRIDE");
    unsigned phong_stride = test_stride("GLINT_TEST_PHONG_STRIDE");
    unsigned formula_stride = test_stride("GLINT_TEST_FORMULA_STRIDE");
    scalar_stride = test_stride("GLINT_TEST_SCALAR_STRIDE");
    if (argc >= 2 && argc <= 3 && strcmp(argv[1], "--print") == 0)
        return print_table(stride, argc == 3 ? argv[2] : NULL);
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: test_ulp N [MODEL] | test_ulp --print [MODEL]\n");
        return 2;
    }
    float n = strtof(argv[1], NULL);
    int failed = 0, found = 0;
#if defined(__GLIBC__)
    printf("C library: glibc %d.%d (powf, expf, acosf documented within %.0f ulp)\n",
           __GLIBC__, __GLIBC_MINOR__, GLINT_LIBM_MAX_ULP);
#else
    printf("C library: not glibc (powf, expf, acosf assumed within %.0f ULP)\n",
           GLINT_LIBM_MAX_ULP);
#endif
    int levels = 0;
    printf("levels compared with portable:");
    for (int level = GLINT_SIMD_PORTABLE + 1; level < GLINT_SIMD_COUNT; level++)
        if (glint_simd_supported((glint_simd)level)) {
            printf(" %s", glint_simd_name((glint_simd)level));
            levels++;
        }
    printf("%s\n", levels ? "" : " none here");
    for (size_t r = 0; r < glint_model_count(); r++) {
        const glint_model *m = glint_model_at(r);
        if ((argc == 3 && strcmp(argv[2], m->name) != 0) || !m->ulp)
            continue;
        found = 1;
        if (!bound_is_tight(m))
            failed = 1;
        sweep s;
        unsigned k = stride;
        if (m->id == GLINT_MODEL_PHONG && phong_stride > k)
            k = phong_stride;
        if (!glint_model_has_kernels(m) && formula_stride > k)
            k = formula_stride;
        run_sweep(m, n, k, m->ulp->bound, &s);
        char how[96] = "every float in [0, 1]";
        if (k > 1)
            snprintf(how, sizeof how, "SAMPLED: every %u-th float in [0, 1]", k);
        if (scalar_stride > 1)
            snprintf(how + strlen(how), sizeof how - strlen(how), " (scalar: every %u-th)",
                     scalar_stride);
        printf("%-12s n=%-6g %s, %llu inputs, max %.4f ULP (bound %.4f) at c=%.9g: %s\n",
               m->name, (double)n, how, s.checked, s.max_ulp, m->ulp->bound,
               (double)s.worst_cos, s.failures ? "FAIL" : "ok");
        if (s.failures) {
            printf("  %llu failing checks\n", s.failures);
            failed = 1;
        }
    }
    if (!found) {
        fprintf(stderr, "test_ulp: unknown model '%s'\n", argv[2]);
        return 2;
    }
    return failed;
}
