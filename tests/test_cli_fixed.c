/* The --fixed option and the resolver of the integer forms (cli/fixed.c),
 * through the option parser as a command sees them: defaults, the order of
 * -m, the tables' names, pow-trunc's m, and every refusal with status 2. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../cli/fixed.h"

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL", "a model"},
    CLI_MODEL_OPTION_ROWS,
    CLI_FIXED_OPTION_ROW,
    {0},
};

static const cli_command command = {.name = "fixed-test", .options = options};

/* Parses argv (NULL-terminated, argv[0] the command) into models and fx
 * and resolves them; the status of the first step that fails, else 0. */
static int resolve(cli_models *models, cli_fixed *fx, int defaults, const char **args)
{
    char *argv[32];
    int argc = 0;
    argv[argc++] = "fixed-test";
    for (; *args; args++)
        argv[argc++] = (char *)*args;
    memset(models, 0, sizeof *models);
    memset(fx, 0, sizeof *fx);
    cli_parser p;
    cli_match m;
    cli_parser_init(&p, &command, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        if (id == CLI_ERROR)
            return CLI_EXIT_USAGE;
        assert_int_equal(id, CLI_OPT_FIXED);
        int status = cli_fixed_take(&command, fx, &m);
        if (status)
            return status;
    }
    return cli_fixed_resolve(&command, models, fx, defaults);
}

static void assert_names(const cli_fixed *fx, const char *const *names, size_t count)
{
    assert_int_equal(fx->count, count);
    for (size_t i = 0; i < count; i++)
        assert_string_equal(fx->model[i]->name, names[i]);
}

static void defaults_are_every_integer_form(void **state)
{
    (void)state;
    cli_models models;
    cli_fixed fx;
    const char *args[] = {"--fixed", "q16-newton", NULL};
    assert_int_equal(resolve(&models, &fx, 1, args), 0);
    assert_true(fx.on);
    assert_int_equal(fx.divider, GLINT_FIXED_NEWTON);
    static const char *const names[] = {"schlick q16-newton", "schlick-mod q16-newton",
                                        "schlick2 q16-newton", "lyon q16", "lut256 q16",
                                        "lut256:12 q16"};
    assert_names(&fx, names, 6);
    assert_ptr_equal(fx.source[0], glint_model_find("schlick"));
    assert_ptr_equal(fx.source[3], glint_model_find("lyon"));
    assert_null(fx.source[4]);
    assert_int_equal(fx.form[1].kind, GLINT_FIXED_SCHLICK_MOD);
    assert_int_equal(fx.form[1].divider, GLINT_FIXED_NEWTON);
    assert_int_equal(fx.form[5].kind, GLINT_FIXED_LUT256);
    assert_int_equal(fx.form[5].entry_bits, 12);
    /* each model is its form: schlick at n = 1 is c itself, q = c exactly */
    assert_int_equal(glint_model_fixed_form(fx.model[0])->kind, GLINT_FIXED_SCHLICK);
    assert_true(fx.model[0]->f64(fx.model[0], 0.25, 1.0) == 0.25);
    cli_models_free(&models);

    /* without defaults and without -m: nothing */
    const char *none[] = {NULL};
    assert_int_equal(resolve(&models, &fx, 0, none), 0);
    assert_int_equal(fx.count, 0);
    assert_false(fx.on);
    cli_models_free(&models);
}

static void order_of_m_kept_with_tables_between(void **state)
{
    (void)state;
    cli_models models;
    cli_fixed fx;
    const char *args[] = {"-m",          "lut256:12", "-m", "schlick2", "--fixed", "q16",
                          "-m",          "lut256",    "-m", "schlick",  "-m",      "lut256:16",
                          NULL};
    assert_int_equal(resolve(&models, &fx, 1, args), 0);
    /* lut256:16 is lut256: once */
    static const char *const names[] = {"lut256:12 q16", "schlick2 q16", "lut256 q16",
                                        "schlick q16"};
    assert_names(&fx, names, 4);
    assert_int_equal(fx.form[2].entry_bits, 16);
    cli_models_free(&models);
}

