/* LDR-FLIP in float32, in the reference implementation's order of
 * operations where it changes bits: each filter sum runs over its taps in
 * ascending order from 0.0f, products left to right. Each band of rows
 * streams: a row's horizontal filters (with its colour conversion in
 * front) into a ring of rows, then, once the rows it reaches are there, a
 * row's vertical filters with everything per pixel after them. Every pixel
 * is computed on its own from the same inputs in the same order, so the
 * bits do not depend on how the rows are shared out. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../common/parallel.h"
#include "flip.h"

/* ---- constants, float32 as the reference spells them ---- */

#define FLIP_PI 3.14159265358979f

/* the contrast sensitivity functions: a * sqrt(pi / b) * exp(-pi^2 x^2 / b)
 * per channel (Y, Cx, Cz), Cz the sum of two such terms */
static const float csf_a1[3] = {1.0f, 1.0f, 34.1f};
static const float csf_b1[3] = {0.0047f, 0.0053f, 0.04f};
static const float csf_a2[3] = {0.0f, 0.0f, 13.5f};
static const float csf_b2[3] = {1.0e-5f, 1.0e-5f, 0.025f};

static const float flip_qc = 0.7f, flip_pc = 0.4f, flip_pt = 0.95f, flip_w = 0.082f,
                   flip_qf = 0.5f;

/* D65 white and its reciprocal */
static const float white[3] = {0.950428545f, 1.000000000f, 1.088900371f};
static const float inv_white[3] = {1.052156925f, 1.000000000f, 0.918357670f};

enum { MAX_RADIUS = 1 << 20 };
#define MAX_PIXELS ((size_t)1 << 28)

/* ---- colour, one pixel at a time ---- */

static float srgb_to_linear(float c)
{
    if (c <= 0.04045f)
        return c / 12.92f;
    return powf((c + 0.055f) / 1.055f, 2.4f);
}

static void linear_to_xyz(const float rgb[3], float xyz[3])
{
    /* sRGB primaries, D65, as exact ratios */
    const float m00 = 10135552.0f / 24577794.0f, m01 = 8788810.0f / 24577794.0f,
                m02 = 4435075.0f / 24577794.0f;
    const float m10 = 2613072.0f / 12288897.0f, m11 = 8788810.0f / 12288897.0f,
                m12 = 887015.0f / 12288897.0f;
    const float m20 = 1425312.0f / 73733382.0f, m21 = 8788810.0f / 73733382.0f,
                m22 = 70074185.0f / 73733382.0f;
    float r = rgb[0], g = rgb[1], b = rgb[2];
    xyz[0] = m00 * r + m01 * g + m02 * b;
    xyz[1] = m10 * r + m11 * g + m12 * b;
    xyz[2] = m20 * r + m21 * g + m22 * b;
}

static void xyz_to_linear(const float xyz[3], float rgb[3])
{
    float x = xyz[0], y = xyz[1], z = xyz[2];
    rgb[0] = 3.241003275f * x + -1.537398934f * y + -0.498615861f * z;
    rgb[1] = -0.969224334f * x + 1.875930071f * y + 0.041554224f * z;
    rgb[2] = 0.055639423f * x + -0.204011202f * y + 1.057148933f * z;
}

static float lab_f(float t)
{
    const float d = 6.0f / 29.0f;
    const float d2 = d * d;
    const float d3 = d * d2;
    const float k = 1.0f / (3.0f * d2);
    const float c = 4.0f / 29.0f;
    return t > d3 ? powf(t, 1.0f / 3.0f) : k * t + c;
}

static void xyz_to_lab(const float xyz[3], float lab[3])
{
    float fx = lab_f(xyz[0] * inv_white[0]);
    float fy = lab_f(xyz[1] * inv_white[1]);
    float fz = lab_f(xyz[2] * inv_white[2]);
    lab[0] = 116.0f * fy - 16.0f;
    lab[1] = 500.0f * (fx - fy);
    lab[2] = 200.0f * (fy - fz);
}

