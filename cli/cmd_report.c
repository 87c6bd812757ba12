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
#include "cli.h"
#include "render_cli.h"
#include "glint/analysis.h"
#include "glint/version.h"



static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "DIR",
     "the folder to write (created if missing; files in it are replaced);\n"
     "default: glint-report"},
    {0},
};

/* The families fitted in the report, each for max_abs at the default n. */
static const char *const fit_families[] = {"schlick-mod-k", "sg-a", "scaled:schlick",
                                           "scaled:schlick-mod", "scaled:sg", "scaled:schlick2"};
#define FIT_FAMILY_COUNT (sizeof fit_families / sizeof fit_families[0])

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
};
#define PAGE_FIGURE_COUNT (sizeof page_figures / sizeof page_figures[0])
#define PAPER_FIGURES 4

typedef struct report {
    const cli_command *cmd;
    const char *dir;
    int step, steps;
    int progress; /* stderr is a terminal */
    /* the default exponents, the approximations, their metrics, the reference's */
    const double *n;
    size_t n_count;
    cli_models models;
    glint_metrics *metrics; /* models.count * n_count */
    glint_metrics *reference; /* n_count */
    glint_family families[FIT_FAMILY_COUNT];
    glint_fit_result *fits; /* FIT_FAMILY_COUNT * n_count */
    cli_table renders[6];   /* the compare tables, in render_cases order */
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

static char *join(const char *dir, const char *name)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *p = malloc(len);
    if (p)
        snprintf(p, len, "%s/%s", dir, name);
    return p;
}

/* mkdir -p: each missing folder of path in turn. */
static int make_folder(const cli_command *cmd, const char *path)
{
    char *p = malloc(strlen(path) + 1);
    if (!p)
        return cli_fail(cmd, "out of memory");
    strcpy(p, path);
    for (char *s = p + 1;; s++) {
        char c = *s;
        if (c != '/' && c != '\0')
            continue;
        *s = '\0';
        struct stat st;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) {
            int e = errno;
            free(p);
            return cli_fail(cmd, "cannot create folder '%s': %s", path, strerror(e));
        }
        if (stat(p, &st) != 0 || !S_ISDIR(st.st_mode)) {
            int status = cli_fail(cmd, "'%s' exists and is not a folder", p);
            free(p);
            return status;
        }
        *s = c;
        if (c == '\0')
            break;
    }
    free(p);
    return 0;
}

/* ---- the numbers ---- */

static int compute(report *r)
{
    r->n_count = glint_default_exponents(&r->n);
    cli_models_approximations(&r->models);
    size_t rows = r->models.count * r->n_count;
    r->metrics = malloc(rows * sizeof *r->metrics);
    r->reference = malloc(r->n_count * sizeof *r->reference);
    r->fits = malloc(FIT_FAMILY_COUNT * r->n_count * sizeof *r->fits);
    if (!r->metrics || !r->reference || !r->fits)
        return cli_fail(r->cmd, "out of memory");
    glint_error err;
    glint_model_id ref_id = GLINT_MODEL_REFERENCE;
    glint_sweep_desc desc = {.models = r->models.ids, .model_count = r->models.count,
                             .n = r->n, .n_count = r->n_count};
    glint_sweep_desc ref = {.models = &ref_id, .model_count = 1, .n = r->n, .n_count = r->n_count};
    progress(r, "metrics of every model at the default exponents");
    if (glint_sweep(&desc, r->metrics, &err) != GLINT_OK ||
        glint_sweep(&ref, r->reference, &err) != GLINT_OK)
        return cli_fail(r->cmd, "%s", err.message);
    progress(r, "fitting the families' parameters");
    for (size_t f = 0; f < FIT_FAMILY_COUNT; f++) {
        if (glint_family_parse(fit_families[f], &r->families[f], &err) != GLINT_OK)
            return cli_fail(r->cmd, "%s", err.message);
        for (size_t j = 0; j < r->n_count; j++)
            if (glint_fit(&r->families[f], r->n[j], GLINT_METRIC_MAX_ABS,
                          &r->fits[f * r->n_count + j], &err) != GLINT_OK)
                return cli_fail(r->cmd, "%s", err.message);
    }
    return 0;
}

