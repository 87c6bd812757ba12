/* The plotting module: layout, ticks, drawing with cairo, and the atomic
 * write of PNG, SVG and PDF files. */
#define _POSIX_C_SOURCE 200809L /* strcasecmp */

#include "plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../common/error.h"
#include "../image/image.h"
#include "../io/atomic.h"

#define PI 3.14159265358979323846
#define FONT_FAMILY "DejaVu Sans"
#define MAX_TICKS 64

/* Colours of everything that is not a series. None is pure black, so that
 * black pixels in an image are the reference curve's. */
#define COLOR_TEXT 0x262626u
#define COLOR_AXIS 0x404040u
#define COLOR_GRID 0xE2E2E2u
#define COLOR_GRID_MINOR 0xF1F1F1u
#define COLOR_LEGEND_EDGE 0xC8C8C8u

/* ---- style: sizes that scale with the figure ---------------------------------- */

typedef struct style {
    double font_tick, font_label, font_title, font_figure_title;
    double line;       /* a series of width 1 */
    double thin;       /* grid, frame */
    double tick_len, pad;
} style;

static style make_style(int width, int height)
{
    double u = fmin(width / 1200.0, height / 800.0);
    style s = {
        .font_tick = fmax(6.5, 15.0 * u),
        .font_label = fmax(7.0, 17.0 * u),
        .font_title = fmax(7.5, 18.0 * u),
        .font_figure_title = fmax(8.0, 21.0 * u),
        /* at least 1.5 px: every curve covers whole pixels in its own colour */
        .line = fmax(1.5, 2.0 * u),
        .thin = fmax(0.5, 1.0 * u),
        .tick_len = fmax(2.0, 6.0 * u),
        .pad = fmax(2.0, 8.0 * u),
    };
    return s;
}

typedef struct rect {
    double x, y, w, h;
} rect;

static void set_color(cairo_t *cr, uint32_t rgb)
{
    cairo_set_source_rgb(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                         (rgb & 0xff) / 255.0);
}

/* ---- text ------------------------------------------------------------------------ */

typedef enum v_anchor { V_TOP, V_MIDDLE, V_BASELINE } v_anchor;

static void set_font(cairo_t *cr, double size, int bold)
{
    cairo_select_font_face(cr, FONT_FAMILY, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

static double text_width(cairo_t *cr, const char *s)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    return e.x_advance;
}

/* The height of a digit in the current font: the reference for centring. */
static double digit_height(cairo_t *cr)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, "0", &e);
    return e.height;
}

/* Sets the font at `size`, or smaller where the text would be wider than
 * max_width (long titles on small figures). */
static void set_font_fitting(cairo_t *cr, const char *s, double size, int bold, double max_width)
{
    set_font(cr, size, bold);
    double w = text_width(cr, s);
    if (w > max_width && max_width > 0)
        set_font(cr, size * max_width / w, bold);
}

/* Text at (x, y): ax 0 / 0.5 / 1 puts x at its left, centre or right. */
static void text_at(cairo_t *cr, double x, double y, const char *s, double ax, v_anchor ay)
{
    double h = digit_height(cr);
    double base = ay == V_TOP ? y + h : ay == V_MIDDLE ? y + h / 2 : y;
    cairo_move_to(cr, x - ax * text_width(cr, s), base);
    cairo_show_text(cr, s);
}

/* Text rotated a quarter turn counter-clockwise, centred on (x, y). */
static void text_vertical(cairo_t *cr, double x, double y, const char *s)
{
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -PI / 2);
    text_at(cr, 0, 0, s, 0.5, V_MIDDLE);
    cairo_restore(cr);
}

/* ---- axes and the data-to-pixel map ------------------------------------------------ */

typedef struct axis_map {
    glint_plot_scale scale;
    double lo, hi; /* data */
    double p0, p1; /* pixels at lo and hi */
} axis_map;

static int axis_value_ok(glint_plot_scale scale, double v)
{
    return isfinite(v) && (scale != GLINT_PLOT_LOG || v > 0);
}

static double axis_t(const axis_map *a, double v)
{
    if (a->scale == GLINT_PLOT_LOG)
        return (log10(v) - log10(a->lo)) / (log10(a->hi) - log10(a->lo));
    return (v - a->lo) / (a->hi - a->lo);
}

static double axis_px(const axis_map *a, double v)
{
    return a->p0 + axis_t(a, v) * (a->p1 - a->p0);
}

/* The axis's range from its settings and the panel's data (see plot.h). */
static void axis_range(const glint_plot_axis *axis, const glint_plot_panel *panel, int use_y,
                       double *lo, double *hi)
{
    if (isfinite(axis->min) && isfinite(axis->max) && axis->min < axis->max &&
        (axis->scale != GLINT_PLOT_LOG || axis->min > 0)) {
        *lo = axis->min;
        *hi = axis->max;
        return;
    }
    double dmin = INFINITY, dmax = -INFINITY;
    for (size_t s = 0; s < panel->series_count; s++) {
        const glint_plot_series *ser = &panel->series[s];
        const double *v = use_y ? ser->y : ser->x;
        for (size_t i = 0; i < ser->count; i++)
            if (axis_value_ok(axis->scale, v[i])) {
                dmin = fmin(dmin, v[i]);
                dmax = fmax(dmax, v[i]);
            }
    }
    if (axis->scale == GLINT_PLOT_LOG) {
        if (!(dmin <= dmax)) {
            dmin = 1;
            dmax = 10;
        }
        *lo = pow(10.0, floor(log10(dmin) + 1e-9));
        *hi = pow(10.0, ceil(log10(dmax) - 1e-9));
        if (!(*lo < *hi))
            *hi = *lo * 10;
        return;
    }
    if (!(dmin <= dmax)) {
        dmin = 0;
        dmax = 1;
    }
    if (axis->from_zero) {
        dmin = fmin(dmin, 0.0);
        dmax = fmax(dmax, 0.0);
    }
    if (dmin == dmax) {
        double half = dmin == 0 ? 0.5 : fabs(dmin) * 0.1;
        dmin -= half;
        dmax += half;
    }
    double pad = 0.04 * (dmax - dmin);
    *lo = axis->from_zero && dmin == 0 ? 0 : dmin - pad;
    *hi = axis->from_zero && dmax == 0 ? 0 : dmax + pad;
}

