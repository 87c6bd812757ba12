/* Every exported shader function run value by value on lavapipe and
 * compared with glint's f32 (check.h); the bound from the language's
 * precision rules, derived in docs/SHADERS.md. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../shader/sink.h"
#include "check.h"
#include "../formula/program.h"
#include "gpu.h"
#include "webgpu.h"
#ifdef GLINT_HAVE_GPU
#include "lavapipe.h"
#include "spirv.h"
#endif

const float glint_shader_check_exponents[GLINT_SHADER_CHECK_EXPONENTS] = {1.0f, 10.0f, 100.0f,
                                                                          1000.0f};

/* ---- the bound: the language's precision rules through the formula's tree ---- */

/* What a language's specification promises of the operations glint's
 * formulas use (docs/SHADERS.md, "The bound"). + - * are correctly
 * rounded everywhere; abs, min, max, clamp and select are exact. */
typedef struct precision {
    double div_ulp;        /* x / y, for |y| in [2^-126, 2^126] */
    double exp_ulp, exp_x; /* exp, exp2: exp_ulp + exp_x |x| ULP */
    double log_ulp;        /* log, log2 outside [0.5, 2] */
    double log_abs;        /* inside [0.5, 2], absolute */
    double rsqrt_ulp;      /* inversesqrt; sqrt is 1 / inversesqrt(x) */
    double atan2_ulp;      /* acos is atan2(sqrt(1 - x x), x) */
} precision;

/* Vulkan's "Precision and Operation of SPIR-V Instructions" (GLSL and
 * HLSL through SPIR-V) and WGSL's "Floating Point Accuracy" (f32): today
 * the same numbers, stated apart so that either can change. Both let an
 * implementation flush subnormals, and assume no NaN. */
static const precision vulkan_rules = {2.5, 3.0, 2.0, 3.0, 0x1p-21, 2.0, 4096.0};
static const precision wgsl_rules = {2.5, 3.0, 2.0, 3.0, 0x1p-21, 2.0, 4096.0};

static const precision *rules_of(glint_shader_lang lang)
{
    return lang == GLINT_SHADER_WGSL ? &wgsl_rules : &vulkan_rules;
}

/* A value, how far the shader's may be from it, whether it is a constant
 * of the shader (depends on neither c nor n), and for a comparison
 * whether its operands are within their errors of each other (it may go
 * either way). */
typedef struct ve {
    double v, e;
    int fixed, ambiguous;
} ve;

static const double flt_min = 0x1p-126;
static const double glint__ln2 = 0.693147180559945309417232121458176568;

static ve mk(double v, double e)
{
    return (ve){v, isnan(e) ? INFINITY : e, 0, 0};
}

/* One ULP of a float of magnitude |x| (2^-149 below FLT_MIN). */
static double ulp32(double x)
{
    x = fabs(x);
    if (isinf(x))
        return INFINITY;
    if (!(x >= flt_min))
        return 0x1p-149;
    int e;
    frexp(x, &e);
    return ldexp(1.0, e - 24);
}

/* An operation's own error: k ULP of its result, at the magnitude its
 * operands' error could give it, and a result that could be subnormal
 * flushed to 0 (both languages let a driver flush; lavapipe and
 * SwiftShader do). */
static double own(double v, double e, double k)
{
    return k * ulp32(fabs(v) + e) + (fabs(v) - e < 0x1p-125 ? flt_min : 0.0);
}

typedef struct walk {
    const precision *p;
    const glint_model *m;
    const glint_formula *f;
    double c, n, en;
    ve param[GLINT_FORMULA_MAX_PARAMS];
    int param_state[GLINT_FORMULA_MAX_PARAMS]; /* 0 not yet, 1 being made, 2 done */
    ve node[GLINT_FORMULA_MAX_NODES];
} walk;

static ve tree(walk *w, const glint_formula *f);

static ve param_value(walk *w, int i)
{
    if (i < 0 || (size_t)i >= w->m->param_count || w->param_state[i] == 1)
        return mk(NAN, INFINITY);
    if (w->param_state[i] == 2)
        return w->param[i];
    w->param_state[i] = 1;
    const glint_formula *pf = glint_model_param_formula(w->m, (size_t)i);
    ve r;
    if (pf) {
        r = tree(w, pf);
    } else {
        double v = w->m->params[i].value;
        r = mk(v, fabs(v - (double)(float)v)); /* a float constant */
        r.fixed = 1;
    }
    w->param[i] = r;
    w->param_state[i] = 2;
    return r;
}

