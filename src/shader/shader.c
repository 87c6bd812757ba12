/* Model formulas to GLSL (4.50 and ES 3.00) / HLSL / WGSL. */
#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "sink.h"
#include "../formula/program.h"
#include "shader.h"

/* ---- emitting ---- */

typedef glint__sink sink;
#define put glint__sink_put
#define vput glint__sink_vput

/* A number as a float literal; in WGSL an f32 one ("0.5f"): an unsuffixed
 * literal is an abstract float there, and an expression of them is folded
 * in double, where glint (and the other languages) compute in float. */
static void put_number(sink *s, int wgsl, double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.9g", v);
    const char *point = strpbrk(buf, ".e") ? "" : ".0";
    put(s, v < 0 ? "(%s%s%s)" : "%s%s%s", buf, point, wgsl ? "f" : "");
}

/* "(COND ? T : F)", or WGSL's select(F, T, COND) (it has no ?:); a NULL
 * part (out of memory while it was written) marks s failed. */
static void put_choice(sink *s, int wgsl, const char *cond, const char *t, const char *f)
{
    if (!cond || !t || !f)
        s->failed = 1;
    else if (wgsl)
        put(s, "select(%s, %s, %s)", f, t, cond);
    else
        put(s, "(%s ? %s : %s)", cond, t, f);
}

/* Words the shader languages reserve that a parameter could be called. */
static int reserved_word(const char *name)
{
    static const char *const words[] = {
        "attribute", "bool", "break", "buffer", "case", "cbuffer", "centroid", "const",
        "continue", "default", "discard", "do", "double", "else", "false", "flat", "float",
        "for", "half", "highp", "if", "in", "inout", "int", "invariant", "layout", "line",
        "lowp", "matrix", "mediump", "out", "patch", "point", "precision", "register",
        "return", "sample", "sampler", "shared", "smooth", "static", "struct", "subroutine",
        "switch", "texture", "true", "uniform", "uint", "unsigned", "varying", "vector",
        "void", "volatile", "while", "asm", "class", "union", "enum", "typedef", "template",
        "this", "goto", "inline", "noinline", "public", "extern", "external", "interface",
        "long", "short", "fixed", "input", "output", "filter", "sizeof", "cast", "namespace",
        "using", "row_major", "column_major", "typename", "snorm", "unorm", "string",
        "technique", "pass", "compile", "precise", "coherent", "restrict", "readonly",
        "writeonly", "resource", "active", "common", "partition", "superp", "samplerBuffer",
        "noperspective", "nointerpolation", "linear", "triangle", "lineadj", "triangleadj",
        "groupshared", "globallycoherent", "export", "min16float", "min10float", "vec2",
        "vec3", "vec4", "float2", "float3", "float4", "mat2", "mat3", "mat4", "dot", "mix",
        "lerp", "step", "sign", "floor", "ceil", "fract", "frac", "mod", "fmod", "sin", "cos",
        "tan", "asin", "atan", "length", "normalize", "reflect", "isnan", "isinf", "saturate",
        /* WGSL's keywords and reserved words not above, and the predeclared
         * names a local would hide from the code after it (select, f32, ...) */
        "alias", "const_assert", "continuing", "diagnostic", "enable", "fn", "let", "loop",
        "override", "requires", "var", "NULL", "Self", "abstract", "alignas", "alignof", "as",
        "asm_fragment", "async", "auto", "await", "become", "catch", "co_await", "co_return",
        "co_yield", "compile_fragment", "concept", "const_cast", "consteval", "constexpr",
        "constinit", "crate", "debugger", "decltype", "delete", "demote", "demote_to_helper",
        "dynamic_cast", "explicit", "extends", "fallthrough", "final", "finally", "friend",
        "from", "fxgroup", "get", "impl", "implements", "import", "instanceof", "macro",
        "macro_rules", "match", "meta", "module", "move", "mut", "mutable", "new", "nil",
        "noexcept", "non_coherent", "noncoherent", "null", "nullptr", "of", "operator",
        "package", "packoffset", "pixelfragment", "premerge", "priv", "protected", "pub",
        "ref", "regardless", "reinterpret_cast", "require", "self", "set", "static_assert",
        "static_cast", "std", "super", "target", "thread_local", "throw", "trait", "try", "type",
        "typeid", "typeof", "unless", "unsafe", "unsized", "use", "virtual", "wgsl", "where",
        "with", "yield", "select", "array", "atomic", "ptr", "f16", "f32", "i32", "u32"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(words[i], name) == 0)
            return 1;
    return 0;
}

/* "2", "4", "2x3": the size part of a vector or matrix type name, each
 * digit from lo to 4. */
static int is_size(const char *p, char lo, int matrix)
{
    if (p[0] < lo || p[0] > '4')
        return 0;
    if (!p[1])
        return 1;
    return matrix && p[1] == 'x' && p[2] >= lo && p[2] <= '4' && !p[3];
}

/* WGSL's vector and matrix aliases: vec3f, vec2i, mat4x4f, mat2x3h. */
static int wgsl_type_alias(const char *name)
{
    size_t len = strlen(name);
    char stem[16];
    if (!len || len >= sizeof stem || !strchr("fhiu", name[len - 1]))
        return 0;
    memcpy(stem, name, len - 1);
    stem[len - 1] = '\0';
    if (strncmp(stem, "vec", 3) == 0)
        return is_size(stem + 3, '2', 0);
    return strncmp(stem, "mat", 3) == 0 && strchr("fh", name[len - 1]) && stem[4] == 'x' &&
           is_size(stem + 3, '2', 1);
}

/* The type names of the shader languages, which are families: vectors and
 * matrices of each element type (ivec2, dmat2x3, uint3, half4x4), samplers
 * and images (isampler2D, uimage3D) and the ES and GLSL reserved words
 * around them. */
static int type_word(const char *name)
{
    static const char *const glsl_vectors[] = {"vec",  "bvec", "ivec", "uvec",
                                               "dvec", "hvec", "fvec"};
    static const char *const glsl_matrices[] = {"mat", "dmat"};
    static const char *const hlsl_types[] = {"float", "int", "uint", "bool", "half", "double",
                                             "dword", "min16float", "min10float", "min16int",
                                             "min12int", "min16uint"};
    static const char *const families[] = {"sampler", "isampler", "usampler", "image", "iimage",
                                           "uimage", "atomic_", "packed", "texture_"};
    if (wgsl_type_alias(name))
        return 1;
    for (size_t i = 0; i < sizeof glsl_vectors / sizeof glsl_vectors[0]; i++) {
        size_t len = strlen(glsl_vectors[i]);
        if (strncmp(name, glsl_vectors[i], len) == 0 && is_size(name + len, '2', 0))
            return 1;
    }
    for (size_t i = 0; i < sizeof glsl_matrices / sizeof glsl_matrices[0]; i++) {
        size_t len = strlen(glsl_matrices[i]);
        if (strncmp(name, glsl_matrices[i], len) == 0 && is_size(name + len, '2', 1))
            return 1;
    }
    for (size_t i = 0; i < sizeof hlsl_types / sizeof hlsl_types[0]; i++) {
        size_t len = strlen(hlsl_types[i]);
        if (strncmp(name, hlsl_types[i], len) == 0 && is_size(name + len, '1', 1))
            return 1;
    }
    for (size_t i = 0; i < sizeof families / sizeof families[0]; i++)
        if (strncmp(name, families[i], strlen(families[i])) == 0)
            return 1;
    return 0;
}

