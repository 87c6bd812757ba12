/* The figure table and the build function of each figure. */
#include "figures.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "glint/analysis.h"
#include "glint/fixed.h"
#include "plot.h"

#define ANGLE_LABEL "γ, the angle between N and H"
#define UNIFORM_STEPS 900 /* evenly spaced angle samples over the range */
#define FINE_PER_EPICENTER 40
#define FINE_EPICENTERS 15

/* ---- sampling ------------------------------------------------------------------ */

size_t glint_figure_angles(double lo, double hi, double n_max, double *out, size_t cap)
{
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
        return 0;
    /* two increasing sequences, merged: the even grid, and a fine one over
     * the first FINE_EPICENTERS epicenter widths of the narrowest lobe */
    double fine_step = 0, fine_end = lo;
    if (isfinite(n_max) && n_max > 0) {
        double epicenter = glint_zone_epicenter(n_max) * 180.0 / 3.14159265358979323846;
        fine_step = epicenter / FINE_PER_EPICENTER;
        fine_end = fmin(hi, epicenter * FINE_EPICENTERS);
    }
    size_t i = 0, count = 0;
    double k = fine_step > 0 ? ceil(lo / fine_step) : 0;
    double last = -INFINITY, tiny = (hi - lo) * 1e-9;
    for (;;) {
        double a = i <= UNIFORM_STEPS ? lo + (hi - lo) * (double)i / UNIFORM_STEPS : INFINITY;
        double b = fine_step > 0 && k * fine_step < fine_end ? k * fine_step : INFINITY;
        if (a == INFINITY && b == INFINITY)
            break;
        double v;
        if (a <= b) {
            v = a;
            i++;
        } else {
            v = b;
            k++;
        }
        if (v - last > tiny) {
            if (count < cap)
                out[count] = v;
            count++;
            last = v;
        }
    }
    return count;
}

/* ---- a figure under construction ----------------------------------------------- */

enum {
    MAX_MODELS = GLINT_FIGURE_MAX_MODELS,
    /* a curve per (model, n), and the legend's keys */
    MAX_SERIES = MAX_MODELS * GLINT_FIGURE_MAX_N + MAX_MODELS + GLINT_FIGURE_MAX_N,
    MAX_BLOCKS = 8,
    LABEL_SIZE = 64
};

/* The request with the row's defaults filled in. */
typedef struct job {
    const double *n;
    size_t n_count;
    double n_lo, n_hi; /* the smallest and largest n */
    const glint_model *models[MAX_MODELS]; /* without repeats, in the order given */
    size_t model_count;
    double lo, hi; /* angles in degrees */
    int width, height;
    const char *also; /* the request's also_path */
} job;

typedef struct canvas {
    glint_plot_figure fig;
    glint_plot_series series[GLINT_PLOT_MAX_PANELS][MAX_SERIES];
    char labels[GLINT_PLOT_MAX_PANELS][MAX_SERIES][LABEL_SIZE];
    char title[128];
    char texts[2][LABEL_SIZE]; /* other text a figure needs kept (an axis label) */
    double *blocks[MAX_BLOCKS];
    size_t block_count;
} canvas;

static canvas *canvas_new(const job *j, size_t panels)
{
    canvas *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->fig.width = j->width;
    c->fig.height = j->height;
    c->fig.panel_count = panels;
    c->fig.title = c->title;
    for (size_t p = 0; p < panels; p++)
        c->fig.panels[p].series = c->series[p];
    return c;
}

static void canvas_free(canvas *c)
{
    if (!c)
        return;
    for (size_t i = 0; i < c->block_count; i++)
        free(c->blocks[i]);
    free(c);
}

/* count doubles owned by the canvas; NULL when out of memory */
static double *canvas_alloc(canvas *c, size_t count)
{
    if (c->block_count == MAX_BLOCKS)
        return NULL;
    double *p = malloc((count ? count : 1) * sizeof *p);
    if (p)
        c->blocks[c->block_count++] = p;
    return p;
}

static void canvas_title(canvas *c, const char *fmt, ...) GLINT__PRINTF(2, 3);
static void canvas_title(canvas *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->title, sizeof c->title, fmt, ap);
    va_end(ap);
}

/* A new series in a panel; its label from fmt (NULL: not in the legend). */
static glint_plot_series *add_series(canvas *c, size_t panel, const char *fmt, ...)
    GLINT__PRINTF(3, 4);
static glint_plot_series *add_series(canvas *c, size_t panel, const char *fmt, ...)
{
    glint_plot_panel *p = &c->fig.panels[panel];
    size_t i = p->series_count++;
    glint_plot_series *s = &c->series[panel][i];
    if (fmt) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(c->labels[panel][i], LABEL_SIZE, fmt, ap);
        va_end(ap);
        s->label = c->labels[panel][i];
    }
    return s;
}

/* The figure to path, and to the request's second file when it has one. */
static glint_result write_canvas(canvas *c, const job *j, const char *path, glint_error *err)
{
    glint_result r = glint_plot_write(&c->fig, path, err);
    if (r == GLINT_OK && j->also)
        r = glint_plot_write(&c->fig, j->also, err);
    canvas_free(c);
    return r;
}

static glint_result out_of_memory(canvas *c, const char *path, glint_error *err)
{
    canvas_free(c);
    return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot draw '%s': out of memory", path);
}

/* ---- styles -------------------------------------------------------------------- */

static int is_reference(const glint_model *m)
{
    return m == glint_model_reference();
}

/* A model's curve: its table colour; the reference solid and thicker. The
 * curves are drawn in the order of the request (table order by default,
 * the reference first), so that a thin approximation lying on the
 * reference still shows on top of it. */
static double model_width(const glint_model *m)
{
    return is_reference(m) ? 1.5 : 1.0;
}

/* The models without kernels (the table's formula rows and a user's
 * formulas) dashed: ue4-mobile lies on sg for large n, and a formula may
 * lie on any row; the gaps show the curve beneath. */
static void model_style(glint_plot_series *s, const glint_model *m)
{
    s->color = m->color;
    s->width = model_width(m);
    s->dash = glint_model_has_kernels(m) ? GLINT_PLOT_SOLID : GLINT_PLOT_DASHED;
}

static const char *model_label(const glint_model *m)
{
    return is_reference(m) ? " (reference)" : "";
}

