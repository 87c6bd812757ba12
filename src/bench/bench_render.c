/* The renderer benchmark: frame times of glint_render's pipeline and of
 * Mesa's llvmpipe on the same scenes, and how far their images are apart. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../common/error.h"
#include "bench.h"
#include "image.h"
#include "timing.h"
#if GLINT_HAVE_GL_PEER
#include "gl_peer.h"
#endif

const char *const glint_bench_render_scenes[GLINT_BENCH_RENDER_SCENES] = {"teapot", "sphere-1m",
                                                                           "chart"};

glint_result glint_bench_scene(const char *name, glint_mesh *mesh, glint_error *err)
{
    if (strcmp(name, "sphere-1m") == 0) /* 2 x 1000 x (501 - 1) triangles */
        return glint_scene_uv_sphere(1000, 501, mesh, err);
    return glint_scene_build(name, mesh, err);
}

/* Median frame time of a kept renderer drawing desc again and again. */
static glint_result glint_frames(const glint_render_desc *d, int frames, double *ms,
                                 double *first_ms, glint_frame *out, glint_error *err)
{
    glint_renderer *r = glint_renderer_create();
    if (!r) {
        snprintf(err->message, sizeof err->message, "out of memory");
        return GLINT_ERR_INVALID;
    }
    double t[64];
    glint_result res = GLINT_OK;
    /* one frame first, to size the arrays and touch their pages, as the
     * peer's first frame does before it is timed; its time is reported
     * apart (what one glint render pays) */
    for (int f = -1; f < frames && res == GLINT_OK; f++) {
        double t0 = now();
        res = glint_renderer_draw(r, d, out, err);
        double frame_ms = 1e3 * (now() - t0);
        if (f >= 0)
            t[f] = frame_ms;
        else
            *first_ms = frame_ms;
    }
    glint_renderer_destroy(r);
    if (res != GLINT_OK)
        return res;
    *ms = median(t, (size_t)frames);
    return GLINT_OK;
}

glint_result glint_bench_render_run(const glint_bench_desc *desc,
                                    glint_bench_render rows[GLINT_BENCH_RENDER_SCENES],
                                    glint_error *err)
{
    int frames = desc->quick ? 3 : 7;
    int w = desc->render_width ? desc->render_width : 1920;
    int h = desc->render_height ? desc->render_height : 1080;
    for (int s = 0; s < GLINT_BENCH_RENDER_SCENES; s++) {
        glint_bench_render *row = &rows[s];
        memset(row, 0, sizeof *row);
        row->scene = glint_bench_render_scenes[s];
        row->width = w;
        row->height = h;
        row->llvmpipe_ms = row->speedup = row->psnr_db = NAN;
        glint_mesh mesh;
        glint_result r = glint_bench_scene(row->scene, &mesh, err);
        if (r != GLINT_OK)
            return r;
        row->triangles = mesh.triangle_count;
        /* the peer's frame has no specular term either: neither writes one */
        glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                               .model = glint_model_find("schlick-mod"), .n = 50,
                               .skip_specular = 1};
        glint_frame ours = {0};
        r = glint_frames(&d, frames, &row->glint_ms, &row->glint_first_ms, &ours, err);
#if GLINT_HAVE_GL_PEER
        glint_frame theirs = {0};
        if (r == GLINT_OK)
            r = glint_gl_render_timed(&d, frames, &row->llvmpipe_ms, &theirs, err);
        uint8_t *both = NULL;
        if (r == GLINT_OK && !(both = malloc((size_t)w * (size_t)h)))
            r = glint__fail(err, GLINT_ERR_INVALID, "out of memory");
        if (r == GLINT_OK) { /* over the pixels both cover fully */
            for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
                both[i] = ours.coverage[i] == 255 && theirs.coverage[i] == 255;
            glint_image_diff diff;
            r = glint_image_compare_linear(ours.rgb, theirs.rgb, theirs.specular,
                                           theirs.specular, both, w, h, &diff, err);
            row->psnr_db = diff.psnr_db;
        }
        free(both);
        if (r == GLINT_OK) {
            row->have_llvmpipe = 1;
            row->speedup = row->llvmpipe_ms / row->glint_ms;
        }
        glint_frame_free(&theirs);
#endif
        glint_frame_free(&ours);
        glint_mesh_free(&mesh);
        if (r != GLINT_OK)
            return r;
        if (desc->progress)
            desc->progress((size_t)s + 1, GLINT_BENCH_RENDER_SCENES, desc->progress_ctx);
    }
    return GLINT_OK;
}

int glint_bench_have_llvmpipe(void)
{
    return GLINT_HAVE_GL_PEER;
}
