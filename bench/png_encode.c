/* Where glint render's time goes after the render, beside the render, in
 * one process: a scene's frame (a kept renderer, every core), its sRGB
 * bytes (one thread, and every core), its PNG in memory by libspng with
 * its defaults (what glint wrote before: zlib level 6, the filter chosen
 * per row from all five) and by glint_image_encode_png, and the file write
 * (glint_image_write_png into the temporary folder, which encodes again),
 * and the writer's Paeth filter over every row on one thread (SSE2 on x86)
 * beside the portable one.
 * Medians of repeated runs after an untimed one.
 *   bench_png_encode [SCENE [WxH [RUNS]]]     (default teapot 1920x1080 7) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <spng.h>

#include "timing.h"

#include "bench.h"
#include "image.h"
#include "render.h"

/* libspng's encoder with its defaults, into its own buffer. */
static int spng_default(int w, int h, const uint8_t *rgb8, size_t *size)
{
    spng_ctx *ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    if (!ctx)
        return SPNG_EMEM;
    struct spng_ihdr ihdr = {.width = (uint32_t)w, .height = (uint32_t)h, .bit_depth = 8,
                             .color_type = SPNG_COLOR_TYPE_TRUECOLOR};
    int status = spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    if (!status)
        status = spng_set_ihdr(ctx, &ihdr);
    if (!status)
        status = spng_encode_image(ctx, rgb8, 3 * (size_t)w * (size_t)h, SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE);
    void *png = status ? NULL : spng_get_png_buffer(ctx, size, &status);
    free(png);
    spng_ctx_free(ctx);
    return status;
}

enum { STEP_FRAME, STEP_SRGB1, STEP_SRGB, STEP_SPNG, STEP_PNG, STEP_WRITE, STEP_PAETH,
       STEP_PAETH_PORTABLE, STEPS };

/* Every row of the frame through one of the PNG writer's Paeth filters. */
static void filter_rows(int w, int h, const uint8_t *rgb8, uint8_t *out, int portable)
{
    size_t row = 3 * (size_t)w;
    for (size_t y = 0; y < (size_t)h; y++) {
        const uint8_t *src = rgb8 + y * row, *above = y ? src - row : NULL;
        if (portable)
            glint__png_filter_row_portable(src, above, row, out + y * (row + 1));
        else
            glint__png_filter_row(src, above, row, out + y * (row + 1));
    }
}

int main(int argc, char **argv)
{
    const char *scene = argc > 1 ? argv[1] : "teapot";
    int w = 1920, h = 1080, runs = argc > 3 ? atoi(argv[3]) : 7;
    if (argc > 2 && sscanf(argv[2], "%dx%d", &w, &h) != 2) {
        fprintf(stderr, "bench_png_encode: size '%s' is not WxH\n", argv[2]);
        return 2;
    }
    runs = runs < 1 ? 1 : runs > 99 ? 99 : runs;
    glint_mesh mesh;
    glint_error err;
    if (glint_bench_scene(scene, &mesh, &err) != GLINT_OK) {
        fprintf(stderr, "bench_png_encode: %s\n", err.message);
        return 2;
    }
    glint_renderer *rd = glint_renderer_create();
    glint_frame f = {0};
    uint8_t *rgb8 = malloc(3 * (size_t)w * (size_t)h);
    uint8_t *filtered = malloc((3 * (size_t)w + 1) * (size_t)h);
    char path[256];
    snprintf(path, sizeof path, "%s/bench_png_encode_%ld.png",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    if (!rd || !rgb8 || !filtered) {
        fprintf(stderr, "bench_png_encode: out of memory\n");
        return 1;
    }
    glint_render_desc d = {.mesh = &mesh, .width = w, .height = h,
                           .model = glint_model_find("schlick-mod"), .n = 50};
    double t[STEPS][99];
    size_t spng_size = 0, png_size = 0;
    /* the steps interleaved run by run, so that a busy moment on a shared
     * machine falls on all of them alike */
    for (int r = -1; r < runs; r++) {
        double t0 = now();
        if (glint_renderer_draw(rd, &d, &f, &err) != GLINT_OK) {
            fprintf(stderr, "bench_png_encode: %s\n", err.message);
            return 1;
        }
        double t1 = now();
        glint_image_encode_srgb(f.rgb, w, h, rgb8);
        double t2 = now();
        glint_image_encode_srgb_parallel(f.rgb, w, h, rgb8);
        double t3 = now();
        if (spng_default(w, h, rgb8, &spng_size)) {
            fprintf(stderr, "bench_png_encode: libspng failed\n");
            return 1;
        }
        double t4 = now();
        uint8_t *png;
        if (glint_image_encode_png(w, h, rgb8, &png, &png_size, &err) != GLINT_OK) {
            fprintf(stderr, "bench_png_encode: %s\n", err.message);
            return 1;
        }
        free(png);
        double t5 = now();
        if (glint_image_write_png(path, w, h, rgb8, &err) != GLINT_OK) {
            fprintf(stderr, "bench_png_encode: %s\n", err.message);
            return 1;
        }
        double t6 = now();
        filter_rows(w, h, rgb8, filtered, 0);
        double t7 = now();
        filter_rows(w, h, rgb8, filtered, 1);
        double t8 = now();
        if (r < 0)
            continue;
        double at[STEPS + 1] = {t0, t1, t2, t3, t4, t5, t6, t7, t8};
        for (int s = 0; s < STEPS; s++)
            t[s][r] = 1e3 * (at[s + 1] - at[s]);
    }
    remove(path);
    static const char *const name[STEPS] = {
        "render (kept renderer, every core)", "sRGB bytes, one thread", "sRGB bytes, every core",
        "PNG in memory, libspng defaults", "PNG in memory, glint", "PNG file, glint (encode + write)",
        "Paeth rows, one thread (the writer's)", "Paeth rows, one thread (portable)",
    };
    printf("%s, %dx%d, %zu triangles, median of %d runs (ms)\n", scene, w, h,
           mesh.triangle_count, runs);
    double med[STEPS];
    for (int s = 0; s < STEPS; s++) {
        med[s] = median(t[s], (size_t)runs);
        printf("  %-36s %7.1f", name[s], med[s]);
        if (s == STEP_SPNG)
            printf("   %8zu bytes", spng_size);
        if (s == STEP_PNG)
            printf("   %8zu bytes, %.1fx libspng's speed", png_size, med[STEP_SPNG] / med[s]);
        printf("\n");
    }
    printf("  glint's PNG in memory / the render: %.2f\n", med[STEP_PNG] / med[STEP_FRAME]);
    glint_renderer_destroy(rd);
    glint_frame_free(&f);
    free(rgb8);
    free(filtered);
    glint_mesh_free(&mesh);
    return 0;
}
