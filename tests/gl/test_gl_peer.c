/* glint_render against llvmpipe (tests/gl/peer.c) drawing the same scene
 * with the shaders glint_shader_emit writes: for every model, on the
 * sphere and the teapot, the 8-bit sRGB images agree to PSNR >= 40 dB over
 * the pixels both cover, and the silhouettes differ only at edge pixels. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "image.h"
#include "gl_peer.h"

#define WIDTH 161
#define HEIGHT 121
#define PSNR_MIN_DB 40.0
/* Disagreeing pixels allowed, as a fraction of glint's silhouette length. */
#define EDGE_FRACTION_MAX 0.05

typedef struct pair_case {
    const char *scene;
    const char *spec; /* a row of the table or a formula (glint_model_parse) */
    glint_model *model;
} pair_case;

static int covers(const glint_frame *f, int x, int y)
{
    if (x < 0 || y < 0 || x >= f->width || y >= f->height)
        return 0;
    return f->coverage[(size_t)y * (size_t)f->width + (size_t)x] >= 128;
}

static int near_covered(const glint_frame *f, int x, int y)
{
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++)
            if (covers(f, x + dx, y + dy))
                return 1;
    return 0;
}

/* Covered pixels with an uncovered 4-neighbour: the silhouette's length in
 * pixels. */
static size_t perimeter(const glint_frame *f)
{
    size_t count = 0;
    for (int y = 0; y < f->height; y++)
        for (int x = 0; x < f->width; x++)
            if (covers(f, x, y) && (!covers(f, x - 1, y) || !covers(f, x + 1, y) ||
                                    !covers(f, x, y - 1) || !covers(f, x, y + 1)))
                count++;
    return count;
}

static void test_images_agree(void **state)
{
    const pair_case *c = *state;
    glint_error err = {0};
    glint_mesh mesh;
    assert_int_equal(glint_scene_build(c->scene, &mesh, &err), GLINT_OK);
    glint_render_desc desc = {
        .mesh = &mesh, .width = WIDTH, .height = HEIGHT, .model = c->model, .n = 50};
    glint_frame ref, gl;
    assert_int_equal(glint_render(&desc, &ref, &err), GLINT_OK);
    glint_result r = glint_gl_render(&desc, &gl, &err);
    if (r != GLINT_OK)
        fprintf(stderr, "glint_gl_render: %s\n", err.message);
    assert_int_equal(r, GLINT_OK);
    assert_int_equal(gl.width, WIDTH);
    assert_int_equal(gl.height, HEIGHT);

    /* Silhouettes: a pixel that one renderer covers and the other does not
     * must touch (8-neighbourhood) a pixel the other covers, i.e. lie on
     * the other's outline, where pixel centres graze an edge and f32
     * against f64 projection may decide either way; and such pixels must
     * be few against the outline's length. A shifted or missing part
     * fails both. */
    size_t pixels = (size_t)WIDTH * HEIGHT, differ = 0, both = 0;
    uint8_t *object = calloc(pixels, 1);
    assert_non_null(object);
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            int a = covers(&ref, x, y), b = covers(&gl, x, y);
            if (a && b) {
                object[(size_t)y * WIDTH + (size_t)x] = 1;
                both++;
            } else if (a != b) {
                differ++;
                if (!near_covered(a ? &gl : &ref, x, y))
                    fail_msg("%s %s: pixel (%d, %d) covered by %s only, away from the other's "
                             "outline",
                             c->scene, c->model->name, x, y,
                             a ? "glint" : "llvmpipe");
            }
        }
    size_t outline = perimeter(&ref);
    assert_true(both > pixels / 20);

    glint_image_diff d;
    assert_int_equal(glint_image_compare_linear(ref.rgb, gl.rgb, ref.specular, ref.specular,
                                                object, WIDTH, HEIGHT, &d, &err),
                     GLINT_OK);
    printf("%-7s %-12s psnr %6.2f dB  max %3.0f/255  silhouette: %zu of %zu outline pixels differ\n",
           c->scene, c->model->name, d.psnr_db, d.max_abs_diff, differ, outline);
    assert_true((double)differ <= EDGE_FRACTION_MAX * (double)outline);
    assert_true(d.psnr_db >= PSNR_MIN_DB);

    free(object);
    glint_frame_free(&ref);
    glint_frame_free(&gl);
    glint_mesh_free(&mesh);
}

/* The peer's frame is the software renderer's background where nothing is
 * drawn, and its rows run from the top: the teapot's spout is on the
 * right and its lid on top, as in glint's image. */
