/* The explorer's calls (src/explore/api.h), natively: each against values
 * computed here from the formulas (the lobes, the zones, sRGB), by hand
 * (a parse error's position, the meshes' counts) or from the metrics'
 * documented figure, never from the calls' own output. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../src/explore/api.h"
#include "../src/image/flip.h"
#include "../src/image/image.h"
#include "glint/analysis.h"

static const double pi = 3.14159265358979323846;

/* The number after "KEY": in text (the first one), or NaN. */
static double number_after(const char *text, const char *key)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\": ", key);
    const char *p = strstr(text, pattern);
    return p ? strtod(p + strlen(pattern), NULL) : NAN;
}

static void models_json_lists_the_table(void **state)
{
    (void)state;
    char *json = gx_models_json();
    assert_non_null(json);
    assert_int_equal(json[0], '[');
    /* every row by name, in table order, with its colour */
    const char *at = json;
    for (size_t i = 0; i < glint_model_count(); i++) {
        const glint_model *m = glint_model_at(i);
        char want[96];
        snprintf(want, sizeof want, "{\"name\": \"%s\"", m->name);
        const char *p = strstr(at, want);
        assert_non_null(p);
        char colour[32];
        snprintf(colour, sizeof colour, "\"colour\": \"#%02x%02x%02x\"",
                 (unsigned)(m->color >> 16 & 0xff), (unsigned)(m->color >> 8 & 0xff),
                 (unsigned)(m->color & 0xff));
        assert_non_null(strstr(p, colour));
        at = p + 1;
    }
    /* schlick-mod-k is a family with one parameter k = 0.5 */
    const char *k = strstr(json, "{\"name\": \"schlick-mod-k\"");
    assert_non_null(k);
    assert_non_null(strstr(k, "\"family\": 1"));
    assert_non_null(strstr(k, "\"params\": [{\"name\": \"k\", \"value\": 0.5,"));
    gx_free(json);
}

static void curve_is_the_lobe(void **state)
{
    (void)state;
    const glint_model *m = gx_model_builtin("schlick");
    assert_non_null(m);
    double angle[4] = {0, 60, 90, 120}, out[4];
    assert_int_equal(gx_curve(m, 10, angle, out, 4), 0);
    /* schlick: c / (n - n c + c); c = cos 60 = 0.5 gives 0.5 / 5.5 */
    assert_true(fabs(out[0] - 1.0) < 1e-15);
    assert_true(fabs(out[1] - 0.5 / 5.5) < 1e-15);
    assert_true(out[2] == 0.0);
    assert_true(out[3] == 0.0); /* back-facing */
    /* NULL: the reference cos^n */
    assert_int_equal(gx_curve(NULL, 3, angle, out, 2), 0);
    assert_true(fabs(out[1] - 0.125) < 1e-15);
    assert_int_equal(gx_curve(m, -1, angle, out, 1), -1);
    assert_non_null(strstr(gx_error_json(), "\"code\": \"domain error\""));
}

static void zones_in_degrees(void **state)
{
    (void)state;
    const double n[3] = {1, 50, 1000};
    for (int i = 0; i < 3; i++) {
        double e = acos(pow(0.6, 1.0 / n[i])) * 180.0 / pi;
        double z = acos(pow(1.0 / 255.0, 1.0 / n[i])) * 180.0 / pi;
        assert_true(fabs(gx_zone_epicenter_deg(n[i]) - e) < 1e-9 * e);
        assert_true(fabs(gx_zone_visible_deg(n[i]) - z) < 1e-9 * z);
    }
    assert_true(isnan(gx_zone_epicenter_deg(0)));
}

static void parse_errors_carry_the_position(void **state)
{
    (void)state;
    assert_null(gx_model_parse("bad = c ^ ("));
    const char *e = gx_error_json();
    assert_non_null(strstr(e, "\"code\": \"syntax error\""));
    /* the end of the text, where an operand is missing */
    assert_true(number_after(e, "position") == 11);
    /* the message quotes the spec; JSON-escaped */
    assert_null(gx_model_parse("\"q\" = c"));
    assert_non_null(strstr(gx_error_json(), "\\\""));

    glint_model *m = gx_model_parse("mine = c^k ; k = 2");
    assert_non_null(m);
    char *json = gx_model_json(m);
    assert_non_null(strstr(json, "{\"name\": \"mine\""));
    assert_non_null(strstr(json, "\"params\": [{\"name\": \"k\", \"value\": 2,"));
    gx_free(json);
    double angle[1] = {60}, out[1];
    assert_int_equal(gx_curve(m, 50, angle, out, 1), 0);
    assert_true(fabs(out[0] - 0.25) < 1e-15);
    assert_int_equal(gx_model_set_param(m, "k", 3), 0);
    assert_int_equal(gx_curve(m, 50, angle, out, 1), 0);
    assert_true(fabs(out[0] - 0.125) < 1e-15);
    assert_int_equal(gx_model_set_param(m, "q", 3), -1);
    char *values = gx_param_values_json(m, 7);
    assert_string_equal(values, "[3]");
    gx_free(values);
    gx_model_free(m);
}