static void xyz_to_ycxcz(const float xyz[3], float out[3])
{
    float x = xyz[0] * inv_white[0], y = xyz[1] * inv_white[1], z = xyz[2] * inv_white[2];
    out[0] = 116.0f * y - 16.0f;
    out[1] = 500.0f * (x - y);
    out[2] = 200.0f * (y - z);
}

static void ycxcz_to_xyz(const float in[3], float xyz[3])
{
    const float y = (in[0] + 16.0f) / 116.0f;
    const float cx = in[1] / 500.0f;
    const float cz = in[2] / 200.0f;
    xyz[0] = (y + cx) * white[0];
    xyz[1] = y * white[1];
    xyz[2] = (y - cz) * white[2];
}

static float clamp01(float v)
{
    float lo = v > 0.0f ? v : 0.0f;
    return lo > 1.0f ? 1.0f : lo;
}

/* the Hunt-adjusted CIELab of a filtered YCxCz colour */
static void ycxcz_to_hunt_lab(const float ycc[3], float lab[3])
{
    float xyz[3], rgb[3];
    ycxcz_to_xyz(ycc, xyz);
    xyz_to_linear(xyz, rgb);
    for (int i = 0; i < 3; i++)
        rgb[i] = clamp01(rgb[i]);
    linear_to_xyz(rgb, xyz);
    xyz_to_lab(xyz, lab);
    lab[1] = 0.01f * lab[0] * lab[1];
    lab[2] = 0.01f * lab[0] * lab[2];
}

static float hyab(const float a[3], const float b[3])
{
    float dl = fabsf(a[0] - b[0]);
    float da = a[1] - b[1], db = a[2] - b[2];
    return dl + sqrtf(da * da + db * db);
}

/* the largest colour difference: between Hunt-adjusted green and blue */
static float max_colour_distance(void)
{
    const float green[3] = {0.0f, 1.0f, 0.0f}, blue[3] = {0.0f, 0.0f, 1.0f};
    float xyz[3], g[3], b[3];
    linear_to_xyz(green, xyz);
    xyz_to_lab(xyz, g);
    linear_to_xyz(blue, xyz);
    xyz_to_lab(xyz, b);
    g[1] = 0.01f * g[0] * g[1];
    g[2] = 0.01f * g[0] * g[2];
    b[1] = 0.01f * b[0] * b[1];
    b[2] = 0.01f * b[0] * b[2];
    return powf(hyab(g, b), flip_qc);
}

/* ---- the filters ---- */

static float csf_gauss(float x2, float a, float b)
{
    const float pi = FLIP_PI, pi2 = FLIP_PI * FLIP_PI;
    return a * sqrtf(pi / b) * expf(-pi2 * x2 / b);
}

/* one of the two separable factors of a Gaussian term of a sum */
static float csf_gauss_root(float x2, float a, float b)
{
    const float pi = FLIP_PI, pi2 = FLIP_PI * FLIP_PI;
    return sqrtf(a * sqrtf(pi / b)) * expf(-pi2 * x2 / b);
}

static int spatial_radius(float ppd)
{
    const float pi2 = FLIP_PI * FLIP_PI;
    float bmax = csf_b1[0];
    for (int i = 0; i < 3; i++) {
        bmax = csf_b1[i] > bmax ? csf_b1[i] : bmax;
        bmax = csf_b2[i] > bmax ? csf_b2[i] : bmax;
    }
    return (int)ceilf(3.0f * sqrtf(bmax / (2.0f * pi2)) * ppd);
}

static float feature_sigma(float ppd) { return 0.5f * flip_w * ppd; }

static int feature_radius(float ppd) { return (int)ceilf(3.0f * feature_sigma(ppd)); }

/* 1D weights of the spatial filters, 2r+1 each: Y, Cx (normalised to sum
 * 1) and the two factors of Cz (normalised so that the 2D sum of both
 * products is 1) */
