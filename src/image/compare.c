/* Image metrics between a render and the reference render. */
#include <math.h>
#include <stdlib.h>

#include "../common/error.h"
#include "image.h"

static double luma(const uint8_t *p)
{
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

/* SSIM of the luminance, 11x11 Gaussian window (sigma 1.5), averaged over
 * the windows centred on object pixels. */
static double ssim(const uint8_t *a, const uint8_t *b, const uint8_t *object, int w, int h)
{
    enum { R = 5 };
    double g[2 * R + 1], gsum = 0;
    for (int i = -R; i <= R; i++)
        gsum += g[i + R] = exp(-(double)(i * i) / (2 * 1.5 * 1.5));
    for (int i = 0; i <= 2 * R; i++)
        g[i] /= gsum;
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    double total = 0;
    size_t count = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (!object[(size_t)y * (size_t)w + (size_t)x])
                continue;
            double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0, wsum = 0;
            for (int j = -R; j <= R; j++) {
                int yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
                for (int i = -R; i <= R; i++) {
                    int xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
                    size_t o = 3 * ((size_t)yy * (size_t)w + (size_t)xx);
                    double wt = g[j + R] * g[i + R], la = luma(a + o), lb = luma(b + o);
                    ma += wt * la;
                    mb += wt * lb;
                    saa += wt * la * la;
                    sbb += wt * lb * lb;
                    sab += wt * la * lb;
                    wsum += wt;
                }
            }
            ma /= wsum;
            mb /= wsum;
            double va = saa / wsum - ma * ma, vb = sbb / wsum - mb * mb, cov = sab / wsum - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) /
                     ((ma * ma + mb * mb + c1) * (va + vb + c2));
            count++;
        }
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
        hl_ref += spec_ref[i] > 1.0f / 255;
        hl_img += spec_img[i] > 1.0f / 255;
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
