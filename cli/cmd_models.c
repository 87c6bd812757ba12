/* glint models: the model table, and with --errors the implementation error
 * of the f32 forms. */
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "glint/analysis.h"
#include "glint/lobe.h"

enum { OPT_ERRORS = 1, OPT_FORMAT, OPT_SAMPLE };

static const cli_option options[] = {
    {OPT_ERRORS, 0, "errors", CLI_FLAG, NULL,
     "the implementation error of each f32 form (ULP against the same\n"
     "formula in f64) with the worst input found, instead of the formulas"},
    {CLI_OPT_MODEL, 'm', "model", CLI_VALUE, "MODEL",
     "only this model (repeat for several): a name or a formula; with\n"
     "--errors it is measured now, over every float in [0, 1]"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_SAMPLE, 0, "sample", CLI_VALUE, "K",
     "with --errors -m: every K-th float instead of every one (faster)"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "table (default), csv or json"},
    {0},
};

/* reference, kernel (hand-written SIMD kernels), formula (compiled from
 * its formula), family (a formula row with parameters, for fitting) */
static const char *kind_of(const glint_model *m)
{
    if (m == glint_model_reference())
        return "reference";
    if (glint_model_has_kernels(m))
        return "kernel";
    return m->flags & GLINT_MODEL_FAMILY ? "family" : "formula";
}

static int fill_models(glint_table *t, const glint_model *const *list, size_t count)
{
    static const glint_column cols[] = {
        {"name", GLINT_COLUMN_TEXT},      {"kind", GLINT_COLUMN_TEXT},
        {"formula", GLINT_COLUMN_TEXT},   {"params", GLINT_COLUMN_TEXT},
        {"mul", GLINT_COLUMN_NUMBER},     {"add", GLINT_COLUMN_NUMBER},            {"div", GLINT_COLUMN_NUMBER},
        {"transcendental", GLINT_COLUMN_NUMBER}, {"origin", GLINT_COLUMN_TEXT},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const glint_model *m = list[i];
        char params[512];
        cli_model_params_text(m, params, sizeof params);
        bad |= glint_table_cell(t, "%s", m->name);
        bad |= glint_table_cell(t, "%s", kind_of(m));
        bad |= glint_table_cell(t, "%s", m->formula);
        bad |= glint_table_cell(t, "%s", params);
        bad |= glint_table_cell(t, "%u", m->ops.mul);
        bad |= glint_table_cell(t, "%u", m->ops.add);
        bad |= glint_table_cell(t, "%u", m->ops.div);
        bad |= glint_table_cell(t, "%u", m->ops.transcendental);
        bad |= glint_table_cell(t, "%s", m->origin);
    }
    return bad;
}

/* errors[i]: model i's, measured or stated; fast[i] its fast form's (NULL:
 * it has none, the exact one is it). */