static void spatial_filters(float ppd, int r, float *wy, float *wcx, float *wcz1, float *wcz2)
{
    const float dx = 1.0f / ppd;
    float sy = 0.0f, scx = 0.0f, s1 = 0.0f, s2 = 0.0f;
    for (int i = 0; i <= 2 * r; i++) {
        float x = (float)(i - r) * dx;
        float x2 = x * x;
        wy[i] = csf_gauss(x2, csf_a1[0], csf_b1[0]);
        wcx[i] = csf_gauss(x2, csf_a1[1], csf_b1[1]);
        wcz1[i] = csf_gauss_root(x2, csf_a1[2], csf_b1[2]);
        wcz2[i] = csf_gauss_root(x2, csf_a2[2], csf_b2[2]);
        sy += wy[i];
        scx += wcx[i];
        s1 += wcz1[i];
        s2 += wcz2[i];
    }
    const float ny = 1.0f / sy, ncx = 1.0f / scx;
    const float nz = 1.0f / sqrtf(s1 * s1 + s2 * s2);
    for (int i = 0; i <= 2 * r; i++) {
        wy[i] = wy[i] * ny;
        wcx[i] = wcx[i] * ncx;
        wcz1[i] = wcz1[i] * nz;
        wcz2[i] = wcz2[i] * nz;
    }
}

/* 1D Gaussian (sum 1), its first derivative and its second (positive
 * weights summing to 1, negative to -1) */
static void feature_filters(float ppd, int r, float *g, float *dg, float *ddg)
{
    const float sd = feature_sigma(ppd);
    float gs = 0.0f, dneg = 0.0f, dpos = 0.0f, ddneg = 0.0f, ddpos = 0.0f;
    for (int i = 0; i <= 2 * r; i++) {
        float x = (float)(i - r);
        float gi = expf(-(x * x) / (2.0f * sd * sd));
        gs += gi;
        float d = -x * gi;
        if (d > 0.0f)
            dpos += d;
        else
            dneg -= d;
        float dd = (x * x / (sd * sd) - 1.0f) * gi;
        if (dd > 0.0f)
            ddpos += dd;
        else
            ddneg -= dd;
        g[i] = gi;
        dg[i] = d;
        ddg[i] = dd;
    }
    for (int i = 0; i <= 2 * r; i++) {
        g[i] = g[i] / gs;
        dg[i] = dg[i] / (dg[i] > 0.0f ? dpos : dneg);
        ddg[i] = ddg[i] / (ddg[i] > 0.0f ? ddpos : ddneg);
    }
}

/* ---- the passes ---- */

/* rows of the horizontal pass, for image 0 (the reference) and 1 (the test) */
enum {
    H_Y,   /* Y through the Y filter */
    H_CX,  /* Cx through the Cx filter */
    H_CZ1, /* Cz through the first Cz factor */
    H_CZ2, /* Cz through the second */
    H_D,   /* normalised Y through the first derivative */
    H_DD,  /* ... the second derivative */
    H_G,   /* ... the Gaussian */
    H_PLANES
};

/* vertical accumulators a pixel row needs, per image */
enum { V_Y, V_CX, V_CZ1, V_CZ2, V_DX, V_DDX, V_DY, V_DDY, V_ROWS };

typedef struct flip_job {
    const uint8_t *image[2];
    int width, height;
    int rs, rf, rmax; /* spatial, feature, larger radius */
    const float *wy, *wcx, *wcz1, *wcz2, *g, *dg, *ddg;
    float *map;
    float cmax, pccmax;
    size_t bands;
    float lut[256]; /* the linear value of each sRGB byte */
    int failed;     /* an allocation in a band failed (only ever set to 1) */
} flip_job;

/* what one band of rows works in: the horizontal pass's rows in a ring of
 * 2 rmax + 1 rows (row yy in slot yy mod ring), a padded row of each
 * channel, and the vertical accumulators */
typedef struct flip_band {
    const flip_job *job;
    size_t ring;
    float *rows;    /* 2 * H_PLANES * ring rows of width */
    float *padded;  /* 4 rows of width + 2 rmax */
    float *acc;     /* 2 * V_ROWS rows of width */
} flip_band;

static float *hrow(const flip_band *b, int img, int which, int y)
{
    size_t w = (size_t)b->job->width;
    size_t slot = (size_t)y % b->ring;
    return b->rows + (((size_t)img * H_PLANES + (size_t)which) * b->ring + slot) * w;
}

