/* The analysis layer against closed forms and against a slow, separate
 * brute-force computation in long double. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/analysis.h"
#include "testutil.h"

#define PI_L 3.141592653589793238462643383279502884L
#define PI_D 3.14159265358979323846

/* |got - want| <= rel * |want| + abs_floor, with a message naming what. */
static void check_near(const char *what, double got, double want, double rel, double abs_floor)
{
    double tol = rel * fabs(want) + abs_floor;
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.17g, want %.17g (diff %.3g, tol %.3g)\n", what, got, want,
                    fabs(got - want), tol);
        fail();
    }
}

/* ---- the reference computation, written from the definitions of docs/METRICS.md ---- */

typedef long double (*ref_fn)(long double c, long double n);

static long double ref_phong(long double c, long double n) { return powl(c, n); }
static long double ref_schlick(long double c, long double n) { return c / (n - n * c + c); }
static long double ref_schlick_mod(long double c, long double n)
{
    return c / (0.5L * n * (1 - c * c) + (n - n * c + c));
}
static long double ref_sg(long double c, long double n) { return expl(n * (c - 1)); }
static long double ref_schlick2(long double c, long double n)
{
    return c / (n - n * c + c + 0.5L * n * (n - 1) * (1 - c) * (1 - c));
}
static long double ref_ue4(long double c, long double n) { return expl((n + 0.775L) * (c - 1)); }
static long double ref_lyon(long double c, long double n)
{
    long double x = 1 - n / 4 * (1 - c);
    x = x > 0 ? x : 0;
    return x * x * x * x;
}
static long double ref_kuijk_blake(long double c, long double n)
{
    long double g = acosl(c);
    long double a = (n + 5.6L) / (n * (0.09L * n + 5.2L)), b = (n + 65) / (5 * n + 31.7L);
    return g < a ? 1 - g * g / (a * b) : g < b ? (g - b) * (g - b) / (b * (b - a)) : 0;
}

static const struct {
    const char *name;
    ref_fn f;
} ref_models[] = {
    {"phong", ref_phong},      {"schlick", ref_schlick}, {"schlick-mod", ref_schlick_mod},
    {"sg", ref_sg},            {"schlick2", ref_schlick2}, {"ue4-mobile", ref_ue4},
    {"lyon", ref_lyon},        {"kuijk-blake", ref_kuijk_blake},
};

static ref_fn ref_for(const char *name)
{
    for (size_t i = 0; i < sizeof ref_models / sizeof ref_models[0]; i++)
        if (strcmp(ref_models[i].name, name) == 0)
            return ref_models[i].f;
    return NULL;
}

enum { GRID = 4000 };

typedef enum { K_ABS, K_REL, K_F } kind;

static long double ref_value(ref_fn f, long double n, kind k, long double g)
{
    long double c = g >= PI_L / 2 ? 0.0L : cosl(g);
    long double v = f(c, n), r = powl(c, n);
    if (k == K_F)
        return v;
    long double d = fabsl(v - r);
    return k == K_REL ? d / r : d;
}

/* Max over [a, b] on a grid, then on a grid as fine around the best point
 * (twice): the error is far below 1e-9 of the value for these curves. */
static long double grid_max(ref_fn f, long double n, kind k, long double a, long double b,
                            int open_left)
{
    long double lo = a, hi = b, best = 0.0L;
    for (int pass = 0; pass < 3; pass++) {
        long double h = (hi - lo) / GRID, arg = lo;
        for (int i = 0; i <= GRID; i++) {
            long double g = lo + h * i;
            if (g < a || g > b || (open_left && g <= a))
                continue;
            long double v = ref_value(f, n, k, g);
            if (v > best) {
                best = v;
                arg = g;
            }
        }
        lo = arg - 2 * h;
        hi = arg + 2 * h;
    }
    return best;
}

/* The tail [gz, π/2] in pieces that double in width, so that the part near
 * gz, where the curves change on the lobe's own scale, is as finely
 * sampled as the zones before it. */
static long double tail_max(ref_fn f, long double n, kind k, long double gz)
{
    long double best = 0.0L, a = gz;
    while (a < PI_L / 2) {
        long double b = 2 * a < PI_L / 2 ? 2 * a : PI_L / 2;
        long double v = grid_max(f, n, k, a, b, 0);
        best = v > best ? v : best;
        a = b;
    }
    return best;
}

/* Composite Simpson in c over [a, b] of g(f(c), c^n). */
static long double simpson(ref_fn f, long double n, int squared, long double a, long double b,
                           int m)
{
    long double h = (b - a) / m, s = 0.0L;
    for (int i = 0; i <= m; i++) {
        long double c = a + h * i;
        long double v = f(c, n);
        if (squared) {
            v -= powl(c, n);
            v *= v;
        }
        s += v * (i == 0 || i == m ? 1 : i % 2 ? 4 : 2);
    }
    return s * h / 3;
}

static long double ref_integral(ref_fn f, long double n, int squared, long double cz,
                                long double ce)
{
    return simpson(f, n, squared, 0.0L, cz, 200000) + simpson(f, n, squared, cz, ce, 20000) +
           simpson(f, n, squared, ce, 1.0L, 20000);
}

/* The first angle where f falls to level: a grid scan, then bisection. */
static long double ref_crossing_deg(ref_fn f, long double n, long double level)
{
    const int steps = 20000;
    long double prev = 0.0L;
    for (int i = 1; i <= steps; i++) {
        long double g = (PI_L / 2) * i / steps;
        if (ref_value(f, n, K_F, g) <= level) {
            long double a = prev, b = g;
            for (int it = 0; it < 80; it++) {
                long double m = 0.5L * (a + b);
                if (ref_value(f, n, K_F, m) <= level)
                    b = m;
                else
                    a = m;
            }
            return 0.5L * (a + b) * 180 / PI_L;
        }
        prev = g;
    }
    return 90.0L;
}

