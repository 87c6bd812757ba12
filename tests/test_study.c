/* The comparison study (src/study): the colour scale and the sheet's size
 * against their closed forms, the refusals before anything is rendered or
 * written, and a study whose answer is known (a model against itself). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "../src/image/flip.h"
#include "../src/study/study.h"
#include "glint/fixed.h"

/* The scale written out: the smallest power of two >= the worst
 * difference (and >= 4), capped at 255. */
static double scale_by_hand(double worst)
{
    double p = 4;
    while (p < worst)
        p *= 2;
    return p > 255 ? 255 : p;
}

static void scale_is_the_next_power_of_two(void **state)
{
    (void)state;
    const double worst[] = {0, 0.5, 3.9, 4, 4.01, 8, 9, 100, 128, 129, 200, 255, 300};
    for (size_t i = 0; i < sizeof worst / sizeof worst[0]; i++) {
        /* the worst one among milder ones, anywhere in the list */
        glint_image_diff d[3] = {{.max_abs_diff = 0}, {.max_abs_diff = worst[i]},
                                 {.max_abs_diff = worst[i] / 2}};
        assert_true(glint_study_scale(d, 3) == scale_by_hand(worst[i]));
    }
    glint_image_diff one = {.max_abs_diff = 5};
    assert_true(glint_study_scale(&one, 1) == 8);
    assert_true(glint_study_scale(NULL, 0) == 4);
}

/* The image layer's rule, which the study's scale is: one worst value in,
 * the same power of two out; a NaN or a negative value gives the smallest. */
static void image_error_scale_is_the_same_rule(void **state)
{
    (void)state;
    const double worst[] = {0, 0.5, 1, 3.9, 4, 4.01, 8, 9, 100, 128, 129, 200, 255, 256, 300, 1e300};
    for (size_t i = 0; i < sizeof worst / sizeof worst[0]; i++)
        assert_true(glint_image_error_scale(worst[i]) == scale_by_hand(worst[i]));
    assert_true(glint_image_error_scale(-3) == 4);
    assert_true(glint_image_error_scale(NAN) == 4);
    assert_true(glint_image_error_scale(INFINITY) == 255);
}

/* 8 + count (w + 8) wide; 34 (title) + 26 + 2h + 8 + 8 + 18 + 34 high;
 * with FLIP's row, h + 8 and a second bar (8 + 18 + 34) more. */
static void sheet_size_is_the_closed_form(void **state)
{
    (void)state;
    size_t w, h;
    glint_montage_size(3, 100, 50, 1, 0, &w, &h);
    assert_int_equal(w, 8 + 3 * 108);
    assert_int_equal(h, 34 + 26 + 100 + 8 + 8 + 18 + 34);
    glint_montage_size(1, 7, 5, 0, 0, &w, &h);
    assert_int_equal(w, 8 + 15);
    assert_int_equal(h, 8 + 26 + 10 + 8 + 8 + 18 + 34);
    glint_montage_size(3, 100, 50, 1, 1, &w, &h);
    assert_int_equal(w, 8 + 3 * 108);
    assert_int_equal(h, 34 + 26 + 150 + 2 * 8 + 2 * (8 + 18 + 34));
}

static glint_study_desc study_of(const glint_model *const *models, size_t count, int w, int h)
{
    glint_study_desc s = {.models = models, .count = count, .scene = "sphere"};
    s.render.width = w;
    s.render.height = h;
    return s;
}

/* Two tiles: 2 (w + 8) + 8 <= 32767 holds up to w = 16371; the height
 * 128 + 2h up to h = 16319. The refusal names the limit. */
