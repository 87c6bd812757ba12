/* The PNG writer against libspng's reader: the bytes decoded are the bytes
 * written, at sizes that span one stripe, several, and one row a stripe,
 * for flat, smooth and incompressible content; the file is the in-memory
 * encoding; and the sRGB conversion on every core gives the formula's
 * byte for every value. */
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

/* kind 0: flat, 1: smooth gradients with a disc, 2: noise */
static uint8_t *make_image(int w, int h, int kind)
{
    uint8_t *p = malloc(3 * (size_t)w * (size_t)h);
    assert_non_null(p);
    uint32_t s = 12345u + (uint32_t)(w * 7 + h);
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
 * and the special values: the formula's byte each. */
static void srgb_parallel_matches_the_formula(void **state)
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
    glint_image_encode_srgb_parallel(in, (int)(n / 3), 1, out);
    for (size_t i = 0; i < n; i++)
        if (out[i] != glint_srgb_byte(in[i]))
            fail_msg("linear %.9g: %d, formula %d", (double)in[i], out[i], glint_srgb_byte(in[i]));
    free(in);
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(png_round_trip),
        cmocka_unit_test(png_sizes),
        cmocka_unit_test(png_bad_size),
        cmocka_unit_test(srgb_parallel_matches_the_formula),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