/* A parameter as a shader identifier: its own name where that is safe in
 * every language (GLSL reserves names with "__" and the gl_ prefix, WebGL
 * the webgl_ prefix, WGSL names starting "__"), else p<index>: the same in
 * every language. */
static void param_ident(const glint_model *m, size_t i, char *buf, size_t size)
{
    const char *name = m->params[i].name;
    int safe = isalpha((unsigned char)name[0]) && !strstr(name, "__") &&
               strncmp(name, "gl_", 3) != 0 && strncmp(name, "glint", 5) != 0 &&
               strncmp(name, "webgl", 5) != 0 && !reserved_word(name) && !type_word(name);
    if (safe)
        snprintf(buf, size, "%s", name);
    else
        snprintf(buf, size, "p%zu", i);
}

/* ---- what a value can be ---- */

/* The values a node can take for c in [0, 1], any n > 0 and the model's
 * parameters: bounds in double (not rounded outwards: enough to tell a
 * base that can be negative from one that cannot), or everything. A
 * constant is a point, its value folded in double. */
typedef struct span {
    double lo, hi;
} span;

static span span_of(double lo, double hi)
{
    if (isnan(lo) || isnan(hi) || lo > hi)
        return (span){-INFINITY, INFINITY};
    return (span){lo, hi};
}

static span span_point(double v)
{
    return span_of(v, v);
}

static int span_is_point(span a)
{
    return a.lo == a.hi;
}

static span span_hull4(double a, double b, double c, double d)
{
    if (isnan(a) || isnan(b) || isnan(c) || isnan(d))
        return span_of(NAN, NAN);
    return span_of(fmin(fmin(a, b), fmin(c, d)), fmax(fmax(a, b), fmax(c, d)));
}

static span span_pow(const glint_formula *f, int i, span a, span b)
{
    if (span_is_point(a) && span_is_point(b))
        return span_point(pow(a.lo, b.lo));
    double k = glint__formula_whole_power(f, i);
    if (a.lo >= 0.0 && a.hi <= 1.0 && b.lo >= 0.0)
        return span_of(0.0, 1.0);
    if (a.lo >= 1.0 && b.lo >= 0.0)
        return span_of(1.0, INFINITY);
    if (a.lo >= 0.0 || (k != 0 && fmod(k, 2.0) == 0.0))
        return span_of(0.0, INFINITY);
    return span_of(NAN, NAN);
}

/* span[i] for every node of f, in node order (arguments first); params[p]
 * is parameter p's. */
static void spans_of(const glint_formula *f, const span *params, span *out)
{
    for (int i = 0; i < f->count; i++) {
        const glint_formula_node *nd = &f->node[i];
        span a = nd->arg[0] >= 0 ? out[nd->arg[0]] : span_of(NAN, NAN);
        span b = nd->arg[1] >= 0 ? out[nd->arg[1]] : span_of(NAN, NAN);
        span c = nd->arg[2] >= 0 ? out[nd->arg[2]] : span_of(NAN, NAN);
        int points = span_is_point(a) && span_is_point(b);
        span r;
        switch (nd->op) {
        case GLINT_F_NUMBER: r = span_point(nd->value); break;
        case GLINT_F_COS: r = span_of(0.0, 1.0); break;
        case GLINT_F_EXPONENT: r = span_of(DBL_TRUE_MIN, DBL_MAX); break; /* finite, > 0 */
        case GLINT_F_PARAM: r = params[nd->arg[0]]; break;
        case GLINT_F_NEG: r = span_of(-a.hi, -a.lo); break;
        case GLINT_F_ADD: r = span_of(a.lo + b.lo, a.hi + b.hi); break;
        case GLINT_F_SUB: r = span_of(a.lo - b.hi, a.hi - b.lo); break;
        case GLINT_F_MUL: r = span_hull4(a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi); break;
        case GLINT_F_DIV:
            r = b.lo > 0.0 || b.hi < 0.0
                    ? span_hull4(a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi)
                    : span_of(NAN, NAN);
            break;
        case GLINT_F_POW: r = span_pow(f, i, a, b); break;
        case GLINT_F_LT: r = points ? span_point(a.lo < b.lo) : span_of(0.0, 1.0); break;
        case GLINT_F_LE: r = points ? span_point(a.lo <= b.lo) : span_of(0.0, 1.0); break;
        case GLINT_F_GT: r = points ? span_point(a.lo > b.lo) : span_of(0.0, 1.0); break;
        case GLINT_F_GE: r = points ? span_point(a.lo >= b.lo) : span_of(0.0, 1.0); break;
        case GLINT_F_SELECT:
            r = span_is_point(a) ? (a.lo != 0.0 ? b : c)
                                 : span_of(fmin(b.lo, c.lo), fmax(b.hi, c.hi));
            break;
        case GLINT_F_MIN: r = span_of(fmin(a.lo, b.lo), fmin(a.hi, b.hi)); break;
        case GLINT_F_MAX: r = span_of(fmax(a.lo, b.lo), fmax(a.hi, b.hi)); break;
        case GLINT_F_CLAMP:
            r = span_of(fmin(fmax(a.lo, b.lo), c.lo), fmin(fmax(a.hi, b.hi), c.hi));
            break;
        case GLINT_F_EXP: r = span_of(exp(a.lo), exp(a.hi)); break;
        case GLINT_F_EXP2: r = span_of(exp2(a.lo), exp2(a.hi)); break;
        case GLINT_F_LOG: r = a.lo >= 0.0 ? span_of(log(a.lo), log(a.hi)) : span_of(NAN, 0); break;
        case GLINT_F_LOG2:
            r = a.lo >= 0.0 ? span_of(log2(a.lo), log2(a.hi)) : span_of(NAN, 0);
            break;
        case GLINT_F_SQRT: /* NaN below 0 */
            r = a.lo >= 0.0 ? span_of(sqrt(a.lo), sqrt(a.hi))
                            : span_of(0.0, a.hi >= 0.0 ? sqrt(a.hi) : NAN);
            break;
        case GLINT_F_ABS:
            r = a.lo >= 0.0   ? a
                : a.hi <= 0.0 ? span_of(-a.hi, -a.lo)
                              : span_of(0.0, fmax(-a.lo, a.hi));
            break;
        case GLINT_F_ACOS:
            r = span_is_point(a) ? span_point(acos(a.lo)) : span_of(0.0, 3.14159265358979323846);
            break;
        default: r = span_of(NAN, NAN); break;
        }
        out[i] = r;
    }
}

/* How a power is emitted. */
enum {
    POW_CALL,    /* pow(x, y): x cannot be negative, or y is not known to be whole */
    POW_WHOLE,   /* the literal powers glint computes by multiplications */
    POW_SIGNED,  /* x^k for a whole k known here, x possibly negative */
    POW_ONE,     /* x^0 */
    POW_ITSELF   /* x^1 */
};

typedef struct emitter {
    sink *s;
    const glint_model *m;
    const glint_formula *f;
    int *power_temp; /* per node: the first temporary of its power's base, or -1 */
    int *value_temp; /* per node: the temporary that holds its value (an operand of
                      * min, max or clamp that is no leaf), or -1 */
    int *clamp_temp; /* per clamp: the temporary that holds max(x, lo), or -1 */
    const span *span; /* per node */
    sink *notes;      /* what the shader may not compute as glint does; or NULL */
    int temps;
    int wgsl; /* WGSL's declarations, literals and select(); else GLSL's and HLSL's */
} emitter;

