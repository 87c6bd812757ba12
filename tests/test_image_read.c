/* Images read as hostile input (glint_image_read, docs/IMAGES.md): every
 * kind of PNG (made here with libspng's encoder: grey at every depth,
 * grey + alpha, RGB, RGBA, palette with tRNS, 8 and 16 bits, interlaced)
 * and PFM (colour and grey, both byte orders) read back as 8-bit sRGB and
 * as linear floats against the values written; and files that lie, end
 * early, fail their CRC or zlib stream, hold NaN, or are no image at all,
 * each refused with a message that names the file and leaves no pixels. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>
#include <spng.h>
#include <zlib.h>

#include "image.h"

#define W 13
#define H 7

static char *temp_path(const char *name)
{
    char *path = malloc(256);
    assert_non_null(path);
    snprintf(path, 256, "%s/glint_test_image_read_%ld_%s",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid(), name);
    return path;
}

static void write_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, size, f), size);
    assert_int_equal(fclose(f), 0);
}

/* A sample of channel c at (x, y), in [0, max] */
static unsigned sample(int x, int y, int c, unsigned max)
{
    unsigned ux = (unsigned)x, uy = (unsigned)y;
    return (ux * 37u + uy * 101u + (unsigned)c * 71u + ux * uy * 13u) % (max + 1u);
}

static int channels_of(int colour_type)
{
    switch (colour_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
        return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR:
        return 3;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
        return 4;
    default:
        return 1;
    }
}

/* The palette's entry i */
static void palette_entry(unsigned i, unsigned rgb[3])
{
    rgb[0] = (i * 53u + 7u) & 255u;
    rgb[1] = (i * 29u + 200u) & 255u;
    rgb[2] = (i * 191u) & 255u;
}

/* An image of W x H of the colour type and depth, encoded by libspng:
 * the PNG's bytes (malloc'ed), *size its length. */
static uint8_t *make_png(int colour_type, int depth, int interlaced, size_t *size)
{
    int ch = channels_of(colour_type);
    unsigned max = (1u << depth) - 1u;
    size_t row = ((size_t)W * (size_t)ch * (size_t)depth + 7) / 8;
    uint8_t *img = calloc(row * H, 1);
    assert_non_null(img);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < ch; c++) {
                unsigned v = sample(x, y, c, max);
                size_t bit = ((size_t)x * (size_t)ch + (size_t)c) * (size_t)depth;
                uint8_t *r = img + (size_t)y * row;
                if (depth == 16) {
                    uint16_t s = (uint16_t)v; /* host order, as SPNG_FMT_PNG takes it */
                    memcpy(r + bit / 8, &s, 2);
                } else
                    r[bit / 8] |= (uint8_t)(v << (8 - (size_t)depth - bit % 8));
            }
    spng_ctx *ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    assert_non_null(ctx);
    assert_int_equal(spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1), 0);
    struct spng_ihdr ihdr = {W, H, (uint8_t)depth, (uint8_t)colour_type, 0, 0,
                             (uint8_t)(interlaced ? 1 : 0)};
    assert_int_equal(spng_set_ihdr(ctx, &ihdr), 0);
    if (colour_type == SPNG_COLOR_TYPE_INDEXED) {
        struct spng_plte plte;
        memset(&plte, 0, sizeof plte);
        plte.n_entries = max + 1;
        for (unsigned i = 0; i <= max; i++) {
            unsigned rgb[3];
            palette_entry(i, rgb);
            plte.entries[i].red = (uint8_t)rgb[0];
            plte.entries[i].green = (uint8_t)rgb[1];
            plte.entries[i].blue = (uint8_t)rgb[2];
        }
        assert_int_equal(spng_set_plte(ctx, &plte), 0);
        struct spng_trns trns;
        memset(&trns, 0, sizeof trns);
        trns.n_type3_entries = 2;
        trns.type3_alpha[0] = 0;
        trns.type3_alpha[1] = 128;
        assert_int_equal(spng_set_trns(ctx, &trns), 0);
    }
    int status = spng_encode_image(ctx, img, row * H, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    if (status)
        fail_msg("encoding type %d depth %d: %s", colour_type, depth, spng_strerror(status));
    int e = 0;
    uint8_t *png = spng_get_png_buffer(ctx, size, &e);
    assert_int_equal(e, 0);
    assert_non_null(png);
    spng_ctx_free(ctx);
    free(img);
    return png;
}

