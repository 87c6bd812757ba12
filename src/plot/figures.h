/* figures.h — the figures of docs/ARCHITECTURE.md (section Figures), one table row each.
 *
 * A row names a figure, says what it shows and which figure of the seed
 * paper it redraws, and gives its defaults: the exponents, the models and
 * the range of angles. Its build function turns a request (any field left
 * zero takes the row's default) into a glint_plot_figure and writes it.
 * Every figure takes the models' names, colours and curves from the models
 * themselves (any glint_model: a row of the table or a formula); the
 * reference (phong) is always drawn, first, whichever models are asked
 * for, solid and a little thicker (but in fixed-error, which draws the
 * integer forms of its models, in their colours, and their errors against
 * the reference). A
 * figure with one curve per model draws each in its table colour; one with
 * a curve per (model, n) (lobe, approx) gives each n a colour and each
 * model a line style, with a black key per model in the legend.
 *
 *     #include <stdio.h>
 *     #include "figures.h"
 *
 *     const glint_figure *fig;
 *     glint_error err;
 *     double n[] = {10, 100};
 *     glint_figure_request req = {.n = n, .n_count = 2, .width = 1200, .height = 800};
 *     if (glint_figure_lookup("approx", &fig, &err) != GLINT_OK ||
 *         glint_figure_check(fig, &req, &err) != GLINT_OK ||
 *         fig->build(fig, &req, "approx.svg", &err) != GLINT_OK)
 *         fprintf(stderr, "%s\n", err.message);
 *
 * The table's rows are static. A build function allocates what it samples
 * and frees it before it returns; nothing is kept between calls.
 */
#ifndef GLINT_FIGURES_H
#define GLINT_FIGURES_H

#include <stddef.h>
#include <stdint.h>

#include "glint/analysis.h"
#include "glint/fixed.h"
#include "glint/lobe.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a figure does with the exponents it is given. */
typedef enum glint_figure_exponents {
    GLINT_FIGURE_N_LIST, /* one curve per n (up to GLINT_FIGURE_MAX_N) */
    GLINT_FIGURE_N_ONE,  /* exactly one n */
    GLINT_FIGURE_N_SPAN  /* the smallest and largest n bound a sweep (log-spaced) */
} glint_figure_exponents;

#define GLINT_FIGURE_MAX_N 12
#define GLINT_FIGURE_MAX_MODELS 24 /* the reference included */
#define GLINT_FIGURE_SWEEP_POINTS 200 /* exponents in an N_SPAN figure's sweep, about */

/* Zero fields take the row's defaults. */
typedef struct glint_figure_request {
    const double *n; /* n_count exponents, each finite and > 0 */
    size_t n_count;
    const glint_model *const *models; /* model_count models (any: rows or formulas) */
    size_t model_count;
    double angle_min, angle_max; /* degrees, 0 <= min < max <= 90; both 0: default */
    int width, height;           /* pixels; 0: GLINT_PLOT_DEFAULT_WIDTH x _HEIGHT */
    /* NULL, or a second file of the same figure (its format by its
     * extension: the PNG and the SVG of a report), the data computed once
     * for both */
    const char *also_path;
} glint_figure_request;

typedef struct glint_figure glint_figure;

/* Writes the figure for req to path (format by extension); req must have
 * passed glint_figure_check. Errors as glint_plot_write's. */
typedef glint_result (*glint_figure_build_fn)(const glint_figure *fig,
                                              const glint_figure_request *req, const char *path,
                                              glint_error *err);

struct glint_figure {
    const char *name;    /* "epi-error" */
    const char *summary; /* one line */
    int paper_figure;    /* the seed paper's figure it redraws; 0: none */
    glint_figure_exponents exponents;
    const double *default_n; /* N_SPAN: the span's two ends */
    size_t default_n_count;
    /* the table's rows by name; NULL with count 0: every row but the
     * families, in table order */
    const char *const *default_models;
    size_t default_model_count;
    /* degrees; both 0: the figure has no angle axis (and takes no range) */
    double default_angle_min, default_angle_max;
    glint_figure_build_fn build;
};

size_t glint_figure_count(void);
const glint_figure *glint_figure_get(size_t index); /* NULL if out of range */
const glint_figure *glint_figure_find(const char *name); /* NULL if unknown */
/* As glint_figure_find, with a message that lists the valid names. */
glint_result glint_figure_lookup(const char *name, const glint_figure **out, glint_error *err);

/* GLINT_OK if req suits the figure: every n finite and > 0 and as many as
 * the row's exponents allow (N_SPAN: at least two different values), every
 * model in the table, the angles 0 <= min < max <= 90 and only where the
 * figure has an angle axis, at most GLINT_FIGURE_MAX_MODELS models in all.
 * GLINT_ERR_DOMAIN / _INVALID with a message naming the value otherwise. Sizes are glint_plot_write's
 * to check. */
glint_result glint_figure_check(const glint_figure *fig, const glint_figure_request *req,
                                glint_error *err);

/* The angles, in degrees, at which an angle figure samples its curves over
 * [lo, hi] when the narrowest lobe has exponent n_max: evenly spaced, and
 * 40 to an epicenter width (cos^n_max = 0.6) near γ = 0, where the lobe is
 * narrow. Writes at most cap values in increasing order and returns how
 * many there are. */