/* ---- panels -------------------------------------------------------------------------- */

typedef struct panel_geom {
    const glint_plot_panel *panel;
    rect plot;         /* cartesian: the axes' box; polar: the half disk's bounding box */
    axis_map x, y;     /* cartesian */
    double cx, cy;     /* polar: the centre (on the surface line) */
    double radius;     /* polar: in pixels */
    double rmax;       /* polar: the data radius at the outer circle */
} panel_geom;

/* Keeps far-off points finite for cairo's fixed-point paths; only points
 * far outside the clip are moved. */
static double clamp_px(double v)
{
    return fmax(-1e5, fmin(1e5, v));
}

static int to_pixel(const panel_geom *g, double x, double y, double *px, double *py)
{
    if (g->panel->kind == GLINT_PLOT_POLAR) {
        if (!isfinite(x) || !isfinite(y))
            return 0;
        double r = fmax(y, 0.0) / g->rmax * g->radius, th = x * PI / 180.0;
        *px = clamp_px(g->cx + r * sin(th));
        *py = clamp_px(g->cy - r * cos(th));
        return 1;
    }
    if (!axis_value_ok(g->x.scale, x) || !axis_value_ok(g->y.scale, y))
        return 0;
    *px = clamp_px(axis_px(&g->x, x));
    *py = clamp_px(axis_px(&g->y, y));
    return 1;
}

/* Calls fn for each pixel point of a series in drawing order; `move` is 1
 * where the line starts again (the first point, and after a break). */
typedef void (*point_fn)(void *ctx, double px, double py, int move);

static void walk_series(const panel_geom *g, const glint_plot_series *s, point_fn fn, void *ctx)
{
    int mirror = g->panel->kind == GLINT_PLOT_POLAR && !g->panel->polar_one_sided;
    int move = 1;
    for (int pass = mirror ? 0 : 1; pass < 2; pass++)
        for (size_t k = 0; k < s->count; k++) {
            size_t i = pass == 0 ? s->count - 1 - k : k;
            double px, py;
            if (to_pixel(g, pass == 0 ? -s->x[i] : s->x[i], s->y[i], &px, &py)) {
                fn(ctx, px, py, move);
                move = 0;
            } else {
                move = 1;
            }
        }
}

static void path_point(void *ctx, double px, double py, int move)
{
    cairo_t *cr = ctx;
    if (move)
        cairo_move_to(cr, px, py);
    else
        cairo_line_to(cr, px, py);
}

static void set_dash(cairo_t *cr, glint_plot_dash dash, double unit)
{
    /* a dot is a zero-length dash with round caps; dash-dot has a short dash
     * for its dot, so that it reads apart from dashed */
    static const double dashed[] = {6, 4}, dotted[] = {0, 2.6}, dash_dot[] = {6, 3, 0.8, 3};
    const double *pattern = NULL;
    int count = 0;
    switch (dash) {
    case GLINT_PLOT_SOLID:
    case GLINT_PLOT_NO_LINE: break;
    case GLINT_PLOT_DASHED: pattern = dashed, count = 2; break;
    case GLINT_PLOT_DOTTED: pattern = dotted, count = 2; break;
    case GLINT_PLOT_DASH_DOT: pattern = dash_dot, count = 4; break;
    }
    double scaled[4];
    for (int i = 0; i < count; i++)
        scaled[i] = pattern[i] * unit;
    cairo_set_dash(cr, scaled, count, 0);
}

static double series_width(const style *st, const glint_plot_series *s)
{
    return st->line * (s->width > 0 ? s->width : 1.0);
}

static void stroke_style(cairo_t *cr, const style *st, const glint_plot_series *s)
{
    set_color(cr, s->color);
    cairo_set_line_width(cr, series_width(st, s));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    set_dash(cr, s->dash, fmax(st->line, series_width(st, s) * 0.75));
}

static void draw_series(cairo_t *cr, const style *st, const panel_geom *g)
{
    for (size_t i = 0; i < g->panel->series_count; i++) {
        const glint_plot_series *s = &g->panel->series[i];
        if (s->count == 0 || s->dash == GLINT_PLOT_NO_LINE)
            continue;
        cairo_new_path(cr);
        walk_series(g, s, path_point, cr);
        stroke_style(cr, st, s);
        cairo_stroke(cr);
    }
    cairo_set_dash(cr, NULL, 0, 0);
}

static void line(cairo_t *cr, double x0, double y0, double x1, double y1)
{
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
}

/* ---- markers ------------------------------------------------------------------------- */

/* The radius of a series' marker: half the side of its square. */
static double marker_radius(const style *st, const glint_plot_series *s)
{
    return st->line * 2.5 * (s->marker_size > 0 ? s->marker_size : 1.0);
}

/* A marker centred on (x, y): filled in the series' colour, edged in white
 * so that markers on one another stay apart. */
static void draw_marker(cairo_t *cr, const style *st, const glint_plot_series *s, double x,
                        double y)
{
    double r = marker_radius(st, s);
    cairo_new_path(cr);
    switch (s->marker) {
    case GLINT_PLOT_MARKER_NONE: return;
    case GLINT_PLOT_MARKER_CIRCLE: cairo_arc(cr, x, y, r, 0, 2 * PI); break;
    case GLINT_PLOT_MARKER_SQUARE:
        cairo_rectangle(cr, x - r * 0.9, y - r * 0.9, r * 1.8, r * 1.8);
        break;
    case GLINT_PLOT_MARKER_DIAMOND:
        r *= 1.3;
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    case GLINT_PLOT_MARKER_TRIANGLE:
        r *= 1.25;
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x + r * 0.866, y + r * 0.5);
        cairo_line_to(cr, x - r * 0.866, y + r * 0.5);
        cairo_close_path(cr);
        break;
    }
    set_color(cr, s->color);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, st->thin);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
}

/* On a cartesian panel, the points inside the axes' range, edges included
 * (a part in 1e-9 of the range beyond them too: rounding); on a polar one,
 * every finite point. */
static int point_shown(const panel_geom *g, double x, double y, double *px, double *py)
{
    if (!to_pixel(g, x, y, px, py))
        return 0;
    if (g->panel->kind == GLINT_PLOT_POLAR)
        return 1;
    double tx = axis_t(&g->x, x), ty = axis_t(&g->y, y);
    return tx >= -1e-9 && tx <= 1 + 1e-9 && ty >= -1e-9 && ty <= 1 + 1e-9;
}

