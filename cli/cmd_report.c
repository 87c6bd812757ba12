/* glint report: every figure, the metric and fit tables, and an index.html
 * that shows them in order: the paper's figures first, then what glint
 * measures beyond them. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../src/io/atomic.h"
#include "../src/plot/figures.h"
#include "../src/report/report.h"
#include "cli.h"
#include "explorer_page.h"
#include "render_cli.h"
#include "glint/analysis.h"
#include "glint/version.h"

/* The gate counts of the integer forms (Yosys's cells for each form,
 * src/shader/fixed_gates.h): a table in "In hardware". */
#include "../src/shader/fixed_gates.h"

_Static_assert(CLI_MAX_MODELS <= GLINT_REPORT_MAX_ADDED, "every -m fits in the report");

static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "DIR",
     "the folder to write (created if missing; an earlier report there is\n"
     "replaced whole, a folder of other files refused); default: glint-report"},
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to add to every figure and table, a name or a formula (repeat\n"
     "for several); the verdict compares each with the paper's modification\n"
     "and with Schlick's function"},
    CLI_MODEL_OPTION_ROWS,
    CLI_MAX_TRIANGLES_ROW,
    {0},
};

/* One sentence per figure, in the page's order; the paper's four first. */
static const struct {
    const char *figure;
    const char *caption;
} page_figures[] = {
    {"lobe", "The reference lobe cos^n of the angle between N and H: the larger the "
             "exponent n, the smaller and sharper the highlight."},
    {"approx", "Schlick's function (dashed) against cos^n (solid) in the same colour for "
               "each n: close in the epicenter, then far too slow to fall to zero."},
    {"epi-error", NULL}, /* written from the measured values */
    {"compare", "Schlick's function, the paper's modification and the other models against "
                "the reference at one exponent: the modification falls to zero sooner than "
                "Schlick's, but starts to fall too early."},
    {"error-angle", "The signed error f - cos^n against the angle for each model: where each "
                    "one is too bright (above 0) or too dark."},
    {"polar", "The same lobes as polar plots, the normal pointing up, as BRDF viewers draw "
              "them."},
    {"energy", "Left: the light each lobe reflects relative to cos^n (1 is right); right: the "
               "angle where it stops being visible in 8 bits, against n."},
    /* in the section "In hardware", its caption written from the measured values */
    {"fixed-error", NULL},
};
#define PAGE_FIGURE_COUNT (sizeof page_figures / sizeof page_figures[0])
#define PAPER_FIGURES 4

typedef struct report {
    const cli_command *cmd;
    const char *dir;    /* where the files go: the temporary folder */
    const char *target; /* the folder asked for, which messages name */
    size_t max_triangles; /* --max-triangles; 0: the default */
    int step, steps;
    int progress; /* stderr is a terminal */
    glint_report d; /* the numbers (src/report) */
    glint_report_fixed fixed; /* the integer forms' (src/report/hardware.c) */
    glint_table renders[6]; /* the compare tables, in render_cases order */
    int render_count;
} report;

/* The compare sheets of the report: each scene at each exponent. */
static const char *const render_scenes[] = {"teapot", "chart"};
static const double render_n[] = {10, 50, 500};
#define RENDER_CASES 6

static void progress(report *r, const char *what)
{
    r->step++;
    if (r->progress)
        fprintf(stderr, "glint report: [%2d/%d] %s\n", r->step, r->steps, what);
}

/* A message about a file of the temporary folder names it in the target. */
static int report_fail(const report *r, const char *message)
{
    const char *at = strstr(message, r->dir);
    if (!at)
        return cli_fail(r->cmd, "%s", message);
    return cli_fail(r->cmd, "%.*s%s%s", (int)(at - message), message, r->target,
                    at + strlen(r->dir));
}

static void on_step(const char *what, void *ctx)
{
    progress(ctx, what);
}

static char *join(const char *dir, const char *name)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *p = malloc(len);
    if (p)
        snprintf(p, len, "%s/%s", dir, name);
    return p;
}

/* ---- tables as files ---- */

typedef int (*fill_fn)(const report *r, glint_table *t, glint_table_format format);

static int fill_metrics(const report *r, glint_table *t, glint_table_format format)
{
    return glint_metrics_table(t, r->d.models, r->d.model_count, r->d.n, r->d.n_count,
                               r->d.metrics, format);
}

static int fill_fits(const report *r, glint_table *t, glint_table_format format)
{
    return glint_report_fits_table(t, &r->d, format);
}

/* Writes the table in `format` to DIR/name, atomically. */
static int write_table(report *r, const char *name, fill_fn fill, glint_table_format format)
{
    progress(r, name);
    char *path = join(r->dir, name);
    if (!path)
        return cli_fail(r->cmd, "out of memory");
    glint_table t;
    int status = 0;
    if (fill(r, &t, format)) {
        status = cli_fail(r->cmd, "out of memory");
    } else {
        glint_atomic_file out;
        glint_error err;
        if (glint_atomic_open(&out, path, &err) != GLINT_OK) {
            status = report_fail(r, err.message);
        } else {
            glint_table_print(&t, format, out.file);
            if (glint_atomic_commit(&out, &err) != GLINT_OK)
                status = report_fail(r, err.message);
        }
    }
    glint_table_free(&t);
    free(path);
    return status;
}

