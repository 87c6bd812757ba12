/* The f32 kernels of every model, written once over a vector of GLINT__W
 * floats. Each level_<isa>.c defines the vector types and the operations
 * below, then includes this file, which defines that level's batch table
 * GLINT__LEVEL_TABLE (and, in level_portable.c with GLINT__W == 1, the
 * scalar f32 functions are built from the same kernels).
 *
 * Operations every level defines, with these exact per-lane semantics (they
 * are what makes all levels give identical bits):
 *   glint__vf, glint__vi            float and int32 vectors
 *   v_set1(x) v_loadu(p) v_storeu(p, v)
 *   v_add v_sub v_mul v_div         IEEE single, round to nearest
 *   v_min(a, b)    a < b ? a : b    (x86 MINPS: b when either is NaN; not
 *                                    NEON's FMIN/FMINNM: compare + select)
 *   v_max(a, b)    a > b ? a : b    (x86 MAXPS)
 *   v_keep_ge(v, a, b)  a >= b ? v : +0
 *   v_nanpass(r, c)     c is NaN ? c : r
 *   v_domain_pos(r, c)  c > 0 ? r : c is NaN ? c : +0   (c's bits, payload and
 *                       signalling bit kept; -0 gives +0)
 *   v_as_int(v) v_as_float(i)       bit casts
 *   vi_set1(k) vi_sub(a, b) vi_shl23(a)   wrapping int32 arithmetic
 *   vi_maxu(a, b)       the larger of a and b as unsigned 32-bit integers
 *   vi_all_le(a, k)     an int: 1 if every lane of a is <= k (uint32_t,
 *                       both unsigned), else 0
 *
 * No FMA, no reciprocal estimates: the build uses -ffp-contract=off and the
 * kernels call only the operations above. The fast forms (kernels_fast.inc,
 * at the levels that define GLINT__FAST_TABLE) are the exception: they use
 * FMA and, at AVX2, reciprocal estimates and have their own error bounds.
 *
 * Error bounds (GLINT_LOBE_ULP_TABLE in lobe.h, against the same formula
 * in f64 at the same float inputs): each follows from the operations below,
 * with u = 2^-24 per rounding and t = 1 - c exact for c >= 0.5 (Sterbenz),
 * one rounding below; a value off by a relative rho before its last rounding
 * is within rho / u + 1 ULP. schlick's c / (c + n t) has rho <= 3u (4 ULP),
 * schlick-mod's 5u (6), schlick2's 8u with n - 1 rounded once (9), sg's
 * 1.30u from its argument's and polynomial's roundings (2.3); phong is the C
 * library's powf. docs/METRICS.md, "How the bounds are derived", takes each
 * step by step. Where they lose: the rational forms where c < 0.5 and
 * 1 - c is rounded, on values far below what an 8-bit image shows; sg
 * carries 1 - c and n (1 - c) exactly and stays near 1 ULP. */

#include <math.h>
#include <string.h>

/* Everything a kernel needs that depends on n alone, computed once per call
 * (identically at every level: scalar float code, then broadcast). */
typedef struct glint__vparams {
    float n;       /* for powf */
    glint__vf vn;  /* n */
    glint__vf vm;  /* 1 - n, fast schlick: exact for 0.5 <= n <= 2^24 */
    glint__vf vh;  /* 0.5 (n - 1), schlick2 */
    glint__vf vne; /* min(n, 2^32), sg: beyond it every c < 1 gives 0 anyway */
    glint__vf vne_hi, vne_lo; /* Veltkamp split of vne into 12-bit halves */
} glint__vparams;

static inline glint__vparams glint__prepare(float n)
{
    glint__vparams p;
    float ne = n < 0x1p32f ? n : 0x1p32f;
    float g = 4097.0f * ne;
    float hi = g - (g - ne);
    p.n = n;
    p.vn = v_set1(n);
    p.vm = v_set1(1.0f - n);
    p.vh = v_set1(0.5f * (n - 1.0f));
    p.vne = v_set1(ne);
    p.vne_hi = v_set1(hi);
    p.vne_lo = v_set1(ne - hi);
    return p;
}

/* The kernels take x already clamped to [0, 1] (the rational ones x <= 1,
 * any value in the lanes whose result the domain rules then replace: see
 * GLINT__EXACT_POS). Denominators are written as
 * sums of non-negative terms in t = 1 - x (exact for x >= 0.5), so that no
 * subtraction cancels: that is what keeps the error within a few ULP for
 * every n, where the printed forms (n - n c + c) lose digits as n grows. */

