/* Meshes from files (assimp's C API), smooth normals, bounds, free. */
#define _POSIX_C_SOURCE 200809L /* fstat */

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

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

/* ---- import ------------------------------------------------------------------- */

/* STL stores one normal per facet, not per vertex: its triangles are
 * shaded smooth like those of a file without normals. assimp chooses the
 * reader by the extension too. */
static int is_stl(const char *path)
{
    size_t len = strlen(path);
    if (len < 4 || path[len - 4] != '.')
        return 0;
    return tolower((unsigned char)path[len - 3]) == 's' && tolower((unsigned char)path[len - 2]) == 't' &&
           tolower((unsigned char)path[len - 1]) == 'l';
}

static int contains(const char *text, size_t len, const char *word)
{
    size_t w = strlen(word);
    for (size_t i = 0; i + w <= len; i++)
        if (memcmp(text + i, word, w) == 0)
            return 1;
    return 0;
}

/* A text STL cut short, which assimp would read in part or, cut inside a
 * facet, refuse while leaking what it had read. Binary STL, which may also
 * begin with "solid", is told apart by its size: 84 bytes and 50 a facet. */
static glint_result check_stl_complete(FILE *f, long long size, const char *path, glint_error *err)
{
    unsigned char head[84];
    size_t got = fread(head, 1, sizeof head, f);
    if (got == sizeof head) {
        unsigned long long facets = head[80] | (unsigned long long)head[81] << 8 |
                                    (unsigned long long)head[82] << 16 | (unsigned long long)head[83] << 24;
        if ((unsigned long long)size == 84 + 50 * facets)
            return GLINT_OK;
    }
    size_t start = 0;
    while (start < got && isspace(head[start]))
        start++;
    if (got - start < 5 || memcmp(head + start, "solid", 5) != 0)
        return GLINT_OK; /* neither: assimp's to judge */
    char tail[4096];
    long long from = size > (long long)sizeof tail ? size - (long long)sizeof tail : 0;
    size_t len = 0;
    if (fseek(f, (long)from, SEEK_SET) == 0)
        len = fread(tail, 1, sizeof tail, f);
    if (!contains(tail, len, "endsolid"))
        return glint__fail(err, GLINT_ERR_INVALID,
                           "mesh file '%s' is an STL cut short (not 84 bytes and 50 a facet as binary STL,"
                           " no 'endsolid' as text)",
                           path);
    return GLINT_OK;
}

/* Checks that path names a readable, non-empty regular file before assimp
 * sees it, so that the messages say what is wrong in plain words. */
static glint_result check_file(const char *path, glint_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return glint__fail(err, GLINT_ERR_IO, "cannot open mesh file '%s': %s", path, strerror(errno));
    struct stat st;
    glint_result r = GLINT_OK;
    if (fstat(fileno(f), &st) != 0)
        r = glint__fail(err, GLINT_ERR_IO, "cannot read mesh file '%s': %s", path, strerror(errno));
    else if (S_ISDIR(st.st_mode))
        r = glint__fail(err, GLINT_ERR_IO, "cannot read mesh file '%s': %s", path, strerror(EISDIR));
    else {
        errno = 0;
        int c = getc(f);
        if (c == EOF && ferror(f))
            r = glint__fail(err, GLINT_ERR_IO, "cannot read mesh file '%s': %s", path,
                            strerror(errno ? errno : EIO));
        else if (c == EOF)
            r = glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is empty", path);
        else if (is_stl(path)) {
            rewind(f);
            r = check_stl_complete(f, (long long)st.st_size, path, err);
        }
    }
    fclose(f);
    return r;
}

static glint_result not_finite(const char *path, glint_vec3 q, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has a coordinate that is not finite (%g %g %g)", path,
                       q.x, q.y, q.z);
}

static int is_triangle_mesh(const struct aiMesh *m)
{
    return (m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) != 0 && m->mNumFaces > 0;
}

static glint_result out_of_memory(const char *path, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_IO, "cannot import '%s': out of memory", path);
}

/* Vertices with the same position and normal become one (the readers give
 * one per face corner, or one per corner and texture coordinate), in the
 * order of their first use. Done here rather than by assimp's
 * aiProcess_JoinIdenticalVertices, which folds a NaN vertex into another. */
