/* Private to src/render: vector arithmetic, and the grouping of vertices by
 * position that the import (joining corners, smooth normals) and the teapot
 * (welding its patches) share. */
#ifndef GLINT_RENDER_MESH_INTERNAL_H
#define GLINT_RENDER_MESH_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "render.h"

static inline glint_vec3 glint__v3(double x, double y, double z)
{
    glint_vec3 v = {x, y, z};
    return v;
}

static inline glint_vec3 glint__v3_add(glint_vec3 a, glint_vec3 b)
{
    return glint__v3(a.x + b.x, a.y + b.y, a.z + b.z);
}

static inline glint_vec3 glint__v3_sub(glint_vec3 a, glint_vec3 b)
{
    return glint__v3(a.x - b.x, a.y - b.y, a.z - b.z);
}

static inline glint_vec3 glint__v3_scale(glint_vec3 a, double s)
{
    return glint__v3(a.x * s, a.y * s, a.z * s);
}

static inline double glint__v3_dot(glint_vec3 a, glint_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static inline glint_vec3 glint__v3_cross(glint_vec3 a, glint_vec3 b)
{
    return glint__v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static inline double glint__v3_length(glint_vec3 a)
{
    return sqrt(glint__v3_dot(a, a));
}

static inline int glint__v3_finite(glint_vec3 a)
{
    return isfinite(a.x) && isfinite(a.y) && isfinite(a.z);
}

/* Scales *v to unit length; 0 (and *v unchanged) when it has no direction
 * (zero, or not finite). */
static inline int glint__v3_normalize(glint_vec3 *v)
{
    double len = glint__v3_length(*v);
    if (!(len > 0.0) || !isfinite(len))
        return 0;
    *v = glint__v3_scale(*v, 1.0 / len);
    return 1;
}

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

#endif