/* The pixel (x, y)'s channel c as the reader must give it: the sample on
 * [0, max] (the palette's colour for an index), grey copied, alpha not. */
static void expected(int colour_type, int depth, int x, int y, int c, uint8_t *byte, float *lin)
{
    unsigned max = (1u << depth) - 1u, v;
    if (colour_type == SPNG_COLOR_TYPE_INDEXED) {
        unsigned rgb[3];
        palette_entry(sample(x, y, 0, max), rgb);
        v = rgb[c];
        max = 255;
    } else
        v = sample(x, y, channels_of(colour_type) <= 2 ? 0 : c, max);
    *byte = (uint8_t)(depth == 16 ? (v * 255u + 32767u) / 65535u : v * 255u / max);
    *lin = (float)glint_srgb_decode(v / (double)max);
}

static void check_png(int colour_type, int depth, int interlaced)
{
    size_t size;
    uint8_t *png = make_png(colour_type, depth, interlaced, &size);
    char *path = temp_path("kind.png");
    write_file(path, png, size);
    glint_image a, b;
    glint_error err;
    if (glint_image_read(path, GLINT_PIXELS_SRGB8, &a, &err) != GLINT_OK)
        fail_msg("type %d depth %d: %s", colour_type, depth, err.message);
    /* in memory, the same */
    if (glint_image_decode("mem.png", png, size, GLINT_PIXELS_LINEAR, &b, &err) != GLINT_OK)
        fail_msg("type %d depth %d: %s", colour_type, depth, err.message);
    assert_int_equal(a.width, W);
    assert_int_equal(a.height, H);
    assert_int_equal(b.width, W);
    assert_int_equal(b.height, H);
    assert_int_equal(a.format, GLINT_IMAGE_FORMAT_PNG);
    assert_null(a.rgb);
    assert_null(b.rgb8);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 3; c++) {
                uint8_t byte;
                float lin;
                expected(colour_type, depth, x, y, c, &byte, &lin);
                size_t i = 3 * ((size_t)y * W + (size_t)x) + (size_t)c;
                if (a.rgb8[i] != byte || b.rgb[i] != lin)
                    fail_msg("type %d depth %d%s: (%d, %d) channel %d is %d and %.9g, want %d "
                             "and %.9g",
                             colour_type, depth, interlaced ? " interlaced" : "", x, y, c,
                             a.rgb8[i], (double)b.rgb[i], byte, (double)lin);
            }
    glint_image_free(&a);
    glint_image_free(&b);
    remove(path);
    free(path);
    free(png);
}

static void png_every_kind(void **state)
{
    (void)state;
    static const int kinds[][2] = {
        {SPNG_COLOR_TYPE_GRAYSCALE, 1},  {SPNG_COLOR_TYPE_GRAYSCALE, 2},
        {SPNG_COLOR_TYPE_GRAYSCALE, 4},  {SPNG_COLOR_TYPE_GRAYSCALE, 8},
        {SPNG_COLOR_TYPE_GRAYSCALE, 16}, {SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 8},
        {SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 16}, {SPNG_COLOR_TYPE_TRUECOLOR, 8},
        {SPNG_COLOR_TYPE_TRUECOLOR, 16}, {SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 8},
        {SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 16}, {SPNG_COLOR_TYPE_INDEXED, 1},
        {SPNG_COLOR_TYPE_INDEXED, 2},    {SPNG_COLOR_TYPE_INDEXED, 4},
        {SPNG_COLOR_TYPE_INDEXED, 8},
    };
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        for (int interlaced = 0; interlaced < 2; interlaced++)
            check_png(kinds[k][0], kinds[k][1], interlaced);
}