static glint_result join_identical(glint_vec3 *positions, glint_vec3 *normals, unsigned char *needs_normal,
                                   size_t *vertex_count, uint32_t *indices, size_t triangle_count, const char *path,
                                   glint_error *err)
{
    size_t nv = *vertex_count, joined = 0;
    uint32_t *rep = malloc(nv * sizeof *rep);
    if (!rep || !glint__group_vertices(positions, normals, nv, 0.0, rep)) {
        free(rep);
        return out_of_memory(path, err);
    }
    /* rep[v] <= v: new numbers never pass old ones, so the move is in place */
    for (size_t v = 0; v < nv; v++) {
        if (rep[v] == v) {
            positions[joined] = positions[v];
            normals[joined] = normals[v];
            needs_normal[joined] = needs_normal[v];
            rep[v] = (uint32_t)joined++;
        } else {
            rep[v] = rep[rep[v]];
        }
    }
    for (size_t i = 0; i < 3 * triangle_count; i++)
        indices[i] = rep[indices[i]];
    free(rep);
    *vertex_count = joined;
    return GLINT_OK;
}

/* Smooth normals where the file has none, or a zero or non-finite one. */
static glint_result fill_normals(const glint_vec3 *positions, glint_vec3 *normals, const unsigned char *needs_normal,
                                 size_t nv, const uint32_t *indices, size_t nt, const char *path, glint_error *err)
{
    uint32_t *rep = malloc(nv * sizeof *rep);
    glint_vec3 *smooth = malloc(nv * sizeof *smooth);
    glint_result r = GLINT_OK;
    if (!rep || !smooth || !glint__group_vertices(positions, NULL, nv, 0.0, rep) ||
        !glint__smooth_normals(positions, nv, indices, nt, rep, smooth))
        r = out_of_memory(path, err);
    else
        for (size_t v = 0; v < nv; v++)
            if (needs_normal[v])
                normals[v] = smooth[v];
    free(rep);
    free(smooth);
    return r;
}

/* Every triangle mesh of the scene in one: vertices that a triangle uses,
 * in the order of first use; file normals where they are usable, else
 * smooth ones from the faces. */
static glint_result merge_meshes(const struct aiScene *scene, const char *path, glint_mesh *out, glint_error *err)
{
    size_t vertex_total = 0, triangle_total = 0, largest = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!is_triangle_mesh(mesh))
            continue;
        for (unsigned f = 0; f < mesh->mNumFaces; f++)
            triangle_total += mesh->mFaces[f].mNumIndices == 3;
        vertex_total += mesh->mNumVertices;
        if (mesh->mNumVertices > largest)
            largest = mesh->mNumVertices;
    }
    if (triangle_total == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has no triangles", path);
    if (vertex_total > UINT32_MAX || triangle_total > SIZE_MAX / 3 / sizeof(uint32_t))
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has too many vertices (%zu)", path, vertex_total);

    glint_vec3 *positions = malloc(vertex_total * sizeof *positions);
    glint_vec3 *normals = malloc(vertex_total * sizeof *normals);
    unsigned char *needs_normal = malloc(vertex_total);
    uint32_t *indices = malloc(3 * triangle_total * sizeof *indices);
    uint32_t *remap = malloc(largest * sizeof *remap);
    if (!positions || !normals || !needs_normal || !indices || !remap) {
        free(positions);
        free(normals);
        free(needs_normal);
        free(indices);
        free(remap);
        return out_of_memory(path, err);
    }

    size_t nv = 0, nt = 0, missing = 0;
    glint_result r = GLINT_OK;
    for (unsigned m = 0; m < scene->mNumMeshes && r == GLINT_OK; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!is_triangle_mesh(mesh))
            continue;
        for (unsigned v = 0; v < mesh->mNumVertices; v++)
            remap[v] = UINT32_MAX;
        for (unsigned f = 0; f < mesh->mNumFaces && r == GLINT_OK; f++) {
            const struct aiFace *face = &mesh->mFaces[f];
            if (face->mNumIndices != 3)
                continue;
            for (int k = 0; k < 3; k++) {
                unsigned v = face->mIndices[k];
                if (v >= mesh->mNumVertices) {
                    r = glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': a face refers to vertex %u of %u",
                                    path, v, mesh->mNumVertices);
                    break;
                }
                if (remap[v] == UINT32_MAX) {
                    const struct aiVector3D *p = &mesh->mVertices[v];
                    glint_vec3 q = glint__v3(p->x, p->y, p->z);
                    if (!glint__v3_finite(q)) {
                        r = not_finite(path, q, err);
                        break;
                    }
                    glint_vec3 n = glint__v3(0.0, 0.0, 0.0);
                    if (mesh->mNormals)
                        n = glint__v3(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
                    needs_normal[nv] = !glint__v3_normalize(&n);
                    if (needs_normal[nv])
                        n = glint__v3(0.0, 0.0, 0.0); /* a NaN would not sort */
                    missing += needs_normal[nv];
                    remap[v] = (uint32_t)nv;
                    positions[nv] = q;
                    normals[nv] = n;
                    nv++;
                }
                indices[3 * nt + (size_t)k] = remap[v];
            }
            nt++;
        }
    }
    free(remap);

    if (r == GLINT_OK)
        r = join_identical(positions, normals, needs_normal, &nv, indices, nt, path, err);
    if (r == GLINT_OK && missing > 0)
        r = fill_normals(positions, normals, needs_normal, nv, indices, nt, path, err);
    free(needs_normal);
    if (r != GLINT_OK) {
        free(positions);
        free(normals);
        free(indices);
        return r;
    }
    out->positions = positions;
    out->normals = normals;
    out->indices = indices;
    out->vertex_count = nv;
    out->triangle_count = nt;
    out->group_count = 1;
    return GLINT_OK;
}

