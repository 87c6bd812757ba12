/* The block loops of one SIMD level for float and double: the file that
 * includes this one defines GLINT__BLOCK_LEVEL (portable, sse2, avx2,
 * avx512, neon) and is compiled with that level's target options. */
#include <math.h>
#include <stddef.h>

#include "ops.h"
#include "program.h"

/* sqrt over a block. The compiler keeps sqrt() a call wherever its
 * argument may be negative (it must set errno there), so it vectorises
 * no loop of sqrt(); and glint is built with no fast-math flag, not even
 * -fno-math-errno. The x86 levels and NEON therefore take the square root
 * with their vector instruction, which IEEE 754 rounds correctly like
 * sqrt(): the same bits (a negative argument gives a NaN either way, made
 * the one quiet NaN with the formula's others). The portable level calls
 * sqrt(). */
#if defined(GLINT__BLOCK_SQRT_AVX512) || defined(GLINT__BLOCK_SQRT_AVX) ||                      \
    defined(GLINT__BLOCK_SQRT_SSE2) || defined(GLINT__BLOCK_SQRT_NEON)
#if defined(GLINT__BLOCK_SQRT_NEON)
#include <arm_neon.h>
#else
#include <immintrin.h>
#endif
/* W elements a vector: the vector loop, then sqrt() for the rest. */
#define GLINT__SQRT_LOOP(T, W, LOAD, SQRT, STORE, SCALAR)                                       \
    static void glint__sqrt_block_##T(T *restrict d, const T *restrict a, size_t len)          \
    {                                                                                          \
        size_t i = 0;                                                                          \
        for (; i + W <= len; i += W)                                                           \
            STORE(d + i, SQRT(LOAD(a + i)));                                                   \
        for (; i < len; i++)                                                                   \
            d[i] = SCALAR(a[i]);                                                               \
    }
#if defined(GLINT__BLOCK_SQRT_AVX512)
GLINT__SQRT_LOOP(float, 16, _mm512_loadu_ps, _mm512_sqrt_ps, _mm512_storeu_ps, sqrtf)
GLINT__SQRT_LOOP(double, 8, _mm512_loadu_pd, _mm512_sqrt_pd, _mm512_storeu_pd, sqrt)
#elif defined(GLINT__BLOCK_SQRT_AVX)
GLINT__SQRT_LOOP(float, 8, _mm256_loadu_ps, _mm256_sqrt_ps, _mm256_storeu_ps, sqrtf)
GLINT__SQRT_LOOP(double, 4, _mm256_loadu_pd, _mm256_sqrt_pd, _mm256_storeu_pd, sqrt)
#elif defined(GLINT__BLOCK_SQRT_NEON)
GLINT__SQRT_LOOP(float, 4, vld1q_f32, vsqrtq_f32, vst1q_f32, sqrtf)
GLINT__SQRT_LOOP(double, 2, vld1q_f64, vsqrtq_f64, vst1q_f64, sqrt)
#else
GLINT__SQRT_LOOP(float, 4, _mm_loadu_ps, _mm_sqrt_ps, _mm_storeu_ps, sqrtf)
GLINT__SQRT_LOOP(double, 2, _mm_loadu_pd, _mm_sqrt_pd, _mm_storeu_pd, sqrt)
#endif
#else
static void glint__sqrt_block_float(float *restrict d, const float *restrict a, size_t len)
{
    for (size_t i = 0; i < len; i++)
        d[i] = sqrtf(a[i]);
}
static void glint__sqrt_block_double(double *restrict d, const double *restrict a, size_t len)
{
    for (size_t i = 0; i < len; i++)
        d[i] = sqrt(a[i]);
}
#endif

#define GLINT__CAT3(a, b, c) a##b##c
#define GLINT__NAME3(a, b, c) GLINT__CAT3(a, b, c)

#define T float
#define SQRT_BLOCK glint__sqrt_block_float
#define NAME(stem) GLINT__NAME3(glint__##stem##_f32_, GLINT__BLOCK_LEVEL, )
#define F(name) name##f
#define EVAL glint__program_eval_f32
#define GLINT__APPLY_INSTR glint__apply_instr_f32
#define BLOCK_SCRATCH GLINT__BLOCK_SCRATCH_FLOATS
#define BLOCK_MAX 512
#define BLOCK_FUSED_LOOPS 1
#include "block.inc"
#undef T
#undef SQRT_BLOCK
#undef NAME
#undef F
#undef EVAL
#undef GLINT__APPLY_INSTR
#undef BLOCK_SCRATCH
#undef BLOCK_MAX
#undef BLOCK_FUSED_LOOPS

#define T double
#define SQRT_BLOCK glint__sqrt_block_double
#define NAME(stem) GLINT__NAME3(glint__##stem##_f64_, GLINT__BLOCK_LEVEL, )
#define F(name) name
#define EVAL glint__program_eval_f64
#define GLINT__APPLY_INSTR glint__apply_instr_f64
#define BLOCK_SCRATCH (GLINT__BLOCK_SCRATCH_FLOATS / 2)
#define BLOCK_MAX 256
#define BLOCK_FUSED_LOOPS 0
#include "block.inc"
