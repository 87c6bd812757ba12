/* LDR-FLIP on a synthetic 1920x1080 pair, at the default pixels per
 * degree, as `glint diff` runs it: the pair is written once as two PNG
 * files to a temporary folder, then each run reads both files (on two
 * threads, one a file), computes the map and pools it. Each stage is
 * also timed alone: the two files read one after the other and side by
 * side, the map (glint_flip_ldr), the pooling (glint_flip_stats_of).
 * Medians of RUNS runs; each stage's share of the whole path; and the
 * first whole path, before any other, whose large buffers are pages the
 * process has not touched yet (as in a `glint diff` process; on some
 * virtual machines the page faults cost tens of milliseconds; later runs
 * reuse the pages malloc kept).
 *   bench_flip [THREADS [RUNS]]   (THREADS 0: one per core; default 2, 7) */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flip.h"
#include "image.h"
#include "timing.h"

typedef struct read_job {
    const char *path;
    int w, h;
    uint8_t *rgb;
    glint_result r;
    glint_error err;
} read_job;

static void *read_one(void *p)
{
    read_job *j = p;
    j->r = glint_image_read_png(j->path, &j->w, &j->h, &j->rgb, &j->err);
    return NULL;
}

/* both files, on two threads when `parallel` (one on the calling thread) */
static int read_pair(read_job job[2], int parallel)
{
    pthread_t t;
    int started = parallel && pthread_create(&t, NULL, read_one, &job[1]) == 0;
    read_one(&job[0]);
    if (started)
        pthread_join(t, NULL);
    else
        read_one(&job[1]);
    for (int i = 0; i < 2; i++)
        if (job[i].r != GLINT_OK) {
            fprintf(stderr, "bench_flip: %s\n", job[i].err.message);
            return -1;
        }
    return 0;
}

static void free_pair(read_job job[2])
{
    free(job[0].rgb), free(job[1].rgb);
    job[0].rgb = job[1].rgb = NULL;
}

int main(int argc, char **argv)
{
    const int w = 1920, h = 1080;
    unsigned threads = argc > 1 ? (unsigned)strtoul(argv[1], NULL, 10) : 2;
    int runs = argc > 2 ? atoi(argv[2]) : 7;
    if (runs < 1 || runs > 1000)
        runs = 7;
    size_t px = (size_t)w * (size_t)h, n = 3 * px;
    uint8_t *a = malloc(n), *b = malloc(n);
    double *t = malloc(5 * (size_t)runs * sizeof(double));
    if (!a || !b || !t)
        return 1;
    double *t_serial = t, *t_pair = t + runs, *t_flip = t + 2 * runs, *t_stats = t + 3 * runs,
           *t_total = t + 4 * runs;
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
    char dir[] = "/tmp/bench_flip.XXXXXX", pa[64], pb[64];
    if (!mkdtemp(dir)) {
        perror("bench_flip: mkdtemp");
        return 1;
    }
    snprintf(pa, sizeof pa, "%s/ref.png", dir);
    snprintf(pb, sizeof pb, "%s/test.png", dir);
    glint_error err;
    if (glint_image_write_png(pa, w, h, a, &err) != GLINT_OK ||
        glint_image_write_png(pb, w, h, b, &err) != GLINT_OK) {
        fprintf(stderr, "bench_flip: %s\n", err.message);
        return 1;
    }
    int status = 1;
    glint_flip_stats st = {0};
    double cold = 0;
    for (int r = -1; r < runs; r++) {
        read_job job[2] = {{.path = pa}, {.path = pb}};
        float *map = NULL;
        double t0;
        if (r < 0)
            goto whole; /* the first whole path, on memory the process has not used yet */
        /* the stages alone */
        t0 = now();
        if (read_pair(job, 0) != 0)
            goto out;
        t_serial[r] = now() - t0;
        free_pair(job);
        t0 = now();
        if (read_pair(job, 1) != 0)
            goto out;
        t_pair[r] = now() - t0;
        if (memcmp(job[0].rgb, a, n) != 0 || memcmp(job[1].rgb, b, n) != 0) {
            fprintf(stderr, "bench_flip: the files do not read back as written\n");
            free_pair(job);
            goto out;
        }
        t0 = now();
        if (glint_flip_ldr(job[0].rgb, job[1].rgb, w, h, GLINT_FLIP_DEFAULT_PPD, threads, &map,
                           &err) != GLINT_OK) {
            fprintf(stderr, "bench_flip: %s\n", err.message);
            free_pair(job);
            goto out;
        }
        t_flip[r] = now() - t0;
        free_pair(job);
        t0 = now();
        if (glint_flip_stats_of(map, px, &st, &err) != GLINT_OK) {
            fprintf(stderr, "bench_flip: %s\n", err.message);
            free(map);
            goto out;
        }
        t_stats[r] = now() - t0;
        free(map);
    whole:
        /* the whole path, as glint diff runs it */
        t0 = now();
        if (read_pair(job, 1) != 0)
            goto out;
        glint_result fr = glint_flip_ldr(job[0].rgb, job[1].rgb, w, h, GLINT_FLIP_DEFAULT_PPD,
                                         threads, &map, &err);
        free_pair(job);
        if (fr != GLINT_OK || glint_flip_stats_of(map, px, &st, &err) != GLINT_OK) {
            fprintf(stderr, "bench_flip: %s\n", err.message);
            free(map);
            goto out;
        }
        free(map);
        if (r < 0)
            cold = now() - t0;
        else
            t_total[r] = now() - t0;
    }
    double serial = 1e3 * median(t_serial, (size_t)runs), pair = 1e3 * median(t_pair, (size_t)runs);
    double flip = 1e3 * median(t_flip, (size_t)runs), stats = 1e3 * median(t_stats, (size_t)runs);
    double total = 1e3 * median(t_total, (size_t)runs);
    printf("flip %dx%d, %u threads, median of %d runs (PNG files of %s)\n", w, h, threads, runs,
           dir);
    printf("  load, one file after the other  %7.1f ms\n", serial);
    printf("  load, side by side              %7.1f ms  (%.2fx the serial load)\n", pair,
           serial / pair);
    printf("  flip map                        %7.1f ms\n", flip);
    printf("  pooled stats                    %7.1f ms\n", stats);
    printf("  stages summed                   %7.1f ms  (load %.0f%%, flip %.0f%%, stats %.0f%%)\n",
           pair + flip + stats, 100 * pair / (pair + flip + stats),
           100 * flip / (pair + flip + stats), 100 * stats / (pair + flip + stats));
    printf("  whole path: read, flip, pool    %7.1f ms  (the first run, on fresh memory: %.1f ms)\n",
           total, 1e3 * cold);
    printf("  mean %.6f, weighted median %.6f, quartiles %.6f %.6f, max %.6f\n", st.mean,
           st.weighted_median, st.first_quartile, st.third_quartile, st.max);
    status = 0;
out:
    unlink(pa), unlink(pb), rmdir(dir);
    free(a), free(b), free(t);
    return status;
}