size_t glint_figure_angles(double lo, double hi, double n_max, double *out, size_t cap);

/* The exponents fixed-error measures over [lo, hi] (whole, in [1, 4096]):
 * every n up to 20, then about 30 a decade, rounded to whole numbers,
 * increasing, hi included. Writes at most cap and returns how many there
 * are; 0 for a bad span. */
size_t glint_figure_fixed_exponents(uint32_t lo, uint32_t hi, uint32_t *out, size_t cap);

/* fixed-error drawn from measurements made elsewhere (the report's, so
 * that it measures once): forms[i], whose float model is models[i] (NULL
 * for lut256: grey, by its entry width), at n[j] (increasing) measured in
 * error[i * n_count + j]. GLINT_ERR_INVALID for missing arrays, no forms or
 * fewer than two n; otherwise as glint_plot_write. */
typedef struct glint_figure_fixed_data {
    const glint_fixed_form *forms;
    const glint_model *const *models;
    size_t form_count;
    const uint32_t *n;
    size_t n_count;
    const glint_fixed_error *error;
} glint_figure_fixed_data;
glint_result glint_figure_fixed_error_write(const glint_figure_fixed_data *d, int width,
                                            int height, const char *path, glint_error *err);

/* ---- cost against error (the report's section "On a GPU") ---- */

/* The points (x[i], y[i]) that no other point dominates (lower is better
 * on both: a point is dominated by one no higher on either and lower on
 * one), ordered by x increasing (so y decreasing), into front (count
 * entries at most); returns how many. A point with a NaN is left out. */
size_t glint_figure_pareto_front(const double *x, const double *y, size_t count, size_t *front);

/* Where the cost figure draws an error of 0 (and any below it) on its log
 * axis: the decade below the smallest positive error of count, but no
 * lower than 1e-7 (1e-7 when none is positive). */
double glint_figure_error_floor(const double *error, size_t count);

/* What each model costs on each of several targets against its error: a
 * panel per target (three to a row), the models as points in their
 * colours with their names, the reference a diamond named "NAME (pow)",
 * each panel's Pareto front (glint_figure_pareto_front) a step line; the
 * cost on a linear axis, the error on a log axis on which 0 lies at
 * glint_figure_error_floor, the axis's lower edge. */
typedef struct glint_figure_cost_data {
    const glint_model *const *models; /* the reference may be among them */
    size_t model_count;
    const double *error;   /* [model]: its error (max_abs at error_n), >= 0 */
    double error_n;
    size_t panel_count;    /* 1 to GLINT_FIGURE_MAX_COST_PANELS */
    const char *const *panel_titles; /* [panel] */
    const double *cost;    /* [panel * model_count + model]: cycles per evaluation */
} glint_figure_cost_data;
#define GLINT_FIGURE_MAX_COST_PANELS 6
/* GLINT_ERR_INVALID for missing arrays, no models or panels, too many of
 * either (at most GLINT_FIGURE_MAX_MODELS * GLINT_FIGURE_MAX_N models), an
 * error below 0 or not finite; otherwise as glint_plot_write. */
glint_result glint_figure_cost_error_write(const glint_figure_cost_data *d, int width, int height,
                                           const char *path, glint_error *err);

/* ---- FLIP against n (the report's renders) ---- */

/* Each model's FLIP mean against the reference's render, against n on a
 * log axis, a panel per scene (two to a row), the models as lines with a
 * marker at each n, in their colours; the reference, if among them, is
 * left out (its FLIP against itself is 0). The FLIP axis is logarithmic:
 * the values span decades. A value that is not > 0 breaks its line. */
typedef struct glint_figure_flip_n_data {
    const glint_model *const *models;
    size_t model_count;
    const double *n; /* n_count exponents, increasing, > 0 */
    size_t n_count;
    size_t panel_count; /* 1 to GLINT_FIGURE_MAX_COST_PANELS */
    const char *const *panel_titles; /* [panel] */
    const double *flip; /* [(panel * n_count + j) * model_count + model] */
} glint_figure_flip_n_data;
/* GLINT_ERR_INVALID for missing arrays, no models, panels or n, too many
 * (as glint_figure_cost_error_write), or n not increasing and > 0;
 * otherwise as glint_plot_write. */
glint_result glint_figure_flip_n_write(const glint_figure_flip_n_data *d, int width, int height,
                                       const char *path, glint_error *err);

/* FLIP's weighted histogram, as its users know it: the values of a FLIP
 * map (count of them, each in [0, 1]) in `bins` equal bins over [0, 1],
 * each bin's height the sum of the values in it (each pixel weighted by
 * its error), as a percentage of the sum of all; the mean and the
 * weighted median (given, from glint_flip_stats_of) as vertical lines.
 * GLINT_ERR_INVALID for no values or bins outside [2, 1000]; otherwise as
 * glint_plot_write. */
glint_result glint_figure_flip_histogram_write(const float *values, size_t count, size_t bins,
                                               double mean, double median, const char *title,
                                               int width, int height, const char *path,
                                               glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
