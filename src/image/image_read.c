/* Images read from anywhere (docs/IMAGES.md): PNG through libspng, PFM by
 * hand, both from bytes in memory, every size and length checked before
 * anything is allocated for it. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <spng.h>

#include "../common/error.h"
#include "../common/parallel.h"
#include "image.h"

/* A DEFLATE stream expands at most 1032 times (a 258-byte match in two
 * bits): a PNG of S bytes holds at most 1032 S bytes of pixel data. */
#define DEFLATE_MAX_RATIO 1032u
/* libspng's limits on the chunks it keeps (text, ICC profiles, ...). */
#define CHUNK_SIZE_LIMIT ((size_t)1 << 22)
#define CHUNK_CACHE_LIMIT ((size_t)1 << 24)
#define PFM_HEADER_MAX 256

void glint_image_free(glint_image *img)
{
    if (!img)
        return;
    free(img->rgb8);
    free(img->rgb);
    img->rgb8 = NULL;
    img->rgb = NULL;
}

/* The size limits, and room for the output in size_t. */
static glint_result check_limits(const char *name, const char *what, uint64_t w, uint64_t h,
                                 glint_image_pixels pixels, glint_error *err)
{
    if (w < 1 || h < 1)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': %s of %llux%llu pixels",
                           name, what, (unsigned long long)w, (unsigned long long)h);
    if (w > GLINT_IMAGE_MAX_SIDE || h > GLINT_IMAGE_MAX_SIDE)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': %s of %llux%llu pixels (glint reads at most %d a side)",
                           name, what, (unsigned long long)w, (unsigned long long)h,
                           GLINT_IMAGE_MAX_SIDE);
    if (w * h > GLINT_IMAGE_MAX_PIXELS)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': %s of %llux%llu = %llu pixels (glint reads at most "
                           "%llu)",
                           name, what, (unsigned long long)w, (unsigned long long)h,
                           (unsigned long long)(w * h),
                           (unsigned long long)GLINT_IMAGE_MAX_PIXELS);
    uint64_t each = pixels == GLINT_PIXELS_LINEAR ? 3 * sizeof(float) : 3;
    if (w * h > SIZE_MAX / each)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': %s of %llux%llu pixels, more than this system's "
                           "memory can address",
                           name, what, (unsigned long long)w, (unsigned long long)h);
    return GLINT_OK;
}

static glint_result alloc_output(const char *name, size_t count, glint_image_pixels pixels,
                                 glint_image *out, glint_error *err)
{
    if (pixels == GLINT_PIXELS_LINEAR)
        out->rgb = glint_image_alloc(3 * count * sizeof(float));
    else
        out->rgb8 = glint_image_alloc(3 * count);
    if (!out->rgb && !out->rgb8)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot read '%s': out of memory", name);
    return GLINT_OK;
}

/* ---- PNG ---- */

static glint_result png_fail(const char *name, int status, glint_error *err)
{
    switch (status) {
    case SPNG_EMEM:
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot read '%s': out of memory", name);
    case SPNG_IO_EOF:
    case SPNG_EOF:
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': the PNG ends early (the file is truncated)", name);
    case SPNG_EUSER_WIDTH:
    case SPNG_EUSER_HEIGHT:
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': the PNG is %s than %d pixels, the most glint reads",
                           name, status == SPNG_EUSER_WIDTH ? "wider" : "taller",
                           GLINT_IMAGE_MAX_SIDE);
    case SPNG_ECHUNK_LIMITS:
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': the PNG holds a chunk over glint's limits (%zu MiB "
                           "a chunk, %zu MiB in all)",
                           name, CHUNK_SIZE_LIMIT >> 20, CHUNK_CACHE_LIMIT >> 20);
    case SPNG_ECHUNK_CRC:
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': not a valid PNG (a chunk's CRC does not match: "
                           "the file is damaged)",
                           name);
    case SPNG_EZLIB:
    case SPNG_EIDAT_STREAM:
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': not a valid PNG (its image data is not a valid "
                           "zlib stream: %s)",
                           name, spng_strerror(status));
    default:
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': not a valid PNG (%s)", name,
                           spng_strerror(status));
    }
}

