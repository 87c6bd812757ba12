/* The renderer benchmark: frame times of glint_render's pipeline and of
 * Mesa's llvmpipe on the same scenes, and how far their images are apart. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "image.h"
#if GLINT_HAVE_GL_PEER
#include "gl_peer.h"
#endif

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* A UV sphere of radius 1, segments x rings quads of two triangles. */
static glint_result fine_sphere(glint_mesh *m, int segments, int rings, glint_error *err)
{
    memset(m, 0, sizeof *m);
    m->vertex_count = (size_t)(segments + 1) * (size_t)(rings + 1);
    m->triangle_count = 2 * (size_t)segments * (size_t)rings;
    m->positions = malloc(m->vertex_count * sizeof *m->positions);
    m->normals = malloc(m->vertex_count * sizeof *m->normals);
    m->indices = malloc(3 * m->triangle_count * sizeof *m->indices);
    if (!m->positions || !m->normals || !m->indices) {
        glint_mesh_free(m);
        snprintf(err->message, sizeof err->message, "out of memory for a sphere of %zu triangles",
                 2 * (size_t)segments * (size_t)rings);
        return GLINT_ERR_INVALID;
    }
    const double pi = 3.14159265358979323846;
    size_t v = 0, t = 0;
    for (int j = 0; j <= rings; j++)
        for (int i = 0; i <= segments; i++) {
            double th = pi * j / rings, ph = 2 * pi * i / segments;
            glint_vec3 p = {sin(th) * cos(ph), cos(th), -sin(th) * sin(ph)};
            m->positions[v] = p;
            m->normals[v++] = p;
        }
    for (int j = 0; j < rings; j++)
        for (int i = 0; i < segments; i++) {
            uint32_t a = (uint32_t)(j * (segments + 1) + i), b = a + 1,
                     c = a + (uint32_t)segments + 1, d = c + 1;
            uint32_t tri[6] = {a, c, b, b, c, d};
            memcpy(&m->indices[3 * t], tri, sizeof tri);
            t += 2;
        }
    m->group_count = 1;
    return GLINT_OK;
}

const char *const glint_bench_render_scenes[GLINT_BENCH_RENDER_SCENES] = {"teapot", "sphere-1m",
                                                                           "chart"};

glint_result glint_bench_scene(const char *name, glint_mesh *mesh, glint_error *err)
{
    if (strcmp(name, "sphere-1m") == 0)
        return fine_sphere(mesh, 1000, 500, err);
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
        double t0 = now_ms();
        res = glint_renderer_draw(r, d, out, err);
        if (f >= 0)
            t[f] = now_ms() - t0;
        else
            *first_ms = now_ms() - t0;
    }
    glint_renderer_destroy(r);
    if (res != GLINT_OK)
        return res;
    qsort(t, (size_t)frames, sizeof t[0], cmp);
    *ms = t[frames / 2];
    return GLINT_OK;
}

#if GLINT_HAVE_GL_PEER
/* PSNR between the two frames over the pixels both cover fully. */
static glint_result frames_psnr(const glint_frame *a, const glint_frame *b, double *psnr,
                                glint_error *err)
{
    size_t px = (size_t)a->width * (size_t)a->height;
    uint8_t *ea = malloc(3 * px), *eb = malloc(3 * px), *obj = malloc(px);
    float *zero = calloc(px, sizeof *zero);
    glint_result r = GLINT_OK;
    if (!ea || !eb || !obj || !zero) {
        snprintf(err->message, sizeof err->message, "out of memory");
        r = GLINT_ERR_INVALID;
    } else {
        glint_image_encode_srgb(a->rgb, a->width, a->height, ea);
        glint_image_encode_srgb(b->rgb, b->width, b->height, eb);
        for (size_t i = 0; i < px; i++)
            obj[i] = a->coverage[i] == 255 && b->coverage[i] == 255;
        glint_image_diff diff;
        glint_image_compare(ea, eb, zero, zero, obj, a->width, a->height, &diff);
        *psnr = diff.psnr_db;
    }
    free(ea);
    free(eb);
    free(obj);
    free(zero);
    return r;
}
#endif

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
        glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                               .model = GLINT_MODEL_SCHLICK_MOD, .n = 50};
        glint_frame ours = {0};
        r = glint_frames(&d, frames, &row->glint_ms, &row->glint_first_ms, &ours, err);
#if GLINT_HAVE_GL_PEER
        glint_frame theirs = {0};
        if (r == GLINT_OK)
            r = glint_gl_render_timed(&d, frames, &row->llvmpipe_ms, &theirs, err);
        if (r == GLINT_OK)
            r = frames_psnr(&ours, &theirs, &row->psnr_db, err);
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