static void metrics_json_is_the_table(void **state)
{
    (void)state;
    const glint_model *models[2] = {gx_model_builtin("schlick-mod"), gx_model_builtin("sg")};
    double n[2] = {100, 5};
    char *json = gx_metrics_json(models, 2, n, 2);
    assert_non_null(json);
    /* glint error's JSON: an array of objects keyed as its columns */
    assert_memory_equal(json, "[\n  {\"model\": \"schlick-mod\", \"n\": 100, \"epi_max_rel\": ", 53);
    /* the value the library computes, carried to %.9g (the metric itself
     * is tested against closed forms in test_analysis) */
    glint_metrics want;
    glint_error err;
    assert_int_equal(glint_metrics_compute(glint_model_find("schlick-mod"), 100, &want, &err),
                     GLINT_OK);
    assert_true(fabs(number_after(json, "epi_max_rel") - want.epi_max_rel) <=
                1e-8 * want.epi_max_rel);
    /* four rows, models by n */
    const char *p = json;
    int rows = 0;
    while ((p = strstr(p, "{\"model\"")) != NULL) {
        rows++;
        p++;
    }
    assert_int_equal(rows, 4);
    assert_non_null(strstr(json, "{\"model\": \"sg\", \"n\": 5, "));
    gx_free(json);

    double ns[3] = {100, 0.001, 10}, epi[3];
    assert_int_equal(gx_epi_curve(models[0], ns, epi, 3), 0);
    assert_true(fabs(epi[0] - 0.17615745) < 1e-8);
    assert_true(isnan(epi[1])); /* below the metrics' range */
    assert_true(epi[2] > 0);
    assert_int_equal(gx_check_exponent(0.001), -1);
    assert_int_equal(gx_check_exponent(50), 0);
}

static void fit_lowers_the_metric(void **state)
{
    (void)state;
    glint_model *m = gx_model_parse("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5");
    assert_non_null(m);
    char *json = gx_fit_json(m, "k", "max_abs", 100);
    assert_non_null(json);
    double k = number_after(json, "value"), v = number_after(json, "metric_value"),
           was = number_after(json, "published_value");
    assert_true(v < was);
    gx_free(json);
    /* the metric at the fitted k, measured again through the metrics */
    assert_int_equal(gx_model_set_param(m, "k", k), 0);
    const glint_model *one[1] = {m};
    double n[1] = {100};
    json = gx_metrics_json(one, 1, n, 1);
    assert_true(fabs(number_after(json, "max_abs") - v) <= 1e-8 * v);
    gx_free(json);
    assert_null(gx_fit_json(m, "k", "nonsense", 100));
    assert_null(gx_fit_json(m, "q", "max_abs", 100));
    gx_model_free(m);
    assert_int_equal(gx_metric_valid("rms"), 1);
    assert_int_equal(gx_metric_valid("psnr"), 0);
    char *names = gx_metric_names_json();
    assert_memory_equal(names, "[\"epi_max_rel\", \"att_max_abs\", ", 31);
    gx_free(names);
}

