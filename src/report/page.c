/* The page of glint report, index.html: the paper's figures, the measured
 * comparison with its verdicts, the fits, the renders and the integer
 * forms, every sentence with a number written from the numbers given. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../io/atomic.h"
#include "../plot/figures.h"
#include "glint/version.h"
#include "page.h"

/* The gate counts of the integer forms (Yosys's cells for each form): a
 * table in "In hardware". */
#include "../shader/fixed_gates.h"

/* One sentence per figure, in the page's order; the paper's four first. */
static const struct {
    const char *figure;
    const char *caption;
} page_figures[GLINT_REPORT_FIGURES] = {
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

/* The figures outside the table above, numbered after its first seven:
 * FLIP against n in "Rendered", then fixed-error in "In hardware", then
 * the GPU's. */
enum {
    FLIP_FIGURE = GLINT_REPORT_FIGURES,
    FIXED_FIGURE = GLINT_REPORT_FIGURES + 1,
    GPU_FIGURE = GLINT_REPORT_FIGURES + 2
};

const char *glint_report_figure(size_t k)
{
    return k < GLINT_REPORT_FIGURES ? page_figures[k].figure : NULL;
}

glint_report_render glint_report_render_at(size_t i)
{
    static const char *const scenes[] = {"teapot", "chart"};
    static const double n[] = {10, 50, 500};
    return (glint_report_render){scenes[i / 3 % 2], n[i % 3]};
}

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

static void epi_caption(const glint_report_page *p, char *buf, size_t size)
{
    const glint_report *d = p->report;
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *mod = glint_model_find("schlick-mod");
    const double at[3] = {10, 100, 1000};
    double s[3] = {0}, m[3] = {0};
    for (int k = 0; k < 3; k++) {
        size_t j = glint_report_n_index(d, at[k]);
        const glint_metrics *sk = glint_report_metrics_of(d, schlick, j),
                            *mk = glint_report_metrics_of(d, mod, j);
        s[k] = sk ? sk->epi_max_rel : NAN;
        m[k] = mk ? mk->epi_max_rel : NAN;
    }
    snprintf(buf, size,
             "The largest relative error on the epicenter (where cos^n >= 0.6) against n: "
             "Schlick's function is off by %.1f %%, %.1f %% and %.1f %% at n = 10, 100 and "
             "1000 (tending to 1 / (0.6 (1 - ln 0.6)) - 1 = %.2f %%), the paper's modification "
             "by %.1f %%, %.1f %% and %.1f %%.",
             100 * s[0], 100 * s[1], 100 * s[2], 100 * (1.0 / (0.6 * (1.0 - log(0.6))) - 1.0),
             100 * m[0], 100 * m[1], 100 * m[2]);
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
static void n_list(FILE *to, const glint_report_page *p, const int *which, int want)
{
    int count = 0;
    for (size_t j = 0; j < p->report->n_count; j++)
        count += which[j] == want;
    if (count == (int)p->report->n_count) {
        fputs("at every n in the table", to);
        return;
    }
    fputs("at n = ", to);
    int first = 1;
    for (size_t j = 0; j < p->report->n_count; j++)
        if (which[j] == want) {
            fprintf(to, "%s%g", first ? "" : ", ", p->report->n[j]);
            first = 0;
        }
}

/* Model a against model b, metric by metric at every n of the table; the
 * summary says on which metrics a is better (worse) at every n. `who` and
 * `whom` name them in the text ("the paper's modification", "Schlick's
 * function"), `whose` is b's possessive for the values at n = 100. */
static void html_verdict(FILE *to, const glint_report_page *p, const glint_model *a,
                         const glint_model *b, const char *who, const char *whom,
                         const char *whose)
{
    const glint_report *d = p->report;
    size_t j100 = glint_report_n_index(d, 100);
    fputs("<p>", to);
    glint_html_text(who, to);
    fputs(" against ", to);
    glint_html_text(whom, to);
    fputs(", metric by metric, as measured at the exponents of the table (an angle is better "
          "when it is closer to cos^n's own, the energy when it is closer to 1):</p>\n"
          "<ul class=\"verdict\">\n",
          to);
    glint_verdict v;
    if (glint_report_verdict(p->report, a, b, &v, NULL) != GLINT_OK)
        return;
    int always_better[GLINT_METRIC_COUNT], always_worse[GLINT_METRIC_COUNT];
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric metric = (glint_metric)k;
        const int *which = v.metric[k].which; /* 1 better, -1 worse, 0 equal */
        int better = (int)v.metric[k].better, worse = (int)v.metric[k].worse;
        char bv[32], av[32];
        format_metric(metric, glint_metrics_value(glint_report_metrics_of(d, b, j100), metric), bv,
                      sizeof bv);
        format_metric(metric, glint_metrics_value(glint_report_metrics_of(d, a, j100), metric), av,
                      sizeof av);
        fprintf(to, "<li><code>%s</code>, ", glint_metric_name(metric));
        glint_html_text(glint_metric_help(metric), to);
        fputs(": ", to);
        if (better) {
            fputs("<span class=\"better\">better</span> ", to);
            n_list(to, p, which, 1);
        }
        if (better && worse)
            fputs("; ", to);
        if (worse) {
            fputs("<span class=\"worse\">worse</span> ", to);
            n_list(to, p, which, -1);
        }
        if (!better && !worse)
            fputs("the same at every n in the table", to);
        else if (better + worse < (int)p->report->n_count) {
            fputs("; the same ", to);
            n_list(to, p, which, 0);
        }
        fprintf(to, ". At n = 100: %s against ", av);
        glint_html_text(whose, to);
        fprintf(to, " %s", bv);
        if (metric == GLINT_METRIC_HALF_WIDTH_DEG || metric == GLINT_METRIC_EXTENT_DEG) {
            char rv[32];
            format_metric(metric, glint_metrics_value(&d->reference[j100], metric), rv, sizeof rv);
            fprintf(to, " (cos^n: %s)", rv);
        }
        fputs(".</li>\n", to);
        always_better[k] = better == (int)p->report->n_count;
        always_worse[k] = worse == (int)p->report->n_count;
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

/* ---- FLIP against n: what the renders look like ---- */

/* 1 when the figure's values are there. */
static int has_flip(const glint_report_page *p)
{
    return p->flip && p->flip->mean;
}

/* -1 where a's FLIP mean on scene s at n[j] is lower than b's (a looks
 * closer to the reference), 1 where it is higher, 0 where equal. */
static int flip_order(const glint_report_flip *x, size_t s, size_t j, const glint_model *a,
                      const glint_model *b, double *av, double *bv)
{
    *av = *glint_report_flip_mean(x, s, j, a);
    *bv = *glint_report_flip_mean(x, s, j, b);
    return *av < *bv ? -1 : *av > *bv ? 1 : 0;
}

/* The exponents where flip_order is `want`, as runs of the figure's
 * exponents: "5..1000", "2, 5", "2". */
static void flip_runs(FILE *to, const glint_report_flip *x, size_t s, const glint_model *a,
                     const glint_model *b, int want)
{
    int in[GLINT_REPORT_FLIP_N];
    double av, bv;
    for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++)
        in[j] = flip_order(x, s, j, a, b, &av, &bv) == want;
    int first = 1;
    for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++) {
        if (!in[j])
            continue;
        size_t end = j;
        while (end + 1 < GLINT_REPORT_FLIP_N && in[end + 1])
            end++;
        fprintf(to, "%s%g", first ? "" : ", ", x->n[j]);
        if (end > j)
            fprintf(to, "%s%g", end > j + 1 ? ".." : ", ", x->n[end]);
        first = 0;
        j = end;
    }
}

/* "at n = 5 (0.04373 against 0.06012), 10 (...)": where flip_order is
 * `want`, each with the two values. */
static void flip_values(FILE *to, const glint_report_flip *x, size_t s, const glint_model *a,
                        const glint_model *b, int want)
{
    int first = 1;
    for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++) {
        double av, bv;
        if (flip_order(x, s, j, a, b, &av, &bv) != want)
            continue;
        fprintf(to, "%s%g (%.5f against %.5f)", first ? "at n = " : ", ", x->n[j], av, bv);
        first = 0;
    }
}