/* ---- figures ---- */

static int write_figures(report *r)
{
    for (size_t k = 0; k < PAGE_FIGURE_COUNT; k++) {
        const glint_figure *fig = glint_figure_find(page_figures[k].figure);
        if (!fig)
            return cli_fail(r->cmd, "no figure '%s'", page_figures[k].figure);
        for (int svg = 0; svg < 2; svg++) {
            char name[64];
            snprintf(name, sizeof name, "fig-%s.%s", fig->name, svg ? "svg" : "png");
            progress(r, name);
            char *path = join(r->dir, name);
            if (!path)
                return cli_fail(r->cmd, "out of memory");
            /* the figure's own models, then the added ones */
            const glint_model *shown[GLINT_FIGURE_MAX_MODELS];
            size_t count = 0;
            if (r->d.added_count) {
                if (fig->default_models)
                    for (size_t i = 0; i < fig->default_model_count; i++)
                        shown[count++] = glint_model_find(fig->default_models[i]);
                else
                    for (size_t i = 0; i < r->d.table_count && count + 1 < GLINT_FIGURE_MAX_MODELS;
                         i++)
                        shown[count++] = r->d.models[i];
                for (size_t i = 0; i < r->d.added_count && count + 1 < GLINT_FIGURE_MAX_MODELS;
                     i++)
                    shown[count++] = r->d.added[i];
            }
            glint_figure_request req = {.models = shown, .model_count = count};
            glint_error err;
            glint_result res;
            if (strcmp(fig->name, "fixed-error") == 0) {
                /* from the section's own measurements: the same numbers, measured once */
                const glint_report_fixed *f = &r->fixed;
                glint_figure_fixed_data data = {f->form, f->model, GLINT_REPORT_FIXED_FORMS,
                                                f->n, f->n_count, f->error};
                res = glint_figure_fixed_error_write(&data, 0, 0, path, &err);
            } else if ((res = glint_figure_check(fig, &req, &err)) == GLINT_OK) {
                res = fig->build(fig, &req, path, &err);
            }
            free(path);
            if (res != GLINT_OK)
                return report_fail(r, err.message);
        }
    }
    return 0;
}

/* ---- the explorer ---- */

/* DIR/explorer: the page glint explore writes, beside the report's own
 * pages (nothing, when this glint was built without it: the page says so). */
static int write_explorer(report *r)
{
    progress(r, "explorer");
    if (cli_explorer_file_count == 0)
        return 0;
    char *path = join(r->dir, "explorer");
    if (!path)
        return cli_fail(r->cmd, "out of memory");
    glint_error err;
    int status = 0;
    if (mkdir(path, 0777) != 0) {
        char message[GLINT_ERROR_MESSAGE_SIZE];
        snprintf(message, sizeof message, "cannot create folder '%s': %s", path, strerror(errno));
        status = report_fail(r, message);
    } else if (cli_explorer_write(path, &err) != GLINT_OK) {
        status = report_fail(r, err.message);
    }
    free(path);
    return status;
}

/* ---- renders ---- */

static int write_renders(report *r)
{
    /* the reference first, then every model of the tables */
    const glint_model *const *models = r->d.all;
    size_t count = 1 + r->d.model_count;
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 3; k++) {
            char name[64], csv[64];
            snprintf(name, sizeof name, "compare-%s-n%g.png", render_scenes[s], render_n[k]);
            snprintf(csv, sizeof csv, "compare-%s-n%g.csv", render_scenes[s], render_n[k]);
            progress(r, name);
            char *path = join(r->dir, name), *csv_path = join(r->dir, csv);
            if (!path || !csv_path) {
                free(path);
                free(csv_path);
                return cli_fail(r->cmd, "out of memory");
            }
            /* the chart is wide: seven spheres in a row */
            glint_render_desc d = {.n = render_n[k], .width = s ? 600 : 400, .height = s ? 180 : 300,
                                   .ssaa = 2, .max_triangles = r->max_triangles};
            if (s) { /* straight on, narrow: no perspective stretch at the ends of the row */
                d.camera_set = 1;
                d.azimuth_deg = 0;
                d.elevation_deg = 8;
                d.distance = 2.4;
                d.fov_deg = 20;
            }
            glint_table *t = &r->renders[r->render_count];
            glint_image_diff diffs[1 + GLINT_REPORT_MAX_MODELS];
            glint_mesh mesh = {0};
            glint_error err;
            int status = 0;
            if (glint_scene_build(render_scenes[s], &mesh, &err) != GLINT_OK) {
                status = report_fail(r, err.message);
            } else {
                d.mesh = &mesh;
                glint_study_desc study = {.render = d, .models = models, .count = count,
                                          .scene = render_scenes[s], .sheet = path};
                if (glint_study_run(&study, diffs, &err) != GLINT_OK)
                    status = report_fail(r, err.message);
                else if (glint_compare_table(t, models, count, diffs, GLINT_TABLE_HTML)) {
                    glint_table_free(t);
                    status = cli_fail(r->cmd, "out of memory");
                }
            }
            glint_mesh_free(&mesh);
            glint_table csv_table;
            if (!status && glint_compare_table(&csv_table, models, count, diffs, GLINT_TABLE_CSV)) {
                glint_table_free(&csv_table);
                status = cli_fail(r->cmd, "out of memory");
            } else if (!status) {
                glint_atomic_file out;
                if (glint_atomic_open(&out, csv_path, &err) != GLINT_OK) {
                    status = report_fail(r, err.message);
                } else {
                    glint_table_print(&csv_table, GLINT_TABLE_CSV, out.file);
                    if (glint_atomic_commit(&out, &err) != GLINT_OK)
                        status = report_fail(r, err.message);
                }
                glint_table_free(&csv_table);
            }
            free(path);
            free(csv_path);
            if (status)
                return status;
            r->render_count++;
        }
    return 0;
}