/* glint's own PFM, and hand-made ones: grey, big-endian */
static void pfm_round_trip(void **state)
{
    (void)state;
    float px[3 * W * H];
    for (size_t i = 0; i < sizeof px / sizeof px[0]; i++)
        px[i] = (float)((double)(i * 7919 % 1000) / 700.0 - 0.2); /* some below 0, some above 1 */
    char *path = temp_path("rt.pfm");
    glint_error err;
    assert_int_equal(glint_image_write_pfm(path, W, H, px, &err), GLINT_OK);
    glint_image a, b;
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_LINEAR, &a, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_SRGB8, &b, &err), GLINT_OK);
    assert_int_equal(a.format, GLINT_IMAGE_FORMAT_PFM);
    assert_int_equal(a.width, W);
    assert_int_equal(a.height, H);
    assert_memory_equal(a.rgb, px, sizeof px);
    uint8_t want[3 * W * H];
    glint_image_encode_srgb(px, W, H, want);
    assert_memory_equal(b.rgb8, want, sizeof want);
    glint_image_free(&a);
    glint_image_free(&b);
    /* a PNG reader refuses it */
    uint8_t *rgb8 = NULL;
    int w, h;
    assert_int_equal(glint_image_read_png(path, &w, &h, &rgb8, &err), GLINT_ERR_INVALID);
    assert_null(rgb8);
    remove(path);

    /* "Pf", big-endian (scale 2.5: its magnitude ignored), 2x2, bottom row first */
    static const float grey[4] = {0.25f, 0.5f, 1.0f, -0.0f}; /* file order */
    uint8_t file[64];
    int n = snprintf((char *)file, sizeof file, "Pf\n2 2\n2.5\n");
    for (int i = 0; i < 4; i++) {
        uint32_t u;
        memcpy(&u, &grey[i], 4);
        for (int k = 0; k < 4; k++)
            file[n + 4 * i + k] = (uint8_t)(u >> (24 - 8 * k));
    }
    assert_int_equal(glint_image_decode("g.pfm", file, (size_t)n + 16, GLINT_PIXELS_LINEAR, &a,
                                        &err),
                     GLINT_OK);
    static const int top_order[4] = {2, 3, 0, 1};
    for (int p = 0; p < 4; p++)
        for (int c = 0; c < 3; c++)
            assert_true(a.rgb[3 * p + c] == grey[top_order[p]]);
    glint_image_free(&a);
    free(path);
}

/* ---- hostile files ---- */

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A PNG of a signature, an IHDR of the size, an empty IDAT and IEND */
static size_t png_header_only(uint8_t *out, uint32_t w, uint32_t h, int depth, int type)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    memcpy(out, sig, 8);
    put32(out + 8, 13);
    memcpy(out + 12, "IHDR", 4);
    put32(out + 16, w);
    put32(out + 20, h);
    out[24] = (uint8_t)depth;
    out[25] = (uint8_t)type;
    out[26] = out[27] = out[28] = 0;
    put32(out + 29, (uint32_t)crc32(0, out + 12, 17));
    size_t n = 33;
    static const uint8_t idat[] = {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01};
    put32(out + n, sizeof idat);
    memcpy(out + n + 4, "IDAT", 4);
    memcpy(out + n + 8, idat, sizeof idat);
    put32(out + n + 8 + sizeof idat, (uint32_t)crc32(0, out + n + 4, 4 + sizeof idat));
    n += 12 + sizeof idat;
    put32(out + n, 0);
    memcpy(out + n + 4, "IEND", 4);
    put32(out + n + 8, (uint32_t)crc32(0, out + n + 4, 4));
    return n + 12;
}

/* Refused with code, a message naming the file and holding `words`, no pixels */
static void refused(const char *name, const uint8_t *data, size_t size, glint_result code,
                    const char *words)
{
    for (int pixels = GLINT_PIXELS_SRGB8; pixels <= GLINT_PIXELS_LINEAR; pixels++) {
        glint_image img;
        glint_error err;
        memset(&err, 0, sizeof err);
        glint_result r = glint_image_decode(name, data, size, (glint_image_pixels)pixels, &img, &err);
        if (r != code || !strstr(err.message, name) || !strstr(err.message, words))
            fail_msg("%s: result %d, message \"%s\"; want %d and \"%s\"", name, (int)r,
                     err.message, (int)code, words);
        assert_null(img.rgb8);
        assert_null(img.rgb);
        if (pixels == GLINT_PIXELS_SRGB8 && getenv("GLINT_TEST_VERBOSE"))
            printf("%s\n", err.message);
    }
}

