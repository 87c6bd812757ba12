/* The integer forms' error over every input (glint_fixed_measure,
 * glint_fixed_sweep): closed forms where the integer function is c itself,
 * a brute-force computation of every metric written here from the
 * definitions (docs/METRICS.md, "Integer forms"), the divide variants
 * against an exact rational computation in 128-bit integers, and the
 * refusals. About a second. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/analysis.h"
#include "glint/fixed.h"

#define ONE 65536

__extension__ typedef unsigned __int128 u128;
#define PI 3.14159265358979323846

static glint_fixed_form form_of(glint_fixed_kind kind, glint_fixed_divider divider)
{
    glint_fixed_form f;
    memset(&f, 0, sizeof f);
    f.kind = kind;
    f.divider = divider;
    return f;
}

static glint_fixed_form lut_form(unsigned w)
{
    glint_fixed_form f = form_of(GLINT_FIXED_LUT256, GLINT_FIXED_DIVIDE);
    f.entry_bits = w;
    return f;
}

static glint_fixed_error measure_one(const glint_fixed_form *f, uint32_t n)
{
    glint_q16_lobe lobe;
    glint_error err;
    assert_int_equal(glint_q16_lobe_prepare(f, n, &lobe, &err), GLINT_OK);
    glint_fixed_error e;
    assert_int_equal(glint_fixed_measure(&lobe, 1, &e, &err), GLINT_OK);
    return e;
}

/* c^n by repeated squaring: not the C library's pow. */
static double power(double c, uint32_t n)
{
    double r = 1.0, b = c;
    for (; n; n >>= 1) {
        if (n & 1u)
            r *= b;
        b *= b;
    }
    return r;
}

/* The f64 formula of each form, from glint/fixed.h's definitions. */
static double formula(const glint_fixed_form *f, uint32_t n, uint32_t i)
{
    double c = i / 65536.0, x = 1.0 - c, dn = (double)n;
    switch (f->kind) {
    case GLINT_FIXED_SCHLICK: return c / (c + dn * x);
    case GLINT_FIXED_SCHLICK_MOD: return c / (c + dn * x * (1.5 + 0.5 * c));
    case GLINT_FIXED_SCHLICK2: return c / (c + dn * x * (1.0 + 0.5 * (dn - 1.0) * x));
    case GLINT_FIXED_POW_TRUNC: { /* lyon: m = 4, a = n / 4 */
        double b = 1.0 - dn / 4.0 * x;
        b = b > 0.0 ? b * b : 0.0;
        return b * b;
    }
    default: {
        if (i >= ONE)
            return 1.0;
        uint32_t k = i / 256u;
        double lo = power(k / 256.0, n), hi = power((k + 1) / 256.0, n);
        return lo + (hi - lo) * ((i % 256u) / 256.0);
    }
    }
}

typedef struct brute {
    double max_lsb, epi, att, tail, max_abs, rms, energy, half, extent;
} brute;

/* Where f falls to level, from c = 1 down: the angle in degrees. */
static double fall_angle(const double *f, double level)
{
    for (int i = ONE; i >= 0; i--) {
        if (f[i] > level)
            continue;
        if (i == ONE)
            return 0.0;
        double c = (i + (level - f[i]) / (f[i + 1] - f[i])) / 65536.0;
        return acos(c) * 180.0 / PI;
    }
    return 90.0;
}

static brute brute_force(const glint_fixed_form *form, uint32_t n)
{
    glint_q16_lobe lobe;
    assert_int_equal(glint_q16_lobe_prepare(form, n, &lobe, NULL), GLINT_OK);
    static double f[ONE + 1];
    brute b;
    memset(&b, 0, sizeof b);
    double sq = 0.0, sum = 0.0;
    for (int i = 0; i <= ONE; i++) {
        uint32_t q = glint_q16_lobe_eval(&lobe, i);
        f[i] = q / 65536.0;
        double r = power(i / 65536.0, n), d = fabs(f[i] - r);
        double lsb = fabs((double)q - 65536.0 * formula(form, n, (uint32_t)i));
        b.max_lsb = fmax(b.max_lsb, lsb);
        if (r >= 0.6)
            b.epi = fmax(b.epi, d / r);
        if (r >= 1.0 / 255.0 && r <= 0.6)
            b.att = fmax(b.att, d);
        if (r <= 1.0 / 255.0)
            b.tail = fmax(b.tail, f[i]);
        b.max_abs = fmax(b.max_abs, d);
        /* the trapezoid rule's weights: half at both ends */
        double w = (i == 0 || i == ONE) ? 0.5 : 1.0;
        sq += w * (f[i] - r) * (f[i] - r);
        sum += w * f[i];
    }
    b.rms = sqrt(sq / 65536.0);
    b.energy = (n + 1.0) * sum / 65536.0;
    b.half = fall_angle(f, 0.5);
    b.extent = fall_angle(f, 1.0 / 255.0);
    return b;
}

