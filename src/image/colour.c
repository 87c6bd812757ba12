/* Colour without a file format: the sRGB transfer function and its 8-bit
 * codes, the false-colour scale of the error maps, the maps themselves and
 * their scale. Needs neither libspng nor cairo, so that the same bytes come
 * out wherever the lobe layer builds (WebAssembly included). */
#define _DEFAULT_SOURCE /* madvise, MADV_HUGEPAGE */
#include <math.h>
#include <stdlib.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "image.h"

/* A fresh page costs a fault when first touched (about 16 us in some VMs:
 * 1520 of them, 25 ms, for a 1920x1080 image's bytes, more than their
 * conversion); a 2 MiB page is one fault. Linux gives them on request. */
void *glint_image_alloc(size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const size_t huge = (size_t)2 << 20;
    if (bytes >= huge) {
        size_t size = (bytes + huge - 1) / huge * huge;
        void *p = aligned_alloc(huge, size);
        if (p) {
            madvise(p, size, MADV_HUGEPAGE); /* advice: without it, small pages */
            return p;
        }
    }
#endif
    return malloc(bytes);
}

double glint_srgb_encode(double v)
{
    if (!(v > 0.0))
        return 0.0;
    if (v >= 1.0)
        return 1.0;
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

uint8_t glint_srgb_byte(double linear)
{
    return (uint8_t)floor(255.0 * glint_srgb_encode(linear) + 0.5);
}

double glint_srgb_decode(double e)
{
    if (!(e > 0.0))
        return 0.0;
    if (e >= 1.0)
        return 1.0;
    return e <= 0.04045 ? e / 12.92 : pow((e + 0.055) / 1.055, 2.4);
}

/* The byte of v by the linear values where each code begins: t[b - 1] is
 * the smallest float whose glint_srgb_byte is b. A binary search over
 * them gives the same byte as the formula, without a pow per channel. */
static void byte_thresholds(float t[255])
{
    for (int b = 1; b <= 255; b++) {
        /* start just below the boundary the formula puts there, then step
         * up to the first float that rounds to b */
        float x = (float)glint_srgb_decode((b - 0.5) / 255.0);
        while (x > 0.0f && glint_srgb_byte(x) >= b)
            x = nextafterf(x, 0.0f);
        while (glint_srgb_byte(x) < b)
            x = nextafterf(x, 2.0f);
        t[b - 1] = x;
    }
}

/* Codes by a table over GLINT_SRGB_STEPS steps of the linear value, where
 * the code grows by at most one a step (the curve's steepest slope, 12.92
 * near 0, is 0.8 codes a step), then one comparison with the next code's
 * boundary. */
void glint_srgb_table_init(glint_srgb_table *tab)
{
    byte_thresholds(tab->t);
    for (int i = 0, b = 0; i < GLINT_SRGB_STEPS; i++) {
        float v = (float)i / GLINT_SRGB_STEPS;
        while (b < 255 && v >= tab->t[b])
            b++;
        tab->start[i] = (uint8_t)b;
    }
}

void glint_srgb_table_apply(const glint_srgb_table *tab, const float *linear, size_t count,
                            uint8_t *out)
{
    const float *t = tab->t;
    for (size_t i = 0; i < count; i++) {
        float v = linear[i];
        if (!(v >= t[0])) { /* below the first code, or NaN */
            out[i] = 0;
            continue;
        }
        if (v >= t[254]) {
            out[i] = 255;
            continue;
        }
        int b = tab->start[(int)(v * (float)GLINT_SRGB_STEPS)];
        while (b < 255 && v >= t[b])
            b++;
        out[i] = (uint8_t)b;
    }
}

void glint_image_encode_srgb(const float *linear_rgb, int width, int height, uint8_t *rgb8)
{
    glint_srgb_table tab;
    glint_srgb_table_init(&tab);
    glint_srgb_table_apply(&tab, linear_rgb, 3 * (size_t)width * (size_t)height, rgb8);
}

/* Viridis at five stops (van der Walt and Smith, matplotlib, 2015): dark
 * blue for no error, yellow for the scale's top; perceptually even. */
static const double stops[5][3] = {
    {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37},
};

void glint_false_colour(double t, uint8_t rgb[3])
{
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    double x = t * 4;
    int i = x >= 4 ? 3 : (int)x;
    double f = x - i;
    for (int k = 0; k < 3; k++)
        rgb[k] = (uint8_t)floor(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]) + 0.5);
}

/* Magma at MAGMA_STOPS even stops (van der Walt and Smith, matplotlib,
 * 2015), the colour map FLIP draws its error maps in. */
enum { MAGMA_STOPS = 17 };
static const uint8_t magma[MAGMA_STOPS][3] = {
    {0, 0, 4},       {10, 8, 34},     {29, 17, 71},    {54, 16, 107},   {81, 18, 124},
    {106, 28, 129},  {131, 38, 129},  {156, 46, 127},  {183, 55, 121},  {208, 65, 111},
    {231, 82, 99},   {245, 107, 92},  {252, 137, 97},  {254, 167, 114}, {254, 196, 136},
    {253, 226, 163}, {252, 253, 191},
};

void glint_magma(double t, uint8_t rgb[3])
{
    t = t > 1 ? 1 : t >= 0 ? t : 0; /* NaN: 0 */
    double x = t * (MAGMA_STOPS - 1);
    int i = x >= MAGMA_STOPS - 1 ? MAGMA_STOPS - 2 : (int)x;
    double f = x - i;
    for (int k = 0; k < 3; k++)
        rgb[k] = (uint8_t)floor(magma[i][k] + f * (magma[i + 1][k] - magma[i][k]) + 0.5);
}

void glint_image_flip_map(const float *flip, int width, int height, uint8_t *out)
{
    size_t pixels = (size_t)width * (size_t)height;
    for (size_t i = 0; i < pixels; i++)
        glint_magma(flip[i], &out[3 * i]);
}

void glint_image_error_map(const uint8_t *ref, const uint8_t *img, int width, int height,
                           double scale_max, uint8_t *out)
{
    size_t pixels = (size_t)width * (size_t)height;
    for (size_t i = 0; i < pixels; i++) {
        int worst = 0;
        for (int k = 0; k < 3; k++) {
            int d = abs((int)ref[3 * i + (size_t)k] - (int)img[3 * i + (size_t)k]);
            worst = d > worst ? d : worst;
        }
        glint_false_colour(worst / scale_max, &out[3 * i]);
    }
}

double glint_image_error_scale(double worst)
{
    /* NaN compares false: the smallest scale */
    double scale_max = 4;
    while (scale_max < worst && scale_max < 256)
        scale_max *= 2;
    return scale_max > 255 ? 255 : scale_max;
}
