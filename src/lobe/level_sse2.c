/* SSE2: four floats per vector. Compiled with -msse2. */
#include <emmintrin.h>
#include <stdint.h>

#include "lobe_internal.h"

typedef __m128 glint__vf;
typedef __m128i glint__vi;
#define GLINT__W 4
#define GLINT__LEVEL_TABLE glint__batch_sse2

static inline glint__vf v_set1(float x) { return _mm_set1_ps(x); }
static inline glint__vf v_loadu(const float *p) { return _mm_loadu_ps(p); }
static inline void v_storeu(float *p, glint__vf v) { _mm_storeu_ps(p, v); }
static inline glint__vf v_add(glint__vf a, glint__vf b) { return _mm_add_ps(a, b); }
static inline glint__vf v_sub(glint__vf a, glint__vf b) { return _mm_sub_ps(a, b); }
static inline glint__vf v_mul(glint__vf a, glint__vf b) { return _mm_mul_ps(a, b); }
static inline glint__vf v_div(glint__vf a, glint__vf b) { return _mm_div_ps(a, b); }
static inline glint__vf v_min(glint__vf a, glint__vf b) { return _mm_min_ps(a, b); }
static inline glint__vf v_max(glint__vf a, glint__vf b) { return _mm_max_ps(a, b); }
static inline glint__vf v_keep_ge(glint__vf v, glint__vf a, glint__vf b)
{
    return _mm_and_ps(_mm_cmpge_ps(a, b), v);
}
static inline glint__vf v_nanpass(glint__vf r, glint__vf c)
{
    __m128 nan = _mm_cmpunord_ps(c, c);
    return _mm_or_ps(_mm_and_ps(nan, c), _mm_andnot_ps(nan, r));
}
static inline glint__vf v_domain_pos(glint__vf r, glint__vf c)
{
    /* the two masks never overlap */
    __m128 pos = _mm_cmpgt_ps(c, _mm_setzero_ps()), nan = _mm_cmpunord_ps(c, c);
    return _mm_or_ps(_mm_and_ps(pos, r), _mm_and_ps(nan, c));
}
static inline glint__vi v_as_int(glint__vf v) { return _mm_castps_si128(v); }
static inline glint__vf v_as_float(glint__vi i) { return _mm_castsi128_ps(i); }
static inline glint__vi vi_set1(int32_t k) { return _mm_set1_epi32(k); }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return _mm_sub_epi32(a, b); }
static inline glint__vi vi_shl23(glint__vi a) { return _mm_slli_epi32(a, 23); }
/* SSE2 compares signed: with the sign bits flipped, signed order is unsigned order. */
static inline glint__vi vi_maxu(glint__vi a, glint__vi b)
{
    __m128i s = _mm_set1_epi32(INT32_MIN);
    __m128i gt = _mm_cmpgt_epi32(_mm_xor_si128(a, s), _mm_xor_si128(b, s));
    return _mm_or_si128(_mm_and_si128(gt, a), _mm_andnot_si128(gt, b));
}
static inline int vi_all_le(glint__vi a, uint32_t k)
{
    __m128i s = _mm_set1_epi32(INT32_MIN);
    __m128i gt = _mm_cmpgt_epi32(_mm_xor_si128(a, s), _mm_set1_epi32((int32_t)(k ^ 0x80000000u)));
    return _mm_movemask_epi8(gt) == 0;
}

#include "kernels.inc"
