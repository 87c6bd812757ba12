/* Every exported shader function run value by value on lavapipe and
 * compared with glint's f32 (check.h); the bound from Vulkan's precision
 * rules, derived in docs/SHADERS.md. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../shader/sink.h"
#include "check.h"
#include "gpu.h"
#ifdef GLINT_HAVE_GPU
#include "lavapipe.h"
#include "spirv.h"
#endif

const float glint_shader_check_exponents[GLINT_SHADER_CHECK_EXPONENTS] = {1.0f, 10.0f, 100.0f,
                                                                          1000.0f};

/* ---- the bound: Vulkan's precision rules through the formula's tree ---- */

/* A value and how far the shader's may be from it. */
typedef struct ve {
    double v, e;
} ve;

static const double flt_min = 0x1p-126;
static const double glint__ln2 = 0.693147180559945309417232121458176568;

/* One ULP of a float of magnitude |x| (2^-149 below FLT_MIN). */
static double ulp32(double x)
{
    x = fabs(x);
    if (isinf(x))
        return INFINITY;
    if (x < flt_min)
        return 0x1p-149;
    int e;
    frexp(x, &e);
    return ldexp(1.0, e - 24);
}

/* k ULP of the result, and a denormal result flushed to 0 (Vulkan lets a
 * driver flush denormals; lavapipe does). */
static double allow(double v, double k)
{
    return k * ulp32(v) + (fabs(v) < 0x1p-125 ? flt_min : 0.0);
}

typedef struct walk {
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
        return (ve){NAN, INFINITY};
    if (w->param_state[i] == 2)
        return w->param[i];
    w->param_state[i] = 1;
    const glint_formula *pf = glint_model_param_formula(w->m, (size_t)i);
    ve r;
    if (pf) {
        r = tree(w, pf);
    } else {
        double v = w->m->params[i].value;
        r = (ve){v, fabs(v - (double)(float)v)}; /* a float constant */
    }
    w->param[i] = r;
    w->param_state[i] = 2;
    return r;
}

/* sqrt as Vulkan defines it: 1 / inversesqrt(u), inversesqrt 2 ULP, the
 * division 2.5 ULP. */
static ve vk_sqrt(ve u)
{
    if (!(u.v >= 0))
        return (ve){NAN, INFINITY};
    double v = sqrt(u.v);
    if (u.v <= u.e) /* u's error could make it 0 */
        return (ve){v, sqrt(u.v + u.e) * (1 + 0x1p-20) + allow(v, 2.5)};
    double prop = v - sqrt(u.v - u.e);
    double r = 1.0 / v;
    return (ve){v, prop + 2.0 * ulp32(r) * v * v + allow(v, 2.5)};
}

/* pow(x, y) as Vulkan defines it: exp2(y * log2(x)); log2 3 ULP outside
 * [0.5, 2], 2^-21 absolute inside; exp2 3 + 2 |x| ULP. */
static ve vk_pow(ve x, ve y)
{
    double v = pow(x.v, y.v);
    if (x.v < 0 || !(y.v > 0))
        return (ve){v, INFINITY}; /* undefined, or not an exponent glint's forms use */
    if (x.v <= x.e) { /* its error could make the base 0 */
        double hi = x.v + x.e, ylo = y.v - y.e > 0 ? y.v - y.e : 0;
        return (ve){v, fmax(pow(hi, ylo), pow(hi, y.v + y.e)) * (1 + 0x1p-20) + allow(v, 3)};
    }
    double L = log2(x.v);
    double eL = -log2(1.0 - x.e / x.v) +
                (x.v >= 0.5 && x.v <= 2.0 ? 0x1p-21 : 3.0 * ulp32(L));
    double P = y.v * L;
    double eP = fabs(y.v) * eL + fabs(L) * y.e + eL * y.e + allow(P, 0.5);
    return (ve){v, v * expm1(eP * glint__ln2) + allow(v, 3.0 + 2.0 * fabs(P))};
}

static int whole_literal(const glint_formula *f, int k, int *out)
{
    const glint_formula_node *e = &f->node[k];
    if (e->op != GLINT_F_NUMBER || e->value != floor(e->value) || e->value < 0 || e->value > 32)
        return 0;
    *out = (int)e->value;
    return 1;
}

