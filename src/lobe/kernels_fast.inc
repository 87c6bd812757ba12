/* The fast forms of the batch kernels, included by kernels.inc at the levels
 * that define GLINT__FAST_TABLE (AVX2 + FMA, AVX-512F, NEON). They reuse the
 * exact forms' parameters, domain halves and batch loop, and need from the
 * level, besides the operations kernels.inc lists:
 *   v_fma(a, b, c)   a b + c, one rounding
 *   v_fms(a, b, c)   a b - c, one rounding
 *   v_fnma(a, b, c)  c - a b, one rounding
 *   v_rcp(d)         an estimate of 1/d within GLINT__RCP_REL_ERR relative
 *                    (implementation-defined bits: they may differ between
 *                    CPU vendors within that bound)
 *   v_scale_pow2(v, k, kr)  v 2^k for an integer-valued k in [-150, 0],
 *                    rounded once (kr: k + 1.5 * 2^23, as sg computes it)
 * and may define GLINT__FAST_DIVIDE (see the rational kernels below).
 *
 * Error bounds (GLINT_LOBE_FAST_ULP_TABLE in lobe.h; docs/METRICS.md, "The
 * fast forms"; checked by tests/test_ulp_fast.c). With u = 2^-24, a result
 * off by a relative rho before its last rounding is within 0.5 + rho / u
 * ULP. A quotient has rho = e_d when it is divided (GLINT__FAST_DIVIDE:
 * VDIVPS, correctly rounded), else e_d + e_r (e_r + u) by glint__div_fast,
 * e_r the reciprocal's error after its Newton step, GLINT__RCP_REL_ERR:
 * 3.3 2^-24 from RCPPS's documented 1.5 2^-12 at AVX2 (below 1e-6 ULP),
 * 1.02 2^-16 from FRECPE's 2^-8 at NEON (0.004 ULP); e_d is the
 * denominator's, stated with each below (schlick u, 2u for n < 0.5 or
 * n > 2^24; schlick-mod 3u; schlick2 5u, the rounding of 1 - c below c =
 * 0.5 counted). sg: 0.5u from the reduced argument (n t itself is exact to
 * 2^-40 relative), 0.12u Taylor's truncation on |r| <= ln2/2 and 0.59u the
 * Horner steps, relative to exp(r) >= 0.707. The stated bounds are these
 * rounded up, the rational ones with 0.07 ULP to spare (schlick's covers
 * every n: for 0.5 <= n <= 2^24 it would be 1.57). They need round to
 * nearest, no flush-to-zero and 2^-126 <= n <= 2^100: for n near FLT_MAX
 * RCPPS flushes its estimate of 1/d to 0, and for a subnormal n, 1/d
 * overflows at c = 0. */

/* The clamp for kernels that give +0 at x = +-0 and propagate NaN: operands
 * in this order make MAXPS/MINPS pass a NaN c through (they return the second
 * operand when either is NaN; v_min/v_max do so at every level), so no mask
 * work is left after the kernel. */
static inline glint__vf glint__clamp01_keep_nan(glint__vf c)
{
    return v_min(v_set1(1.0f), v_max(v_set1(0.0f), c));
}

/* x / d from the estimate r of 1/d and one Newton step on the quotient
 * (Markstein): q0 = x r, q = q0 + r (x - d q0). Relative error before the
 * last rounding: |e_r| (|e_r| + 2^-24) where e_r is r's. x = -0 gives +0. */
static inline glint__vf glint__div_fast(glint__vf x, glint__vf d)
{
    glint__vf r = v_rcp(d);
    glint__vf q0 = v_mul(x, r);
    return v_fma(v_fnma(d, q0, x), r, q0);
}

/* The denominators, with FMA. Each kernel has two forms, picked once per
 * call by n: `wide` (a compile-time constant) for n beyond the limit where the
 * short form is no longer exact enough or the denominator could overflow
 * (the estimate's input must stay below 2^126). Below the limits:
 *   schlick      n + c (1 - n), one FMA; 1 - n is exact for 0.5 <= n <= 2^24
 *                (for n < 0.5 both terms are positive): e_d <= u (2u, n < 0.5)
 *   schlick-mod  c + n (1 - c) (1.5 + 0.5 c), n (1 - c) by one FMA: e_d <= 3u
 *   schlick2     c + n (1 - c) (1 + 0.5 (n - 1)(1 - c)): e_d <= 5u
 * (u = 2^-24; 1 - c is exact for c >= 0.5, else off by u). */
#define GLINT__FAST_SCHLICK_LIMIT 0x1p24f
#define GLINT__FAST_SCHLICK_MOD_LIMIT 0x1p120f
#define GLINT__FAST_SCHLICK2_LIMIT 0x1p62f

/* The rational kernels take `in01` (a compile-time constant) when c is known
 * to lie in [+0, 1] (GLINT__DEFINE_BATCH_LOOP_IN01): no clamp then. */