/* Figures with a colour per n tell the models apart by line style: the
 * reference solid, the others dashed, dotted, dash-dotted in turn. */
static glint_plot_dash model_dash(const job *j, size_t model_index)
{
    static const glint_plot_dash cycle[] = {GLINT_PLOT_DASHED, GLINT_PLOT_DOTTED,
                                            GLINT_PLOT_DASH_DOT};
    if (is_reference(j->models[model_index]))
        return GLINT_PLOT_SOLID;
    size_t k = 0;
    for (size_t i = 0; i < model_index; i++)
        k += !is_reference(j->models[i]);
    return cycle[k % 3];
}

/* The colour of the i-th of count exponents: a dark-violet to green ramp
 * (perceptually ordered, as n is, and apart from the model colours). */
static uint32_t n_color(size_t i, size_t count)
{
    static const double anchors[][3] = {
        {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    double t = count > 1 ? 0.8 * (double)i / (double)(count - 1) : 0.0;
    double x = t * 4;
    size_t a = (size_t)fmin(3, floor(x));
    double f = x - (double)a;
    uint32_t rgb = 0;
    for (int ch = 0; ch < 3; ch++) {
        double v = anchors[a][ch] + f * (anchors[a + 1][ch] - anchors[a][ch]);
        rgb = rgb << 8 | (uint32_t)lround(v);
    }
    return rgb;
}

static glint_plot_axis angle_axis(const job *j)
{
    return (glint_plot_axis){.label = ANGLE_LABEL, .ticks = GLINT_PLOT_TICKS_DEGREES,
                             .min = j->lo, .max = j->hi};
}

static glint_plot_axis exponent_axis(const job *j)
{
    return (glint_plot_axis){.label = "exponent n", .scale = GLINT_PLOT_LOG, .min = j->n_lo,
                             .max = j->n_hi};
}

/* The angle samples for the job's range and largest n; NULL when out of
 * memory. */
static double *job_angles(const job *j, canvas *c, size_t *count)
{
    *count = glint_figure_angles(j->lo, j->hi, j->n_hi, NULL, 0);
    double *x = canvas_alloc(c, *count);
    if (x)
        glint_figure_angles(j->lo, j->hi, j->n_hi, x, *count);
    return x;
}

/* curve[i] = f(cos x[i]; n), or f - R with `minus_reference` */
static void sample_model(const glint_model *m, double n, const double *x, size_t count,
                         int minus_reference, double *y)
{
    const glint_model *ref = glint_model_reference();
    for (size_t i = 0; i < count; i++) {
        double c = glint_cos_deg(x[i]);
        y[i] = m->f64(m, c, n) - (minus_reference ? ref->f64(ref, c, n) : 0.0);
    }
}

/* ---- lobe, approx: each model at several n ---------------------------------------- */

static glint_result build_lobes(const job *j, const char *title, const char *path,
                                glint_error *err)
{
    canvas *c = canvas_new(j, 1);
    if (!c)
        return out_of_memory(NULL, path, err);
    canvas_title(c, "%s", title);
    glint_plot_panel *p = &c->fig.panels[0];
    p->x = angle_axis(j);
    p->y = (glint_plot_axis){.label = "f(cos γ; n)"};
    size_t count;
    double *x = job_angles(j, c, &count);
    double *y = x ? canvas_alloc(c, count * j->model_count * j->n_count) : NULL;
    if (!y)
        return out_of_memory(c, path, err);
    /* the legend: a key per model, its line style in neutral black (the
     * colours here are the exponents'), then a colour per n */
    for (size_t mi = 0; mi < j->model_count; mi++) {
        const glint_model *m = j->models[mi];
        glint_plot_series *key = add_series(c, 0, "%s%s", m->name, model_label(m));
        key->dash = model_dash(j, mi);
        key->width = model_width(m);
    }
    for (size_t ni = 0; ni < j->n_count; ni++)
        add_series(c, 0, "n = %g", j->n[ni])->color = n_color(ni, j->n_count);
    for (size_t mi = 0; mi < j->model_count; mi++) {
        const glint_model *m = j->models[mi];
        for (size_t ni = 0; ni < j->n_count; ni++) {
            double *yk = y + (mi * j->n_count + ni) * count;
            sample_model(m, j->n[ni], x, count, 0, yk);
            glint_plot_series *s = add_series(c, 0, NULL);
            *s = (glint_plot_series){.x = x, .y = yk, .count = count,
                                     .color = n_color(ni, j->n_count), .dash = model_dash(j, mi),
                                     .width = model_width(m)};
        }
    }
    return write_canvas(c, j, path, err);
}

static glint_result build_lobe(const job *j, const char *path, glint_error *err)
{
    return build_lobes(j, "The reference lobe cosⁿ γ for several n", path, err);
}

static glint_result build_approx(const job *j, const char *path, glint_error *err)
{
    return build_lobes(j, "The reference and its approximations for several n", path, err);
}

/* ---- compare, error-angle, polar: every model at one n ------------------------------- */

static glint_result build_models_at_n(const job *j, glint_plot_panel_kind kind,
                                      int minus_reference, const char *path, glint_error *err)
{
    canvas *c = canvas_new(j, 1);
    if (!c)
        return out_of_memory(NULL, path, err);
    double n = j->n[0];
    glint_plot_panel *p = &c->fig.panels[0];
    p->kind = kind;
    if (kind == GLINT_PLOT_POLAR) {
        canvas_title(c, "The lobes at n = %g, in polar form (the normal points up)", n);
        p->y = (glint_plot_axis){.label = "f(cos γ; n)"};
    } else if (minus_reference) {
        canvas_title(c, "Each model minus the reference cosⁿ γ, at n = %g", n);
        p->x = angle_axis(j);
        p->y = (glint_plot_axis){.label = "f − cosⁿ γ"};
    } else {
        canvas_title(c, "The reference and its approximations at n = %g", n);
        p->x = angle_axis(j);
        p->y = (glint_plot_axis){.label = "f(cos γ; n)"};
    }
    size_t count;
    double *x = job_angles(j, c, &count);
    double *y = x ? canvas_alloc(c, count * j->model_count) : NULL;
    if (!y)
        return out_of_memory(c, path, err);
    for (size_t mi = 0; mi < j->model_count; mi++) {
        const glint_model *m = j->models[mi];
        double *yk = y + mi * count;
        sample_model(m, n, x, count, minus_reference, yk);
        glint_plot_series *s = add_series(c, 0, "%s%s", m->name, model_label(m));
        s->x = x;
        s->y = yk;
        s->count = count;
        model_style(s, m);
    }
    return write_canvas(c, j, path, err);
}

static glint_result build_compare(const job *j, const char *path, glint_error *err)
{
    return build_models_at_n(j, GLINT_PLOT_CARTESIAN, 0, path, err);
}

static glint_result build_error_angle(const job *j, const char *path, glint_error *err)
{
    return build_models_at_n(j, GLINT_PLOT_CARTESIAN, 1, path, err);
}

static glint_result build_polar(const job *j, const char *path, glint_error *err)
{
    return build_models_at_n(j, GLINT_PLOT_POLAR, 0, path, err);
}

/* ---- epi-error, energy: metrics over a sweep of n ------------------------------------ */

typedef struct sweep_panel {
    glint_metric metric;
    const char *title;
    glint_plot_axis y;
} sweep_panel;

static glint_result build_sweep(const job *j, const char *title, const sweep_panel *panels,
                                size_t panel_count, const char *path, glint_error *err)
{
    canvas *c = canvas_new(j, panel_count);
    if (!c)
        return out_of_memory(NULL, path, err);
    canvas_title(c, "%s", title);
    /* about GLINT_FIGURE_SWEEP_POINTS exponents, evenly spaced in log n */
    double decades = log10(j->n_hi / j->n_lo);
    double per_decade = ceil(GLINT_FIGURE_SWEEP_POINTS / fmax(decades, 1e-3));
    size_t count = glint_n_range_log(j->n_lo, j->n_hi, per_decade, NULL, 0);
    double *n = canvas_alloc(c, count);
    glint_metrics *metrics = n ? malloc(count * j->model_count * sizeof *metrics) : NULL;
    double *y = metrics ? canvas_alloc(c, count * j->model_count * panel_count) : NULL;
    if (!y) {
        free(metrics);
        return out_of_memory(c, path, err);
    }
    glint_n_range_log(j->n_lo, j->n_hi, per_decade, n, count);
    glint_sweep_desc desc = {.models = j->models, .model_count = j->model_count, .n = n,
                             .n_count = count};
    glint_result r = glint_sweep(&desc, metrics, err);
    if (r != GLINT_OK) {
        free(metrics);
        canvas_free(c);
        return r;
    }
    for (size_t pi = 0; pi < panel_count; pi++) {
        glint_plot_panel *p = &c->fig.panels[pi];
        p->title = panels[pi].title;
        p->x = exponent_axis(j);
        p->y = panels[pi].y;
        for (size_t mi = 0; mi < j->model_count; mi++) {
            const glint_model *m = j->models[mi];
            double *yk = y + (pi * j->model_count + mi) * count;
            for (size_t k = 0; k < count; k++)
                yk[k] = glint_metrics_value(&metrics[mi * count + k], panels[pi].metric);
            glint_plot_series *s = add_series(c, pi, "%s%s", m->name, model_label(m));
            s->x = n;
            s->y = yk;
            s->count = count;
            model_style(s, m);
        }
    }
    free(metrics);
    return write_canvas(c, j, path, err);
}

static glint_result build_epi_error(const job *j, const char *path, glint_error *err)
{
    static const sweep_panel panel = {
        GLINT_METRIC_EPI_MAX_REL, NULL,
        {.label = "max |f − R| / R where R ≥ 0.6", .ticks = GLINT_PLOT_TICKS_PERCENT}};
    return build_sweep(j, "Largest relative error on the highlight epicenter (cosⁿ γ ≥ 0.6)",
                       &panel, 1, path, err);
}

static glint_result build_energy(const job *j, const char *path, glint_error *err)
{
    static const sweep_panel panels[] = {
        {GLINT_METRIC_ENERGY_RATIO, "Energy relative to the reference",
         {.label = "∫ f sin γ dγ / ∫ cosⁿ γ sin γ dγ"}},
        {GLINT_METRIC_EXTENT_DEG, "Extent: where the highlight falls below 1/255",
         {.label = "γ where f = 1/255", .ticks = GLINT_PLOT_TICKS_DEGREES}},
    };
    return build_sweep(j, "How much light each lobe reflects, and how far it reaches", panels,
                       2, path, err);
}

/* ---- fixed-error: the integer forms (glint/fixed.h) over n ----------------------------- */

#define FIXED_EVERY_N_TO 20u   /* every whole n up to here, */
#define FIXED_PER_DECADE 30.0  /* then about this many a decade, rounded to whole n */
#define LUT_COLOR 0x6b6b6bu    /* the tables, apart from every model colour */

size_t glint_figure_fixed_exponents(uint32_t lo, uint32_t hi, uint32_t *out, size_t cap)
{
    if (lo < GLINT_FIXED_MIN_EXPONENT || hi > GLINT_FIXED_MAX_EXPONENT || lo > hi)
        return 0;
    size_t count = 0;
    uint32_t last = 0;
    for (uint32_t n = lo; n <= hi && n <= FIXED_EVERY_N_TO; n++) {
        if (count < cap)
            out[count] = n;
        count++;
        last = n;
    }
    if (last == 0) { /* a span above 20 starts at its own end */
        if (cap > 0)
            out[0] = lo;
        count = 1;
        last = lo;
    }
    if (hi > last) {
        double from = (double)last;
        for (double k = 1;; k++) {
            double v = from * pow(10.0, k / FIXED_PER_DECADE);
            uint32_t n = v >= hi ? hi : (uint32_t)lround(v);
            if (n > last) {
                if (count < cap)
                    out[count] = n;
                count++;
                last = n;
            }
            if (n == hi)
                break;
        }
    }
    return count;
}

/* What the figure draws: each model's form in both dividers (pow-trunc
 * has no division: one), then lut256 at 16 and 12 bits an entry. */
typedef struct fixed_curve {
    glint_fixed_form form;
    const glint_model *model; /* NULL: lut256 */
} fixed_curve;

static size_t fixed_curves(const job *j, fixed_curve *out, glint_error *err)
{
    size_t count = 0;
    for (size_t i = 0; i < j->model_count; i++) {
        const glint_model *m = j->models[i];
        if (is_reference(m))
            continue; /* cos^n: what the model error is measured against */
        for (int v = 0; v < 2; v++) {
            glint_fixed_form form;
            glint_result r = glint_fixed_form_of(m, (glint_fixed_divider)v, &form, err);
            if (r != GLINT_OK)
                return (size_t)-1;
            if (v == 1 && form.kind == GLINT_FIXED_POW_TRUNC)
                break;
            out[count++] = (fixed_curve){form, m};
        }
    }
    out[count++] = (fixed_curve){{.kind = GLINT_FIXED_LUT256, .entry_bits = 16}, NULL};
    out[count++] = (fixed_curve){{.kind = GLINT_FIXED_LUT256, .entry_bits = 12}, NULL};
    return count;
}

/* The figure from its measurements; j gives the size and the n axis. */
static glint_result draw_fixed_error(const job *j, const glint_figure_fixed_data *d,
                                     const char *path, glint_error *err)
{
    size_t forms = d->form_count, count = d->n_count;
    canvas *c = canvas_new(j, 2);
    if (!c)
        return out_of_memory(NULL, path, err);
    c->fig.stacked = 1;
    canvas_title(c, "The integer forms (Q0.16) over every input, against n");
    double *n = canvas_alloc(c, count);
    double *y = n ? canvas_alloc(c, 2 * forms * count) : NULL;
    if (!y)
        return out_of_memory(c, path, err);
    for (size_t k = 0; k < count; k++)
        n[k] = d->n[k];
    glint_plot_panel *lsb = &c->fig.panels[0], *abs = &c->fig.panels[1];
    lsb->title = "Implementation error: each form against its own formula in f64";
    lsb->x = exponent_axis(j);
    lsb->x.label = NULL; /* the panel below names it */
    /* log: 0.5 (rounding) and 0.79 (newton) apart from 1 and from the
     * 12-bit table's 8; an exact form's 0 (n = 1) lies off it */
    lsb->y = (glint_plot_axis){.label = "max error (LSB of Q0.16)", .scale = GLINT_PLOT_LOG,
                               .min = 0.3, .max = 10};
    lsb->legend = GLINT_PLOT_LEGEND_NONE;
    abs->title = "Model error: max |f − cosⁿ| over the 65,537 inputs (one legend for both panels)";
    abs->x = exponent_axis(j);
    /* decades below the curves (the smallest, lut256's at n = 2, is about
     * 1e-5) hold the legend clear of them */
    abs->y = (glint_plot_axis){.label = "max_abs", .scale = GLINT_PLOT_LOG, .min = 1e-7,
                               .max = 1};
    abs->legend = GLINT_PLOT_LEGEND_BOTTOM_RIGHT;
    for (size_t i = 0; i < forms; i++) {
        const glint_fixed_form *form = &d->forms[i];
        const glint_model *model = d->models[i];
        char label[LABEL_SIZE];
        glint_fixed_form_label(form, label, sizeof label);
        for (size_t pi = 0; pi < 2; pi++) {
            double *yk = y + (pi * forms + i) * count;
            for (size_t k = 0; k < count; k++) {
                const glint_fixed_error *ek = &d->error[i * count + k];
                yk[k] = pi == 0 ? ek->max_lsb : ek->metrics.max_abs;
            }
            glint_plot_series *s;
            if (pi == 0)
                s = add_series(c, pi, NULL);
            else if (model && form->kind == GLINT_FIXED_POW_TRUNC)
                s = add_series(c, pi, "%s (%s)", model->name, label);
            else if (model)
                s = add_series(c, pi, "%s %s", model->name,
                               glint_fixed_divider_name(form->divider));
            else
                s = add_series(c, pi, "%s (w = %u)", "lut256",
                               form->entry_bits ? form->entry_bits
                                                : GLINT_FIXED_DEFAULT_ENTRY_BITS);
            s->x = n;
            s->y = yk;
            s->count = count;
            s->color = model ? model->color : LUT_COLOR;
            s->width = 1.3;
            s->dash = model ? (form->divider == GLINT_FIXED_NEWTON ? GLINT_PLOT_DASHED
                                                                   : GLINT_PLOT_SOLID)
                            : (form->entry_bits == 12 ? GLINT_PLOT_DASH_DOT : GLINT_PLOT_SOLID);
        }
    }
    return write_canvas(c, j, path, err);
}

static glint_result build_fixed_error(const job *j, const char *path, glint_error *err)
{
    fixed_curve curves[2 * MAX_MODELS + 2];
    size_t forms = fixed_curves(j, curves, err);
    if (forms == (size_t)-1) {
        char why[sizeof err->message];
        snprintf(why, sizeof why, "%s", err->message);
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "fixed-error: %s", why);
    }
    /* the span's ends, whole (glint_figure_check has refused others) */
    uint32_t lo = (uint32_t)j->n_lo, hi = (uint32_t)j->n_hi;
    size_t count = glint_figure_fixed_exponents(lo, hi, NULL, 0);
    uint32_t *whole = malloc(count * sizeof *whole);
    glint_fixed_form *form = whole ? malloc(forms * sizeof *form) : NULL;
    const glint_model **model = form ? malloc(forms * sizeof *model) : NULL;
    glint_fixed_error *e = model ? malloc(forms * count * sizeof *e) : NULL;
    glint_result r;
    if (!e) {
        r = out_of_memory(NULL, path, err);
    } else {
        glint_figure_fixed_exponents(lo, hi, whole, count);
        for (size_t i = 0; i < forms; i++) {
            form[i] = curves[i].form;
            model[i] = curves[i].model;
        }
        glint_fixed_sweep_desc desc = {.forms = form, .form_count = forms, .n = whole,
                                       .n_count = count};
        r = glint_fixed_sweep(&desc, e, err);
        glint_figure_fixed_data data = {form, model, forms, whole, count, e};
        if (r == GLINT_OK)
            r = draw_fixed_error(j, &data, path, err);
    }
    free(whole);
    free(form);
    free(model);
    free(e);
    return r;
}

glint_result glint_figure_fixed_error_write(const glint_figure_fixed_data *d, int width,
                                            int height, const char *path, glint_error *err)
{
    if (!d || !d->forms || !d->models || !d->n || !d->error || d->form_count == 0 ||
        d->form_count > 2 * MAX_MODELS + 2 || d->n_count < 2)
        return glint__fail(err, GLINT_ERR_INVALID, "fixed-error: no measurements to draw");
    job j = {.width = width, .height = height, .n_lo = d->n[0], .n_hi = d->n[d->n_count - 1]};
    return draw_fixed_error(&j, d, path, err);
}

/* ---- cost against error: the report's section "On a GPU" -------------------------------- */

size_t glint_figure_pareto_front(const double *x, const double *y, size_t count, size_t *front)
{
    size_t n = 0;
    for (size_t i = 0; i < count; i++) {
        if (isnan(x[i]) || isnan(y[i]))
            continue;
        int dominated = 0;
        for (size_t j = 0; j < count && !dominated; j++)
            dominated = j != i && !isnan(x[j]) && !isnan(y[j]) && x[j] <= x[i] &&
                        y[j] <= y[i] && (x[j] < x[i] || y[j] < y[i]);
        if (dominated)
            continue;
        /* by x increasing (insertion: a few points); equal points both stay */
        size_t k = n++;
        while (k > 0 && (x[front[k - 1]] > x[i] ||
                         (x[front[k - 1]] == x[i] && y[front[k - 1]] < y[i]))) {
            front[k] = front[k - 1];
            k--;
        }
        front[k] = i;
    }
    return n;
}

/* no lower: an error at the level of rounding would stretch the axis over
 * decades where nothing is */
#define ERROR_FLOOR_LEAST 1e-7

double glint_figure_error_floor(const double *error, size_t count)
{
    double least = INFINITY;
    for (size_t i = 0; i < count; i++)
        if (error[i] > 0 && error[i] < least)
            least = error[i];
    if (!isfinite(least))
        return ERROR_FLOOR_LEAST;
    return fmax(ERROR_FLOOR_LEAST, pow(10.0, floor(log10(least) + 1e-9) - 1));
}

#define FRONT_COLOR 0x6b6b6bu

glint_result glint_figure_cost_error_write(const glint_figure_cost_data *d, int width, int height,
                                           const char *path, glint_error *err)
{
    if (!d || !d->models || !d->error || !d->cost || !d->panel_titles || d->model_count == 0 ||
        d->panel_count == 0 || d->panel_count > GLINT_FIGURE_MAX_COST_PANELS ||
        d->model_count > (size_t)GLINT_FIGURE_MAX_MODELS * GLINT_FIGURE_MAX_N)
        return glint__fail(err, GLINT_ERR_INVALID, "gpu-cost: no costs to draw");
    for (size_t i = 0; i < d->model_count; i++)
        if (!(d->error[i] >= 0) || !isfinite(d->error[i]))
            return glint__fail(err, GLINT_ERR_INVALID, "gpu-cost: %s has an error of %g",
                               d->models[i]->name, d->error[i]);
    _Static_assert(GLINT_FIGURE_MAX_COST_PANELS <= GLINT_PLOT_MAX_PANELS, "a panel per target");
    size_t m = d->model_count;
    job j = {.width = width, .height = height};
    canvas *c = canvas_new(&j, d->panel_count);
    /* per panel: each model's point, then the front's vertices */
    double *y = c ? canvas_alloc(c, m) : NULL;
    double *front_xy = y ? canvas_alloc(c, 2 * d->panel_count * (2 * m)) : NULL;
    size_t *front = front_xy ? malloc(m * sizeof *front) : NULL;
    const char **names = front ? malloc(m * sizeof *names) : NULL;
    if (!names) {
        free(front);
        return out_of_memory(c, path, err);
    }
    c->fig.columns = d->panel_count > 3 ? 3 : (int)d->panel_count;
    canvas_title(c, "Cost against error: ACO's inverse throughput per evaluation and max_abs "
                    "at n = %g",
                 d->error_n);
    double floor_at = glint_figure_error_floor(d->error, m), top = floor_at * 10;
    for (size_t i = 0; i < m; i++) {
        y[i] = d->error[i] > floor_at ? d->error[i] : floor_at;
        top = fmax(top, y[i]);
        names[i] = is_reference(d->models[i]) ? NULL : d->models[i]->name;
    }
    snprintf(c->texts[0], LABEL_SIZE, "%.32s (pow), max_abs 0", glint_model_reference()->name);
    for (size_t i = 0; i < m; i++)
        if (!names[i])
            names[i] = c->texts[0];
    top = pow(10.0, ceil(log10(top) - 1e-9));
    snprintf(c->texts[1], LABEL_SIZE, "max_abs at n = %.6g", d->error_n);
    for (size_t pi = 0; pi < d->panel_count; pi++) {
        glint_plot_panel *p = &c->fig.panels[pi];
        const double *x = d->cost + pi * m;
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < m; i++)
            if (isfinite(x[i])) {
                lo = fmin(lo, x[i]);
                hi = fmax(hi, x[i]);
            }
        double pad = lo <= hi ? fmax(0.08 * (hi - lo), 0.5) : 1;
        p->title = d->panel_titles[pi];
        p->x = (glint_plot_axis){.label = "cycles per evaluation"};
        if (lo <= hi) {
            p->x.min = lo - pad;
            p->x.max = hi + pad;
        }
        /* one error axis for every panel: named in the first column */
        p->y = (glint_plot_axis){.label = pi % (size_t)c->fig.columns ? NULL : c->texts[1],
                                 .scale = GLINT_PLOT_LOG,
                                 .min = floor_at, .max = top};
        p->legend = pi == 0 ? GLINT_PLOT_LEGEND_AUTO : GLINT_PLOT_LEGEND_NONE;
        /* the front first, under the points: a step line, across then down */
        size_t k = glint_figure_pareto_front(x, d->error, m, front);
        double *fx = front_xy + pi * 4 * m, *fy = fx + 2 * m;
        size_t v = 0;
        for (size_t i = 0; i < k; i++) {
            if (i > 0) {
                fx[v] = x[front[i]];
                fy[v++] = y[front[i - 1]];
            }
            fx[v] = x[front[i]];
            fy[v++] = y[front[i]];
        }
        glint_plot_series *s = add_series(c, pi, "Pareto front");
        *s = (glint_plot_series){.label = s->label, .x = fx, .y = fy, .count = v > 1 ? v : 0,
                                 .color = FRONT_COLOR, .width = 0.8};
        for (size_t i = 0; i < m; i++) {
            const glint_model *model = d->models[i];
            s = add_series(c, pi, NULL);
            int ref = is_reference(model);
            *s = (glint_plot_series){.x = x + i, .y = y + i, .count = 1,
                                     .color = model->color, .dash = GLINT_PLOT_NO_LINE,
                                     .marker = ref ? GLINT_PLOT_MARKER_DIAMOND
                                                   : GLINT_PLOT_MARKER_CIRCLE,
                                     /* larger: a model on it leaves its corners */
                                     .marker_size = ref ? 1.4 : 1,
                                     .point_labels = names + i};
        }
    }
    glint_result r = write_canvas(c, &j, path, err);
    free(front);
    free(names);
    return r;
}

