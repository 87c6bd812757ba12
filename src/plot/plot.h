/* plot.h — the small plotting module behind `glint plot` and the report.
 *
 * A figure is plain data: one panel or several (side by side, stacked, or
 * in a grid of columns), each a cartesian panel (linear or log axes with
 * automatic "nice" ticks; lines, or points with markers and labels) or a
 * polar panel (a lobe drawn as BRDF Explorer draws it: the normal points up, the curve
 * is mirrored to both sides over γ in [-90°, 90°], radius circles and angle
 * spokes labelled in degrees). Every option struct is zero-is-default: a
 * zeroed field means "automatic" or "the usual". The same drawing code
 * writes PNG, SVG or PDF, chosen by the file's extension; sizes are pixels
 * (a PDF is one point per pixel, an SVG says px) and the fonts scale with
 * the figure.
 * Files are written atomically: a temporary file in the same folder, then
 * rename; a failure leaves neither the file nor the temporary behind.
 *
 *     #include <math.h>
 *     #include <stdio.h>
 *     #include "glint/lobe.h"
 *     #include "plot.h"
 *
 *     double x[91], y[91];
 *     for (int i = 0; i <= 90; i++) {
 *         x[i] = i;
 *         y[i] = pow(glint_cos_deg(i), 20.0);
 *     }
 *     glint_plot_series curve = {.label = "n = 20", .x = x, .y = y, .count = 91};
 *     glint_plot_figure fig = {
 *         .width = 1200, .height = 800, .title = "cos^n",
 *         .panel_count = 1,
 *         .panels[0] = {
 *             .x = {.label = "γ", .ticks = GLINT_PLOT_TICKS_DEGREES, .min = 0, .max = 90},
 *             .y = {.label = "f", .min = 0, .max = 1},
 *             .series = &curve, .series_count = 1,
 *         },
 *     };
 *     glint_error err;
 *     if (glint_plot_write(&fig, "lobe.svg", &err) != GLINT_OK)
 *         fprintf(stderr, "%s\n", err.message);
 *
 * The figure and everything it points to stay the caller's; nothing is kept
 * after a call returns. The module has no global state: calls on different
 * figures may run in parallel. Text uses cairo's toy font API ("DejaVu
 * Sans", falling back to whatever sans-serif face fontconfig picks).
 */
#ifndef GLINT_PLOT_H
#define GLINT_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"
#include "ticks.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GLINT_PLOT_DEFAULT_WIDTH 1200
#define GLINT_PLOT_DEFAULT_HEIGHT 800
#define GLINT_PLOT_MIN_SIZE 16    /* sides in pixels that glint_plot_write accepts */
#define GLINT_PLOT_MAX_SIZE 16384
#define GLINT_PLOT_MAX_PANELS 6

typedef enum glint_plot_format { GLINT_PLOT_PNG, GLINT_PLOT_SVG, GLINT_PLOT_PDF } glint_plot_format;

typedef enum glint_plot_dash {
    GLINT_PLOT_SOLID = 0,
    GLINT_PLOT_DASHED,
    GLINT_PLOT_DOTTED,
    GLINT_PLOT_DASH_DOT,
    GLINT_PLOT_NO_LINE /* the points alone: a scatter series, with a marker */
} glint_plot_dash;

/* A filled shape at every point of a series, in its colour, drawn over the
 * lines and whole where a point lies on the edge of the axes (points
 * outside them get none). */
typedef enum glint_plot_marker {
    GLINT_PLOT_MARKER_NONE = 0,
    GLINT_PLOT_MARKER_CIRCLE,
    GLINT_PLOT_MARKER_SQUARE,
    GLINT_PLOT_MARKER_DIAMOND,
    GLINT_PLOT_MARKER_TRIANGLE
} glint_plot_marker;

typedef enum glint_plot_legend {
    GLINT_PLOT_LEGEND_AUTO = 0, /* the corner where it covers the fewest curve points */
    GLINT_PLOT_LEGEND_TOP_RIGHT,
    GLINT_PLOT_LEGEND_TOP_LEFT,
    GLINT_PLOT_LEGEND_BOTTOM_RIGHT,
    GLINT_PLOT_LEGEND_BOTTOM_LEFT,
    GLINT_PLOT_LEGEND_NONE
} glint_plot_legend;

typedef enum glint_plot_panel_kind { GLINT_PLOT_CARTESIAN = 0, GLINT_PLOT_POLAR } glint_plot_panel_kind;

typedef struct glint_plot_axis {
    const char *label; /* NULL: none */
    glint_plot_scale scale;
    glint_plot_tick_format ticks;
    /* min < max: this range. Otherwise (zero, or min >= max): the series'
     * range, padded by 4% of its span on a linear axis (with from_zero, 0
     * is kept in the range and not padded past), widened to whole decades
     * on a log axis. */
    double min, max;
    int from_zero;
} glint_plot_axis;

