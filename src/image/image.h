/* image.h — images out of glint: 8-bit sRGB PNG (libspng), linear float
 * PFM, and the conversions between linear light and sRGB.
 *
 *     uint8_t *rgb8 = malloc(3 * w * h);
 *     glint_image_encode_srgb(linear_rgb, w, h, rgb8);
 *     if (glint_image_write_png("out.png", w, h, rgb8, &err) != GLINT_OK) ...
 *
 * Writes are atomic (src/io/atomic.h): a failure leaves no file. Buffers
 * are the caller's. The colour functions (colour.c) and the metrics
 * (compare.c) need neither libspng nor cairo.
 */
#ifndef GLINT_IMAGE_H
#define GLINT_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"

/* The sRGB transfer function of a linear value, clamped to [0, 1], and its
 * 8-bit code (rounded). */
double glint_srgb_encode(double linear);
uint8_t glint_srgb_byte(double linear);
double glint_srgb_decode(double encoded);

/* 3 * width * height linear floats to as many sRGB bytes: for every
 * float, glint_srgb_byte's byte (NaN and negatives 0, +inf 255). */
void glint_image_encode_srgb(const float *linear_rgb, int width, int height, uint8_t *rgb8);
/* The same on every core (image.c: not in the WebAssembly build). */
void glint_image_encode_srgb_parallel(const float *linear_rgb, int width, int height,
                                      uint8_t *rgb8);
/* Room for an image's bytes (free it with free), on huge pages where the
 * system gives them, so that its first touch costs a fault a 2 MiB rather
 * than one a 4 KiB (colour.c). */
void *glint_image_alloc(size_t bytes);

/* The tables behind them, built once and applied to any number of floats
 * (colour.c): t[b - 1], the smallest float whose code is b, and the code
 * at each of GLINT_SRGB_STEPS steps over [0, 1). */
#define GLINT_SRGB_STEPS 4096
typedef struct glint_srgb_table {
    float t[255];
    uint8_t start[GLINT_SRGB_STEPS];
} glint_srgb_table;
void glint_srgb_table_init(glint_srgb_table *tab);
void glint_srgb_table_apply(const glint_srgb_table *tab, const float *linear, size_t count,
                            uint8_t *out);

/* 8-bit RGB (3 bytes a pixel, rows from the top), compressed on every
 * core; the same bytes for any thread count. */
glint_result glint_image_write_png(const char *path, int width, int height, const uint8_t *rgb8,
                                   glint_error *err);
/* The same PNG in memory: *png is malloc'ed (the caller frees it), *size
 * its length. */
glint_result glint_image_encode_png(int width, int height, const uint8_t *rgb8, uint8_t **png,
                                    size_t *size, glint_error *err);
/* The same on `threads` threads (0: every core): the same bytes for any. */
glint_result glint_image_encode_png_threads(unsigned threads, int width, int height,
                                            const uint8_t *rgb8, uint8_t **png, size_t *size,
                                            glint_error *err);
/* One PNG row filtered with Paeth (out: the type byte, then 3 * width
 * bytes; above NULL for the first row): as the writer does it (SSE2 where
 * built with it), and the portable way, for tests to compare. */
void glint__png_filter_row(const uint8_t *src, const uint8_t *above, size_t row, uint8_t *out);
void glint__png_filter_row_portable(const uint8_t *src, const uint8_t *above, size_t row,
                                    uint8_t *out);
/* Little-endian colour PFM ("PF", scale -1), rows from the bottom as the
 * format wants; the buffer is given from the top. */
glint_result glint_image_write_pfm(const char *path, int width, int height,
                                   const float *linear_rgb, glint_error *err);