/* Writing e's text into a text of its own: capture_begin, then
 * capture_end, which gives it (malloc'ed; NULL when out of memory). */
static sink *capture_begin(emitter *e, sink *into)
{
    sink *keep = e->s;
    *into = (sink){0};
    e->s = into;
    return keep;
}

static char *capture_end(emitter *e, sink *keep, sink *into)
{
    e->s = keep;
    if (into->failed || !into->buf) {
        free(into->buf);
        return NULL;
    }
    return into->buf;
}

/* "    float NAME = " or WGSL's "    let NAME: f32 = ", NAME glint_t<t>. */
static void put_temp_decl(emitter *e, int t)
{
    put(e->s, e->wgsl ? "    let glint_t%d: f32 = " : "    float glint_t%d = ", t);
}

/* How node i (a power; any other node is POW_CALL, and *k 0) is emitted,
 * and its exponent where it is whole. */
static int pow_kind(const emitter *e, int i, double *k)
{
    const glint_formula_node *nd = &e->f->node[i];
    *k = 0;
    if (nd->op != GLINT_F_POW)
        return POW_CALL; /* its args are not a base and an exponent */
    *k = glint__formula_whole_power(e->f, i);
    if (*k != 0)
        return POW_WHOLE;
    span base = e->span[nd->arg[0]], y = e->span[nd->arg[1]];
    if (span_is_point(y) && y.lo == 0.0)
        return POW_ONE; /* any base: GLSL's pow(0, 0) is undefined, C's 1 */
    if (base.lo >= 0.0 || !span_is_point(y) || !isfinite(y.lo) || y.lo != floor(y.lo))
        return POW_CALL;
    *k = y.lo;
    return *k == 0 ? POW_ONE : *k == 1 ? POW_ITSELF : POW_SIGNED;
}

static void put_node(emitter *e, int i);
static void put_comparison(emitter *e, const glint_formula_node *nd);

/* Node i as put_node writes it, or for i < 0 the comparison nd, as a
 * text of its own (malloc'ed; NULL when out of memory). */
static char *node_string(emitter *e, int i, const glint_formula_node *nd)
{
    sink part;
    sink *keep = capture_begin(e, &part);
    if (i >= 0)
        put_node(e, i);
    else
        put_comparison(e, nd);
    return capture_end(e, keep, &part);
}

/* put_choice with the texts given (freed here). */
static void put_choice_of(emitter *e, char *cond, char *t, char *f)
{
    put_choice(e->s, e->wgsl, cond, t, f);
    free(cond);
    free(t);
    free(f);
}

/* "A op B" of two texts (freed here; NULL when either is). */
static char *joined(const char *a, const char *op, const char *b)
{
    char *r = NULL;
    if (a && b) {
        size_t size = strlen(a) + strlen(op) + strlen(b) + 3;
        r = malloc(size);
        if (r)
            snprintf(r, size, "%s %s %s", a, op, b);
    }
    free((void *)a);
    free((void *)b);
    return r;
}

/* A copy of text (NULL when out of memory). */
static char *copied(const char *text)
{
    size_t size = strlen(text) + 1;
    char *r = malloc(size);
    if (r)
        memcpy(r, text, size);
    return r;
}

static int is_comparison(glint_formula_op op)
{
    return op == GLINT_F_LT || op == GLINT_F_LE || op == GLINT_F_GT || op == GLINT_F_GE;
}

static const char *op_text(glint_formula_op op)
{
    switch (op) {
    case GLINT_F_ADD: return "+";
    case GLINT_F_SUB: return "-";
    case GLINT_F_MUL: return "*";
    case GLINT_F_DIV: return "/";
    case GLINT_F_LT: return "<";
    case GLINT_F_LE: return "<=";
    case GLINT_F_GT: return ">";
    case GLINT_F_GE: return ">=";
    default: return "?";
    }
}

/* x^k with x in temporaries t, t+1, ... (x, x^2, x^4, ...): binary
 * powering, as glint_formula_eval and the compiled form do it. */
static void put_whole_power(emitter *e, int t, int k)
{
    int first = 1, opened = 0;
    for (int kk = k; kk; kk >>= 1)
        opened += (kk & 1) != 0;
    for (int j = 1; j < opened; j++)
        put(e->s, "(");
    for (int kk = k; kk; kk >>= 1, t++) {
        if (!(kk & 1))
            continue;
        if (first)
            put(e->s, "glint_t%d", t);
        else
            put(e->s, " * glint_t%d)", t);
        first = 0;
    }
}

static void put_args(emitter *e, const glint_formula_node *nd, int count)
{
    for (int k = 0; k < count; k++) {
        if (k)
            put(e->s, ", ");
        put_node(e, nd->arg[k]);
    }
    put(e->s, ")");
}

/* "(a < b)": a comparison as the shader languages' bool */
static void put_comparison(emitter *e, const glint_formula_node *nd)
{
    put(e->s, "(");
    put_node(e, nd->arg[0]);
    put(e->s, " %s ", op_text(nd->op));
    put_node(e, nd->arg[1]);
    put(e->s, ")");
}

/* Node i's expression (its operands by put_node: a temporary's name where
 * one holds them). */
static void put_expr(emitter *e, int i)
{
    const glint_formula_node *nd = &e->f->node[i];
    sink *s = e->s;
    switch (nd->op) {
    case GLINT_F_NUMBER: put_number(s, e->wgsl, nd->value); break;
    case GLINT_F_COS: put(s, "glint_c"); break; /* c after the clamp from above */
    case GLINT_F_EXPONENT: put(s, "n"); break;
    case GLINT_F_PARAM: {
        char id[GLINT_FORMULA_NAME_SIZE + 8];
        param_ident(e->m, (size_t)nd->arg[0], id, sizeof id);
        put(s, "%s", id);
        break;
    }
    case GLINT_F_NEG:
        put(s, "(-");
        put_node(e, nd->arg[0]);
        put(s, ")");
        break;
    case GLINT_F_ADD:
    case GLINT_F_SUB:
    case GLINT_F_MUL:
    case GLINT_F_DIV:
        put(s, "(");
        put_node(e, nd->arg[0]);
        put(s, " %s ", op_text(nd->op));
        put_node(e, nd->arg[1]);
        put(s, ")");
        break;
    case GLINT_F_LT:
    case GLINT_F_LE:
    case GLINT_F_GT:
    case GLINT_F_GE: /* a comparison as a number */
        put_choice_of(e, node_string(e, -1, nd), copied("1.0"), copied("0.0"));
        break;
    case GLINT_F_SELECT: {
        const glint_formula_node *cond = &e->f->node[nd->arg[0]];
        char *test;
        if (is_comparison(cond->op)) {
            test = node_string(e, -1, cond);
        } else { /* "(x != 0.0)" */
            sink part;
            sink *keep = capture_begin(e, &part);
            put(e->s, "(");
            put_node(e, nd->arg[0]);
            put(e->s, " != 0.0)");
            test = capture_end(e, keep, &part);
        }
        put_choice_of(e, test, node_string(e, nd->arg[1], NULL), node_string(e, nd->arg[2], NULL));
        break;
    }
    case GLINT_F_POW: {
        double k;
        int t = e->power_temp[i];
        switch (pow_kind(e, i, &k)) {
        case POW_WHOLE: put_whole_power(e, t, (int)k); break;
        case POW_ONE: put(s, "1.0"); break; /* as C's pow(x, 0), for any x */
        case POW_ITSELF: put_node(e, nd->arg[0]); break;
        case POW_SIGNED: /* the sign of an odd power is the base's */
            if (fmod(k, 2.0) != 0.0) {
                char cond[32], neg[32], pos[32];
                snprintf(cond, sizeof cond, "glint_t%d < 0.0", t);
                snprintf(neg, sizeof neg, "-glint_t%d", t + 1);
                snprintf(pos, sizeof pos, "glint_t%d", t + 1);
                put_choice(s, e->wgsl, cond, neg, pos);
            } else
                put(s, "glint_t%d", t + 1);
            break;
        default:
            put(s, "pow(");
            put_args(e, nd, 2);
            break;
        }
        break;
    }
    case GLINT_F_MIN:
    case GLINT_F_MAX: /* glint's: (a < b ? a : b), b where either is NaN; a and b leaves
                       * or temporaries (put_temps) */
        put_choice_of(e,
                      joined(node_string(e, nd->arg[0], NULL), nd->op == GLINT_F_MIN ? "<" : ">",
                             node_string(e, nd->arg[1], NULL)),
                      node_string(e, nd->arg[0], NULL), node_string(e, nd->arg[1], NULL));
        break;
    case GLINT_F_CLAMP: { /* min(max(x, lo), hi), max(x, lo) in a temporary */
        char t[24];
        snprintf(t, sizeof t, "glint_t%d", e->clamp_temp[i]);
        put_choice_of(e, joined(copied(t), "<", node_string(e, nd->arg[2], NULL)), copied(t),
                      node_string(e, nd->arg[2], NULL));
        break;
    }
    case GLINT_F_EXP:
    case GLINT_F_EXP2:
    case GLINT_F_LOG:
    case GLINT_F_LOG2:
    case GLINT_F_SQRT:
    case GLINT_F_ABS:
    case GLINT_F_ACOS:
        put(s, "%s(", glint_formula_op_name(nd->op));
        put_args(e, nd, 1);
        break;
    case GLINT_F_OP_COUNT: break;
    }
}