/* One curve. Points with a NaN or infinite coordinate (or one <= 0 on a
 * log axis) break the line. A series with count 0 appears in the legend
 * only (a key for a colour or a line style). */
typedef struct glint_plot_series {
    const char *label;  /* the legend's text; NULL: not in the legend */
    const double *x;    /* polar panels: the angle γ in degrees from the normal */
    const double *y;    /* polar panels: the radius */
    size_t count;
    uint32_t color;     /* 0xRRGGBB; 0 is black */
    glint_plot_dash dash;
    double width;       /* line width relative to the figure's usual one; 0: 1 */
    glint_plot_marker marker;
    double marker_size; /* relative to the usual marker; 0: 1 */
    /* Cartesian panels: a text beside each point that has one
     * (point_labels[i]; NULL, or a NULL entry: none), in a darker shade of
     * the colour, placed by glint_plot_place_labels among the panel's
     * markers, its legend and the labels placed before it; one set away
     * from its point is joined to it by a thin line. */
    const char *const *point_labels;
} glint_plot_series;

typedef struct glint_plot_panel {
    glint_plot_panel_kind kind;
    const char *title; /* NULL: none */
    /* Cartesian: both axes. Polar: y is the radius axis, linear, from 0 to
     * y.max when that is > 0, else to the largest radius rounded up to a
     * tick; x is ignored. */
    glint_plot_axis x, y;
    const glint_plot_series *series;
    size_t series_count;
    glint_plot_legend legend;
    /* Polar: 0 draws each series and its mirror image at γ = 0 (give γ in
     * [0, 90]); 1 draws the series as given, γ in [-90, 90]. */
    int polar_one_sided;
} glint_plot_panel;

typedef struct glint_plot_figure {
    int width, height;  /* pixels; 0: GLINT_PLOT_DEFAULT_WIDTH x _HEIGHT */
    const char *title;  /* NULL: none */
    glint_plot_panel panels[GLINT_PLOT_MAX_PANELS];
    size_t panel_count; /* 1 to GLINT_PLOT_MAX_PANELS (side by side); 0 counts as 1 */
    int stacked;        /* 1: the panels one above the other, each the full width */
    /* > 0: the panels in a grid of this many columns, row by row, every
     * cell the same size (stacked is then ignored); 0: as stacked says */
    int columns;
} glint_plot_figure;

/* The format named by path's extension (.png, .svg, .pdf, any case);
 * GLINT_ERR_UNSUPPORTED with a message naming the file and the extension
 * otherwise. */
glint_result glint_plot_format_from_path(const char *path, glint_plot_format *out,
                                         glint_error *err);

/* Draws fig and writes it to path in the format of path's extension.
 * GLINT_ERR_INVALID for an inconsistent figure (a side outside
 * [GLINT_PLOT_MIN_SIZE, GLINT_PLOT_MAX_SIZE], more than
 * GLINT_PLOT_MAX_PANELS panels, a negative column count, a
 * series with points but no arrays, a log polar axis), GLINT_ERR_UNSUPPORTED
 * for an unknown extension, GLINT_ERR_IO when the file cannot be written.
 * Every message names the file. */
glint_result glint_plot_write(const glint_plot_figure *fig, const char *path, glint_error *err);

/* The ticks the drawing marks and how it labels them: ticks.h. */

/* ---- labels beside points ---- */

typedef struct glint_plot_box {
    double x, y, w, h; /* pixels: the top-left corner and the size */
} glint_plot_box;

typedef struct glint_plot_label_place {
    double x, y;   /* in: the point */
    double w, h;   /* in: the label's size */
    double gap;    /* in: from the point to the label's nearest side when beside it */
    glint_plot_box box; /* out: where the label goes */
    int moved;     /* out: 1 when it is set away from its point (a line joins them) */
} glint_plot_label_place;

/* Places each label in turn at the first of the positions around its point
 * (right, left, above, below, then the four corners, each `gap` from the
 * point; then the same ring farther out, four times, each a label's height
 * and a fifth farther) whose box overlaps no label placed before it, no
 * obstacle (the markers, squares along the lines, the legend) and lies
 * inside bounds (less than a square pixel in all counts as none), and
 * where the line that joins a label set away to its point crosses no
 * other label (nor such a line the label); where no position is clear, at
 * the one that overlaps least (area outside bounds counts twice), and of
 * those the one whose joining lines cross labels least. Returns how many
 * labels overlap something (a crossing line is not counted). Plain
 * arithmetic, no drawing. */
size_t glint_plot_place_labels(glint_plot_label_place *labels, size_t count,
                               const glint_plot_box *obstacles, size_t obstacle_count,
                               glint_plot_box bounds);

#ifdef __cplusplus
}
#endif

#endif