/* ---- the page ---- */

static void html_figure(FILE *to, const char *name, int number, const char *paper_label,
                        const char *caption)
{
    fprintf(to, "<figure id=\"fig-%s\">\n", name);
    fprintf(to, "<a href=\"fig-%s.svg\"><img src=\"fig-%s.png\" alt=\"", name, name);
    glint_html_text(caption, to);
    fprintf(to, "\" width=\"1200\" height=\"800\"></a>\n<figcaption><b>Figure %d", number);
    if (paper_label)
        fprintf(to, " (%s)", paper_label);
    fprintf(to, ".</b> ");
    glint_html_text(caption, to);
    fprintf(to, " <span class=\"files\"><a href=\"fig-%s.svg\">SVG</a></span></figcaption>\n"
                "</figure>\n",
            name);
}

static void epi_caption(const report *r, char *buf, size_t size)
{
    size_t j10 = glint_report_n_index(&r->d, 10), j100 = glint_report_n_index(&r->d, 100), j1000 = glint_report_n_index(&r->d, 1000);
    const glint_model *schlick = glint_model_find("schlick"), *mod = glint_model_find("schlick-mod");
    const glint_metrics *s10 = glint_report_metrics_of(&r->d, schlick, j10), *s100 = glint_report_metrics_of(&r->d, schlick, j100),
                        *s1000 = glint_report_metrics_of(&r->d, schlick, j1000), *m10 = glint_report_metrics_of(&r->d, mod, j10),
                        *m100 = glint_report_metrics_of(&r->d, mod, j100), *m1000 = glint_report_metrics_of(&r->d, mod, j1000);
    snprintf(buf, size,
             "The largest relative error on the epicenter (where cos^n >= 0.6) against n: "
             "Schlick's function is off by %.1f %%, %.1f %% and %.1f %% at n = 10, 100 and "
             "1000 (tending to 1 / (0.6 (1 - ln 0.6)) - 1 = %.2f %%), the paper's modification "
             "by %.1f %%, %.1f %% and %.1f %%.",
             100 * s10->epi_max_rel, 100 * s100->epi_max_rel, 100 * s1000->epi_max_rel,
             100 * (1.0 / (0.6 * (1.0 - log(0.6))) - 1.0),
             100 * m10->epi_max_rel, 100 * m100->epi_max_rel, 100 * m1000->epi_max_rel);
}

static void format_metric(glint_metric k, double v, char *buf, size_t size)
{
    if (glint_metric_is_relative(k))
        snprintf(buf, size, "%.1f %%", 100 * v);
    else if (k == GLINT_METRIC_HALF_WIDTH_DEG || k == GLINT_METRIC_EXTENT_DEG)
        snprintf(buf, size, "%.1f&deg;", v);
    else
        snprintf(buf, size, "%.3g", v);
}

/* "at every n in the table", "at no n", or the list of n where it holds. */
static void n_list(FILE *to, const report *r, const int *which, int want)
{
    int count = 0;
    for (size_t j = 0; j < r->d.n_count; j++)
        count += which[j] == want;
    if (count == (int)r->d.n_count) {
        fputs("at every n in the table", to);
        return;
    }
    fputs("at n = ", to);
    int first = 1;
    for (size_t j = 0; j < r->d.n_count; j++)
        if (which[j] == want) {
            fprintf(to, "%s%g", first ? "" : ", ", r->d.n[j]);
            first = 0;
        }
}

/* Model a against model b, metric by metric at every n of the table; the
 * summary says on which metrics a is better (worse) at every n. `who` and
 * `whom` name them in the text ("the paper's modification", "Schlick's
 * function"), `whose` is b's possessive for the values at n = 100. */
