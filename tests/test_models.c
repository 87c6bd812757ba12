/* The model table, the f64 and f32 functions against independent long
 * double expressions of the printed formulas, the domain rules, the
 * properties every lobe must have, and the checked entry points. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "glint/glint.h"
#include "testutil.h"

/* The formulas exactly as DESIGN.md prints them, with the domain rules, in
 * long double: written separately from the library's rearranged forms. */
static long double formula_ld(glint_model_id id, long double c, long double n)
{
    if (isnan(c))
        return c;
    if (c < 0)
        return 0;
    if (c > 1)
        c = 1;
    switch (id) {
    case GLINT_MODEL_PHONG: return powl(c, n);
    case GLINT_MODEL_SCHLICK: return c / (n - n * c + c);
    case GLINT_MODEL_SCHLICK_MOD: return c / (0.5L * n * (1 - c * c) + n - n * c + c);
    case GLINT_MODEL_SG: return expl(n * (c - 1));
    case GLINT_MODEL_SCHLICK2:
        return c / (n - n * c + c + 0.5L * n * (n - 1) * (1 - c) * (1 - c));
    default: return NAN;
    }
}

/* points across the lobe, and the domain's edges */
static const double sample_cos[] = {
    0.0,  1e-30, 1e-6, 0.001, 0.1,   0.25,   0.5,      0.6,
    0.75, 0.9,   0.95, 0.99,  0.999, 0.9999, 0.999999, 1.0 - 0x1p-24,
    1.0,  -0.5,  1.5,  NAN,   -0.0,
};
static const double sample_n[] = {1, 2, 5, 10, 50, 100, 1000, 1e6, 0.5, 0.01, 3.7};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* cmocka's float comparison works in float; these checks need double. */
#define assert_near(got, want, tol)                                             \
    assert_near_at((double)(got), (double)(want), (double)(tol), #got, __LINE__)
static void assert_near_at(double got, double want, double tol, const char *expr, int line)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("line %d: %s = %.17g, want %.17g within %g", line, expr, got, want, tol);
}

static const glint_model *model(int id) { return glint_model_get((glint_model_id)id); }

static void table_rows_are_complete_and_in_id_order(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = model(id);
        assert_non_null(m);
        assert_int_equal(m->id, id);
        assert_true(m->name && m->name[0] && m->formula && m->formula[0]);
        assert_true(m->origin && m->origin[0]);
        assert_non_null(m->f64);
        assert_non_null(m->f32);
        assert_non_null(m->batch);
        assert_non_null(m->ulp);
        assert_ptr_equal(glint_model_find(m->name), m);
        for (int other = 0; other < id; other++) {
            assert_string_not_equal(model(other)->name, m->name);
            assert_int_not_equal(model(other)->color, m->color);
        }
    }
    assert_null(glint_model_get(GLINT_MODEL_COUNT));
    assert_null(glint_model_get((glint_model_id)-1));
    assert_null(glint_model_find("Schlick"));
    assert_null(glint_model_find(NULL));
    assert_ptr_equal(glint_model_get(GLINT_MODEL_REFERENCE), glint_model_find("phong"));
}

static void table_has_the_design_names(void **state)
{
    (void)state;
    static const char *const names[] = {"phong", "schlick", "schlick-mod", "sg", "schlick2"};
    assert_int_equal(COUNT(names), GLINT_MODEL_COUNT);
    for (size_t i = 0; i < COUNT(names); i++)
        assert_string_equal(model((int)i)->name, names[i]);
}

static void lookup_of_unknown_name_lists_the_valid_ones(void **state)
{
    (void)state;
    const glint_model *m = (const glint_model *)1;
    glint_error err;
    assert_int_equal(glint_model_lookup("blinn", &m, &err), GLINT_ERR_UNKNOWN_MODEL);
    assert_null(m);
    assert_int_equal(err.code, GLINT_ERR_UNKNOWN_MODEL);
    assert_non_null(strstr(err.message, "'blinn'"));
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        assert_non_null(strstr(err.message, model(id)->name));
    assert_int_equal(glint_model_lookup("sg", &m, NULL), GLINT_OK);
    assert_ptr_equal(m, model(GLINT_MODEL_SG));
}

