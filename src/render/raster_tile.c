/* One tile: its buffers, the z-buffer of its samples (the nearest
 * triangle and its weights, by exact edge functions; small triangles four
 * samples at a time in 32-bit lanes), and the writes of its pixels to
 * the frame, resolved from the shaded samples (shade.c) or background. */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster_internal.h"

void glint__tile_buffers_free(tile_buffers *b)
{
    free(b->inv_z);
    free(b->tri);
    free(b->q1);
    free(b->q2);
    free(b->sample);
    free(b->group);
    free(b->f[0]);
    free(b->gather_in);
    free(b->gather_out);
    free(b->gather_idx);
    free(b->rgb);
    free(b->spec);
    memset(b, 0, sizeof *b);
}

int glint__tile_buffers_alloc(tile_buffers *b, size_t samples)
{
    memset(b, 0, sizeof *b);
    size_t padded = (samples + VW - 1) / VW * VW;
    /* the rasteriser's vectors may read and write back (unchanged) up to
     * three samples past the last */
    b->inv_z = malloc((samples + 3) * sizeof *b->inv_z);
    b->tri = malloc((samples + 3) * sizeof *b->tri);
    b->q1 = malloc((samples + 3) * sizeof *b->q1);
    b->q2 = malloc((samples + 3) * sizeof *b->q2);
    b->sample = malloc(samples * sizeof *b->sample);
    b->group = malloc(samples);
    b->f[0] = malloc(F_COUNT * padded * sizeof(float));
    b->gather_in = malloc(samples * sizeof *b->gather_in);
    b->gather_out = malloc(samples * sizeof *b->gather_out);
    b->gather_idx = malloc(samples * sizeof *b->gather_idx);
    b->rgb = malloc(3 * samples * sizeof *b->rgb);
    b->spec = malloc(samples * sizeof *b->spec);
    if (!b->inv_z || !b->tri || !b->q1 || !b->q2 || !b->sample || !b->group || !b->f[0] ||
        !b->gather_in || !b->gather_out || !b->gather_idx || !b->rgb || !b->spec) {
        glint__tile_buffers_free(b);
        return -1;
    }
    for (int k = 1; k < F_COUNT; k++)
        b->f[k] = b->f[0] + (size_t)k * padded;
    return 0;
}

/* Triangles whose sample box is under SMALL samples a side have edge
 * values below 2^30 at every sample of the box and three past it, so that
 * they fit 32-bit lanes. */
enum { SMALL = 64 };

#if defined(__SSE2__)
/* A small triangle, four samples of a row at a time: the same coverage as
 * the 64-bit loop (exact edge values, the same tie rule), 1/z in float. */
