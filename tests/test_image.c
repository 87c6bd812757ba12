/* The PNG writer against libspng's reader: the bytes decoded are the bytes
 * written, at sizes that span one stripe, several, and one row a stripe,
 * for flat, smooth and incompressible content and for rows repeated (the
 * blocks deflated once); the file is the in-memory encoding, the same for
 * any thread count; both Paeth filters give the specification's bytes;
 * and the sRGB conversion on every core gives the formula's byte for
 * every value. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "image.h"

/* xorshift32: incompressible bytes without the C library's rand */
static uint32_t next_random(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* kind 0: flat, 1: smooth gradients with a disc, 2: noise, 3: runs of
 * flat background of random lengths (0 to 199 rows) between 1 to 3 rows of
 * noise, 4: rows of two colours in turn (none equals the one above), 5:
 * one row of noise repeated (rows equal to the row above, not flat) */
static uint8_t *make_image(int w, int h, int kind)
{
    uint8_t *p = malloc(3 * (size_t)w * (size_t)h);
    assert_non_null(p);
    uint32_t s = 12345u + (uint32_t)(w * 7 + h);
    if (kind >= 3) {
        int left = 0, content = 1; /* rows left in this band, and its kind */
        for (int y = 0; y < h; y++) {
            if (left-- == 0) {
                content = !content;
                left = (int)(next_random(&s) % (content ? 3u : 200u));
            }
            uint8_t *r = p + 3 * (size_t)y * (size_t)w;
            for (size_t i = 0; i < 3 * (size_t)w; i++) {
                uint8_t noise = (uint8_t)(next_random(&s) >> 24);
                if (kind == 3)
                    r[i] = content ? noise : (uint8_t)(20 + i % 3);
                else if (kind == 4)
                    r[i] = (uint8_t)(y % 2 ? 200 - i % 3 : 10 + i % 3);
                else
                    r[i] = y ? r[i - 3 * (size_t)w] : noise;
            }
        }
        return p;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) {
                size_t i = 3 * ((size_t)y * (size_t)w + (size_t)x) + (size_t)c;
                if (kind == 0)
                    p[i] = (uint8_t)(40 + 30 * c);
                else if (kind == 1) {
                    long long dx = x - w / 2, dy = y - h / 3;
                    int in = dx * dx + dy * dy < (long long)w * w / 9;
                    p[i] = (uint8_t)(in ? (x * (c + 1) + y) & 255
                                        : (y * 255 / (h > 1 ? h - 1 : 1)));
                } else
                    p[i] = (uint8_t)(next_random(&s) >> 24);
            }
    return p;
}

static char *temp_path(const char *name)
{
    char *path = malloc(256);
    assert_non_null(path);
    snprintf(path, 256, "%s/glint_test_image_%ld_%s", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp",
             (long)getpid(), name);
    return path;
}

static void round_trip(int w, int h, int kind)
{
    uint8_t *src = make_image(w, h, kind);
    char *path = temp_path("round.png");
    glint_error err;
    assert_int_equal(glint_image_write_png(path, w, h, src, &err), GLINT_OK);
    int rw = 0, rh = 0;
    uint8_t *back = NULL;
    if (glint_image_read_png(path, &rw, &rh, &back, &err) != GLINT_OK)
        fail_msg("%dx%d kind %d: %s", w, h, kind, err.message);
    assert_int_equal(rw, w);
    assert_int_equal(rh, h);
    size_t n = 3 * (size_t)w * (size_t)h;
    for (size_t i = 0; i < n; i++)
        if (back[i] != src[i])
            fail_msg("%dx%d kind %d: byte %zu (pixel %zu, %zu) is %d, written %d", w, h, kind, i,
                     i / 3 % (size_t)w, i / 3 / (size_t)w, back[i], src[i]);
    /* the file is the in-memory encoding, byte for byte */
    uint8_t *png = NULL;
    size_t size = 0;
    assert_int_equal(glint_image_encode_png(w, h, src, &png, &size, &err), GLINT_OK);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    uint8_t *file = malloc(size + 1);
    assert_non_null(file);
    size_t got = fread(file, 1, size + 1, f);
    fclose(f);
    assert_int_equal(got, size);
    assert_memory_equal(file, png, size);
    /* the signature and the IHDR a reader sees first */
    static const uint8_t head[16] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                     0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    assert_memory_equal(png, head, 16);
    free(file);
    free(png);
    free(back);
    remove(path);
    free(path);
    free(src);
}

static void png_round_trip(void **state)
{
    (void)state;
    static const int sizes[][2] = {
        {1, 1},   {2, 1},   {1, 5},     {7, 3},  /* smaller than a pixel's filter context */
        {97, 61},                                /* one stripe */
        {500, 400},                              /* several (174 rows a stripe) */
        {65535, 2},                              /* the widest: one row a stripe */
        {1000, 262},                             /* a last stripe of one row (87 a stripe) */
    };
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        for (int kind = 0; kind < 3; kind++)
            round_trip(sizes[i][0], sizes[i][1], kind);
    /* repeated rows (blocks of 87, 43, 1 and 18724 rows), not at every size:
     * each file written costs an fsync */
    static const int repeats[][2] = {{7, 3}, {500, 400}, {1000, 262}, {65535, 2}, {2, 40000}};
    for (size_t i = 0; i < sizeof repeats / sizeof repeats[0]; i++)
        for (int kind = 3; kind < 6; kind++)
            round_trip(repeats[i][0], repeats[i][1], kind);
}

/* Flat content compresses (the run-length strategy on zero residuals);
 * noise does not grow by more than deflate's stored blocks allow. */
static void png_sizes(void **state)
{
    (void)state;
    glint_error err;
    int w = 640, h = 480;
    size_t raw = (3 * (size_t)w + 1) * (size_t)h;
    for (int kind = 0; kind < 3; kind += 2) {
        uint8_t *src = make_image(w, h, kind);
        uint8_t *png;
        size_t size;
        assert_int_equal(glint_image_encode_png(w, h, src, &png, &size, &err), GLINT_OK);
        if (kind == 0 && size > raw / 50)
            fail_msg("flat %dx%d: %zu bytes of %zu", w, h, size, raw);
        if (kind == 2 && size > raw + raw / 100 + 1024)
            fail_msg("noise %dx%d: %zu bytes of %zu", w, h, size, raw);
        free(png);
        free(src);
    }
}

/* Paeth from its definition (the PNG specification's predictor, with
 * branches), for the writer's filters to meet. */
static void paeth_reference(const uint8_t *src, const uint8_t *above, size_t row, uint8_t *out)
{
    out[0] = 4;
    for (size_t i = 0; i < row; i++) {
        int a = i >= 3 ? src[i - 3] : 0, b = above ? above[i] : 0;
        int c = above && i >= 3 ? above[i - 3] : 0;
        int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c), pred;
        if (pa <= pb && pa <= pc)
            pred = a;
        else if (pb <= pc)
            pred = b;
        else
            pred = c;
        out[1 + i] = (uint8_t)(src[i] - pred);
    }
}

