/* Private: LDR-FLIP, the perceptual difference of two 8-bit sRGB images
 * (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild,
 * "FLIP: A Difference Evaluator for Alternating Images", HPG 2020), as the
 * reference implementation's version 1.x computes it: float32 throughout,
 * separable filters summed in its order, borders clamped; its powers by
 * polynomials within a few units in the last place of powf's. Needs
 * neither libspng nor cairo. */
#ifndef GLINT_IMAGE_FLIP_H
#define GLINT_IMAGE_FLIP_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"

/* Pixels per degree of visual angle for a monitor monitor_width_m metres
 * wide with resolution_x pixels across, seen from distance_m metres:
 * distance * (resolution / width) * pi / 180, evaluated in float32 in the
 * reference's order (so that the default below is the reference's to the
 * bit). NaN when an argument is not finite and positive. */
double glint_flip_ppd(double monitor_width_m, double resolution_x, double distance_m);

/* The reference's default: a 0.7 m wide 3840-pixel monitor seen from
 * 0.7 m, glint_flip_ppd(0.7, 3840, 0.7) = 67.0206451416015625 (the float
 * 67.02064...; the exact value of the double expression is
 * 67.020643276582...). */
#define GLINT_FLIP_DEFAULT_PPD 67.0206451416015625

/* The LDR-FLIP error map of two images of width x height pixels, rgb8 (3
 * bytes a pixel, row-major, sRGB): *map is set to width*height floats in
 * [0,1], row-major, to free() with free(). ppd: pixels per degree (in
 * [0.001, 100000], used as a float). threads: 0 = one per core; the map's
 * bits are the same for any thread count and any CPU (with AVX2 or
 * without). Errors: GLINT_ERR_INVALID (NULL pointers, sizes <= 0, more
 * than 2^28 pixels), GLINT_ERR_DOMAIN (ppd), and GLINT_ERR_NO_MEMORY; *map
 * is NULL after any error. */
glint_result glint_flip_ldr(const uint8_t *reference, const uint8_t *test, int width, int height,
                            double ppd, unsigned threads, float **map, glint_error *err);

/* Pooled values of a map: the mean, the weighted median and quartiles as
 * the reference tool prints them (the values sorted, each weighted by
 * itself: the first value at which the running sum exceeds p times the
 * total, 0 when there is none), and the maximum. Sums in double. */
typedef struct glint_flip_stats {
    double mean, weighted_median, first_quartile, third_quartile, max;
} glint_flip_stats;

/* The values are sorted by their bits (a bucket pass, then each bucket in
 * cache), the same order as by value; -0 and +0 add alike. Needs 4 bytes a
 * value, and 4 more a value of the largest bucket. GLINT_ERR_INVALID for
 * NULL or count 0, GLINT_ERR_NO_MEMORY when the sorted copy cannot be
 * made. */
glint_result glint_flip_stats_of(const float *map, size_t count, glint_flip_stats *out,
                                 glint_error *err);

#endif