static void raster_small(tile_buffers *b, int side, int32_t ti, edge_fn e0, edge_fn e1,
                         edge_fn e2, double s0, double s1, double s2, int32_t bias0,
                         int32_t bias1, int32_t bias2, int sx0, int sy0, int sx1, int sy1)
{
    const int32_t a0 = (int32_t)e0.a, a1 = (int32_t)e1.a, a2 = (int32_t)e2.a;
    const __m128i step0 = _mm_set1_epi32(4 * a0), step1 = _mm_set1_epi32(4 * a1),
                  step2 = _mm_set1_epi32(4 * a2);
    const __m128i lanes0 = _mm_set_epi32(3 * a0, 2 * a0, a0, 0);
    const __m128i lanes1 = _mm_set_epi32(3 * a1, 2 * a1, a1, 0);
    const __m128i lanes2 = _mm_set_epi32(3 * a2, 2 * a2, a2, 0);
    const __m128i minus1 = _mm_set1_epi32(-1), tri = _mm_set1_epi32(ti);
    const __m128 f0 = _mm_set1_ps((float)s0), f1 = _mm_set1_ps((float)s1),
                 f2 = _mm_set1_ps((float)s2);
    const __m128i b0 = _mm_set1_epi32(bias0), b1 = _mm_set1_epi32(bias1),
                  b2 = _mm_set1_epi32(bias2);
    const __m128i lane_x = _mm_set_epi32(3, 2, 1, 0), four = _mm_set1_epi32(4);
    const __m128i last = _mm_set1_epi32(sx1 + 1);
    for (int y = sy0; y <= sy1; y++) {
        __m128i w0 = _mm_add_epi32(_mm_set1_epi32((int32_t)e0.at), lanes0);
        __m128i w1 = _mm_add_epi32(_mm_set1_epi32((int32_t)e1.at), lanes1);
        __m128i w2 = _mm_add_epi32(_mm_set1_epi32((int32_t)e2.at), lanes2);
        __m128i xs = _mm_add_epi32(_mm_set1_epi32(sx0), lane_x);
        size_t row = (size_t)y * (size_t)side;
        int inside = 0;
        for (int x = sx0; x <= sx1; x += 4) {
            __m128i in = _mm_and_si128(
                _mm_cmpgt_epi32(_mm_or_si128(_mm_or_si128(w0, w1), w2), minus1),
                _mm_cmplt_epi32(xs, last));
            if (_mm_movemask_epi8(in)) {
                inside = 1;
                /* the true edge values: the bias only broke ties */
                __m128 q0 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_add_epi32(w0, b0)), f0);
                __m128 q1 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_add_epi32(w1, b1)), f1);
                __m128 q2 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_add_epi32(w2, b2)), f2);
                __m128 z = _mm_add_ps(_mm_add_ps(q0, q1), q2);
                float *zp = &b->inv_z[row + (size_t)x];
                __m128 old = _mm_loadu_ps(zp);
                __m128 m = _mm_and_ps(_mm_castsi128_ps(in), _mm_cmpgt_ps(z, old));
                if (_mm_movemask_ps(m)) {
                    __m128i mi = _mm_castps_si128(m);
                    __m128i *tp = (__m128i *)(void *)&b->tri[row + (size_t)x];
                    float *p1 = &b->q1[row + (size_t)x], *p2 = &b->q2[row + (size_t)x];
                    _mm_storeu_ps(zp, _mm_or_ps(_mm_and_ps(m, z), _mm_andnot_ps(m, old)));
                    __m128i ot = _mm_loadu_si128(tp);
                    _mm_storeu_si128(tp, _mm_or_si128(_mm_and_si128(mi, tri),
                                                      _mm_andnot_si128(mi, ot)));
                    __m128 o1 = _mm_loadu_ps(p1), o2 = _mm_loadu_ps(p2);
                    _mm_storeu_ps(p1, _mm_or_ps(_mm_and_ps(m, q1), _mm_andnot_ps(m, o1)));
                    _mm_storeu_ps(p2, _mm_or_ps(_mm_and_ps(m, q2), _mm_andnot_ps(m, o2)));
                }
            } else if (inside) {
                break; /* a triangle's samples in a row are contiguous */
            }
            w0 = _mm_add_epi32(w0, step0);
            w1 = _mm_add_epi32(w1, step1);
            w2 = _mm_add_epi32(w2, step2);
            xs = _mm_add_epi32(xs, four);
        }
        e0.at += e0.b;
        e1.at += e1.b;
        e2.at += e2.b;
    }
}
#endif

#if defined(__SSE2__)
/* A triangle whose box in the tile is at most 2 x 2 samples (most of a
 * fine mesh's): raster_small's arithmetic one sample at a time, the
 * division for the weights only once a sample is covered. */