static void check_refuses_exactly_past_the_limit(void **state)
{
    (void)state;
    const glint_model *m[2] = {glint_model_reference(), glint_model_reference()};
    glint_error err;
    glint_study_desc s = study_of(m, 2, 16371, 16319);
    assert_int_equal(glint_study_check(&s, &err), GLINT_OK);
    s = study_of(m, 2, 16372, 100);
    assert_int_equal(glint_study_check(&s, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "32767"));
    assert_non_null(strstr(err.message, "32768x328")); /* 2 * 16380 + 8 by 128 + 200 */
    s = study_of(m, 2, 100, 16320);
    assert_int_equal(glint_study_check(&s, &err), GLINT_ERR_DOMAIN);
    s = study_of(m, 0, 10, 10);
    assert_int_equal(glint_study_check(&s, &err), GLINT_ERR_INVALID);
    s = study_of(m, 1, 0, 10);
    assert_int_equal(glint_study_check(&s, &err), GLINT_ERR_INVALID);
}

/* A sheet too large is refused by run before it renders: with no mesh at
 * all, the size is what it names. */
static void run_refuses_a_large_sheet_before_rendering(void **state)
{
    (void)state;
    const glint_model *m[3] = {glint_model_reference(), glint_model_find("schlick"),
                               glint_model_find("sg")};
    glint_study_desc s = study_of(m, 3, 16384, 16384);
    s.sheet = "never.png";
    glint_image_diff d[3];
    glint_error err;
    assert_int_equal(glint_study_run(&s, d, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "over the limit of 32767 pixels a side"));
    assert_int_equal(access("never.png", F_OK), -1);
}

static char sheet_path[] = "/tmp/glint-test-study-XXXXXX";

static int make_sheet_dir(void **state)
{
    (void)state;
    return mkdtemp(sheet_path) ? 0 : -1;
}

static int remove_sheet_dir(void **state)
{
    (void)state;
    char path[sizeof sheet_path + 16];
    snprintf(path, sizeof path, "%s/s.png", sheet_path);
    unlink(path);
    return rmdir(sheet_path);
}

/* The camera a million bounding radii away: the sphere is smaller than a
 * pixel, every metric would be 0 / 0. Refused, nothing written. */
static void run_refuses_an_object_that_covers_no_pixel(void **state)
{
    (void)state;
    glint_mesh mesh;
    glint_error err;
    assert_int_equal(glint_scene_build("sphere", &mesh, &err), GLINT_OK);
    const glint_model *m[2] = {glint_model_reference(), glint_model_find("schlick")};
    char path[sizeof sheet_path + 16];
    snprintf(path, sizeof path, "%s/s.png", sheet_path);
    glint_study_desc s = study_of(m, 2, 41, 31);
    s.render.mesh = &mesh;
    s.render.camera_set = 1;
    s.render.distance = 1e6;
    s.sheet = path;
    glint_image_diff d[2];
    assert_int_equal(glint_study_run(&s, d, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "covers no pixel of the 41x31 image"));
    assert_int_equal(access(path, F_OK), -1);
    glint_mesh_free(&mesh);
}

/* The reference against itself: equal images, whatever the scene. The
 * sheet has the closed form's size. */
