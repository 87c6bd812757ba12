/* AArch64 Advanced SIMD (NEON): four floats per vector. Part of every
 * AArch64 core, so it needs no target option and no run-time check. NEON's
 * own FMIN/FMAX/FMINNM differ from the listed semantics on NaN, so min, max
 * and the masks are a compare and a bit select. The exact kernels get no
 * FMA (-ffp-contract=off, and they call no FMA intrinsic); the fast ones
 * call the FMA intrinsics below. */
#include <arm_neon.h>
#include <stdint.h>

#include "lobe_internal.h"

typedef float32x4_t glint__vf;
typedef uint32x4_t glint__vi; /* unsigned: the listed int32 arithmetic wraps */
#define GLINT__W 4
#define GLINT__LEVEL_TABLE glint__batch_neon
#define GLINT__FAST_TABLE glint__batch_fast_neon

static inline glint__vf v_set1(float x) { return vdupq_n_f32(x); }
static inline glint__vf v_loadu(const float *p) { return vld1q_f32(p); }
static inline void v_storeu(float *p, glint__vf v) { vst1q_f32(p, v); }
static inline glint__vf v_add(glint__vf a, glint__vf b) { return vaddq_f32(a, b); }
static inline glint__vf v_sub(glint__vf a, glint__vf b) { return vsubq_f32(a, b); }
static inline glint__vf v_mul(glint__vf a, glint__vf b) { return vmulq_f32(a, b); }
static inline glint__vf v_div(glint__vf a, glint__vf b) { return vdivq_f32(a, b); }
/* a < b ? a : b: b when either is NaN (FMIN would give the NaN) */
static inline glint__vf v_min(glint__vf a, glint__vf b) { return vbslq_f32(vcltq_f32(a, b), a, b); }
static inline glint__vf v_max(glint__vf a, glint__vf b) { return vbslq_f32(vcgtq_f32(a, b), a, b); }
/* FCMGE is false when either is NaN, as the listed a >= b */
static inline glint__vf v_keep_ge(glint__vf v, glint__vf a, glint__vf b)
{
    return vreinterpretq_f32_u32(vandq_u32(vcgeq_f32(a, b), vreinterpretq_u32_f32(v)));
}
/* FCMEQ c, c is false exactly where c is NaN */
static inline glint__vf v_nanpass(glint__vf r, glint__vf c)
{
    return vbslq_f32(vceqq_f32(c, c), r, c);
}
/* c > 0 ? r : NaN ? c : +0: the two masks never overlap */
static inline glint__vf v_domain_pos(glint__vf r, glint__vf c)
{
    uint32x4_t pos = vandq_u32(vcgtq_f32(c, vdupq_n_f32(0.0f)), vreinterpretq_u32_f32(r));
    uint32x4_t nan = vbicq_u32(vreinterpretq_u32_f32(c), vceqq_f32(c, c));
    return vreinterpretq_f32_u32(vorrq_u32(pos, nan));
}
static inline glint__vi v_as_int(glint__vf v) { return vreinterpretq_u32_f32(v); }
static inline glint__vf v_as_float(glint__vi i) { return vreinterpretq_f32_u32(i); }
static inline glint__vi vi_set1(int32_t k) { return vdupq_n_u32((uint32_t)k); }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return vsubq_u32(a, b); }
static inline glint__vi vi_shl23(glint__vi a) { return vshlq_n_u32(a, 23); }
static inline glint__vi vi_maxu(glint__vi a, glint__vi b) { return vmaxq_u32(a, b); }
static inline int vi_all_le(glint__vi a, uint32_t k) { return vmaxvq_u32(a) <= k; }

/* For the fast forms. FRECPE's estimate is defined by the architecture (the
 * same bits on every core, with FPCR.AH = 0 as Linux runs programs): 1 / the
 * midpoint of d's interval of 2^-8 relative width, rounded to 8 fraction
 * bits, so |e0| <= 2^-8 + 2^-18 (2^-8.45 measured over every mantissa). One
 * FRECPS step, r (2 - d r) with 2 - d r fused, leaves e0^2 plus two roundings
 * of at most 2^-24 each: |e_r| < 1.01 2^-16 (0.54 2^-16 measured), under
 * GLINT__RCP_REL_ERR, within the 2^-14 the stated bounds allow and small
 * enough for c = 1 to give exactly 1 (that needs e_r^2 < 2^-25). For
 * d >= 2^126 the estimate is subnormal and the bound an absolute one (only
 * reached for n > 2^126). */
#define GLINT__RCP_REL_ERR 0x1.04p-16
/* vfmaq_f32(c, a, b) is c + a b and vfmsq_f32(c, a, b) c - a b, one rounding */
static inline glint__vf v_fma(glint__vf a, glint__vf b, glint__vf c) { return vfmaq_f32(c, a, b); }
static inline glint__vf v_fms(glint__vf a, glint__vf b, glint__vf c)
{
    return vfmaq_f32(vnegq_f32(c), a, b); /* -c is exact */
}
static inline glint__vf v_fnma(glint__vf a, glint__vf b, glint__vf c) { return vfmsq_f32(c, a, b); }
static inline glint__vf v_rcp(glint__vf d)
{
    glint__vf r = vrecpeq_f32(d);
    return vmulq_f32(r, vrecpsq_f32(d, r));
}
/* v 2^k in two exact-or-once-rounded steps: 2^(k+64), then 2^-64. */
static inline glint__vf v_scale_pow2(glint__vf v, glint__vf k, glint__vf kr)
{
    (void)k;
    glint__vi bits = vi_shl23(vi_sub(v_as_int(kr), vi_set1(0x4B400000 - 191)));
    return v_mul(v_mul(v, v_as_float(bits)), v_set1(0x1p-64f));
}

#include "kernels.inc"
