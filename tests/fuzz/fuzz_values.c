/* libFuzzer target for the scene value parsers of glint render and glint
 * compare (cli/render_opts.c: --light, --camera, --fov, --diffuse,
 * --specular, --ambient, -n, --size, --ssaa, --threads, --pfm): the first
 * byte picks the option, the rest is its value. A value is refused (exit
 * status 2, the description unchanged) or gives what the help promises:
 * every number finite and in its stated range, a directional light's
 * direction the unit vector of the one given (checked against a long
 * double computation of it here), an azimuth reduced into (-360, 360).
 * Run (README, "Fuzzing"): make test-fuzz, or
 *   build-fuzz/fuzz_values -max_total_time=60 tests/fuzz/corpus_values */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../cli/cli.h"
#include "../../cli/render_cli.h"

const cli_command *const cli_commands[] = {&cli_cmd_render};
const size_t cli_command_count = 1;

static void check(int ok, const char *what, const char *value)
{
    if (!ok) {
        dprintf(2, "fuzz_values: %s for '%s'\n", what, value);
        abort();
    }
}

/* LLVMFuzzerInitialize: tests/fuzz/quiet_streams.c */

static const struct {
    int id;
    const char *name;
} options[] = {
    {OPT_LIGHT, "--light"},       {OPT_CAMERA, "--camera"},   {OPT_FOV, "--fov"},
    {OPT_DIFFUSE, "--diffuse"},   {OPT_SPECULAR, "--specular"}, {OPT_AMBIENT, "--ambient"},
    {OPT_N, "-n"},                {OPT_SIZE, "--size"},       {OPT_SSAA, "--ssaa"},
    {OPT_THREADS, "--threads"},   {OPT_PFM, "--pfm"},         {OPT_GEOMETRY, "--geometry"},
};
#define OPTION_COUNT (sizeof options / sizeof options[0])

static int colour_ok(glint_vec3 c)
{
    return c.x >= 0 && c.x <= CLI_COLOUR_MAX && c.y >= 0 && c.y <= CLI_COLOUR_MAX && c.z >= 0 &&
           c.z <= CLI_COLOUR_MAX;
}

/* The X,Y,Z of "dir:X,Y,Z..." read here, and its unit vector in long
 * double: 1 when the light's direction is it within a few ulps. */
static int direction_matches(const char *value, glint_vec3 v)
{
    double x[3];
    const char *p = value + 4;
    for (int i = 0; i < 3; i++) {
        char *end;
        x[i] = strtod(p, &end);
        p = end + 1;
    }
    long double m = fmaxl(fabsl(x[0]), fmaxl(fabsl(x[1]), fabsl(x[2])));
    long double a = x[0] / m, b = x[1] / m, c = x[2] / m;
    long double len = sqrtl(a * a + b * b + c * c);
    return fabsl(a / len - v.x) <= 4 * DBL_EPSILON && fabsl(b / len - v.y) <= 4 * DBL_EPSILON &&
           fabsl(c / len - v.z) <= 4 * DBL_EPSILON;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1024)
        return 0;
    int which = data[0] % (int)OPTION_COUNT;
    /* a description with lights already there, now and then: the ninth
     * must be refused */
    size_t lights = (data[0] / OPTION_COUNT) % 3 == 2 ? GLINT_RENDER_MAX_LIGHTS : 0;
    char *value = malloc(size);
    if (!value)
        return 0;
    memcpy(value, data + 1, size - 1);
    value[size - 1] = '\0';
    cli_match m;
    memset(&m, 0, sizeof m);
    m.opt = NULL;
    snprintf(m.name, sizeof m.name, "%s", options[which].name);
    m.value = value;
    m.count = 1;
    glint_render_desc d, before;
    memset(&d, 0, sizeof d); /* padding too: the description is compared whole */
    d.light_count = lights;
    memcpy(&before, &d, sizeof d);
    const char *mesh = NULL, *pfm = NULL;
    int id = options[which].id;
    int status = cli_render_options(&cli_cmd_render, id, &m, &d, &mesh, &pfm);
    check(status == 0 || status == CLI_EXIT_USAGE, "a status other than 0 and 2", value);
    if (status) {
        /* refused: only the material's defaults may have been filled in */
        before.material_set = d.material_set;
        before.diffuse = d.diffuse;
        before.specular = d.specular;
        before.ambient = d.ambient;
        check(memcmp(&before, &d, sizeof d) == 0, "a refused value changed the description",
              value);
        free(value);
        return 0;
    }
    switch (id) {
    case OPT_LIGHT: {
        check(d.light_count == lights + 1 && lights < GLINT_RENDER_MAX_LIGHTS, "the light count",
              value);
        const glint_light *l = &d.lights[lights];
        if (l->kind == GLINT_LIGHT_DIRECTIONAL) {
            double len = sqrt(l->v.x * l->v.x + l->v.y * l->v.y + l->v.z * l->v.z);
            check(fabs(len - 1) <= 4 * DBL_EPSILON, "a direction that is not unit", value);
            check(strncmp(value, "dir:", 4) == 0 && direction_matches(value, l->v),
                  "not the direction given", value);
        } else {
            check(l->kind == GLINT_LIGHT_POINT && fabs(l->v.x) <= CLI_POSITION_MAX &&
                      fabs(l->v.y) <= CLI_POSITION_MAX && fabs(l->v.z) <= CLI_POSITION_MAX,
                  "a point light out of range", value);
        }
        check(colour_ok(l->color), "a light colour out of range", value);
        check(l->intensity == 0 || (l->intensity > 0 && l->intensity <= CLI_INTENSITY_MAX),
              "an intensity out of range", value);
        break;
    }
    case OPT_CAMERA:
        check(d.camera_set && fabs(d.azimuth_deg) < 360 && d.elevation_deg >= -90 &&
                  d.elevation_deg <= 90 && d.distance > 0 &&
                  d.distance <= CLI_CAMERA_DISTANCE_MAX,
              "a camera out of range", value);
        break;
    case OPT_FOV:
        check(d.fov_deg >= CLI_FOV_MIN && d.fov_deg <= CLI_FOV_MAX, "a field of view out of range",
              value);
        break;
    case OPT_DIFFUSE:
    case OPT_SPECULAR:
    case OPT_AMBIENT:
        check(d.material_set && colour_ok(d.diffuse) && colour_ok(d.specular) &&
                  d.ambient >= 0 && d.ambient <= 1,
              "a material out of range", value);
        break;
    case OPT_N: check(d.n > 0 && d.n <= FLT_MAX, "an exponent out of range", value); break;
    case OPT_SIZE:
        check(d.width >= 1 && d.width <= GLINT_RENDER_MAX_SIZE && d.height >= 1 &&
                  d.height <= GLINT_RENDER_MAX_SIZE,
              "a size out of range", value);
        break;
    case OPT_SSAA: check(d.ssaa >= 1 && d.ssaa <= 8, "ssaa out of range", value); break;
    case OPT_THREADS: check(d.threads >= 1 && d.threads <= 256, "threads out of range", value); break;
    case OPT_PFM: check(pfm == value, "the PFM's name", value); break;
    }
    free(value);
    return 0;
}