/* ---- FLIP against n: the report's renders ------------------------------------------------ */

glint_result glint_figure_flip_n_write(const glint_figure_flip_n_data *d, int width, int height,
                                       const char *path, glint_error *err)
{
    if (!d || !d->models || !d->n || !d->flip || !d->panel_titles || d->model_count == 0 ||
        d->n_count == 0 || d->panel_count == 0 || d->panel_count > GLINT_FIGURE_MAX_COST_PANELS ||
        d->model_count > (size_t)GLINT_FIGURE_MAX_MODELS * GLINT_FIGURE_MAX_N)
        return glint__fail(err, GLINT_ERR_INVALID, "flip-n: no values to draw");
    for (size_t j = 0; j < d->n_count; j++)
        if (!(d->n[j] > 0) || !isfinite(d->n[j]) || (j > 0 && !(d->n[j] > d->n[j - 1])))
            return glint__fail(err, GLINT_ERR_INVALID,
                               "flip-n: the exponents must be finite, > 0 and increasing "
                               "(%g at %zu)",
                               d->n[j], j);
    size_t m = d->model_count, nc = d->n_count;
    job j = {.width = width, .height = height, .n_lo = d->n[0], .n_hi = d->n[nc - 1]};
    canvas *c = canvas_new(&j, d->panel_count);
    double *y = c ? canvas_alloc(c, d->panel_count * m * nc) : NULL;
    if (!y)
        return out_of_memory(c, path, err);
    c->fig.columns = d->panel_count > 2 ? 2 : (int)d->panel_count;
    canvas_title(c, "LDR-FLIP of each model's render against the reference's, against n");
    for (size_t pi = 0; pi < d->panel_count; pi++) {
        glint_plot_panel *p = &c->fig.panels[pi];
        p->title = d->panel_titles[pi];
        p->x = exponent_axis(&j);
        /* each panel its own range: named in each */
        p->y = (glint_plot_axis){.label = "FLIP mean", .scale = GLINT_PLOT_LOG};
        p->legend = pi == 0 ? GLINT_PLOT_LEGEND_AUTO : GLINT_PLOT_LEGEND_NONE;
        for (size_t i = 0; i < m; i++) {
            const glint_model *model = d->models[i];
            if (is_reference(model))
                continue;
            double *yk = y + (pi * m + i) * nc;
            for (size_t k = 0; k < nc; k++) {
                double v = d->flip[(pi * nc + k) * m + i];
                yk[k] = v > 0 ? v : NAN;
            }
            glint_plot_series *s = add_series(c, pi, "%s", model->name);
            s->x = d->n;
            s->y = yk;
            s->count = nc;
            model_style(s, model);
            s->marker = GLINT_PLOT_MARKER_CIRCLE;
            s->marker_size = 0.7;
        }
    }
    return write_canvas(c, &j, path, err);
}

