/* The camera of a render description, its view-projection matrix and
 * projection of points, and the lights, material and lobe exponents a
 * frame is shaded with. No threads and no SIMD here: the rasterizer
 * (raster.c) calls these once a frame, and builds that have neither
 * (WebAssembly) get the same camera and lighting from them. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "camera_internal.h"
#include "glint/analysis.h"
#include "render.h"

#define PI 3.14159265358979323846

/* A direction given by the caller: any finite nonzero vector, however
 * long or short. Divided by its largest component first (exactly 1 there),
 * so that the squares neither overflow (1e300) nor underflow (1e-320).
 * Returns 0 for a zero or non-finite vector. */
static int normalize_direction(glint_vec3 a, glint_vec3 *out)
{
    double m = fmax(fabs(a.x), fmax(fabs(a.y), fabs(a.z)));
    if (!(m > 0.0) || !isfinite(m) || !isfinite(a.x + a.y + a.z))
        return 0;
    *out = glint__v3_unit(glint__v3(a.x / m, a.y / m, a.z / m));
    return 1;
}

/* ---- setup ---- */

glint_render_desc glint_render_desc_resolved(const glint_render_desc *desc)
{
    glint_render_desc d = *desc;
    if (!d.width)
        d.width = GLINT_RENDER_DEFAULT_WIDTH;
    if (!d.height)
        d.height = GLINT_RENDER_DEFAULT_HEIGHT;
    if (d.n == 0.0)
        d.n = GLINT_RENDER_DEFAULT_N;
    if (!d.camera_set) {
        d.camera_set = 1;
        d.azimuth_deg = GLINT_RENDER_DEFAULT_AZIMUTH;
        d.elevation_deg = GLINT_RENDER_DEFAULT_ELEVATION;
        d.distance = GLINT_RENDER_DEFAULT_DISTANCE;
    }
    if (d.fov_deg == 0.0)
        d.fov_deg = GLINT_RENDER_DEFAULT_FOV;
    if (!d.material_set) {
        d.material_set = 1;
        d.diffuse = glint__v3(GLINT_RENDER_DEFAULT_DIFFUSE_R, GLINT_RENDER_DEFAULT_DIFFUSE_G,
                              GLINT_RENDER_DEFAULT_DIFFUSE_B);
        d.specular = glint__v3(GLINT_RENDER_DEFAULT_SPECULAR, GLINT_RENDER_DEFAULT_SPECULAR,
                               GLINT_RENDER_DEFAULT_SPECULAR);
        d.ambient = GLINT_RENDER_DEFAULT_AMBIENT;
    }
    if (!d.ssaa)
        d.ssaa = 1;
    return d;
}

/* v in the fewest digits that read back as v (10000.000000000002 is not
 * 10000), for the messages. */
typedef struct number_text {
    char s[32];
} number_text;

static number_text text_of(double v)
{
    number_text t;
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(t.s, sizeof t.s, "%.*g", digits, v);
        if (strtod(t.s, NULL) == v)
            break;
    }
    return t;
}

/* GLINT_ERR_DOMAIN naming `what` unless each component of v is from 0
 * to GLINT_RENDER_COLOUR_MAX. */
static glint_result check_colour(const char *what, glint_vec3 v, glint_error *err)
{
    const double max = GLINT_RENDER_COLOUR_MAX;
    if (v.x >= 0.0 && v.x <= max && v.y >= 0.0 && v.y <= max && v.z >= 0.0 && v.z <= max)
        return GLINT_OK;
    return glint__fail(err, GLINT_ERR_DOMAIN, "%s %s,%s,%s: each component must be from 0 to %g",
                       what, text_of(v.x).s, text_of(v.y).s, text_of(v.z).s, max);
}

