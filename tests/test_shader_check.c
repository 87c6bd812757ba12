/* glint shader --check's library part: the bound derived from the
 * languages' precision rules, the HLSL and WGSL harnesses, and every
 * model's GLSL and HLSL run on lavapipe and its WGSL on WebGPU in Chromium
 * (each where it is here) within that bound, and a shader with a sign
 * flipped failing in every language. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../src/gpu/check.h"

/* A coarse stride: the CLI's default is dense; the tests keep to seconds. */
enum { TEST_STRIDE = 8192 };

static const glint_shader_lang all_langs[] = {GLINT_SHADER_GLSL, GLINT_SHADER_HLSL,
                                               GLINT_SHADER_WGSL};

static void bound_is_rounding_at_least_and_grows_with_pow(void **state)
{
    (void)state;
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *phong = glint_model_find("phong");
    double v = glint_schlick_f64(0.5, 10.0);
    double e = glint_shader_check_allowance(schlick, GLINT_SHADER_GLSL, 0.5, 10.0);
    /* the division's 2.5 ULP and three roundings before it, no more than
     * a few ULP more */
    assert_true(e >= 2.5 * 0x1p-24 * v && e < 16 * 0x1p-23 * v);
    /* pow inherits log2's absolute 2^-21 times n: far more at n = 1000 */
    double p = glint_phong_f64(0.99, 1000.0);
    double ep = glint_shader_check_allowance(phong, GLINT_SHADER_GLSL, 0.99, 1000.0);
    assert_true(ep > 1000.0 * 0x1p-21 * p * 0.69);
    /* WGSL states the same accuracy as Vulkan for these: the same bound */
    assert_true(glint_shader_check_allowance(phong, GLINT_SHADER_WGSL, 0.99, 1000.0) == ep);
    assert_true(glint_shader_check_allowance(schlick, GLINT_SHADER_HLSL, 0.5, 10.0) == e);
    /* no promise where a division's divisor can be 0 */
    glint_model *m;
    glint_error err;
    assert_int_equal(glint_model_parse("c / (c - 0.5)", &m, &err), GLINT_OK);
    assert_true(isinf(glint_shader_check_allowance(m, GLINT_SHADER_GLSL, 0.5, 10.0)));
    glint_model_free(m);
    assert_true(isnan(glint_shader_check_allowance(NULL, GLINT_SHADER_GLSL, 0.5, 10.0)));
    /* a whole power written as products: c^3 is two roundings off, not
     * pow's exp2(3 log2(c)) */
    assert_int_equal(glint_model_parse("c^3", &m, &err), GLINT_OK);
    double c3 = 0.7 * 0.7 * 0.7;
    double e3 = glint_shader_check_allowance(m, GLINT_SHADER_WGSL, 0.7, 10.0);
    assert_true(e3 >= 0x1p-24 * c3 && e3 < 3 * 0x1p-24 * c3 * 1.01);
    glint_model_free(m);
}

static void hlsl_harness_is_a_compute_shader_around_the_function(void **state)
{
    (void)state;
    const char *fn = "float glint_x(float c, float n)\n{\n    return c;\n}\n";
    char *src = glint_shader_check_hlsl_harness(fn, "glint_x");
    assert_non_null(src);
    assert_non_null(strstr(src, fn));
    assert_non_null(strstr(src, "[numthreads(64, 1, 1)]"));
    assert_non_null(strstr(src, "RWStructuredBuffer<float> glint_rs"));
    assert_non_null(strstr(src, "glint_rs[id.x] = glint_x(glint_cs[id.x], glint_u.n);"));
    free(src);
}

static void wgsl_harness_is_a_compute_shader_around_the_function(void **state)
{
    (void)state;
    const char *fn = "fn glint_x(c: f32, n: f32) -> f32\n{\n    return c;\n}\n";
    char *src = glint_shader_check_wgsl_harness(fn, "glint_x");
    assert_non_null(src);
    assert_non_null(strstr(src, fn));
    assert_non_null(strstr(src, "@compute @workgroup_size(64)"));
    assert_non_null(strstr(src, "var<storage, read_write> glint_rs: array<f32>"));
    assert_non_null(strstr(src, "glint_rs[i] = glint_x(glint_cs[i], glint_n.x);"));
    free(src);
}

/* The languages that run here: GLSL and HLSL with lavapipe, WGSL with
 * Chromium (scripts/deps.sh installs both). A build without the GPU
 * compiler runs WGSL alone and says so; a language that should run and
 * cannot is a failure, not a skip. */
static size_t langs_here(glint_shader_lang *langs, int *missing)
{
    size_t n = 0;
    *missing = 0;
    for (size_t l = 0; l < 3; l++) {
        char why[400];
        if (glint_shader_check_available(all_langs[l], why, sizeof why)) {
            langs[n++] = all_langs[l];
            continue;
        }
        print_message("%s cannot run: %s\n", l == 2 ? "WGSL" : l ? "HLSL" : "GLSL", why);
#ifndef GLINT_HAVE_GPU
        if (l < 2)
            continue; /* no GPU compiler in this build: expected */
#endif
        *missing = 1;
    }
    return n;
}

static const char *lang_label(glint_shader_lang l)
{
    return l == GLINT_SHADER_WGSL ? "WGSL" : l == GLINT_SHADER_HLSL ? "HLSL" : "GLSL";
}

static glint_shader_lang langs[3];
static size_t lang_count;

