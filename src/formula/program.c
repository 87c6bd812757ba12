/* Formula trees compiled to a uniform section and a list of element-wise
 * operations (see program.h), and the scalar evaluation of that list. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "../common/error.h"
#include "ops.h"
#include "program.h"

typedef enum value_kind { V_CONST, V_UNIFORM, V_VARYING } value_kind;

typedef struct value {
    value_kind kind;
    int index;    /* uniform index, or varying temporary */
    double c;     /* V_CONST */
} value;

typedef struct compiler {
    glint__program *p;
    int segment_begin; /* the uniform segment being written: merging stays inside it */
    int temp_count;    /* varying temporaries (0 is the cosine) */
    int failed;
} compiler;

static value constant(double c)
{
    return (value){V_CONST, 0, c};
}

/* The uniform index holding the number c (one preset per distinct value). */
static int intern(compiler *k, double c)
{
    glint__program *p = k->p;
    for (int i = 1 + p->param_count; i < p->uniform_count; i++)
        if (!isnan(p->preset[i]) && memcmp(&p->preset[i], &c, sizeof c) == 0)
            return i;
    if (p->uniform_count >= GLINT__PROGRAM_MAX_UNIFORMS) {
        k->failed = 1;
        return 0;
    }
    p->preset[p->uniform_count] = c;
    return p->uniform_count++;
}

static int new_uniform(compiler *k)
{
    glint__program *p = k->p;
    if (p->uniform_count >= GLINT__PROGRAM_MAX_UNIFORMS) {
        k->failed = 1;
        return 0;
    }
    p->preset[p->uniform_count] = NAN; /* computed */
    return p->uniform_count++;
}

/* An operand's index: a uniform's (numbers interned), or a temporary's. */
static int operand(compiler *k, value v)
{
    return v.kind == V_CONST ? intern(k, v.c) : v.index;
}

static value emit(compiler *k, glint__op op, int nargs, value a, value b, value c)
{
    value args[3] = {a, b, c};
    int varying = 0, all_const = 1;
    for (int i = 0; i < nargs; i++) {
        varying |= args[i].kind == V_VARYING;
        all_const &= args[i].kind == V_CONST;
    }
    if (all_const)
        return constant(glint__apply_f64(op, args[0].c, nargs > 1 ? args[1].c : 0.0,
                                         nargs > 2 ? args[2].c : 0.0));
    glint__instr in = {.op = (uint8_t)op};
    uint16_t idx[3] = {0, 0, 0};
    for (int i = 0; i < nargs; i++) {
        idx[i] = (uint16_t)operand(k, args[i]);
        if (args[i].kind != V_VARYING)
            in.uniform |= (uint8_t)(1u << i);
    }
    in.a = idx[0];
    in.b = idx[1];
    in.c = idx[2];
    glint__program *p = k->p;
    if (varying) {
        for (int i = 0; i < p->vinstr_count; i++) {
            const glint__instr *o = &p->vinstr[i];
            if (o->op == in.op && o->uniform == in.uniform && o->a == in.a && o->b == in.b &&
                o->c == in.c)
                return (value){V_VARYING, o->dst, 0};
        }
        if (p->vinstr_count >= GLINT__PROGRAM_MAX_INSTR || k->temp_count >= GLINT__PROGRAM_MAX_INSTR + 1) {
            k->failed = 1;
            return constant(NAN);
        }
        in.dst = (uint16_t)k->temp_count++;
        p->vinstr[p->vinstr_count++] = in;
        return (value){V_VARYING, in.dst, 0};
    }
    for (int i = k->segment_begin; i < p->uinstr_count; i++) {
        const glint__instr *o = &p->uinstr[i];
        if (o->op == in.op && o->uniform == in.uniform && o->a == in.a && o->b == in.b &&
            o->c == in.c && o->op != GLINT__OP_COPY)
            return (value){V_UNIFORM, o->dst, 0};
    }
    if (p->uinstr_count >= GLINT__PROGRAM_MAX_INSTR) {
        k->failed = 1;
        return constant(NAN);
    }
    in.dst = (uint16_t)new_uniform(k);
    p->uinstr[p->uinstr_count++] = in;
    return (value){V_UNIFORM, in.dst, 0};
}