/* Both filters (the one the writer uses, SSE2 where built with it, and the
 * portable one) against the definition: widths 1 to 17 and wider, the
 * first row and the others, over noise and over the extremes 0 and 255
 * where the predictor's ties and overflows lie. */
static void paeth_filters_match_the_definition(void **state)
{
    (void)state;
    enum { MAX_ROW = 3 * 300 };
    uint8_t src[MAX_ROW], above[MAX_ROW], want[MAX_ROW + 1], got[MAX_ROW + 2];
    uint32_t s = 777u;
    static const int widths[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17,
                                 31, 32, 33, 300};
    for (size_t wi = 0; wi < sizeof widths / sizeof widths[0]; wi++)
        for (int trial = 0; trial < 40; trial++) {
            size_t row = 3 * (size_t)widths[wi];
            for (size_t i = 0; i < row; i++) {
                uint32_t r = next_random(&s);
                /* trials 0-19: noise; 20-39: only 0, 1, 254, 255 */
                static const uint8_t extremes[4] = {0, 1, 254, 255};
                src[i] = (uint8_t)(trial < 20 ? r >> 24 : extremes[r >> 30]);
                above[i] = (uint8_t)(trial < 20 ? r >> 16 : extremes[r >> 28 & 3]);
            }
            for (int first = 0; first < 2; first++) {
                const uint8_t *up = first ? NULL : above;
                paeth_reference(src, up, row, want);
                for (int portable = 0; portable < 2; portable++) {
                    memset(got, 0xa5, sizeof got);
                    if (portable)
                        glint__png_filter_row_portable(src, up, row, got);
                    else
                        glint__png_filter_row(src, up, row, got);
                    for (size_t i = 0; i <= row; i++)
                        if (got[i] != want[i])
                            fail_msg("width %d trial %d%s, %s filter: byte %zu is %d, not %d",
                                     widths[wi], trial, first ? " (first row)" : "",
                                     portable ? "portable" : "writer's", i, got[i], want[i]);
                    assert_int_equal(got[row + 1], 0xa5); /* nothing past the row */
                }
            }
        }
}

/* The bytes are the same for any thread count (the segments depend on the
 * image alone), over content with and without repeated rows. */
