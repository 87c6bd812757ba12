/* LDR-FLIP: the mean of three pairs of glint's renders against the value
 * the reference implementation prints for them (tests/data/flip/README.md);
 * zero for identical images; more error for more change of the same kind;
 * a moved edge above the same total change of intensity spread over a flat
 * region (where the pixels changed, and at the worst pixel); the same bits for any thread count; the default pixels per
 * degree; the weighted percentiles against values worked by hand; and bad
 * arguments refused. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "flip.h"
#include "image.h"

static double mean_of(const uint8_t *a, const uint8_t *b, int w, int h, unsigned threads)
{
    float *map = NULL;
    glint_error err;
    if (glint_flip_ldr(a, b, w, h, GLINT_FLIP_DEFAULT_PPD, threads, &map, &err) != GLINT_OK)
        fail_msg("flip: %s", err.message);
    glint_flip_stats st;
    assert_int_equal(glint_flip_stats_of(map, (size_t)w * (size_t)h, &st, NULL), GLINT_OK);
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        if (!(map[i] >= 0.0f && map[i] <= 1.0f))
            fail_msg("map value %g at %zu is outside [0,1]", (double)map[i], i);
    free(map);
    return st.mean;
}

static uint8_t *read_png(const char *name, int *w, int *h)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/data/flip/%s", GLINT_TEST_SOURCE_DIR, name);
    uint8_t *rgb = NULL;
    glint_error err;
    if (glint_image_read_png(path, w, h, &rgb, &err) != GLINT_OK)
        fail_msg("%s: %s", path, err.message);
    return rgb;
}

/* |mine - listed| <= 1e-5: the listed value is the reference's, to 6 decimals */
static void pair_mean(const char *ref, const char *test, double listed)
{
    int w, h, w2, h2;
    uint8_t *a = read_png(ref, &w, &h), *b = read_png(test, &w2, &h2);
    assert_int_equal(w, w2);
    assert_int_equal(h, h2);
    double mean = mean_of(a, b, w, h, 0);
    print_message("%s / %s: mean %.8f, the reference's %.6f, difference %+.2e\n", ref, test, mean,
                  listed, mean - listed);
    if (!(fabs(mean - listed) <= 1e-5))
        fail_msg("%s / %s: mean %.8f, the reference's %.6f", ref, test, mean, listed);
    free(a);
    free(b);
}

static void reference_means(void **state)
{
    (void)state;
    pair_mean("c_phong.png", "c_schlick.png", 0.007878);
    pair_mean("s_phong.png", "s_lyon.png", 0.041625);
    pair_mean("t_small.png", "t_moved.png", 0.019590);
}

static uint8_t *grey(int w, int h, uint8_t v)
{
    uint8_t *p = malloc(3 * (size_t)w * (size_t)h);
    assert_non_null(p);
    memset(p, v, 3 * (size_t)w * (size_t)h);
    return p;
}

static void fill_rect(uint8_t *p, int w, int x0, int y0, int x1, int y1, uint8_t v)
{
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            for (int c = 0; c < 3; c++)
                p[3 * ((size_t)y * (size_t)w + (size_t)x) + (size_t)c] = v;
}

/* a varied image: smooth colours and some hard edges */
static uint8_t *pattern(int w, int h)
{
    uint8_t *p = malloc(3 * (size_t)w * (size_t)h);
    assert_non_null(p);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *q = p + 3 * ((size_t)y * (size_t)w + (size_t)x);
            q[0] = (uint8_t)((x * 7 + y * 3) & 255);
            q[1] = (uint8_t)(((x / 9 + y / 7) & 1) ? 200 : 40);
            q[2] = (uint8_t)((x * y) & 255);
        }
    return p;
}