static int png_channels(uint8_t colour_type)
{
    switch (colour_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
    case SPNG_COLOR_TYPE_INDEXED:
        return 1;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
        return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR:
        return 3;
    default:
        return 4;
    }
}

/* 16-bit samples (host order, as libspng gives them), `channels` a pixel,
 * to 3 bytes or floats a pixel: grey replicated, alpha dropped. */
static void png16_convert(const uint16_t *src, size_t count, int channels, const float *decode,
                          glint_image *out)
{
    for (size_t p = 0; p < count; p++) {
        const uint16_t *s = src + p * (size_t)channels;
        uint16_t v[3];
        if (channels <= 2)
            v[0] = v[1] = v[2] = s[0];
        else
            v[0] = s[0], v[1] = s[1], v[2] = s[2];
        for (int c = 0; c < 3; c++) {
            if (out->rgb)
                out->rgb[3 * p + (size_t)c] = decode[v[c]];
            else
                out->rgb8[3 * p + (size_t)c] = (uint8_t)(((uint32_t)v[c] * 255u + 32767u) / 65535u);
        }
    }
}

static glint_result decode_png(const char *name, const uint8_t *data, size_t size,
                               glint_image_pixels pixels, glint_image *out, glint_error *err)
{
    spng_ctx *ctx = spng_ctx_new(0);
    if (!ctx)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot read '%s': out of memory", name);
    struct spng_ihdr ihdr;
    int status = spng_set_image_limits(ctx, GLINT_IMAGE_MAX_SIDE, GLINT_IMAGE_MAX_SIDE);
    if (!status)
        status = spng_set_chunk_limits(ctx, CHUNK_SIZE_LIMIT, CHUNK_CACHE_LIMIT);
    if (!status)
        status = spng_set_png_buffer(ctx, data, size);
    if (!status)
        status = spng_get_ihdr(ctx, &ihdr);
    if (status) {
        spng_ctx_free(ctx);
        return png_fail(name, status, err);
    }
    glint_result r = check_limits(name, "a PNG", ihdr.width, ihdr.height, pixels, err);
    /* the pixel data its header claims, against what its bytes can hold */
    uint64_t row_bits = (uint64_t)ihdr.width * (uint64_t)png_channels(ihdr.color_type) *
                        ihdr.bit_depth;
    uint64_t claimed = (row_bits + 7) / 8 * ihdr.height;
    if (r == GLINT_OK && claimed > (uint64_t)DEFLATE_MAX_RATIO * size)
        r = glint__fail(err, GLINT_ERR_INVALID,
                        "cannot read '%s': the PNG declares %ux%u pixels (%llu bytes of pixel "
                        "data) but holds %zu bytes, which cannot inflate to more than %llu (it "
                        "is truncated, or its header lies)",
                        name, ihdr.width, ihdr.height, (unsigned long long)claimed, size,
                        (unsigned long long)DEFLATE_MAX_RATIO * size);
    size_t count = (size_t)ihdr.width * ihdr.height;
    if (r == GLINT_OK)
        r = alloc_output(name, count, pixels, out, err);
    if (r != GLINT_OK) {
        spng_ctx_free(ctx);
        return r;
    }
    size_t bytes = 0;
    if (ihdr.bit_depth <= 8) {
        /* libspng expands palette, grey and low depths to RGB8 itself */
        uint8_t *rgb8 = out->rgb8;
        if (!rgb8 && !(rgb8 = malloc(3 * count)))
            status = SPNG_EMEM;
        if (!status)
            status = spng_decoded_image_size(ctx, SPNG_FMT_RGB8, &bytes);
        if (!status && bytes != 3 * count)
            status = SPNG_EINTERNAL;
        if (!status)
            status = spng_decode_image(ctx, rgb8, bytes, SPNG_FMT_RGB8, 0);
        if (!status && out->rgb) {
            float decode[256];
            for (int b = 0; b < 256; b++)
                decode[b] = (float)glint_srgb_decode(b / 255.0);
            for (size_t i = 0; i < 3 * count; i++)
                out->rgb[i] = decode[rgb8[i]];
        }
        if (rgb8 != out->rgb8)
            free(rgb8);
    } else {
        /* 16 bits: the PNG's own layout (host order), converted here */
        int channels = png_channels(ihdr.color_type);
        uint16_t *raw = NULL;
        float *decode = NULL;
        status = spng_decoded_image_size(ctx, SPNG_FMT_PNG, &bytes);
        if (!status && bytes != 2 * (size_t)channels * count)
            status = SPNG_EINTERNAL;
        if (!status && !(raw = malloc(bytes)))
            status = SPNG_EMEM;
        if (!status && out->rgb && !(decode = malloc(65536 * sizeof *decode)))
            status = SPNG_EMEM;
        if (!status)
            status = spng_decode_image(ctx, raw, bytes, SPNG_FMT_PNG, 0);
        if (!status) {
            if (decode)
                for (uint32_t v = 0; v < 65536; v++)
                    decode[v] = (float)glint_srgb_decode(v / 65535.0);
            png16_convert(raw, count, channels, decode, out);
        }
        free(decode);
        free(raw);
    }
    /* the rest of the file to IEND: the last IDAT's CRC, and every chunk after */
    if (!status)
        status = spng_decode_chunks(ctx);
    spng_ctx_free(ctx);
    if (status) {
        glint_image_free(out);
        return png_fail(name, status, err);
    }
    out->width = (int)ihdr.width;
    out->height = (int)ihdr.height;
    out->format = GLINT_IMAGE_FORMAT_PNG;
    return GLINT_OK;
}

