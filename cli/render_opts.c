/* The scene options of glint render and glint compare, loading the scene,
 * and writing frames. */
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../src/image/image.h"
#include "render_cli.h"

int cli_ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

static int parse_light(const cli_command *cmd, const char *opt, const char *s, glint_light *out)
{
    glint_light l = {0};
    const char *p;
    if (strncmp(s, "dir:", 4) == 0) {
        l.kind = GLINT_LIGHT_DIRECTIONAL;
        p = s + 4;
    } else if (strncmp(s, "point:", 6) == 0) {
        l.kind = GLINT_LIGHT_POINT;
        p = s + 6;
    } else {
        return cli_usage_error(cmd, "%s %s: expected dir:X,Y,Z or point:X,Y,Z", opt, s);
    }
    char part[3][96] = {"", "", ""};
    int parts = 0;
    for (const char *q = p; parts < 3;) {
        const char *colon = strchr(q, ':');
        size_t len = colon ? (size_t)(colon - q) : strlen(q);
        if (len >= sizeof part[0])
            return cli_usage_error(cmd, "%s %s: too long", opt, s);
        memcpy(part[parts], q, len);
        part[parts][len] = '\0';
        parts++;
        if (!colon)
            break;
        q = colon + 1;
        if (parts == 3)
            return cli_usage_error(cmd, "%s %s: at most KIND:X,Y,Z:R,G,B:I", opt, s);
    }
    double v[3];
    if (cli_parse_tuple(cmd, opt, part[0], v, 3))
        return CLI_EXIT_USAGE;
    l.v = (glint_vec3){v[0], v[1], v[2]};
    if (l.kind == GLINT_LIGHT_DIRECTIONAL && v[0] == 0 && v[1] == 0 && v[2] == 0)
        return cli_usage_error(cmd, "%s %s: a direction of length 0", opt, s);
    if (parts > 1) {
        if (cli_parse_tuple(cmd, opt, part[1], v, 3))
            return CLI_EXIT_USAGE;
        if (v[0] < 0 || v[1] < 0 || v[2] < 0 || (v[0] == 0 && v[1] == 0 && v[2] == 0))
            return cli_usage_error(cmd, "%s %s: the colour must be >= 0 and not all 0", opt, s);
        l.color = (glint_vec3){v[0], v[1], v[2]};
    }
    if (parts > 2) {
        if (cli_parse_tuple(cmd, opt, part[2], v, 1))
            return CLI_EXIT_USAGE;
        if (!(v[0] > 0))
            return cli_usage_error(cmd, "%s %s: the intensity must be > 0", opt, s);
        l.intensity = v[0];
    }
    *out = l;
    return 0;
}

static int parse_colour(const cli_command *cmd, const char *opt, const char *s, glint_vec3 *out)
{
    double v[3];
    if (cli_parse_tuple(cmd, opt, s, v, 3))
        return CLI_EXIT_USAGE;
    if (v[0] < 0 || v[1] < 0 || v[2] < 0)
        return cli_usage_error(cmd, "%s %s: colours must be >= 0", opt, s);
    *out = (glint_vec3){v[0], v[1], v[2]};
    return 0;
}

void cli_render_progress(size_t done, size_t total, void *ctx)
{
    cli_progress *bar = ctx;
    bar->total = total;
    cli_progress_update(bar, done);
}

int cli_parse_max_triangles(const cli_command *cmd, const cli_match *m, glint_render_desc *d)
{
    const char *s = m->value;
    unsigned long long v = 0;
    size_t digits = strspn(s, "0123456789");
    if (digits > 0 && digits <= 10 && s[digits] == '\0')
        v = strtoull(s, NULL, 10);
    if (v < 1 || v > UINT32_MAX)
        return cli_usage_error(cmd, "%s %s: a whole number of triangles from 1 to %u", m->name, s,
                               (unsigned)UINT32_MAX);
    d->max_triangles = (size_t)v;
    return 0;
}