/* out[x] = sum over taps t of w[t] * in[x + t], for x in [0, n); in is
 * padded so that in[x + t] for t in [0, 2r] is the clamped neighbour */
static void hfilter(const float *in, const float *w, int r, int n, float *out)
{
    for (int x = 0; x < n; x++)
        out[x] = 0.0f;
    for (int t = 0; t <= 2 * r; t++) {
        const float wt = w[t];
        const float *src = in + t;
        for (int x = 0; x < n; x++)
            out[x] = out[x] + wt * src[x];
    }
}

/* the horizontal pass of image row y into its ring slot */
static void horizontal_row(const flip_band *b, int y)
{
    const flip_job *job = b->job;
    const int w = job->width, rmax = job->rmax;
    const size_t padded = (size_t)w + 2 * (size_t)rmax;
    float *py = b->padded, *pcx = py + padded, *pcz = pcx + padded, *pn = pcz + padded;
    for (int img = 0; img < 2; img++) {
        const uint8_t *row = job->image[img] + (size_t)y * (size_t)w * 3;
        for (int x = 0; x < w; x++) {
            float rgb[3], xyz[3], ycc[3];
            for (int c = 0; c < 3; c++)
                rgb[c] = job->lut[row[3 * x + c]];
            linear_to_xyz(rgb, xyz);
            xyz_to_ycxcz(xyz, ycc);
            size_t i = (size_t)x + (size_t)rmax;
            py[i] = ycc[0];
            pcx[i] = ycc[1];
            pcz[i] = ycc[2];
            pn[i] = ycc[0] * (1.0f / 116.0f) + 16.0f / 116.0f;
        }
        const size_t first = (size_t)rmax, last = (size_t)rmax + (size_t)w - 1;
        for (size_t i = 0; i < (size_t)rmax; i++) {
            size_t hi = last + 1 + i;
            py[i] = py[first], pcx[i] = pcx[first], pcz[i] = pcz[first], pn[i] = pn[first];
            py[hi] = py[last], pcx[hi] = pcx[last], pcz[hi] = pcz[last], pn[hi] = pn[last];
        }
        const int ds = rmax - job->rs, df = rmax - job->rf;
        hfilter(py + ds, job->wy, job->rs, w, hrow(b, img, H_Y, y));
        hfilter(pcx + ds, job->wcx, job->rs, w, hrow(b, img, H_CX, y));
        hfilter(pcz + ds, job->wcz1, job->rs, w, hrow(b, img, H_CZ1, y));
        hfilter(pcz + ds, job->wcz2, job->rs, w, hrow(b, img, H_CZ2, y));
        hfilter(pn + df, job->dg, job->rf, w, hrow(b, img, H_D, y));
        hfilter(pn + df, job->ddg, job->rf, w, hrow(b, img, H_DD, y));
        hfilter(pn + df, job->g, job->rf, w, hrow(b, img, H_G, y));
    }
}

/* acc[x] += w * src[x] */
static void vaccumulate(float *acc, float wt, const float *src, int n)
{
    for (int x = 0; x < n; x++)
        acc[x] = acc[x] + wt * src[x];
}

static float remap_colour(float d, float cmax, float pccmax)
{
    if (d < pccmax)
        return d * (flip_pt / pccmax);
    return flip_pt + ((d - pccmax) / (cmax - pccmax)) * (1.0f - flip_pt);
}

static int clamp_row(int y, int h) { return y < 0 ? 0 : y > h - 1 ? h - 1 : y; }