static void scenes_are_packed_by_group(void **state)
{
    (void)state;
    gx_scene *s = gx_scene_new("sphere");
    assert_non_null(s);
    /* the UV sphere: 192 segments, 96 rings, one vertex at each pole */
    int triangles = 2 * 192 * (96 - 1);
    assert_int_equal(gx_scene_index_count(s), 3 * triangles);
    const float *v = gx_scene_vertices(s);
    for (int i = 0; i < gx_scene_vertex_count(s); i++) {
        double r = sqrt((double)v[6 * i] * v[6 * i] + (double)v[6 * i + 1] * v[6 * i + 1] +
                        (double)v[6 * i + 2] * v[6 * i + 2]);
        assert_true(fabs(r - 1.0) < 1e-6);
    }
    char *groups = gx_scene_groups_json(s);
    char want[96];
    snprintf(want, sizeof want, "[{\"first\": 0, \"count\": %d, \"n\": 0, \"label\": \"\"}]",
             3 * triangles);
    assert_string_equal(groups, want);
    gx_free(groups);

    /* straight down the z axis, three radii away: the eye at (0, 0, 3) */
    gx_view_state vs = {.scene = s, .n = 50, .width = 64, .height = 48, .distance = 3,
                        .light_set = 1, .light = {1, 1, 1}};
    char *view = gx_view_json(&vs);
    assert_non_null(view);
    const char *eye = strstr(view, "\"eye\": [");
    assert_non_null(eye);
    double e[3];
    assert_int_equal(sscanf(eye, "\"eye\": [%lf, %lf, %lf]", &e[0], &e[1], &e[2]), 3);
    assert_true(fabs(sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) - 3.0) < 1e-3);
    /* the light as given, made unit */
    assert_non_null(strstr(view, "\"lights\": [{\"kind\": 0, \"vector\": [0.57735026918962"));
    gx_free(view);
    vs.light_set = 0;
    vs.elevation_deg = 95;
    assert_null(gx_view_json(&vs));
    assert_null(gx_view_json(NULL));
    gx_scene_free(s);

    s = gx_scene_new("chart");
    assert_non_null(s);
    groups = gx_scene_groups_json(s);
    int sum = 0, count = 0;
    for (const char *p = groups; (p = strstr(p, "\"count\": ")) != NULL; p++) {
        sum += atoi(p + 9);
        count++;
    }
    assert_int_equal(count, 7);
    assert_int_equal(sum, gx_scene_index_count(s));
    assert_non_null(strstr(groups, "\"n\": 1000, \"label\": \"n = 1000\""));
    gx_free(groups);
    gx_scene_free(s);
    assert_null(gx_scene_new("cube"));
}

/* sRGB's 8-bit code, from the standard's formula. */
static int srgb_byte(double v)
{
    double e = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
    return (int)floor(255.0 * e + 0.5);
}

static void composite_encodes_flips_and_compares(void **state)
{
    (void)state;
    enum { W = 4, H = 3 };
    float ref[4 * W * H], img[4 * W * H];
    for (int i = 0; i < W * H; i++) {
        for (int k = 0; k < 3; k++)
            ref[4 * i + k] = img[4 * i + k] = 0.5f;
        ref[4 * i + 3] = img[4 * i + 3] = 1.0f;
    }
    /* WebGL's row 0 is the bottom: its last pixel is the image's (3, 2) */
    img[4 * (W - 1)] = 0.6f;
    uint8_t out[4 * W * H];
    char *json = gx_composite(ref, img, W, H, GX_VIEW_MODEL, out);
    assert_non_null(json);
    int a = srgb_byte(0.5), b = srgb_byte(0.6);
    assert_int_equal(out[4 * ((H - 1) * W + W - 1)], b);
    assert_int_equal(out[4 * ((H - 1) * W + W - 1) + 1], a);
    assert_int_equal(out[0], a);
    assert_int_equal(out[3], 255);
    assert_true(number_after(json, "max_abs_diff") == b - a);
    /* PSNR over the 12 object pixels: one channel of 36 off by b - a */
    double mse = (double)(b - a) * (b - a) / (3.0 * W * H);
    assert_true(fabs(number_after(json, "psnr_db") - 10 * log10(255.0 * 255.0 / mse)) < 1e-9);
    gx_free(json);

    /* split: the reference's left half, the model's right half */
    assert_int_equal(gx_frames_show(GX_VIEW_SPLIT, out), 0);
    assert_int_equal(out[4 * ((H - 1) * W + W - 1)], b);
    img[0] = 0.6f; /* the image's (0, 2): on the reference's side */
    assert_int_equal(gx_frames_load(ref, img, W, H), 0);
    assert_int_equal(gx_frames_show(GX_VIEW_SPLIT, out), 0);
    assert_int_equal(out[4 * ((H - 1) * W)], a);
    assert_int_equal(gx_frames_show(GX_VIEW_REFERENCE, out), 0);
    assert_int_equal(out[4 * ((H - 1) * W + W - 1)], a);

    /* equal images: PSNR null (infinite), no difference */
    json = gx_composite(ref, ref, W, H, GX_VIEW_ERROR, out);
    assert_non_null(strstr(json, "\"psnr_db\": null, \"max_abs_diff\": 0,"));
    gx_free(json);
    assert_null(gx_composite(ref, img, 0, H, GX_VIEW_MODEL, out));
    assert_int_equal(gx_frames_show(7, out), -1);
}

