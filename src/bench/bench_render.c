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

int glint_bench_scene_exists(const char *name)
{
    return name && (strcmp(name, "sphere-1m") == 0 || glint_scene_exists(name));
}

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
    if (!r)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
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

/* The frame to 8-bit sRGB, and those bytes to a PNG in memory, as glint
 * render does before its file write, both on every core: the medians of
 * `runs` after an untimed one (which touches the byte buffer's pages). */
static glint_result png_times(const glint_frame *f, int runs, glint_bench_render *row,
                              glint_error *err)
{
    size_t values = 3 * (size_t)f->width * (size_t)f->height;
    uint8_t *rgb8 = malloc(values);
    if (!rgb8)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    double srgb[64], png[64];
    glint_result r = GLINT_OK;
    for (int k = -1; k < runs && r == GLINT_OK; k++) {
        double t0 = now();
        glint_image_encode_srgb_parallel(f->rgb, f->width, f->height, rgb8);
        double t1 = now();
        uint8_t *out;
        size_t size;
        r = glint_image_encode_png(f->width, f->height, rgb8, &out, &size, err);
        double t2 = now();
        if (r != GLINT_OK)
            break;
        free(out);
        if (k >= 0) {
            srgb[k] = 1e3 * (t1 - t0);
            png[k] = 1e3 * (t2 - t1);
        }
        row->png_bytes = size;
    }
    free(rgb8);
    if (r != GLINT_OK)
        return r;
    row->srgb_ms = median(srgb, (size_t)runs);
    row->png_ms = median(png, (size_t)runs);
    return GLINT_OK;
}

glint_result glint__bench_row(const char *scene, const glint_mesh *mesh, int w, int h,
                              int frames, unsigned parts, glint_bench_render *row,
                              glint_error *err)
{
    memset(row, 0, sizeof *row);
    row->scene = scene;
    row->width = w;
    row->height = h;
    row->triangles = mesh->triangle_count;
    row->llvmpipe_ms = row->speedup = row->psnr_db = NAN;
    row->srgb_ms = row->png_ms = NAN;
    /* the peer's frame has no specular term either: neither writes one */
    glint_render_desc d = {.mesh = mesh, .width = w, .height = h,
                           .model = glint_model_find("schlick-mod"), .n = 50,
                           .skip_specular = 1};
    glint_frame ours = {0};
    glint_result r = glint_frames(&d, frames, &row->glint_ms, &row->glint_first_ms, &ours, err);
    if (r == GLINT_OK && (parts & GLINT__BENCH_PNG))
        r = png_times(&ours, frames, row, err);
#if GLINT_HAVE_GL_PEER
    glint_frame theirs = {0};
    if (!(parts & GLINT__BENCH_PEER)) {
        glint_frame_free(&ours);
        return r;
    }
    if (r == GLINT_OK)
        r = glint_gl_render_timed(&d, frames, &row->llvmpipe_ms, &theirs, err);
    uint8_t *both = NULL;
    if (r == GLINT_OK && !(both = malloc((size_t)w * (size_t)h)))
        r = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    if (r == GLINT_OK) { /* over the pixels both cover fully */
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
            both[i] = ours.coverage[i] == 255 && theirs.coverage[i] == 255;
        glint_image_diff diff;
        r = glint_image_compare_linear(ours.rgb, theirs.rgb, theirs.specular, theirs.specular,
                                       both, w, h, &diff, err);
        row->psnr_db = diff.psnr_db;
    }
    free(both);
    if (r == GLINT_OK) {
        row->have_llvmpipe = 1;
        row->speedup = row->llvmpipe_ms / row->glint_ms;
    }
    glint_frame_free(&theirs);
#else
    (void)parts;
#endif
    glint_frame_free(&ours);
    return r;
}

size_t glint__bench_render_sizes(const glint_bench_desc *desc, int size[][2])
{
    if (desc->render_size_count == 0) {
        size[0][0] = 1920, size[0][1] = 1080;
        size[1][0] = 3840, size[1][1] = 2160;
        return 2;
    }
    size_t n = desc->render_size_count < GLINT_BENCH_RENDER_MAX_SIZES
                   ? desc->render_size_count
                   : GLINT_BENCH_RENDER_MAX_SIZES;
    memcpy(size, desc->render_size, n * sizeof size[0]);
    return n;
}