glint_result glint__render_check(const glint_render_desc *d, glint_error *err)
{
    if (d->width < 1 || d->height < 1 || d->width > GLINT_RENDER_MAX_SIZE ||
        d->height > GLINT_RENDER_MAX_SIZE)
        return glint__fail(err, GLINT_ERR_DOMAIN, "image size %dx%d: each side must be 1 to %d",
                           d->width, d->height, GLINT_RENDER_MAX_SIZE);
    size_t lights = d->light_count < GLINT_RENDER_MAX_LIGHTS ? d->light_count
                                                             : GLINT_RENDER_MAX_LIGHTS;
    glint_result r;
    for (size_t i = 0; i < lights; i++) {
        const glint_light *l = &d->lights[i];
        char what[32];
        snprintf(what, sizeof what, "light %zu: colour", i + 1);
        if ((r = check_colour(what, l->color, err)) != GLINT_OK)
            return r;
        if (!(l->intensity >= 0.0 && l->intensity <= GLINT_RENDER_INTENSITY_MAX))
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "light %zu: intensity %s: it must be > 0 and at most %g", i + 1,
                               text_of(l->intensity).s, GLINT_RENDER_INTENSITY_MAX);
        const double max = GLINT_RENDER_POSITION_MAX;
        if (l->kind == GLINT_LIGHT_POINT &&
            !(fabs(l->v.x) <= max && fabs(l->v.y) <= max && fabs(l->v.z) <= max))
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "light %zu: position %s,%s,%s: each coordinate must be within +-%g",
                               i + 1, text_of(l->v.x).s, text_of(l->v.y).s, text_of(l->v.z).s,
                               max);
    }
    if ((r = check_colour("diffuse colour", d->diffuse, err)) != GLINT_OK ||
        (r = check_colour("specular colour", d->specular, err)) != GLINT_OK)
        return r;
    if (!(d->ambient >= 0.0 && d->ambient <= 1.0))
        return glint__fail(err, GLINT_ERR_DOMAIN, "ambient %s: it must be from 0 to 1",
                           text_of(d->ambient).s);
    return GLINT_OK;
}

/* The camera of a description (sizes already checked). */
glint_result glint__camera_setup(camera *c, const glint_render_desc *d, int width, int height,
                                 int k, glint_error *err)
{
    glint_vec3 centre;
    double radius;
    glint_mesh_bounds(d->mesh, &centre, &radius);
    return glint__camera_setup_bounds(c, d, width, height, k, centre, radius, err);
}

glint_result glint__camera_setup_bounds(camera *c, const glint_render_desc *d, int width,
                                        int height, int k, glint_vec3 centre, double radius,
                                        glint_error *err)
{
    double az = d->azimuth_deg, el = d->elevation_deg;
    /* any finite azimuth: fmod is exact, so 390 and 30 give the same bits */
    if (isfinite(az))
        az = fmod(az, 360.0);
    double dist = d->distance, fov = d->fov_deg;
    if (!isfinite(az) || !isfinite(el) || !(dist > 0.0) || !isfinite(dist))
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "camera %g,%g,%g: the angles must be finite and the distance > 0", az,
                           el, dist);
    if (!(fov > 0.0 && fov < 180.0))
        return glint__fail(err, GLINT_ERR_DOMAIN, "field of view %g: it must be in (0, 180)", fov);
    if (fabs(el) >= 90.0)
        el = el > 0 ? 89.999 : -89.999;
    double a = az * PI / 180.0, e = el * PI / 180.0;
    glint_vec3 towards_eye = glint__v3(cos(e) * sin(a), sin(e), cos(e) * cos(a));
    c->eye = glint__v3_add(centre, glint__v3_scale(towards_eye, dist * radius));
    c->forward = glint__v3_unit(glint__v3_sub(centre, c->eye));
    c->right = glint__v3_unit(glint__v3_cross(c->forward, glint__v3(0, 1, 0)));
    c->up = glint__v3_cross(c->right, c->forward);
    c->width = width * k;
    c->height = height * k;
    c->focal = 0.5 * c->height / tan(0.5 * fov * PI / 180.0);
    c->near = fmax(1e-4 * radius, 0.5 * (dist - 1.0) * radius);
    return GLINT_OK;
}

/* The camera of a description given to a public function, one pixel a
 * sample; *resolved: the description with its defaults. */
/* The camera of d; bounds: its mesh's bounding sphere when the caller
 * has it, NULL to find it. */
