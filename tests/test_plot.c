/* The plotting module and the figure table: every figure decoded back from
 * PNG and looked at (size, ink, the reference's colour), SVG and PDF well
 * formed, failures that leave no file, tick choice on known ranges, the
 * legend's placement, the angle sampling, and a golden image of `lobe`. */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cairo.h>
#include <cmocka.h>
#include <spng.h>

#include "figures.h"
#include "glint/analysis.h"
#include "glint/lobe.h"
#include "plot.h"
#include "ticks.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* ---- a scratch folder per test ------------------------------------------------ */

typedef struct scratch {
    char dir[256];
} scratch;

static int scratch_setup(void **state)
{
    scratch *s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    snprintf(s->dir, sizeof s->dir, "%s/glint-plot-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(s->dir)) {
        free(s);
        return -1;
    }
    *state = s;
    return 0;
}

/* Removes the folder and whatever is in it (one level of subfolders). */
static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            char path[512];
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            struct stat st;
            if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode))
                remove_tree(path);
            else
                unlink(path);
        }
        closedir(d);
    }
    rmdir(dir);
}

static int scratch_teardown(void **state)
{
    scratch *s = *state;
    remove_tree(s->dir);
    free(s);
    return 0;
}

static const char *in_dir(const scratch *s, const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", s->dir, name);
    return buf;
}

/* The names in a folder, space-separated ("" when empty). */
static void dir_listing(const char *dir, char *buf, size_t size)
{
    buf[0] = '\0';
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            strncat(buf, e->d_name, size - strlen(buf) - 1);
            strncat(buf, " ", size - strlen(buf) - 1);
        }
    closedir(d);
}

static unsigned char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    /* NUL-terminated, so that text files can be searched */
    size_t cap = 1 << 16, n = 0;
    unsigned char *buf = malloc(cap + 1);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - n, f)) > 0;) {
        n += got;
        if (n == cap) {
            unsigned char *grown = realloc(buf, (cap *= 2) + 1);
            if (!grown)
                free(buf);
            buf = grown;
        }
    }
    fclose(f);
    if (buf)
        buf[n] = '\0';
    *len = n;
    return buf;
}

/* ---- images -------------------------------------------------------------------------- */

typedef struct image {
    uint32_t width, height;
    unsigned char *rgba;
} image;

static int decode_png(const char *path, image *im)
{
    size_t len;
    unsigned char *png = read_all(path, &len);
    if (!png)
        return -1;
    spng_ctx *ctx = spng_ctx_new(0);
    struct spng_ihdr ihdr;
    size_t size = 0;
    int rc = spng_set_png_buffer(ctx, png, len);
    if (!rc)
        rc = spng_get_ihdr(ctx, &ihdr);
    if (!rc)
        rc = spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size);
    im->rgba = rc ? NULL : malloc(size);
    if (!rc && im->rgba)
        rc = spng_decode_image(ctx, im->rgba, size, SPNG_FMT_RGBA8, 0);
    spng_ctx_free(ctx);
    free(png);
    if (rc || !im->rgba) {
        free(im->rgba);
        im->rgba = NULL;
        return -1;
    }
    im->width = ihdr.width;
    im->height = ihdr.height;
    return 0;
}

static const unsigned char *pixel(const image *im, uint32_t x, uint32_t y)
{
    return im->rgba + 4 * ((size_t)y * im->width + x);
}

/* Pixels in [x0, x1) x [y0, y1) within tol of rgb in every channel. */
static size_t count_near_in(const image *im, uint32_t rgb, int tol, uint32_t x0, uint32_t y0,
                            uint32_t x1, uint32_t y1)
{
    int want[3] = {(int)(rgb >> 16 & 0xff), (int)(rgb >> 8 & 0xff), (int)(rgb & 0xff)};
    size_t n = 0;
    for (uint32_t y = y0; y < y1; y++)
        for (uint32_t x = x0; x < x1; x++) {
            const unsigned char *p = pixel(im, x, y);
            int ok = 1;
            for (int c = 0; c < 3; c++)
                ok &= abs(p[c] - want[c]) <= tol;
            n += (size_t)ok;
        }
    return n;
}

static size_t count_near(const image *im, uint32_t rgb, int tol)
{
    return count_near_in(im, rgb, tol, 0, 0, im->width, im->height);
}

static size_t distinct_colors(const image *im)
{
    unsigned char *seen = calloc(1u << 21, 1); /* a bit per 24-bit colour */
    size_t n = 0;
    for (size_t i = 0; seen && i < (size_t)im->width * im->height; i++) {
        const unsigned char *p = im->rgba + 4 * i;
        uint32_t c = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
        if (!(seen[c >> 3] & (1u << (c & 7)))) {
            seen[c >> 3] |= (unsigned char)(1u << (c & 7));
            n++;
        }
    }
    free(seen);
    return n;
}

static double share_not_white(const image *im)
{
    size_t total = (size_t)im->width * im->height;
    return 1.0 - (double)count_near(im, 0xFFFFFF, 0) / (double)total;
}

/* ---- every figure as PNG ----------------------------------------------------------------- */

static glint_result build_figure(const glint_figure *fig, int width, int height, const char *path,
                                 glint_error *err)
{
    glint_figure_request req = {.width = width, .height = height};
    return fig->build(fig, &req, path, err);
}

/* The bytes with each "surfaceN" made "surface": cairo numbers the SVG's
 * surface from a counter of the whole process, so the same figure drawn
 * after other surfaces names it otherwise. Returns the new length. */
static size_t without_surface_numbers(unsigned char *b, size_t len)
{
    size_t out = 0;
    for (size_t i = 0; i < len;) {
        if (len - i >= 7 && memcmp(b + i, "surface", 7) == 0) {
            memmove(b + out, b + i, 7);
            out += 7;
            i += 7;
            while (i < len && b[i] >= '0' && b[i] <= '9')
                i++;
        } else {
            b[out++] = b[i++];
        }
    }
    return out;
}

/* A request's second file (also_path) is the file the figure writes alone
 * in that format, byte for byte (but for the SVG surface's number), and the
 * first is too: every figure's PNG with its SVG, and its SVG with its PNG. */
static void a_second_file_is_the_figure_written_alone(void **state)
{
    scratch *s = *state;
    for (size_t i = 0; i < glint_figure_count(); i++) {
        const glint_figure *fig = glint_figure_get(i);
        const char *names[4] = {"alone.png", "alone.svg", "pair.png", "pair.svg"};
        char path[4][512];
        for (int k = 0; k < 4; k++)
            in_dir(s, names[k], path[k], sizeof path[k]);
        glint_error err = {0};
        glint_figure_request req = {.width = 320, .height = 240};
        assert_int_equal(fig->build(fig, &req, path[0], &err), GLINT_OK);
        assert_int_equal(fig->build(fig, &req, path[1], &err), GLINT_OK);
        for (int order = 0; order < 2; order++) {
            req.also_path = path[3 - order];
            if (fig->build(fig, &req, path[2 + order], &err) != GLINT_OK)
                fail_msg("%s: %s", fig->name, err.message);
            for (int k = 0; k < 2; k++) {
                size_t a_len = 0, b_len = 0;
                unsigned char *a = read_all(path[k], &a_len), *b = read_all(path[2 + k], &b_len);
                assert_non_null(a);
                assert_non_null(b);
                a_len = without_surface_numbers(a, a_len);
                b_len = without_surface_numbers(b, b_len);
                if (a_len != b_len || memcmp(a, b, a_len) != 0)
                    fail_msg("%s: %s differs from the figure written alone", fig->name,
                             names[2 + k]);
                free(a);
                free(b);
                remove(path[2 + k]);
            }
        }
        remove(path[0]);
        remove(path[1]);
    }
}