static void f64_matches_the_printed_formula_in_long_double(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        for (size_t i = 0; i < COUNT(sample_cos); i++)
            for (size_t j = 0; j < COUNT(sample_n); j++) {
                double c = sample_cos[i], n = sample_n[j];
                long double want = formula_ld((glint_model_id)id, c, n);
                double got = model(id)->f64(c, n);
                double tol = 1e-13 * (double)fabsl(want) + 1e-300;
                if (isnan(want) ? !isnan(got) : !(fabs(got - (double)want) <= tol))
                    fail_msg("%s f64(c=%.17g, n=%g) = %.17g, long double formula %.17Lg",
                             model(id)->name, c, n, got, want);
            }
}

static void f32_matches_the_printed_formula_within_the_documented_bound(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        for (size_t i = 0; i < COUNT(sample_cos); i++)
            for (size_t j = 0; j < COUNT(sample_n); j++) {
                float c = (float)sample_cos[i], n = (float)sample_n[j];
                double want = (double)formula_ld((glint_model_id)id, c, n);
                float got = model(id)->f32(c, n);
                double e = test_ulp_error(got, want);
                if (!(e <= model(id)->ulp->max_ulp + 1e-3))
                    fail_msg("%s f32(c=%.9g, n=%g) = %.9g, formula %.17g: %.3f ULP > %.3f",
                             model(id)->name, (double)c, (double)n, (double)got, want, e,
                             model(id)->ulp->max_ulp);
            }
}

/* What each form must give at the domain's edges, computed from the rules. */
static double edge_expected(glint_model_id id, double c, double n)
{
    if (isnan(c))
        return NAN;
    if (c < 0)
        return 0.0;
    if (c >= 1)
        return 1.0;
    /* c = 0 (or -0): every rational and c^n give 0, sg gives exp(-n) */
    return id == GLINT_MODEL_SG ? exp(-n) : 0.0;
}

static void assert_same_value(const char *what, const glint_model *m, double c, double n,
                              double got, double want, double rel)
{
    int ok = isnan(want) ? isnan(got)
                         : fabs(got - want) <= rel * fabs(want) && !signbit(got) &&
                               !isnan(got);
    if (!ok)
        fail_msg("%s %s(c=%g, n=%g) = %.17g, want %.17g", what, m->name, c, n, got, want);
}

static void domain_edges_are_the_same_in_every_form(void **state)
{
    (void)state;
    static const double edges[] = {-0.5, 1.5, NAN, 0.0, -0.0, 1.0, -INFINITY, INFINITY, -1e-30};
    static const double ns[] = {1, 1000, 1e6};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = model(id);
        for (size_t j = 0; j < COUNT(ns); j++) {
            float in[COUNT(edges)], out[COUNT(edges)];
            for (size_t i = 0; i < COUNT(edges); i++)
                in[i] = (float)edges[i];
            float n = (float)ns[j];
            for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
                if (!glint_simd_supported((glint_simd)level))
                    continue;
                assert_int_equal(glint_lobe_batch_simd((glint_simd)level, m->id, in, n, out,
                                                       COUNT(edges)),
                                 GLINT_OK);
                for (size_t i = 0; i < COUNT(edges); i++)
                    assert_same_value(glint_simd_name((glint_simd)level), m, edges[i], ns[j],
                                      (double)out[i], edge_expected(m->id, edges[i], ns[j]),
                                      2e-7);
            }
            for (size_t i = 0; i < COUNT(edges); i++) {
                double want = edge_expected(m->id, edges[i], ns[j]);
                assert_same_value("f64", m, edges[i], ns[j], m->f64(edges[i], ns[j]), want,
                                  1e-15);
                assert_same_value("f32", m, edges[i], ns[j], (double)m->f32(in[i], n), want,
                                  2e-7);
            }
        }
    }
}

static void nan_input_gives_nan_in_every_form(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        float in = NAN, out = 0.0f;
        glint_lobe_batch((glint_model_id)id, &in, 10.0f, &out, 1);
        assert_true(isnan(out));
        assert_true(isnan(model(id)->f32(NAN, 10.0f)));
        assert_true(isnan(model(id)->f64(NAN, 10.0)));
    }
}

