/* glint error: the metrics of docs/METRICS.md for each model and n. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fixed.h"
#include "glint/analysis.h"

enum { OPT_N = 1, OPT_RANGE, OPT_FORMAT, OPT_THREADS };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to measure: a name or a formula ('glint help formula'); repeat\n"
     "for several. Default: every model of the table but phong and the families"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_N, 'n', "exponent", CLI_NUMBERS, "N...",
     "exponents, each finite and > 0; default: 1 2 5 10 20 50 100 200 500 1000"},
    {OPT_RANGE, 0, "n-range", CLI_LIST, "A:B[:STEP|:logK]",
     "exponents from A to B: step 1, a STEP, or K per decade evenly in log n\n"
     "(with -n, both lists are measured, -n's first)"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT",
     "table (default; epi_max_rel in percent), csv, json or markdown;\n"
     "csv and json give every value as %.9g"},
    {OPT_THREADS, 'j', "threads", CLI_VALUE, "T", "worker threads; default: one per core"},
    CLI_FIXED_OPTION_ROW,
    {0},
};

static void show_progress(size_t done, size_t total, void *ctx)
{
    (void)total;
    cli_progress_update(ctx, done);
}

/* The rows measured before a block, and the bar they advance. */
enum { ERROR_BLOCK_ROWS = 4096 };
typedef struct progress_at {
    cli_progress bar;
    size_t done;
} progress_at;

static void show_progress_at(size_t done, size_t total, void *ctx)
{
    (void)total;
    progress_at *at = ctx;
    cli_progress_update(&at->bar, at->done + done);
}

/* Once per model: a lobe that is not 1 at c = 1 is allowed (scaled lobes
 * exist), but said, at the first n where it is not. */
static void note_peaks(const cli_command *cmd, const cli_models *models, const double *n,
                       size_t n_count)
{
    for (size_t i = 0; i < models->count; i++) {
        const glint_model *m = models->list[i];
        for (size_t j = 0; j < n_count; j++) {
            double peak = m->f64(m, 1.0, n[j]);
            if (fabs(peak - 1.0) > 1e-9) {
                cli_message(cmd, "note: %s is %.9g at c = 1 for n = %.9g, not 1: its peak is "
                                 "scaled",
                            m->name, peak, n[j]);
                break;
            }
        }
    }
}

/* Where each exponent came from, for --fixed's check (each must be whole). */
enum { MAX_SOURCES = 64 };
typedef struct exponent_sources {
    size_t start[MAX_SOURCES];
    char opt[MAX_SOURCES][48];
    size_t count;
} exponent_sources;

static void note_source(exponent_sources *s, size_t start, const char *opt)
{
    if (s->count == MAX_SOURCES) /* the last one names the rest */
        return;
    s->start[s->count] = start;
    snprintf(s->opt[s->count], sizeof s->opt[s->count], "%s", opt);
    s->count++;
}

/* glint error --fixed: the integer forms over every input, at whole n. */
static int run_fixed(const cli_command *cmd, const cli_fixed *fx, const cli_exponents *exps,
                     const exponent_sources *src, unsigned threads, glint_table_format format)
{
    uint32_t *n = malloc(exps->count * sizeof *n);
    glint_fixed_error *errors = malloc(fx->count * exps->count * sizeof *errors);
    int status = 0;
    if (!n || !errors) {
        status = cli_fail(cmd, "out of memory for %zu rows", fx->count * exps->count);
        goto done;
    }
    for (size_t j = 0, k = 0; j < exps->count; j++) {
        while (k + 1 < src->count && src->start[k + 1] <= j)
            k++;
        const char *opt = src->count ? src->opt[k] : "-n";
        if ((status = cli_fixed_exponent(cmd, opt, exps->n[j], &n[j])) != 0)
            goto done;
    }
    cli_progress bar;
    cli_progress_start(&bar, "glint error", exps->count > 20 ? exps->count : 0);
    glint_fixed_sweep_desc desc = {
        .forms = fx->form,
        .form_count = fx->count,
        .n = n,
        .n_count = exps->count,
        .threads = threads,
        .progress = show_progress,
        .progress_ctx = &bar,
    };
    glint_error err;
    glint_result r = glint_fixed_sweep(&desc, errors, &err);
    cli_progress_end(&bar);
    if (r != GLINT_OK) {
        /* a form refused at some n (pow-trunc's a out of Q16.16): the values asked for */
        status = cli_usage_error(cmd, "%s", err.message);
        goto done;
    }
    glint_table t;
    int bad = glint_fixed_error_table(&t, fx->model, fx->count, n, exps->count, errors, format);
    if (format == GLINT_TABLE_ALIGNED && !bad)
        printf("The integer forms (glint/fixed.h) over every Q0.16 input c = 0 .. 65536:\n"
               "the model error against R = cos^n (the columns of 'glint error', computed\n"
               "on the integer function: docs/METRICS.md, \"Integer forms\"; angles in\n"
               "degrees), then max_lsb, the implementation error against the same\n"
               "formula in f64 in LSB of Q0.16, and worst_c, the input where it occurs.\n\n");
    status = cli_table_finish(cmd, &t, bad, format);
done:
    free(errors);
    free(n);
    return status;
}

