/* The scene as the tiles see it: each vertex projected and snapped to
 * the sample grid, each triangle culled, oriented and given the tiles its
 * samples can fall in, and those that cross the near plane or the guard
 * band clipped into pieces. Called by every thread, chunk by chunk
 * (raster.c); the clipping by one thread, in mesh order. */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster_internal.h"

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
int glint__clip_triangle(scene *s, const uint32_t idx[3], uint8_t group, int cull)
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

uint32_t glint__project_vertices(scene *s, size_t v0, size_t v1)
{
    const glint_mesh *mesh = s->mesh;
    uint32_t near_out = 0;
    for (size_t i = v0; i < v1; i++) {
        s->pv[i] = project(&s->cam, mesh->positions[i]);
        s->fv[i] = shading_vertex(&s->cam, mesh->positions[i], mesh->normals[i]);
        near_out |= s->pv[i].out & 1u;
    }
    return near_out;
}

void glint__setup_triangles(scene *s, size_t t0, size_t t1, size_t *count, int cull,
                            chunk_setup *out)
{
    const glint_mesh *mesh = s->mesh;
    size_t tiles = (size_t)s->tiles_x * (size_t)s->tiles_y;
    memset(count, 0, tiles * sizeof *count);
    uint32_t *clip = &s->clip_list[t0];
    size_t clips = 0, live = 0;
    out->bad_triangle = SIZE_MAX;
    for (size_t i = t0; i < t1; i++) {
        const uint32_t *idx = &mesh->indices[3 * i];
        triangle *t = &s->tris[t0 + live];
        if (idx[0] >= mesh->vertex_count || idx[1] >= mesh->vertex_count ||
            idx[2] >= mesh->vertex_count) {
            out->bad_triangle = i;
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
    out->clip_count = clips;
    out->live_count = live;
}