static int fill_errors(glint_table *t, const glint_model *const *list, size_t count,
                       const glint_ulp_error *errors, const glint_fast_error *const *fast)
{
    static const glint_column cols[] = {
        {"model", GLINT_COLUMN_TEXT},     {"max_ulp", GLINT_COLUMN_NUMBER}, {"worst_cos", GLINT_COLUMN_NUMBER},
        {"worst_n", GLINT_COLUMN_NUMBER}, {"f32", GLINT_COLUMN_NUMBER},     {"f64", GLINT_COLUMN_NUMBER},
        {"fast_bound", GLINT_COLUMN_NUMBER}, {"fast_max_ulp", GLINT_COLUMN_NUMBER},
        {"bound", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const glint_ulp_error *e = &errors[i];
        bad |= glint_table_cell(t, "%s", list[i]->name);
        bad |= glint_table_cell(t, "%.9g", e->max_ulp);
        bad |= glint_table_cell(t, "%.9g", (double)e->worst_cos);
        bad |= glint_table_cell(t, "%.9g", (double)e->worst_n);
        bad |= glint_table_cell(t, "%.9g", (double)e->got);
        bad |= glint_table_cell(t, "%.17g", e->want);
        bad |= glint_table_cell(t, "%.9g", fast[i] ? fast[i]->bound : e->max_ulp);
        bad |= glint_table_cell(t, "%.9g", fast[i] ? fast[i]->measured : e->max_ulp);
        bad |= glint_table_cell(t, "%.9g", e->bound);
    }
    return bad;
}

static void show_progress(size_t done, size_t total, void *ctx)
{
    cli_progress *bar = ctx;
    bar->total = total;
    cli_progress_update(bar, done);
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    cli_models models = {0};
    int errors = 0, status = CLI_EXIT_USAGE;
    double sample = 1;
    glint_table_format format = GLINT_TABLE_ALIGNED;
    glint_ulp_error *measured = NULL;
    cli_parser_init(&p, cmd, argc, argv, &models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: goto done;
        case CLI_POSITIONAL:
            cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_ERRORS: errors = 1; break;
        case OPT_SAMPLE:
            if ((status = cli_parse_number(cmd, m.name, m.value, &sample)) != 0)
                goto done;
            if (!(sample >= 1 && sample <= 1e6) || sample != (double)(long)sample) {
                status = cli_usage_error(cmd, "%s %s: a whole number from 1 to 1000000",
                                         m.name, m.value);
                goto done;
            }
            break;
        case OPT_FORMAT:
            if ((status = cli_parse_format(cmd, m.name, m.value, &format)) != 0)
                goto done;
            break;
        }
    }
    status = CLI_EXIT_USAGE;
    if (sample != 1 && (!errors || models.spec_count == 0)) {
        cli_usage_error(cmd, "--sample measures: it needs --errors and -m");
        goto done;
    }
    int live = errors && models.spec_count > 0;
    if ((status = cli_models_resolve(cmd, &models, 0, 1)) != 0)
        goto done;
    /* the list: the models asked for, else every row of the table (with
     * --errors, those whose error is stated) */
    const glint_model *list[CLI_MAX_MODELS + 64];
    size_t count = 0;
    if (models.spec_count || models.file_count) {
        for (size_t i = 0; i < models.count; i++)
            list[count++] = models.list[i];
        for (size_t i = 0; i < models.library_count && !models.spec_count; i++)
            list[count++] = models.library[i];
    } else {
        for (size_t i = 0; i < glint_model_count() && count < sizeof list / sizeof list[0]; i++)
            if (!errors || glint_model_at(i)->ulp)
                list[count++] = glint_model_at(i);
    }
    measured = calloc(count ? count : 1, sizeof *measured);
    const glint_fast_error *fast[CLI_MAX_MODELS + 64] = {0};
    if (!measured) {
        status = cli_fail(cmd, "out of memory");
        goto done;
    }
    for (size_t i = 0; errors && i < count; i++) {
        fast[i] = list[i]->fast_ulp;
        if (!live) {
            if (!list[i]->ulp) {
                status = cli_usage_error(cmd, "%s: no stated error; measure it with "
                                              "'glint models --errors -m %s'",
                                         list[i]->name, list[i]->name);
                goto done;
            }
            measured[i] = *list[i]->ulp;
            continue;
        }
        /* measured now; a model without fast kernels has its exact form as
         * its fast one */
        if (!glint_model_has_kernels(list[i]))
            fast[i] = NULL;
        char label[96];
        snprintf(label, sizeof label, "glint models: %.40s", list[i]->name);
        cli_progress bar;
        cli_progress_start(&bar, label, 1);
        glint_ulp_desc d = {.model = list[i], .stride = (unsigned)sample,
                            .progress = show_progress, .progress_ctx = &bar};
        glint_error err;
        glint_result r = glint_ulp_measure(&d, &measured[i], &err);
        cli_progress_end(&bar);
        if (r != GLINT_OK) {
            status = cli_fail(cmd, "%s", err.message);
            goto done;
        }
    }

    glint_table t;
    if ((errors ? fill_errors(&t, list, count, measured, fast) : fill_models(&t, list, count)) !=
        0) {
        glint_table_free(&t);
        status = cli_fail(cmd, "out of memory");
        goto done;
    }
    if (errors && format == GLINT_TABLE_ALIGNED) {
        if (live)
            printf("Implementation error of each model's f32 batch form against its f64\n"
                   "form, in ULP of the f32 result, measured now over %s c in [0, 1]\n"
                   "for n in {1, 2, 5, 10, 50, 100, 1000}. fast_*: the fast form's (the\n"
                   "exact one's where it has no fast kernels). bound: the stated bound of\n"
                   "a table model (none for others).\n\n",
                   sample > 1 ? "a sample of the floats" : "every float");
        else
            printf("Implementation error of the f32 forms against the same formula in f64,\n"
                   "in ULP of the f32 result; the scalar and batch forms at every SIMD level\n"
                   "give identical bits. Measured over every float c in [0, 1] for\n"
                   "n in {1, 2, 5, 10, 50, 100, 1000}. fast_*: the fast batch forms\n"
                   "(m->batch_fast, FMA and reciprocal estimates at AVX2 and AVX-512):\n"
                   "their stated bound and the largest error measured (see lobe.h); the\n"
                   "formula rows have none, their fast form is their exact one. bound:\n"
                   "the stated bound of the exact forms, which the tests assert (derived\n"
                   "from the operations, or a stated margin; phong's from the C library's\n"
                   "documented powf error), beside max_ulp, what was measured.\n\n");
    }
    glint_table_print(&t, format, stdout);
    if (errors && format == GLINT_TABLE_ALIGNED)
        printf("\nbatch SIMD level on this machine: %s\n", glint_simd_name(glint_simd_best()));
    glint_table_free(&t);
    status = CLI_EXIT_OK;
done:
    free(measured);
    cli_models_free(&models);
    return status;
}

const cli_command cli_cmd_models = {
    .name = "models",
    .summary = "the model table: name, formula, origin, operation count",
    .synopsis = "[--errors] [-m MODEL]... [--param NAME=V]... [--sample K] "
                "[--format table|csv|json]",
    .description =
        "Lists every model glint knows, in the order every other command uses:\n"
        "its name (for -m), its kind (reference; kernel: hand-written SIMD kernels;\n"
        "formula: compiled from its formula; family: a formula with parameters,\n"
        "for fitting), its formula in c = cos(angle between N and H) and the\n"
        "exponent n, its parameters, the operations one evaluation costs, and where\n"
        "it comes from. The families (schlick-mod-k, sg-a, pow-trunc) are for\n"
        "'glint fit'; any formula is a model too ('glint help formula'). With\n"
        "--errors, the stated implementation error of the table's f32 forms; with\n"
        "--errors -m MODEL, that error measured now for MODEL, over every float in\n"
        "[0, 1] at seven exponents (progress on stderr).",
    .options = options,
    .run = run,
};