static void raster_tiny(tile_buffers *b, int side, int32_t ti, const pvert *a, const pvert *bb,
                        const pvert *c, edge_fn e0, edge_fn e1, edge_fn e2, int sx0, int sy0,
                        int sx1, int sy1)
{
    int32_t bias0 = !owns_edge((int64_t)c->x - bb->x, (int64_t)c->y - bb->y);
    int32_t bias1 = !owns_edge((int64_t)a->x - c->x, (int64_t)a->y - c->y);
    int32_t bias2 = !owns_edge((int64_t)bb->x - a->x, (int64_t)bb->y - a->y);
    float f0 = 0.0f, f1 = 0.0f, f2 = 0.0f;
    int ready = 0;
    for (int y = sy0; y <= sy1; y++) {
        int32_t w0 = (int32_t)e0.at, w1 = (int32_t)e1.at, w2 = (int32_t)e2.at;
        for (int x = sx0; x <= sx1; x++) {
            if ((w0 | w1 | w2) >= 0) {
                if (!ready) {
                    double inv_area = 1.0 / (double)signed_area(a, bb, c);
                    f0 = (float)(inv_area * a->iz);
                    f1 = (float)(inv_area * bb->iz);
                    f2 = (float)(inv_area * c->iz);
                    ready = 1;
                }
                float q0 = (float)(w0 + bias0) * f0, q1 = (float)(w1 + bias1) * f1;
                float q2 = (float)(w2 + bias2) * f2;
                float z = (q0 + q1) + q2;
                size_t i = (size_t)y * (size_t)side + (size_t)x;
                if (z > b->inv_z[i]) {
                    b->inv_z[i] = z;
                    b->tri[i] = ti;
                    b->q1[i] = q1;
                    b->q2[i] = q2;
                }
            }
            w0 += (int32_t)e0.a;
            w1 += (int32_t)e1.a;
            w2 += (int32_t)e2.a;
        }
        e0.at += e0.b;
        e1.at += e1.b;
        e2.at += e2.b;
    }
}

#endif

void glint__raster_tile(const scene *s, int tx, int ty, tile_buffers *b, int side, int x0, int y0,
                        int w, int h)
{
    size_t count = (size_t)side * (size_t)side;
    for (size_t i = 0; i < count; i++) {
        b->inv_z[i] = 0.0f;
        b->tri[i] = -1;
    }
    size_t t0 = s->tile_start[(size_t)ty * (size_t)s->tiles_x + (size_t)tx];
    size_t t1 = s->tile_start[(size_t)ty * (size_t)s->tiles_x + (size_t)tx + 1];
    for (size_t k = t0; k < t1; k++) {
        uint32_t ti = s->tile_tris[k];
        const triangle *t = &s->tris[ti];
        const pvert *a = &s->pv[t->v[0]], *bb = &s->pv[t->v[1]], *c = &s->pv[t->v[2]];
        int64_t sx0, sy0, sx1, sy1;
        sample_box(a, bb, c, &sx0, &sy0, &sx1, &sy1);
        int small = sx1 - sx0 < SMALL && sy1 - sy0 < SMALL;
        sx0 -= x0;
        sx1 -= x0;
        sy0 -= y0;
        sy1 -= y0;
        sx0 = sx0 < 0 ? 0 : sx0;
        sy0 = sy0 < 0 ? 0 : sy0;
        sx1 = sx1 > w - 1 ? w - 1 : sx1;
        sy1 = sy1 > h - 1 ? h - 1 : sy1;
        if (sx0 > sx1 || sy0 > sy1)
            continue;
        int64_t cx = SNAP * (x0 + sx0) + SNAP / 2, cy = SNAP * (y0 + sy0) + SNAP / 2;
        edge_fn e0 = edge_setup(bb, c, cx, cy); /* weight of a */
        edge_fn e1 = edge_setup(c, a, cx, cy);  /* weight of b */
        edge_fn e2 = edge_setup(a, bb, cx, cy); /* weight of c */
#if defined(__SSE2__)
        if (small && sx1 - sx0 < 2 && sy1 - sy0 < 2) {
            raster_tiny(b, side, (int32_t)ti, a, bb, c, e0, e1, e2, (int)sx0, (int)sy0, (int)sx1,
                        (int)sy1);
            continue;
        }
#endif
        double inv_area = 1.0 / (double)signed_area(a, bb, c);
#if defined(__SSE2__)
        if (small) {
            raster_small(b, side, (int32_t)ti, e0, e1, e2, inv_area * a->iz, inv_area * bb->iz,
                         inv_area * c->iz,
                         (int32_t)!owns_edge((int64_t)c->x - bb->x, (int64_t)c->y - bb->y),
                         (int32_t)!owns_edge((int64_t)a->x - c->x, (int64_t)a->y - c->y),
                         (int32_t)!owns_edge((int64_t)bb->x - a->x, (int64_t)bb->y - a->y),
                         (int)sx0, (int)sy0, (int)sx1, (int)sy1);
            continue;
        }
#else
        (void)small;
#endif
        /* q_k = weight_k / z_k, which sum to 1 / z: affine along a row, each
         * row started from its exact edge values, stepped from there */
        double s0 = inv_area * a->iz, s1 = inv_area * bb->iz, s2 = inv_area * c->iz;
        double d0 = (double)e0.a * s0, d1 = (double)e1.a * s1, d2 = (double)e2.a * s2;
        int64_t own0 = owns_edge((int64_t)c->x - bb->x, (int64_t)c->y - bb->y);
        int64_t own1 = owns_edge((int64_t)a->x - c->x, (int64_t)a->y - c->y);
        int64_t own2 = owns_edge((int64_t)bb->x - a->x, (int64_t)bb->y - a->y);
        for (int64_t y = sy0; y <= sy1; y++) {
            int64_t w0 = e0.at, w1 = e1.at, w2 = e2.at;
            /* the true edge values: the bias only broke ties */
            double q0 = (double)(w0 + !own0) * s0, q1 = (double)(w1 + !own1) * s1;
            double q2 = (double)(w2 + !own2) * s2;
            float *zrow = &b->inv_z[(size_t)y * (size_t)side];
            int inside = 0;
            for (int64_t x = sx0; x <= sx1; x++) {
                if ((w0 | w1 | w2) >= 0) {
                    inside = 1;
                    float inv_z = (float)(q0 + q1 + q2);
                    /* the divisions into perspective-correct weights are
                     * left for the nearest (gather_samples) */
                    if (inv_z > zrow[x]) {
                        size_t i = (size_t)y * (size_t)side + (size_t)x;
                        zrow[x] = inv_z;
                        b->tri[i] = (int32_t)ti;
                        b->q1[i] = (float)q1;
                        b->q2[i] = (float)q2;
                    }
                } else if (inside) {
                    break; /* a triangle's samples in a row are contiguous */
                }
                w0 += e0.a;
                w1 += e1.a;
                w2 += e2.a;
                q0 += d0;
                q1 += d1;
                q2 += d2;
            }
            e0.at += e0.b;
            e1.at += e1.b;
            e2.at += e2.b;
        }
    }
}