static void pow_trunc_takes_its_m_and_a(void **state)
{
    (void)state;
    cli_models models;
    cli_fixed fx;
    const char *args[] = {"--fixed", "q16", "-m", "pow-trunc", "--param", "m=8", NULL};
    assert_int_equal(resolve(&models, &fx, 1, args), 0);
    assert_int_equal(fx.count, 1);
    assert_int_equal(fx.form[0].kind, GLINT_FIXED_POW_TRUNC);
    assert_int_equal(fx.form[0].pow_squarings, 3);
    /* the form's a is the model's at n: prepared at n = 16 it matches the
     * float model's parameter */
    glint_q16_lobe lobe;
    assert_int_equal(glint_q16_lobe_prepare(&fx.form[0], 16, &lobe, NULL), GLINT_OK);
    const glint_model *src = fx.source[0];
    int ia = glint_model_param_index(src, "a");
    assert_true(ia >= 0);
    double v[GLINT_MODEL_MAX_PARAMS];
    glint_model_param_values(src, 16.0, v);
    assert_true(lobe.a == v[ia]);
    cli_models_free(&models);

    const char *bad_m[] = {"--fixed", "q16", "-m", "pow-trunc", "--param", "m=3", NULL};
    assert_int_equal(resolve(&models, &fx, 1, bad_m), CLI_EXIT_USAGE);
    cli_models_free(&models);
}

static void refusals_are_usage_errors(void **state)
{
    (void)state;
    cli_models models;
    cli_fixed fx;
    const char *q8[] = {"--fixed", "q8", NULL};
    assert_int_equal(resolve(&models, &fx, 1, q8), CLI_EXIT_USAGE);
    cli_models_free(&models);
    const char *sg[] = {"--fixed", "q16", "-m", "schlick", "-m", "sg", NULL};
    assert_int_equal(resolve(&models, &fx, 1, sg), CLI_EXIT_USAGE);
    cli_models_free(&models);
    const char *formula[] = {"--fixed", "q16", "-m", "c / (n - n c + c)", NULL};
    assert_int_equal(resolve(&models, &fx, 1, formula), CLI_EXIT_USAGE);
    cli_models_free(&models);
    const char *w7[] = {"--fixed", "q16", "-m", "lut256:7", NULL};
    assert_int_equal(resolve(&models, &fx, 1, w7), CLI_EXIT_USAGE);
    cli_models_free(&models);
    const char *w25[] = {"--fixed", "q16", "-m", "lut256:25", NULL};
    assert_int_equal(resolve(&models, &fx, 1, w25), CLI_EXIT_USAGE);
    cli_models_free(&models);
    const char *wx[] = {"--fixed", "q16", "-m", "lut256:x", NULL};
    assert_int_equal(resolve(&models, &fx, 1, wx), CLI_EXIT_USAGE);
    cli_models_free(&models);
}

static void exponents_whole_from_1_to_4096(void **state)
{
    (void)state;
    uint32_t n = 0;
    assert_int_equal(cli_fixed_exponent(&command, "-n", 1.0, &n), 0);
    assert_int_equal(n, 1);
    assert_int_equal(cli_fixed_exponent(&command, "-n", 4096.0, &n), 0);
    assert_int_equal(n, 4096);
    const double bad[] = {0.0, 4097.0, 2.5, -1.0, NAN, INFINITY, 0.999999};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        n = 7;
        assert_int_equal(cli_fixed_exponent(&command, "-n", bad[i], &n), CLI_EXIT_USAGE);
        assert_int_equal(n, 7);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults_are_every_integer_form),
        cmocka_unit_test(order_of_m_kept_with_tables_between),
        cmocka_unit_test(pow_trunc_takes_its_m_and_a),
        cmocka_unit_test(refusals_are_usage_errors),
        cmocka_unit_test(exponents_whole_from_1_to_4096),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
