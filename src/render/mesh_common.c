/* What every mesh needs whatever made it (a file, a built-in scene): the
 * grouping of vertices by position (joining corners, welding the teapot's
 * patches), smooth normals, the bounding sphere and glint_mesh_free. Apart
 * from mesh.c so that it builds without assimp (the built-in scenes in
 * WebAssembly). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "mesh_internal.h"
#include "render.h"

/* ---- grouping by position ----------------------------------------------------- */

typedef struct keyed_vertex {
    glint_vec3 p, n;
    uint32_t index;
} keyed_vertex;

static int compare_doubles(double a, double b)
{
    return a < b ? -1 : a > b;
}

/* By position, then normal, then index: a total order, so that the result
 * is the same on every libc. */
static int compare_vertices(const void *pa, const void *pb)
{
    const keyed_vertex *a = pa, *b = pb;
    int c = compare_doubles(a->p.x, b->p.x);
    c = c ? c : compare_doubles(a->p.y, b->p.y);
    c = c ? c : compare_doubles(a->p.z, b->p.z);
    c = c ? c : compare_doubles(a->n.x, b->n.x);
    c = c ? c : compare_doubles(a->n.y, b->n.y);
    c = c ? c : compare_doubles(a->n.z, b->n.z);
    return c ? c : compare_doubles(a->index, b->index);
}

static uint32_t find_root(uint32_t *parent, uint32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

/* The smaller root becomes the root, so that each group's root is its
 * smallest index. */
static void join(uint32_t *parent, uint32_t a, uint32_t b)
{
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a < b)
        parent[b] = a;
    else if (b < a)
        parent[a] = b;
}

static int near(glint_vec3 a, glint_vec3 b, double eps)
{
    return fabs(a.x - b.x) <= eps && fabs(a.y - b.y) <= eps && fabs(a.z - b.z) <= eps;
}

