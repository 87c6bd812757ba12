/* Models written as formulas: the table's formula rows and the models a
 * user types ("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5"), the
 * scaled models MODEL(c; s n), copies, parameters, and their forms. */
#include <math.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../formula/syntax.h"
#include "lobe_internal.h"

struct glint__core {
    atomic_int refs; /* models that share it (a table row holds its own for good) */
    glint_formula formula;
    glint_formula *defs[GLINT_FORMULA_MAX_PARAMS]; /* NULL for a number */
    glint__program program;
    char *text; /* the name, the formula and the definitions' texts */
};

/* A model the caller owns. Its impl points into it: that is what a copy by
 * value (whose impl still points into the original) cannot carry. */
typedef struct heap_model {
    glint_model m; /* first: a glint_model * is a heap_model * */
    glint__model_impl impl;
    char *strings; /* a scaled model's name and formula; NULL otherwise */
} heap_model;

/* m as the heap model glint made at that address, or NULL (a table row, a
 * copy by value, a struct of the caller's). Only m itself is read. */
static heap_model *owned_heap(glint_model *m)
{
    if (!m || glint__model_is_row(m))
        return NULL;
    uintptr_t inside = (uintptr_t)m + offsetof(heap_model, impl);
    return (uintptr_t)m->impl == inside ? (heap_model *)m : NULL;
}

static void core_release(glint__core *k)
{
    if (!k || atomic_fetch_sub(&k->refs, 1) != 1)
        return;
    for (int i = 0; i < GLINT_FORMULA_MAX_PARAMS; i++)
        free(k->defs[i]);
    free(k->text);
    free(k);
}

static const glint__model_impl *impl_of(const glint_model *m)
{
    return m ? m->impl : NULL;
}

static const glint__core *core_of(const glint_model *m)
{
    const glint__model_impl *im = impl_of(m);
    return im && im->kind == GLINT__IMPL_FORMULA ? im->core : NULL;
}

/* ---- the forms of a formula model ---- */

typedef struct gathered {
    double values[GLINT_FORMULA_MAX_PARAMS];
    unsigned char defined[GLINT_FORMULA_MAX_PARAMS];
} gathered;

static void gather(const glint_model *m, gathered *g)
{
    for (size_t i = 0; i < GLINT_FORMULA_MAX_PARAMS; i++) {
        int here = i < m->param_count;
        g->values[i] = here ? m->params[i].value : NAN;
        g->defined[i] = (unsigned char)(here && m->params[i].expr != NULL);
    }
}

static void uniforms_of(const glint_model *m, const glint__core *k, double n, double *u)
{
    gathered g;
    gather(m, &g);
    glint__program_uniforms(&k->program, n, g.values, g.defined, u);
}

double glint__formula_f64(const glint_model *m, double cos, double n)
{
    if (isnan(cos))
        return cos;
    if (!(cos >= 0.0))
        return 0.0;
    const glint__core *k = core_of(m);
    double u[GLINT__PROGRAM_MAX_UNIFORMS];
    uniforms_of(m, k, n, u);
    double x = cos > 0.0 ? cos : 0.0; /* -0 counts as +0 */
    double y = glint__program_eval_f64(&k->program, u, x < 1.0 ? x : 1.0);
    return y != y ? NAN : y; /* the one quiet NaN, as the batch forms give */
}

float glint__formula_f32(const glint_model *m, float cos, float n)
{
    const glint__core *k = core_of(m);
    double u[GLINT__PROGRAM_MAX_UNIFORMS];
    uniforms_of(m, k, (double)n, u);
    /* the batch loops' domain rules, on one element */
    float v = cos > 0.0f ? cos : 0.0f;
    float y = glint__program_eval_f32(&k->program, u, v < 1.0f ? v : 1.0f);
    y = y != y ? NAN : y;
    y = cos >= 0.0f ? y : 0.0f;
    return cos != cos ? cos : y;
}

static void formula_batch_with(const glint_model *m, glint__block_f32_fn block, const float *cos,
                               float n, float *out, size_t count)
{
    if (count == 0)
        return;
    const glint__core *k = core_of(m);
    double u[GLINT__PROGRAM_MAX_UNIFORMS];
    uniforms_of(m, k, (double)n, u);
    block(&k->program, u, cos, out, count);
}

