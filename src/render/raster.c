/* The rasterizer: projection with clipping to the near plane and a guard
 * band, binning of triangles to tiles (closed meshes without what is seen
 * from behind), a z-buffer per tile with supersampling, deferred
 * Blinn/Phong shading of each tile's samples in f32, four at a time,
 * through the lobe layer's batch functions, and the resolve to pixels.
 * Every stage runs on every thread: chunks of vertices and triangles, then
 * tiles, are taken from shared counters; each tile's result depends only
 * on the scene. A glint_renderer keeps the arrays from frame to frame. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "../common/error.h"
#include "../common/parallel.h"
#include "camera_internal.h"
#include "glint/analysis.h"
#include "render.h"

/* The per-tile stages stay functions of their own, for profilers; the
 * small helpers of triangle setup are always inlined. */
#if defined(__GNUC__)
#define NOINLINE __attribute__((noinline))
#define INLINE inline __attribute__((always_inline))
#else
#define NOINLINE
#define INLINE inline
#endif

/* ---- the scene as the tiles see it ---- */

/* Screen positions are snapped to 1/256 of a sample (8 bits below the
 * point), so that edge functions are exact integers: a sample on an edge
 * shared by two triangles goes to exactly one of them, whatever the
 * triangles' order or the thread that sets them up. Triangles are clipped
 * to the near plane and to a guard band GUARD samples beyond each side of
 * the sample grid, which keeps every snapped coordinate below 2^27 and
 * every edge product below 2^56. */
enum { TILE = 64, MAX_THREADS = 64, SNAP = 256, CLIP_PLANES = 5 };
/* Vertices and triangles are taken in chunks from shared counters, so
 * that a thread the system holds back delays its chunk, not a fixed share
 * of the frame; at most MAX_CHUNKS chunks, of at least CHUNK each. */
enum { MAX_CHUNKS = 32, CHUNK = 8192 };
#define GUARD 262144.0

/* A vertex as the rasteriser sees it: snapped screen position (y down),
 * 1 / view depth, and which clip planes it is outside of (bit per plane;
 * x and y only meaningful when out == 0). */
typedef struct pvert {
    int32_t x, y;
    float iz;
    uint32_t out;
} pvert;

/* A triangle that survived setup: vertices oriented for positive screen
 * area, the tiles its samples can fall in, its group and whether it is
 * seen from behind (its normals are then turned to the viewer). */
typedef struct triangle {
    uint32_t v[3];
    uint16_t tx0, ty0, tx1, ty1;
    uint8_t group, back, pad[2];
} triangle;


/* A vertex as the shading sees it: its position relative to the eye and
 * its normal, in float (what the f32 shading interpolates). */
typedef struct fvert {
    float p[3], n[3];
} fvert;

/* A vertex made by clipping: its world position and normal. */
typedef struct world_vertex {
    glint_vec3 p, n;
} world_vertex;

typedef struct scene {
    camera cam;
    shading sh;
    const glint_mesh *mesh;
    /* vertices: the mesh's, then those clipping made (index >= vertex_count) */
    pvert *pv;
    fvert *fv;
    size_t pv_cap, fv_cap;
    world_vertex *extra_world;
    size_t extra_count, extra_cap;
    /* triangles: one slot per mesh triangle, those set up at the start of
     * their chunk's slots (in mesh order), then those clipping made */
    triangle *tris;
    size_t tri_cap, extra_tris, extra_tri_cap;
    uint32_t *clip_list; /* mesh triangles that cross a clip plane, per chunk */
    size_t clip_cap;
    /* bins: tile_start[t] .. tile_start[t + 1] in tile_tris */
    uint32_t *tile_tris;
    size_t tile_tris_cap;
    size_t *tile_start, *slot_fill; /* tiles + 1; (chunks + 1) * tiles */
    size_t tile_cap, slot_cap;
    int tiles_x, tiles_y, ssaa;
    /* the bounds of the last mesh drawn, and a copy of its positions: a
     * frame of the same positions takes them again (a comparison instead
     * of four passes of arithmetic) */
    glint_vec3 *bounds_pos, bounds_centre;
    size_t bounds_count, bounds_cap;
    double bounds_radius;
    int tile_shift; /* log2 of a tile's side in samples, when a power of two */
    glint_frame *out;
} scene;

/* Makes *array hold at least count elements of size bytes (contents kept);
 * 0, or -1 when out of memory. */
static int ensure(void **array, size_t *cap, size_t count, size_t size)
{
    if (count <= *cap)
        return 0;
    size_t grown_cap = *cap ? *cap : 1024;
    while (grown_cap < count)
        grown_cap *= 2;
    void *grown = realloc(*array, grown_cap * size);
    if (!grown)
        return -1;
    *array = grown;
    *cap = grown_cap;
    return 0;
}
#define ENSURE(arr, cap, count) ensure((void **)&(arr), &(cap), (count), sizeof *(arr))

static void world_of(const scene *s, uint32_t i, glint_vec3 *p, glint_vec3 *n)
{
    size_t vc = s->mesh->vertex_count;
    if (i < vc) {
        *p = s->mesh->positions[i];
        *n = s->mesh->normals[i];
    } else {
        *p = s->extra_world[i - vc].p;
        *n = s->extra_world[i - vc].n;
    }
}

/* Signed distances of a view-space point to the clip planes: the near
 * plane, then x and y at GUARD samples beyond the grid's edges. */
static void plane_distances(const camera *c, double x, double y, double z, double d[CLIP_PLANES])
{
    double hw = 0.5 * c->width + GUARD, hh = 0.5 * c->height + GUARD;
    d[0] = z - c->near;
    d[1] = c->focal * x + hw * z;
    d[2] = hw * z - c->focal * x;
    d[3] = hh * z - c->focal * y;
    d[4] = c->focal * y + hh * z;
}

#define ALL_PLANES ((1u << CLIP_PLANES) - 1u)

static int finite_distances(const double d[CLIP_PLANES])
{
    for (int k = 0; k < CLIP_PLANES; k++)
        if (!isfinite(d[k]))
            return 0;
    return 1;
}

/* To the nearest integer, ties to even, as lrint in the default rounding
 * mode (the conversion instruction, where lrint would be a call); the
 * values are within the guard band's 2^27. */
static inline int32_t round_to_int(double v)
{
#if defined(__SSE2__)
    return _mm_cvtsd_si32(_mm_set_sd(v));
#else
    return (int32_t)lrint(v);
#endif
}

/* The snapped screen position of a view-space point within the clip
 * planes (or on them, within rounding). */
static void snap(const camera *c, double x, double y, double z, pvert *v)
{
    v->x = round_to_int(SNAP * (0.5 * c->width + c->focal * x / z));
    v->y = round_to_int(SNAP * (0.5 * c->height - c->focal * y / z));
    v->iz = (float)(1.0 / z);
}

static pvert project(const camera *c, glint_vec3 p)
{
    double x, y, z, d[CLIP_PLANES];
    view_of(c, p, &x, &y, &z);
    plane_distances(c, x, y, z, d);
    pvert v = {0, 0, 0.0f, 0};
    for (int k = 0; k < CLIP_PLANES; k++)
        v.out |= (uint32_t)(!(d[k] >= 0.0)) << k;
    if (!finite_distances(d))
        v.out = ALL_PLANES; /* a point at infinity or NaN: outside everything */
    if (!v.out)
        snap(c, x, y, z, &v);
    return v;
}

static int64_t floor_div(int64_t a, int64_t b) /* b > 0 */
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Twice the signed screen area of a b c: positive when a b c turn
 * clockwise on the y-down screen. Exact. */