static void draw_markers(cairo_t *cr, const style *st, const panel_geom *g)
{
    for (size_t i = 0; i < g->panel->series_count; i++) {
        const glint_plot_series *s = &g->panel->series[i];
        for (size_t k = 0; s->marker && k < s->count; k++) {
            double px, py;
            if (point_shown(g, s->x[k], s->y[k], &px, &py))
                draw_marker(cr, st, s, px, py);
        }
    }
}

/* ---- legend --------------------------------------------------------------------------- */

enum { CORNERS = 4 };

typedef struct legend_score {
    rect boxes[CORNERS];
    size_t hits[CORNERS];
    double last_x, last_y;
} legend_score;

static int inside(const rect *r, double x, double y)
{
    return x >= r->x && x <= r->x + r->w && y >= r->y && y <= r->y + r->h;
}

/* Counts points every 2 px along each segment inside each candidate box. */
static void score_point(void *ctx, double px, double py, int move)
{
    legend_score *sc = ctx;
    if (move) {
        sc->last_x = px;
        sc->last_y = py;
    }
    double dx = px - sc->last_x, dy = py - sc->last_y;
    double len = sqrt(dx * dx + dy * dy);
    size_t steps = (size_t)fmin(ceil(len / 2.0), 1e5);
    for (size_t k = move ? 0 : 1; k <= steps; k++) {
        double t = steps ? (double)k / (double)steps : 0.0;
        double x = sc->last_x + t * dx, y = sc->last_y + t * dy;
        for (int c = 0; c < CORNERS; c++)
            sc->hits[c] += (size_t)inside(&sc->boxes[c], x, y);
        if (!steps)
            break;
    }
    sc->last_x = px;
    sc->last_y = py;
}

/* A scatter series is scored point by point, not along the lines between. */
static void score_series(const panel_geom *g, const glint_plot_series *s, legend_score *sc)
{
    if (s->dash != GLINT_PLOT_NO_LINE) {
        walk_series(g, s, score_point, sc);
        return;
    }
    for (size_t k = 0; k < s->count; k++) {
        double px, py;
        if (point_shown(g, s->x[k], s->y[k], &px, &py))
            score_point(sc, px, py, 1);
    }
}

