/* Meshes: the import of files the test writes (the same tetrahedron as OBJ,
 * PLY and STL, file normals kept or computed, every kind of bad input,
 * hostile files and the import's limits), the built-in scenes against their formulas and their topology, and bounds. */
#define _XOPEN_SOURCE 700 /* mkfifo, symlink, clock_gettime */

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "mesh_internal.h"
#include "render.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))
#define PI_D 3.14159265358979323846

/* ---- small helpers ------------------------------------------------------------- */

static void check_near(const char *what, double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.17g, want %.17g (diff %.3g, tol %.3g)\n", what, got, want, fabs(got - want), tol);
        fail();
    }
}

static glint_vec3 vsub(glint_vec3 a, glint_vec3 b)
{
    glint_vec3 r = {a.x - b.x, a.y - b.y, a.z - b.z};
    return r;
}

static glint_vec3 vadd(glint_vec3 a, glint_vec3 b)
{
    glint_vec3 r = {a.x + b.x, a.y + b.y, a.z + b.z};
    return r;
}

static double vdot(glint_vec3 a, glint_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

static glint_vec3 vcross(glint_vec3 a, glint_vec3 b)
{
    glint_vec3 r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return r;
}

static double vlen(glint_vec3 a) { return sqrt(vdot(a, a)); }

static glint_vec3 vunit(glint_vec3 a)
{
    double l = vlen(a);
    glint_vec3 r = {a.x / l, a.y / l, a.z / l};
    return r;
}

static glint_vec3 corner(const glint_mesh *m, size_t t, int k) { return m->positions[m->indices[3 * t + (size_t)k]]; }

static glint_vec3 triangle_normal(const glint_mesh *m, size_t t)
{
    glint_vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
    return vcross(vsub(b, a), vsub(c, a));
}

static void check_indices_in_range(const glint_mesh *m)
{
    for (size_t i = 0; i < 3 * m->triangle_count; i++)
        if (m->indices[i] >= m->vertex_count) {
            print_error("index %u of corner %zu is past the %zu vertices\n", m->indices[i], i, m->vertex_count);
            fail();
        }
}

static void check_unit_normals(const glint_mesh *m, double tol)
{
    for (size_t v = 0; v < m->vertex_count; v++) {
        if (!isfinite(m->positions[v].x) || !isfinite(m->positions[v].y) || !isfinite(m->positions[v].z)) {
            print_error("vertex %zu is not finite\n", v);
            fail();
        }
        check_near("normal length", vlen(m->normals[v]), 1.0, tol);
    }
}

/* Every triangle wound counter-clockwise seen from the side its vertex
 * normals point to, and none without area. */
static void check_winding_follows_normals(const glint_mesh *m)
{
    for (size_t t = 0; t < m->triangle_count; t++) {
        glint_vec3 g = triangle_normal(m, t);
        glint_vec3 n = vadd(vadd(m->normals[m->indices[3 * t]], m->normals[m->indices[3 * t + 1]]),
                            m->normals[m->indices[3 * t + 2]]);
        if (!(vlen(g) > 0.0) || !(vdot(g, n) > 0.0)) {
            print_error("triangle %zu: area vector (%g %g %g), normals' sum (%g %g %g)\n", t, g.x, g.y, g.z, n.x, n.y,
                        n.z);
            fail();
        }
    }
}

static int compare_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Closed and consistently oriented: every directed edge once, and its
 * reverse once. Returns the Euler characteristic V - E + F. */
static long closed_surface_euler(const glint_mesh *m)
{
    size_t e = 3 * m->triangle_count;
    uint64_t *edges = malloc(e * sizeof *edges);
    assert_non_null(edges);
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = m->indices[3 * t + (size_t)k], b = m->indices[3 * t + (size_t)(k + 1) % 3];
            edges[3 * t + (size_t)k] = a << 32 | b;
        }
    qsort(edges, e, sizeof *edges, compare_u64);
    const char *problem = NULL;
    uint64_t bad = 0;
    for (size_t i = 0; i < e && !problem; i++) {
        uint64_t reverse = (edges[i] & 0xffffffffu) << 32 | edges[i] >> 32;
        if (i + 1 < e && edges[i] == edges[i + 1])
            problem = "is used twice in one direction";
        else if (!bsearch(&reverse, edges, e, sizeof *edges, compare_u64))
            problem = "has no opposite: a hole or a flipped triangle";
        bad = edges[i];
    }
    free(edges);
    if (problem) {
        print_error("edge %llu -> %llu %s\n", (unsigned long long)(bad >> 32), (unsigned long long)(bad & 0xffffffffu),
                    problem);
        fail();
    }
    return (long)m->vertex_count - (long)(e / 2) + (long)m->triangle_count;
}

static void check_bounds_contain(const glint_mesh *m)
{
    glint_vec3 c;
    double r = -1.0;
    glint_mesh_bounds(m, &c, &r);
    assert_true(r > 0.0);
    for (size_t v = 0; v < m->vertex_count; v++) {
        double d = vlen(vsub(m->positions[v], c));
        if (!(d <= r)) {
            print_error("vertex %zu at distance %.17g from the centre, radius %.17g\n", v, d, r);
            fail();
        }
    }
}

static glint_mesh build(const char *name)
{
    glint_mesh m;
    glint_error err = {0};
    glint_result r = glint_scene_build(name, &m, &err);
    if (r != GLINT_OK) {
        print_error("glint_scene_build(%s): %s\n", name, err.message);
        fail();
    }
    return m;
}

/* ---- a scratch folder of files ------------------------------------------------------ */

typedef struct scratch {
    char dir[256];
    char paths[48][320];
    size_t count;
} scratch;

static int scratch_setup(void **state)
{
    scratch *s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    const char *tmp = getenv("TMPDIR");
    snprintf(s->dir, sizeof s->dir, "%s/glint-mesh-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(s->dir)) {
        free(s);
        return -1;
    }
    *state = s;
    return 0;
}

static int scratch_teardown(void **state)
{
    scratch *s = *state;
    for (size_t i = s->count; i-- > 0;) { /* a folder's files before the folder */
        struct stat st;
        if (lstat(s->paths[i], &st) == 0 && S_ISDIR(st.st_mode))
            rmdir(s->paths[i]);
        else
            unlink(s->paths[i]);
    }
    rmdir(s->dir);
    free(s);
    return 0;
}

static const char *scratch_path(scratch *s, const char *name)
{
    assert_true(s->count < COUNT(s->paths));
    char path[sizeof s->paths[0]];
    snprintf(path, sizeof path, "%s/%s", s->dir, name);
    char *p = s->paths[s->count++];
    memcpy(p, path, sizeof path);
    return p;
}

static const char *write_bytes(scratch *s, const char *name, const void *data, size_t size)
{
    const char *path = scratch_path(s, name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, size, f), size);
    assert_int_equal(fclose(f), 0);
    return path;
}

static const char *write_text(scratch *s, const char *name, const char *text)
{
    return write_bytes(s, name, text, strlen(text));
}

/* ---- the tetrahedron ------------------------------------------------------------------ */

/* Not regular, so that smooth normals differ from the directions out of the
 * centroid and from the file's own normals below. */