static void png_same_bytes_for_any_thread_count(void **state)
{
    (void)state;
    glint_error err;
    static const int sizes[][2] = {{1000, 400}, {333, 1500}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        for (int kind = 1; kind < 6; kind++) {
            int w = sizes[i][0], h = sizes[i][1];
            uint8_t *src = make_image(w, h, kind), *one, *many;
            size_t one_size, many_size;
            assert_int_equal(glint_image_encode_png_threads(1, w, h, src, &one, &one_size, &err),
                             GLINT_OK);
            for (unsigned t = 2; t <= 7; t += 5) {
                assert_int_equal(
                    glint_image_encode_png_threads(t, w, h, src, &many, &many_size, &err),
                    GLINT_OK);
                assert_int_equal(many_size, one_size);
                assert_memory_equal(many, one, one_size);
                free(many);
            }
            free(one);
            free(src);
        }
}

static void png_bad_size(void **state)
{
    (void)state;
    char *path = temp_path("bad.png");
    remove(path);
    glint_error err;
    uint8_t px[3] = {1, 2, 3};
    assert_int_equal(glint_image_write_png(path, 0, 1, px, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "0x1"));
    assert_int_equal(glint_image_write_png(path, 65536, 1, px, &err), GLINT_ERR_INVALID);
    assert_int_equal(access(path, F_OK), -1); /* no file left */
    uint8_t *png = (uint8_t *)1;
    size_t size = 1;
    assert_int_equal(glint_image_encode_png(1, 0, px, &png, &size, &err), GLINT_ERR_INVALID);
    assert_null(png);
    assert_int_equal(size, 0);
    free(path);
}

/* Over more floats than one thread's block, every 97th float of [0, 1.01]
 * and the special values: the formula's byte each, from the table on one
 * thread and on every core; and the formula itself at known codes. */
static void srgb_matches_the_formula(void **state)
{
    (void)state;
    size_t n = 0, cap = 3 * 1200000;
    float *in = malloc(cap * sizeof *in);
    uint8_t *out = malloc(cap);
    assert_non_null(in);
    assert_non_null(out);
    float lo = 0.0f, hi = 1.01f;
    uint32_t u0, u1;
    memcpy(&u0, &lo, 4);
    memcpy(&u1, &hi, 4);
    for (uint32_t u = u0; u <= u1 && n + 8 < cap; u += 97)
        memcpy(&in[n++], &u, 4);
    in[n++] = NAN;
    in[n++] = -NAN;
    in[n++] = -1.0f;
    in[n++] = INFINITY;
    in[n++] = -INFINITY;
    in[n++] = -0.0f;
    while (n % 3)
        in[n++] = 0.25f;
    for (int parallel = 0; parallel < 2; parallel++) {
        if (parallel)
            glint_image_encode_srgb_parallel(in, (int)(n / 3), 1, out);
        else
            glint_image_encode_srgb(in, (int)(n / 3), 1, out);
        for (size_t i = 0; i < n; i++)
            if (out[i] != glint_srgb_byte(in[i]))
                fail_msg("linear %.9g (%s): %d, formula %d", (double)in[i],
                         parallel ? "every core" : "one thread", out[i], glint_srgb_byte(in[i]));
    }
    assert_int_equal(glint_srgb_byte(0.0), 0);
    assert_int_equal(glint_srgb_byte(1.0), 255);
    assert_int_equal(glint_srgb_byte(0.5), 188); /* 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 */
    assert_int_equal(glint_srgb_byte(0.0031308 / 2), 5); /* 12.92 * 0.0015654 * 255 = 5.16 */
    free(in);
    free(out);
}

/* The SSIM of glint_image_compare, filtered separably in a ring of rows,
 * against its definition summed over each 11x11 window in long double,
 * on noisy images, an object mask of holes and strips, and sizes smaller
 * than the window. */
static long double ssim_by_definition(const uint8_t *a, const uint8_t *b, const uint8_t *object,
                                      int w, int h)
{
    long double g[11], gs = 0, total = 0;
    for (int i = -5; i <= 5; i++)
        gs += g[i + 5] = expl(-(long double)(i * i) / (2 * 1.5L * 1.5L));
    const long double c1 = (0.01L * 255) * (0.01L * 255), c2 = (0.03L * 255) * (0.03L * 255);
    size_t count = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (!object[y * w + x])
                continue;
            long double m[5] = {0};
            for (int j = -5; j <= 5; j++)
                for (int i = -5; i <= 5; i++) {
                    int yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
                    int xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
                    const uint8_t *pa = a + 3 * (yy * w + xx), *pb = b + 3 * (yy * w + xx);
                    long double la = 0.2126L * pa[0] + 0.7152L * pa[1] + 0.0722L * pa[2];
                    long double lb = 0.2126L * pb[0] + 0.7152L * pb[1] + 0.0722L * pb[2];
                    long double wt = g[j + 5] * g[i + 5] / (gs * gs);
                    m[0] += wt * la, m[1] += wt * lb, m[2] += wt * la * la;
                    m[3] += wt * lb * lb, m[4] += wt * la * lb;
                }
            long double va = m[2] - m[0] * m[0], vb = m[3] - m[1] * m[1],
                        cov = m[4] - m[0] * m[1];
            total += ((2 * m[0] * m[1] + c1) * (2 * cov + c2)) /
                     ((m[0] * m[0] + m[1] * m[1] + c1) * (va + vb + c2));
            count++;
        }
    return count ? total / count : 1;
}