/* sqrt: 1 / inversesqrt(u), inversesqrt rsqrt_ulp ULP (relative at most
 * that times 2^-23), the division div_ulp. */
static ve rule_sqrt(const precision *p, ve u)
{
    if (!(u.v >= 0))
        return mk(NAN, INFINITY);
    double v = sqrt(u.v);
    if (u.v == 0.0 && u.e == 0.0)
        return mk(0.0, 0.0);
    double lo = u.v - u.e > 0 ? sqrt(u.v - u.e) : 0.0;
    double e = fmax(sqrt(u.v + u.e) - v, v - lo);
    double rel = p->rsqrt_ulp * 0x1p-23 / (1.0 - p->rsqrt_ulp * 0x1p-23);
    e += (v + e) * rel;
    return mk(v, e + own(v, e, p->div_ulp));
}

/* pow(x, y): exp2(y * log2(x)), each with its rule and the product
 * correctly rounded. */
static ve rule_pow(const precision *p, ve x, ve y)
{
    double v = pow(x.v, y.v);
    if (y.fixed && y.v == 0.0)
        return mk(1.0, 0.0);
    if (!(x.v >= 0))
        return mk(v, INFINITY); /* undefined */
    if (x.v - x.e <= flt_min) { /* a base at or near 0: the result is in [0, its largest] */
        if (!(y.v - y.e > 0))
            return mk(v, INFINITY);
        double hi = fmax(pow(x.v + x.e + flt_min, y.v - y.e), pow(x.v + x.e + flt_min, y.v + y.e));
        return mk(v, fmax(v, hi - v) * (1 + 0x1p-20) + own(v, hi, p->exp_ulp));
    }
    double l = log2(x.v);
    double el = log2(x.v) - log2(x.v - x.e); /* the steeper side of log2 */
    el += (x.v >= 0.5 && x.v <= 2.0) ? p->log_abs : p->log_ulp * ulp32(fabs(l) + el);
    double t = y.v * l;
    double et = fabs(y.v) * el + fabs(l) * y.e + y.e * el;
    et += 0.5 * ulp32(fabs(t) + et);
    double er = v * expm1(et * glint__ln2);
    return mk(v, er + own(v, er, p->exp_ulp + p->exp_x * (fabs(t) + et)));
}

/* x^k by binary powering, as the emitter writes a whole power: squarings
 * and products, each correctly rounded. */
static ve whole_power(ve x, int k)
{
    int squares = 0, products = -1;
    for (int kk = k; kk; kk >>= 1) {
        if (kk > 1)
            squares++;
        products += kk & 1;
    }
    int ops = squares + products;
    double v = pow(x.v, k);
    if (x.v == 0.0)
        return mk(v, pow(x.e, k) * (1.0 + ldexp((double)ops, -23)) + ops * flt_min);
    double r = x.e / fabs(x.v);
    double e = fabs(v) * (pow(1.0 + r, k) * pow(1.0 + 0x1p-24, ops) - 1.0);
    return mk(v, e + (fabs(v) - e < 0x1p-125 ? ops * flt_min : 0.0));
}

/* A power as shader.c emits it: a whole literal exponent in 2..32 as
 * products; a constant whole exponent as pow of the base's magnitude (its
 * sign back for an odd one, 1 / that for a negative one) where the base
 * can be negative, pow(x, k) where it cannot (the larger bound of the
 * two); any other as pow. */
static ve node_pow(const precision *p, const glint_formula *f, int i, ve a, ve b)
{
    double k = glint__formula_whole_power(f, i);
    if (k != 0)
        return whole_power(a, (int)k);
    if (b.fixed && b.v == 0.0)
        return mk(1.0, 0.0);
    if (!(b.fixed && b.v == floor(b.v) && isfinite(b.v)))
        return rule_pow(p, a, b);
    ve mag = rule_pow(p, mk(fabs(a.v), a.e), mk(fabs(b.v), 0));
    if (b.v < 0) {
        double q = 1.0 / mag.v, lo = mag.v - mag.e;
        ve direct = rule_pow(p, mk(fabs(a.v), a.e), b);
        mag = lo >= flt_min ? mk(q, fmax(mag.e / (mag.v * lo) + own(q, 0, p->div_ulp), direct.e))
                            : mk(q, INFINITY);
    }
    return mk(a.v < 0.0 && fmod(b.v, 2.0) != 0.0 ? -mag.v : mag.v, mag.e);
}