glint_result glint_mesh_load(const char *path, glint_mesh *out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_mesh_load: out is NULL");
    memset(out, 0, sizeof *out);
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_mesh_load: no file name");
    glint_result r = check_file(path, err);
    if (r != GLINT_OK)
        return r;

    /* Smooth normals and joined vertices are made here rather than by
     * aiProcess_GenSmoothNormals (in assimp 5.2 it gives each shared vertex
     * the normal of its last face: PLY) and aiProcess_JoinIdenticalVertices
     * (see join_identical). Points and lines are split off by type and
     * skipped when merging, so that a file of lines only is reported as
     * having no triangles. */
    unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType;
    if (is_stl(path))
        flags |= aiProcess_DropNormals;
    const struct aiScene *scene = aiImportFile(path, flags);
    if (!scene)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': %s", path, aiGetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        r = glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': incomplete scene", path);
    else
        r = merge_meshes(scene, path, out, err);
    aiReleaseImport(scene);
    return r;
}

/* ---- bounds, free --------------------------------------------------------------- */

static double max_distance(const glint_mesh *mesh, glint_vec3 centre)
{
    double r = 0.0;
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        double d = glint__v3_length(glint__v3_sub(mesh->positions[i], centre));
        if (d > r)
            r = d;
    }
    return r;
}

static size_t farthest(const glint_mesh *mesh, glint_vec3 from)
{
    size_t best = 0;
    double best_d = -1.0;
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        glint_vec3 d = glint__v3_sub(mesh->positions[i], from);
        double d2 = glint__v3_dot(d, d);
        if (d2 > best_d) {
            best_d = d2;
            best = i;
        }
    }
    return best;
}

/* Ritter's sphere: from two far-apart vertices, grown to take in the
 * others. Only its centre is kept; the radius is measured from it. */
static glint_vec3 ritter_centre(const glint_mesh *mesh)
{
    glint_vec3 a = mesh->positions[farthest(mesh, mesh->positions[0])];
    glint_vec3 b = mesh->positions[farthest(mesh, a)];
    glint_vec3 c = glint__v3_scale(glint__v3_add(a, b), 0.5);
    double r = 0.5 * glint__v3_length(glint__v3_sub(b, a));
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        glint_vec3 d = glint__v3_sub(mesh->positions[i], c);
        double len = glint__v3_length(d);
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
        glint_vec3 lo = mesh->positions[0], hi = lo;
        for (size_t i = 1; i < mesh->vertex_count; i++) {
            glint_vec3 p = mesh->positions[i];
            lo = glint__v3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
            hi = glint__v3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
        }
        /* the better of two enclosing spheres: around the box's centre, and Ritter's */
        c = glint__v3_scale(glint__v3_add(lo, hi), 0.5);
        r = max_distance(mesh, c);
        glint_vec3 c2 = ritter_centre(mesh);
        double r2 = max_distance(mesh, c2);
        if (r2 < r) {
            c = c2;
            r = r2;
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