static glint_result public_camera_of(const glint_render_desc *d, const glint_vec3 *centre,
                                     const double *radius, camera *c,
                                     glint_render_desc *resolved, glint_error *err)
{
    if (!d || !d->mesh || !d->mesh->positions || !d->mesh->vertex_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no mesh");
    *resolved = glint_render_desc_resolved(d);
    glint_result r = glint__render_check(resolved, err);
    if (r != GLINT_OK)
        return r;
    if (centre)
        return glint__camera_setup_bounds(c, resolved, resolved->width, resolved->height, 1,
                                          *centre, *radius, err);
    return glint__camera_setup(c, resolved, resolved->width, resolved->height, 1, err);
}

static glint_result public_camera(const glint_render_desc *d, camera *c,
                                  glint_render_desc *resolved, glint_error *err)
{
    return public_camera_of(d, NULL, NULL, c, resolved, err);
}

glint_result glint_render_view_projection(const glint_render_desc *d, float out[16],
                                          glint_vec3 *eye, glint_error *err)
{
    camera c;
    glint_render_desc rd;
    glint_result r = public_camera(d, &c, &rd, err);
    if (r != GLINT_OK)
        return r;
    int height = c.height, width = c.width;
    glint_vec3 centre;
    double radius;
    glint_mesh_bounds(d->mesh, &centre, &radius);
    double dist = sqrt(glint__v3_dot(glint__v3_sub(c.eye, centre), glint__v3_sub(c.eye, centre)));
    double near = c.near, far = dist + 2.0 * radius;
    double f = 2.0 * c.focal / height, aspect = (double)width / height;
    /* view: rows right, up, -forward; then the perspective projection */
    const glint_vec3 rows[3] = {c.right, c.up, glint__v3_scale(c.forward, -1.0)};
    double view[4][4] = {{0}};
    for (int i = 0; i < 3; i++) {
        view[i][0] = rows[i].x;
        view[i][1] = rows[i].y;
        view[i][2] = rows[i].z;
        view[i][3] = -glint__v3_dot(rows[i], c.eye);
    }
    view[3][3] = 1.0;
    double proj[4][4] = {{f / aspect, 0, 0, 0},
                         {0, f, 0, 0},
                         {0, 0, (far + near) / (near - far), 2.0 * far * near / (near - far)},
                         {0, 0, -1, 0}};
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++) {
            double v = 0;
            for (int k = 0; k < 4; k++)
                v += proj[row][k] * view[k][col];
            out[col * 4 + row] = (float)v; /* column-major, as OpenGL takes it */
        }
    if (eye)
        *eye = c.eye;
    return GLINT_OK;
}

glint_result glint_render_project(const glint_render_desc *d, glint_vec3 p, double *x, double *y,
                                  glint_error *err)
{
    int ok;
    glint_result r = glint_render_project_points(d, &p, 1, x, y, &ok, err);
    if (r == GLINT_OK && !ok)
        return glint__fail(err, GLINT_ERR_DOMAIN, "the point is behind the camera");
    return r;
}

static glint_result project_points(const glint_render_desc *d, const glint_vec3 *centre,
                                   const double *radius, const glint_vec3 *p, size_t count,
                                   double *x, double *y, int *ok, glint_error *err)
{
    camera c;
    glint_render_desc rd;
    glint_result r = public_camera_of(d, centre, radius, &c, &rd, err);
    if (r != GLINT_OK)
        return r;
    for (size_t i = 0; i < count; i++) {
        double vx, vy, vz;
        view_of(&c, p[i], &vx, &vy, &vz);
        ok[i] = vz > 0.0;
        if (ok[i]) {
            x[i] = 0.5 * c.width + c.focal * vx / vz;
            y[i] = 0.5 * c.height - c.focal * vy / vz;
        }
    }
    return GLINT_OK;
}

glint_result glint_render_project_points(const glint_render_desc *d, const glint_vec3 *p,
                                         size_t count, double *x, double *y, int *ok,
                                         glint_error *err)
{
    return project_points(d, NULL, NULL, p, count, x, y, ok, err);
}

