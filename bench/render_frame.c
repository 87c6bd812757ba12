/* Frame time of the renderer alone (no file output, a kept renderer): a
 * scene (built in, or sphere-1m) at a size, with one thread and with one
 * per core, median of repeated frames after an untimed one.
 *   bench_render_frame [SCENE [WxH [RUNS]]]     (default teapot 1920x1080 7)
 * With --stages, where the time goes: every scene of glint bench's render
 * table, drawn as it draws them (no specular array), each stage's median
 * over the frames (ms of thread time, summed over the threads), with one
 * thread and with one per core.
 *   bench_render_frame --stages [WxH [RUNS]]    (default 1920x1080 7) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "timing.h"

#include "bench.h"
#include "render.h"

static int parse_size(const char *arg, int *w, int *h)
{
    if (sscanf(arg, "%dx%d", w, h) != 2 || *w < 1 || *h < 1) {
        fprintf(stderr, "bench_render_frame: size '%s' is not WxH\n", arg);
        return -1;
    }
    return 0;
}

static unsigned every_core(void)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return cores > 0 ? (unsigned)cores : 1;
}

/* The per-stage table: one row per scene and thread count. */
static int stages_table(int w, int h, int runs)
{
    unsigned threads[2] = {1, every_core()};
    printf("stages, %dx%d, schlick-mod n = 50, median of %d frames after an untimed one;\n"
           "ms of thread time summed over the threads (wall: the frame)\n",
           w, h, runs);
    printf("%-10s %3s %7s", "scene", "thr", "wall");
    for (int k = 0; k < GLINT_STAGE_COUNT; k++)
        printf(" %8.8s", glint_render_stage_name((glint_render_stage)k));
    printf(" %9s\n", "samples");
    for (int sc = 0; sc < GLINT_BENCH_RENDER_SCENES; sc++) {
        const char *scene = glint_bench_render_scenes[sc];
        glint_mesh mesh;
        glint_error err;
        if (glint_bench_scene(scene, &mesh, &err) != GLINT_OK) {
            fprintf(stderr, "bench_render_frame: %s\n", err.message);
            return 1;
        }
        for (int t = 0; t < 2; t++) {
            static double per[GLINT_STAGE_COUNT + 1][99];
            glint_render_stages st;
            glint_renderer *rd = glint_renderer_create();
            glint_frame f = {0};
            if (!rd)
                return 1;
            for (int r = -1; r < runs; r++) {
                glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                                       .model = glint_model_find("schlick-mod"), .n = 50,
                                       .threads = threads[t], .skip_specular = 1,
                                       .stages = &st};
                if (glint_renderer_draw(rd, &d, &f, &err) != GLINT_OK) {
                    fprintf(stderr, "bench_render_frame: %s\n", err.message);
                    return 1;
                }
                if (r < 0)
                    continue;
                for (int k = 0; k < GLINT_STAGE_COUNT; k++)
                    per[k][r] = st.ms[k];
                per[GLINT_STAGE_COUNT][r] = st.wall_ms;
            }
            glint_renderer_destroy(rd);
            glint_frame_free(&f);
            printf("%-10s %3u %7.1f", scene, st.threads,
                   median(per[GLINT_STAGE_COUNT], (size_t)runs));
            for (int k = 0; k < GLINT_STAGE_COUNT; k++)
                printf(" %8.1f", median(per[k], (size_t)runs));
            printf(" %9zu\n", st.covered_samples);
        }
        glint_mesh_free(&mesh);
    }
    return 0;
}

int main(int argc, char **argv)
{
    int stages = argc > 1 && strcmp(argv[1], "--stages") == 0;
    const char *scene = argc > 1 ? argv[1] : "teapot";
    int w = 1920, h = 1080, runs = argc > 3 ? atoi(argv[3]) : 7;
    if (argc > 2 && parse_size(argv[2], &w, &h))
        return 2;
    runs = runs < 1 ? 1 : runs > 99 ? 99 : runs;
    if (stages)
        return stages_table(w, h, runs);
    glint_mesh mesh;
    glint_error err;
    if (glint_bench_scene(scene, &mesh, &err) != GLINT_OK) {
        fprintf(stderr, "bench_render_frame: %s\n", err.message);
        return 2;
    }
    unsigned threads[2] = {1, every_core()};
    double typical[2];
    printf("%s, %dx%d, %zu triangles, schlick-mod n = 50, median of %d frames\n", scene, w, h,
           mesh.triangle_count, runs);
    for (int t = 0; t < 2; t++) {
        double times[99];
        glint_renderer *rd = glint_renderer_create();
        glint_frame f = {0};
        if (!rd)
            return 1;
        for (int r = -1; r < runs; r++) {
            glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                                   .model = glint_model_find("schlick-mod"), .n = 50,
                                   .threads = threads[t]};
            double t0 = now();
            if (glint_renderer_draw(rd, &d, &f, &err) != GLINT_OK) {
                fprintf(stderr, "bench_render_frame: %s\n", err.message);
                return 1;
            }
            if (r >= 0)
                times[r] = now() - t0;
        }
        glint_renderer_destroy(rd);
        glint_frame_free(&f);
        typical[t] = median(times, (size_t)runs);
        printf("  %u thread%s  %7.1f ms\n", threads[t], threads[t] > 1 ? "s" : " ", 1e3 * typical[t]);
    }
    printf("  %.2fx with every core\n", typical[0] / typical[1]);
    glint_mesh_free(&mesh);
    return 0;
}