/* The legend, in *box (w = 0: none). */
static void draw_legend(cairo_t *cr, const style *st, const panel_geom *g, const rect *area,
                        rect *box)
{
    const glint_plot_panel *p = g->panel;
    *box = (rect){0, 0, 0, 0};
    if (p->legend == GLINT_PLOT_LEGEND_NONE)
        return;
    set_font(cr, st->font_tick, 0);
    size_t entries = 0;
    double text_w = 0;
    for (size_t i = 0; i < p->series_count; i++)
        if (p->series[i].label) {
            entries++;
            text_w = fmax(text_w, text_width(cr, p->series[i].label));
        }
    if (!entries)
        return;
    double row = st->font_tick * 1.45, swatch = st->font_tick * 2.6, inner = st->pad * 0.9;
    double w = inner + swatch + st->pad * 0.8 + text_w + inner;
    double h = inner * 2 + row * (double)entries - (row - st->font_tick);
    double m = st->pad;
    legend_score sc = {
        .boxes = {
            [0] = {area->x + area->w - m - w, area->y + m, w, h},     /* top right */
            [1] = {area->x + m, area->y + m, w, h},                   /* top left */
            [2] = {area->x + area->w - m - w, area->y + area->h - m - h, w, h}, /* bottom right */
            [3] = {area->x + m, area->y + area->h - m - h, w, h},     /* bottom left */
        },
    };
    int corner = 0;
    if (p->legend == GLINT_PLOT_LEGEND_AUTO) {
        for (int c = 0; c < CORNERS; c++) { /* keep a little air around the box */
            sc.boxes[c].x -= m / 2;
            sc.boxes[c].y -= m / 2;
            sc.boxes[c].w += m;
            sc.boxes[c].h += m;
        }
        for (size_t i = 0; i < p->series_count; i++)
            score_series(g, &p->series[i], &sc);
        for (int c = 1; c < CORNERS; c++)
            if (sc.hits[c] < sc.hits[corner])
                corner = c;
        sc.boxes[corner].x += m / 2;
        sc.boxes[corner].y += m / 2;
    } else {
        corner = (int)p->legend - (int)GLINT_PLOT_LEGEND_TOP_RIGHT;
    }
    rect b = {sc.boxes[corner].x, sc.boxes[corner].y, w, h};
    *box = b;

    cairo_rectangle(cr, b.x, b.y, b.w, b.h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    set_color(cr, COLOR_LEGEND_EDGE);
    cairo_set_line_width(cr, st->thin);
    cairo_stroke(cr);

    double y = b.y + inner + st->font_tick / 2;
    for (size_t i = 0; i < p->series_count; i++) {
        const glint_plot_series *s = &p->series[i];
        if (!s->label)
            continue;
        double x0 = b.x + inner;
        if (s->dash != GLINT_PLOT_NO_LINE) {
            cairo_move_to(cr, x0, y);
            cairo_line_to(cr, x0 + swatch, y);
            stroke_style(cr, st, s);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
        }
        if (s->marker)
            draw_marker(cr, st, s, x0 + swatch / 2, y);
        set_color(cr, COLOR_TEXT);
        text_at(cr, x0 + swatch + st->pad * 0.8, y, s->label, 0, V_MIDDLE);
        y += row;
    }
}

/* ---- labels beside points ------------------------------------------------------------- */

static double box_overlap(const glint_plot_box *a, const glint_plot_box *b)
{
    double w = fmin(a->x + a->w, b->x + b->w) - fmax(a->x, b->x);
    double h = fmin(a->y + a->h, b->y + b->h) - fmax(a->y, b->y);
    return w > 0 && h > 0 ? w * h : 0;
}

enum { LABEL_RINGS = 5, LABEL_SPOTS = 8 };

/* The length of the segment (x0, y0)-(x1, y1) inside box b (clipped as
 * Liang and Barsky do). */
static double segment_in_box(double x0, double y0, double x1, double y1, const glint_plot_box *b)
{
    double dx = x1 - x0, dy = y1 - y0, t0 = 0, t1 = 1;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {x0 - b->x, b->x + b->w - x0, y0 - b->y, b->y + b->h - y0};
    for (int k = 0; k < 4; k++) {
        if (p[k] == 0) {
            if (q[k] < 0)
                return 0;
            continue;
        }
        double t = q[k] / p[k];
        if (p[k] < 0)
            t0 = fmax(t0, t);
        else
            t1 = fmin(t1, t);
    }
    return t1 > t0 ? (t1 - t0) * sqrt(dx * dx + dy * dy) : 0;
}

/* The line that joins a label set away to its point: from `gap` out of the
 * point to the box's nearest edge; 0 when there is none. */
static int leader_of(const glint_plot_label_place *l, const glint_plot_box *b, double seg[4])
{
    double tx = fmax(b->x, fmin(l->x, b->x + b->w)), ty = fmax(b->y, fmin(l->y, b->y + b->h));
    double dx = tx - l->x, dy = ty - l->y, len = sqrt(dx * dx + dy * dy);
    if (len <= l->gap)
        return 0;
    seg[0] = l->x + dx * l->gap / len;
    seg[1] = l->y + dy * l->gap / len;
    seg[2] = tx;
    seg[3] = ty;
    return 1;
}

size_t glint_plot_place_labels(glint_plot_label_place *labels, size_t count,
                               const glint_plot_box *obstacles, size_t obstacle_count,
                               glint_plot_box bounds)
{
    size_t crowded = 0;
    for (size_t i = 0; i < count; i++) {
        glint_plot_label_place *l = &labels[i];
        /* the spot with the least overlap, and of those the least length of
         * joining lines across labels */
        double best = INFINITY, best_crossing = INFINITY;
        for (int ring = 0; ring < LABEL_RINGS && (best > 0 || best_crossing > 0); ring++) {
            /* the corners' boxes touch the point's square of side 2 gap at most */
            double d = l->gap + ring * l->h * 1.2, dd = fmax(d * 0.70710678118654752, l->gap);
            double w = l->w, h = l->h, x = l->x, y = l->y;
            const glint_plot_box spot[LABEL_SPOTS] = {
                {x + d, y - h / 2, w, h},       /* right */
                {x - d - w, y - h / 2, w, h},   /* left */
                {x - w / 2, y - d - h, w, h},   /* above */
                {x - w / 2, y + d, w, h},       /* below */
                {x + dd, y - dd - h, w, h},     /* above right */
                {x + dd, y + dd, w, h},         /* below right */
                {x - dd - w, y - dd - h, w, h}, /* above left */
                {x - dd - w, y + dd, w, h},     /* below left */
            };
            for (int k = 0; k < LABEL_SPOTS && (best > 0 || best_crossing > 0); k++) {
                const glint_plot_box *b = &spot[k];
                double score = 2 * (b->w * b->h - box_overlap(b, &bounds)), crossing = 0;
                double seg[4], other[4];
                int leader = ring > 0 && leader_of(l, b, seg);
                for (size_t j = 0; j < i; j++) {
                    score += box_overlap(b, &labels[j].box);
                    if (leader)
                        crossing += segment_in_box(seg[0], seg[1], seg[2], seg[3], &labels[j].box);
                    if (labels[j].moved && leader_of(&labels[j], &labels[j].box, other))
                        crossing += segment_in_box(other[0], other[1], other[2], other[3], b);
                }
                /* (a joining line may cross a marker or another line) */
                for (size_t j = 0; j < obstacle_count; j++)
                    score += box_overlap(b, &obstacles[j]);
                if (score < 1) /* under a pixel: rounding, not an overlap */
                    score = 0;
                if (crossing < 1)
                    crossing = 0;
                if (score < best || (score == best && crossing < best_crossing)) {
                    best = score;
                    best_crossing = crossing;
                    l->box = *b;
                    l->moved = ring > 0;
                }
            }
        }
        crowded += best > 0;
    }
    return crowded;
}

/* A series' colour, darker, for text on white. */
static uint32_t darker(uint32_t rgb)
{
    uint32_t out = 0;
    for (int shift = 16; shift >= 0; shift -= 8)
        out |= (uint32_t)lround(((rgb >> shift) & 0xff) * 0.62) << shift;
    return out;
}

/* What a label keeps off: boxes, grown as they come. */
typedef struct obstacles {
    glint_plot_box *box;
    size_t count, cap;
    int failed;
    /* lines: a square every `step` pixels along each, inside `within` */
    double step, half, last_x, last_y;
    glint_plot_box within;
} obstacles;

enum { MAX_OBSTACLES = 1 << 16 };

static void add_obstacle(obstacles *o, glint_plot_box b)
{
    if (o->count == o->cap) {
        size_t cap = o->cap ? 2 * o->cap : 64;
        glint_plot_box *grown = cap <= MAX_OBSTACLES ? realloc(o->box, cap * sizeof *grown) : NULL;
        if (!grown) {
            o->failed = 1;
            return;
        }
        o->box = grown;
        o->cap = cap;
    }
    o->box[o->count++] = b;
}

/* walk_series's callback: squares along the segments, where they lie in
 * the axes */
static void line_obstacle(void *ctx, double px, double py, int move)
{
    obstacles *o = ctx;
    if (!move) {
        double dx = px - o->last_x, dy = py - o->last_y;
        size_t steps = (size_t)fmin(ceil(sqrt(dx * dx + dy * dy) / o->step), 1e5);
        for (size_t k = 0; k <= steps && !o->failed; k++) {
            double t = steps ? (double)k / (double)steps : 0;
            double x = o->last_x + t * dx, y = o->last_y + t * dy;
            const glint_plot_box *w = &o->within;
            if (x >= w->x && x <= w->x + w->w && y >= w->y && y <= w->y + w->h)
                add_obstacle(o, (glint_plot_box){x - o->half, y - o->half, 2 * o->half,
                                                 2 * o->half});
        }
    }
    o->last_x = px;
    o->last_y = py;
}

/* The point labels of a cartesian panel, placed among its markers, its
 * lines, its legend (box, when it has one) and one another, inside the
 * axes. */
static void draw_point_labels(cairo_t *cr, const style *st, const panel_geom *g, const rect *legend)
{
    const glint_plot_panel *p = g->panel;
    size_t labelled = 0;
    for (size_t i = 0; i < p->series_count; i++)
        for (size_t k = 0; p->series[i].point_labels && k < p->series[i].count; k++)
            labelled += p->series[i].point_labels[k] != NULL;
    if (!labelled)
        return;
    glint_plot_box bounds = {g->plot.x, g->plot.y, g->plot.w, g->plot.h};
    obstacles o = {.step = 3 * st->thin, .half = st->thin, .within = bounds};
    glint_plot_label_place *place = calloc(labelled, sizeof *place);
    const char **text = calloc(labelled, sizeof *text);
    uint32_t *color = calloc(labelled, sizeof *color);
    set_font(cr, st->font_tick * 0.92, 0);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    double air = st->pad * 0.3; /* left and right of the text, inside its box */
    size_t n = 0;
    for (size_t i = 0; place && text && color && i < p->series_count; i++) {
        const glint_plot_series *s = &p->series[i];
        double r = s->marker ? marker_radius(st, s) * 1.3 : st->line;
        if (s->dash != GLINT_PLOT_NO_LINE && s->count > 1)
            walk_series(g, s, line_obstacle, &o);
        for (size_t k = 0; k < s->count; k++) {
            double px, py;
            if (!point_shown(g, s->x[k], s->y[k], &px, &py))
                continue;
            if (s->marker)
                add_obstacle(&o, (glint_plot_box){px - r, py - r, 2 * r, 2 * r});
            if (!s->point_labels || !s->point_labels[k])
                continue;
            text[n] = s->point_labels[k];
            color[n] = darker(s->color);
            place[n] = (glint_plot_label_place){.x = px, .y = py,
                                                .w = text_width(cr, text[n]) + 2 * air,
                                                .h = fe.ascent + fe.descent,
                                                .gap = r + st->pad * 0.35};
            n++;
        }
    }
    if (legend->w > 0)
        add_obstacle(&o, (glint_plot_box){legend->x, legend->y, legend->w, legend->h});
    if (!place || !text || !color || o.failed) /* out of memory: no labels */
        n = 0;
    glint_plot_place_labels(place, n, o.box, o.count, bounds);
    for (size_t i = 0; i < n; i++) {
        const glint_plot_box *b = &place[i].box;
        double seg[4];
        if (place[i].moved && leader_of(&place[i], b, seg)) { /* from the marker to the label */
            set_color(cr, COLOR_AXIS);
            cairo_set_line_width(cr, st->thin);
            line(cr, seg[0], seg[1], seg[2], seg[3]);
            cairo_stroke(cr);
        }
        set_color(cr, color[i]);
        cairo_move_to(cr, b->x + air, b->y + fe.ascent);
        cairo_show_text(cr, text[i]);
    }
    free(place), free(text), free(color), free(o.box);
}

/* ---- cartesian panels ---------------------------------------------------------------- */

typedef struct tick_set {
    double major[MAX_TICKS], minor[MAX_TICKS * 8];
    size_t major_count, minor_count;
    double step; /* linear: the distance between major ticks; log: 0 */
} tick_set;

static void make_ticks(const axis_map *a, glint_plot_tick_format format, size_t max_ticks,
                       tick_set *t)
{
    t->major_count = glint_plot_ticks(a->scale, format, a->lo, a->hi, max_ticks, t->major,
                                      MAX_TICKS);
    if (t->major_count > MAX_TICKS)
        t->major_count = MAX_TICKS;
    t->minor_count = glint_plot_minor_ticks(a->scale, a->lo, a->hi, t->major, t->major_count,
                                            t->minor, MAX_TICKS * 8);
    if (t->minor_count > MAX_TICKS * 8)
        t->minor_count = MAX_TICKS * 8;
    t->step = glint_plot_tick_step(a->scale, t->major, t->major_count);
}

static double widest_label(cairo_t *cr, const tick_set *t, glint_plot_tick_format format)
{
    double w = 0;
    char buf[64];
    for (size_t i = 0; i < t->major_count; i++)
        w = fmax(w, text_width(cr, glint_plot_tick_label(format, t->major[i], t->step, buf,
                                                         sizeof buf)));
    return w;
}

/* Vertical lines at xs and horizontal ones at ys across the plot area. */
static void grid_lines(cairo_t *cr, const panel_geom *g, uint32_t color, const double *xs,
                       size_t nx, const double *ys, size_t ny)
{
    rect a = g->plot;
    set_color(cr, color);
    for (size_t i = 0; i < nx; i++) {
        double x = axis_px(&g->x, xs[i]);
        line(cr, x, a.y, x, a.y + a.h);
    }
    for (size_t i = 0; i < ny; i++) {
        double y = axis_px(&g->y, ys[i]);
        line(cr, a.x, y, a.x + a.w, y);
    }
    cairo_stroke(cr);
}

static void draw_cartesian(cairo_t *cr, const style *st, const glint_plot_panel *p, rect area)
{
    panel_geom g = {.panel = p};
    double xlo, xhi, ylo, yhi;
    axis_range(&p->x, p, 0, &xlo, &xhi);
    axis_range(&p->y, p, 1, &ylo, &yhi);

    /* vertical layout first: it does not depend on the ticks */
    double title_h = p->title ? st->font_title * 1.3 + st->pad * 0.5 : 0;
    double xlabel_h = p->x.label ? st->font_label * 1.4 : 0;
    double xticks_h = st->tick_len + st->pad * 0.6 + st->font_tick * 1.1;
    double top = area.y + title_h + st->font_tick * 0.7;
    double bottom = area.y + area.h - xlabel_h - xticks_h;
    g.y = (axis_map){p->y.scale, ylo, yhi, bottom, top};
    tick_set yt, xt;
    set_font(cr, st->font_tick, 0);
    size_t ymax = (size_t)fmax(2, fmin(12, floor((bottom - top) / (st->font_tick * 2.4))));
    make_ticks(&g.y, p->y.ticks, ymax, &yt);

    double ylabel_w = p->y.label ? st->font_label * 1.5 : 0;
    double left = area.x + ylabel_w + widest_label(cr, &yt, p->y.ticks) + st->tick_len +
                  st->pad * 0.6;
    double right = area.x + area.w - st->font_tick * 1.6;
    g.x = (axis_map){p->x.scale, xlo, xhi, left, right};
    size_t xmax = (size_t)fmax(2, fmin(12, floor((right - left) / (st->font_tick * 3.2))));
    for (;;) { /* fewer ticks until their labels do not touch */
        make_ticks(&g.x, p->x.ticks, xmax, &xt);
        double need = (double)xt.major_count * (widest_label(cr, &xt, p->x.ticks) +
                                                st->font_tick * 1.2);
        if (need <= right - left || xmax <= 2)
            break;
        xmax--;
    }
    g.plot = (rect){left, top, right - left, bottom - top};

    /* grid */
    cairo_set_line_width(cr, st->thin);
    grid_lines(cr, &g, COLOR_GRID_MINOR, xt.minor, xt.minor_count, yt.minor, yt.minor_count);
    grid_lines(cr, &g, COLOR_GRID, xt.major, xt.major_count, yt.major, yt.major_count);
    /* the zero line of a linear axis that crosses zero, a shade darker */
    if (p->y.scale == GLINT_PLOT_LINEAR && ylo < 0 && yhi > 0) {
        set_color(cr, 0xB0B0B0u);
        double y = axis_px(&g.y, 0.0);
        line(cr, left, y, right, y);
        cairo_stroke(cr);
    }

    cairo_save(cr);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_clip(cr);
    draw_series(cr, st, &g);
    cairo_restore(cr);

    /* frame, ticks and their labels */
    set_color(cr, COLOR_AXIS);
    cairo_set_line_width(cr, st->thin);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    for (size_t i = 0; i < xt.major_count; i++) {
        double x = axis_px(&g.x, xt.major[i]);
        line(cr, x, bottom, x, bottom + st->tick_len);
    }
    for (size_t i = 0; i < xt.minor_count; i++) {
        double x = axis_px(&g.x, xt.minor[i]);
        line(cr, x, bottom, x, bottom + st->tick_len * 0.55);
    }
    for (size_t i = 0; i < yt.major_count; i++) {
        double y = axis_px(&g.y, yt.major[i]);
        line(cr, left - st->tick_len, y, left, y);
    }
    for (size_t i = 0; i < yt.minor_count; i++) {
        double y = axis_px(&g.y, yt.minor[i]);
        line(cr, left - st->tick_len * 0.55, y, left, y);
    }
    cairo_stroke(cr);
    draw_markers(cr, st, &g);

    set_color(cr, COLOR_TEXT);
    char buf[64];
    for (size_t i = 0; i < xt.major_count; i++)
        text_at(cr, axis_px(&g.x, xt.major[i]), bottom + st->tick_len + st->pad * 0.6,
                glint_plot_tick_label(p->x.ticks, xt.major[i], xt.step, buf, sizeof buf), 0.5,
                V_TOP);
    for (size_t i = 0; i < yt.major_count; i++)
        text_at(cr, left - st->tick_len - st->pad * 0.6, axis_px(&g.y, yt.major[i]),
                glint_plot_tick_label(p->y.ticks, yt.major[i], yt.step, buf, sizeof buf), 1,
                V_MIDDLE);
    if (p->x.label) {
        set_font_fitting(cr, p->x.label, st->font_label, 0, area.w);
        text_at(cr, (left + right) / 2, area.y + area.h - st->font_label * 0.3, p->x.label, 0.5,
                V_BASELINE);
    }
    if (p->y.label) {
        set_font_fitting(cr, p->y.label, st->font_label, 0, area.h);
        text_vertical(cr, area.x + st->font_label * 0.6, (top + bottom) / 2, p->y.label);
    }
    if (p->title) {
        set_font_fitting(cr, p->title, st->font_title, 1, area.w);
        text_at(cr, area.x + area.w / 2, area.y + st->font_title * 0.1, p->title, 0.5, V_TOP);
    }
    rect legend;
    draw_legend(cr, st, &g, &g.plot, &legend);
    draw_point_labels(cr, st, &g, &legend);
}

/* ---- polar panels ----------------------------------------------------------------------- */

/* The data radius at the outer circle: the axis's max when given, else the
 * largest radius rounded up to a tick, so that the outer circle is labelled. */
static double polar_radius_range(const glint_plot_axis *axis, const glint_plot_panel *p)
{
    if (isfinite(axis->max) && axis->max > 0)
        return axis->max;
    double dmax = 0;
    for (size_t s = 0; s < p->series_count; s++)
        for (size_t i = 0; i < p->series[s].count; i++)
            if (isfinite(p->series[s].y[i]))
                dmax = fmax(dmax, p->series[s].y[i]);
    if (!(dmax > 0))
        return 1;
    double ticks[MAX_TICKS];
    size_t count = glint_plot_ticks(GLINT_PLOT_LINEAR, axis->ticks, 0, dmax, 5, ticks, MAX_TICKS);
    if (count < 2)
        return dmax;
    double step = ticks[1] - ticks[0];
    return ceil(dmax / step - 1e-9) * step;
}

static void draw_polar(cairo_t *cr, const style *st, const glint_plot_panel *p, rect area)
{
    panel_geom g = {.panel = p};
    g.rmax = polar_radius_range(&p->y, p);

    set_font(cr, st->font_tick, 0);
    double title_h = p->title ? st->font_title * 1.3 + st->pad * 0.5 : 0;
    double side = text_width(cr, "−90°") + st->pad * 1.2;   /* angle labels left and right */
    double above = st->font_tick * 1.3 + st->pad;           /* the 0° label over the arc */
    double below = st->tick_len + st->pad * 0.6 + st->font_tick * 1.1 +
                   (p->y.label ? st->font_label * 1.4 : 0);
    double avail_h = area.h - title_h - above - below;
    g.radius = fmax(1.0, fmin((area.w - 2 * side) / 2, avail_h));
    g.cx = area.x + area.w / 2;
    g.cy = area.y + title_h + above + g.radius + (avail_h - g.radius) / 2;
    g.plot = (rect){g.cx - g.radius, g.cy - g.radius, 2 * g.radius, g.radius};

    /* radius circles at the ticks, the outer one at rmax */
    axis_map r = {GLINT_PLOT_LINEAR, 0, g.rmax, g.cx, g.cx + g.radius};
    tick_set rt;
    size_t rmax_ticks = (size_t)fmax(2, fmin(8, floor(g.radius / (st->font_tick * 2.6))));
    make_ticks(&r, p->y.ticks, rmax_ticks, &rt);
    cairo_set_line_width(cr, st->thin);
    set_color(cr, COLOR_GRID);
    for (size_t i = 0; i < rt.major_count; i++) {
        double rp = axis_px(&r, rt.major[i]) - g.cx;
        if (rp <= 0 || rp >= g.radius - 0.5)
            continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, g.cx, g.cy, rp, PI, 2 * PI);
    }
    cairo_stroke(cr);
    /* spokes every 15° where there is room, else every 30° */
    int spoke = g.radius >= st->font_tick * 14 ? 15 : 30;
    for (int a = -90 + spoke; a < 90; a += spoke) {
        double th = a * PI / 180.0;
        line(cr, g.cx, g.cy, g.cx + g.radius * sin(th), g.cy - g.radius * cos(th));
    }
    cairo_stroke(cr);

    cairo_save(cr);
    cairo_new_path(cr);
    cairo_arc(cr, g.cx, g.cy, g.radius, PI, 2 * PI);
    cairo_close_path(cr);
    cairo_clip(cr);
    draw_series(cr, st, &g);
    cairo_restore(cr);
    draw_markers(cr, st, &g);

    /* the outer circle and the surface line */
    set_color(cr, COLOR_AXIS);
    cairo_set_line_width(cr, st->thin);
    cairo_new_path(cr);
    cairo_arc(cr, g.cx, g.cy, g.radius, PI, 2 * PI);
    cairo_close_path(cr);
    for (size_t i = 0; i < rt.major_count; i++) { /* radius ticks below the surface line */
        double x = axis_px(&r, rt.major[i]);
        if (x > g.cx + g.radius + 0.5)
            continue;
        line(cr, x, g.cy, x, g.cy + st->tick_len);
    }
    cairo_stroke(cr);

    set_color(cr, COLOR_TEXT);
    char buf[64];
    for (int a = -90; a <= 90; a += spoke) {
        double th = a * PI / 180.0, d = g.radius + st->pad * 0.7;
        double x = g.cx + d * sin(th), y = g.cy - d * cos(th);
        glint_plot_tick_label(GLINT_PLOT_TICKS_DEGREES, a, spoke, buf, sizeof buf);
        /* labels sit outside the arc: anchored by the side facing the centre */
        double ax = 0.5 - 0.5 * sin(th);
        double ylift = digit_height(cr) * 0.5 * cos(th);
        text_at(cr, x, y - ylift, buf, ax, V_MIDDLE);
    }
    for (size_t i = 0; i < rt.major_count; i++) {
        double x = axis_px(&r, rt.major[i]);
        if (x > g.cx + g.radius + 0.5)
            continue;
        text_at(cr, x, g.cy + st->tick_len + st->pad * 0.6,
                glint_plot_tick_label(p->y.ticks, rt.major[i], rt.step, buf, sizeof buf), 0.5,
                V_TOP);
    }
    if (p->y.label) {
        set_font_fitting(cr, p->y.label, st->font_label, 0, g.radius);
        text_at(cr, g.cx + g.radius / 2,
                g.cy + st->tick_len + st->pad * 0.6 + st->font_tick * 1.1 + st->font_label * 1.1,
                p->y.label, 0.5, V_BASELINE);
    }
    if (p->title) {
        set_font_fitting(cr, p->title, st->font_title, 1, area.w);
        text_at(cr, g.cx, area.y + st->font_title * 0.1, p->title, 0.5, V_TOP);
    }
    rect legend_area = {area.x, area.y + title_h, area.w, area.h - title_h - below};
    rect legend;
    draw_legend(cr, st, &g, &legend_area, &legend);
}