static void brute_force_matches(void **state)
{
    (void)state;
    const double ns[] = {0.5, 2, 10, 100, 1000};
    for (size_t r = 0; r < glint_model_count(); r++) {
        const glint_model *model = glint_model_at(r);
        if (model->flags & GLINT_MODEL_FAMILY)
            continue; /* their published values are rows */
        ref_fn f = ref_for(model->name);
        if (!f) {
            print_error("model %s has no reference formula in this test\n", model->name);
            fail();
        }
        for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
            long double n = ns[k];
            long double ge = acosl(powl(0.6L, 1 / n)), gz = acosl(powl(1.0L / 255, 1 / n));
            long double epi_rel = grid_max(f, n, K_REL, 0, ge, 1);
            long double epi_abs = grid_max(f, n, K_ABS, 0, ge, 0);
            long double att = grid_max(f, n, K_ABS, ge, gz, 0);
            long double tail = tail_max(f, n, K_F, gz);
            long double tail_abs = tail_max(f, n, K_ABS, gz);
            long double max_abs = fmaxl(fmaxl(epi_abs, att), tail_abs);
            long double cz = cosl(gz), ce = cosl(ge);
            long double rms = sqrtl(ref_integral(f, n, 1, cz, ce));
            long double energy = (n + 1) * ref_integral(f, n, 0, cz, ce);

            glint_metrics m;
            assert_int_equal(glint_metrics_compute(model, (double)n, &m, NULL), GLINT_OK);
            char what[96];
#define CHECK(field, want)                                                                  \
    snprintf(what, sizeof what, "%s n=%g %s", model->name, (double)n, #field);              \
    check_near(what, m.field, (double)(want), 1e-6, 1e-13)
            CHECK(epi_max_rel, epi_rel);
            CHECK(att_max_abs, att);
            CHECK(tail_max, tail);
            CHECK(max_abs, max_abs);
            CHECK(rms, rms);
            CHECK(energy_ratio, energy);
            CHECK(half_width_deg, ref_crossing_deg(f, n, 0.5L));
            CHECK(extent_deg, ref_crossing_deg(f, n, 1.0L / 255));
#undef CHECK
        }
    }
}

/* ---- closed forms ---- */

static void schlick_at_n1_is_exact(void **state)
{
    (void)state;
    glint_metrics m;
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SCHLICK), 1.0, &m, NULL), GLINT_OK);
    /* c / (1 - c + c) = c: exact up to the rounding of 1 - c. */
    check_near("epi_max_rel", m.epi_max_rel, 0.0, 0.0, 1e-15);
    check_near("att_max_abs", m.att_max_abs, 0.0, 0.0, 1e-15);
    check_near("max_abs", m.max_abs, 0.0, 0.0, 1e-15);
    check_near("rms", m.rms, 0.0, 0.0, 1e-15);
    check_near("energy_ratio", m.energy_ratio, 1.0, 1e-12, 0.0);
    check_near("half_width_deg", m.half_width_deg, 60.0, 1e-9, 0.0);
    check_near("extent_deg", m.extent_deg, acos(1.0 / 255) * 180 / PI_D, 1e-9, 0.0);
    check_near("tail_max", m.tail_max, 1.0 / 255, 1e-12, 0.0);
}

static void schlick_epicenter_limit(void **state)
{
    (void)state;
    /* As n grows, c^n -> e^(-x) and Schlick's function -> 1 / (1 + x) with
     * x = n (1 - c); on the epicenter e^(-x) >= 0.6 the relative error
     * (1 + x) e^(-x)... is largest at its end x = -ln 0.6. */
    double limit = 1.0 / (0.6 * (1.0 - log(0.6))) - 1.0;
    glint_metrics m;
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SCHLICK), 1e5, &m, NULL), GLINT_OK);
    check_near("schlick epi_max_rel at n = 1e5", m.epi_max_rel, limit, 0.0, 1e-4);
    /* At the largest exponent the metrics take, within 1e-6 of the limit
     * (its distance from it, about 1/n of it, is far smaller). */
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SCHLICK), GLINT_ANALYSIS_MAX_EXPONENT, &m,
                                           NULL),
                     GLINT_OK);
    check_near("schlick epi_max_rel at the largest n", m.epi_max_rel, limit, 1e-6, 0.0);
}

static void exponents_outside_the_range_are_refused(void **state)
{
    (void)state;
    glint_metrics m;
    glint_error err;
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), GLINT_ANALYSIS_MIN_EXPONENT, &m, &err),
                     GLINT_OK);
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), GLINT_ANALYSIS_MIN_EXPONENT * 0.99, &m,
                                           &err),
                     GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "below"));
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), GLINT_ANALYSIS_MAX_EXPONENT * 1.01, &m,
                                           &err),
                     GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "above"));
    /* At the smallest n every zone still has its own values: sg's
     * e^(n(c - 1)) is largest at c = 0, where cos^n is 0. */
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), 0.01, &m, &err), GLINT_OK);
    check_near("sg max_abs at n = 0.01", m.max_abs, exp(-0.01), 1e-12, 0.0);
    check_near("sg tail_max at n = 0.01", m.tail_max, exp(-0.01), 1e-12, 0.0);
    check_near("sg epi_max_rel at n = 0.01", m.epi_max_rel,
               exp(0.01 * (pow(0.6, 100) - 1)) / 0.6 - 1, 1e-9, 0.0);
}

static void phong_energy_and_widths(void **state)
{
    (void)state;
    const double ns[] = {0.25, 1, 3.7, 10, 64, 500, 1000, 20000};
    for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
        double n = ns[i];
        glint_metrics m;
        char what[64];
        assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_PHONG), n, &m, NULL), GLINT_OK);
        snprintf(what, sizeof what, "phong n=%g energy", n);
        check_near(what, m.energy_ratio, 1.0, 1e-9, 0.0);
        snprintf(what, sizeof what, "phong n=%g half width", n);
        check_near(what, m.half_width_deg, acos(pow(0.5, 1.0 / n)) * 180 / PI_D, 1e-6, 0.0);
        snprintf(what, sizeof what, "phong n=%g extent", n);
        check_near(what, m.extent_deg, acos(pow(1.0 / 255, 1.0 / n)) * 180 / PI_D, 1e-6, 0.0);
        snprintf(what, sizeof what, "phong n=%g max_abs", n);
        check_near(what, m.max_abs, 0.0, 0.0, 0.0);
    }
}

