/* AVX-512F: sixteen floats per vector, masks in k registers. Compiled with
 * -mavx512f; the exact kernels get no FMA (-ffp-contract=off, and they call
 * no FMA intrinsic); the fast ones call the FMA intrinsics below. */
#include <immintrin.h>
#include <stdint.h>

#include "lobe_internal.h"

typedef __m512 glint__vf;
typedef __m512i glint__vi;
#define GLINT__W 16
#define GLINT__LEVEL_TABLE glint__batch_avx512
#define GLINT__FAST_TABLE glint__batch_fast_avx512
#define GLINT__FAST_DIVIDE /* see kernels_fast.inc */

static inline glint__vf v_set1(float x) { return _mm512_set1_ps(x); }
static inline glint__vf v_loadu(const float *p) { return _mm512_loadu_ps(p); }
static inline void v_storeu(float *p, glint__vf v) { _mm512_storeu_ps(p, v); }
static inline glint__vf v_add(glint__vf a, glint__vf b) { return _mm512_add_ps(a, b); }
static inline glint__vf v_sub(glint__vf a, glint__vf b) { return _mm512_sub_ps(a, b); }
static inline glint__vf v_mul(glint__vf a, glint__vf b) { return _mm512_mul_ps(a, b); }
static inline glint__vf v_div(glint__vf a, glint__vf b) { return _mm512_div_ps(a, b); }
static inline glint__vf v_min(glint__vf a, glint__vf b) { return _mm512_min_ps(a, b); }
static inline glint__vf v_max(glint__vf a, glint__vf b) { return _mm512_max_ps(a, b); }
static inline glint__vf v_keep_ge(glint__vf v, glint__vf a, glint__vf b)
{
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(a, b, _CMP_GE_OQ), v);
}
static inline glint__vf v_nanpass(glint__vf r, glint__vf c)
{
    return _mm512_mask_mov_ps(r, _mm512_cmp_ps_mask(c, c, _CMP_UNORD_Q), c);
}
/* VFIXUPIMMPS: c's class picks, per lane, a 4-bit response from the table
 * (class j at bits 4j): QNaN 0, SNaN 1 -> c itself (1); zero 2 -> +0 (8);
 * +1 3 -> r (0); -inf 4 -> +0; +inf 5 -> r; negative 6 -> +0; positive 7 -> r.
 * One instruction for two compares and two blends. */
/* Unoptimised, GCC expands the intrinsic to a macro whose all-ones mask
 * converts to the builtin's signed short: a warning about GCC's own header. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-conversion"
static inline glint__vf v_domain_pos(glint__vf r, glint__vf c)
{
    return _mm512_fixupimm_ps(r, c, _mm512_set1_epi32(0x08080811), 0);
}
#pragma GCC diagnostic pop
static inline glint__vi v_as_int(glint__vf v) { return _mm512_castps_si512(v); }
static inline glint__vf v_as_float(glint__vi i) { return _mm512_castsi512_ps(i); }
static inline glint__vi vi_set1(int32_t k) { return _mm512_set1_epi32(k); }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return _mm512_sub_epi32(a, b); }
static inline glint__vi vi_shl23(glint__vi a) { return _mm512_slli_epi32(a, 23); }
static inline glint__vi vi_maxu(glint__vi a, glint__vi b) { return _mm512_max_epu32(a, b); }
static inline int vi_all_le(glint__vi a, uint32_t k)
{
    return _mm512_cmple_epu32_mask(a, _mm512_set1_epi32((int32_t)k)) == 0xFFFF;
}

/* For the fast forms (whose rational kernels divide by VDIVPS here,
 * GLINT__FAST_DIVIDE; v_rcp is what kernels_fast.inc asks of every level).
 * VRCP14PS is documented to |relative error| < 2^-14 (denormal inputs and
 * results handled, unless DAZ / FTZ are set). */
#define GLINT__RCP_REL_ERR 0x1p-14
static inline glint__vf v_fma(glint__vf a, glint__vf b, glint__vf c) { return _mm512_fmadd_ps(a, b, c); }
static inline glint__vf v_fms(glint__vf a, glint__vf b, glint__vf c) { return _mm512_fmsub_ps(a, b, c); }
static inline glint__vf v_fnma(glint__vf a, glint__vf b, glint__vf c) { return _mm512_fnmadd_ps(a, b, c); }
static inline glint__vf v_rcp(glint__vf d) { return _mm512_rcp14_ps(d); }
/* VSCALEFPS: v 2^floor(k), one rounding (subnormal results included). */
static inline glint__vf v_scale_pow2(glint__vf v, glint__vf k, glint__vf kr)
{
    (void)kr;
    return _mm512_scalef_ps(v, k);
}

#include "kernels.inc"