static int same_normal(glint_vec3 a, glint_vec3 b)
{
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

static int same_vertex(const keyed_vertex *a, const keyed_vertex *b)
{
    return a->p.x == b->p.x && a->p.y == b->p.y && a->p.z == b->p.z && same_normal(a->n, b->n);
}

int glint__group_vertices(const glint_vec3 *positions, const glint_vec3 *normals, size_t count, double eps,
                          uint32_t *rep)
{
    if (count == 0)
        return 1;
    keyed_vertex *order = malloc(count * sizeof *order);
    if (!order)
        return 0;
    for (size_t i = 0; i < count; i++) {
        order[i].p = positions[i];
        order[i].n = normals ? normals[i] : glint__v3(0.0, 0.0, 0.0);
        order[i].index = (uint32_t)i;
        rep[i] = (uint32_t)i;
    }
    qsort(order, count, sizeof *order, compare_vertices);
    /* Runs of exactly equal vertices are neighbours in the sorted order:
     * each joins its first, in one pass, and only the first of each run
     * goes on (order is compacted to them). So equal vertices cost
     * O(n log n) however many there are (a file of 40,000 faces over one
     * point took minutes when each was compared with every other). */
    size_t unique = 0;
    for (size_t i = 0; i < count; i++) {
        if (unique > 0 && same_vertex(&order[unique - 1], &order[i]))
            join(rep, order[unique - 1].index, order[i].index);
        else
            order[unique++] = order[i];
    }
    /* eps > 0: distinct vertices within eps in x are compared pairwise */
    if (eps > 0.0) {
        for (size_t i = 0; i < unique; i++) {
            for (size_t j = i + 1; j < unique; j++) {
                if (order[j].p.x - order[i].p.x > eps)
                    break;
                if (near(order[i].p, order[j].p, eps) && same_normal(order[i].n, order[j].n))
                    join(rep, order[i].index, order[j].index);
            }
        }
    }
    for (size_t i = 0; i < count; i++)
        rep[i] = find_root(rep, (uint32_t)i);
    free(order);
    return 1;
}

int glint__smooth_normals(const glint_vec3 *positions, size_t vertex_count, const uint32_t *indices,
                          size_t triangle_count, const uint32_t *rep, glint_vec3 *normals)
{
    glint_vec3 *sum = calloc(vertex_count ? vertex_count : 1, sizeof *sum);
    size_t *first_face = malloc((vertex_count ? vertex_count : 1) * sizeof *first_face);
    if (!sum || !first_face) {
        free(sum);
        free(first_face);
        return 0;
    }
    for (size_t v = 0; v < vertex_count; v++)
        first_face[v] = SIZE_MAX;
    for (size_t t = 0; t < triangle_count; t++) {
        glint_vec3 fn = glint__face_normal(positions, indices, t);
        int has_area = glint__v3_length(fn) > 0.0;
        for (int k = 0; k < 3; k++) {
            uint32_t r = rep[indices[3 * t + (size_t)k]];
            sum[r] = glint__v3_add(sum[r], fn);
            if (has_area && first_face[r] == SIZE_MAX)
                first_face[r] = t;
        }
    }
    for (size_t v = 0; v < vertex_count; v++) {
        uint32_t r = rep[v];
        glint_vec3 n = sum[r];
        if (!glint__v3_normalize(&n)) {
            /* the faces around cancel (a sheet folded on itself) or have no area */
            n = first_face[r] == SIZE_MAX ? glint__v3(0.0, 1.0, 0.0)
                                          : glint__face_normal(positions, indices, first_face[r]);
            if (!glint__v3_normalize(&n))
                n = glint__v3(0.0, 1.0, 0.0);
        }
        normals[v] = n;
    }
    free(sum);
    free(first_face);
    return 1;
}

/* ---- bounds, free --------------------------------------------------------------- */

/* The renderer takes the bounds every frame: four passes over the
 * vertices, which compare squared distances and take a root only where it
 * can decide. */
static double max_distance(const glint_mesh *mesh, glint_vec3 centre)
{
    /* sqrt is monotonic and correctly rounded: the root of the largest
     * square is the largest root */
    double r2 = 0.0;
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        glint_vec3 d = glint__v3_sub(mesh->positions[i], centre);
        double d2 = glint__v3_dot(d, d);
        if (d2 > r2)
            r2 = d2;
    }
    return sqrt(r2);
}

/* fmin and fmax (a NaN operand is ignored), inline */
static inline double min_of(double a, double b)
{
    return b < a || a != a ? b : a;
}
static inline double max_of(double a, double b)
{
    return b > a || a != a ? b : a;
}

/* Ritter's sphere, grown from two far-apart vertices a and b to take in
 * the others. Only its centre is kept; the radius is measured from it. */
static glint_vec3 ritter_centre(const glint_mesh *mesh, glint_vec3 a, glint_vec3 b)
{
    glint_vec3 c = glint__v3_scale(glint__v3_add(a, b), 0.5);
    double r = 0.5 * glint__v3_length(glint__v3_sub(b, a));
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        glint_vec3 d = glint__v3_sub(mesh->positions[i], c);
        double d2 = glint__v3_dot(d, d);
        /* well inside (a margin far above the rounding of d2 and r * r):
         * its root could not exceed r */
        if (d2 < r * r * (1.0 - 1e-12))
            continue;
        double len = sqrt(d2);
        if (len > r) {
            double grown = 0.5 * (r + len);
            c = glint__v3_add(c, glint__v3_scale(d, (grown - r) / len));
            r = grown;
        }
    }
    return c;
}