static ve node_value(walk *w, const glint_formula *f, int k)
{
    const glint_formula_node *nd = &f->node[k];
    const ve *a = nd->arg[0] >= 0 ? &w->node[nd->arg[0]] : NULL;
    const ve *b = nd->arg[1] >= 0 ? &w->node[nd->arg[1]] : NULL;
    const ve *c3 = nd->arg[2] >= 0 ? &w->node[nd->arg[2]] : NULL;
    double v;
    switch (nd->op) {
    case GLINT_F_NUMBER: return (ve){nd->value, fabs(nd->value - (double)(float)nd->value)};
    case GLINT_F_COS: return (ve){w->c, w->c < flt_min ? w->c : 0.0}; /* a denormal c flushed */
    case GLINT_F_EXPONENT: return (ve){w->n, w->en};
    case GLINT_F_PARAM: return param_value(w, nd->arg[0]);
    case GLINT_F_NEG: return (ve){-a->v, a->e};
    case GLINT_F_ABS: return (ve){fabs(a->v), a->e};
    case GLINT_F_ADD: v = a->v + b->v; return (ve){v, a->e + b->e + allow(v, 0.5)};
    case GLINT_F_SUB: v = a->v - b->v; return (ve){v, a->e + b->e + allow(v, 0.5)};
    case GLINT_F_MUL:
        v = a->v * b->v;
        return (ve){v, fabs(a->v) * b->e + fabs(b->v) * a->e + a->e * b->e + allow(v, 0.5)};
    case GLINT_F_DIV: {
        v = a->v / b->v;
        double bb = fabs(b->v);
        if (bb <= b->e || bb < flt_min || bb > 0x1p126)
            return (ve){v, INFINITY}; /* 2.5 ULP only for |y| in [2^-126, 2^126] */
        return (ve){v, (a->e + fabs(v) * b->e) / (bb - b->e) + allow(v, 2.5)};
    }
    case GLINT_F_POW: {
        int whole;
        if (whole_literal(f, nd->arg[1], &whole)) { /* multiplications, as emitted */
            double x = fabs(a->v);
            v = pow(a->v, whole);
            if (whole == 0)
                return (ve){1.0, 0.0};
            return (ve){v, pow(x + a->e, whole) - pow(x, whole) +
                               (whole - 1) * allow(v, 0.5) * (1 + 0x1p-20)};
        }
        /* a whole power of a negative base is its magnitude's, with the sign */
        if (a->v < 0 && b->e == 0 && b->v == floor(b->v)) {
            ve r = vk_pow((ve){-a->v, a->e}, *b);
            return (ve){pow(a->v, b->v), r.e};
        }
        return vk_pow(*a, *b);
    }
    case GLINT_F_LT:
    case GLINT_F_LE:
    case GLINT_F_GT:
    case GLINT_F_GE: {
        int t = nd->op == GLINT_F_LT   ? a->v < b->v
                : nd->op == GLINT_F_LE ? a->v <= b->v
                : nd->op == GLINT_F_GT ? a->v > b->v
                                       : a->v >= b->v;
        /* operands within their errors of each other: either answer */
        return (ve){t ? 1.0 : 0.0, fabs(a->v - b->v) <= a->e + b->e ? 1.0 : 0.0};
    }
    case GLINT_F_SELECT: {
        const ve *pick = a->v != 0 ? b : c3, *other = a->v != 0 ? c3 : b;
        if (!(a->e >= fabs(a->v) && a->e > 0))
            return *pick;
        double e = fmax(pick->e, fabs(other->v - pick->v) + other->e);
        return (ve){pick->v, e};
    }
    case GLINT_F_EXP:
        v = exp(a->v);
        return (ve){v, v * expm1(a->e) + allow(v, 3.0 + 2.0 * fabs(a->v))};
    case GLINT_F_EXP2:
        v = exp2(a->v);
        return (ve){v, v * expm1(a->e * glint__ln2) + allow(v, 3.0 + 2.0 * fabs(a->v))};
    case GLINT_F_LOG:
    case GLINT_F_LOG2: {
        double scale = nd->op == GLINT_F_LOG ? 1.0 : 1.0 / glint__ln2;
        v = nd->op == GLINT_F_LOG ? log(a->v) : log2(a->v);
        if (!(a->v > a->e))
            return (ve){v, INFINITY};
        return (ve){v, -log1p(-a->e / a->v) * scale +
                           (a->v >= 0.5 && a->v <= 2.0 ? 0x1p-21 : allow(v, 3.0))};
    }
    case GLINT_F_SQRT: return vk_sqrt(*a);
    case GLINT_F_ACOS: {
        /* Vulkan: inherited from atan2(sqrt(1.0 - x * x), x), atan2 4096 ULP */
        double x = a->v;
        double m2 = x * x;
        ve u = {1.0 - m2, 2.0 * fabs(x) * a->e + a->e * a->e + allow(m2, 0.5)};
        u.e += allow(u.v, 0.5);
        ve s = vk_sqrt(u);
        v = acos(x);
        double r = hypot(s.v, x) - s.e - a->e;
        return (ve){v, (s.e + a->e) / fmax(r, 0.5) + allow(v, 4096.0)};
    }
    case GLINT_F_MIN: v = a->v < b->v ? a->v : b->v; return (ve){v, fmax(a->e, b->e)};
    case GLINT_F_MAX: v = a->v > b->v ? a->v : b->v; return (ve){v, fmax(a->e, b->e)};
    case GLINT_F_CLAMP: {
        double lo = a->v > b->v ? a->v : b->v;
        v = lo < c3->v ? lo : c3->v;
        return (ve){v, fmax(a->e, fmax(b->e, c3->e))};
    }
    case GLINT_F_OP_COUNT: break;
    }
    return (ve){NAN, INFINITY};
}