static void a_model_against_itself_is_equal(void **state)
{
    (void)state;
    glint_mesh mesh;
    glint_error err;
    assert_int_equal(glint_scene_build("sphere", &mesh, &err), GLINT_OK);
    const glint_model *m[3] = {glint_model_reference(), glint_model_reference(),
                               glint_model_find("schlick")};
    char path[sizeof sheet_path + 16];
    snprintf(path, sizeof path, "%s/s.png", sheet_path);
    glint_study_desc s = study_of(m, 3, 33, 21);
    s.render.mesh = &mesh;
    s.render.n = 50;
    s.sheet = path;
    glint_image_diff d[3];
    assert_int_equal(glint_study_run(&s, d, &err), GLINT_OK);
    for (int i = 0; i < 2; i++) {
        assert_true(isinf(d[i].psnr_db) && d[i].psnr_db > 0);
        assert_true(d[i].ssim == 1);
        assert_true(d[i].max_abs_diff == 0);
        assert_true(d[i].pct_pixels_off == 0);
        assert_true(d[i].highlight_area_ratio == 1);
        assert_true(d[i].flip_mean == 0 && d[i].flip_median == 0);
    }
    /* Schlick's lobe is wider than cos^50: it differs somewhere */
    assert_true(d[2].max_abs_diff > 0 && isfinite(d[2].psnr_db));
    assert_true(d[2].flip_mean > 0 && d[2].flip_median >= d[2].flip_mean);
    int w, h;
    uint8_t *rgb;
    assert_int_equal(glint_image_read_png(path, &w, &h, &rgb, &err), GLINT_OK);
    free(rgb);
    assert_int_equal(w, 8 + 3 * (33 + 8));
    assert_int_equal(h, 34 + 26 + 2 * 21 + 8 + 8 + 18 + 34);
    /* with FLIP's maps: a row and a bar more, the same numbers */
    glint_image_diff f[3];
    s.flip_maps = 1;
    assert_int_equal(glint_study_run(&s, f, &err), GLINT_OK);
    assert_true(f[2].flip_mean == d[2].flip_mean && f[2].ssim == d[2].ssim);
    assert_int_equal(glint_image_read_png(path, &w, &h, &rgb, &err), GLINT_OK);
    assert_int_equal(h, 34 + 26 + 3 * 21 + 2 * 8 + 2 * (8 + 18 + 34));
    /* the reference's FLIP map, zero everywhere, is magma's black; the
     * first row of maps starts at 34 + 26 + 2 (21 + 8) */
    const uint8_t *p = rgb + 3 * ((size_t)(34 + 26 + 2 * (21 + 8) + 10) * (size_t)w + 8 + 16);
    assert_true(p[0] == 0 && p[1] == 0 && p[2] == 4);
    free(rgb);
    glint_mesh_free(&mesh);
}

/* Without a sheet: the same numbers, and no file written. */
static void run_without_a_sheet_gives_the_same_numbers(void **state)
{
    (void)state;
    glint_mesh mesh;
    glint_error err;
    assert_int_equal(glint_scene_build("sphere", &mesh, &err), GLINT_OK);
    const glint_model *m[2] = {glint_model_reference(), glint_model_find("schlick")};
    char path[sizeof sheet_path + 16];
    snprintf(path, sizeof path, "%s/s.png", sheet_path);
    unlink(path);
    glint_study_desc s = study_of(m, 2, 33, 21);
    s.render.mesh = &mesh;
    s.render.n = 20;
    glint_image_diff with[2], without[2];
    assert_int_equal(glint_study_run(&s, without, &err), GLINT_OK);
    assert_int_equal(access(path, F_OK), -1);
    s.sheet = path;
    assert_int_equal(glint_study_run(&s, with, &err), GLINT_OK);
    assert_int_equal(access(path, F_OK), 0);
    assert_true(with[1].flip_mean > 0);
    assert_true(without[1].flip_mean == with[1].flip_mean);
    assert_true(without[1].flip_median == with[1].flip_median);
    assert_true(without[1].ssim == with[1].ssim);
    glint_mesh_free(&mesh);
}

/* The integer forms' study: the reference, then each float model and its
 * form, a form without a float model (lut256) alone; cap bounds what is
 * written, not the count returned. And a study of one such list: the
 * integer form of schlick at n = 1 (q = c) against cos^1 differs from it
 * by the rounding of c alone (2^-17): at most one 8-bit step anywhere. */
