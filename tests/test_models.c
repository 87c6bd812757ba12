/* The model table, every row's f64 and f32 forms against independent long
 * double expressions of the published formulas, each row's two formula
 * texts against its forms, the domain rules, the properties every lobe must
 * have, and the checked entry points. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "glint/glint.h"
#include "testutil.h"

#define PI_L 3.141592653589793238462643383279502884L

/* The formulas exactly as published (see each row's origin), with the domain
 * rules, in long double: written separately from the library's forms. */
static long double formula_ld(const char *name, long double c, long double n)
{
    if (isnan(c))
        return c;
    if (c < 0)
        return 0;
    if (c > 1)
        c = 1;
    if (!strcmp(name, "phong"))
        return powl(c, n);
    if (!strcmp(name, "schlick"))
        return c / (n - n * c + c);
    if (!strcmp(name, "schlick-mod") || !strcmp(name, "schlick-mod-k")) /* k = 0.5 */
        return c / (0.5L * n * (1 - c * c) + n - n * c + c);
    if (!strcmp(name, "sg"))
        return expl(n * (c - 1));
    if (!strcmp(name, "schlick2"))
        return c / (n - n * c + c + 0.5L * n * (n - 1) * (1 - c) * (1 - c));
    if (!strcmp(name, "ue4-mobile") || !strcmp(name, "sg-a")) /* a = 0.775 */
        return expl((n + 0.775L) * (c - 1));
    if (!strcmp(name, "lyon") || !strcmp(name, "pow-trunc")) { /* m = 4, a = n / 4 */
        long double x = 1 - (n / 4) * (1 - c);
        x = x > 0 ? x : 0;
        return x * x * x * x;
    }
    if (!strcmp(name, "kuijk-blake")) {
        long double alpha = acosl(c);
        long double a = (n + 5.6L) / (n * (0.09L * n + 5.2L)), b = (n + 65) / (5 * n + 31.7L);
        if (alpha < a)
            return 1 - alpha * alpha / (a * b);
        if (alpha < b)
            return (alpha - b) * (alpha - b) / (b * (b - a));
        return 0;
    }
    return NAN;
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

static const glint_model *row(size_t i) { return glint_model_at(i); }
#define ROWS glint_model_count()

static void table_rows_are_complete(void **state)
{
    (void)state;
    assert_int_equal(ROWS, 11);
    for (size_t i = 0; i < ROWS; i++) {
        const glint_model *m = row(i);
        assert_non_null(m);
        assert_true(m->flags & GLINT_MODEL_TABLE);
        assert_true(m->name && m->name[0] && m->formula && m->formula[0]);
        assert_true(m->stable && m->stable[0]);
        assert_true(m->origin && m->origin[0]);
        assert_true(m->f64 && m->f32 && m->batch && m->batch_fast);
        assert_non_null(glint_model_formula(m));
        assert_ptr_equal(glint_model_find(m->name), m);
        for (size_t other = 0; other < i; other++) {
            assert_string_not_equal(row(other)->name, m->name);
            assert_int_not_equal(row(other)->color, m->color);
        }
        /* the kernel rows first, in id order */
        if (i < GLINT_MODEL_COUNT) {
            assert_int_equal(m->id, (int)i);
            assert_ptr_equal(glint_model_get((glint_model_id)i), m);
            assert_non_null(m->ulp);
            assert_non_null(m->fast_ulp);
            assert_true(glint_model_has_kernels(m));
        } else {
            assert_int_equal(m->id, GLINT_MODEL_NONE);
            assert_false(glint_model_has_kernels(m));
            assert_null(m->fast_ulp);
        }
        for (size_t k = 0; k < 8; k++) /* apart from the plot colours of formulas */
            assert_int_not_equal(glint_model_palette(k), m->color);
    }
    assert_null(glint_model_at(ROWS));
    assert_null(glint_model_get(GLINT_MODEL_COUNT));
    assert_null(glint_model_get(GLINT_MODEL_NONE));
    assert_null(glint_model_find("Schlick"));
    assert_null(glint_model_find(NULL));
    assert_ptr_equal(glint_model_reference(), glint_model_find("phong"));
}

static void table_has_the_published_names_and_families(void **state)
{
    (void)state;
    static const char *const names[] = {"phong",      "schlick", "schlick-mod", "sg",
                                        "schlick2",   "ue4-mobile", "lyon", "kuijk-blake",
                                        "schlick-mod-k", "sg-a", "pow-trunc"};
    static const int family[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1};
    assert_int_equal(COUNT(names), ROWS);
    for (size_t i = 0; i < COUNT(names); i++) {
        assert_string_equal(row(i)->name, names[i]);
        assert_int_equal((row(i)->flags & GLINT_MODEL_FAMILY) != 0, family[i]);
    }
    const glint_model *k = glint_model_find("schlick-mod-k");
    assert_int_equal(k->param_count, 1);
    assert_string_equal(k->params[0].name, "k");
    assert_true(k->params[0].value == 0.5 && k->params[0].lo == 0.0);
    const glint_model *p = glint_model_find("pow-trunc");
    assert_int_equal(p->param_count, 2);
    assert_string_equal(p->params[0].name, "m");
    assert_string_equal(p->params[1].name, "a");
    assert_string_equal(p->params[1].expr, "n / m");
    double v[2];
    glint_model_param_values(p, 100, v); /* Lyon's a = n / m */
    assert_true(v[0] == 4 && v[1] == 25);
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
    for (size_t i = 0; i < 6; i++)
        assert_non_null(strstr(err.message, row(i)->name));
    assert_int_equal(glint_model_lookup("sg", &m, NULL), GLINT_OK);
    assert_ptr_equal(m, glint_model_get(GLINT_MODEL_SG));
}

static void f64_matches_the_published_formula_in_long_double(void **state)
{
    (void)state;
    for (size_t r = 0; r < ROWS; r++)
        for (size_t i = 0; i < COUNT(sample_cos); i++)
            for (size_t j = 0; j < COUNT(sample_n); j++) {
                const glint_model *m = row(r);
                double c = sample_cos[i], n = sample_n[j];
                long double want = formula_ld(m->name, c, n);
                double got = m->f64(m, c, n);
                /* kernel rows compute without cancellation; formula rows as
                 * written, whose subtractions lose up to n ulp near zeros */
                double tol = r < GLINT_MODEL_COUNT ? 1e-13 * (double)fabsl(want) + 1e-300
                                                   : 1e-12 * (double)fabsl(want) + 1e-15;
                if (isnan(want) ? !isnan(got) : !(fabs(got - (double)want) <= tol))
                    fail_msg("%s f64(c=%.17g, n=%g) = %.17g, long double formula %.17Lg",
                             m->name, c, n, got, want);
            }
}

static void f32_matches_the_published_formula(void **state)
{
    (void)state;
    for (size_t r = 0; r < ROWS; r++)
        for (size_t i = 0; i < COUNT(sample_cos); i++)
            for (size_t j = 0; j < COUNT(sample_n); j++) {
                const glint_model *m = row(r);
                float c = (float)sample_cos[i], n = (float)sample_n[j];
                double want = (double)formula_ld(m->name, c, n);
                float got = m->f32(m, c, n);
                if (m->ulp) { /* within the documented bound */
                    double e = test_ulp_error(got, want);
                    if (!(e <= m->ulp->bound))
                        fail_msg("%s f32(c=%.9g, n=%g) = %.9g, formula %.17g: %.3f ULP > %.3f",
                                 m->name, (double)c, (double)n, (double)got, want, e,
                                 m->ulp->bound);
                } else if (!(isnan(want) ? isnan(got)
                                         : fabs((double)got - want) <= 2e-5 * fabs(want) + 2e-7)) {
                    fail_msg("%s f32(c=%.9g, n=%g) = %.9g, formula %.17g", m->name, (double)c,
                             (double)n, (double)got, want);
                }
            }
}

/* Each row's printed formula and its stable one, parsed with its
 * parameters and evaluated as written, against its f64 form over a dense
 * grid: the stable text is what the f64 form computes (to a few ulp), the
 * printed one the same function (to the cancellation it suffers). */
static void formula_texts_are_the_forms(void **state)
{
    (void)state;
    static const double ns[] = {0.5, 1, 3, 10, 50, 100, 1000};
    static glint_formula printed, stable;
    for (size_t r = 0; r < ROWS; r++) {
        const glint_model *m = row(r);
        const char *names[GLINT_MODEL_MAX_PARAMS];
        for (size_t k = 0; k < m->param_count; k++)
            names[k] = m->params[k].name;
        glint_formula_scope scope = {names, m->param_count, 1};
        glint_error err;
        if (glint_formula_parse(m->formula, &scope, &printed, &err) != GLINT_OK ||
            glint_formula_parse(m->stable, &scope, &stable, &err) != GLINT_OK)
            fail_msg("%s: %s", m->name, err.message);
        for (size_t j = 0; j < COUNT(ns); j++) {
            double p[GLINT_MODEL_MAX_PARAMS];
            glint_model_param_values(m, ns[j], p);
            for (int i = 0; i <= 4096; i++) {
                double c = i / 4096.0, want = m->f64(m, c, ns[j]);
                double s = glint_formula_eval(&stable, c, ns[j], p);
                double q = glint_formula_eval(&printed, c, ns[j], p);
                if (!(fabs(s - want) <= 4e-16 * fabs(want) + 1e-300))
                    fail_msg("%s stable '%s' at c=%.17g n=%g: %.17g, f64 %.17g", m->name,
                             m->stable, c, ns[j], s, want);
                if (!(fabs(q - want) <= 1e-14 * (1 + ns[j]) * fabs(want) + 1e-15))
                    fail_msg("%s printed '%s' at c=%.17g n=%g: %.17g, f64 %.17g", m->name,
                             m->formula, c, ns[j], q, want);
            }
        }
    }
}

static double edge_expected(const glint_model *m, double c, double n)
{
    if (isnan(c))
        return NAN;
    if (c < 0)
        return 0.0;
    if (c >= 1)
        return 1.0;
    /* c = 0 (or -0): the formula at 0 */
    return (double)formula_ld(m->name, 0.0L, n);
}

static void assert_same_value(const char *what, const glint_model *m, double c, double n,
                              double got, double want, double rel)
{
    int ok = isnan(want) ? isnan(got)
                         : fabs(got - want) <= rel * fabs(want) + 1e-38 && !signbit(got) &&
                               !isnan(got);
    if (!ok)
        fail_msg("%s %s(c=%g, n=%g) = %.17g, want %.17g", what, m->name, c, n, got, want);
}

static void domain_edges_are_the_same_in_every_form(void **state)
{
    (void)state;
    static const double edges[] = {-0.5, 1.5, NAN, 0.0, -0.0, 1.0, -INFINITY, INFINITY, -1e-30};
    static const double ns[] = {1, 1000, 1e6};
    for (size_t r = 0; r < ROWS; r++) {
        const glint_model *m = row(r);
        for (size_t j = 0; j < COUNT(ns); j++) {
            float in[COUNT(edges)], out[COUNT(edges)];
            for (size_t i = 0; i < COUNT(edges); i++)
                in[i] = (float)edges[i];
            float n = (float)ns[j];
            for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
                if (!glint_simd_supported((glint_simd)level))
                    continue;
                assert_int_equal(glint_model_batch_simd((glint_simd)level, m, in, n, out,
                                                        COUNT(edges)),
                                 GLINT_OK);
                for (size_t i = 0; i < COUNT(edges); i++)
                    assert_same_value(glint_simd_name((glint_simd)level), m, edges[i], ns[j],
                                      (double)out[i], edge_expected(m, edges[i], ns[j]), 2e-6);
            }
            for (size_t i = 0; i < COUNT(edges); i++) {
                double want = edge_expected(m, edges[i], ns[j]);
                assert_same_value("f64", m, edges[i], ns[j], m->f64(m, edges[i], ns[j]), want,
                                  1e-14);
                assert_same_value("f32", m, edges[i], ns[j], (double)m->f32(m, in[i], n), want,
                                  2e-6);
            }
        }
    }
}