static int64_t signed_area(const pvert *a, const pvert *b, const pvert *c)
{
    return (int64_t)(b->x - a->x) * (c->y - a->y) - (int64_t)(b->y - a->y) * (c->x - a->x);
}

/* The samples whose centres (SNAP i + SNAP/2) lie in the triangle's
 * bounding box, not clipped to the grid: columns x0..x1, rows y0..y1. */
static INLINE void sample_box(const pvert *a, const pvert *b, const pvert *c, int64_t *x0,
                              int64_t *y0, int64_t *x1, int64_t *y1)
{
    int32_t minx = a->x < b->x ? a->x : b->x, maxx = a->x > b->x ? a->x : b->x;
    int32_t miny = a->y < b->y ? a->y : b->y, maxy = a->y > b->y ? a->y : b->y;
    minx = c->x < minx ? c->x : minx;
    maxx = c->x > maxx ? c->x : maxx;
    miny = c->y < miny ? c->y : miny;
    maxy = c->y > maxy ? c->y : maxy;
    *x0 = floor_div((int64_t)minx - SNAP / 2 + SNAP - 1, SNAP);
    *x1 = floor_div((int64_t)maxx - SNAP / 2, SNAP);
    *y0 = floor_div((int64_t)miny - SNAP / 2 + SNAP - 1, SNAP);
    *y1 = floor_div((int64_t)maxy - SNAP / 2, SNAP);
}

/* Include a sample exactly on an edge for one of the two triangles that
 * share it: the edges that go down the screen, or left along a row. */
static INLINE int owns_edge(int64_t dx, int64_t dy)
{
    return dy > 0 || (dy == 0 && dx < 0);
}

/* The edge function of a -> b, A x + B y + C, at sample centres; positive
 * inside a triangle of positive area. */
typedef struct edge_fn {
    int64_t a, b; /* per sample step in x and in y */
    int64_t at;   /* at the first sample of the box, less 1 if the edge is not owned */
} edge_fn;

static INLINE edge_fn edge_setup(const pvert *p, const pvert *q, int64_t cx, int64_t cy)
{
    int64_t dx = (int64_t)q->x - p->x, dy = (int64_t)q->y - p->y;
    edge_fn e;
    e.a = -dy * SNAP;
    e.b = dx * SNAP;
    e.at = dx * (cy - p->y) - dy * (cx - p->x) - !owns_edge(dx, dy);
    return e;
}

/* Whether a sample centre of the box at column x0, row y0, two samples a
 * side at most (x1 - x0 and y1 - y0 are 0 or 1), lies in the triangle
 * a b c (positive area), by the raster's own test: the same exact edge
 * values and tie rule. A sample is in when its three values are not
 * negative, so some sample is when the AND of their ORs is not. */
static INLINE int covers_a_sample(const pvert *a, const pvert *b, const pvert *c, int64_t x0,
                                  int64_t y0, int64_t x1, int64_t y1)
{
    int64_t cx = SNAP * x0 + SNAP / 2, cy = SNAP * y0 + SNAP / 2;
    edge_fn e0 = edge_setup(b, c, cx, cy), e1 = edge_setup(c, a, cx, cy);
    edge_fn e2 = edge_setup(a, b, cx, cy);
    int64_t out_x = x1 > x0 ? 0 : -1, out_y = y1 > y0 ? 0 : -1; /* no second column, row */
    int64_t s00 = e0.at | e1.at | e2.at;
    int64_t s10 = (e0.at + e0.a) | (e1.at + e1.a) | (e2.at + e2.a) | out_x;
    int64_t s01 = (e0.at + e0.b) | (e1.at + e1.b) | (e2.at + e2.b) | out_y;
    int64_t s11 = (e0.at + e0.a + e0.b) | (e1.at + e1.a + e1.b) | (e2.at + e2.a + e2.b) | out_x |
                  out_y;
    return (s00 & s10 & s01 & s11) >= 0;
}

/* Boxes of up to TINY samples a side are tested for a covered sample in
 * setup: most of a fine mesh's triangles seen from afar cover none, and
 * are dropped before binning and rasterising. */
enum { TINY = 2 };

/* Orients the triangle for positive area and finds the tiles its sample
 * centres can fall in: 1, or 0 when it covers no sample of the grid (-1
 * when that was seen before *t was written). */
static int setup_triangle(const scene *s, triangle *t, uint32_t a, uint32_t b, uint32_t c,
                          uint8_t group, int cull)
{
    const pvert *pa = &s->pv[a], *pb = &s->pv[b], *pc = &s->pv[c];
    int64_t area = signed_area(pa, pb, pc);
    if (area == 0 || (area > 0 && cull))
        return -1;
    int64_t x0, y0, x1, y1;
    sample_box(pa, pb, pc, &x0, &y0, &x1, &y1);
    x0 = x0 < 0 ? 0 : x0;
    y0 = y0 < 0 ? 0 : y0;
    x1 = x1 > s->cam.width - 1 ? s->cam.width - 1 : x1;
    y1 = y1 > s->cam.height - 1 ? s->cam.height - 1 : y1;
    if (x0 > x1 || y0 > y1)
        return -1;
    /* Counter-clockwise from outside is clockwise on a y-down screen:
     * negative area faces the camera. */
    uint32_t v1 = area > 0 ? b : c, v2 = area > 0 ? c : b;
    /* without a branch on the outcome, which is close to a coin toss */
    int tiny = (x1 - x0 < TINY) & (y1 - y0 < TINY);
    int keep = covers_a_sample(pa, &s->pv[v1], &s->pv[v2], x0, y0, x1, y1) | !tiny;
    t->back = area > 0;
    t->v[0] = a;
    t->v[1] = v1;
    t->v[2] = v2;
    t->group = group;
    /* in the grid, so not negative; a shift for the usual powers of two */
    uint32_t side = (uint32_t)(TILE * s->ssaa);
    if ((side & (side - 1)) == 0) {
        int sh = s->tile_shift;
        t->tx0 = (uint16_t)(x0 >> sh);
        t->tx1 = (uint16_t)(x1 >> sh);
        t->ty0 = (uint16_t)(y0 >> sh);
        t->ty1 = (uint16_t)(y1 >> sh);
    } else {
        t->tx0 = (uint16_t)((uint32_t)x0 / side);
        t->tx1 = (uint16_t)((uint32_t)x1 / side);
        t->ty0 = (uint16_t)((uint32_t)y0 / side);
        t->ty1 = (uint16_t)((uint32_t)y1 / side);
    }
    return keep;
}

/* A vertex of a polygon being clipped. */
typedef struct clip_vertex {
    glint_vec3 p, n;
    double d[CLIP_PLANES];
    uint32_t index; /* its vertex when it is one of the mesh's, else UINT32_MAX */
} clip_vertex;

static clip_vertex clip_vertex_of(const scene *s, uint32_t i)
{
    clip_vertex v;
    double x, y, z;
    world_of(s, i, &v.p, &v.n);
    view_of(&s->cam, v.p, &x, &y, &z);
    plane_distances(&s->cam, x, y, z, v.d);
    v.index = i;
    return v;
}

/* A total order of clip vertices (position, then normal). */
static int clip_before(const clip_vertex *a, const clip_vertex *b)
{
    const double ka[6] = {a->p.x, a->p.y, a->p.z, a->n.x, a->n.y, a->n.z};
    const double kb[6] = {b->p.x, b->p.y, b->p.z, b->n.x, b->n.y, b->n.z};
    for (int k = 0; k < 6; k++)
        if (ka[k] != kb[k])
            return ka[k] < kb[k];
    return 0;
}