/* Node i as an operand: the temporary that holds it, or its expression. */
static void put_node(emitter *e, int i)
{
    if (e->value_temp[i] >= 0)
        put(e->s, "glint_t%d", e->value_temp[i]);
    else
        put_expr(e, i);
}

/* Node i's text alone (for a note), in buf. */
static void node_text(emitter *e, int i, char *buf, size_t size)
{
    sink text;
    sink *keep = capture_begin(e, &text);
    put_expr(e, i);
    char *got = capture_end(e, keep, &text);
    snprintf(buf, size, "%s", got ? got : "?");
    free(got);
}

static void note(emitter *e, const char *fmt, ...) GLINT__PRINTF(2, 3);
static void note(emitter *e, const char *fmt, ...)
{
    if (!e->notes)
        return;
    va_list ap;
    va_start(ap, fmt);
    put(e->notes, "%s: ", e->m->name);
    vput(e->notes, fmt, ap);
    put(e->notes, "\n");
    va_end(ap);
}

/* A constant (kind and what: "the parameter" and its name, "the
 * constant" and its text; its value v follows unless it is a number) that
 * float, the shaders' type, cannot hold: inf, or 0 or a denormal (which
 * GPUs may flush to 0). */
static void note_constant(emitter *e, const char *kind, const char *what, int number, double v)
{
    float f = (float)v;
    char value[40] = "";
    if (!number)
        snprintf(value, sizeof value, " = %.9g", v);
    if (isinf(f) && e->wgsl)
        note(e, "%s %s%s is beyond f32's range: WGSL refuses the shader", kind, what, value);
    else if (isinf(f))
        note(e, "%s %s%s is beyond float's range: inf in the shader", kind, what, value);
    else if (v != 0.0 && fabsf(f) < FLT_MIN)
        note(e, "%s %s%s is below float's normal range: %s in the shader", kind, what, value,
             f == 0.0f ? "0" : "a denormal (0 where the GPU flushes them)");
}

/* The notes of f's nodes: constants float cannot hold (the first node
 * that loses them, not every node above it), and powers left to pow()
 * with a base that can be negative, where GLSL and HLSL leave pow
 * undefined and glint's is C's. */
static void note_nodes(emitter *e)
{
    for (int i = 0; i < e->f->count; i++) {
        const glint_formula_node *nd = &e->f->node[i];
        span v = e->span[i];
        char text[96];
        int args_held = 1;
        for (int k = 0; k < 3; k++) {
            if (nd->arg[k] < 0)
                continue;
            span a = e->span[nd->arg[k]];
            float f = (float)a.lo;
            args_held &= span_is_point(a) && isfinite(a.lo) &&
                         (a.lo == 0.0 || (isfinite(f) && fabsf(f) >= FLT_MIN));
        }
        /* a parameter's constant is noted where it is declared */
        if (span_is_point(v) && args_held && nd->op != GLINT_F_PARAM) {
            node_text(e, i, text, sizeof text);
            note_constant(e, "the constant", text, nd->op == GLINT_F_NUMBER, v.lo);
        }
        double k;
        if (nd->op == GLINT_F_POW && pow_kind(e, i, &k) == POW_CALL &&
            e->span[nd->arg[0]].lo < 0.0) {
            node_text(e, i, text, sizeof text);
            note(e, "%s: its base can be negative, and pow of a negative base is undefined in "
                    "%s (NaN on most GPUs, unlike glint's)",
                 text, e->wgsl ? "WGSL" : "GLSL and HLSL");
        }
    }
}

static int is_leaf(glint_formula_op op)
{
    return op == GLINT_F_NUMBER || op == GLINT_F_COS || op == GLINT_F_EXPONENT ||
           op == GLINT_F_PARAM;
}

/* "float glint_tK = EXPR;" for operand i of a min, max or clamp, which the
 * select names twice; a leaf needs none. */
static void put_operand_temp(emitter *e, int i)
{
    if (is_leaf(e->f->node[i].op) || e->value_temp[i] >= 0)
        return;
    int t = e->temps++;
    put_temp_decl(e, t);
    put_expr(e, i);
    put(e->s, ";\n");
    e->value_temp[i] = t;
}

/* The temporaries, in node order (an operand or a base may hold another
 * temporary): the operands of min, max and clamp that are no leaves, and
 * clamp's max(x, lo), which their selects name twice; and every power made
 * of products or of a possibly negative base: "float glint_tK = BASE;",
 * then its squares, or pow() of its magnitude. */