static void ssim_matches_its_definition(void **state)
{
    (void)state;
    const int sizes[][2] = {{61, 43}, {7, 5}, {1, 1}, {12, 30}};
    uint32_t s = 12345;
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int w = sizes[k][0], h = sizes[k][1];
        size_t px = (size_t)w * (size_t)h;
        uint8_t *a = malloc(3 * px), *b = malloc(3 * px), *obj = malloc(px);
        assert_non_null(a);
        assert_non_null(b);
        assert_non_null(obj);
        for (size_t i = 0; i < px; i++) {
            for (size_t c = 0; c < 3; c++) {
                s = s * 1103515245u + 12345u;
                a[3 * i + c] = (uint8_t)(i % 200 + (s >> 28));
                b[3 * i + c] = (uint8_t)(a[3 * i + c] + ((s >> 20) & 15));
            }
            obj[i] = (i % 7 != 3) && (i / (size_t)w) % 5 != 1;
        }
        obj[0] = 1;
        glint_image_diff d;
        glint_image_compare(a, b, NULL, NULL, obj, w, h, &d);
        long double want = ssim_by_definition(a, b, obj, w, h);
        if (fabsl((long double)d.ssim - want) > 1e-12L)
            fail_msg("%dx%d: ssim %.17g, by definition %.17Lg", w, h, d.ssim, want);
        assert_true(isnan(d.highlight_area_ratio) && isnan(d.flip_mean));
        free(a), free(b), free(obj);
    }
}

/* Magma at its ends and stops (the published table's entries 0, 128 and
 * 255), lightness rising all the way (but for the rounding of a channel
 * to its byte, a step of one code, where another falls), and NaN and
 * values outside [0, 1] clamped. */
static void magma_is_the_published_map(void **state)
{
    (void)state;
    uint8_t c[3];
    glint_magma(0, c);
    assert_true(c[0] == 0 && c[1] == 0 && c[2] == 4);
    glint_magma(1, c);
    assert_true(c[0] == 252 && c[1] == 253 && c[2] == 191);
    glint_magma(0.5, c);
    assert_true(abs(c[0] - 183) <= 1 && abs(c[1] - 55) <= 1 && abs(c[2] - 121) <= 1);
    glint_magma(NAN, c);
    assert_true(c[0] == 0 && c[1] == 0 && c[2] == 4);
    glint_magma(-3, c);
    assert_true(c[0] == 0 && c[1] == 0 && c[2] == 4);
    glint_magma(7, c);
    assert_true(c[0] == 252 && c[1] == 253 && c[2] == 191);
    double last = -1;
    for (int i = 0; i <= 1000; i++) {
        glint_magma(i / 1000.0, c);
        double luma = 0.2126 * glint_srgb_decode(c[0] / 255.0) +
                      0.7152 * glint_srgb_decode(c[1] / 255.0) +
                      0.0722 * glint_srgb_decode(c[2] / 255.0);
        if (luma < last - 2.5e-3)
            fail_msg("magma(%g): luminance %.6f after %.6f", i / 1000.0, luma, last);
        last = luma > last ? luma : last;
    }
    float flip[4] = {0, 1, 0.5f, NAN};
    uint8_t map[12];
    glint_image_flip_map(flip, 2, 2, map);
    assert_true(map[0] == 0 && map[2] == 4 && map[3] == 252 && map[11] == 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ssim_matches_its_definition),
        cmocka_unit_test(magma_is_the_published_map),
        cmocka_unit_test(paeth_filters_match_the_definition),
        cmocka_unit_test(png_round_trip),
        cmocka_unit_test(png_same_bytes_for_any_thread_count),
        cmocka_unit_test(png_sizes),
        cmocka_unit_test(png_bad_size),
        cmocka_unit_test(srgb_matches_the_formula),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