static glint_shader_check_report *check(const glint_model *const *models, size_t count,
                                        char *(*edit)(const char *, void *))
{
    glint_shader_check_request rq = {.models = models,
                                     .model_count = count,
                                     .langs = langs,
                                     .lang_count = lang_count,
                                     .stride = TEST_STRIDE,
                                     .edit = edit};
    glint_shader_check_report *r = NULL;
    glint_error err;
    glint_result rc = glint_shader_check(&rq, &r, &err);
    if (rc != GLINT_OK)
        fail_msg("glint_shader_check: %s", err.message);
    assert_int_equal(r->row_count, lang_count * count * GLINT_SHADER_CHECK_EXPONENTS);
    return r;
}

static void every_model_and_three_formulas_within_their_bounds(void **state)
{
    (void)state;
    const glint_model *models[32];
    size_t count = 0;
    for (size_t i = 0; i < glint_model_count(); i++)
        models[count++] = glint_model_at(i);
    /* a parameter; a power of a non-whole exponent (above 1: lavapipe's
     * log2 of a denormal is neither flushed nor within Vulkan's 3 ULP, and
     * an exponent below 1 makes that a normal result; docs/SHADERS.md); a
     * piecewise ?:; parameters named as WGSL's keywords (renamed there) */
    const char *formulas[] = {"c / (k n (1 - c^2) + n - n c + c) ; k = 0.35", "c^(n + 0.5)",
                              "c < 1 - 4 / n ? 0 : (1 - (n / 4) (1 - c))^4",
                              "c^(fn + let + var) ; fn = 2, let = 3, var = n"};
    enum { FORMULAS = sizeof formulas / sizeof formulas[0] };
    glint_model *owned[FORMULAS + 1];
    glint_error err;
    /* and a scaled model: the base at s n, s a float product */
    assert_int_equal(glint_model_parse("scaled:schlick", &owned[FORMULAS], &err), GLINT_OK);
    assert_int_equal(glint_model_set_param(owned[FORMULAS], "s", 0.37, &err), GLINT_OK);
    models[count++] = owned[FORMULAS];
    for (size_t i = 0; i < FORMULAS; i++) {
        assert_int_equal(glint_model_parse(formulas[i], &owned[i], &err), GLINT_OK);
        models[count++] = owned[i];
    }
    glint_shader_check_report *r = check(models, count, NULL);
    for (size_t k = 0; k < r->row_count; k++) {
        const glint_shader_check_row *row = &r->rows[k];
        if (!row->pass)
            fail_msg("%s in %s at n = %g: %zu values over the bound (first c = %.9g), rules %d %d",
                     models[row->model]->name, lang_label(langs[row->lang]), (double)row->n,
                     row->over, (double)row->over_c, row->negative_ok, row->above_ok);
        assert_true(row->worst_use <= 1.0);
        assert_true(row->values > 1040000000u / TEST_STRIDE);
    }
    assert_int_equal(r->failed, 0);
    glint_shader_check_free(r);
    for (size_t i = 0; i <= FORMULAS; i++)
        glint_model_free(owned[i]);
}

/* The negative control: the function's first " - " made " + ". */
static char *flip_first_minus(const char *source, void *ctx)
{
    (void)ctx;
    size_t len = strlen(source) + 1;
    char *s = malloc(len);
    if (s)
        memcpy(s, source, len);
    char *body = s ? strstr(s, "\n{") : NULL;
    char *at = body ? strstr(body, " - ") : NULL;
    if (at)
        at[1] = '+';
    return s;
}

/* ... and the result negated: the function's last "return X;" made
 * "return -(X);", in any of the languages. */
static char *negate_result(const char *source, void *ctx)
{
    (void)ctx;
    size_t len = strlen(source);
    char *s = malloc(len + 4);
    const char *at = NULL;
    for (const char *p = strstr(source, "    return "); p; p = strstr(p + 1, "    return "))
        at = p;
    const char *semi = at ? strchr(at, ';') : NULL;
    if (!s || !semi)
        return s ? strcpy(s, source) : NULL;
    size_t head = (size_t)(at - source) + strlen("    return "), mid = (size_t)(semi - source);
    memcpy(s, source, head);
    memcpy(s + head, "-(", 2);
    memcpy(s + head + 2, source + head, mid - head);
    s[mid + 2] = ')';
    memcpy(s + mid + 3, source + mid, len - mid + 1);
    return s;
}

static void a_shader_with_a_sign_flipped_fails(void **state)
{
    (void)state;
    const glint_model *models[] = {glint_model_find("schlick"), glint_model_find("sg")};
    glint_shader_check_report *r = check(models, 2, flip_first_minus);
    /* every row of both models and every language */
    assert_int_equal(r->failed, (int)r->row_count);
    for (size_t k = 0; k < r->row_count; k++)
        assert_true(r->rows[k].over > 0 && r->rows[k].worst_use > 1.0);
    glint_shader_check_free(r);
    const glint_model *phong[] = {glint_model_find("phong")};
    r = check(phong, 1, negate_result);
    assert_int_equal(r->failed, (int)r->row_count);
    glint_shader_check_free(r);
}

int main(void)
{
    int missing;
    lang_count = langs_here(langs, &missing);
    if (missing)
        return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bound_is_rounding_at_least_and_grows_with_pow),
        cmocka_unit_test(hlsl_harness_is_a_compute_shader_around_the_function),
        cmocka_unit_test(wgsl_harness_is_a_compute_shader_around_the_function),
        cmocka_unit_test(every_model_and_three_formulas_within_their_bounds),
        cmocka_unit_test(a_shader_with_a_sign_flipped_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