/* ---- PFM ---- */

static int pfm_space(uint8_t c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* A header field at *at: blanks, then a token of up to 63 bytes, copied
 * (NUL-terminated) into tok; 0 when there is none before the end. */
static int pfm_token(const uint8_t *data, size_t end, size_t *at, char tok[64])
{
    size_t i = *at;
    while (i < end && pfm_space(data[i]))
        i++;
    size_t n = 0;
    while (i < end && !pfm_space(data[i])) {
        if (n == 63)
            return 0;
        tok[n++] = (char)data[i++];
    }
    tok[n] = '\0';
    *at = i;
    return n > 0;
}

static int pfm_dimension(const char *tok, uint64_t *v)
{
    *v = 0;
    for (const char *p = tok; *p; p++) {
        if (*p < '0' || *p > '9' || p - tok >= 12)
            return 0;
        *v = *v * 10 + (uint64_t)(*p - '0');
    }
    return 1;
}

static glint_result decode_pfm(const char *name, const uint8_t *data, size_t size,
                               glint_image_pixels pixels, glint_image *out, glint_error *err)
{
    int channels = data[1] == 'F' ? 3 : 1;
    size_t end = size < PFM_HEADER_MAX ? size : PFM_HEADER_MAX, at = 2;
    char wt[64], ht[64], st[64];
    uint64_t w, h;
    if (size < 3 || !pfm_space(data[2]) || !pfm_token(data, end, &at, wt) ||
        !pfm_token(data, end, &at, ht) || !pfm_token(data, end, &at, st) || at >= end ||
        !pfm_space(data[at]))
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': not a valid PFM (its header is not \"P%c\", width, "
                           "height and scale, each after blanks, ending in one blank, within %d "
                           "bytes)",
                           name, data[1], PFM_HEADER_MAX);
    at++; /* the one blank before the pixels */
    if (!pfm_dimension(wt, &w) || !pfm_dimension(ht, &h))
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': not a valid PFM (its size \"%s %s\" is not two "
                           "whole numbers)",
                           name, wt, ht);
    char *stop;
    errno = 0;
    double scale = strtod(st, &stop);
    if (*stop || errno || !isfinite(scale) || scale == 0.0)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': not a valid PFM (its scale \"%s\" is not a nonzero "
                           "finite number)",
                           name, st);
    glint_result r = check_limits(name, "a PFM", w, h, pixels, err);
    if (r != GLINT_OK)
        return r;
    uint64_t need = w * h * (uint64_t)channels * 4, have = size - at;
    if (have != need)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot read '%s': the PFM declares %llux%llu %s pixels (%llu bytes) "
                           "but holds %llu bytes after its header (%s)",
                           name, (unsigned long long)w, (unsigned long long)h,
                           channels == 3 ? "colour" : "grey", (unsigned long long)need,
                           (unsigned long long)have,
                           have < need ? "it is truncated, or its header lies"
                                       : "its header lies, or bytes follow the pixels");
    int little = scale < 0.0;
    size_t width = (size_t)w, height = (size_t)h;
    /* every value finite, before anything is allocated */
    const uint8_t *px = data + at;
    for (size_t i = 0; i < need / 4; i++) {
        const uint8_t *b = px + 4 * i;
        uint32_t u = little ? (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 |
                                  (uint32_t)b[3] << 24
                            : (uint32_t)b[3] | (uint32_t)b[2] << 8 | (uint32_t)b[1] << 16 |
                                  (uint32_t)b[0] << 24;
        if ((u & 0x7f800000u) == 0x7f800000u) {
            size_t pixel = i / (size_t)channels;
            return glint__fail(err, GLINT_ERR_INVALID,
                               "cannot read '%s': the PFM's pixel (%zu, %zu) from the top left "
                               "holds %s (glint reads only finite values)",
                               name, pixel % width, height - 1 - pixel / width,
                               u & 0x007fffffu ? "a NaN" : "an infinity");
        }
    }
    if ((r = alloc_output(name, width * height, pixels, out, err)) != GLINT_OK)
        return r;
    float *row = out->rgb ? NULL : malloc(3 * width * sizeof *row);
    glint_srgb_table *tab = out->rgb ? NULL : malloc(sizeof *tab);
    if (!out->rgb && (!row || !tab)) {
        free(row);
        free(tab);
        glint_image_free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot read '%s': out of memory", name);
    }
    if (tab)
        glint_srgb_table_init(tab);
    for (size_t y = 0; y < height; y++) {
        /* the file's rows go from the bottom */
        const uint8_t *src = px + (height - 1 - y) * width * (size_t)channels * 4;
        float *dst = out->rgb ? out->rgb + 3 * width * y : row;
        for (size_t x = 0; x < width; x++)
            for (int c = 0; c < 3; c++) {
                const uint8_t *b = src + 4 * (x * (size_t)channels + (channels == 3 ? (size_t)c : 0));
                uint32_t u = little ? (uint32_t)b[0] | (uint32_t)b[1] << 8 |
                                          (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24
                                    : (uint32_t)b[3] | (uint32_t)b[2] << 8 |
                                          (uint32_t)b[1] << 16 | (uint32_t)b[0] << 24;
                memcpy(&dst[3 * x + (size_t)c], &u, 4);
            }
        if (tab)
            glint_srgb_table_apply(tab, row, 3 * width, out->rgb8 + 3 * width * y);
    }
    free(row);
    free(tab);
    out->width = (int)w;
    out->height = (int)h;
    out->format = GLINT_IMAGE_FORMAT_PFM;
    return GLINT_OK;
}

/* ---- the entry points ---- */

glint_result glint_image_decode(const char *name, const uint8_t *data, size_t size,
                                glint_image_pixels pixels, glint_image *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (pixels != GLINT_PIXELS_SRGB8 && pixels != GLINT_PIXELS_LINEAR)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': unknown pixel type %d",
                           name, (int)pixels);
    static const uint8_t png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': the file is empty", name);
    if (size >= 8 && memcmp(data, png_signature, 8) == 0)
        return decode_png(name, data, size, pixels, out, err);
    if (size >= 2 && data[0] == 'P' && (data[1] == 'F' || data[1] == 'f'))
        return decode_pfm(name, data, size, pixels, out, err);
    return glint__fail(err, GLINT_ERR_INVALID,
                       "cannot read '%s': neither a PNG nor a PFM file (it does not begin with "
                       "either's signature)",
                       name);
}

