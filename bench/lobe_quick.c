/* A quick look at batch speed per SIMD level against the scalar f32
 * function, on an L1-resident array. Medians of repeated runs, reported as
 * evaluations per second and as the ratio to scalar measured in the same run.
 *   bench_lobe_quick [N]          (default n = 50)
 * The full benchmark against peers is `glint bench`. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "timing.h"

#include "glint/lobe.h"

#define COUNT 4096
#define RUNS 15


static volatile float sink;

static void run(const glint_model *m, int level, const float *in, float *out, float n,
                long reps)
{
    for (long r = 0; r < reps; r++) {
        if (level < 0) /* scalar: one call per element, as a caller's loop would */
            for (int i = 0; i < COUNT; i++)
                out[i] = m->f32(in[i], n);
        else
            glint_lobe_batch_simd((glint_simd)level, m->id, in, n, out, COUNT);
    }
}

/* seconds per evaluation: median over RUNS runs of about 20 ms each */
static double time_it(const glint_model *m, int level, const float *in, float *out, float n)
{
    long reps = 1;
    for (;;) {
        double t0 = now();
        run(m, level, in, out, n, reps);
        if (now() - t0 > 0.02 || reps > (1L << 30))
            break;
        reps *= 2;
    }
    double t[RUNS];
    for (int k = 0; k < RUNS; k++) {
        double t0 = now();
        run(m, level, in, out, n, reps);
        t[k] = (now() - t0) / ((double)reps * COUNT);
        sink = out[k];
    }
    qsort(t, RUNS, sizeof t[0], cmp);
    return t[RUNS / 2];
}

int main(int argc, char **argv)
{
    float n = argc > 1 ? strtof(argv[1], NULL) : 50.0f;
    static float in[COUNT], out[COUNT];
    for (int i = 0; i < COUNT; i++)
        in[i] = (float)i / COUNT;
    printf("%d floats (L1), n = %g; Geval/s, and x scalar in parentheses\n", COUNT, (double)n);
    printf("%-12s %16s", "model", "scalar");
    for (int l = 0; l < GLINT_SIMD_COUNT; l++)
        if (glint_simd_supported((glint_simd)l))
            printf(" %16s", glint_simd_name((glint_simd)l));
    printf("\n");
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        double scalar = time_it(m, -1, in, out, n);
        printf("%-12s %9.3f (1.0x)", m->name, 1e-9 / scalar);
        for (int l = 0; l < GLINT_SIMD_COUNT; l++) {
            if (!glint_simd_supported((glint_simd)l))
                continue;
            double t = time_it(m, l, in, out, n);
            printf(" %9.3f (%4.1fx)", 1e-9 / t, scalar / t);
        }
        printf("\n");
    }
    return 0;
}
