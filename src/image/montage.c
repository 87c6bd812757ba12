/* The comparison sheet: a labelled column per model, its render above its
 * error map against the reference, and one colour bar for every map. Drawn
 * with cairo, written through libspng. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "../common/error.h"
#include "image.h"

/* A surface of the w x h pixels from rgb, whose rows are `pitch` pixels
 * apart (w for a whole image). */
static cairo_surface_t *surface_of_rows(const uint8_t *rgb, int pitch, int w, int h)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
        return s;
    cairo_surface_flush(s);
    unsigned char *data = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; y++) {
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < w; x++) {
            const uint8_t *p = &rgb[3 * ((size_t)y * (size_t)pitch + (size_t)x)];
            row[x] = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
        }
    }
    cairo_surface_mark_dirty(s);
    return s;
}

static cairo_surface_t *surface_of(const uint8_t *rgb, int w, int h)
{
    return surface_of_rows(rgb, w, w, h);
}

void glint_image_rgb_of_xrgb32(const unsigned char *data, int stride, int width, int height,
                               uint8_t *rgb, int pitch)
{
    for (int y = 0; y < height; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        uint8_t *p = rgb + 3 * (size_t)y * (size_t)pitch;
        for (int x = 0; x < width; x++, p += 3) {
            p[0] = (uint8_t)(row[x] >> 16);
            p[1] = (uint8_t)(row[x] >> 8);
            p[2] = (uint8_t)row[x];
        }
    }
}

/* The surface's pixels (flushed) as 8-bit RGB, 3 bytes a pixel, into rows
 * `pitch` pixels apart. */
static void rgb_of_surface_rows(cairo_surface_t *s, uint8_t *rgb, int pitch)
{
    glint_image_rgb_of_xrgb32(cairo_image_surface_get_data(s), cairo_image_surface_get_stride(s),
                              cairo_image_surface_get_width(s), cairo_image_surface_get_height(s),
                              rgb, pitch);
}

static void rgb_of_surface(cairo_surface_t *s, uint8_t *rgb)
{
    rgb_of_surface_rows(s, rgb, cairo_image_surface_get_width(s));
}

static void text_centred(cairo_t *cr, const char *s, double cx, double y)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_move_to(cr, cx - e.width / 2 - e.x_bearing, y);
    cairo_show_text(cr, s);
}

/* The sheet's layout, in pixels (glint_montage_size adds them up). */
enum { SHEET_GAP = 8, SHEET_LABEL = 26, SHEET_BAR = 18, SHEET_BAR_LABELS = 34, SHEET_TITLE = 34 };

void glint_montage_size(size_t count, int w, int h, int titled, int flip, size_t *width,
                        size_t *height)
{
    size_t top = titled ? SHEET_TITLE : SHEET_GAP;
    size_t bars = 8 + SHEET_BAR + SHEET_BAR_LABELS;
    *width = count * ((size_t)w + SHEET_GAP) + SHEET_GAP;
    *height = top + SHEET_LABEL + 2 * (size_t)h + SHEET_GAP + bars;
    if (flip)
        *height += (size_t)h + SHEET_GAP + bars;
}

/* A colour bar across the sheet at y, its five ticks labelled from 0 to
 * top, and its caption. */
static void colour_bar(cairo_t *cr, double y, double x0, double x1, double top, const char *fmt,
                       void (*colour)(double, uint8_t[3]), const char *caption)
{
    const int bar = SHEET_BAR;
    for (int x = (int)x0; x < (int)x1; x++) {
        uint8_t c[3];
        colour((x - x0) / (x1 - x0 - 1), c);
        cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
        cairo_rectangle(cr, x, y, 1, bar);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 11);
    for (int k = 0; k <= 4; k++) {
        char buf[32];
        snprintf(buf, sizeof buf, fmt, top * k / 4);
        double x = x0 + (x1 - x0) * k / 4;
        cairo_move_to(cr, x, y + bar);
        cairo_line_to(cr, x, y + bar + 4);
        cairo_stroke(cr);
        text_centred(cr, buf, fmin(fmax(x, x0 + 8), x1 - 8), y + bar + 16);
    }
    text_centred(cr, caption, (x0 + x1) / 2.0, y + bar + 31);
}