static void schlick_at_n1_is_c_itself(void **state)
{
    (void)state;
    glint_fixed_form f = form_of(GLINT_FIXED_SCHLICK, GLINT_FIXED_DIVIDE);
    glint_q16_lobe lobe;
    assert_int_equal(glint_q16_lobe_prepare(&f, 1, &lobe, NULL), GLINT_OK);
    for (int32_t c = 0; c <= ONE; c++)
        assert_int_equal(glint_q16_lobe_eval(&lobe, c), c);
    glint_fixed_error e = measure_one(&f, 1);
    assert_true(e.max_lsb == 0.0);
    assert_true(e.metrics.max_abs == 0.0);
    assert_true(e.metrics.epi_max_rel == 0.0);
    assert_true(e.metrics.att_max_abs == 0.0);
    assert_true(e.metrics.rms == 0.0);
    /* the largest input with c <= 1/255: floor(65536 / 255) = 257 */
    assert_true(e.metrics.tail_max == 257.0 / 65536.0);
    /* the trapezoid rule is exact for f = c: 2 * 1/2 */
    assert_true(fabs(e.metrics.energy_ratio - 1.0) < 1e-12);
    /* f = 0.5 at c = 1/2 exactly, f = 1/255 between two inputs on the line f = c */
    assert_true(fabs(e.metrics.half_width_deg - 60.0) < 1e-9);
    assert_true(fabs(e.metrics.extent_deg - acos(1.0 / 255.0) * 180.0 / PI) < 1e-9);
}

static void metrics_match_a_brute_force(void **state)
{
    (void)state;
    const glint_fixed_form lyon = {.kind = GLINT_FIXED_POW_TRUNC, .pow_squarings = 2,
                                   .pow_m_set = 1};
    const struct {
        glint_fixed_form form;
        uint32_t n;
    } cases[] = {
        {form_of(GLINT_FIXED_SCHLICK_MOD, GLINT_FIXED_DIVIDE), 37},
        {form_of(GLINT_FIXED_SCHLICK2, GLINT_FIXED_NEWTON), 500},
        {form_of(GLINT_FIXED_SCHLICK, GLINT_FIXED_NEWTON), 3},
        {lyon, 64},
        {lut_form(12), 1000},
        {lut_form(16), 20},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        glint_fixed_error e = measure_one(&cases[k].form, cases[k].n);
        brute b = brute_force(&cases[k].form, cases[k].n);
        const glint_metrics *m = &e.metrics;
        printf("case %zu: n = %u, max_lsb %.6f, max_abs %.6f\n", k, cases[k].n, e.max_lsb,
               m->max_abs);
        assert_true(fabs(e.max_lsb - b.max_lsb) < 1e-6);
        assert_true(fabs(m->epi_max_rel - b.epi) < 1e-12);
        assert_true(fabs(m->att_max_abs - b.att) < 1e-12);
        assert_true(fabs(m->tail_max - b.tail) < 1e-12);
        assert_true(fabs(m->max_abs - b.max_abs) < 1e-12);
        assert_true(fabs(m->rms - b.rms) <= 1e-9 * b.rms + 1e-15);
        assert_true(fabs(m->energy_ratio - b.energy) <= 1e-9 * b.energy);
        assert_true(fabs(m->half_width_deg - b.half) < 1e-9);
        assert_true(fabs(m->extent_deg - b.extent) < 1e-9);
        /* the worst input is where the implementation error is */
        assert_true(e.worst_c >= 0 && e.worst_c <= ONE);
        assert_true(fabs(fabs((double)e.got - e.want) - e.max_lsb) < 1e-9);
    }
}

