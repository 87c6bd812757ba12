/* What the WGSL execution test (test_wgsl.mjs) compares with: for each c
 * of a file of raw f32 values, glint's f32 result, the formula evaluated
 * in double at that c, and the bound WGSL's precision rules put on the
 * exported function's distance from that double (docs/SHADERS.md, "WGSL").
 *
 *     wgsl_ref MODEL N IN OUT
 *
 * IN: float32 values (native order); OUT: three float64 per value: glint's
 * f32 result, the double value, the bound (inf where the rules give none).
 *
 * The bound is a running error analysis over the formula tree, node by
 * node in double: each node's value v and a bound e on |shader - v|, from
 * its operands' bounds (first order, with the second-order terms kept) and
 * the operation's own accuracy in WGSL (WGSL spec, "Floating Point
 * Accuracy"): + - * correctly rounded; x / y 2.5 ULP (|y| in [2^-126,
 * 2^126]); exp, exp2 3 + 2 |x| ULP; log, log2 3 ULP outside [0.5, 2],
 * absolute 2^-21 inside; pow(x, y) inherited from exp2(y * log2(x));
 * sqrt from 1 / inverseSqrt(x) (2 ULP, then a division); acos from
 * atan2(sqrt(1 - x x), x) (4096 ULP); select, abs, min, max, clamp exact.
 * A result that can be subnormal may be flushed: + FLT_MIN. A comparison
 * whose operands' bounds overlap may go either way: the select's bound
 * covers both branches. Whole powers are the products the emitter writes. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glint/glint.h"
#include "formula/program.h"

typedef struct val {
    double v, e;     /* value, bound on the shader's distance from it */
    int ambiguous;   /* a comparison that may go either way */
    int fixed;       /* depends on neither c nor n: a constant in the shader */
} val;

/* The f32 ULP at magnitude x (2^-149 below FLT_MIN). */
static double ulp32(double x)
{
    x = fabs(x);
    if (!(x >= FLT_MIN))
        return ldexp(1.0, -149);
    if (isinf(x))
        return INFINITY;
    int ex;
    frexp(x, &ex);
    return ldexp(1.0, ex - 24);
}

/* The operation's own error, in ULP of its result (its value with the
 * operands' error bound around it), and the flush of a subnormal result. */
static double own(double v, double e, double ulps)
{
    double r = ulps * ulp32(fabs(v) + e);
    if (fabs(v) - e < FLT_MIN)
        r += FLT_MIN;
    return r;
}

static val mk(double v, double e)
{
    return (val){v, isnan(e) ? INFINITY : e, 0, 0};
}

static val pow_inherited(val x, val y)
{
    if (y.fixed && y.v == 0.0)
        return mk(1.0, 0.0);
    if (x.v - x.e <= FLT_MIN) { /* a base at or near 0: the result is in [0, pow(x + e, y lo)] */
        double hi = pow(x.v + x.e + FLT_MIN, y.v - y.e);
        double v = pow(x.v, y.v);
        return mk(v, fmax(v, hi - v) + FLT_MIN);
    }
    double l = log2(x.v);
    double el = log2(x.v) - log2(x.v - x.e); /* the larger side of log2's slope */
    el += (x.v >= 0.5 && x.v <= 2.0) ? ldexp(1.0, -21) : 3.0 * ulp32(fabs(l) + el);
    double t = y.v * l;
    double et = fabs(y.v) * el + fabs(l) * y.e + y.e * el;
    et += 0.5 * ulp32(fabs(t) + et);
    double r = exp2(t);
    double er = r * (exp2(et) - 1.0);
    return mk(r, er + own(r, er, 3.0 + 2.0 * (fabs(t) + et)));
}

/* x^k by binary powering, as the emitter writes it: squarings and
 * products, each correctly rounded. */
static val whole_power(val x, int k)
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
        return mk(v, pow(x.e, k) * (1.0 + ldexp((double)ops, -23)) + (double)ops * (double)FLT_MIN);
    double r = x.e / fabs(x.v);
    double e = fabs(v) * (pow(1.0 + r, k) * pow(1.0 + ldexp(1.0, -24), ops) - 1.0);
    return mk(v, e + (fabs(v) - e < FLT_MIN ? (double)ops * (double)FLT_MIN : 0.0));
}

static val node_vals(const glint_formula *f, double c, double n, const val *params, val *out);

static val eval_tree(const glint_formula *f, double c, double n, const val *params)
{
    val vals[GLINT_FORMULA_MAX_NODES];
    return node_vals(f, c, n, params, vals);
}

