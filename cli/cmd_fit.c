/* glint fit: a model's best parameters for each n under one metric. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "glint/analysis.h"

enum { OPT_N = 1, OPT_RANGE, OPT_METRIC, OPT_FORMAT, OPT_FIT };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "the model whose parameters to fit: a family of the table\n"
     "(schlick-mod-k: c / (k n (1 - c^2) + n - n c + c), the paper's k = 0.5;\n"
     "sg-a: exp((n + a)(c - 1)), UE4's mobile a = 0.775; pow-trunc:\n"
     "max(0, 1 - a (1 - c))^m, Lyon's m = 4, a = n / m), scaled:MODEL\n"
     "(MODEL(c; s n), as published s = 1), or any formula with parameters"},
    {CLI_OPT_MODEL, 'f', "family", CLI_LIST, "MODEL", "the same as -m"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_FIT, 0, "fit", CLI_LIST, "NAME",
     "a parameter to fit (repeat for several, each once); default: every\n"
     "parameter. The others keep their values"},
    {OPT_N, 'n', "exponent", CLI_NUMBERS, "N...",
     "exponents, each finite and > 0; default: 1 2 5 10 20 50 100 200 500 1000"},
    {OPT_RANGE, 0, "n-range", CLI_LIST, "A:B[:STEP|:logK]",
     "exponents from A to B: step 1, a STEP, or K per decade evenly in log n"},
    {OPT_METRIC, 0, "metric", CLI_VALUE, "METRIC",
     "what to minimise (default max_abs): epi_max_rel, att_max_abs, tail_max,\n"
     "max_abs, rms; or energy_ratio, half_width_deg, extent_deg, which are\n"
     "brought to the reference's own value (1, and cos^n's angles)"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "table (default), csv, json or markdown"},
    {0},
};

static int run(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    const char *fit_names[GLINT_MODEL_MAX_PARAMS];
    size_t fit_count = 0;
    glint_metric metric = GLINT_METRIC_MAX_ABS;
    cli_exponents exps = {0};
    glint_table_format format = GLINT_TABLE_ALIGNED;
    int status = CLI_EXIT_USAGE;
    glint_fit_result *fits = NULL;
    glint_error err;

    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: status = CLI_EXIT_USAGE; goto done;
        case CLI_POSITIONAL:
            status = cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_FIT:
            if (fit_count == GLINT_MODEL_MAX_PARAMS) {
                status = cli_usage_error(cmd, "%s: more than %d parameters", m.name,
                                         GLINT_MODEL_MAX_PARAMS);
                goto done;
            }
            fit_names[fit_count++] = m.value;
            break;
        case OPT_N:
            for (int i = 0; i < m.count; i++)
                if ((status = cli_exponents_add(cmd, &exps, m.name, m.values[i])) != 0)
                    goto done;
            break;
        case OPT_RANGE:
            if ((status = cli_exponents_add_range(cmd, &exps, m.name, m.value)) != 0)
                goto done;
            break;
        case OPT_METRIC:
            if (glint_metric_lookup(m.value, &metric, &err) != GLINT_OK) {
                status = cli_usage_error(cmd, "%s: %s", m.name, err.message);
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
    if (models->spec_count == 0) {
        status = cli_usage_error(cmd, "missing -m MODEL (a family: schlick-mod-k, sg-a, "
                                      "pow-trunc, scaled:MODEL, or a formula with parameters)");
        goto done;
    }
    if (models->spec_count > 1) {
        status = cli_usage_error(cmd, "-m given %zu times: fit takes one model",
                                 models->spec_count);
        goto done;
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        goto done;
    const glint_model *model = cli_models_single(models, NULL);
    status = CLI_EXIT_USAGE;
    if (model->param_count == 0) {
        status = cli_usage_error(cmd, "%s has no parameters to fit (a family, scaled:MODEL or "
                                      "a formula with --param NAME=V has)",
                                 model->name);
        goto done;
    }
    for (size_t i = 0; i < fit_count; i++)
        if (glint_model_param_index(model, fit_names[i]) < 0) {
            status = cli_usage_error(cmd, "--fit %s: %s has no parameter '%s'", fit_names[i],
                                     model->name, fit_names[i]);
            goto done;
        }
    for (size_t i = 0; i < fit_count; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(fit_names[i], fit_names[j]) == 0) {
                status = cli_usage_error(cmd, "--fit %s: given twice", fit_names[i]);
                goto done;
            }
    size_t fitted = fit_count ? fit_count : model->param_count;
    if (fitted > 1 && !glint_fit_has_multi()) {
        status = cli_fail(cmd, "fitting %zu parameters at once needs NLopt, which this build "
                               "lacks (fit one with --fit NAME)",
                          fitted);
        goto done;
    }
    if (exps.count == 0 && (status = cli_exponents_default(cmd, &exps)) != 0)
        goto done;
    fits = malloc(exps.count * sizeof *fits);
    if (!fits) {
        status = cli_fail(cmd, "out of memory");
        goto done;
    }
    cli_progress bar;
    cli_progress_start(&bar, "glint fit", exps.count > 20 || fitted > 1 ? exps.count : 0);
    for (size_t j = 0; j < exps.count; j++) {
        glint_fit_desc fd = {.model = model, .n = exps.n[j], .metric = metric,
                             .params = fit_count ? fit_names : NULL, .param_count = fit_count};
        if (glint_fit(&fd, &fits[j], &err) != GLINT_OK) {
            cli_progress_end(&bar);
            status = cli_fail(cmd, "%s", err.message);
            goto done;
        }
        cli_progress_update(&bar, j + 1);
    }
    cli_progress_end(&bar);
    /* An exact answer on a flat stretch is as good as its neighbours:
     * said, so that it is not read as the metric's choice. */
    for (size_t j = 0; j < exps.count; j++)
        if (fits[j].flat) {
            const char *pname = model->params[fits[j].index[0]].name;
            fprintf(stderr,
                    "glint %s: note: %s at n = %.9g is flat around %s = %.9g, and 0 there: "
                    "one value of %s of many as good\n",
                    cmd->name, glint_metric_name(metric), exps.n[j], pname, fits[j].param[0],
                    pname);
        }

    glint_table t;
    int bad = glint_fit_table(&t, model, metric, exps.n, fits, exps.count, format);
    status = cli_table_finish(cmd, &t, bad, format);
