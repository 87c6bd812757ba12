/* Formula text to expression tree to GLSL / HLSL. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "shader.h"

/* ---- parsing ---- */

typedef struct parser {
    const char *text, *p;
    glint_formula *f;
    const char *error; /* what went wrong, or NULL */
} parser;

static void skip_space(parser *ps)
{
    while (*ps->p == ' ')
        ps->p++;
}

static int node(parser *ps, glint_formula_op op, double value, int a, int b)
{
    if (ps->f->count == GLINT_FORMULA_MAX_NODES) {
        ps->error = "too long";
        return -1;
    }
    glint_formula_node *nd = &ps->f->node[ps->f->count];
    nd->op = op;
    nd->value = value;
    nd->a = a;
    nd->b = b;
    return ps->f->count++;
}

static int expr(parser *ps);

static int starts_primary(parser *ps)
{
    skip_space(ps);
    char ch = *ps->p;
    return isdigit((unsigned char)ch) || ch == '.' || ch == '(' || ch == 'c' || ch == 'n' ||
           strncmp(ps->p, "exp(", 4) == 0;
}

static int primary(parser *ps)
{
    skip_space(ps);
    const char *p = ps->p;
    if (isdigit((unsigned char)*p) || *p == '.') {
        char *end;
        double v = strtod(p, &end);
        ps->p = end;
        return node(ps, GLINT_F_NUMBER, v, -1, -1);
    }
    if (strncmp(p, "exp(", 4) == 0) {
        ps->p += 4;
        int a = expr(ps);
        skip_space(ps);
        if (a < 0 || *ps->p != ')') {
            ps->error = ps->error ? ps->error : "expected ')'";
            return -1;
        }
        ps->p++;
        return node(ps, GLINT_F_EXP, 0, a, -1);
    }
    if (*p == '(') {
        ps->p++;
        int a = expr(ps);
        skip_space(ps);
        if (a < 0 || *ps->p != ')') {
            ps->error = ps->error ? ps->error : "expected ')'";
            return -1;
        }
        ps->p++;
        return a;
    }
    if ((*p == 'c' || *p == 'n') && !isalnum((unsigned char)p[1])) {
        ps->p++;
        return node(ps, *p == 'c' ? GLINT_F_COS : GLINT_F_EXPONENT, 0, -1, -1);
    }
    ps->error = "expected a number, c, n, exp(...) or '('";
    return -1;
}

/* power = unary ['^' power]  (right-associative, tighter than '*') */
static int power(parser *ps)
{
    skip_space(ps);
    if (*ps->p == '-') {
        ps->p++;
        int a = power(ps);
        return a < 0 ? -1 : node(ps, GLINT_F_NEG, 0, a, -1);
    }
    int a = primary(ps);
    if (a < 0)
        return -1;
    skip_space(ps);
    if (*ps->p == '^') {
        ps->p++;
        int b = power(ps);
        return b < 0 ? -1 : node(ps, GLINT_F_POW, 0, a, b);
    }
    return a;
}

/* term = power (('*' | '/' | juxtaposition) power)* */
static int term(parser *ps)
{
    int a = power(ps);
    while (a >= 0) {
        skip_space(ps);
        char ch = *ps->p;
        if (ch == '*' || ch == '/') {
            ps->p++;
            int b = power(ps);
            a = b < 0 ? -1 : node(ps, ch == '*' ? GLINT_F_MUL : GLINT_F_DIV, 0, a, b);
        } else if (starts_primary(ps)) {
            int b = power(ps);
            a = b < 0 ? -1 : node(ps, GLINT_F_MUL, 0, a, b);
        } else {
            break;
        }
    }
    return a;
}

static int expr(parser *ps)
{
    int a = term(ps);
    while (a >= 0) {
        skip_space(ps);
        char ch = *ps->p;
        if (ch != '+' && ch != '-')
            break;
        ps->p++;
        int b = term(ps);
        a = b < 0 ? -1 : node(ps, ch == '+' ? GLINT_F_ADD : GLINT_F_SUB, 0, a, b);
    }
    return a;
}

glint_result glint_formula_parse(const char *text, glint_formula *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    parser ps = {text, text, out, NULL};
    int root = text ? expr(&ps) : -1;
    skip_space(&ps);
    if (root >= 0 && *ps.p)
        ps.error = "unexpected text";
    if (root < 0 || ps.error)
        return glint__fail(err, GLINT_ERR_INVALID, "formula '%s': %s at position %d",
                           text ? text : "", ps.error ? ps.error : "nothing to read",
                           text ? (int)(ps.p - text) : 0);
    out->root = root;
    return GLINT_OK;
}

static double eval_node(const glint_formula *f, int i, double c, double n)
{
    const glint_formula_node *nd = &f->node[i];
    switch (nd->op) {
    case GLINT_F_NUMBER: return nd->value;
    case GLINT_F_COS: return c;
    case GLINT_F_EXPONENT: return n;
    case GLINT_F_ADD: return eval_node(f, nd->a, c, n) + eval_node(f, nd->b, c, n);
    case GLINT_F_SUB: return eval_node(f, nd->a, c, n) - eval_node(f, nd->b, c, n);
    case GLINT_F_MUL: return eval_node(f, nd->a, c, n) * eval_node(f, nd->b, c, n);
    case GLINT_F_DIV: return eval_node(f, nd->a, c, n) / eval_node(f, nd->b, c, n);
    case GLINT_F_POW: return pow(eval_node(f, nd->a, c, n), eval_node(f, nd->b, c, n));
    case GLINT_F_NEG: return -eval_node(f, nd->a, c, n);
    case GLINT_F_EXP: return exp(eval_node(f, nd->a, c, n));
    }
    return NAN;
}

