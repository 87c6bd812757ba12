/* glint/render.h — glint render's picture from the library: a built-in
 * scene or a mesh file, lit with ambient, Lambert diffuse and a model's
 * specular lobe, as 8-bit sRGB: the same pixels as
 *
 *     glint render SCENE -m MODEL -n N --size WxH --ssaa S -o FILE.png
 *
 * (the default camera, light and material). What the Python module's
 * glint.render calls.
 *
 *     glint_render_image_desc d = {.scene = "teapot", .model = glint_model_find("sg"),
 *                                  .n = 50, .width = 640, .height = 480};
 *     uint8_t *rgb = malloc(640 * 480 * 3);
 *     glint_error err;
 *     if (glint_render_image(&d, rgb, &err) != GLINT_OK)
 *         fprintf(stderr, "%s\n", err.message);
 *
 * Not in the installed libglint: the render layer reads meshes with assimp
 * and lives with the tools. A glint build with its tools (GLINT_TOOLS) has
 * it in libglint_render_image.a, which needs libglint_render.a,
 * libglint_image.a, libglint_plot.a and libglint.a after it, and assimp
 * and zlib; the build's python/glint-build.json lists them in that order.
 */
#ifndef GLINT_RENDER_IMAGE_H
#define GLINT_RENDER_IMAGE_H

#include <stdint.h>

#include "glint/export.h"
#include "glint/lobe.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zero is the default everywhere. */
typedef struct glint_render_image_desc {
    const char *scene;        /* sphere, torus, teapot, chart, or a mesh file (OBJ, PLY, STL,
                               * glTF, ...) */
    const glint_model *model; /* NULL: schlick-mod, glint render's default */
    double n;                 /* 0: 50 */
    unsigned width, height;   /* 0: 800 x 600; each at most 16384 */
    unsigned samples;         /* per side of a pixel, 1 to 8; 0: 1 */
    unsigned threads;         /* 0: every core; the pixels are the same for any count */
} glint_render_image_desc;

/* Renders into rgb: width * height * 3 bytes, row by row from the top
 * (each tile's bytes as it resolves: no float frame is made).
 * GLINT_ERR_INVALID for NULL pointers; GLINT_ERR_DOMAIN for a size, n or
 * sample count out of range; GLINT_ERR_IO (naming the file) for a mesh
 * that cannot be read; GLINT_ERR_NOT_FINITE, naming the first pixel, for
 * a colour that overflows a float (as glint render refuses it);
 * GLINT_ERR_NO_MEMORY. On failure rgb's contents are unspecified. */
GLINT_API glint_result glint_render_image(const glint_render_image_desc *desc, uint8_t *rgb,
                                          glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