static const glint_metrics *metrics_of(const report *r, glint_model_id id, size_t j)
{
    for (size_t i = 0; i < r->models.count; i++)
        if (r->models.ids[i] == id)
            return &r->metrics[i * r->n_count + j];
    return NULL;
}

static size_t n_index(const report *r, double n)
{
    for (size_t j = 0; j < r->n_count; j++)
        if (r->n[j] == n)
            return j;
    return 0;
}

/* ---- tables as files ---- */

typedef int (*fill_fn)(const report *r, cli_table *t, cli_format format);

static int fill_metrics(const report *r, cli_table *t, cli_format format)
{
    return cli_metrics_table(t, r->models.ids, r->models.count, r->n, r->n_count, r->metrics,
                             format);
}

static int fill_fits(const report *r, cli_table *t, cli_format format)
{
    /* One table of every family: the rows of each family's table in turn. */
    cli_table part;
    int bad = 0;
    for (size_t f = 0; f < FIT_FAMILY_COUNT; f++) {
        bad |= cli_fit_table(&part, &r->families[f], GLINT_METRIC_MAX_ABS, r->n,
                             &r->fits[f * r->n_count], r->n_count, format);
        if (f == 0)
            cli_table_init(t, part.columns, part.ncols);
        for (size_t i = 0; i < part.ncells && !bad; i++)
            bad |= cli_table_cell(t, "%s", part.cells[i]);
        cli_table_free(&part);
    }
    return bad;
}

/* Writes the table in `format` to DIR/name, atomically. */
static int write_table(report *r, const char *name, fill_fn fill, cli_format format)
{
    progress(r, name);
    char *path = join(r->dir, name);
    if (!path)
        return cli_fail(r->cmd, "out of memory");
    cli_table t;
    int status = 0;
    if (fill(r, &t, format)) {
        status = cli_fail(r->cmd, "out of memory");
    } else {
        glint_atomic_file out;
        glint_error err;
        if (glint_atomic_open(&out, path, &err) != GLINT_OK) {
            status = cli_fail(r->cmd, "%s", err.message);
        } else {
            cli_table_print(&t, format, out.file);
            if (glint_atomic_commit(&out, &err) != GLINT_OK)
                status = cli_fail(r->cmd, "%s", err.message);
        }
    }
    cli_table_free(&t);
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
            glint_figure_request req = {0};
            glint_error err;
            glint_result res = glint_figure_check(fig, &req, &err);
            if (res == GLINT_OK)
                res = fig->build(fig, &req, path, &err);
            free(path);
            if (res != GLINT_OK)
                return cli_fail(r->cmd, "%s", err.message);
        }
    }
    return 0;
}

/* ---- renders ---- */

