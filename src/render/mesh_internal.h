/* Private to src/render: the grouping of vertices by position that the
 * import (joining corners, smooth normals) and the teapot (welding its
 * patches) share, and the import's limits and entry points. */
#ifndef GLINT_RENDER_MESH_INTERNAL_H
#define GLINT_RENDER_MESH_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"
#include "render.h"
#include "vec3.h"

/* The (unnormalised, area-weighted) normal of triangle t. */
static inline glint_vec3 glint__face_normal(const glint_vec3 *positions, const uint32_t *indices, size_t t)
{
    glint_vec3 a = positions[indices[3 * t]];
    glint_vec3 b = positions[indices[3 * t + 1]];
    glint_vec3 c = positions[indices[3 * t + 2]];
    return glint__v3_cross(glint__v3_sub(b, a), glint__v3_sub(c, a));
}

/* rep[i] = the smallest index of the vertices that are one with i: at
 * positions closer than eps in every coordinate (transitively) and, when
 * normals is not NULL, with exactly equal normals. eps = 0 groups equal
 * positions only, in O(n log n) whatever the input (what the import uses);
 * eps > 0 then compares the distinct vertices within eps in x pairwise,
 * which is quadratic where many distinct vertices share an x, so it is
 * meant for the built-in shapes. Positions must be finite. 0 when out of
 * memory. */
int glint__group_vertices(const glint_vec3 *positions, const glint_vec3 *normals, size_t count, double eps,
                          uint32_t *rep);

/* normals[i] = the unit sum of the area-weighted normals of every triangle
 * that touches a vertex at i's position (rep from glint__group_vertices
 * without normals): smooth across vertices that are apart for another
 * reason. Where that sum vanishes, the normal of the first such triangle
 * that has an area; (0, 1, 0) for a vertex of degenerate triangles only.
 * 0 when out of memory. */
int glint__smooth_normals(const glint_vec3 *positions, size_t vertex_count, const uint32_t *indices,
                          size_t triangle_count, const uint32_t *rep, glint_vec3 *normals);

/* ---- import (mesh.c, mesh_scan.c) ---- */

/* The limits of an import, whatever the file says (docs/MESHES.md): the
 * child process that imports a file of S bytes may map MEMORY_BASE +
 * (MEMORY_PER_BYTE + 1) * S bytes beyond what it holds at the fork (S
 * counts the side files too), and is killed after SECONDS_BASE +
 * SECONDS_PER_MIB * S / 2^20 seconds. */
#define GLINT_MESH_MEMORY_BASE ((size_t)256 << 20)
#define GLINT_MESH_MEMORY_PER_BYTE 128
#define GLINT_MESH_SECONDS_BASE 30.0
#define GLINT_MESH_SECONDS_PER_MIB 4.0

typedef struct glint__import_limits {
    size_t max_triangles;
    size_t memory_base, memory_per_byte;
    double seconds_base, seconds_per_mib;
    int prescan; /* 0 only for the tests of the limits behind it */
} glint__import_limits;

/* The defaults above, with max_triangles. */
void glint__mesh_default_limits(glint__import_limits *limits, size_t max_triangles);

/* glint_mesh_load under the given limits. */
glint_result glint__mesh_load_limited(const char *path, const glint__import_limits *limits, glint_mesh *out,
                                      glint_error *err);

/* The import itself, in this process and without the memory and time
 * limits: the file's bytes (name: as a path, its extension the format's
 * hint and its folder the one side files must be in), the pre-scan when
 * prescan is not 0, assimp through an IO system that serves name from
 * data and side files only from regular files inside name's folder, then
 * the merge. on_side_file, when not NULL, hears the size of each side
 * file read. What the fuzz targets call. */
glint_result glint__mesh_import(const char *name, const unsigned char *data, size_t size, size_t max_triangles,
                                int prescan, void (*on_side_file)(size_t bytes), glint_mesh *out, glint_error *err);

/* For the formats with counts (PLY ASCII and binary, OFF, STL, binary
 * glTF's lengths; by content, and by name's extension): GLINT_ERR_INVALID, with a message
 * that names the file and the count, when the counts promise more than the
 * bytes hold, or the header is not one assimp reads sanely. *triangles: the
 * triangles the faces declare (0 for the other formats). Linear in size;
 * allocates nothing beyond a fixed table. */
glint_result glint__mesh_prescan(const char *name, const unsigned char *data, size_t size,
                                 unsigned long long *triangles, glint_error *err);

#endif