static inline glint__vf glint__kf_schlick(glint__vf c, const glint__vparams *p, int wide,
                                          int in01)
{
#ifdef GLINT__FAST_DIVIDE
    glint__vf x = in01 ? c : v_min(c, v_set1(1.0f));
    glint__vf d = wide ? v_fma(p->vn, v_sub(v_set1(1.0f), x), x) : v_fma(x, p->vm, p->vn);
    glint__vf q = v_div(x, d);
    return in01 ? q : v_domain_pos(q, c);
#else
    glint__vf x = in01 ? c : glint__clamp01_keep_nan(c);
    if (wide) /* n t + x: e_d <= 2u */
        return glint__div_fast(x, v_fma(p->vn, v_sub(v_set1(1.0f), x), x));
    return glint__div_fast(x, v_fma(x, p->vm, p->vn));
#endif
}

/* wide: +0 where the sum overflows (as x / inf in the exact forms), not the
 * NaN of inf * 0 in the Newton step; NaN still passes. */
static inline glint__vf glint__zero_where_inf(glint__vf q, glint__vf d, glint__vf c)
{
    return v_nanpass(v_keep_ge(q, v_set1(3.40282347e38f), d), c);
}

/* Levels that define GLINT__FAST_DIVIDE (AVX-512: its divider keeps pace
 * with the multiply pipes there, where the estimate and its Newton step
 * would need three more multiply-pipe operations than the denominator
 * leaves room for) divide schlick-mod's and schlick2's denominators by
 * VDIVPS, correctly rounded: the error is then 0.5 + e_d / u ULP, inside the
 * same bounds. They take the domain rules as the exact forms do (min(c, 1)
 * before, v_domain_pos after), since x / d keeps the sign of x = -0. */
static inline glint__vf glint__kf_schlick_mod(glint__vf c, const glint__vparams *p, int wide,
                                              int in01)
{
#ifdef GLINT__FAST_DIVIDE
    /* 2x / (2x + n t (x + 3)): the same quotient with 0.5 folded into the
     * division (every step scales by 2 exactly), one multiply fewer */
    (void)wide;
    glint__vf x = in01 ? c : v_min(c, v_set1(1.0f));
    glint__vf x2 = v_add(x, x);
    glint__vf nt = v_fnma(p->vn, x, p->vn);
    glint__vf q = v_div(x2, v_fma(nt, v_add(x, v_set1(3.0f)), x2));
    return in01 ? q : v_domain_pos(q, c);
#else
    (void)in01;
    glint__vf x = glint__clamp01_keep_nan(c);
    glint__vf nt = v_fnma(p->vn, x, p->vn);
    glint__vf w = v_fma(v_set1(0.5f), x, v_set1(1.5f));
    glint__vf d = v_fma(nt, w, x);
    glint__vf q = glint__div_fast(x, d);
    return wide ? glint__zero_where_inf(q, d, c) : q;
#endif
}

static inline glint__vf glint__kf_schlick2(glint__vf c, const glint__vparams *p, int wide,
                                           int in01)
{
#ifdef GLINT__FAST_DIVIDE
    (void)wide;
    glint__vf x = in01 ? c : v_min(c, v_set1(1.0f));
#else
    glint__vf x = in01 ? c : glint__clamp01_keep_nan(c);
#endif
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf nt = v_fnma(p->vn, x, p->vn);
    glint__vf w = v_fma(p->vh, t, v_set1(1.0f));
    glint__vf d = v_fma(nt, w, x);
#ifdef GLINT__FAST_DIVIDE
    glint__vf q = v_div(x, d);
    return in01 ? q : v_domain_pos(q, c);
#else
    glint__vf q = glint__div_fast(x, d);
    return wide ? glint__zero_where_inf(q, d, c) : q;
#endif
}

/* exp(-n t) as in the exact kernel, with FMA: n t = prod + err exactly by
 * one FMA (no Veltkamp splits), the reduction y = n t - k' ln2 (k' = -k) in
 * two FMAs, and exp(-y) by Taylor's degree-7 polynomial in Horner form (7
 * FMAs, truncation below 2^-27.5 relative for |y| <= ln2/2). */