/* ---- the figure --------------------------------------------------------------------------- */

static void draw_figure(cairo_t *cr, const glint_plot_figure *fig, int width, int height)
{
    style st = make_style(width, height);
    cairo_font_options_t *fo = cairo_font_options_create();
    /* the same glyph shapes at every size and in every format */
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);

    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);

    double margin = st.pad * 1.5;
    double top = margin * 0.6;
    if (fig->title) {
        set_font_fitting(cr, fig->title, st.font_figure_title, 1, width - 2 * margin);
        set_color(cr, COLOR_TEXT);
        text_at(cr, width / 2.0, top, fig->title, 0.5, V_TOP);
        top += st.font_figure_title * 1.5;
    }
    size_t panels = fig->panel_count ? fig->panel_count : 1;
    double gap = st.pad * 3;
    double pw = (width - 2 * margin - gap * (double)(panels - 1)) / (double)panels;
    /* stacked: the full width each, the height shared (x axes aligned) */
    double ph = (height - top - margin * 0.6 - st.pad * (double)(panels - 1)) / (double)panels;
    /* a grid: cells of one size, row by row */
    size_t columns = fig->columns > 0 ? (size_t)fig->columns : panels;
    size_t rows = (panels + columns - 1) / columns;
    double cw = (width - 2 * margin - gap * (double)(columns - 1)) / (double)columns;
    double ch = (height - top - margin * 0.6 - gap * (double)(rows - 1)) / (double)rows;
    for (size_t i = 0; i < panels; i++) {
        rect area = {margin + (double)i * (pw + gap), top, pw, height - top - margin * 0.6};
        if (fig->columns > 0)
            area = (rect){margin + (double)(i % columns) * (cw + gap),
                          top + (double)(i / columns) * (ch + gap), cw, ch};
        else if (fig->stacked)
            area = (rect){margin, top + (double)i * (ph + st.pad), width - 2 * margin, ph};
        const glint_plot_panel *p = &fig->panels[i];
        cairo_save(cr);
        if (p->kind == GLINT_PLOT_POLAR)
            draw_polar(cr, &st, p, area);
        else
            draw_cartesian(cr, &st, p, area);
        cairo_restore(cr);
    }
}