/* the vertical pass of row y, and everything per pixel after it */
static void vertical_row(const flip_band *b, int y)
{
    const flip_job *job = b->job;
    const int w = job->width, h = job->height;
    float *acc = b->acc;
    const float norm = 1.0f / sqrtf(2.0f);
    memset(acc, 0, 2 * V_ROWS * (size_t)w * sizeof(float));
    for (int img = 0; img < 2; img++) {
        float *a = acc + (size_t)img * V_ROWS * (size_t)w;
#define ROW(i) (a + (size_t)(i) * (size_t)w)
        for (int t = -job->rs; t <= job->rs; t++) {
            int yy = clamp_row(y + t, h);
            size_t ti = (size_t)(t + job->rs);
            vaccumulate(ROW(V_Y), job->wy[ti], hrow(b, img, H_Y, yy), w);
            vaccumulate(ROW(V_CX), job->wcx[ti], hrow(b, img, H_CX, yy), w);
            vaccumulate(ROW(V_CZ1), job->wcz1[ti], hrow(b, img, H_CZ1, yy), w);
            vaccumulate(ROW(V_CZ2), job->wcz2[ti], hrow(b, img, H_CZ2, yy), w);
        }
        for (int t = -job->rf; t <= job->rf; t++) {
            int yy = clamp_row(y + t, h);
            size_t ti = (size_t)(t + job->rf);
            vaccumulate(ROW(V_DX), job->g[ti], hrow(b, img, H_D, yy), w);
            vaccumulate(ROW(V_DDX), job->g[ti], hrow(b, img, H_DD, yy), w);
            vaccumulate(ROW(V_DY), job->dg[ti], hrow(b, img, H_G, yy), w);
            vaccumulate(ROW(V_DDY), job->ddg[ti], hrow(b, img, H_G, yy), w);
        }
#undef ROW
    }
    const float *r = acc, *s = acc + V_ROWS * (size_t)w;
    float *out = job->map + (size_t)y * (size_t)w;
    for (int x = 0; x < w; x++) {
#define AT(base, i) (base)[(size_t)(i) * (size_t)w + (size_t)x]
        float ra[3] = {AT(r, V_Y), AT(r, V_CX), AT(r, V_CZ1) + AT(r, V_CZ2)};
        float sa[3] = {AT(s, V_Y), AT(s, V_CX), AT(s, V_CZ1) + AT(s, V_CZ2)};
        float rl[3], sl[3];
        ycxcz_to_hunt_lab(ra, rl);
        ycxcz_to_hunt_lab(sa, sl);
        float colour = remap_colour(powf(hyab(rl, sl), flip_qc), job->cmax, job->pccmax);

        float rdx = AT(r, V_DX), rdy = AT(r, V_DY), rddx = AT(r, V_DDX), rddy = AT(r, V_DDY);
        float sdx = AT(s, V_DX), sdy = AT(s, V_DY), sddx = AT(s, V_DDX), sddy = AT(s, V_DDY);
#undef AT
        float edge_r = sqrtf(rdx * rdx + rdy * rdy), edge_s = sqrtf(sdx * sdx + sdy * sdy);
        float point_r = sqrtf(rddx * rddx + rddy * rddy);
        float point_s = sqrtf(sddx * sddx + sddy * sddy);
        float de = fabsf(edge_r - edge_s), dp = fabsf(point_r - point_s);
        float feature = powf(norm * (de > dp ? de : dp), flip_qf);
        out[x] = powf(colour, 1.0f - feature);
    }
}

/* Band k of job->bands, contiguous rows: each row's horizontal pass once
 * (and, at the band's ends, the rmax rows beyond it that the vertical
 * filters reach), streamed through the ring. How many bands there are
 * changes what is computed twice, never a value. */
static void band(size_t k, void *ctx)
{
    flip_job *job = ctx;
    const int w = job->width, h = job->height, rmax = job->rmax;
    const int y0 = (int)((size_t)h * k / job->bands), y1 = (int)((size_t)h * (k + 1) / job->bands);
    if (y0 >= y1)
        return;
    flip_band b = {.job = job, .ring = 2 * (size_t)rmax + 1};
    if (b.ring > (size_t)h)
        b.ring = (size_t)h;
    b.rows = malloc(2 * H_PLANES * b.ring * (size_t)w * sizeof(float));
    b.padded = malloc(4 * ((size_t)w + 2 * (size_t)rmax) * sizeof(float));
    b.acc = malloc(2 * V_ROWS * (size_t)w * sizeof(float));
    if (!b.rows || !b.padded || !b.acc) {
        job->failed = 1;
    } else {
        int next = y0 - rmax > 0 ? y0 - rmax : 0;
        for (int y = y0; y < y1; y++) {
            int need = y + rmax < h - 1 ? y + rmax : h - 1;
            for (; next <= need; next++)
                horizontal_row(&b, next);
            vertical_row(&b, y);
        }
    }
    free(b.rows);
    free(b.padded);
    free(b.acc);
}