static void test_background_and_orientation(void **state)
{
    (void)state;
    glint_error err = {0};
    glint_mesh mesh;
    assert_int_equal(glint_scene_build("teapot", &mesh, &err), GLINT_OK);
    glint_render_desc desc = {.mesh = &mesh, .width = WIDTH, .height = HEIGHT};
    glint_frame ref, gl;
    assert_int_equal(glint_render(&desc, &ref, &err), GLINT_OK);
    assert_int_equal(glint_gl_render(&desc, &gl, &err), GLINT_OK);
    assert_int_equal(gl.coverage[0], 0);
    for (int ch = 0; ch < 3; ch++)
        assert_float_equal(gl.rgb[ch], GLINT_RENDER_BACKGROUND, 1e-7);
    /* Same covered pixel count in the top and bottom halves. */
    size_t top[2] = {0, 0}, bottom[2] = {0, 0};
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            size_t *half = y < HEIGHT / 2 ? top : bottom;
            half[0] += (size_t)covers(&ref, x, y);
            half[1] += (size_t)covers(&gl, x, y);
        }
    assert_true(labs((long)top[0] - (long)top[1]) < (long)top[0] / 50 + 5);
    assert_true(labs((long)bottom[0] - (long)bottom[1]) < (long)bottom[0] / 50 + 5);
    glint_frame_free(&ref);
    glint_frame_free(&gl);
    glint_mesh_free(&mesh);
}

/* The comparison sees a wrong lobe: llvmpipe with schlick against glint
 * with phong falls below the threshold, so agreement above is not the
 * metric being blind. */
static void test_other_model_is_told_apart(void **state)
{
    (void)state;
    glint_error err = {0};
    glint_mesh mesh;
    assert_int_equal(glint_scene_build("sphere", &mesh, &err), GLINT_OK);
    glint_render_desc desc = {.mesh = &mesh, .width = WIDTH, .height = HEIGHT,
                              .model = glint_model_find("phong"), .n = 50};
    glint_frame ref, gl;
    assert_int_equal(glint_render(&desc, &ref, &err), GLINT_OK);
    desc.model = glint_model_find("schlick");
    assert_int_equal(glint_gl_render(&desc, &gl, &err), GLINT_OK);
    size_t pixels = (size_t)WIDTH * HEIGHT;
    uint8_t *object = malloc(pixels);
    assert_non_null(object);
    for (size_t i = 0; i < pixels; i++)
        object[i] = ref.coverage[i] >= 128 && gl.coverage[i] >= 128;
    glint_image_diff d;
    assert_int_equal(glint_image_compare_linear(ref.rgb, gl.rgb, ref.specular, ref.specular,
                                                object, WIDTH, HEIGHT, &d, &err),
                     GLINT_OK);
    printf("sphere  glint phong vs llvmpipe schlick: psnr %.2f dB\n", d.psnr_db);
    assert_true(d.psnr_db < PSNR_MIN_DB);
    free(object);
    glint_frame_free(&ref);
    glint_frame_free(&gl);
    glint_mesh_free(&mesh);
}

/* Every row of the table but the families, and formulas of each kind: the
 * typed Schlick, one with a parameter and a select, one with functions and
 * a whole power, and a scaled row. */
static const char *const specs[] = {
    "phong", "schlick", "schlick-mod", "sg", "schlick2", "ue4-mobile", "lyon", "kuijk-blake",
    "mine = c / (n - n c + c)",
    "split = c > t ? c / (k n (1 - c^2) + n - n c + c) : 0.5 exp(-n (1 - c)) ; k = 0.4, t = 0.97",
    "fn = sqrt(abs(c))^3 * exp2(-n (1 - c)) + min(0.01, log(1 + c) / n)",
    "scaled:schlick-mod",
};
#define SPECS (sizeof specs / sizeof specs[0])
#define SCENES 2

int main(void)
{
    static const char *const scenes[SCENES] = {"sphere", "teapot"};
    static pair_case cases[SCENES * SPECS];
    static char names[SCENES * SPECS][96];
    struct CMUnitTest tests[SCENES * SPECS + 2];
    for (size_t i = 0; i < SCENES * SPECS; i++) {
        pair_case *c = &cases[i];
        c->scene = scenes[i / SPECS];
        c->spec = specs[i % SPECS];
        glint_error err;
        if (glint_model_parse(c->spec, &c->model, &err) != GLINT_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        snprintf(names[i], sizeof names[i], "images_agree_%s_%.40s", c->scene, c->model->name);
        tests[i] = (struct CMUnitTest)cmocka_unit_test_prestate(test_images_agree, c);
        tests[i].name = names[i];
    }
    tests[SCENES * SPECS] = (struct CMUnitTest)cmocka_unit_test(test_background_and_orientation);
    tests[SCENES * SPECS + 1] = (struct CMUnitTest)cmocka_unit_test(test_other_model_is_told_apart);
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    for (size_t i = 0; i < SCENES * SPECS; i++)
        glint_model_free(cases[i].model);
    return failed;
}