/* ---- the table ------------------------------------------------------------------------- */

typedef glint_result (*job_fn)(const job *j, const char *path, glint_error *err);

static glint_result run_job(const glint_figure *fig, const glint_figure_request *req,
                            const char *path, job_fn fn, glint_error *err);

#define GLINT__FIGURE_ENTRY(fname)                                                         \
    static glint_result entry_##fname(const glint_figure *fig,                             \
                                      const glint_figure_request *req, const char *path,   \
                                      glint_error *err)                                    \
    {                                                                                      \
        return run_job(fig, req, path, build_##fname, err);                                \
    }
GLINT__FIGURE_ENTRY(lobe)
GLINT__FIGURE_ENTRY(approx)
GLINT__FIGURE_ENTRY(epi_error)
GLINT__FIGURE_ENTRY(compare)
GLINT__FIGURE_ENTRY(error_angle)
GLINT__FIGURE_ENTRY(polar)
GLINT__FIGURE_ENTRY(energy)
GLINT__FIGURE_ENTRY(fixed_error)
#undef GLINT__FIGURE_ENTRY

static const double lobe_n[] = {1, 5, 10, 50, 100, 1000};
static const double approx_n[] = {5, 20, 100};
static const double span_n[] = {1, 1000};
static const double one_hundred[] = {100};
static const double twenty[] = {20};
static const char *const reference_only[] = {"phong"};
static const char *const reference_and_schlick[] = {"phong", "schlick"};
static const char *const integer_models[] = {"schlick", "schlick-mod", "schlick2", "lyon"};

#define LIST(a) a, sizeof a / sizeof a[0]
#define EVERY_MODEL NULL, 0

static const glint_figure figures[] = {
    {"lobe", "cos^n against the angle for several n: how the exponent narrows the highlight",
     2, GLINT_FIGURE_N_LIST, LIST(lobe_n), LIST(reference_only), 0, 90, entry_lobe},
    {"approx", "cos^n (solid) and Schlick's function (dashed) for several n, a colour per n", 3,
     GLINT_FIGURE_N_LIST, LIST(approx_n), LIST(reference_and_schlick), 0, 90, entry_approx},
    {"epi-error", "each model's largest relative error on the epicenter against n (log n)", 4,
     GLINT_FIGURE_N_SPAN, LIST(span_n), EVERY_MODEL, 0, 0, entry_epi_error},
    {"compare", "the reference and every approximation at one n", 5, GLINT_FIGURE_N_ONE,
     LIST(one_hundred), EVERY_MODEL, 0, 90, entry_compare},
    {"error-angle", "f - cos^n against the angle for every model at one n", 0,
     GLINT_FIGURE_N_ONE, LIST(one_hundred), EVERY_MODEL, 0, 90, entry_error_angle},
    {"polar", "the lobes at one n as polar plots (normal up, mirrored to both sides)", 0,
     GLINT_FIGURE_N_ONE, LIST(twenty), EVERY_MODEL, 0, 90, entry_polar},
    {"energy", "energy_ratio and extent_deg of every model against n (log n), two panels", 0,
     GLINT_FIGURE_N_SPAN, LIST(span_n), EVERY_MODEL, 0, 0, entry_energy},
    {"fixed-error", "the integer forms' max LSB error and max_abs against n (log n), stacked",
     0, GLINT_FIGURE_N_SPAN, LIST(span_n), LIST(integer_models), 0, 0, entry_fixed_error},
};

#undef LIST
#undef EVERY_MODEL

size_t glint_figure_count(void)
{
    return sizeof figures / sizeof figures[0];
}

const glint_figure *glint_figure_get(size_t index)
{
    return index < glint_figure_count() ? &figures[index] : NULL;
}

const glint_figure *glint_figure_find(const char *name)
{
    for (size_t i = 0; name && i < glint_figure_count(); i++)
        if (strcmp(figures[i].name, name) == 0)
            return &figures[i];
    return NULL;
}

glint_result glint_figure_lookup(const char *name, const glint_figure **out, glint_error *err)
{
    const glint_figure *f = glint_figure_find(name);
    if (out)
        *out = f;
    if (f)
        return GLINT_OK;
    char valid[160] = "";
    for (size_t i = 0; i < glint_figure_count(); i++) {
        if (i)
            strncat(valid, ", ", sizeof valid - strlen(valid) - 1);
        strncat(valid, figures[i].name, sizeof valid - strlen(valid) - 1);
    }
    return glint__fail(err, GLINT_ERR_INVALID, "unknown figure '%s' (valid: %s)",
                       name ? name : "(null)", valid);
}

static int has_angle_axis(const glint_figure *fig)
{
    return fig->default_angle_min != 0 || fig->default_angle_max != 0;
}

glint_result glint_figure_check(const glint_figure *fig, const glint_figure_request *req,
                                glint_error *err)
{
    if (!fig || !req)
        return glint__fail(err, GLINT_ERR_INVALID, "no figure or request given");
    if (req->n_count && !req->n)
        return glint__fail(err, GLINT_ERR_INVALID, "%s: %zu exponents and no array", fig->name,
                           req->n_count);
    for (size_t i = 0; i < req->n_count; i++) {
        glint_result r = glint_lobe_check_exponent(req->n[i], err);
        if (r != GLINT_OK)
            return r;
    }
    if (req->n_count) {
        int differ = 0;
        for (size_t i = 1; i < req->n_count; i++)
            differ |= req->n[i] != req->n[0];
        if (fig->exponents == GLINT_FIGURE_N_ONE && req->n_count != 1)
            return glint__fail(err, GLINT_ERR_INVALID, "%s draws one n (%zu given)", fig->name,
                               req->n_count);
        if (fig->exponents == GLINT_FIGURE_N_LIST && req->n_count > GLINT_FIGURE_MAX_N)
            return glint__fail(err, GLINT_ERR_INVALID, "%s draws at most %d values of n (%zu given)",
                               fig->name, GLINT_FIGURE_MAX_N, req->n_count);
        if (fig->exponents == GLINT_FIGURE_N_SPAN && !differ)
            return glint__fail(err, GLINT_ERR_INVALID,
                               "%s sweeps n between the smallest and largest value given: it "
                               "needs two different values (got only %g)",
                               fig->name, req->n[0]);
    }
    if (fig->build == entry_fixed_error)
        for (size_t i = 0; i < req->n_count; i++)
            if (!(req->n[i] >= GLINT_FIXED_MIN_EXPONENT && req->n[i] <= GLINT_FIXED_MAX_EXPONENT) ||
                req->n[i] != floor(req->n[i]))
                return glint__fail(err, GLINT_ERR_DOMAIN,
                                   "%s: n = %g: the integer forms take whole exponents from %u "
                                   "to %u",
                                   fig->name, req->n[i], GLINT_FIXED_MIN_EXPONENT,
                                   GLINT_FIXED_MAX_EXPONENT);
    if (req->model_count && !req->models)
        return glint__fail(err, GLINT_ERR_INVALID, "%s: %zu models and no array", fig->name,
                           req->model_count);
    for (size_t i = 0; i < req->model_count; i++)
        if (!req->models[i] || !req->models[i]->f64)
            return glint__fail(err, GLINT_ERR_INVALID, "%s: model %zu is NULL", fig->name, i);
    for (size_t i = 0; fig->build == entry_fixed_error && i < req->model_count; i++) {
        glint_fixed_form form;
        if (!is_reference(req->models[i]) &&
            glint_fixed_form_of(req->models[i], GLINT_FIXED_DIVIDE, &form, err) != GLINT_OK) {
            char why[sizeof err->message];
            snprintf(why, sizeof why, "%s", err->message);
            return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s: %s", fig->name, why);
        }
    }
    if (req->model_count + 1 > GLINT_FIGURE_MAX_MODELS)
        return glint__fail(err, GLINT_ERR_INVALID, "%s draws at most %d models (%zu given)",
                           fig->name, GLINT_FIGURE_MAX_MODELS - 1, req->model_count);
    if (req->angle_min != 0 || req->angle_max != 0) {
        if (!has_angle_axis(fig))
            return glint__fail(err, GLINT_ERR_INVALID,
                               "%s has no angle axis: it takes no angle range", fig->name);
        if (!(req->angle_min >= 0 && req->angle_min < req->angle_max && req->angle_max <= 90))
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "angle range %g:%g is not within 0 <= A < B <= 90 degrees",
                               req->angle_min, req->angle_max);
    }
    return GLINT_OK;
}