glint_result glint_render_project_points_framed(const glint_render_desc *d, glint_vec3 centre,
                                                double radius, const glint_vec3 *p, size_t count,
                                                double *x, double *y, int *ok, glint_error *err)
{
    return project_points(d, &centre, &radius, p, count, x, y, ok, err);
}


/* The lights, material and lobe of a description, resolved: defaults
 * filled in, directions made unit, one exponent and scale per group. */
glint_result glint__shading_setup(shading *sh, const camera *c, const glint_render_desc *d,
                                  glint_error *err)
{
    sh->model = d->model ? d->model : glint_model_reference();
    sh->geometry = d->geometry;
    sh->light_count = d->light_count;
    if (d->light_count > GLINT_RENDER_MAX_LIGHTS)
        return glint__fail(err, GLINT_ERR_DOMAIN, "%zu lights: at most %d", d->light_count,
                           GLINT_RENDER_MAX_LIGHTS);
    for (size_t i = 0; i < d->light_count; i++) {
        glint_light l = d->lights[i];
        if (l.color.x == 0 && l.color.y == 0 && l.color.z == 0)
            l.color = glint__v3(1, 1, 1);
        if (l.intensity == 0)
            l.intensity = 1;
        if (l.kind == GLINT_LIGHT_DIRECTIONAL && !normalize_direction(l.v, &l.v))
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "light %zu: direction %g,%g,%g: it must be finite and not 0", i + 1,
                               l.v.x, l.v.y, l.v.z);
        sh->lights[i] = l;
    }
    if (!sh->light_count) {
        glint_light l = {
            .kind = GLINT_LIGHT_DIRECTIONAL, .color = glint__v3(1, 1, 1), .intensity = 1};
        glint_vec3 left_up = glint__v3_add(glint__v3_scale(c->right, -0.45),
                                           glint__v3_scale(c->up, 0.6));
        l.v = glint__v3_unit(glint__v3_add(left_up, glint__v3_scale(c->forward, -0.65)));
        sh->lights[0] = l;
        sh->light_count = 1;
    }
    sh->diffuse = d->diffuse;
    sh->specular = d->specular;
    sh->ambient = d->ambient;
    const glint_mesh *mesh = d->mesh;
    glint_result r;
    sh->group_count = mesh->group_count ? mesh->group_count : 1;
    for (size_t g = 0; g < sh->group_count; g++) {
        double gn = mesh->group_count && mesh->group[g].n > 0 ? mesh->group[g].n : d->n;
        sh->group_n[g] = (float)gn;
        sh->group_scale[g] = 1.0;
        /* a lobe that is inf or NaN somewhere would shade black or white
         * without saying why: refused, naming where */
        if ((r = glint_model_check_finite(sh->model, gn, err)) != GLINT_OK)
            return r;
        if (d->normalize) {
            glint_metrics m;
            if ((r = glint_metrics_compute(sh->model, gn, &m, err)) != GLINT_OK)
                return r;
            sh->group_scale[g] = 1.0 / m.energy_ratio;
        }
    }

    return GLINT_OK;
}

glint_result glint_render_lighting_of(const glint_render_desc *d, glint_render_lighting *out,
                                      glint_error *err)
{
    camera c;
    glint_render_desc rd;
    glint_result r = public_camera(d, &c, &rd, err);
    if (r != GLINT_OK)
        return r;
    shading sh;
    memset(&sh, 0, sizeof sh);
    if ((r = glint__shading_setup(&sh, &c, &rd, err)) != GLINT_OK)
        return r;
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < sh.light_count; i++)
        out->lights[i] = sh.lights[i];
    out->light_count = sh.light_count;
    out->diffuse = sh.diffuse;
    out->specular = sh.specular;
    out->ambient = sh.ambient;
    out->geometry = sh.geometry;
    out->group_count = sh.group_count;
    for (size_t g = 0; g < sh.group_count; g++) {
        out->n[g] = sh.group_n[g];
        out->lobe_scale[g] = sh.group_scale[g];
    }
    return GLINT_OK;
}