done:
    free(fits);
    cli_exponents_free(&exps);
    return status;
}

const cli_command cli_cmd_fit = {
    .name = "fit",
    .summary = "a model's best parameters for each n under one metric",
    .synopsis = "-m MODEL [--param NAME=V]... [--fit NAME]... [-n N... | --n-range "
                "A:B[:STEP|:logK]] [--metric METRIC]",
    .description =
        "For each n, the parameters of MODEL that minimise METRIC (one of 'glint\n"
        "error's columns) against cos^n, with the metric's value there and at the\n"
        "model's own values (published_*: the start). One parameter: the search walks\n"
        "downhill from the start with a doubling step until the metric rises (that\n"
        "brackets the minimum), then narrows the bracket by golden section search.\n"
        "Where its first steps change nothing (a flat stretch), values further out\n"
        "both ways are tried first, and past the stretch's edge. Several: NLopt's\n"
        "Subplex, a derivative-free simplex method. The answer is never worse than\n"
        "the start. at_bound says a minimum lies on the edge of a parameter's range\n"
        "(k >= 0 for schlick-mod-k, s > 0).\n"
        "When the metric falls without end (tail_max as k or s grows, say: still\n"
        "falling a million times the parameter's scale away, or where s n overflows),\n"
        "or is flat where the search began and nothing lower is found, the command\n"
        "fails and says so; a flat start that is exact (0) is kept, with a note.\n"
        "Examples:\n"
        "  glint fit -m schlick-mod-k -n 10 100 1000\n"
        "  glint fit -m 'kmod = c / (k n (1 - c^2) + n - n c + c)' --param k=0.5 -n 100\n"
        "  glint fit -m pow-trunc --fit a -n 100      (Guardado and Beaudoin's minimax a)",
    .options = options,
    .run_models = run,
};