static void put_temps(emitter *e)
{
    for (int i = 0; i < e->f->count; i++)
        e->power_temp[i] = e->value_temp[i] = e->clamp_temp[i] = -1;
    for (int i = 0; i < e->f->count; i++) {
        const glint_formula_node *nd = &e->f->node[i];
        if (nd->op == GLINT_F_MIN || nd->op == GLINT_F_MAX || nd->op == GLINT_F_CLAMP) {
            for (int k = 0; k < (nd->op == GLINT_F_CLAMP ? 3 : 2); k++)
                put_operand_temp(e, nd->arg[k]);
            if (nd->op == GLINT_F_CLAMP) { /* max(x, lo) */
                int t = e->clamp_temp[i] = e->temps++;
                put_temp_decl(e, t);
                put_choice_of(e,
                              joined(node_string(e, nd->arg[0], NULL), ">",
                                     node_string(e, nd->arg[1], NULL)),
                              node_string(e, nd->arg[0], NULL), node_string(e, nd->arg[1], NULL));
                put(e->s, ";\n");
            }
            continue;
        }
        double k;
        int kind = pow_kind(e, i, &k);
        if (kind == POW_SIGNED) {
            int t = e->power_temp[i] = e->temps;
            put_temp_decl(e, t);
            put_node(e, nd->arg[0]);
            put(e->s, ";\n");
            /* 1 / x^-k: C's pow(0, -k) is inf, where GLSL's is undefined */
            put_temp_decl(e, t + 1);
            put(e->s, "%spow(abs(glint_t%d), ", k < 0 ? "1.0 / " : "", t);
            put_number(e->s, e->wgsl, fabs(k));
            put(e->s, ");\n");
            e->temps = t + 2;
            continue;
        }
        if (kind != POW_WHOLE)
            continue;
        int t = e->temps;
        e->power_temp[i] = t;
        put_temp_decl(e, t);
        put_node(e, nd->arg[0]);
        put(e->s, ";\n");
        int squares = 0;
        for (int kk = (int)k; kk > 1; kk >>= 1)
            squares++;
        for (int q = 1; q <= squares; q++) {
            put_temp_decl(e, t + q);
            put(e->s, "glint_t%d * glint_t%d;\n", t + q - 1, t + q - 1);
        }
        e->temps = t + squares + 1;
    }
}

/* One formula's statements and its value: the temporaries, then lead, the
 * expression and tail ("    return " and ";\n", or a declaration).
 * params: the parameters' spans; returns the formula's. */
static span put_formula(sink *s, sink *notes, int wgsl, const glint_model *m,
                        const glint_formula *f, const span *params, int temps_from,
                        int *temps_to, const char *lead, const char *tail)
{
    int power_temp[GLINT_FORMULA_MAX_NODES], value_temp[GLINT_FORMULA_MAX_NODES],
        clamp_temp[GLINT_FORMULA_MAX_NODES];
    span spans[GLINT_FORMULA_MAX_NODES];
    spans_of(f, params, spans);
    emitter e = {s, m, f, power_temp, value_temp, clamp_temp, spans, notes, temps_from, wgsl};
    put_temps(&e);
    note_nodes(&e);
    put(s, "%s", lead);
    put_expr(&e, f->root);
    put(s, "%s", tail);
    *temps_to = e.temps;
    return spans[f->root];
}

/* ---- whether a NaN c comes through ---- */

/* A constant that is 0 (or inf) as a float: the shader compilers fold
 * x * 0 to 0 (and x / inf, x * (1 / inf), and pow(x, 0), which they lower
 * to exp2(log2(x) * 0)), a NaN x or not. */
static int float_zero(span a)
{
    return span_is_point(a) && (float)a.lo == 0.0f;
}

static int float_infinite(span a)
{
    return span_is_point(a) && isinf((float)a.lo);
}

/* carries[i] for every node of the emitter's formula: 1 where the node's
 * emitted value is NaN whenever c is, for every n and parameter value
 * (0 where that is not known). A comparison with a NaN operand is false,
 * e != 0.0 with e NaN true; glint's min(a, b) and max(a, b) give b, and
 * clamp(x, lo, hi) hi, where that is NaN. */
static void carries_of(const emitter *e, unsigned char *carries)
{
    const glint_formula *f = e->f;
    for (int i = 0; i < f->count; i++) {
        const glint_formula_node *nd = &f->node[i];
        int a = nd->arg[0] >= 0 && carries[nd->arg[0]];
        int b = nd->arg[1] >= 0 && carries[nd->arg[1]];
        int c = nd->arg[2] >= 0 && carries[nd->arg[2]];
        int r = 0;
        double k;
        switch (nd->op) {
        case GLINT_F_COS: r = 1; break;
        case GLINT_F_NUMBER:
        case GLINT_F_EXPONENT:
        case GLINT_F_PARAM: /* a constant, or a definition in n */
        case GLINT_F_LT:
        case GLINT_F_LE:
        case GLINT_F_GT:
        case GLINT_F_GE: /* 0 or 1 */
        case GLINT_F_OP_COUNT: r = 0; break;
        case GLINT_F_NEG:
        case GLINT_F_EXP:
        case GLINT_F_EXP2:
        case GLINT_F_LOG:
        case GLINT_F_LOG2:
        case GLINT_F_SQRT:
        case GLINT_F_ABS:
        case GLINT_F_ACOS: r = a; break;
        case GLINT_F_ADD:
        case GLINT_F_SUB: r = a || b; break;
        case GLINT_F_MUL:
            r = (a || b) && !float_zero(e->span[nd->arg[0]]) && !float_zero(e->span[nd->arg[1]]);
            break;
        case GLINT_F_DIV:
            r = (a || b) && !float_zero(e->span[nd->arg[0]]) &&
                !float_infinite(e->span[nd->arg[1]]);
            break;
        case GLINT_F_POW: {
            span base = e->span[nd->arg[0]];
            /* x^0 is 1.0; a constant base of 1 (as a float) folds pow(1, y)
             * to 1 */
            r = pow_kind(e, i, &k) != POW_ONE && !float_zero(e->span[nd->arg[1]]) &&
                !(span_is_point(base) && (float)base.lo == 1.0f) && (a || b);
            break;
        }
        case GLINT_F_SELECT: {
            const glint_formula_node *cond = &f->node[nd->arg[0]];
            if (is_comparison(cond->op) && (carries[cond->arg[0]] || carries[cond->arg[1]]))
                r = c; /* false for a NaN c: the second branch */
            else if (!is_comparison(cond->op) && a)
                r = b; /* NaN != 0.0: the first */
            else
                r = b && c;
            break;
        }
        case GLINT_F_MIN:
        case GLINT_F_MAX: r = b; break;
        case GLINT_F_CLAMP: r = c; break;
        }
        carries[i] = (unsigned char)r;
    }
}

/* The spans of m's parameters, in order (a definition may use those
 * before it). */
static void param_spans(const glint_model *m, span *params)
{
    for (size_t i = 0; i < m->param_count && i < GLINT_FORMULA_MAX_PARAMS; i++) {
        const glint_formula *def = glint_model_param_formula(m, i);
        if (def) {
            span spans[GLINT_FORMULA_MAX_NODES];
            spans_of(def, params, spans);
            params[i] = spans[def->root];
        } else {
            params[i] = span_point(m->params[i].value);
        }
    }
}

/* 1 when m's formula (m no scaled model) carries a NaN c through. */
static int formula_carries_nan(const glint_model *m)
{
    const glint_formula *f = glint_model_formula(m);
    if (!f || f->root < 0 || f->root >= f->count)
        return 0;
    span params[GLINT_FORMULA_MAX_PARAMS] = {{0, 0}}, spans[GLINT_FORMULA_MAX_NODES];
    unsigned char carries[GLINT_FORMULA_MAX_NODES];
    param_spans(m, params);
    spans_of(f, params, spans);
    emitter e = {.m = m, .f = f, .span = spans};
    carries_of(&e, carries);
    return carries[f->root];
}

/* Which of the languages' least accurate functions m's function calls
 * (m no scaled model): pow() (pow_kind's POW_CALL and POW_SIGNED), acos. */