/* ---- files --------------------------------------------------------------------------------- */

glint_result glint_plot_format_from_path(const char *path, glint_plot_format *out,
                                         glint_error *err)
{
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_INVALID, "no output file name given");
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    static const struct {
        const char *ext;
        glint_plot_format format;
    } known[] = {{".png", GLINT_PLOT_PNG}, {".svg", GLINT_PLOT_SVG}, {".pdf", GLINT_PLOT_PDF}};
    if (dot && dot != base)
        for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
            if (strcasecmp(dot, known[i].ext) == 0) {
                if (out)
                    *out = known[i].format;
                return GLINT_OK;
            }
    if (!dot || dot == base)
        return glint__fail(err, GLINT_ERR_UNSUPPORTED,
                           "'%s': no file extension (use .png, .svg or .pdf)", path);
    return glint__fail(err, GLINT_ERR_UNSUPPORTED,
                       "'%s': unknown extension '%s' (use .png, .svg or .pdf)", path, dot);
}

static glint_result check_figure(const glint_plot_figure *fig, const char *path, int width,
                                 int height, glint_error *err)
{
    if (width < GLINT_PLOT_MIN_SIZE || width > GLINT_PLOT_MAX_SIZE ||
        height < GLINT_PLOT_MIN_SIZE || height > GLINT_PLOT_MAX_SIZE)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "'%s': size %dx%d outside %d..%d pixels a side", path, width, height,
                           GLINT_PLOT_MIN_SIZE, GLINT_PLOT_MAX_SIZE);
    if (fig->panel_count > GLINT_PLOT_MAX_PANELS)
        return glint__fail(err, GLINT_ERR_INVALID, "'%s': %zu panels (at most %d)", path,
                           fig->panel_count, GLINT_PLOT_MAX_PANELS);
    if (fig->columns < 0)
        return glint__fail(err, GLINT_ERR_INVALID, "'%s': %d columns", path, fig->columns);
    size_t panels = fig->panel_count ? fig->panel_count : 1;
    for (size_t i = 0; i < panels; i++) {
        const glint_plot_panel *p = &fig->panels[i];
        if (p->series_count && !p->series)
            return glint__fail(err, GLINT_ERR_INVALID, "'%s': panel %zu has %zu series and no array",
                               path, i + 1, p->series_count);
        if (p->kind == GLINT_PLOT_POLAR && p->y.scale == GLINT_PLOT_LOG)
            return glint__fail(err, GLINT_ERR_INVALID,
                               "'%s': panel %zu: a polar panel's radius axis is linear", path,
                               i + 1);
        for (size_t s = 0; s < p->series_count; s++)
            if (p->series[s].count && (!p->series[s].x || !p->series[s].y))
                return glint__fail(err, GLINT_ERR_INVALID,
                                   "'%s': panel %zu, series %zu has %zu points and no arrays",
                                   path, i + 1, s + 1, p->series[s].count);
    }
    return GLINT_OK;
}