static int run(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    cli_exponents exps = {0};
    cli_fixed fx = {0};
    exponent_sources sources = {0};
    glint_table_format format = GLINT_TABLE_ALIGNED;
    double threads = 0.0;
    int status = CLI_EXIT_USAGE;
    glint_metrics *metrics = NULL;

    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: status = CLI_EXIT_USAGE; goto done;
        case CLI_POSITIONAL:
            status = cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_N:
            note_source(&sources, exps.count, m.name);
            for (int i = 0; i < m.count; i++)
                if ((status = cli_exponents_add(cmd, &exps, m.name, m.values[i])) != 0)
                    goto done;
            break;
        case OPT_RANGE:
            note_source(&sources, exps.count, m.name);
            if ((status = cli_exponents_add_range(cmd, &exps, m.name, m.value)) != 0)
                goto done;
            break;
        case OPT_FORMAT:
            if ((status = cli_parse_format(cmd, m.name, m.value, &format)) != 0)
                goto done;
            break;
        case OPT_THREADS:
            if ((status = cli_parse_threads(cmd, m.name, m.value, &threads)) != 0)
                goto done;
            break;
        case CLI_OPT_FIXED:
            if ((status = cli_fixed_take(cmd, &fx, &m)) != 0)
                goto done;
            break;
        }
    }
    if ((status = fx.on ? cli_fixed_resolve(cmd, models, &fx, 1)
                        : cli_models_resolve(cmd, models, 1, 0)) != 0)
        goto done;
    if (exps.count == 0 && (status = cli_exponents_default(cmd, &exps)) != 0)
        goto done;
    if (fx.on) {
        status = run_fixed(cmd, &fx, &exps, &sources, (unsigned)threads, format);
        goto done;
    }

    /* A block of rows at a time, written as it is measured: a long list
     * (--n-range 1:1e9:log1000000) never holds more than a block. A table
     * of one block is measured in one sweep, every model at once. */
    size_t total = models->count * exps.count;
    size_t per_model = total <= ERROR_BLOCK_ROWS ? models->count : 1;
    size_t block = per_model > 1 ? exps.count : exps.count < ERROR_BLOCK_ROWS ? exps.count
                                                                              : ERROR_BLOCK_ROWS;
    metrics = malloc(per_model * block * sizeof *metrics);
    if (!metrics) {
        status = cli_fail(cmd, "out of memory for %zu rows", per_model * block);
        goto done;
    }
    progress_at at = {.done = 0};
    cli_progress_start(&at.bar, "glint error", total > 20000 ? total : 0);
    glint_table t = {0};
    glint_table_stream out;
    glint_table_stream_begin(&out, format, stdout);
    /* the aligned rows to come: their names and exponents as wide as they get */
    if (per_model == 1 && format == GLINT_TABLE_ALIGNED)
        for (size_t k = 0; k < models->count || k < exps.count; k++) {
            char text[32];
            if (k < models->count)
                glint_table_stream_widen(&out, 0, strlen(models->list[k]->name));
            if (k < exps.count) {
                glint_format_g9(text, sizeof text, exps.n[k]);
                glint_table_stream_widen(&out, 1, strlen(text));
            }
        }
    int bad = 0;
    for (size_t i = 0; i < models->count && !status && !bad; i += per_model)
        for (size_t j = 0; j < exps.count && !status && !bad; j += block) {
            size_t count = exps.count - j < block ? exps.count - j : block;
            glint_sweep_desc desc = {
                .models = &models->list[i],
                .model_count = per_model,
                .n = exps.n + j,
                .n_count = count,
                .threads = (unsigned)threads,
                .progress = show_progress_at,
                .progress_ctx = &at,
            };
            glint_error err;
            if (glint_sweep(&desc, metrics, &err) != GLINT_OK) {
                cli_progress_end(&at.bar);
                status = cli_fail(cmd, "%s%s", err.message,
                                  out.rows ? " (the rows above were measured before it)" : "");
                break;
            }
            at.done += per_model * count;
            bad = glint_metrics_table(&t, &models->list[i], per_model, exps.n + j, count, metrics,
                                      format);
            if (!out.rows && !bad && format == GLINT_TABLE_ALIGNED)
                printf("Model error against the reference R = cos^n over the angle g between N\n"
                       "and H: the epicenter is where R >= 0.6, the attenuation zone where\n"
                       "1/255 <= R <= 0.6, the tail beyond; angles in degrees. 'glint help error'\n"
                       "gives each column's definition.\n\n");
            if (!bad)
                glint_table_stream_rows(&out, &t);
            glint_table_free(&t);
        }
    cli_progress_end(&at.bar);
    if (bad)
        status = cli_fail(cmd, "out of memory");
    if (!status) {
        glint_table_stream_end(&out, &t);
        note_peaks(cmd, models, exps.n, exps.count);
    }