static void values_stay_in_the_unit_interval(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 2, 5, 10, 100, 1000, 1e6, 1e30};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        for (size_t j = 0; j < COUNT(ns); j++)
            for (int i = 0; i <= 65536; i++) {
                double c = i / 65536.0, y = model(id)->f64(c, ns[j]);
                if (!(y >= 0.0 && y <= 1.0))
                    fail_msg("%s f64(%.17g, %g) = %.17g", model(id)->name, c, ns[j], y);
                float yf = model(id)->f32((float)c, (float)ns[j]);
                if (!(yf >= 0.0f && yf <= 1.0f))
                    fail_msg("%s f32(%.9g, %g) = %.9g", model(id)->name, c, ns[j], (double)yf);
            }
}

static void every_model_is_one_at_c_one(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 7.25, 100, 1000, 1e6, 1e30};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        for (size_t j = 0; j < COUNT(ns); j++) {
            assert_true(model(id)->f64(1.0, ns[j]) == 1.0);
            assert_true(model(id)->f32(1.0f, (float)ns[j]) == 1.0f);
        }
}

static void f64_is_monotone_non_decreasing_in_c(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 2, 10, 100, 1000, 1e6};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        for (size_t j = 0; j < COUNT(ns); j++) {
            double prev = model(id)->f64(0.0, ns[j]);
            for (int i = 1; i <= 65536; i++) {
                double c = i / 65536.0, y = model(id)->f64(c, ns[j]);
                if (y < prev)
                    fail_msg("%s f64 decreases at c=%.17g, n=%g: %.17g < %.17g",
                             model(id)->name, c, ns[j], y, prev);
                prev = y;
            }
        }
}

static void schlick_at_n_one_is_exactly_c(void **state)
{
    (void)state;
    uint64_t x = 0x9E3779B97F4A7C15u;
    for (int i = 0; i < 200000; i++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        double c = (double)(x >> 11) * 0x1p-53;
        assert_true(glint_schlick_f64(c, 1.0) == c);
    }
    /* every float in [0, 1] is checked by test_ulp at n = 1 */
    assert_true(glint_schlick_f32(0.3f, 1.0f) == 0.3f);
}

/* One-sided finite differences at c = 1 (the functions clamp above 1), of
 * second order, in long double over the f64 functions. */
static long double derivative1(glint_lobe_f64_fn f, double n, long double h)
{
    return (3.0L * f(1.0, n) - 4.0L * f((double)(1.0L - h), n) + f((double)(1.0L - 2 * h), n)) /
           (2.0L * h);
}

static long double derivative2(glint_lobe_f64_fn f, double n, long double h)
{
    return (2.0L * f(1.0, n) - 5.0L * f((double)(1.0L - h), n) +
            4.0L * f((double)(1.0L - 2 * h), n) - f((double)(1.0L - 3 * h), n)) /
           (h * h);
}

static void expansions_at_c_one_match_their_closed_forms(void **state)
{
    (void)state;
    static const double ns[] = {2, 10, 100, 1000};
    for (size_t j = 0; j < COUNT(ns); j++) {
        double n = ns[j];
        /* steps that are exact in binary, small against the lobe's width 1/n */
        long double h1 = ldexpl(1.0L, -20) / n, h2 = ldexpl(1.0L, -12) / n;
        /* c^n: f' = n, f'' = n (n - 1) */
        assert_near((double)derivative1(glint_phong_f64, n, h1), n, 1e-4 * n);
        assert_near((double)derivative2(glint_phong_f64, n, h2), n * (n - 1),
                           1e-3 * n * (n - 1));
        /* schlick and schlick2 share the first derivative n ... */
        assert_near((double)derivative1(glint_schlick_f64, n, h1), n, 1e-4 * n);
        assert_near((double)derivative1(glint_schlick2_f64, n, h1), n, 1e-4 * n);
        /* ... schlick2's second derivative is c^n's, schlick's is twice it */
        assert_near((double)derivative2(glint_schlick2_f64, n, h2), n * (n - 1),
                           1e-3 * n * (n - 1));
        assert_near((double)derivative2(glint_schlick_f64, n, h2), 2 * n * (n - 1),
                           1e-3 * n * (n - 1));
        /* the paper's modification starts like c^(2n): f' = 2n */
        assert_near((double)derivative1(glint_schlick_mod_f64, n, h1), 2 * n, 2e-4 * n);
        /* sg: f' = n, f'' = n^2 */
        assert_near((double)derivative1(glint_sg_f64, n, h1), n, 1e-4 * n);
        assert_near((double)derivative2(glint_sg_f64, n, h2), n * n, 1e-3 * n * n);
    }
}