static int write_renders(report *r)
{
    cli_models models = {.count = 0};
    for (int id = 0; id < GLINT_MODEL_COUNT; id++)
        cli_models_add(r->cmd, &models, "", glint_model_get((glint_model_id)id)->name);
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
                                   .ssaa = 2};
            if (s) { /* straight on, narrow: no perspective stretch at the ends of the row */
                d.camera_set = 1;
                d.azimuth_deg = 0;
                d.elevation_deg = 8;
                d.distance = 2.4;
                d.fov_deg = 20;
            }
            cli_table *t = &r->renders[r->render_count];
            glint_image_diff diffs[GLINT_MODEL_COUNT];
            int status = cli_compare(r->cmd, d, render_scenes[s], &models, path, CLI_FORMAT_HTML,
                                     t, diffs);
            cli_table csv_table;
            if (!status && cli_compare_table(&models, diffs, CLI_FORMAT_CSV, &csv_table)) {
                cli_table_free(&csv_table);
                status = cli_fail(r->cmd, "out of memory");
            } else if (!status) {
                glint_atomic_file out;
                glint_error err;
                if (glint_atomic_open(&out, csv_path, &err) != GLINT_OK) {
                    status = cli_fail(r->cmd, "%s", err.message);
                } else {
                    cli_table_print(&csv_table, CLI_FORMAT_CSV, out.file);
                    if (glint_atomic_commit(&out, &err) != GLINT_OK)
                        status = cli_fail(r->cmd, "%s", err.message);
                }
                cli_table_free(&csv_table);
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
    cli_html_text(caption, to);
    fprintf(to, "\" width=\"1200\" height=\"800\"></a>\n<figcaption><b>Figure %d", number);
    if (paper_label)
        fprintf(to, " (%s)", paper_label);
    fprintf(to, ".</b> ");
    cli_html_text(caption, to);
    fprintf(to, " <span class=\"files\"><a href=\"fig-%s.svg\">SVG</a></span></figcaption>\n"
                "</figure>\n",
            name);
}

static void epi_caption(const report *r, char *buf, size_t size)
{
    size_t j10 = n_index(r, 10), j100 = n_index(r, 100), j1000 = n_index(r, 1000);
    const glint_metrics *s10 = metrics_of(r, GLINT_MODEL_SCHLICK, j10),
                        *s100 = metrics_of(r, GLINT_MODEL_SCHLICK, j100),
                        *s1000 = metrics_of(r, GLINT_MODEL_SCHLICK, j1000),
                        *m10 = metrics_of(r, GLINT_MODEL_SCHLICK_MOD, j10),
                        *m100 = metrics_of(r, GLINT_MODEL_SCHLICK_MOD, j100),
                        *m1000 = metrics_of(r, GLINT_MODEL_SCHLICK_MOD, j1000);
    snprintf(buf, size,
             "The largest relative error on the epicenter (where cos^n >= 0.6) against n: "
             "Schlick's function is off by %.1f %%, %.1f %% and %.1f %% at n = 10, 100 and "
             "1000 (tending to 1 / (0.6 (1 - ln 0.6)) - 1 = %.2f %%), the paper's modification "
             "by %.1f %%, %.1f %% and %.1f %%.",
             100 * s10->epi_max_rel, 100 * s100->epi_max_rel, 100 * s1000->epi_max_rel,
             100 * (1.0 / (0.6 * (1.0 - log(0.6))) - 1.0),
             100 * m10->epi_max_rel, 100 * m100->epi_max_rel, 100 * m1000->epi_max_rel);
}

/* How far a metric is from right: errors as they are, the energy as its
 * distance from 1, the angles as their distance from cos^n's own. */
static double badness(const report *r, const glint_metrics *m, glint_metric k, size_t j)
{
    double v = glint_metrics_value(m, k);
    if (k == GLINT_METRIC_ENERGY_RATIO)
        return fabs(log(v));
    if (k == GLINT_METRIC_HALF_WIDTH_DEG || k == GLINT_METRIC_EXTENT_DEG)
        return fabs(v - glint_metrics_value(&r->reference[j], k));
    return v;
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
    for (size_t j = 0; j < r->n_count; j++)
        count += which[j] == want;
    if (count == (int)r->n_count) {
        fputs("at every n in the table", to);
        return;
    }
    fputs("at n = ", to);
    int first = 1;
    for (size_t j = 0; j < r->n_count; j++)
        if (which[j] == want) {
            fprintf(to, "%s%g", first ? "" : ", ", r->n[j]);
            first = 0;
        }
}