static fvert shading_vertex(const camera *c, glint_vec3 p, glint_vec3 n)
{
    glint_vec3 d = glint__v3_sub(p, c->eye);
    return (fvert){{(float)d.x, (float)d.y, (float)d.z}, {(float)n.x, (float)n.y, (float)n.z}};
}

static uint32_t push_extra_vertex(scene *s, const clip_vertex *v)
{
    if (ENSURE(s->extra_world, s->extra_cap, s->extra_count + 1) ||
        ENSURE(s->pv, s->pv_cap, s->mesh->vertex_count + s->extra_count + 1) ||
        ENSURE(s->fv, s->fv_cap, s->mesh->vertex_count + s->extra_count + 1))
        return UINT32_MAX;
    uint32_t i = (uint32_t)(s->mesh->vertex_count + s->extra_count);
    s->extra_world[s->extra_count++] = (world_vertex){v->p, v->n};
    s->fv[i] = shading_vertex(&s->cam, v->p, v->n);
    /* inside the planes, or on those it was clipped to within rounding */
    double x, y, z;
    view_of(&s->cam, v->p, &x, &y, &z);
    snap(&s->cam, x, y, z, &s->pv[i]);
    s->pv[i].out = 0;
    return i;
}

/* Clips a mesh triangle that crosses a clip plane (Sutherland-Hodgman,
 * plane by plane: at most 8 vertices) and adds the pieces that cover
 * samples after the mesh's triangles. 0, or -1 when out of memory. */
static int clip_triangle(scene *s, const uint32_t idx[3], uint8_t group, int cull)
{
    clip_vertex poly[2][3 + CLIP_PLANES];
    int np = 3, cur = 0;
    for (int k = 0; k < 3; k++) {
        poly[0][k] = clip_vertex_of(s, idx[k]);
        if (!finite_distances(poly[0][k].d))
            return 0; /* a vertex at infinity or NaN: nothing to draw */
    }
    for (int pl = 0; pl < CLIP_PLANES && np; pl++) {
        const clip_vertex *in = poly[cur];
        clip_vertex *o = poly[!cur];
        int no = 0;
        for (int k = 0; k < np; k++) {
            const clip_vertex *a = &in[k], *b = &in[(k + 1) % np];
            int ina = a->d[pl] >= 0.0, inb = b->d[pl] >= 0.0;
            if (ina)
                o[no++] = *a;
            if (ina != inb) {
                /* from the edge's first end in a fixed order, so that the
                 * triangle on the other side of the edge, which walks it
                 * the other way, cuts it at the same bits: no crack */
                const clip_vertex *u = clip_before(a, b) ? a : b, *v = u == a ? b : a;
                double t = u->d[pl] / (u->d[pl] - v->d[pl]);
                clip_vertex m;
                m.p = glint__v3_add(u->p, glint__v3_scale(glint__v3_sub(v->p, u->p), t));
                m.n = glint__v3_add(u->n, glint__v3_scale(glint__v3_sub(v->n, u->n), t));
                for (int q = 0; q < CLIP_PLANES; q++)
                    m.d[q] = u->d[q] + t * (v->d[q] - u->d[q]);
                m.d[pl] = 0.0;
                m.index = UINT32_MAX;
                o[no++] = m;
            }
        }
        np = no;
        cur = !cur;
    }
    if (np < 3)
        return 0;
    uint32_t vi[3 + CLIP_PLANES];
    for (int k = 0; k < np; k++) {
        const clip_vertex *v = &poly[cur][k];
        vi[k] = v->index != UINT32_MAX && !s->pv[v->index].out ? v->index
                                                                 : push_extra_vertex(s, v);
        if (vi[k] == UINT32_MAX)
            return -1;
    }
    for (int k = 1; k + 1 < np; k++) {
        size_t slot = s->mesh->triangle_count + s->extra_tris;
        if (ENSURE(s->tris, s->tri_cap, slot + 1))
            return -1;
        if (setup_triangle(s, &s->tris[slot], vi[0], vi[k], vi[k + 1], group, cull) > 0)
            s->extra_tris++;
    }
    return 0;
}

/* ---- one tile ---- */

/* The f32 shading's arrays, per covered sample (structure of arrays, so
 * that a vector register holds one quantity of several samples). */
enum {
    F_NX, F_NY, F_NZ, /* the unit normal, turned to the viewer */
    F_VX, F_VY, F_VZ, /* the unit direction to the eye */
    F_PX, F_PY, F_PZ, /* the position relative to the eye */
    F_COS, F_LAMBERT, F_LOBE, F_SCALE, /* per light: the lobe's cosine, N.L, its value, its scale */
    F_R, F_G, F_B, F_SPEC,             /* the sums over the lights, the largest lobe */
    F_COUNT
};

typedef struct tile_buffers {
    float *inv_z; /* 0: nothing yet */
    int32_t *tri;
    float *q1, *q2; /* weight / z of vertices 1 and 2 at the nearest triangle */
    /* shading, per covered sample */
    int32_t *sample;
    uint8_t *group;
    float *f[F_COUNT]; /* in one block */
    float *gather_in, *gather_out;
    uint32_t *gather_idx;
    float *rgb, *spec; /* per sample */
} tile_buffers;

static void free_buffers(tile_buffers *b)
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

/* Vectors of VW floats: the shading's arrays are padded to a multiple. */
enum { VW = 4 };

static int alloc_buffers(tile_buffers *b, size_t samples)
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
        free_buffers(b);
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

NOINLINE static void raster_tile(const scene *s, int tx, int ty, tile_buffers *b, int side, int x0,
                                 int y0, int w, int h)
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

/* ---- f32 shading, VW samples at a time ----
 * Only correctly rounded operations (+ - * / sqrt, compares and selects), no
 * FMA (the build does not contract) and no reciprocal estimates: a sample's
 * value is the same in a vector lane and in the scalar form, so it depends
 * on the scene alone. */