static void sg_energy_closed_form(void **state)
{
    (void)state;
    /* (n+1) ∫0^1 e^(n(c-1)) dc = (n+1)(1 - e^-n)/n */
    const double ns[] = {0.5, 1, 2, 7, 10, 100, 1000, 12345};
    for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
        double n = ns[i];
        glint_metrics m;
        char what[64];
        assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), n, &m, NULL), GLINT_OK);
        snprintf(what, sizeof what, "sg n=%g energy", n);
        check_near(what, m.energy_ratio, (n + 1) * -expm1(-n) / n, 1e-9, 0.0);
    }
}

static void sg_never_reaches_the_levels_below_small_n(void **state)
{
    (void)state;
    /* sg at c = 0 is e^-n: above 1/255 for n < ln 255, above 0.5 for
     * n < ln 2, and then the angle is 90 by definition. */
    glint_metrics m;
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), 0.5, &m, NULL), GLINT_OK);
    check_near("half width", m.half_width_deg, 90.0, 0.0, 0.0);
    check_near("extent", m.extent_deg, 90.0, 0.0, 0.0);
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), 5.0, &m, NULL), GLINT_OK);
    check_near("extent", m.extent_deg, 90.0, 0.0, 0.0);
    /* n = 1: e^(cos g - 1) = 0.5 at cos g = 1 - ln 2 */
    assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SG), 1.0, &m, NULL), GLINT_OK);
    check_near("half width", m.half_width_deg, acos(1 - log(2)) * 180 / PI_D, 1e-6, 0.0);
}

static void zone_boundaries_closed_form(void **state)
{
    (void)state;
    for (double n = 0.01; n < 3e4; n *= 1.37) {
        char what[64];
        snprintf(what, sizeof what, "epicenter n=%g", n);
        check_near(what, glint_zone_epicenter(n), (double)acosl(powl(0.6L, 1 / (long double)n)),
                   1e-12, 0.0);
        snprintf(what, sizeof what, "visible n=%g", n);
        check_near(what, glint_zone_visible(n),
                   (double)acosl(powl(1.0L / 255, 1 / (long double)n)), 1e-12, 0.0);
    }
}

static void metrics_reject_bad_input(void **state)
{
    (void)state;
    glint_metrics m;
    glint_error err;
    const double bad[] = {0.0, -1.0, NAN, INFINITY};
    for (size_t i = 0; i < 4; i++) {
        assert_int_equal(glint_metrics_compute(glint_model_get(GLINT_MODEL_SCHLICK), bad[i], &m, &err),
                         GLINT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "exponent"));
    }
    assert_int_equal(glint_metrics_compute(NULL, 10, &m, &err), GLINT_ERR_INVALID);
    glint_metric which;
    assert_int_equal(glint_metric_lookup("max_abs", &which, &err), GLINT_OK);
    assert_int_equal(which, GLINT_METRIC_MAX_ABS);
    assert_int_equal(glint_metric_lookup("maxabs", &which, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "maxabs"));
    assert_non_null(strstr(err.message, "extent_deg"));
}

/* ---- sweeps and ranges ---- */

static void sweep_equals_single_computations(void **state)
{
    (void)state;
    const glint_model *models[GLINT_MODEL_COUNT];
    for (int i = 0; i < GLINT_MODEL_COUNT; i++)
        models[i] = glint_model_get((glint_model_id)i);
    double n[37];
    size_t count = glint_n_range_log(1, 1000, 12, n, 37);
    assert_int_equal(count, 37);
    static glint_metrics one[GLINT_MODEL_COUNT * 37], two[GLINT_MODEL_COUNT * 37];
    glint_sweep_desc d = {.models = models, .model_count = GLINT_MODEL_COUNT, .n = n, .n_count = count, .threads = 1};
    assert_int_equal(glint_sweep(&d, one, NULL), GLINT_OK);
    d.threads = 2;
    assert_int_equal(glint_sweep(&d, two, NULL), GLINT_OK);
    assert_memory_equal(one, two, sizeof one);
    for (int i = 0; i < GLINT_MODEL_COUNT; i++)
        for (size_t j = 0; j < count; j += 5) {
            glint_metrics m;
            glint_metrics_compute(models[i], n[j], &m, NULL);
            assert_memory_equal(&m, &one[(size_t)i * count + j], sizeof m);
        }
}

static void sweep_rejects_bad_input(void **state)
{
    (void)state;
    const glint_model *models[2] = {glint_model_find("schlick"), glint_model_find("sg")};
    double n[3] = {1, -2, 3};
    glint_metrics out[6];
    glint_error err;
    glint_sweep_desc d = {.models = models, .model_count = 2, .n = n, .n_count = 3};
    assert_int_equal(glint_sweep(&d, out, &err), GLINT_ERR_DOMAIN);
    n[1] = 2;
    models[1] = NULL;
    assert_int_equal(glint_sweep(&d, out, &err), GLINT_ERR_INVALID);
}