double glint_formula_eval(const glint_formula *f, double c, double n)
{
    return eval_node(f, f->root, c, n);
}

/* ---- emitting ---- */

typedef struct sink {
    char *buf;
    size_t len, cap;
    int failed;
} sink;

static void put(sink *s, const char *fmt, ...) GLINT__PRINTF(2, 3);
static void put(sink *s, const char *fmt, ...)
{
    if (s->failed)
        return;
    va_list ap;
    va_start(ap, fmt);
    int need = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (need < 0) {
        s->failed = 1;
        return;
    }
    if (s->len + (size_t)need + 1 > s->cap) {
        size_t cap = s->cap ? s->cap : 1024;
        while (cap < s->len + (size_t)need + 1)
            cap *= 2;
        char *grown = realloc(s->buf, cap);
        if (!grown) {
            s->failed = 1;
            return;
        }
        s->buf = grown;
        s->cap = cap;
    }
    va_start(ap, fmt);
    vsnprintf(s->buf + s->len, s->cap - s->len, fmt, ap);
    va_end(ap);
    s->len += (size_t)need;
}

/* A float literal both languages read as float: "0.5", "1.0". */
static void put_number(sink *s, double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.9g", v);
    put(s, "%s%s", buf, strpbrk(buf, ".e") ? "" : ".0");
}

static void put_node(sink *s, const glint_formula *f, int i)
{
    const glint_formula_node *nd = &f->node[i];
    static const char ops[] = {[GLINT_F_ADD] = '+', [GLINT_F_SUB] = '-', [GLINT_F_MUL] = '*',
                               [GLINT_F_DIV] = '/'};
    switch (nd->op) {
    case GLINT_F_NUMBER: put_number(s, nd->value); break;
    case GLINT_F_COS: put(s, "c"); break;
    case GLINT_F_EXPONENT: put(s, "n"); break;
    case GLINT_F_ADD:
    case GLINT_F_SUB:
    case GLINT_F_MUL:
    case GLINT_F_DIV:
        put(s, "(");
        put_node(s, f, nd->a);
        put(s, " %c ", ops[nd->op]);
        put_node(s, f, nd->b);
        put(s, ")");
        break;
    case GLINT_F_POW:
        /* A square is a product: pow() of a negative base is undefined in
         * both languages, and the product is exact. */
        if (f->node[nd->b].op == GLINT_F_NUMBER && f->node[nd->b].value == 2.0) {
            put(s, "(");
            put_node(s, f, nd->a);
            put(s, " * ");
            put_node(s, f, nd->a);
            put(s, ")");
        } else {
            put(s, "pow(");
            put_node(s, f, nd->a);
            put(s, ", ");
            put_node(s, f, nd->b);
            put(s, ")");
        }
        break;
    case GLINT_F_NEG:
        put(s, "(-");
        put_node(s, f, nd->a);
        put(s, ")");
        break;
    case GLINT_F_EXP:
        put(s, "exp(");
        put_node(s, f, nd->a);
        put(s, ")");
        break;
    }
}

void glint_shader_function_name(glint_model_id model, char *buf, size_t size)
{
    const glint_model *m = glint_model_get(model);
    snprintf(buf, size, "glint_%s", m ? m->name : "unknown");
    for (char *p = buf; *p; p++)
        if (!isalnum((unsigned char)*p))
            *p = '_';
}

static void put_function(sink *s, const glint_model *m, const glint_formula *f, const char *name)
{
    put(s,
        "// %s: %s\n"
        "// %s\n"
        "// Domain as in glint: NaN gives NaN, c < 0 gives 0, c > 1 counts as 1;\n"
        "// n finite and > 0.\n"
        "float %s(float c, float n)\n{\n"
        "    if (isnan(c))\n        return c;\n"
        "    if (c < 0.0)\n        return 0.0;\n"
        "    c = min(c, 1.0);\n"
        "    return ",
        m->name, m->formula, m->origin, name);
    put_node(s, f, f->root);
    put(s, ";\n}\n");
}

static void put_glsl_full(sink *s, const glint_model *m, const glint_formula *f, const char *name)
{
    put(s,
        "// glint: the vertex shader for the %s lobe (%s).\n"
        "#version 450 core\n"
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
        "// ---- fragment ----\n"
        "// glint: Blinn/Phong shading as glint render does it, linear light out\n"
        "// (encode sRGB on the way to 8 bits).\n"
        "#version 450 core\n"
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
        "out vec4 frag_color;\n\n",
        m->name, m->formula);
    put_function(s, m, f, name);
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

static void put_hlsl_full(sink *s, const glint_model *m, const glint_formula *f, const char *name)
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
    put_function(s, m, f, name);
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

glint_result glint_shader_emit(glint_model_id model, glint_shader_lang lang, int full, char **out,
                               glint_error *err)
{
    *out = NULL;
    const glint_model *m = glint_model_get(model);
    if (!m)
        return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "unknown model id %d", (int)model);
    if (lang != GLINT_SHADER_GLSL && lang != GLINT_SHADER_HLSL)
        return glint__fail(err, GLINT_ERR_INVALID, "unknown shader language %d", (int)lang);
    glint_formula f;
    glint_result r = glint_formula_parse(m->formula, &f, err);
    if (r != GLINT_OK)
        return r;
    char name[64];
    glint_shader_function_name(model, name, sizeof name);
    sink s = {0};
    if (!full)
        put_function(&s, m, &f, name);
    else if (lang == GLINT_SHADER_GLSL)
        put_glsl_full(&s, m, &f, name);
    else
        put_hlsl_full(&s, m, &f, name);
    if (s.failed) {
        free(s.buf);
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    }
    *out = s.buf;
    return GLINT_OK;
}