glint_result glint_image_read(const char *path, glint_image_pixels pixels, glint_image *out,
                              glint_error *err)
{
    memset(out, 0, sizeof *out);
    int fd = open(path, O_RDONLY);
    if (fd < 0)
        return glint__fail(err, GLINT_ERR_IO, "cannot read '%s': %s", path, strerror(errno));
    struct stat st;
    glint_result r = GLINT_OK;
    if (fstat(fd, &st) != 0)
        r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s': %s", path, strerror(errno));
    else if (S_ISDIR(st.st_mode))
        r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s': it is a directory", path);
    else if (!S_ISREG(st.st_mode))
        r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s': not a regular file", path);
    else if ((uint64_t)st.st_size > GLINT_IMAGE_MAX_FILE || (uint64_t)st.st_size > SIZE_MAX)
        r = glint__fail(err, GLINT_ERR_INVALID,
                        "cannot read '%s': %lld bytes, more than any image glint reads needs "
                        "(at most %llu)",
                        path, (long long)st.st_size, (unsigned long long)GLINT_IMAGE_MAX_FILE);
    if (r != GLINT_OK) {
        close(fd);
        return r;
    }
    size_t size = (size_t)st.st_size, got = 0;
    uint8_t *data = malloc(size ? size : 1);
    if (!data) {
        close(fd);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot read '%s': out of memory", path);
    }
    while (got < size) {
        ssize_t n = read(fd, data + got, size - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s': %s", path, strerror(errno));
            break;
        }
        if (n == 0) {
            r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s': it shrank while being read",
                            path);
            break;
        }
        got += (size_t)n;
    }
    close(fd);
    if (r == GLINT_OK)
        r = glint_image_decode(path, data, size, pixels, out, err);
    free(data);
    return r;
}