static void sweep_is_measure_for_any_thread_count(void **state)
{
    (void)state;
    const glint_fixed_form forms[] = {
        form_of(GLINT_FIXED_SCHLICK_MOD, GLINT_FIXED_DIVIDE),
        form_of(GLINT_FIXED_SCHLICK2, GLINT_FIXED_NEWTON),
        {.kind = GLINT_FIXED_POW_TRUNC, .pow_squarings = 3, .pow_m_set = 1},
        lut_form(10),
    };
    const uint32_t n[] = {1, 7, 100, 4096};
    enum { F = 4, N = 4 };
    glint_fixed_error by_measure[F * N], swept[2][F * N];
    for (size_t i = 0; i < F; i++)
        for (size_t j = 0; j < N; j++)
            by_measure[i * N + j] = measure_one(&forms[i], n[j]);
    for (unsigned t = 1; t <= 2; t++) {
        glint_fixed_sweep_desc d = {.forms = forms, .form_count = F, .n = n, .n_count = N,
                                    .threads = t};
        assert_int_equal(glint_fixed_sweep(&d, swept[t - 1], NULL), GLINT_OK);
    }
    for (size_t k = 0; k < F * N; k++)
        for (int t = 0; t < 2; t++) {
            const glint_fixed_error *a = &by_measure[k], *b = &swept[t][k];
            assert_true(a->max_lsb == b->max_lsb);
            assert_int_equal(a->worst_c, b->worst_c);
            assert_int_equal(a->got, b->got);
            assert_true(a->want == b->want);
            for (int m = 0; m < GLINT_METRIC_COUNT; m++)
                assert_true(glint_metrics_value(&a->metrics, (glint_metric)m) ==
                            glint_metrics_value(&b->metrics, (glint_metric)m));
        }
}

/* N and D of glint/fixed.h, written out again, in 128 bits. */
static void exact_rational(glint_fixed_kind kind, uint64_t c, uint64_t n, u128 *num,
                           u128 *den)
{
    u128 x = ONE - c, C = c, Nn = n;
    if (kind == GLINT_FIXED_SCHLICK) {
        *num = C;
        *den = C + Nn * x;
    } else if (kind == GLINT_FIXED_SCHLICK_MOD) {
        *num = C * 131072u;
        *den = C * 131072u + Nn * x * (3u * 65536u + C);
    } else {
        *num = C * 131072u;
        *den = C * 131072u + Nn * x * 131072u + Nn * (Nn - 1) * x * x;
    }
}

static void divide_is_within_half_an_lsb(void **state)
{
    (void)state;
    const glint_fixed_kind kinds[] = {GLINT_FIXED_SCHLICK, GLINT_FIXED_SCHLICK_MOD,
                                      GLINT_FIXED_SCHLICK2};
    const uint32_t n[] = {1, 2, 3, 10, 100, 513, 1000, 4096};
    for (size_t k = 0; k < 3; k++)
        for (size_t j = 0; j < sizeof n / sizeof n[0]; j++) {
            glint_fixed_form f = form_of(kinds[k], GLINT_FIXED_DIVIDE);
            glint_q16_lobe lobe;
            assert_int_equal(glint_q16_lobe_prepare(&f, n[j], &lobe, NULL), GLINT_OK);
            /* |q - 2^16 N / D| <= 1/2 exactly: |2 (2^16 N - q D)| <= D */
            for (int32_t c = 1; c <= ONE; c++) {
                u128 num, den, q = glint_q16_lobe_eval(&lobe, c);
                exact_rational(kinds[k], (uint64_t)c, n[j], &num, &den);
                u128 a = num * 65536u, b = q * den;
                u128 diff = a > b ? a - b : b - a;
                if (2 * diff > den)
                    fail_msg("%s n = %u c = %d: q = %u is more than half an LSB away",
                             glint_fixed_kind_name(kinds[k]), n[j], c, (unsigned)q);
            }
            /* and against the f64 formula, whose own rounding is far below 1e-6 LSB */
            glint_fixed_error e = measure_one(&f, n[j]);
            assert_true(e.max_lsb <= 0.5 + 1e-6);
            /* the reciprocal table and one Newton step: below 0.8 LSB */
            glint_fixed_form nf = form_of(kinds[k], GLINT_FIXED_NEWTON);
            assert_true(measure_one(&nf, n[j]).max_lsb < 0.8);
        }
    /* a tie (2^16 N / D halfway between two integers) is exactly half an LSB */
    glint_fixed_form tie = form_of(GLINT_FIXED_SCHLICK, GLINT_FIXED_DIVIDE);
    assert_true(measure_one(&tie, 513).max_lsb == 0.5);
    /* the largest Newton error over n = 1 .. 1000 (docs/METRICS.md): schlick at n = 145 */
    glint_fixed_form nf = form_of(GLINT_FIXED_SCHLICK, GLINT_FIXED_NEWTON);
    double worst = measure_one(&nf, 145).max_lsb;
    assert_true(worst > 0.79 && worst < 0.8);
}

