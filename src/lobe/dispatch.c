/* Run-time choice of the SIMD level. */
#include <stdatomic.h>

#include "lobe_internal.h"

static const char *const level_names[GLINT_SIMD_COUNT] = {
    [GLINT_SIMD_PORTABLE] = "portable",
    [GLINT_SIMD_SSE2] = "sse2",
    [GLINT_SIMD_AVX2] = "avx2",
    [GLINT_SIMD_AVX512] = "avx512",
    [GLINT_SIMD_NEON] = "neon",
};

const char *glint_simd_name(glint_simd level)
{
    return (unsigned)level < GLINT_SIMD_COUNT ? level_names[level] : "unknown";
}

const glint__batch_table *glint__batch_level(glint_simd level)
{
    switch (level) {
    case GLINT_SIMD_PORTABLE: return &glint__batch_portable;
#if GLINT_HAVE_X86_SIMD
    case GLINT_SIMD_SSE2: return &glint__batch_sse2;
    case GLINT_SIMD_AVX2: return &glint__batch_avx2;
    case GLINT_SIMD_AVX512: return &glint__batch_avx512;
#endif
#if GLINT_HAVE_NEON
    case GLINT_SIMD_NEON: return &glint__batch_neon;
#endif
    default: return NULL;
    }
}

/* The fast forms: their own kernels at AVX2, AVX-512 and NEON, the exact
 * ones elsewhere. */
const glint__batch_table *glint__batch_fast_level(glint_simd level)
{
#if GLINT_HAVE_X86_SIMD
    if (level == GLINT_SIMD_AVX2)
        return &glint__batch_fast_avx2;
    if (level == GLINT_SIMD_AVX512)
        return &glint__batch_fast_avx512;
#endif
#if GLINT_HAVE_NEON
    if (level == GLINT_SIMD_NEON)
        return &glint__batch_fast_neon;
#endif
    return glint__batch_level(level);
}

int glint_simd_supported(glint_simd level)
{
    if (!glint__batch_level(level))
        return 0;
#if GLINT_HAVE_X86_SIMD
    __builtin_cpu_init();
    switch (level) {
    case GLINT_SIMD_SSE2: return __builtin_cpu_supports("sse2") != 0;
    case GLINT_SIMD_AVX2: /* the level is compiled with -mfma */
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case GLINT_SIMD_AVX512: return __builtin_cpu_supports("avx512f") != 0;
    default: break;
    }
#endif
#if GLINT_HAVE_NEON
    if (level == GLINT_SIMD_NEON) /* part of every AArch64 core */
        return 1;
#endif
    return level == GLINT_SIMD_PORTABLE;
}

/* -1 until resolved. Two threads resolving at once store the same value. */
static atomic_int best_level = -1;

glint_simd glint_simd_best(void)
{
    int level = atomic_load_explicit(&best_level, memory_order_relaxed);
    if (level < 0) {
        level = GLINT_SIMD_PORTABLE;
        for (int l = GLINT_SIMD_COUNT - 1; l > GLINT_SIMD_PORTABLE; l--)
            if (glint_simd_supported((glint_simd)l)) {
                level = l;
                break;
            }
        atomic_store_explicit(&best_level, level, memory_order_relaxed);
    }
    return (glint_simd)level;
}

const glint__batch_table *glint__batch_best(void)
{
    return glint__batch_level(glint_simd_best());
}

const glint__batch_table *glint__batch_fast_best(void)
{
    return glint__batch_fast_level(glint_simd_best());
}

glint__block_f32_fn glint__block_f32_level(glint_simd level)
{
    switch (level) {
    case GLINT_SIMD_PORTABLE: return glint__block_f32_portable;
#if GLINT_HAVE_X86_SIMD
    case GLINT_SIMD_SSE2: return glint__block_f32_sse2;
    case GLINT_SIMD_AVX2: return glint__block_f32_avx2;
    case GLINT_SIMD_AVX512: return glint__block_f32_avx512;
#endif
#if GLINT_HAVE_NEON
    case GLINT_SIMD_NEON: return glint__block_f32_neon;
#endif
    default: return NULL;
    }
}

glint__block_f32_fn glint__block_f32_best(void)
{
    return glint__block_f32_level(glint_simd_best());
}

glint__block_f64_fn glint__block_f64_best(void)
{
    switch (glint_simd_best()) {
#if GLINT_HAVE_X86_SIMD
    case GLINT_SIMD_SSE2: return glint__block_f64_sse2;
    case GLINT_SIMD_AVX2: return glint__block_f64_avx2;
    case GLINT_SIMD_AVX512: return glint__block_f64_avx512;
#endif
#if GLINT_HAVE_NEON
    case GLINT_SIMD_NEON: return glint__block_f64_neon;
#endif
    default: return glint__block_f64_portable;
    }
}