static void exponent_ranges(void **state)
{
    (void)state;
    double v[16];
    assert_int_equal(glint_n_range_linear(1, 10, 1, v, 16), 10);
    assert_true(v[0] == 1 && v[9] == 10);
    assert_int_equal(glint_n_range_linear(1, 2, 0.3, v, 16), 4);
    check_near("1:2:0.3 last", v[3], 1.9, 1e-15, 0);
    assert_int_equal(glint_n_range_linear(0.1, 0.7, 0.1, v, 16), 7); /* 0.7 reached */
    assert_true(v[6] == 0.7);
    assert_int_equal(glint_n_range_linear(1, 1000, 1, NULL, 0), 1000);
    assert_int_equal(glint_n_range_log(1, 1000, 1, v, 16), 4);
    assert_true(v[0] == 1 && v[3] == 1000);
    check_near("log 10", v[1], 10, 1e-15, 0);
    assert_int_equal(glint_n_range_log(1, 500, 1, v, 16), 4); /* 1 10 100 500 */
    assert_true(v[3] == 500);
    assert_int_equal(glint_n_range_log(2, 2, 3, v, 16), 1);
    /* bad ranges */
    assert_int_equal(glint_n_range_linear(0, 10, 1, v, 16), 0);
    assert_int_equal(glint_n_range_linear(10, 1, 1, v, 16), 0);
    assert_int_equal(glint_n_range_linear(1, 10, 0, v, 16), 0);
    assert_int_equal(glint_n_range_linear(1, 10, -1, v, 16), 0);
    assert_int_equal(glint_n_range_linear(1, 1e300, 1e-300, v, 16), 0);
    assert_int_equal(glint_n_range_linear(1, NAN, 1, v, 16), 0);
    assert_int_equal(glint_n_range_log(1, 10, 2.5, v, 16), 0);
    assert_int_equal(glint_n_range_log(1, 10, 0, v, 16), 0);
    assert_int_equal(glint_n_range_log(-1, 10, 3, v, 16), 0);
}

/* ---- models that are not finite ---- */

static void a_lobe_that_is_not_finite_is_refused_with_where(void **state)
{
    (void)state;
    /* inf at c = 1, and NaN (0 / 0) at c = 0 */
    static const struct {
        const char *spec;
        double c;
    } bad[] = {{"c / (n (1 - c))", 1.0}, {"(c - 0.5) / (c - 0.5)", 0.5}, {"c / c", 0.0}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        glint_model *m = test_model_parse(bad[i].spec);
        glint_metrics out;
        glint_error err;
        assert_int_equal(glint_metrics_compute(m, 10, &out, &err), GLINT_ERR_NOT_FINITE);
        char where[64];
        snprintf(where, sizeof where, "at c = %.17g", bad[i].c);
        if (!strstr(err.message, m->name) || !strstr(err.message, "n = 10") ||
            !strstr(err.message, where)) {
            print_error("%s: '%s' (want '%s')\n", bad[i].spec, err.message, where);
            fail();
        }
        /* a sweep fails with the first (model, n) in order that fails */
        const glint_model *models[2] = {glint_model_find("schlick"), m};
        double n[3] = {2, 5, 7};
        glint_metrics many[6];
        glint_sweep_desc d = {.models = models, .model_count = 2, .n = n, .n_count = 3};
        assert_int_equal(glint_sweep(&d, many, &err), GLINT_ERR_NOT_FINITE);
        assert_non_null(strstr(err.message, "n = 2 "));
        glint_model_free(m);
    }
}

/* A formula of a table row's function gives the row's metrics: the one
 * code path sees no difference between the kernel and the formula. */
static void a_typed_formula_measures_as_its_row(void **state)
{
    (void)state;
    glint_model *typed = test_model_parse("mine = c / (0.5 n (1 - c^2) + n - n c + c)");
    const glint_model *row = glint_model_find("schlick-mod");
    const glint_model *family = glint_model_find("schlick-mod-k");
    for (double n = 1; n <= 1000; n *= 10) {
        glint_metrics a, b, k;
        assert_int_equal(glint_metrics_compute(typed, n, &a, NULL), GLINT_OK);
        assert_int_equal(glint_metrics_compute(row, n, &b, NULL), GLINT_OK);
        assert_int_equal(glint_metrics_compute(family, n, &k, NULL), GLINT_OK);
        for (int i = 0; i < GLINT_METRIC_COUNT; i++) {
            double va = glint_metrics_value(&a, (glint_metric)i);
            double vb = glint_metrics_value(&b, (glint_metric)i);
            double vk = glint_metrics_value(&k, (glint_metric)i);
            check_near(glint_metric_name((glint_metric)i), va, vb, 1e-9, 1e-15);
            check_near(glint_metric_name((glint_metric)i), vk, vb, 1e-9, 1e-15);
        }
    }
    glint_model_free(typed);
}

/* ---- fitting ---- */

/* The metric of model m with its parameter `name` at p. */
static double metric_at(const glint_model *m, double n, glint_metric metric, const char *name,
                        double p)
{
    glint_model *copy;
    assert_int_equal(glint_model_copy(m, &copy, NULL), GLINT_OK);
    assert_int_equal(glint_model_set_param(copy, name, p, NULL), GLINT_OK);
    glint_metrics out;
    assert_int_equal(glint_metrics_compute(copy, n, &out, NULL), GLINT_OK);
    glint_model_free(copy);
    return glint_metrics_value(&out, metric);
}

static glint_fit_result fit1(const glint_model *m, double n, glint_metric metric)
{
    glint_fit_desc d = {.model = m, .n = n, .metric = metric};
    glint_fit_result r;
    glint_error err;
    if (glint_fit(&d, &r, &err) != GLINT_OK) {
        print_error("%s n=%g: %s\n", m->name, n, err.message);
        fail();
    }
    assert_int_equal(r.count, 1);
    return r;
}

static void fit_is_a_local_minimum(void **state)
{
    (void)state;
    const char *models[] = {"schlick-mod-k", "sg-a", "scaled:schlick", "scaled:schlick-mod",
                            "scaled:sg", "scaled:schlick2"};
    const glint_metric metrics[] = {GLINT_METRIC_MAX_ABS, GLINT_METRIC_RMS,
                                    GLINT_METRIC_ATT_MAX_ABS};
    const double ns[] = {10, 100};
    for (size_t f = 0; f < sizeof models / sizeof models[0]; f++) {
        glint_model *m = test_model_parse(models[f]);
        const char *p = m->params[0].name;
        for (size_t k = 0; k < sizeof metrics / sizeof metrics[0]; k++)
            for (size_t j = 0; j < 2; j++) {
                glint_fit_result r = fit1(m, ns[j], metrics[k]);
                double here = metric_at(m, ns[j], metrics[k], p, r.param[0]);
                double up = metric_at(m, ns[j], metrics[k], p, r.param[0] * 1.01);
                double down = metric_at(m, ns[j], metrics[k], p, r.param[0] * 0.99);
                if (!(here <= up && here <= down && r.value <= r.published_value)) {
                    print_error("%s %s n=%g: p=%.9g gives %.9g; 1.01 p %.9g, 0.99 p %.9g, "
                                "published %.9g\n",
                                models[f], glint_metric_name(metrics[k]), ns[j], r.param[0],
                                here, up, down, r.published_value);
                    fail();
                }
                assert_true(r.value == here);
            }
        glint_model_free(m);
    }
}