static void png_hostile(void **state)
{
    (void)state;
    uint8_t buf[128];
    size_t n = png_header_only(buf, 100000, 100000, 8, SPNG_COLOR_TYPE_TRUECOLOR);
    refused("huge.png", buf, n, GLINT_ERR_INVALID, "65535");
    n = png_header_only(buf, 60000, 60000, 8, SPNG_COLOR_TYPE_TRUECOLOR);
    refused("many.png", buf, n, GLINT_ERR_INVALID, "at most 268435456");
    n = png_header_only(buf, 16000, 16000, 16, SPNG_COLOR_TYPE_TRUECOLOR_ALPHA);
    refused("lies.png", buf, n, GLINT_ERR_INVALID, "cannot inflate");
    /* a header within the ratio, an IDAT too short for it */
    n = png_header_only(buf, 100, 100, 8, SPNG_COLOR_TYPE_TRUECOLOR);
    refused("short.png", buf, n, GLINT_ERR_INVALID, "not a valid PNG");

    size_t size;
    uint8_t *png = make_png(SPNG_COLOR_TYPE_TRUECOLOR, 8, 0, &size);
    refused("ihdr.png", png, 33, GLINT_ERR_INVALID, "truncated");
    refused("cut.png", png, size - 20, GLINT_ERR_INVALID, "PNG");
    refused("sig.png", png, 8, GLINT_ERR_INVALID, "truncated");
    refused("half.png", png, 5, GLINT_ERR_INVALID, "neither a PNG nor a PFM");
    uint8_t *bad = malloc(size);
    assert_non_null(bad);
    /* the IHDR's CRC */
    memcpy(bad, png, size);
    bad[30] ^= 0x40;
    refused("crc.png", bad, size, GLINT_ERR_INVALID, "CRC");
    /* the IDAT's stream broken, its CRC made right */
    memcpy(bad, png, size);
    assert_memory_equal(bad + 37, "IDAT", 4);
    uint32_t len = (uint32_t)bad[33] << 24 | (uint32_t)bad[34] << 16 | (uint32_t)bad[35] << 8 | bad[36];
    for (uint32_t i = 2; i < len; i++)
        bad[41 + i] = (uint8_t)(0xff - bad[41 + i]);
    put32(bad + 41 + len, (uint32_t)crc32(0, bad + 37, 4 + len));
    refused("zlib.png", bad, size, GLINT_ERR_INVALID, "not a valid PNG");
    /* the IDAT's CRC alone */
    memcpy(bad, png, size);
    bad[41 + len] ^= 1;
    refused("crc2.png", bad, size, GLINT_ERR_INVALID, "CRC");
    free(bad);
    free(png);
}

static size_t pfm(uint8_t *out, const char *header, size_t floats, float value)
{
    size_t n = strlen(header);
    memcpy(out, header, n);
    for (size_t i = 0; i < floats; i++)
        memcpy(out + n + 4 * i, &value, 4); /* little-endian hosts: the tests' */
    return n + 4 * floats;
}

