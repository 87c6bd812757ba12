/* glint eval: a model's value at given cosines or angles. */
#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "fixed.h"
#include "glint/lobe.h"

enum { OPT_N = 1, OPT_COS, OPT_ANGLE, OPT_F32 };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "the model: a name ('glint models' lists them) or a formula\n"
     "('glint help formula')"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_N, 'n', "exponent", CLI_VALUE, "N", "the specular exponent: finite and > 0"},
    {OPT_COS, 0, "cos", CLI_NUMBERS, "C...",
     "cosines to evaluate at (c < 0 gives 0, c > 1 counts as 1, nan gives nan)"},
    {OPT_ANGLE, 0, "angle", CLI_NUMBERS, "DEG...", "angles in degrees, converted to cosines"},
    {OPT_F32, 0, "f32", CLI_FLAG, NULL,
     "evaluate the f32 function (the one the batch kernels match bit for bit)\n"
     "instead of the f64 reference"},
    CLI_FIXED_OPTION_ROW,
    {0},
};

/* eval --fixed: the integer form at c rounded to the nearest Q0.16 input;
 * each line q / 65536 and q. */
static int eval_fixed(const cli_command *cmd, cli_models *models, cli_fixed *fx, int f32,
                      const char *n_opt, double n, const double *values, size_t count, int input)
{
    if (f32)
        return cli_usage_error(cmd, "--f32 and --fixed: the integer form has one result");
    uint32_t whole;
    int status = cli_fixed_exponent(cmd, n_opt, n, &whole);
    if (status || (status = cli_fixed_resolve(cmd, models, fx, 0)) != 0)
        return status;
    glint_q16_lobe lobe;
    glint_error err;
    if (glint_q16_lobe_prepare(&fx->form[0], whole, &lobe, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s", err.message);
    for (size_t i = 0; i < count; i++) {
        double c = input == OPT_ANGLE ? glint_cos_deg(values[i]) : values[i];
        if (isnan(c)) {
            puts("nan nan");
            continue;
        }
        int32_t qc = c <= 0.0 ? 0 : c >= 1.0 ? GLINT_Q16_ONE : (int32_t)lround(c * 65536.0);
        uint32_t q = glint_q16_lobe_eval(&lobe, qc);
        char buf[32];
        glint_format_g9(buf, sizeof buf, q / 65536.0);
        printf("%s %u\n", buf, q);
    }
    return 0;
}

static int run(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    cli_fixed fx = {0};
    const glint_model *model = NULL;
    double n = 0.0;
    int have_n = 0, f32 = 0, input = 0; /* input: OPT_COS or OPT_ANGLE */
    char n_opt[48] = "-n";
    const char *n_text = "";
    double *values = NULL;
    size_t count = 0;
    int status = CLI_EXIT_USAGE;

    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: goto done;
        case CLI_POSITIONAL:
            cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_N:
            if (cli_parse_number(cmd, m.name, m.value, &n))
                goto done;
            have_n = 1;
            n_text = m.value;
            snprintf(n_opt, sizeof n_opt, "%s", m.name);
            break;
        case OPT_COS:
        case OPT_ANGLE: {
            if (input && input != id) {
                cli_usage_error(cmd, "give either --cos or --angle, not both");
                goto done;
            }
            input = id;
            double *grown = realloc(values, (count + (size_t)m.count) * sizeof *values);
            if (!grown) {
                status = cli_fail(cmd, "out of memory");
                goto done;
            }
            values = grown;
            for (int i = 0; i < m.count; i++)
                if (cli_parse_number(cmd, m.name, m.values[i], &values[count++]))
                    goto done;
            break;
        }
        case OPT_F32: f32 = 1; break;
        case CLI_OPT_FIXED:
            if ((status = cli_fixed_take(cmd, &fx, &m)) != 0)
                goto done;
            status = CLI_EXIT_USAGE;
            break;
        }
    }

    if (models->spec_count == 0) {
        cli_usage_error(cmd, "missing -m MODEL");
        goto done;
    }
    if (models->spec_count > 1) {
        cli_usage_error(cmd, "-m given %zu times: eval takes one model", models->spec_count);
        goto done;
    }
    if (!have_n) {
        cli_usage_error(cmd, "missing -n N");
        goto done;
    }
    if (!input) {
        cli_usage_error(cmd, "missing --cos C... or --angle DEG...");
        goto done;
    }
    if (fx.on) {
        status = eval_fixed(cmd, models, &fx, f32, n_opt, n, values, count, input);
        goto done;
    }
    glint_error err;
    if ((f32 ? glint_lobe_check_exponent_f32(n, &err) : glint_lobe_check_exponent(n, &err)) !=
        GLINT_OK) {
        cli_usage_error(cmd, "%s %s: %s", n_opt, n_text, err.message);
        goto done;
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        goto done;
    model = cli_models_single(models, NULL);

    for (size_t i = 0; i < count; i++) {
        double c = input == OPT_ANGLE ? glint_cos_deg(values[i]) : values[i];
        double y = f32 ? (double)model->f32(model, (float)c, (float)n) : model->f64(model, c, n);
        char buf[32];
        glint_format_g9(buf, sizeof buf, y);
        puts(buf);
    }
    status = CLI_EXIT_OK;
done:
    free(values);
    return status;
}

const cli_command cli_cmd_eval = {
    .name = "eval",
    .summary = "a model's value at given cosines or angles",
    .synopsis = "-m MODEL -n N (--cos C... | --angle DEG...) [--f32 | --fixed q16|q16-newton] "
                "[--param NAME=V]",
    .description =
        "Prints f(c; n) for each input, one per line, as %.9g. By default the f64\n"
        "reference; with --f32 the f32 function. Angles are between N and H, in\n"
        "degrees; cos 90 is exactly 0. MODEL is a name or a formula in c and n:\n"
        "  glint eval -m 'c / (n - n c + c)' -n 10 --cos 0.9\n"
        "'glint help formula' gives the language. With --fixed, the model's integer\n"
        "form (glint/fixed.h; -m may also be lut256 or lut256:W) at c rounded to\n"
        "the nearest Q0.16 input, n a whole number from 1 to 4096: each line is\n"
        "q / 65536 (%.9g) and the integer result q itself.",
    .options = options,
    .run_models = run,
};