static ve node_value(walk *w, const glint_formula *f, int k)
{
    const precision *p = w->p;
    const glint_formula_node *nd = &f->node[k];
    const ve none = mk(NAN, INFINITY);
    const ve a = nd->arg[0] >= 0 ? w->node[nd->arg[0]] : none;
    const ve b = nd->arg[1] >= 0 ? w->node[nd->arg[1]] : none;
    const ve d = nd->arg[2] >= 0 ? w->node[nd->arg[2]] : none;
    double v;
    switch (nd->op) {
    case GLINT_F_NUMBER: {
        ve r = mk(nd->value, fabs(nd->value - (double)(float)nd->value));
        r.fixed = 1;
        return r;
    }
    case GLINT_F_COS: return mk(w->c, w->c < flt_min ? w->c : 0.0); /* a subnormal c flushed */
    case GLINT_F_EXPONENT: return mk(w->n, w->en);
    case GLINT_F_PARAM: return param_value(w, nd->arg[0]);
    case GLINT_F_NEG: return (ve){-a.v, a.e, a.fixed, 0};
    case GLINT_F_ABS: return (ve){fabs(a.v), a.e, a.fixed, 0};
    case GLINT_F_ADD:
    case GLINT_F_SUB:
        v = nd->op == GLINT_F_ADD ? a.v + b.v : a.v - b.v;
        return mk(v, a.e + b.e + own(v, a.e + b.e, 0.5));
    case GLINT_F_MUL: {
        v = a.v * b.v;
        double e = fabs(a.v) * b.e + fabs(b.v) * a.e + a.e * b.e;
        return mk(v, e + own(v, e, 0.5));
    }
    case GLINT_F_DIV: {
        v = a.v / b.v;
        double lo = fabs(b.v) - b.e;
        if (!(lo >= flt_min) || fabs(b.v) + b.e > 0x1p126)
            return mk(v, INFINITY); /* the rule holds for |y| in [2^-126, 2^126] only */
        double e = (a.e + fabs(v) * b.e) / lo;
        return mk(v, e + own(v, e, p->div_ulp));
    }
    case GLINT_F_POW: return node_pow(p, f, k, a, b);
    case GLINT_F_LT:
    case GLINT_F_LE:
    case GLINT_F_GT:
    case GLINT_F_GE: {
        int t = nd->op == GLINT_F_LT   ? a.v < b.v
                : nd->op == GLINT_F_LE ? a.v <= b.v
                : nd->op == GLINT_F_GT ? a.v > b.v
                                       : a.v >= b.v;
        ve r = mk(t ? 1.0 : 0.0, 0.0);
        r.ambiguous = fabs(a.v - b.v) <= a.e + b.e;
        if (r.ambiguous) /* as a number: either 0 or 1 */
            r.e = 1.0;
        return r;
    }
    case GLINT_F_SELECT: {
        const glint_formula_node *cn = &f->node[nd->arg[0]];
        int cmp = cn->op == GLINT_F_LT || cn->op == GLINT_F_LE || cn->op == GLINT_F_GT ||
                  cn->op == GLINT_F_GE;
        int either = cmp ? a.ambiguous : fabs(a.v) <= a.e; /* the test as (x != 0.0) */
        ve t = a.v != 0.0 ? b : d, o = a.v != 0.0 ? d : b;
        ve r = mk(t.v, t.e);
        if (either)
            r.e = fmax(t.e, fabs(o.v - t.v) + o.e);
        return r;
    }
    case GLINT_F_EXP:
    case GLINT_F_EXP2: {
        int two = nd->op == GLINT_F_EXP2;
        v = two ? exp2(a.v) : exp(a.v);
        double e = v * expm1(two ? a.e * glint__ln2 : a.e);
        return mk(v, e + own(v, e, p->exp_ulp + p->exp_x * (fabs(a.v) + a.e)));
    }
    case GLINT_F_LOG:
    case GLINT_F_LOG2: {
        int two = nd->op == GLINT_F_LOG2;
        v = two ? log2(a.v) : log(a.v);
        if (!(a.v - a.e > 0.0))
            return mk(v, INFINITY);
        double e = -log1p(-a.e / a.v) * (two ? 1.0 / glint__ln2 : 1.0);
        e += (a.v - a.e >= 0.5 && a.v + a.e <= 2.0) ? p->log_abs
                                                    : p->log_ulp * ulp32(fabs(v) + e) +
                                                          (a.v + a.e >= 0.5 && a.v - a.e <= 2.0
                                                               ? p->log_abs
                                                               : 0.0);
        return mk(v, e);
    }
    case GLINT_F_SQRT: return rule_sqrt(p, a);
    case GLINT_F_ACOS: {
        /* atan2(sqrt(1 - x x), x): the sqrt's error through atan2 (whose
         * slope is at most 1 / hypot of its operands), then atan2's own */
        double x = a.v, m2 = x * x;
        double em2 = 2.0 * fabs(x) * a.e + a.e * a.e;
        ve u = mk(1.0 - m2, em2 + own(m2, em2, 0.5));
        u.e += own(u.v, u.e, 0.5);
        ve s = rule_sqrt(p, u);
        v = acos(x);
        double r = hypot(s.v, x) - s.e - a.e;
        double e = (s.e + a.e) / fmax(r, 0.5);
        return mk(v, e + own(v, e, p->atan2_ulp));
    }
    case GLINT_F_MIN:
    case GLINT_F_MAX: {
        int first = nd->op == GLINT_F_MIN ? a.v < b.v : a.v > b.v;
        return mk(first ? a.v : b.v, fmax(a.e, b.e));
    }
    case GLINT_F_CLAMP: {
        double lo = a.v > b.v ? a.v : b.v;
        return mk(lo < d.v ? lo : d.v, fmax(a.e, fmax(b.e, d.e)));
    }
    case GLINT_F_OP_COUNT: break;
    }
    return none;
}

