/* Image metrics between a render and the reference render. */
#include <math.h>
#include <stdlib.h>

#include "../common/error.h"
#include "flip.h"
#include "image.h"

static double luma(const uint8_t *p)
{
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

/* SSIM of the luminance, 11x11 Gaussian window (sigma 1.5; borders
 * clamped), averaged over the windows centred on object pixels. The window
 * is separable, so each of the five moments is filtered along the rows
 * into a ring of 11 rows, then down the columns: the sum of the 121
 * products, in another order. NAN when out of memory. */
static double ssim(const uint8_t *a, const uint8_t *b, const uint8_t *object, int w, int h)
{
    enum { R = 5, ROWS = 2 * R + 1, MOMENTS = 5 };
    double g[ROWS], gsum = 0;
    for (int i = -R; i <= R; i++)
        gsum += g[i + R] = exp(-(double)(i * i) / (2 * 1.5 * 1.5));
    for (int i = 0; i < ROWS; i++)
        g[i] /= gsum;
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    size_t W = (size_t)w;
    /* ring[r % ROWS]: row r's five moments filtered across, and one row of
     * lumas of each image to filter */
    double *ring = malloc(ROWS * MOMENTS * W * sizeof *ring), *la = malloc(2 * W * sizeof *la);
    if (!ring || !la) {
        free(ring);
        free(la);
        return NAN;
    }
    double *lb = la + W;
    double total = 0;
    size_t count = 0;
    int filtered = 0; /* rows 0 .. filtered-1 are in the ring (the last ROWS of them) */
    for (int y = 0; y < h; y++) {
        int last = y + R < h ? y + R : h - 1;
        for (; filtered <= last; filtered++) {
            const uint8_t *pa = a + 3 * (size_t)filtered * W, *pb = b + 3 * (size_t)filtered * W;
            for (size_t x = 0; x < W; x++) {
                la[x] = luma(pa + 3 * x);
                lb[x] = luma(pb + 3 * x);
            }
            double *out = ring + (size_t)(filtered % ROWS) * MOMENTS * W;
            for (int x = 0; x < w; x++) {
                double m[MOMENTS] = {0};
                for (int i = -R; i <= R; i++) {
                    int xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
                    double wt = g[i + R], va = la[xx], vb = lb[xx];
                    m[0] += wt * va;
                    m[1] += wt * vb;
                    m[2] += wt * va * va;
                    m[3] += wt * vb * vb;
                    m[4] += wt * va * vb;
                }
                for (int k = 0; k < MOMENTS; k++)
                    out[(size_t)k * W + (size_t)x] = m[k];
            }
        }
        const uint8_t *obj = object + (size_t)y * W;
        for (int x = 0; x < w; x++) {
            if (!obj[x])
                continue;
            double m[MOMENTS] = {0};
            for (int j = -R; j <= R; j++) {
                int yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
                const double *row = ring + (size_t)(yy % ROWS) * MOMENTS * W;
                for (int k = 0; k < MOMENTS; k++)
                    m[k] += g[j + R] * row[(size_t)k * W + (size_t)x];
            }
            double ma = m[0], mb = m[1];
            double va = m[2] - ma * ma, vb = m[3] - mb * mb, cov = m[4] - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) /
                     ((ma * ma + mb * mb + c1) * (va + vb + c2));
            count++;
        }
    }
    free(ring);
    free(la);
    return count ? total / (double)count : 1.0;
}

void glint_image_compare(const uint8_t *ref, const uint8_t *img, const float *spec_ref,
                         const float *spec_img, const uint8_t *object, int width, int height,
                         glint_image_diff *out)
{
    size_t pixels = (size_t)width * (size_t)height, obj = 0, off = 0;
    size_t hl_ref = 0, hl_img = 0;
    double sq = 0, maxd = 0;
    for (size_t i = 0; i < pixels; i++) {
        if (spec_ref) {
            hl_ref += spec_ref[i] > 1.0f / 255;
            hl_img += spec_img[i] > 1.0f / 255;
        }
        if (!object[i])
            continue;
        obj++;
        int worst = 0;
        for (int k = 0; k < 3; k++) {
            int d = abs((int)ref[3 * i + (size_t)k] - (int)img[3 * i + (size_t)k]);
            sq += (double)d * d;
            worst = d > worst ? d : worst;
        }
        off += worst > 1;
        maxd = worst > maxd ? worst : maxd;
    }
    double mse = obj ? sq / (3.0 * (double)obj) : 0;
    out->psnr_db = mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : INFINITY;
    out->ssim = ssim(ref, img, object, width, height);
    out->max_abs_diff = maxd;
    out->pct_pixels_off = obj ? 100.0 * (double)off / (double)obj : 0;
    out->highlight_area_ratio = hl_ref ? (double)hl_img / (double)hl_ref : NAN;
    out->flip_mean = out->flip_median = NAN;
}

glint_result glint_image_flip_diff(const uint8_t *ref, const uint8_t *img, int width, int height,
                                   double ppd, glint_image_diff *out, float **map,
                                   glint_error *err)
{
    float *m = NULL;
    glint_flip_stats st;
    glint_result r = glint_flip_ldr(ref, img, width, height, ppd, 0, &m, err);
    if (r == GLINT_OK)
        r = glint_flip_stats_of(m, (size_t)width * (size_t)height, &st, err);
    if (r == GLINT_OK) {
        out->flip_mean = st.mean;
        out->flip_median = st.weighted_median;
    }
    if (map && r == GLINT_OK)
        *map = m;
    else
        free(m);
    return r;
}

glint_result glint_image_compare_linear(const float *ref, const float *img, const float *spec_ref,
                                        const float *spec_img, const uint8_t *object, int width,
                                        int height, glint_image_diff *out, glint_error *err)
{
    size_t bytes = 3 * (size_t)width * (size_t)height;
    uint8_t *a = malloc(bytes), *b = malloc(bytes);
    if (!a || !b) {
        free(a);
        free(b);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for two %dx%d images", width,
                           height);
    }
    glint_image_encode_srgb(ref, width, height, a);
    glint_image_encode_srgb(img, width, height, b);
    glint_image_compare(a, b, spec_ref, spec_img, object, width, height, out);
    free(a);
    free(b);
    return GLINT_OK;
}