static void refusals(void **state)
{
    (void)state;
    glint_error err;
    glint_q16_lobe lobe;
    glint_fixed_form f = form_of(GLINT_FIXED_SCHLICK_MOD, GLINT_FIXED_DIVIDE);
    assert_int_equal(glint_q16_lobe_prepare(&f, 0, &lobe, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "n = 0"));
    assert_int_equal(glint_q16_lobe_prepare(&f, 4097, &lobe, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_q16_lobe_prepare(&f, 4096, &lobe, &err), GLINT_OK);
    glint_fixed_form w7 = lut_form(7), w25 = lut_form(25);
    assert_int_equal(glint_q16_lobe_prepare(&w7, 10, &lobe, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_q16_lobe_prepare(&w25, 10, &lobe, &err), GLINT_ERR_DOMAIN);
    glint_fixed_form m512 = {.kind = GLINT_FIXED_POW_TRUNC, .pow_squarings = 9, .pow_m_set = 1};
    assert_int_equal(glint_q16_lobe_prepare(&m512, 10, &lobe, &err), GLINT_ERR_DOMAIN);
    glint_fixed_form big_a = {.kind = GLINT_FIXED_POW_TRUNC, .a_scale = 1e6};
    assert_int_equal(glint_q16_lobe_prepare(&big_a, 10, &lobe, &err), GLINT_ERR_DOMAIN);
    glint_fixed_form bad_kind = {.kind = GLINT_FIXED_KIND_COUNT};
    assert_int_equal(glint_q16_lobe_prepare(&bad_kind, 10, &lobe, &err), GLINT_ERR_INVALID);

    /* m of a pow-trunc model must be 2^j; a model without a form is named */
    glint_model *copy;
    assert_int_equal(glint_model_copy(glint_model_find("pow-trunc"), &copy, &err), GLINT_OK);
    assert_int_equal(glint_model_set_param(copy, "m", 3.0, &err), GLINT_OK);
    glint_fixed_form out;
    assert_int_equal(glint_fixed_form_of(copy, GLINT_FIXED_DIVIDE, &out, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_model_set_param(copy, "m", 8.0, &err), GLINT_OK);
    assert_int_equal(glint_fixed_form_of(copy, GLINT_FIXED_DIVIDE, &out, &err), GLINT_OK);
    assert_int_equal(out.pow_squarings, 3);
    glint_model_free(copy);
    assert_int_equal(glint_fixed_form_of(glint_model_find("sg"), GLINT_FIXED_DIVIDE, &out, &err),
                     GLINT_ERR_UNSUPPORTED);
    assert_non_null(strstr(err.message, "sg"));

    /* the sweep refuses before it measures */
    const uint32_t n[] = {10, 0};
    glint_fixed_error e[2];
    glint_fixed_sweep_desc d = {.forms = &f, .form_count = 1, .n = n, .n_count = 2};
    assert_int_equal(glint_fixed_sweep(&d, e, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_fixed_measure(NULL, 1, e, &err), GLINT_ERR_INVALID);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(schlick_at_n1_is_c_itself),
        cmocka_unit_test(metrics_match_a_brute_force),
        cmocka_unit_test(sweep_is_measure_for_any_thread_count),
        cmocka_unit_test(divide_is_within_half_an_lsb),
        cmocka_unit_test(refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
