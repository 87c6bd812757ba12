/* glint models: the model table, and with --errors the implementation error
 * of the f32 forms. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/shader/fixed_gates.h"
#include "cli.h"
#include "glint/analysis.h"
#include "glint/lobe.h"

enum { OPT_ERRORS = 1, OPT_FORMAT, OPT_SAMPLE, OPT_FIXED };

static const cli_option options[] = {
    {OPT_ERRORS, 0, "errors", CLI_FLAG, NULL,
     "the implementation error of each f32 form (ULP against the same\n"
     "formula in f64) with the worst input found, instead of the formulas"},
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "only this model (repeat for several): a name or a formula; with\n"
     "--errors it is measured now, over every float in [0, 1]"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_SAMPLE, 0, "sample", CLI_VALUE, "K",
     "with --errors -m: every K-th float instead of every one (faster)"},
    {OPT_FIXED, 0, "fixed", CLI_FLAG, NULL,
     "the integer forms (glint/fixed.h) instead: gate cost, error in Q0.16 and\n"
     "against cos^n at n = 10, 100, 1000, and lut256's memory by entry width"},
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
        glint_model_params_text(m, params, sizeof params);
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

/* ---- --fixed ---- */

typedef struct gate_row {
    const char *label, *format;
    double cells, pipe_cells, latency, multipliers, dividers, table_bits;
} gate_row;

static const gate_row gate_rows[] = {
#define GATE_ROW(label, format, cells, pipe, latency, mul, div, bits) \
    {label, format, cells, pipe, latency, mul, div, bits},
    GLINT_FIXED_GATES(GATE_ROW)
#undef GATE_ROW
};

enum { FIXED_N = 3, FIXED_FORMS = 9, LUT_WIDTHS = 10 };
static const uint32_t fixed_n[FIXED_N] = {10, 100, 1000};
static const unsigned lut_widths[LUT_WIDTHS] = {8, 9, 10, 11, 12, 13, 14, 15, 16, 24};

typedef struct fixed_row {
    glint_fixed_form form;
    char name[128];
    const gate_row *gates; /* NULL: not in the table, or not measured (zeros) */
    double max_lsb;        /* the largest at the three n */
    double max_abs[FIXED_N];
} fixed_row;

static int is_rational(glint_fixed_kind kind)
{
    return kind == GLINT_FIXED_SCHLICK || kind == GLINT_FIXED_SCHLICK_MOD ||
           kind == GLINT_FIXED_SCHLICK2;
}

/* The table's memory as the formats define it: the reciprocal table of
 * q16-newton, lut256's 256 values and deltas of w bits. */
static double table_bits(const glint_fixed_form *f)
{
    if (f->kind == GLINT_FIXED_LUT256)
        return 256.0 * 2.0 * (f->entry_bits ? f->entry_bits : GLINT_FIXED_DEFAULT_ENTRY_BITS);
    if (is_rational(f->kind) && f->divider == GLINT_FIXED_NEWTON)
        return 256.0 * GLINT_FIXED_RECIP_BITS;
    return 0.0;
}

static const gate_row *gates_of(const glint_fixed_form *f)
{
    char label[128];
    glint_fixed_form_label(f, label, sizeof label);
    const char *format = is_rational(f->kind) ? glint_fixed_divider_name(f->divider) : "q16";
    for (size_t i = 0; i < sizeof gate_rows / sizeof gate_rows[0]; i++) {
        const gate_row *g = &gate_rows[i];
        int same = strcmp(g->label, label) == 0 ||
                   (is_rational(f->kind) && strcmp(g->label, glint_fixed_kind_name(f->kind)) == 0);
        if (same && strcmp(g->format, format) == 0)
            return g->cells > 0 ? g : NULL;
    }
    return NULL;
}

/* The rows: the nine forms, then lut256 at each entry width; each measured
 * at the three n over every input. */