static void identical_is_zero(void **state)
{
    (void)state;
    const int w = 61, h = 37;
    uint8_t *a = pattern(w, h);
    float *map = NULL;
    assert_int_equal(glint_flip_ldr(a, a, w, h, GLINT_FLIP_DEFAULT_PPD, 2, &map, NULL), GLINT_OK);
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        if (map[i] != 0.0f)
            fail_msg("identical images: map[%zu] = %g", i, (double)map[i]);
    free(map);
    /* one pixel wide and one pixel high images work too */
    assert_int_equal(glint_flip_ldr(a, a, 1, 1, 67.0, 1, &map, NULL), GLINT_OK);
    assert_true(map[0] == 0.0f);
    free(map);
    free(a);
}

static void more_contrast_more_error(void **state)
{
    (void)state;
    const int w = 64, h = 64;
    uint8_t *ref = grey(w, h, 128);
    double last = 0;
    const uint8_t levels[] = {136, 150, 170, 200, 240};
    for (size_t i = 0; i < sizeof levels; i++) {
        uint8_t *t = grey(w, h, 128);
        fill_rect(t, w, 24, 24, 40, 40, levels[i]);
        double m = mean_of(ref, t, w, h, 1);
        if (!(m > last))
            fail_msg("square of %d on 128: mean %g, not above %g", levels[i], m, last);
        last = m;
        free(t);
    }
    free(ref);
}

/* the maximum of a pair's map, and its mean over the pixels that differ */
static void changed_stats(const uint8_t *a, const uint8_t *b, int w, int h, double *max,
                          double *mean_changed)
{
    float *map = NULL;
    assert_int_equal(glint_flip_ldr(a, b, w, h, GLINT_FLIP_DEFAULT_PPD, 1, &map, NULL), GLINT_OK);
    double sum = 0;
    size_t n = 0;
    *max = 0;
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        *max = map[i] > *max ? map[i] : *max;
        if (memcmp(a + 3 * i, b + 3 * i, 3) != 0)
            sum += map[i], n++;
    }
    assert_true(n > 0);
    *mean_changed = sum / (double)n;
    free(map);
}

/* An edge between 100 and 200 that moves by 4 pixels (a band of 4x64
 * pixels changes by 100 levels: 25600 levels in all) against the same
 * 25600 levels spread over a flat grey image of 100 (every pixel 6 or 7
 * levels brighter, the 7s on every fourth column). The moved edge scores
 * higher where it changed and at its worst pixel; the mean over the whole
 * image is not asserted: spread over 16 times the pixels, the colour term
 * (the difference to the power 0.7) gives the flat change the larger total
 * (0.1125 against 0.0785). */
static void moved_edge_beats_spread_change(void **state)
{
    (void)state;
    const int w = 64, h = 64;
    uint8_t *ref = grey(w, h, 100);
    fill_rect(ref, w, 32, 0, 64, h, 200);
    uint8_t *moved = grey(w, h, 100);
    fill_rect(moved, w, 28, 0, 64, h, 200);
    uint8_t *flat_ref = grey(w, h, 100);
    uint8_t *flat = grey(w, h, 106);
    for (int x = 0; x < w; x += 4)
        fill_rect(flat, w, x, 0, x + 1, h, 107);
    long total_edge = 0, total_flat = 0;
    for (size_t i = 0; i < 3 * (size_t)w * (size_t)h; i += 3) {
        total_edge += labs((long)moved[i] - (long)ref[i]);
        total_flat += labs((long)flat[i] - (long)flat_ref[i]);
    }
    assert_int_equal(total_edge, total_flat);
    double edge_max, edge_mean, flat_max, flat_mean;
    changed_stats(ref, moved, w, h, &edge_max, &edge_mean);
    changed_stats(flat_ref, flat, w, h, &flat_max, &flat_mean);
    print_message("moved edge: max %g, mean where changed %g; spread: max %g, mean where "
                  "changed %g\n",
                  edge_max, edge_mean, flat_max, flat_mean);
    assert_true(edge_max > flat_max);
    assert_true(edge_mean > flat_mean);
    free(ref), free(moved), free(flat_ref), free(flat);
}