static inline glint__vf glint__k_phong(glint__vf x, const glint__vparams *p)
{
    float lane[GLINT__W];
    v_storeu(lane, x);
    for (int i = 0; i < GLINT__W; i++)
        lane[i] = powf(lane[i], p->n);
    return v_loadu(lane);
}

/* c / (c + n t) */
static inline glint__vf glint__k_schlick(glint__vf x, const glint__vparams *p)
{
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf u = v_mul(p->vn, t);
    return v_div(x, v_add(x, u));
}

/* 0.5 n (1 - c^2) + n - n c + c = c + n t (1.5 + 0.5 c) */
static inline glint__vf glint__k_schlick_mod(glint__vf x, const glint__vparams *p)
{
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf u = v_mul(p->vn, t);
    glint__vf w = v_add(v_mul(v_set1(0.5f), x), v_set1(1.5f));
    return v_div(x, v_add(x, v_mul(u, w)));
}

/* n - n c + c + 0.5 n (n - 1) t^2 = c + n t (1 + 0.5 (n - 1) t); the factor
 * stays above 0.5 for n < 1, so the sum never cancels. */
static inline glint__vf glint__k_schlick2(glint__vf x, const glint__vparams *p)
{
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf u = v_mul(p->vn, t);
    glint__vf w = v_add(v_mul(p->vh, t), v_set1(1.0f));
    return v_div(x, v_add(x, v_mul(u, w)));
}

/* exp(-n t), n t >= 0.
 * n t is formed as prod + err (Dekker's product, no FMA needed, plus the
 * low part of t), so the argument's error stays near 2^-48 relative however
 * large n t is. Range
 * reduction: n t = -(k ln2 + r), |r| <= ln2/2, with ln2 in two parts
 * (LN2_HI has 16 bits, so k LN2_HI is exact for |k| <= 150). exp(r) is
 * Taylor's polynomial of degree 7 (truncation below 2^-27 relative on that
 * interval), then scaled by 2^k in two steps, 2^(k+64) exact and 2^-64 with
 * one rounding, so results in the subnormal range round once, correctly.
 * n t > 104 gives 0: exp(-104) is below half the smallest subnormal. */
#define GLINT__LN2_HI 0.693145751953125f     /* 45426 / 65536 */
#define GLINT__LN2_LO 1.42860682030941723e-6f /* ln 2 - LN2_HI */
#define GLINT__LOG2E 1.44269504088896341f
#define GLINT__ROUND_MAGIC 12582912.0f /* 1.5 * 2^23: x + it rounds x to an integer */

static inline glint__vf glint__k_sg(glint__vf x, const glint__vparams *p)
{
    /* t + t_tail = 1 - x exactly (Fast2Sum, 1 >= x): below x = 0.5 the
     * rounding of 1 - x would otherwise cost up to n/2 ulp. */
    glint__vf t = v_sub(v_set1(1.0f), x);
    glint__vf t_tail = v_sub(v_sub(v_set1(1.0f), t), x);
    glint__vf prod = v_mul(p->vne, t);
    glint__vf g = v_mul(v_set1(4097.0f), t);
    glint__vf t_hi = v_sub(g, v_sub(g, t));
    glint__vf t_lo = v_sub(t, t_hi);
    glint__vf err = v_sub(v_mul(p->vne_hi, t_hi), prod);
    err = v_add(err, v_mul(p->vne_hi, t_lo));
    err = v_add(err, v_mul(p->vne_lo, t_hi));
    err = v_add(err, v_mul(p->vne_lo, t_lo));
    err = v_add(err, v_mul(p->vne, t_tail)); /* tiny: its rounding is negligible */

    /* Lanes with n t > 104 give +0. They are computed as exp(0) and then
     * masked: carrying them through an underflowing product instead costs
     * a micro-coded assist per lane on common x86 cores. */
    glint__vf limit = v_set1(104.0f);
    glint__vf a = v_keep_ge(prod, limit, prod); /* the argument is -(a + e) */
    glint__vf e = v_keep_ge(err, limit, prod);

    glint__vf kr = v_add(v_mul(a, v_set1(-GLINT__LOG2E)), v_set1(GLINT__ROUND_MAGIC));
    glint__vf k = v_sub(kr, v_set1(GLINT__ROUND_MAGIC)); /* round(-a / ln2), in [-150, 0] */
    glint__vf r = v_sub(v_sub(v_set1(0.0f), a), v_mul(k, v_set1(GLINT__LN2_HI)));
    r = v_sub(r, v_mul(k, v_set1(GLINT__LN2_LO)));
    r = v_sub(r, e);

    glint__vf q = v_set1(1.0f / 5040.0f);
    q = v_add(v_mul(q, r), v_set1(1.0f / 720.0f));
    q = v_add(v_mul(q, r), v_set1(1.0f / 120.0f));
    q = v_add(v_mul(q, r), v_set1(1.0f / 24.0f));
    q = v_add(v_mul(q, r), v_set1(1.0f / 6.0f));
    q = v_add(v_mul(q, r), v_set1(0.5f));
    q = v_add(v_mul(v_mul(q, r), r), r); /* exp(r) - 1 */
    glint__vf er = v_add(q, v_set1(1.0f));

    /* kr's bits are 0x4B400000 + k; 2^(k+64) has biased exponent k + 191. */
    glint__vi bits = vi_shl23(vi_sub(v_as_int(kr), vi_set1(0x4B400000 - 191)));
    return v_keep_ge(v_mul(v_mul(er, v_as_float(bits)), v_set1(0x1p-64f)), limit, prod);
}