static void loose_calls(const glint_model *m, int *pow_call, int *acos_call)
{
    *pow_call = *acos_call = 0;
    span params[GLINT_FORMULA_MAX_PARAMS] = {{0, 0}}, spans[GLINT_FORMULA_MAX_NODES];
    param_spans(m, params);
    for (size_t p = 0; p <= m->param_count; p++) {
        const glint_formula *f =
            p < m->param_count ? glint_model_param_formula(m, p) : glint_model_formula(m);
        if (!f || f->root < 0 || f->root >= f->count)
            continue;
        spans_of(f, params, spans);
        emitter e = {.m = m, .f = f, .span = spans};
        for (int i = 0; i < f->count; i++) {
            double k;
            int kind = pow_kind(&e, i, &k);
            *pow_call |= f->node[i].op == GLINT_F_POW && (kind == POW_CALL || kind == POW_SIGNED);
            *acos_call |= f->node[i].op == GLINT_F_ACOS;
        }
    }
}

int glint_shader_carries_nan(const glint_model *m)
{
    if (!m)
        return 0;
    while (glint_model_scaled_base(m))
        m = glint_model_scaled_base(m);
    return formula_carries_nan(m);
}

static int is_unnamed(const glint_model *m)
{
    return strcmp(m->name, m->formula) == 0;
}

void glint_shader_function_name(const glint_model *m, char *buf, size_t size)
{
    if (!size)
        return;
    const char *name = !m ? "unknown" : is_unnamed(m) ? "lobe" : m->name;
    size_t w = (size_t)snprintf(buf, size, "glint_");
    if (w >= size)
        return;
    int gap = 0;
    for (const char *p = name; *p && w + 1 < size && w < 60; p++) {
        if (isalnum((unsigned char)*p)) {
            if (gap && buf[w - 1] != '_')
                buf[w++] = '_';
            gap = 0;
            buf[w++] = *p;
        } else {
            gap = 1;
        }
    }
    while (w > 6 && buf[w - 1] == '_')
        w--;
    buf[w] = '\0';
}

/* The comment before a model's function (bare: glint_shader_emit_bare's). */
static void put_heading(sink *s, const glint_model *m, int bare, int wgsl)
{
    put(s, "// %s: %s\n", m->name, m->formula);
    if (strcmp(m->formula, m->stable) != 0)
        put(s, "// computed as %s (the same function, without cancellation)\n", m->stable);
    for (size_t i = 0; i < m->param_count; i++) {
        put(s, "%s%s = ", i ? ", " : "// with ", m->params[i].name);
        if (m->params[i].expr)
            put(s, "%s", m->params[i].expr);
        else
            put(s, "%.9g", m->params[i].value);
        if (i + 1 == m->param_count)
            put(s, "\n");
    }
    if (m->origin && *m->origin)
        put(s, "// %s\n", m->origin);
    if (!glint_model_scaled_base(m) && glint_model_formula(m)) {
        /* what glint shader --check found: these make the shader worse
         * than glint's f32 on real drivers (docs/SHADERS.md) */
        int pow_call, acos_call;
        loose_calls(m, &pow_call, &acos_call);
        const char *rules = wgsl ? "WGSL's rules" : "Vulkan's and GLSL ES's rules";
        if (pow_call)
            put(s, "// pow(x, y) need only be as accurate as exp2(y * log2(x)): for x in\n"
                   "// [0.5, 1] log2's absolute 2^-21 times y, 3.3e-4 relative at y = 1000,\n"
                   "// far more than glint's f32 (%s;\n"
                   "// drivers use much of it: glint shader --check, docs/SHADERS.md).\n",
                   rules);
        if (acos_call)
            put(s, "// acos may be 4096 ULP off (atan2's accuracy) and sqrt(1 - c^2) inside\n"
                   "// it cancels near c = 1: far more than glint's f32 where the formula\n"
                   "// cancels (%s; glint shader --check, docs/SHADERS.md).\n",
                   rules);
    }
    if (bare)
        put(s, "// Bare: c clamped into [0, 1] and the formula, without glint's other\n"
               "// domain rules (NaN gives NaN, c < 0 gives 0); n finite and > 0.\n");
    else if (wgsl)
        put(s, "// Domain as in glint for finite c: c < 0 gives 0, c > 1 counts as 1;\n"
               "// n finite and > 0. NaN gives NaN only where the implementation keeps\n"
               "// NaN: WGSL lets it assume there is no NaN or infinity, so it may fold\n"
               "// the NaN test (c != c) away. c < 0 is a test of c's bits, so that a\n"
               "// subnormal c < 0 gives 0 where the implementation flushes it to -0.\n");
    else
        put(s, "// Domain as in glint: NaN gives NaN, c < 0 gives 0, c > 1 counts as 1;\n"
               "// n finite and > 0.\n");
}

/* c < 0 in WGSL, a subnormal c too: its bits, since an implementation may
 * flush a subnormal to -0 before it compares (SwiftShader does), and
 * -0 < 0 is false. Negative: above 0x80000000 (-0); NaN is not assumed. */
#define WGSL_NEGATIVE "bitcast<u32>(c) > 0x80000000u"

/* "float NAME(float c, float n)", or WGSL's "fn NAME(c: f32, n: f32) -> f32". */
static void put_signature(sink *s, int wgsl, const char *name)
{
    put(s, wgsl ? "fn %s(c: f32, n: f32) -> f32\n{\n" : "float %s(float c, float n)\n{\n", name);
}

/* The model's function (bare: without the domain rules but the clamp);
 * a scaled model's base (a formula at the end of the chain, which the
 * caller checked) before it. The rules, as selects: where the formula
 * carries a NaN c through (formula_carries_nan), c > 1 counts as 1 before
 * it and c < 0 gives 0 after it, a NaN having come through; else c is
 * clamped into [0, 1] and NaN tested after. */
static void put_function(sink *s, sink *notes, int wgsl, const glint_model *m,
                         const char *name, int bare)
{
    const glint_model *base = glint_model_scaled_base(m);
    if (base) { /* base(c; s n) */
        char inner[72];
        glint_shader_function_name(base, inner, sizeof inner);
        if (strcmp(inner, name) == 0)
            snprintf(inner + strlen(inner), sizeof inner - strlen(inner), "_base");
        put_function(s, notes, wgsl, base, inner, bare);
        emitter scale = {.m = m, .notes = notes, .wgsl = wgsl};
        note_constant(&scale, "the parameter", m->params[0].name, 0, m->params[0].value);
        put(s, "\n");
        put_heading(s, m, bare, wgsl);
        put_signature(s, wgsl, name);
        put(s, "    return %s(c, ", inner);
        put_number(s, wgsl, m->params[0].value);
        put(s, " * n);\n}\n");
        return;
    }
    const glint_formula *f = glint_model_formula(m);
    int carries = !bare && formula_carries_nan(m);
    const char *decl = wgsl ? "let %s: f32 = " : "float %s = ";
    char line[96];
    put_heading(s, m, bare, wgsl);
    put_signature(s, wgsl, name);
    put(s, "    ");
    put(s, decl, "glint_c");
    if (bare)
        put(s, "clamp(c, 0.0, 1.0); // c into [0, 1], nothing else\n");
    else if (carries && wgsl)
        put(s, "select(c, 1.0, c > 1.0); // c > 1 counts as 1; a NaN stays NaN where kept\n");
    else if (carries)
        put(s, "c > 1.0 ? 1.0 : c; // c > 1 counts as 1; a NaN stays NaN\n");
    else
        put(s, "clamp(c, 0.0, 1.0); // c > 1 counts as 1\n");
    int temps = 0;
    span params[GLINT_FORMULA_MAX_PARAMS] = {{0, 0}}; /* only those set are read */
    for (size_t i = 0; i < m->param_count && i < GLINT_FORMULA_MAX_PARAMS; i++) {
        char id[GLINT_FORMULA_NAME_SIZE + 8], lead[GLINT_FORMULA_NAME_SIZE + 32];
        param_ident(m, i, id, sizeof id);
        const glint_formula *def = glint_model_param_formula(m, i);
        if (def) {
            snprintf(lead, sizeof lead, wgsl ? "    let %s: f32 = " : "    float %s = ", id);
            params[i] = put_formula(s, notes, wgsl, m, def, params, temps, &temps, lead, ";\n");
        } else {
            put(s, wgsl ? "    const %s: f32 = " : "    const float %s = ", id);
            put_number(s, wgsl, m->params[i].value);
            put(s, ";\n");
            params[i] = span_point(m->params[i].value);
            emitter constant = {.m = m, .notes = notes, .wgsl = wgsl};
            note_constant(&constant, "the parameter", m->params[i].name, 0, m->params[i].value);
        }
    }
    snprintf(line, sizeof line, "    %s", bare ? "return " : "");
    if (!bare)
        snprintf(line + strlen(line), sizeof line - strlen(line), decl, "glint_r");
    put_formula(s, notes, wgsl, m, f, params, temps, &temps, line, ";\n");
    if (bare)
        put(s, "}\n");
    else if (carries && wgsl)
        put(s, "    return select(glint_r, 0.0, %s); // c < 0 gives 0; a NaN came through the "
               "formula\n}\n", WGSL_NEGATIVE);
    else if (carries)
        put(s, "    return c < 0.0 ? 0.0 : glint_r; // c < 0 gives 0; a NaN came through the "
               "formula\n}\n");
    else if (wgsl) /* WGSL has no isnan; c != c may be folded to false */
        put(s, "    return select(select(glint_r, 0.0, %s), c, c != c); // NaN gives NaN "
               "where kept, c < 0 gives 0\n}\n", WGSL_NEGATIVE);
    else
        put(s, "    return isnan(c) ? c : (c < 0.0 ? 0.0 : glint_r); // NaN gives NaN, c < 0 "
               "gives 0\n}\n");
}