static void every_figure_writes_a_png_of_the_requested_size_with_ink_and_the_model_colours(
    void **state)
{
    scratch *s = *state;
    assert_int_equal(glint_figure_count(), 8);
    for (size_t i = 0; i < glint_figure_count(); i++) {
        const glint_figure *fig = glint_figure_get(i);
        char path[512], name[64];
        snprintf(name, sizeof name, "%s.png", fig->name);
        in_dir(s, name, path, sizeof path);
        glint_error err = {0};
        if (build_figure(fig, 301, 203, path, &err) != GLINT_OK)
            fail_msg("%s: %s", fig->name, err.message);
        image im;
        assert_int_equal(decode_png(path, &im), 0);
        assert_int_equal(im.width, 301);
        assert_int_equal(im.height, 203);
        size_t colors = distinct_colors(&im);
        double ink = share_not_white(&im);
        if (colors < 100 || ink < 0.05 || ink > 0.7)
            fail_msg("%s: %zu distinct colours, %.1f %% not white", fig->name, colors,
                     100 * ink);
        free(im.rgba);
        /* every model the figure draws, in its table colour (the reference is
         * black, which no text or axis uses), at a size where curves that
         * lie close (ue4-mobile on sg) still show apart. Figures with a
         * curve per n colour by n: there only the legend's black keys. */
        if (build_figure(fig, 1200, 800, path, &err) != GLINT_OK)
            fail_msg("%s: %s", fig->name, err.message);
        assert_int_equal(decode_png(path, &im), 0);
        size_t models = fig->default_models ? fig->default_model_count : glint_model_count();
        if (fig->exponents == GLINT_FIGURE_N_LIST)
            models = 1;
        for (size_t k = 0; k < models; k++) {
            const glint_model *m = fig->default_models ? glint_model_find(fig->default_models[k])
                                                       : glint_model_at(k);
            if (m->flags & GLINT_MODEL_FAMILY)
                continue; /* not drawn by default */
            size_t hits = count_near(&im, m->color, 24);
            if (hits < 10)
                fail_msg("%s: %zu pixels of %s's colour %06x", fig->name, hits, m->name,
                         (unsigned)m->color);
        }
        free(im.rgba);
        unlink(path);
    }
}

/* Asked for one approximation only, a figure still draws the reference:
 * black pixels beyond the legend's key, and none of the other models'. */
static void the_reference_is_drawn_whatever_models_are_asked_for(void **state)
{
    scratch *s = *state;
    const char *names[] = {"compare", "error-angle", "polar"};
    const glint_model *only = glint_model_find("schlick");
    for (size_t i = 0; i < 3; i++) {
        const glint_figure *fig = glint_figure_find(names[i]);
        char path[512];
        in_dir(s, "ref.png", path, sizeof path);
        glint_figure_request req = {.width = 301, .height = 203, .models = &only,
                                    .model_count = 1};
        glint_error err = {0};
        if (fig->build(fig, &req, path, &err) != GLINT_OK)
            fail_msg("%s: %s", names[i], err.message);
        image im;
        assert_int_equal(decode_png(path, &im), 0);
        size_t black = count_near(&im, glint_model_reference()->color, 24);
        size_t blue = count_near(&im, glint_model_find("schlick")->color, 24);
        size_t green = count_near(&im, glint_model_find("sg")->color, 24);
        if (black < 60 || blue < 30 || green != 0)
            fail_msg("%s with -m schlick: %zu black, %zu schlick, %zu sg pixels", names[i],
                     black, blue, green);
        free(im.rgba);
        unlink(path);
    }
}

/* A formula is drawn like a row of the table: in its own colour, in every
 * figure that draws models. */
static void formulas_are_drawn_in_their_colour(void **state)
{
    scratch *s = *state;
    glint_model *mine;
    assert_int_equal(glint_model_parse("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.44",
                                       &mine, NULL),
                     GLINT_OK);
    const glint_model *list[] = {mine};
    for (size_t i = 0; i < glint_figure_count(); i++) {
        const glint_figure *fig = glint_figure_get(i);
        char path[512];
        in_dir(s, "formula.png", path, sizeof path);
        glint_figure_request req = {.width = 900, .height = 600, .models = list,
                                    .model_count = 1};
        glint_error err = {0};
        if (strcmp(fig->name, "fixed-error") == 0) {
            /* it draws integer forms, which a formula has not: refused by name */
            assert_int_equal(fig->build(fig, &req, path, &err), GLINT_ERR_UNSUPPORTED);
            assert_non_null(strstr(err.message, "mine has no integer form"));
            assert_int_equal(access(path, F_OK), -1);
            continue;
        }
        if (fig->build(fig, &req, path, &err) != GLINT_OK)
            fail_msg("%s: %s", fig->name, err.message);
        image im;
        assert_int_equal(decode_png(path, &im), 0);
        /* figures with a colour per n draw the model in those colours: its
         * black legend key is there, and nothing of the models not asked for */
        size_t hits = count_near(&im, mine->color, 24);
        size_t other = count_near(&im, glint_model_find("schlick")->color, 24);
        if (fig->exponents != GLINT_FIGURE_N_LIST && hits < 10)
            fail_msg("%s: %zu pixels of mine's colour %06x", fig->name, hits,
                     (unsigned)mine->color);
        if (other != 0)
            fail_msg("%s: %zu pixels of schlick's colour, not asked for", fig->name, other);
        free(im.rgba);
        unlink(path);
    }
    glint_model_free(mine);
}

static void figure_sizes_are_respected_at_other_sizes(void **state)
{
    scratch *s = *state;
    static const int sizes[][2] = {{64, 64}, {1200, 800}, {777, 1001}};
    const glint_figure *fig = glint_figure_find("energy");
    assert_non_null(fig);
    for (size_t i = 0; i < COUNT(sizes); i++) {
        char path[512];
        in_dir(s, "energy.png", path, sizeof path);
        glint_error err;
        assert_int_equal(build_figure(fig, sizes[i][0], sizes[i][1], path, &err), GLINT_OK);
        image im;
        assert_int_equal(decode_png(path, &im), 0);
        assert_int_equal(im.width, sizes[i][0]);
        assert_int_equal(im.height, sizes[i][1]);
        assert_true(share_not_white(&im) > 0.02);
        free(im.rgba);
    }
}

/* ---- SVG and PDF ------------------------------------------------------------------------- */

static void svg_output_is_well_formed_xml_of_the_given_size(void **state)
{
    scratch *s = *state;
    char path[512], cmd[700];
    in_dir(s, "polar.SVG", path, sizeof path); /* the extension in any case */
    glint_error err;
    assert_int_equal(build_figure(glint_figure_find("polar"), 301, 203, path, &err), GLINT_OK);
    size_t len;
    char *svg = (char *)read_all(path, &len);
    assert_non_null(svg);
    assert_true(len > 1000);
    assert_memory_equal(svg, "<?xml", 5);
    assert_non_null(strstr(svg, "<svg"));
    assert_non_null(strstr(svg, "width=\"301px\""));
    assert_non_null(strstr(svg, "height=\"203px\""));
    free(svg);
    snprintf(cmd, sizeof cmd, "xmllint --noout '%s'", path);
    assert_int_equal(system(cmd), 0);
}

static void pdf_output_starts_with_the_pdf_header_and_ends_with_eof(void **state)
{
    scratch *s = *state;
    char path[512];
    in_dir(s, "energy.pdf", path, sizeof path);
    glint_error err;
    assert_int_equal(build_figure(glint_figure_find("energy"), 301, 203, path, &err), GLINT_OK);
    size_t len;
    unsigned char *pdf = read_all(path, &len);
    assert_non_null(pdf);
    assert_true(len > 1000);
    assert_memory_equal(pdf, "%PDF-", 5);
    /* the trailer: "%%EOF" within the last bytes */
    int found = 0;
    for (size_t i = len > 16 ? len - 16 : 0; i + 5 <= len; i++)
        found |= memcmp(pdf + i, "%%EOF", 5) == 0;
    assert_true(found);
    free(pdf);
}

static void a_successful_write_leaves_only_the_file(void **state)
{
    scratch *s = *state;
    char path[512], listing[512];
    in_dir(s, "lobe.pdf", path, sizeof path);
    glint_error err;
    assert_int_equal(build_figure(glint_figure_find("lobe"), 200, 150, path, &err), GLINT_OK);
    dir_listing(s->dir, listing, sizeof listing);
    assert_string_equal(listing, "lobe.pdf ");
    /* and writing again replaces it */
    assert_int_equal(build_figure(glint_figure_find("lobe"), 200, 150, path, &err), GLINT_OK);
    dir_listing(s->dir, listing, sizeof listing);
    assert_string_equal(listing, "lobe.pdf ");
}

/* ---- failures leave nothing ------------------------------------------------------------- */

