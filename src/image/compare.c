/* Image metrics between a render and the reference render. */
#include <math.h>
#include <stdlib.h>

#include "../common/error.h"
#include "../common/parallel.h"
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
 * products, in another order. The rows go in bands of SSIM_BAND, each on
 * whatever thread takes it with a ring of its own, and the bands' sums are
 * added in order: the same value for any number of threads. */
enum { SSIM_R = 5, SSIM_ROWS = 2 * SSIM_R + 1, SSIM_MOMENTS = 5, SSIM_BAND = 32 };

typedef struct ssim_job {
    const uint8_t *a, *b, *object;
    int w, h;
    double g[SSIM_ROWS];
    double *total; /* per band */
    size_t *count; /* per band; SIZE_MAX for one out of memory */
} ssim_job;

static void ssim_band(size_t k, void *ctx)
{
    ssim_job *j = ctx;
    const int w = j->w, h = j->h, R = SSIM_R;
    const double *g = j->g;
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    size_t W = (size_t)w;
    int y0 = (int)k * SSIM_BAND, y1 = y0 + SSIM_BAND < h ? y0 + SSIM_BAND : h;
    /* ring[r % SSIM_ROWS]: row r's five moments filtered across; and the
     * five per-pixel products of one row (la, lb, la la, lb lb, la lb),
     * each padded by R repeated edge values a side, to filter; vm, a row's
     * moments filtered down */
    size_t P = W + 2 * (size_t)R;
    double *ring = malloc(SSIM_ROWS * SSIM_MOMENTS * W * sizeof *ring);
    double *prod = malloc(SSIM_MOMENTS * (P + W) * sizeof *prod), *vm = prod + SSIM_MOMENTS * P;
    if (!ring || !prod) {
        free(ring);
        free(prod);
        j->count[k] = SIZE_MAX;
        return;
    }
    double total = 0;
    size_t count = 0;
    int filtered = y0 - R > 0 ? y0 - R : 0; /* the next row to filter across */
    for (int y = y0; y < y1; y++) {
        int last = y + R < h ? y + R : h - 1;
        for (; filtered <= last; filtered++) {
            const uint8_t *pa = j->a + 3 * (size_t)filtered * W;
            const uint8_t *pb = j->b + 3 * (size_t)filtered * W;
            for (size_t x = 0; x < P; x++) {
                size_t src = x < (size_t)R ? 0 : x - (size_t)R >= W ? W - 1 : x - (size_t)R;
                double va = luma(pa + 3 * src), vb = luma(pb + 3 * src);
                prod[x] = va;
                prod[P + x] = vb;
                prod[2 * P + x] = va * va;
                prod[3 * P + x] = vb * vb;
                prod[4 * P + x] = va * vb;
            }
            double *out = ring + (size_t)(filtered % SSIM_ROWS) * SSIM_MOMENTS * W;
            for (int q = 0; q < SSIM_MOMENTS; q++) {
                double *o = out + (size_t)q * W;
                const double *in = prod + (size_t)q * P;
                for (size_t x = 0; x < W; x++)
                    o[x] = 0;
                for (int i = 0; i < SSIM_ROWS; i++) {
                    double wt = g[i];
                    const double *tap = in + i;
                    for (size_t x = 0; x < W; x++)
                        o[x] += wt * tap[x];
                }
            }
        }
        /* down the columns, row by row of taps, into vm */
        for (int q = 0; q < SSIM_MOMENTS; q++) {
            double *o = vm + (size_t)q * W;
            for (size_t x = 0; x < W; x++)
                o[x] = 0;
            for (int t = -R; t <= R; t++) {
                int yy = y + t < 0 ? 0 : y + t >= h ? h - 1 : y + t;
                const double *in = ring + ((size_t)(yy % SSIM_ROWS) * SSIM_MOMENTS + (size_t)q) * W;
                double wt = g[t + R];
                for (size_t x = 0; x < W; x++)
                    o[x] += wt * in[x];
            }
        }
        const uint8_t *obj = j->object + (size_t)y * W;
        for (size_t x = 0; x < W; x++) {
            if (!obj[x])
                continue;
            double ma = vm[x], mb = vm[W + x];
            double va = vm[2 * W + x] - ma * ma, vb = vm[3 * W + x] - mb * mb;
            double cov = vm[4 * W + x] - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) /
                     ((ma * ma + mb * mb + c1) * (va + vb + c2));
            count++;
        }
    }
    j->total[k] = total;
    j->count[k] = count;
    free(ring);
    free(prod);
}

/* NAN when out of memory. */
static double ssim(const uint8_t *a, const uint8_t *b, const uint8_t *object, int w, int h)
{
    ssim_job j = {.a = a, .b = b, .object = object, .w = w, .h = h};
    double gsum = 0;
    for (int i = -SSIM_R; i <= SSIM_R; i++)
        gsum += j.g[i + SSIM_R] = exp(-(double)(i * i) / (2 * 1.5 * 1.5));
    for (int i = 0; i < SSIM_ROWS; i++)
        j.g[i] /= gsum;
    size_t bands = ((size_t)h + SSIM_BAND - 1) / SSIM_BAND;
    j.total = malloc(bands * sizeof *j.total);
    j.count = malloc(bands * sizeof *j.count);
    if (!j.total || !j.count) {
        free(j.total);
        free(j.count);
        return NAN;
    }
    glint__parallel_for(bands, 0, ssim_band, &j, NULL, NULL);
    double total = 0;
    size_t count = 0;
    int failed = 0;
    for (size_t k = 0; k < bands; k++) {
        failed |= j.count[k] == SIZE_MAX;
        total += j.total[k];
        count += j.count[k];
    }
    free(j.total);
    free(j.count);
    if (failed)
        return NAN;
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