glint_result glint_montage_write(const char *path, const glint_montage_tile *tiles, size_t count,
                                 int w, int h, const char *title, double scale_max,
                                 glint_error *err)
{
    const int gap = SHEET_GAP, label = SHEET_LABEL;
    int top = title ? SHEET_TITLE : SHEET_GAP, flip = count && tiles[0].flip;
    size_t sheet_w, sheet_h;
    glint_montage_size(count, w, h, title != NULL, flip, &sheet_w, &sheet_h);
    if (sheet_w > GLINT_MONTAGE_MAX_SIDE || sheet_h > GLINT_MONTAGE_MAX_SIDE)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "cannot write '%s': a sheet of %zux%zu is over the limit of %d "
                           "pixels a side",
                           path, sheet_w, sheet_h, GLINT_MONTAGE_MAX_SIDE);
    int width = (int)sheet_w, height = (int)sheet_h;
    cairo_surface_t *sheet = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
    cairo_t *cr = cairo_create(sheet);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    if (title) {
        cairo_set_font_size(cr, 16);
        text_centred(cr, title, width / 2.0, 24);
    }
    uint8_t *map = malloc(3 * (size_t)w * (size_t)h);
    for (size_t i = 0; i < count && map; i++) {
        double x0 = gap + (double)i * (w + gap);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_font_size(cr, 13);
        text_centred(cr, tiles[i].label, x0 + w / 2.0, top + 17);
        cairo_surface_t *img = surface_of(tiles[i].render, w, h);
        cairo_set_source_surface(cr, img, x0, top + label);
        cairo_paint(cr);
        cairo_surface_destroy(img);
        glint_image_error_map(tiles[0].render, tiles[i].render, w, h, scale_max, map);
        cairo_surface_t *err_img = surface_of(map, w, h);
        cairo_set_source_surface(cr, err_img, x0, top + label + h + gap);
        cairo_paint(cr);
        cairo_surface_destroy(err_img);
        if (flip) {
            glint_image_flip_map(tiles[i].flip, w, h, map);
            cairo_surface_t *flip_img = surface_of(map, w, h);
            cairo_set_source_surface(cr, flip_img, x0, top + label + 2 * (h + gap));
            cairo_paint(cr);
            cairo_surface_destroy(flip_img);
        }
    }
    /* The colour bars, under the maps: the error maps' in 1/255 units,
     * then FLIP's. */
    double by = top + label + (2 + flip) * h + (1 + flip) * gap + 8, bx0 = gap, bx1 = width - gap;
    colour_bar(cr, by, bx0, bx1, scale_max, "%g", glint_false_colour,
               "|model - phong| per pixel, largest channel, in 1/255 (8-bit sRGB)");
    if (flip)
        colour_bar(cr, by + SHEET_BAR + SHEET_BAR_LABELS + 8, bx0, bx1, 1, "%.2f", glint_magma,
                   "LDR-FLIP of model against phong per pixel (0: none, 1: the largest)");
    cairo_destroy(cr);
    cairo_surface_flush(sheet);
    glint_result r = GLINT_OK;
    uint8_t *rgb = malloc(3 * (size_t)width * (size_t)height);
    if (!map || !rgb || cairo_surface_status(sheet) != CAIRO_STATUS_SUCCESS) {
        r = glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
    } else {
        rgb_of_surface(sheet, rgb);
        r = glint_image_write_png(path, width, height, rgb, err);
    }
    free(rgb);
    free(map);
    cairo_surface_destroy(sheet);
    return r;
}

double glint_image_label_size(int height)
{
    return height / 28.0 < 9 ? 9 : height / 28.0;
}

/* The face and size the labels take, selected on cr. */
static void label_font(cairo_t *cr, double font_px)
{
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, font_px);
}

void glint_image_fonts_prepare(double font_px)
{
    cairo_surface_t *probe = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t *cr = cairo_create(probe);
    label_font(cr, font_px);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    cairo_destroy(cr);
    cairo_surface_destroy(probe);
}

void glint_image_draw_labels(uint8_t *rgb8, int width, int height, const char *const *text,
                             const double *x, const double *y, size_t count, double font_px)
{
    if (!count)
        return;
    /* Each label is drawn on a surface of its own box, not of the whole
     * image (4 bytes a pixel, written and read back): its ink's extents
     * and half a size more on every side, moved by whole pixels, so that
     * every glyph lands where it would on the whole image. The labels go
     * in turn, each box read after the one before was written back. */
    cairo_surface_t *probe = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t *m = cairo_create(probe);
    label_font(m, font_px);
    cairo_font_extents_t fe;
    cairo_font_extents(m, &fe);
    for (size_t i = 0; i < count && cairo_status(m) == CAIRO_STATUS_SUCCESS; i++) {
        cairo_text_extents_t e;
        cairo_text_extents(m, text[i], &e);
        double pen_x = x[i] - e.width / 2 - e.x_bearing, pen_y = y[i] + fe.ascent;
        double margin = 0.5 * font_px + 2.0;
        double bx0 = floor(pen_x + e.x_bearing - margin), bx1 = ceil(pen_x + e.x_bearing + e.width + margin);
        double by0 = floor(pen_y + e.y_bearing - margin), by1 = ceil(pen_y + e.y_bearing + e.height + margin);
        int x0 = bx0 < 0 ? 0 : bx0 > width ? width : (int)bx0;
        int x1 = bx1 < 0 ? 0 : bx1 > width ? width : (int)bx1;
        int y0 = by0 < 0 ? 0 : by0 > height ? height : (int)by0;
        int y1 = by1 < 0 ? 0 : by1 > height ? height : (int)by1;
        if (!(x1 > x0 && y1 > y0))
            continue;
        uint8_t *box = rgb8 + 3 * ((size_t)y0 * (size_t)width + (size_t)x0);
        cairo_surface_t *s = surface_of_rows(box, width, x1 - x0, y1 - y0);
        if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(s);
            break;
        }
        cairo_t *cr = cairo_create(s);
        cairo_translate(cr, -(double)x0, -(double)y0);
        label_font(cr, font_px);
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        cairo_move_to(cr, pen_x, pen_y);
        cairo_show_text(cr, text[i]);
        cairo_destroy(cr);
        cairo_surface_flush(s);
        rgb_of_surface_rows(s, box, width);
        cairo_surface_destroy(s);
    }
    cairo_destroy(m);
    cairo_surface_destroy(probe);
}