/* Nodes come after their arguments: one pass. A parameter's definition is
 * a tree of its own, walked into the same scratch after the model's is
 * saved (definitions are small; the model's nodes are kept below). */
static ve tree(walk *w, const glint_formula *f)
{
    if (f != w->f) {
        /* a parameter's definition: its own nodes, in a copy */
        walk *inner = malloc(sizeof *inner);
        if (!inner)
            return (ve){NAN, INFINITY};
        *inner = *w;
        inner->f = f;
        ve r = tree(inner, f);
        memcpy(w->param, inner->param, sizeof w->param);
        memcpy(w->param_state, inner->param_state, sizeof w->param_state);
        free(inner);
        return r;
    }
    for (int k = 0; k < f->count; k++)
        w->node[k] = node_value(w, f, k);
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
        en = fabs(sf * n - n_eff) + allow(sf * n, 0.5);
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

double glint_shader_check_allowance(const glint_model *m, double c, double n)
{
    if (!m)
        return NAN;
    walk *w = calloc(1, sizeof *w);
    if (!w)
        return NAN;
    double e = allowance_with(w, m, c, n);
    free(w);
    return e;
}

/* ---- the harness in HLSL ---- */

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
    if (s.failed) {
        free(s.buf);
        return NULL;
    }
    return s.buf;
}

int glint_shader_check_available(char *why, size_t size)
{
#ifdef GLINT_HAVE_GPU
    char path[4096];
    if (glint__lavapipe_driver_file(path, sizeof path) != 0) {
        /* the reason, cut to what why holds */
        if (size) {
            size_t len = strlen(path) < size - 1 ? strlen(path) : size - 1;
            memcpy(why, path, len);
            why[len] = '\0';
        }
        return 0;
    }
    snprintf(why, size, "%s", "");
    return 1;
#else
    snprintf(why, size, "%s", GLINT__NO_GPU_COMPILER);
    return 0;
#endif
}

void glint_shader_check_free(glint_shader_check_report *r)
{
    if (!r)
        return;
    free(r->rows);
    free(r);
}

#ifndef GLINT_HAVE_GPU

glint_result glint_shader_check(const glint_shader_check_request *rq,
                                glint_shader_check_report **out, glint_error *err)
{
    (void)rq;
    *out = NULL;
    char why[300];
    glint_shader_check_available(why, sizeof why);
    return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", why);
}

#else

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

/* The domain's edges: -0, negatives, denormals, the smallest normals, 1,
 * above 1, infinities, NaNs. */
static const uint32_t edges[] = {
    0x80000000u, 0x80000001u, 0x807fffffu, 0x80800000u, 0xbf000000u, 0xbf800000u, 0xff7fffffu,
    0xff800000u, 0x00000000u, 0x00000001u, 0x00000002u, 0x003fffffu, 0x007fffffu, 0x00800000u,
    0x00800001u, 0x3f7fffffu, 0x3f800000u, 0x3f800001u, 0x3f800002u, 0x40000000u, 0x7149f2cau,
    0x7f7fffffu, 0x7f800000u, 0x7fc00000u, 0xffc00000u, 0x7f800001u, 0x7fffffffu};

/* The dense c: every stride-th bit pattern in [0, 1], each moved within
 * its stride (so that low bits vary), then the edges, padded with 0.5 to
 * a whole workgroup; *used: the values that count. */