double glint_flip_ppd(double monitor_width_m, double resolution_x, double distance_m)
{
    if (!(isfinite(monitor_width_m) && monitor_width_m > 0 && isfinite(resolution_x) &&
          resolution_x > 0 && isfinite(distance_m) && distance_m > 0))
        return NAN;
    float wm = (float)monitor_width_m, rx = (float)resolution_x, d = (float)distance_m;
    return (double)(d * (rx / wm) * (FLIP_PI / 180.0f));
}

glint_result glint_flip_ldr(const uint8_t *reference, const uint8_t *test, int width, int height,
                            double ppd, unsigned threads, float **map, glint_error *err)
{
    if (map)
        *map = NULL;
    if (!reference || !test || !map)
        return glint__fail(err, GLINT_ERR_INVALID, "flip: NULL %s",
                           !reference ? "reference" : !test ? "test" : "map");
    if (width <= 0 || height <= 0)
        return glint__fail(err, GLINT_ERR_INVALID, "flip: size %dx%d is not positive", width,
                           height);
    if (!(ppd >= 1e-3 && ppd <= 1e5))
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "flip: pixels per degree %g is not in [0.001, 100000]", ppd);
    const float fppd = (float)ppd;
    const int rs = spatial_radius(fppd), rf = feature_radius(fppd);
    if (rs > MAX_RADIUS || rf > MAX_RADIUS || rs < 0 || rf < 0)
        return glint__fail(err, GLINT_ERR_DOMAIN, "flip: pixels per degree %g is too large", ppd);
    const size_t pixels = (size_t)width * (size_t)height;
    /* at most 2^28 pixels (16384 x 16384; the planes then take 15 GiB) */
    if ((size_t)width > MAX_PIXELS / (size_t)height)
        return glint__fail(err, GLINT_ERR_INVALID, "flip: size %dx%d is too large", width,
                           height);

    flip_job *job = calloc(1, sizeof *job);
    float *weights = malloc((size_t)(4 * (2 * rs + 1) + 3 * (2 * rf + 1)) * sizeof(float));
    float *out = malloc(pixels * sizeof(float));
    if (!job || !weights || !out) {
        free(job), free(weights), free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip: no memory for a %dx%d map", width,
                           height);
    }
    const size_t ns = (size_t)(2 * rs + 1), nf = (size_t)(2 * rf + 1);
    float *wy = weights, *wcx = wy + ns, *wcz1 = wcx + ns, *wcz2 = wcz1 + ns;
    float *g = wcz2 + ns, *dg = g + nf, *ddg = dg + nf;
    spatial_filters(fppd, rs, wy, wcx, wcz1, wcz2);
    feature_filters(fppd, rf, g, dg, ddg);
    for (int i = 0; i < 256; i++)
        job->lut[i] = clamp01(srgb_to_linear((float)i / 255.0f));
    job->image[0] = reference;
    job->image[1] = test;
    job->width = width;
    job->height = height;
    job->rs = rs;
    job->rf = rf;
    job->rmax = rs > rf ? rs : rf;
    job->wy = wy, job->wcx = wcx, job->wcz1 = wcz1, job->wcz2 = wcz2;
    job->g = g, job->dg = dg, job->ddg = ddg;
    job->map = out;
    job->cmax = max_colour_distance();
    job->pccmax = flip_pc * job->cmax;
    /* one band a thread, at least 64 rows a band */
    size_t bands = glint__thread_count(threads, GLINT__MAX_THREADS);
    size_t most = ((size_t)height + 63) / 64;
    job->bands = bands < most ? bands : most;
    glint__parallel_for(job->bands, threads, band, job, NULL, NULL);
    int failed = job->failed;
    free(weights);
    free(job);
    if (failed) {
        free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip: no memory for a band of rows");
    }
    *map = out;
    return GLINT_OK;
}