static value emit1(compiler *k, glint__op op, value a)
{
    return emit(k, op, 1, a, constant(0), constant(0));
}

static value emit2(compiler *k, glint__op op, value a, value b)
{
    return emit(k, op, 2, a, b, constant(0));
}

/* x^k by binary powering, the way glint_formula_eval and the shaders do it. */
static value whole_power(compiler *k, value x, int e)
{
    value r = constant(1), b = x;
    int first = 1;
    while (e) {
        if (e & 1) {
            r = first ? b : emit2(k, GLINT__OP_MUL, r, b);
            first = 0;
        }
        e >>= 1;
        if (e)
            b = emit2(k, GLINT__OP_MUL, b, b);
    }
    return r;
}

static glint__op binary_op(glint_formula_op op)
{
    switch (op) {
    case GLINT_F_ADD: return GLINT__OP_ADD;
    case GLINT_F_SUB: return GLINT__OP_SUB;
    case GLINT_F_MUL: return GLINT__OP_MUL;
    case GLINT_F_DIV: return GLINT__OP_DIV;
    case GLINT_F_POW: return GLINT__OP_POW;
    case GLINT_F_LT: return GLINT__OP_LT;
    case GLINT_F_LE: return GLINT__OP_LE;
    case GLINT_F_GT: return GLINT__OP_GT;
    case GLINT_F_GE: return GLINT__OP_GE;
    case GLINT_F_MIN: return GLINT__OP_MIN;
    case GLINT_F_MAX: return GLINT__OP_MAX;
    default: return GLINT__OP_COUNT;
    }
}

static glint__op unary_op(glint_formula_op op)
{
    switch (op) {
    case GLINT_F_NEG: return GLINT__OP_NEG;
    case GLINT_F_EXP: return GLINT__OP_EXP;
    case GLINT_F_EXP2: return GLINT__OP_EXP2;
    case GLINT_F_LOG: return GLINT__OP_LOG;
    case GLINT_F_LOG2: return GLINT__OP_LOG2;
    case GLINT_F_SQRT: return GLINT__OP_SQRT;
    case GLINT_F_ABS: return GLINT__OP_ABS;
    case GLINT_F_ACOS: return GLINT__OP_ACOS;
    default: return GLINT__OP_COUNT;
    }
}

/* The tree's value, node by node (arguments come before their node). */
static value compile_tree(compiler *k, const glint_formula *f)
{
    value v[GLINT_FORMULA_MAX_NODES];
    for (int i = 0; i < f->count && !k->failed; i++) {
        const glint_formula_node *nd = &f->node[i];
        value a = nd->arg[0] >= 0 ? v[nd->arg[0]] : constant(0);
        value b = nd->arg[1] >= 0 ? v[nd->arg[1]] : constant(0);
        value c = nd->arg[2] >= 0 ? v[nd->arg[2]] : constant(0);
        switch (nd->op) {
        case GLINT_F_NUMBER: v[i] = constant(nd->value); break;
        case GLINT_F_COS: v[i] = (value){V_VARYING, 0, 0}; break;
        case GLINT_F_EXPONENT: v[i] = (value){V_UNIFORM, 0, 0}; break;
        case GLINT_F_PARAM: v[i] = (value){V_UNIFORM, 1 + nd->arg[0], 0}; break;
        case GLINT_F_POW: {
            double e = glint__formula_whole_power(f, i);
            v[i] = e != 0 ? whole_power(k, a, (int)e) : emit2(k, GLINT__OP_POW, a, b);
            break;
        }
        case GLINT_F_SELECT:
            if (a.kind == V_CONST) /* a fixed condition picks its side */
                v[i] = a.c != 0.0 ? b : c;
            else
                v[i] = emit(k, GLINT__OP_SELECT, 3, a, b, c);
            break;
        case GLINT_F_CLAMP:
            v[i] = emit2(k, GLINT__OP_MIN, emit2(k, GLINT__OP_MAX, a, b), c);
            break;
        default:
            if (unary_op(nd->op) != GLINT__OP_COUNT)
                v[i] = emit1(k, unary_op(nd->op), a);
            else if (binary_op(nd->op) != GLINT__OP_COUNT)
                v[i] = emit2(k, binary_op(nd->op), a, b);
            else
                k->failed = 1;
            break;
        }
    }
    return f->root >= 0 && f->root < f->count ? v[f->root] : constant(NAN);
}

