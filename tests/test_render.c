/* The renderer against what a sphere must look like, computed here: where
 * its highlight is and how bright, how large its silhouette is, what
 * changes with the model, and that threads do not change a bit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/fixed.h"
#include "glint/lobe.h"
#include "image.h"
#include "render.h"

#ifndef GLINT_TEST_SOURCE_DIR
#define GLINT_TEST_SOURCE_DIR "."
#endif

#define PI 3.14159265358979323846

typedef struct v3 {
    double x, y, z;
} v3;
static v3 mk(double x, double y, double z) { return (v3){x, y, z}; }
static v3 plus(v3 a, v3 b) { return mk(a.x + b.x, a.y + b.y, a.z + b.z); }
static v3 minus(v3 a, v3 b) { return mk(a.x - b.x, a.y - b.y, a.z - b.z); }
static v3 times(v3 a, double s) { return mk(a.x * s, a.y * s, a.z * s); }
static double dotp(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static v3 unit(v3 a) { return times(a, 1.0 / sqrt(dotp(a, a))); }

enum { W = 161, H = 121 };
static const double FOV = 40.0, DIST = 3.0;

static glint_mesh sphere;
static double radius;
static v3 centre;

static int setup(void **state)
{
    (void)state;
    glint_error err;
    if (glint_scene_build("sphere", &sphere, &err) != GLINT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return -1;
    }
    glint_vec3 c;
    glint_mesh_bounds(&sphere, &c, &radius);
    centre = mk(c.x, c.y, c.z);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    glint_mesh_free(&sphere);
    return 0;
}

/* The camera at azimuth 0, elevation 0: on +z, looking down -z, y up. */
static v3 eye(void) { return plus(centre, mk(0, 0, DIST * radius)); }

static double focal(void) { return 0.5 * H / tan(0.5 * FOV * PI / 180.0); }

static glint_render_desc desc_for(glint_model_id id, v3 light)
{
    glint_render_desc d = {
        .mesh = &sphere, .width = W, .height = H, .model = glint_model_get(id), .n = 50,
        .camera_set = 1, .azimuth_deg = 0, .elevation_deg = 0, .distance = DIST, .fov_deg = FOV,
        .light_count = 1, .material_set = 1, .ambient = 0.05, .threads = 1,
    };
    d.lights[0] = (glint_light){.kind = GLINT_LIGHT_DIRECTIONAL,
                                .v = {light.x, light.y, light.z}, .color = {1, 1, 1},
                                .intensity = 1};
    d.diffuse = (glint_vec3){0.4, 0.3, 0.2};
    d.specular = (glint_vec3){1, 1, 1};
    return d;
}

/* The ray through pixel (x, y)'s centre meets the unit-radius sphere at P
 * (returns 0 if it misses). */
static int hit(double px, double py, v3 *p)
{
    v3 dir = unit(mk((px - 0.5 * W) / focal(), -(py - 0.5 * H) / focal(), -1.0));
    v3 o = minus(eye(), centre);
    double b = dotp(o, dir), c = dotp(o, o) - radius * radius, disc = b * b - c;
    if (disc < 0)
        return 0;
    *p = plus(eye(), times(dir, -b - sqrt(disc)));
    return 1;
}

static void highlight_where_the_normal_bisects_light_and_view(void **state)
{
    (void)state;
    v3 l = unit(mk(-0.4, 0.5, 1.0));
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, l);
    glint_frame f;
    glint_error err;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_OK);

    /* The point whose normal bisects L and V (V depends on the point). */
    v3 n = l;
    for (int it = 0; it < 100; it++) {
        v3 p = plus(centre, times(n, radius));
        n = unit(plus(l, unit(minus(eye(), p))));
    }
    v3 p = minus(plus(centre, times(n, radius)), eye());
    double sx = 0.5 * W + focal() * p.x / -p.z, sy = 0.5 * H - focal() * p.y / -p.z;

    size_t best = 0;
    for (size_t i = 1; i < (size_t)W * H; i++)
        if (f.specular[i] > f.specular[best])
            best = i;
    double bx = (double)(best % W) + 0.5, by = (double)(best / W) + 0.5;
    if (hypot(bx - sx, by - sy) > 1.5)
        fail_msg("brightest specular pixel at (%g, %g), the bisecting normal projects to (%g, %g)",
                 bx, by, sx, sy);

    /* That pixel's value, shaded here from the exact sphere. */
    v3 q;
    assert_true(hit(bx, by, &q));
    v3 nq = unit(minus(q, centre)), vq = unit(minus(eye(), q));
    double nl = dotp(nq, l), nh = dotp(nq, unit(plus(l, vq)));
    double spec = glint_phong_f64(nh, 50);
    if (fabs(f.specular[best] - spec) > 2e-3)
        fail_msg("specular %.6f, the exact sphere gives %.6f", f.specular[best], spec);
    double want[3] = {0.05 * 0.4 + 0.4 * nl + spec, 0.05 * 0.3 + 0.3 * nl + spec,
                      0.05 * 0.2 + 0.2 * nl + spec};
    for (int k = 0; k < 3; k++)
        if (fabs(f.rgb[3 * best + (size_t)k] - want[k]) > 3e-3)
            fail_msg("channel %d: %.6f, the shading formula gives %.6f", k, f.rgb[3 * best + (size_t)k],
                     want[k]);
    glint_frame_free(&f);
}

static void silhouette_matches_the_projected_disc(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK, unit(mk(0, 0, 1)));
    glint_frame f;
    assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
    size_t covered = 0, exact = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            v3 p;
            covered += f.coverage[(size_t)y * W + (size_t)x] >= 128;
            exact += (size_t)hit(x + 0.5, y + 0.5, &p);
        }
    /* The disc's area in closed form: a sphere seen from distance D has the
     * angular radius asin(r / D). */
    double rpx = focal() * tan(asin(1.0 / DIST));
    double area = PI * rpx * rpx;
    if (fabs((double)covered - area) > 2 * PI * rpx * 0.75 + 0.01 * area)
        fail_msg("%zu covered pixels, the disc has %.1f", covered, area);
    if (fabs((double)covered - (double)exact) > 2 * PI * rpx * 0.5)
        fail_msg("%zu covered pixels, %zu pixel centres hit the exact sphere", covered, exact);
    glint_frame_free(&f);
}