/* The verdict on the paper's claim as a viewer sees it: scene by scene,
 * where the modification's render is closer to phong's than Schlick's by
 * FLIP's mean, and where not, from the figure's numbers (flip-n.csv). */
static void html_flip_verdict(FILE *to, const glint_report_page *p)
{
    const glint_report_flip *x = p->flip;
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *mod = glint_model_find("schlick-mod");
    if (!glint_report_flip_mean(x, 0, 0, mod) || !glint_report_flip_mean(x, 0, 0, schlick))
        return;
    fprintf(to, "<p id=\"flip-verdict\">The paper's claim as a viewer sees it: LDR-FLIP's mean "
                "of each render against phong's (Figure %d, <a href=\"flip-n.csv\">flip-n.csv</a>; "
                "lower looks closer to phong), the paper's modification against Schlick's "
                "function, scene by scene:</p>\n<ul class=\"verdict\">\n",
            FLIP_FIGURE);
    static const struct {
        int order;
        const char *span;
    } kinds[] = {{-1, "<span class=\"better\">closer</span>"},
                 {1, "<span class=\"worse\">not closer</span>"},
                 {0, "the same"}};
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES; s++) {
        fprintf(to, "<li id=\"flip-verdict-%s\">%s%s: ", x->scene[s], x->scene[s],
                x->uses_n[s] ? "" : " (each sphere at its own n, FLIP over its pixels)");
        int any = 0;
        for (size_t k = 0; k < 3; k++) {
            double av, bv;
            int count = 0;
            for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++)
                count += flip_order(x, s, j, mod, schlick, &av, &bv) == kinds[k].order;
            if (!count)
                continue;
            fprintf(to, "%s%s ", any++ ? "; " : "", kinds[k].span);
            flip_values(to, x, s, mod, schlick, kinds[k].order);
        }
        fputs(".</li>\n", to);
    }
    fputs("</ul>\n<p class=\"summary\">In short, by FLIP the modification looks closer to "
          "phong than Schlick's function",
          to);
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES; s++) {
        fputs(s ? "; " : " ", to);
        double av, bv;
        const char *where = x->uses_n[s] ? "" : "'s spheres";
        int count[3] = {0, 0, 0}; /* closer, not, the same */
        for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++) {
            int o = flip_order(x, s, j, mod, schlick, &av, &bv);
            count[o < 0 ? 0 : o > 0 ? 1 : 2]++;
        }
        if (count[0] == GLINT_REPORT_FLIP_N) {
            fprintf(to, "at every n on the %s%s", x->scene[s], where);
            continue;
        }
        if (count[0]) {
            fputs("at n = ", to);
            flip_runs(to, x, s, mod, schlick, -1);
            fprintf(to, " on the %s%s", x->scene[s], where);
        } else {
            fprintf(to, "at no n on the %s%s", x->scene[s], where);
        }
        if (count[1]) {
            fputs(", not at n = ", to);
            flip_runs(to, x, s, mod, schlick, 1);
        }
        if (count[2]) {
            fputs(", the same at n = ", to);
            flip_runs(to, x, s, mod, schlick, 0);
        }
    }
    fputs(".</p>\n", to);
}

