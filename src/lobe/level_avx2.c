/* AVX2 + FMA: eight floats per vector. Compiled with -mavx2 -mfma; the
 * exact kernels still round as the other levels do (-ffp-contract=off, and
 * they call no FMA intrinsic); the fast ones call the FMA intrinsics below. */
#include <immintrin.h>
#include <stdint.h>

#include "lobe_internal.h"

typedef __m256 glint__vf;
typedef __m256i glint__vi;
#define GLINT__W 8
#define GLINT__LEVEL_TABLE glint__batch_avx2
#define GLINT__FAST_TABLE glint__batch_fast_avx2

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
static inline glint__vf v_domain_pos(glint__vf r, glint__vf c)
{
    glint__vf pos = _mm256_and_ps(_mm256_cmp_ps(c, _mm256_setzero_ps(), _CMP_GT_OQ), r);
    return _mm256_blendv_ps(pos, c, _mm256_cmp_ps(c, c, _CMP_UNORD_Q));
}
static inline glint__vi v_as_int(glint__vf v) { return _mm256_castps_si256(v); }
static inline glint__vf v_as_float(glint__vi i) { return _mm256_castsi256_ps(i); }
static inline glint__vi vi_set1(int32_t k) { return _mm256_set1_epi32(k); }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return _mm256_sub_epi32(a, b); }
static inline glint__vi vi_shl23(glint__vi a) { return _mm256_slli_epi32(a, 23); }
static inline glint__vi vi_maxu(glint__vi a, glint__vi b) { return _mm256_max_epu32(a, b); }
static inline int vi_all_le(glint__vi a, uint32_t k)
{
    __m256i vk = _mm256_set1_epi32((int32_t)k);
    return _mm256_movemask_epi8(_mm256_cmpeq_epi32(_mm256_max_epu32(a, vk), vk)) == -1;
}

/* For the fast forms. RCPPS is documented to |relative error| <= 1.5 2^-12,
 * too coarse for one Newton step on the quotient to give 1 at c = 1; one
 * step r + r (1 - d r) on the estimate first takes it to (1.5 2^-12)^2 plus
 * one rounding, below 3.3 2^-24: GLINT__RCP_REL_ERR. For d > 2^126 RCPPS
 * gives 0 (and so does the quotient): only reached for n > 2^126. */
#define GLINT__RCP_REL_ERR 0x1.a6p-23
static inline glint__vf v_fma(glint__vf a, glint__vf b, glint__vf c) { return _mm256_fmadd_ps(a, b, c); }
static inline glint__vf v_fms(glint__vf a, glint__vf b, glint__vf c) { return _mm256_fmsub_ps(a, b, c); }
static inline glint__vf v_fnma(glint__vf a, glint__vf b, glint__vf c) { return _mm256_fnmadd_ps(a, b, c); }
static inline glint__vf v_rcp(glint__vf d)
{
    glint__vf r = _mm256_rcp_ps(d);
    return v_fma(r, v_fnma(d, r, v_set1(1.0f)), r);
}
/* v 2^k in two exact-or-once-rounded steps: 2^(k+64), then 2^-64. */
static inline glint__vf v_scale_pow2(glint__vf v, glint__vf k, glint__vf kr)
{
    (void)k;
    glint__vi bits = vi_shl23(vi_sub(v_as_int(kr), vi_set1(0x4B400000 - 191)));
    return v_mul(v_mul(v, v_as_float(bits)), v_set1(0x1p-64f));
}

#include "kernels.inc"
