/* The fast batch forms (m->batch_fast, glint_model_batch_fast_simd): the domain rules
 * exactly, every count 0..67 at offsets 0..15 with no write outside the
 * output, in place, the levels without fast kernels giving the exact forms'
 * bits, and the calls that must be refused. Their error over every float in
 * [0, 1] is test_ulp_fast's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "glint/lobe.h"
#include "batch_runs.h"
#include "testutil.h"

static void fast_batch(glint_model_id id, const float *c, float n, float *out, size_t count)
{
    const glint_model *m = glint_model_get(id);
    m->batch_fast(m, c, n, out, count);
}

static float exact_f32(glint_model_id id, float c, float n)
{
    const glint_model *m = glint_model_get(id);
    return m->f32(m, c, n);
}

#define MAX_COUNT 67
#define MAX_OFFSET 15
#define GUARD 8
#define SENTINEL 0x7fa5a5a5u /* a NaN no kernel produces */

/* up to the forms for large n (beyond 2^24, 2^62, 2^120) */
static const float exponents[] = {0.5f, 1.0f, 7.5f, 50.0f, 1000.0f, 1e6f, 1e20f, 1e30f, 3e38f};

static int same_bits(float a, float b) { return memcmp(&a, &b, sizeof a) == 0; }

static float fast_at(glint_simd level, glint_model_id id, float c, float n)
{
    float out = 0.0f;
    assert_int_equal(glint_model_batch_fast_simd(level, glint_model_get((glint_model_id)(id)), &c, n, &out, 1), GLINT_OK);
    return out;
}

static void domain_rules_hold_at_every_level(void **state)
{
    (void)state;
    static const float below[] = {-1e-45f, -0.5f, -1.0f, -INFINITY};
    static const float above[] = {1.0f, 1.0f + 0x1p-23f, 1.5f, 1e30f, INFINITY};
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++)
            for (size_t j = 0; j < sizeof exponents / sizeof exponents[0]; j++) {
                float n = exponents[j];
                const char *what = glint_model_get((glint_model_id)id)->name;
                for (size_t i = 0; i < sizeof below / sizeof below[0]; i++) {
                    float r = fast_at((glint_simd)level, (glint_model_id)id, below[i], n);
                    if (!same_bits(r, 0.0f))
                        fail_msg("%s %s n=%g c=%g gives %g, not +0",
                                 glint_simd_name((glint_simd)level), what, (double)n,
                                 (double)below[i], (double)r);
                }
                for (size_t i = 0; i < sizeof above / sizeof above[0]; i++) {
                    float r = fast_at((glint_simd)level, (glint_model_id)id, above[i], n);
                    if (!same_bits(r, 1.0f))
                        fail_msg("%s %s n=%g c=%g gives %.9g, not 1",
                                 glint_simd_name((glint_simd)level), what, (double)n,
                                 (double)above[i], (double)r);
                }
                assert_true(isnan(fast_at((glint_simd)level, (glint_model_id)id, NAN, n)));
                assert_true(isnan(fast_at((glint_simd)level, (glint_model_id)id, -NAN, n)));
                float zero = fast_at((glint_simd)level, (glint_model_id)id, 0.0f, n);
                float want = exact_f32((glint_model_id)id, 0.0f, n);
                assert_true(id == GLINT_MODEL_SG ? fabsf(zero - want) <= 2e-7f * want
                                                 : same_bits(zero, 0.0f));
                /* -0 counts as 0 */
                assert_true(same_bits(fast_at((glint_simd)level, (glint_model_id)id, -0.0f, n),
                                      zero));
            }
    }
}

/* Inputs in [0, 1] (where the batch bits do not depend on the lane) and the
 * domain's edges. */
static float some_cos(size_t i)
{
    static const float specials[] = {0.0f, -0.0f, 1.0f, -0.5f, 1.5f, NAN, 1e-40f, -INFINITY,
                                     INFINITY, 0x1p-24f, 1.0f - 0x1p-24f};
    if (i % 5 == 0)
        return specials[(i / 5) % (sizeof specials / sizeof specials[0])];
    return 1.0f - (float)((i * 2654435761u) % 1000u) * 1e-3f;
}