/* The caption of FLIP against n, from its numbers. */
static void flip_caption(const glint_report_page *p, char *buf, size_t size)
{
    const glint_report_flip *x = p->flip;
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *mod = glint_model_find("schlick-mod");
    size_t j50 = 0;
    for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++)
        if (x->n[j] == 50)
            j50 = j;
    const double *s50 = glint_report_flip_mean(x, 0, j50, schlick);
    const double *m50 = glint_report_flip_mean(x, 0, j50, mod);
    int len = snprintf(buf, size,
                       "LDR-FLIP's mean of each model's render against phong's, over the whole "
                       "image as glint diff computes it on the two PNGs, against n (log axes), "
                       "each scene rendered as its sheets above (the same size, 2x2 samples a "
                       "pixel and camera), so that at the sheets' n (");
    for (size_t i = 0; i < GLINT_REPORT_RENDERS && len > 0 && (size_t)len < size; i++) {
        glint_report_render c = glint_report_render_at(i);
        if (strcmp(c.scene, x->scene[0]) == 0)
            len += snprintf(buf + len, size - (size_t)len, "%s%g", i ? ", " : "", c.n);
    }
    if (len > 0 && (size_t)len < size)
        len += snprintf(buf + len, size - (size_t)len, ") the values are the tables'.");
    for (size_t sc = 0; sc < GLINT_REPORT_FLIP_SCENES && len > 0 && (size_t)len < size; sc++)
        if (!x->uses_n[sc])
            len += snprintf(buf + len, size - (size_t)len,
                            " The %s's spheres each have their own n, whatever the render's: "
                            "its value at n is FLIP's mean over the pixels of the sphere of that "
                            "n, in one render of the whole %s (FLIP of the whole image is its "
                            "tables').",
                            x->scene[sc], x->scene[sc]);
    if (len > 0 && (size_t)len < size)
        len += snprintf(buf + len, size - (size_t)len,
                        " A render equal to phong's (FLIP 0, as Schlick's at n = 1, where its "
                        "formula is c) has no point on the log axis.");
    if (s50 && m50 && len > 0 && (size_t)len < size)
        snprintf(buf + len, size - (size_t)len,
                 " At n = %g on the %s: Schlick's function %.5f, the modification %.5f.",
                 x->n[j50], x->scene[0], *s50, *m50);
}