static const glint_vec3 tet_positions[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
/* counter-clockwise seen from outside */
static const unsigned tet_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

static glint_vec3 tet_centroid(void)
{
    glint_vec3 c = {0.25, 0.25, 0.25};
    return c;
}

static glint_vec3 tet_face_normal(size_t f)
{
    glint_vec3 a = tet_positions[tet_faces[f][0]], b = tet_positions[tet_faces[f][1]],
               c = tet_positions[tet_faces[f][2]];
    return vcross(vsub(b, a), vsub(c, a));
}

/* The area-weighted mean of the faces around vertex v. */
static glint_vec3 tet_smooth_normal(size_t v)
{
    glint_vec3 sum = {0, 0, 0};
    for (size_t f = 0; f < 4; f++)
        for (int k = 0; k < 3; k++)
            if (tet_faces[f][k] == v)
                sum = vadd(sum, tet_face_normal(f));
    return vunit(sum);
}

static const char *write_tet_obj(scratch *s)
{
    char text[512];
    int len = 0;
    for (size_t v = 0; v < 4; v++)
        len += snprintf(text + len, sizeof text - (size_t)len, "v %g %g %g\n", tet_positions[v].x, tet_positions[v].y,
                        tet_positions[v].z);
    for (size_t f = 0; f < 4; f++)
        len += snprintf(text + len, sizeof text - (size_t)len, "f %u %u %u\n", tet_faces[f][0] + 1,
                        tet_faces[f][1] + 1, tet_faces[f][2] + 1);
    return write_text(s, "tet.obj", text);
}

static const char *write_tet_ply(scratch *s)
{
    char text[1024];
    int len = snprintf(text, sizeof text,
                       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n");
    for (size_t v = 0; v < 4; v++)
        len += snprintf(text + len, sizeof text - (size_t)len, "%g %g %g\n", tet_positions[v].x, tet_positions[v].y,
                        tet_positions[v].z);
    for (size_t f = 0; f < 4; f++)
        len += snprintf(text + len, sizeof text - (size_t)len, "3 %u %u %u\n", tet_faces[f][0], tet_faces[f][1],
                        tet_faces[f][2]);
    return write_text(s, "tet.ply", text);
}

/* With the facet normals STL carries, which must not make the shading flat. */
static const char *write_tet_stl(scratch *s)
{
    char text[2048];
    int len = snprintf(text, sizeof text, "solid tet\n");
    for (size_t f = 0; f < 4; f++) {
        glint_vec3 n = vunit(tet_face_normal(f));
        len += snprintf(text + len, sizeof text - (size_t)len, "facet normal %.9g %.9g %.9g\n outer loop\n", n.x, n.y,
                        n.z);
        for (int k = 0; k < 3; k++) {
            glint_vec3 p = tet_positions[tet_faces[f][k]];
            len += snprintf(text + len, sizeof text - (size_t)len, "  vertex %g %g %g\n", p.x, p.y, p.z);
        }
        len += snprintf(text + len, sizeof text - (size_t)len, " endloop\nendfacet\n");
    }
    snprintf(text + len, sizeof text - (size_t)len, "endsolid tet\n");
    return write_text(s, "tet.stl", text);
}

static void put_u32(unsigned char *at, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        at[i] = (unsigned char)(v >> (8 * i));
}

static void put_f32(unsigned char *at, double v)
{
    float f = (float)v;
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    put_u32(at, bits);
}

/* Binary STL, little-endian, its 80-byte header beginning with "solid" as
 * some exporters write it. keep: how many bytes of it to write. */
static const char *write_tet_binary_stl(scratch *s, const char *name, size_t keep)
{
    unsigned char bytes[84 + 4 * 50] = {0};
    memcpy(bytes, "solid but binary", 16);
    put_u32(bytes + 80, 4);
    for (size_t f = 0; f < 4; f++) {
        unsigned char *facet = bytes + 84 + 50 * f;
        glint_vec3 n = vunit(tet_face_normal(f));
        put_f32(facet, n.x), put_f32(facet + 4, n.y), put_f32(facet + 8, n.z);
        for (int k = 0; k < 3; k++) {
            glint_vec3 p = tet_positions[tet_faces[f][k]];
            unsigned char *at = facet + 12 + 12 * k;
            put_f32(at, p.x), put_f32(at + 4, p.y), put_f32(at + 8, p.z);
        }
    }
    return write_bytes(s, name, bytes, keep < sizeof bytes ? keep : sizeof bytes);
}

/* Which tetrahedron vertex p is; fails when it is none. */
static size_t tet_vertex_at(glint_vec3 p)
{
    for (size_t v = 0; v < 4; v++)
        if (vlen(vsub(p, tet_positions[v])) <= 1e-6)
            return v;
    print_error("position (%g %g %g) is not a vertex of the tetrahedron\n", p.x, p.y, p.z);
    fail();
    return 0;
}

static void check_tetrahedron(const char *path)
{
    glint_mesh m;
    glint_error err = {0};
    glint_result r = glint_mesh_load(path, &m, &err);
    if (r != GLINT_OK) {
        print_error("%s: %s\n", path, err.message);
        fail();
    }
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.triangle_count, 4);
    assert_true(m.group_count <= 1);
    assert_null(m.groups);
    check_indices_in_range(&m);
    check_unit_normals(&m, 1e-12);

    /* the same four positions, each once */
    int seen[4] = {0};
    for (size_t v = 0; v < 4; v++)
        seen[tet_vertex_at(m.positions[v])]++;
    for (size_t v = 0; v < 4; v++)
        assert_int_equal(seen[v], 1);

    glint_vec3 centre = tet_centroid();
    for (size_t t = 0; t < 4; t++) {
        glint_vec3 mid = vadd(vadd(corner(&m, t, 0), corner(&m, t, 1)), corner(&m, t, 2));
        mid.x /= 3, mid.y /= 3, mid.z /= 3;
        assert_true(vdot(triangle_normal(&m, t), vsub(mid, centre)) > 0.0); /* wound outward */
    }
    for (size_t v = 0; v < 4; v++) {
        size_t which = tet_vertex_at(m.positions[v]);
        assert_true(vdot(m.normals[v], vsub(m.positions[v], centre)) > 0.0);
        glint_vec3 want = tet_smooth_normal(which);
        check_near("normal x", m.normals[v].x, want.x, 1e-6);
        check_near("normal y", m.normals[v].y, want.y, 1e-6);
        check_near("normal z", m.normals[v].z, want.z, 1e-6);
    }
    glint_mesh_free(&m);
}

static void test_import_tetrahedron_obj(void **state)
{
    check_tetrahedron(write_tet_obj(*state));
}

static void test_import_tetrahedron_ply(void **state)
{
    check_tetrahedron(write_tet_ply(*state));
}

static void test_import_tetrahedron_stl_shaded_smooth(void **state)
{
    check_tetrahedron(write_tet_stl(*state));
}

static void test_import_tetrahedron_binary_stl(void **state)
{
    check_tetrahedron(write_tet_binary_stl(*state, "binary.stl", SIZE_MAX));
}

/* The OBJ's vn, normalised, not replaced by computed ones; a zero vn is
 * repaired from the faces around. */
static void test_import_keeps_file_normals(void **state)
{
    const char *path = write_text(*state, "normals.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                  "vn -1 -2 -2\nvn 3 0 4\nvn 0 0 0\nvn 4 0 3\n"
                                  "f 1//1 3//3 2//2\nf 1//1 2//2 4//4\nf 1//1 4//4 3//3\nf 2//2 3//3 4//4\n");
    const glint_vec3 file_normal[4] = {{-1.0 / 3, -2.0 / 3, -2.0 / 3}, {0.6, 0, 0.8}, {0, 0, 0}, {0.8, 0, 0.6}};
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint_mesh_load(path, &m, &err), GLINT_OK);
    assert_int_equal(m.vertex_count, 4);
    check_unit_normals(&m, 1e-12);
    for (size_t v = 0; v < 4; v++) {
        size_t which = tet_vertex_at(m.positions[v]);
        glint_vec3 want = which == 2 ? tet_smooth_normal(2) : file_normal[which];
        check_near("normal x", m.normals[v].x, want.x, 1e-6);
        check_near("normal y", m.normals[v].y, want.y, 1e-6);
        check_near("normal z", m.normals[v].z, want.z, 1e-6);
    }
    glint_mesh_free(&m);
}

/* Texture coordinates split every corner into its own vertex in the
 * reader; they are not kept, so the corners are one vertex again, with a
 * smooth normal, not one flat normal per face. */
static void test_import_joins_corners_split_by_texture_coordinates(void **state)
{
    const char *path = write_text(*state, "split.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                  "vt 0 0\nvt 0.1 0\nvt 0.2 0\nvt 0.3 0\nvt 0.4 0\nvt 0.5 0\n"
                                  "vt 0.6 0\nvt 0.7 0\nvt 0.8 0\nvt 0.9 0\nvt 1 0\nvt 1 1\n"
                                  "f 1/1 3/2 2/3\nf 1/4 2/5 4/6\nf 1/7 4/8 3/9\nf 2/10 3/11 4/12\n");
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint_mesh_load(path, &m, &err), GLINT_OK);
    assert_int_equal(m.triangle_count, 4);
    assert_int_equal(m.vertex_count, 4);
    for (size_t v = 0; v < m.vertex_count; v++) {
        glint_vec3 want = tet_smooth_normal(tet_vertex_at(m.positions[v]));
        check_near("normal x", m.normals[v].x, want.x, 1e-6);
        check_near("normal y", m.normals[v].y, want.y, 1e-6);
        check_near("normal z", m.normals[v].z, want.z, 1e-6);
    }
    glint_mesh_free(&m);
}

/* ---- bad input --------------------------------------------------------------------------- */