#if defined(__SSE2__)
typedef __m128 vf;
typedef __m128 vm;
static inline vf vload(const float *p) { return _mm_loadu_ps(p); }
static inline void vstore(float *p, vf a) { _mm_storeu_ps(p, a); }
static inline vf vset(float a) { return _mm_set1_ps(a); }
static inline vf vadd(vf a, vf b) { return _mm_add_ps(a, b); }
static inline vf vsub(vf a, vf b) { return _mm_sub_ps(a, b); }
static inline vf vmul(vf a, vf b) { return _mm_mul_ps(a, b); }
static inline vf vdiv(vf a, vf b) { return _mm_div_ps(a, b); }
static inline vf vsqrt(vf a) { return _mm_sqrt_ps(a); }
static inline vm vgt(vf a, vf b) { return _mm_cmpgt_ps(a, b); }
static inline vf vsel(vm m, vf a, vf b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
/* a > b ? a : b, b when either is NaN */
static inline vf vmax(vf a, vf b) { return _mm_max_ps(a, b); }
#else
typedef float vf;
typedef int vm;
static inline vf vload(const float *p) { return *p; }
static inline void vstore(float *p, vf a) { *p = a; }
static inline vf vset(float a) { return a; }
static inline vf vadd(vf a, vf b) { return a + b; }
static inline vf vsub(vf a, vf b) { return a - b; }
static inline vf vmul(vf a, vf b) { return a * b; }
static inline vf vdiv(vf a, vf b) { return a / b; }
static inline vf vsqrt(vf a) { return sqrtf(a); }
static inline vm vgt(vf a, vf b) { return a > b; }
static inline vf vsel(vm m, vf a, vf b) { return m ? a : b; }
static inline vf vmax(vf a, vf b) { return a > b ? a : b; }
#endif
#if defined(__SSE2__)
enum { STEP = 4 };
#else
enum { STEP = 1 };
#endif

static inline vf vdot(vf ax, vf ay, vf az, vf bx, vf by, vf bz)
{
    return vadd(vadd(vmul(ax, bx), vmul(ay, by)), vmul(az, bz));
}

/* (x, y, z) made unit (one division, three products); left as it is when
 * its length is 0. */
static inline void vnormalize(vf *x, vf *y, vf *z)
{
    vf len = vsqrt(vdot(*x, *y, *z, *x, *y, *z));
    vm ok = vgt(len, vset(0.0f));
    vf inv = vdiv(vset(1.0f), len);
    *x = vsel(ok, vmul(*x, inv), *x);
    *y = vsel(ok, vmul(*y, inv), *y);
    *z = vsel(ok, vmul(*z, inv), *z);
}

/* The interpolated normal and position of each covered sample; gathers
 * the covered samples' indices and groups. Returns how many. */
NOINLINE static size_t gather_samples(const scene *s, tile_buffers *b, size_t count)
{
    /* local copies: the byte stores to group[] could otherwise alias
     * every pointer, which would be loaded again for each sample */
    float *restrict px = b->f[F_PX], *restrict py = b->f[F_PY], *restrict pz = b->f[F_PZ];
    float *restrict nx = b->f[F_NX], *restrict ny = b->f[F_NY], *restrict nz = b->f[F_NZ];
    int32_t *restrict sample = b->sample;
    uint8_t *restrict group = b->group;
    const int32_t *tri = b->tri;
    const float *inv_z = b->inv_z, *q1 = b->q1, *q2 = b->q2;
    const triangle *tris = s->tris;
    const fvert *fv = s->fv;
    size_t covered = 0;
    for (size_t i = 0; i < count; i++) {
        if (tri[i] < 0)
            continue;
        const triangle *t = &tris[tri[i]];
        const fvert *a = &fv[t->v[0]], *v1 = &fv[t->v[1]], *v2 = &fv[t->v[2]];
        float z = 1.0f / inv_z[i];
        float l1 = q1[i] * z, l2 = q2[i] * z, l0 = 1.0f - l1 - l2;
        float sign = t->back ? -1.0f : 1.0f;
        px[covered] = a->p[0] * l0 + v1->p[0] * l1 + v2->p[0] * l2;
        py[covered] = a->p[1] * l0 + v1->p[1] * l1 + v2->p[1] * l2;
        pz[covered] = a->p[2] * l0 + v1->p[2] * l1 + v2->p[2] * l2;
        nx[covered] = (a->n[0] * l0 + v1->n[0] * l1 + v2->n[0] * l2) * sign;
        ny[covered] = (a->n[1] * l0 + v1->n[1] * l1 + v2->n[1] * l2) * sign;
        nz[covered] = (a->n[2] * l0 + v1->n[2] * l1 + v2->n[2] * l2) * sign;
        sample[covered] = (int32_t)i;
        group[covered] = t->group;
        covered++;
    }
    /* the padding lanes: a unit normal facing a unit view, no NaN */
    for (size_t k = covered; k % VW; k++) {
        px[k] = py[k] = nx[k] = ny[k] = 0.0f;
        pz[k] = -1.0f;
        nz[k] = 1.0f;
    }
    return covered;
}

/* Shades a tile's samples; returns how many are covered. */
NOINLINE static size_t shade_tile(const scene *s, tile_buffers *b, size_t count)
{
    const shading *sh = &s->sh;
    for (size_t i = 0; i < count; i++) {
        b->rgb[3 * i] = b->rgb[3 * i + 1] = b->rgb[3 * i + 2] = GLINT_RENDER_BACKGROUND;
        b->spec[i] = 0.0f;
    }
    size_t covered = gather_samples(s, b, count);
    if (!covered)
        return 0;
    float *f[F_COUNT]; /* a local copy, which no store aliases */
    memcpy(f, b->f, sizeof f);
    const vf zero = vset(0.0f);
    const vf amb_r = vset((float)(sh->ambient * sh->diffuse.x));
    const vf amb_g = vset((float)(sh->ambient * sh->diffuse.y));
    const vf amb_b = vset((float)(sh->ambient * sh->diffuse.z));
    for (size_t k = 0; k < covered; k += STEP) {
        vf nx = vload(&f[F_NX][k]), ny = vload(&f[F_NY][k]), nz = vload(&f[F_NZ][k]);
        vnormalize(&nx, &ny, &nz);
        vstore(&f[F_NX][k], nx);
        vstore(&f[F_NY][k], ny);
        vstore(&f[F_NZ][k], nz);
        vf px = vload(&f[F_PX][k]), py = vload(&f[F_PY][k]), pz = vload(&f[F_PZ][k]);
        vf vx = vsub(zero, px), vy = vsub(zero, py), vz = vsub(zero, pz);
        vnormalize(&vx, &vy, &vz);
        vstore(&f[F_VX][k], vx);
        vstore(&f[F_VY][k], vy);
        vstore(&f[F_VZ][k], vz);
        vstore(&f[F_R][k], amb_r);
        vstore(&f[F_G][k], amb_g);
        vstore(&f[F_B][k], amb_b);
        vstore(&f[F_SPEC][k], zero);
    }
    for (size_t li = 0; li < sh->light_count; li++) {
        const glint_light *light = &sh->lights[li];
        int point = light->kind == GLINT_LIGHT_POINT;
        /* a point light relative to the eye, as the positions are */
        glint_vec3 lv = point ? glint__v3_sub(light->v, s->cam.eye) : light->v;
        const vf lx0 = vset((float)lv.x), ly0 = vset((float)lv.y), lz0 = vset((float)lv.z);
        const int phong = sh->geometry == GLINT_GEOMETRY_PHONG;
        /* the cosine each sample's lobe takes, -1 where the light is behind */
        for (size_t k = 0; k < covered; k += STEP) {
            vf nx = vload(&f[F_NX][k]), ny = vload(&f[F_NY][k]), nz = vload(&f[F_NZ][k]);
            vf vx = vload(&f[F_VX][k]), vy = vload(&f[F_VY][k]), vz = vload(&f[F_VZ][k]);
            vf lx = lx0, ly = ly0, lz = lz0;
            if (point) {
                lx = vsub(lx0, vload(&f[F_PX][k]));
                ly = vsub(ly0, vload(&f[F_PY][k]));
                lz = vsub(lz0, vload(&f[F_PZ][k]));
                vnormalize(&lx, &ly, &lz);
            }
            vf nl = vdot(nx, ny, nz, lx, ly, lz);
            vf c;
            if (phong) {
                vf two_nl = vadd(nl, nl);
                c = vdot(vsub(vmul(nx, two_nl), lx), vsub(vmul(ny, two_nl), ly),
                         vsub(vmul(nz, two_nl), lz), vx, vy, vz);
            } else {
                vf hx = vadd(lx, vx), hy = vadd(ly, vy), hz = vadd(lz, vz);
                vnormalize(&hx, &hy, &hz);
                c = vdot(nx, ny, nz, hx, hy, hz);
            }
            vm lit = vgt(nl, zero);
            vstore(&f[F_COS][k], vsel(lit, c, vset(-1.0f)));
            vstore(&f[F_LAMBERT][k], vsel(lit, nl, zero));
        }
        /* The lobe, one batch per group (its own n); one group needs no
         * gathering. */
        if (sh->group_count == 1) {
            sh->model->batch(sh->model, f[F_COS], sh->group_n[0], f[F_LOBE], covered);
            float sc = (float)sh->group_scale[0];
            for (size_t k = 0; k < covered; k++)
                f[F_SCALE][k] = sc;
        } else {
            for (size_t g = 0; g < sh->group_count; g++) {
                size_t m = 0;
                for (size_t k = 0; k < covered; k++)
                    if (b->group[k] == g) {
                        b->gather_idx[m] = (uint32_t)k;
                        b->gather_in[m] = f[F_COS][k];
                        m++;
                    }
                if (!m)
                    continue;
                sh->model->batch(sh->model, b->gather_in, sh->group_n[g], b->gather_out, m);
                float sc = (float)sh->group_scale[g];
                for (size_t q = 0; q < m; q++) {
                    f[F_LOBE][b->gather_idx[q]] = b->gather_out[q];
                    f[F_SCALE][b->gather_idx[q]] = sc;
                }
            }
        }
        for (size_t k = covered; k % VW; k++)
            f[F_LOBE][k] = f[F_SCALE][k] = 0.0f;
        double e = light->intensity;
        const vf kd_r = vset((float)(e * light->color.x * sh->diffuse.x));
        const vf kd_g = vset((float)(e * light->color.y * sh->diffuse.y));
        const vf kd_b = vset((float)(e * light->color.z * sh->diffuse.z));
        const vf ks_r = vset((float)(e * light->color.x * sh->specular.x));
        const vf ks_g = vset((float)(e * light->color.y * sh->specular.y));
        const vf ks_b = vset((float)(e * light->color.z * sh->specular.z));
        for (size_t k = 0; k < covered; k += STEP) {
            vf nl = vload(&f[F_LAMBERT][k]), lobe = vload(&f[F_LOBE][k]);
            vf scaled = vmul(lobe, vload(&f[F_SCALE][k]));
            vstore(&f[F_R][k], vadd(vload(&f[F_R][k]), vadd(vmul(kd_r, nl), vmul(ks_r, scaled))));
            vstore(&f[F_G][k], vadd(vload(&f[F_G][k]), vadd(vmul(kd_g, nl), vmul(ks_g, scaled))));
            vstore(&f[F_B][k], vadd(vload(&f[F_B][k]), vadd(vmul(kd_b, nl), vmul(ks_b, scaled))));
            vstore(&f[F_SPEC][k], vmax(lobe, vload(&f[F_SPEC][k])));
        }
    }
    for (size_t k = 0; k < covered; k++) {
        size_t i = (size_t)b->sample[k];
        b->rgb[3 * i] = f[F_R][k];
        b->rgb[3 * i + 1] = f[F_G][k];
        b->rgb[3 * i + 2] = f[F_B][k];
        b->spec[i] = f[F_SPEC][k];
    }
    return covered;
}

/* Writes to the frame. It is written once and not read back by the
 * renderer: on x86 the aligned middle of each run goes through streaming
 * stores, which spare the cache lines' reads (the whole frame is several
 * times the caches); run_tiles fences them. */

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

/* Averages each pixel's samples into the frame. */
NOINLINE static void resolve_tile(const scene *s, const tile_buffers *b, int side, int px0,
                                  int py0, int pw, int ph)
{
    int k = s->ssaa;
    glint_frame *f = s->out;
    if (k == 1) { /* a sample a pixel: rows copied */
        for (int y = 0; y < ph; y++) {
            size_t o = (size_t)(py0 + y) * (size_t)f->width + (size_t)px0;
            size_t row = (size_t)y * (size_t)side;
            copy_floats(&f->rgb[3 * o], &b->rgb[3 * row], 3 * (size_t)pw);
            if (f->specular)
                copy_floats(&f->specular[o], &b->spec[row], (size_t)pw);
            uint8_t cov[TILE];
            for (int x = 0; x < pw; x++)
                cov[x] = b->tri[row + (size_t)x] >= 0 ? 255 : 0;
            copy_bytes(&f->coverage[o], cov, (size_t)pw);
        }
        return;
    }
    double inv = 1.0 / (k * k);
    for (int y = 0; y < ph; y++)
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
            size_t o = (size_t)(py0 + y) * (size_t)f->width + (size_t)(px0 + x);
            f->rgb[3 * o] = (float)(r * inv);
            f->rgb[3 * o + 1] = (float)(g * inv);
            f->rgb[3 * o + 2] = (float)(bl * inv);
            if (f->specular)
                f->specular[o] = (float)(sp * inv);
            f->coverage[o] = (uint8_t)((cov * 255 + k * k / 2) / (k * k));
        }
}