void glint__formula_batch(const glint_model *m, const float *cos, float n, float *out,
                          size_t count)
{
    formula_batch_with(m, glint__block_f32_best(), cos, n, out, count);
}

/* ---- scaled models ---- */

static double scale_of(const glint_model *m)
{
    return m->params[0].value;
}

static double scaled_f64(const glint_model *m, double cos, double n)
{
    const glint_model *b = impl_of(m)->base;
    return b->f64(b, cos, scale_of(m) * n);
}

static float scaled_f32(const glint_model *m, float cos, float n)
{
    const glint_model *b = impl_of(m)->base;
    return b->f32(b, cos, (float)(scale_of(m) * (double)n));
}

static void scaled_batch(const glint_model *m, const float *cos, float n, float *out,
                         size_t count)
{
    const glint_model *b = impl_of(m)->base;
    b->batch(b, cos, (float)(scale_of(m) * (double)n), out, count);
}

static void scaled_fast(const glint_model *m, const float *cos, float n, float *out,
                        size_t count)
{
    const glint_model *b = impl_of(m)->base;
    b->batch_fast(b, cos, (float)(scale_of(m) * (double)n), out, count);
}

void glint__impl_batch_at(const glint_model *m, glint_simd level, int fast, const float *cos,
                          float n, float *out, size_t count)
{
    const glint__model_impl *im = impl_of(m);
    if (im && im->kind == GLINT__IMPL_SCALED) {
        float sn = (float)(scale_of(m) * (double)n);
        if (fast)
            glint_model_batch_fast_simd(level, im->base, cos, sn, out, count);
        else
            glint_model_batch_simd(level, im->base, cos, sn, out, count);
        return;
    }
    formula_batch_with(m, glint__block_f32_level(level), cos, n, out, count);
}

void glint_model_batch_f64(const glint_model *m, const double *cos, double n, double *out,
                           size_t count)
{
    const glint__core *k = core_of(m);
    if (k && !glint_model_has_kernels(m)) {
        if (count == 0)
            return;
        double u[GLINT__PROGRAM_MAX_UNIFORMS];
        uniforms_of(m, k, n, u);
        glint__block_f64_best()(&k->program, u, cos, out, count);
        return;
    }
    for (size_t i = 0; i < count; i++)
        out[i] = m->f64(m, cos[i], n);
}

/* ---- operation counts, from the compiled list ---- */

static void count_op(glint_op_count *c, glint__op op)
{
    switch (op) {
    case GLINT__OP_MUL: c->mul++; break;
    case GLINT__OP_DIV: c->div++; break;
    case GLINT__OP_ADD:
    case GLINT__OP_SUB:
    case GLINT__OP_LT:
    case GLINT__OP_LE:
    case GLINT__OP_GT:
    case GLINT__OP_GE:
    case GLINT__OP_MIN:
    case GLINT__OP_MAX:
    case GLINT__OP_SELECT: c->add++; break;
    case GLINT__OP_POW:
    case GLINT__OP_EXP:
    case GLINT__OP_EXP2:
    case GLINT__OP_LOG:
    case GLINT__OP_LOG2:
    case GLINT__OP_SQRT:
    case GLINT__OP_ACOS: c->transcendental++; break;
    default: break; /* sign changes, abs and copies are free */
    }
}

static glint_op_count count_ops(const glint__program *p)
{
    glint_op_count c = {0, 0, 0, 0};
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        if (in->op == GLINT__OP_FUSED) {
            count_op(&c, (glint__op)in->op1);
            count_op(&c, (glint__op)in->op2);
        } else {
            count_op(&c, (glint__op)in->op);
        }
    }
    return c;
}

/* ---- parsing a model's text ---- */

/* A model's name may also have dashes and dots: "schlick-mod-k". */
static int is_model_name_char(char ch)
{
    return glint__is_name_char(ch) || ch == '-' || ch == '.';
}

static void trim(const char *s, size_t *b, size_t *e)
{
    while (*b < *e && glint__is_space(s[*b]))
        (*b)++;
    while (*e > *b && glint__is_space(s[*e - 1]))
        (*e)--;
}