/* Beyond the exponents the bounds cover, results keep to [0, 1]. */
static void results_stay_in_0_1_for_any_exponent(void **state)
{
    (void)state;
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++)
            for (size_t j = 0; j < sizeof exponents / sizeof exponents[0]; j++)
                for (unsigned bits = 0; bits <= 0x3F800000u; bits += 0x3F800000u / 4093) {
                    float c = test_float_from_bits(bits);
                    float r = fast_at((glint_simd)level, (glint_model_id)id, c, exponents[j]);
                    if (!(r >= 0.0f && r <= 1.0f))
                        fail_msg("%s model %d n=%g c=%.9g gives %g",
                                 glint_simd_name((glint_simd)level), id, (double)exponents[j],
                                 (double)c, (double)r);
                }
    }
}

static void every_count_and_offset_gives_the_single_element_result(void **state)
{
    (void)state;
    float in[MAX_OFFSET + MAX_COUNT];
    float out[MAX_OFFSET + MAX_COUNT + 2 * GUARD];
    float sentinel = test_float_from_bits(SENTINEL);
    for (size_t i = 0; i < sizeof in / sizeof in[0]; i++)
        in[i] = some_cos(i);
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++)
            for (size_t count = 0; count <= MAX_COUNT; count++)
                for (size_t in_off = 0; in_off <= MAX_OFFSET; in_off += 3) {
                    size_t out_off = (in_off * 7 + count) % (MAX_OFFSET + 1);
                    for (size_t i = 0; i < sizeof out / sizeof out[0]; i++)
                        out[i] = sentinel;
                    float *dst = out + GUARD + out_off;
                    assert_int_equal(glint_model_batch_fast_simd((glint_simd)level, glint_model_get((glint_model_id)id),
                                                                in + in_off, 30.0f, dst, count),
                                     GLINT_OK);
                    for (size_t i = 0; i < count; i++) {
                        float want = fast_at((glint_simd)level, (glint_model_id)id,
                                             in[in_off + i], 30.0f);
                        if (!same_bits(dst[i], want) && !(isnan(dst[i]) && isnan(want)))
                            fail_msg("%s model %d count=%zu offset=%zu: [%zu] gives %.9g, "
                                     "alone %.9g",
                                     glint_simd_name((glint_simd)level), id, count, in_off, i,
                                     (double)dst[i], (double)want);
                    }
                    for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
                        int inside = out + i >= dst && out + i < dst + count;
                        if (!inside && !same_bits(out[i], sentinel))
                            fail_msg("%s model %d count=%zu: wrote outside the output",
                                     glint_simd_name((glint_simd)level), id, count);
                    }
                }
    }
}

static void in_place_gives_the_same_as_out_of_place(void **state)
{
    (void)state;
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
            float a[53], want[53];
            for (int i = 0; i < 53; i++)
                a[i] = some_cos((size_t)i + 1);
            glint_model_batch_fast_simd((glint_simd)level, glint_model_get((glint_model_id)id), a, 20.0f, want,
                                       53);
            glint_model_batch_fast_simd((glint_simd)level, glint_model_get((glint_model_id)id), a, 20.0f, a, 53);
            assert_memory_equal(a, want, sizeof a);
        }
    }
}

static float fast_alone(glint_simd level, const glint_model *m, float c, float n)
{
    return fast_at(level, m->id, c, n);
}

/* 1 down to 0 in a stride that differs with the edge. */
static void strided_run(float *in, size_t count, size_t edge)
{
    for (size_t i = 0; i < count; i++)
        in[i] = 1.0f - (float)((i * 2654435761u + edge) % 4099u) / 4099.0f;
}

/* Long runs in [0, 1] with one edge anywhere: as each comes alone (NaNs of
 * any bits). */
static void runs_in_0_1_with_one_edge_anywhere(void **state)
{
    (void)state;
    static const float ns[] = {40.0f};
    test_runs_with_one_edge(glint_model_batch_fast_simd, fast_alone, strided_run, ns, 1, 1);
}

