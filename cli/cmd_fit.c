/* glint fit: a family's best parameter for each n under one metric. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "glint/analysis.h"

enum { OPT_FAMILY = 1, OPT_N, OPT_RANGE, OPT_METRIC, OPT_FORMAT };

static const cli_option options[] = {
    {OPT_FAMILY, 'f', "family", CLI_VALUE, "FAMILY",
     "schlick-mod-k: c / (k n (1 - c^2) + n - n c + c), the paper's k = 0.5;\n"
     "sg-a: exp((n + a)(c - 1)), UE4's mobile a = 0.775;\n"
     "scaled:MODEL: MODEL(c; s n), as published s = 1"},
    {OPT_N, 'n', "exponent", CLI_NUMBERS, "N...",
     "exponents, each finite and > 0; default: 1 2 5 10 20 50 100 200 500 1000"},
    {OPT_RANGE, 0, "n-range", CLI_VALUE, "A:B[:STEP|:logK]",
     "exponents from A to B: step 1, a STEP, or K per decade evenly in log n"},
    {OPT_METRIC, 0, "metric", CLI_VALUE, "METRIC",
     "what to minimise (default max_abs): epi_max_rel, att_max_abs, tail_max,\n"
     "max_abs, rms; or energy_ratio, half_width_deg, extent_deg, which are\n"
     "brought to the reference's own value (1, and cos^n's angles)"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "table (default), csv, json or markdown"},
    {0},
};

int cli_fit_table(cli_table *t, const glint_family *family, glint_metric metric,
                  const double *n, const glint_fit_result *fits, size_t count,
                  cli_format format)
{
    static const cli_column cols[] = {
        {"family", CLI_TEXT},          {"n", CLI_NUMBER},
        {"metric", CLI_TEXT},          {"param", CLI_NUMBER},
        {"value", CLI_NUMBER},         {"published_param", CLI_NUMBER},
        {"published_value", CLI_NUMBER}, {"at_bound", CLI_NUMBER},
    };
    cli_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int people = format == CLI_FORMAT_TABLE || format == CLI_FORMAT_MARKDOWN || format == CLI_FORMAT_HTML;
    int pct = people && glint_metric_is_relative(metric);
    char name[64];
    glint_family_name(family, name, sizeof name);
    int bad = 0;
    for (size_t j = 0; j < count; j++) {
        const glint_fit_result *f = &fits[j];
        char buf[4][32];
        cli_format_g9(buf[0], sizeof buf[0], n[j]);
        bad |= cli_table_cell(t, "%s", name);
        bad |= cli_table_cell(t, "%s", buf[0]);
        bad |= cli_table_cell(t, "%s", glint_metric_name(metric));
        if (people) {
            bad |= cli_table_cell(t, "%s = %.6g", glint_family_param_name(family), f->param);
            bad |= cli_table_cell(t, pct ? "%.4f %%" : "%.6g", (pct ? 100.0 : 1.0) * f->value);
            bad |= cli_table_cell(t, "%s = %.6g", glint_family_param_name(family),
                                  f->published_param);
            bad |= cli_table_cell(t, pct ? "%.4f %%" : "%.6g",
                                  (pct ? 100.0 : 1.0) * f->published_value);
            bad |= cli_table_cell(t, "%s", f->at_bound ? "yes" : "no");
        } else {
            cli_format_g9(buf[0], sizeof buf[0], f->param);
            cli_format_g9(buf[1], sizeof buf[1], f->value);
            cli_format_g9(buf[2], sizeof buf[2], f->published_param);
            cli_format_g9(buf[3], sizeof buf[3], f->published_value);
            for (int k = 0; k < 4; k++)
                bad |= cli_table_cell(t, "%s", buf[k]);
            bad |= cli_table_cell(t, "%d", f->at_bound);
        }
    }
    return bad;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    glint_family family;
    int have_family = 0;
    glint_metric metric = GLINT_METRIC_MAX_ABS;
    cli_exponents exps = {0};
    cli_format format = CLI_FORMAT_TABLE;
    int status = CLI_EXIT_USAGE;
    glint_fit_result *fits = NULL;
    glint_error err;

    cli_parser_init(&p, cmd, argc, argv);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: status = CLI_EXIT_USAGE; goto done;
        case CLI_POSITIONAL:
            status = cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_FAMILY:
            if (glint_family_parse(m.value, &family, &err) != GLINT_OK) {
                status = cli_usage_error(cmd, "%s: %s", m.name, err.message);
                goto done;
            }
            have_family = 1;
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
    if (!have_family) {
        status = cli_usage_error(cmd, "missing -f FAMILY (schlick-mod-k, sg-a or scaled:MODEL)");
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
    cli_progress_start(&bar, "glint fit", exps.count > 200 ? exps.count : 0);
    for (size_t j = 0; j < exps.count; j++) {
        if (glint_fit(&family, exps.n[j], metric, &fits[j], &err) != GLINT_OK) {
            cli_progress_end(&bar);
            status = cli_fail(cmd, "%s", err.message);
            goto done;
        }
        cli_progress_update(&bar, j + 1);
    }
    cli_progress_end(&bar);

    cli_table t;
    int bad = cli_fit_table(&t, &family, metric, exps.n, fits, exps.count, format);
    status = cli_table_finish(cmd, &t, bad, format);
done:
    free(fits);
    cli_exponents_free(&exps);
    return status;
}

const cli_command cli_cmd_fit = {
    .name = "fit",
    .summary = "a family's best parameter for each n under one metric",
    .synopsis = "-f FAMILY [-n N... | --n-range A:B[:STEP|:logK]] [--metric METRIC]",
    .description =
        "For each n, the parameter of FAMILY that minimises METRIC (one of 'glint\n"
        "error's columns) against cos^n, with the metric's value there and at the\n"
        "family's published parameter. The search walks downhill from the published\n"
        "parameter with a doubling step until the metric rises (that brackets the\n"
        "minimum), then narrows the bracket by golden section search. at_bound says\n"
        "the minimum lies on the edge of the parameter's domain (k >= 0, a > -n,\n"
        "s > 0). When the metric falls without end (tail_max as k grows, say) the\n"
        "command fails and says so.",
    .options = options,
    .run = run,
};