/* A syntax error at `pos` of spec, in the words of glint_formula_parse. */
static glint_result spec_error(glint_error *err, const char *spec, size_t pos, const char *fmt,
                               ...) GLINT__PRINTF(4, 5);

static glint_result spec_error(glint_error *err, const char *spec, size_t pos, const char *fmt,
                               ...)
{
    if (!err)
        return GLINT_ERR_SYNTAX;
    char what[160];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return glint__formula_syntax_error(err, spec, pos, what);
}

typedef struct param_draft {
    char name[GLINT_FORMULA_NAME_SIZE];
    size_t name_pos;
    glint_formula *tree; /* a definition; NULL for a number */
    size_t expr_begin, expr_end;
    double value;
    int declared; /* in the text (else from the caller's values) */
    int used;
} param_draft;

typedef struct draft {
    const char *spec;
    size_t name_begin, name_end; /* empty: unnamed */
    size_t formula_begin, formula_end;
    param_draft param[GLINT_FORMULA_MAX_PARAMS];
    int count;
    glint_formula formula;
} draft;

static void draft_free(draft *d)
{
    for (int i = 0; i < d->count; i++)
        free(d->param[i].tree);
}

static int tree_is_number(const glint_formula *f)
{
    for (int i = 0; i < f->count; i++)
        if (f->node[i].op == GLINT_F_EXPONENT || f->node[i].op == GLINT_F_PARAM)
            return 0;
    return 1;
}

static void scope_of(const draft *d, int count, const char **names, glint_formula_scope *scope,
                     int allow_cos)
{
    for (int i = 0; i < count; i++)
        names[i] = d->param[i].name;
    scope->params = names;
    scope->param_count = (size_t)count;
    scope->allow_cos = allow_cos;
}

/* One "NAME = VALUE" of the definitions, text[b, e). */
static glint_result parse_definition(draft *d, size_t b, size_t e, glint_error *err)
{
    const char *s = d->spec;
    if (!glint__is_name_start(s[b]))
        return spec_error(err, s, b, "expected a parameter as NAME = VALUE");
    size_t q = b;
    while (q < e && glint__is_name_char(s[q]))
        q++;
    size_t len = q - b;
    if (len >= GLINT_FORMULA_NAME_SIZE)
        return spec_error(err, s, b, "the parameter's name is too long (at most %d characters)",
                          GLINT_FORMULA_NAME_SIZE - 1);
    if (glint__formula_reserved(s + b, len))
        return spec_error(err, s, b,
                          "'%.*s' cannot name a parameter (c, n, pi and the functions are taken)",
                          (int)len, s + b);
    for (int i = 0; i < d->count; i++)
        if (strlen(d->param[i].name) == len && strncmp(d->param[i].name, s + b, len) == 0)
            return spec_error(err, s, b, "the parameter '%.*s' is defined twice", (int)len,
                              s + b);
    if (d->count == GLINT_FORMULA_MAX_PARAMS)
        return spec_error(err, s, b, "more than %d parameters", GLINT_FORMULA_MAX_PARAMS);
    size_t r = q;
    while (r < e && glint__is_space(s[r]))
        r++;
    if (r >= e || s[r] != '=')
        return spec_error(err, s, r, "expected '=' after the parameter's name '%.*s'", (int)len,
                          s + b);
    size_t xb = r + 1, xe = e;
    while (xb < xe && glint__is_space(s[xb]))
        xb++;
    if (xb == xe)
        return spec_error(err, s, xb, "expected the value of '%.*s'", (int)len, s + b);
    param_draft *p = &d->param[d->count];
    memset(p, 0, sizeof *p);
    memcpy(p->name, s + b, len);
    p->name_pos = b;
    p->declared = 1;
    p->expr_begin = xb;
    p->expr_end = xe;
    p->tree = malloc(sizeof *p->tree);
    if (!p->tree)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    d->count++; /* owns the tree from here */
    const char *names[GLINT_FORMULA_MAX_PARAMS];
    glint_formula_scope scope;
    scope_of(d, d->count - 1, names, &scope, 0);
    glint_result res = glint_formula_parse_span(s, xb, xe, &scope, p->tree, err);
    if (res != GLINT_OK)
        return res;
    if (tree_is_number(p->tree)) {
        p->value = glint_formula_eval(p->tree, 0.0, 0.0, NULL);
        free(p->tree);
        p->tree = NULL;
        if (!isfinite(p->value))
            return spec_error(err, s, xb, "the value of '%s' is not finite", p->name);
    } else {
        p->value = NAN;
    }
    return GLINT_OK;
}