/* 400,000 faces over few points: the readers give a vertex per corner,
 * 1.2 M vertices at three positions, which a quadratic grouping took hours
 * over (40,000 took 24 s); in O(n log n) it is a second. ctest's TIMEOUT
 * (tests/CMakeLists.txt) is the bound. The corners join into the three
 * points, and the degenerate faces leave the smooth normal to the one face
 * with an area, (0, 0, 1) exactly. */
static void test_import_many_faces_over_one_point_is_fast(void **state)
{
    enum { FACES = 400000 };
    static const char head[] = "v 1 1 1\nv 2 1 1\nv 1 2 1\nf 1 2 3\n";
    static const char face[] = "f 1 1 1\n";
    size_t size = sizeof head - 1 + FACES * (sizeof face - 1);
    char *text = malloc(size + 1);
    assert_non_null(text);
    memcpy(text, head, sizeof head - 1);
    for (size_t i = 0; i < FACES; i++)
        memcpy(text + sizeof head - 1 + i * (sizeof face - 1), face, sizeof face - 1);
    text[size] = '\0';
    const char *path = write_bytes(*state, "one-point.obj", text, size);
    free(text);
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint_mesh_load(path, &m, &err), GLINT_OK);
    assert_int_equal(m.vertex_count, 3);
    assert_int_equal(m.triangle_count, FACES + 1);
    for (size_t v = 0; v < 3; v++) {
        assert_true(m.normals[v].x == 0.0 && m.normals[v].y == 0.0 && m.normals[v].z == 1.0);
    }
    size_t at_first = 0;
    for (size_t i = 3; i < 3 * m.triangle_count; i++)
        at_first += m.positions[m.indices[i]].x == 1.0 && m.positions[m.indices[i]].y == 1.0;
    assert_int_equal(at_first, 3 * (size_t)FACES);
    glint_mesh_free(&m);
}

/* The same for binary STL: 40,000 identical facets (2 MB; 33 s when the
 * grouping was quadratic), of no area: one vertex per corner position,
 * every normal the fallback (0, 1, 0). */
static void test_import_identical_stl_facets_is_fast(void **state)
{
    enum { FACETS = 40000 };
    size_t size = 84 + 50 * (size_t)FACETS;
    unsigned char *bytes = calloc(1, size);
    assert_non_null(bytes);
    put_u32(bytes + 80, FACETS);
    for (size_t f = 0; f < FACETS; f++) {
        unsigned char *at = bytes + 84 + 50 * f;
        put_f32(at + 8, 1.0); /* normal (0, 0, 1), dropped on import */
        for (int k = 0; k < 3; k++)
            put_f32(at + 12 + 12 * k, 2.0); /* every corner at (2, 0, 0) */
    }
    const char *path = write_bytes(*state, "identical.stl", bytes, size);
    free(bytes);
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint_mesh_load(path, &m, &err), GLINT_OK);
    assert_int_equal(m.vertex_count, 1);
    assert_int_equal(m.triangle_count, FACETS);
    assert_true(m.positions[0].x == 2.0 && m.positions[0].y == 0.0 && m.positions[0].z == 0.0);
    assert_true(m.normals[0].x == 0.0 && m.normals[0].y == 1.0 && m.normals[0].z == 0.0);
    glint_mesh_free(&m);
}

static int mesh_is_zero(const glint_mesh *m)
{
    return !m->positions && !m->normals && !m->indices && !m->groups && m->vertex_count == 0 &&
           m->triangle_count == 0 && m->group_count == 0;
}

/* Loading path fails with code, the message names the file (and holds
 * also, when not NULL), and the mesh is left empty. */
static void check_load_fails(const char *path, glint_result code, const char *also)
{
    glint_mesh m;
    memset(&m, 0xab, sizeof m);
    glint_error err = {0};
    glint_result r = glint_mesh_load(path, &m, &err);
    if (r != code || err.code != code || !strstr(err.message, path) || (also && !strstr(err.message, also))) {
        print_error("%s: result %d (%s), want %d; message \"%s\"%s%s\n", path, (int)r, glint_result_name(r),
                    (int)code, err.message, also ? ", should hold " : "", also ? also : "");
        fail();
    }
    assert_true(mesh_is_zero(&m));
    glint_mesh_free(&m); /* safe on what a failure leaves */
}

static void test_load_missing_file_is_io_error(void **state)
{
    const char *path = scratch_path(*state, "no-such-mesh.obj");
    check_load_fails(path, GLINT_ERR_IO, strerror(ENOENT));
}

static void test_load_directory_is_io_error(void **state)
{
    const char *path = scratch_path(*state, "folder.obj");
    assert_int_equal(mkdir(path, 0700), 0);
    check_load_fails(path, GLINT_ERR_IO, strerror(EISDIR));
}

static void test_load_empty_file_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "empty.obj", ""), GLINT_ERR_INVALID, "empty");
}

static void test_load_garbage_is_invalid(void **state)
{
    unsigned char bytes[4096];
    uint32_t x = 0x9e3779b9u; /* xorshift: the same bytes on every run */
    for (size_t i = 0; i < sizeof bytes; i++) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        bytes[i] = (unsigned char)(x >> 24);
    }
    check_load_fails(write_bytes(*state, "garbage.obj", bytes, sizeof bytes), GLINT_ERR_INVALID, NULL);
}

/* Cut off in the middle of its vertices, before any face. */
static void test_load_truncated_obj_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1"), GLINT_ERR_INVALID, NULL);
}

/* Cut inside a facet: text and binary. (assimp would read a text STL cut
 * between facets in part, and leak what it read of one cut inside.) */
static void test_load_truncated_stl_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "truncated.stl", "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0"),
                     GLINT_ERR_INVALID, "cut short");
    check_load_fails(write_tet_binary_stl(*state, "truncated-binary.stl", 84 + 2 * 50 + 20), GLINT_ERR_INVALID,
                     "cut short");
}

static void test_load_face_past_the_vertices_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "past.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), GLINT_ERR_INVALID, NULL);
}

static void test_load_points_and_lines_only_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n"),
                     GLINT_ERR_INVALID, "no triangles");
}

static void test_load_nan_coordinate_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), GLINT_ERR_INVALID,
                     "not finite");
}

static void test_load_infinite_coordinate_is_invalid(void **state)
{
    check_load_fails(write_text(*state, "inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n"), GLINT_ERR_INVALID,
                     "not finite");
}

static void test_load_null_arguments_are_invalid(void **state)
{
    (void)state;
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint_mesh_load(NULL, &m, &err), GLINT_ERR_INVALID);
    assert_true(mesh_is_zero(&m));
    assert_int_equal(glint_mesh_load("x.obj", NULL, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_mesh_load(NULL, &m, NULL), GLINT_ERR_INVALID); /* no error struct: allowed */
}