/* Drops the varying instructions whose values nothing reads (a fixed
 * condition can leave one side of a select unused), keeping temporary
 * `keep` alive. live has one entry a temporary. */
static void drop_unused(glint__program *p, int keep, unsigned char *live, int temps)
{
    memset(live, 0, (size_t)temps);
    if (keep >= 0)
        live[keep] = 1;
    for (int i = p->vinstr_count - 1; i >= 0; i--) {
        const glint__instr *in = &p->vinstr[i];
        if (!live[in->dst])
            continue;
        uint16_t ops[3] = {in->a, in->b, in->c};
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++)
            if (!(((unsigned)in->uniform >> j) & 1u))
                live[ops[j]] = 1;
    }
    int out = 0;
    for (int i = 0; i < p->vinstr_count; i++)
        if (live[p->vinstr[i].dst])
            p->vinstr[out++] = p->vinstr[i];
    p->vinstr_count = out;
}

/* The uniform instructions of the formula's own segment that nothing
 * reads: only what the varying part or the result needs stays. */
static void drop_unused_uniforms(glint__program *p, int result_uniform)
{
    unsigned char live[GLINT__PROGRAM_MAX_UNIFORMS];
    memset(live, 0, sizeof live);
    if (result_uniform >= 0)
        live[result_uniform] = 1;
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        uint16_t ops[3] = {in->a, in->b, in->c};
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++)
            if (((unsigned)in->uniform >> j) & 1u)
                live[ops[j]] = 1;
    }
    int begin = p->def_begin[p->param_count];
    for (int i = p->uinstr_count - 1; i >= begin; i--) {
        const glint__instr *in = &p->uinstr[i];
        if (!live[in->dst])
            continue;
        uint16_t ops[3] = {in->a, in->b, in->c};
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++)
            live[ops[j]] = 1;
    }
    int out = begin;
    for (int i = begin; i < p->uinstr_count; i++)
        if (live[p->uinstr[i].dst])
            p->uinstr[out++] = p->uinstr[i];
    p->uinstr_count = out;
}

enum { MAX_TEMPS = GLINT__PROGRAM_MAX_INSTR + 1 };

static int is_arithmetic(const glint__instr *in)
{
    return in->op == GLINT__OP_ADD || in->op == GLINT__OP_SUB || in->op == GLINT__OP_MUL ||
           in->op == GLINT__OP_DIV;
}

/* Merges each arithmetic instruction whose value only the next one reads,
 * once, into that one (GLINT__OP_FUSED). Temporaries, before slots. */
