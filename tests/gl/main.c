/* glint_gl_peer SCENE MODEL N WxH OUT.png: the scene glint render would
 * draw, drawn by llvmpipe with glint's emitted shaders, as an sRGB PNG,
 * for people to set beside glint's own. LP_NUM_THREADS sets llvmpipe's
 * threads. */
#include <stdio.h>
#include <stdlib.h>

#include "image.h"
#include "gl_peer.h"

static int usage(void)
{
    fprintf(stderr, "usage: glint_gl_peer SCENE MODEL N WxH OUT.png\n"
                    "  SCENE: %s, or a mesh file\n",
            glint_scene_names());
    return 2;
}

int main(int argc, char **argv)
{
    if (argc != 6)
        return usage();
    glint_error err = {0};
    glint_model *model = NULL;
    if (glint_model_parse(argv[2], &model, &err) != GLINT_OK) {
        fprintf(stderr, "glint_gl_peer: %s\n", err.message);
        return 2;
    }
    int status = 1;
    char *end = NULL;
    double n = strtod(argv[3], &end);
    if (end == argv[3] || *end || !(n > 0)) {
        fprintf(stderr, "glint_gl_peer: N '%s' is not a positive number\n", argv[3]);
        status = 2;
        goto done;
    }
    int width = 0, height = 0;
    char tail = 0;
    if (sscanf(argv[4], "%dx%d%c", &width, &height, &tail) != 2 || width < 1 || height < 1) {
        fprintf(stderr, "glint_gl_peer: size '%s' is not WxH\n", argv[4]);
        status = 2;
        goto done;
    }
    glint_mesh mesh;
    glint_result r = glint_scene_exists(argv[1]) ? glint_scene_build(argv[1], &mesh, &err)
                                                 : glint_mesh_load(argv[1], &mesh, &err);
    if (r != GLINT_OK) {
        fprintf(stderr, "glint_gl_peer: %s\n", err.message);
        status = 1;
        goto done;
    }
    glint_render_desc desc = {
        .mesh = &mesh, .width = width, .height = height, .model = model, .n = n};
    glint_frame frame;
    r = glint_gl_render(&desc, &frame, &err);
    glint_mesh_free(&mesh);
    if (r != GLINT_OK) {
        fprintf(stderr, "glint_gl_peer: %s\n", err.message);
        status = 1;
        goto done;
    }
    uint8_t *rgb8 = malloc(3 * (size_t)width * (size_t)height);
    if (!rgb8) {
        glint_frame_free(&frame);
        fprintf(stderr, "glint_gl_peer: out of memory\n");
        status = 1;
        goto done;
    }
    glint_image_encode_srgb(frame.rgb, width, height, rgb8);
    r = glint_image_write_png(argv[5], width, height, rgb8, &err);
    free(rgb8);
    glint_frame_free(&frame);
    if (r != GLINT_OK) {
        fprintf(stderr, "glint_gl_peer: %s\n", err.message);
        status = 1;
        goto done;
    }
    status = 0;
done:
    glint_model_free(model);
    return status;
}