/* The verdict on the modification, then on each added model against the
 * modification and against Schlick's function. */
static void html_verdicts(FILE *to, const glint_report_page *p)
{
    const glint_model *schlick = glint_model_find("schlick");
    const glint_model *mod = glint_model_find("schlick-mod");
    html_verdict(to, p, mod, schlick, "the paper's modification", "Schlick's function",
                 "Schlick's");
    fputs(" Near the centre it falls like cos^(2n), not cos^n: its slope in c at c = 1 is 2n "
          "where cos^n's is n, which is why its epicenter comes out narrower than the "
          "reference's.</p>\n",
          to);
    if (has_flip(p))
        html_flip_verdict(to, p);
    for (size_t i = 0; i < p->report->added_count; i++) {
        const glint_model *m = p->report->added[i];
        if (m == mod || m == schlick || !glint_report_metrics_of(p->report, m, 0))
            continue;
        char who[160];
        snprintf(who, sizeof who, "%.120s", m->name);
        fprintf(to, "<h3>");
        glint_html_text(m->name, to);
        fputs("</h3>\n", to);
        html_verdict(to, p, m, mod, who, "the paper's modification", "the modification's");
        fputs("</p>\n", to);
        html_verdict(to, p, m, schlick, who, "Schlick's function", "Schlick's");
        fputs("</p>\n", to);
    }
}

/* ---- in hardware ---- */

/* The largest max LSB, over every n, of the rational forms that divide as
 * `divider` says (form i of them divides as i % 2). */
static double worst_lsb_of(const glint_report_fixed *f, glint_fixed_divider divider)
{
    double worst = 0;
    for (size_t i = (size_t)divider; i < GLINT_REPORT_FIXED_RATIONAL; i += 2)
        worst = fmax(worst, glint_report_fixed_worst_lsb(f, i));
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

static int html_hardware(FILE *to, const glint_report_page *p)
{
    const glint_report_fixed *f = p->fixed;
    const size_t lyon = GLINT_REPORT_FIXED_LYON, lut16 = GLINT_REPORT_FIXED_LUT256,
                 lut12 = GLINT_REPORT_FIXED_LUT256_12, smod = GLINT_REPORT_FIXED_SCHLICK_MOD;
    size_t j100 = f->table_n[1], j1000 = f->table_n[2];
    double divide = worst_lsb_of(f, GLINT_FIXED_DIVIDE);
    double newton = worst_lsb_of(f, GLINT_FIXED_NEWTON);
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
    html_figure(to, "fixed-error", FIXED_FIGURE, NULL, caption);
    fputs("<p>Max LSB and max_abs at three exponents:</p>\n", to);
    glint_table t;
    int status = 0;
    if (glint_report_fixed_table(&t, f, GLINT_TABLE_HTML) == 0)
        glint_table_print(&t, GLINT_TABLE_HTML, to);
    else
        status = -1;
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
        if (i < GLINT_REPORT_FIXED_RATIONAL &&
            v < glint_report_fixed_at(f, best_rational, j100)->metrics.max_abs)
            best_rational = i;
    }
    fprintf(to, "<li>Closest to cos^n at n = 100: %s, max_abs %.3g; of the rational forms "
                "%s, %.3g (schlick-mod: %.3g).</li>\n</ul>\n",
            f->label[best], glint_report_fixed_at(f, best, j100)->metrics.max_abs,
            f->label[best_rational], glint_report_fixed_at(f, best_rational, j100)->metrics.max_abs,
            glint_report_fixed_at(f, smod, j100)->metrics.max_abs);
    gates_table(to);
    return status;
}