/* The parameters the formula uses, and those their definitions use. */
static void mark_used(draft *d)
{
    for (int i = 0; i < d->count; i++)
        d->param[i].used = 0;
    for (int i = 0; i < d->formula.count; i++)
        if (d->formula.node[i].op == GLINT_F_PARAM)
            d->param[d->formula.node[i].arg[0]].used = 1;
    for (int p = d->count - 1; p >= 0; p--) {
        const glint_formula *t = d->param[p].tree;
        if (!d->param[p].used || !t)
            continue;
        for (int i = 0; i < t->count; i++)
            if (t->node[i].op == GLINT_F_PARAM)
                d->param[t->node[i].arg[0]].used = 1;
    }
}

static glint_result parse_formula(draft *d, glint_error *err)
{
    const char *names[GLINT_FORMULA_MAX_PARAMS];
    glint_formula_scope scope;
    scope_of(d, d->count, names, &scope, 1);
    return glint_formula_parse_span(d->spec, d->formula_begin, d->formula_end, &scope,
                                    &d->formula, err);
}

/* Points a tree's parameters at their places once unused ones are dropped
 * (a parameter it names is used, so it has one). */
static void renumber(glint_formula *f, const int *index_of)
{
    for (int i = 0; i < f->count; i++)
        if (f->node[i].op == GLINT_F_PARAM)
            f->node[i].arg[0] = index_of[f->node[i].arg[0]];
}

/* Splits spec into name, formula and definitions, parses them, applies the
 * caller's values and checks what is used. */