/* ---- a frame ---- */

struct glint_renderer {
    scene s; /* its arrays are kept from frame to frame */
    tile_buffers buffers[MAX_THREADS];
    int buffer_side[MAX_THREADS];
};

/* The threads' meeting points. A stage is over when its chunks are done,
 * not when every thread has arrived: a thread the system starts late, or
 * holds back between two chunks, holds up no one. A thread that waits
 * spins a while (the stages are short, and a sleeping thread is slow to
 * wake), then sleeps on the condition. */
typedef struct gate {
    pthread_mutex_t mutex;
    pthread_cond_t cond;
} gate;

enum { GATE_SPINS = 20000 };

/* Waits until *count reaches target. */
static void gate_wait(gate *g, atomic_size_t *count, size_t target)
{
    for (int k = 0; k < GATE_SPINS; k++) {
        if (atomic_load(count) >= target)
            return;
#if defined(__SSE2__)
        _mm_pause();
#endif
    }
    pthread_mutex_lock(&g->mutex);
    while (atomic_load(count) < target)
        pthread_cond_wait(&g->cond, &g->mutex);
    pthread_mutex_unlock(&g->mutex);
}

/* Counts one more of target done; 1 for the one that completes them. */
static int gate_done(gate *g, atomic_size_t *count, size_t target)
{
    if (atomic_fetch_add(count, 1) + 1 != target)
        return 0;
    pthread_mutex_lock(&g->mutex);
    pthread_cond_broadcast(&g->cond);
    pthread_mutex_unlock(&g->mutex);
    return 1;
}

/* A tile no triangle reaches: background pixels. */
NOINLINE static void background_tile(const scene *s, int px0, int py0, int pw, int ph)
{
    glint_frame *f = s->out;
    for (int y = 0; y < ph; y++) {
        size_t o = (size_t)(py0 + y) * (size_t)f->width + (size_t)px0;
        fill_floats(&f->rgb[3 * o], 3 * (size_t)pw, GLINT_RENDER_BACKGROUND);
        if (f->specular)
            fill_floats(&f->specular[o], (size_t)pw, 0.0f);
        static const uint8_t none[TILE];
        copy_bytes(&f->coverage[o], none, (size_t)pw);
    }
}

typedef struct work {
    glint_renderer *r;
    const glint_render_desc *desc;
    gate gate;
    unsigned threads; /* set before the gate opens */
    atomic_size_t next, done;            /* tiles */
    atomic_size_t next_v, next_t, next_b; /* chunks of vertices, of setup, of binning */
    atomic_size_t done_v, done_t, done_b, laid_out; /* the same done; the bins laid out */
    atomic_uint near_out; /* some vertex is in front of the near plane */
    atomic_int failed; /* 1: out of memory */
    /* per chunk of triangles: the first with an index out of range, and
     * how many cross a clip plane */
    size_t bad_triangle[MAX_CHUNKS], clip_count[MAX_CHUNKS];
    size_t live_count[MAX_CHUNKS]; /* set up, at the start of the chunk's slots */
    /* with desc->stages: per thread, ms per stage, when it finished,
     * tiles and samples */
    int timed;
    double stage_ms[MAX_THREADS][GLINT_STAGE_COUNT];
    double end_ms[MAX_THREADS];
    size_t empty_tiles[MAX_THREADS], covered[MAX_THREADS];
} work;