/* Nodes come after their arguments: one pass, the constants marked. A
 * parameter's definition is a tree of its own, walked in a copy of the
 * scratch (definitions are small; the model's nodes are kept). */
static ve tree(walk *w, const glint_formula *f)
{
    if (f != w->f) {
        walk *inner = malloc(sizeof *inner);
        if (!inner)
            return mk(NAN, INFINITY);
        *inner = *w;
        inner->f = f;
        ve r = tree(inner, f);
        memcpy(w->param, inner->param, sizeof w->param);
        memcpy(w->param_state, inner->param_state, sizeof w->param_state);
        free(inner);
        return r;
    }
    for (int k = 0; k < f->count; k++) {
        const glint_formula_node *nd = &f->node[k];
        ve r = node_value(w, f, k);
        if (nd->op != GLINT_F_NUMBER && nd->op != GLINT_F_PARAM && nd->op != GLINT_F_COS &&
            nd->op != GLINT_F_EXPONENT)
            r.fixed = (nd->arg[0] < 0 || w->node[nd->arg[0]].fixed) &&
                      (nd->arg[1] < 0 || w->node[nd->arg[1]].fixed) &&
                      (nd->arg[2] < 0 || w->node[nd->arg[2]].fixed);
        w->node[k] = r;
    }
    return w->node[f->root];
}

/* The allowance with w's scratch; parameters (defined in n alone) kept
 * while n and the model stay the same. */
static double allowance_with(walk *w, const glint_model *m, double c, double n)
{
    double n_eff = n, en = 0.0;
    const glint_model *base = glint_model_scaled_base(m);
    if (base) { /* base(c, s n), s n a float product */
        double s = m->param_count ? m->params[0].value : 1.0;
        double sf = (double)(float)s;
        n_eff = s * n;
        en = fabs(sf * n - n_eff) + own(sf * n, 0.0, 0.5);
        m = base;
    }
    const glint_formula *f = glint_model_formula(m);
    if (!f)
        return NAN;
    if (w->m != m || w->n != n_eff || w->f != f)
        memset(w->param_state, 0, sizeof w->param_state);
    w->m = m;
    w->f = f;
    w->c = c < 0 ? 0 : c > 1 ? 1 : c;
    w->n = n_eff;
    w->en = en;
    return tree(w, f).e;
}

double glint_shader_check_allowance(const glint_model *m, glint_shader_lang lang, double c,
                                    double n)
{
    if (!m)
        return NAN;
    walk *w = calloc(1, sizeof *w);
    if (!w)
        return NAN;
    w->p = rules_of(lang);
    double e = allowance_with(w, m, c, n);
    free(w);
    return e;
}

/* ---- the harnesses: the function as a compute shader ---- */

/* What s holds, or NULL (and nothing kept) when a write failed. */
static char *sink_text(glint__sink *s)
{
    if (s->failed) {
        free(s->buf);
        return NULL;
    }
    return s->buf;
}

