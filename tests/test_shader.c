/* Shader export: the formula text of every model, parsed, evaluates to the
 * model's own f64 function; the parser refuses what it cannot read; the
 * emitted source carries the domain rules. (tests/test_shader_cli.sh
 * compiles every emitted shader with glslangValidator.) */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shader.h"

static void every_formula_text_is_its_function(void **state)
{
    (void)state;
    const double ns[] = {1, 2, 7.5, 50, 1000};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        glint_formula f;
        glint_error err;
        if (glint_formula_parse(m->formula, &f, &err) != GLINT_OK)
            fail_msg("%s: %s", m->name, err.message);
        for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++)
            for (int i = 0; i <= 1000; i++) {
                double c = i / 1000.0, want = m->f64(c, ns[k]), got = glint_formula_eval(&f, c, ns[k]);
                /* the printed form cancels in n - n c where the f64 form does not */
                if (!(fabs(got - want) <= 1e-7 * fabs(want) + 1e-300))
                    fail_msg("%s at c = %g, n = %g: formula text %.17g, function %.17g", m->name, c,
                             ns[k], got, want);
            }
    }
}

static void the_parser_reads_precedence_and_juxtaposition(void **state)
{
    (void)state;
    glint_formula f;
    assert_int_equal(glint_formula_parse("2 c^2 + 3 (n - 1) / 2", &f, NULL), GLINT_OK);
    assert_true(fabs(glint_formula_eval(&f, 0.5, 5) - (2 * 0.25 + 3 * 4 / 2.0)) < 1e-15);
    assert_int_equal(glint_formula_parse("2^3^2", &f, NULL), GLINT_OK); /* right-associative */
    assert_true(glint_formula_eval(&f, 0, 0) == 512);
    assert_int_equal(glint_formula_parse("-c^2", &f, NULL), GLINT_OK);
    assert_true(glint_formula_eval(&f, 3, 0) == -9);
    assert_int_equal(glint_formula_parse("exp(n (c - 1))", &f, NULL), GLINT_OK);
    assert_true(fabs(glint_formula_eval(&f, 0.5, 2) - exp(-1.0)) < 1e-15);
}

static void the_parser_refuses_what_it_cannot_read(void **state)
{
    (void)state;
    const char *bad[] = {"", "c +", "(c", "x", "c ) 2", "exp c", "2 $ 3"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        glint_formula f;
        glint_error err;
        if (glint_formula_parse(bad[i], &f, &err) != GLINT_ERR_INVALID)
            fail_msg("'%s' parsed", bad[i]);
        assert_non_null(strstr(err.message, "position"));
    }
}

static void emitted_functions_carry_the_domain_rules(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        for (int lang = 0; lang < 2; lang++) {
            char *src;
            glint_error err;
            assert_int_equal(glint_shader_emit((glint_model_id)id, (glint_shader_lang)lang, 0, &src,
                                               &err),
                             GLINT_OK);
            char name[64], sig[96];
            glint_shader_function_name((glint_model_id)id, name, sizeof name);
            snprintf(sig, sizeof sig, "float %s(float c, float n)", name);
            assert_non_null(strstr(src, sig));
            assert_non_null(strstr(src, "if (isnan(c))"));
            assert_non_null(strstr(src, "if (c < 0.0)"));
            assert_non_null(strstr(src, "c = min(c, 1.0);"));
            /* in the code (the comment quotes the formula), powers became
             * pow() or products */
            const char *ret = strstr(src, "    return ");
            assert_non_null(ret);
            assert_null(strchr(ret, '^'));
            free(src);
        }
    }
    char name[64];
    glint_shader_function_name(GLINT_MODEL_SCHLICK_MOD, name, sizeof name);
    assert_string_equal(name, "glint_schlick_mod");
    char *src;
    assert_int_equal(glint_shader_emit(GLINT_MODEL_COUNT, GLINT_SHADER_GLSL, 0, &src, NULL),
                     GLINT_ERR_UNKNOWN_MODEL);
    assert_null(src);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_formula_text_is_its_function),
        cmocka_unit_test(the_parser_reads_precedence_and_juxtaposition),
        cmocka_unit_test(the_parser_refuses_what_it_cannot_read),
        cmocka_unit_test(emitted_functions_carry_the_domain_rules),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