/* A formula is shaded through its batch form: c^n typed gives phong's
 * frame bit for bit (both call powf per element). */
static void a_typed_formula_renders_as_its_row(void **state)
{
    (void)state;
    v3 l = unit(mk(0.3, 0.4, 1.0));
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, l);
    glint_model *typed;
    assert_int_equal(glint_model_parse("c^n", &typed, NULL), GLINT_OK);
    glint_frame a, b;
    assert_int_equal(glint_render(&d, &a, NULL), GLINT_OK);
    d.model = typed;
    d.threads = 3;
    assert_int_equal(glint_render(&d, &b, NULL), GLINT_OK);
    assert_memory_equal(a.rgb, b.rgb, 3 * sizeof *a.rgb * W * H);
    assert_memory_equal(a.specular, b.specular, sizeof *a.specular * W * H);
    glint_frame_free(&a);
    glint_frame_free(&b);
    glint_model_free(typed);
}

/* ---- the integer forms (glint/fixed.h) as the lobe ---- */

static glint_model *fixed_model(glint_fixed_kind kind, glint_fixed_divider divider)
{
    glint_fixed_form form = {.kind = kind, .divider = divider};
    glint_model *m = NULL;
    assert_int_equal(glint_model_fixed(&form, &m, NULL), GLINT_OK);
    return m;
}

/* A render with an integer form: every specular value a multiple of 2^-16
 * (the banding), the colour moved by exactly the specular change, and
 * each pixel within what rounding c to Q0.16 and q to the nearest allows
 * of the float render: 1 LSB plus half an input step times the formula's
 * steepest slope, measured here on the f64 model. */
static void an_integer_form_shades_in_steps_of_one_lsb(void **state)
{
    (void)state;
    static const glint_fixed_divider dividers[] = {GLINT_FIXED_DIVIDE, GLINT_FIXED_NEWTON};
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK_MOD, unit(mk(0.3, 0.4, 1.0)));
    glint_frame fl;
    assert_int_equal(glint_render(&d, &fl, NULL), GLINT_OK);
    double slope = 0;
    for (int i = 0; i < 65536; i++) {
        double a = i / 65536.0, b = (i + 1) / 65536.0;
        slope = fmax(slope, fabs(d.model->f64(d.model, b, 50) - d.model->f64(d.model, a, 50)) *
                                65536.0);
    }
    /* divide: 0.5 LSB; newton: under 0.8 (glint/fixed.h); both under 1 */
    double bound = (1.0 + 0.5 + 0.5 * slope) / 65536.0;
    size_t fractional = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        double q = fl.specular[i] * 65536.0;
        fractional += q != floor(q);
    }
    assert_true(fractional > 1000); /* the float render is not banded */
    for (size_t v = 0; v < 2; v++) {
        glint_model *m = fixed_model(GLINT_FIXED_SCHLICK_MOD, dividers[v]);
        d.model = m;
        glint_frame f;
        assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
        assert_memory_equal(f.coverage, fl.coverage, (size_t)W * H);
        double se = 0;
        size_t covered = 0, lit = 0;
        for (size_t i = 0; i < (size_t)W * H; i++) {
            double q = f.specular[i] * 65536.0;
            if (q != floor(q) || q < 0 || q > 65536)
                fail_msg("%s pixel %zu: specular %.9g is not a multiple of 1/65536 in [0, 1]",
                         m->name, i, (double)f.specular[i]);
            double ds = (double)f.specular[i] - fl.specular[i];
            if (fabs(ds) > bound)
                fail_msg("%s pixel %zu: %.9g against the float %.9g, more than %.3g apart",
                         m->name, i, (double)f.specular[i], (double)fl.specular[i], bound);
            lit += q > 0;
            for (int k = 0; k < 3; k++) {
                double dc = (double)f.rgb[3 * i + (size_t)k] - fl.rgb[3 * i + (size_t)k];
                if (fabs(dc - ds) > 1e-6)
                    fail_msg("%s pixel %zu channel %d: colour moved %.7f, specular %.7f",
                             m->name, i, k, dc, ds);
                if (f.coverage[i]) {
                    se += dc * dc;
                    covered++;
                }
            }
        }
        assert_true(lit > 500);
        /* the linear image's PSNR (peak 1) over the object */
        double psnr = 10.0 * log10((double)covered / se);
        if (!(psnr > 80.0))
            fail_msg("%s: PSNR %.2f dB against the float render", m->name, psnr);
        glint_frame_free(&f);
        glint_model_free(m);
    }
    glint_frame_free(&fl);
}

/* Where the integer form is exact, the fixed render is the float one with
 * c rounded to Q0.16: schlick and lut256 at n = 1 give q = c, and phong's
 * specular term at n = 1 is c itself. */
static void an_exact_integer_form_renders_c_quantised(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, unit(mk(0.3, 0.4, 1.0)));
    d.n = 1;
    glint_frame ref;
    assert_int_equal(glint_render(&d, &ref, NULL), GLINT_OK);
    glint_fixed_form forms[] = {{.kind = GLINT_FIXED_SCHLICK},
                                {.kind = GLINT_FIXED_SCHLICK, .divider = GLINT_FIXED_NEWTON},
                                {.kind = GLINT_FIXED_LUT256}};
    for (size_t v = 0; v < sizeof forms / sizeof forms[0]; v++) {
        glint_model *m = NULL;
        assert_int_equal(glint_model_fixed(&forms[v], &m, NULL), GLINT_OK);
        d.model = m;
        glint_frame f;
        assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
        size_t lit = 0;
        for (size_t i = 0; i < (size_t)W * H; i++) {
            double c = ref.specular[i];
            double want = c <= 0 ? 0 : floor(c * 65536.0 + 0.5) / 65536.0;
            if ((double)f.specular[i] != want)
                fail_msg("%s pixel %zu: %.9g, want %.9g (c = %.9g rounded)", m->name, i,
                         (double)f.specular[i], want, c);
            lit += want > 0;
        }
        assert_true(lit > 1000);
        glint_frame_free(&f);
        glint_model_free(m);
    }
    glint_frame_free(&ref);
}