/* Portable and SSE2 have no FMA: their fast forms are the exact ones (the
 * levels from AVX2 on, NEON too, have fast kernels); phong's fast form is its
 * exact one at every level. */
static void levels_without_fast_kernels_give_the_exact_bits(void **state)
{
    (void)state;
    float in[97], exact[97], fast[97];
    for (int i = 0; i < 97; i++)
        in[i] = some_cos((size_t)i);
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
            if (level >= GLINT_SIMD_AVX2 && id != GLINT_MODEL_PHONG)
                continue;
            glint_model_batch_simd((glint_simd)level, glint_model_get((glint_model_id)id), in, 12.0f, exact, 97);
            glint_model_batch_fast_simd((glint_simd)level, glint_model_get((glint_model_id)id), in, 12.0f, fast,
                                       97);
            assert_memory_equal(fast, exact, sizeof fast);
        }
    }
}

static void batch_fast_uses_the_best_level(void **state)
{
    (void)state;
    float in[41], want[41], got[41];
    for (int i = 0; i < 41; i++)
        in[i] = some_cos((size_t)i);
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        glint_model_batch_fast_simd(glint_simd_best(), glint_model_get((glint_model_id)id), in, 33.0f, want, 41);
        fast_batch((glint_model_id)id, in, 33.0f, got, 41);
        assert_memory_equal(got, want, sizeof got);
    }
}

static void batch_fast_simd_rejects_what_it_cannot_run(void **state)
{
    (void)state;
    float x = 0.5f, y = 0.0f;
    assert_int_equal(glint_model_batch_fast_simd(GLINT_SIMD_COUNT, glint_model_get((glint_model_id)(GLINT_MODEL_SG)), &x, 1.0f, &y, 1),
                     GLINT_ERR_UNSUPPORTED);
    for (int level = 0; level < GLINT_SIMD_COUNT; level++)
        if (!glint_simd_supported((glint_simd)level))
            assert_int_equal(glint_model_batch_fast_simd((glint_simd)level, glint_model_get((glint_model_id)(GLINT_MODEL_SCHLICK)),
                                                        &x, 1.0f, &y, 1),
                             GLINT_ERR_UNSUPPORTED);
    assert_int_equal(glint_model_batch_fast_simd(GLINT_SIMD_PORTABLE, NULL, &x, 1.0f, &y, 1),
                     GLINT_ERR_INVALID);
    assert_int_equal(
        glint_model_batch_fast_simd(GLINT_SIMD_PORTABLE, glint_model_get((glint_model_id)(GLINT_MODEL_SG)), NULL, 1.0f, NULL, 1),
        GLINT_ERR_INVALID);
    assert_true(y == 0.0f);
}

static void fast_error_table_is_consistent(void **state)
{
    (void)state;
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        assert_non_null(m->fast_ulp);
        assert_true(m->fast_ulp->bound > 0.5);
        assert_true(m->fast_ulp->measured <= m->fast_ulp->bound);
    }
    /* phong's fast form is its exact one: the same bound and measurement */
    assert_true(glint_model_get(GLINT_MODEL_PHONG)->fast_ulp->bound ==
                glint_model_get(GLINT_MODEL_PHONG)->ulp->bound);
    assert_true(glint_model_get(GLINT_MODEL_PHONG)->fast_ulp->measured ==
                glint_model_get(GLINT_MODEL_PHONG)->ulp->max_ulp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(domain_rules_hold_at_every_level),
        cmocka_unit_test(results_stay_in_0_1_for_any_exponent),
        cmocka_unit_test(every_count_and_offset_gives_the_single_element_result),
        cmocka_unit_test(in_place_gives_the_same_as_out_of_place),
        cmocka_unit_test(runs_in_0_1_with_one_edge_anywhere),
        cmocka_unit_test(levels_without_fast_kernels_give_the_exact_bits),
        cmocka_unit_test(batch_fast_uses_the_best_level),
        cmocka_unit_test(batch_fast_simd_rejects_what_it_cannot_run),
        cmocka_unit_test(fast_error_table_is_consistent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