static int fixed_rows(const cli_command *cmd, fixed_row *rows)
{
    size_t count = 0;
    static const glint_fixed_kind rational[] = {GLINT_FIXED_SCHLICK, GLINT_FIXED_SCHLICK_MOD,
                                                GLINT_FIXED_SCHLICK2};
    glint_error err;
    for (size_t k = 0; k < 3; k++)
        for (int d = 0; d < 2; d++) {
            memset(&rows[count].form, 0, sizeof rows[count].form);
            rows[count].form.kind = rational[k];
            rows[count].form.divider = d ? GLINT_FIXED_NEWTON : GLINT_FIXED_DIVIDE;
            count++;
        }
    const glint_model *lyon = glint_model_find("lyon");
    if (!lyon || glint_fixed_form_of(lyon, GLINT_FIXED_DIVIDE, &rows[count].form, &err) != GLINT_OK)
        return cli_fail(cmd, "lyon: no integer form");
    rows[count++].form.a_model = lyon;
    glint_fixed_lut_parse("lut256", &rows[count++].form, NULL);
    glint_fixed_lut_parse("lut256:12", &rows[count++].form, NULL);
    for (size_t i = 0; i < LUT_WIDTHS; i++) {
        memset(&rows[count].form, 0, sizeof rows[count].form);
        rows[count].form.kind = GLINT_FIXED_LUT256;
        rows[count++].form.entry_bits = lut_widths[i];
    }
    glint_q16_lobe *lobes = malloc(count * FIXED_N * sizeof *lobes);
    glint_fixed_error *e = malloc(count * FIXED_N * sizeof *e);
    int status = 0;
    if (!lobes || !e) {
        status = cli_fail(cmd, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < count && !status; i++) {
        glint_model *m;
        if (glint_model_fixed(&rows[i].form, &m, &err) != GLINT_OK) {
            status = cli_fail(cmd, "%s", err.message);
            break;
        }
        snprintf(rows[i].name, sizeof rows[i].name, "%s", m->name);
        glint_model_free(m);
        rows[i].gates = gates_of(&rows[i].form);
        for (size_t j = 0; j < FIXED_N && !status; j++)
            if (glint_q16_lobe_prepare(&rows[i].form, fixed_n[j], &lobes[i * FIXED_N + j], &err) !=
                GLINT_OK)
                status = cli_fail(cmd, "%s", err.message);
    }
    if (!status && glint_fixed_measure(lobes, count * FIXED_N, e, &err) != GLINT_OK)
        status = cli_fail(cmd, "%s", err.message);
    for (size_t i = 0; i < count && !status; i++) {
        rows[i].max_lsb = 0.0;
        for (size_t j = 0; j < FIXED_N; j++) {
            const glint_fixed_error *x = &e[i * FIXED_N + j];
            rows[i].max_lsb = x->max_lsb > rows[i].max_lsb ? x->max_lsb : rows[i].max_lsb;
            rows[i].max_abs[j] = x->metrics.max_abs;
        }
    }
done:
    free(lobes);
    free(e);
    return status;
}

static int number_cell(glint_table *t, int people, const char *people_fmt, double v)
{
    if (people)
        return glint_table_cell(t, people_fmt, v);
    char buf[32];
    glint_format_g9(buf, sizeof buf, v);
    return glint_table_cell(t, "%s", buf);
}

static int fill_fixed(glint_table *t, const fixed_row *rows, size_t count, int people)
{
    static const glint_column cols[] = {
        {"model", GLINT_COLUMN_TEXT},          {"cells", GLINT_COLUMN_NUMBER},
        {"pipe_cells", GLINT_COLUMN_NUMBER},   {"latency", GLINT_COLUMN_NUMBER},
        {"multipliers", GLINT_COLUMN_NUMBER},  {"dividers", GLINT_COLUMN_NUMBER},
        {"table_bits", GLINT_COLUMN_NUMBER},   {"max_lsb", GLINT_COLUMN_NUMBER},
        {"max_abs_n10", GLINT_COLUMN_NUMBER},  {"max_abs_n100", GLINT_COLUMN_NUMBER},
        {"max_abs_n1000", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const fixed_row *r = &rows[i];
        const gate_row *g = r->gates;
        bad |= glint_table_cell(t, "%s", r->name);
        const double gate[] = {g ? g->cells : NAN, g ? g->pipe_cells : NAN,
                               g ? g->latency : NAN, g ? g->multipliers : NAN,
                               g ? g->dividers : NAN};
        for (size_t k = 0; k < sizeof gate / sizeof gate[0]; k++)
            bad |= people && isnan(gate[k]) ? glint_table_cell(t, "-")
                                             : number_cell(t, people, "%.0f", gate[k]);
        bad |= number_cell(t, people, "%.0f", table_bits(&r->form));
        bad |= number_cell(t, people, "%.3f", r->max_lsb);
        for (size_t j = 0; j < FIXED_N; j++)
            bad |= number_cell(t, people, "%.3e", r->max_abs[j]);
    }
    return bad;
}

static int fill_widths(glint_table *t, const fixed_row *rows)
{
    static const glint_column cols[] = {
        {"w", GLINT_COLUMN_NUMBER},           {"table_bits", GLINT_COLUMN_NUMBER},
        {"max_lsb", GLINT_COLUMN_NUMBER},     {"max_abs_n10", GLINT_COLUMN_NUMBER},
        {"max_abs_n100", GLINT_COLUMN_NUMBER}, {"max_abs_n1000", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t i = 0; i < LUT_WIDTHS; i++) {
        const fixed_row *r = &rows[i];
        bad |= glint_table_cell(t, "%u", lut_widths[i]);
        bad |= glint_table_cell(t, "%.0f", table_bits(&r->form));
        bad |= glint_table_cell(t, "%.3f", r->max_lsb);
        for (size_t j = 0; j < FIXED_N; j++)
            bad |= glint_table_cell(t, "%.3e", r->max_abs[j]);
    }
    return bad;
}

static int run_fixed(const cli_command *cmd, glint_table_format format)
{
    fixed_row rows[FIXED_FORMS + LUT_WIDTHS];
    int status = fixed_rows(cmd, rows);
    if (status)
        return status;
    const fixed_row *widths = rows + FIXED_FORMS;
    const fixed_row *mod = &rows[2]; /* schlick-mod q16 */
    int people = glint_table_for_people(format);
    glint_table t;
    if (!people) {
        /* one table for tools: the forms, then the widths not among them */
        fixed_row all[FIXED_FORMS + LUT_WIDTHS];
        size_t count = 0;
        for (size_t i = 0; i < FIXED_FORMS + LUT_WIDTHS; i++) {
            int dup = 0;
            for (size_t k = 0; k < count; k++)
                dup |= strcmp(all[k].name, rows[i].name) == 0;
            if (!dup)
                all[count++] = rows[i];
        }
        return cli_table_finish(cmd, &t, fill_fixed(&t, all, count, 0), format);
    }
    int any_unmeasured = 0;
    for (size_t i = 0; i < FIXED_FORMS; i++)
        any_unmeasured |= rows[i].gates == NULL;
    printf("The integer forms (glint/fixed.h), Q0.16 in and out. cells: generic gates\n"
           "of the combinational Verilog module, pipe_cells of the pipelined one, latency\n"
           "its cycles; multipliers and dividers in the datapath (synthesised with Yosys:\n"
           "docs/BENCHMARKS.md, \"Gate cost\"). table_bits: the table the form reads,\n"
           "q16-newton's reciprocal table (256 x %u bits, a ROM inside the module, so in\n"
           "its cells too) or lut256's (256 values and deltas of w bits, a memory outside\n"
           "the module, which holds only the datapath). Measured now over every input:\n"
           "max_lsb, the implementation error against the same formula in f64 (LSB of\n"
           "Q0.16, the largest at n = 10, 100, 1000), and max_abs against cos^n at each n.\n\n",
           GLINT_FIXED_RECIP_BITS);
    if ((status = cli_table_finish(cmd, &t, fill_fixed(&t, rows, FIXED_FORMS, 1), format)) != 0)
        return status;
    if (any_unmeasured)
        printf("-: not synthesised yet\n");
    printf("\nlut256's memory by entry width w: 256 entries of a value and a delta, w bits\n"
           "each (512 w bits), and its error at each width:\n\n");
    if ((status = cli_table_finish(cmd, &t, fill_widths(&t, widths), format)) != 0)
        return status;
    printf("\nThe narrowest lut256 as good as %s (a max_abs no larger than\n"
           "its, at the same n):\n", mod->name);
    for (size_t j = 0; j < FIXED_N; j++) {
        size_t best = 0;
        for (size_t i = 1; i < LUT_WIDTHS; i++)
            best = widths[i].max_abs[j] < widths[best].max_abs[j] ? i : best;
        size_t found = LUT_WIDTHS;
        for (size_t i = 0; i < LUT_WIDTHS && found == LUT_WIDTHS; i++)
            if (widths[i].max_abs[j] <= mod->max_abs[j])
                found = i;
        if (found < LUT_WIDTHS) {
            printf("  n = %u: w = %u (%.0f bits): max_abs %.4f, %s's %.4f\n", fixed_n[j],
                   lut_widths[found], table_bits(&widths[found].form), widths[found].max_abs[j],
                   mod->name, mod->max_abs[j]);
            continue;
        }
        /* the top interval [255/256, 1] holds most of the lobe: a line
         * across it cannot follow the curve, however exact its ends */
        printf("  n = %u: none: the best, w = %u, has max_abs %.4f, %s's %.4f;\n"
               "    cos^%u falls from 1 to %.4f across the table's top interval\n"
               "    [255/256, 1], and a line between its ends cannot follow the lobe\n",
               fixed_n[j], lut_widths[best], widths[best].max_abs[j], mod->name,
               mod->max_abs[j], fixed_n[j], pow(255.0 / 256.0, (double)fixed_n[j]));
    }
    return 0;
}

static int run(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    int errors = 0, fixed = 0, status = CLI_EXIT_USAGE;
    double sample = 1;
    glint_table_format format = GLINT_TABLE_ALIGNED;
    glint_ulp_error *measured = NULL;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: status = CLI_EXIT_USAGE; goto done;
        case CLI_POSITIONAL:
            cli_usage_error(cmd, "unexpected argument '%s'", m.value);
            goto done;
        case OPT_ERRORS: errors = 1; break;
        case OPT_FIXED: fixed = 1; break;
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
    if (fixed) {
        if (errors || sample != 1 || models->spec_count || models->file_count ||
            models->param_count) {
            cli_usage_error(cmd, "--fixed lists every integer form: it takes no --errors, "
                                 "--sample, -m, --param or --models (measure one with "
                                 "'glint error --fixed q16 -m MODEL')");
            goto done;
        }
        status = run_fixed(cmd, format);
        goto done;
    }
    if (sample != 1 && (!errors || models->spec_count == 0)) {
        cli_usage_error(cmd, "--sample measures: it needs --errors and -m");
        goto done;
    }
    int live = errors && models->spec_count > 0;
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        goto done;
    /* the list: the models asked for, else every row of the table (with
     * --errors, those whose error is stated) */
    const glint_model *list[CLI_MAX_MODELS + 64];
    size_t count = 0;
    if (models->spec_count || models->file_count) {
        for (size_t i = 0; i < models->count; i++)
            list[count++] = models->list[i];
        for (size_t i = 0; i < models->library_count && !models->spec_count; i++)
            list[count++] = models->library[i];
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
                            .progress = cli_progress_callback, .progress_ctx = &bar};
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
                   "(m->batch_fast: FMA, and reciprocal estimates at AVX2 and NEON):\n"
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
    return status;
}

const cli_command cli_cmd_models = {
    .name = "models",
    .summary = "the model table: name, formula, origin, operation count",
    .synopsis = "[--errors] [-m MODEL]... [--param NAME=V]... [--sample K] "
                "[--fixed] [--format table|csv|json]",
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
        "[0, 1] at seven exponents (progress on stderr). With --fixed, the integer\n"
        "forms (glint/fixed.h): each one's gate cost, its error in LSB of Q0.16 and\n"
        "against cos^n at n = 10, 100 and 1000 (measured now, over every input), and\n"
        "lut256's table memory at each entry width with the narrowest one as good as\n"
        "schlick-mod; csv and json give one table, the widths as lut256:W rows.",
    .options = options,
    .run_models = run,
};
