/* Private to src/render: the double-precision vector arithmetic that the
 * meshes, the scenes, the camera and the rasterizer share, all inline so
 * that the per-vertex loops pay no calls. */
#ifndef GLINT_RENDER_VEC3_H
#define GLINT_RENDER_VEC3_H

#include <math.h>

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

/* a at unit length; a itself when its length is 0 (or NaN). For vectors
 * known to be finite: the camera's axes, the default light. */
static inline glint_vec3 glint__v3_unit(glint_vec3 a)
{
    double l = glint__v3_length(a);
    return l > 0.0 ? glint__v3_scale(a, 1.0 / l) : a;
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

#endif