/* ---- pooling ---- */

/* A float's bits as an unsigned key in the order of the values: positive
 * floats with the sign bit set, negative ones with every bit flipped (so
 * -0 sorts just below +0; they are equal, and add alike). */
static uint32_t float_key(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u ^ ((u >> 31) ? 0xffffffffu : 0x80000000u);
}

static float key_float(uint32_t k)
{
    uint32_t u = k ^ ((k >> 31) ? 0x80000000u : 0xffffffffu);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* keys sorted ascending in place, tmp as large: least significant digit
 * first, three digits of 11, 11 and 10 bits; a digit all keys share is
 * skipped. Returns the array that holds the sorted keys. */
static uint32_t *radix_sort(uint32_t *keys, uint32_t *tmp, size_t n)
{
    enum { D = 3, BITS = 11, BUCKETS = 1 << BITS };
    static const unsigned shift[D] = {0, 11, 22};
    size_t (*count)[BUCKETS] = calloc(D, sizeof *count);
    if (!count)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        uint32_t k = keys[i];
        count[0][k & (BUCKETS - 1)]++;
        count[1][(k >> 11) & (BUCKETS - 1)]++;
        count[2][k >> 22]++;
    }
    uint32_t *src = keys, *dst = tmp;
    for (int d = 0; d < D; d++) {
        size_t *c = count[d];
        const unsigned sh = shift[d];
        if (c[(src[0] >> sh) & (BUCKETS - 1)] == n)
            continue;
        size_t sum = 0;
        for (int b = 0; b < BUCKETS; b++) {
            size_t v = c[b];
            c[b] = sum;
            sum += v;
        }
        for (size_t i = 0; i < n; i++) {
            uint32_t k = src[i];
            dst[c[(k >> sh) & (BUCKETS - 1)]++] = k;
        }
        uint32_t *swap = src;
        src = dst;
        dst = swap;
    }
    free(count);
    return src;
}

glint_result glint_flip_stats_of(const float *map, size_t count, glint_flip_stats *out,
                                 glint_error *err)
{
    if (!map || !out || count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "flip stats: %s",
                           count == 0 ? "no values" : "NULL argument");
    if (count > SIZE_MAX / (2 * sizeof(uint32_t)))
        return glint__fail(err, GLINT_ERR_INVALID, "flip stats: %zu values is too many", count);
    uint32_t *keys = malloc(2 * count * sizeof(uint32_t));
    if (!keys)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip stats: no memory for %zu values",
                           count);
    double sum = 0, max = (double)map[0];
    for (size_t i = 0; i < count; i++) {
        sum += (double)map[i];
        max = (double)map[i] > max ? (double)map[i] : max;
        keys[i] = float_key(map[i]);
    }
    const uint32_t *sorted = radix_sort(keys, keys + count, count);
    if (!sorted) {
        free(keys);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip stats: no memory for %zu values",
                           count);
    }
    double total = 0;
    for (size_t i = 0; i < count; i++)
        total += (double)key_float(sorted[i]);
    /* the first value at which the running sum of the sorted values
     * exceeds p * total, for p = 0.25, 0.5, 0.75; 0 when there is none */
    const double p[3] = {0.25, 0.5, 0.75};
    double at[3] = {0.0, 0.0, 0.0}, run = 0;
    int done[3] = {0, 0, 0}, found = 0;
    for (size_t i = 0; i < count && found < 3; i++) {
        double v = (double)key_float(sorted[i]);
        run += v;
        for (int k = 0; k < 3; k++)
            if (!done[k] && run > p[k] * total)
                at[k] = v, done[k] = 1, found++;
    }
    out->mean = sum / (double)count;
    out->max = max;
    out->first_quartile = at[0];
    out->weighted_median = at[1];
    out->third_quartile = at[2];
    free(keys);
    return GLINT_OK;
}