static void same_bits_any_thread_count(void **state)
{
    (void)state;
    const int w = 203, h = 131;
    uint8_t *a = pattern(w, h), *b = pattern(w, h);
    for (size_t i = 0; i < 3 * (size_t)w * (size_t)h; i += 7)
        b[i] = (uint8_t)(b[i] ^ 0x35);
    float *m1 = NULL, *m2 = NULL, *m7 = NULL;
    assert_int_equal(glint_flip_ldr(a, b, w, h, 40.0, 1, &m1, NULL), GLINT_OK);
    assert_int_equal(glint_flip_ldr(a, b, w, h, 40.0, 2, &m2, NULL), GLINT_OK);
    assert_int_equal(glint_flip_ldr(a, b, w, h, 40.0, 7, &m7, NULL), GLINT_OK);
    assert_memory_equal(m1, m2, (size_t)w * (size_t)h * sizeof(float));
    assert_memory_equal(m1, m7, (size_t)w * (size_t)h * sizeof(float));
    free(m1), free(m2), free(m7), free(a), free(b);
}

static void default_ppd(void **state)
{
    (void)state;
    /* the reference computes its default in float: 0.7 * (3840 / 0.7) * pi / 180 */
    const float pi = 3.14159265358979f;
    float ref = 0.7f * (3840.0f / 0.7f) * (pi / 180.0f);
    assert_true(glint_flip_ppd(0.7, 3840, 0.7) == (double)ref);
    assert_true(GLINT_FLIP_DEFAULT_PPD == (double)ref);
    assert_true(fabs(GLINT_FLIP_DEFAULT_PPD - 67.0206) < 1e-4);
    assert_true(isnan(glint_flip_ppd(0, 3840, 0.7)));
    assert_true(isnan(glint_flip_ppd(0.7, NAN, 0.7)));
}

static void weighted_percentiles(void **state)
{
    (void)state;
    /* sorted 0, 0.1, 0.2, 0.3, 0.4 (sum 1.0), running sums 0, 0.1, 0.3, 0.6,
     * 1.0: the first above 0.25 is at 0.2, above 0.5 at 0.3, above 0.75 at
     * 0.4 */
    const float map[] = {0.3f, 0.0f, 0.4f, 0.1f, 0.2f};
    glint_flip_stats st;
    assert_int_equal(glint_flip_stats_of(map, 5, &st, NULL), GLINT_OK);
    assert_true(fabs(st.mean - 0.2) < 1e-7);
    assert_true(st.first_quartile == (double)0.2f);
    assert_true(st.weighted_median == (double)0.3f);
    assert_true(st.third_quartile == (double)0.4f);
    assert_true(st.max == (double)0.4f);
    /* one large value holds most of the weight: 0.1 x 4 + 0.9 (sum 1.3);
     * running 0.1, 0.2, 0.3, 0.4, 1.3: 0.25 * 1.3 = 0.325 first exceeded at
     * 0.4, i.e. by the fourth 0.1; 0.65 and 0.975 only by the 0.9 */
    const float skew[] = {0.1f, 0.9f, 0.1f, 0.1f, 0.1f};
    assert_int_equal(glint_flip_stats_of(skew, 5, &st, NULL), GLINT_OK);
    assert_true(st.first_quartile == (double)0.1f);
    assert_true(st.weighted_median == (double)0.9f);
    assert_true(st.third_quartile == (double)0.9f);
    /* all zero: nothing exceeds 0 */
    const float zero[] = {0.0f, 0.0f, 0.0f};
    assert_int_equal(glint_flip_stats_of(zero, 3, &st, NULL), GLINT_OK);
    assert_true(st.weighted_median == 0.0 && st.mean == 0.0 && st.max == 0.0);
    assert_int_equal(glint_flip_stats_of(NULL, 3, &st, NULL), GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_stats_of(zero, 0, &st, NULL), GLINT_ERR_INVALID);
}

/* ---- the map by a direct computation in double, libm's pow: each
 * filter as two nested sums over clamped neighbours, every pixel on its
 * own ---- */

static const double ref_pi = 3.14159265358979;