/* Writes to the frame. It is written once and not read back by the
 * renderer: on x86 the aligned middle of each run goes through streaming
 * stores, which spare the cache lines' reads (the whole frame is several
 * times the caches); run_tiles (raster.c) fences them. */

/* count copies of v from p on */
static void fill_floats(float *p, size_t count, float v)
{
    size_t i = 0;
#if defined(__SSE2__)
    for (; i < count && ((uintptr_t)(p + i) & 15); i++)
        p[i] = v;
    __m128 vv = _mm_set1_ps(v);
    for (; i + 4 <= count; i += 4)
        _mm_stream_ps(p + i, vv);
#endif
    for (; i < count; i++)
        p[i] = v;
}

/* count bytes from src to dst */
static void copy_bytes(uint8_t *dst, const uint8_t *src, size_t count)
{
    size_t i = 0;
#if defined(__SSE2__)
    for (; i < count && ((uintptr_t)(dst + i) & 15); i++)
        dst[i] = src[i];
    for (; i + 16 <= count; i += 16)
        _mm_stream_si128((__m128i *)(void *)(dst + i),
                         _mm_loadu_si128((const __m128i *)(const void *)(src + i)));
#endif
    for (; i < count; i++)
        dst[i] = src[i];
}

/* count floats from src to dst */
static void copy_floats(float *dst, const float *src, size_t count)
{
    size_t i = 0;
#if defined(__SSE2__)
    for (; i < count && ((uintptr_t)(dst + i) & 15); i++)
        dst[i] = src[i];
    for (; i + 4 <= count; i += 4)
        _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
#endif
    for (; i < count; i++)
        dst[i] = src[i];
}