static void values_stay_in_the_unit_interval(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 2, 5, 10, 100, 1000, 1e6, 1e30};
    for (size_t r = 0; r < ROWS; r++)
        for (size_t j = 0; j < COUNT(ns); j++)
            for (int i = 0; i <= 16384; i++) {
                const glint_model *m = row(r);
                double c = i / 16384.0, y = m->f64(m, c, ns[j]);
                if (!(y >= 0.0 && y <= 1.0))
                    fail_msg("%s f64(%.17g, %g) = %.17g", m->name, c, ns[j], y);
                float yf = m->f32(m, (float)c, (float)ns[j]);
                if (!(yf >= 0.0f && yf <= 1.0f))
                    fail_msg("%s f32(%.9g, %g) = %.9g", m->name, c, ns[j], (double)yf);
            }
}

static void every_model_is_one_at_c_one(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 7.25, 100, 1000, 1e6, 1e30};
    for (size_t r = 0; r < ROWS; r++)
        for (size_t j = 0; j < COUNT(ns); j++) {
            const glint_model *m = row(r);
            assert_true(m->f64(m, 1.0, ns[j]) == 1.0);
            assert_true(m->f32(m, 1.0f, (float)ns[j]) == 1.0f);
        }
}

static void f64_is_monotone_non_decreasing_in_c(void **state)
{
    (void)state;
    static const double ns[] = {0.01, 0.5, 1, 2, 10, 100, 1000, 1e6};
    for (size_t r = 0; r < ROWS; r++)
        for (size_t j = 0; j < COUNT(ns); j++) {
            const glint_model *m = row(r);
            double prev = m->f64(m, 0.0, ns[j]);
            for (int i = 1; i <= 65536; i++) {
                double c = i / 65536.0, y = m->f64(m, c, ns[j]);
                if (y < prev)
                    fail_msg("%s f64 decreases at c=%.17g, n=%g: %.17g < %.17g", m->name, c,
                             ns[j], y, prev);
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
 * second order, in long double over the f64 forms. */
static long double derivative1(const glint_model *m, double n, long double h)
{
    return (3.0L * m->f64(m, 1.0, n) - 4.0L * m->f64(m, (double)(1.0L - h), n) +
            m->f64(m, (double)(1.0L - 2 * h), n)) /
           (2.0L * h);
}

static long double derivative2(const glint_model *m, double n, long double h)
{
    return (2.0L * m->f64(m, 1.0, n) - 5.0L * m->f64(m, (double)(1.0L - h), n) +
            4.0L * m->f64(m, (double)(1.0L - 2 * h), n) - m->f64(m, (double)(1.0L - 3 * h), n)) /
           (h * h);
}

static void expansions_at_c_one_match_their_closed_forms(void **state)
{
    (void)state;
    static const double ns[] = {2, 10, 100, 1000};
    const glint_model *phong = glint_model_find("phong"), *schlick = glint_model_find("schlick"),
                      *mod = glint_model_find("schlick-mod"), *sg = glint_model_find("sg"),
                      *s2 = glint_model_find("schlick2"), *ue4 = glint_model_find("ue4-mobile"),
                      *lyon = glint_model_find("lyon");
    for (size_t j = 0; j < COUNT(ns); j++) {
        double n = ns[j];
        /* steps that are exact in binary, small against the lobe's width 1/n */
        long double h1 = ldexpl(1.0L, -20) / n, h2 = ldexpl(1.0L, -12) / n;
        /* c^n: f' = n, f'' = n (n - 1) */
        assert_near((double)derivative1(phong, n, h1), n, 1e-4 * n);
        assert_near((double)derivative2(phong, n, h2), n * (n - 1), 1e-3 * n * (n - 1));
        /* schlick and schlick2 share the first derivative n ... */
        assert_near((double)derivative1(schlick, n, h1), n, 1e-4 * n);
        assert_near((double)derivative1(s2, n, h1), n, 1e-4 * n);
        /* ... schlick2's second derivative is c^n's, schlick's is twice it */
        assert_near((double)derivative2(s2, n, h2), n * (n - 1), 1e-3 * n * (n - 1));
        assert_near((double)derivative2(schlick, n, h2), 2 * n * (n - 1), 1e-3 * n * (n - 1));
        /* the paper's modification starts like c^(2n): f' = 2n */
        assert_near((double)derivative1(mod, n, h1), 2 * n, 2e-4 * n);
        /* sg: f' = n, f'' = n^2; ue4-mobile the same at n + 0.775 */
        assert_near((double)derivative1(sg, n, h1), n, 1e-4 * n);
        assert_near((double)derivative2(sg, n, h2), n * n, 1e-3 * n * n);
        assert_near((double)derivative1(ue4, n, h1), n + 0.775, 1e-4 * n);
        /* Lyon's (1 - n t / 4)^4: f' = n, f'' = 4 * 3 (n / 4)^2 = 3 n^2 / 4 */
        assert_near((double)derivative1(lyon, n, h1), n, 1e-4 * n);
        assert_near((double)derivative2(lyon, n, h2), 0.75 * n * n, 1e-3 * n * n);
    }
}

/* Kuijk and Blake's pieces meet at alpha = a with the value 1 - a / b, and
 * the lobe ends at alpha = b. */
static void kuijk_blake_is_continuous_and_ends_at_b(void **state)
{
    (void)state;
    const glint_model *kb = glint_model_find("kuijk-blake");
    static const double ns[] = {1, 10, 50, 100, 1000};
    for (size_t j = 0; j < COUNT(ns); j++) {
        double n = ns[j];
        double a = (n + 5.6) / (n * (0.09 * n + 5.2)), b = (n + 65) / (5 * n + 31.7);
        double at_a = kb->f64(kb, cos(a), n);
        assert_near(at_a, 1 - a / b, 1e-12);
        assert_near(kb->f64(kb, cos(a * (1 - 1e-9)), n), at_a, 1e-8);
        assert_near(kb->f64(kb, cos(a * (1 + 1e-9)), n), at_a, 1e-8);
        if (b < PI_L / 2) { /* for small n the lobe reaches beyond 90 degrees */
            assert_true(kb->f64(kb, cos(b * (1 + 1e-9)), n) == 0.0);
            assert_true(kb->f64(kb, cos(b * (1 - 1e-6)), n) > 0.0);
        }
    }
}

static void checked_entry_points_reject_bad_exponents(void **state)
{
    (void)state;
    static const double bad[] = {0.0, -0.0, -3.0, NAN, INFINITY, -INFINITY};
    const glint_model *sg = glint_model_find("sg");
    for (size_t i = 0; i < COUNT(bad); i++) {
        glint_error err = {GLINT_OK, -1, ""};
        double y = 42.0;
        float yf = 42.0f, in = 0.5f, out = 42.0f;
        assert_int_equal(glint_lobe_check_exponent(bad[i], &err), GLINT_ERR_DOMAIN);
        assert_int_equal(err.code, GLINT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "exponent n"));
        assert_int_equal(glint_model_f64_checked(sg, 0.5, bad[i], &y, NULL), GLINT_ERR_DOMAIN);
        assert_int_equal(glint_model_f32_checked(sg, 0.5f, (float)bad[i], &yf, &err),
                         GLINT_ERR_DOMAIN);
        assert_int_equal(glint_model_batch_checked(sg, &in, (float)bad[i], &out, 1, &err),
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
    for (size_t r = 0; r < ROWS; r++) {
        const glint_model *m = row(r);
        double y;
        float yf, in[3] = {0.2f, 0.9f, 1.0f}, out[3];
        assert_int_equal(glint_model_f64_checked(m, 0.9, 20.0, &y, NULL), GLINT_OK);
        assert_true(y == m->f64(m, 0.9, 20.0));
        assert_int_equal(glint_model_f32_checked(m, 0.9f, 20.0f, &yf, NULL), GLINT_OK);
        assert_true(yf == m->f32(m, 0.9f, 20.0f));
        assert_int_equal(glint_model_batch_checked(m, in, 20.0f, out, 3, NULL), GLINT_OK);
        for (int i = 0; i < 3; i++)
            assert_true(out[i] == m->f32(m, in[i], 20.0f));
    }
    glint_error err;
    double y;
    const glint_model *sg = glint_model_find("sg");
    assert_int_equal(glint_model_f64_checked(NULL, 0.5, 1.0, &y, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_model_f64_checked(sg, 0.5, 1.0, NULL, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_model_batch_checked(sg, NULL, 1.0f, NULL, 4, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_model_batch_checked(sg, NULL, 1.0f, NULL, 0, &err), GLINT_OK);
}

/* The kernel rows' public functions are their forms. */
static void named_functions_are_the_rows(void **state)
{
    (void)state;
    static const glint_lobe_f64_fn f64[] = {glint_phong_f64, glint_schlick_f64,
                                            glint_schlick_mod_f64, glint_sg_f64,
                                            glint_schlick2_f64};
    static const glint_lobe_f32_fn f32[] = {glint_phong_f32, glint_schlick_f32,
                                            glint_schlick_mod_f32, glint_sg_f32,
                                            glint_schlick2_f32};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        assert_true(f64[id](0.95, 30.0) == m->f64(m, 0.95, 30.0));
        assert_true(f32[id](0.95f, 30.0f) == m->f32(m, 0.95f, 30.0f));
    }
}

/* The documented worst inputs must be real: the f32 function returns the
 * documented value there and is as far from the f64 form as documented. */
static void documented_worst_inputs_reproduce(void **state)
{
    (void)state;
    for (size_t r = 0; r < ROWS; r++) {
        const glint_model *m = row(r);
        const glint_ulp_error *u = m->ulp;
        if (!u)
            continue;
        int documented_n = 0;
        for (size_t j = 0; j < TEST_ULP_EXPONENT_COUNT; j++)
            documented_n |= u->worst_n == test_ulp_exponents[j];
        assert_true(documented_n);
        float got = m->f32(m, u->worst_cos, u->worst_n);
        double want = m->f64(m, (double)u->worst_cos, (double)u->worst_n);
#if !defined(__GLIBC__)
        /* measured with glibc's powf, expf and acosf: elsewhere only the bound holds */
        if (m->id == GLINT_MODEL_PHONG || !glint_model_has_kernels(m)) {
            assert_true(test_ulp_error(got, want) <= u->bound);
            continue;
        }
#endif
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
        long double want = cosl((long double)degrees[i] * PI_L / 180);
        assert_near(glint_cos_deg(degrees[i]), want, 2.3e-16 * fabsl(want));
    }
    assert_true(isnan(glint_cos_deg(NAN)));
    assert_true(isnan(glint_cos_deg(INFINITY)));
}

static void result_names_are_distinct(void **state)
{
    (void)state;
    const glint_result all[] = {GLINT_OK,           GLINT_ERR_DOMAIN,  GLINT_ERR_UNKNOWN_MODEL,
                                GLINT_ERR_UNSUPPORTED, GLINT_ERR_INVALID, GLINT_ERR_IO,
                                GLINT_ERR_SYNTAX,   GLINT_ERR_NOT_FINITE, GLINT_ERR_NO_MEMORY};
    for (size_t i = 0; i < COUNT(all); i++)
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(glint_result_name(all[i]), glint_result_name(all[j]));
    assert_string_equal(glint_result_name(GLINT_OK), "ok");
}

/* A model's parameters as text: a definition as written, a number to nine
 * significant digits, "" for none, cut short where the buffer ends. */
static void params_text_names_each_parameter(void **state)
{
    (void)state;
    char buf[64];
    glint_model_params_text(glint_model_find("schlick"), buf, sizeof buf);
    assert_string_equal(buf, "");
    glint_model_params_text(glint_model_find("schlick-mod-k"), buf, sizeof buf);
    assert_string_equal(buf, "k = 0.5");
    glint_model *m = test_model_parse("mine = c^a / (1 + k) ; k = 0.25, a = 2 n / k");
    glint_model_params_text(m, buf, sizeof buf);
    assert_string_equal(buf, "k = 0.25, a = 2 n / k");
    glint_model_free(m);
    const glint_param_value third = {"k", 1.0 / 3};
    glint_error err;
    assert_int_equal(glint_model_parse_with("c^a / (1 + k) ; k = 1, a = 2 n / k", &third, 1, &m,
                                            &err),
                     GLINT_OK);
    glint_model_params_text(m, buf, sizeof buf);
    assert_string_equal(buf, "k = 0.333333333, a = 2 n / k");
    glint_model_params_text(m, buf, 8);
    assert_string_equal(buf, "k = 0.3");
    glint_model_params_text(m, buf, 1);
    assert_string_equal(buf, "");
    glint_model_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_rows_are_complete),
        cmocka_unit_test(table_has_the_published_names_and_families),
        cmocka_unit_test(lookup_of_unknown_name_lists_the_valid_ones),
        cmocka_unit_test(f64_matches_the_published_formula_in_long_double),
        cmocka_unit_test(f32_matches_the_published_formula),
        cmocka_unit_test(formula_texts_are_the_forms),
        cmocka_unit_test(domain_edges_are_the_same_in_every_form),
        cmocka_unit_test(values_stay_in_the_unit_interval),
        cmocka_unit_test(every_model_is_one_at_c_one),
        cmocka_unit_test(f64_is_monotone_non_decreasing_in_c),
        cmocka_unit_test(schlick_at_n_one_is_exactly_c),
        cmocka_unit_test(expansions_at_c_one_match_their_closed_forms),
        cmocka_unit_test(kuijk_blake_is_continuous_and_ends_at_b),
        cmocka_unit_test(checked_entry_points_reject_bad_exponents),
        cmocka_unit_test(checked_entry_points_agree_with_the_hot_ones),
        cmocka_unit_test(named_functions_are_the_rows),
        cmocka_unit_test(documented_worst_inputs_reproduce),
        cmocka_unit_test(cos_deg_is_exact_at_multiples_of_ninety),
        cmocka_unit_test(result_names_are_distinct),
        cmocka_unit_test(params_text_names_each_parameter),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