done:
    free(metrics);
    cli_exponents_free(&exps);
    return status;
}

const cli_command cli_cmd_error = {
    .name = "error",
    .summary = "how far each model is from cos^n: the metrics for each model and n",
    .synopsis = "[-m MODEL]... [-n N... | --n-range A:B[:STEP|:logK]] [--param NAME=V]... "
                "[--models FILE] [--format table|csv|json] [--fixed q16|q16-newton]",
    .description =
        "Measures each model against the reference cos^n, to a relative accuracy\n"
        "of 1e-6, one row per (model, n). The columns, with R = cos^n g and g the\n"
        "angle between N and H in [0, 90] degrees:\n"
        "  epi_max_rel     max |f - R| / R where R >= 0.6 (the highlight's epicenter)\n"
        "  att_max_abs     max |f - R| where 1/255 <= R <= 0.6 (the attenuation zone)\n"
        "  tail_max        max f where R <= 1/255 (light the model leaks where cos^n\n"
        "                  is invisible in 8 bits)\n"
        "  max_abs         max |f - R| over the whole lobe\n"
        "  rms             sqrt of the integral of (f - R)^2 sin g dg\n"
        "  energy_ratio    integral of f sin g dg over that of R, which is 1/(n+1)\n"
        "  half_width_deg  g where f = 0.5 (90 if f never falls that far)\n"
        "  extent_deg      g where f = 1/255: where the highlight stops being visible\n"
        "                  in an 8-bit image (90 if never)\n"
        "A model that gives inf or NaN for some c in [0, 1] is refused (exit 1),\n"
        "naming n and c; one that is not 1 at c = 1 is measured, with a note.\n"
        "A table of more than 4096 rows is written as it is measured, a block of\n"
        "rows at a time (a progress bar on a terminal), so that --n-range's\n"
        "millions of exponents take no memory for their rows.\n"
        "With --fixed, the integer forms instead (glint/fixed.h; default: schlick,\n"
        "schlick-mod, schlick2, lyon, lut256, lut256:12), each n a whole number\n"
        "from 1 to 4096: the same columns computed on the integer function over\n"
        "every Q0.16 input, then max_lsb (the implementation error against the\n"
        "same formula in f64, in LSB of Q0.16) and worst_c (the Q0.16 input where\n"
        "it occurs). 'glint error --fixed q16 --n-range 1:1000' takes seconds.",
    .options = options,
    .run_models = run,
};