static void unknown_extension_is_an_error_naming_it_and_leaves_no_file(void **state)
{
    scratch *s = *state;
    const glint_figure *fig = glint_figure_find("compare");
    static const char *const names[] = {"out.jpg", "out", "out.png.bak", ".png"};
    static const char *const said[] = {"'.jpg'", "no file extension", "'.bak'",
                                       "no file extension"};
    for (size_t i = 0; i < COUNT(names); i++) {
        char path[512], listing[512];
        in_dir(s, names[i], path, sizeof path);
        glint_error err = {0};
        assert_int_equal(build_figure(fig, 301, 203, path, &err), GLINT_ERR_UNSUPPORTED);
        assert_non_null(strstr(err.message, path));
        if (!strstr(err.message, said[i]))
            fail_msg("%s: message '%s' lacks %s", names[i], err.message, said[i]);
        dir_listing(s->dir, listing, sizeof listing);
        assert_string_equal(listing, "");
    }
    glint_plot_format format;
    assert_int_equal(glint_plot_format_from_path("a/b.Pdf", &format, NULL), GLINT_OK);
    assert_int_equal(format, GLINT_PLOT_PDF);
    assert_int_equal(glint_plot_format_from_path("a.svg/b", &format, NULL), GLINT_ERR_UNSUPPORTED);
}

static void unwritable_places_are_io_errors_naming_the_file_and_leave_nothing(void **state)
{
    scratch *s = *state;
    char file[512], dir[512], listing[512];
    /* a plain file where a folder should be (fails for root too), a folder
     * that does not exist, and a folder where the file should go */
    FILE *f = fopen(in_dir(s, "plain", file, sizeof file), "w");
    assert_non_null(f);
    fclose(f);
    assert_int_equal(mkdir(in_dir(s, "taken.png", dir, sizeof dir), 0755), 0);
    static const char *const names[] = {"plain/x.png", "missing/x.svg", "taken.png"};
    for (size_t i = 0; i < COUNT(names); i++) {
        char path[512];
        in_dir(s, names[i], path, sizeof path);
        glint_error err = {0};
        assert_int_equal(build_figure(glint_figure_find("lobe"), 301, 203, path, &err),
                         GLINT_ERR_IO);
        if (!strstr(err.message, path))
            fail_msg("message '%s' does not name %s", err.message, path);
        dir_listing(s->dir, listing, sizeof listing);
        if (strcmp(listing, "plain taken.png ") != 0 && strcmp(listing, "taken.png plain ") != 0)
            fail_msg("after %s the folder holds '%s'", names[i], listing);
    }
    assert_int_equal(rmdir(dir), 0);
}

static void a_write_that_fails_midway_leaves_no_file(void **state)
{
    scratch *s = *state;
    char path[512], listing[512];
    in_dir(s, "cut.png", path, sizeof path);
    /* files may grow to 2000 bytes: the PNG (tens of kB) cannot be written */
    struct rlimit old, small;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    small = old;
    small.rlim_cur = 2000;
    void (*previous)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
    glint_error err = {0};
    glint_result r = build_figure(glint_figure_find("approx"), 600, 400, path, &err);
    setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, previous);
    assert_int_equal(r, GLINT_ERR_IO);
    assert_non_null(strstr(err.message, path));
    dir_listing(s->dir, listing, sizeof listing);
    assert_string_equal(listing, "");
}

static void inconsistent_figures_are_refused_before_any_file_is_made(void **state)
{
    scratch *s = *state;
    char path[512], listing[512];
    in_dir(s, "bad.png", path, sizeof path);
    double x[2] = {0, 1}, y[2] = {0, 1};
    glint_plot_series ok = {.x = x, .y = y, .count = 2}, no_arrays = {.count = 2};
    glint_plot_figure figs[6] = {
        {.width = 10, .height = 100},
        {.width = 100, .height = 20000},
        {.panel_count = GLINT_PLOT_MAX_PANELS + 1},
        {.panels[0] = {.series = &no_arrays, .series_count = 1}},
        {.panels[0] = {.kind = GLINT_PLOT_POLAR, .y.scale = GLINT_PLOT_LOG, .series = &ok,
                       .series_count = 1}},
        {.columns = -1},
    };
    for (size_t i = 0; i < COUNT(figs); i++) {
        glint_error err = {0};
        assert_int_equal(glint_plot_write(&figs[i], path, &err), GLINT_ERR_INVALID);
        assert_non_null(strstr(err.message, path));
    }
    dir_listing(s->dir, listing, sizeof listing);
    assert_string_equal(listing, "");
}

/* ---- ticks ----------------------------------------------------------------------------------- */

static void assert_ticks(glint_plot_scale scale, glint_plot_tick_format format, double lo,
                         double hi, size_t max, const double *want, size_t want_count)
{
    double got[64];
    size_t n = glint_plot_ticks(scale, format, lo, hi, max, got, COUNT(got));
    int same = n == want_count;
    for (size_t i = 0; same && i < n; i++)
        same = fabs(got[i] - want[i]) <= 1e-12 * fmax(1, fabs(want[i]));
    if (!same) {
        char text[512] = "";
        for (size_t i = 0; i < n && i < COUNT(got); i++)
            snprintf(text + strlen(text), sizeof text - strlen(text), " %g", got[i]);
        fail_msg("ticks over [%g, %g] (at most %zu): got%s", lo, hi, max, text);
    }
}

static void linear_ticks_on_known_ranges(void **state)
{
    (void)state;
    static const double tens[] = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90};
    static const double thirties[] = {0, 30, 60, 90};
    static const double fifths[] = {0, 0.2, 0.4, 0.6, 0.8, 1.0};
    static const double twenties[] = {0, 20, 40, 60, 80};
    static const double errors[] = {0, 0.05, 0.1, 0.15};
    static const double signed_[] = {-0.1, -0.05, 0, 0.05, 0.1, 0.15, 0.2};
    static const double tenths[] = {0.5, 0.6, 0.7, 0.8, 0.9};
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_DEGREES, 0, 90, 10, tens, COUNT(tens));
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_DEGREES, 0, 90, 5, thirties,
                 COUNT(thirties));
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, 0, 90, 5, twenties, COUNT(twenties));
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, 0, 1, 6, fifths, COUNT(fifths));
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PERCENT, -0.007, 0.187, 8, errors,
                 COUNT(errors));
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, -0.13, 0.21, 8, signed_,
                 COUNT(signed_));
    assert_ticks(GLINT_PLOT_LOG, GLINT_PLOT_TICKS_PLAIN, 0.5, 0.9, 6, tenths, COUNT(tenths));
    double out[4];
    assert_int_equal(glint_plot_ticks(GLINT_PLOT_LINEAR, 0, 1, 1, 5, out, 4), 0);
    assert_int_equal(glint_plot_ticks(GLINT_PLOT_LINEAR, 0, NAN, 1, 5, out, 4), 0);
    assert_int_equal(glint_plot_ticks(GLINT_PLOT_LOG, 0, 0, 10, 5, out, 4), 0);
}

static void assert_labels(glint_plot_scale scale, glint_plot_tick_format format, double lo,
                          double hi, size_t max, const char *const *want, size_t want_count)
{
    double t[64];
    size_t n = glint_plot_ticks(scale, format, lo, hi, max, t, COUNT(t));
    assert_int_equal(n, want_count);
    double step = glint_plot_tick_step(scale, t, n);
    char buf[64];
    for (size_t i = 0; i < n; i++)
        assert_string_equal(glint_plot_tick_label(format, t[i], step, buf, sizeof buf), want[i]);
}

/* The axes of the explorer's plots (the same code in its WebAssembly
 * module): the lobe's angles to 47.7 degrees, its f to 1.05, a signed
 * error of +-0.05, an epicenter error to 3.24% and n over [1, 1000]. */