static float *make_values(unsigned stride, size_t *count, size_t *used)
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
    for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
        v[dense + i] = from_bits(edges[i]);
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
        /* a denormal result flushed to 0 (Vulkan allows it) is no distance
         * in ULP: its error is in max_abs, and within the bound */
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
    /* Vulkan lets a driver assume no NaN (without SignedZeroInfNanPreserve):
     * a NaN lost is reported, not failed */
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
        double own = fabs((double)want[i] - scratch[i]);
        bound[i] = (a + own) * (1 + 0x1p-20);
    }
}

static const char *lang_name(glint_shader_lang l)
{
    return l == GLINT_SHADER_HLSL ? "HLSL" : "GLSL";
}

/* The model's function in one language, compiled. */
static glint_result compile_model(const glint_shader_check_request *rq, const glint_model *m,
                                  glint_shader_lang lang, glint__spirv *out, glint_error *err)
{
    char *src = NULL, name[96];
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
    char *harness = lang == GLINT_SHADER_HLSL ? glint_shader_check_hlsl_harness(src, name)
                                              : glint_gpu_harness(src, name, 1);
    free(src);
    if (!harness)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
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

glint_result glint_shader_check(const glint_shader_check_request *rq,
                                glint_shader_check_report **out, glint_error *err)
{
    *out = NULL;
    char why[300];
    if (!glint_shader_check_available(why, sizeof why))
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", why);
    if (!rq->model_count || !rq->lang_count)
        return glint__fail(err, GLINT_ERR_INVALID, "no model or no language to check");
    for (size_t l = 0; l < rq->lang_count; l++)
        if (rq->langs[l] != GLINT_SHADER_GLSL && rq->langs[l] != GLINT_SHADER_HLSL)
            return glint__fail(err, GLINT_ERR_INVALID, "--check runs GLSL and HLSL");
    for (size_t i = 0; i < rq->model_count; i++) {
        const glint_model *b = glint_model_scaled_base(rq->models[i]);
        if (!glint_model_formula(b ? b : rq->models[i]))
            return glint__fail(err, GLINT_ERR_INVALID, "%s has no formula to export",
                               rq->models[i]->name);
    }
    unsigned stride = rq->stride ? rq->stride : GLINT_SHADER_CHECK_STRIDE;
    const size_t K = GLINT_SHADER_CHECK_EXPONENTS, L = rq->lang_count, M = rq->model_count;
    size_t count = 0, used = 0;
    float *c = make_values(stride, &count, &used);
    glint_shader_check_report *r = calloc(1, sizeof *r);
    float *got = malloc(L * K * count * sizeof *got);
    float *want = malloc(count * sizeof *want);
    double *bound = malloc(count * sizeof *bound), *scratch = malloc(count * sizeof *scratch);
    glint__spirv *spv = calloc(L, sizeof *spv);
    walk *w = calloc(1, sizeof *w);
    glint_result rc = GLINT_OK;
    if (!c || !r || !got || !want || !bound || !scratch || !spv || !w ||
        !(r->rows = calloc(L * M * K, sizeof *r->rows))) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    r->row_count = L * M * K;
    r->values = used;
    r->stride = stride;
    for (size_t i = 0; i < M && rc == GLINT_OK; i++) {
        const glint_model *m = rq->models[i];
        for (size_t l = 0; l < L && rc == GLINT_OK; l++)
            rc = compile_model(rq, m, rq->langs[l], &spv[l], err);
        if (rc == GLINT_OK)
            rc = glint__lavapipe_run(spv, L, c, count, glint_shader_check_exponents, K, got,
                                     r->driver, sizeof r->driver, err);
        for (size_t l = 0; l < L; l++) {
            free(spv[l].code);
            spv[l] = (glint__spirv){0};
        }
        if (rc != GLINT_OK) {
            char words[sizeof err->message];
            snprintf(words, sizeof words, "%s", err->message);
            glint__fail(err, rc, "%s: %s", m->name, words);
            break;
        }
        for (size_t k = 0; k < K; k++) {
            float n = glint_shader_check_exponents[k];
            reference(m, n, c, used, want, bound, scratch, w);
            for (size_t l = 0; l < L; l++) {
                glint_shader_check_row *row = &r->rows[(l * M + i) * K + k];
                row->lang = l;
                row->model = i;
                row->n = n;
                judge(c, used, got + (l * K + k) * count, want, bound, row);
                r->failed += !row->pass;
            }
        }
        if (rq->progress)
            rq->progress(i + 1, M, rq->progress_ctx);
    }
done:
    free(c);
    free(got);
    free(want);
    free(bound);
    free(scratch);
    free(spv);
    free(w);
    if (rc != GLINT_OK) {
        glint_shader_check_free(r);
        return rc;
    }
    *out = r;
    return GLINT_OK;
}

#endif