static glint_result parse_draft(draft *d, const glint_param_value *values, size_t value_count,
                                glint_error *err)
{
    const char *s = d->spec;
    size_t b = 0, e = strlen(s);
    /* Spans are parsed as given (trailing space included, so that an error
     * at the end points past it) and stored trimmed. */
    while (b < e && glint__is_space(s[b]))
        b++;
    /* NAME = ... (a formula has no '=' of its own but in <= and >=) */
    d->name_begin = d->name_end = b;
    if (glint__is_name_start(s[b])) {
        size_t q = b;
        while (q < e && is_model_name_char(s[q]))
            q++;
        size_t r = q;
        while (r < e && glint__is_space(s[r]))
            r++;
        if (r < e && s[r] == '=' && s[r + 1] != '=') {
            d->name_end = q;
            b = r + 1;
            while (b < e && glint__is_space(s[b]))
                b++;
        }
    }
    const char *semi = memchr(s + b, ';', e - b);
    d->formula_begin = b;
    d->formula_end = semi ? (size_t)(semi - s) : e;
    if (semi) {
        /* definitions, split at ';' and at ',' outside parentheses */
        size_t start = (size_t)(semi - s) + 1;
        int depth = 0;
        for (size_t i = start; i <= e; i++) {
            char ch = i < e ? s[i] : '\0';
            if (ch == '(')
                depth++;
            else if (ch == ')')
                depth--;
            if (i < e && !(ch == ';' || (ch == ',' && depth <= 0)))
                continue;
            size_t db = start, de = i;
            while (db < de && glint__is_space(s[db]))
                db++;
            if (db < de) {
                glint_result r = parse_definition(d, db, de, err);
                if (r != GLINT_OK)
                    return r;
            }
            start = i + 1;
            if (ch == ';')
                depth = 0;
        }
    }
    /* the caller's values: replace a definition, or add a parameter */
    for (size_t v = 0; v < value_count; v++) {
        const char *name = values[v].name ? values[v].name : "";
        size_t len = strlen(name);
        if (!isfinite(values[v].value))
            return glint__fail(err, GLINT_ERR_DOMAIN, "parameter %s = %g: it must be finite",
                               name, values[v].value);
        int found = -1;
        for (int i = 0; i < d->count; i++)
            if (strcmp(d->param[i].name, name) == 0)
                found = i;
        if (found < 0) {
            int ok = len > 0 && len < GLINT_FORMULA_NAME_SIZE && glint__is_name_start(name[0]);
            for (size_t i = 0; ok && i < len; i++)
                ok = glint__is_name_char(name[i]);
            if (!ok || glint__formula_reserved(name, len))
                return glint__fail(err, GLINT_ERR_INVALID,
                                   "'%s' cannot name a parameter (a letter, then letters, "
                                   "digits or '_'; not c, n, pi or a function)",
                                   name);
            if (d->count == GLINT_FORMULA_MAX_PARAMS)
                return spec_error(err, s, d->formula_begin, "more than %d parameters",
                                  GLINT_FORMULA_MAX_PARAMS);
            found = d->count++;
            memset(&d->param[found], 0, sizeof d->param[found]);
            memcpy(d->param[found].name, name, len);
        }
        free(d->param[found].tree);
        d->param[found].tree = NULL;
        d->param[found].value = values[v].value;
    }
    glint_result r = parse_formula(d, err);
    if (r != GLINT_OK)
        return r;
    if (!d->formula.uses_cos)
        return spec_error(err, s, d->formula_begin,
                          "the formula does not use c, the cosine: a lobe depends on the angle");
    mark_used(d);
    int kept = 0, index_of[GLINT_FORMULA_MAX_PARAMS];
    for (int i = 0; i < d->count; i++) {
        index_of[i] = -1;
        if (!d->param[i].used && d->param[i].declared)
            return spec_error(err, s, d->param[i].name_pos,
                              "the parameter '%s' is defined but not used", d->param[i].name);
        if (!d->param[i].used)
            continue; /* a value the caller gave for another model */
        index_of[i] = kept;
        d->param[kept++] = d->param[i];
    }
    /* (only the caller's values can be unused, and they have no trees) */
    if (kept != d->count) {
        d->count = kept;
        renumber(&d->formula, index_of);
        for (int i = 0; i < kept; i++)
            if (d->param[i].tree)
                renumber(d->param[i].tree, index_of);
    }
    int nodes = d->formula.count;
    for (int i = 0; i < d->count; i++)
        nodes += d->param[i].tree ? d->param[i].tree->count : 0;
    if (nodes > GLINT_FORMULA_MAX_NODES)
        return spec_error(err, s, d->formula_begin,
                          "the formula and its definitions have %d nodes in all, more than %d",
                          nodes, GLINT_FORMULA_MAX_NODES);
    return GLINT_OK;
}

/* The core of a parsed draft: the trees, the program and the texts. The
 * draft's definitions move into it. */
