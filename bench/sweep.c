/* The default error sweep (every approximation, n = 1..1000 step 1) with
 * one worker and with one per core, side by side: medians of repeated runs
 * and the ratio between them.
 *   bench_sweep [RUNS]            (default 7) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "timing.h"

#include "glint/analysis.h"


int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 7;
    runs = runs < 1 ? 1 : runs > 99 ? 99 : runs;
    const glint_model *models[64];
    size_t count = 0;
    for (size_t i = 0; i < glint_model_count() && count < 64; i++) {
        const glint_model *m = glint_model_at(i);
        if (m != glint_model_reference() && !(m->flags & GLINT_MODEL_FAMILY))
            models[count++] = m;
    }
    double n[1000];
    size_t n_count = glint_n_range_linear(1, 1000, 1, n, 1000);
    glint_metrics *out = malloc(count * n_count * sizeof *out);
    if (!out)
        return 1;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned threads[2] = {1, cores > 0 ? (unsigned)cores : 1};
    double typical[2];
    for (int t = 0; t < 2; t++) {
        double times[99];
        for (int r = 0; r < runs; r++) {
            glint_sweep_desc d = {.models = models, .model_count = count, .n = n,
                                  .n_count = n_count, .threads = threads[t]};
            double t0 = now();
            if (glint_sweep(&d, out, NULL) != GLINT_OK)
                return 1;
            times[r] = now() - t0;
        }
        typical[t] = median(times, (size_t)runs);
    }
    printf("default sweep: %zu models x %zu exponents = %zu metric sets, median of %d runs\n",
           count, n_count, count * n_count, runs);
    printf("  1 thread    %.3f s  (%.1f us per set)\n", typical[0],
           1e6 * typical[0] / (double)(count * n_count));
    printf("  %u threads   %.3f s  (%.2fx the single thread's speed)\n", threads[1], typical[1],
           typical[0] / typical[1]);
    free(out);
    return 0;
}