/* ---- on a GPU ---- */

static void put_target(FILE *to, const glint_gpu_target *tg)
{
    fprintf(to, "%s (%s)", tg->name, tg->generation);
}

/* (a) per target, the models cheaper than pow within the bound */
static void gpu_cheaper(FILE *to, const glint_report_gpu *g)
{
    fprintf(to, "<p>Cheaper than phong (pow) by ACO's estimate and within max_abs %g of cos^n "
                "at n = %d, target by target:</p>\n<ul class=\"gpu-cheaper\">\n",
            GLINT_REPORT_GPU_BOUND, GLINT_REPORT_GPU_N);
    size_t found[1 + GLINT_REPORT_MAX_MODELS];
    for (size_t k = 0; k < glint_report_gpu_targets(g); k++) {
        fputs("<li>", to);
        put_target(to, glint_report_gpu_target(g, k));
        fprintf(to, ", where phong costs %.4g cycles: ",
                g->measured->reference[k].exported.throughput);
        size_t n = glint_report_gpu_cheaper_within(g, k, GLINT_REPORT_GPU_BOUND, found);
        for (size_t i = 0; i < n; i++) {
            fputs(i == 0 ? "" : ", ", to);
            glint_html_text(g->models[found[i]]->name, to);
            fprintf(to, " (%.4g)", glint_report_gpu_cost(g, found[i], k)->exported.throughput);
        }
        fputs(n ? ".</li>\n" : "none (pow is the cheapest within the bound).</li>\n", to);
    }
    fputs("</ul>\n", to);
}

/* "on 2 (polaris10, vega10)" or "on none": the targets where which[k]. */
static void put_targets(FILE *to, const glint_report_gpu *g, const int *which, size_t count)
{
    size_t n = 0;
    for (size_t k = 0; k < count; k++)
        n += which[k] != 0;
    if (n == 0) {
        fputs("on none", to);
        return;
    }
    fprintf(to, "on %zu (", n);
    for (size_t k = 0, any = 0; k < count; k++)
        if (which[k])
            fprintf(to, "%s%s", any++ ? ", " : "", glint_report_gpu_target(g, k)->name);
    fputc(')', to);
}

/* (b) the seed's modification against pow on each generation */
static void gpu_modification(FILE *to, const glint_report_gpu *g)
{
    const glint_model *mod = glint_model_find("schlick-mod");
    size_t i = 0;
    while (i < g->model_count && g->models[i] != mod)
        i++;
    if (i == g->model_count)
        return;
    enum { MAX_TARGETS = 64 };
    int cheaper[MAX_TARGETS] = {0}, saves[MAX_TARGETS] = {0};
    size_t targets = glint_report_gpu_targets(g);
    if (targets > MAX_TARGETS)
        targets = MAX_TARGETS;
    fputs("<p>Does the paper's modification, schlick-mod, still save anything over pow?</p>\n"
          "<ul class=\"gpu-modification\">\n",
          to);
    for (size_t k = 0; k < targets; k++) {
        const glint_gpu_cost *c = glint_report_gpu_cost(g, i, k), *pw = &g->measured->reference[k];
        double ratio = c->exported.throughput / pw->exported.throughput;
        double saved = pw->program_valu - c->program_valu;
        cheaper[k] = c->exported.throughput < pw->exported.throughput;
        saves[k] = saved > 0;
        fputs("<li>", to);
        put_target(to, glint_report_gpu_target(g, k));
        fprintf(to, ": schlick-mod costs %.2f times phong's inverse throughput (%.4g against %.4g "
                    "cycles: %s); in the whole program, schlick-mod instead of pow ",
                ratio, c->exported.throughput, pw->exported.throughput,
                cheaper[k] ? "cheaper" : c->exported.throughput > pw->exported.throughput
                                             ? "dearer" : "the same");
        if (saved > 0)
            fprintf(to, "saves %.4g of %.4g vector instructions.</li>\n", saved, pw->program_valu);
        else if (saved < 0)
            fprintf(to, "costs %.4g more vector instructions than pow's %.4g.</li>\n", -saved,
                    pw->program_valu);
        else
            fprintf(to, "saves none of pow's %.4g vector instructions.</li>\n", pw->program_valu);
    }
    fprintf(to, "</ul>\n<p class=\"summary\">In short, of the %zu targets schlick-mod is cheaper "
                "than pow by ACO's estimate ",
            targets);
    put_targets(to, g, cheaper, targets);
    fputs(", and has fewer vector instructions than pow in the whole program ", to);
    put_targets(to, g, saves, targets);
    fputs(".</p>\n", to);
}