/* GLSL 4.50, or GLSL ES 3.00 (es) for WebGL 2 and OpenGL ES: the same
 * inputs, uniforms and lighting. ES wants "#version 300 es" on each stage's
 * first line (WebGL reads any other first line as ES 1.00), default
 * precisions (a fragment shader has none for float), and the fragment
 * output's location; highp: IEEE single precision, as glint's f32 forms
 * compute (mediump may be half precision). */
static void put_glsl_full(sink *s, sink *notes, const glint_model *m, const char *name, int es)
{
    const char *version = es ? "#version 300 es\n" : "#version 450 core\n";
    const char *precision = es ? "precision highp float;\nprecision highp int;\n" : "";
    if (es)
        put(s, "%s", version);
    put(s, "// glint: the vertex shader for the %s lobe (%s).\n", m->name, m->formula);
    put(s,
        "%s%s"
        "layout(location = 0) in vec3 position; // world space\n"
        "layout(location = 1) in vec3 normal;\n"
        "uniform mat4 view_projection;\n"
        "out vec3 world_position;\n"
        "out vec3 world_normal;\n"
        "void main()\n{\n"
        "    world_position = position;\n"
        "    world_normal = normal;\n"
        "    gl_Position = view_projection * vec4(position, 1.0);\n"
        "}\n"
        "// ---- fragment ----\n",
        es ? "" : version, precision);
    if (es)
        put(s, "%s", version);
    put(s,
        "// glint: Blinn/Phong shading as glint render does it, linear light out\n"
        "// (encode sRGB on the way to 8 bits).\n"
        "%s%s"
        "in vec3 world_position;\n"
        "in vec3 world_normal;\n"
        "uniform vec3 eye;\n"
        "uniform int light_count;\n"
        "uniform int light_kind[8];     // 0: directional, 1: point\n"
        "uniform vec3 light_vector[8];  // unit direction towards the light, or its position\n"
        "uniform vec3 light_color[8];   // linear colour times intensity\n"
        "uniform vec3 diffuse;\n"
        "uniform vec3 specular;\n"
        "uniform float ambient;\n"
        "uniform float exponent;\n"
        "uniform float lobe_scale;      // 1, or 1 / energy_ratio with --normalize\n"
        "uniform int phong_geometry;    // 0: N.H (Blinn), 1: R.V\n"
        "%sout vec4 frag_color;\n\n",
        es ? "" : version, precision, es ? "layout(location = 0) " : "");
    put_function(s, notes, 0, m, name, 0);
    put(s,
        "\nvoid main()\n{\n"
        "    vec3 n = normalize(world_normal);\n"
        "    if (!gl_FrontFacing)\n        n = -n;\n"
        "    vec3 v = normalize(eye - world_position);\n"
        "    vec3 color = ambient * diffuse;\n"
        "    for (int i = 0; i < light_count; i++) {\n"
        "        vec3 l = light_kind[i] == 1 ? normalize(light_vector[i] - world_position)\n"
        "                                    : light_vector[i];\n"
        "        float nl = dot(n, l);\n"
        "        float c = -1.0;\n"
        "        if (nl > 0.0)\n"
        "            c = phong_geometry != 0 ? dot(2.0 * nl * n - l, v) : dot(n, normalize(l + v));\n"
        "        float s = %s(c, exponent);\n"
        "        color += light_color[i] * (diffuse * max(nl, 0.0) + specular * (lobe_scale * s));\n"
        "    }\n"
        "    frag_color = vec4(color, 1.0);\n"
        "}\n",
        name);
}

static void put_hlsl_full(sink *s, sink *notes, const glint_model *m, const char *name)
{
    put(s,
        "// glint: Blinn/Phong shading with the %s lobe (%s), as glint render\n"
        "// does it; vs_main and ps_main; linear light out (encode sRGB on the\n"
        "// way to 8 bits).\n"
        "cbuffer glint_scene : register(b0)\n{\n"
        "    float4x4 view_projection;\n"
        "    float3 eye;\n"
        "    int light_count;\n"
        "    int4 light_kind[8];      // .x: 0 directional, 1 point\n"
        "    float4 light_vector[8];  // .xyz: unit direction towards the light, or its position\n"
        "    float4 light_color[8];   // .rgb: linear colour times intensity\n"
        "    float3 diffuse;\n"
        "    float ambient;\n"
        "    float3 specular;\n"
        "    float exponent;\n"
        "    float lobe_scale;        // 1, or 1 / energy_ratio with --normalize\n"
        "    int phong_geometry;      // 0: N.H (Blinn), 1: R.V\n"
        "};\n\n"
        "struct vs_in\n{\n    float3 position : POSITION;\n    float3 normal : NORMAL;\n};\n\n"
        "struct vs_out\n{\n    float4 position : SV_Position;\n"
        "    float3 world_position : TEXCOORD0;\n    float3 world_normal : TEXCOORD1;\n};\n\n"
        "vs_out vs_main(vs_in input)\n{\n    vs_out o;\n"
        "    o.position = mul(view_projection, float4(input.position, 1.0));\n"
        "    o.world_position = input.position;\n    o.world_normal = input.normal;\n"
        "    return o;\n}\n\n",
        m->name, m->formula);
    put_function(s, notes, 0, m, name, 0);
    put(s,
        "\nfloat4 ps_main(vs_out input, bool front : SV_IsFrontFace) : SV_Target\n{\n"
        "    float3 n = normalize(input.world_normal);\n"
        "    if (!front)\n        n = -n;\n"
        "    float3 v = normalize(eye - input.world_position);\n"
        "    float3 color = ambient * diffuse;\n"
        "    for (int i = 0; i < light_count; i++) {\n"
        "        float3 l = light_kind[i].x == 1 ? normalize(light_vector[i].xyz - input.world_position)\n"
        "                                        : light_vector[i].xyz;\n"
        "        float nl = dot(n, l);\n"
        "        float c = -1.0;\n"
        "        if (nl > 0.0)\n"
        "            c = phong_geometry != 0 ? dot(2.0 * nl * n - l, v) : dot(n, normalize(l + v));\n"
        "        float s = %s(c, exponent);\n"
        "        color += light_color[i].rgb * (diffuse * max(nl, 0.0) + specular * (lobe_scale * s));\n"
        "    }\n"
        "    return float4(color, 1.0);\n"
        "}\n",
        name);
}