/* The domain rules, in two halves around a kernel: the clamp before it and,
 * after it, +0 for c < 0 and c itself for NaN. */
static inline glint__vf glint__clamp01(glint__vf c)
{
    return v_min(v_max(c, v_set1(0.0f)), v_set1(1.0f));
}

static inline glint__vf glint__domain_finish(glint__vf r, glint__vf c)
{
    return v_nanpass(v_keep_ge(r, c, v_set1(0.0f)), c);
}

/* Runs of one eval function from out[i] up to out[end] (end - i a multiple
 * of GLINT__W): four vectors at a time, loaded before any is stored so that
 * in-place calls stay right, four independent chains hiding each other's
 * latency; then single vectors. Returns end. */
#define GLINT__DEFINE_RUN(name)                                                 \
    static inline size_t glint__run_##name(const float *cos, float *out, size_t i, \
                                           size_t end, const glint__vparams *p) \
    {                                                                           \
        for (; i + 4 * GLINT__W <= end; i += 4 * GLINT__W) {                    \
            glint__vf c0 = v_loadu(cos + i), c1 = v_loadu(cos + i + GLINT__W);  \
            glint__vf c2 = v_loadu(cos + i + 2 * GLINT__W);                     \
            glint__vf c3 = v_loadu(cos + i + 3 * GLINT__W);                     \
            c0 = glint__eval_##name(c0, p);                                     \
            c1 = glint__eval_##name(c1, p);                                     \
            c2 = glint__eval_##name(c2, p);                                     \
            c3 = glint__eval_##name(c3, p);                                     \
            v_storeu(out + i, c0);                                              \
            v_storeu(out + i + GLINT__W, c1);                                   \
            v_storeu(out + i + 2 * GLINT__W, c2);                               \
            v_storeu(out + i + 3 * GLINT__W, c3);                               \
        }                                                                       \
        for (; i < end; i += GLINT__W)                                          \
            v_storeu(out + i, glint__eval_##name(v_loadu(cos + i), p));         \
        return i;                                                               \
    }

/* The rest (fewer than GLINT__W) through a zero-padded vector, so that
 * every element goes through the same instructions. */
#define GLINT__DEFINE_TAIL(name)                                                \
    static inline void glint__tail_##name(const float *cos, float *out, size_t rest, \
                                          const glint__vparams *p)             \
    {                                                                           \
        float buf[GLINT__W] = {0};                                              \
        memcpy(buf, cos, rest * sizeof *buf);                                   \
        v_storeu(buf, glint__eval_##name(v_loadu(buf), p));                     \
        memcpy(out, buf, rest * sizeof *buf);                                   \
    }

/* The batch loop over one eval function. */
#define GLINT__DEFINE_BATCH_LOOP(name)                                          \
    GLINT__DEFINE_RUN(name)                                                     \
    GLINT__DEFINE_TAIL(name)                                                    \
    static void glint__level_batch_##name(const float *cos, float n, float *out, \
                                          size_t count)                         \
    {                                                                           \
        glint__vparams p = glint__prepare(n);                                   \
        size_t i = glint__run_##name(cos, out, 0, count - count % GLINT__W, &p); \
        if (i < count)                                                          \
            glint__tail_##name(cos + i, out + i, count - i, &p);                \
    }

/* The same loop for kernels with a form for inputs known to lie in [+0, 1]
 * (eval_in01): each four vectors, once loaded, go through it when every c
 * in them is in [+0, 1], that is when their bits as unsigned integers are
 * at most those of 1 (-0, negatives, NaN and c > 1 are all above). Checked
 * in registers, so the inputs are read once; the branch goes the same way
 * for runs of in-range inputs. */