static void ref_lin_to_xyz(const double c[3], double o[3])
{
    o[0] = (10135552.0 * c[0] + 8788810.0 * c[1] + 4435075.0 * c[2]) / 24577794.0;
    o[1] = (2613072.0 * c[0] + 8788810.0 * c[1] + 887015.0 * c[2]) / 12288897.0;
    o[2] = (1425312.0 * c[0] + 8788810.0 * c[1] + 70074185.0 * c[2]) / 73733382.0;
}

static const double ref_white[3] = {0.950428545, 1.0, 1.088900371};

static double ref_lab_f(double t)
{
    const double d = 6.0 / 29.0;
    return t > d * d * d ? pow(t, 1.0 / 3.0) : t / (3.0 * d * d) + 4.0 / 29.0;
}

/* Hunt-adjusted Lab of linear RGB */
static void ref_hunt_lab(const double rgb[3], double lab[3])
{
    double xyz[3];
    ref_lin_to_xyz(rgb, xyz);
    double fx = ref_lab_f(xyz[0] / ref_white[0]), fy = ref_lab_f(xyz[1] / ref_white[1]);
    double fz = ref_lab_f(xyz[2] / ref_white[2]);
    lab[0] = 116.0 * fy - 16.0;
    lab[1] = 0.01 * lab[0] * 500.0 * (fx - fy);
    lab[2] = 0.01 * lab[0] * 200.0 * (fy - fz);
}

