/* The rasterizer's frame: projection with clipping to the near plane and
 * a guard band (raster_setup.c), binning of triangles to tiles (closed
 * meshes without what is seen from behind), a z-buffer per tile with
 * supersampling and the resolve to pixels (raster_tile.c), deferred
 * Blinn/Phong shading of each tile's samples in f32 through the lobe
 * layer's batch functions (shade.c). Here: the threads, the bins and the
 * public calls. Every stage runs on every thread: chunks of vertices and
 * triangles, then tiles, are taken from shared counters; each tile's
 * result depends only on the scene. A glint_renderer keeps the arrays
 * from frame to frame. */
#define _POSIX_C_SOURCE 200809L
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
#include "glint/analysis.h"
#include "raster_internal.h"
#include "render.h"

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
    chunk_setup chunk[MAX_CHUNKS]; /* per chunk of triangles */
    size_t bad_triangle; /* the first of all, when failed is 2 */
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
        glint__tile_buffers_free(b);
        w->r->buffer_side[index] = 0;
        if (glint__tile_buffers_alloc(b, (size_t)side * (size_t)side)) {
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
            glint__background_tile(s, tx * TILE, ty * TILE, sw / s->ssaa, shh / s->ssaa);
            w->empty_tiles[index]++;
            lap(w, index, GLINT_STAGE_BACKGROUND, clock);
        } else {
            glint__raster_tile(s, tx, ty, b, side, sx0, sy0, sw, shh);
            /* samples outside the image stay empty */
            if (sw < side || shh < side)
                for (int y = 0; y < side; y++)
                    for (int x = 0; x < side; x++)
                        if (x >= sw || y >= shh)
                            b->tri[(size_t)y * (size_t)side + (size_t)x] = -1;
            lap(w, index, GLINT_STAGE_RASTER, clock);
            w->covered[index] += glint__shade_tile(s, b, (size_t)side * (size_t)side);
            lap(w, index, GLINT_STAGE_SHADE, clock);
            glint__resolve_tile(s, b, side, tx * TILE, ty * TILE, sw / s->ssaa, shh / s->ssaa);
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
    size_t count = s->mesh->triangle_count, tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    size_t t0 = part(count, (unsigned)k, (unsigned)chunks);
    size_t t1 = part(count, (unsigned)k + 1, (unsigned)chunks);
    glint__setup_triangles(s, t0, t1, &s->slot_fill[k * tiles], cull, &w->chunk[k]);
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
        t1 = t0 + w->chunk[k].live_count;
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
        bad = w->chunk[k].bad_triangle < bad ? w->chunk[k].bad_triangle : bad;
    s->extra_count = 0;
    s->extra_tris = 0;
    for (size_t k = 0; k < chunks && bad == SIZE_MAX && !atomic_load(&w->failed); k++) {
        const uint32_t *list =
            &s->clip_list[part(mesh->triangle_count, (unsigned)k, (unsigned)chunks)];
        for (size_t c = 0; c < w->chunk[k].clip_count; c++) {
            size_t i = list[c];
            uint8_t g = mesh->groups ? mesh->groups[i] : 0;
            if (glint__clip_triangle(s, &mesh->indices[3 * i], g >= s->sh.group_count ? 0 : g,
                                     cull)) {
                atomic_store(&w->failed, 1);
                break;
            }
        }
    }
    if (bad != SIZE_MAX) {
        w->bad_triangle = bad;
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
        if (glint__project_vertices(s, v0, v1))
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
 * positions' bits alone, or the last frame's when they are the same. The
 * first frame keeps no copy (a command that draws once would pay its
 * bytes' first touch, 24 a vertex, for nothing). */
static void mesh_bounds(scene *s, const glint_mesh *mesh)
{
    size_t n = mesh->vertex_count, bytes = n * sizeof *mesh->positions;
    if (s->bounds_count == n && n && memcmp(s->bounds_pos, mesh->positions, bytes) == 0)
        return;
    glint_mesh_bounds(mesh, &s->bounds_centre, &s->bounds_radius);
    s->bounds_count = 0;
    if (s->bounds_frames++ > 0 && n <= BOUNDS_KEPT_MAX &&
        !ENSURE(s->bounds_pos, s->bounds_cap, n)) {
        memcpy(s->bounds_pos, mesh->positions, bytes);
        s->bounds_count = n;
    }
}

/* Checks the description (its defaults filled in) and prepares the
 * scene's camera, shading and arrays for a frame. */
static glint_result setup(scene *s, const glint_render_desc *d, glint_error *err)
{
    const glint_mesh *mesh = d->mesh;
    int width = d->width, height = d->height, k = d->ssaa;
    glint_result r = glint__render_check(d, err);
    if (r != GLINT_OK)
        return r;
    if (k < 1 || k > 8)
        return glint__fail(err, GLINT_ERR_DOMAIN, "supersampling %d: it must be 1 to 8", k);
    if (!mesh || !mesh->positions || !mesh->normals || !mesh->indices || !mesh->triangle_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no mesh, or a mesh without triangles");
    if (mesh->vertex_count >= UINT32_MAX / 2 || mesh->triangle_count >= UINT32_MAX / 4)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "a mesh of %zu vertices and %zu triangles: too large",
                           mesh->vertex_count, mesh->triangle_count);
    if (d->model && !d->model->batch)
        return glint__fail(err, GLINT_ERR_INVALID, "a model without a batch form");
    if ((r = glint_lobe_check_exponent_f32(d->n, err)) != GLINT_OK)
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
    if ((r = glint__shading_setup(&s->sh, c, d, err)) != GLINT_OK)
        return r;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    if (ENSURE(s->pv, s->pv_cap, mesh->vertex_count) ||
        ENSURE(s->fv, s->fv_cap, mesh->vertex_count) ||
        ENSURE(s->tris, s->tri_cap, mesh->triangle_count) ||
        ENSURE(s->clip_list, s->clip_cap, mesh->triangle_count) ||
        ENSURE(s->tile_start, s->tile_cap, tiles + 1) ||
        ENSURE(s->slot_fill, s->slot_cap, (chunks_of(mesh->triangle_count) + 1) * tiles))
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for a mesh of %zu triangles",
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
            glint__tile_buffers_free(&r->buffers[t]);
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

/* Makes out a frame of width x height with the arrays asked for, keeping
 * them when it already is one. */
static glint_result frame_alloc(glint_frame *out, int width, int height, int rgb, int specular,
                               int coverage, glint_error *err)
{
    out->nonfinite_index = SIZE_MAX;
    out->nonfinite_value = 0.0f;
    if (!out->rgb == !rgb && !out->specular == !specular && !out->coverage == !coverage &&
        out->width == width && out->height == height && (out->rgb || out->coverage || out->specular))
        return GLINT_OK;
    glint_frame_free(out);
    out->nonfinite_index = SIZE_MAX;
    size_t pixels = (size_t)width * (size_t)height;
    out->width = width;
    out->height = height;
    out->rgb = rgb ? malloc(3 * pixels * sizeof *out->rgb) : NULL;
    out->specular = specular ? malloc(pixels * sizeof *out->specular) : NULL;
    out->coverage = coverage ? malloc(pixels) : NULL;
    if ((rgb && !out->rgb) || (specular && !out->specular) || (coverage && !out->coverage)) {
        glint_frame_free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for a %dx%d image", width,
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
    const glint_render_desc resolved = glint_render_desc_resolved(desc);
    glint_result r = setup(s, &resolved, err);
    if (r == GLINT_OK)
        r = frame_alloc(out, resolved.width, resolved.height, !desc->srgb, !desc->skip_specular,
                        !desc->skip_coverage, err);
    if (r != GLINT_OK)
        return r;
    out->bounds_centre = s->bounds_centre;
    out->bounds_radius = s->bounds_radius;
    s->out = out;
    s->srgb = desc->srgb;
    if (s->srgb && !s->srgb_table_made) {
        glint_srgb_table_init(&s->srgb_table);
        const float background = GLINT_RENDER_BACKGROUND;
        glint_srgb_table_apply(&s->srgb_table, &background, 1, &s->srgb_background);
        s->srgb_table_made = 1;
    }
    pthread_mutex_init(&s->nonfinite_lock, NULL);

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
    pthread_mutex_destroy(&s->nonfinite_lock);
    if (desc->stages)
        fill_stages(&w, s, start_ms, desc->stages);

    int failed = atomic_load(&w.failed);
    if (failed == 2)
        r = glint__fail(err, GLINT_ERR_INVALID, "triangle %zu: a vertex index out of range",
                        w.bad_triangle);
    else if (failed)
        r = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for the frame's buffers");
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
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    glint_result r = glint_renderer_draw(rd, desc, out, err);
    glint_renderer_destroy(rd);
    if (r != GLINT_OK)
        glint_frame_free(out);
    return r;
}