static double clock_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

/* Charges the time since *t to a stage of thread index, when timed. */
static void lap(work *w, unsigned index, glint_render_stage stage, double *t)
{
    if (!w->timed)
        return;
    double n = clock_ms();
    w->stage_ms[index][stage] += n - *t;
    *t = n;
}

const char *glint_render_stage_name(glint_render_stage stage)
{
    static const char *const names[GLINT_STAGE_COUNT] = {
        "prepare", "project", "setup", "clip", "bin",
        "raster",  "shade",   "resolve", "background", "wait"};
    return (unsigned)stage < GLINT_STAGE_COUNT ? names[stage] : "?";
}

typedef struct worker_arg {
    work *w;
    unsigned index;
} worker_arg;

static size_t part(size_t total, unsigned index, unsigned parts)
{
    return (size_t)((uint64_t)total * index / parts);
}

static void run_tiles(work *w, unsigned index, double *clock)
{
    scene *s = &w->r->s;
    int side = TILE * s->ssaa;
    tile_buffers *b = &w->r->buffers[index];
    if (w->r->buffer_side[index] != side) {
        free_buffers(b);
        w->r->buffer_side[index] = 0;
        if (alloc_buffers(b, (size_t)side * (size_t)side)) {
            atomic_store(&w->failed, 1);
            return;
        }
        w->r->buffer_side[index] = side;
    }
    size_t total = (size_t)s->tiles_x * (size_t)s->tiles_y;
    for (;;) {
        size_t t = atomic_fetch_add(&w->next, 1);
        if (t >= total)
            break;
        int tx = (int)(t % (size_t)s->tiles_x), ty = (int)(t / (size_t)s->tiles_x);
        int sx0 = tx * side, sy0 = ty * side;
        int sw = s->cam.width - sx0 < side ? s->cam.width - sx0 : side;
        int shh = s->cam.height - sy0 < side ? s->cam.height - sy0 : side;
        if (s->tile_start[t] == s->tile_start[t + 1]) {
            background_tile(s, tx * TILE, ty * TILE, sw / s->ssaa, shh / s->ssaa);
            w->empty_tiles[index]++;
            lap(w, index, GLINT_STAGE_BACKGROUND, clock);
        } else {
            raster_tile(s, tx, ty, b, side, sx0, sy0, sw, shh);
            /* samples outside the image stay empty */
            if (sw < side || shh < side)
                for (int y = 0; y < side; y++)
                    for (int x = 0; x < side; x++)
                        if (x >= sw || y >= shh)
                            b->tri[(size_t)y * (size_t)side + (size_t)x] = -1;
            lap(w, index, GLINT_STAGE_RASTER, clock);
            w->covered[index] += shade_tile(s, b, (size_t)side * (size_t)side);
            lap(w, index, GLINT_STAGE_SHADE, clock);
            resolve_tile(s, b, side, tx * TILE, ty * TILE, sw / s->ssaa, shh / s->ssaa);
            lap(w, index, GLINT_STAGE_RESOLVE, clock);
        }
#if defined(__SSE2__)
        _mm_sfence(); /* the streaming stores, before the tile counts as done */
#endif
        size_t done = atomic_fetch_add(&w->done, 1) + 1;
        if (index == 0 && w->desc->progress)
            w->desc->progress(done, total, w->desc->progress_ctx);
    }
}

/* How many chunks `count` items are cut in: it depends on the count
 * alone. */
static size_t chunks_of(size_t count)
{
    size_t n = (count + CHUNK - 1) / CHUNK;
    return n < 1 ? 1 : n > MAX_CHUNKS ? MAX_CHUNKS : n;
}

/* Sets up the triangles of chunk k (of `chunks`), counting them into its
 * row of bin counts and listing those that cross a clip plane. */
static void setup_chunk(work *w, size_t k, size_t chunks, int cull)
{
    scene *s = &w->r->s;
    const glint_mesh *mesh = s->mesh;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    size_t t0 = part(mesh->triangle_count, (unsigned)k, (unsigned)chunks);
    size_t t1 = part(mesh->triangle_count, (unsigned)k + 1, (unsigned)chunks);
    size_t *count = &s->slot_fill[k * tiles];
    memset(count, 0, tiles * sizeof *count);
    uint32_t *clip = &s->clip_list[t0];
    size_t clips = 0, live = 0;
    w->bad_triangle[k] = SIZE_MAX;
    for (size_t i = t0; i < t1; i++) {
        const uint32_t *idx = &mesh->indices[3 * i];
        triangle *t = &s->tris[t0 + live];
        if (idx[0] >= mesh->vertex_count || idx[1] >= mesh->vertex_count ||
            idx[2] >= mesh->vertex_count) {
            w->bad_triangle[k] = i;
            break;
        }
        uint32_t oa = s->pv[idx[0]].out, ob = s->pv[idx[1]].out, oc = s->pv[idx[2]].out;
        if (oa & ob & oc)
            continue; /* all outside one plane */
        uint8_t g = mesh->groups ? mesh->groups[i] : 0;
        if (g >= s->sh.group_count)
            g = 0;
        if (oa | ob | oc) {
            clip[clips++] = (uint32_t)i;
            continue;
        }
        int keep = setup_triangle(s, t, idx[0], idx[1], idx[2], g, cull);
        if (keep < 0)
            continue;
        for (int ty = t->ty0; ty <= t->ty1; ty++)
            for (int tx = t->tx0; tx <= t->tx1; tx++)
                count[(size_t)ty * (size_t)s->tiles_x + (size_t)tx] += (size_t)keep;
        live += (size_t)keep;
    }
    w->clip_count[k] = clips;
    w->live_count[k] = live;
}

/* Fills the bins from chunk k's triangles; k == chunks: the pieces
 * clipping made. */
static void bin_chunk(work *w, size_t k, size_t chunks)
{
    scene *s = &w->r->s;
    const glint_mesh *mesh = s->mesh;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    size_t t0, t1;
    if (k < chunks) {
        t0 = part(mesh->triangle_count, (unsigned)k, (unsigned)chunks);
        t1 = t0 + w->live_count[k];
    } else {
        t0 = mesh->triangle_count;
        t1 = t0 + s->extra_tris;
    }
    size_t *fill = &s->slot_fill[k * tiles];
    for (size_t i = t0; i < t1; i++) {
        const triangle *t = &s->tris[i];
        for (int ty = t->ty0; ty <= t->ty1; ty++)
            for (int tx = t->tx0; tx <= t->tx1; tx++)
                s->tile_tris[fill[(size_t)ty * (size_t)s->tiles_x + (size_t)tx]++] = (uint32_t)i;
    }
}

/* The clipping of the triangles that cross a clip plane, in mesh order,
 * and the layout of the bins, in tile order, each tile's slots in chunk
 * order, so that every tile lists its triangles in mesh order whatever
 * the number of threads: by the thread that finished the last chunk of
 * setup, while the others wait. */