/* The figures against the angle draw the models' values as they are: a
 * curve through inf or NaN would be drawn as a plunge or a spike. So every
 * model must be finite at every n on every 1/1024th of [0, 1], as the
 * renderer checks, and at every angle the figure samples (the sweeps'
 * metrics refuse such a model themselves). */
static glint_result check_finite_curves(const job *j, glint_error *err)
{
    enum { STEPS = 1024 };
    size_t count = glint_figure_angles(j->lo, j->hi, j->n_hi, NULL, 0);
    double *c = malloc((STEPS + 1 + count) * sizeof *c);
    if (!c)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    for (int i = 0; i <= STEPS; i++)
        c[i] = (double)i / STEPS;
    glint_figure_angles(j->lo, j->hi, j->n_hi, c + STEPS + 1, count);
    for (size_t k = 0; k < count; k++)
        c[STEPS + 1 + k] = glint_cos_deg(c[STEPS + 1 + k]);
    glint_result r = GLINT_OK;
    for (size_t mi = 0; mi < j->model_count && r == GLINT_OK; mi++) {
        const glint_model *m = j->models[mi];
        for (size_t ni = 0; ni < j->n_count && r == GLINT_OK; ni++)
            for (size_t k = 0; k < STEPS + 1 + count; k++) {
                double y = m->f64(m, c[k], j->n[ni]);
                if (isfinite(y))
                    continue;
                r = glint__fail(err, GLINT_ERR_NOT_FINITE, "%s: n = %.9g gives %s at c = %.9g",
                                m->name, j->n[ni], isnan(y) ? "NaN" : y > 0 ? "inf" : "-inf",
                                c[k]);
                break;
            }
    }
    free(c);
    return r;
}

