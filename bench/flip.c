/* LDR-FLIP on a synthetic 1920x1080 pair: the median of several runs of
 * glint_flip_ldr, at the default pixels per degree.
 *   bench_flip [THREADS [RUNS]]   (THREADS 0: one per core; default 2, 7) */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "flip.h"
#include "timing.h"

int main(int argc, char **argv)
{
    const int w = 1920, h = 1080;
    unsigned threads = argc > 1 ? (unsigned)strtoul(argv[1], NULL, 10) : 2;
    int runs = argc > 2 ? atoi(argv[2]) : 7;
    if (runs < 1 || runs > 1000)
        runs = 7;
    size_t n = 3 * (size_t)w * (size_t)h;
    uint8_t *a = malloc(n), *b = malloc(n);
    double *t = malloc((size_t)runs * sizeof(double));
    if (!a || !b || !t)
        return 1;
    uint32_t s = 2463534242u;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = 3 * ((size_t)y * (size_t)w + (size_t)x);
            a[i] = (uint8_t)(x / 4 + y / 8);
            a[i + 1] = (uint8_t)(((x / 32 + y / 32) & 1) ? 180 : 60);
            a[i + 2] = (uint8_t)(x ^ y);
            s ^= s << 13, s ^= s >> 17, s ^= s << 5;
            b[i] = (uint8_t)(a[i] + (s & 7));
            b[i + 1] = (uint8_t)(a[i + 1] + ((s >> 3) & 3));
            b[i + 2] = a[i + 2];
        }
    double mean = 0;
    for (int r = 0; r < runs; r++) {
        float *map = NULL;
        glint_error err;
        double t0 = now();
        if (glint_flip_ldr(a, b, w, h, GLINT_FLIP_DEFAULT_PPD, threads, &map, &err) != GLINT_OK) {
            fprintf(stderr, "bench_flip: %s\n", err.message);
            return 1;
        }
        t[r] = now() - t0;
        glint_flip_stats st;
        if (glint_flip_stats_of(map, (size_t)w * (size_t)h, &st, NULL) == GLINT_OK)
            mean = st.mean;
        free(map);
    }
    printf("flip %dx%d, %u threads: median %.1f ms of %d runs (mean error %.6f)\n", w, h, threads,
           1e3 * median(t, (size_t)runs), runs, mean);
    free(a), free(b), free(t);
    return 0;
}