static void ticks_of_the_explorer_axes(void **state)
{
    (void)state;
    /* steps up to 5 give more than 8 ticks over [0, 47.7]; 10 gives 5 */
    static const double angles[] = {0, 10, 20, 30, 40};
    assert_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_DEGREES, 0, 47.7, 8, angles, COUNT(angles));
    static const char *const angle_labels[] = {"0°", "10°", "20°", "30°", "40°"};
    assert_labels(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_DEGREES, 0, 47.7, 8, angle_labels,
                  COUNT(angle_labels));
    /* 0.1 gives 11 ticks over [0, 1.05], 0.2 gives 6 */
    static const char *const f_labels[] = {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"};
    assert_labels(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, 0, 1.05, 6, f_labels,
                  COUNT(f_labels));
    /* 0.01 gives 11 over [-0.05, 0.05], 0.02 gives 5 (its ends are not
     * multiples) */
    static const char *const error_labels[] = {"−0.04", "−0.02", "0.00", "0.02", "0.04"};
    assert_labels(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, -0.05, 0.05, 6, error_labels,
                  COUNT(error_labels));
    /* 0.5% gives 7 over [0, 3.24%], 1% gives 4 */
    static const char *const percent_labels[] = {"0%", "1%", "2%", "3%"};
    assert_labels(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PERCENT, 0, 0.0324, 6, percent_labels,
                  COUNT(percent_labels));
    /* three decades, each a tick (4 <= 8), written as %g; 2..9 between */
    static const char *const n_labels[] = {"1", "10", "100", "1000"};
    assert_labels(GLINT_PLOT_LOG, GLINT_PLOT_TICKS_PLAIN, 1, 1000, 8, n_labels, COUNT(n_labels));
    double major[] = {1, 10, 100, 1000}, minor[64];
    assert_int_equal(glint_plot_minor_ticks(GLINT_PLOT_LOG, 1, 1000, major, 4, minor, 64), 24);
    assert_true(minor[0] == 2);
    assert_true(fabs(minor[8] - 20) <= 1e-12); /* 2..9, then 20 */
    assert_true(fabs(minor[23] - 900) <= 1e-9);
}

static void tick_step_is_the_linear_spacing(void **state)
{
    (void)state;
    const double t[] = {-0.04, -0.02, 0, 0.02};
    assert_true(fabs(glint_plot_tick_step(GLINT_PLOT_LINEAR, t, 4) - 0.02) <= 1e-15);
    /* a log axis's labels, and those of a lone tick, take no step */
    assert_true(glint_plot_tick_step(GLINT_PLOT_LOG, t, 4) == 0);
    assert_true(glint_plot_tick_step(GLINT_PLOT_LINEAR, t, 1) == 0);
}

/* Any range: the ticks are the multiples of one step m * 10^k (m in 1, 2, 5)
 * inside the range, at most max of them, and the next smaller such step
 * would give too many. Counted here with whole numbers. */
static void linear_ticks_are_the_finest_nice_step_that_fits(void **state)
{
    (void)state;
    unsigned seed = 12345;
    for (int trial = 0; trial < 2000; trial++) {
        seed = seed * 1103515245u + 12345u;
        double lo = (double)((int)((seed >> 8) % 20001) - 10000) / 100.0;
        seed = seed * 1103515245u + 12345u;
        double hi = lo + pow(10.0, ((seed >> 8) % 700) / 100.0 - 3.0);
        size_t max = 2 + (seed >> 20) % 11;
        double t[64];
        size_t n = glint_plot_ticks(GLINT_PLOT_LINEAR, GLINT_PLOT_TICKS_PLAIN, lo, hi, max, t,
                                    COUNT(t));
        assert_true(n >= 1 && n <= max);
        for (size_t i = 0; i < n; i++)
            assert_true(t[i] >= lo - 1e-9 * (hi - lo) && t[i] <= hi + 1e-9 * (hi - lo));
        if (n < 2)
            continue;
        double step = t[1] - t[0];
        double k = floor(log10(step) + 1e-9), m = step / pow(10.0, k);
        if (!(fabs(m - 1) < 1e-6 || fabs(m - 2) < 1e-6 || fabs(m - 5) < 1e-6))
            fail_msg("[%g, %g] at most %zu: step %g is not 1, 2 or 5 x 10^k", lo, hi, max, step);
        double nice = round(m) * pow(10.0, k);
        for (size_t i = 0; i < n; i++) {
            double q = t[i] / nice;
            if (!(fabs(q - round(q)) < 1e-9 * fmax(1, fabs(q))) ||
                (i && fabs(round(q) - round(t[i - 1] / nice) - 1) > 0))
                fail_msg("[%g, %g]: tick %.17g is not the next multiple of %g", lo, hi, t[i],
                         nice);
        }
        double smaller = fabs(m - 1) < 1e-6 ? 0.5 * pow(10.0, k)
                         : fabs(m - 2) < 1e-6 ? pow(10.0, k)
                                              : 2 * pow(10.0, k);
        double fits = floor(hi / smaller + 1e-9) - ceil(lo / smaller - 1e-9) + 1;
        if (!(fits > (double)max))
            fail_msg("[%g, %g] at most %zu: step %g, but %g gives %g ticks", lo, hi, max, step,
                     smaller, fits);
    }
}

static void log_ticks_are_decades_with_minor_ticks_between(void **state)
{
    (void)state;
    static const double decades[] = {1, 10, 100, 1000};
    static const double every_other[] = {1, 100, 1e4, 1e6};
    static const double one_two_five[] = {2, 5, 10, 20, 50};
    assert_ticks(GLINT_PLOT_LOG, GLINT_PLOT_TICKS_PLAIN, 1, 1000, 8, decades, COUNT(decades));
    assert_ticks(GLINT_PLOT_LOG, GLINT_PLOT_TICKS_PLAIN, 1, 1e6, 4, every_other,
                 COUNT(every_other));
    assert_ticks(GLINT_PLOT_LOG, GLINT_PLOT_TICKS_PLAIN, 2, 50, 8, one_two_five,
                 COUNT(one_two_five));
    double minor[64];
    size_t n = glint_plot_minor_ticks(GLINT_PLOT_LOG, 1, 1000, decades, COUNT(decades), minor,
                                      COUNT(minor));
    assert_int_equal(n, 24);
    for (size_t d = 0; d < 3; d++)
        for (size_t m = 2; m <= 9; m++)
            assert_true(fabs(minor[d * 8 + m - 2] - (double)m * pow(10.0, (double)d)) < 1e-9 *
                                                                                     minor[d * 8 + m - 2]);
    /* none when the major ticks skip decades, none on a linear axis */
    assert_int_equal(glint_plot_minor_ticks(GLINT_PLOT_LOG, 1, 1e6, every_other,
                                            COUNT(every_other), minor, COUNT(minor)),
                     0);
    assert_int_equal(glint_plot_minor_ticks(GLINT_PLOT_LINEAR, 0, 90, decades, 0, minor,
                                            COUNT(minor)),
                     0);
}

static void tick_labels_in_each_format(void **state)
{
    (void)state;
    char buf[32];
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 0.5, 0.1, buf, 32), "0.5");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 1, 0.2, buf, 32), "1.0");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 0.15, 0.05, buf, 32),
                        "0.15");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, -0.1, 0.05, buf, 32),
                        "−0.10");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 1e-17, 0.05, buf, 32),
                        "0.00");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 300, 100, buf, 32), "300");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PERCENT, 0.25, 0.05, buf, 32),
                        "25%");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PERCENT, 0.025, 0.005, buf, 32),
                        "2.5%");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_DEGREES, 45, 15, buf, 32), "45°");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_DEGREES, 7.5, 1.5, buf, 32),
                        "7.5°");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 1000, 0, buf, 32), "1000");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 1e4, 0, buf, 32), "10⁴");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 1e-4, 0, buf, 32), "10⁻⁴");
    assert_string_equal(glint_plot_tick_label(GLINT_PLOT_TICKS_PLAIN, 20, 0, buf, 32), "20");
}

/* Any finite range gets at least two finite, increasing ticks inside it,
 * whose labels differ and name no nan or inf: ranges narrower than a
 * double's nice steps (down to the smallest subnormal), wider than a
 * double's span, and far from 0 for their width. */
static void ticks_and_labels_for_any_finite_range(void **state)
{
    (void)state;
    static const double ranges[][2] = {
        {0, 5e-324}, {0, 1e-310}, {1e-320, 3e-320}, {-DBL_MAX, DBL_MAX}, {0, DBL_MAX},
        {1, 1 + 4.4e-16}, {1e300, 1.0000001e300}, {89.999999999999, 90}, {-1e-300, 1e-300},
    };
    for (size_t r = 0; r < COUNT(ranges); r++)
        for (int f = 0; f < 3; f++) {
            double lo = ranges[r][0], hi = ranges[r][1], t[64];
            glint_plot_tick_format format = (glint_plot_tick_format)f;
            size_t n = glint_plot_ticks(GLINT_PLOT_LINEAR, format, lo, hi, 8, t, COUNT(t));
            if (n < 2 || n > 8)
                fail_msg("[%g, %g]: %zu ticks", lo, hi, n);
            char prev[64] = "";
            for (size_t i = 0; i < n; i++) {
                if (!isfinite(t[i]) || t[i] < lo || t[i] > hi || (i && !(t[i] > t[i - 1])))
                    fail_msg("[%g, %g]: tick %zu is %g", lo, hi, i, t[i]);
                char label[64];
                glint_plot_tick_label(format, t[i], t[1] - t[0], label, sizeof label);
                if (strstr(label, "nan") || strstr(label, "inf") || strcmp(label, prev) == 0)
                    fail_msg("[%g, %g] format %d: label '%s' after '%s'", lo, hi, f, label, prev);
                snprintf(prev, sizeof prev, "%s", label);
            }
        }
}