char *glint_shader_check_hlsl_harness(const char *function_source, const char *function_name)
{
    glint__sink s = {0};
    glint__sink_put(&s,
                    "// glint shader --check: %s, one evaluation a lane\n"
                    "[[vk::binding(0, 0)]] StructuredBuffer<float> glint_cs;\n"
                    "[[vk::binding(1, 0)]] RWStructuredBuffer<float> glint_rs;\n"
                    "struct glint_push_t { float n; };\n"
                    "[[vk::push_constant]] ConstantBuffer<glint_push_t> glint_u;\n\n"
                    "%s\n"
                    "[numthreads(64, 1, 1)]\n"
                    "void main(uint3 id : SV_DispatchThreadID)\n{\n"
                    "    glint_rs[id.x] = %s(glint_cs[id.x], glint_u.n);\n"
                    "}\n",
                    function_name, function_source, function_name);
    return sink_text(&s);
}

char *glint_shader_check_wgsl_harness(const char *function_source, const char *function_name)
{
    glint__sink s = {0};
    glint__sink_put(&s,
                    "// glint shader --check: %s, one evaluation a lane\n"
                    "%s\n"
                    "@group(0) @binding(0) var<storage, read> glint_cs: array<f32>;\n"
                    "@group(0) @binding(1) var<storage, read_write> glint_rs: array<f32>;\n"
                    "@group(0) @binding(2) var<uniform> glint_n: vec4<f32>;\n\n"
                    "@compute @workgroup_size(64)\n"
                    "fn glint_main(@builtin(global_invocation_id) id: vec3<u32>) {\n"
                    "    let i = id.x + id.y * 65535u * 64u;\n"
                    "    if (i < arrayLength(&glint_cs)) {\n"
                    "        glint_rs[i] = %s(glint_cs[i], glint_n.x);\n"
                    "    }\n"
                    "}\n",
                    function_name, function_source, function_name);
    return sink_text(&s);
}

int glint_shader_check_available(glint_shader_lang lang, char *why, size_t size)
{
    char path[4096];
    if (lang == GLINT_SHADER_WGSL) {
        if (glint__webgpu_browser(path, sizeof path) == 0) {
            snprintf(why, size, "%s", "");
            return 1;
        }
    } else {
#ifdef GLINT_HAVE_GPU
        if (glint__lavapipe_driver_file(path, sizeof path) == 0) {
            snprintf(why, size, "%s", "");
            return 1;
        }
#else
        snprintf(path, sizeof path, "%s", GLINT__NO_GPU_COMPILER);
#endif
    }
    if (size) { /* the reason, cut to what why holds */
        size_t len = strlen(path) < size - 1 ? strlen(path) : size - 1;
        memcpy(why, path, len);
        why[len] = '\0';
    }
    return 0;
}

void glint_shader_check_free(glint_shader_check_report *r)
{
    if (!r)
        return;
    free(r->rows);
    free(r);
}

/* ---- the values ---- */