/* A lobe that is inf or NaN somewhere is refused, naming where. */
static void a_lobe_that_is_not_finite_is_refused(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, unit(mk(0.3, 0.4, 1.0)));
    glint_model *bad;
    assert_int_equal(glint_model_parse("c / (n (1 - c))", &bad, NULL), GLINT_OK);
    d.model = bad;
    glint_frame f;
    glint_error err;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_NOT_FINITE);
    assert_non_null(strstr(err.message, "n = 50 gives inf at c = 1"));
    assert_null(f.rgb);
    glint_model_free(bad);
}

static void the_model_changes_only_the_specular_term(void **state)
{
    (void)state;
    v3 l = unit(mk(0.3, 0.4, 1.0));
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, l);
    glint_frame ref;
    assert_int_equal(glint_render(&d, &ref, NULL), GLINT_OK);
    for (size_t r = 1; r < glint_model_count(); r++) {
        d.model = glint_model_at(r);
        glint_frame f;
        assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
        assert_memory_equal(f.coverage, ref.coverage, (size_t)W * H);
        size_t differ = 0;
        for (size_t i = 0; i < (size_t)W * H; i++) {
            double ds = (double)f.specular[i] - ref.specular[i];
            differ += fabs(ds) > 1e-3;
            for (int k = 0; k < 3; k++) {
                double dc = (double)f.rgb[3 * i + (size_t)k] - ref.rgb[3 * i + (size_t)k];
                if (fabs(dc - ds) > 1e-5)
                    fail_msg("%s pixel %zu channel %d: colour moved %.7f, specular %.7f",
                             d.model->name, i, k, dc, ds);
            }
        }
        assert_true(differ > 20); /* and the specular term did change */
        glint_frame_free(&f);
    }
    glint_frame_free(&ref);
}

static void phong_geometry_shades_the_reflection_against_the_view(void **state)
{
    (void)state;
    v3 l = unit(mk(0.5, 0.3, 1.0));
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK, l);
    d.geometry = GLINT_GEOMETRY_PHONG;
    glint_frame f;
    assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
    /* Away from the highlight's peak as well: every 7th covered pixel whose
     * centre hits the exact sphere well inside the silhouette. */
    size_t checked = 0;
    for (size_t i = 0; i < (size_t)W * H; i += 7) {
        v3 q;
        double px = (double)(i % W) + 0.5, py = (double)(i / W) + 0.5;
        if (f.coverage[i] != 255 || !hit(px, py, &q))
            continue;
        v3 nq = unit(minus(q, centre)), vq = unit(minus(eye(), q));
        if (dotp(nq, vq) < 0.3)
            continue;
        double nl = dotp(nq, l);
        v3 r = minus(times(nq, 2 * nl), l);
        double want = nl > 0 ? glint_schlick_f64(dotp(r, vq), 50) : 0.0;
        if (fabs(f.specular[i] - want) > 5e-3)
            fail_msg("pixel (%g, %g): R.V lobe %.6f, the exact sphere gives %.6f", px, py,
                     f.specular[i], want);
        checked++;
    }
    assert_true(checked > 300);
    glint_frame_free(&f);
}

static void normalize_scales_the_lobe_by_its_energy(void **state)
{
    (void)state;
    v3 l = unit(mk(-0.3, 0.2, 1.0));
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK_MOD, l);
    glint_frame plain, norm;
    assert_int_equal(glint_render(&d, &plain, NULL), GLINT_OK);
    d.normalize = 1;
    assert_int_equal(glint_render(&d, &norm, NULL), GLINT_OK);
    /* (n + 1) times the integral of f over [0, 1], by Simpson here */
    double sum = 0;
    const int m = 200000;
    for (int i = 0; i <= m; i++)
        sum += glint_schlick_mod_f64((double)i / m, 50) * (i == 0 || i == m ? 1 : i % 2 ? 4 : 2);
    double energy = 51.0 * sum / (3.0 * m), s = 1.0 / energy;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        assert_true(norm.specular[i] == plain.specular[i]); /* the lobe itself is unchanged */
        for (int k = 0; k < 3; k++) {
            double dc = (double)norm.rgb[3 * i + (size_t)k] - plain.rgb[3 * i + (size_t)k];
            double want = (s - 1.0) * plain.specular[i];
            if (fabs(dc - want) > 2e-5)
                fail_msg("pixel %zu: normalized adds %.7f, 1/energy - 1 = %.6f gives %.7f", i, dc,
                         s - 1, want);
        }
    }
    glint_frame_free(&plain);
    glint_frame_free(&norm);
}

static void threads_do_not_change_a_bit(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK_MOD, unit(mk(-0.2, 0.6, 1.0)));
    d.ssaa = 3;
    glint_frame one, two;
    assert_int_equal(glint_render(&d, &one, NULL), GLINT_OK);
    d.threads = 2;
    assert_int_equal(glint_render(&d, &two, NULL), GLINT_OK);
    assert_memory_equal(one.rgb, two.rgb, 3 * sizeof(float) * W * H);
    assert_memory_equal(one.specular, two.specular, sizeof(float) * W * H);
    assert_memory_equal(one.coverage, two.coverage, (size_t)W * H);
    glint_frame_free(&two);
    d.threads = 7; /* more threads than cores, ranges of odd sizes */
    assert_int_equal(glint_render(&d, &two, NULL), GLINT_OK);
    assert_memory_equal(one.rgb, two.rgb, 3 * sizeof(float) * W * H);
    glint_frame_free(&two);
    /* without the specular array: the same colour and coverage */
    d.threads = 3;
    d.skip_specular = 1;
    assert_int_equal(glint_render(&d, &two, NULL), GLINT_OK);
    assert_null(two.specular);
    assert_memory_equal(one.rgb, two.rgb, 3 * sizeof(float) * W * H);
    assert_memory_equal(one.coverage, two.coverage, (size_t)W * H);
    glint_frame_free(&one);
    glint_frame_free(&two);
}