/* ---- reading images from anywhere (image_read.c, docs/IMAGES.md) ----
 *
 *     glint_image img;
 *     if (glint_image_read("ref.png", GLINT_PIXELS_LINEAR, &img, &err) != GLINT_OK) ...
 *     ... img.rgb[3 * (y * img.width + x) + c] ...
 *     glint_image_free(&img);
 *
 * Any PNG (1 to 16 bits; grey, grey + alpha, RGB, RGBA, palette;
 * interlaced or not), read as sRGB; any PFM ("PF" colour, "Pf" grey; the
 * scale's sign gives the byte order, negative little-endian, and its
 * magnitude is ignored; rows from the bottom), read as linear light. The
 * caller chooses the pixels, whatever the file:
 *   GLINT_PIXELS_SRGB8: 3 bytes a pixel. A PNG's 8-bit samples as they
 *     are, 16-bit ones rounded to 8 (v * 255 / 65535), lower depths
 *     scaled up; a PFM's values through glint_srgb_byte (clamped).
 *   GLINT_PIXELS_LINEAR: 3 floats a pixel. A PNG's samples decoded from
 *     sRGB (glint_srgb_decode); a PFM's values as stored.
 * Grey is copied to R, G and B. Alpha (an alpha channel, or a tRNS chunk)
 * is ignored: the colour is read as stored, as if every pixel were opaque.
 * Rows go from the top. gAMA, cHRM, sRGB and iCCP chunks are ignored.
 *
 * Refused, with GLINT_ERR_INVALID and a message naming the file (nothing
 * allocated): a side of more than GLINT_IMAGE_MAX_SIDE or more than
 * GLINT_IMAGE_MAX_PIXELS pixels, or an output that would not fit in
 * size_t; a PNG whose header claims more pixel data than its bytes can
 * inflate to (1032 times the file's size: DEFLATE's largest ratio); a
 * truncated PNG, a bad CRC or zlib stream, or any other error libspng
 * finds; a chunk over 4 MiB or over 16 MiB of kept chunks in all (image
 * data excepted); a PFM whose header is malformed, whose pixel bytes are
 * not exactly width * height * channels * 4, or which holds a NaN or an
 * infinity (the message names the pixel); an empty file, or one that is
 * neither format. GLINT_ERR_IO: a file that cannot be opened or read, a
 * directory, anything but a regular file. GLINT_ERR_NO_MEMORY: out of
 * memory. The file is read into memory once (at most GLINT_IMAGE_MAX_FILE
 * bytes); decoding a 16-bit PNG needs its samples once more (up to 8 bytes
 * a pixel) beside the output. */
#define GLINT_IMAGE_MAX_SIDE 65535
#define GLINT_IMAGE_MAX_PIXELS ((uint64_t)1 << 28)
#define GLINT_IMAGE_MAX_FILE ((uint64_t)1 << 32)

typedef enum glint_image_pixels {
    GLINT_PIXELS_SRGB8 = 1, /* 8-bit sRGB, 3 bytes a pixel */
    GLINT_PIXELS_LINEAR = 2 /* linear light, 3 floats a pixel */
} glint_image_pixels;

typedef enum glint_image_format { GLINT_IMAGE_FORMAT_PNG = 1, GLINT_IMAGE_FORMAT_PFM = 2 } glint_image_format;

typedef struct glint_image {
    int width, height;
    glint_image_format format; /* the file's */
    uint8_t *rgb8; /* GLINT_PIXELS_SRGB8: 3 * width * height bytes; else NULL */
    float *rgb;    /* GLINT_PIXELS_LINEAR: 3 * width * height floats; else NULL */
} glint_image;

/* Reads the file at path. On failure *out is empty (both NULL). */
glint_result glint_image_read(const char *path, glint_image_pixels pixels, glint_image *out,
                              glint_error *err);
/* The same from size bytes in memory; name is the file's, for messages. */
glint_result glint_image_decode(const char *name, const uint8_t *data, size_t size,
                                glint_image_pixels pixels, glint_image *out, glint_error *err);
/* Two files at once, each on a thread of its own: as glint_image_read
 * on each. On failure both images are empty and err is the first
 * failing file's (the reference's before the test's). */
glint_result glint_image_read_two(const char *const path[2], glint_image_pixels pixels,
                                  glint_image out[2], glint_error *err);
/* Frees the pixels (NULL and an empty image allowed). */
void glint_image_free(glint_image *img);

/* A PNG as glint_image_read reads it, as 8-bit RGB: *rgb8 is malloc'ed and
 * the caller's to free. A PFM is refused. */
glint_result glint_image_read_png(const char *path, int *width, int *height, uint8_t **rgb8,
                                  glint_error *err);

/* ---- comparing two renders of the same scene ---- */

typedef struct glint_image_diff {
    double psnr_db;       /* over the object's pixels, 8-bit sRGB; INFINITY when equal */
    double ssim;          /* luminance SSIM (11x11 Gaussian, sigma 1.5), mean over windows
                             centred on the object */
    double max_abs_diff;  /* largest channel difference, in 1/255 units */
    double pct_pixels_off; /* % of object pixels off by more than 1/255 in a channel */
    double highlight_area_ratio; /* pixels whose specular term exceeds 1/255, over the
                                    reference's count (NAN when it has none) */
    /* LDR-FLIP (flip.h) over the whole image, as glint diff computes it:
     * the mean and the weighted median of the error map. Set by
     * glint_image_flip_diff; glint_image_compare leaves them NAN. */
    double flip_mean;
    double flip_median;
} glint_image_diff;

/* a and b: 8-bit sRGB, 3 bytes a pixel; spec_a, spec_b: the specular terms
 * (both NULL: no highlight_area_ratio, NAN); object: nonzero where the
 * reference covers the pixel. ssim is NAN when out of memory (its filter
 * keeps 11 rows of 5 doubles a pixel). */
