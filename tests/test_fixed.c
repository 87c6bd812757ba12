/* The integer forms (glint/fixed.h) against references computed here: the
 * published formulas as exact rationals in 128-bit integers (the divide
 * variants must be their correctly rounded value), the f64 formulas with the
 * error bounds the header states, tables built here with long double, the
 * domain rules, batch against scalar, and the model made from a form. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/glint.h"
#include "testutil.h"

#define S 65536

/* Exponents: the ends, powers of two and their neighbours, the usual ones. */
static const uint32_t test_n[] = {1, 2, 3, 5, 10, 50, 100, 255, 256, 257, 1000, 2047, 4095, 4096};
#define TEST_N_COUNT (sizeof test_n / sizeof test_n[0])

__extension__ typedef unsigned __int128 u128; /* gcc and clang, 64-bit targets */

/* The printed formulas (not the stable forms the library computes) with
 * c = C / S, multiplied through by 2 S^2: f = num / den exactly. */
static void printed_rational(glint_fixed_kind kind, u128 c, u128 n, u128 *num, u128 *den)
{
    u128 s = S;
    *num = 2 * s * c;
    switch (kind) {
    case GLINT_FIXED_SCHLICK: /* c / (n - n c + c) */
        *den = 2 * n * s * s - 2 * n * s * c + 2 * s * c;
        return;
    case GLINT_FIXED_SCHLICK_MOD: /* c / (0.5 n (1 - c^2) + n - n c + c) */
        *den = n * (s * s - c * c) + 2 * n * s * s - 2 * n * s * c + 2 * s * c;
        return;
    default: /* schlick2: c / (n - n c + c + 0.5 n (n - 1) (1 - c)^2) */
        *den = 2 * n * s * s - 2 * n * s * c + 2 * s * c + n * (n - 1) * (s - c) * (s - c);
        return;
    }
}

/* round(S num / den), ties up, and S num / den itself. */
static uint32_t rounded(u128 num, u128 den)
{
    return (uint32_t)((2 * S * num + den) / (2 * den));
}

static double exact(u128 num, u128 den)
{
    return (double)(S * num) / (double)den;
}

static const glint_fixed_kind rational_kinds[] = {GLINT_FIXED_SCHLICK, GLINT_FIXED_SCHLICK_MOD,
                                                  GLINT_FIXED_SCHLICK2};

static uint32_t (*const divide_fn[])(int32_t, uint32_t) = {
    glint_schlick_q16, glint_schlick_mod_q16, glint_schlick2_q16};
static uint32_t (*const newton_fn[])(int32_t, uint32_t) = {
    glint_schlick_q16_newton, glint_schlick_mod_q16_newton, glint_schlick2_q16_newton};

static void prepare(glint_fixed_form form, uint32_t n, glint_q16_lobe *l)
{
    glint_error err;
    assert_int_equal(glint_q16_lobe_prepare(&form, n, l, &err), GLINT_OK);
}

/* Every input at every test exponent: the divide variant is the correctly
 * rounded printed formula. */
static void test_divide_is_correctly_rounded(void **state)
{
    (void)state;
    for (size_t k = 0; k < 3; k++)
        for (size_t j = 0; j < TEST_N_COUNT; j++)
            for (int32_t c = 0; c <= S; c++) {
                u128 num, den;
                printed_rational(rational_kinds[k], (u128)c, test_n[j], &num, &den);
                uint32_t want = rounded(num, den), got = divide_fn[k](c, test_n[j]);
                if (got != want)
                    fail_msg("%s n = %u c = %d: %u, want %u", glint_fixed_kind_name(rational_kinds[k]),
                             test_n[j], c, got, want);
            }
}

/* The stable integers of the header are the printed formula: N / D equals
 * num / den (cross-multiplied exactly). */