/* WGSL for WebGPU: vs_main and fs_main in one module, the inputs of
 * glint render in one uniform buffer (group 0, binding 0) laid out as
 * HLSL's cbuffer (WGSL's uniform rules: arrays of 16-byte elements, a
 * vec3 on 16 bytes with a scalar after it), the lighting of the GLSL
 * program. */
static void put_wgsl_full(sink *s, sink *notes, const glint_model *m, const char *name)
{
    put(s,
        "// glint: Blinn/Phong shading with the %s lobe (%s), as glint render\n"
        "// does it, for WebGPU: vs_main (@vertex) and fs_main (@fragment); linear\n"
        "// light out (encode sRGB on the way to 8 bits).\n"
        "// The uniform buffer (group 0, binding 0), 512 bytes; byte offsets:\n"
        "struct glint_scene {\n"
        "    view_projection: mat4x4<f32>,       //   0: column-major\n"
        "    eye: vec3<f32>,                     //  64\n"
        "    light_count: i32,                   //  76: at most 8\n"
        "    light_kind: array<vec4<i32>, 8>,    //  80: .x: 0 directional, 1 point\n"
        "    light_vector: array<vec4<f32>, 8>,  // 208: .xyz: unit direction towards the light, "
        "or its position\n"
        "    light_color: array<vec4<f32>, 8>,   // 336: .rgb: linear colour times intensity\n"
        "    diffuse: vec3<f32>,                 // 464\n"
        "    ambient: f32,                       // 476\n"
        "    specular: vec3<f32>,                // 480\n"
        "    exponent: f32,                      // 492\n"
        "    lobe_scale: f32,                    // 496: 1, or 1 / energy_ratio with --normalize\n"
        "    phong_geometry: i32,                // 500: 0: N.H (Blinn), 1: R.V\n"
        "}\n\n"
        "@group(0) @binding(0) var<uniform> scene: glint_scene;\n\n"
        "// Vertex buffer: location 0 the position (world space), location 1 the\n"
        "// normal, float32x3 each.\n"
        "struct glint_varyings {\n"
        "    @builtin(position) position: vec4<f32>,\n"
        "    @location(0) world_position: vec3<f32>,\n"
        "    @location(1) world_normal: vec3<f32>,\n"
        "}\n\n"
        "@vertex\n"
        "fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) "
        "-> glint_varyings\n{\n"
        "    var o: glint_varyings;\n"
        "    o.position = scene.view_projection * vec4<f32>(position, 1.0);\n"
        "    o.world_position = position;\n"
        "    o.world_normal = normal;\n"
        "    return o;\n"
        "}\n\n",
        m->name, m->formula);
    put_function(s, notes, 1, m, name, 0);
    put(s,
        "\n@fragment\n"
        "fn fs_main(v_in: glint_varyings, @builtin(front_facing) front: bool) "
        "-> @location(0) vec4<f32>\n{\n"
        "    var n = normalize(v_in.world_normal);\n"
        "    if (!front) {\n        n = -n;\n    }\n"
        "    let v = normalize(scene.eye - v_in.world_position);\n"
        "    var color = scene.ambient * scene.diffuse;\n"
        "    for (var i = 0; i < scene.light_count; i++) {\n"
        "        let to_light = scene.light_vector[i].xyz;\n"
        "        let l = select(to_light, normalize(to_light - v_in.world_position),\n"
        "                       scene.light_kind[i].x == 1);\n"
        "        let nl = dot(n, l);\n"
        "        var c = -1.0;\n"
        "        if (nl > 0.0) {\n"
        "            c = select(dot(n, normalize(l + v)), dot(2.0 * nl * n - l, v),\n"
        "                       scene.phong_geometry != 0);\n"
        "        }\n"
        "        let s = %s(c, scene.exponent);\n"
        "        color += scene.light_color[i].rgb *\n"
        "                 (scene.diffuse * max(nl, 0.0) + scene.specular * (scene.lobe_scale * s));\n"
        "    }\n"
        "    return vec4<f32>(color, 1.0);\n"
        "}\n",
        name);
}

glint_result glint_shader_emit(const glint_model *m, glint_shader_lang lang, int full,
                               char **out, glint_error *err)
{
    return glint_shader_emit_noted(m, lang, full, out, NULL, err);
}

/* The checks every emitter makes; the model at the end of m's scaled
 * chain must have a formula. */
static glint_result check_model(const glint_model *m, glint_shader_lang lang, glint_error *err)
{
    if (!m)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    if (lang != GLINT_SHADER_GLSL && lang != GLINT_SHADER_HLSL &&
        lang != GLINT_SHADER_GLSL_ES && lang != GLINT_SHADER_WGSL)
        return glint__fail(err, GLINT_ERR_INVALID, "unknown shader language %d", (int)lang);
    const glint_model *base = m;
    while (glint_model_scaled_base(base))
        base = glint_model_scaled_base(base);
    if (!glint_model_formula(base))
        return glint__fail(err, GLINT_ERR_INVALID, "%s has no formula to emit", base->name);
    return GLINT_OK;
}

glint_result glint_shader_emit_noted(const glint_model *m, glint_shader_lang lang, int full,
                                     char **out, char **notes, glint_error *err)
{
    *out = NULL;
    if (notes)
        *notes = NULL;
    glint_result r = check_model(m, lang, err);
    if (r != GLINT_OK)
        return r;
    char name[72];
    glint_shader_function_name(m, name, sizeof name);
    sink s = {0}, said = {0};
    sink *n = notes ? &said : NULL;
    if (!full)
        put_function(&s, n, lang == GLINT_SHADER_WGSL, m, name, 0);
    else if (lang == GLINT_SHADER_WGSL)
        put_wgsl_full(&s, n, m, name);
    else if (lang == GLINT_SHADER_GLSL || lang == GLINT_SHADER_GLSL_ES)
        put_glsl_full(&s, n, m, name, lang == GLINT_SHADER_GLSL_ES);
    else
        put_hlsl_full(&s, n, m, name);
    if (s.failed || said.failed) {
        free(s.buf);
        free(said.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    *out = s.buf;
    if (notes)
        *notes = said.buf;
    return GLINT_OK;
}

glint_result glint_shader_emit_bare(const glint_model *m, glint_shader_lang lang, char **out,
                                    glint_error *err)
{
    *out = NULL;
    glint_result r = check_model(m, lang, err);
    if (r != GLINT_OK)
        return r;
    char name[72];
    glint_shader_function_name(m, name, sizeof name);
    sink s = {0};
    put_function(&s, NULL, lang == GLINT_SHADER_WGSL, m, name, 1);
    if (s.failed) {
        free(s.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    *out = s.buf;
    return GLINT_OK;
}
