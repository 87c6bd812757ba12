/* Frame time of the renderer alone (no file output, a kept renderer): a
 * scene (built in, or sphere-1m) at a size, with one thread and with one
 * per core, median of repeated frames after an untimed one.
 *   bench_render_frame [SCENE [WxH [RUNS]]]     (default teapot 1920x1080 7) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "timing.h"

#include "bench.h"
#include "render.h"

int main(int argc, char **argv)
{
    const char *scene = argc > 1 ? argv[1] : "teapot";
    int w = 1920, h = 1080, runs = argc > 3 ? atoi(argv[3]) : 7;
    if (argc > 2 && sscanf(argv[2], "%dx%d", &w, &h) != 2) {
        fprintf(stderr, "bench_render_frame: size '%s' is not WxH\n", argv[2]);
        return 2;
    }
    runs = runs < 1 ? 1 : runs > 99 ? 99 : runs;
    glint_mesh mesh;
    glint_error err;
    if (glint_bench_scene(scene, &mesh, &err) != GLINT_OK) {
        fprintf(stderr, "bench_render_frame: %s\n", err.message);
        return 2;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned threads[2] = {1, cores > 0 ? (unsigned)cores : 1};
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