static void checked_entry_points_reject_bad_exponents(void **state)
{
    (void)state;
    static const double bad[] = {0.0, -0.0, -3.0, NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < COUNT(bad); i++) {
        glint_error err = {GLINT_OK, ""};
        double y = 42.0;
        float yf = 42.0f, in = 0.5f, out = 42.0f;
        assert_int_equal(glint_lobe_check_exponent(bad[i], &err), GLINT_ERR_DOMAIN);
        assert_int_equal(err.code, GLINT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "exponent n"));
        assert_int_equal(glint_lobe_f64_checked(GLINT_MODEL_SG, 0.5, bad[i], &y, NULL),
                         GLINT_ERR_DOMAIN);
        assert_int_equal(glint_lobe_f32_checked(GLINT_MODEL_SG, 0.5f, (float)bad[i], &yf, &err),
                         GLINT_ERR_DOMAIN);
        assert_int_equal(
            glint_lobe_batch_checked(GLINT_MODEL_SG, &in, (float)bad[i], &out, 1, &err),
            GLINT_ERR_DOMAIN);
        assert_true(y == 42.0 && yf == 42.0f && out == 42.0f); /* nothing written */
    }
    glint_error err;
    assert_int_equal(glint_lobe_check_exponent(-3.0, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "-3"));
    /* fine in f64, not as a float */
    assert_int_equal(glint_lobe_check_exponent(1e39, NULL), GLINT_OK);
    assert_int_equal(glint_lobe_check_exponent_f32(1e39, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "1e+39"));
    assert_int_equal(glint_lobe_check_exponent_f32(1e-50, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_lobe_check_exponent_f32(1e-40, NULL), GLINT_OK); /* subnormal */
}

static void checked_entry_points_agree_with_the_hot_ones(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        double y;
        float yf, in[3] = {0.2f, 0.9f, 1.0f}, out[3];
        assert_int_equal(glint_lobe_f64_checked((glint_model_id)id, 0.9, 20.0, &y, NULL),
                         GLINT_OK);
        assert_true(y == model(id)->f64(0.9, 20.0));
        assert_int_equal(glint_lobe_f32_checked((glint_model_id)id, 0.9f, 20.0f, &yf, NULL),
                         GLINT_OK);
        assert_true(yf == model(id)->f32(0.9f, 20.0f));
        assert_int_equal(glint_lobe_batch_checked((glint_model_id)id, in, 20.0f, out, 3, NULL),
                         GLINT_OK);
        for (int i = 0; i < 3; i++)
            assert_true(out[i] == model(id)->f32(in[i], 20.0f));
    }
    glint_error err;
    double y;
    assert_int_equal(glint_lobe_f64_checked(GLINT_MODEL_COUNT, 0.5, 1.0, &y, &err),
                     GLINT_ERR_UNKNOWN_MODEL);
    assert_int_equal(glint_lobe_f64_checked(GLINT_MODEL_SG, 0.5, 1.0, NULL, &err),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_lobe_batch_checked(GLINT_MODEL_SG, NULL, 1.0f, NULL, 4, &err),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_lobe_batch_checked(GLINT_MODEL_SG, NULL, 1.0f, NULL, 0, &err),
                     GLINT_OK);
}

static void id_functions_match_the_table(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        assert_true(glint_lobe_f64((glint_model_id)id, 0.95, 30.0) == model(id)->f64(0.95, 30.0));
        assert_true(glint_lobe_f32((glint_model_id)id, 0.95f, 30.0f) ==
                    model(id)->f32(0.95f, 30.0f));
    }
    assert_true(isnan(glint_lobe_f64(GLINT_MODEL_COUNT, 0.5, 1.0)));
    float in = 0.5f, out = 0.0f;
    glint_lobe_batch(GLINT_MODEL_COUNT, &in, 1.0f, &out, 1);
    assert_true(isnan(out));
}