/* Many tiles, several groups, a point light and Phong's geometry: the
 * same bits for any number of threads. The chart is closed, so what is
 * seen from behind is skipped; drawing it as an open mesh covers the same
 * samples (a ray from outside meets a front face wherever it meets a back
 * one) and shades all but a few silhouette pixels alike. */
static void many_tiles_and_groups_do_not_depend_on_threads(void **state)
{
    (void)state;
    glint_mesh chart;
    glint_error err;
    assert_int_equal(glint_scene_build("chart", &chart, &err), GLINT_OK);
    assert_true(chart.closed);
    enum { CW = 331, CH = 197 };
    for (int variant = 0; variant < 2; variant++) {
        glint_render_desc d = {.mesh = &chart, .width = CW, .height = CH,
                               .model = glint_model_get(GLINT_MODEL_SCHLICK), .n = 50,
                               .threads = 1};
        if (variant) {
            d.geometry = GLINT_GEOMETRY_PHONG;
            d.light_count = 2;
            d.lights[0] = (glint_light){.kind = GLINT_LIGHT_POINT, .v = {-3, 4, 9}};
            d.lights[1] = (glint_light){.kind = GLINT_LIGHT_DIRECTIONAL, .v = {1, 1, 1},
                                        .color = {0.2, 0.3, 1}, .intensity = 0.5};
        }
        glint_frame one, more;
        assert_int_equal(glint_render(&d, &one, NULL), GLINT_OK);
        const unsigned counts[2] = {2, 5};
        for (int k = 0; k < 2; k++) {
            d.threads = counts[k];
            assert_int_equal(glint_render(&d, &more, NULL), GLINT_OK);
            assert_memory_equal(one.rgb, more.rgb, 3 * sizeof(float) * CW * CH);
            assert_memory_equal(one.specular, more.specular, sizeof(float) * CW * CH);
            assert_memory_equal(one.coverage, more.coverage, (size_t)CW * CH);
            glint_frame_free(&more);
        }
        chart.closed = 0;
        assert_int_equal(glint_render(&d, &more, NULL), GLINT_OK);
        chart.closed = 1;
        assert_memory_equal(one.coverage, more.coverage, (size_t)CW * CH);
        size_t covered = 0, differ = 0;
        for (size_t i = 0; i < (size_t)CW * CH; i++) {
            covered += one.coverage[i] != 0;
            differ += memcmp(&one.rgb[3 * i], &more.rgb[3 * i], 3 * sizeof(float)) != 0;
        }
        assert_true(covered > 1000);
        if (differ * 100 > covered)
            fail_msg("open and closed draws differ at %zu of %zu covered pixels", differ, covered);
        glint_frame_free(&one);
        glint_frame_free(&more);
    }
    glint_mesh_free(&chart);
}

/* From inside a closed sphere every ray meets the surface: every pixel is
 * covered, whatever the clipping did to the triangles next to the eye (the
 * near plane cuts them and the guard band cuts those that project far off
 * the screen). */
static void inside_the_sphere_every_pixel_is_covered(void **state)
{
    (void)state;
    const double dist[4] = {0.5, 0.99, 0.9999, 0.9999}, fov[4] = {150, 150, 150, 0.2};
    for (int k = 0; k < 4; k++) {
        glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK, unit(mk(0.3, 0.5, 1)));
        d.distance = dist[k];
        d.fov_deg = fov[k];
        d.ssaa = 2;
        glint_frame one, two;
        assert_int_equal(glint_render(&d, &one, NULL), GLINT_OK);
        d.threads = 2;
        assert_int_equal(glint_render(&d, &two, NULL), GLINT_OK);
        for (size_t i = 0; i < (size_t)W * H; i++)
            if (one.coverage[i] != 255)
                fail_msg("eye at %g radii, fov %g: pixel (%zu, %zu) has coverage %d", dist[k],
                         fov[k], i % W, i / W, one.coverage[i]);
        assert_memory_equal(one.rgb, two.rgb, 3 * sizeof(float) * W * H);
        glint_frame_free(&one);
        glint_frame_free(&two);
    }
}

/* A square seen through a very narrow field of view: its corners project
 * ten thousand image widths off the screen (the guard band clips them), and
 * its two triangles still cover every pixel exactly once, lit alike. */