static void lay_out_bins(work *w, size_t chunks, int cull)
{
    scene *s = &w->r->s;
    const glint_mesh *mesh = s->mesh;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    size_t bad = SIZE_MAX;
    for (size_t k = 0; k < chunks; k++)
        bad = w->bad_triangle[k] < bad ? w->bad_triangle[k] : bad;
    s->extra_count = 0;
    s->extra_tris = 0;
    for (size_t k = 0; k < chunks && bad == SIZE_MAX && !atomic_load(&w->failed); k++) {
        const uint32_t *list =
            &s->clip_list[part(mesh->triangle_count, (unsigned)k, (unsigned)chunks)];
        for (size_t c = 0; c < w->clip_count[k]; c++) {
            size_t i = list[c];
            uint8_t g = mesh->groups ? mesh->groups[i] : 0;
            if (clip_triangle(s, &mesh->indices[3 * i], g >= s->sh.group_count ? 0 : g, cull)) {
                atomic_store(&w->failed, 1);
                break;
            }
        }
    }
    if (bad != SIZE_MAX) {
        w->bad_triangle[0] = bad;
        atomic_store(&w->failed, 2);
    }
    /* the last slot counts the clipped pieces */
    size_t *extra = &s->slot_fill[chunks * tiles];
    memset(extra, 0, tiles * sizeof *extra);
    for (size_t e = 0; e < s->extra_tris; e++) {
        const triangle *t = &s->tris[mesh->triangle_count + e];
        for (int ty = t->ty0; ty <= t->ty1; ty++)
            for (int tx = t->tx0; tx <= t->tx1; tx++)
                extra[(size_t)ty * (size_t)s->tiles_x + (size_t)tx]++;
    }
    size_t at = 0;
    for (size_t t = 0; t < tiles; t++) {
        s->tile_start[t] = at;
        for (size_t k = 0; k <= chunks; k++) {
            size_t n = s->slot_fill[k * tiles + t];
            s->slot_fill[k * tiles + t] = at;
            at += n;
        }
    }
    s->tile_start[tiles] = at;
    if (!atomic_load(&w->failed) && ENSURE(s->tile_tris, s->tile_tris_cap, at ? at : 1))
        atomic_store(&w->failed, 1);
}

/* What thread `index` does for a frame: chunks of the vertices, of the
 * triangles' setup and of their binning, then tiles, each taken from a
 * shared counter until none is left. */
static void frame_thread(work *w, unsigned index)
{
    scene *s = &w->r->s;
    const glint_mesh *mesh = s->mesh;
    double clock = w->timed ? clock_ms() : 0.0;

    size_t vchunks = chunks_of(mesh->vertex_count);
    for (size_t k; (k = atomic_fetch_add(&w->next_v, 1)) < vchunks;) {
        size_t v0 = part(mesh->vertex_count, (unsigned)k, (unsigned)vchunks);
        size_t v1 = part(mesh->vertex_count, (unsigned)k + 1, (unsigned)vchunks);
        uint32_t near_out = 0;
        for (size_t i = v0; i < v1; i++) {
            s->pv[i] = project(&s->cam, mesh->positions[i]);
            s->fv[i] = shading_vertex(&s->cam, mesh->positions[i], mesh->normals[i]);
            near_out |= s->pv[i].out & 1u;
        }
        if (near_out)
            atomic_fetch_or(&w->near_out, 1u);
        gate_done(&w->gate, &w->done_v, vchunks);
    }
    lap(w, index, GLINT_STAGE_PROJECT, &clock);
    gate_wait(&w->gate, &w->done_v, vchunks);
    lap(w, index, GLINT_STAGE_WAIT, &clock);
    /* the mesh is closed and no vertex is in front of the near plane:
     * what is seen from behind is hidden, and skipped */
    int cull = mesh->closed && !atomic_load(&w->near_out);

    size_t chunks = chunks_of(mesh->triangle_count);
    for (size_t k; (k = atomic_fetch_add(&w->next_t, 1)) < chunks;) {
        setup_chunk(w, k, chunks, cull);
        if (atomic_fetch_add(&w->done_t, 1) + 1 == chunks) {
            lap(w, index, GLINT_STAGE_SETUP, &clock);
            lay_out_bins(w, chunks, cull);
            lap(w, index, GLINT_STAGE_CLIP, &clock);
            gate_done(&w->gate, &w->laid_out, 1);
        }
    }
    lap(w, index, GLINT_STAGE_SETUP, &clock);
    gate_wait(&w->gate, &w->laid_out, 1);
    lap(w, index, GLINT_STAGE_WAIT, &clock);
    if (atomic_load(&w->failed))
        return;

    for (size_t k; (k = atomic_fetch_add(&w->next_b, 1)) <= chunks;) {
        bin_chunk(w, k, chunks);
        gate_done(&w->gate, &w->done_b, chunks + 1);
    }
    lap(w, index, GLINT_STAGE_BIN, &clock);
    gate_wait(&w->gate, &w->done_b, chunks + 1);
    lap(w, index, GLINT_STAGE_WAIT, &clock);

    run_tiles(w, index, &clock);
    w->end_ms[index] = clock;
}

static void *worker(void *arg)
{
    worker_arg *a = arg;
    work *w = a->w;
    pthread_mutex_lock(&w->gate.mutex);
    while (!w->threads)
        pthread_cond_wait(&w->gate.cond, &w->gate.mutex);
    pthread_mutex_unlock(&w->gate.mutex);
    frame_thread(w, a->index);
    return NULL;
}

/* Meshes of up to this many vertices have their positions kept for the
 * next frame's bounds. */
#define BOUNDS_KEPT_MAX ((size_t)1 << 22)

/* s->bounds_* for the mesh: glint_mesh_bounds, a function of the
 * positions' bits alone, or the last frame's when they are the same. */
static void mesh_bounds(scene *s, const glint_mesh *mesh)
{
    size_t n = mesh->vertex_count, bytes = n * sizeof *mesh->positions;
    if (s->bounds_count == n && n && memcmp(s->bounds_pos, mesh->positions, bytes) == 0)
        return;
    glint_mesh_bounds(mesh, &s->bounds_centre, &s->bounds_radius);
    s->bounds_count = 0;
    if (n <= BOUNDS_KEPT_MAX && !ENSURE(s->bounds_pos, s->bounds_cap, n)) {
        memcpy(s->bounds_pos, mesh->positions, bytes);
        s->bounds_count = n;
    }
}

/* Checks the description and prepares the scene's camera, shading and
 * arrays for a frame. */
