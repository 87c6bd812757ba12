/* Private to the rasterizer (raster.c, raster_setup.c, raster_tile.c,
 * shade.c): the scene as the tiles see it, a tile's buffers, and the
 * small integer helpers that triangle setup and the tiles' rasterising
 * share, inline so that neither pays a call per triangle. */
#ifndef GLINT_RENDER_RASTER_INTERNAL_H
#define GLINT_RENDER_RASTER_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <pthread.h>

#include "camera_internal.h"
#include "image.h"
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
    /* the bounds of the last mesh drawn, and from a renderer's second
     * frame on a copy of its positions: a frame of the same positions takes
     * them again (a comparison instead of four passes of arithmetic); a
     * renderer that draws once makes no copy */
    glint_vec3 *bounds_pos, bounds_centre;
    size_t bounds_count, bounds_cap, bounds_frames;
    double bounds_radius;
    int tile_shift; /* log2 of a tile's side in samples, when a power of two */
    glint_frame *out;
    /* the desc's srgb: the bytes, the table that makes them (built once a
     * renderer), the background's byte; and the first value that was not
     * finite, under its lock */
    uint8_t *srgb;
    glint_srgb_table srgb_table;
    int srgb_table_made;
    uint8_t srgb_background;
    pthread_mutex_t nonfinite_lock;
} scene;

/* Makes *array hold at least count elements of size bytes (contents kept);
 * 0, or -1 when out of memory. An array of 2 MiB or more goes on huge
 * pages where the system gives them (glint_image_alloc): a frame's first
 * touch of a million triangles' arrays then costs a fault every 2 MiB, not
 * every 4 KiB (in a virtual machine, a fault is slow), and a command that
 * draws one frame pays that touch once. */
static inline int ensure(void **array, size_t *cap, size_t count, size_t size)
{
    if (count <= *cap)
        return 0;
    size_t grown_cap = *cap ? *cap : 1024;
    while (grown_cap < count)
        grown_cap *= 2;
    void *grown;
    if (grown_cap * size >= ((size_t)2 << 20)) {
        if (!(grown = glint_image_alloc(grown_cap * size)))
            return -1;
        if (*array)
            memcpy(grown, *array, *cap * size);
        free(*array);
    } else if (!(grown = realloc(*array, grown_cap * size))) {
        return -1;
    }
    *array = grown;
    *cap = grown_cap;
    return 0;
}
#define ENSURE(arr, cap, count) ensure((void **)&(arr), &(cap), (count), sizeof *(arr))

/* ---- integer geometry of snapped vertices ---- */

static inline int64_t floor_div(int64_t a, int64_t b) /* b > 0 */
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Twice the signed screen area of a b c: positive when a b c turn
 * clockwise on the y-down screen. Exact. */
static inline int64_t signed_area(const pvert *a, const pvert *b, const pvert *c)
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

/* ---- a tile's buffers ---- */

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

/* Vectors of VW floats: the shading's arrays are padded to a multiple. */
enum { VW = 4 };

/* Allocates a tile's buffers for `samples` samples; 0, or -1 when out of
 * memory (b left empty). */
int glint__tile_buffers_alloc(tile_buffers *b, size_t samples);
void glint__tile_buffers_free(tile_buffers *b);

/* ---- the stages (raster_setup.c, raster_tile.c, shade.c) ---- */

/* Projects vertices v0 .. v1 - 1 of the mesh (snapped screen positions
 * and clip bits; the shading's float copies); returns 1 when one of them
 * is in front of the near plane. */
uint32_t glint__project_vertices(scene *s, size_t v0, size_t v1);

/* What setting up a chunk of triangles found. */
typedef struct chunk_setup {
    size_t bad_triangle; /* the first with an index out of range; SIZE_MAX: none */
    size_t clip_count;   /* how many cross a clip plane, listed from clip_list[t0] */
    size_t live_count;   /* set up, at the start of the chunk's slots from tris[t0] */
} chunk_setup;

/* Sets up the mesh's triangles t0 .. t1 - 1, counting them into count[]
 * (a row of bin counts, one per tile) and listing those that cross a
 * clip plane. */
void glint__setup_triangles(scene *s, size_t t0, size_t t1, size_t *count, int cull,
                            chunk_setup *out);

/* Clips a mesh triangle that crosses a clip plane and adds the pieces
 * that cover samples after the mesh's triangles. 0, or -1 when out of
 * memory. */
int glint__clip_triangle(scene *s, const uint32_t idx[3], uint8_t group, int cull);

/* Rasterises tile (tx, ty) into b: the nearest triangle, its 1 / z and
 * weights at each sample of the tile's w x h samples from (x0, y0). */
void glint__raster_tile(const scene *s, int tx, int ty, tile_buffers *b, int side, int x0, int y0,
                        int w, int h);

/* Shades the tile's samples into b->rgb and b->spec (the background
 * where none is covered); returns how many are covered. */
size_t glint__shade_tile(const scene *s, tile_buffers *b, size_t count);

/* Averages each pixel's samples into the frame (pw x ph pixels from
 * (px0, py0)): its floats, or with the desc's srgb the sRGB bytes. */
void glint__resolve_tile(scene *s, const tile_buffers *b, int side, int px0, int py0, int pw,
                         int ph);

/* A tile no triangle reaches: background pixels. */
void glint__background_tile(scene *s, int px0, int py0, int pw, int ph);

#endif