glint_result glint_image_read_png(const char *path, int *width, int *height, uint8_t **rgb8,
                                  glint_error *err)
{
    glint_image img;
    *rgb8 = NULL;
    glint_result r = glint_image_read(path, GLINT_PIXELS_SRGB8, &img, err);
    if (r != GLINT_OK)
        return r;
    if (img.format != GLINT_IMAGE_FORMAT_PNG) {
        glint_image_free(&img);
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': a PFM, not a PNG", path);
    }
    *width = img.width;
    *height = img.height;
    *rgb8 = img.rgb8;
    return GLINT_OK;
}

/* ---- two files at once ---- */

typedef struct read_two {
    const char *const *path;
    glint_image_pixels pixels;
    glint_image *out;
    glint_result r[2];
    glint_error err[2];
} read_two;

static void read_one(size_t k, void *ctx)
{
    read_two *j = ctx;
    j->r[k] = glint_image_read(j->path[k], j->pixels, &j->out[k], &j->err[k]);
}

glint_result glint_image_read_two(const char *const path[2], glint_image_pixels pixels,
                                  glint_image out[2], glint_error *err)
{
    read_two j = {.path = path, .pixels = pixels, .out = out};
    glint__parallel_for(2, 2, read_one, &j, NULL, NULL);
    for (size_t k = 0; k < 2; k++)
        if (j.r[k] != GLINT_OK) {
            if (err)
                *err = j.err[k];
            glint_image_free(&out[0]);
            glint_image_free(&out[1]);
            return j.r[k];
        }
    return GLINT_OK;
}