/* The first of count colour values at index (in the frame's rgb order)
 * that is not finite, kept if it comes before the frame's first so far. */
static void note_nonfinite(scene *s, const float *v, size_t count, size_t index)
{
    for (size_t i = 0; i < count; i++)
        if (!isfinite(v[i])) {
            pthread_mutex_lock(&s->nonfinite_lock);
            if (index + i < s->out->nonfinite_index) {
                s->out->nonfinite_index = index + i;
                s->out->nonfinite_value = v[i];
            }
            pthread_mutex_unlock(&s->nonfinite_lock);
            return;
        }
}

/* count colour values of the row at pixel o: as floats into the frame, or
 * as sRGB bytes (the desc's srgb), checked for inf and NaN there. */
static void put_colour(scene *s, size_t o, const float *rgb, size_t pixels)
{
    if (s->srgb) {
        note_nonfinite(s, rgb, 3 * pixels, 3 * o);
        glint_srgb_table_apply(&s->srgb_table, rgb, 3 * pixels, &s->srgb[3 * o]);
    } else {
        copy_floats(&s->out->rgb[3 * o], rgb, 3 * pixels);
    }
}

void glint__resolve_tile(scene *s, const tile_buffers *b, int side, int px0, int py0, int pw,
                         int ph)
{
    int k = s->ssaa;
    glint_frame *f = s->out;
    if (k == 1) { /* a sample a pixel: rows copied */
        for (int y = 0; y < ph; y++) {
            size_t o = (size_t)(py0 + y) * (size_t)f->width + (size_t)px0;
            size_t row = (size_t)y * (size_t)side;
            put_colour(s, o, &b->rgb[3 * row], (size_t)pw);
            if (f->specular)
                copy_floats(&f->specular[o], &b->spec[row], (size_t)pw);
            if (f->coverage) {
                uint8_t cov[TILE];
                for (int x = 0; x < pw; x++)
                    cov[x] = b->tri[row + (size_t)x] >= 0 ? 255 : 0;
                copy_bytes(&f->coverage[o], cov, (size_t)pw);
            }
        }
        return;
    }
    double inv = 1.0 / (k * k);
    for (int y = 0; y < ph; y++) {
        size_t o0 = (size_t)(py0 + y) * (size_t)f->width + (size_t)px0;
        float line[3 * TILE];
        for (int x = 0; x < pw; x++) {
            double r = 0, g = 0, bl = 0, sp = 0;
            int cov = 0;
            for (int j = 0; j < k; j++)
                for (int i = 0; i < k; i++) {
                    size_t idx = (size_t)(y * k + j) * (size_t)side + (size_t)(x * k + i);
                    r += b->rgb[3 * idx];
                    g += b->rgb[3 * idx + 1];
                    bl += b->rgb[3 * idx + 2];
                    sp += b->spec[idx];
                    cov += b->tri[idx] >= 0;
                }
            size_t o = o0 + (size_t)x;
            line[3 * x] = (float)(r * inv);
            line[3 * x + 1] = (float)(g * inv);
            line[3 * x + 2] = (float)(bl * inv);
            if (f->specular)
                f->specular[o] = (float)(sp * inv);
            if (f->coverage)
                f->coverage[o] = (uint8_t)((cov * 255 + k * k / 2) / (k * k));
        }
        put_colour(s, o0, line, (size_t)pw);
    }
}

void glint__background_tile(scene *s, int px0, int py0, int pw, int ph)
{
    glint_frame *f = s->out;
    for (int y = 0; y < ph; y++) {
        size_t o = (size_t)(py0 + y) * (size_t)f->width + (size_t)px0;
        if (s->srgb)
            memset(&s->srgb[3 * o], s->srgb_background, 3 * (size_t)pw);
        else
            fill_floats(&f->rgb[3 * o], 3 * (size_t)pw, GLINT_RENDER_BACKGROUND);
        if (f->specular)
            fill_floats(&f->specular[o], (size_t)pw, 0.0f);
        static const uint8_t none[TILE];
        if (f->coverage)
            copy_bytes(&f->coverage[o], none, (size_t)pw);
    }
}