static int html_gpu(FILE *to, const glint_report_page *p)
{
    const glint_report_gpu *g = p->gpu;
    fputs("<h2 id=\"gpu\">On a GPU</h2>\n", to);
    if (!g || !g->measured) {
        fputs("<p id=\"gpu-missing\">This report has no measurement on a GPU: ", to);
        glint_html_text(g && g->missing[0] ? g->missing : "it was not measured", to);
        fputs(".</p>\n", to);
        return 0;
    }
    const glint_gpu_report *m = g->measured;
    fprintf(to,
            "<p>What each model costs where shaders run, as a GPU driver's own compiler says: "
            "Mesa's Vulkan driver RADV, on its null device (no GPU needed), compiles the "
            "function <code>glint shader</code> exports for %zu AMD GPUs, and its compiler ACO "
            "reports the machine code and its estimate of the cycles a wave is busy, the "
            "inverse throughput (the cost here, lower is cheaper). Every number is per "
            "evaluation: a compute shader of %d straight-line evaluations per lane, minus one "
            "that computes the identity clamp(c, 0, 1) as many times, divided by %d; the "
            "program columns count the whole <code>--full</code> fragment program. Driver: ",
            m->target_count, m->evaluations, m->evaluations);
    glint_html_text(m->driver, to);
    fputs(".</p>\n", to);
    glint_table t;
    int status = 0;
    if (glint_report_gpu_table(&t, g, GLINT_TABLE_HTML) == 0)
        glint_table_print(&t, GLINT_TABLE_HTML, to);
    else
        status = -1;
    glint_table_free(&t);
    char caption[768], floor_text[32];
    snprintf(floor_text, sizeof floor_text, "%g",
             glint_figure_error_floor(g->error, g->model_count));
    snprintf(caption, sizeof caption,
             "Each model's cost on each target, ACO's inverse throughput of the exported "
             "function per evaluation, against its max_abs at n = %d (log scale). The step line "
             "joins the target's Pareto front: the models that no other beats on both, lower "
             "being better on both. phong (pow) is exact: its max_abs of 0 is drawn at %s, "
             "the floor of the axis (as any smaller one would be).",
             GLINT_REPORT_GPU_N, floor_text);
    html_figure(to, "gpu-cost", GPU_FIGURE, NULL, caption);
    gpu_cheaper(to, g);
    gpu_modification(to, g);
    glint_report_gpu_extreme least, most;
    glint_report_gpu_domain_rules(g, &least, &most);
    fprintf(to, "<p class=\"gpu-domain\">glint's domain rules (the exported function's vector "
                "instructions less the bare formula's on a clamped c) cost from %.4g (",
            least.value);
    glint_html_text(g->models[least.model]->name, to);
    fprintf(to, " on %s) to %.4g (", glint_report_gpu_target(g, least.target)->name, most.value);
    glint_html_text(g->models[most.model]->name, to);
    fprintf(to, " on %s) vector instructions per evaluation over the %zu models and %zu "
                "targets.</p>\n",
            glint_report_gpu_target(g, most.target)->name, g->model_count, m->target_count);
    return status;
}

/* s percent-encoded for an address's fragment (what decodeURIComponent
 * reads back), HTML-escaped as an attribute's text. */
static void put_fragment_text(const char *s, FILE *to)
{
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
            ch == '-' || ch == '_' || ch == '.' || ch == '~')
            fputc(ch, to);
        else
            fprintf(to, "%%%02X", ch);
    }
}

