/* AVX2: eight floats per vector. Compiled with -mavx2 (no -mfma: the kernels
 * must round exactly as the other levels do). */
#include <immintrin.h>
#include <stdint.h>

#include "lobe_internal.h"

typedef __m256 glint__vf;
typedef __m256i glint__vi;
#define GLINT__W 8
#define GLINT__LEVEL_TABLE glint__batch_avx2

static inline glint__vf v_set1(float x) { return _mm256_set1_ps(x); }
static inline glint__vf v_loadu(const float *p) { return _mm256_loadu_ps(p); }
static inline void v_storeu(float *p, glint__vf v) { _mm256_storeu_ps(p, v); }
static inline glint__vf v_add(glint__vf a, glint__vf b) { return _mm256_add_ps(a, b); }
static inline glint__vf v_sub(glint__vf a, glint__vf b) { return _mm256_sub_ps(a, b); }
static inline glint__vf v_mul(glint__vf a, glint__vf b) { return _mm256_mul_ps(a, b); }
static inline glint__vf v_div(glint__vf a, glint__vf b) { return _mm256_div_ps(a, b); }
static inline glint__vf v_min(glint__vf a, glint__vf b) { return _mm256_min_ps(a, b); }
static inline glint__vf v_max(glint__vf a, glint__vf b) { return _mm256_max_ps(a, b); }
static inline glint__vf v_keep_ge(glint__vf v, glint__vf a, glint__vf b)
{
    return _mm256_and_ps(_mm256_cmp_ps(a, b, _CMP_GE_OQ), v);
}
static inline glint__vf v_nanpass(glint__vf r, glint__vf c)
{
    return _mm256_blendv_ps(r, c, _mm256_cmp_ps(c, c, _CMP_UNORD_Q));
}
static inline glint__vi v_as_int(glint__vf v) { return _mm256_castps_si256(v); }
static inline glint__vf v_as_float(glint__vi i) { return _mm256_castsi256_ps(i); }
static inline glint__vi vi_set1(int32_t k) { return _mm256_set1_epi32(k); }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return _mm256_sub_epi32(a, b); }
static inline glint__vi vi_shl23(glint__vi a) { return _mm256_slli_epi32(a, 23); }

#include "kernels.inc"