static glint_result setup(scene *s, const glint_render_desc *d, glint_error *err)
{
    const glint_mesh *mesh = d->mesh;
    int width = d->width ? d->width : 800, height = d->height ? d->height : 600;
    int k = d->ssaa ? d->ssaa : 1;
    if (width < 1 || height < 1 || width > GLINT_RENDER_MAX_SIZE || height > GLINT_RENDER_MAX_SIZE)
        return glint__fail(err, GLINT_ERR_DOMAIN, "image size %dx%d: each side must be 1 to %d",
                           width, height, GLINT_RENDER_MAX_SIZE);
    if (k < 1 || k > 8)
        return glint__fail(err, GLINT_ERR_DOMAIN, "supersampling %d: it must be 1 to 8", k);
    if (!mesh || !mesh->positions || !mesh->normals || !mesh->indices || !mesh->triangle_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no mesh, or a mesh without triangles");
    if (mesh->vertex_count >= UINT32_MAX / 2 || mesh->triangle_count >= UINT32_MAX / 4)
        return glint__fail(err, GLINT_ERR_INVALID, "a mesh of %zu vertices and %zu triangles: too large",
                           mesh->vertex_count, mesh->triangle_count);
    if (d->model && !d->model->batch)
        return glint__fail(err, GLINT_ERR_INVALID, "a model without a batch form");
    double n = d->n != 0.0 ? d->n : 50.0;
    glint_result r = glint_lobe_check_exponent_f32(n, err);
    if (r != GLINT_OK)
        return r;

    camera *c = &s->cam;
    mesh_bounds(s, mesh);
    if ((r = glint__camera_setup_bounds(c, d, width, height, k, s->bounds_centre,
                                        s->bounds_radius, err)) != GLINT_OK)
        return r;
    s->mesh = mesh;
    s->ssaa = k;
    s->tile_shift = 0;
    while ((TILE * k) >> s->tile_shift > 1)
        s->tile_shift++;
    s->tiles_x = (width + TILE - 1) / TILE;
    s->tiles_y = (height + TILE - 1) / TILE;
    if ((r = glint__shading_setup(&s->sh, c, d, n, err)) != GLINT_OK)
        return r;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    if (ENSURE(s->pv, s->pv_cap, mesh->vertex_count) ||
        ENSURE(s->fv, s->fv_cap, mesh->vertex_count) ||
        ENSURE(s->tris, s->tri_cap, mesh->triangle_count) ||
        ENSURE(s->clip_list, s->clip_cap, mesh->triangle_count) ||
        ENSURE(s->tile_start, s->tile_cap, tiles + 1) ||
        ENSURE(s->slot_fill, s->slot_cap, (chunks_of(mesh->triangle_count) + 1) * tiles))
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory for a mesh of %zu triangles",
                           mesh->triangle_count);
    return GLINT_OK;
}

glint_renderer *glint_renderer_create(void)
{
    return calloc(1, sizeof(glint_renderer));
}

void glint_renderer_destroy(glint_renderer *r)
{
    if (!r)
        return;
    scene *s = &r->s;
    free(s->pv);
    free(s->fv);
    free(s->extra_world);
    free(s->bounds_pos);
    free(s->tris);
    free(s->clip_list);
    free(s->tile_tris);
    free(s->tile_start);
    free(s->slot_fill);
    for (int t = 0; t < MAX_THREADS; t++)
        if (r->buffer_side[t])
            free_buffers(&r->buffers[t]);
    free(r);
}

void glint_frame_free(glint_frame *f)
{
    if (!f)
        return;
    free(f->rgb);
    free(f->specular);
    free(f->coverage);
    memset(f, 0, sizeof *f);
}

/* Makes out a frame of width x height, keeping its arrays when it already
 * is one. */
static glint_result frame_alloc(glint_frame *out, int width, int height, int specular,
                               glint_error *err)
{
    if (out->rgb && !out->specular == !specular && out->coverage && out->width == width &&
        out->height == height)
        return GLINT_OK;
    glint_frame_free(out);
    size_t pixels = (size_t)width * (size_t)height;
    out->width = width;
    out->height = height;
    out->rgb = malloc(3 * pixels * sizeof *out->rgb);
    out->specular = specular ? malloc(pixels * sizeof *out->specular) : NULL;
    out->coverage = malloc(pixels);
    if (!out->rgb || (specular && !out->specular) || !out->coverage) {
        glint_frame_free(out);
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory for a %dx%d image", width,
                           height);
    }
    return GLINT_OK;
}

/* The stage times of a timed frame, summed over its threads. */
static void fill_stages(const work *w, const scene *s, double start_ms, glint_render_stages *out)
{
    double end = clock_ms();
    memset(out, 0, sizeof *out);
    out->wall_ms = end - start_ms;
    out->threads = w->threads;
    out->tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    for (unsigned t = 0; t < w->threads; t++) {
        for (int k = 0; k < GLINT_STAGE_COUNT; k++)
            out->ms[k] += w->stage_ms[t][k];
        if (w->end_ms[t] > 0.0) /* idle from its last tile to the frame's end */
            out->ms[GLINT_STAGE_WAIT] += end - w->end_ms[t];
        out->empty_tiles += w->empty_tiles[t];
        out->covered_samples += w->covered[t];
    }
}

glint_result glint_renderer_draw(glint_renderer *rd, const glint_render_desc *desc,
                                 glint_frame *out, glint_error *err)
{
    if (!rd || !out)
        return glint__fail(err, GLINT_ERR_INVALID, "no renderer or no frame");
    if (!desc)
        return glint__fail(err, GLINT_ERR_INVALID, "no render description");
    double start_ms = desc->stages ? clock_ms() : 0.0;
    unsigned threads = glint__thread_count(desc->threads, MAX_THREADS);
    scene *s = &rd->s;
    glint_result r = setup(s, desc, err);
    if (r == GLINT_OK)
        r = frame_alloc(out, desc->width ? desc->width : 800, desc->height ? desc->height : 600,
                        !desc->skip_specular, err);
    if (r != GLINT_OK)
        return r;
    s->out = out;

    work w;
    memset(&w, 0, sizeof w);
    w.r = rd;
    w.desc = desc;
    pthread_mutex_init(&w.gate.mutex, NULL);
    pthread_cond_init(&w.gate.cond, NULL);
    atomic_init(&w.next, 0);
    atomic_init(&w.done, 0);
    atomic_init(&w.next_v, 0);
    atomic_init(&w.next_t, 0);
    atomic_init(&w.next_b, 0);
    atomic_init(&w.done_v, 0);
    atomic_init(&w.done_t, 0);
    atomic_init(&w.done_b, 0);
    atomic_init(&w.laid_out, 0);
    atomic_init(&w.near_out, 0);
    atomic_init(&w.failed, 0);
    w.timed = desc->stages != NULL;
    pthread_t tid[MAX_THREADS];
    worker_arg args[MAX_THREADS];
    unsigned started = 0;
    for (unsigned t = 1; t < threads; t++) {
        args[started] = (worker_arg){&w, started + 1};
        if (pthread_create(&tid[started], NULL, worker, &args[started]) != 0)
            break;
        started++;
    }
    if (w.timed) /* the caller's thread, up to here */
        w.stage_ms[0][GLINT_STAGE_PREPARE] = clock_ms() - start_ms;
    pthread_mutex_lock(&w.gate.mutex);
    w.threads = started + 1;
    pthread_cond_broadcast(&w.gate.cond);
    pthread_mutex_unlock(&w.gate.mutex);
    frame_thread(&w, 0);
    for (unsigned t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
    pthread_cond_destroy(&w.gate.cond);
    pthread_mutex_destroy(&w.gate.mutex);
    if (desc->stages)
        fill_stages(&w, s, start_ms, desc->stages);

    int failed = atomic_load(&w.failed);
    if (failed == 2)
        r = glint__fail(err, GLINT_ERR_INVALID, "triangle %zu: a vertex index out of range",
                        w.bad_triangle[0]);
    else if (failed)
        r = glint__fail(err, GLINT_ERR_INVALID, "out of memory for the frame's buffers");
    else if (desc->progress) {
        size_t total = (size_t)s->tiles_x * (size_t)s->tiles_y;
        desc->progress(total, total, desc->progress_ctx);
    }
    return r;
}

glint_result glint_render(const glint_render_desc *desc, glint_frame *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    glint_renderer *rd = glint_renderer_create();
    if (!rd)
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    glint_result r = glint_renderer_draw(rd, desc, out, err);
    glint_renderer_destroy(rd);
    if (r != GLINT_OK)
        glint_frame_free(out);
    return r;
}