/* The explorer's address: with models added to the report, the page opens
 * with them beside its own first two (schlick and schlick-mod, the
 * paper's pair), in its fragment's form: m=ROW for a row of the table,
 * f=SPEC for a formula or scaled:NAME, as -m would take it. */
static void explorer_href(const glint_report *r, FILE *to)
{
    fputs("explorer/index.html", to);
    if (r->added_count == 0)
        return;
    fputs("#m=schlick&amp;m=schlick-mod", to);
    for (size_t i = 0; i < r->added_count; i++) {
        const glint_model *m = r->added[i];
        const glint_model *base = glint_model_scaled_base(m);
        if (m->flags & GLINT_MODEL_TABLE) {
            if (strcmp(m->name, "schlick") == 0 || strcmp(m->name, "schlick-mod") == 0)
                continue;
            fputs("&amp;m=", to);
            put_fragment_text(m->name, to);
            continue;
        }
        fputs("&amp;f=", to);
        if (base) {
            put_fragment_text("scaled:", to);
            put_fragment_text(base->name, to);
            continue;
        }
        char params[512];
        glint_model_params_text(m, params, sizeof params);
        if (strcmp(m->name, m->formula) != 0) {
            put_fragment_text(m->name, to);
            put_fragment_text(" = ", to);
        }
        put_fragment_text(m->formula, to);
        if (params[0]) {
            put_fragment_text(" ; ", to);
            put_fragment_text(params, to);
        }
    }
}

