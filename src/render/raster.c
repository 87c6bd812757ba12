/* The rasterizer: camera, projection with near-plane clipping, binning of
 * triangles to tiles, a z-buffer per tile with supersampling, deferred
 * Blinn/Phong shading of each tile's samples through the lobe layer's
 * batch functions, and the resolve to pixels. Tiles are shared among
 * threads; each tile's result depends only on the scene. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../common/error.h"
#include "glint/analysis.h"
#include "render.h"

#define PI 3.14159265358979323846
enum { TILE = 32, MAX_THREADS = 64 };

/* ---- vectors ---- */

static glint_vec3 v3(double x, double y, double z) { return (glint_vec3){x, y, z}; }
static glint_vec3 add(glint_vec3 a, glint_vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static glint_vec3 sub(glint_vec3 a, glint_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static glint_vec3 scale(glint_vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static double dot(glint_vec3 a, glint_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static glint_vec3 cross(glint_vec3 a, glint_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static glint_vec3 normalize(glint_vec3 a)
{
    double l = sqrt(dot(a, a));
    return l > 0.0 ? scale(a, 1.0 / l) : a;
}

/* ---- the scene as the tiles see it ---- */

typedef struct vertex {
    double sx, sy, z; /* screen position (pixels, y down) and view depth */
    glint_vec3 p, n;  /* world position and normal */
} vertex;

typedef struct triangle {
    uint32_t v[3]; /* into the vertex array; oriented for positive screen area */
    uint8_t group;
    uint8_t back; /* seen from behind: the normals are turned to the viewer */
} triangle;

typedef struct camera {
    glint_vec3 eye, right, up, forward;
    double near, focal; /* focal: pixels per unit of x/z (vertical) */
    int width, height;  /* of the sample grid */
} camera;

typedef struct shading {
    glint_model_id model;
    glint_geometry geometry;
    glint_light lights[GLINT_RENDER_MAX_LIGHTS];
    size_t light_count;
    glint_vec3 diffuse, specular;
    double ambient;
    float group_n[GLINT_MESH_MAX_GROUPS];
    double group_scale[GLINT_MESH_MAX_GROUPS];
    size_t group_count;
} shading;

typedef struct scene {
    camera cam;
    shading sh;
    vertex *verts;
    size_t vert_count, vert_cap;
    triangle *tris;
    size_t tri_count, tri_cap;
    /* per tile: tile_start[t] .. tile_start[t + 1] in tile_tris */
    uint32_t *tile_tris;
    size_t *tile_start;
    int tiles_x, tiles_y, ssaa;
    glint_frame *out;
} scene;

/* Room for one more element in a growing array; 0, or -1 when out of memory. */
static int reserve(void **array, size_t *cap, size_t count, size_t size)
{
    if (count < *cap)
        return 0;
    size_t grown_cap = *cap ? 2 * *cap : 1024;
    void *grown = realloc(*array, grown_cap * size);
    if (!grown)
        return -1;
    *array = grown;
    *cap = grown_cap;
    return 0;
}

static int push_vertex(scene *s, vertex v)
{
    void *a = s->verts;
    if (reserve(&a, &s->vert_cap, s->vert_count, sizeof v))
        return -1;
    s->verts = a;
    s->verts[s->vert_count++] = v;
    return 0;
}

static int push_triangle(scene *s, triangle t)
{
    void *a = s->tris;
    if (reserve(&a, &s->tri_cap, s->tri_count, sizeof t))
        return -1;
    s->tris = a;
    s->tris[s->tri_count++] = t;
    return 0;
}

static vertex project(const camera *c, glint_vec3 p, glint_vec3 n)
{
    glint_vec3 d = sub(p, c->eye);
    double x = dot(d, c->right), y = dot(d, c->up), z = dot(d, c->forward);
    vertex v = {.p = p, .n = n, .z = z};
    v.sx = 0.5 * c->width + c->focal * x / z;
    v.sy = 0.5 * c->height - c->focal * y / z;
    return v;
}

static double edge(double ax, double ay, double bx, double by, double px, double py)
{
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/* Adds the triangle (already in front of the near plane) if it has area;
 * orients it for positive area and notes whether it is seen from behind. */
static int add_triangle(scene *s, uint32_t a, uint32_t b, uint32_t c, uint8_t group)
{
    const vertex *va = &s->verts[a], *vb = &s->verts[b], *vc = &s->verts[c];
    double area = edge(va->sx, va->sy, vb->sx, vb->sy, vc->sx, vc->sy);
    if (!(fabs(area) > 0.0))
        return 0;
    /* Counter-clockwise from outside is clockwise on a y-down screen:
     * negative area faces the camera. */
    triangle t = {.group = group, .back = area > 0.0};
    t.v[0] = a;
    t.v[1] = area > 0.0 ? b : c;
    t.v[2] = area > 0.0 ? c : b;
    return push_triangle(s, t);
}

static vertex lerp_vertex(const camera *cam, const vertex *a, const vertex *b, double t)
{
    glint_vec3 p = add(a->p, scale(sub(b->p, a->p), t));
    glint_vec3 n = add(a->n, scale(sub(b->n, a->n), t));
    return project(cam, p, n);
}

/* Clips a triangle against the near plane (Sutherland-Hodgman on one
 * plane: up to four vertices, so one or two triangles). */
static int clip_triangle(scene *s, const uint32_t idx[3], uint8_t group)
{
    const camera *cam = &s->cam;
    int inside[3], count = 0;
    for (int k = 0; k < 3; k++) {
        inside[k] = s->verts[idx[k]].z >= cam->near;
        count += inside[k];
    }
    if (count == 3)
        return add_triangle(s, idx[0], idx[1], idx[2], group);
    if (count == 0)
        return 0;
    uint32_t poly[4];
    int np = 0;
    for (int k = 0; k < 3; k++) {
        int j = (k + 1) % 3;
        const vertex a = s->verts[idx[k]], b = s->verts[idx[j]];
        if (inside[k])
            poly[np++] = idx[k];
        if (inside[k] != inside[j]) {
            double t = (cam->near - a.z) / (b.z - a.z);
            if (push_vertex(s, lerp_vertex(cam, &a, &b, t)))
                return -1;
            poly[np++] = (uint32_t)(s->vert_count - 1);
        }
    }
    for (int k = 1; k + 1 < np; k++)
        if (add_triangle(s, poly[0], poly[k], poly[k + 1], group))
            return -1;
    return 0;
}

/* ---- binning ---- */

static void tri_bounds(const scene *s, const triangle *t, int *x0, int *y0, int *x1, int *y1)
{
    double minx = INFINITY, miny = INFINITY, maxx = -INFINITY, maxy = -INFINITY;
    for (int k = 0; k < 3; k++) {
        const vertex *v = &s->verts[t->v[k]];
        minx = fmin(minx, v->sx);
        maxx = fmax(maxx, v->sx);
        miny = fmin(miny, v->sy);
        maxy = fmax(maxy, v->sy);
    }
    double w = s->cam.width, h = s->cam.height;
    minx = fmax(minx, 0.0);
    miny = fmax(miny, 0.0);
    maxx = fmin(maxx, w - 1.0);
    maxy = fmin(maxy, h - 1.0);
    if (!(minx <= maxx && miny <= maxy)) {
        *x0 = 1;
        *x1 = 0; /* empty */
        return;
    }
    int tile = TILE * s->ssaa;
    *x0 = (int)minx / tile;
    *x1 = (int)maxx / tile;
    *y0 = (int)miny / tile;
    *y1 = (int)maxy / tile;
}

static int bin(scene *s)
{
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    s->tile_start = calloc(tiles + 1, sizeof *s->tile_start);
    if (!s->tile_start)
        return -1;
    for (size_t i = 0; i < s->tri_count; i++) {
        int x0, y0, x1, y1;
        tri_bounds(s, &s->tris[i], &x0, &y0, &x1, &y1);
        for (int ty = y0; ty <= y1 && x0 <= x1; ty++)
            for (int tx = x0; tx <= x1; tx++)
                s->tile_start[(size_t)ty * (size_t)s->tiles_x + (size_t)tx + 1]++;
    }
    for (size_t t = 0; t < tiles; t++)
        s->tile_start[t + 1] += s->tile_start[t];
    s->tile_tris = malloc((s->tile_start[tiles] ? s->tile_start[tiles] : 1) * sizeof *s->tile_tris);
    size_t *fill = malloc((tiles ? tiles : 1) * sizeof *fill);
    if (!s->tile_tris || !fill) {
        free(fill);
        return -1;
    }
    memcpy(fill, s->tile_start, tiles * sizeof *fill);
    for (size_t i = 0; i < s->tri_count; i++) {
        int x0, y0, x1, y1;
        tri_bounds(s, &s->tris[i], &x0, &y0, &x1, &y1);
        for (int ty = y0; ty <= y1 && x0 <= x1; ty++)
            for (int tx = x0; tx <= x1; tx++)
                s->tile_tris[fill[(size_t)ty * (size_t)s->tiles_x + (size_t)tx]++] = (uint32_t)i;
    }
    free(fill);
    return 0;
}

/* ---- one tile ---- */

typedef struct tile_buffers {
    double *inv_z;
    int32_t *tri;
    float *b1, *b2; /* perspective-correct weights of vertices 1 and 2 */
    /* shading, per covered sample */
    int32_t *sample;
    glint_vec3 *pos, *nrm, *view;
    float *cos, *lobe, *gather_in, *gather_out;
    uint32_t *gather_idx;
    float *rgb, *spec; /* per sample */
} tile_buffers;

static void free_buffers(tile_buffers *b)
{
    free(b->inv_z);
    free(b->tri);
    free(b->b1);
    free(b->b2);
    free(b->sample);
    free(b->pos);
    free(b->nrm);
    free(b->view);
    free(b->cos);
    free(b->lobe);
    free(b->gather_in);
    free(b->gather_out);
    free(b->gather_idx);
    free(b->rgb);
    free(b->spec);
    memset(b, 0, sizeof *b);
}

static int alloc_buffers(tile_buffers *b, size_t samples)
{
    memset(b, 0, sizeof *b);
    b->inv_z = malloc(samples * sizeof *b->inv_z);
    b->tri = malloc(samples * sizeof *b->tri);
    b->b1 = malloc(samples * sizeof *b->b1);
    b->b2 = malloc(samples * sizeof *b->b2);
    b->sample = malloc(samples * sizeof *b->sample);
    b->pos = malloc(samples * sizeof *b->pos);
    b->nrm = malloc(samples * sizeof *b->nrm);
    b->view = malloc(samples * sizeof *b->view);
    b->cos = malloc(samples * sizeof *b->cos);
    b->lobe = malloc(samples * sizeof *b->lobe);
    b->gather_in = malloc(samples * sizeof *b->gather_in);
    b->gather_out = malloc(samples * sizeof *b->gather_out);
    b->gather_idx = malloc(samples * sizeof *b->gather_idx);
    b->rgb = malloc(3 * samples * sizeof *b->rgb);
    b->spec = malloc(samples * sizeof *b->spec);
    if (!b->inv_z || !b->tri || !b->b1 || !b->b2 || !b->sample || !b->pos || !b->nrm ||
        !b->view || !b->cos || !b->lobe || !b->gather_in || !b->gather_out || !b->gather_idx ||
        !b->rgb || !b->spec) {
        free_buffers(b);
        return -1;
    }
    return 0;
}

/* Include a sample exactly on an edge for one of the two triangles that
 * share it: the edges that go down the screen, or left along a row. */
static int owns_edge(double dx, double dy)
{
    return dy > 0.0 || (dy == 0.0 && dx < 0.0);
}

static void raster_tile(const scene *s, int tx, int ty, tile_buffers *b, int side, int x0, int y0,
                        int w, int h)
{
    (void)tx;
    (void)ty;
    size_t count = (size_t)side * (size_t)side;
    for (size_t i = 0; i < count; i++) {
        b->inv_z[i] = 0.0;
        b->tri[i] = -1;
    }
    size_t t0 = s->tile_start[(size_t)ty * (size_t)s->tiles_x + (size_t)tx];
    size_t t1 = s->tile_start[(size_t)ty * (size_t)s->tiles_x + (size_t)tx + 1];
    for (size_t k = t0; k < t1; k++) {
        uint32_t ti = s->tile_tris[k];
        const triangle *t = &s->tris[ti];
        const vertex *a = &s->verts[t->v[0]], *bb = &s->verts[t->v[1]], *c = &s->verts[t->v[2]];
        double area = edge(a->sx, a->sy, bb->sx, bb->sy, c->sx, c->sy);
        double minx = fmin(a->sx, fmin(bb->sx, c->sx)), maxx = fmax(a->sx, fmax(bb->sx, c->sx));
        double miny = fmin(a->sy, fmin(bb->sy, c->sy)), maxy = fmax(a->sy, fmax(bb->sy, c->sy));
        int sx0 = (int)fmax(0.0, ceil(minx - 0.5) - x0), sx1 = (int)fmin(w - 1, floor(maxx - 0.5) - x0);
        int sy0 = (int)fmax(0.0, ceil(miny - 0.5) - y0), sy1 = (int)fmin(h - 1, floor(maxy - 0.5) - y0);
        int own0 = owns_edge(c->sx - bb->sx, c->sy - bb->sy);  /* edge b->c, weight of a */
        int own1 = owns_edge(a->sx - c->sx, a->sy - c->sy);    /* edge c->a, weight of b */
        int own2 = owns_edge(bb->sx - a->sx, bb->sy - a->sy);  /* edge a->b, weight of c */
        double iz0 = 1.0 / a->z, iz1 = 1.0 / bb->z, iz2 = 1.0 / c->z;
        for (int y = sy0; y <= sy1; y++) {
            double py = y0 + y + 0.5;
            for (int x = sx0; x <= sx1; x++) {
                double px = x0 + x + 0.5;
                double w0 = edge(bb->sx, bb->sy, c->sx, c->sy, px, py);
                double w1 = edge(c->sx, c->sy, a->sx, a->sy, px, py);
                double w2 = edge(a->sx, a->sy, bb->sx, bb->sy, px, py);
                if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0)
                    continue;
                if ((w0 == 0.0 && !own0) || (w1 == 0.0 && !own1) || (w2 == 0.0 && !own2))
                    continue;
                double l0 = w0 / area, l1 = w1 / area, l2 = w2 / area;
                double inv_z = l0 * iz0 + l1 * iz1 + l2 * iz2;
                size_t i = (size_t)y * (size_t)side + (size_t)x;
                if (inv_z > b->inv_z[i]) {
                    b->inv_z[i] = inv_z;
                    b->tri[i] = (int32_t)ti;
                    b->b1[i] = (float)(l1 * iz1 / inv_z);
                    b->b2[i] = (float)(l2 * iz2 / inv_z);
                }
            }
        }
    }
}

static void shade_tile(const scene *s, tile_buffers *b, size_t count)
{
    const shading *sh = &s->sh;
    size_t covered = 0;
    for (size_t i = 0; i < count; i++) {
        b->rgb[3 * i] = b->rgb[3 * i + 1] = b->rgb[3 * i + 2] = GLINT_RENDER_BACKGROUND;
        b->spec[i] = 0.0f;
        if (b->tri[i] < 0)
            continue;
        const triangle *t = &s->tris[b->tri[i]];
        const vertex *v0 = &s->verts[t->v[0]], *v1 = &s->verts[t->v[1]], *v2 = &s->verts[t->v[2]];
        double l1 = b->b1[i], l2 = b->b2[i], l0 = 1.0 - l1 - l2;
        glint_vec3 p = add(add(scale(v0->p, l0), scale(v1->p, l1)), scale(v2->p, l2));
        glint_vec3 n = normalize(add(add(scale(v0->n, l0), scale(v1->n, l1)), scale(v2->n, l2)));
        if (t->back)
            n = scale(n, -1.0);
        b->sample[covered] = (int32_t)i;
        b->pos[covered] = p;
        b->nrm[covered] = n;
        b->view[covered] = normalize(sub(s->cam.eye, p));
        covered++;
    }
    if (!covered)
        return;
    for (size_t k = 0; k < covered; k++) {
        float *rgb = &b->rgb[3 * (size_t)b->sample[k]];
        rgb[0] = (float)(sh->ambient * sh->diffuse.x);
        rgb[1] = (float)(sh->ambient * sh->diffuse.y);
        rgb[2] = (float)(sh->ambient * sh->diffuse.z);
    }
    for (size_t li = 0; li < sh->light_count; li++) {
        const glint_light *light = &sh->lights[li];
        /* the cosine each sample's lobe takes, -1 where the light is behind */
        for (size_t k = 0; k < covered; k++) {
            glint_vec3 l = light->kind == GLINT_LIGHT_POINT ? normalize(sub(light->v, b->pos[k]))
                                                            : light->v;
            double nl = dot(b->nrm[k], l);
            double c = -1.0;
            if (nl > 0.0) {
                if (sh->geometry == GLINT_GEOMETRY_PHONG) {
                    glint_vec3 r = sub(scale(b->nrm[k], 2.0 * nl), l);
                    c = dot(r, b->view[k]);
                } else {
                    c = dot(b->nrm[k], normalize(add(l, b->view[k])));
                }
            }
            b->cos[k] = (float)c;
            b->lobe[k] = (float)(nl > 0.0 ? nl : 0.0); /* Lambert, for now */
        }
        /* The lobe, one batch per group (its own n). */
        for (size_t g = 0; g < sh->group_count; g++) {
            size_t m = 0;
            for (size_t k = 0; k < covered; k++) {
                const triangle *t = &s->tris[b->tri[b->sample[k]]];
                if (t->group == g || (sh->group_count == 1)) {
                    b->gather_idx[m] = (uint32_t)k;
                    b->gather_in[m] = b->cos[k];
                    m++;
                }
            }
            if (!m)
                continue;
            glint_lobe_batch(sh->model, b->gather_in, sh->group_n[g], b->gather_out, m);
            double lobe_scale = sh->group_scale[g];
            for (size_t q = 0; q < m; q++) {
                size_t k = b->gather_idx[q];
                size_t i = (size_t)b->sample[k];
                double spec = b->gather_out[q];
                double nl = b->lobe[k];
                double e = light->intensity;
                float *rgb = &b->rgb[3 * i];
                rgb[0] += (float)(e * light->color.x *
                                  (sh->diffuse.x * nl + sh->specular.x * lobe_scale * spec));
                rgb[1] += (float)(e * light->color.y *
                                  (sh->diffuse.y * nl + sh->specular.y * lobe_scale * spec));
                rgb[2] += (float)(e * light->color.z *
                                  (sh->diffuse.z * nl + sh->specular.z * lobe_scale * spec));
                if ((float)spec > b->spec[i])
                    b->spec[i] = (float)spec;
            }
        }
    }
}

/* Averages each pixel's samples into the frame. */
static void resolve_tile(const scene *s, const tile_buffers *b, int side, int px0, int py0, int pw,
                         int ph)
{
    int k = s->ssaa;
    glint_frame *f = s->out;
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
            f->specular[o] = (float)(sp * inv);
            f->coverage[o] = (uint8_t)((cov * 255 + k * k / 2) / (k * k));
        }
}

typedef struct work {
    const scene *s;
    const glint_render_desc *desc;
    atomic_size_t next, done;
    atomic_int failed;
} work;

static void run_tiles(work *w, int report)
{
    const scene *s = w->s;
    int side = TILE * s->ssaa;
    tile_buffers b;
    if (alloc_buffers(&b, (size_t)side * (size_t)side)) {
        atomic_store(&w->failed, 1);
        return;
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
        raster_tile(s, tx, ty, &b, side, sx0, sy0, sw, shh);
        /* samples outside the image stay empty */
        for (int y = 0; y < side; y++)
            for (int x = 0; x < side; x++)
                if (x >= sw || y >= shh)
                    b.tri[(size_t)y * (size_t)side + (size_t)x] = -1;
        shade_tile(s, &b, (size_t)side * (size_t)side);
        resolve_tile(s, &b, side, tx * TILE, ty * TILE, sw / s->ssaa, shh / s->ssaa);
        size_t done = atomic_fetch_add(&w->done, 1) + 1;
        if (report && w->desc->progress)
            w->desc->progress(done, total, w->desc->progress_ctx);
    }
    free_buffers(&b);
}

static void *worker(void *arg)
{
    run_tiles(arg, 0);
    return NULL;
}

/* ---- setup ---- */

/* The camera of a description (sizes already checked). */
static glint_result camera_setup(camera *c, const glint_render_desc *d, int width, int height,
                                 int k, glint_error *err)
{
    glint_vec3 centre;
    double radius;
    glint_mesh_bounds(d->mesh, &centre, &radius);
    double az = d->camera_set ? d->azimuth_deg : 30.0, el = d->camera_set ? d->elevation_deg : 20.0;
    double dist = d->camera_set ? d->distance : 3.0;
    double fov = d->fov_deg ? d->fov_deg : 40.0;
    if (!isfinite(az) || !isfinite(el) || !(dist > 0.0) || !isfinite(dist))
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "camera %g,%g,%g: the angles must be finite and the distance > 0", az,
                           el, dist);
    if (!(fov > 0.0 && fov < 180.0))
        return glint__fail(err, GLINT_ERR_DOMAIN, "field of view %g: it must be in (0, 180)", fov);
    if (fabs(el) >= 90.0)
        el = el > 0 ? 89.999 : -89.999;
    double a = az * PI / 180.0, e = el * PI / 180.0;
    c->eye = add(centre, scale(v3(cos(e) * sin(a), sin(e), cos(e) * cos(a)), dist * radius));
    c->forward = normalize(sub(centre, c->eye));
    c->right = normalize(cross(c->forward, v3(0, 1, 0)));
    c->up = cross(c->right, c->forward);
    c->width = width * k;
    c->height = height * k;
    c->focal = 0.5 * c->height / tan(0.5 * fov * PI / 180.0);
    c->near = fmax(1e-4 * radius, 0.5 * (dist - 1.0) * radius);
    return GLINT_OK;
}

/* The camera of a description given to a public function, one pixel a
 * sample. */
static glint_result public_camera(const glint_render_desc *d, camera *c, glint_error *err)
{
    if (!d || !d->mesh || !d->mesh->positions || !d->mesh->vertex_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no mesh");
    return camera_setup(c, d, d->width ? d->width : 800, d->height ? d->height : 600, 1, err);
}

glint_result glint_render_view_projection(const glint_render_desc *d, float out[16],
                                          glint_vec3 *eye, glint_error *err)
{
    camera c;
    glint_result r = public_camera(d, &c, err);
    if (r != GLINT_OK)
        return r;
    int height = c.height, width = c.width;
    glint_vec3 centre;
    double radius;
    glint_mesh_bounds(d->mesh, &centre, &radius);
    double dist = sqrt(dot(sub(c.eye, centre), sub(c.eye, centre)));
    double near = c.near, far = dist + 2.0 * radius;
    double f = 2.0 * c.focal / height, aspect = (double)width / height;
    /* view: rows right, up, -forward; then the perspective projection */
    const glint_vec3 rows[3] = {c.right, c.up, scale(c.forward, -1.0)};
    double view[4][4] = {{0}};
    for (int i = 0; i < 3; i++) {
        view[i][0] = rows[i].x;
        view[i][1] = rows[i].y;
        view[i][2] = rows[i].z;
        view[i][3] = -dot(rows[i], c.eye);
    }
    view[3][3] = 1.0;
    double proj[4][4] = {{f / aspect, 0, 0, 0},
                         {0, f, 0, 0},
                         {0, 0, (far + near) / (near - far), 2.0 * far * near / (near - far)},
                         {0, 0, -1, 0}};
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++) {
            double v = 0;
            for (int k = 0; k < 4; k++)
                v += proj[row][k] * view[k][col];
            out[col * 4 + row] = (float)v; /* column-major, as OpenGL takes it */
        }
    if (eye)
        *eye = c.eye;
    return GLINT_OK;
}

glint_result glint_render_project(const glint_render_desc *d, glint_vec3 p, double *x, double *y,
                                  glint_error *err)
{
    camera c;
    glint_result r = public_camera(d, &c, err);
    if (r != GLINT_OK)
        return r;
    vertex v = project(&c, p, v3(0, 0, 1));
    if (!(v.z > 0.0))
        return glint__fail(err, GLINT_ERR_DOMAIN, "the point is behind the camera");
    *x = v.sx;
    *y = v.sy;
    return GLINT_OK;
}


/* The lights, material and lobe of a description, resolved: defaults
 * filled in, directions made unit, one exponent and scale per group. */
static glint_result shading_setup(shading *sh, const camera *c, const glint_render_desc *d,
                                  double n, glint_error *err)
{
    sh->model = d->model;
    sh->geometry = d->geometry;
    sh->light_count = d->light_count;
    if (d->light_count > GLINT_RENDER_MAX_LIGHTS)
        return glint__fail(err, GLINT_ERR_DOMAIN, "%zu lights: at most %d", d->light_count,
                           GLINT_RENDER_MAX_LIGHTS);
    for (size_t i = 0; i < d->light_count; i++) {
        glint_light l = d->lights[i];
        if (l.color.x == 0 && l.color.y == 0 && l.color.z == 0)
            l.color = v3(1, 1, 1);
        if (l.intensity == 0)
            l.intensity = 1;
        if (l.kind == GLINT_LIGHT_DIRECTIONAL) {
            if (!(dot(l.v, l.v) > 0.0))
                return glint__fail(err, GLINT_ERR_DOMAIN, "light %zu: a direction of length 0",
                                   i + 1);
            l.v = normalize(l.v);
        }
        sh->lights[i] = l;
    }
    if (!sh->light_count) {
        glint_light l = {.kind = GLINT_LIGHT_DIRECTIONAL, .color = v3(1, 1, 1), .intensity = 1};
        l.v = normalize(add(add(scale(c->right, -0.45), scale(c->up, 0.6)),
                            scale(c->forward, -0.65)));
        sh->lights[0] = l;
        sh->light_count = 1;
    }
    if (d->material_set) {
        sh->diffuse = d->diffuse;
        sh->specular = d->specular;
        sh->ambient = d->ambient;
    } else {
        sh->diffuse = v3(0.5, 0.12, 0.08);
        sh->specular = v3(1, 1, 1);
        sh->ambient = 0.04;
    }
    const glint_mesh *mesh = d->mesh;
    glint_result r;
    sh->group_count = mesh->group_count ? mesh->group_count : 1;
    for (size_t g = 0; g < sh->group_count; g++) {
        double gn = mesh->group_count && mesh->group[g].n > 0 ? mesh->group[g].n : n;
        sh->group_n[g] = (float)gn;
        sh->group_scale[g] = 1.0;
        if (d->normalize) {
            glint_metrics m;
            if ((r = glint_metrics_compute(d->model, gn, &m, err)) != GLINT_OK)
                return r;
            sh->group_scale[g] = 1.0 / m.energy_ratio;
        }
    }

    return GLINT_OK;
}

glint_result glint_render_lighting_of(const glint_render_desc *d, glint_render_lighting *out,
                                      glint_error *err)
{
    camera c;
    glint_result r = public_camera(d, &c, err);
    if (r != GLINT_OK)
        return r;
    shading sh;
    memset(&sh, 0, sizeof sh);
    if ((r = shading_setup(&sh, &c, d, d->n ? d->n : 50.0, err)) != GLINT_OK)
        return r;
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < sh.light_count; i++)
        out->lights[i] = sh.lights[i];
    out->light_count = sh.light_count;
    out->diffuse = sh.diffuse;
    out->specular = sh.specular;
    out->ambient = sh.ambient;
    out->geometry = sh.geometry;
    out->group_count = sh.group_count;
    for (size_t g = 0; g < sh.group_count; g++) {
        out->n[g] = sh.group_n[g];
        out->lobe_scale[g] = sh.group_scale[g];
    }
    return GLINT_OK;
}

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
    if (!glint_model_get(d->model))
        return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "unknown model id %d", (int)d->model);
    double n = d->n ? d->n : 50.0;
    glint_result r = glint_lobe_check_exponent_f32(n, err);
    if (r != GLINT_OK)
        return r;

    camera *c = &s->cam;
    if ((r = camera_setup(c, d, width, height, k, err)) != GLINT_OK)
        return r;
    s->ssaa = k;
    s->tiles_x = (width + TILE - 1) / TILE;
    s->tiles_y = (height + TILE - 1) / TILE;
    if ((r = shading_setup(&s->sh, c, d, n, err)) != GLINT_OK)
        return r;

    /* vertices and triangles */
    for (size_t i = 0; i < mesh->vertex_count; i++)
        if (push_vertex(s, project(c, mesh->positions[i], mesh->normals[i])))
            return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    for (size_t t = 0; t < mesh->triangle_count; t++) {
        const uint32_t *idx = &mesh->indices[3 * t];
        if (idx[0] >= mesh->vertex_count || idx[1] >= mesh->vertex_count ||
            idx[2] >= mesh->vertex_count)
            return glint__fail(err, GLINT_ERR_INVALID, "triangle %zu: a vertex index out of range",
                               t);
        uint8_t g = mesh->groups ? mesh->groups[t] : 0;
        if (g >= s->sh.group_count)
            g = 0;
        if (clip_triangle(s, idx, g))
            return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    }
    if (bin(s))
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    return GLINT_OK;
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

glint_result glint_render(const glint_render_desc *desc, glint_frame *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (!desc)
        return glint__fail(err, GLINT_ERR_INVALID, "no render description");
    scene s;
    memset(&s, 0, sizeof s);
    glint_result r = setup(&s, desc, err);
    if (r == GLINT_OK) {
        out->width = desc->width ? desc->width : 800;
        out->height = desc->height ? desc->height : 600;
        size_t pixels = (size_t)out->width * (size_t)out->height;
        out->rgb = malloc(3 * pixels * sizeof *out->rgb);
        out->specular = malloc(pixels * sizeof *out->specular);
        out->coverage = malloc(pixels);
        if (!out->rgb || !out->specular || !out->coverage)
            r = glint__fail(err, GLINT_ERR_INVALID, "out of memory for a %dx%d image", out->width,
                            out->height);
    }
    if (r == GLINT_OK) {
        s.out = out;
        work w;
        w.s = &s;
        w.desc = desc;
        atomic_init(&w.next, 0);
        atomic_init(&w.done, 0);
        atomic_init(&w.failed, 0);
        unsigned threads = desc->threads;
        if (!threads) {
            long online = sysconf(_SC_NPROCESSORS_ONLN);
            threads = online > 0 ? (unsigned)online : 1u;
        }
        threads = threads > MAX_THREADS ? MAX_THREADS : threads;
        pthread_t tid[MAX_THREADS];
        unsigned started = 0;
        for (unsigned t = 1; t < threads; t++) {
            if (pthread_create(&tid[started], NULL, worker, &w) != 0)
                break;
            started++;
        }
        run_tiles(&w, 1);
        for (unsigned t = 0; t < started; t++)
            pthread_join(tid[t], NULL);
        if (atomic_load(&w.failed))
            r = glint__fail(err, GLINT_ERR_INVALID, "out of memory for the tile buffers");
        else if (desc->progress) {
            size_t total = (size_t)s.tiles_x * (size_t)s.tiles_y;
            desc->progress(total, total, desc->progress_ctx);
        }
    }
    free(s.verts);
    free(s.tris);
    free(s.tile_tris);
    free(s.tile_start);
    if (r != GLINT_OK)
        glint_frame_free(out);
    return r;
}