static void fixed_models_interleave_float_and_integer(void **state)
{
    (void)state;
    const glint_model *ref = glint_model_reference();
    const glint_model *src[3] = {glint_model_find("schlick"), NULL, glint_model_find("lyon")};
    glint_fixed_form forms[3] = {{.kind = GLINT_FIXED_SCHLICK}, {.kind = GLINT_FIXED_LUT256},
                                 {.kind = GLINT_FIXED_POW_TRUNC}};
    glint_model *fx[3];
    for (int i = 0; i < 3; i++)
        assert_int_equal(glint_model_fixed(&forms[i], &fx[i], NULL), GLINT_OK);
    const glint_model *fixed[3] = {fx[0], fx[1], fx[2]};
    const glint_model *out[8] = {0};
    assert_int_equal(glint_study_fixed_models(ref, src, fixed, 3, out, 8), 6);
    const glint_model *want[6] = {ref, src[0], fx[0], fx[1], src[2], fx[2]};
    for (int i = 0; i < 6; i++)
        assert_ptr_equal(out[i], want[i]);
    assert_null(out[6]);
    const glint_model *few[3] = {0};
    assert_int_equal(glint_study_fixed_models(ref, src, fixed, 3, few, 2), 6);
    assert_ptr_equal(few[1], src[0]);
    assert_null(few[2]);
    assert_int_equal(glint_study_fixed_models(ref, src, fixed, 0, NULL, 0), 1);

    glint_mesh mesh;
    glint_error err;
    assert_int_equal(glint_scene_build("sphere", &mesh, &err), GLINT_OK);
    char path[sizeof sheet_path + 16];
    snprintf(path, sizeof path, "%s/fx.png", sheet_path);
    size_t count = glint_study_fixed_models(ref, src, fixed, 1, out, 8);
    glint_study_desc s = study_of(out, count, 33, 21);
    s.render.mesh = &mesh;
    s.render.n = 1;
    s.sheet = path;
    glint_image_diff d[3];
    assert_int_equal(glint_study_run(&s, d, &err), GLINT_OK);
    for (int i = 1; i < 3; i++)
        assert_true(d[i].max_abs_diff <= 1 && d[i].pct_pixels_off == 0);
    glint_mesh_free(&mesh);
    for (int i = 0; i < 3; i++)
        glint_model_free(fx[i]);
}

static void compare_table_rounds_for_people(void **state)
{
    (void)state;
    const glint_model *m[2] = {glint_model_reference(), glint_model_find("schlick")};
    glint_image_diff d[2] = {{INFINITY, 1, 0, 0, 1, 0, 0},
                             {31.256, 0.987654, 12, 3.333, 2.5, 0.0123456, 0.000046}};
    glint_table t;
    assert_int_equal(glint_compare_table(&t, m, 2, d, GLINT_TABLE_ALIGNED), 0);
    const char *want[16] = {"phong",   "inf",   "1.00000", "0",  "0.00", "1.000", "0.00000",
                            "0.00000", "schlick", "31.26", "0.98765", "12", "3.33", "2.500",
                            "0.01235", "0.00005"};
    assert_int_equal(t.ncells, 16);
    for (int i = 0; i < 16; i++)
        assert_string_equal(t.cells[i], want[i]);
    glint_table_free(&t);
    assert_int_equal(glint_compare_table(&t, m, 2, d, GLINT_TABLE_CSV), 0);
    assert_string_equal(t.cells[1], "inf");
    assert_string_equal(t.cells[9], "31.256");
    assert_string_equal(t.cells[14], "0.0123456");
    glint_table_free(&t);
}

/* FLIP per sphere on the chart, as the report's figure takes it: each of
 * the seven spheres' pixels gathered about its label (their centre across
 * within a few pixels of the label's, no two spheres' spans overlapping),
 * and each group's mean that of the map computed here from two renders of
 * glint_render over the same pixels; the reference's 0. */