/* The bracket is found, not assumed: Schlick's function needs a much larger
 * exponent scale than 1 to fit cos^n, far outside a step of the start. */
static void fit_finds_a_distant_optimum(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("scaled:schlick");
    glint_fit_result r = fit1(m, 50, GLINT_METRIC_MAX_ABS);
    double best = INFINITY;
    for (double s = 0.5; s <= 4.0; s += 0.02) {
        double v = metric_at(m, 50, GLINT_METRIC_MAX_ABS, "s", s);
        best = v < best ? v : best;
    }
    if (!(r.value <= best + 1e-12)) {
        print_error("fit %.9g at s = %.9g; a grid point gives %.9g\n", r.value, r.param[0], best);
        fail();
    }
    assert_true(fabs(r.param[0] - 1.0) > 0.2);
    glint_model_free(m);
}

/* rms of exp(-(n + a) t) against (1 - t)^n, by Simpson in long double. */
static long double sg_a_rms(long double n, long double a)
{
    long double cz = powl(1.0L / 255, 1 / n), ce = powl(0.6L, 1 / n);
    long double s = 0.0L;
    const long double edges[4] = {0.0L, cz, ce, 1.0L};
    for (int z = 0; z < 3; z++) {
        const int m = 2000;
        long double h = (edges[z + 1] - edges[z]) / m;
        for (int i = 0; i <= m; i++) {
            long double c = edges[z] + h * i;
            long double d = expl((n + a) * (c - 1)) - powl(c, n);
            s += d * d * (i == 0 || i == m ? 1 : i % 2 ? 4 : 2) * h / 3;
        }
    }
    return sqrtl(s);
}

static void fit_sg_a_rms_matches_exhaustive_search(void **state)
{
    (void)state;
    const double ns[] = {10, 100};
    const glint_model *sga = glint_model_find("sg-a");
    for (size_t j = 0; j < 2; j++) {
        long double n = ns[j], lo = -2, hi = 4, step = 0.01L, best_a = 0;
        for (int pass = 0; pass < 3; pass++) {
            long double best = INFINITY;
            for (long double a = lo; a <= hi; a += step) {
                long double v = sg_a_rms(n, a);
                if (v < best) {
                    best = v;
                    best_a = a;
                }
            }
            lo = best_a - step;
            hi = best_a + step;
            step /= 50;
        }
        glint_fit_result r = fit1(sga, ns[j], GLINT_METRIC_RMS);
        char what[48];
        snprintf(what, sizeof what, "sg-a rms optimum at n=%g", ns[j]);
        check_near(what, r.param[0], (double)best_a, 0.0, 2e-4);
        check_near("rms there", r.value, (double)sg_a_rms(n, best_a), 1e-5, 0.0);
        check_near("rms at 0.775", r.published_value, (double)sg_a_rms(n, 0.775L), 1e-6, 0.0);
        assert_true(r.published_param[0] == 0.775);
    }
}

static void fit_shape_metric_matches_reference(void **state)
{
    (void)state;
    /* sg(c; s n) has half width where s n (1 - c) = ln 2, cos^n where
     * c = 0.5^(1/n). */
    glint_model *m = test_model_parse("scaled:sg");
    const double ns[] = {1, 10, 1000};
    for (size_t j = 0; j < 3; j++) {
        double n = ns[j];
        glint_fit_result r = fit1(m, n, GLINT_METRIC_HALF_WIDTH_DEG);
        check_near("scale for equal half widths", r.param[0],
                   log(2) / (n * (1 - pow(0.5, 1 / n))), 1e-6, 0.0);
        check_near("the half width itself", r.value, acos(pow(0.5, 1 / n)) * 180 / PI_D, 1e-6,
                   0.0);
    }
    glint_model_free(m);
}

static void fit_minimum_on_the_bound(void **state)
{
    (void)state;
    /* At n = 1, k = 0 is Schlick's function, which is then exactly c. */
    glint_fit_result r = fit1(glint_model_find("schlick-mod-k"), 1, GLINT_METRIC_EPI_MAX_REL);
    assert_true(r.at_bound);
    check_near("k", r.param[0], 0.0, 0.0, 1e-9);
    check_near("value", r.value, 0.0, 0.0, 1e-12);
}

static void fit_reports_no_minimum(void **state)
{
    (void)state;
    /* A larger k darkens every angle, so the leaked tail only shrinks. */
    glint_fit_desc d = {.model = glint_model_find("schlick-mod-k"), .n = 50,
                        .metric = GLINT_METRIC_TAIL_MAX};
    glint_fit_result r;
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "tail_max"));
}

/* An exponent scale searched in ln s: a metric that falls as s grows must
 * fail as it does for a plain parameter, not end where s n overflows. */
