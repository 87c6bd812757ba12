/* PNG through libspng, PFM by hand. The sRGB conversions are in colour.c. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <spng.h>

#include "../common/error.h"
#include "../io/atomic.h"
#include "image.h"

static glint_result check_size(const char *path, int width, int height, glint_error *err)
{
    if (width < 1 || height < 1 || width > 65535 || height > 65535)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot write '%s': size %dx%d", path, width,
                           height);
    return GLINT_OK;
}

glint_result glint_image_write_png(const char *path, int width, int height, const uint8_t *rgb8,
                                   glint_error *err)
{
    glint_result r = check_size(path, width, height, err);
    if (r != GLINT_OK)
        return r;
    glint_atomic_file out;
    if ((r = glint_atomic_open(&out, path, err)) != GLINT_OK)
        return r;
    spng_ctx *ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    int status = ctx ? 0 : SPNG_EMEM;
    struct spng_ihdr ihdr = {.width = (uint32_t)width, .height = (uint32_t)height,
                             .bit_depth = 8, .color_type = SPNG_COLOR_TYPE_TRUECOLOR};
    if (!status)
        status = spng_set_png_file(ctx, out.file);
    if (!status)
        status = spng_set_ihdr(ctx, &ihdr);
    if (!status)
        status = spng_encode_image(ctx, rgb8, 3 * (size_t)width * (size_t)height, SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE);
    spng_ctx_free(ctx);
    if (status) {
        glint_atomic_abort(&out);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                           spng_strerror(status));
    }
    return glint_atomic_commit(&out, err);
}

glint_result glint_image_write_pfm(const char *path, int width, int height,
                                   const float *linear_rgb, glint_error *err)
{
    glint_result r = check_size(path, width, height, err);
    if (r != GLINT_OK)
        return r;
    glint_atomic_file out;
    if ((r = glint_atomic_open(&out, path, err)) != GLINT_OK)
        return r;
    fprintf(out.file, "PF\n%d %d\n-1.0\n", width, height);
    size_t row = 3 * (size_t)width;
    unsigned char *bytes = malloc(row * 4);
    if (!bytes) {
        glint_atomic_abort(&out);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': out of memory", path);
    }
    for (int y = height - 1; y >= 0; y--) {
        const float *src = linear_rgb + (size_t)y * row;
        for (size_t i = 0; i < row; i++) {
            uint32_t u;
            memcpy(&u, &src[i], 4);
            bytes[4 * i] = (unsigned char)(u & 0xff);
            bytes[4 * i + 1] = (unsigned char)((u >> 8) & 0xff);
            bytes[4 * i + 2] = (unsigned char)((u >> 16) & 0xff);
            bytes[4 * i + 3] = (unsigned char)(u >> 24);
        }
        if (fwrite(bytes, 4, row, out.file) != row && !out.error)
            out.error = errno ? errno : EIO;
    }
    free(bytes);
    return glint_atomic_commit(&out, err);
}

glint_result glint_image_read_png(const char *path, int *width, int *height, uint8_t **rgb8,
                                  glint_error *err)
{
    *rgb8 = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return glint__fail(err, GLINT_ERR_IO, "cannot read '%s': %s", path, strerror(errno));
    spng_ctx *ctx = spng_ctx_new(0);
    int status = ctx ? 0 : SPNG_EMEM;
    struct spng_ihdr ihdr;
    size_t size = 0;
    if (!status)
        status = spng_set_png_file(ctx, f);
    if (!status)
        status = spng_get_ihdr(ctx, &ihdr);
    if (!status)
        status = spng_decoded_image_size(ctx, SPNG_FMT_RGB8, &size);
    uint8_t *buf = status ? NULL : malloc(size);
    if (!status && !buf)
        status = SPNG_EMEM;
    if (!status)
        status = spng_decode_image(ctx, buf, size, SPNG_FMT_RGB8, 0);
    spng_ctx_free(ctx);
    fclose(f);
    if (status) {
        free(buf);
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': %s", path,
                           spng_strerror(status));
    }
    *width = (int)ihdr.width;
    *height = (int)ihdr.height;
    *rgb8 = buf;
    return GLINT_OK;
}