/* ---- legend ---------------------------------------------------------------------------------- */

/* A curve that runs along the top-right corner only, and its legend's red
 * swatch: which quarter of the image holds red pixels away from the curve. */
static void legend_pixels_by_quarter(const scratch *s, glint_plot_legend where, size_t quarter[4])
{
    double x[] = {0.55, 0.97, 0.97}, y[] = {0.97, 0.97, 0.55};
    glint_plot_series curve = {.label = "the curve", .x = x, .y = y, .count = 3,
                               .color = 0xFF0000, .width = 2};
    glint_plot_figure fig = {
        .width = 400, .height = 300,
        .panels[0] = {.x = {.min = 0, .max = 1}, .y = {.min = 0, .max = 1}, .series = &curve,
                      .series_count = 1, .legend = where},
    };
    char path[512];
    in_dir(s, "legend.png", path, sizeof path);
    glint_error err;
    assert_int_equal(glint_plot_write(&fig, path, &err), GLINT_OK);
    image im;
    assert_int_equal(decode_png(path, &im), 0);
    uint32_t w = im.width / 2, h = im.height / 2;
    quarter[0] = count_near_in(&im, 0xFF0000, 40, w, 0, im.width, h);   /* top right */
    quarter[1] = count_near_in(&im, 0xFF0000, 40, 0, 0, w, h);          /* top left */
    quarter[2] = count_near_in(&im, 0xFF0000, 40, w, h, im.width, im.height);
    quarter[3] = count_near_in(&im, 0xFF0000, 40, 0, h, w, im.height);
    free(im.rgba);
    unlink(path);
}

static void legend_goes_where_it_hides_no_curve_or_where_it_is_told(void **state)
{
    scratch *s = *state;
    size_t q[4];
    legend_pixels_by_quarter(s, GLINT_PLOT_LEGEND_AUTO, q);
    /* top right is taken by the curve: the next corner in order is top left */
    assert_true(q[0] > 50);
    assert_true(q[1] > 10);
    assert_int_equal(q[2], 0);
    assert_int_equal(q[3], 0);
    legend_pixels_by_quarter(s, GLINT_PLOT_LEGEND_BOTTOM_LEFT, q);
    assert_int_equal(q[1], 0);
    assert_true(q[3] > 10);
    legend_pixels_by_quarter(s, GLINT_PLOT_LEGEND_NONE, q);
    assert_int_equal(q[1] + q[2] + q[3], 0);
}

/* ---- points: markers, labels, the grid of panels --------------------------------------- */