static void fit_of_a_scale_reports_no_minimum(void **state)
{
    (void)state;
    /* Schlick's c / (m - m c + c) rises with c, so its tail's maximum is at
     * the zone's end c_z: c_z / (s n (1 - c_z) + c_z), falling in s. */
    glint_model *m = test_model_parse("scaled:schlick");
    const double ns[] = {1, 50};
    for (int i = 0; i < 2; i++) {
        double n = ns[i], cz = pow(1.0 / 255, 1 / n);
        for (double sc = 1; sc <= 1e6; sc *= 100)
            check_near("schlick's tail", metric_at(m, n, GLINT_METRIC_TAIL_MAX, "s", sc),
                       cz / (sc * n * (1 - cz) + cz), 1e-6, 0);
        glint_fit_desc d = {.model = m, .n = n, .metric = GLINT_METRIC_TAIL_MAX};
        glint_fit_result r;
        glint_error err;
        assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "no minimum of tail_max"));
        assert_non_null(strstr(err.message, "keeps falling as s grows"));
    }
    glint_model_free(m);
    /* Kuijk and Blake's b = (m + 65) / (5 m + 31.7) falls to 0.2 as m grows
     * and a to 0: the lobe tends to (g - 0.2)^2 / 0.04, whose extent
     * 0.2 (1 - 255^-1/2) rad (10.74 deg) is approached, never reached,
     * while cos^1000's is 6 deg. */
    m = test_model_parse("scaled:kuijk-blake");
    double limit = 0.2 * (1 - 1 / sqrt(255.0)) * 180 / PI_D;
    double e3 = metric_at(m, 1000, GLINT_METRIC_EXTENT_DEG, "s", 1e3);
    double e5 = metric_at(m, 1000, GLINT_METRIC_EXTENT_DEG, "s", 1e5);
    assert_true(e3 > e5 && e5 > limit);
    check_near("the extent's limit", metric_at(m, 1000, GLINT_METRIC_EXTENT_DEG, "s", 1e12),
               limit, 1e-6, 0);
    glint_fit_desc d = {.model = m, .n = 1000, .metric = GLINT_METRIC_EXTENT_DEG};
    glint_fit_result r;
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "keeps falling as s grows"));
    glint_model_free(m);
}

/* cos^n's extent: where c^n = 1/255. */
static double reference_extent_deg(double n)
{
    return acos(pow(1.0 / 255, 1 / n)) * 180 / PI_D;
}

/* A start where the metric is flat: extent_deg is 90 for every lobe still
 * above 1/255 at c = 0. exp(k (c - 1)) reaches 1/255 at cos^n's extent
 * where k = ln 255 / (1 - 255^(-1/n)); sg-a's k is n + a. The fit must
 * look beyond the flat stretch and find them. */
static void fit_from_a_flat_start_finds_the_minimum(void **state)
{
    (void)state;
    double n = 2, k = log(255.0) / (1 - pow(255.0, -1 / n));
    glint_fit_result r = fit1(glint_model_find("sg-a"), n, GLINT_METRIC_EXTENT_DEG);
    assert_true(r.published_value == 90);
    check_near("sg-a's a for cos^2's extent", r.param[0], k - n, 1e-6, 0);
    check_near("the extent", r.value, reference_extent_deg(n), 1e-6, 0);
    assert_false(r.flat);

    n = 10;
    k = log(255.0) / (1 - pow(255.0, -1 / n));
    glint_model *m = test_model_parse("div = exp(k (c - 1)) ; k = 1");
    r = fit1(m, n, GLINT_METRIC_EXTENT_DEG);
    check_near("k for cos^10's extent", r.param[0], k, 1e-6, 0);
    check_near("the extent", r.value, reference_extent_deg(n), 1e-6, 0);
    glint_model_free(m);
}

/* Where nothing lower turns up, a flat start is an answer only if it is
 * exact; otherwise the fit fails, saying so. */
static void fit_on_a_flat_stretch_says_so(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("flat = c^n + 0 * k ; k = 3");
    glint_fit_result r = fit1(m, 10, GLINT_METRIC_MAX_ABS);
    assert_true(r.flat);
    assert_true(r.param[0] == 3 && r.value == 0);
    glint_model_free(m);

    m = test_model_parse("off = c^n + 0.5 + 0 * k ; k = 3"); /* max_abs 0.5 for every k */
    glint_fit_desc d = {.model = m, .n = 10, .metric = GLINT_METRIC_MAX_ABS};
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "flat around k = 3"));
    glint_model_free(m);
}

/* A flat stretch that ends in a dip narrower than the scan's steps: sg-a
 * at n = 1 is flat at 90 for n + a < ln 255 (it is above 1/255 at c = 0),
 * and cos's extent lies a few hundredths of a past that edge; a tenth
 * or two beyond, the extent is far below it. The edge is found and
 * looked past. */
static void fit_past_the_edge_of_a_flat_stretch(void **state)
{
    (void)state;
    double n = 1, k = log(255.0) / (1 - pow(255.0, -1 / n));
    const glint_model *sga = glint_model_find("sg-a");
    check_near("sg-a at its best a", metric_at(sga, n, GLINT_METRIC_EXTENT_DEG, "a", k - n),
               reference_extent_deg(n), 1e-6, 0);
    assert_true(metric_at(sga, n, GLINT_METRIC_EXTENT_DEG, "a", k - n + 0.2) < 89.0);
    glint_fit_result r = fit1(sga, n, GLINT_METRIC_EXTENT_DEG);
    check_near("sg-a's a for cos's extent", r.param[0], k - n, 1e-6, 0);
    check_near("the extent", r.value, reference_extent_deg(n), 1e-6, 0);
    assert_false(r.flat);
}

/* The answer is never worse than the start: starts that are cos^n itself
 * (value 0) come back as they are, for one parameter and for two. */
static void fit_is_never_worse_than_the_start(void **state)
{
    (void)state;
    const char *specs[] = {"x = c^(k n) ; k = 1", "x = c^n + k ; k = 0"};
    const double start[] = {1, 0};
    for (int i = 0; i < 2; i++) {
        glint_model *m = test_model_parse(specs[i]);
        glint_fit_result r = fit1(m, 10, GLINT_METRIC_MAX_ABS);
        assert_true(r.published_value == 0);
        assert_true(r.value == 0);
        assert_true(r.param[0] == start[i]);
        glint_model_free(m);
    }
    if (!glint_fit_has_multi())
        return;
    /* pow-trunc at m = 4, a = n / 4 is 0 for c <= 1 - 4 / n (0.6 at n = 10),
     * below cos^10's zone end 255^-0.1 = 0.575: its tail is exactly 0. */
    glint_fit_desc d = {.model = glint_model_find("pow-trunc"), .n = 10,
                        .metric = GLINT_METRIC_TAIL_MAX};
    glint_fit_result r;
    assert_int_equal(glint_fit(&d, &r, NULL), GLINT_OK);
    assert_true(r.published_value == 0 && r.value == 0);
    assert_true(r.param[0] == 4 && r.param[1] == 2.5);
}

