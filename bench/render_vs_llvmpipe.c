/* The renderer against Mesa's llvmpipe on the same scenes at the same size:
 * frame time of each (glint: glint_render with every core; llvmpipe: one
 * frame with the mesh and shaders resident, LP_NUM_THREADS unset, so every
 * core), no file output in either, and how far their images are apart.
 *   bench_render_vs_llvmpipe [WxH [FRAMES]]      (default 1920x1080 5) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "timing.h"

#include "image.h"
#include "peer.h"
#include "render.h"

/* A UV sphere of radius 1 with segments x rings quads (two triangles each). */
static int fine_sphere(glint_mesh *m, int segments, int rings)
{
    memset(m, 0, sizeof *m);
    m->vertex_count = (size_t)(segments + 1) * (size_t)(rings + 1);
    m->triangle_count = 2 * (size_t)segments * (size_t)rings;
    m->positions = malloc(m->vertex_count * sizeof *m->positions);
    m->normals = malloc(m->vertex_count * sizeof *m->normals);
    m->indices = malloc(3 * m->triangle_count * sizeof *m->indices);
    if (!m->positions || !m->normals || !m->indices)
        return -1;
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
    return 0;
}

int main(int argc, char **argv)
{
    int w = 1920, h = 1080, frames = argc > 2 ? atoi(argv[2]) : 5;
    if (argc > 1 && sscanf(argv[1], "%dx%d", &w, &h) != 2) {
        fprintf(stderr, "bench_render_vs_llvmpipe: '%s' is not WxH\n", argv[1]);
        return 2;
    }
    frames = frames < 1 ? 1 : frames > 64 ? 64 : frames;
    const char *scenes[3] = {"teapot", "sphere-1m", "chart"};
    printf("%dx%d, schlick-mod n = 50, default camera and light; median of %d frames\n", w, h,
           frames);
    printf("%-10s %10s %8s %12s %8s %9s\n", "scene", "triangles", "glint", "llvmpipe", "speedup",
           "psnr_db");
    for (int s = 0; s < 3; s++) {
        glint_mesh mesh;
        glint_error err;
        if (s == 1 ? fine_sphere(&mesh, 1000, 500) != 0
                   : glint_scene_build(scenes[s], &mesh, &err) != GLINT_OK) {
            fprintf(stderr, "bench_render_vs_llvmpipe: cannot build %s\n", scenes[s]);
            return 1;
        }
        glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                               .model = GLINT_MODEL_SCHLICK_MOD, .n = 50};
        double t[64];
        glint_frame ours = {0}, theirs = {0};
        for (int f = 0; f < frames; f++) {
            glint_frame_free(&ours);
            double t0 = now();
            if (glint_render(&d, &ours, &err) != GLINT_OK) {
                fprintf(stderr, "bench_render_vs_llvmpipe: %s\n", err.message);
                return 1;
            }
            t[f] = 1e3 * (now() - t0);
        }
        qsort(t, (size_t)frames, sizeof t[0], cmp);
        double glint_ms = t[frames / 2], gl_ms = 0;
        if (glint_gl_render_timed(&d, frames, &gl_ms, &theirs, &err) != GLINT_OK) {
            fprintf(stderr, "bench_render_vs_llvmpipe: %s\n", err.message);
            return 1;
        }
        size_t px = (size_t)w * (size_t)h;
        uint8_t *a = malloc(3 * px), *b = malloc(3 * px), *obj = malloc(px);
        float *zero = calloc(px, sizeof *zero);
        if (!a || !b || !obj || !zero)
            return 1;
        glint_image_encode_srgb(ours.rgb, w, h, a);
        glint_image_encode_srgb(theirs.rgb, w, h, b);
        for (size_t i = 0; i < px; i++)
            obj[i] = ours.coverage[i] == 255 && theirs.coverage[i] == 255;
        glint_image_diff diff;
        glint_image_compare(a, b, zero, zero, obj, w, h, &diff);
        printf("%-10s %10zu %6.1f ms %9.1f ms %7.2fx %9.2f\n", scenes[s], mesh.triangle_count,
               glint_ms, gl_ms, gl_ms / glint_ms, diff.psnr_db);
        free(a);
        free(b);
        free(obj);
        free(zero);
        glint_frame_free(&ours);
        glint_frame_free(&theirs);
        glint_mesh_free(&mesh);
    }
    return 0;
}
