/* The check of long runs both batch tests make: inputs in [0, 1] (which the
 * kernels take without the domain rules, four vectors at a time) with one
 * edge of the domain placed anywhere in them, every element of a batch form
 * against what it gives alone, in place too. */
#ifndef GLINT_TEST_BATCH_RUNS_H
#define GLINT_TEST_BATCH_RUNS_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "glint/lobe.h"

/* A batch form at a level: glint_model_batch_simd or _fast_simd. */
typedef glint_result (*test_batch_at)(glint_simd level, const glint_model *m, const float *cos,
                                      float n, float *out, size_t count);
/* What one input gives alone at that level. */
typedef float (*test_alone_at)(glint_simd level, const glint_model *m, float c, float n);
/* A run of count inputs in [0, 1], before the edge of index `edge` goes in. */
typedef void (*test_run_fill)(float *in, size_t count, size_t edge);

enum { TEST_RUN_LENGTH = 300 };

/* Every supported level, every row of the table, every edge at every place,
 * at each of the exponents. With any_nan, a NaN where one is wanted passes
 * whatever its bits. */
static inline void test_runs_with_one_edge(test_batch_at batch, test_alone_at alone,
                                           test_run_fill fill, const float *ns,
                                           size_t ns_count, int any_nan)
{
    static const float edges[] = {-0.0f, -0.5f, -1e-45f, 1.0f + 0x1p-23f, 7.0f, NAN, -NAN,
                                  INFINITY, -INFINITY, 0.0f, 1.0f, 1e-40f};
    static const size_t places[] = {0, 1, 15, 16, 63, 64, 127, 200, 255, 256, 299};
    enum { N = TEST_RUN_LENGTH };
    float in[N], out[N], inplace[N];
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
            const glint_model *m = glint_model_get((glint_model_id)id);
            for (size_t e = 0; e < sizeof edges / sizeof edges[0]; e++)
                for (size_t k = 0; k < sizeof places / sizeof places[0]; k++)
                    for (size_t j = 0; j < ns_count; j++) {
                        fill(in, N, e);
                        in[places[k]] = edges[e];
                        memcpy(inplace, in, sizeof in);
                        batch((glint_simd)level, m, in, ns[j], out, N);
                        batch((glint_simd)level, m, inplace, ns[j], inplace, N);
                        for (size_t i = 0; i < N; i++) {
                            float want = alone((glint_simd)level, m, in[i], ns[j]);
                            int nan = any_nan && isnan(want) && isnan(out[i]) &&
                                      isnan(inplace[i]);
                            if (!nan && (memcmp(&out[i], &want, sizeof want) != 0 ||
                                         memcmp(&inplace[i], &want, sizeof want) != 0))
                                fail_msg("%s %s n=%g edge %g at %zu: [%zu] c=%.9g gives %.9g "
                                         "(in place %.9g), alone %.9g",
                                         glint_simd_name((glint_simd)level), m->name,
                                         (double)ns[j], (double)edges[e], places[k], i,
                                         (double)in[i], (double)out[i], (double)inplace[i],
                                         (double)want);
                        }
                    }
        }
    }
}

#endif