static val node_vals(const glint_formula *f, double c, double n, const val *params, val *out)
{
    for (int i = 0; i < f->count; i++) {
        const glint_formula_node *nd = &f->node[i];
        val a = nd->arg[0] >= 0 ? out[nd->arg[0]] : mk(NAN, 0);
        val b = nd->arg[1] >= 0 ? out[nd->arg[1]] : mk(NAN, 0);
        val d = nd->arg[2] >= 0 ? out[nd->arg[2]] : mk(NAN, 0);
        val r;
        double v;
        switch (nd->op) {
        case GLINT_F_NUMBER: r = mk(nd->value, fabs((double)(float)nd->value - nd->value)); break;
        case GLINT_F_COS: r = mk(c, 0); break;
        case GLINT_F_EXPONENT: r = mk(n, fabs((double)(float)n - n)); break;
        case GLINT_F_PARAM: r = params[nd->arg[0]]; break;
        case GLINT_F_NEG: r = mk(-a.v, a.e); break;
        case GLINT_F_ABS: r = mk(fabs(a.v), a.e); break;
        case GLINT_F_ADD:
        case GLINT_F_SUB:
            v = nd->op == GLINT_F_ADD ? a.v + b.v : a.v - b.v;
            r = mk(v, a.e + b.e + own(v, a.e + b.e, 0.5));
            break;
        case GLINT_F_MUL: {
            v = a.v * b.v;
            double e = fabs(a.v) * b.e + fabs(b.v) * a.e + a.e * b.e;
            r = mk(v, e + own(v, e, 0.5));
            break;
        }
        case GLINT_F_DIV: {
            v = a.v / b.v;
            double lo = fabs(b.v) - b.e;
            if (!(lo >= FLT_MIN) || fabs(b.v) + b.e > 0x1p126) {
                r = mk(v, INFINITY);
                break;
            }
            double e = (a.e + fabs(v) * b.e) / lo;
            r = mk(v, e + own(v, e, 2.5));
            break;
        }
        case GLINT_F_POW: {
            double k = glint__formula_whole_power(f, i);
            if (k != 0)
                r = whole_power(a, (int)k);
            else if (b.fixed && b.v == 1.0)
                r = a;
            else if (b.fixed && b.v == floor(b.v) && isfinite(b.v)) {
                /* a whole constant: pow(abs(x), |k|) with x's sign, and
                 * 1 / that for k < 0, where x can be negative; else pow() */
                val m = pow_inherited(mk(fabs(a.v), a.e), mk(fabs(b.v), 0));
                if (b.v < 0) {
                    double q = 1.0 / m.v, lo = m.v - m.e;
                    val direct = pow_inherited(mk(fabs(a.v), a.e), b);
                    m = lo >= FLT_MIN ? mk(q, fmax(m.e / (m.v * lo) + own(q, 0, 2.5),
                                                   direct.e))
                                      : mk(q, INFINITY);
                }
                r = mk(a.v < 0.0 && fmod(b.v, 2.0) != 0.0 ? -m.v : m.v, m.e);
            } else {
                r = pow_inherited(a, b);
            }
            break;
        }
        case GLINT_F_LT:
        case GLINT_F_LE:
        case GLINT_F_GT:
        case GLINT_F_GE: {
            int t = nd->op == GLINT_F_LT   ? a.v < b.v
                    : nd->op == GLINT_F_LE ? a.v <= b.v
                    : nd->op == GLINT_F_GT ? a.v > b.v
                                           : a.v >= b.v;
            r = mk(t, 0);
            r.ambiguous = fabs(a.v - b.v) <= a.e + b.e;
            if (r.ambiguous)
                r.e = 1.0;
            break;
        }
        case GLINT_F_SELECT: {
            const glint_formula_node *cn = &f->node[nd->arg[0]];
            int cmp = cn->op == GLINT_F_LT || cn->op == GLINT_F_LE || cn->op == GLINT_F_GT ||
                      cn->op == GLINT_F_GE;
            int taken = cmp ? a.v != 0.0 : a.v != 0.0;
            int either = cmp ? a.ambiguous : fabs(a.v) <= a.e;
            val t = taken ? b : d, o = taken ? d : b;
            r = t;
            r.ambiguous = 0;
            if (either)
                r.e = fmax(t.e, fabs(o.v - t.v) + o.e);
            break;
        }
        case GLINT_F_MIN:
        case GLINT_F_MAX: {
            int first = nd->op == GLINT_F_MIN ? a.v < b.v : a.v > b.v;
            r = mk(first ? a.v : b.v, fmax(a.e, b.e));
            break;
        }
        case GLINT_F_CLAMP: {
            double x = a.v > b.v ? a.v : b.v;
            r = mk(x < d.v ? x : d.v, fmax(a.e, fmax(b.e, d.e)));
            break;
        }
        case GLINT_F_EXP:
        case GLINT_F_EXP2: {
            int two = nd->op == GLINT_F_EXP2;
            v = two ? exp2(a.v) : exp(a.v);
            double e = v * ((two ? exp2(a.e) : exp(a.e)) - 1.0);
            r = mk(v, e + own(v, e, 3.0 + 2.0 * (fabs(a.v) + a.e)));
            break;
        }
        case GLINT_F_LOG:
        case GLINT_F_LOG2: {
            int two = nd->op == GLINT_F_LOG2;
            double scale = two ? 1.0 / log(2.0) : 1.0;
            v = two ? log2(a.v) : log(a.v);
            if (!(a.v - a.e > 0.0)) {
                r = mk(v, INFINITY);
                break;
            }
            double e = (log(a.v) - log(a.v - a.e)) * scale;
            e += (a.v >= 0.5 && a.v <= 2.0) ? ldexp(1.0, -21) : 3.0 * ulp32(fabs(v) + e);
            r = mk(v, e);
            break;
        }
        case GLINT_F_SQRT: {
            v = sqrt(a.v);
            double lo = a.v - a.e > 0 ? sqrt(a.v - a.e) : 0.0;
            double e = fmax(sqrt(a.v + a.e) - v, v - lo);
            if (a.v == 0.0 && a.e == 0.0) {
                r = mk(0.0, 0.0);
                break;
            }
            /* inverseSqrt 2 ULP (relative 2^-22), then 1 / y 2.5 ULP */
            double rel = ldexp(2.0, -23) / (1.0 - ldexp(2.0, -23));
            e += v * rel;
            r = mk(v, e + own(v, e, 2.5));
            break;
        }
        case GLINT_F_ACOS: {
            v = acos(a.v);
            double hi = acos(fmax(a.v - a.e, -1.0)), lo = acos(fmin(a.v + a.e, 1.0));
            double e = fmax(hi - v, v - lo);
            r = mk(v, e + own(v, e, 4096.0));
            break;
        }
        default: r = mk(NAN, INFINITY); break;
        }
        if (nd->op == GLINT_F_NUMBER)
            r.fixed = 1;
        else if (nd->op == GLINT_F_PARAM)
            r.fixed = params[nd->arg[0]].fixed;
        else if (nd->op != GLINT_F_COS && nd->op != GLINT_F_EXPONENT)
            r.fixed = (nd->arg[0] < 0 || out[nd->arg[0]].fixed) &&
                      (nd->arg[1] < 0 || out[nd->arg[1]].fixed) &&
                      (nd->arg[2] < 0 || out[nd->arg[2]].fixed);
        out[i] = r;
    }
    return out[f->root];
}