static void test_stable_integers_equal_printed_formula(void **state)
{
    (void)state;
    for (size_t k = 0; k < 3; k++)
        for (size_t j = 0; j < TEST_N_COUNT; j++)
            for (int32_t c = 0; c <= S; c += 7) {
                uint64_t nn, dd;
                u128 num, den;
                glint_fixed_rational(rational_kinds[k], c, test_n[j], &nn, &dd);
                printed_rational(rational_kinds[k], (u128)c, test_n[j], &num, &den);
                assert_true((u128)nn * den == num * (u128)dd);
                assert_true(nn <= dd);
            }
}

/* The newton variant: under 1 LSB from the exact value (the header's
 * bound; measured 0.79), never above 1, and exactly 1 at c = 1. */
static void test_newton_within_one_lsb(void **state)
{
    (void)state;
    double worst = 0.0;
    for (size_t k = 0; k < 3; k++)
        for (size_t j = 0; j < TEST_N_COUNT; j++)
            for (int32_t c = 0; c <= S; c++) {
                u128 num, den;
                printed_rational(rational_kinds[k], (u128)c, test_n[j], &num, &den);
                uint32_t got = newton_fn[k](c, test_n[j]);
                double e = fabs((double)got - exact(num, den));
                worst = e > worst ? e : worst;
                if (!(e < 1.0) || got > S)
                    fail_msg("%s newton n = %u c = %d: %u, exact %.6f",
                             glint_fixed_kind_name(rational_kinds[k]), test_n[j], c, got,
                             exact(num, den));
            }
    assert_true(worst > 0.5); /* it is not the correctly rounded form */
}

/* c <= 0 gives 0, c >= 1 gives exactly 1, n is clamped into [1, 4096]. */
static void test_domain_rules(void **state)
{
    (void)state;
    const int32_t low[] = {INT32_MIN, -65536, -1, 0};
    const int32_t high[] = {S, S + 1, 2 * S, INT32_MAX};
    glint_fixed_form forms[] = {
        {.kind = GLINT_FIXED_SCHLICK},
        {.kind = GLINT_FIXED_SCHLICK_MOD, .divider = GLINT_FIXED_NEWTON},
        {.kind = GLINT_FIXED_SCHLICK2},
        {.kind = GLINT_FIXED_SCHLICK2, .divider = GLINT_FIXED_NEWTON},
        {.kind = GLINT_FIXED_POW_TRUNC},
        {.kind = GLINT_FIXED_LUT256, .entry_bits = 12},
    };
    for (size_t f = 0; f < sizeof forms / sizeof forms[0]; f++)
        for (size_t j = 0; j < TEST_N_COUNT; j++) {
            glint_q16_lobe l;
            prepare(forms[f], test_n[j], &l);
            for (size_t i = 0; i < 4; i++) {
                assert_int_equal(glint_q16_lobe_eval(&l, high[i]), S);
                if (forms[f].kind != GLINT_FIXED_POW_TRUNC || low[i] < 0)
                    assert_int_equal(glint_q16_lobe_eval(&l, low[i]), 0);
            }
        }
    for (size_t k = 0; k < 3; k++)
        for (int32_t c = 0; c <= S; c += 97) {
            assert_int_equal(divide_fn[k](c, 0), divide_fn[k](c, 1));
            assert_int_equal(divide_fn[k](c, 5000), divide_fn[k](c, 4096));
            assert_int_equal(newton_fn[k](c, UINT32_MAX), newton_fn[k](c, 4096));
        }
}

/* The reciprocal table is round(4096 / (1 + (i + 0.5) / 256)). */
static void test_recip_table(void **state)
{
    (void)state;
    const uint16_t *t = glint_fixed_recip_table();
    for (int i = 0; i < 256; i++) {
        double want = 4096.0 / (1.0 + (i + 0.5) / 256.0);
        assert_true(fabs(t[i] - want) <= 0.5);
        assert_true(t[i] < 4096 && t[i] > 2048);
    }
}

/* pow-trunc: within the bound that the roundings add up to against the f64
 * formula: A and t each 0.5 LSB, then each squaring doubles the error and
 * adds 0.5: 1.5 2^j - 0.5 LSB after j squarings. */