/* A parameter named twice is named as such, not counted. */
static void fit_of_a_parameter_named_twice(void **state)
{
    (void)state;
    const char *twice[] = {"a", "a"};
    glint_fit_desc d = {.model = glint_model_find("sg-a"), .n = 10,
                        .metric = GLINT_METRIC_MAX_ABS, .params = twice, .param_count = 2};
    glint_fit_result r;
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_INVALID);
    assert_string_equal(err.message, "'a' is named twice");
}

/* The typed formula and the table's family are one code path: the same
 * optimum to the digits a fit has. */
static void fit_of_a_typed_family_equals_the_rows(void **state)
{
    (void)state;
    glint_model *typed = test_model_parse("kmod = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5");
    glint_fit_result a = fit1(typed, 100, GLINT_METRIC_MAX_ABS);
    glint_fit_result b = fit1(glint_model_find("schlick-mod-k"), 100, GLINT_METRIC_MAX_ABS);
    check_near("k", a.param[0], b.param[0], 1e-6, 0.0);
    check_near("max_abs", a.value, b.value, 1e-9, 0.0);
    check_near("k = 0.437", a.param[0], 0.437, 0.0, 5e-4);
    glint_model_free(typed);
}

/* The configuration says whether the library was built with NLopt
 * (GLINT_TEST_NLOPT); the library must agree. 1 when it has NLopt; without
 * it, a fit of two parameters must be refused, saying what it lacks, and
 * the caller's check ends there (0). */
static int nlopt_as_configured(void)
{
    assert_int_equal(glint_fit_has_multi(), GLINT_TEST_NLOPT);
    if (glint_fit_has_multi())
        return 1;
    glint_model *m = test_model_parse("c^(p n + q) ; p = 1.3, q = 0.5");
    glint_fit_desc d = {.model = m, .n = 40, .metric = GLINT_METRIC_MAX_ABS};
    glint_fit_result r;
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_UNSUPPORTED);
    assert_non_null(strstr(err.message, "needs NLopt"));
    glint_model_free(m);
    print_message("this build has no NLopt: two parameters are refused, as documented\n");
    return 0;
}

/* Two parameters at once, where the optimum is known: c^(p n + q) is cos^n
 * itself wherever p n + q = n (a line of optima). */
static void fit_of_two_parameters_finds_the_known_optimum(void **state)
{
    (void)state;
    if (!nlopt_as_configured())
        return;
    glint_model *m = test_model_parse("c^(p n + q) ; p = 1.3, q = 0.5");
    glint_fit_desc d = {.model = m, .n = 40, .metric = GLINT_METRIC_MAX_ABS};
    glint_fit_result r;
    glint_error err;
    if (glint_fit(&d, &r, &err) != GLINT_OK) {
        print_error("%s\n", err.message);
        fail();
    }
    assert_int_equal(r.count, 2);
    check_near("p n + q", r.param[0] * 40 + r.param[1], 40.0, 1e-5, 0.0);
    check_near("max_abs", r.value, 0.0, 0.0, 1e-5);
    assert_true(r.published_param[0] == 1.3 && r.published_param[1] == 0.5);
    glint_model_free(m);
}

/* Two parameters with an optimum nothing gives in closed form: no point of
 * a grid around it is better, and it is a local minimum. */
static void fit_of_two_parameters_beats_a_grid(void **state)
{
    (void)state;
    if (!nlopt_as_configured())
        return;
    glint_model *m = test_model_parse("exp(-(s n + a) (1 - c)) ; s = 1, a = 0.775");
    glint_fit_desc d = {.model = m, .n = 50, .metric = GLINT_METRIC_RMS};
    glint_fit_result r;
    assert_int_equal(glint_fit(&d, &r, NULL), GLINT_OK);
    glint_model *copy;
    assert_int_equal(glint_model_copy(m, &copy, NULL), GLINT_OK);
    for (double s = 0.7; s <= 1.3; s += 0.1)
        for (double a = -5; a <= 5; a += 1) {
            glint_metrics out;
            glint_model_set_param(copy, "s", s, NULL);
            glint_model_set_param(copy, "a", a, NULL);
            assert_int_equal(glint_metrics_compute(copy, 50, &out, NULL), GLINT_OK);
            assert_true(r.value <= out.rms);
        }
    for (int k = 0; k < 4; k++) {
        glint_metrics out;
        glint_model_set_param(copy, "s", r.param[0] * (k & 1 ? 1.001 : 0.999), NULL);
        glint_model_set_param(copy, "a", r.param[1] + (k & 2 ? 0.01 : -0.01), NULL);
        assert_int_equal(glint_metrics_compute(copy, 50, &out, NULL), GLINT_OK);
        assert_true(r.value <= out.rms);
    }
    glint_model_free(copy);
    glint_model_free(m);
}

/* Fitting a subset keeps the others: pow-trunc's a at m = 4 (Guardado and
 * Beaudoin's minimax), against a fine search over a. */
