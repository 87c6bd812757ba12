/* LDR-FLIP in float32, in the reference implementation's order of
 * operations where it changes bits: each filter sum runs over its taps in
 * ascending order from 0.0f, products left to right. The powers are not
 * powf's: the cube roots of the Lab conversion by Halley's iteration, the
 * 0.7 power and the final one by float log2 and exp2 polynomials, the 1/2
 * power by sqrt (each within a few units in the last place of powf; the
 * means of tests/data/flip agree with the reference's to under 7e-7).
 *
 * Each band of rows streams, one strip of at most STRIP columns after
 * another: a row's horizontal filters (with its colour conversion in
 * front) into a ring of rows that stays in L2, then, once the rows it
 * reaches are there, a row's vertical filters with everything per pixel
 * after them, 16 pixels at a time. Every pixel is computed on its own from
 * the same inputs in the same order, in the compiler's vectors of eight
 * lanes (IEEE per lane, no FMA), so the bits do not depend on how the
 * rows and columns are shared out, nor on the instructions (the AVX2
 * clone, SSE2, NEON or scalar code). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif


#include "../common/error.h"
#include "../common/parallel.h"
#include "flip.h"
#include "image.h"

/* ---- constants, float32 as the reference spells them ---- */

#define FLIP_PI 3.14159265358979f

/* the contrast sensitivity functions: a * sqrt(pi / b) * exp(-pi^2 x^2 / b)
 * per channel (Y, Cx, Cz), Cz the sum of two such terms */
static const float csf_a1[3] = {1.0f, 1.0f, 34.1f};
static const float csf_b1[3] = {0.0047f, 0.0053f, 0.04f};
static const float csf_a2[3] = {0.0f, 0.0f, 13.5f};
static const float csf_b2[3] = {1.0e-5f, 1.0e-5f, 0.025f};

static const float flip_qc = 0.7f, flip_pc = 0.4f, flip_pt = 0.95f, flip_w = 0.082f;
/* the feature exponent qf is 1/2: its power is a square root */

/* D65 white and its reciprocal */
static const float white[3] = {0.950428545f, 1.000000000f, 1.088900371f};
static const float inv_white[3] = {1.052156925f, 1.000000000f, 0.918357670f};

enum { MAX_RADIUS = 1 << 20 };
#define MAX_PIXELS ((size_t)1 << 28)

/* The map and the pooling's keys (8 MiB at 1080p) are allocated by
 * glint_image_alloc, in 2 MiB pages where Linux gives them: a fresh 4 KiB
 * page costs a fault when first touched (about 16 us in some VMs: 2048 of
 * them, over 20 ms, for one such buffer). Freed with free(). */
#define big_alloc glint_image_alloc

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