void glint__bench_scale_size(int w, int h, int num, int den, int size[2])
{
    int s[2] = {w * num / den, h * num / den};
    for (int k = 0; k < 2; k++)
        size[k] = s[k] < 1 ? 1 : s[k] > GLINT_RENDER_MAX_SIZE ? GLINT_RENDER_MAX_SIZE : s[k];
}

size_t glint_bench_render_rows(const glint_bench_desc *desc)
{
    int size[GLINT_BENCH_RENDER_MAX_SIZES][2];
    return glint__bench_render_sizes(desc, size) * GLINT_BENCH_RENDER_SCENES;
}

glint_result glint_bench_render_run(const glint_bench_desc *desc, glint_bench_render *rows,
                                    glint_error *err)
{
    int frames = desc->quick ? 3 : 7;
    int size[GLINT_BENCH_RENDER_MAX_SIZES][2];
    size_t sizes = glint__bench_render_sizes(desc, size), total = sizes * GLINT_BENCH_RENDER_SCENES;
    /* scene by scene (each mesh built once), rows in size order */
    for (size_t s = 0; s < GLINT_BENCH_RENDER_SCENES; s++) {
        glint_mesh mesh;
        glint_result r = glint_bench_scene(glint_bench_render_scenes[s], &mesh, err);
        if (r != GLINT_OK)
            return r;
        for (size_t z = 0; z < sizes && r == GLINT_OK; z++) {
            r = glint__bench_row(glint_bench_render_scenes[s], &mesh, size[z][0], size[z][1],
                                 frames, GLINT__BENCH_PNG | GLINT__BENCH_PEER,
                                 &rows[z * GLINT_BENCH_RENDER_SCENES + s], err);
            if (r == GLINT_OK && desc->progress)
                desc->progress(s * sizes + z + 1, total, desc->progress_ctx);
        }
        glint_mesh_free(&mesh);
        if (r != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

/* The scaling tables' spheres: 2 segments (rings - 1) triangles each. */
static const int scaling_sphere[GLINT_BENCH_SCALING_TRIANGLE_ROWS][2] = {
    {128, 64},   /* 16 128 */
    {512, 250},  /* 254 976 */
    {1000, 501}, /* 1 000 000 */
    {2000, 1001} /* 4 000 000 */
};

size_t glint_bench_scaling_rows(const glint_bench_desc *desc)
{
    /* --quick: seconds, which the 1 M and 4 M spheres' frames are not */
    return GLINT_BENCH_SCALING_RESOLUTION_ROWS + GLINT_BENCH_SCALING_TRIANGLE_ROWS -
           (desc->quick ? 2 : 0);
}

glint_result glint_bench_scaling_run(const glint_bench_desc *desc, glint_bench_render *rows,
                                     glint_error *err)
{
    int frames = desc->quick ? 3 : 7;
    int w = 1920, h = 1080;
    if (desc->render_size_count > 0)
        w = desc->render_size[0][0], h = desc->render_size[0][1];
    size_t total = glint_bench_scaling_rows(desc), done = 0;
    /* the teapot at 2/3, 1 and 2 times the size (720p, 1080p, 4K by default) */
    glint_mesh mesh;
    glint_result r = glint_bench_scene("teapot", &mesh, err);
    if (r != GLINT_OK)
        return r;
    static const int num[3] = {2, 1, 2}, den[3] = {3, 1, 1};
    for (int k = 0; k < GLINT_BENCH_SCALING_RESOLUTION_ROWS && r == GLINT_OK; k++) {
        int rs[2];
        glint__bench_scale_size(w, h, num[k], den[k], rs);
        r = glint__bench_row("teapot", &mesh, rs[0], rs[1], frames, GLINT__BENCH_PEER, &rows[done],
                             err);
        if (r == GLINT_OK && desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
    }
    glint_mesh_free(&mesh);
    /* the sphere at four triangle counts, at the size itself */
    for (size_t k = 0; done < total && r == GLINT_OK; k++) {
        if ((r = glint_scene_uv_sphere(scaling_sphere[k][0], scaling_sphere[k][1], &mesh, err)) !=
            GLINT_OK)
            break;
        r = glint__bench_row("uv-sphere", &mesh, w, h, frames, GLINT__BENCH_PEER, &rows[done],
                             err);
        glint_mesh_free(&mesh);
        if (r == GLINT_OK && desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
    }
    return r;
}

int glint_bench_have_llvmpipe(void)
{
    return GLINT_HAVE_GL_PEER;
}