/* cairo's stream writers write into the atomic file; the first failure's
 * errno is kept for glint_atomic_commit to report. */
static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int length)
{
    glint_atomic_file *out = closure;
    if (out->error)
        return CAIRO_STATUS_WRITE_ERROR;
    if (fwrite(data, 1, length, out->file) != length) {
        out->error = errno ? errno : EIO;
        return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
}

/* An image surface's pixels as a PNG through the image layer's writer
 * (deflated in stripes on every core, a tenth of the time cairo's own
 * writer takes), into the stream. */
static cairo_status_t write_png(cairo_surface_t *surface, glint_atomic_file *out)
{
    cairo_surface_flush(surface);
    int width = cairo_image_surface_get_width(surface);
    int height = cairo_image_surface_get_height(surface), stride = cairo_image_surface_get_stride(surface);
    const unsigned char *data = cairo_image_surface_get_data(surface);
    uint8_t *rgb = malloc(3 * (size_t)width * (size_t)height);
    if (!data || !rgb) {
        free(rgb);
        return CAIRO_STATUS_NO_MEMORY;
    }
    glint_image_rgb_of_xrgb32(data, stride, width, height, rgb, width);
    uint8_t *png = NULL;
    size_t size = 0;
    glint_error err;
    glint_result r = glint_image_encode_png(width, height, rgb, &png, &size, &err);
    free(rgb);
    if (r != GLINT_OK)
        return r == GLINT_ERR_NO_MEMORY ? CAIRO_STATUS_NO_MEMORY : CAIRO_STATUS_WRITE_ERROR;
    cairo_status_t status = sink_write(out, png, (unsigned int)size);
    free(png);
    return status;
}

/* Renders the figure into the stream in the given format. */
static cairo_status_t render(const glint_plot_figure *fig, glint_plot_format format, int width,
                             int height, glint_atomic_file *out)
{
    cairo_surface_t *surface;
    switch (format) {
    case GLINT_PLOT_SVG:
        surface = cairo_svg_surface_create_for_stream(sink_write, out, width, height);
        /* width="1200px": a browser shows it at the size asked for */
        cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
        break;
    case GLINT_PLOT_PDF:
        surface = cairo_pdf_surface_create_for_stream(sink_write, out, width, height);
        break;
    default: surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height); break;
    }
    cairo_status_t status = cairo_surface_status(surface);
    if (status == CAIRO_STATUS_SUCCESS) {
        cairo_t *cr = cairo_create(surface);
        draw_figure(cr, fig, width, height);
        status = cairo_status(cr);
        cairo_destroy(cr);
    }
    if (status == CAIRO_STATUS_SUCCESS && format == GLINT_PLOT_PNG)
        status = write_png(surface, out);
    cairo_surface_finish(surface);
    if (status == CAIRO_STATUS_SUCCESS)
        status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    return status;
}

glint_result glint_plot_write(const glint_plot_figure *fig, const char *path, glint_error *err)
{
    if (!fig)
        return glint__fail(err, GLINT_ERR_INVALID, "no figure given");
    glint_plot_format format;
    glint_result r = glint_plot_format_from_path(path, &format, err);
    if (r != GLINT_OK)
        return r;
    int width = fig->width ? fig->width : GLINT_PLOT_DEFAULT_WIDTH;
    int height = fig->height ? fig->height : GLINT_PLOT_DEFAULT_HEIGHT;
    r = check_figure(fig, path, width, height, err);
    if (r != GLINT_OK)
        return r;
    glint_atomic_file out;
    r = glint_atomic_open(&out, path, err);
    if (r != GLINT_OK)
        return r;
    cairo_status_t status = render(fig, format, width, height, &out);
    if (status != CAIRO_STATUS_SUCCESS && !out.error) { /* cairo's own failure, not the file's */
        glint_atomic_abort(&out);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                           cairo_status_to_string(status));
    }
    return glint_atomic_commit(&out, err);
}