static inline glint__vf glint__kf_sg(glint__vf c, const glint__vparams *p, int wide, int in01)
{
    (void)wide; /* one form for every n */
    (void)in01;
    glint__vf x = glint__clamp01(c);
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf t_tail = v_sub(v_sub(v_set1(1.0f), t), x);
    glint__vf prod = v_mul(p->vne, t);
    glint__vf err = v_fma(p->vne, t_tail, v_fms(p->vne, t, prod));

    glint__vf limit = v_set1(104.0f);
    glint__vf a = v_keep_ge(prod, limit, prod); /* the argument is -(a + e) */
    glint__vf e = v_keep_ge(err, limit, prod);

    glint__vf kr = v_fma(a, v_set1(-GLINT__LOG2E), v_set1(GLINT__ROUND_MAGIC));
    glint__vf k = v_sub(kr, v_set1(GLINT__ROUND_MAGIC)); /* round(-a / ln2) */
    glint__vf y = v_fma(k, v_set1(GLINT__LN2_HI), a);   /* exact */
    y = v_add(v_fma(k, v_set1(GLINT__LN2_LO), y), e);    /* exp(-y) = exp(r) */

    glint__vf q = v_set1(-1.0f / 5040.0f);
    q = v_fma(q, y, v_set1(1.0f / 720.0f));
    q = v_fma(q, y, v_set1(-1.0f / 120.0f));
    q = v_fma(q, y, v_set1(1.0f / 24.0f));
    q = v_fma(q, y, v_set1(-1.0f / 6.0f));
    q = v_fma(q, y, v_set1(0.5f));
    q = v_fma(q, y, v_set1(-1.0f));
    glint__vf er = v_fma(q, y, v_set1(1.0f));

    glint__vf r = v_keep_ge(v_scale_pow2(er, k, kr), limit, prod);
    return glint__domain_finish(r, c);
}

/* phong's fast form is its exact one (powf per lane): one form for every n. */
#define GLINT__FAST_PHONG_LIMIT INFINITY
#define GLINT__FAST_SG_LIMIT INFINITY
static inline glint__vf glint__kf_phong(glint__vf c, const glint__vparams *p, int wide,
                                        int in01)
{
    (void)wide;
    (void)in01;
    return glint__eval_phong(c, p);
}

/* Both forms of each kernel through the batch loop, and the choice by n.
 * Generated from the model list: a kernel row without its glint__kf_ kernel,
 * its GLINT__FAST_<NAME>_LIMIT or its GLINT__FAST_LOOP_<fname> is a compile
 * error. The rational kernels' loops send inputs in [+0, 1] to in01. */
#define GLINT__DEFINE_FAST(ID, fname, ...)                                      \
    static inline glint__vf glint__eval_fast_##fname(glint__vf c, const glint__vparams *p) \
    {                                                                           \
        return glint__kf_##fname(c, p, 0, 0);                                   \
    }                                                                           \
    static inline glint__vf glint__eval_fast_wide_##fname(glint__vf c,          \
                                                          const glint__vparams *p) \
    {                                                                           \
        return glint__kf_##fname(c, p, 1, 0);                                   \
    }                                                                           \
    static inline glint__vf glint__eval_in01_fast_##fname(glint__vf c,          \
                                                          const glint__vparams *p) \
    {                                                                           \
        return glint__kf_##fname(c, p, 0, 1);                                   \
    }                                                                           \
    static inline glint__vf glint__eval_in01_fast_wide_##fname(glint__vf c,     \
                                                               const glint__vparams *p) \
    {                                                                           \
        return glint__kf_##fname(c, p, 1, 1);                                   \
    }                                                                           \
    GLINT__FAST_LOOP_##fname(fast_##fname)                                      \
    GLINT__FAST_LOOP_##fname(fast_wide_##fname)                                 \
    static void glint__level_batch_fast_by_n_##fname(const float *cos, float n, \
                                                     float *out, size_t count)  \
    {                                                                           \
        if (n <= (GLINT__FAST_LIMIT_##fname))                                   \
            glint__level_batch_fast_##fname(cos, n, out, count);                \
        else                                                                    \
            glint__level_batch_fast_wide_##fname(cos, n, out, count);           \
    }
#define GLINT__FAST_LOOP_phong GLINT__DEFINE_BATCH_LOOP
#define GLINT__FAST_LOOP_sg GLINT__DEFINE_BATCH_LOOP
#define GLINT__FAST_LOOP_schlick GLINT__DEFINE_BATCH_LOOP_IN01
#define GLINT__FAST_LOOP_schlick_mod GLINT__DEFINE_BATCH_LOOP_IN01
#define GLINT__FAST_LOOP_schlick2 GLINT__DEFINE_BATCH_LOOP_IN01
#define GLINT__FAST_LIMIT_phong GLINT__FAST_PHONG_LIMIT
#define GLINT__FAST_LIMIT_schlick GLINT__FAST_SCHLICK_LIMIT
#define GLINT__FAST_LIMIT_schlick_mod GLINT__FAST_SCHLICK_MOD_LIMIT
#define GLINT__FAST_LIMIT_sg GLINT__FAST_SG_LIMIT
#define GLINT__FAST_LIMIT_schlick2 GLINT__FAST_SCHLICK2_LIMIT
GLINT__MODELS(GLINT__DEFINE_FAST)
#undef GLINT__DEFINE_FAST

const glint__batch_table GLINT__FAST_TABLE = {
#define GLINT__FAST_ENTRY(ID, fname, ...) [ID] = glint__level_batch_fast_by_n_##fname,
    GLINT__MODELS(GLINT__FAST_ENTRY)
#undef GLINT__FAST_ENTRY
};