static glint_result run_job(const glint_figure *fig, const glint_figure_request *req,
                            const char *path, job_fn fn, glint_error *err)
{
    glint_result r = glint_figure_check(fig, req, err);
    if (r != GLINT_OK)
        return r;
    job j = {.width = req->width, .height = req->height, .also = req->also_path};
    j.n = req->n_count ? req->n : fig->default_n;
    j.n_count = req->n_count ? req->n_count : fig->default_n_count;
    j.n_lo = j.n_hi = j.n[0];
    for (size_t i = 1; i < j.n_count; i++) {
        j.n_lo = fmin(j.n_lo, j.n[i]);
        j.n_hi = fmax(j.n_hi, j.n[i]);
    }
    /* The reference first, whatever models were asked for: every figure
     * compares with it. Then the request's, or the row's defaults. */
    const glint_model *asked[MAX_MODELS];
    size_t asked_count = 0;
    if (req->model_count) {
        for (size_t i = 0; i < req->model_count; i++)
            asked[asked_count++] = req->models[i];
    } else if (fig->default_models) {
        for (size_t i = 0; i < fig->default_model_count && asked_count < MAX_MODELS; i++)
            if (glint_model_find(fig->default_models[i]))
                asked[asked_count++] = glint_model_find(fig->default_models[i]);
    } else {
        for (size_t i = 0; i < glint_model_count() && asked_count < MAX_MODELS; i++)
            if (!(glint_model_at(i)->flags & GLINT_MODEL_FAMILY))
                asked[asked_count++] = glint_model_at(i);
    }
    j.models[j.model_count++] = glint_model_reference();
    for (size_t i = 0; i < asked_count && j.model_count < MAX_MODELS; i++) {
        int seen = 0;
        for (size_t k = 0; k < j.model_count; k++)
            seen |= j.models[k] == asked[i] || strcmp(j.models[k]->name, asked[i]->name) == 0;
        if (!seen)
            j.models[j.model_count++] = asked[i];
    }
    int given = req->angle_min != 0 || req->angle_max != 0;
    j.lo = given ? req->angle_min : fig->default_angle_min;
    j.hi = given ? req->angle_max : fig->default_angle_max;
    if (has_angle_axis(fig) && (r = check_finite_curves(&j, err)) != GLINT_OK)
        return r;
    return fn(&j, path, err);
}