static void html_verdict(FILE *to, const report *r, const glint_model *a, const glint_model *b,
                         const char *who, const char *whom, const char *whose)
{
    size_t j100 = glint_report_n_index(&r->d, 100);
    fputs("<p>", to);
    glint_html_text(who, to);
    fputs(" against ", to);
    glint_html_text(whom, to);
    fputs(", metric by metric, as measured at the exponents of the table (an angle is better "
          "when it is closer to cos^n's own, the energy when it is closer to 1):</p>\n"
          "<ul class=\"verdict\">\n",
          to);
    glint_verdict v;
    if (glint_report_verdict(&r->d, a, b, &v, NULL) != GLINT_OK)
        return;
    int always_better[GLINT_METRIC_COUNT], always_worse[GLINT_METRIC_COUNT];
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric metric = (glint_metric)k;
        const int *which = v.metric[k].which; /* 1 better, -1 worse, 0 equal */
        int better = (int)v.metric[k].better, worse = (int)v.metric[k].worse;
        char bv[32], av[32];
        format_metric(metric, glint_metrics_value(glint_report_metrics_of(&r->d, b, j100), metric), bv, sizeof bv);
        format_metric(metric, glint_metrics_value(glint_report_metrics_of(&r->d, a, j100), metric), av, sizeof av);
        fprintf(to, "<li><code>%s</code>, ", glint_metric_name(metric));
        glint_html_text(glint_metric_help(metric), to);
        fputs(": ", to);
        if (better) {
            fputs("<span class=\"better\">better</span> ", to);
            n_list(to, r, which, 1);
        }
        if (better && worse)
            fputs("; ", to);
        if (worse) {
            fputs("<span class=\"worse\">worse</span> ", to);
            n_list(to, r, which, -1);
        }
        if (!better && !worse)
            fputs("the same at every n in the table", to);
        else if (better + worse < (int)r->d.n_count) {
            fputs("; the same ", to);
            n_list(to, r, which, 0);
        }
        fprintf(to, ". At n = 100: %s against ", av);
        glint_html_text(whose, to);
        fprintf(to, " %s", bv);
        if (metric == GLINT_METRIC_HALF_WIDTH_DEG || metric == GLINT_METRIC_EXTENT_DEG) {
            char rv[32];
            format_metric(metric, glint_metrics_value(&r->d.reference[j100], metric), rv, sizeof rv);
            fprintf(to, " (cos^n: %s)", rv);
        }
        fputs(".</li>\n", to);
        always_better[k] = better == (int)r->d.n_count;
        always_worse[k] = worse == (int)r->d.n_count;
    }
    fputs("</ul>\n<p class=\"summary\">In short, at every exponent of the table ", to);
    glint_html_text(who, to);
    fputs(" is better on", to);
    int any = 0;
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        if (always_better[k])
            fprintf(to, "%s <code>%s</code>", any++ ? "," : "", glint_metric_name((glint_metric)k));
    fputs(any ? "" : " none of the metrics", to);
    fputs(" and worse on", to);
    any = 0;
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        if (always_worse[k])
            fprintf(to, "%s <code>%s</code>", any++ ? "," : "", glint_metric_name((glint_metric)k));
    fputs(any ? "" : " none", to);
    fputs("; on the other metrics it depends on n, as listed.", to);
}

/* The verdict on the modification, then on each added model against the
 * modification and against Schlick's function. */
static void html_verdicts(FILE *to, const report *r)
{
    const glint_model *schlick = glint_model_find("schlick"), *mod = glint_model_find("schlick-mod");
    html_verdict(to, r, mod, schlick, "the paper's modification", "Schlick's function",
                 "Schlick's");
    fputs(" Near the centre it falls like cos^(2n), not cos^n: its slope in c at c = 1 is 2n "
          "where cos^n's is n, which is why its epicenter comes out narrower than the "
          "reference's.</p>\n",
          to);
    for (size_t i = 0; i < r->d.added_count; i++) {
        const glint_model *m = r->d.added[i];
        if (m == mod || m == schlick || !glint_report_metrics_of(&r->d, m, 0))
            continue;
        char who[160];
        snprintf(who, sizeof who, "%.120s", m->name);
        fprintf(to, "<h3>");
        glint_html_text(m->name, to);
        fputs("</h3>\n", to);
        html_verdict(to, r, m, mod, who, "the paper's modification", "the modification's");
        fputs("</p>\n", to);
        html_verdict(to, r, m, schlick, who, "Schlick's function", "Schlick's");
        fputs("</p>\n", to);
    }
}

/* ---- in hardware ---- */

/* The index of a form of the section by its label; the labels are
 * src/report/hardware.c's. */
static size_t fixed_index(const report *r, const char *label)
{
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++)
        if (strcmp(r->fixed.label[i], label) == 0)
            return i;
    return 0;
}

/* The largest max LSB of the forms whose label ends in suffix, over every n. */
static double worst_lsb_of(const report *r, const char *suffix)
{
    double worst = 0;
    size_t len = strlen(suffix);
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        size_t l = strlen(r->fixed.label[i]);
        if (r->fixed.form[i].kind <= GLINT_FIXED_SCHLICK2 && l > len &&
            strcmp(r->fixed.label[i] + l - len, suffix) == 0)
            worst = fmax(worst, glint_report_fixed_worst_lsb(&r->fixed, i));
    }
    return worst;
}