void glint_mesh_bounds(const glint_mesh *mesh, glint_vec3 *centre, double *radius)
{
    glint_vec3 c = glint__v3(0.0, 0.0, 0.0);
    double r = 0.0;
    if (mesh && mesh->positions && mesh->vertex_count > 0) {
        /* the box, and Ritter's first vertex (the farthest from the first
         * one), in one pass */
        const glint_vec3 *pos = mesh->positions;
        glint_vec3 lo = pos[0], hi = lo;
        size_t far_a = 0;
        double far_d2 = -1.0;
        for (size_t i = 0; i < mesh->vertex_count; i++) {
            glint_vec3 p = pos[i];
            lo = glint__v3(min_of(lo.x, p.x), min_of(lo.y, p.y), min_of(lo.z, p.z));
            hi = glint__v3(max_of(hi.x, p.x), max_of(hi.y, p.y), max_of(hi.z, p.z));
            glint_vec3 d = glint__v3_sub(p, pos[0]);
            double d2 = glint__v3_dot(d, d);
            if (d2 > far_d2) {
                far_d2 = d2;
                far_a = i;
            }
        }
        /* the box sphere's radius, and Ritter's second vertex (the farthest
         * from the first), in one pass */
        glint_vec3 a = pos[far_a];
        c = glint__v3_scale(glint__v3_add(lo, hi), 0.5);
        double r2 = 0.0;
        size_t far_b = 0;
        far_d2 = -1.0;
        for (size_t i = 0; i < mesh->vertex_count; i++) {
            glint_vec3 d = glint__v3_sub(pos[i], c);
            double d2 = glint__v3_dot(d, d);
            if (d2 > r2)
                r2 = d2;
            glint_vec3 e = glint__v3_sub(pos[i], a);
            double e2 = glint__v3_dot(e, e);
            if (e2 > far_d2) {
                far_d2 = e2;
                far_b = i;
            }
        }
        /* sqrt is monotonic and correctly rounded: the root of the largest
         * square is the largest root */
        r = sqrt(r2);
        /* the better of the two enclosing spheres */
        glint_vec3 c2 = ritter_centre(mesh, a, pos[far_b]);
        double rr = max_distance(mesh, c2);
        if (rr < r) {
            c = c2;
            r = rr;
        }
        /* a margin for the caller's own rounding of the same distances */
        r *= 1.0 + 8.0 * DBL_EPSILON;
    }
    if (!(r > 0.0) || !isfinite(r)) /* a point, or no vertex: some size for the camera */
        r = fmax(1.0, glint__v3_length(c) * 1e-6);
    if (centre)
        *centre = c;
    if (radius)
        *radius = r;
}

void glint_mesh_free(glint_mesh *mesh)
{
    if (!mesh)
        return;
    free(mesh->positions);
    free(mesh->normals);
    free(mesh->indices);
    free(mesh->groups);
    memset(mesh, 0, sizeof *mesh);
}

glint_result glint_mesh_pack(const glint_mesh *m, glint_mesh_packed *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    out->vertices = malloc((6 * m->vertex_count + 1) * sizeof *out->vertices);
    out->indices = malloc((3 * m->triangle_count + 1) * sizeof *out->indices);
    if (!out->vertices || !out->indices) {
        glint_mesh_packed_free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for %zu triangles",
                           m->triangle_count);
    }
    for (size_t i = 0; i < m->vertex_count; i++) {
        float *v = out->vertices + 6 * i;
        v[0] = (float)m->positions[i].x;
        v[1] = (float)m->positions[i].y;
        v[2] = (float)m->positions[i].z;
        v[3] = (float)m->normals[i].x;
        v[4] = (float)m->normals[i].y;
        v[5] = (float)m->normals[i].z;
    }
    out->group_count = m->group_count ? m->group_count : 1;
    size_t k = 0;
    for (size_t g = 0; g < out->group_count; g++) {
        out->first[g] = k;
        for (size_t t = 0; t < m->triangle_count; t++) {
            size_t tg = m->groups ? m->groups[t] : 0;
            if (tg != g && !(g == 0 && tg >= out->group_count))
                continue;
            memcpy(out->indices + k, m->indices + 3 * t, 3 * sizeof *out->indices);
            k += 3;
        }
    }
    out->first[out->group_count] = k;
    return GLINT_OK;
}

void glint_mesh_packed_free(glint_mesh_packed *p)
{
    free(p->vertices);
    free(p->indices);
    memset(p, 0, sizeof *p);
}