static void test_pow_trunc_bound(void **state)
{
    (void)state;
    for (unsigned j = 0; j <= 4; j++)
        for (size_t k = 0; k < TEST_N_COUNT; k += 2) {
            glint_fixed_form f = {.kind = GLINT_FIXED_POW_TRUNC, .pow_squarings = j,
                                  .pow_m_set = 1, .a_scale = 0.9};
            glint_q16_lobe l;
            prepare(f, test_n[k], &l);
            double a = 0.9 * test_n[k] / (double)(1u << j), bound = 1.5 * (1u << j) - 0.5;
            assert_true(fabs(l.a - a) < 1e-12);
            for (int32_t c = 0; c <= S; c += 3) {
                double b = 1.0 - a * (1.0 - c / 65536.0);
                double want = 65536.0 * pow(b > 0.0 ? b : 0.0, (double)(1u << j));
                uint32_t got = glint_q16_lobe_eval(&l, c);
                if (!(fabs(got - want) <= bound))
                    fail_msg("pow-trunc j = %u n = %u c = %d: %u, want %.4f", j, test_n[k], c,
                             got, want);
            }
        }
}

/* lyon's form is pow-trunc with m = 4 and A = 16384 n exactly. */
static void test_lyon_form(void **state)
{
    (void)state;
    glint_fixed_form f;
    glint_error err;
    assert_int_equal(glint_fixed_form_of(glint_model_find("lyon"), GLINT_FIXED_DIVIDE, &f, &err),
                     GLINT_OK);
    assert_int_equal(f.kind, GLINT_FIXED_POW_TRUNC);
    glint_q16_lobe l;
    prepare(f, 100, &l);
    assert_int_equal(l.pow_squarings, 2);
    assert_int_equal(l.pow_a, 16384u * 100u);
    for (int32_t c = 0; c <= S; c += 11)
        assert_int_equal(glint_q16_lobe_eval(&l, c), glint_pow_trunc_q16(c, 16384u * 100u, 2));
    /* the family with m = 8 */
    glint_model *m;
    assert_int_equal(glint_model_parse_with("pow-trunc", (glint_param_value[]){{"m", 8.0}}, 1, &m,
                                            &err),
                     GLINT_OK);
    assert_int_equal(glint_fixed_form_of(m, GLINT_FIXED_DIVIDE, &f, &err), GLINT_OK);
    prepare(f, 64, &l);
    assert_int_equal(l.pow_squarings, 3);
    assert_int_equal(l.pow_a, 8u * 65536u); /* a = n / m = 8 */
    glint_model_free(m);
    assert_int_equal(glint_model_parse_with("pow-trunc", (glint_param_value[]){{"m", 3.0}}, 1, &m,
                                            &err),
                     GLINT_OK);
    assert_int_equal(glint_fixed_form_of(m, GLINT_FIXED_DIVIDE, &f, &err), GLINT_ERR_DOMAIN);
    glint_model_free(m);
}

/* pow-trunc's a: a number, or defined without n, is one lobe at every n;
 * defined in n (directly or through another parameter), checked per n. */