static double ref_hyab(const double a[3], const double b[3])
{
    return fabs(a[0] - b[0]) + sqrt((a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* sum over (i, j) in [-r, r]^2 of h[i] v[j] p(x + i, y + j), clamped */
static double ref_filter(const double *p, int w, int h, int x, int y, const double *hw,
                         const double *vw, int r)
{
    double s = 0;
    for (int j = -r; j <= r; j++) {
        int yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
        double row = 0;
        for (int i = -r; i <= r; i++) {
            int xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
            row += hw[i + r] * p[(size_t)yy * (size_t)w + (size_t)xx];
        }
        s += vw[j + r] * row;
    }
    return s;
}

static float *ref_map(const uint8_t *img[2], int w, int h, double ppd)
{
    const float fp = (float)ppd, pi2f = 3.14159265358979f * 3.14159265358979f;
    const int rs = (int)ceilf(3.0f * sqrtf(0.04f / (2.0f * pi2f)) * fp);
    const int rf = (int)ceilf(3.0f * (0.5f * 0.082f * fp));
    const int ns = 2 * rs + 1, nf = 2 * rf + 1;
    double *wy = calloc((size_t)(4 * ns + 3 * nf), sizeof(double));
    assert_non_null(wy);
    double *wcx = wy + ns, *wz1 = wcx + ns, *wz2 = wz1 + ns, *g = wz2 + ns, *dg = g + nf,
           *ddg = dg + nf;
    const double pi = ref_pi, pi2 = pi * pi;
    double sy = 0, sx = 0, s1 = 0, s2 = 0;
    for (int i = 0; i < ns; i++) {
        double x = (double)(i - rs) / ppd, x2 = x * x;
        wy[i] = sqrt(pi / 0.0047) * exp(-pi2 * x2 / 0.0047);
        wcx[i] = sqrt(pi / 0.0053) * exp(-pi2 * x2 / 0.0053);
        wz1[i] = sqrt(34.1 * sqrt(pi / 0.04)) * exp(-pi2 * x2 / 0.04);
        wz2[i] = sqrt(13.5 * sqrt(pi / 0.025)) * exp(-pi2 * x2 / 0.025);
        sy += wy[i], sx += wcx[i], s1 += wz1[i], s2 += wz2[i];
    }
    for (int i = 0; i < ns; i++) {
        wy[i] /= sy, wcx[i] /= sx;
        wz1[i] /= sqrt(s1 * s1 + s2 * s2), wz2[i] /= sqrt(s1 * s1 + s2 * s2);
    }
    const double sd = 0.5 * 0.082 * ppd;
    double gs = 0, dp = 0, dn = 0, ddp = 0, ddn = 0;
    for (int i = 0; i < nf; i++) {
        double x = (double)(i - rf);
        g[i] = exp(-x * x / (2 * sd * sd));
        dg[i] = -x * g[i];
        ddg[i] = (x * x / (sd * sd) - 1) * g[i];
        gs += g[i];
        dp += dg[i] > 0 ? dg[i] : 0, dn -= dg[i] < 0 ? dg[i] : 0;
        ddp += ddg[i] > 0 ? ddg[i] : 0, ddn -= ddg[i] < 0 ? ddg[i] : 0;
    }
    for (int i = 0; i < nf; i++) {
        g[i] /= gs;
        dg[i] /= dg[i] > 0 ? dp : dn;
        ddg[i] /= ddg[i] > 0 ? ddp : ddn;
    }
    const size_t n = (size_t)w * (size_t)h;
    double *pl = malloc(8 * n * sizeof(double)); /* Y, Cx, Cz, (Y+16)/116 of both */
    assert_non_null(pl);
    for (int k = 0; k < 2; k++)
        for (size_t i = 0; i < n; i++) {
            double c[3], xyz[3];
            for (int j = 0; j < 3; j++) {
                double v = img[k][3 * i + (size_t)j] / 255.0;
                c[j] = v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
            }
            ref_lin_to_xyz(c, xyz);
            double yy = xyz[1] / ref_white[1];
            pl[(4 * (size_t)k + 0) * n + i] = 116.0 * yy - 16.0;
            pl[(4 * (size_t)k + 1) * n + i] = 500.0 * (xyz[0] / ref_white[0] - yy);
            pl[(4 * (size_t)k + 2) * n + i] = 200.0 * (yy - xyz[2] / ref_white[2]);
            pl[(4 * (size_t)k + 3) * n + i] = yy;
        }
    const double green[3] = {0, 1, 0}, blue[3] = {0, 0, 1};
    double lg[3], lb[3];
    ref_hunt_lab(green, lg);
    ref_hunt_lab(blue, lb);
    const double cmax = pow(ref_hyab(lg, lb), 0.7), pcc = 0.4 * cmax;
    float *map = malloc(n * sizeof(float));
    assert_non_null(map);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double lab[2][3], edge[2], point[2];
            for (int k = 0; k < 2; k++) {
                const double *py = pl + 4 * (size_t)k * n, *pcx = py + n, *pcz = pcx + n,
                             *pn = pcz + n;
                double ycc[3] = {ref_filter(py, w, h, x, y, wy, wy, rs),
                                 ref_filter(pcx, w, h, x, y, wcx, wcx, rs),
                                 ref_filter(pcz, w, h, x, y, wz1, wz1, rs) +
                                     ref_filter(pcz, w, h, x, y, wz2, wz2, rs)};
                double yy = (ycc[0] + 16.0) / 116.0;
                double xyz[3] = {(yy + ycc[1] / 500.0) * ref_white[0], yy,
                                 (yy - ycc[2] / 200.0) * ref_white[2]};
                double rgb[3] = {
                    3.241003275 * xyz[0] - 1.537398934 * xyz[1] - 0.498615861 * xyz[2],
                    -0.969224334 * xyz[0] + 1.875930071 * xyz[1] + 0.041554224 * xyz[2],
                    0.055639423 * xyz[0] - 0.204011202 * xyz[1] + 1.057148933 * xyz[2]};
                for (int j = 0; j < 3; j++)
                    rgb[j] = rgb[j] < 0 ? 0 : rgb[j] > 1 ? 1 : rgb[j];
                ref_hunt_lab(rgb, lab[k]);
                double dx = ref_filter(pn, w, h, x, y, dg, g, rf);
                double dy = ref_filter(pn, w, h, x, y, g, dg, rf);
                double ddx = ref_filter(pn, w, h, x, y, ddg, g, rf);
                double ddy = ref_filter(pn, w, h, x, y, g, ddg, rf);
                edge[k] = sqrt(dx * dx + dy * dy);
                point[k] = sqrt(ddx * ddx + ddy * ddy);
            }
            double d = pow(ref_hyab(lab[0], lab[1]), 0.7);
            double colour = d < pcc ? d * 0.95 / pcc : 0.95 + (d - pcc) / (cmax - pcc) * 0.05;
            double de = fabs(edge[0] - edge[1]), dpt = fabs(point[0] - point[1]);
            double feature = pow((de > dpt ? de : dpt) / sqrt(2.0), 0.5);
            map[(size_t)y * (size_t)w + (size_t)x] = (float)pow(colour, 1.0 - feature);
        }
    free(pl);
    free(wy);
    return map;
}

/* glint's map against the direct one, pixel by pixel: float32 against
 * double, so close but not equal */
static void map_against_direct(const uint8_t *a, const uint8_t *b, int w, int h, double ppd,
                               const char *what)
{
    float *map = NULL;
    assert_int_equal(glint_flip_ldr(a, b, w, h, ppd, 2, &map, NULL), GLINT_OK);
    const uint8_t *img[2] = {a, b};
    float *ref = ref_map(img, w, h, ppd);
    double worst = 0, sum = 0, rsum = 0;
    size_t at = 0;
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        double d = fabs((double)map[i] - (double)ref[i]);
        if (d > worst)
            worst = d, at = i;
        sum += map[i], rsum += ref[i];
    }
    double n = (double)w * (double)h;
    print_message("%s: worst pixel %.3g (%g against %g), means %.9f and %.9f\n", what, worst,
                  (double)map[at], (double)ref[at], sum / n, rsum / n);
    if (!(worst < 2e-4 && fabs(sum - rsum) / n < 2e-6))
        fail_msg("%s: worst pixel off by %g, means %.9f and %.9f", what, worst, sum / n,
                 rsum / n);
    free(map);
    free(ref);
}

static void map_matches_direct_computation(void **state)
{
    (void)state;
    const int w = 97, h = 53;
    uint8_t *a = pattern(w, h), *b = pattern(w, h);
    for (size_t i = 0; i < 3 * (size_t)w * (size_t)h; i += 5)
        b[i] = (uint8_t)(b[i] ^ 0x2c);
    map_against_direct(a, b, w, h, 40.0, "pattern, 40 ppd");
    map_against_direct(a, b, w, h, 9.5, "pattern, 9.5 ppd");
    /* near black and near white, small and large differences */
    for (size_t i = 0; i < 3 * (size_t)w * (size_t)h; i++) {
        a[i] = (uint8_t)(i % 7 == 0 ? 255 : i % 11 == 0 ? 1 : a[i] / 16);
        b[i] = (uint8_t)(i % 13 == 0 ? 255 - a[i] : a[i] + (i % 3 == 0));
    }
    map_against_direct(a, b, w, h, 25.0, "dark, 25 ppd");
    free(a), free(b);
}

/* wider than a strip of columns (320) and taller than a band: the same
 * bits for any thread count, and where strips meet */
static void same_bits_across_strips(void **state)
{
    (void)state;
    const int w = 1000, h = 150;
    uint8_t *a = pattern(w, h), *b = pattern(w, h);
    for (size_t i = 0; i < 3 * (size_t)w * (size_t)h; i += 11)
        b[i] = (uint8_t)(b[i] ^ 0x51);
    float *m1 = NULL, *m2 = NULL, *m3 = NULL;
    assert_int_equal(glint_flip_ldr(a, b, w, h, 80.0, 1, &m1, NULL), GLINT_OK);
    assert_int_equal(glint_flip_ldr(a, b, w, h, 80.0, 2, &m2, NULL), GLINT_OK);
    assert_int_equal(glint_flip_ldr(a, b, w, h, 80.0, 3, &m3, NULL), GLINT_OK);
    assert_memory_equal(m1, m2, (size_t)w * (size_t)h * sizeof(float));
    assert_memory_equal(m1, m3, (size_t)w * (size_t)h * sizeof(float));
    /* 120 columns of the pair alone: away from their borders (by more
     * than the filters' radii, 11 and 10 pixels at 80 ppd) the same bits
     * as in the whole */
    const int x0 = 300, cw = 120;
    uint8_t *ca = malloc(3 * (size_t)cw * (size_t)h), *cb = malloc(3 * (size_t)cw * (size_t)h);
    assert_non_null(ca);
    assert_non_null(cb);
    for (int y = 0; y < h; y++) {
        memcpy(ca + 3 * (size_t)y * (size_t)cw, a + 3 * ((size_t)y * (size_t)w + (size_t)x0),
               3 * (size_t)cw);
        memcpy(cb + 3 * (size_t)y * (size_t)cw, b + 3 * ((size_t)y * (size_t)w + (size_t)x0),
               3 * (size_t)cw);
    }
    float *mc = NULL;
    assert_int_equal(glint_flip_ldr(ca, cb, cw, h, 80.0, 1, &mc, NULL), GLINT_OK);
    for (int y = 0; y < h; y++)
        for (int x = 20; x < cw - 20; x++)
            if (memcmp(&mc[(size_t)y * (size_t)cw + (size_t)x],
                       &m1[(size_t)y * (size_t)w + (size_t)(x0 + x)], sizeof(float)) != 0)
                fail_msg("column %d row %d: %g alone, %g in the whole", x0 + x, y,
                         (double)mc[(size_t)y * (size_t)cw + (size_t)x],
                         (double)m1[(size_t)y * (size_t)w + (size_t)(x0 + x)]);
    free(m1), free(m2), free(m3), free(mc), free(a), free(b), free(ca), free(cb);
}

/* the pooled values by their definition: a sorted copy (qsort), each
 * percentile its own walk, the sums in double */
static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static double sorted_percentile(const float *sorted, size_t n, double total, double p)
{
    double run = 0;
    for (size_t i = 0; i < n; i++) {
        run += (double)sorted[i];
        if (run > p * total)
            return (double)sorted[i];
    }
    return 0.0;
}

static void stats_by_definition(const float *map, size_t n, glint_flip_stats *st)
{
    float *sorted = malloc(n * sizeof(float));
    assert_non_null(sorted);
    memcpy(sorted, map, n * sizeof(float));
    qsort(sorted, n, sizeof(float), cmp_float);
    double sum = 0, max = (double)map[0], total = 0;
    for (size_t i = 0; i < n; i++) {
        sum += (double)map[i];
        max = (double)map[i] > max ? (double)map[i] : max;
    }
    for (size_t i = 0; i < n; i++)
        total += (double)sorted[i];
    st->mean = sum / (double)n;
    st->max = max;
    st->first_quartile = sorted_percentile(sorted, n, total, 0.25);
    st->weighted_median = sorted_percentile(sorted, n, total, 0.5);
    st->third_quartile = sorted_percentile(sorted, n, total, 0.75);
    free(sorted);
}

static void stats_match_definition(const float *map, size_t n, const char *what)
{
    glint_flip_stats got, want;
    assert_int_equal(glint_flip_stats_of(map, n, &got, NULL), GLINT_OK);
    stats_by_definition(map, n, &want);
    const double g[5] = {got.mean, got.weighted_median, got.first_quartile, got.third_quartile,
                         got.max};
    const double w[5] = {want.mean, want.weighted_median, want.first_quartile,
                         want.third_quartile, want.max};
    static const char *const name[5] = {"mean", "median", "first quartile", "third quartile",
                                        "max"};
    for (int i = 0; i < 5; i++)
        if (memcmp(&g[i], &w[i], sizeof g[i]) != 0)
            fail_msg("%s, %zu values: %s %.17g, by the definition %.17g", what, n, name[i], g[i],
                     w[i]);
}

/* the pooled values, to the bit, against the sorted definition: random
 * values of every magnitude in [0,1], many zeros and repeats, negative
 * values and -0, one value, and a real map */
static void stats_bits_of_definition(void **state)
{
    (void)state;
    const size_t n = 300007;
    float *v = malloc(n * sizeof(float));
    assert_non_null(v);
    uint32_t s = 12345u;
#define NEXT() (s ^= s << 13, s ^= s >> 17, s ^= s << 5, s)
    for (size_t i = 0; i < n; i++)
        v[i] = (float)(NEXT() >> 8) / 16777216.0f;
    stats_match_definition(v, n, "uniform");
    for (size_t i = 0; i < n; i++) {
        uint32_t r = NEXT();
        v[i] = (r & 3) == 0 ? 0.0f : ldexpf((float)(r >> 9) / 8388608.0f, -(int)((r >> 2) & 63));
    }
    stats_match_definition(v, n, "zeros and small values");
    for (size_t i = 0; i < n; i++)
        v[i] = (float)(NEXT() % 17) / 16.0f;
    stats_match_definition(v, n, "repeats");
    for (size_t i = 0; i < n; i++) {
        uint32_t r = NEXT();
        v[i] = (r & 7) == 0 ? -0.0f : (float)((int)(r >> 8) - (1 << 23)) / 8388608.0f;
    }
    stats_match_definition(v, n, "negative values and -0");
    for (size_t i = 0; i < n; i++)
        v[i] = (float)(NEXT() >> 8) / 16777216.0f - 0.9f;
    stats_match_definition(v, n, "mostly negative");
    for (size_t i = 0; i < 3000; i++) {
        uint32_t r = NEXT();
        v[i] = ldexpf(1.0f + (float)(r >> 12) / 1048576.0f, -(int)(r % 61));
    }
    stats_match_definition(v, 3000, "few values, many buckets");
    v[0] = 0.625f;
    stats_match_definition(v, 1, "one value");
    memset(v, 0, n * sizeof(float));
    stats_match_definition(v, n, "all zero");
#undef NEXT
    free(v);
    int w, h, w2, h2;
    uint8_t *a = read_png("s_phong.png", &w, &h), *b = read_png("s_lyon.png", &w2, &h2);
    float *map = NULL;
    assert_int_equal(glint_flip_ldr(a, b, w, h, GLINT_FLIP_DEFAULT_PPD, 0, &map, NULL), GLINT_OK);
    stats_match_definition(map, (size_t)w * (size_t)h, "s_phong / s_lyon");
    free(map), free(a), free(b);
}

static void bad_arguments(void **state)
{
    (void)state;
    uint8_t px[12] = {0};
    float *map = (float *)px; /* set to NULL by every refusal */
    glint_error err;
    assert_int_equal(glint_flip_ldr(NULL, px, 2, 2, 67, 1, &map, &err), GLINT_ERR_INVALID);
    assert_null(map);
    assert_int_equal(glint_flip_ldr(px, NULL, 2, 2, 67, 1, &map, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_ldr(px, px, 2, 2, 67, 1, NULL, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_ldr(px, px, 0, 2, 67, 1, &map, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_ldr(px, px, 2, -1, 67, 1, &map, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_ldr(px, px, 2, 2, 0, 1, &map, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_flip_ldr(px, px, 2, 2, -3, 1, &map, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_flip_ldr(px, px, 2, 2, NAN, 1, &map, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_flip_ldr(px, px, 2, 2, INFINITY, 1, &map, &err), GLINT_ERR_DOMAIN);
    assert_null(map);
    /* more than 2^28 pixels: refused before anything is allocated */
    assert_int_equal(glint_flip_ldr(px, px, 2147483647, 2147483647, 67, 1, &map, &err),
                     GLINT_ERR_INVALID);
    assert_null(map);
    assert_int_equal(glint_flip_ldr(px, px, 2147483647, 1 << 20, 67, 1, &map, &err),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_flip_ldr(px, px, 1 << 15, 1 << 14, 67, 1, &map, &err),
                     GLINT_ERR_INVALID);
    assert_null(map);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reference_means),
        cmocka_unit_test(identical_is_zero),
        cmocka_unit_test(more_contrast_more_error),
        cmocka_unit_test(moved_edge_beats_spread_change),
        cmocka_unit_test(same_bits_any_thread_count),
        cmocka_unit_test(same_bits_across_strips),
        cmocka_unit_test(map_matches_direct_computation),
        cmocka_unit_test(default_ppd),
        cmocka_unit_test(weighted_percentiles),
        cmocka_unit_test(stats_bits_of_definition),
        cmocka_unit_test(bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
