/* Private to src/render: the camera and the shading of a description,
 * resolved once for a frame, and the small vector arithmetic they and the
 * rasterizer share. Kept apart from raster.c (threads, SIMD) so that the
 * camera matrix and the lighting build anywhere the lobe layer builds,
 * WebAssembly included. */
#ifndef GLINT_RENDER_CAMERA_INTERNAL_H
#define GLINT_RENDER_CAMERA_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "glint/result.h"
#include "render.h"

/* ---- vectors ---- */

static inline glint_vec3 v3(double x, double y, double z)
{
    return (glint_vec3){x, y, z};
}
static inline glint_vec3 add(glint_vec3 a, glint_vec3 b)
{
    return v3(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline glint_vec3 sub(glint_vec3 a, glint_vec3 b)
{
    return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline glint_vec3 scale(glint_vec3 a, double s)
{
    return v3(a.x * s, a.y * s, a.z * s);
}
static inline double dot(glint_vec3 a, glint_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline glint_vec3 cross(glint_vec3 a, glint_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline glint_vec3 normalize(glint_vec3 a)
{
    double l = sqrt(dot(a, a));
    return l > 0.0 ? scale(a, 1.0 / l) : a;
}

/* ---- the camera and the shading of a frame ---- */

typedef struct camera {
    glint_vec3 eye, right, up, forward;
    double near, focal; /* focal: samples per unit of x/z (vertical) */
    int width, height;  /* of the sample grid */
} camera;

typedef struct shading {
    const glint_model *model;
    glint_geometry geometry;
    glint_light lights[GLINT_RENDER_MAX_LIGHTS];
    size_t light_count;
    glint_vec3 diffuse, specular;
    double ambient;
    float group_n[GLINT_MESH_MAX_GROUPS];
    double group_scale[GLINT_MESH_MAX_GROUPS];
    size_t group_count;
} shading;

/* A world point in the camera's frame: x right, y up, z along the view. */
static inline void view_of(const camera *c, glint_vec3 p, double *x, double *y, double *z)
{
    glint_vec3 d = sub(p, c->eye);
    *x = dot(d, c->right);
    *y = dot(d, c->up);
    *z = dot(d, c->forward);
}

/* The camera of a description whose sizes are checked: a sample grid of
 * width * k by height * k. */
glint_result glint__camera_setup(camera *c, const glint_render_desc *d, int width, int height,
                                 int k, glint_error *err);
/* The same with the mesh's bounds (glint_mesh_bounds) given. */
glint_result glint__camera_setup_bounds(camera *c, const glint_render_desc *d, int width,
                                        int height, int k, glint_vec3 centre, double radius,
                                        glint_error *err);

/* The lights, material and lobe of a description, resolved: defaults
 * filled in, directions made unit, one exponent and scale per group (n
 * for the groups that set none). */
glint_result glint__shading_setup(shading *sh, const camera *c, const glint_render_desc *d,
                                  double n, glint_error *err);

#endif