static void a_square_far_larger_than_the_screen_covers_it(void **state)
{
    (void)state;
    glint_vec3 pos[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    glint_vec3 nrm[4] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    glint_mesh m = {.positions = pos, .normals = nrm, .indices = idx, .vertex_count = 4,
                    .triangle_count = 2};
    const double fov[4] = {1e-7, 1e-4, 1e-3, 1e-2};
    for (int k = 0; k < 4; k++) {
        glint_render_desc d = desc_for(GLINT_MODEL_PHONG, unit(mk(0.2, 0.1, 1)));
        d.mesh = &m;
        d.fov_deg = fov[k];
        d.azimuth_deg = 3;
        d.elevation_deg = 2;
        glint_frame f;
        assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
        for (size_t i = 0; i < (size_t)W * H; i++) {
            if (f.coverage[i] != 255)
                fail_msg("fov %g: pixel (%zu, %zu) has coverage %d", fov[k], i % W, i / W,
                         f.coverage[i]);
            if (fabs(f.rgb[3 * i] - f.rgb[0]) > 1e-3)
                fail_msg("fov %g: pixel (%zu, %zu) is %g, the corner %g", fov[k], i % W, i / W,
                         f.rgb[3 * i], f.rgb[0]);
        }
        glint_frame_free(&f);
    }
}

/* Vertices at NaN (a mesh the loader would refuse, given through the API)
 * take their triangles out of the picture and nothing else: the rest of the
 * sphere is drawn as before. Vertices at infinity or at 1e308 make the
 * framing absurd, but the frame is still drawn, finite, with no overflow
 * for the sanitizers to find. */
static void vertices_at_nan_or_infinity_take_only_their_triangles(void **state)
{
    (void)state;
    glint_mesh m = sphere;
    glint_vec3 *pos = malloc(m.vertex_count * sizeof *pos);
    memcpy(pos, m.positions, m.vertex_count * sizeof *pos);
    size_t bad[3] = {m.vertex_count / 3, m.vertex_count / 2, 2 * m.vertex_count / 3};
    for (int k = 0; k < 3; k++)
        pos[bad[k]].x = NAN;
    m.positions = pos;
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK, unit(mk(0, 0, 1)));
    glint_frame ref, f;
    assert_int_equal(glint_render(&d, &ref, NULL), GLINT_OK);
    d.mesh = &m;
    d.threads = 2;
    assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
    size_t covered = 0, lost = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        covered += ref.coverage[i] == 255;
        lost += ref.coverage[i] == 255 && f.coverage[i] != 255;
        assert_true(isfinite(f.rgb[3 * i]));
    }
    /* at most the pixels of the triangles around three vertices */
    if (lost > covered / 50)
        fail_msg("%zu of %zu covered pixels lost", lost, covered);
    glint_frame_free(&f);
    const double far[3] = {INFINITY, -INFINITY, -1e308};
    for (int k = 0; k < 3; k++) {
        memcpy(pos, sphere.positions, m.vertex_count * sizeof *pos);
        pos[bad[k]].y = far[k];
        assert_int_equal(glint_render(&d, &f, NULL), GLINT_OK);
        for (size_t i = 0; i < 3 * (size_t)W * H; i++)
            assert_true(isfinite(f.rgb[i]));
        glint_frame_free(&f);
    }
    glint_frame_free(&ref);
    free(pos);
}

/* A triangle with an index past the vertices is refused and named. */
static void a_bad_vertex_index_is_refused(void **state)
{
    (void)state;
    glint_mesh m = sphere;
    uint32_t *idx = malloc(3 * m.triangle_count * sizeof *idx);
    memcpy(idx, m.indices, 3 * m.triangle_count * sizeof *idx);
    size_t bad = m.triangle_count - 7;
    idx[3 * bad + 1] = (uint32_t)m.vertex_count;
    m.indices = idx;
    glint_render_desc d = desc_for(GLINT_MODEL_SCHLICK, unit(mk(0, 0, 1)));
    d.mesh = &m;
    glint_frame f;
    glint_error err;
    char want[64];
    snprintf(want, sizeof want, "triangle %zu:", bad);
    for (unsigned t = 1; t <= 3; t++) {
        d.threads = t;
        assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_INVALID);
        assert_non_null(strstr(err.message, want));
        assert_null(f.rgb);
    }
    free(idx);
}

/* A renderer drawing frame after frame, of other sizes and scenes in
 * between, and of a mesh changed in place, gives the same frames as fresh
 * renders. */
static void a_kept_renderer_draws_what_a_fresh_one_does(void **state)
{
    (void)state;
    glint_mesh teapot;
    assert_int_equal(glint_scene_build("teapot", &teapot, NULL), GLINT_OK);
    glint_render_desc a = desc_for(GLINT_MODEL_SG, unit(mk(-0.2, 0.6, 1.0)));
    glint_render_desc b = a;
    b.mesh = &teapot;
    b.width = 70;
    b.height = 50;
    b.ssaa = 3;
    b.threads = 2;
    glint_frame fresh_a, fresh_b, kept = {0};
    assert_int_equal(glint_render(&a, &fresh_a, NULL), GLINT_OK);
    assert_int_equal(glint_render(&b, &fresh_b, NULL), GLINT_OK);
    glint_renderer *r = glint_renderer_create();
    assert_non_null(r);
    const glint_render_desc *order[4] = {&a, &b, &b, &a};
    for (int k = 0; k < 4; k++) {
        const glint_frame *want = order[k] == &a ? &fresh_a : &fresh_b;
        assert_int_equal(glint_renderer_draw(r, order[k], &kept, NULL), GLINT_OK);
        assert_int_equal(kept.width, want->width);
        size_t px = (size_t)want->width * (size_t)want->height;
        assert_memory_equal(kept.rgb, want->rgb, 3 * px * sizeof(float));
        assert_memory_equal(kept.specular, want->specular, px * sizeof(float));
        assert_memory_equal(kept.coverage, want->coverage, px);
    }
    /* the teapot's positions changed in place after a frame of it: the
     * kept renderer frames the changed mesh (its bounds, and so its
     * camera, are not the last frame's) */
    assert_int_equal(glint_renderer_draw(r, &b, &kept, NULL), GLINT_OK);
    for (size_t i = 0; i < teapot.vertex_count; i++)
        teapot.positions[i].y *= 1.5;
    glint_frame fresh_c;
    assert_int_equal(glint_render(&b, &fresh_c, NULL), GLINT_OK);
    assert_int_equal(glint_renderer_draw(r, &b, &kept, NULL), GLINT_OK);
    size_t px = (size_t)fresh_c.width * (size_t)fresh_c.height;
    assert_memory_not_equal(fresh_c.coverage, fresh_b.coverage, px);
    assert_memory_equal(kept.rgb, fresh_c.rgb, 3 * px * sizeof(float));
    assert_memory_equal(kept.coverage, fresh_c.coverage, px);
    glint_renderer_destroy(r);
    glint_frame_free(&kept);
    glint_frame_free(&fresh_a);
    glint_frame_free(&fresh_b);
    glint_frame_free(&fresh_c);
    glint_mesh_free(&teapot);
}

