/* The batch functions against the scalar f32 functions: every SIMD level
 * this machine supports and the portable one, every count 0..67, inputs and
 * outputs offset by 0..15 floats, in place, and with no write outside the
 * output range. The levels are specified to give identical bits, so the
 * comparison is exact (stricter than the documented bound). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "glint/lobe.h"
#include "testutil.h"

#define MAX_COUNT 67
#define MAX_OFFSET 15
#define GUARD 8
#define SENTINEL 0x7fa5a5a5u /* a NaN no kernel produces */

static const float exponents[] = {1.0f, 7.5f, 50.0f, 1000.0f, 1e6f, 0.25f};

static uint32_t rng_state = 12345;
static uint32_t rng(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return rng_state;
}

/* Mostly the interesting part of [0, 1], with the domain's edges mixed in. */
static float random_cos(void)
{
    static const float specials[] = {0.0f, -0.0f, 1.0f, -0.5f, 1.5f, NAN, 1e-40f, -INFINITY,
                                     INFINITY, 0x1p-24f, 1.0f - 0x1p-24f};
    uint32_t r = rng();
    if (r % 8 == 0)
        return specials[(r >> 8) % (sizeof specials / sizeof specials[0])];
    float u = (float)(rng() >> 8) * 0x1p-24f;
    return r % 8 < 5 ? 1.0f - u * u * 0.2f : u;
}

static int same_bits(float a, float b) { return memcmp(&a, &b, sizeof a) == 0; }

static void check_level(glint_simd level, const glint_model *m, float n)
{
    float in[MAX_OFFSET + MAX_COUNT];
    float out[MAX_OFFSET + MAX_COUNT + 2 * GUARD];
    float sentinel = test_float_from_bits(SENTINEL);
    for (size_t i = 0; i < sizeof in / sizeof in[0]; i++)
        in[i] = random_cos();

    for (size_t count = 0; count <= MAX_COUNT; count++)
        for (size_t in_off = 0; in_off <= MAX_OFFSET; in_off++) {
            size_t out_off = (in_off * 7 + count) % (MAX_OFFSET + 1);
            for (size_t i = 0; i < sizeof out / sizeof out[0]; i++)
                out[i] = sentinel;
            float *dst = out + GUARD + out_off;
            assert_int_equal(glint_lobe_batch_simd(level, m->id, in + in_off, n, dst, count),
                             GLINT_OK);
            for (size_t i = 0; i < count; i++) {
                float want = m->f32(in[in_off + i], n);
                if (!same_bits(dst[i], want))
                    fail_msg("%s %s n=%g count=%zu offset=%zu: [%zu] c=%.9g gives %.9g, "
                             "scalar %.9g",
                             glint_simd_name(level), m->name, (double)n, count, in_off, i,
                             (double)in[in_off + i], (double)dst[i], (double)want);
            }
            for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
                int inside = out + i >= dst && out + i < dst + count;
                if (!inside && !same_bits(out[i], sentinel))
                    fail_msg("%s %s count=%zu: wrote outside the output at %td",
                             glint_simd_name(level), m->name, count, out + i - dst);
            }
        }
}

static void every_level_equals_scalar_for_every_count_and_offset(void **state)
{
    (void)state;
    int levels = 0;
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        levels++;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++)
            for (size_t j = 0; j < sizeof exponents / sizeof exponents[0]; j++)
                check_level((glint_simd)level, glint_model_get((glint_model_id)id),
                            exponents[j]);
    }
    print_message("checked %d SIMD levels (best here: %s)\n", levels,
                  glint_simd_name(glint_simd_best()));
    assert_true(levels >= 1);
}

static void in_place_gives_the_same_as_out_of_place(void **state)
{
    (void)state;
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
            float a[53], b[53];
            for (int i = 0; i < 53; i++)
                a[i] = b[i] = random_cos();
            float want[53];
            glint_lobe_batch_simd((glint_simd)level, (glint_model_id)id, a, 20.0f, want, 53);
            glint_lobe_batch_simd((glint_simd)level, (glint_model_id)id, b, 20.0f, b, 53);
            for (int i = 0; i < 53; i++)
                assert_true(same_bits(b[i], want[i]));
        }
    }
}

static void public_batch_functions_use_the_best_level(void **state)
{
    (void)state;
    static const glint_lobe_batch_fn named[GLINT_MODEL_COUNT] = {
        glint_phong_batch, glint_schlick_batch, glint_schlick_mod_batch, glint_sg_batch,
        glint_schlick2_batch};
    float in[41], want[41], got[41];
    for (int i = 0; i < 41; i++)
        in[i] = random_cos();
    for (int id = 0; id < GLINT_MODEL_COUNT; id++) {
        const glint_model *m = glint_model_get((glint_model_id)id);
        glint_lobe_batch_simd(glint_simd_best(), m->id, in, 33.0f, want, 41);
        const glint_lobe_batch_fn fns[] = {named[id], m->batch};
        for (size_t f = 0; f < 2; f++) {
            memset(got, 0, sizeof got);
            fns[f](in, 33.0f, got, 41);
            assert_memory_equal(got, want, sizeof got);
        }
        glint_lobe_batch(m->id, in, 33.0f, got, 41);
        assert_memory_equal(got, want, sizeof got);
    }
}

static void best_level_is_the_highest_supported(void **state)
{
    (void)state;
    glint_simd best = glint_simd_best();
    assert_true(glint_simd_supported(best));
    assert_true(glint_simd_supported(GLINT_SIMD_PORTABLE));
    for (int level = (int)best + 1; level < GLINT_SIMD_COUNT; level++)
        assert_false(glint_simd_supported((glint_simd)level));
    assert_false(glint_simd_supported(GLINT_SIMD_COUNT));
    assert_string_equal(glint_simd_name(GLINT_SIMD_PORTABLE), "portable");
    assert_string_equal(glint_simd_name(GLINT_SIMD_AVX512), "avx512");
}

static void batch_simd_rejects_what_it_cannot_run(void **state)
{
    (void)state;
    float x = 0.5f, y = 0.0f;
    assert_int_equal(glint_lobe_batch_simd(GLINT_SIMD_COUNT, GLINT_MODEL_SG, &x, 1.0f, &y, 1),
                     GLINT_ERR_UNSUPPORTED);
    assert_int_equal(
        glint_lobe_batch_simd(GLINT_SIMD_PORTABLE, GLINT_MODEL_COUNT, &x, 1.0f, &y, 1),
        GLINT_ERR_UNKNOWN_MODEL);
    assert_int_equal(glint_lobe_batch_simd(GLINT_SIMD_PORTABLE, GLINT_MODEL_SG, NULL, 1.0f,
                                           NULL, 1),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_lobe_batch_simd(GLINT_SIMD_PORTABLE, GLINT_MODEL_SG, NULL, 1.0f,
                                           NULL, 0),
                     GLINT_OK);
    assert_true(y == 0.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_level_equals_scalar_for_every_count_and_offset),
        cmocka_unit_test(in_place_gives_the_same_as_out_of_place),
        cmocka_unit_test(public_batch_functions_use_the_best_level),
        cmocka_unit_test(best_level_is_the_highest_supported),
        cmocka_unit_test(batch_simd_rejects_what_it_cannot_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
