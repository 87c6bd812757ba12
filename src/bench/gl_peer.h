/* glint's OpenGL peer: the scene of a glint_render_desc drawn by Mesa's
 * llvmpipe (OpenGL 4.5 core through OSMesa, no display, no GPU) with the
 * shaders glint_shader_emit writes, read back as linear floats, so that
 * the two renderers can be compared pixel by pixel.
 *
 *     glint_mesh mesh;
 *     glint_error err;
 *     if (glint_scene_build("teapot", &mesh, &err) != GLINT_OK)
 *         return 1;
 *     glint_render_desc desc = {.mesh = &mesh, .model = glint_model_find("schlick"), .n = 50};
 *     glint_frame frame;
 *     if (glint_gl_render(&desc, &frame, &err) == GLINT_OK) {
 *         ... frame.rgb, frame.coverage ...
 *         glint_frame_free(&frame);
 *     }
 *     glint_mesh_free(&mesh);
 *
 * llvmpipe's threads: LP_NUM_THREADS=K in the environment (default: one
 * per core). The frame is the caller's (glint_frame_free); ssaa, threads
 * and progress of the desc are ignored. */
#ifndef GLINT_GL_PEER_H
#define GLINT_GL_PEER_H

#include "render.h"

/* Same mesh, camera, lights, material, model, geometry and size as
 * glint_render(desc): one draw per mesh group with its own exponent,
 * background GLINT_RENDER_BACKGROUND, depth test, back faces culled for a
 * closed mesh (glint_mesh.closed: glint_render skips them too) and none
 * otherwise. out->rgb is linear RGB from the top row, coverage 255 where a
 * triangle was drawn,
 * specular all 0. GLINT_ERR_UNSUPPORTED when no OpenGL 4.5 core context,
 * shader or framebuffer could be made (the message says which). */
glint_result glint_gl_render(const glint_render_desc *desc, glint_frame *out, glint_error *err);

/* The same, drawing the frame `frames` times (after one untimed frame)
 * with the mesh and program resident and *frame_ms the median time of one
 * (clear, draws, glFinish), excluding setup and read-back. */
glint_result glint_gl_render_timed(const glint_render_desc *desc, int frames, double *frame_ms,
                                   glint_frame *out, glint_error *err);

#endif