#define GLINT__DEFINE_BATCH_LOOP_IN01(name)                                     \
    GLINT__DEFINE_RUN(name)                                                     \
    GLINT__DEFINE_TAIL(name)                                                    \
    static void glint__level_batch_##name(const float *cos, float n, float *out, \
                                          size_t count)                         \
    {                                                                           \
        glint__vparams p = glint__prepare(n);                                   \
        size_t i = 0;                                                           \
        for (; i + 4 * GLINT__W <= count; i += 4 * GLINT__W) {                  \
            glint__vf c0 = v_loadu(cos + i), c1 = v_loadu(cos + i + GLINT__W);  \
            glint__vf c2 = v_loadu(cos + i + 2 * GLINT__W);                     \
            glint__vf c3 = v_loadu(cos + i + 3 * GLINT__W);                     \
            glint__vi m = vi_maxu(vi_maxu(v_as_int(c0), v_as_int(c1)),          \
                                  vi_maxu(v_as_int(c2), v_as_int(c3)));         \
            if (__builtin_expect(vi_all_le(m, 0x3F800000u), 1)) {               \
                c0 = glint__eval_in01_##name(c0, &p);                           \
                c1 = glint__eval_in01_##name(c1, &p);                           \
                c2 = glint__eval_in01_##name(c2, &p);                           \
                c3 = glint__eval_in01_##name(c3, &p);                           \
            } else {                                                            \
                c0 = glint__eval_##name(c0, &p);                                \
                c1 = glint__eval_##name(c1, &p);                                \
                c2 = glint__eval_##name(c2, &p);                                \
                c3 = glint__eval_##name(c3, &p);                                \
            }                                                                   \
            v_storeu(out + i, c0);                                              \
            v_storeu(out + i + GLINT__W, c1);                                   \
            v_storeu(out + i + 2 * GLINT__W, c2);                               \
            v_storeu(out + i + 3 * GLINT__W, c3);                               \
        }                                                                       \
        i = glint__run_##name(cos, out, i, count - count % GLINT__W, &p);       \
        if (i < count)                                                          \
            glint__tail_##name(cos + i, out + i, count - i, &p);                \
    }

/* The exact forms, each kernel between its domain halves. Most take both
 * halves as above. The rational kernels give +0 at x = +0 (for n > 0), so
 * every c <= 0 may give +0 whatever the kernel made of it: they clamp from
 * above alone (min(c, 1), which also gives 1 for NaN) and v_domain_pos then
 * replaces the lanes with c <= 0 and NaN. Lanes with c > 0 see the same x,
 * hence the same bits, as under the full clamp; the others see +0 or c
 * (one operation instead of four at AVX-512, VFIXUPIMMPS). And their inputs
 * in [+0, 1] skip both halves: there the clamp is the identity and the
 * kernel already gives every rule's answer (+0 at +0). */
#define GLINT__EXACT_CLAMPED(fname)                                             \
    static inline glint__vf glint__eval_##fname(glint__vf c, const glint__vparams *p) \
    {                                                                           \
        return glint__domain_finish(glint__k_##fname(glint__clamp01(c), p), c); \
    }                                                                           \
    GLINT__DEFINE_BATCH_LOOP(fname)
#define GLINT__EXACT_POS(fname)                                                 \
    static inline glint__vf glint__eval_##fname(glint__vf c, const glint__vparams *p) \
    {                                                                           \
        return v_domain_pos(glint__k_##fname(v_min(c, v_set1(1.0f)), p), c);   \
    }                                                                           \
    static inline glint__vf glint__eval_in01_##fname(glint__vf c,               \
                                                     const glint__vparams *p)   \
    {                                                                           \
        return glint__k_##fname(c, p);                                          \
    }                                                                           \
    GLINT__DEFINE_BATCH_LOOP_IN01(fname)
/* Which of the two each kernel row takes; a kernel row without its line is
 * a compile error. */
#define GLINT__EXACT_phong GLINT__EXACT_CLAMPED
#define GLINT__EXACT_sg GLINT__EXACT_CLAMPED
#define GLINT__EXACT_schlick GLINT__EXACT_POS
#define GLINT__EXACT_schlick_mod GLINT__EXACT_POS
#define GLINT__EXACT_schlick2 GLINT__EXACT_POS

#define GLINT__DEFINE_LEVEL(ID, fname, ...) GLINT__EXACT_##fname(fname)
GLINT__MODELS(GLINT__DEFINE_LEVEL)
#undef GLINT__DEFINE_LEVEL

const glint__batch_table GLINT__LEVEL_TABLE = {
#define GLINT__ENTRY(ID, fname, ...) [ID] = glint__level_batch_##fname,
    GLINT__MODELS(GLINT__ENTRY)
#undef GLINT__ENTRY
};

#ifdef GLINT__FAST_TABLE
#include "kernels_fast.inc"
#endif