/* The text after "KEY": "..." in json, into buf (empty when absent). */
static void string_after(const char *json, const char *key, char *buf, size_t size)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\": \"", key);
    const char *p = strstr(json, pattern);
    buf[0] = '\0';
    if (!p)
        return;
    p += strlen(pattern);
    size_t n = strcspn(p, "\"");
    if (n >= size)
        n = size - 1;
    memcpy(buf, p, n);
    buf[n] = '\0';
}

/* The page's 4-byte pixels of a mode as glint diff reads a PNG: 3 bytes. */
static void shown_rgb8(int mode, int pixels, uint8_t *rgba, uint8_t *rgb)
{
    assert_int_equal(gx_frames_show(mode, rgba), 0);
    for (int i = 0; i < pixels; i++)
        memcpy(rgb + 3 * i, rgba + 4 * i, 3);
}

/* FLIP in the metrics is glint diff's on the two 8-bit images the page
 * shows: glint_flip_ldr (on every core, where the page uses one thread)
 * and glint_flip_stats_of called here, the whole image at the default
 * ppd; the texts are "%.5f" of the same values, the FLIP view its magma. */
static void frames_flip_is_glint_diffs(void **state)
{
    (void)state;
    enum { W = 37, H = 23, N = W * H };
    static float ref[4 * N], img[4 * N];
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            float *r = ref + 4 * (y * W + x), *m = img + 4 * (y * W + x);
            float dx = (float)(x - 18) / 10.0f, dy = (float)(y - 11) / 8.0f;
            float d2 = dx * dx + dy * dy, on = d2 < 1.0f ? 1.0f : 0.0f;
            for (int k = 0; k < 3; k++) {
                float base = on ? 0.2f + 0.1f * (float)k : 0.012f;
                r[k] = base + on * 0.8f * expf(-6.0f * d2);
                m[k] = base + on * 0.8f * expf(-4.0f * d2) * (1.0f - 0.1f * (float)k);
            }
            r[3] = m[3] = on;
        }
    }
    assert_int_equal(gx_frames_load(ref, img, W, H), 0);
    char *json = gx_frames_metrics();
    assert_non_null(json);

    static uint8_t rgba[4 * N], ref8[3 * N], img8[3 * N], magma[3 * N];
    shown_rgb8(GX_VIEW_REFERENCE, N, rgba, ref8);
    shown_rgb8(GX_VIEW_MODEL, N, rgba, img8);
    float *map = NULL;
    glint_flip_stats st;
    glint_error err;
    assert_int_equal(glint_flip_ldr(ref8, img8, W, H, GLINT_FLIP_DEFAULT_PPD, 0, &map, &err),
                     GLINT_OK);
    assert_int_equal(glint_flip_stats_of(map, N, &st, &err), GLINT_OK);
    assert_true(st.mean > 0.001 && st.weighted_median > 0);
    assert_true(number_after(json, "flip_mean") == st.mean);
    assert_true(number_after(json, "flip_median") == st.weighted_median);
    char want[32], got[32];
    snprintf(want, sizeof want, "%.5f", st.mean);
    string_after(json, "flip_mean_text", got, sizeof got);
    assert_string_equal(got, want);
    snprintf(want, sizeof want, "%.5f", st.weighted_median);
    string_after(json, "flip_median_text", got, sizeof got);
    assert_string_equal(got, want);
    gx_free(json);

    /* the FLIP view: glint diff's --flip-map of that map */
    shown_rgb8(GX_VIEW_FLIP, N, rgba, img8);
    glint_image_flip_map(map, W, H, magma);
    assert_memory_equal(img8, magma, sizeof magma);
    free(map);

    /* equal frames: no error, printed as glint diff prints 0 */
    assert_int_equal(gx_frames_load(ref, ref, W, H), 0);
    json = gx_frames_metrics();
    assert_non_null(json);
    assert_true(number_after(json, "flip_mean") == 0);
    string_after(json, "flip_mean_text", got, sizeof got);
    assert_string_equal(got, "0.00000");
    gx_free(json);
    assert_int_equal(gx_frames_show(GX_VIEW_FLIP + 1, rgba), -1);
}