static void bad_descriptions_are_refused(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    glint_frame f;
    glint_error err;
    d.width = 0;
    d.height = -3;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "size"));
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    d.width = GLINT_RENDER_MAX_SIZE + 1;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    d.ssaa = 9;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    d.n = -2;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    d.lights[0].v = (glint_vec3){0, 0, 0};
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    glint_model broken = *d.model;
    broken.batch = NULL;
    d.model = &broken;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_INVALID);
    glint_mesh empty = {0};
    d = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    d.mesh = &empty;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_INVALID);
    assert_null(f.rgb);
}

/* The zero fields stand for what render.h says they do: a description of
 * zeros and one that spells those values out give the same frame, and a
 * field that is set is kept. */
static void zero_fields_stand_for_the_documented_defaults(void **state)
{
    (void)state;
    glint_render_desc zero = {.mesh = &sphere, .threads = 2};
    glint_render_desc r = glint_render_desc_resolved(&zero);
    assert_int_equal(r.width, 800);
    assert_int_equal(r.height, 600);
    assert_true(r.n == 50.0);
    assert_int_equal(r.camera_set, 1);
    assert_true(r.azimuth_deg == 30.0 && r.elevation_deg == 20.0 && r.distance == 3.0);
    assert_true(r.fov_deg == 40.0);
    assert_int_equal(r.material_set, 1);
    assert_true(r.diffuse.x == 0.5 && r.diffuse.y == 0.12 && r.diffuse.z == 0.08);
    assert_true(r.specular.x == 1.0 && r.specular.y == 1.0 && r.specular.z == 1.0);
    assert_true(r.ambient == 0.04);
    assert_int_equal(r.ssaa, 1);
    assert_int_equal(r.light_count, 0);
    assert_ptr_equal(r.mesh, &sphere);

    glint_render_desc spelled = {
        .mesh = &sphere, .width = 800, .height = 600, .n = 50, .camera_set = 1,
        .azimuth_deg = 30, .elevation_deg = 20, .distance = 3, .fov_deg = 40,
        .material_set = 1, .diffuse = {0.5, 0.12, 0.08}, .specular = {1, 1, 1},
        .ambient = 0.04, .ssaa = 1, .threads = 2};
    glint_frame a, b;
    glint_error err;
    assert_int_equal(glint_render(&zero, &a, &err), GLINT_OK);
    assert_int_equal(glint_render(&spelled, &b, &err), GLINT_OK);
    assert_int_equal(a.width, 800);
    assert_int_equal(a.height, 600);
    assert_memory_equal(a.rgb, b.rgb, 3 * 800 * 600 * sizeof *a.rgb);
    assert_memory_equal(a.coverage, b.coverage, 800 * 600);
    glint_frame_free(&a);
    glint_frame_free(&b);

    glint_render_desc set = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    set.n = 3;
    set.ssaa = 2;
    r = glint_render_desc_resolved(&set);
    assert_int_equal(r.width, W);
    assert_int_equal(r.height, H);
    assert_true(r.n == 3.0 && r.ssaa == 2 && r.azimuth_deg == 0.0 && r.fov_deg == FOV);
    assert_true(r.ambient == 0.05 && r.diffuse.x == 0.4);
}

/* What a render of d gives: GLINT_OK, or the error with `field` in its
 * message. */
static glint_result render_status(const glint_render_desc *d, const char *field)
{
    glint_frame f;
    glint_error err;
    glint_result r = glint_render(d, &f, &err);
    if (r == GLINT_OK)
        glint_frame_free(&f);
    else if (field && !strstr(err.message, field))
        fail_msg("'%s' does not name %s", err.message, field);
    return r;
}

/* The ranges the command states, checked by the library too: each value
 * just inside renders, just outside is GLINT_ERR_DOMAIN naming it. */