void glint_image_compare(const uint8_t *ref, const uint8_t *img, const float *spec_ref,
                         const float *spec_img, const uint8_t *object, int width, int height,
                         glint_image_diff *out);
/* The same for two linear RGB images (3 floats a pixel), encoded to 8-bit
 * sRGB first. GLINT_ERR_NO_MEMORY when out of memory (out untouched). */
glint_result glint_image_compare_linear(const float *ref, const float *img, const float *spec_ref,
                                        const float *spec_img, const uint8_t *object, int width,
                                        int height, glint_image_diff *out, glint_error *err);

/* FLIP's part of a diff: the LDR-FLIP map of img against ref (8-bit sRGB,
 * 3 bytes a pixel) at ppd pixels per degree on every core, its mean and
 * weighted median into out->flip_mean and out->flip_median. With map
 * non-NULL, *map keeps the width * height floats (the caller frees them);
 * else they are freed. Fails as glint_flip_ldr (out untouched). */
glint_result glint_image_flip_diff(const uint8_t *ref, const uint8_t *img, int width, int height,
                                   double ppd, glint_image_diff *out, float **map,
                                   glint_error *err);

/* The false-colour scale of the error maps (viridis): t in [0, 1]. */
void glint_false_colour(double t, uint8_t rgb[3]);
/* FLIP's colour map (magma): black for no error, through purple and red,
 * to pale yellow for 1; t in [0, 1]. */
void glint_magma(double t, uint8_t rgb[3]);
/* Width * height FLIP values through glint_magma into 8-bit RGB. */
void glint_image_flip_map(const float *flip, int width, int height, uint8_t *out);
/* Per pixel, the largest channel difference of img from ref, in 1/255
 * units, through the false-colour scale from 0 to scale_max. */
void glint_image_error_map(const uint8_t *ref, const uint8_t *img, int width, int height,
                           double scale_max, uint8_t *out);
/* The error maps' scale, in 1/255, for a largest channel difference of
 * worst (1/255 units): worst rounded up to a power of two, at least 4 and
 * at most 255. */
double glint_image_error_scale(double worst);

/* One column of the comparison sheet. tiles[0] is the reference; every
 * error map is against it. */
typedef struct glint_montage_tile {
    const char *label;
    const uint8_t *render; /* w x h, 8-bit sRGB */
    const float *flip;     /* w x h FLIP values against tiles[0], or NULL */
} glint_montage_tile;

/* The largest sheet, in pixels a side (cairo's image surfaces stop there). */
#define GLINT_MONTAGE_MAX_SIDE 32767

/* The size of the sheet of `count` tiles of w x h, with or without a
 * title: a column per tile and a gap around each, 8 + count (w + 8) wide;
 * the title (34, else 8), the labels (26), render, gap (8) and map, then
 * the colour bar and its labels (8 + 18 + 34) high, 34 + 26 + 2h + 8 + 60
 * with a title. With flip, a FLIP map under each error map and its own
 * colour bar: h + 8 + 60 more. In size_t, so that no count overflows it. */
void glint_montage_size(size_t count, int w, int h, int titled, int flip, size_t *width,
                        size_t *height);

/* The sheet as a PNG: a labelled column per tile, render above error map,
 * the colour bar below; when tiles[0].flip is set (then every tile's must
 * be), each column's FLIP map under its error map, in magma from 0 to 1,
 * with its bar. GLINT_ERR_DOMAIN, naming the limit, for a sheet over
 * GLINT_MONTAGE_MAX_SIDE a side. */
glint_result glint_montage_write(const char *path, const glint_montage_tile *tiles, size_t count,
                                 int w, int h, const char *title, double scale_max,
                                 glint_error *err);

/* Draws each text centred on x[i] with its top at y[i] (pixels), light on
 * the dark background, into the 8-bit sRGB image. */
void glint_image_draw_labels(uint8_t *rgb8, int width, int height, const char *const *text,
                             const double *x, const double *y, size_t count, double font_px);

/* cairo's image rows (RGB24 or ARGB32: a 32-bit word a pixel, red in
 * bits 16 to 23, rows `stride` bytes apart) as 8-bit RGB, 3 bytes a pixel,
 * into rows `pitch` pixels apart. */
void glint_image_rgb_of_xrgb32(const unsigned char *data, int stride, int width, int height,
                               uint8_t *rgb, int pitch);

/* Opens the labels' font at font_px, so that the first label drawn does
 * not pay for it: fontconfig reads its configuration and cairo opens the
 * face (about 6 ms in a new process). Any thread may call it, e.g. one
 * started while the caller builds a scene on its own core. */
void glint_image_fonts_prepare(double font_px);

/* The labels' size for an image `height` pixels tall: one that reads at
 * small and large images alike. */
double glint_image_label_size(int height);

#endif