/* The layout the page writes a gx_view_state by: every field at its
 * offsetof, the light's three doubles in a row. */
static void view_state_layout_is_the_struct(void **state)
{
    (void)state;
    char *json = gx_view_state_layout_json();
    assert_non_null(json);
    char want[64];
    snprintf(want, sizeof want, "{\"size\": %zu, ", sizeof(gx_view_state));
    assert_non_null(strstr(json, want));
    static const struct {
        const char *name, *type;
        size_t offset;
    } fields[] = {
        {"scene", "pointer", offsetof(gx_view_state, scene)},
        {"model", "pointer", offsetof(gx_view_state, model)},
        {"n", "f64", offsetof(gx_view_state, n)},
        {"width", "i32", offsetof(gx_view_state, width)},
        {"height", "i32", offsetof(gx_view_state, height)},
        {"azimuth_deg", "f64", offsetof(gx_view_state, azimuth_deg)},
        {"elevation_deg", "f64", offsetof(gx_view_state, elevation_deg)},
        {"distance", "f64", offsetof(gx_view_state, distance)},
        {"light_set", "i32", offsetof(gx_view_state, light_set)},
        {"geometry", "i32", offsetof(gx_view_state, geometry)},
    };
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        char field[96];
        snprintf(field, sizeof field, "\"%s\": {\"offset\": %zu, \"type\": \"%s\"}",
                 fields[i].name, fields[i].offset, fields[i].type);
        if (!strstr(json, field))
            fail_msg("%s lacks %s", json, field);
    }
    snprintf(want, sizeof want, "\"light\": {\"offset\": %zu, \"type\": \"f64\", \"count\": 3}",
             offsetof(gx_view_state, light));
    assert_non_null(strstr(json, want));
    gx_free(json);
}

/* The ticks as the page gets them: [0, 90] degrees in at most 5 is 0, 30,
 * 60, 90 (10 gives 10 ticks, 15 gives 7); [1, 1000] on a log axis is its
 * four decades, with 2..9 x 10^k unlabelled between; [-0.05, 0.05] in at
 * most 6 steps by 0.02 with the typographic minus. */
static void ticks_json_is_the_plots_ticks(void **state)
{
    (void)state;
    char *json = gx_ticks_json(0, 2, 0, 90, 5);
    assert_non_null(json);
    assert_string_equal(json, "{\"values\": [0, 30, 60, 90], "
                              "\"labels\": [\"0°\", \"30°\", \"60°\", \"90°\"], "
                              "\"minor\": [], \"step\": 30}");
    gx_free(json);
    json = gx_ticks_json(1, 0, 1, 1000, 8);
    assert_non_null(json);
    assert_non_null(strstr(json, "\"values\": [1, 10, 100, 1000], "
                                 "\"labels\": [\"1\", \"10\", \"100\", \"1000\"], "
                                 "\"minor\": [2, 3, 4, 5, 6, 7, 8, 9, 20, "));
    assert_non_null(strstr(json, ", 900], \"step\": 0}"));
    gx_free(json);
    json = gx_ticks_json(0, 0, -0.05, 0.05, 6);
    assert_non_null(json);
    assert_non_null(strstr(json, "\"labels\": [\"−0.04\", \"−0.02\", \"0.00\", \"0.02\", "
                                 "\"0.04\"]"));
    gx_free(json);
    /* a bad scale, format or range */
    assert_null(gx_ticks_json(2, 0, 0, 1, 5));
    assert_null(gx_ticks_json(0, 3, 0, 1, 5));
    assert_null(gx_ticks_json(0, 0, 1, 1, 5));
    assert_null(gx_ticks_json(1, 0, 0, 10, 5));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(models_json_lists_the_table),
        cmocka_unit_test(curve_is_the_lobe),
        cmocka_unit_test(zones_in_degrees),
        cmocka_unit_test(parse_errors_carry_the_position),
        cmocka_unit_test(metrics_json_is_the_table),
        cmocka_unit_test(fit_lowers_the_metric),
        cmocka_unit_test(scenes_are_packed_by_group),
        cmocka_unit_test(view_state_layout_is_the_struct),
        cmocka_unit_test(ticks_json_is_the_plots_ticks),
        cmocka_unit_test(composite_encodes_flips_and_compares),
        cmocka_unit_test(frames_flip_is_glint_diffs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