static void values_out_of_range_are_refused_by_the_library(void **state)
{
    (void)state;
    const double colour_max = 10000.0, intensity_max = 1e6, position_max = 1e150;
    const double above_colour = nextafter(colour_max, INFINITY);
    const double below_zero = -nextafter(0.0, 1.0);
    glint_render_desc base = desc_for(GLINT_MODEL_SG, unit(mk(0, 0, 1)));
    base.width = 17;
    base.height = 13;
    base.light_count = 2;
    base.lights[1] = base.lights[0];
    glint_render_desc d;

    double inside[] = {0.0, colour_max};
    double outside[] = {above_colour, below_zero, NAN, INFINITY};
    for (int k = 0; k < 3; k++) { /* light 2's colour, the diffuse, the specular */
        const char *field = k == 0 ? "light 2: colour" : k == 1 ? "diffuse colour"
                                                                 : "specular colour";
        for (size_t i = 0; i < sizeof inside / sizeof *inside; i++) {
            d = base;
            glint_vec3 *c = k == 0 ? &d.lights[1].color : k == 1 ? &d.diffuse : &d.specular;
            *c = (glint_vec3){1, inside[i], 1};
            assert_int_equal(render_status(&d, NULL), GLINT_OK);
        }
        for (size_t i = 0; i < sizeof outside / sizeof *outside; i++) {
            d = base;
            glint_vec3 *c = k == 0 ? &d.lights[1].color : k == 1 ? &d.diffuse : &d.specular;
            *c = (glint_vec3){1, 1, outside[i]};
            assert_int_equal(render_status(&d, field), GLINT_ERR_DOMAIN);
        }
    }
    d = base;
    d.lights[0].color = (glint_vec3){2, above_colour, 0};
    glint_frame f;
    glint_error err;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "light 1: colour 2,10000.000000000002,0"));

    d = base;
    d.lights[0].intensity = intensity_max;
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    d.lights[0].intensity = 0.0; /* the default, 1 */
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    const double bad_intensity[] = {nextafter(intensity_max, INFINITY), below_zero, -1, NAN};
    for (size_t i = 0; i < sizeof bad_intensity / sizeof *bad_intensity; i++) {
        d.lights[0].intensity = bad_intensity[i];
        assert_int_equal(render_status(&d, "light 1: intensity"), GLINT_ERR_DOMAIN);
    }

    d = base;
    d.lights[1] = (glint_light){.kind = GLINT_LIGHT_POINT, .v = {0, 0, 4}};
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    d.lights[1].v = (glint_vec3){-position_max, 0, position_max};
    /* far enough to overflow a float, which may be refused, but not for
     * its position */
    if (glint_render(&d, &f, &err) == GLINT_OK)
        glint_frame_free(&f);
    else
        assert_null(strstr(err.message, "position"));
    d.lights[1].v = (glint_vec3){0, nextafter(-position_max, -INFINITY), 0};
    assert_int_equal(render_status(&d, "light 2: position"), GLINT_ERR_DOMAIN);
    d.lights[1].v = (glint_vec3){NAN, 0, 0};
    assert_int_equal(render_status(&d, "light 2: position"), GLINT_ERR_DOMAIN);

    d = base;
    d.ambient = 1.0;
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    d.ambient = 0.0;
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    const double bad_ambient[] = {nextafter(1.0, 2.0), below_zero, NAN};
    for (size_t i = 0; i < sizeof bad_ambient / sizeof *bad_ambient; i++) {
        d.ambient = bad_ambient[i];
        assert_int_equal(render_status(&d, "ambient"), GLINT_ERR_DOMAIN);
    }

    d = base;
    d.width = 1;
    d.height = GLINT_RENDER_MAX_SIZE;
    d.fov_deg = 0.05; /* a narrow view keeps the tall frame quick */
    assert_int_equal(render_status(&d, NULL), GLINT_OK);
    d.height = GLINT_RENDER_MAX_SIZE + 1;
    assert_int_equal(render_status(&d, "image size 1x16385"), GLINT_ERR_DOMAIN);
    d.height = -1;
    assert_int_equal(render_status(&d, "image size"), GLINT_ERR_DOMAIN);

    /* the camera's public calls check the same */
    d = base;
    d.specular.y = above_colour;
    float vp[16];
    glint_render_lighting li;
    assert_int_equal(glint_render_view_projection(&d, vp, NULL, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "specular colour"));
    assert_int_equal(glint_render_lighting_of(&d, &li, &err), GLINT_ERR_DOMAIN);
    d = base;
    assert_int_equal(glint_render_lighting_of(&d, &li, &err), GLINT_OK);
}


/* ---- golden images ---- */

/* Renders the scene small and odd-sized with a fixed camera and light and
 * compares with tests/golden/render_NAME.png: mean difference under 0.5
 * of 1/255 and at most 0.5 % of the pixels off by more than 8/255 (room
 * for libm's last bits, not for a changed picture). On failure it writes
 * NAME.expected.png, .actual.png and .diff.png here and says how to
 * update; GLINT_UPDATE_GOLDEN=1 rewrites the golden. */
static void check_golden(const char *name, const char *scene_or_file, glint_model_id id)
{
    glint_mesh mesh;
    glint_error err;
    glint_result r = glint_scene_exists(scene_or_file) ? glint_scene_build(scene_or_file, &mesh, &err)
                                                       : glint_mesh_load(scene_or_file, &mesh, &err);
    if (r != GLINT_OK)
        fail_msg("%s: %s", name, err.message);
    glint_render_desc d = {.mesh = &mesh, .width = 61, .height = 47, .model = glint_model_get(id), .n = 30,
                           .camera_set = 1, .azimuth_deg = 35, .elevation_deg = 25, .distance = 2.6,
                           .ssaa = 2, .threads = 2};
    glint_frame f;
    assert_int_equal(glint_render(&d, &f, &err), GLINT_OK);
    uint8_t *got = malloc(3 * 61 * 47);
    glint_image_encode_srgb(f.rgb, 61, 47, got);
    glint_frame_free(&f);
    glint_mesh_free(&mesh);
    char golden[512], out[600];
    snprintf(golden, sizeof golden, "%s/golden/render_%s.png", GLINT_TEST_SOURCE_DIR, name);
    if (getenv("GLINT_UPDATE_GOLDEN")) {
        assert_int_equal(glint_image_write_png(golden, 61, 47, got, &err), GLINT_OK);
        free(got);
        return;
    }
    int w = 0, h = 0;
    uint8_t *want = NULL;
    if (glint_image_read_png(golden, &w, &h, &want, &err) != GLINT_OK || w != 61 || h != 47) {
        free(got);
        free(want);
        fail_msg("%s: no usable golden image (%s); create it with GLINT_UPDATE_GOLDEN=1", name,
                 err.message);
    }
    double sum = 0;
    size_t off = 0;
    uint8_t *diff = malloc(3 * 61 * 47);
    for (size_t i = 0; i < 3 * 61 * 47; i++) {
        int dd = abs((int)got[i] - (int)want[i]);
        sum += dd;
        diff[i] = (uint8_t)(dd * 8 > 255 ? 255 : dd * 8);
    }
    for (size_t p = 0; p < 61 * 47; p++) {
        int worst = 0;
        for (int k = 0; k < 3; k++) {
            int dd = abs((int)got[3 * p + (size_t)k] - (int)want[3 * p + (size_t)k]);
            worst = dd > worst ? dd : worst;
        }
        off += worst > 8;
    }
    double mean = sum / (3.0 * 61 * 47), share = (double)off / (61.0 * 47);
    if (mean > 0.5 || share > 0.005) {
        snprintf(out, sizeof out, "%s.expected.png", name);
        glint_image_write_png(out, 61, 47, want, NULL);
        snprintf(out, sizeof out, "%s.actual.png", name);
        glint_image_write_png(out, 61, 47, got, NULL);
        snprintf(out, sizeof out, "%s.diff.png", name);
        glint_image_write_png(out, 61, 47, diff, NULL);
        free(got);
        free(want);
        free(diff);
        fail_msg("%s: mean difference %.3f/255, %.2f %% of pixels off by more than 8/255; wrote "
                 "%s.expected.png, .actual.png and .diff.png here. If the change is meant, "
                 "update with GLINT_UPDATE_GOLDEN=1 build/tests/test_render",
                 name, mean, 100 * share, name);
    }
    free(got);
    free(want);
    free(diff);
}

