/* glint shader --check's library part: the bound derived from Vulkan's
 * precision rules, the HLSL harness, and (where lavapipe is here) every
 * model's GLSL and HLSL run on it within that bound, and a shader with a
 * sign flipped failing. */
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

static const glint_shader_lang both[] = {GLINT_SHADER_GLSL, GLINT_SHADER_HLSL};

static void bound_is_rounding_at_least_and_grows_with_pow(void **state)
{
    (void)state;
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *phong = glint_model_find("phong");
    double v = glint_schlick_f64(0.5, 10.0);
    double e = glint_shader_check_allowance(schlick, 0.5, 10.0);
    /* the division's 2.5 ULP and three roundings before it, no more than
     * a few ULP more */
    assert_true(e >= 2.5 * 0x1p-24 * v && e < 16 * 0x1p-23 * v);
    /* pow inherits log2's absolute 2^-21 times n: far more at n = 1000 */
    double p = glint_phong_f64(0.99, 1000.0);
    double ep = glint_shader_check_allowance(phong, 0.99, 1000.0);
    assert_true(ep > 1000.0 * 0x1p-21 * p * 0.69);
    /* no promise where a division's divisor can be 0 */
    glint_model *m;
    glint_error err;
    assert_int_equal(glint_model_parse("c / (c - 0.5)", &m, &err), GLINT_OK);
    assert_true(isinf(glint_shader_check_allowance(m, 0.5, 10.0)));
    glint_model_free(m);
    assert_true(isnan(glint_shader_check_allowance(NULL, 0.5, 10.0)));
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

static int lavapipe_here(void)
{
    char why[400];
    if (glint_shader_check_available(why, sizeof why))
        return 1;
    print_message("skipped: %s\n", why);
    return 0;
}

static glint_shader_check_report *check(const glint_model *const *models, size_t count,
                                        char *(*edit)(const char *, void *))
{
    glint_shader_check_request rq = {.models = models,
                                     .model_count = count,
                                     .langs = both,
                                     .lang_count = 2,
                                     .stride = TEST_STRIDE,
                                     .edit = edit};
    glint_shader_check_report *r = NULL;
    glint_error err;
    glint_result rc = glint_shader_check(&rq, &r, &err);
    if (rc != GLINT_OK)
        fail_msg("glint_shader_check: %s", err.message);
    assert_int_equal(r->row_count, 2 * count * GLINT_SHADER_CHECK_EXPONENTS);
    return r;
}

static void every_model_and_three_formulas_within_their_bounds(void **state)
{
    (void)state;
    if (!lavapipe_here())
        skip();
    const glint_model *models[32];
    size_t count = 0;
    for (size_t i = 0; i < glint_model_count(); i++)
        models[count++] = glint_model_at(i);
    /* a parameter; a power of a non-whole exponent (above 1: lavapipe's
     * log2 of a denormal is neither flushed nor within Vulkan's 3 ULP, and
     * an exponent below 1 makes that a normal result; docs/SHADERS.md); a
     * piecewise ?: */
    const char *formulas[] = {"c / (k n (1 - c^2) + n - n c + c) ; k = 0.35", "c^(n + 0.5)",
                              "c < 1 - 4 / n ? 0 : (1 - (n / 4) (1 - c))^4"};
    glint_model *owned[3];
    glint_error err;
    for (size_t i = 0; i < 3; i++) {
        assert_int_equal(glint_model_parse(formulas[i], &owned[i], &err), GLINT_OK);
        models[count++] = owned[i];
    }
    glint_shader_check_report *r = check(models, count, NULL);
    for (size_t k = 0; k < r->row_count; k++) {
        const glint_shader_check_row *row = &r->rows[k];
        if (!row->pass)
            fail_msg("%s in %s at n = %g: %zu values over the bound (first c = %.9g), rules %d %d",
                     models[row->model]->name, row->lang ? "HLSL" : "GLSL", (double)row->n,
                     row->over, (double)row->over_c, row->negative_ok, row->above_ok);
        assert_true(row->worst_use <= 1.0);
    }
    assert_int_equal(r->failed, 0);
    assert_true(r->values > 1040000000u / TEST_STRIDE);
    glint_shader_check_free(r);
    for (size_t i = 0; i < 3; i++)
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

/* ... and the result negated. */
static char *negate_result(const char *source, void *ctx)
{
    (void)ctx;
    const char *from = ": glint_r;";
    const char *at = strstr(source, from);
    size_t len = strlen(source);
    char *s = malloc(len + 2);
    if (!s || !at)
        return s ? strcpy(s, source) : NULL;
    size_t head = (size_t)(at - source) + 2;
    memcpy(s, source, head);
    s[head] = '-';
    memcpy(s + head + 1, source + head, len - head + 1);
    return s;
}

static void a_shader_with_a_sign_flipped_fails(void **state)
{
    (void)state;
    if (!lavapipe_here())
        skip();
    const glint_model *models[] = {glint_model_find("schlick"), glint_model_find("sg")};
    glint_shader_check_report *r = check(models, 2, flip_first_minus);
    /* every row of both models and both languages */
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
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bound_is_rounding_at_least_and_grows_with_pow),
        cmocka_unit_test(hlsl_harness_is_a_compute_shader_around_the_function),
        cmocka_unit_test(every_model_and_three_formulas_within_their_bounds),
        cmocka_unit_test(a_shader_with_a_sign_flipped_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
