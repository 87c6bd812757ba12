/* Private to src/render: the camera and the shading of a description,
 * resolved once for a frame, and the checks of its ranges. Kept apart
 * from the rasterizer (threads, SIMD) so that the camera matrix and the
 * lighting build anywhere the lobe layer builds, WebAssembly included. */
#ifndef GLINT_RENDER_CAMERA_INTERNAL_H
#define GLINT_RENDER_CAMERA_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "glint/result.h"
#include "render.h"
#include "vec3.h"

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
    glint_vec3 d = glint__v3_sub(p, c->eye);
    *x = glint__v3_dot(d, c->right);
    *y = glint__v3_dot(d, c->up);
    *z = glint__v3_dot(d, c->forward);
}

/* Checks the ranges of a resolved description's size, lights' colours,
 * intensities and positions, and material (GLINT_ERR_DOMAIN, naming the
 * field and its value). */
glint_result glint__render_check(const glint_render_desc *d, glint_error *err);

/* The camera of a description whose defaults are filled in
 * (glint_render_desc_resolved) and whose sizes are checked: a sample grid
 * of width * k by height * k. */
glint_result glint__camera_setup(camera *c, const glint_render_desc *d, int width, int height,
                                 int k, glint_error *err);
/* The same with the mesh's bounds (glint_mesh_bounds) given. */
glint_result glint__camera_setup_bounds(camera *c, const glint_render_desc *d, int width,
                                        int height, int k, glint_vec3 centre, double radius,
                                        glint_error *err);

/* The lights, material and lobe of a resolved description: the default
 * light placed, directions made unit, one exponent and scale per group
 * (d->n for the groups that set none). */
glint_result glint__shading_setup(shading *sh, const camera *c, const glint_render_desc *d,
                                  glint_error *err);

#endif