static void chart_flip_per_sphere(void **state)
{
    (void)state;
    glint_mesh mesh;
    glint_error err;
    assert_int_equal(glint_scene_build("chart", &mesh, &err), GLINT_OK);
    assert_int_equal(mesh.group_count, 7);
    const glint_model *m[2] = {glint_model_reference(), glint_model_find("schlick")};
    glint_study_desc s = study_of(m, 2, 300, 90);
    s.render.mesh = &mesh;
    s.render.camera_set = 1, s.render.elevation_deg = 8, s.render.distance = 2.4;
    s.render.fov_deg = 20;
    glint_study_group_flip gf[2 * GLINT_MESH_MAX_GROUPS];
    s.group_flip = gf;
    glint_image_diff d[2];
    assert_int_equal(glint_study_run(&s, d, &err), GLINT_OK);
    /* the two renders and their map, here */
    int w = 300, h = 90;
    size_t px = (size_t)w * (size_t)h;
    uint8_t *rgb[2], *object = malloc(px), *group = malloc(px);
    assert_non_null(object);
    assert_non_null(group);
    for (int i = 0; i < 2; i++) {
        glint_render_desc rd = s.render;
        rd.model = m[i];
        glint_frame f;
        assert_int_equal(glint_render(&rd, &f, &err), GLINT_OK);
        rgb[i] = malloc(3 * px);
        assert_non_null(rgb[i]);
        glint_image_encode_srgb(f.rgb, w, h, rgb[i]);
        /* the frame's framing and the mesh's own: the same places */
        glint_study_label_frame(&rd, i == 0 ? &f : NULL, rgb[i], w, h);
        for (size_t k = 0; i == 0 && k < px; k++)
            object[k] = f.coverage[k] > 0;
        glint_frame_free(&f);
    }
    float *map = NULL;
    assert_int_equal(glint_flip_ldr(rgb[0], rgb[1], w, h, GLINT_FLIP_DEFAULT_PPD, 1, &map, &err),
                     GLINT_OK);
    glint_study_group_pixels(&s.render, object, w, h, group);
    int last_right = -1;
    for (size_t g = 0; g < 7; g++) {
        double lx, ly, sum = 0;
        assert_int_equal(glint_render_project(&s.render, mesh.group[g].label_at, &lx, &ly, NULL),
                         GLINT_OK);
        int left = w, right = -1;
        size_t count = 0;
        for (size_t k = 0; k < px; k++) {
            if (group[k] != g)
                continue;
            assert_true(object[k]);
            int x = (int)(k % (size_t)w);
            left = x < left ? x : left;
            right = x > right ? x : right;
            sum += map[k];
            count++;
        }
        assert_true(count > 50);
        assert_true(fabs((left + right + 1) / 2.0 - lx) < 3);
        assert_true(left > last_right);
        last_right = right;
        assert_int_equal(gf[GLINT_MESH_MAX_GROUPS + g].pixels, count);
        assert_true(fabs(gf[GLINT_MESH_MAX_GROUPS + g].mean - sum / (double)count) < 1e-12);
        assert_true(gf[g].mean == 0 && gf[g].pixels == count);
    }
    /* every object pixel is some sphere's; the groups past the mesh's none */
    for (size_t k = 0; k < px; k++)
        assert_true(object[k] ? group[k] < 7 : group[k] == 255);
    assert_true(gf[GLINT_MESH_MAX_GROUPS + 7].pixels == 0 && isnan(gf[GLINT_MESH_MAX_GROUPS + 7].mean));
    free(map), free(rgb[0]), free(rgb[1]), free(object), free(group);
    glint_mesh_free(&mesh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(scale_is_the_next_power_of_two),
        cmocka_unit_test(image_error_scale_is_the_same_rule),
        cmocka_unit_test(sheet_size_is_the_closed_form),
        cmocka_unit_test(check_refuses_exactly_past_the_limit),
        cmocka_unit_test(run_refuses_a_large_sheet_before_rendering),
        cmocka_unit_test(run_refuses_an_object_that_covers_no_pixel),
        cmocka_unit_test(a_model_against_itself_is_equal),
        cmocka_unit_test(chart_flip_per_sphere),
        cmocka_unit_test(run_without_a_sheet_gives_the_same_numbers),
        cmocka_unit_test(compare_table_rounds_for_people),
        cmocka_unit_test(fixed_models_interleave_float_and_integer),
    };
    return cmocka_run_group_tests(tests, make_sheet_dir, remove_sheet_dir);
}