static float clamp01(float v)
{
    float lo = v > 0.0f ? v : 0.0f;
    return lo > 1.0f ? 1.0f : lo;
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

/* ---- eight pixels at a time ----
 *
 * The compiler's vector types (GCC and clang): each lane an IEEE float or
 * int as the scalar type, so the bits are those of the same operations one
 * lane at a time, whatever instructions carry them (SSE2, AVX2, NEON, or
 * none). Selects are bit masks, both arms computed. */

#if defined(__GNUC__) && !defined(__clang__)
#define FLIP_INLINE static inline __attribute__((always_inline))
#else
#define FLIP_INLINE static inline
#endif
#if defined(__GNUC__)
/* the 32-byte vectors never cross a call that is not inlined (GCC and
 * clang warn that passing them without AVX is another ABI) */
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

/* The passes' row functions, once for AVX2 and once for the baseline,
 * chosen at load time; the same bits either way (no FMA: the build's
 * -ffp-contract=off holds in both). Not with GLINT_SIMD=OFF. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    (!defined(GLINT_HAVE_X86_SIMD) || GLINT_HAVE_X86_SIMD)
#define FLIP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FLIP_CLONES
#endif

enum { VW = 8 };
typedef float vf __attribute__((vector_size(4 * VW)));
typedef int32_t vi __attribute__((vector_size(4 * VW)));
typedef float vf4 __attribute__((vector_size(16)));

FLIP_INLINE vf ldv(const float *p)
{
    vf v;
    memcpy(&v, p, sizeof v);
    return v;
}

FLIP_INLINE void stv(float *p, vf v) { memcpy(p, &v, sizeof v); }

FLIP_INLINE vf splat(float f) { return (vf){f, f, f, f, f, f, f, f}; }

/* m ? a : b, lane by lane (m all ones or all zeros) */
FLIP_INLINE vf sel(vi m, vf a, vf b) { return (vf)((m & (vi)a) | (~m & (vi)b)); }

FLIP_INLINE vf absv(vf a) { return (vf)((vi)a & 0x7fffffff); }

/* square roots, correctly rounded as sqrtf's: SQRTPS on x86-64 (sqrtf
 * itself is not vectorised, as it may set errno) */
FLIP_INLINE vf sqrtv(vf a)
{
#if defined(__x86_64__)
    const __m128 lo = _mm_sqrt_ps((__m128)__builtin_shufflevector(a, a, 0, 1, 2, 3));
    const __m128 hi = _mm_sqrt_ps((__m128)__builtin_shufflevector(a, a, 4, 5, 6, 7));
    return __builtin_shufflevector((vf4)lo, (vf4)hi, 0, 1, 2, 3, 4, 5, 6, 7);
#else
    vf r;
    for (int i = 0; i < VW; i++)
        r[i] = sqrtf(a[i]);
    return r;
#endif
}

/* log2 of x, x > 0 and finite: x = m 2^e with m in [sqrt(1/2), sqrt(2)),
 * log2 m = (2 / ln 2) atanh(r), r = (m - 1) / (m + 1), |r| < 0.1716, by
 * its series to r^11 (the next term is below 1e-9 of the sum) */
FLIP_INLINE vf log2v(vf x)
{
    const vi sub = x < 1.17549435e-38f; /* subnormal: scaled by 2^24 first */
    x = sel(sub, x * 16777216.0f, x);
    const vi u = (vi)x;
    vf e = __builtin_convertvector((u >> 23) - 127, vf);
    e = sel(sub, e - 24.0f, e);
    vf m = (vf)((u & 0x007fffff) | 0x3f800000);
    const vi big = m > 1.41421356f;
    m = sel(big, 0.5f * m, m);
    e = sel(big, e + 1.0f, e);
    const vf r = (m - 1.0f) / (m + 1.0f), r2 = r * r;
    vf p = r2 * (1.0f / 11.0f) + 1.0f / 9.0f;
    p = p * r2 + 1.0f / 7.0f;
    p = p * r2 + 1.0f / 5.0f;
    p = p * r2 + 1.0f / 3.0f;
    p = p * r2 + 1.0f;
    return e + (r * p) * 2.88539008f; /* 2 / ln 2 */
}

/* 2^z, z clamped to [-125, 125]: 2^k e^(f ln 2), k the nearest integer,
 * |f| <= 1/2, e^g by its Taylor series to g^7 */
FLIP_INLINE vf exp2v(vf z)
{
    z = sel(z < -125.0f, splat(-125.0f), z);
    z = sel(z > 125.0f, splat(125.0f), z);
    const float shift = 12582912.0f; /* 1.5 * 2^23: adding it rounds to an integer */
    const vf t = z + shift;
    const vf k = t - shift;
    const vf g = (z - k) * 0.693147181f;
    vf p = g * (1.0f / 5040.0f) + 1.0f / 720.0f;
    p = p * g + 1.0f / 120.0f;
    p = p * g + 1.0f / 24.0f;
    p = p * g + 1.0f / 6.0f;
    p = p * g + 0.5f;
    p = p * g + 1.0f;
    p = p * g + 1.0f;
    /* the low bits of t are k: k added to p's exponent */
    return (vf)((vi)p + ((vi)t << 23));
}

/* x^y for x >= 0 as powf gives it to a few units in the last place: 0^y
 * is 0 for y > 0, 1 for y = 0 */
FLIP_INLINE vf powv(vf x, vf y)
{
    const vi pos = x > 0.0f;
    const vf r = exp2v(y * log2v(sel(pos, x, splat(1.0f))));
    const vf at0 = sel(y > 0.0f, splat(0.0f), sel(y == 0.0f, splat(1.0f), splat(INFINITY)));
    return sel(pos, r, at0);
}

/* the cube root of t > 0 (normal): a first guess from the bits (the
 * exponent divided by 3), then two steps of Halley's iteration, each
 * tripling the correct digits (within 4 units in the last place of powf's
 * t^(1/3), 1 on average) */
FLIP_INLINE vf cbrtv(vf t)
{
    const vf third = __builtin_convertvector((vi)t, vf) * (1.0f / 3.0f);
    vf y = (vf)(__builtin_convertvector(third, vi) + 709921077);
    for (int i = 0; i < 2; i++) {
        const vf y3 = y * y * y;
        y = y * (y3 + 2.0f * t) / (2.0f * y3 + t);
    }
    return y;
}

FLIP_INLINE vf lab_fv(vf t)
{
    const float d = 6.0f / 29.0f;
    const float d2 = d * d;
    const float d3 = d * d2;
    const float k = 1.0f / (3.0f * d2);
    const float c = 4.0f / 29.0f;
    /* below d3 the line; t (and so the guess) may then be 0 or anything,
     * and the root is not used */
    return sel(t > d3, cbrtv(t), k * t + c);
}

FLIP_INLINE vf clampv(vf v)
{
    const vf lo = sel(v > 0.0f, v, splat(0.0f));
    return sel(lo > 1.0f, splat(1.0f), lo);
}

/* the Hunt-adjusted CIELab of eight filtered YCxCz colours: to XYZ, to
 * linear sRGB (D65), clamped to [0,1], back to XYZ, to CIELab (its cube
 * roots by cbrtv), a and b scaled by 0.01 L; in float, each operation as
 * the reference orders it */
FLIP_INLINE void hunt_labv(vf yy, vf cx, vf cz, vf lab[3])
{
    const vf y = (yy + 16.0f) / 116.0f, x1 = cx / 500.0f, z1 = cz / 200.0f;
    const vf X = (y + x1) * white[0], Y = y * white[1], Z = (y - z1) * white[2];
    const vf r = clampv(3.241003275f * X + -1.537398934f * Y + -0.498615861f * Z);
    const vf g = clampv(-0.969224334f * X + 1.875930071f * Y + 0.041554224f * Z);
    const vf b = clampv(0.055639423f * X + -0.204011202f * Y + 1.057148933f * Z);
    const float m00 = 10135552.0f / 24577794.0f, m01 = 8788810.0f / 24577794.0f,
                m02 = 4435075.0f / 24577794.0f;
    const float m10 = 2613072.0f / 12288897.0f, m11 = 8788810.0f / 12288897.0f,
                m12 = 887015.0f / 12288897.0f;
    const float m20 = 1425312.0f / 73733382.0f, m21 = 8788810.0f / 73733382.0f,
                m22 = 70074185.0f / 73733382.0f;
    const vf fx = lab_fv((m00 * r + m01 * g + m02 * b) * inv_white[0]);
    const vf fy = lab_fv((m10 * r + m11 * g + m12 * b) * inv_white[1]);
    const vf fz = lab_fv((m20 * r + m21 * g + m22 * b) * inv_white[2]);
    lab[0] = 116.0f * fy - 16.0f;
    lab[1] = 0.01f * lab[0] * (500.0f * (fx - fy));
    lab[2] = 0.01f * lab[0] * (200.0f * (fy - fz));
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

/* vertical sums a pixel needs, per image */
enum { V_Y, V_CX, V_CZ1, V_CZ2, V_DX, V_DDX, V_DY, V_DDY, V_ROWS };

/* pixels a block of the vertical pass and what follows it computes at once */
enum { BX = 16 };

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
 * channel, and the offsets of a row's vertical taps in the ring */
typedef struct flip_band {
    const flip_job *job;
    int sx, sw;    /* the strip of columns [sx, sx + sw) being computed */
    size_t ring;
    size_t stride; /* floats a ring row takes: the widest strip rounded up to 16 */
    float *rows;   /* 2 * H_PLANES * ring rows of stride */
    float *padded; /* 4 rows of stride + 2 rmax + VW */
    size_t *off;   /* 2 rs + 1 spatial taps, then 2 rf + 1 feature taps */
} flip_band;

/* columns a strip takes at most: its ring of rows then stays in a core's
 * L2 cache (2 * 7 * 21 rows of 320 floats at the default ppd, 368 KiB) */
enum { STRIP = 320 };

static float *plane(const flip_band *b, int img, int which)
{
    return b->rows + ((size_t)img * H_PLANES + (size_t)which) * b->ring * b->stride;
}

static float *hrow(const flip_band *b, int img, int which, int y)
{
    return plane(b, img, which) + ((size_t)y % b->ring) * b->stride;
}

/* out_k[x] = sum over taps t of w_k[t] * in_k[x + t], for x in [0, n),
 * for nk (1 to 4) filters with the same taps: each sum over its taps in
 * ascending order from 0.0f. in_k is padded so that in_k[x + t] for t in
 * [0, 2r] is the clamped neighbour. */
FLIP_INLINE void hfilter(int nk, const float *const in[4], const float *const w[4], int r, int n,
                         float *const out[4])
{
    const int taps = 2 * r + 1;
    int x = 0;
    for (; x + 2 * VW <= n; x += 2 * VW) {
        vf a[4][2] = {{{0}}};
        for (int t = 0; t < taps; t++)
            for (int k = 0; k < nk; k++) {
                const float wt = w[k][t];
                a[k][0] = a[k][0] + wt * ldv(in[k] + x + t);
                a[k][1] = a[k][1] + wt * ldv(in[k] + x + t + VW);
            }
        for (int k = 0; k < nk; k++) {
            stv(out[k] + x, a[k][0]);
            stv(out[k] + x + VW, a[k][1]);
        }
    }
    for (; x < n; x++)
        for (int k = 0; k < nk; k++) {
            float s = 0.0f;
            for (int t = 0; t < taps; t++)
                s = s + w[k][t] * in[k][x + t];
            out[k][x] = s;
        }
}

/* out_k[j] = sum over taps t of w_k[t] * (plane_k's ring row at
 * off[t])[x0 + j], for j in [0, n), n <= BX, for nk (1 to 4) sums with
 * the same taps; each in ascending order of t from 0.0f */
FLIP_INLINE void vsum(int nk, const float *const plane_k[4], const float *const w[4],
                      const size_t *off, int taps, size_t x0, int n, float out[][BX])
{
    if (n == BX) {
        vf a[4][2] = {{{0}}};
        for (int t = 0; t < taps; t++) {
            const size_t o = off[t] + x0;
            for (int k = 0; k < nk; k++) {
                const float wt = w[k][t];
                a[k][0] = a[k][0] + wt * ldv(plane_k[k] + o);
                a[k][1] = a[k][1] + wt * ldv(plane_k[k] + o + VW);
            }
        }
        for (int k = 0; k < nk; k++) {
            stv(out[k], a[k][0]);
            stv(out[k] + VW, a[k][1]);
        }
        return;
    }
    for (int j = 0; j < n; j++)
        for (int k = 0; k < nk; k++) {
            float s = 0.0f;
            for (int t = 0; t < taps; t++)
                s = s + w[k][t] * plane_k[k][off[t] + x0 + (size_t)j];
            out[k][j] = s;
        }
}

/* the horizontal pass of image row y, the strip's columns, into its ring
 * slot */
FLIP_CLONES static void horizontal_row(const flip_band *b, int y)
{
    const flip_job *job = b->job;
    const int w = job->width, rmax = job->rmax, sw = b->sw;
    const size_t padded = b->stride + 2 * (size_t)rmax + VW;
    float *py = b->padded, *pcx = py + padded, *pcz = pcx + padded, *pn = pcz + padded;
    for (int img = 0; img < 2; img++) {
        const uint8_t *row = job->image[img] + (size_t)y * (size_t)w * 3;
        /* the strip's columns and rmax either side, clamped to the image:
         * their linear RGB, then eight at a time their YCxCz (the same
         * operations as linear_to_xyz and xyz_to_ycxcz) */
        const int count = sw + 2 * rmax, vcount = (count + VW - 1) / VW * VW;
        for (int i = 0; i < vcount; i++) {
            const int xc = b->sx - rmax + i;
            const size_t x = (size_t)(xc < 0 ? 0 : xc > w - 1 ? w - 1 : xc);
            const int in = i < count;
            py[i] = in ? job->lut[row[3 * x]] : 0.0f;
            pcx[i] = in ? job->lut[row[3 * x + 1]] : 0.0f;
            pcz[i] = in ? job->lut[row[3 * x + 2]] : 0.0f;
        }
        const float m00 = 10135552.0f / 24577794.0f, m01 = 8788810.0f / 24577794.0f,
                    m02 = 4435075.0f / 24577794.0f;
        const float m10 = 2613072.0f / 12288897.0f, m11 = 8788810.0f / 12288897.0f,
                    m12 = 887015.0f / 12288897.0f;
        const float m20 = 1425312.0f / 73733382.0f, m21 = 8788810.0f / 73733382.0f,
                    m22 = 70074185.0f / 73733382.0f;
        for (int i = 0; i < vcount; i += VW) {
            const vf r = ldv(py + i), g = ldv(pcx + i), bl = ldv(pcz + i);
            const vf X = (m00 * r + m01 * g + m02 * bl) * inv_white[0];
            const vf Y = (m10 * r + m11 * g + m12 * bl) * inv_white[1];
            const vf Z = (m20 * r + m21 * g + m22 * bl) * inv_white[2];
            const vf yy = 116.0f * Y - 16.0f;
            stv(py + i, yy);
            stv(pcx + i, 500.0f * (X - Y));
            stv(pcz + i, 200.0f * (Y - Z));
            stv(pn + i, yy * (1.0f / 116.0f) + 16.0f / 116.0f);
        }
        const int ds = rmax - job->rs, df = rmax - job->rf;
        const float *const is[4] = {py + ds, pcx + ds, pcz + ds, pcz + ds};
        const float *const ws[4] = {job->wy, job->wcx, job->wcz1, job->wcz2};
        float *const os[4] = {hrow(b, img, H_Y, y), hrow(b, img, H_CX, y),
                              hrow(b, img, H_CZ1, y), hrow(b, img, H_CZ2, y)};
        const float *const in_f[4] = {pn + df, pn + df, pn + df, NULL};
        const float *const wf[4] = {job->dg, job->ddg, job->g, NULL};
        float *const of[4] = {hrow(b, img, H_D, y), hrow(b, img, H_DD, y), hrow(b, img, H_G, y),
                              NULL};
        hfilter(4, is, ws, job->rs, sw, os);
        hfilter(3, in_f, wf, job->rf, sw, of);
    }
}

static int clamp_row(int y, int h) { return y < 0 ? 0 : y > h - 1 ? h - 1 : y; }

/* everything per pixel after the vertical pass, for n <= BX pixels of
 * the vertical sums v[image][V_...][j] (BX of them set, the ones beyond n
 * to 0), eight at a time */
FLIP_INLINE void pixels(const flip_job *job, float v[2][V_ROWS][BX], int n, float *out)
{
    const float norm = 1.0f / sqrtf(2.0f);
    const float cmax = job->cmax, pccmax = job->pccmax;
    for (int j = 0; j < n; j += VW) {
#define V(img, i) ldv(&v[img][i][j])
        vf rl[3], sl[3];
        hunt_labv(V(0, V_Y), V(0, V_CX), V(0, V_CZ1) + V(0, V_CZ2), rl);
        hunt_labv(V(1, V_Y), V(1, V_CX), V(1, V_CZ1) + V(1, V_CZ2), sl);
        const vf da = rl[1] - sl[1], db = rl[2] - sl[2];
        const vf d = powv(absv(rl[0] - sl[0]) + sqrtv(da * da + db * db), splat(flip_qc));
        const vf colour = sel(d < pccmax, d * (flip_pt / pccmax),
                              flip_pt + ((d - pccmax) / (cmax - pccmax)) * (1.0f - flip_pt));
        const vf rdx = V(0, V_DX), rdy = V(0, V_DY), rddx = V(0, V_DDX), rddy = V(0, V_DDY);
        const vf sdx = V(1, V_DX), sdy = V(1, V_DY), sddx = V(1, V_DDX), sddy = V(1, V_DDY);
#undef V
        const vf edge_r = sqrtv(rdx * rdx + rdy * rdy), edge_s = sqrtv(sdx * sdx + sdy * sdy);
        const vf point_r = sqrtv(rddx * rddx + rddy * rddy);
        const vf point_s = sqrtv(sddx * sddx + sddy * sddy);
        const vf de = absv(edge_r - edge_s), dp = absv(point_r - point_s);
        /* the feature difference to the power qf = 1/2 */
        const vf feature = sqrtv(norm * sel(de > dp, de, dp));
        const vf e = powv(colour, 1.0f - feature);
        if (j + VW <= n) {
            stv(out + j, e);
        } else {
            for (int i = 0; i < n - j; i++)
                out[j + i] = e[i];
        }
    }
}

/* the vertical pass of row y, and everything per pixel after it, BX
 * pixels at a time */
FLIP_CLONES static void vertical_row(const flip_band *b, int y)
{
    const flip_job *job = b->job;
    const int w = job->width, h = job->height, rs = job->rs, rf = job->rf;
    const int ns = 2 * rs + 1, nf = 2 * rf + 1;
    size_t *offs = b->off, *offf = b->off + ns;
    for (int t = -rs; t <= rs; t++)
        offs[t + rs] = ((size_t)clamp_row(y + t, h) % b->ring) * b->stride;
    for (int t = -rf; t <= rf; t++)
        offf[t + rf] = ((size_t)clamp_row(y + t, h) % b->ring) * b->stride;
    const float *const ws[4] = {job->wy, job->wcx, job->wcz1, job->wcz2};
    const float *const wf[4] = {job->g, job->g, job->dg, job->ddg};
    float *out = job->map + (size_t)y * (size_t)w + (size_t)b->sx;
    float v[2][V_ROWS][BX];
    const int sw = b->sw;
    for (int x0 = 0; x0 < sw; x0 += BX) {
        const int n = sw - x0 < BX ? sw - x0 : BX;
        const size_t x = (size_t)x0;
        if (n < BX)
            memset(v, 0, sizeof v);
        for (int img = 0; img < 2; img++) {
            const float *const ps[4] = {plane(b, img, H_Y), plane(b, img, H_CX),
                                        plane(b, img, H_CZ1), plane(b, img, H_CZ2)};
            const float *const pf[4] = {plane(b, img, H_D), plane(b, img, H_DD),
                                        plane(b, img, H_G), plane(b, img, H_G)};
            vsum(4, ps, ws, offs, ns, x, n, &v[img][V_Y]);
            vsum(4, pf, wf, offf, nf, x, n, &v[img][V_DX]);
        }
        pixels(job, v, n, out + x0);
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
    /* strips of equal width (a multiple of 16 but for the last) */
    const int strips = (w + STRIP - 1) / STRIP;
    const int width = ((w + strips - 1) / strips + 15) / 16 * 16;
    b.stride = (size_t)width;
    size_t bytes = 2 * H_PLANES * b.ring * b.stride * sizeof(float);
    b.rows = aligned_alloc(64, (bytes + 63) / 64 * 64);
    b.padded = malloc(4 * (b.stride + 2 * (size_t)rmax + VW) * sizeof(float));
    b.off = malloc((size_t)(2 * job->rs + 1 + 2 * job->rf + 1) * sizeof(size_t));
    if (!b.rows || !b.padded || !b.off) {
        job->failed = 1;
    } else {
        for (b.sx = 0; b.sx < w; b.sx += width) {
            b.sw = w - b.sx < width ? w - b.sx : width;
            int next = y0 - rmax > 0 ? y0 - rmax : 0;
            for (int y = y0; y < y1; y++) {
                int need = y + rmax < h - 1 ? y + rmax : h - 1;
                for (; next <= need; next++)
                    horizontal_row(&b, next);
                vertical_row(&b, y);
            }
        }
    }
    free(b.rows);
    free(b.padded);
    free(b.off);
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
    float *out = big_alloc(pixels * sizeof(float));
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

/* keys[0, n) sorted ascending by their low `bits` bits (the bits above
 * are the same for all), tmp holding n more: least significant digit
 * first, digits of up to 11 bits; a digit all keys share is skipped.
 * Returns the array that holds the sorted keys. */
static uint32_t *lsd_sort(uint32_t *keys, uint32_t *tmp, size_t n, unsigned bits)
{
    enum { DIGIT = 11, BUCKETS = 1 << DIGIT };
    size_t count[BUCKETS];
    uint32_t *src = keys, *dst = tmp;
    for (unsigned sh = 0; sh < bits; sh += DIGIT) {
        const unsigned width = bits - sh < DIGIT ? bits - sh : DIGIT;
        const uint32_t mask = (1u << width) - 1;
        memset(count, 0, ((size_t)1 << width) * sizeof count[0]);
        for (size_t i = 0; i < n; i++)
            count[(src[i] >> sh) & mask]++;
        if (count[(src[0] >> sh) & mask] == n)
            continue;
        size_t sum = 0;
        for (uint32_t b = 0; b <= mask; b++) {
            size_t v = count[b];
            count[b] = sum;
            sum += v;
        }
        for (size_t i = 0; i < n; i++) {
            uint32_t k = src[i];
            dst[count[(k >> sh) & mask]++] = k;
        }
        uint32_t *swap = src;
        src = dst;
        dst = swap;
    }
    return src;
}

/* the keys of count values, sorted: into buckets by their top TOP bits
 * (one pass over the map to count, one to scatter), then each bucket by
 * its low bits, in cache; tmp as large as the largest bucket */
enum { TOP = 12 };

glint_result glint_flip_stats_of(const float *map, size_t count, glint_flip_stats *out,
                                 glint_error *err)
{
    if (!map || !out || count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "flip stats: %s",
                           count == 0 ? "no values" : "NULL argument");
    if (count > SIZE_MAX / sizeof(uint32_t))
        return glint__fail(err, GLINT_ERR_INVALID, "flip stats: %zu values is too many", count);
    const size_t buckets = (size_t)1 << TOP;
    const unsigned low = 32 - TOP;
    size_t *start = calloc(buckets + 1, sizeof *start);
    uint32_t *keys = big_alloc(count * sizeof(uint32_t));
    if (!start || !keys) {
        free(start), free(keys);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip stats: no memory for %zu values",
                           count);
    }
    double sum = 0, max = (double)map[0];
    for (size_t i = 0; i < count; i++) {
        sum += (double)map[i];
        max = (double)map[i] > max ? (double)map[i] : max;
        start[(float_key(map[i]) >> low) + 1]++;
    }
    size_t largest = 0;
    for (size_t b = 0; b < buckets; b++) {
        largest = start[b + 1] > largest ? start[b + 1] : largest;
        start[b + 1] += start[b];
    }
    /* start[b] is where bucket b begins; fill[b] where its next key goes */
    size_t *fill = malloc(buckets * sizeof *fill);
    if (!fill) {
        free(start), free(keys);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "flip stats: no memory for %zu values",
                           count);
    }
    memcpy(fill, start, buckets * sizeof *fill);
    for (size_t i = 0; i < count; i++) {
        uint32_t k = float_key(map[i]);
        keys[fill[k >> low]++] = k;
    }
    free(fill);
    uint32_t *tmp = NULL;
    double total = 0;
    for (size_t b = 0; b < buckets; b++) {
        size_t n = start[b + 1] - start[b];
        if (n == 0)
            continue;
        uint32_t *bk = keys + start[b];
        if (n <= 32) {
            /* a small bucket: insertion sort (a radix pass would clear and
             * sum 2048 counts for it) */
            for (size_t i = 1; i < n; i++) {
                uint32_t k = bk[i];
                size_t j = i;
                for (; j > 0 && bk[j - 1] > k; j--)
                    bk[j] = bk[j - 1];
                bk[j] = k;
            }
        } else {
            if (!tmp && !(tmp = big_alloc(largest * sizeof *tmp))) {
                free(start), free(keys);
                return glint__fail(err, GLINT_ERR_NO_MEMORY,
                                   "flip stats: no memory for %zu values", count);
            }
            uint32_t *sorted = lsd_sort(bk, tmp, n, low);
            if (sorted != bk)
                memcpy(bk, sorted, n * sizeof *bk);
        }
        for (size_t i = 0; i < n; i++)
            total += (double)key_float(bk[i]);
    }
    free(tmp);
    /* the first value at which the running sum of the sorted values
     * exceeds p * total, for p = 0.25, 0.5, 0.75; 0 when there is none */
    const double p[3] = {0.25, 0.5, 0.75};
    double at[3] = {0.0, 0.0, 0.0}, run = 0;
    int done[3] = {0, 0, 0}, found = 0;
    for (size_t i = 0; i < count && found < 3; i++) {
        double v = (double)key_float(keys[i]);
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
    free(start);
    free(keys);
    return GLINT_OK;
}