static void pfm_hostile(void **state)
{
    (void)state;
    static uint8_t buf[4096];
    size_t n = pfm(buf, "PF\n4 4\n-1.0\n", 47, 0.5f);
    refused("short.pfm", buf, n, GLINT_ERR_INVALID, "truncated");
    n = pfm(buf, "PF\n4 4\n-1.0\n", 49, 0.5f);
    refused("long.pfm", buf, n, GLINT_ERR_INVALID, "bytes follow");
    n = pfm(buf, "PF\n100000 2\n-1.0\n", 10, 0.5f);
    refused("wide.pfm", buf, n, GLINT_ERR_INVALID, "65535");
    n = pfm(buf, "PF\n65535 65535\n-1.0\n", 10, 0.5f);
    refused("many.pfm", buf, n, GLINT_ERR_INVALID, "at most 268435456");
    n = pfm(buf, "PF\n0 2\n-1.0\n", 0, 0.5f);
    refused("zero.pfm", buf, n, GLINT_ERR_INVALID, "0x2");
    n = pfm(buf, "PF\n99999999999999999999 2\n-1.0\n", 0, 0.5f);
    refused("digits.pfm", buf, n, GLINT_ERR_INVALID, "whole numbers");
    n = pfm(buf, "PF\n-4 4\n-1.0\n", 48, 0.5f);
    refused("minus.pfm", buf, n, GLINT_ERR_INVALID, "whole numbers");
    n = pfm(buf, "PF\n4 4\n0\n", 48, 0.5f);
    refused("scale.pfm", buf, n, GLINT_ERR_INVALID, "scale");
    n = pfm(buf, "PF\n4 4\nnan\n", 48, 0.5f);
    refused("nanscale.pfm", buf, n, GLINT_ERR_INVALID, "scale");
    n = pfm(buf, "PF\n4 4", 0, 0.5f);
    refused("header.pfm", buf, n, GLINT_ERR_INVALID, "header");
    n = pfm(buf, "PFX\n4 4\n-1\n", 48, 0.5f);
    refused("magic.pfm", buf, n, GLINT_ERR_INVALID, "header");
    n = pfm(buf, "Pf\n2 2\n-1.0\n", 4, NAN);
    refused("nan.pfm", buf, n, GLINT_ERR_INVALID, "a NaN");
    n = pfm(buf, "PF\n2 2\n-1.0\n", 12, 1.0f);
    float inf = INFINITY;
    memcpy(buf + n - 4, &inf, 4); /* the last: (1, 0) from the top left */
    refused("inf.pfm", buf, n, GLINT_ERR_INVALID, "pixel (1, 0) from the top left holds an infinity");
}

static void not_images(void **state)
{
    (void)state;
    static const char text[] = "this is a text file\n";
    refused("text.txt", (const uint8_t *)text, sizeof text - 1, GLINT_ERR_INVALID,
            "neither a PNG nor a PFM");
    refused("empty.png", (const uint8_t *)"", 0, GLINT_ERR_INVALID, "empty");
    refused("p.pfm", (const uint8_t *)"P", 1, GLINT_ERR_INVALID, "neither");

    glint_image img;
    glint_error err;
    char *path = temp_path("empty.png");
    write_file(path, "", 0);
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_SRGB8, &img, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "empty"));
    assert_non_null(strstr(err.message, path));
    remove(path);
    write_file(path, text, sizeof text - 1);
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_LINEAR, &img, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "neither"));
    remove(path);
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_SRGB8, &img, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, path));
    assert_null(img.rgb8);
    free(path);
    path = temp_path("dir");
    assert_int_equal(mkdir(path, 0700), 0);
    assert_int_equal(glint_image_read(path, GLINT_PIXELS_SRGB8, &img, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "directory"));
    assert_null(img.rgb8);
    rmdir(path);
    free(path);
    assert_int_equal(glint_image_read("/dev/null", GLINT_PIXELS_SRGB8, &img, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "not a regular file"));
}

/* The fuzz target's seeds (tests/fuzz/corpus_image) are valid images */
static void fuzz_seeds(void **state)
{
    (void)state;
    static const char *const seeds[] = {"rgb8.png",  "grey1.png",  "palette4.png", "rgba8.png",
                                        "ga16.png",  "rgb16.png",  "interlaced.png",
                                        "colour.pfm", "grey_big.pfm"};
    for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/fuzz/corpus_image/%s", GLINT_TEST_SOURCE_DIR, seeds[i]);
        glint_image img;
        glint_error err;
        if (glint_image_read(path, GLINT_PIXELS_LINEAR, &img, &err) != GLINT_OK)
            fail_msg("%s", err.message);
        glint_image_free(&img);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(png_every_kind),
        cmocka_unit_test(pfm_round_trip),
        cmocka_unit_test(png_hostile),
        cmocka_unit_test(pfm_hostile),
        cmocka_unit_test(not_images),
        cmocka_unit_test(fuzz_seeds),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