static void fuse_pairs(glint__program *p, int temps, int result)
{
    int uses[MAX_TEMPS];
    memset(uses, 0, (size_t)temps * sizeof *uses);
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        uint16_t ops[3] = {in->a, in->b, in->c};
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++)
            if (!(((unsigned)in->uniform >> j) & 1u))
                uses[ops[j]]++;
    }
    int out = 0;
    for (int i = 0; i < p->vinstr_count; i++) {
        glint__instr first = p->vinstr[i];
        if (i + 1 < p->vinstr_count && is_arithmetic(&first) && first.dst != result &&
            uses[first.dst] == 1 && is_arithmetic(&p->vinstr[i + 1])) {
            const glint__instr *next = &p->vinstr[i + 1];
            int left = !(next->uniform & 1u) && next->a == first.dst;
            int right = !(next->uniform & 2u) && next->b == first.dst;
            if (left != right) {
                glint__instr f = {.op = GLINT__OP_FUSED, .op1 = first.op, .op2 = next->op,
                                  .right = (uint8_t)right, .dst = next->dst,
                                  .a = first.a, .b = first.b};
                f.uniform = first.uniform & 3u;
                if (left) {
                    f.c = next->b;
                    f.uniform |= (uint8_t)((next->uniform & 2u) << 1);
                } else {
                    f.c = next->a;
                    f.uniform |= (uint8_t)((next->uniform & 1u) << 2);
                }
                p->vinstr[out++] = f;
                i++;
                continue;
            }
        }
        p->vinstr[out++] = first;
    }
    p->vinstr_count = out;
}

/* Slots for the varying temporaries: a slot is reused once its value's
 * last use is past, but never as the destination of an instruction that
 * reads it, so that every loop runs over distinct arrays. */
static void allocate_slots(glint__program *p, int temps, int result)
{
    int last[MAX_TEMPS], slot_of[MAX_TEMPS];
    unsigned char busy[MAX_TEMPS];
    for (int t = 0; t < temps; t++)
        last[t] = slot_of[t] = -1;
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        uint16_t ops[3] = {in->a, in->b, in->c};
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++)
            if (!(((unsigned)in->uniform >> j) & 1u))
                last[ops[j]] = i;
    }
    if (result >= 0)
        last[result] = p->vinstr_count; /* alive to the end */
    memset(busy, 0, sizeof busy);
    int slots = 1;
    slot_of[0] = 0; /* the cosine, written before the first instruction */
    busy[0] = last[0] >= 0;
    for (int i = 0; i < p->vinstr_count; i++) {
        glint__instr *in = &p->vinstr[i];
        uint16_t *ops[3] = {&in->a, &in->b, &in->c};
        int s = 0;
        while (busy[s])
            s++;
        busy[s] = 1;
        slots = s + 1 > slots ? s + 1 : slots;
        int temp = in->dst;
        slot_of[temp] = s;
        for (int j = 0; j < glint__op_arity((glint__op)in->op); j++) {
            if (((unsigned)in->uniform >> j) & 1u)
                continue;
            int t = *ops[j];
            *ops[j] = (uint16_t)slot_of[t];
            if (last[t] == i)
                busy[slot_of[t]] = 0;
        }
        in->dst = (uint16_t)s;
    }
    p->slot_count = slots;
    p->result = result >= 0 ? slot_of[result] : 0;
}

static int count_nodes(const glint_formula *f)
{
    return f ? f->count : 0;
}