static void html_verdict(FILE *to, const report *r)
{
    size_t j100 = n_index(r, 100);
    fputs("<p>The paper's modification against Schlick's function, metric by metric, as "
          "measured at the exponents of the table (an angle is better when it is closer to "
          "cos^n's own, the energy when it is closer to 1):</p>\n<ul class=\"verdict\">\n",
          to);
    int always_better[GLINT_METRIC_COUNT], always_worse[GLINT_METRIC_COUNT];
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric metric = (glint_metric)k;
        int which[64] = {0}; /* 1 better, -1 worse, 0 equal */
        int better = 0, worse = 0;
        for (size_t j = 0; j < r->n_count && j < 64; j++) {
            double s = badness(r, metrics_of(r, GLINT_MODEL_SCHLICK, j), metric, j);
            double m = badness(r, metrics_of(r, GLINT_MODEL_SCHLICK_MOD, j), metric, j);
            /* A difference within the metrics' own accuracy is no difference. */
            double tol = 1e-6 * fmax(fabs(s), fabs(m)) + 1e-12;
            which[j] = m < s - tol ? 1 : m > s + tol ? -1 : 0;
            better += which[j] == 1;
            worse += which[j] == -1;
        }
        char sv[32], mv[32];
        format_metric(metric, glint_metrics_value(metrics_of(r, GLINT_MODEL_SCHLICK, j100), metric),
                      sv, sizeof sv);
        format_metric(metric,
                      glint_metrics_value(metrics_of(r, GLINT_MODEL_SCHLICK_MOD, j100), metric), mv,
                      sizeof mv);
        fprintf(to, "<li><code>%s</code>, ", glint_metric_name(metric));
        cli_html_text(glint_metric_help(metric), to);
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
        else if (better + worse < (int)r->n_count) {
            fputs("; the same ", to);
            n_list(to, r, which, 0);
        }
        fprintf(to, ". At n = 100: %s against Schlick's %s", mv, sv);
        if (metric == GLINT_METRIC_HALF_WIDTH_DEG || metric == GLINT_METRIC_EXTENT_DEG) {
            char rv[32];
            format_metric(metric, glint_metrics_value(&r->reference[j100], metric), rv, sizeof rv);
            fprintf(to, " (cos^n: %s)", rv);
        }
        fputs(".</li>\n", to);
        always_better[k] = better == (int)r->n_count;
        always_worse[k] = worse == (int)r->n_count;
    }
    fputs("</ul>\n<p class=\"summary\">In short, at every exponent of the table the "
          "modification is better on", to);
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
    fputs("; on the other metrics it depends on n, as listed. Near the centre it falls like cos^(2n), not cos^n: its slope in c at c = 1 is "
          "2n where cos^n's is n, which is why its epicenter comes out narrower than the "
          "reference's.</p>\n", to);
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
        return cli_fail(r->cmd, "%s", err.message);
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

    fputs("<p>Models:</p>\n<ul>\n", to);
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        fprintf(to, "<li><code>%s</code>: <code>", m->name);
        cli_html_text(m->formula, to);
        fputs("</code>; ", to);
        cli_html_text(m->origin, to);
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
            cli_table t;
            if (fill_metrics(r, &t, CLI_FORMAT_HTML) == 0)
                cli_table_print(&t, CLI_FORMAT_HTML, to);
            else
                out.error = ENOMEM;
            cli_table_free(&t);
            fputs("<p>The reference's own angles, for comparison: ", to);
            for (size_t j = 0; j < r->n_count; j++)
                fprintf(to, "%sn = %g: half width %.2f&deg;, extent %.2f&deg;", j ? "; " : "",
                        r->n[j], r->reference[j].half_width_deg, r->reference[j].extent_deg);
            fputs(".</p>\n", to);
            html_verdict(to, r);
        }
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
          "<p>For each family, the parameter that minimises <code>max_abs</code> (the largest "
          "absolute error over the lobe) at each n, against the published one: the "
          "paper's k = 0.5, Unreal Engine 4's mobile a = 0.775, and s = 1 (the model used "
          "with n as it is). The search brackets the minimum by walking downhill from the "
          "published value, then narrows it by golden section search.</p>\n",
          to);
    cli_table t;
    if (fill_fits(r, &t, CLI_FORMAT_HTML) == 0)
        cli_table_print(&t, CLI_FORMAT_HTML, to);
    else
        out.error = ENOMEM;
    cli_table_free(&t);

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
            cli_table_print(&r->renders[i], CLI_FORMAT_HTML, to);
        }

    fputs("<h2 id=\"files\">Files</h2>\n<ul>\n", to);
    const char *tables[] = {"metrics.csv", "metrics.md", "fits.csv", "fits.md"};
    for (size_t i = 0; i < 4; i++)
        fprintf(to, "<li><a href=\"%s\">%s</a></li>\n", tables[i], tables[i]);
    for (size_t k = 0; k < PAGE_FIGURE_COUNT; k++)
        fprintf(to, "<li><a href=\"fig-%s.png\">fig-%s.png</a>, "
                    "<a href=\"fig-%s.svg\">fig-%s.svg</a></li>\n",
                page_figures[k].figure, page_figures[k].figure, page_figures[k].figure,
                page_figures[k].figure);
    fputs("</ul>\n<p>Reproduce any part: <code>glint error</code>, <code>glint fit -f "
          "FAMILY</code>, <code>glint plot FIGURE</code>; this page: <code>glint report</code>."
          "</p>\n</body>\n</html>\n",
          to);
    if (glint_atomic_commit(&out, &err) != GLINT_OK)
        return cli_fail(r->cmd, "%s", err.message);
    return 0;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    report r = {.cmd = cmd, .dir = "glint-report"};
    cli_parser_init(&p, cmd, argc, argv);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_OUTPUT:
            if (!*m.value)
                return cli_usage_error(cmd, "%s: the folder name is empty", m.name);
            r.dir = m.value;
            break;
        }
    }
    r.progress = isatty(STDERR_FILENO);
    r.steps = 2 + 4 + 2 * (int)PAGE_FIGURE_COUNT + RENDER_CASES + 1;
    int status = make_folder(cmd, r.dir);
    if (!status)
        status = compute(&r);
    if (!status)
        status = write_table(&r, "metrics.csv", fill_metrics, CLI_FORMAT_CSV);
    if (!status)
        status = write_table(&r, "metrics.md", fill_metrics, CLI_FORMAT_MARKDOWN);
    if (!status)
        status = write_table(&r, "fits.csv", fill_fits, CLI_FORMAT_CSV);
    if (!status)
        status = write_table(&r, "fits.md", fill_fits, CLI_FORMAT_MARKDOWN);
    if (!status)
        status = write_figures(&r);
    if (!status)
        status = write_renders(&r);
    if (!status)
        status = write_index(&r);
    if (!status)
        printf("%s/index.html\n", r.dir);
    for (int i = 0; i < r.render_count; i++)
        cli_table_free(&r.renders[i]);
    free(r.metrics);
    free(r.reference);
    free(r.fits);
    return status;
}

const cli_command cli_cmd_report = {
    .name = "report",
    .summary = "every figure, table and fit, with an index.html that shows them",
    .synopsis = "[-o DIR]",
    .description =
        "Writes into DIR (default glint-report): every figure of 'glint plot --list'\n"
        "as PNG and SVG (fig-NAME.png, fig-NAME.svg); the metrics of every model at\n"
        "n = 1 2 5 10 20 50 100 200 500 1000 (metrics.csv, metrics.md); the fitted\n"
        "parameter of each family for max_abs (fits.csv, fits.md); and index.html,\n"
        "which shows them in order, the paper's figures first, with a statement of\n"
        "where the paper's modification is better and where worse than Schlick's\n"
        "function. The page has no scripts and fetches nothing: it opens from the\n"
        "file system. Each file is written atomically. Progress goes to stderr when\n"
        "it is a terminal; the page's path goes to stdout.",
    .options = options,
    .run = run,
};