glint_result glint_figure_flip_histogram_write(const float *values, size_t count, size_t bins,
                                               double mean, double median, const char *title,
                                               int width, int height, const char *path,
                                               glint_error *err)
{
    if (!values || count == 0 || bins < 2 || bins > 1000)
        return glint__fail(err, GLINT_ERR_INVALID, "flip histogram: nothing to draw");
    /* the outline of the bars: up and across at every edge, 2 bins + 2
     * points; then the mean and the median, two points each */
    size_t points = 2 * bins + 2;
    double *sum = calloc(bins, sizeof *sum), *xy = malloc((2 * points + 8) * sizeof *xy);
    if (!sum || !xy) {
        free(sum);
        free(xy);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
    }
    double total = 0;
    for (size_t i = 0; i < count; i++) {
        double v = values[i] > 1 ? 1 : values[i] >= 0 ? values[i] : 0;
        size_t b = (size_t)(v * (double)bins);
        sum[b < bins ? b : bins - 1] += v;
        total += v;
    }
    double *x = xy, *y = xy + points, top = 0;
    for (size_t b = 0; b < bins; b++) {
        double pct = total > 0 ? 100 * sum[b] / total : 0;
        top = fmax(top, pct);
        /* the bin's top left, then its top right */
        x[2 * b + 1] = (double)b / (double)bins;
        x[2 * b + 2] = (double)(b + 1) / (double)bins;
        y[2 * b + 1] = y[2 * b + 2] = pct;
    }
    x[0] = 0, y[0] = 0;
    x[points - 1] = 1, y[points - 1] = 0;
    top = top > 0 ? top * 1.08 : 1;
    double *lx = xy + 2 * points, *ly = lx + 4;
    lx[0] = lx[1] = mean, ly[0] = 0, ly[1] = top;
    lx[2] = lx[3] = median, ly[2] = 0, ly[3] = top;
    char mean_label[64], median_label[64];
    snprintf(mean_label, sizeof mean_label, "mean %.5f", mean);
    snprintf(median_label, sizeof median_label, "weighted median %.5f", median);
    glint_plot_series series[3] = {
        {.label = "weighted histogram", .x = x, .y = y, .count = points, .color = 0x3b528b},
        {.label = mean_label, .x = lx, .y = ly, .count = isfinite(mean) ? 2 : 0,
         .color = 0xb63679, .dash = GLINT_PLOT_DASHED},
        {.label = median_label, .x = lx + 2, .y = ly + 2, .count = isfinite(median) ? 2 : 0,
         .color = 0xfb8761, .dash = GLINT_PLOT_DOTTED},
    };
    glint_plot_figure fig = {.width = width, .height = height, .title = title, .panel_count = 1};
    fig.panels[0] = (glint_plot_panel){
        .x = {.label = "LDR-FLIP error", .min = 0, .max = 1},
        .y = {.label = "share of the summed error, %", .min = 0, .max = top},
        .series = series,
        .series_count = 3,
        .legend = GLINT_PLOT_LEGEND_TOP_RIGHT,
    };
    glint_result r = glint_plot_write(&fig, path, err);
    free(sum);
    free(xy);
    return r;
}
