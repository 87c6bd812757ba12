/* glint models: the model table, and with --errors the implementation error
 * of the f32 forms. */
#include <stdio.h>

#include "cli.h"
#include "glint/lobe.h"

enum { OPT_ERRORS = 1, OPT_FORMAT };

static const cli_option options[] = {
    {OPT_ERRORS, 0, "errors", CLI_FLAG, NULL,
     "the implementation error of each f32 form (ULP against the same\n"
     "formula in f64) with the worst input found, instead of the formulas"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "table (default), csv or json"},
    {0},
};

static int fill_models(cli_table *t)
{
    static const cli_column cols[] = {
        {"name", CLI_TEXT}, {"formula", CLI_TEXT}, {"mul", CLI_NUMBER},
        {"add", CLI_NUMBER}, {"div", CLI_NUMBER},  {"transcendental", CLI_NUMBER},
        {"origin", CLI_TEXT},
    };
    cli_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        bad |= cli_table_cell(t, "%s", m->name);
        bad |= cli_table_cell(t, "%s", m->formula);
        bad |= cli_table_cell(t, "%u", m->ops.mul);
        bad |= cli_table_cell(t, "%u", m->ops.add);
        bad |= cli_table_cell(t, "%u", m->ops.div);
        bad |= cli_table_cell(t, "%u", m->ops.transcendental);
        bad |= cli_table_cell(t, "%s", m->origin);
    }
    return bad;
}

static int fill_errors(cli_table *t)
{
    static const cli_column cols[] = {
        {"model", CLI_TEXT},     {"max_ulp", CLI_NUMBER}, {"worst_cos", CLI_NUMBER},
        {"worst_n", CLI_NUMBER}, {"f32", CLI_NUMBER},     {"f64", CLI_NUMBER},
        {"fast_bound", CLI_NUMBER}, {"fast_max_ulp", CLI_NUMBER},
    };
    cli_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        const glint_ulp_error *e = m->ulp;
        bad |= cli_table_cell(t, "%s", m->name);
        bad |= cli_table_cell(t, "%.9g", e->max_ulp);
        bad |= cli_table_cell(t, "%.9g", (double)e->worst_cos);
        bad |= cli_table_cell(t, "%.9g", (double)e->worst_n);
        bad |= cli_table_cell(t, "%.9g", (double)e->got);
        bad |= cli_table_cell(t, "%.17g", e->want);
        bad |= cli_table_cell(t, "%.9g", m->fast_ulp->bound);
        bad |= cli_table_cell(t, "%.9g", m->fast_ulp->measured);
    }
    return bad;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    int errors = 0;
    cli_format format = CLI_FORMAT_TABLE;
    cli_parser_init(&p, cmd, argc, argv);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_ERRORS: errors = 1; break;
        case OPT_FORMAT:
            if (cli_parse_format(cmd, m.name, m.value, &format))
                return CLI_EXIT_USAGE;
            break;
        }
    }

    cli_table t;
    if ((errors ? fill_errors(&t) : fill_models(&t)) != 0) {
        cli_table_free(&t);
        return cli_fail(cmd, "out of memory");
    }
    if (errors && format == CLI_FORMAT_TABLE)
        printf("Implementation error of the f32 forms against the same formula in f64,\n"
               "in ULP of the f32 result; the scalar and batch forms at every SIMD level\n"
               "give identical bits. Measured over every float c in [0, 1] for\n"
               "n in {1, 2, 5, 10, 50, 100, 1000}. fast_*: the fast batch forms\n"
               "(glint_lobe_batch_fast, FMA and reciprocal estimates at AVX2 and AVX-512):\n"
               "their stated bound and the largest error measured (see lobe.h).\n\n");
    cli_table_print(&t, format, stdout);
    if (errors && format == CLI_FORMAT_TABLE)
        printf("\nbatch SIMD level on this machine: %s\n", glint_simd_name(glint_simd_best()));
    cli_table_free(&t);
    return CLI_EXIT_OK;
}

const cli_command cli_cmd_models = {
    .name = "models",
    .summary = "the model table: name, formula, origin, operation count",
    .synopsis = "[--errors] [--format table|csv|json]",
    .description =
        "Lists every model glint knows, in the order every other command uses:\n"
        "its name (for -m), its formula in c = cos(angle between N and H) and the\n"
        "exponent n, the operations one evaluation costs, and where it comes from.",
    .options = options,
    .run = run,
};