glint_result glint__program_compile(const glint_formula *f, const glint_formula *const *defs,
                                    int param_count, glint__program *out, glint_error *err)
{
    if (!f || param_count < 0 || param_count > GLINT_FORMULA_MAX_PARAMS)
        return glint__fail(err, GLINT_ERR_INVALID, "no formula, or too many parameters");
    int nodes = count_nodes(f);
    for (int p = 0; p < param_count; p++)
        nodes += defs ? count_nodes(defs[p]) : 0;
    if (nodes > GLINT_FORMULA_MAX_NODES)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "the formula and its definitions have %d nodes in all: at most %d",
                           nodes, GLINT_FORMULA_MAX_NODES);
    memset(out, 0, sizeof *out);
    out->param_count = param_count;
    out->uniform_count = 1 + param_count;
    for (int i = 0; i < out->uniform_count; i++)
        out->preset[i] = NAN;
    compiler k = {.p = out};

    for (int p = 0; p < param_count; p++) {
        out->def_begin[p] = out->uinstr_count;
        k.segment_begin = out->uinstr_count;
        const glint_formula *d = defs ? defs[p] : NULL;
        if (!d)
            continue;
        value v = compile_tree(&k, d);
        if (v.kind == V_VARYING) /* the definition's scope has no c */
            k.failed = 1;
        if (k.failed)
            break;
        if (out->uinstr_count >= GLINT__PROGRAM_MAX_INSTR) {
            k.failed = 1;
            break;
        }
        glint__instr copy = {.op = GLINT__OP_COPY, .uniform = 1, .dst = (uint16_t)(1 + p),
                             .a = (uint16_t)operand(&k, v)};
        out->uinstr[out->uinstr_count++] = copy;
    }
    out->def_begin[param_count] = out->uinstr_count;
    k.segment_begin = out->uinstr_count;
    k.temp_count = 1;
    value r = k.failed ? constant(NAN) : compile_tree(&k, f);
    if (k.failed)
        return glint__fail(err, GLINT_ERR_INVALID, "the formula is too large to compile");

    int varying = r.kind == V_VARYING;
    out->result_uniform = !varying;
    int result_uniform = varying ? -1 : operand(&k, r);
    if (k.failed)
        return glint__fail(err, GLINT_ERR_INVALID, "the formula is too large to compile");
    unsigned char live[MAX_TEMPS];
    drop_unused(out, varying ? r.index : -1, live, k.temp_count);
    drop_unused_uniforms(out, result_uniform);
    fuse_pairs(out, k.temp_count, varying ? r.index : -1);
    allocate_slots(out, k.temp_count, varying ? r.index : -1);
    if (!varying)
        out->result = result_uniform;
    return GLINT_OK;
}

void glint__program_uniforms(const glint__program *p, double n, const double *values,
                             const unsigned char *defined, double *u)
{
    memcpy(u, p->preset, (size_t)p->uniform_count * sizeof *u);
    u[0] = n;
    for (int k = 0; k < p->param_count; k++) {
        if (defined && defined[k]) {
            for (int i = p->def_begin[k]; i < p->def_begin[k + 1]; i++) {
                const glint__instr *in = &p->uinstr[i];
                u[in->dst] = glint__apply_f64((glint__op)in->op, u[in->a], u[in->b], u[in->c]);
            }
        } else {
            u[1 + k] = values ? values[k] : NAN;
        }
    }
    for (int i = p->def_begin[p->param_count]; i < p->uinstr_count; i++) {
        const glint__instr *in = &p->uinstr[i];
        u[in->dst] = glint__apply_f64((glint__op)in->op, u[in->a], u[in->b], u[in->c]);
    }
}

double glint__program_eval_f64(const glint__program *p, const double *u, double x)
{
    double s[MAX_TEMPS];
    s[0] = x;
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        double a = in->uniform & 1u ? u[in->a] : s[in->a];
        double b = in->uniform & 2u ? u[in->b] : s[in->b];
        double c = in->uniform & 4u ? u[in->c] : s[in->c];
        s[in->dst] = glint__apply_instr_f64(in, a, b, c);
    }
    return p->result_uniform ? u[p->result] : s[p->result];
}

float glint__program_eval_f32(const glint__program *p, const double *u, float x)
{
    float s[MAX_TEMPS];
    s[0] = x;
    for (int i = 0; i < p->vinstr_count; i++) {
        const glint__instr *in = &p->vinstr[i];
        float a = in->uniform & 1u ? (float)u[in->a] : s[in->a];
        float b = in->uniform & 2u ? (float)u[in->b] : s[in->b];
        float c = in->uniform & 4u ? (float)u[in->c] : s[in->c];
        s[in->dst] = glint__apply_instr_f32(in, a, b, c);
    }
    return p->result_uniform ? (float)u[p->result] : s[p->result];
}