static void gates_table(FILE *to)
{
    fputs("<p>What each costs in gates (Yosys, generic cells; <code>glint shader --lang "
          "verilog</code> writes the modules):</p>\n<table>\n<tr><th>form</th><th>format</th>"
          "<th>cells</th><th>cells, pipelined</th><th>latency (cycles)</th><th>multipliers</th>"
          "<th>dividers</th><th>table bits</th></tr>\n",
          to);
#define GLINT__GATE_ROW(label, format, cells, piped, latency, muls, divs, bits)                 \
    fprintf(to, "<tr><td>%s</td><td>%s</td><td class=\"num\">%d</td><td class=\"num\">%d</td>" \
                "<td class=\"num\">%d</td><td class=\"num\">%d</td><td class=\"num\">%d</td>"  \
                "<td class=\"num\">%d</td></tr>\n",                                            \
            label, format, (int)(cells), (int)(piped), (int)(latency), (int)(muls), (int)(divs), \
            (int)(bits));
    GLINT_FIXED_GATES(GLINT__GATE_ROW)
#undef GLINT__GATE_ROW
    fputs("</table>\n", to);
}

static void html_hardware(FILE *to, const report *r)
{
    const glint_report_fixed *f = &r->fixed;
    size_t lyon = fixed_index(r, "lyon (pow-trunc m=4)"), lut16 = fixed_index(r, "lut256"),
           lut12 = fixed_index(r, "lut256:12"), smod = fixed_index(r, "schlick-mod q16");
    size_t j100 = f->table_n[1], j1000 = f->table_n[2];
    double divide = worst_lsb_of(r, " q16"), newton = worst_lsb_of(r, " q16-newton");
    fprintf(to,
            "<h2 id=\"hardware\">In hardware</h2>\n"
            "<p>The models in integer arithmetic, as a shading unit on an FPGA or a processor "
            "without floating point computes them (<code>glint/fixed.h</code>): c in Q0.16 "
            "(65536 is 1.0), the result in Q0.16 rounded to nearest, n whole. Each form is "
            "measured over all 65,537 inputs at %zu exponents from %u to %u: its "
            "implementation error, in LSB of Q0.16, against the same formula in f64, and "
            "its model error, <code>max_abs</code> against cos^n, as for the float models.</p>\n",
            f->n_count, (unsigned)f->n[0], (unsigned)f->n[f->n_count - 1]);
    char caption[1024];
    snprintf(caption, sizeof caption,
             "Above: each integer form's largest error against its own formula; below: its "
             "max_abs against cos^n, both against n. At n = 1000 the 16-bit table is %.3f from "
             "cos^n, schlick-mod %.3f.",
             glint_report_fixed_at(f, lut16, j1000)->metrics.max_abs,
             glint_report_fixed_at(f, smod, j1000)->metrics.max_abs);
    html_figure(to, "fixed-error", (int)PAGE_FIGURE_COUNT, NULL, caption);
    fputs("<p>Max LSB and max_abs at three exponents:</p>\n", to);
    glint_table t;
    if (glint_report_fixed_table(&t, f, GLINT_TABLE_HTML) == 0)
        glint_table_print(&t, GLINT_TABLE_HTML, to);
    glint_table_free(&t);
    /* the findings, each from the numbers above */
    fprintf(to, "<ul class=\"findings\">\n<li>By one integer division (q16) schlick, "
                "schlick-mod and schlick2 are within %.3f LSB of their formulas at every "
                "exponent measured%s.</li>\n",
            divide, divide <= 0.5 + 1e-9 ? ": correctly rounded, the least any rounded form "
                                           "can promise" : "");
    fprintf(to, "<li>With a 256-entry table of %u-bit reciprocals and one Newton step instead "
                "(q16-newton, no division) they are within %.2f LSB.</li>\n",
            GLINT_FIXED_RECIP_BITS, newton);
    fprintf(to, "<li>lyon (pow-trunc, m = 4: two squarings, each rounded) is within %.2f LSB; "
                "lut256 within %.2f LSB with 16-bit entries and %.2f with 12-bit ones (the "
                "PICA200's: an entry's rounding alone is up to %g LSB).</li>\n",
            glint_report_fixed_worst_lsb(f, lyon), glint_report_fixed_worst_lsb(f, lut16),
            glint_report_fixed_worst_lsb(f, lut12), ldexp(1.0, 16 - 12 - 1));
    double lut_abs = glint_report_fixed_at(f, lut16, j1000)->metrics.max_abs;
    double mod_abs = glint_report_fixed_at(f, smod, j1000)->metrics.max_abs;
    fprintf(to, "<li>At n = 1000 lut256's max_abs is %.3f against schlick-mod's %.3f, and "
                "%.3f with %u-bit entries: the error is the interpolation over the table's top "
                "interval, from c = 255/256 (where cos^1000 is already %.4f) to 1, %s.</li>\n",
            lut_abs, mod_abs, f->lut24_at_1000.metrics.max_abs, GLINT_FIXED_MAX_ENTRY_BITS,
            pow(255.0 / 256.0, 1000.0),
            f->lut24_at_1000.metrics.max_abs > mod_abs ? "so no entry width catches up there"
                                                       : "which wider entries shrink");
    /* the closest of all, and of the rational forms (the first six) */
    size_t best = 0, best_rational = 0;
    for (size_t i = 1; i < GLINT_REPORT_FIXED_FORMS; i++) {
        double v = glint_report_fixed_at(f, i, j100)->metrics.max_abs;
        if (v < glint_report_fixed_at(f, best, j100)->metrics.max_abs)
            best = i;
        if (f->form[i].kind <= GLINT_FIXED_SCHLICK2 &&
            v < glint_report_fixed_at(f, best_rational, j100)->metrics.max_abs)
            best_rational = i;
    }
    fprintf(to, "<li>Closest to cos^n at n = 100: %s, max_abs %.3g; of the rational forms "
                "%s, %.3g (schlick-mod: %.3g).</li>\n</ul>\n",
            f->label[best], glint_report_fixed_at(f, best, j100)->metrics.max_abs,
            f->label[best_rational], glint_report_fixed_at(f, best_rational, j100)->metrics.max_abs,
            glint_report_fixed_at(f, smod, j100)->metrics.max_abs);
    gates_table(to);
}