static void sphere_matches_its_golden_image(void **state)
{
    (void)state;
    check_golden("sphere", "sphere", GLINT_MODEL_SCHLICK_MOD);
}

static void teapot_matches_its_golden_image(void **state)
{
    (void)state;
    check_golden("teapot", "teapot", GLINT_MODEL_SCHLICK);
}

static void imported_obj_matches_its_golden_image(void **state)
{
    (void)state;
    check_golden("egg", GLINT_TEST_SOURCE_DIR "/data/egg.obj", GLINT_MODEL_SG);
}

/* A light direction is a direction, however long or short its vector, and
 * an azimuth is an angle, however many turns: the same frame, bit for bit
 * (the renderer divides by the largest component first; fmod is exact). */
static void directions_and_angles_of_any_size_give_the_same_frame(void **state)
{
    (void)state;
    glint_render_desc d = desc_for(GLINT_MODEL_PHONG, mk(1, 1, 1));
    d.width = 40;
    d.height = 30;
    glint_frame want, got;
    assert_int_equal(glint_render(&d, &want, NULL), GLINT_OK);
    size_t px = (size_t)want.width * (size_t)want.height;
    const double sizes[] = {1e300, 1e-320, 1.0 / sqrt(3.0), 3.0};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        glint_render_desc e = desc_for(GLINT_MODEL_PHONG, mk(sizes[i], sizes[i], sizes[i]));
        e.width = d.width;
        e.height = d.height;
        assert_int_equal(glint_render(&e, &got, NULL), GLINT_OK);
        assert_memory_equal(got.rgb, want.rgb, 3 * px * sizeof(float));
        glint_frame_free(&got);
    }
    glint_error err;
    glint_render_desc z = desc_for(GLINT_MODEL_PHONG, mk(0, 0, 0));
    assert_int_equal(glint_render(&z, &got, &err), GLINT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "light 1"));
    z = desc_for(GLINT_MODEL_PHONG, mk(INFINITY, 0, 0));
    assert_int_equal(glint_render(&z, &got, &err), GLINT_ERR_DOMAIN);
    glint_frame_free(&want);

    /* the camera: 30 degrees, and 30 plus whole turns */
    glint_render_desc c = d;
    c.camera_set = 1;
    c.azimuth_deg = 30.0;
    c.elevation_deg = 20.0;
    c.distance = 3.0;
    assert_int_equal(glint_render(&c, &want, NULL), GLINT_OK);
    const double turns[] = {390.0, 750.0, 30.0 + 360.0 * 1e6};
    for (size_t i = 0; i < sizeof turns / sizeof turns[0]; i++) {
        c.azimuth_deg = turns[i];
        assert_int_equal(glint_render(&c, &got, NULL), GLINT_OK);
        assert_memory_equal(got.rgb, want.rgb, 3 * px * sizeof(float));
        glint_frame_free(&got);
    }
    glint_frame_free(&want);
    /* 1e308 degrees renders, as its remainder does */
    c.azimuth_deg = fmod(1e308, 360.0);
    assert_int_equal(glint_render(&c, &want, NULL), GLINT_OK);
    c.azimuth_deg = 1e308;
    assert_int_equal(glint_render(&c, &got, NULL), GLINT_OK);
    assert_memory_equal(got.rgb, want.rgb, 3 * px * sizeof(float));
    glint_frame_free(&got);
    glint_frame_free(&want);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(highlight_where_the_normal_bisects_light_and_view),
        cmocka_unit_test(silhouette_matches_the_projected_disc),
        cmocka_unit_test(the_model_changes_only_the_specular_term),
        cmocka_unit_test(a_typed_formula_renders_as_its_row),
        cmocka_unit_test(an_integer_form_shades_in_steps_of_one_lsb),
        cmocka_unit_test(an_exact_integer_form_renders_c_quantised),
        cmocka_unit_test(a_lobe_that_is_not_finite_is_refused),
        cmocka_unit_test(phong_geometry_shades_the_reflection_against_the_view),
        cmocka_unit_test(normalize_scales_the_lobe_by_its_energy),
        cmocka_unit_test(threads_do_not_change_a_bit),
        cmocka_unit_test(many_tiles_and_groups_do_not_depend_on_threads),
        cmocka_unit_test(inside_the_sphere_every_pixel_is_covered),
        cmocka_unit_test(a_square_far_larger_than_the_screen_covers_it),
        cmocka_unit_test(vertices_at_nan_or_infinity_take_only_their_triangles),
        cmocka_unit_test(a_bad_vertex_index_is_refused),
        cmocka_unit_test(a_kept_renderer_draws_what_a_fresh_one_does),
        cmocka_unit_test(bad_descriptions_are_refused),
        cmocka_unit_test(zero_fields_stand_for_the_documented_defaults),
        cmocka_unit_test(values_out_of_range_are_refused_by_the_library),
        cmocka_unit_test(directions_and_angles_of_any_size_give_the_same_frame),
        cmocka_unit_test(sphere_matches_its_golden_image),
        cmocka_unit_test(teapot_matches_its_golden_image),
        cmocka_unit_test(imported_obj_matches_its_golden_image),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