int cli_render_options(const cli_command *cmd, int id, const cli_match *m, glint_render_desc *d,
                       const char **mesh_name, const char **pfm)
{
    double v[3];
    switch (id) {
    case OPT_N:
        if (cli_parse_number(cmd, m->name, m->value, &v[0]))
            return CLI_EXIT_USAGE;
        {
            glint_error err;
            if (glint_lobe_check_exponent_f32(v[0], &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s %s: %s", m->name, m->value, err.message);
        }
        d->n = v[0];
        return 0;
    case OPT_SIZE:
        return cli_parse_size(cmd, m->name, m->value, 1, GLINT_RENDER_MAX_SIZE, &d->width,
                              &d->height);
    case OPT_CAMERA:
        if (cli_parse_tuple(cmd, m->name, m->value, v, 3))
            return CLI_EXIT_USAGE;
        if (!(v[2] > 0))
            return cli_usage_error(cmd, "%s %s: the distance must be > 0", m->name, m->value);
        d->camera_set = 1;
        d->azimuth_deg = v[0];
        d->elevation_deg = v[1];
        d->distance = v[2];
        return 0;
    case OPT_FOV:
        if (cli_parse_number(cmd, m->name, m->value, &v[0]))
            return CLI_EXIT_USAGE;
        if (!(v[0] > 0 && v[0] < 180))
            return cli_usage_error(cmd, "%s %s: must be between 0 and 180 degrees", m->name,
                                   m->value);
        d->fov_deg = v[0];
        return 0;
    case OPT_LIGHT:
        if (d->light_count == GLINT_RENDER_MAX_LIGHTS)
            return cli_usage_error(cmd, "%s: at most %d lights", m->name, GLINT_RENDER_MAX_LIGHTS);
        if (parse_light(cmd, m->name, m->value, &d->lights[d->light_count]))
            return CLI_EXIT_USAGE;
        d->light_count++;
        return 0;
    case OPT_DIFFUSE:
    case OPT_SPECULAR:
    case OPT_AMBIENT:
        if (!d->material_set) {
            d->material_set = 1;
            d->diffuse = (glint_vec3){0.5, 0.12, 0.08};
            d->specular = (glint_vec3){1, 1, 1};
            d->ambient = 0.04;
        }
        if (id == OPT_AMBIENT) {
            if (cli_parse_number(cmd, m->name, m->value, &v[0]))
                return CLI_EXIT_USAGE;
            if (!(v[0] >= 0 && v[0] <= 1))
                return cli_usage_error(cmd, "%s %s: must be from 0 to 1", m->name, m->value);
            d->ambient = v[0];
            return 0;
        }
        return parse_colour(cmd, m->name, m->value, id == OPT_DIFFUSE ? &d->diffuse : &d->specular);
    case OPT_GEOMETRY:
        if (strcmp(m->value, "blinn") == 0)
            d->geometry = GLINT_GEOMETRY_BLINN;
        else if (strcmp(m->value, "phong") == 0)
            d->geometry = GLINT_GEOMETRY_PHONG;
        else
            return cli_usage_error(cmd, "%s: unknown geometry '%s' (valid: blinn, phong)", m->name,
                                   m->value);
        return 0;
    case OPT_NORMALIZE: d->normalize = 1; return 0;
    case OPT_SSAA:
        if (cli_parse_number(cmd, m->name, m->value, &v[0]))
            return CLI_EXIT_USAGE;
        if (!(v[0] >= 1 && v[0] <= 8) || v[0] != (double)(int)v[0])
            return cli_usage_error(cmd, "%s %s: a whole number from 1 to 8", m->name, m->value);
        d->ssaa = (int)v[0];
        return 0;
    case OPT_THREADS:
        if (cli_parse_threads(cmd, m->name, m->value, &v[0]))
            return CLI_EXIT_USAGE;
        d->threads = (unsigned)v[0];
        return 0;
    case OPT_MAX_TRIANGLES: return cli_parse_max_triangles(cmd, m, d);
    case OPT_PFM:
        if (!cli_ends_with(m->value, ".pfm"))
            return cli_usage_error(cmd, "%s %s: the file must end in .pfm", m->name, m->value);
        *pfm = m->value;
        return 0;
    case CLI_POSITIONAL:
        if (*mesh_name)
            return cli_usage_error(cmd, "unexpected argument '%s' (one scene or mesh file)",
                                   m->value);
        *mesh_name = m->value;
        return 0;
    }
    return cli_usage_error(cmd, "unexpected option %s", m->name);
}

int cli_load_mesh(const cli_command *cmd, const char *name, size_t max_triangles, glint_mesh *mesh)
{
    glint_error err;
    size_t max = max_triangles ? max_triangles : GLINT_MESH_MAX_TRIANGLES;
    if (!glint_scene_exists(name)) {
        if (glint_mesh_load_max(name, max, mesh, &err) != GLINT_OK)
            return cli_fail(cmd, "%s", err.message);
        return 0;
    }
    if (glint_scene_build(name, mesh, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    if (mesh->triangle_count > max) {
        size_t count = mesh->triangle_count;
        glint_mesh_free(mesh);
        return cli_fail(cmd, "scene '%s' has %zu triangles, more than the limit of %zu (--max-triangles)",
                        name, count, max);
    }
    return 0;
}

void cli_label_frame(const glint_render_desc *d, uint8_t *rgb8, int width, int height)
{
    const glint_mesh *mesh = d->mesh;
    const char *text[GLINT_MESH_MAX_GROUPS];
    double x[GLINT_MESH_MAX_GROUPS], y[GLINT_MESH_MAX_GROUPS];
    size_t count = 0;
    for (size_t g = 0; g < mesh->group_count && g < GLINT_MESH_MAX_GROUPS; g++) {
        if (!mesh->group[g].label[0])
            continue;
        if (glint_render_project(d, mesh->group[g].label_at, &x[count], &y[count], NULL) !=
            GLINT_OK)
            continue;
        text[count++] = mesh->group[g].label;
    }
    /* A size that reads at small and large images alike. */
    double font = height / 28.0 < 9 ? 9 : height / 28.0;
    glint_image_draw_labels(rgb8, width, height, text, x, y, count, font);
}

int cli_write_frame(const cli_command *cmd, const glint_frame *frame, const glint_render_desc *d,
                    const char *png, const char *pfm)
{
    glint_error err;
    size_t bytes = 3 * (size_t)frame->width * (size_t)frame->height;
    uint8_t *rgb8 = malloc(bytes);
    if (!rgb8)
        return cli_fail(cmd, "out of memory");
    glint_image_encode_srgb(frame->rgb, frame->width, frame->height, rgb8);
    cli_label_frame(d, rgb8, frame->width, frame->height);
    glint_result r = glint_image_write_png(png, frame->width, frame->height, rgb8, &err);
    free(rgb8);
    if (r == GLINT_OK && pfm)
        r = glint_image_write_pfm(pfm, frame->width, frame->height, frame->rgb, &err);
    return r == GLINT_OK ? 0 : cli_fail(cmd, "%s", err.message);
}