/* Neither the good files nor the bad ones make assimp print anything. */
static void test_load_prints_nothing(void **state)
{
    scratch *s = *state;
    const char *paths[] = {
        write_tet_obj(s),
        write_tet_ply(s),
        write_tet_stl(s),
        write_text(s, "quiet-lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"),
        write_text(s, "quiet-past.obj", "v 0 0 0\nf 1 2 3\n"),
        write_text(s, "quiet-bad.ply", "ply\nformat ascii 1.0\nelement vertex 9\nend_header\n1 2\n"),
        write_text(s, "quiet-bad.stl", "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0\n"),
        write_tet_binary_stl(s, "quiet-binary.stl", SIZE_MAX),
        write_tet_binary_stl(s, "quiet-cut.stl", 100),
        scratch_path(s, "quiet-missing.obj"),
    };
    const char *capture = scratch_path(s, "captured.txt");
    fflush(stdout);
    fflush(stderr);
    int fd = open(capture, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    assert_true(fd >= 0);
    int saved_out = dup(1), saved_err = dup(2);
    assert_true(saved_out >= 0 && saved_err >= 0);
    dup2(fd, 1);
    dup2(fd, 2);
    for (size_t i = 0; i < COUNT(paths); i++) {
        glint_mesh m;
        glint_mesh_load(paths[i], &m, NULL);
        glint_mesh_free(&m);
    }
    fflush(stdout);
    fflush(stderr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    close(fd);
    struct stat st;
    assert_int_equal(stat(capture, &st), 0);
    assert_int_equal(st.st_size, 0);
}


/* ---- hostile files ---------------------------------------------------------------- */

/* The tetrahedron in the other formats glint documents: OFF, PLY in both
 * byte orders, glTF with its buffer in a side file and embedded, binary
 * glTF. Each goes through the pre-scan and the IO system that serves the
 * file from memory. */
static size_t tet_binary(unsigned char *out, int big_endian, int ply)
{
    size_t n = 0;
    for (size_t v = 0; v < 4; v++) {
        const double c[3] = {tet_positions[v].x, tet_positions[v].y, tet_positions[v].z};
        for (int k = 0; k < 3; k++) {
            unsigned char le[4];
            put_f32(le, c[k]);
            for (int i = 0; i < 4; i++)
                out[n + (size_t)i] = big_endian ? le[3 - i] : le[i];
            n += 4;
        }
    }
    for (size_t f = 0; f < 4; f++) {
        if (ply)
            out[n++] = 3;
        for (int k = 0; k < 3; k++) {
            if (ply) { /* int */
                unsigned char le[4];
                put_u32(le, tet_faces[f][k]);
                for (int i = 0; i < 4; i++)
                    out[n + (size_t)i] = big_endian ? le[3 - i] : le[i];
                n += 4;
            } else { /* glTF: unsigned short */
                out[n++] = (unsigned char)tet_faces[f][k];
                out[n++] = 0;
            }
        }
    }
    return n;
}

static const char *write_tet_binary_ply(scratch *s, const char *name, int big_endian)
{
    unsigned char bytes[1024];
    int len = snprintf((char *)bytes, sizeof bytes,
                       "ply\nformat binary_%s_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n",
                       big_endian ? "big" : "little");
    size_t n = (size_t)len + tet_binary(bytes + len, big_endian, 1);
    return write_bytes(s, name, bytes, n);
}

static const char *write_tet_off(scratch *s)
{
    char text[512];
    int len = snprintf(text, sizeof text, "OFF\n# a comment\n4 4 6\n");
    for (size_t v = 0; v < 4; v++)
        len += snprintf(text + len, sizeof text - (size_t)len, "%g %g %g\n", tet_positions[v].x, tet_positions[v].y,
                        tet_positions[v].z);
    for (size_t f = 0; f < 4; f++)
        len += snprintf(text + len, sizeof text - (size_t)len, "3 %u %u %u\n", tet_faces[f][0], tet_faces[f][1],
                        tet_faces[f][2]);
    return write_text(s, "tet.off", text);
}

/* 48 bytes of positions, then 24 of indices. */
#define TET_GLTF_BYTES 72

static void gltf_json(char *out, size_t size, const char *uri)
{
    snprintf(out, size,
             "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
             "\"buffers\":[{%s%s%s\"byteLength\":%d}],"
             "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},"
             "{\"buffer\":0,\"byteOffset\":48,\"byteLength\":24}],"
             "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\","
             "\"min\":[0,0,0],\"max\":[1,1,1]},"
             "{\"bufferView\":1,\"componentType\":5123,\"count\":12,\"type\":\"SCALAR\"}]}",
             uri ? "\"uri\":\"" : "", uri ? uri : "", uri ? "\"," : "", TET_GLTF_BYTES);
}

static const char *write_gltf(scratch *s, const char *name, const char *uri)
{
    char json[2048];
    gltf_json(json, sizeof json, uri);
    return write_text(s, name, json);
}

static const char *write_tet_gltf_embedded(scratch *s)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned char bin[TET_GLTF_BYTES];
    assert_int_equal(tet_binary(bin, 0, 0), TET_GLTF_BYTES);
    char uri[256] = "data:application/octet-stream;base64,";
    size_t n = strlen(uri);
    for (size_t i = 0; i < TET_GLTF_BYTES; i += 3) { /* 72 = 24 * 3: no padding */
        uint32_t v = (uint32_t)bin[i] << 16 | (uint32_t)bin[i + 1] << 8 | bin[i + 2];
        for (int k = 0; k < 4; k++)
            uri[n++] = digits[(v >> (18 - 6 * k)) & 63];
    }
    uri[n] = '\0';
    return write_gltf(s, "embedded.gltf", uri);
}

static const char *write_tet_glb(scratch *s, uint32_t json_chunk_length)
{
    char json[2048];
    gltf_json(json, sizeof json, NULL);
    size_t j = strlen(json);
    while (j % 4)
        json[j++] = ' ';
    unsigned char bytes[4096];
    size_t total = 12 + 8 + j + 8 + TET_GLTF_BYTES;
    memcpy(bytes, "glTF", 4);
    put_u32(bytes + 4, 2);
    put_u32(bytes + 8, (uint32_t)total);
    put_u32(bytes + 12, json_chunk_length ? json_chunk_length : (uint32_t)j);
    memcpy(bytes + 16, "JSON", 4);
    memcpy(bytes + 20, json, j);
    put_u32(bytes + 20 + j, TET_GLTF_BYTES);
    memcpy(bytes + 24 + j, "BIN", 4);
    bytes[27 + j] = 0;
    tet_binary(bytes + 28 + j, 0, 0);
    return write_bytes(s, json_chunk_length ? "huge-chunk.glb" : "tet.glb", bytes, total);
}

static void test_import_tetrahedron_in_every_other_format(void **state)
{
    scratch *s = *state;
    check_tetrahedron(write_tet_off(s));
    check_tetrahedron(write_tet_binary_ply(s, "little.ply", 0));
    check_tetrahedron(write_tet_binary_ply(s, "big.ply", 1));
    check_tetrahedron(write_tet_gltf_embedded(s));
    check_tetrahedron(write_tet_glb(s, 0));
    unsigned char bin[TET_GLTF_BYTES];
    tet_binary(bin, 0, 0);
    write_bytes(s, "tet.bin", bin, sizeof bin);
    check_tetrahedron(write_gltf(s, "external.gltf", "tet.bin"));
}

/* Small files, huge promises: each header declares far more than the file
 * holds (the OFF's 3 billion faces took 24 GB before the kernel killed the
 * import; the PLY's millions of vertices ran for tens of seconds; the PLY
 * without end_header made assimp loop forever, the binary one of a header
 * only crashed it). Each is refused before assimp sees it, with the count
 * in the message; ctest's TIMEOUT bounds the test. */
static void test_load_counts_the_content_does_not_hold_are_refused(void **state)
{
    scratch *s = *state;
    static const char ply_head[] = "element vertex %s\nproperty float x\nproperty float y\nproperty float z\n"
                                   "element face 1\nproperty list %s int vertex_indices\nend_header\n";
    char text[1024];
    static const struct {
        const char *name, *format, *vertices, *list, *body, *count;
    } ply[] = {
        {"promise-ascii.ply", "ascii", "3000000", "uchar", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "3000000"},
        {"promise-binary.ply", "binary_little_endian", "30000000", "uchar", "\1\2\3\4\5\6\7\10", "30000000"},
        {"header-only.ply", "binary_little_endian", "3", "uchar", "", "declares 3"},
        {"cut-face.ply", "ascii", "3", "uchar", "0 0 0\n1 0 0\n0 1 0\n3 0 1", "line 1 of the face elements"},
        {"huge-list.ply", "ascii", "3", "uint", "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n", "line 1 of the face"},
        /* a list count assimp reads on its own line (an element a line) */
        {"lines.ply", "ascii", "3", "uint", "0 0 0\n1 0 0\n0 1 0 1\n22222222222 1 2\n",
         "list count of 22222222222, more than its 4-byte type holds"},
        /* a list count its type cannot hold, and a line of blanks that
         * assimp takes for an instance (it then read a coordinate as a
         * list count and asked for 7 GB) */
        {"count-type.ply", "ascii", "3", "uchar", "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
         "list count of 300, more than its 1-byte type holds"},
        {"blank-line.ply", "ascii", "3", "uchar", "0 0 0\n \n1 0 0\n0 1 0\n3 0 1 2\n",
         "a line of only blanks where vertex element 1 should be"},
    };
    for (size_t i = 0; i < COUNT(ply); i++) {
        int len = snprintf(text, sizeof text, "ply\nformat %s 1.0\n", ply[i].format);
        len += snprintf(text + len, sizeof text - (size_t)len, ply_head, ply[i].vertices, ply[i].list);
        snprintf(text + len, sizeof text - (size_t)len, "%s", ply[i].body);
        check_load_fails(write_text(s, ply[i].name, text), GLINT_ERR_INVALID, ply[i].count);
    }
    check_load_fails(write_text(s, "two-vertex-elements.ply",
                                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                "property float z\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                "end_header\n0 0 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     GLINT_ERR_INVALID, "two elements of one name");
    check_load_fails(write_text(s, "no-end.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"),
                     GLINT_ERR_INVALID, "end_header");
    check_load_fails(write_text(s, "promise.off", "OFF\n3 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     GLINT_ERR_INVALID, "3000000000 faces");
    check_load_fails(write_text(s, "corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3000000000 0 1 2\n"),
                     GLINT_ERR_INVALID, "3000000000 corners");
    unsigned char stl[84 + 100] = {0};
    put_u32(stl + 80, 100000000);
    check_load_fails(write_bytes(s, "promise.stl", stl, sizeof stl), GLINT_ERR_INVALID, "100000000 facets");
    check_load_fails(write_tet_glb(s, 0x5b000220u), GLINT_ERR_INVALID, "1526727200");
}

/* The limits behind the pre-scan, on files it lets through (prescan off):
 * a loop assimp does not leave is stopped by the time limit; a binary PLY
 * of a header only, on which assimp's post-processing crashed (SIGSEGV),
 * is refused by the scene check in front of it; a file that needs more
 * memory than allowed is refused. The test process never crashes or
 * waits. */
static double seconds_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void check_limited_fails(const char *path, const glint__import_limits *limits, const char *also)
{
    glint_mesh m;
    glint_error err = {0};
    double start = seconds_now();
    glint_result r = glint__mesh_load_limited(path, limits, &m, &err);
    double took = seconds_now() - start;
    if (r != GLINT_ERR_INVALID || !strstr(err.message, path) || !strstr(err.message, also)) {
        print_error("%s: result %s, message \"%s\", should hold %s\n", path, glint_result_name(r), err.message,
                    also);
        fail();
    }
    assert_true(mesh_is_zero(&m));
    assert_true(took < limits->seconds_base + 10.0);
}

static void test_load_limits_hold_whatever_assimp_does(void **state)
{
    scratch *s = *state;
    glint__import_limits limits;
    glint__mesh_default_limits(&limits, GLINT_MESH_MAX_TRIANGLES);
    limits.prescan = 0;
    limits.seconds_base = 1.0;
    limits.seconds_per_mib = 0.0;
    check_limited_fails(write_text(s, "loops.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"),
                        &limits, "longer than 1 s");
    limits.seconds_base = 30.0;
    check_limited_fails(write_text(s, "crashes.ply",
                                   "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                   "property float y\nproperty float z\nelement face 1\n"
                                   "property list uchar int vertex_indices\nend_header\n"),
                        &limits, "out of range");
#if defined(__SANITIZE_ADDRESS__)
    print_message("AddressSanitizer reserves terabytes of address space: the memory limit is not set, not tested\n");
#else
    /* 200,000 triangles over a point: assimp holds a vertex per corner,
     * well over 16 MiB */
    enum { FACES = 200000 };
    static const char head[] = "v 1 1 1\nv 2 1 1\nv 1 2 1\n";
    static const char face[] = "f 1 2 3\n";
    size_t size = sizeof head - 1 + FACES * (sizeof face - 1);
    char *text = malloc(size + 1);
    assert_non_null(text);
    memcpy(text, head, sizeof head - 1);
    for (size_t i = 0; i < FACES; i++)
        memcpy(text + sizeof head - 1 + i * (sizeof face - 1), face, sizeof face - 1);
    const char *path = write_bytes(s, "needs-memory.obj", text, size);
    free(text);
    limits.memory_base = (size_t)16 << 20;
    limits.memory_per_byte = 0;
    glint_mesh m;
    glint_error err = {0};
    assert_int_equal(glint__mesh_load_limited(path, &limits, &m, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, path));
    assert_true(strstr(err.message, "MiB") != NULL);
    glint__mesh_default_limits(&limits, GLINT_MESH_MAX_TRIANGLES); /* the default lets it through */
    assert_int_equal(glint__mesh_load_limited(path, &limits, &m, &err), GLINT_OK);
    assert_int_equal(m.triangle_count, FACES);
    assert_int_equal(m.vertex_count, 3);
    glint_mesh_free(&m);
#endif
}

static void test_load_max_triangles(void **state)
{
    scratch *s = *state;
    glint_mesh m;
    glint_error err = {0};
    /* declared by the PLY (refused before the import), counted for the OBJ */
    const char *paths[] = {write_tet_ply(s), write_tet_obj(s)};
    for (size_t i = 0; i < COUNT(paths); i++) {
        assert_int_equal(glint_mesh_load_max(paths[i], 3, &m, &err), GLINT_ERR_INVALID);
        assert_non_null(strstr(err.message, paths[i]));
        assert_non_null(strstr(err.message, "4 triangles"));
        assert_non_null(strstr(err.message, "limit of 3"));
        assert_true(mesh_is_zero(&m));
        assert_int_equal(glint_mesh_load_max(paths[i], 4, &m, &err), GLINT_OK);
        assert_int_equal(m.triangle_count, 4);
        glint_mesh_free(&m);
    }
    /* a polygon counts the triangles it becomes: a quad is two */
    const char *quad = write_text(s, "quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
    assert_int_equal(glint_mesh_load_max(quad, 1, &m, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "2 triangles"));
    assert_int_equal(glint_mesh_load_max(quad, 2, &m, &err), GLINT_OK);
    assert_int_equal(m.triangle_count, 2);
    glint_mesh_free(&m);
}

/* Only regular files, and side files only inside the mesh's folder: a FIFO
 * as the mesh or as a buffer (which blocked forever: ctest's TIMEOUT bounds
 * the test), a buffer URI that climbs out, an absolute one, a link that
 * leads out, an OBJ material in the parent folder. Each is refused, the
 * message naming the URI; the same files inside the folder load. */
static void test_load_only_regular_files_inside_the_folder(void **state)
{
    scratch *s = *state;
    const char *fifo = scratch_path(s, "fifo.obj");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    check_load_fails(fifo, GLINT_ERR_IO, "not a regular file");

    const char *outside = write_text(s, "outside.mtl", "newmtl red\nKd 1 0 0\n");
    const char *sub = scratch_path(s, "sub");
    assert_int_equal(mkdir(sub, 0700), 0);
    assert_int_equal(mkfifo(scratch_path(s, "sub/fifo.bin"), 0600), 0);
    assert_int_equal(symlink(outside, scratch_path(s, "sub/link.bin")), 0);
    static const struct {
        const char *name, *uri;
    } refused[] = {
        {"sub/escape.gltf", "../../../../../../etc/passwd"},
        {"sub/absolute.gltf", "/etc/passwd"},
        {"sub/fifo.gltf", "fifo.bin"},
        {"sub/link.gltf", "link.bin"},
    };
    for (size_t i = 0; i < COUNT(refused); i++)
        check_load_fails(write_gltf(s, refused[i].name, refused[i].uri), GLINT_ERR_INVALID, refused[i].uri);
    char obj[256];
    snprintf(obj, sizeof obj, "mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    check_load_fails(write_text(s, "sub/material.obj", obj), GLINT_ERR_INVALID, "../outside.mtl");

    /* inside: a material beside the OBJ, a buffer beside the glTF */
    write_text(s, "sub/inside.mtl", "newmtl red\nKd 1 0 0\n");
    glint_mesh m;
    glint_error err = {0};
    const char *good = write_text(s, "sub/inside.obj", "mtllib inside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    assert_int_equal(glint_mesh_load(good, &m, &err), GLINT_OK);
    assert_int_equal(m.triangle_count, 1);
    glint_mesh_free(&m);
}

/* Every input the fuzz targets found a bug with (tests/fuzz/regress_mesh/,
 * one folder a format): it loads, or is refused with a message that names
 * it; never the importer failing on a signal (the fix would be gone: the
 * child process turns a crash into that message). */
static void test_load_fuzz_regressions(void **state)
{
    (void)state;
    static const char *formats[] = {"obj", "ply", "stl", "off", "gltf", "glb"};
    size_t seen = 0;
    for (size_t f = 0; f < COUNT(formats); f++) {
        char dir[512];
        snprintf(dir, sizeof dir, "%s/fuzz/regress_mesh/%s", GLINT_TEST_SOURCE_DIR, formats[f]);
        DIR *d = opendir(dir);
        if (!d)
            continue;
        for (struct dirent *e; (e = readdir(d));) {
            if (e->d_name[0] == '.')
                continue;
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            glint_mesh m;
            glint_error err = {0};
            glint_result r = glint_mesh_load(path, &m, &err);
            if (r == GLINT_OK) {
                check_indices_in_range(&m);
                check_unit_normals(&m, 1e-9);
                glint_mesh_free(&m);
            } else if (!strstr(err.message, path) || strstr(err.message, "signal")) {
                print_error("%s: %s\n", path, err.message);
                fail();
            }
            seen++;
        }
        closedir(d);
    }
    assert_true(seen >= 6);
}

/* ---- the scenes -------------------------------------------------------------------------------- */

static void test_sphere_vertices_on_the_unit_sphere_normals_equal_positions(void **state)
{
    (void)state;
    glint_mesh m = build("sphere");
    assert_true(m.vertex_count > 1000);
    for (size_t v = 0; v < m.vertex_count; v++) {
        check_near("|p|", vlen(m.positions[v]), 1.0, 1e-12);
        check_near("n - p", vlen(vsub(m.normals[v], m.positions[v])), 0.0, 1e-12);
    }
    glint_mesh_free(&m);
}

static void test_sphere_is_closed_and_faces_outward(void **state)
{
    (void)state;
    glint_mesh m = build("sphere");
    check_indices_in_range(&m);
    assert_int_equal(closed_surface_euler(&m), 2);
    for (size_t t = 0; t < m.triangle_count; t++) /* the centre is inside: away from it is outward */
        assert_true(vdot(triangle_normal(&m, t), corner(&m, t, 0)) > 0.0);
    check_winding_follows_normals(&m);
    glint_mesh_free(&m);
}

/* The sphere at other resolutions: its counts in closed form (one vertex a
 * pole, the quads at the poles one triangle), closed and outward, on the
 * unit sphere; the built-in scene is the same mesh at 192 x 96; counts out
 * of range are refused. */
static void test_uv_sphere_at_any_resolution(void **state)
{
    (void)state;
    const int sizes[3][2] = {{3, 2}, {7, 5}, {40, 17}};
    for (int k = 0; k < 3; k++) {
        int seg = sizes[k][0], rings = sizes[k][1];
        glint_mesh m;
        assert_int_equal(glint_scene_uv_sphere(seg, rings, &m, NULL), GLINT_OK);
        assert_int_equal(m.vertex_count, (size_t)(rings - 1) * (size_t)seg + 2);
        assert_int_equal(m.triangle_count, 2 * (size_t)seg * (size_t)(rings - 1));
        check_indices_in_range(&m);
        assert_int_equal(closed_surface_euler(&m), 2);
        for (size_t t = 0; t < m.triangle_count; t++)
            assert_true(vdot(triangle_normal(&m, t), corner(&m, t, 0)) > 0.0);
        for (size_t v = 0; v < m.vertex_count; v++)
            check_near("|p|", vlen(m.positions[v]), 1.0, 1e-12);
        glint_mesh_free(&m);
    }
    glint_mesh a = build("sphere"), b;
    assert_int_equal(glint_scene_uv_sphere(192, 96, &b, NULL), GLINT_OK);
    assert_int_equal(a.triangle_count, b.triangle_count);
    assert_memory_equal(a.positions, b.positions, a.vertex_count * sizeof *a.positions);
    assert_memory_equal(a.indices, b.indices, 3 * a.triangle_count * sizeof *a.indices);
    glint_mesh_free(&a);
    glint_mesh_free(&b);
    glint_error err;
    assert_int_equal(glint_scene_uv_sphere(2, 10, &b, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "segments"));
    assert_int_equal(glint_scene_uv_sphere(10, 1, &b, &err), GLINT_ERR_DOMAIN);
    assert_null(b.positions);
}

/* The highlight of n = 1000 is 4.3 degrees wide at half its peak: no edge
 * turns the normal by more than 2.7 degrees (a step of 1.9 degrees along a
 * ring and along a meridian, the diagonal 1.4 times that), so that the
 * highlight spans several triangles. And the flat triangles keep within
 * 0.05% of the radius, so that the silhouette of a sphere 1000 pixels
 * across is round to a quarter of a pixel. */
static void test_sphere_is_fine_enough_for_n_1000(void **state)
{
    (void)state;
    glint_mesh m = build("sphere");
    double worst = 0.0, lowest = INFINITY;
    for (size_t t = 0; t < m.triangle_count; t++) {
        for (int k = 0; k < 3; k++) {
            glint_vec3 a = m.normals[m.indices[3 * t + (size_t)k]], b = m.normals[m.indices[3 * t + (size_t)(k + 1) % 3]];
            worst = fmax(worst, acos(fmin(1.0, vdot(a, b))) * 180.0 / PI_D);
        }
        glint_vec3 mid = vadd(vadd(corner(&m, t, 0), corner(&m, t, 1)), corner(&m, t, 2));
        lowest = fmin(lowest, vlen(mid) / 3.0);
    }
    assert_true(worst <= 2.7);
    assert_true(worst > 0.5); /* and the measure is not vacuous */
    assert_true(lowest >= 1.0 - 5e-4);
    glint_mesh_free(&m);
}

static void test_torus_vertices_on_the_surface_normals_along_the_gradient(void **state)
{
    (void)state;
    const double major = 1.0, minor = 0.35;
    glint_mesh m = build("torus");
    assert_true(m.vertex_count > 1000);
    check_unit_normals(&m, 1e-12);
    for (size_t v = 0; v < m.vertex_count; v++) {
        glint_vec3 p = m.positions[v];
        double rho = sqrt(p.x * p.x + p.z * p.z);
        check_near("(rho - R)^2 + y^2", (rho - major) * (rho - major) + p.y * p.y, minor * minor, 1e-12);
        /* the gradient of (sqrt(x^2 + z^2) - R)^2 + y^2 */
        glint_vec3 g = {2 * (rho - major) * p.x / rho, 2 * p.y, 2 * (rho - major) * p.z / rho};
        check_near("n - gradient direction", vlen(vsub(m.normals[v], vunit(g))), 0.0, 1e-9);
    }
    glint_mesh_free(&m);
}

static void test_torus_is_closed_and_faces_outward(void **state)
{
    (void)state;
    glint_mesh m = build("torus");
    check_indices_in_range(&m);
    assert_int_equal(closed_surface_euler(&m), 0);
    check_winding_follows_normals(&m);
    glint_mesh_free(&m);
}

/* 32 patches of 16 x 16 quads, two triangles each, less one triangle per
 * quad along the eight patch edges that are a single point (the lid's top
 * and the bottom's centre: four patches each). */
static void test_teapot_triangle_count(void **state)
{
    (void)state;
    glint_mesh m = build("teapot");
    assert_int_equal(m.triangle_count, 32 * 16 * 16 * 2 - 8 * 16);
    assert_true(m.vertex_count < 32 * 17 * 17); /* welded */
    check_indices_in_range(&m);
    glint_mesh_free(&m);
}

static void test_teapot_normals_unit_and_wound_consistently(void **state)
{
    (void)state;
    glint_mesh m = build("teapot");
    check_unit_normals(&m, 1e-12);
    check_winding_follows_normals(&m);
    glint_mesh_free(&m);
}

static int compare_x(const void *a, const void *b)
{
    const glint_vec3 *p = a, *q = b;
    return p->x < q->x ? -1 : p->x > q->x;
}

/* Welded: the patches' shared edges are one row of vertices, so no two
 * vertices are at one position (where they were, a crack could open). */
static void test_teapot_has_no_two_vertices_at_one_position(void **state)
{
    (void)state;
    glint_mesh m = build("teapot");
    glint_vec3 *sorted = malloc(m.vertex_count * sizeof *sorted);
    assert_non_null(sorted);
    memcpy(sorted, m.positions, m.vertex_count * sizeof *sorted);
    qsort(sorted, m.vertex_count, sizeof *sorted, compare_x);
    double closest = INFINITY;
    for (size_t i = 0; i < m.vertex_count; i++)
        for (size_t j = i + 1; j < m.vertex_count && sorted[j].x - sorted[i].x < 1e-6; j++)
            closest = fmin(closest, vlen(vsub(sorted[j], sorted[i])));
    free(sorted);
    assert_true(closest >= 1e-6);
    glint_mesh_free(&m);
}

/* y up: the lid's top and the bottom's centre are on one vertical line, at
 * the top and bottom of the box, with normals straight up and down (where
 * the patches shrink to a point and the normal needs care). Newell's
 * teapot is 3.15 high and about 6.4 long, spout to handle. */
static void test_teapot_stands_upright_with_sensible_bounds(void **state)
{
    (void)state;
    glint_mesh m = build("teapot");
    size_t top = 0, bottom = 0;
    double lo_x = INFINITY, hi_x = -INFINITY, lo_z = INFINITY, hi_z = -INFINITY;
    for (size_t v = 0; v < m.vertex_count; v++) {
        glint_vec3 p = m.positions[v];
        if (p.y > m.positions[top].y)
            top = v;
        if (p.y < m.positions[bottom].y)
            bottom = v;
        lo_x = fmin(lo_x, p.x), hi_x = fmax(hi_x, p.x), lo_z = fmin(lo_z, p.z), hi_z = fmax(hi_z, p.z);
    }
    glint_vec3 t = m.positions[top], b = m.positions[bottom];
    check_near("height", t.y - b.y, 3.15, 1e-9);
    check_near("centred in y", t.y + b.y, 0.0, 1e-9);
    check_near("top above bottom, x", t.x, b.x, 1e-9);
    check_near("top above bottom, z", t.z, b.z, 1e-9);
    check_near("normal at the top", m.normals[top].y, 1.0, 1e-6);
    check_near("normal at the bottom", m.normals[bottom].y, -1.0, 1e-6);
    assert_true(hi_x - lo_x > 6.0 && hi_x - lo_x < 7.0); /* spout to handle */
    check_near("width across", hi_z - lo_z, 4.0, 1e-6);  /* the body, 2 from the axis */
    glint_vec3 c;
    double r;
    glint_mesh_bounds(&m, &c, &r);
    assert_true(r > 3.2 && r < 3.6);
    assert_true(vlen(c) < 1.0);
    glint_mesh_free(&m);
}

/* Moller-Trumbore: does the ray o + s d, s > 0, cross triangle t? */
static int ray_hits(const glint_mesh *m, size_t t, glint_vec3 o, glint_vec3 d)
{
    glint_vec3 a = corner(m, t, 0), e1 = vsub(corner(m, t, 1), a), e2 = vsub(corner(m, t, 2), a);
    glint_vec3 p = vcross(d, e2);
    double det = vdot(e1, p);
    if (fabs(det) < 1e-18)
        return 0;
    glint_vec3 s = vsub(o, a);
    double u = vdot(s, p) / det;
    if (u < 0.0 || u > 1.0)
        return 0;
    glint_vec3 q = vcross(s, e1);
    double v = vdot(d, q) / det;
    if (v < 0.0 || u + v > 1.0)
        return 0;
    return vdot(e2, q) / det > 1e-9;
}

/* Outward: a ray leaving a triangle along its normal crosses the surface
 * an even number of times more. The teapot is not closed (the gap under
 * the lid, the spout's mouth) and its handle and spout reach into the
 * body, so a few rays from there miss (9 of 397); one patch turned inward
 * would add about 12, a thirty-second of the samples. */
static void test_teapot_normals_point_out_of_the_body(void **state)
{
    (void)state;
    glint_mesh m = build("teapot");
    size_t rays = 0, even = 0;
    for (size_t t = 0; t < m.triangle_count; t += 41) {
        glint_vec3 mid = vadd(vadd(corner(&m, t, 0), corner(&m, t, 1)), corner(&m, t, 2));
        mid.x /= 3, mid.y /= 3, mid.z /= 3;
        glint_vec3 d = vunit(triangle_normal(&m, t));
        glint_vec3 o = {mid.x + 1e-7 * d.x, mid.y + 1e-7 * d.y, mid.z + 1e-7 * d.z};
        size_t crossings = 0;
        for (size_t u = 0; u < m.triangle_count; u++)
            crossings += u != t && ray_hits(&m, u, o, d);
        rays++;
        even += crossings % 2 == 0;
    }
    if (!((rays - even) * 40 <= rays)) {
        print_error("%zu of %zu rays do not leave the teapot\n", rays - even, rays);
        fail();
    }
    glint_mesh_free(&m);
}

static const double chart_n[7] = {1, 5, 10, 50, 100, 500, 1000};

static void test_chart_groups_exponents_and_labels(void **state)
{
    (void)state;
    glint_mesh m = build("chart");
    assert_int_equal(m.group_count, 7);
    for (size_t k = 0; k < 7; k++) {
        char want[32];
        snprintf(want, sizeof want, "n = %g", chart_n[k]);
        assert_true(m.group[k].n == chart_n[k]);
        assert_string_equal(m.group[k].label, want);
        check_near("label y", m.group[k].label_at.y, -1.15, 1e-12);
        check_near("label z", m.group[k].label_at.z, 0.0, 1e-12);
        if (k > 0) /* left to right, evenly, the spheres apart */
            check_near("spacing", m.group[k].label_at.x - m.group[k - 1].label_at.x,
                       m.group[1].label_at.x - m.group[0].label_at.x, 1e-12);
    }
    assert_true(m.group[1].label_at.x - m.group[0].label_at.x > 2.0);
    check_near("centred", m.group[0].label_at.x + m.group[6].label_at.x, 0.0, 1e-12);
    glint_mesh_free(&m);
}

/* Each group is one sphere as fine as the sphere scene, around the point
 * above its label, with the analytic normals. */
static void test_chart_triangles_grouped_by_sphere(void **state)
{
    (void)state;
    glint_mesh sphere = build("sphere");
    glint_mesh m = build("chart");
    assert_non_null(m.groups);
    assert_int_equal(m.triangle_count, 7 * sphere.triangle_count);
    assert_int_equal(m.vertex_count, 7 * sphere.vertex_count);
    size_t per_group[7] = {0};
    for (size_t t = 0; t < m.triangle_count; t++) {
        unsigned g = m.groups[t];
        assert_true(g < 7);
        per_group[g]++;
        glint_vec3 centre = {m.group[g].label_at.x, 0.0, 0.0};
        for (int k = 0; k < 3; k++) {
            uint32_t v = m.indices[3 * t + (size_t)k];
            glint_vec3 off = vsub(m.positions[v], centre);
            check_near("distance from the group's centre", vlen(off), 1.0, 1e-12);
            check_near("normal - direction", vlen(vsub(m.normals[v], off)), 0.0, 1e-12);
        }
    }
    for (size_t g = 0; g < 7; g++)
        assert_int_equal(per_group[g], sphere.triangle_count);
    assert_int_equal(closed_surface_euler(&m), 2 * 7);
    glint_mesh_free(&m);
    glint_mesh_free(&sphere);
}

static void test_single_group_scenes_use_the_render_n(void **state)
{
    (void)state;
    const char *names[] = {"sphere", "torus", "teapot"};
    for (size_t i = 0; i < COUNT(names); i++) {
        glint_mesh m = build(names[i]);
        assert_int_equal(m.group_count, 1);
        assert_true(m.group[0].n == 0.0);
        assert_string_equal(m.group[0].label, "");
        assert_null(m.groups);
        glint_mesh_free(&m);
    }
}

static void test_scene_unknown_name_lists_the_valid_ones(void **state)
{
    (void)state;
    glint_mesh m;
    memset(&m, 0xab, sizeof m);
    glint_error err = {0};
    assert_int_equal(glint_scene_build("cube", &m, &err), GLINT_ERR_INVALID);
    assert_int_equal(err.code, GLINT_ERR_INVALID);
    assert_true(mesh_is_zero(&m));
    assert_non_null(strstr(err.message, "cube"));
    const char *names[] = {"sphere", "torus", "teapot", "chart"};
    for (size_t i = 0; i < COUNT(names); i++)
        assert_non_null(strstr(err.message, names[i]));
    assert_non_null(strstr(err.message, glint_scene_names()));
    assert_int_equal(glint_scene_build(NULL, &m, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_scene_build("sphere", NULL, &err), GLINT_ERR_INVALID);
}

static void test_scene_exists_for_exactly_the_listed_names(void **state)
{
    (void)state;
    assert_string_equal(glint_scene_names(), "sphere, torus, teapot, chart");
    char list[128];
    snprintf(list, sizeof list, "%s", glint_scene_names());
    size_t count = 0;
    for (char *name = strtok(list, ", "); name; name = strtok(NULL, ", ")) {
        assert_int_equal(glint_scene_exists(name), 1);
        glint_mesh m = build(name);
        assert_true(m.triangle_count > 0);
        glint_mesh_free(&m);
        count++;
    }
    assert_int_equal(count, 4);
    assert_int_equal(glint_scene_exists("cube"), 0);
    assert_int_equal(glint_scene_exists("Sphere"), 0);
    assert_int_equal(glint_scene_exists("sphere "), 0);
    assert_int_equal(glint_scene_exists(""), 0);
    assert_int_equal(glint_scene_exists(NULL), 0);
}

/* 1 when every directed edge (a, b) of the triangles appears once and its
 * reverse (b, a) once: a closed, consistently oriented surface. */
static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

static int edges_close(const glint_mesh *m)
{
    size_t n = 3 * m->triangle_count;
    uint64_t *e = malloc(n * sizeof *e);
    assert_non_null(e);
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = m->indices[3 * t + (size_t)k], b = m->indices[3 * t + (size_t)(k + 1) % 3];
            e[3 * t + (size_t)k] = a << 32 | b;
        }
    qsort(e, n, sizeof *e, cmp_u64);
    int closed = 1;
    for (size_t i = 0; i < n && closed; i++) {
        uint64_t rev = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
        if (i + 1 < n && e[i + 1] == e[i])
            closed = 0; /* an edge twice the same way */
        else if (!bsearch(&rev, e, n, sizeof *e, cmp_u64))
            closed = 0; /* an edge without its reverse */
    }
    free(e);
    return closed;
}

/* The renderer skips what is seen from behind on meshes marked closed: the
 * mark must be true (checked here on the edges themselves), and the teapot,
 * open at its spout and lid, is not marked. */
static void test_closed_scenes_are_closed(void **state)
{
    (void)state;
    const char *names[] = {"sphere", "torus", "teapot", "chart"};
    for (size_t i = 0; i < COUNT(names); i++) {
        glint_mesh m = build(names[i]);
        int closed = edges_close(&m);
        if (m.closed && !closed)
            fail_msg("%s is marked closed, and an edge has no reverse or is repeated", names[i]);
        if (strcmp(names[i], "teapot") == 0)
            assert_false(m.closed);
        else
            assert_true(m.closed);
        glint_mesh_free(&m);
    }
    glint_mesh m;
    glint_error err;
    assert_int_equal(glint_scene_uv_sphere(7, 4, &m, &err), GLINT_OK);
    assert_true(m.closed);
    assert_true(edges_close(&m));
    m.indices[0] = m.indices[1]; /* a broken triangle: the check sees it */
    assert_false(edges_close(&m));
    glint_mesh_free(&m);
}

/* ---- bounds and free ---------------------------------------------------------------------------- */

static void test_bounds_contain_every_vertex(void **state)
{
    const char *names[] = {"sphere", "torus", "teapot", "chart"};
    for (size_t i = 0; i < COUNT(names); i++) {
        glint_mesh m = build(names[i]);
        check_bounds_contain(&m);
        glint_mesh_free(&m);
    }
    glint_mesh m;
    assert_int_equal(glint_mesh_load(write_tet_obj(*state), &m, NULL), GLINT_OK);
    check_bounds_contain(&m);
    glint_mesh_free(&m);
}

static void test_bounds_of_the_sphere_are_the_sphere(void **state)
{
    (void)state;
    glint_mesh m = build("sphere");
    glint_vec3 c;
    double r;
    glint_mesh_bounds(&m, &c, &r);
    check_near("radius", r, 1.0, 0.01);
    check_near("centre", vlen(c), 0.0, 0.01);
    glint_mesh_free(&m);
}

/* The smallest sphere around the corner tetrahedron is the circle through
 * (1,0,0), (0,1,0), (0,0,1): radius sqrt(2/3). */
static void test_bounds_are_close_to_the_smallest_sphere(void **state)
{
    glint_mesh m;
    assert_int_equal(glint_mesh_load(write_tet_obj(*state), &m, NULL), GLINT_OK);
    glint_vec3 c;
    double r;
    glint_mesh_bounds(&m, &c, &r);
    assert_true(r >= sqrt(2.0 / 3.0) * (1 - 1e-9));
    assert_true(r <= sqrt(2.0 / 3.0) * 1.1);
    glint_mesh_free(&m);
}

static void test_bounds_of_a_point_have_a_radius(void **state)
{
    (void)state;
    glint_vec3 p[3] = {{2, -3, 5}, {2, -3, 5}, {2, -3, 5}};
    glint_vec3 n[3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
    uint32_t idx[3] = {0, 1, 2};
    glint_mesh m = {.positions = p, .normals = n, .indices = idx, .vertex_count = 3, .triangle_count = 1};
    glint_vec3 c;
    double r = 0.0;
    glint_mesh_bounds(&m, &c, &r);
    assert_true(r > 0.0 && isfinite(r));
    check_near("centre x", c.x, 2, 1e-12);
    check_near("centre y", c.y, -3, 1e-12);
    check_near("centre z", c.z, 5, 1e-12);
    glint_mesh empty = {0};
    r = 0.0;
    glint_mesh_bounds(&empty, &c, &r);
    assert_true(r > 0.0 && isfinite(r));
}

static void test_mesh_free_zeroes_and_is_safe_on_a_zeroed_mesh(void **state)
{
    (void)state;
    glint_mesh m = build("chart");
    glint_mesh_free(&m);
    assert_true(mesh_is_zero(&m));
    glint_mesh_free(&m); /* again: a zeroed mesh */
    assert_true(mesh_is_zero(&m));
    glint_mesh_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_import_tetrahedron_obj, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_tetrahedron_ply, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_tetrahedron_stl_shaded_smooth, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_tetrahedron_binary_stl, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_keeps_file_normals, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_joins_corners_split_by_texture_coordinates, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_many_faces_over_one_point_is_fast, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_import_identical_stl_facets_is_fast, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_missing_file_is_io_error, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_directory_is_io_error, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_empty_file_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_garbage_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_truncated_obj_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_truncated_stl_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_face_past_the_vertices_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_points_and_lines_only_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_nan_coordinate_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_infinite_coordinate_is_invalid, scratch_setup, scratch_teardown),
        cmocka_unit_test(test_load_null_arguments_are_invalid),
        cmocka_unit_test_setup_teardown(test_import_tetrahedron_in_every_other_format, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_counts_the_content_does_not_hold_are_refused, scratch_setup,
                                        scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_limits_hold_whatever_assimp_does, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_max_triangles, scratch_setup, scratch_teardown),
        cmocka_unit_test_setup_teardown(test_load_only_regular_files_inside_the_folder, scratch_setup, scratch_teardown),
        cmocka_unit_test(test_load_fuzz_regressions),
        cmocka_unit_test_setup_teardown(test_load_prints_nothing, scratch_setup, scratch_teardown),
        cmocka_unit_test(test_sphere_vertices_on_the_unit_sphere_normals_equal_positions),
        cmocka_unit_test(test_sphere_is_closed_and_faces_outward),
        cmocka_unit_test(test_uv_sphere_at_any_resolution),
        cmocka_unit_test(test_sphere_is_fine_enough_for_n_1000),
        cmocka_unit_test(test_torus_vertices_on_the_surface_normals_along_the_gradient),
        cmocka_unit_test(test_torus_is_closed_and_faces_outward),
        cmocka_unit_test(test_teapot_triangle_count),
        cmocka_unit_test(test_teapot_normals_unit_and_wound_consistently),
        cmocka_unit_test(test_teapot_has_no_two_vertices_at_one_position),
        cmocka_unit_test(test_teapot_stands_upright_with_sensible_bounds),
        cmocka_unit_test(test_teapot_normals_point_out_of_the_body),
        cmocka_unit_test(test_chart_groups_exponents_and_labels),
        cmocka_unit_test(test_chart_triangles_grouped_by_sphere),
        cmocka_unit_test(test_single_group_scenes_use_the_render_n),
        cmocka_unit_test(test_scene_unknown_name_lists_the_valid_ones),
        cmocka_unit_test(test_scene_exists_for_exactly_the_listed_names),
        cmocka_unit_test_setup_teardown(test_bounds_contain_every_vertex, scratch_setup, scratch_teardown),
        cmocka_unit_test(test_closed_scenes_are_closed),
        cmocka_unit_test(test_bounds_of_the_sphere_are_the_sphere),
        cmocka_unit_test_setup_teardown(test_bounds_are_close_to_the_smallest_sphere, scratch_setup,
                                        scratch_teardown),
        cmocka_unit_test(test_bounds_of_a_point_have_a_radius),
        cmocka_unit_test(test_mesh_free_zeroes_and_is_safe_on_a_zeroed_mesh),
    };
    return cmocka_run_group_tests_name("mesh", tests, NULL, NULL);
}
