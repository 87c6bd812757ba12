/* The batch functions against the scalar f32 functions: every row of the
 * table and formulas of every kind, every SIMD level this machine supports
 * and the portable one, every count 0..67 (and counts across the formula
 * blocks), inputs and outputs offset by 0..15 floats, in place, and with no
 * write outside the output range. The levels are specified to give
 * identical bits, so the comparison is exact (stricter than the documented
 * bound). */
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

/* Formulas with every operation, uniform and varying operands in every
 * position, fused pairs, selects, whole powers and functions. */
static const char *const formulas[] = {
    "c / (n - n c + c)",
    "c^n",
    "mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.37",
    "c < 0.5 ? c^3 : sqrt(c) - 0.5 (1 - c) / n",
    "clamp(2 c - 0.5, 0, 1)^2 + min(c, 0.25) - max(0.1, c^2) / (1 + n)",
    "exp2(-n (1 - c)) * abs(c - 0.5) + log(1 + c) - log2(2 - c) / (n + 1)",
    "pow(c, a) / (1 + (a - 1) (1 - c)) ; a = n / 2",
    "acos(c) <= 0.3 ? 1 - acos(c) : (c >= 0.9 ? 0.5 : 0.25 c)",
    "c > 0.7",
    "1 / (1 + n (1 / c - 1))",
    "-(c - 2) (c + 1) / 2 - 0.5 c^-2 / (n + c^-1)",
    "(((c + 1) * (c + 2)) - ((c + 3) * (c + 4))) / ((c + 5) - n) + c^7 - c^31",
};
#define FORMULA_COUNT (sizeof formulas / sizeof formulas[0])
static glint_model *parsed[FORMULA_COUNT];

static int setup(void **state)
{
    (void)state;
    for (size_t i = 0; i < FORMULA_COUNT; i++) {
        glint_error err;
        if (glint_model_parse(formulas[i], &parsed[i], &err) != GLINT_OK) {
            print_error("%s\n", err.message);
            return -1;
        }
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    for (size_t i = 0; i < FORMULA_COUNT; i++)
        glint_model_free(parsed[i]);
    return 0;
}

/* The models under test: every row, then every formula. */
static size_t model_count(void) { return glint_model_count() + FORMULA_COUNT; }
static const glint_model *model(size_t i)
{
    return i < glint_model_count() ? glint_model_at(i) : parsed[i - glint_model_count()];
}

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
            assert_int_equal(glint_model_batch_simd(level, m, in + in_off, n, dst, count),
                             GLINT_OK);
            for (size_t i = 0; i < count; i++) {
                float want = m->f32(m, in[in_off + i], n);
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
        for (size_t k = 0; k < model_count(); k++)
            for (size_t j = 0; j < sizeof exponents / sizeof exponents[0]; j++)
                check_level((glint_simd)level, model(k), exponents[j]);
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
        for (size_t k = 0; k < model_count(); k++) {
            float a[53], b[53];
            for (int i = 0; i < 53; i++)
                a[i] = b[i] = random_cos();
            float want[53];
            glint_model_batch_simd((glint_simd)level, model(k), a, 20.0f, want, 53);
            glint_model_batch_simd((glint_simd)level, model(k), b, 20.0f, b, 53);
            for (int i = 0; i < 53; i++)
                assert_true(same_bits(b[i], want[i]));
        }
    }
}

/* Counts past a formula's block (512 floats at most), at odd offsets: every
 * element as the scalar form gives it. */
static void formulas_cross_their_blocks(void **state)
{
    (void)state;
    enum { N = 2203 };
    static float in[N + 3], out[N + 3];
    for (size_t i = 0; i < N + 3; i++)
        in[i] = random_cos();
    for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
        if (!glint_simd_supported((glint_simd)level))
            continue;
        for (size_t k = glint_model_count(); k < model_count(); k++) {
            const glint_model *m = model(k);
            assert_int_equal(glint_model_batch_simd((glint_simd)level, m, in + 3, 9.0f, out + 1, N),
                             GLINT_OK);
            for (size_t i = 0; i < N; i++)
                if (!same_bits(out[1 + i], m->f32(m, in[3 + i], 9.0f)))
                    fail_msg("%s %s [%zu]", glint_simd_name((glint_simd)level), m->name, i);
        }
    }
}