static void test_pow_trunc_a_and_n(void **state)
{
    (void)state;
    static const struct {
        const char *spec;
        int uses_n;
    } cases[] = {
        {"pow-trunc", 1}, /* a = n / m */
        {"pt = max(0, 1 - a (1 - c))^m ; m = 8, a = 3", 0},
        {"pt = max(0, 1 - a (1 - c))^m ; m = 8, b = 2, a = 3 b", 0},
        {"pt = max(0, 1 - a (1 - c))^m ; m = 8, b = n / 2, a = b - 1", 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glint_model *m = test_model_parse(cases[i].spec);
        glint_fixed_form f;
        glint_error err;
        assert_int_equal(glint_fixed_form_of(m, GLINT_FIXED_DIVIDE, &f, &err), GLINT_OK);
        int ia = glint_model_param_index(m, "a");
        assert_true(ia >= 0);
        assert_int_equal(glint_model_param_uses_exponent(m, (size_t)ia), cases[i].uses_n);
        assert_int_equal(glint_fixed_form_uses_exponent(&f), cases[i].uses_n);
        glint_model_free(m);
    }
    /* b = n / 2, a = b - 1 is -0.5 at n = 1 and 49 at n = 100: the model is
     * made, NaN at n = 1 and the form at n = 100 */
    glint_model *m = test_model_parse(cases[3].spec), *fx;
    glint_fixed_form f;
    glint_error err;
    assert_int_equal(glint_fixed_form_of(m, GLINT_FIXED_DIVIDE, &f, &err), GLINT_OK);
    assert_int_equal(glint_model_fixed(&f, &fx, &err), GLINT_OK);
    assert_true(isnan(fx->f64(fx, 0.5, 1.0)));
    glint_q16_lobe l;
    prepare(f, 100, &l);
    assert_int_equal(l.pow_a, 49u * 65536u);
    assert_true(fx->f64(fx, 0.5, 100.0) == glint_q16_lobe_eval(&l, S / 2) / 65536.0);
    glint_model_free(fx);
    /* a = -1, a number: refused once, by the model's name, with no n */
    glint_model *bad = test_model_parse("pt = max(0, 1 - a (1 - c))^m ; m = 8, a = -1");
    assert_int_equal(glint_fixed_form_of(bad, GLINT_FIXED_DIVIDE, &f, &err), GLINT_OK);
    assert_int_equal(glint_model_fixed(&f, &fx, &err), GLINT_ERR_DOMAIN);
    assert_string_equal(err.message,
                        "pt: a = -1: the integer form takes a in [0, 65536) (Q16.16)");
    glint_model_free(bad);
    glint_model_free(m);
}

/* lut256 against a table built here (long double), interpolated as the
 * header states, and within 0.5 2^(16 - w) + 0.5 LSB of the exact
 * interpolation. */
static void test_lut256_table(void **state)
{
    (void)state;
    const unsigned widths[] = {8, 12, 16, 24};
    for (size_t wi = 0; wi < 4; wi++)
        for (size_t k = 0; k < TEST_N_COUNT; k += 3) {
            unsigned w = widths[wi];
            uint32_t n = test_n[k];
            glint_fixed_form f = {.kind = GLINT_FIXED_LUT256, .entry_bits = w};
            glint_q16_lobe l;
            prepare(f, n, &l);
            uint64_t v[257];
            for (int i = 0; i < 256; i++)
                v[i] = (uint64_t)llroundl(ldexpl(powl(i / 256.0L, (long double)n), (int)w));
            v[256] = (uint64_t)1 << w;
            double bound = 0.5 * ldexp(1.0, 16 - (int)w) + 0.5;
            for (int32_t c = 0; c < S; c++) {
                uint32_t i = (uint32_t)c >> 8, t = (uint32_t)c & 255u;
                uint64_t y = 256 * v[i] + (v[i + 1] - v[i]) * t;
                uint32_t want = w == 8 ? (uint32_t)y
                                       : (uint32_t)((y + ((uint64_t)1 << (w - 9))) >> (w - 8));
                uint32_t got = glint_q16_lobe_eval(&l, c);
                if (got != want)
                    fail_msg("lut256:%u n = %u c = %d: %u, want %u", w, n, c, got, want);
                long double lo = powl(i / 256.0L, (long double)n),
                            hi = powl((i + 1) / 256.0L, (long double)n);
                double ideal = (double)(65536.0L * (lo + (hi - lo) * (t / 256.0L)));
                assert_true(fabs(got - ideal) <= bound);
                assert_true(fabs(65536.0 * glint_q16_lobe_formula(&l, c / 65536.0) - ideal) < 1e-6);
            }
        }
}

/* The batch form is the scalar one, for every count 0..67, misaligned, and
 * in place. */
static void test_batch_equals_scalar(void **state)
{
    (void)state;
    glint_fixed_form forms[] = {
        {.kind = GLINT_FIXED_SCHLICK_MOD},
        {.kind = GLINT_FIXED_SCHLICK, .divider = GLINT_FIXED_NEWTON},
        {.kind = GLINT_FIXED_POW_TRUNC},
        {.kind = GLINT_FIXED_LUT256},
    };
    int32_t in[70];
    uint32_t out[70];
    for (size_t f = 0; f < sizeof forms / sizeof forms[0]; f++) {
        glint_q16_lobe l;
        prepare(forms[f], 37, &l);
        for (size_t count = 0; count <= 67; count++) {
            for (size_t i = 0; i < 70; i++)
                in[i] = (int32_t)(i * 1031u) - 2000;
            memset(out, 0xAB, sizeof out);
            glint_q16_lobe_batch(&l, in + 1, out + 1, count);
            for (size_t i = 0; i < count; i++)
                assert_int_equal(out[1 + i], glint_q16_lobe_eval(&l, in[1 + i]));
            assert_int_equal(out[1 + count], 0xABABABABu); /* nothing past the end */
            glint_q16_lobe_batch(&l, in, (uint32_t *)in, count);
            for (size_t i = 0; i < count; i++)
                assert_int_equal((uint32_t)in[i],
                                 glint_q16_lobe_eval(&l, (int32_t)(i * 1031u) - 2000));
        }
    }
}

static void test_prepare_refuses(void **state)
{
    (void)state;
    glint_q16_lobe l;
    glint_error err;
    glint_fixed_form f = {.kind = GLINT_FIXED_SCHLICK};
    assert_int_equal(glint_q16_lobe_prepare(&f, 0, &l, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "n = 0"));
    assert_int_equal(glint_q16_lobe_prepare(&f, 4097, &l, &err), GLINT_ERR_DOMAIN);
    f.kind = GLINT_FIXED_LUT256;
    f.entry_bits = 7;
    assert_int_equal(glint_q16_lobe_prepare(&f, 10, &l, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "7 bits"));
    f.entry_bits = 25;
    assert_int_equal(glint_q16_lobe_prepare(&f, 10, &l, &err), GLINT_ERR_DOMAIN);
    f = (glint_fixed_form){.kind = GLINT_FIXED_POW_TRUNC, .pow_squarings = 9};
    assert_int_equal(glint_q16_lobe_prepare(&f, 10, &l, &err), GLINT_ERR_DOMAIN);
    f = (glint_fixed_form){.kind = GLINT_FIXED_POW_TRUNC, .a_scale = -1.0};
    assert_int_equal(glint_q16_lobe_prepare(&f, 10, &l, &err), GLINT_ERR_DOMAIN);
    f = (glint_fixed_form){.kind = GLINT_FIXED_POW_TRUNC, .a_scale = 100.0};
    assert_int_equal(glint_q16_lobe_prepare(&f, 4096, &l, &err), GLINT_ERR_DOMAIN); /* a >= 65536 */
    f = (glint_fixed_form){.kind = (glint_fixed_kind)99};
    assert_int_equal(glint_q16_lobe_prepare(&f, 10, &l, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_q16_lobe_prepare(NULL, 10, &l, &err), GLINT_ERR_INVALID);
}

static void test_names(void **state)
{
    (void)state;
    glint_fixed_form f;
    glint_fixed_divider d;
    glint_error err;
    char buf[64];
    assert_int_equal(glint_fixed_lut_parse("lut256:12", &f, &err), GLINT_OK);
    assert_int_equal(f.entry_bits, 12);
    glint_fixed_form_label(&f, buf, sizeof buf);
    assert_string_equal(buf, "lut256:12");
    assert_int_equal(glint_fixed_lut_parse("lut256", &f, &err), GLINT_OK);
    assert_int_equal(f.entry_bits, 16);
    assert_int_equal(glint_fixed_lut_parse("lut256:7", &f, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_fixed_lut_parse("lut256:12x", &f, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_fixed_lut_parse("lut2560", &f, &err), GLINT_ERR_UNKNOWN_MODEL);
    assert_int_equal(glint_fixed_divider_parse("q16", &d, &err), GLINT_OK);
    assert_int_equal(d, GLINT_FIXED_DIVIDE);
    assert_int_equal(glint_fixed_divider_parse("q16-newton", &d, &err), GLINT_OK);
    assert_int_equal(d, GLINT_FIXED_NEWTON);
    assert_int_equal(glint_fixed_divider_parse("q8", &d, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "'q8'"));
    assert_int_equal(glint_fixed_form_of(glint_model_find("sg"), GLINT_FIXED_DIVIDE, &f, &err),
                     GLINT_ERR_UNSUPPORTED);
    assert_non_null(strstr(err.message, "sg"));
    assert_int_equal(
        glint_fixed_form_of(glint_model_find("schlick2"), GLINT_FIXED_NEWTON, &f, &err), GLINT_OK);
    assert_int_equal(f.kind, GLINT_FIXED_SCHLICK2);
    assert_int_equal(f.divider, GLINT_FIXED_NEWTON);
    glint_fixed_form_label(&f, buf, sizeof buf);
    assert_string_equal(buf, "schlick2 (newton)");
}

/* The model of a form: c rounded to the nearest input, n to the nearest
 * whole exponent; NaN stays NaN; its forms agree with each other. */
static void test_fixed_model(void **state)
{
    (void)state;
    glint_fixed_form f = {.kind = GLINT_FIXED_SCHLICK_MOD, .divider = GLINT_FIXED_NEWTON};
    glint_model *m;
    glint_error err;
    assert_int_equal(glint_model_fixed(&f, &m, &err), GLINT_OK);
    assert_string_equal(m->name, "schlick-mod q16-newton");
    assert_non_null(glint_model_fixed_form(m));
    assert_null(glint_model_fixed_form(glint_model_find("schlick-mod")));
    for (int32_t c = 0; c <= S; c += 13) {
        double x = c / 65536.0;
        double want = glint_schlick_mod_q16_newton(c, 20) / 65536.0;
        assert_true(m->f64(m, x, 20.0) == want);
        assert_true(m->f64(m, x + 0.4 / 65536.0, 19.6) == want); /* rounds to the same */
        assert_true(m->f32(m, (float)x, 20.0f) == (float)want);
    }
    assert_true(isnan(m->f64(m, NAN, 20.0)));
    assert_true(m->f64(m, -0.5, 20.0) == 0.0);
    assert_true(m->f64(m, 1.5, 20.0) == 1.0);
    float in[40], out[40];
    for (int i = 0; i < 40; i++)
        in[i] = (float)(i - 5) / 30.0f;
    in[3] = NAN;
    m->batch(m, in, 20.0f, out, 40);
    for (int i = 0; i < 40; i++)
        if (i == 3)
            assert_true(isnan(out[i]));
        else
            assert_true(out[i] == m->f32(m, in[i], 20.0f));
    glint_model *copy;
    assert_int_equal(glint_model_copy(m, &copy, &err), GLINT_OK);
    assert_true(copy->f64(copy, 0.9, 20.0) == m->f64(m, 0.9, 20.0));
    glint_model_free(copy);
    glint_model_free(m);
    f = (glint_fixed_form){.kind = GLINT_FIXED_LUT256, .entry_bits = 3};
    assert_int_equal(glint_model_fixed(&f, &m, &err), GLINT_ERR_DOMAIN);
    assert_null(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_divide_is_correctly_rounded),
        cmocka_unit_test(test_pow_trunc_a_and_n),
        cmocka_unit_test(test_stable_integers_equal_printed_formula),
        cmocka_unit_test(test_newton_within_one_lsb),
        cmocka_unit_test(test_domain_rules),
        cmocka_unit_test(test_recip_table),
        cmocka_unit_test(test_pow_trunc_bound),
        cmocka_unit_test(test_lyon_form),
        cmocka_unit_test(test_lut256_table),
        cmocka_unit_test(test_batch_equals_scalar),
        cmocka_unit_test(test_prepare_refuses),
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_fixed_model),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
