/* glint_render_image (glint/render.h): the renderer resolving to glint
 * render's sRGB bytes, behind one call. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "glint/render.h"
#include "image.h"
#include "render.h"

glint_result glint_render_image(const glint_render_image_desc *desc, uint8_t *rgb,
                                glint_error *err)
{
    if (!desc || !desc->scene || !rgb)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_render_image: a NULL pointer");
    if (desc->samples > 8)
        return glint__fail(err, GLINT_ERR_DOMAIN, "%u samples a side: a whole number from 1 to 8",
                           desc->samples);
    if (desc->width > GLINT_RENDER_MAX_SIZE || desc->height > GLINT_RENDER_MAX_SIZE)
        return glint__fail(err, GLINT_ERR_DOMAIN, "size %ux%u: at most %d a side", desc->width,
                           desc->height, GLINT_RENDER_MAX_SIZE);
    glint_mesh mesh = {0};
    glint_result r = glint_scene_exists(desc->scene) ? glint_scene_build(desc->scene, &mesh, err)
                                                     : glint_mesh_load(desc->scene, &mesh, err);
    if (r != GLINT_OK)
        return r;
    glint_render_desc d = {.mesh = &mesh,
                           .width = (int)desc->width,
                           .height = (int)desc->height,
                           .model = desc->model ? desc->model : glint_model_find("schlick-mod"),
                           .n = desc->n,
                           .ssaa = (int)desc->samples,
                           .threads = desc->threads,
                           .skip_specular = 1,
                           .skip_coverage = 1,
                           .srgb = rgb}; /* the tiles resolve straight to the bytes */
    glint_frame frame;
    r = glint_render(&d, &frame, err);
    if (r == GLINT_OK) {
        if (frame.nonfinite_index != SIZE_MAX) /* as glint render refuses it */
            r = glint__fail(err, GLINT_ERR_NOT_FINITE,
                            "pixel (%zu, %zu) is %g: the colours and intensities overflow a "
                            "float; make them smaller",
                            frame.nonfinite_index / 3 % (size_t)frame.width,
                            frame.nonfinite_index / 3 / (size_t)frame.width,
                            (double)frame.nonfinite_value);
        glint_frame_free(&frame);
    }
    glint_mesh_free(&mesh);
    return r;
}