/* The documented worst inputs must be real: the f32 function returns the
 * documented value there and is as far from the f64 formula as documented. */
static void documented_worst_inputs_reproduce(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = model(id);
        const glint_ulp_error *u = m->ulp;
        int documented_n = 0;
        for (size_t j = 0; j < TEST_ULP_EXPONENT_COUNT; j++)
            documented_n |= u->worst_n == test_ulp_exponents[j];
        assert_true(documented_n);
        float got = m->f32(u->worst_cos, u->worst_n);
        double want = m->f64((double)u->worst_cos, (double)u->worst_n);
        if (got != u->got || want != u->want)
            fail_msg("%s at c=%.9g n=%g: f32 %.9g (documented %.9g), f64 %.17g (documented "
                     "%.17g)",
                     m->name, (double)u->worst_cos, (double)u->worst_n, (double)got,
                     (double)u->got, want, u->want);
        assert_near(test_ulp_error(got, want), u->max_ulp, 1e-4);
    }
}

static void cos_deg_is_exact_at_multiples_of_ninety(void **state)
{
    (void)state;
    assert_true(glint_cos_deg(0) == 1.0);
    assert_true(glint_cos_deg(90) == 0.0 && !signbit(glint_cos_deg(90)));
    assert_true(glint_cos_deg(-90) == 0.0);
    assert_true(glint_cos_deg(180) == -1.0);
    assert_true(glint_cos_deg(270) == 0.0);
    assert_true(glint_cos_deg(360) == 1.0);
    assert_true(glint_cos_deg(450) == 0.0);
    /* elsewhere within 2 ulp of long double's cosine */
    static const double degrees[] = {60, 45, -30, 100, 89.5, 90.25, 1e-3, 179.9, -359, 1234.5};
    for (size_t i = 0; i < COUNT(degrees); i++) {
        long double want = cosl((long double)degrees[i] * 3.141592653589793238462643383L / 180);
        assert_near(glint_cos_deg(degrees[i]), want, 2.3e-16 * fabsl(want));
    }
    assert_true(isnan(glint_cos_deg(NAN)));
    assert_true(isnan(glint_cos_deg(INFINITY)));
}

static void result_names_are_distinct(void **state)
{
    (void)state;
    const glint_result all[] = {GLINT_OK, GLINT_ERR_DOMAIN, GLINT_ERR_UNKNOWN_MODEL,
                                GLINT_ERR_UNSUPPORTED, GLINT_ERR_INVALID, GLINT_ERR_IO};
    for (size_t i = 0; i < COUNT(all); i++)
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(glint_result_name(all[i]), glint_result_name(all[j]));
    assert_string_equal(glint_result_name(GLINT_OK), "ok");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_rows_are_complete_and_in_id_order),
        cmocka_unit_test(table_has_the_design_names),
        cmocka_unit_test(lookup_of_unknown_name_lists_the_valid_ones),
        cmocka_unit_test(f64_matches_the_printed_formula_in_long_double),
        cmocka_unit_test(f32_matches_the_printed_formula_within_the_documented_bound),
        cmocka_unit_test(domain_edges_are_the_same_in_every_form),
        cmocka_unit_test(nan_input_gives_nan_in_every_form),
        cmocka_unit_test(values_stay_in_the_unit_interval),
        cmocka_unit_test(every_model_is_one_at_c_one),
        cmocka_unit_test(f64_is_monotone_non_decreasing_in_c),
        cmocka_unit_test(schlick_at_n_one_is_exactly_c),
        cmocka_unit_test(expansions_at_c_one_match_their_closed_forms),
        cmocka_unit_test(checked_entry_points_reject_bad_exponents),
        cmocka_unit_test(checked_entry_points_agree_with_the_hot_ones),
        cmocka_unit_test(id_functions_match_the_table),
        cmocka_unit_test(documented_worst_inputs_reproduce),
        cmocka_unit_test(cos_deg_is_exact_at_multiples_of_ninety),
        cmocka_unit_test(result_names_are_distinct),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
