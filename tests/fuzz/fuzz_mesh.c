/* libFuzzer target for the mesh import, built once per documented format
 * (GLINT_FUZZ_FORMAT, the extension that is assimp's hint: fuzz_mesh_obj,
 * fuzz_mesh_ply, ...): any bytes are a file of that format, imported
 * through glint's own path (the pre-scan, assimp behind the IO system that
 * allows no side file outside the mesh's folder, the merge) in this
 * process; libFuzzer's -rss_limit_mb and -timeout stand for the child
 * process's limits of glint_mesh_load. It must never crash, leak, hang or
 * run out of memory; an error must name the file; a mesh must have
 * indices in range, finite positions, unit normals and at most the limit's
 * triangles. Run (README, "Fuzzing"):
 *   make fuzz      or   build-fuzz/fuzz_mesh_ply -max_total_time=60 CORPUS tests/fuzz/corpus_mesh_ply */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh_internal.h"

#ifndef GLINT_FUZZ_FORMAT
#error "GLINT_FUZZ_FORMAT: the format's extension, e.g. \"ply\""
#endif

/* A folder that does not exist: a side file the input names is never read. */
#define NAME "/nonexistent-glint-fuzz/input." GLINT_FUZZ_FORMAT
#define MAX_TRIANGLES ((size_t)1 << 20)

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_mesh_%s: %s\n", GLINT_FUZZ_FORMAT, what);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    glint_mesh m;
    glint_error err;
    memset(&err, 0, sizeof err);
    glint_result r = glint__mesh_import(NAME, data, size, MAX_TRIANGLES, 1, NULL, &m, &err);
    if (r != GLINT_OK) {
        check(m.positions == NULL && m.indices == NULL && m.triangle_count == 0, "a mesh left on failure");
        check(strstr(err.message, NAME) != NULL, "a message that does not name the file");
        return 0;
    }
    check(m.triangle_count > 0 && m.triangle_count <= MAX_TRIANGLES, "a triangle count out of range");
    check(m.vertex_count > 0 && m.vertex_count <= 3 * m.triangle_count, "a vertex count out of range");
    for (size_t i = 0; i < 3 * m.triangle_count; i++)
        check(m.indices[i] < m.vertex_count, "an index past the vertices");
    for (size_t v = 0; v < m.vertex_count; v++) {
        glint_vec3 p = m.positions[v], n = m.normals[v];
        check(isfinite(p.x) && isfinite(p.y) && isfinite(p.z), "a position that is not finite");
        check(fabs(sqrt(n.x * n.x + n.y * n.y + n.z * n.z) - 1.0) < 1e-9, "a normal not of unit length");
    }
    glint_vec3 c;
    double radius;
    glint_mesh_bounds(&m, &c, &radius);
    check(isfinite(radius) && radius > 0.0, "bounds that are not finite");
    glint_mesh_free(&m);
    return 0;
}