static float from_bits(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static uint32_t to_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

/* The domain's edges: -0, negatives, subnormals, the smallest normals, 1,
 * above 1, infinities, NaNs (these last two not for WGSL, which lets an
 * implementation assume there are none). */
static const uint32_t edges[] = {
    0x80000000u, 0x80000001u, 0x807fffffu, 0x80800000u, 0xbf000000u, 0xbf800000u, 0xff7fffffu,
    0xff800000u, 0x00000000u, 0x00000001u, 0x00000002u, 0x003fffffu, 0x007fffffu, 0x00800000u,
    0x00800001u, 0x3f7fffffu, 0x3f800000u, 0x3f800001u, 0x3f800002u, 0x40000000u, 0x7149f2cau,
    0x7f7fffffu, 0x7f800000u, 0x7fc00000u, 0xffc00000u, 0x7f800001u, 0x7fffffffu};

/* The dense c: every stride-th bit pattern in [0, 1], each moved within
 * its stride (so that low bits vary), then the edges (with infinities and
 * NaNs when finite_only is 0), padded with 0.5 to a whole workgroup;
 * *used: the values that count. */
static float *make_values(unsigned stride, int finite_only, size_t *count, size_t *used)
{
    const uint32_t one = 0x3f800000u;
    size_t dense = one / stride + 1;
    size_t n = dense + sizeof edges / sizeof edges[0];
    size_t padded = (n + 63) / 64 * 64;
    float *v = malloc(padded * sizeof *v);
    if (!v)
        return NULL;
    for (size_t i = 0; i < dense; i++) {
        uint32_t jitter = stride > 1 ? (uint32_t)((i * 2654435761u) >> 7) % stride : 0;
        uint64_t b = (uint64_t)i * stride + jitter;
        v[i] = from_bits(b > one ? one : (uint32_t)b);
    }
    n = dense;
    for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
        if (!finite_only || (edges[i] & 0x7f800000u) != 0x7f800000u)
            v[n++] = from_bits(edges[i]);
    for (size_t i = n; i < padded; i++)
        v[i] = 0.5f;
    *count = padded;
    *used = n;
    return v;
}

/* Distance in float bit patterns, -0 and 0 the same. */
static double ulp_distance(float a, float b)
{
    int64_t x = to_bits(a), y = to_bits(b);
    x = x & 0x80000000u ? -(x & 0x7fffffff) : x;
    y = y & 0x80000000u ? -(y & 0x7fffffff) : y;
    return (double)llabs(x - y);
}

/* One row from the shader's results and glint's, c in [0, 1] against the
 * bound, the rest against the rules. */
static void judge(const float *c, size_t used, const float *got, const float *want,
                  const double *bound, glint_shader_check_row *row)
{
    row->nan_ok = row->negative_ok = row->above_ok = 1;
    row->worst_use = 0;
    row->max_ulp = row->max_abs = -1;
    float at_one = NAN;
    for (size_t i = 0; i < used; i++)
        if (to_bits(c[i]) == 0x3f800000u)
            at_one = got[i];
    for (size_t i = 0; i < used; i++) {
        float x = c[i], s = got[i], g = want[i];
        if (isnan(x)) {
            row->nan_ok &= isnan(s) != 0;
            continue;
        }
        if (x < 0) {
            row->negative_ok &= s == 0.0f;
            continue;
        }
        if (x > 1) {
            row->above_ok &= to_bits(s) == to_bits(at_one) || (isnan(s) && isnan(at_one));
            continue;
        }
        double d, abs_err;
        if (isnan(s) || isnan(g)) {
            d = isnan(s) && isnan(g) ? 0 : INFINITY;
            abs_err = d;
        } else {
            d = ulp_distance(s, g);
            abs_err = fabs((double)s - (double)g);
        }
        double use = abs_err == 0 ? 0 : abs_err / bound[i];
        if (!(use <= 1.0)) {
            if (!row->over)
                row->over_c = x;
            row->over++;
        }
        /* a subnormal result flushed to 0 (both languages allow it) is no
         * distance in ULP: its error is in max_abs, and within the bound */
        if (fabsf(g) < FLT_MIN && fabsf(s) < FLT_MIN)
            d = 0, use = use <= 1.0 ? 0 : use;
        if (use > row->worst_use || isnan(use))
            row->worst_use = isnan(use) ? INFINITY : use;
        if (d > row->max_ulp) {
            row->max_ulp = d;
            row->worst_c = x;
            row->got = s;
            row->want = g;
            row->bound_ulp = bound[i] / ulp32(g);
        }
        if (abs_err > row->max_abs)
            row->max_abs = abs_err;
    }
    /* both languages let a driver assume no NaN: a NaN lost is reported,
     * not failed */
    row->pass = row->over == 0 && row->negative_ok && row->above_ok;
}

/* glint's f32 and the bound on |shader - f32|: the derived allowance plus
 * glint's own distance from its f64 form, the f64 form's error a 2^-20
 * margin. */
static void reference(const glint_model *m, float n, const float *c, size_t used, float *want,
                      double *bound, double *scratch, walk *w)
{
    m->batch(m, c, n, want, used);
    for (size_t i = 0; i < used; i++)
        scratch[i] = c[i] < 0 ? 0 : c[i] > 1 ? 1 : (double)c[i];
    glint_model_batch_f64(m, scratch, (double)n, scratch, used);
    for (size_t i = 0; i < used; i++) {
        if (!(c[i] >= 0 && c[i] <= 1)) {
            bound[i] = 0;
            continue;
        }
        double a = allowance_with(w, m, (double)c[i], (double)n);
        double own_error = fabs((double)want[i] - scratch[i]);
        bound[i] = (a + own_error) * (1 + 0x1p-20);
    }
}

static const char *lang_name(glint_shader_lang l)
{
    return l == GLINT_SHADER_HLSL ? "HLSL" : l == GLINT_SHADER_WGSL ? "WGSL" : "GLSL";
}

/* The model's function in one language inside its compute harness
 * (malloc'ed), the request's edit applied. */
static glint_result harness_of(const glint_shader_check_request *rq, const glint_model *m,
                               glint_shader_lang lang, char **out, glint_error *err)
{
    char *src = NULL, name[96];
    *out = NULL;
    glint_result rc = glint_shader_emit(m, lang, 0, &src, err);
    if (rc != GLINT_OK)
        return rc;
    if (rq->edit) {
        char *edited = rq->edit(src, rq->edit_ctx);
        free(src);
        if (!(src = edited))
            return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    glint_shader_function_name(m, name, sizeof name);
    *out = lang == GLINT_SHADER_HLSL   ? glint_shader_check_hlsl_harness(src, name)
           : lang == GLINT_SHADER_WGSL ? glint_shader_check_wgsl_harness(src, name)
                                       : glint_gpu_harness(src, name, 1);
    free(src);
    return *out ? GLINT_OK : glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
}

#ifdef GLINT_HAVE_GPU
/* The model's GLSL or HLSL, compiled to SPIR-V. */
static glint_result compile_model(const glint_shader_check_request *rq, const glint_model *m,
                                  glint_shader_lang lang, glint__spirv *out, glint_error *err)
{
    char *harness;
    glint_result rc = harness_of(rq, m, lang, &harness, err);
    if (rc != GLINT_OK)
        return rc;
    if (lang == GLINT_SHADER_HLSL) {
        rc = glint__spirv_compile_hlsl(harness, out, err);
    } else {
        const char *sources[1] = {harness};
        int stages[1] = {GLINT__SPIRV_COMPUTE};
        rc = glint__spirv_compile(sources, stages, 1, out, err);
    }
    free(harness);
    if (rc != GLINT_OK) {
        char why[sizeof err->message];
        snprintf(why, sizeof why, "%s", err->message);
        glint__fail(err, rc, "%s of %s: %s", lang_name(lang), m->name, why);
    }
    return rc;
}
#endif

/* One model's Vulkan languages (GLSL, HLSL: vk of them, their indices in
 * rq->langs in which[]) on lavapipe: got[(v * K + k) * count + i]. */
static glint_result run_vulkan(const glint_shader_check_request *rq, const glint_model *m,
                               const size_t *which, size_t vk, const float *c, size_t count,
                               float *got, char *driver, size_t driver_size, glint_error *err)
{
#ifdef GLINT_HAVE_GPU
    glint__spirv spv[2] = {{0}};
    glint_result rc = GLINT_OK;
    for (size_t l = 0; l < vk && rc == GLINT_OK; l++)
        rc = compile_model(rq, m, rq->langs[which[l]], &spv[l], err);
    if (rc == GLINT_OK)
        rc = glint__lavapipe_run(spv, vk, c, count, glint_shader_check_exponents,
                                 GLINT_SHADER_CHECK_EXPONENTS, got, driver, driver_size, err);
    for (size_t l = 0; l < vk; l++)
        free(spv[l].code);
    return rc;
#else
    (void)rq, (void)m, (void)which, (void)vk, (void)c, (void)count, (void)got, (void)driver,
        (void)driver_size;
    return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", GLINT__NO_GPU_COMPILER);
#endif
}

/* One model's WGSL on the open WebGPU: got[k * count + i]. */
static glint_result run_wgsl(const glint_shader_check_request *rq, const glint_model *m,
                             glint__webgpu *web, float *got, glint_error *err)
{
    char *harness;
    glint_result rc = harness_of(rq, m, GLINT_SHADER_WGSL, &harness, err);
    if (rc != GLINT_OK)
        return rc;
    rc = glint__webgpu_run(web, harness, glint_shader_check_exponents,
                           GLINT_SHADER_CHECK_EXPONENTS, got, err);
    free(harness);
    return rc;
}

/* The values a runner sends, glint's answers and the bound for them. */
typedef struct value_set {
    float *c;
    size_t count, used;
    float *want;
    double *bound, *scratch;
} value_set;

static int value_set_make(value_set *v, unsigned stride, int finite_only)
{
    memset(v, 0, sizeof *v);
    if (!(v->c = make_values(stride, finite_only, &v->count, &v->used)))
        return -1;
    v->want = malloc(v->count * sizeof *v->want);
    v->bound = malloc(v->count * sizeof *v->bound);
    v->scratch = malloc(v->count * sizeof *v->scratch);
    return v->want && v->bound && v->scratch ? 0 : -1;
}

static void value_set_free(value_set *v)
{
    free(v->c);
    free(v->want);
    free(v->bound);
    free(v->scratch);
}

glint_result glint_shader_check(const glint_shader_check_request *rq,
                                glint_shader_check_report **out, glint_error *err)
{
    *out = NULL;
    if (!rq->model_count || !rq->lang_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no model or no language to check");
    const size_t K = GLINT_SHADER_CHECK_EXPONENTS, L = rq->lang_count, M = rq->model_count;
    size_t vk_which[2], vk = 0, web_lang = L;
    for (size_t l = 0; l < L; l++) {
        glint_shader_lang lang = rq->langs[l];
        if (lang != GLINT_SHADER_GLSL && lang != GLINT_SHADER_HLSL && lang != GLINT_SHADER_WGSL)
            return glint__fail(err, GLINT_ERR_INVALID, "--check runs GLSL, HLSL and WGSL");
        for (size_t j = 0; j < l; j++)
            if (rq->langs[j] == lang)
                return glint__fail(err, GLINT_ERR_INVALID, "%s given twice", lang_name(lang));
        if (lang == GLINT_SHADER_WGSL)
            web_lang = l;
        else
            vk_which[vk++] = l;
        char why[300];
        if (!glint_shader_check_available(lang, why, sizeof why))
            return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", why);
    }
    for (size_t i = 0; i < M; i++) {
        const glint_model *b = glint_model_scaled_base(rq->models[i]);
        if (!glint_model_formula(b ? b : rq->models[i]))
            return glint__fail(err, GLINT_ERR_INVALID, "%s has no formula to export",
                               rq->models[i]->name);
    }
    unsigned stride = rq->stride ? rq->stride : GLINT_SHADER_CHECK_STRIDE;
    value_set vset = {0}, wset = {0}; /* Vulkan's values, WGSL's */
    glint_shader_check_report *r = calloc(1, sizeof *r);
    walk *w = calloc(1, sizeof *w);
    float *got = NULL;
    glint__webgpu *web = NULL;
    glint_result rc = GLINT_OK;
    if (!r || !w || !(r->rows = calloc(L * M * K, sizeof *r->rows)) ||
        (vk && value_set_make(&vset, stride, 0) != 0) ||
        (web_lang < L && value_set_make(&wset, stride, 1) != 0) ||
        !(got = malloc((vk * vset.count + wset.count) * K * sizeof *got))) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    r->row_count = L * M * K;
    r->stride = stride;
    if (web_lang < L) {
        if ((rc = glint__webgpu_open(wset.c, wset.count, &web, err)) != GLINT_OK)
            goto done;
        snprintf(r->driver[1], sizeof r->driver[1], "%s", glint__webgpu_driver(web));
    }
    float *web_got = got + vk * vset.count * K;
    for (size_t i = 0; i < M && rc == GLINT_OK; i++) {
        const glint_model *m = rq->models[i];
        if (vk)
            rc = run_vulkan(rq, m, vk_which, vk, vset.c, vset.count, got, r->driver[0],
                            sizeof r->driver[0], err);
        if (rc == GLINT_OK && web)
            rc = run_wgsl(rq, m, web, web_got, err);
        if (rc != GLINT_OK) {
            char words[sizeof err->message];
            snprintf(words, sizeof words, "%s", err->message);
            glint__fail(err, rc, "%s: %s", m->name, words);
            break;
        }
        for (size_t k = 0; k < K; k++) {
            float n = glint_shader_check_exponents[k];
            for (int set = 0; set < 2; set++) {
                value_set *v = set ? &wset : &vset;
                if (set ? !web : !vk)
                    continue;
                w->p = rules_of(set ? GLINT_SHADER_WGSL : GLINT_SHADER_GLSL);
                w->m = NULL; /* the rules changed: no parameter kept */
                reference(m, n, v->c, v->used, v->want, v->bound, v->scratch, w);
                for (size_t l = 0; l < (set ? 1 : vk); l++) {
                    size_t lang = set ? web_lang : vk_which[l];
                    const float *res = set ? web_got + k * wset.count
                                           : got + (l * K + k) * vset.count;
                    glint_shader_check_row *row = &r->rows[(lang * M + i) * K + k];
                    row->lang = lang;
                    row->model = i;
                    row->n = n;
                    row->values = v->used;
                    judge(v->c, v->used, res, v->want, v->bound, row);
                    r->failed += !row->pass;
                }
            }
        }
        if (rq->progress)
            rq->progress(i + 1, M, rq->progress_ctx);
    }
done:
    glint__webgpu_close(web);
    value_set_free(&vset);
    value_set_free(&wset);
    free(got);
    free(w);
    if (rc != GLINT_OK) {
        glint_shader_check_free(r);
        return rc;
    }
    *out = r;
    return GLINT_OK;
}