static int write_index(report *r)
{
    progress(r, "index.html");
    char *path = join(r->dir, "index.html");
    if (!path)
        return cli_fail(r->cmd, "out of memory");
    glint_atomic_file out;
    glint_error err;
    if (glint_atomic_open(&out, path, &err) != GLINT_OK) {
        free(path);
        return report_fail(r, err.message);
    }
    free(path);
    FILE *to = out.file;
    fprintf(to,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<title>glint report: cos^n and its cheap approximations</title>\n"
            "<style>\n"
            "body { font-family: 'DejaVu Sans', sans-serif; max-width: 1240px; margin: 2em auto;"
            " padding: 0 1em; color: #222; line-height: 1.45; }\n"
            "h1 { font-size: 1.7em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }\n"
            "figure { margin: 1.5em 0; } img { max-width: 100%%; height: auto;"
            " border: 1px solid #ddd; }\n"
            "figcaption { margin-top: .4em; } .files { font-size: .9em; }\n"
            "table { border-collapse: collapse; font-size: .9em; margin: 1em 0; }\n"
            "th, td { border: 1px solid #ccc; padding: .25em .6em; }\n"
            "th { background: #f3f3f3; } td.num { text-align: right;"
            " font-variant-numeric: tabular-nums; }\n"
            ".better { color: #0a6b2a; font-weight: bold; } .worse { color: #a31515;"
            " font-weight: bold; }\n"
            "code { background: #f3f3f3; padding: 0 .2em; }\n"
            "</style>\n</head>\n<body>\n"
            "<h1>The specular lobe cos^n and its cheap approximations</h1>\n"
            "<p>Generated by glint %s. In the Blinn model the highlight is cos^n of the angle "
            "between the normal N and the half vector H. Schlick replaced cos^n by the "
            "rational function c / (n - n c + c); the seed paper proposes "
            "c / (0.5 n (1 - c^2) + n - n c + c) to make its tail fall faster. This page "
            "redraws the paper's figures, then measures every model glint knows against "
            "cos^n. Every figure links to its SVG; the tables are also in "
            "<a href=\"metrics.csv\">metrics.csv</a>, <a href=\"metrics.md\">metrics.md</a>, "
            "<a href=\"fits.csv\">fits.csv</a> and <a href=\"fits.md\">fits.md</a>.</p>\n",
            GLINT_VERSION_STRING);
    if (cli_explorer_file_count)
        fputs("<p id=\"explorer\">To try the models yourself, open <a href=\"explorer/index.html\">the "
              "explorer</a>, written beside this page: pick models or type formulas, move n "
              "and the parameters, and see the lobe, the error, these metrics and a lit object "
              "change at once, computed by glint's own code in the page (it too opens from the "
              "file system).</p>\n",
              to);
    else {
        fputs("<p id=\"explorer\">This report has no explorer (the interactive page of "
              "<code>glint explore</code>): ",
              to);
        glint_html_text(cli_explorer_missing, to);
        fputs(".</p>\n", to);
    }

    fputs("<p>Models:</p>\n<ul>\n", to);
    for (size_t i = 0; i < 1 + r->d.model_count; i++) {
        const glint_model *m = r->d.all[i];
        fputs("<li><code>", to);
        glint_html_text(m->name, to);
        fputs("</code>: <code>", to);
        glint_html_text(m->formula, to);
        if (m->param_count) {
            char params[512];
            glint_model_params_text(m, params, sizeof params);
            fputs(" ; ", to);
            glint_html_text(params, to);
        }
        fputs("</code>; ", to);
        glint_html_text(*m->origin ? m->origin : "added with -m", to);
        fputs("</li>\n", to);
    }
    fputs("</ul>\n", to);

    fputs("<h2 id=\"paper\">The paper's figures</h2>\n", to);
    for (size_t k = 0; k < PAGE_FIGURE_COUNT; k++) {
        if (k == PAPER_FIGURES) {
            fputs("<h2 id=\"measured\">The measured comparison</h2>\n"
                  "<p>Each model against the reference R = cos^n, to a relative accuracy of "
                  "1e-6 (angles in degrees):</p>\n",
                  to);
            glint_table t;
            if (fill_metrics(r, &t, GLINT_TABLE_HTML) == 0)
                glint_table_print(&t, GLINT_TABLE_HTML, to);
            else
                out.error = ENOMEM;
            glint_table_free(&t);
            fputs("<p>The reference's own angles, for comparison: ", to);
            for (size_t j = 0; j < r->d.n_count; j++)
                fprintf(to, "%sn = %g: half width %.2f&deg;, extent %.2f&deg;", j ? "; " : "",
                        r->d.n[j], r->d.reference[j].half_width_deg, r->d.reference[j].extent_deg);
            fputs(".</p>\n", to);
            html_verdicts(to, r);
        }
        if (strcmp(page_figures[k].figure, "fixed-error") == 0)
            continue; /* in its own section, below */
        const glint_figure *fig = glint_figure_find(page_figures[k].figure);
        char caption[512], label[32] = "";
        if (page_figures[k].caption)
            snprintf(caption, sizeof caption, "%s", page_figures[k].caption);
        else
            epi_caption(r, caption, sizeof caption);
        if (fig && fig->paper_figure)
            snprintf(label, sizeof label, "the paper's Fig. %d", fig->paper_figure);
        html_figure(to, page_figures[k].figure, (int)k + 1, label[0] ? label : NULL, caption);
    }

    fputs("<h2 id=\"fits\">Fitted parameters</h2>\n"
          "<p>For each family, the parameters that minimise <code>max_abs</code> (the largest "
          "absolute error over the lobe) at each n, against the published ones: the "
          "paper's k = 0.5, Unreal Engine 4's mobile a = 0.775, Lyon's a = n / 4 at m = 4 "
          "(the fit is Guardado and Beaudoin's minimax a), and s = 1 (the model used with n "
          "as it is). One parameter: the search brackets the minimum by walking downhill "
          "from the published value, then narrows it by golden section search; several: "
          "NLopt's Subplex.</p>\n",
          to);
    glint_table t;
    if (glint_report_fits_table(&t, &r->d, GLINT_TABLE_HTML) == 0)
        glint_table_print(&t, GLINT_TABLE_HTML, to);
    else
        out.error = ENOMEM;
    glint_table_free(&t);

    fputs("<h2 id=\"renders\">Rendered</h2>\n"
          "<p>The teapot and the chart (a sphere per exponent) under every model, phong "
          "first; under each render its error map against phong, |model - phong| in 8-bit "
          "sRGB on one colour scale per sheet. The tables give, over the object's pixels: "
          "PSNR and SSIM against phong, the largest difference and the share of pixels off "
          "by more than 1/255, and the area where the specular term is visible (above 1/255) "
          "relative to phong's: the paper's bloom zone, measured.</p>\n",
          to);
    for (int s = 0, i = 0; s < 2; s++)
        for (int k = 0; k < 3 && i < r->render_count; k++, i++) {
            fprintf(to, "<figure id=\"compare-%s-n%g\">\n<a href=\"compare-%s-n%g.png\">"
                        "<img src=\"compare-%s-n%g.png\" alt=\"%s at n = %g under every model\">"
                        "</a>\n<figcaption><b>%s, n = %g.</b> <span class=\"files\">"
                        "<a href=\"compare-%s-n%g.csv\">CSV</a></span></figcaption>\n</figure>\n",
                    render_scenes[s], render_n[k], render_scenes[s], render_n[k], render_scenes[s],
                    render_n[k], render_scenes[s], render_n[k], render_scenes[s], render_n[k],
                    render_scenes[s], render_n[k]);
            glint_table_print(&r->renders[i], GLINT_TABLE_HTML, to);
        }

    html_hardware(to, r);

    fputs("<h2 id=\"files\">Files</h2>\n<ul>\n", to);
    const char *tables[] = {"metrics.csv", "metrics.md", "fits.csv", "fits.md"};
    for (size_t i = 0; i < 4; i++)
        fprintf(to, "<li><a href=\"%s\">%s</a></li>\n", tables[i], tables[i]);
    for (size_t k = 0; k < PAGE_FIGURE_COUNT; k++)
        fprintf(to, "<li><a href=\"fig-%s.png\">fig-%s.png</a>, "
                    "<a href=\"fig-%s.svg\">fig-%s.svg</a></li>\n",
                page_figures[k].figure, page_figures[k].figure, page_figures[k].figure,
                page_figures[k].figure);
    if (cli_explorer_file_count)
        fputs("<li><a href=\"explorer/index.html\">explorer/</a>: the explorer</li>\n", to);
    fputs("</ul>\n<p>Reproduce any part: <code>glint error</code>, <code>glint fit -f "
          "FAMILY</code>, <code>glint plot FIGURE</code>; this page: <code>glint report</code>."
          "</p>\n</body>\n</html>\n",
          to);
    if (glint_atomic_commit(&out, &err) != GLINT_OK)
        return report_fail(r, err.message);
    return 0;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    report r = {.cmd = cmd};
    const char *target = "glint-report";
    int status;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_MAX_TRIANGLES: {
            glint_render_desc limit = {0};
            if (cli_parse_max_triangles(cmd, &m, &limit))
                return CLI_EXIT_USAGE;
            r.max_triangles = limit.max_triangles;
            break;
        }
        case OPT_OUTPUT:
            if (!*m.value)
                return cli_usage_error(cmd, "%s: the folder name is empty", m.name);
            target = m.value;
            break;
        }
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    r.progress = isatty(STDERR_FILENO);
    r.steps = 2 + 1 + 4 + 2 * (int)PAGE_FIGURE_COUNT + RENDER_CASES + 2;
    /* Every file goes into a temporary folder beside the target, which
     * takes the target's place only once the report is complete. */
    glint_report_folder folder;
    glint_error err;
    const glint_folder_kind *explorer = cli_explorer_file_count ? &cli_explorer_kind : NULL;
    if (glint_report_folder_begin(&folder, target, explorer, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    r.dir = folder.temporary;
    r.target = target;
    if (glint_report_compute(&r.d, models->list, models->count, on_step, &r, &err) != GLINT_OK)
        status = cli_fail(cmd, "%s", err.message);
    if (!status) {
        /* the integer forms at the exponents of their figure */
        progress(&r, "the integer forms");
        uint32_t n[256];
        size_t count = glint_figure_fixed_exponents(1, 1000, n, sizeof n / sizeof n[0]);
        if (glint_report_fixed_compute(&r.fixed, n, count, &err) != GLINT_OK)
            status = cli_fail(cmd, "%s", err.message);
    }
    if (!status)
        status = write_table(&r, "metrics.csv", fill_metrics, GLINT_TABLE_CSV);
    if (!status)
        status = write_table(&r, "metrics.md", fill_metrics, GLINT_TABLE_MARKDOWN);
    if (!status)
        status = write_table(&r, "fits.csv", fill_fits, GLINT_TABLE_CSV);
    if (!status)
        status = write_table(&r, "fits.md", fill_fits, GLINT_TABLE_MARKDOWN);
    if (!status)
        status = write_figures(&r);
    if (!status)
        status = write_renders(&r);
    if (!status)
        status = write_explorer(&r);
    if (!status)
        status = write_index(&r);
    if (!status && glint_report_folder_commit(&folder, &err) != GLINT_OK)
        status = cli_fail(cmd, "%s", err.message);
    if (status)
        glint_report_folder_abort(&folder);
    else
        printf("%s/index.html\n", target);
    for (int i = 0; i < r.render_count; i++)
        glint_table_free(&r.renders[i]);
    glint_report_free(&r.d);
    glint_report_fixed_free(&r.fixed);
    return status;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_models models = {0};
    int status = run_with(cmd, argc, argv, &models);
    cli_models_free(&models);
    return status;
}

const cli_command cli_cmd_report = {
    .name = "report",
    .summary = "every figure, table and fit, with an index.html that shows them",
    .synopsis = "[-o DIR] [-m MODEL]... [--param NAME=V]... [--models FILE]",
    .description =
        "Writes into DIR (default glint-report): every figure of 'glint plot --list'\n"
        "as PNG and SVG (fig-NAME.png, fig-NAME.svg); the metrics of every model at\n"
        "n = 1 2 5 10 20 50 100 200 500 1000 (metrics.csv, metrics.md); the fitted\n"
        "parameter of each family for max_abs (fits.csv, fits.md); and index.html,\n"
        "which shows them in order, the paper's figures first, with a statement of\n"
        "where the paper's modification is better and where worse than Schlick's\n"
        "function. Each -m model joins every figure, table and render, is fitted if\n"
        "it has parameters, and is set against the modification and Schlick's\n"
        "function metric by metric. The page has no scripts and fetches nothing: it opens from the\n"
        "file system. Beside it, in DIR/explorer, the page of 'glint explore', which\n"
        "index.html links to. The report is written into a hidden folder beside DIR\n"
        "(.DIR.PID-XXXXXXXX.tmp) that takes DIR's place only when it is complete: a\n"
        "run that fails leaves DIR as it was. Progress goes to stderr when it is a\n"
        "terminal; the page's path goes to stdout.",
    .options = options,
    .run = run,
};