int glint_report_page_print(const glint_report_page *p, FILE *to)
{
    const glint_report *d = p->report;
    int status = 0;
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
    if (p->explorer) {
        fputs("<p id=\"explorer\">To try the models yourself, open <a href=\"", to);
        explorer_href(p->report, to);
        fputs("\">the explorer</a>, written beside this page: pick "
              "models or type formulas, move n and the parameters, and see the lobe, the "
              "error, these metrics and a lit object change at once, computed by glint's own "
              "code in the page (it too opens from the file system).</p>\n",
              to);
    }
    else {
        fputs("<p id=\"explorer\">This report has no explorer (the interactive page of "
              "<code>glint explore</code>): ",
              to);
        glint_html_text(p->explorer_missing ? p->explorer_missing : "", to);
        fputs(".</p>\n", to);
    }

    fputs("<p>Models:</p>\n<ul>\n", to);
    for (size_t i = 0; i < 1 + d->model_count; i++) {
        const glint_model *m = d->all[i];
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
    for (size_t k = 0; k < GLINT_REPORT_FIGURES; k++) {
        if (k == GLINT_REPORT_PAPER_FIGURES) {
            fputs("<h2 id=\"measured\">The measured comparison</h2>\n"
                  "<p>Each model against the reference R = cos^n, to a relative accuracy of "
                  "1e-6 (angles in degrees):</p>\n",
                  to);
            glint_table t;
            if (glint_metrics_table(&t, d->models, d->model_count, d->n, d->n_count, d->metrics,
                                    GLINT_TABLE_HTML) == 0)
                glint_table_print(&t, GLINT_TABLE_HTML, to);
            else
                status = -1;
            glint_table_free(&t);
            fputs("<p>The reference's own angles, for comparison: ", to);
            for (size_t j = 0; j < d->n_count; j++)
                fprintf(to, "%sn = %g: half width %.2f&deg;, extent %.2f&deg;", j ? "; " : "",
                        d->n[j], d->reference[j].half_width_deg, d->reference[j].extent_deg);
            fputs(".</p>\n", to);
            html_verdicts(to, p);
        }
        if (strcmp(page_figures[k].figure, "fixed-error") == 0)
            continue; /* in its own section, below */
        const glint_figure *fig = glint_figure_find(page_figures[k].figure);
        char caption[512], label[32] = "";
        if (page_figures[k].caption)
            snprintf(caption, sizeof caption, "%s", page_figures[k].caption);
        else
            epi_caption(p, caption, sizeof caption);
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
    if (glint_report_fits_table(&t, d, GLINT_TABLE_HTML) == 0)
        glint_table_print(&t, GLINT_TABLE_HTML, to);
    else
        status = -1;
    glint_table_free(&t);

    fputs("<h2 id=\"renders\">Rendered</h2>\n"
          "<p>The teapot and the chart (a sphere per exponent) under every model, phong "
          "first; under each render its error map against phong, |model - phong| in 8-bit "
          "sRGB on one colour scale per sheet. The tables give, over the object's pixels: "
          "PSNR and SSIM against phong, the largest difference and the share of pixels off "
          "by more than 1/255, and the area where the specular term is visible (above 1/255) "
          "relative to phong's: the paper's bloom zone, measured.</p>\n",
          to);
    for (size_t i = 0; i < p->render_count && i < GLINT_REPORT_RENDERS; i++) {
        glint_report_render c = glint_report_render_at(i);
        const char *s = c.scene;
        double n = c.n;
        fprintf(to, "<figure id=\"compare-%s-n%g\">\n<a href=\"compare-%s-n%g.png\">"
                    "<img src=\"compare-%s-n%g.png\" alt=\"%s at n = %g under every model\">"
                    "</a>\n<figcaption><b>%s, n = %g.</b> <span class=\"files\">"
                    "<a href=\"compare-%s-n%g.csv\">CSV</a></span></figcaption>\n</figure>\n",
                s, n, s, n, s, n, s, n, s, n, s, n);
        glint_table_print(&p->renders[i], GLINT_TABLE_HTML, to);
    }
    if (has_flip(p)) {
        char caption[1024];
        flip_caption(p, caption, sizeof caption);
        html_figure(to, "flip-n", FLIP_FIGURE, NULL, caption);
        fputs("<p class=\"files\">Its numbers: <a href=\"flip-n.csv\">flip-n.csv</a>.</p>\n", to);
    }

    if (html_hardware(to, p))
        status = -1;
    if (html_gpu(to, p))
        status = -1;

    fputs("<h2 id=\"files\">Files</h2>\n<ul>\n", to);
    const char *tables[] = {"metrics.csv", "metrics.md", "fits.csv", "fits.md"};
    for (size_t i = 0; i < 4; i++)
        fprintf(to, "<li><a href=\"%s\">%s</a></li>\n", tables[i], tables[i]);
    for (size_t k = 0; k < GLINT_REPORT_FIGURES; k++)
        fprintf(to, "<li><a href=\"fig-%s.png\">fig-%s.png</a>, "
                    "<a href=\"fig-%s.svg\">fig-%s.svg</a></li>\n",
                page_figures[k].figure, page_figures[k].figure, page_figures[k].figure,
                page_figures[k].figure);
    if (has_flip(p))
        fputs("<li><a href=\"fig-flip-n.png\">fig-flip-n.png</a>, "
              "<a href=\"fig-flip-n.svg\">fig-flip-n.svg</a>, "
              "<a href=\"flip-n.csv\">flip-n.csv</a></li>\n",
              to);
    if (p->gpu && p->gpu->measured)
        fputs("<li><a href=\"gpu.csv\">gpu.csv</a>, <a href=\"gpu.md\">gpu.md</a></li>\n"
              "<li><a href=\"fig-gpu-cost.png\">fig-gpu-cost.png</a>, "
              "<a href=\"fig-gpu-cost.svg\">fig-gpu-cost.svg</a></li>\n",
              to);
    if (p->explorer)
        fputs("<li><a href=\"explorer/index.html\">explorer/</a>: the explorer</li>\n", to);
    fputs("</ul>\n<p>Reproduce any part: <code>glint error</code>, <code>glint fit -f "
          "FAMILY</code>, <code>glint plot FIGURE</code>; this page: <code>glint report</code>."
          "</p>\n</body>\n</html>\n",
          to);
    return status;
}

glint_result glint_report_page_write(const glint_report_page *p, const char *dir,
                                     glint_error *err)
{
    size_t len = strlen(dir) + sizeof "/index.html";
    char *path = malloc(len);
    if (!path)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    snprintf(path, len, "%s/index.html", dir);
    glint_atomic_file out;
    glint_result r = glint_atomic_open(&out, path, err);
    free(path);
    if (r != GLINT_OK)
        return r;
    if (glint_report_page_print(p, out.file))
        out.error = ENOMEM;
    return glint_atomic_commit(&out, err);
}