static glint_result build_core(draft *d, glint__core **out, glint_error *err)
{
    const char *s = d->spec;
    trim(s, &d->formula_begin, &d->formula_end);
    for (int i = 0; i < d->count; i++)
        trim(s, &d->param[i].expr_begin, &d->param[i].expr_end);
    size_t name_len = d->name_end - d->name_begin;
    size_t formula_len = d->formula_end - d->formula_begin;
    size_t size = name_len + 1 + formula_len + 1;
    for (int i = 0; i < d->count; i++)
        size += d->param[i].tree ? d->param[i].expr_end - d->param[i].expr_begin + 1 : 0;
    glint__core *k = calloc(1, sizeof *k);
    char *text = malloc(size);
    if (!k || !text) {
        free(k);
        free(text);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    atomic_init(&k->refs, 1);
    k->text = text;
    k->formula = d->formula;
    const glint_formula *defs[GLINT_FORMULA_MAX_PARAMS] = {0};
    for (int i = 0; i < d->count; i++) {
        k->defs[i] = d->param[i].tree;
        defs[i] = k->defs[i];
        d->param[i].tree = NULL;
    }
    glint_result r = glint__program_compile(&k->formula, defs, d->count, &k->program, err);
    if (r != GLINT_OK) {
        core_release(k);
        return spec_error(err, s, d->formula_begin, "it is too large to compile");
    }
    *out = k;
    return GLINT_OK;
}

/* Fills a model from its draft and core. Texts go into the core. */
static void fill_model(glint_model *m, const draft *d, glint__core *k, glint__model_impl *impl)
{
    const char *s = d->spec;
    char *t = k->text;
    size_t name_len = d->name_end - d->name_begin;
    size_t formula_len = d->formula_end - d->formula_begin;
    char *formula = t;
    memcpy(formula, s + d->formula_begin, formula_len);
    formula[formula_len] = '\0';
    t += formula_len + 1;
    char *name = formula; /* unnamed: its text */
    if (name_len) {
        name = t;
        memcpy(name, s + d->name_begin, name_len);
        name[name_len] = '\0';
        t += name_len + 1;
    }
    memset(m, 0, sizeof *m);
    m->id = GLINT_MODEL_NONE;
    m->name = name;
    m->formula = m->stable = formula;
    m->origin = "";
    m->color = glint_model_palette(0);
    m->param_count = (size_t)d->count;
    for (int i = 0; i < d->count; i++) {
        glint_model_param *p = &m->params[i];
        memcpy(p->name, d->param[i].name, sizeof p->name);
        p->lo = -INFINITY;
        p->hi = INFINITY;
        if (k->defs[i]) {
            size_t len = d->param[i].expr_end - d->param[i].expr_begin;
            memcpy(t, s + d->param[i].expr_begin, len);
            t[len] = '\0';
            p->expr = t;
            p->value = NAN;
            t += len + 1;
        } else {
            p->value = d->param[i].value;
        }
    }
    m->ops = count_ops(&k->program);
    impl->kind = GLINT__IMPL_FORMULA;
    impl->core = k;
    impl->base = NULL;
    m->impl = impl;
    m->f64 = glint__formula_f64;
    m->f32 = glint__formula_f32;
    m->batch = m->batch_fast = glint__formula_batch;
}

static heap_model *heap_new(void)
{
    return calloc(1, sizeof(heap_model));
}

glint_model *glint__model_new(glint__model_impl **impl, size_t strings_size, char **strings)
{
    heap_model *h = heap_new();
    char *s = malloc(strings_size ? strings_size : 1);
    if (!h || !s) {
        free(h);
        free(s);
        return NULL;
    }
    h->strings = s;
    h->m.impl = &h->impl;
    *impl = &h->impl;
    *strings = s;
    return &h->m;
}

/* "k >= 0, m >= 1" */
static glint_result apply_bounds(glint_model *m, const char *bounds)
{
    const char *p = bounds;
    while (p && *p) {
        while (*p == ' ' || *p == ',')
            p++;
        if (!*p)
            break;
        char name[GLINT_FORMULA_NAME_SIZE] = "";
        size_t len = 0;
        while (glint__is_name_char(p[len]) && len + 1 < sizeof name)
            len++;
        memcpy(name, p, len);
        p += len;
        while (*p == ' ')
            p++;
        int ge = p[0] == '>' && p[1] == '=', le = p[0] == '<' && p[1] == '=';
        if (!ge && !le)
            return GLINT_ERR_INVALID;
        char *end;
        double v = strtod(p + 2, &end);
        int i = glint_model_param_index(m, name);
        if (i < 0 || end == p + 2)
            return GLINT_ERR_INVALID;
        if (ge)
            m->params[i].lo = v;
        else
            m->params[i].hi = v;
        p = end;
    }
    return GLINT_OK;
}

glint_result glint__formula_row_build(glint_model *row, const char *stable, const char *params,
                                      const char *bounds, glint_error *err)
{
    size_t len = strlen(stable) + (params ? strlen(params) : 0) + 4;
    char *spec = malloc(len);
    glint__model_impl *impl = malloc(sizeof *impl);
    if (!spec || !impl) {
        free(spec);
        free(impl);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    snprintf(spec, len, "%s%s%s", stable, params && *params ? " ; " : "", params ? params : "");
    draft d;
    memset(&d, 0, sizeof d);
    d.spec = spec;
    glint__core *k = NULL;
    glint_result r = parse_draft(&d, NULL, 0, err);
    if (r == GLINT_OK)
        r = build_core(&d, &k, err);
    draft_free(&d);
    if (r != GLINT_OK) {
        free(spec);
        free(impl);
        return r;
    }
    glint_model filled;
    fill_model(&filled, &d, k, impl);
    free(spec);
    /* the row keeps its texts, id, colour and flags, and its kernels if it
     * has them; the formula gives the rest */
    row->param_count = filled.param_count;
    memcpy(row->params, filled.params, sizeof row->params);
    row->impl = impl;
    if (row->id == GLINT_MODEL_NONE) {
        row->ops = filled.ops;
        row->f64 = filled.f64;
        row->f32 = filled.f32;
        row->batch = filled.batch;
        row->batch_fast = filled.batch_fast;
    }
    if (apply_bounds(row, bounds) != GLINT_OK)
        return glint__fail(err, GLINT_ERR_INVALID, "%s: bad bounds '%s'", row->name, bounds);
    return GLINT_OK;
}

glint_result glint__model_parse_formula(const char *spec, const glint_param_value *values,
                                       size_t value_count, glint_model **out, glint_error *err)
{
    *out = NULL;
    draft *d = calloc(1, sizeof *d);
    heap_model *h = heap_new();
    if (!d || !h) {
        free(d);
        free(h);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    d->spec = spec;
    glint__core *k = NULL;
    glint_result r = parse_draft(d, values, value_count, err);
    if (r == GLINT_OK)
        r = build_core(d, &k, err);
    if (r == GLINT_OK) {
        fill_model(&h->m, d, k, &h->impl);
        *out = &h->m;
    } else {
        free(h);
    }
    draft_free(d);
    free(d);
    return r;
}

glint_result glint_model_scaled(const glint_model *base, glint_model **out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    *out = NULL;
    if (!base)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    glint_model *copy;
    glint_result r = glint_model_copy(base, &copy, err);
    if (r != GLINT_OK)
        return r;
    size_t len = strlen(base->name);
    heap_model *h = heap_new();
    char *strings = malloc(2 * len + 64);
    if (!h || !strings) {
        free(h);
        free(strings);
        glint_model_free(copy);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    char *name = strings, *formula = strings + len + sizeof GLINT__SCALED_PREFIX;
    snprintf(name, len + sizeof GLINT__SCALED_PREFIX, GLINT__SCALED_PREFIX "%s", base->name);
    snprintf(formula, len + 32, "%s(c; s n)", base->name);
    glint_model *m = &h->m;
    m->id = GLINT_MODEL_NONE;
    m->name = name;
    m->formula = m->stable = formula;
    m->origin = "the model with its exponent scaled: f(c; s n)";
    m->ops = base->ops;
    m->color = base->color;
    m->param_count = 1;
    snprintf(m->params[0].name, sizeof m->params[0].name, "s");
    m->params[0].value = 1.0;
    m->params[0].lo = 0.0;
    m->params[0].hi = INFINITY;
    m->params[0].log_scale = 1;
    m->f64 = scaled_f64;
    m->f32 = scaled_f32;
    m->batch = scaled_batch;
    m->batch_fast = scaled_fast;
    h->impl.kind = GLINT__IMPL_SCALED;
    h->impl.base = copy;
    h->strings = strings;
    m->impl = &h->impl;
    *out = m;
    return GLINT_OK;
}

glint_result glint_model_copy(const glint_model *m, glint_model **out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    *out = NULL;
    if (!m)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    const glint__model_impl *im = impl_of(m);
    if (im && im->kind == GLINT__IMPL_SCALED) {
        glint_model *c;
        glint_result r = glint_model_scaled(im->base, &c, err);
        if (r != GLINT_OK)
            return r;
        c->params[0] = m->params[0];
        c->color = m->color;
        *out = c;
        return GLINT_OK;
    }
    heap_model *h = heap_new();
    if (!h)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    h->m = *m;
    h->m.flags &= ~GLINT_MODEL_TABLE;
    if (im) {
        h->impl = *im;
        if (h->impl.core)
            atomic_fetch_add(&h->impl.core->refs, 1);
    }
    h->m.impl = &h->impl; /* its owner tag, whatever it copied */
    *out = &h->m;
    return GLINT_OK;
}

glint_result glint_model_release(glint_model *m, glint_error *err)
{
    if (!m || glint__model_is_row(m))
        return GLINT_OK;
    heap_model *h = owned_heap(m);
    if (!h)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "not a model glint made: a copy by value owns nothing (free the "
                           "model it was copied from)");
    if (h->impl.kind == GLINT__IMPL_FORMULA)
        core_release(h->impl.core);
    if (h->impl.kind == GLINT__IMPL_SCALED)
        glint_model_release(h->impl.base, NULL);
    free(h->strings);
    free(h);
    return GLINT_OK;
}

void glint_model_free(glint_model *m)
{
    (void)glint_model_release(m, NULL);
}

int glint_model_param_index(const glint_model *m, const char *name)
{
    if (!m || !name)
        return -1;
    for (size_t i = 0; i < m->param_count; i++)
        if (strcmp(m->params[i].name, name) == 0)
            return (int)i;
    return -1;
}

glint_result glint_model_set_param(glint_model *m, const char *name, double value,
                                   glint_error *err)
{
    if (!m)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    if (glint__model_is_row(m))
        return glint__fail(err, GLINT_ERR_INVALID,
                           "%s is a row of the table: copy it to change its parameters",
                           m->name);
    int i = glint_model_param_index(m, name);
    if (i < 0)
        return glint__fail(err, GLINT_ERR_INVALID, "%s has no parameter '%s'", m->name,
                           name ? name : "(null)");
    if (!isfinite(value))
        return glint__fail(err, GLINT_ERR_DOMAIN, "parameter %s = %g: it must be finite", name,
                           value);
    m->params[i].value = value;
    m->params[i].expr = NULL;
    return GLINT_OK;
}

void glint_model_param_values(const glint_model *m, double n, double *values)
{
    if (!m)
        return;
    const glint__core *k = core_of(m);
    if (!k) {
        for (size_t i = 0; i < m->param_count; i++)
            values[i] = m->params[i].value;
        return;
    }
    double u[GLINT__PROGRAM_MAX_UNIFORMS];
    uniforms_of(m, k, n, u);
    for (size_t i = 0; i < m->param_count; i++)
        values[i] = u[1 + i];
}

void glint_model_params_text(const glint_model *m, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < m->param_count && used < size; i++) {
        int w = m->params[i].expr
                    ? snprintf(buf + used, size - used, "%s%s = %s", i ? ", " : "",
                               m->params[i].name, m->params[i].expr)
                    : snprintf(buf + used, size - used, "%s%s = %.9g", i ? ", " : "",
                               m->params[i].name, m->params[i].value);
        used += w > 0 ? (size_t)w : 0;
    }
}

const glint_formula *glint_model_formula(const glint_model *m)
{
    const glint__core *k = core_of(m);
    return k ? &k->formula : NULL;
}

const glint_formula *glint_model_param_formula(const glint_model *m, size_t i)
{
    const glint__core *k = core_of(m);
    if (!k || i >= m->param_count || !m->params[i].expr)
        return NULL;
    return k->defs[i];
}

int glint_model_param_uses_exponent(const glint_model *m, size_t i)
{
    const glint_formula *def = glint_model_param_formula(m, i);
    if (!def)
        return 0;
    if (def->uses_exponent)
        return 1;
    /* a definition names only the parameters before it: no cycle */
    for (int k = 0; k < def->count; k++) {
        const glint_formula_node *nd = &def->node[k];
        if (nd->op == GLINT_F_PARAM && (size_t)nd->arg[0] < i &&
            glint_model_param_uses_exponent(m, (size_t)nd->arg[0]))
            return 1;
    }
    return 0;
}

const glint_model *glint_model_scaled_base(const glint_model *m)
{
    const glint__model_impl *im = impl_of(m);
    return im && im->kind == GLINT__IMPL_SCALED ? im->base : NULL;
}

uint32_t glint_model_palette(size_t i)
{
    /* apart from the table's colours, dark enough on white */
    static const uint32_t colours[] = {0x7F3C8D, 0x11A579, 0xE73F74, 0x3969AC,
                                       0xDDAA33, 0x80BA5A, 0x008695, 0xCF1C90};
    return colours[i % (sizeof colours / sizeof colours[0])];
}