static int boxes_overlap(const glint_plot_box *a, const glint_plot_box *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

static int box_inside(const glint_plot_box *a, const glint_plot_box *in)
{
    return a->x >= in->x && a->y >= in->y && a->x + a->w <= in->x + in->w &&
           a->y + a->h <= in->y + in->h;
}

/* Labels that have room: none overlaps another, a marker or the bounds, each
 * beside its point; with the spots beside a point taken, farther out and
 * marked moved; with no room at all, the count of those that overlap. */
static void labels_are_placed_apart_inside_and_near(void **state)
{
    (void)state;
    enum { N = 12 };
    glint_plot_label_place l[N];
    glint_plot_box markers[N], bounds = {0, 0, 600, 400};
    /* a tight cluster: points 6 px apart, labels 60 x 14 */
    for (int i = 0; i < N; i++) {
        double x = 200 + 6 * (i % 4), y = 150 + 6 * (i / 4);
        l[i] = (glint_plot_label_place){.x = x, .y = y, .w = 60, .h = 14, .gap = 7};
        markers[i] = (glint_plot_box){x - 4, y - 4, 8, 8};
    }
    assert_int_equal(glint_plot_place_labels(l, N, markers, N, bounds), 0);
    for (int i = 0; i < N; i++) {
        assert_true(box_inside(&l[i].box, &bounds));
        for (int j = 0; j < N; j++) {
            if (j != i && boxes_overlap(&l[i].box, &l[j].box))
                fail_msg("labels %d and %d overlap", i, j);
            if (boxes_overlap(&l[i].box, &markers[j]))
                fail_msg("label %d covers marker %d", i, j);
        }
        /* within the rings: the farthest is 4 heights and a fifth out */
        double cx = fmax(l[i].box.x, fmin(l[i].x, l[i].box.x + l[i].box.w));
        double cy = fmax(l[i].box.y, fmin(l[i].y, l[i].box.y + l[i].box.h));
        assert_true(hypot(cx - l[i].x, cy - l[i].y) <= 7 + 4 * 14 * 1.2 + 1e-9);
    }
    /* a lone point: right beside it, not moved */
    glint_plot_label_place one = {.x = 100, .y = 100, .w = 40, .h = 10, .gap = 5};
    assert_int_equal(glint_plot_place_labels(&one, 1, NULL, 0, bounds), 0);
    assert_true(one.box.x == 105 && one.box.y == 95 && !one.moved);
    /* at the right edge: to its left */
    one = (glint_plot_label_place){.x = 590, .y = 100, .w = 40, .h = 10, .gap = 5};
    assert_int_equal(glint_plot_place_labels(&one, 1, NULL, 0, bounds), 0);
    assert_true(one.box.x + one.box.w <= 585 + 1e-9 && !one.moved);
    /* every spot of the first ring covered: the label is moved, and said to be */
    glint_plot_box wall = {60, 60, 80, 80};
    one = (glint_plot_label_place){.x = 100, .y = 100, .w = 20, .h = 8, .gap = 4};
    assert_int_equal(glint_plot_place_labels(&one, 1, &wall, 1, bounds), 0);
    assert_true(one.moved);
    assert_false(boxes_overlap(&one.box, &wall));
    /* a label set away is joined by a line that keeps off the labels
     * placed before it where it can: here one is right of its point and
     * the spots of the first ring round the second point are walled in
     * but on the right, where the first label is */
    glint_plot_label_place two[2] = {
        {.x = 300, .y = 200, .w = 40, .h = 10, .gap = 4},
        {.x = 290, .y = 200, .w = 40, .h = 10, .gap = 4},
    };
    assert_int_equal(glint_plot_place_labels(two, 2, NULL, 0, bounds), 0);
    assert_false(boxes_overlap(&two[0].box, &two[1].box));
    if (two[1].moved) {
        double seg[2] = {fmax(two[1].box.x, fmin(290, two[1].box.x + two[1].box.w)),
                         fmax(two[1].box.y, fmin(200, two[1].box.y + two[1].box.h))};
        /* the joining line's end and its middle lie outside the first label */
        glint_plot_box first = two[0].box;
        double mx = (290 + seg[0]) / 2, my = (200 + seg[1]) / 2;
        assert_false(mx > first.x && mx < first.x + first.w && my > first.y &&
                     my < first.y + first.h);
    }
    /* no room anywhere: it says so */
    glint_plot_box tiny = {0, 0, 30, 30};
    one = (glint_plot_label_place){.x = 15, .y = 15, .w = 40, .h = 10, .gap = 3};
    assert_int_equal(glint_plot_place_labels(&one, 1, NULL, 0, tiny), 1);
}

/* A scatter series: its markers in its colour where its points are and no
 * line between them, a point on the edge of the axes whole, its labels in
 * a darker shade; a grid of five panels in three columns, each panel's
 * points in its own cell. */
static void scatter_points_and_a_grid_of_panels(void **state)
{
    scratch *s = *state;
    double x[3] = {0.2, 0.8, 0.5}, y[3] = {0.2, 0.8, 0.0};
    const char *names[3] = {"low", "high", "edge"};
    glint_plot_series pts = {.x = x, .y = y, .count = 3, .color = 0xff0000,
                             .dash = GLINT_PLOT_NO_LINE, .marker = GLINT_PLOT_MARKER_SQUARE,
                             .marker_size = 2, .point_labels = names};
    glint_plot_figure fig = {.panels[0] = {.x = {.min = 0, .max = 1}, .y = {.min = 0, .max = 1},
                                           .series = &pts, .series_count = 1,
                                           .legend = GLINT_PLOT_LEGEND_NONE}};
    char path[512];
    in_dir(s, "scatter.png", path, sizeof path);
    glint_error err = {0};
    if (glint_plot_write(&fig, path, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    image im;
    assert_int_equal(decode_png(path, &im), 0);
    /* the markers, column by column: three runs of columns with red in
     * them (x = 0.2, 0.5, 0.8), each with its pixel count and rows */
    size_t count[4] = {0};
    double row_sum[4] = {0}, col_sum[4] = {0};
    int runs = 0, in_run = 0;
    for (uint32_t xx = 0; xx < im.width && runs < 4; xx++) {
        size_t column = count_near_in(&im, 0xff0000, 30, xx, 0, xx + 1, im.height);
        if (column && !in_run)
            runs++;
        in_run = column != 0;
        for (uint32_t yy = 0; column && yy < im.height; yy++)
            if (count_near_in(&im, 0xff0000, 30, xx, yy, xx + 1, yy + 1)) {
                count[runs - 1]++;
                row_sum[runs - 1] += yy;
                col_sum[runs - 1] += xx;
            }
    }
    assert_int_equal(runs, 3);
    /* squares of about 18 px a side: the one on the x axis (the middle run)
     * as whole as the others */
    for (int i = 0; i < 3; i++)
        if (count[i] < 150 || count[i] > 450 || fabs((double)count[i] - (double)count[0]) >
                                                     0.1 * (double)count[0])
            fail_msg("marker %d: %zu red pixels (the first: %zu)", i, count[i], count[0]);
    /* no line between the points: where the segment low-high crosses
     * x = 0.5, nothing red */
    uint32_t mx = (uint32_t)lround(col_sum[1] / (double)count[1]);
    uint32_t my = (uint32_t)lround(
        (row_sum[0] / (double)count[0] + row_sum[2] / (double)count[2]) / 2);
    assert_int_equal(count_near_in(&im, 0xff0000, 100, mx - 4, my - 4, mx + 4, my + 4), 0);
    /* the labels, in 0xff0000 darker (0x9e0000) */
    if (count_near(&im, 0x9e0000, 30) < 30)
        fail_msg("%zu pixels of the labels' colour", count_near(&im, 0x9e0000, 30));
    free(im.rgba);

    /* five panels in three columns: panel i's colour in cell (i % 3, i / 3) */
    static const uint32_t colours[5] = {0xff0000, 0x00c000, 0x0000ff, 0xff00ff, 0x00c0c0};
    glint_plot_series each[5];
    glint_plot_figure grid = {.width = 600, .height = 400, .panel_count = 5, .columns = 3};
    double gx[1] = {0.5}, gy[1] = {0.5};
    for (int i = 0; i < 5; i++) {
        each[i] = (glint_plot_series){.x = gx, .y = gy, .count = 1, .color = colours[i],
                                      .dash = GLINT_PLOT_NO_LINE,
                                      .marker = GLINT_PLOT_MARKER_CIRCLE, .marker_size = 3};
        grid.panels[i] = (glint_plot_panel){.x = {.min = 0, .max = 1}, .y = {.min = 0, .max = 1},
                                            .series = &each[i], .series_count = 1,
                                            .legend = GLINT_PLOT_LEGEND_NONE};
    }
    in_dir(s, "grid.png", path, sizeof path);
    if (glint_plot_write(&grid, path, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    assert_int_equal(decode_png(path, &im), 0);
    for (uint32_t i = 0; i < 5; i++) {
        uint32_t x0 = 200 * (i % 3), y0 = 200 * (i / 3);
        size_t in = count_near_in(&im, colours[i], 30, x0, y0, x0 + 200, y0 + 200);
        if (in < 50 || in != count_near(&im, colours[i], 30))
            fail_msg("panel %u: %zu of %zu pixels of its colour in its cell", i, in,
                     count_near(&im, colours[i], 30));
    }
    /* the sixth cell is empty */
    assert_true(count_near_in(&im, 0xffffff, 0, 400, 200, 600, 400) > 200 * 200 * 95 / 100);
    free(im.rgba);
}

/* The Pareto front on known sets: ties, a NaN, the order; the error floor. */
static void pareto_front_and_error_floor(void **state)
{
    (void)state;
    /* 0 (1, 5), 1 (2, 3), 2 (2, 4) dominated by 1, 3 (3, 3) dominated by 1,
     * 4 (4, 1), 5 (NaN, 0) left out, 6 (5, 1) dominated by 4, 7 (0.5, 9) */
    const double x[] = {1, 2, 2, 3, 4, NAN, 5, 0.5}, y[] = {5, 3, 4, 3, 1, 0, 1, 9};
    size_t front[8];
    size_t n = glint_figure_pareto_front(x, y, 8, front);
    assert_int_equal(n, 4);
    const size_t want[] = {7, 0, 1, 4};
    for (size_t i = 0; i < n; i++)
        assert_int_equal(front[i], want[i]);
    /* equal points dominate neither; one point is its own front */
    const double ex[] = {2, 2}, ey[] = {1, 1};
    assert_int_equal(glint_figure_pareto_front(ex, ey, 2, front), 2);
    assert_int_equal(glint_figure_pareto_front(ex, ey, 1, front), 1);
    assert_int_equal(glint_figure_pareto_front(ex, ey, 0, front), 0);
    /* the reference (error 0, dearest) is on the front, and only it below */
    const double cx[] = {50, 38, 39, 28}, cy[] = {0, 0.005, 0.003, 0.07};
    assert_int_equal(glint_figure_pareto_front(cx, cy, 4, front), 4);
    assert_int_equal(front[0], 3);
    assert_int_equal(front[3], 0);
    const double err[] = {0, 0.0054, 0.2, 0.0032};
    assert_true(fabs(glint_figure_error_floor(err, 4) - 1e-4) < 1e-18);
    const double exact[] = {0.01, 0};
    assert_true(fabs(glint_figure_error_floor(exact, 2) - 1e-3) < 1e-18);
    assert_true(glint_figure_error_floor(exact + 1, 1) == 1e-7);
    const double rounding[] = {0, 2e-16, 0.1};
    assert_true(glint_figure_error_floor(rounding, 3) == 1e-7);
}

/* The cost figure: a PNG of the size asked for with every model's colour;
 * bad data refused before a file is made. */
static void cost_figure_draws_every_model_and_refuses_bad_data(void **state)
{
    scratch *s = *state;
    const glint_model *models[] = {glint_model_reference(), glint_model_find("schlick"),
                                   glint_model_find("sg"), glint_model_find("schlick-mod")};
    const double error[] = {0, 0.2, 0.005, 0.12};
    const double cost[] = {50, 42, 38, 34, /* the first panel */ 13, 15, 13.5, 21};
    const char *titles[] = {"first", "second"};
    glint_figure_cost_data d = {.models = models, .model_count = 4, .error = error,
                                .error_n = 50, .panel_count = 2, .panel_titles = titles,
                                .cost = cost};
    char path[512], listing[512];
    in_dir(s, "cost.png", path, sizeof path);
    glint_error err = {0};
    if (glint_figure_cost_error_write(&d, 900, 500, path, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    image im;
    assert_int_equal(decode_png(path, &im), 0);
    assert_int_equal(im.width, 900);
    assert_int_equal(im.height, 500);
    for (size_t i = 0; i < 4; i++)
        if (count_near(&im, models[i]->color, 20) < 40)
            fail_msg("%zu pixels of %s's colour", count_near(&im, models[i]->color, 20),
                     models[i]->name);
    free(im.rgba);
    unlink(path);
    const double negative[] = {0, -0.1, 0.005, 0.12};
    glint_figure_cost_data bad[3] = {d, d, d};
    bad[0].error = negative;
    bad[1].panel_count = 0;
    bad[2].panel_count = GLINT_FIGURE_MAX_COST_PANELS + 1;
    for (size_t i = 0; i < COUNT(bad); i++)
        assert_int_equal(glint_figure_cost_error_write(&bad[i], 0, 0, path, &err),
                         GLINT_ERR_INVALID);
    dir_listing(s->dir, listing, sizeof listing);
    assert_string_equal(listing, "");
}

/* ---- the figure table ------------------------------------------------------------------------- */

/* Stacked panels: the first above the second, each the figure's full
 * width; side by side (the default) the first on the left. */
static void stacked_panels_lie_one_above_the_other(void **state)
{
    scratch *s = *state;
    double x[2] = {0, 1}, y[2] = {0, 1};
    glint_plot_series red = {.x = x, .y = y, .count = 2, .color = 0xff0000, .width = 4};
    glint_plot_series blue = {.x = x, .y = y, .count = 2, .color = 0x0000ff, .width = 4};
    for (int stacked = 0; stacked < 2; stacked++) {
        glint_plot_figure fig = {.width = 400, .height = 400, .panel_count = 2,
                                 .stacked = stacked};
        fig.panels[0] = (glint_plot_panel){.series = &red, .series_count = 1,
                                           .legend = GLINT_PLOT_LEGEND_NONE};
        fig.panels[1] = (glint_plot_panel){.series = &blue, .series_count = 1,
                                           .legend = GLINT_PLOT_LEGEND_NONE};
        char path[512];
        in_dir(s, "stacked.png", path, sizeof path);
        glint_error err = {0};
        if (glint_plot_write(&fig, path, &err) != GLINT_OK)
            fail_msg("%s", err.message);
        image im;
        assert_int_equal(decode_png(path, &im), 0);
        /* each colour wholly in its half: top/bottom stacked, left/right not */
        uint32_t hw = stacked ? 400 : 200, hh = stacked ? 200 : 400;
        uint32_t bx = stacked ? 0 : 200, by = stacked ? 200 : 0;
        size_t red_in = count_near_in(&im, 0xff0000, 40, 0, 0, hw, hh);
        size_t blue_in = count_near_in(&im, 0x0000ff, 40, bx, by, bx + hw, by + hh);
        if (red_in < 200 || red_in != count_near(&im, 0xff0000, 40) || blue_in < 200 ||
            blue_in != count_near(&im, 0x0000ff, 40))
            fail_msg("stacked %d: %zu of %zu red pixels in the first half, %zu of %zu blue in "
                     "the second",
                     stacked, red_in, count_near(&im, 0xff0000, 40), blue_in,
                     count_near(&im, 0x0000ff, 40));
        free(im.rgba);
    }
}

/* fixed-error's exponents: every whole n to 20, then steps of at most
 * 10^(1/30) rounded (and at least 1), increasing, both ends included; its
 * span must be whole and in [1, 4096]. */
static void fixed_error_samples_whole_exponents(void **state)
{
    (void)state;
    uint32_t n[256];
    size_t count = glint_figure_fixed_exponents(1, 1000, n, COUNT(n));
    assert_true(count >= 60 && count <= 100 && count < COUNT(n));
    for (uint32_t k = 1; k <= 20; k++)
        assert_int_equal(n[k - 1], k);
    for (size_t i = 20; i < count; i++)
        assert_true(n[i] > n[i - 1] && n[i] <= ceil(n[i - 1] * pow(10.0, 1.0 / 30) + 0.5));
    assert_int_equal(n[count - 1], 1000);
    assert_int_equal(glint_figure_fixed_exponents(7, 7, n, 1), 1);
    assert_int_equal(n[0], 7);
    assert_int_equal(glint_figure_fixed_exponents(4000, 4096, n, COUNT(n)), 2);
    assert_int_equal(n[1], 4096);
    assert_int_equal(glint_figure_fixed_exponents(0, 10, n, COUNT(n)), 0);
    assert_int_equal(glint_figure_fixed_exponents(1, 4097, n, COUNT(n)), 0);
    assert_int_equal(glint_figure_fixed_exponents(9, 8, n, COUNT(n)), 0);
    const glint_figure *fig = glint_figure_find("fixed-error");
    glint_error err;
    const double bad[][2] = {{1, 4097}, {0.5, 100}, {2, 10.5}};
    for (size_t i = 0; i < COUNT(bad); i++) {
        glint_figure_request req = {.n = bad[i], .n_count = 2};
        assert_int_equal(glint_figure_check(fig, &req, &err), GLINT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "whole exponents from 1 to 4096"));
    }
    /* drawn from measurements: none, or one n, is nothing to draw */
    glint_figure_fixed_data none = {0};
    assert_int_equal(glint_figure_fixed_error_write(&none, 100, 100, "x.png", &err),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_figure_fixed_error_write(NULL, 100, 100, "x.png", &err),
                     GLINT_ERR_INVALID);
    assert_int_equal(access("x.png", F_OK), -1);
}

static void the_table_has_the_eight_figures_of_the_design(void **state)
{
    (void)state;
    static const struct {
        const char *name;
        int paper;
        int angles;
    } want[] = {{"lobe", 2, 1},    {"approx", 3, 1}, {"epi-error", 4, 0}, {"compare", 5, 1},
                {"error-angle", 0, 1}, {"polar", 0, 1}, {"energy", 0, 0},
                {"fixed-error", 0, 0}};
    assert_int_equal(glint_figure_count(), COUNT(want));
    for (size_t i = 0; i < COUNT(want); i++) {
        const glint_figure *f = glint_figure_get(i);
        assert_string_equal(f->name, want[i].name);
        assert_ptr_equal(glint_figure_find(want[i].name), f);
        assert_int_equal(f->paper_figure, want[i].paper);
        assert_true(strlen(f->summary) > 10);
        assert_true(f->default_n_count >= 1);
        assert_non_null(f->build);
        if (want[i].angles) {
            assert_true(f->default_angle_min == 0 && f->default_angle_max == 90);
        } else {
            assert_true(f->default_angle_min == 0 && f->default_angle_max == 0);
        }
    }
    assert_null(glint_figure_get(COUNT(want)));
    assert_null(glint_figure_find("lobes"));
    const glint_figure *f;
    glint_error err;
    assert_int_equal(glint_figure_lookup("fig2", &f, &err), GLINT_ERR_INVALID);
    assert_null(f);
    assert_non_null(strstr(err.message, "'fig2'"));
    assert_non_null(strstr(err.message, "lobe, approx, epi-error, compare, error-angle, polar, energy"));
}

static void requests_that_do_not_suit_the_figure_are_refused(void **state)
{
    (void)state;
    const glint_figure *lobe = glint_figure_find("lobe"), *compare = glint_figure_find("compare"),
                       *epi = glint_figure_find("epi-error");
    double bad_n[] = {10, 0}, two[] = {10, 20}, same[] = {10, 10}, nan_n[] = {NAN};
    double many[GLINT_FIGURE_MAX_N + 1];
    for (size_t i = 0; i < COUNT(many); i++)
        many[i] = (double)i + 1;
    const glint_model *bad_model[] = {NULL};
    struct {
        const glint_figure *fig;
        glint_figure_request req;
        glint_result want;
        const char *said;
    } cases[] = {
        {lobe, {.n = bad_n, .n_count = 2}, GLINT_ERR_DOMAIN, "0"},
        {lobe, {.n = nan_n, .n_count = 1}, GLINT_ERR_DOMAIN, "nan"},
        {lobe, {.n = many, .n_count = COUNT(many)}, GLINT_ERR_INVALID, "at most"},
        {compare, {.n = two, .n_count = 2}, GLINT_ERR_INVALID, "one n"},
        {epi, {.n = same, .n_count = 2}, GLINT_ERR_INVALID, "two different"},
        {epi, {.angle_min = 0, .angle_max = 45}, GLINT_ERR_INVALID, "no angle axis"},
        {lobe, {.angle_min = 50, .angle_max = 20}, GLINT_ERR_DOMAIN, "50:20"},
        {lobe, {.angle_min = 0, .angle_max = 95}, GLINT_ERR_DOMAIN, "0:95"},
        {lobe, {.angle_min = -5, .angle_max = 30}, GLINT_ERR_DOMAIN, "-5:30"},
        {lobe, {.models = bad_model, .model_count = 1}, GLINT_ERR_INVALID, "NULL"},
    };
    for (size_t i = 0; i < COUNT(cases); i++) {
        glint_error err = {0};
        glint_result r = glint_figure_check(cases[i].fig, &cases[i].req, &err);
        if (r != cases[i].want || !strstr(err.message, cases[i].said))
            fail_msg("case %zu (%s): %d '%s', want %d and '%s'", i, cases[i].fig->name, r,
                     err.message, cases[i].want, cases[i].said);
    }
    glint_figure_request fine = {.n = two, .n_count = 2, .angle_min = 10, .angle_max = 40};
    assert_int_equal(glint_figure_check(lobe, &fine, NULL), GLINT_OK);
    assert_int_equal(glint_figure_check(epi, &(glint_figure_request){.n = two, .n_count = 2}, NULL),
                     GLINT_OK);
}

static void angle_samples_are_dense_where_the_lobe_is_narrow(void **state)
{
    (void)state;
    static const double n_max[] = {1, 20, 1000};
    for (size_t k = 0; k < COUNT(n_max); k++) {
        size_t count = glint_figure_angles(0, 90, n_max[k], NULL, 0);
        double *a = malloc(count * sizeof *a);
        assert_non_null(a);
        assert_int_equal(glint_figure_angles(0, 90, n_max[k], a, count), count);
        assert_true(a[0] == 0 && a[count - 1] == 90);
        /* the epicenter's edge, from cos^n = 0.6 solved here */
        double edge = acos(pow(0.6, 1.0 / n_max[k])) * 180 / 3.14159265358979323846;
        for (size_t i = 1; i < count; i++) {
            double gap = a[i] - a[i - 1];
            assert_true(gap > 0);
            assert_true(gap <= 0.1 + 1e-12);
            if (a[i] <= 3 * edge && !(gap <= edge / 40 * (1 + 1e-9)))
                fail_msg("n %g: gap %g at %g, want <= %g", n_max[k], gap, a[i], edge / 40);
        }
        free(a);
    }
    double part[8];
    size_t n = glint_figure_angles(20, 60, 100, part, COUNT(part));
    assert_true(n > COUNT(part));
    assert_true(part[0] == 20);
    assert_int_equal(glint_figure_angles(60, 20, 100, part, COUNT(part)), 0);
}

/* ---- golden image --------------------------------------------------------------------------- */

static void write_rgb_png(const char *path, const image *im, int diff_of, const image *other)
{
    cairo_surface_t *s =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)im->width, (int)im->height);
    unsigned char *data = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    cairo_surface_flush(s);
    for (uint32_t y = 0; y < im->height; y++)
        for (uint32_t x = 0; x < im->width; x++) {
            const unsigned char *p = pixel(im, x, y);
            uint32_t rgb;
            if (diff_of) { /* white where equal, darker with the difference, red over 32 */
                const unsigned char *q = pixel(other, x, y);
                int d = 0;
                for (int c = 0; c < 3; c++)
                    d = abs(p[c] - q[c]) > d ? abs(p[c] - q[c]) : d;
                uint32_t g = (uint32_t)(255 - (d * 4 > 255 ? 255 : d * 4));
                rgb = d > 32 ? 0xFF0000 : g << 16 | g << 8 | g;
            } else {
                rgb = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
            }
            memcpy(data + (size_t)y * (size_t)stride + 4 * x, &rgb, 4);
        }
    cairo_surface_mark_dirty(s);
    cairo_surface_write_to_png(s, path);
    cairo_surface_destroy(s);
}

static int copy_file(const char *from, const char *to)
{
    size_t len;
    unsigned char *data = read_all(from, &len);
    FILE *f = data ? fopen(to, "wb") : NULL;
    int ok = f && fwrite(data, 1, len, f) == len;
    if (f)
        ok &= fclose(f) == 0;
    free(data);
    return ok ? 0 : -1;
}

static void lobe_matches_its_golden_image(void **state)
{
    scratch *s = *state;
    const char *golden = GLINT_TEST_GOLDEN_DIR "/plot_lobe.png";
    char actual_path[512];
    in_dir(s, "plot_lobe.png", actual_path, sizeof actual_path);
    glint_error err;
    assert_int_equal(build_figure(glint_figure_find("lobe"), 160, 120, actual_path, &err),
                     GLINT_OK);
    const char *update = getenv("GLINT_UPDATE_GOLDEN");
    if (update && strcmp(update, "1") == 0) {
        assert_int_equal(copy_file(actual_path, golden), 0);
        printf("updated %s\n", golden);
        return;
    }
    image want, got;
    if (decode_png(golden, &want) != 0)
        fail_msg("cannot read %s (GLINT_UPDATE_GOLDEN=1 writes it)", golden);
    assert_int_equal(decode_png(actual_path, &got), 0);
    assert_int_equal(got.width, want.width);
    assert_int_equal(got.height, want.height);
    double sum = 0;
    size_t differ = 0, total = (size_t)got.width * got.height;
    for (size_t i = 0; i < total; i++) {
        int d = 0;
        for (size_t c = 0; c < 3; c++) {
            int e = abs(got.rgba[4 * i + c] - want.rgba[4 * i + c]);
            sum += e;
            d = e > d ? e : d;
        }
        differ += d > 32;
    }
    double mean = sum / (3.0 * (double)total), share = (double)differ / (double)total;
    /* text and curves may move by a fraction of a pixel between cairo,
     * pixman and font versions; a changed layout moves far more */
    if (mean > 1.5 || share > 0.015) {
        const char *out = GLINT_TEST_OUTPUT_DIR;
        char path[600];
        snprintf(path, sizeof path, "%s/plot_lobe.expected.png", out);
        write_rgb_png(path, &want, 0, NULL);
        snprintf(path, sizeof path, "%s/plot_lobe.actual.png", out);
        write_rgb_png(path, &got, 0, NULL);
        snprintf(path, sizeof path, "%s/plot_lobe.diff.png", out);
        write_rgb_png(path, &got, 1, &want);
        fail_msg("lobe at 160x120 differs from %s: mean difference %.2f (at most 1.5), %.2f %% "
                 "of pixels off by more than 32 (at most 1.5 %%). See plot_lobe.expected.png, "
                 ".actual.png and .diff.png in %s. If the change is intended, regenerate: "
                 "GLINT_UPDATE_GOLDEN=1 ctest -R test_plot",
                 golden, mean, 100 * share, out);
    }
    free(want.rgba);
    free(got.rgba);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, scratch_setup, scratch_teardown)
    const struct CMUnitTest tests[] = {
        T(every_figure_writes_a_png_of_the_requested_size_with_ink_and_the_model_colours),
        T(a_second_file_is_the_figure_written_alone),
        T(the_reference_is_drawn_whatever_models_are_asked_for),
        T(formulas_are_drawn_in_their_colour),
        T(figure_sizes_are_respected_at_other_sizes),
        T(svg_output_is_well_formed_xml_of_the_given_size),
        T(pdf_output_starts_with_the_pdf_header_and_ends_with_eof),
        T(a_successful_write_leaves_only_the_file),
        T(unknown_extension_is_an_error_naming_it_and_leaves_no_file),
        T(unwritable_places_are_io_errors_naming_the_file_and_leave_nothing),
        T(a_write_that_fails_midway_leaves_no_file),
        T(inconsistent_figures_are_refused_before_any_file_is_made),
        cmocka_unit_test(linear_ticks_on_known_ranges),
        cmocka_unit_test(linear_ticks_are_the_finest_nice_step_that_fits),
        cmocka_unit_test(log_ticks_are_decades_with_minor_ticks_between),
        cmocka_unit_test(tick_labels_in_each_format),
        cmocka_unit_test(ticks_of_the_explorer_axes),
        cmocka_unit_test(tick_step_is_the_linear_spacing),
        cmocka_unit_test(ticks_and_labels_for_any_finite_range),
        T(legend_goes_where_it_hides_no_curve_or_where_it_is_told),
        cmocka_unit_test(the_table_has_the_eight_figures_of_the_design),
        cmocka_unit_test(fixed_error_samples_whole_exponents),
        T(stacked_panels_lie_one_above_the_other),
        cmocka_unit_test(labels_are_placed_apart_inside_and_near),
        T(scatter_points_and_a_grid_of_panels),
        cmocka_unit_test(pareto_front_and_error_floor),
        T(cost_figure_draws_every_model_and_refuses_bad_data),
        cmocka_unit_test(requests_that_do_not_suit_the_figure_are_refused),
        cmocka_unit_test(angle_samples_are_dense_where_the_lobe_is_narrow),
        T(lobe_matches_its_golden_image),
    };
#undef T
    return cmocka_run_group_tests(tests, NULL, NULL);
}
