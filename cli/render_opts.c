/* The scene options of glint render and glint compare, loading the scene,
 * and writing frames. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <pthread.h>
#include <stdatomic.h>

#include "../src/bench/bench.h"
#include "../src/common/text.h"
#include "../src/image/image.h"
#include "../src/io/atomic.h"
#include "render_cli.h"

/* A direction of any finite length made unit: scaled by its largest
 * component first, so that neither 1e300 (whose square overflows) nor
 * 1e-320 (whose square underflows) is lost. 0 when it is all zeros. */
static int unit_direction(const double v[3], glint_vec3 *out)
{
    double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
    if (!(m > 0))
        return 0;
    double x = v[0] / m, y = v[1] / m, z = v[2] / m;
    double len = sqrt(x * x + y * y + z * z); /* 1 to sqrt(3): no overflow */
    *out = (glint_vec3){x / len, y / len, z / len};
    return 1;
}

/* "R,G,B" (part of the value `whole`), each from 0 to CLI_COLOUR_MAX. */
static int parse_colour_values(const cli_command *cmd, const char *opt, const char *whole,
                               const char *s, double v[3])
{
    if (cli_read_tuple(s, v, 3))
        return cli_usage_error(cmd, "%s %s: the colour '%s' is not 3 finite numbers R,G,B", opt,
                               whole, s);
    for (int i = 0; i < 3; i++)
        if (!(v[i] >= 0 && v[i] <= CLI_COLOUR_MAX))
            return cli_usage_error(cmd, "%s %s: each colour component must be from 0 to %g", opt,
                                   whole, CLI_COLOUR_MAX);
    return 0;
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
            return cli_usage_error(cmd, "%s %s: a part longer than %zu characters", opt, s,
                                   sizeof part[0] - 1);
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
    if (cli_read_tuple(part[0], v, 3))
        return cli_usage_error(cmd, "%s %s: '%s' is not 3 finite numbers X,Y,Z", opt, s, part[0]);
    if (l.kind == GLINT_LIGHT_DIRECTIONAL) {
        if (!unit_direction(v, &l.v))
            return cli_usage_error(cmd, "%s %s: a direction of length 0", opt, s);
    } else {
        for (int i = 0; i < 3; i++)
            if (!(fabs(v[i]) <= CLI_POSITION_MAX))
                return cli_usage_error(cmd, "%s %s: each coordinate must be within +-%g", opt, s,
                                       CLI_POSITION_MAX);
        l.v = (glint_vec3){v[0], v[1], v[2]};
    }
    if (parts > 1) {
        if (parse_colour_values(cmd, opt, s, part[1], v))
            return CLI_EXIT_USAGE;
        if (v[0] == 0 && v[1] == 0 && v[2] == 0)
            return cli_usage_error(cmd, "%s %s: the colour must not be all 0", opt, s);
        l.color = (glint_vec3){v[0], v[1], v[2]};
    }
    if (parts > 2) {
        if (cli_read_tuple(part[2], v, 1) || !(v[0] > 0 && v[0] <= CLI_INTENSITY_MAX))
            return cli_usage_error(cmd, "%s %s: the intensity must be > 0 and at most %g", opt, s,
                                   CLI_INTENSITY_MAX);
        l.intensity = v[0];
    }
    *out = l;
    return 0;
}