/* A formula's f64 batch form is its f64 form, element by element. */
static void f64_batch_equals_f64(void **state)
{
    (void)state;
    enum { N = 777 };
    static double in[N], out[N];
    for (size_t i = 0; i < N; i++)
        in[i] = (double)random_cos();
    for (size_t k = 0; k < model_count(); k++) {
        const glint_model *m = model(k);
        glint_model_batch_f64(m, in, 13.0, out, N);
        for (size_t i = 0; i < N; i++) {
            double want = m->f64(m, in[i], 13.0);
            if (memcmp(&out[i], &want, sizeof want) != 0 && !(isnan(want) && isnan(out[i])))
                fail_msg("%s c=%.17g: batch %.17g, f64 %.17g", m->name, in[i], out[i], want);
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
        glint_model_batch_simd(glint_simd_best(), m, in, 33.0f, want, 41);
        memset(got, 0, sizeof got);
        named[id](in, 33.0f, got, 41);
        assert_memory_equal(got, want, sizeof got);
    }
    for (size_t k = 0; k < model_count(); k++) {
        const glint_model *m = model(k);
        glint_model_batch_simd(glint_simd_best(), m, in, 33.0f, want, 41);
        memset(got, 0, sizeof got);
        m->batch(m, in, 33.0f, got, 41);
        assert_memory_equal(got, want, sizeof got);
    }
}

static float scalar_at(glint_simd level, const glint_model *m, float c, float n)
{
    (void)level;
    return m->f32(m, c, n);
}

static void random_run(float *in, size_t count, size_t edge)
{
    (void)edge;
    for (size_t i = 0; i < count; i++)
        in[i] = (float)(rng() >> 8) * 0x1p-24f;
}

/* Long runs in [0, 1] with one edge anywhere: as the scalar form gives each. */
static void runs_in_0_1_with_one_edge_anywhere(void **state)
{
    (void)state;
    static const float ns[] = {50.0f, 0.25f};
    test_runs_with_one_edge(glint_model_batch_simd, scalar_at, random_run, ns, 2, 0);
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
    assert_string_equal(glint_simd_name(GLINT_SIMD_NEON), "neon");
#if GLINT_TEST_NEON
    /* built for AArch64 with the SIMD kernels: every such core has NEON */
    assert_int_equal(best, GLINT_SIMD_NEON);
#else
    assert_false(glint_simd_supported(GLINT_SIMD_NEON));
#endif
}

static void batch_simd_rejects_what_it_cannot_run(void **state)
{
    (void)state;
    float x = 0.5f, y = 0.0f;
    const glint_model *sg = glint_model_find("sg");
    assert_int_equal(glint_model_batch_simd(GLINT_SIMD_COUNT, sg, &x, 1.0f, &y, 1),
                     GLINT_ERR_UNSUPPORTED);
    assert_int_equal(glint_model_batch_simd(GLINT_SIMD_PORTABLE, NULL, &x, 1.0f, &y, 1),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_model_batch_simd(GLINT_SIMD_PORTABLE, sg, NULL, 1.0f, NULL, 1),
                     GLINT_ERR_INVALID);
    assert_int_equal(glint_model_batch_simd(GLINT_SIMD_PORTABLE, sg, NULL, 1.0f, NULL, 0),
                     GLINT_OK);
    assert_int_equal(glint_model_batch_simd(GLINT_SIMD_PORTABLE, parsed[0], NULL, 1.0f, NULL, 0),
                     GLINT_OK);
    assert_true(y == 0.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_level_equals_scalar_for_every_count_and_offset),
        cmocka_unit_test(runs_in_0_1_with_one_edge_anywhere),
        cmocka_unit_test(in_place_gives_the_same_as_out_of_place),
        cmocka_unit_test(formulas_cross_their_blocks),
        cmocka_unit_test(f64_batch_equals_f64),
        cmocka_unit_test(public_batch_functions_use_the_best_level),
        cmocka_unit_test(best_level_is_the_highest_supported),
        cmocka_unit_test(batch_simd_rejects_what_it_cannot_run),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