static void fit_of_one_parameter_of_several(void **state)
{
    (void)state;
    const glint_model *p = glint_model_find("pow-trunc");
    const char *which[] = {"a"};
    glint_fit_desc d = {.model = p, .n = 100, .metric = GLINT_METRIC_MAX_ABS, .params = which,
                        .param_count = 1};
    glint_fit_result r;
    assert_int_equal(glint_fit(&d, &r, NULL), GLINT_OK);
    assert_int_equal(r.count, 1);
    assert_int_equal(r.index[0], 1);
    assert_true(r.published_param[0] == 25); /* Lyon's n / m */
    double best = INFINITY;
    for (double a = 15; a <= 35; a += 0.05) {
        double v = metric_at(p, 100, GLINT_METRIC_MAX_ABS, "a", a);
        best = v < best ? v : best;
    }
    assert_true(r.value <= best + 1e-12);
    const char *bad[] = {"z"};
    d.params = bad;
    glint_error err;
    assert_int_equal(glint_fit(&d, &r, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'z'"));
    glint_fit_desc none = {.model = glint_model_find("schlick"), .n = 10,
                           .metric = GLINT_METRIC_MAX_ABS};
    assert_int_equal(glint_fit(&none, &r, &err), GLINT_ERR_INVALID);
}

/* glint_metric_distance against closed forms: the energy as |ln ratio|,
 * symmetric in a factor; angles in degrees from the reference's; errors as
 * they are. */
static void metric_distance_is_the_closed_form(void **state)
{
    (void)state;
    const double ln2 = 0.69314718055994530942;
    check_near("energy 2", glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 2, 1), ln2, 1e-15, 0);
    check_near("energy 1/2", glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 0.5, 1), ln2, 1e-15,
               0);
    check_near("energy 3 of 1.5", glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 3, 1.5), ln2,
               1e-15, 0);
    check_near("energy e^-3", glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, exp(-3.0), 1), 3,
               1e-15, 0);
    /* twice the light is farther than 1.5 times it, half of it farther than 2/3 */
    assert_true(glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 1.5, 1) <
                glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 0.5, 1));
    assert_true(glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 1, 1) == 0);
    assert_true(isinf(glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, 0, 1)));
    assert_true(isinf(glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, -0.5, 1)));
    assert_true(isnan(glint_metric_distance(GLINT_METRIC_ENERGY_RATIO, NAN, 1)));
    assert_true(glint_metric_distance(GLINT_METRIC_HALF_WIDTH_DEG, 10, 12.5) == 2.5);
    assert_true(glint_metric_distance(GLINT_METRIC_EXTENT_DEG, 30, 20) == 10);
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric m = (glint_metric)k;
        if (m != GLINT_METRIC_ENERGY_RATIO && m != GLINT_METRIC_HALF_WIDTH_DEG &&
            m != GLINT_METRIC_EXTENT_DEG)
            assert_true(glint_metric_distance(m, 0.25, 123) == 0.25);
    }
}

/* k c^n reflects k times cos^n's light: the energy fit's answer is k = 1,
 * from either side. */
static void fit_of_energy_finds_the_closed_form(void **state)
{
    (void)state;
    const char *specs[] = {"kc = k * c^n ; k = 0.5", "kc = k * c^n ; k = 4"};
    for (int i = 0; i < 2; i++) {
        glint_model *m = test_model_parse(specs[i]);
        glint_fit_desc d = {.model = m, .n = 20, .metric = GLINT_METRIC_ENERGY_RATIO};
        glint_fit_result r;
        assert_int_equal(glint_fit(&d, &r, NULL), GLINT_OK);
        check_near("k", r.param[0], 1, 1e-6, 0);
        check_near("energy", r.value, 1, 1e-6, 0);
        check_near("published energy", r.published_value, i ? 4 : 0.5, 1e-6, 0);
        glint_model_free(m);
    }
    /* pow-trunc's lobe (1 - a (1 - c))^m reflects 1 / (a (m + 1)) for a >= 1,
     * cos^n 1 / (n + 1): every (m, a) on the curve a (m + 1) = n + 1 is a
     * minimum of the energy's distance, and the fit must land on it. */
    if (!glint_fit_has_multi())
        return;
    const double ns[] = {10, 100};
    for (int i = 0; i < 2; i++) {
        glint_fit_desc d = {.model = glint_model_find("pow-trunc"), .n = ns[i],
                            .metric = GLINT_METRIC_ENERGY_RATIO};
        glint_fit_result r;
        assert_int_equal(glint_fit(&d, &r, NULL), GLINT_OK);
        assert_int_equal(r.count, 2);
        assert_string_equal(d.model->params[r.index[0]].name, "m");
        assert_string_equal(d.model->params[r.index[1]].name, "a");
        double m = r.param[0], a = r.param[1];
        assert_true(a >= 1);
        check_near("a (m + 1)", a * (m + 1), ns[i] + 1, 1e-6, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(schlick_at_n1_is_exact),
        cmocka_unit_test(schlick_epicenter_limit),
        cmocka_unit_test(phong_energy_and_widths),
        cmocka_unit_test(sg_energy_closed_form),
        cmocka_unit_test(sg_never_reaches_the_levels_below_small_n),
        cmocka_unit_test(zone_boundaries_closed_form),
        cmocka_unit_test(exponents_outside_the_range_are_refused),
        cmocka_unit_test(metrics_reject_bad_input),
        cmocka_unit_test(brute_force_matches),
        cmocka_unit_test(sweep_equals_single_computations),
        cmocka_unit_test(sweep_rejects_bad_input),
        cmocka_unit_test(exponent_ranges),
        cmocka_unit_test(a_lobe_that_is_not_finite_is_refused_with_where),
        cmocka_unit_test(a_typed_formula_measures_as_its_row),
        cmocka_unit_test(fit_is_a_local_minimum),
        cmocka_unit_test(fit_finds_a_distant_optimum),
        cmocka_unit_test(fit_sg_a_rms_matches_exhaustive_search),
        cmocka_unit_test(fit_shape_metric_matches_reference),
        cmocka_unit_test(fit_minimum_on_the_bound),
        cmocka_unit_test(fit_reports_no_minimum),
        cmocka_unit_test(fit_of_a_scale_reports_no_minimum),
        cmocka_unit_test(fit_from_a_flat_start_finds_the_minimum),
        cmocka_unit_test(fit_on_a_flat_stretch_says_so),
        cmocka_unit_test(fit_past_the_edge_of_a_flat_stretch),
        cmocka_unit_test(fit_is_never_worse_than_the_start),
        cmocka_unit_test(fit_of_a_parameter_named_twice),
        cmocka_unit_test(fit_of_a_typed_family_equals_the_rows),
        cmocka_unit_test(fit_of_two_parameters_finds_the_known_optimum),
        cmocka_unit_test(fit_of_two_parameters_beats_a_grid),
        cmocka_unit_test(fit_of_one_parameter_of_several),
        cmocka_unit_test(metric_distance_is_the_closed_form),
        cmocka_unit_test(fit_of_energy_finds_the_closed_form),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