static int parse_colour(const cli_command *cmd, const char *opt, const char *s, glint_vec3 *out)
{
    double v[3];
    if (parse_colour_values(cmd, opt, s, s, v))
        return CLI_EXIT_USAGE;
    *out = (glint_vec3){v[0], v[1], v[2]};
    return 0;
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
        if (!(v[1] >= -90 && v[1] <= 90))
            return cli_usage_error(cmd, "%s %s: the elevation must be from -90 to 90 degrees",
                                   m->name, m->value);
        if (!(v[2] > 0))
            return cli_usage_error(cmd, "%s %s: the distance must be > 0", m->name, m->value);
        if (!(v[2] <= CLI_CAMERA_DISTANCE_MAX))
            return cli_usage_error(cmd, "%s %s: the distance must be at most %g bounding radii",
                                   m->name, m->value, CLI_CAMERA_DISTANCE_MAX);
        d->camera_set = 1;
        /* any azimuth: reduced exactly (fmod), so that degrees to radians
         * cannot overflow */
        d->azimuth_deg = fmod(v[0], 360.0);
        d->elevation_deg = v[1];
        d->distance = v[2];
        return 0;
    case OPT_FOV:
        if (cli_parse_number(cmd, m->name, m->value, &v[0]))
            return CLI_EXIT_USAGE;
        if (!(v[0] >= CLI_FOV_MIN && v[0] <= CLI_FOV_MAX))
            return cli_usage_error(cmd, "%s %s: must be from %g to %g degrees", m->name, m->value,
                                   CLI_FOV_MIN, CLI_FOV_MAX);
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
        if (!d->material_set) { /* the defaults, for the parts not given */
            glint_render_desc defaults = {0};
            defaults = glint_render_desc_resolved(&defaults);
            d->material_set = 1;
            d->diffuse = defaults.diffuse;
            d->specular = defaults.specular;
            d->ambient = defaults.ambient;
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
    case OPT_GEOMETRY: {
        static const cli_choice geometries[] = {
            {"blinn", GLINT_GEOMETRY_BLINN}, {"phong", GLINT_GEOMETRY_PHONG}, {NULL, 0}};
        int geometry;
        if (cli_parse_choice(cmd, m->name, m->value, "geometry", geometries, &geometry))
            return CLI_EXIT_USAGE;
        d->geometry = (glint_geometry)geometry;
        return 0;
    }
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
        if (!glint__ends_with_nocase(m->value, ".pfm"))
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

int cli_render_parse(const cli_command *cmd, int argc, char **argv, cli_models *models,
                     const char *output_what, cli_render_own_fn own, void *ctx,
                     cli_render_args *a)
{
    cli_parser p;
    cli_match m;
    int status;
    snprintf(a->n_opt, sizeof a->n_opt, "-n");
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        if (id == CLI_HELP)
            return CLI_EXIT_OK;
        if (id == CLI_ERROR)
            return CLI_EXIT_USAGE;
        if (own && (status = own(cmd, id, &m, ctx)) >= 0) {
            if (status)
                return status;
            continue;
        }
        if (id == OPT_OUTPUT) {
            if (!glint__ends_with_nocase(m.value, ".png"))
                return cli_usage_error(cmd, "%s %s: the %s must end in .png", m.name, m.value,
                                       output_what);
            a->output = m.value;
            continue;
        }
        if (id == CLI_OPT_FIXED) {
            if ((status = cli_fixed_take(cmd, &a->fx, &m)) != 0)
                return status;
            continue;
        }
        if (id == OPT_N)
            snprintf(a->n_opt, sizeof a->n_opt, "%s", m.name);
        if ((status = cli_render_options(cmd, id, &m, &a->d, &a->mesh_name, &a->pfm)) != 0)
            return status;
    }
    if (!a->output)
        return cli_usage_error(cmd, "missing -o FILE.png");
    if (!a->mesh_name)
        a->mesh_name = "teapot";
    return CLI_RENDER_GO_ON;
}

int cli_load_mesh(const cli_command *cmd, const char *name, size_t max_triangles, glint_mesh *mesh)
{
    glint_error err;
    size_t max = max_triangles ? max_triangles : GLINT_MESH_MAX_TRIANGLES;
    if (!glint_bench_scene_exists(name)) {
        if (glint_mesh_load_max(name, max, mesh, &err) != GLINT_OK)
            return cli_fail(cmd, "%s", err.message);
        return 0;
    }
    /* the built-in scenes and the benchmark's sphere-1m, which glint bench
     * --only command runs as a user would */
    if (glint_bench_scene(name, mesh, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    if (mesh->triangle_count > max) {
        size_t count = mesh->triangle_count;
        glint_mesh_free(mesh);
        return cli_fail(cmd, "scene '%s' has %zu triangles, more than the limit of %zu (--max-triangles)",
                        name, count, max);
    }
    return 0;
}

int cli_check_outputs(const cli_command *cmd, const char *png, const char *pfm)
{
    glint_error err;
    const char *path[2] = {png, pfm};
    for (int i = 0; i < 2; i++)
        if (path[i] && glint_atomic_check(path[i], &err) != GLINT_OK)
            return cli_fail(cmd, "%s", err.message);
    return 0;
}

struct cli_warmup {
    pthread_t thread;
    double font_px;
    volatile uint8_t *bytes;
    size_t size;
    atomic_int stop;
};

static void *warmup_thread(void *arg)
{
    cli_warmup *w = arg;
    if (w->font_px > 0)
        glint_image_fonts_prepare(w->font_px);
    /* one write a page (a huge page takes its whole 2 MiB at the first),
     * until the caller is ready: the stop flag looked at every 2 MiB */
    for (size_t at = 0; at < w->size; at += 4096)
        if (at % ((size_t)2 << 20) || !atomic_load_explicit(&w->stop, memory_order_relaxed))
            w->bytes[at] = 0;
        else
            break;
    return NULL;
}

cli_warmup *cli_warmup_start(double font_px, void *bytes, size_t size)
{
    if (!(font_px > 0) && !(bytes && size))
        return NULL;
    cli_warmup *w = malloc(sizeof *w);
    if (!w)
        return NULL;
    *w = (cli_warmup){.font_px = font_px, .bytes = bytes, .size = bytes ? size : 0};
    atomic_init(&w->stop, 0);
    if (pthread_create(&w->thread, NULL, warmup_thread, w) != 0) {
        free(w);
        return NULL;
    }
    return w;
}

void cli_warmup_wait(cli_warmup *w)
{
    if (!w)
        return;
    atomic_store_explicit(&w->stop, 1, memory_order_relaxed);
    pthread_join(w->thread, NULL);
    free(w);
}

int cli_write_frame(const cli_command *cmd, const glint_frame *frame, const glint_render_desc *d,
                    uint8_t *srgb, const char *png, const char *pfm)
{
    glint_error err;
    size_t values = 3 * (size_t)frame->width * (size_t)frame->height, bad = SIZE_MAX;
    float bad_value = 0.0f;
    if (srgb) { /* the render made the bytes, and noted the first value not finite */
        bad = frame->nonfinite_index;
        bad_value = frame->nonfinite_value;
    } else {
        for (size_t i = 0; i < values && bad == SIZE_MAX; i++)
            if (!isfinite(frame->rgb[i]))
                bad = i, bad_value = frame->rgb[i];
    }
    if (bad != SIZE_MAX)
        return cli_fail(cmd, "pixel (%zu, %zu) is %g: the colours and intensities overflow "
                             "a float; make them smaller",
                        bad / 3 % (size_t)frame->width, bad / 3 / (size_t)frame->width,
                        (double)bad_value);
    uint8_t *rgb8 = srgb ? srgb : glint_image_alloc(values);
    if (!rgb8)
        return cli_fail(cmd, "out of memory");
    if (!srgb)
        glint_image_encode_srgb_parallel(frame->rgb, frame->width, frame->height, rgb8);
    glint_study_label_frame(d, frame, rgb8, frame->width, frame->height);
    glint_atomic_group outputs;
    glint_atomic_group_begin(&outputs);
    glint_result r = glint_image_write_png(png, frame->width, frame->height, rgb8, &err);
    if (!srgb)
        free(rgb8);
    if (r == GLINT_OK && pfm)
        r = glint_image_write_pfm(pfm, frame->width, frame->height, frame->rgb, &err);
    if (r != GLINT_OK) {
        glint_atomic_group_abort(&outputs);
        return cli_fail(cmd, "%s", err.message);
    }
    if (glint_atomic_group_commit(&outputs, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    return 0;
}