/* The model's value and bound at c (already in [0, 1]) and n. */
static val model_val(const glint_model *m, double c, double n)
{
    const glint_model *base = glint_model_scaled_base(m);
    if (base)
        return model_val(base, c, (double)(float)(m->params[0].value) * n);
    const glint_formula *f = glint_model_formula(m);
    val params[GLINT_FORMULA_MAX_PARAMS];
    for (size_t i = 0; i < m->param_count && i < GLINT_FORMULA_MAX_PARAMS; i++) {
        const glint_formula *def = glint_model_param_formula(m, i);
        double p = m->params[i].value;
        if (def) {
            params[i] = eval_tree(def, c, n, params);
        } else {
            params[i] = mk(p, fabs((double)(float)p - p));
            params[i].fixed = 1;
        }
    }
    return eval_tree(f, c, n, params);
}

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: wgsl_ref MODEL N IN OUT\n");
        return 2;
    }
    glint_model *m = NULL;
    glint_error err;
    if (glint_model_parse(argv[1], &m, &err) != GLINT_OK) {
        fprintf(stderr, "wgsl_ref: '%s': %s\n", argv[1], err.message);
        return 1;
    }
    double n = strtod(argv[2], NULL);
    FILE *in = fopen(argv[3], "rb"), *out = fopen(argv[4], "wb");
    if (!in || !out) {
        fprintf(stderr, "wgsl_ref: cannot open %s\n", !in ? argv[3] : argv[4]);
        return 1;
    }
    for (float c; fread(&c, sizeof c, 1, in) == 1;) {
        double row[3];
        row[0] = m->f32(m, c, (float)n);
        if (c < 0.0f) { /* c < 0 (its bits, in WGSL): exactly 0 */
            row[1] = 0.0;
            row[2] = 0.0;
        } else {
            double cc = c > 1.0f ? 1.0 : (double)c;
            val r = model_val(m, cc, n);
            if (cc > 0.0 && cc < FLT_MIN) { /* a subnormal c may be flushed to 0 */
                val z = model_val(m, 0.0, n);
                r.e = fmax(r.e, fabs(z.v - r.v) + z.e);
            }
            row[1] = r.v;
            row[2] = r.e;
        }
        fwrite(row, sizeof row, 1, out);
    }
    fclose(in);
    if (fclose(out) != 0) {
        fprintf(stderr, "wgsl_ref: cannot write %s\n", argv[4]);
        return 1;
    }
    glint_model_free(m);
    return 0;
}
