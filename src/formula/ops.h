/* Private: what each element-wise operation of a compiled formula computes,
 * in double and in float. The scalar forms, the uniform section and the
 * per-element calls of the block loops all come here, so that every form
 * performs the same IEEE operations. */
#ifndef GLINT_FORMULA_OPS_H
#define GLINT_FORMULA_OPS_H

#include <math.h>

#include "program.h"

static inline int glint__op_arity(glint__op op)
{
    if (op <= GLINT__OP_MAX)
        return 2;
    if (op == GLINT__OP_SELECT || op == GLINT__OP_FUSED)
        return 3;
    return 1; /* the functions of one argument, and COPY */
}

/* min and max as x86's MINPS and MAXPS compute them (the second operand
 * when either is NaN), which is also what the compiler makes of these
 * expressions when it vectorises them. */
static inline double glint__apply_f64(glint__op op, double a, double b, double c)
{
    switch (op) {
    case GLINT__OP_ADD: return a + b;
    case GLINT__OP_SUB: return a - b;
    case GLINT__OP_MUL: return a * b;
    case GLINT__OP_DIV: return a / b;
    case GLINT__OP_POW: return pow(a, b);
    case GLINT__OP_LT: return a < b ? 1.0 : 0.0;
    case GLINT__OP_LE: return a <= b ? 1.0 : 0.0;
    case GLINT__OP_GT: return a > b ? 1.0 : 0.0;
    case GLINT__OP_GE: return a >= b ? 1.0 : 0.0;
    case GLINT__OP_MIN: return a < b ? a : b;
    case GLINT__OP_MAX: return a > b ? a : b;
    case GLINT__OP_NEG: return -a;
    case GLINT__OP_EXP: return exp(a);
    case GLINT__OP_EXP2: return exp2(a);
    case GLINT__OP_LOG: return log(a);
    case GLINT__OP_LOG2: return log2(a);
    case GLINT__OP_SQRT: return sqrt(a);
    case GLINT__OP_ABS: return fabs(a);
    case GLINT__OP_ACOS: return acos(a);
    case GLINT__OP_SELECT: return a != 0.0 ? b : c;
    case GLINT__OP_COPY: return a;
    case GLINT__OP_FUSED: /* glint__apply_instr_f64 */
    case GLINT__OP_COUNT: break;
    }
    return NAN;
}

static inline float glint__apply_f32(glint__op op, float a, float b, float c)
{
    switch (op) {
    case GLINT__OP_ADD: return a + b;
    case GLINT__OP_SUB: return a - b;
    case GLINT__OP_MUL: return a * b;
    case GLINT__OP_DIV: return a / b;
    case GLINT__OP_POW: return powf(a, b);
    case GLINT__OP_LT: return a < b ? 1.0f : 0.0f;
    case GLINT__OP_LE: return a <= b ? 1.0f : 0.0f;
    case GLINT__OP_GT: return a > b ? 1.0f : 0.0f;
    case GLINT__OP_GE: return a >= b ? 1.0f : 0.0f;
    case GLINT__OP_MIN: return a < b ? a : b;
    case GLINT__OP_MAX: return a > b ? a : b;
    case GLINT__OP_NEG: return -a;
    case GLINT__OP_EXP: return expf(a);
    case GLINT__OP_EXP2: return exp2f(a);
    case GLINT__OP_LOG: return logf(a);
    case GLINT__OP_LOG2: return log2f(a);
    case GLINT__OP_SQRT: return sqrtf(a);
    case GLINT__OP_ABS: return fabsf(a);
    case GLINT__OP_ACOS: return acosf(a);
    case GLINT__OP_SELECT: return a != 0.0f ? b : c;
    case GLINT__OP_COPY: return a;
    case GLINT__OP_FUSED: /* glint__apply_instr_f32 */
    case GLINT__OP_COUNT: break;
    }
    return NAN;
}

/* An instruction's value from its operands' (fused pairs included). */
static inline double glint__apply_instr_f64(const glint__instr *in, double a, double b, double c)
{
    if (in->op != GLINT__OP_FUSED)
        return glint__apply_f64((glint__op)in->op, a, b, c);
    double t = glint__apply_f64((glint__op)in->op1, a, b, 0.0);
    return in->right ? glint__apply_f64((glint__op)in->op2, c, t, 0.0)
                     : glint__apply_f64((glint__op)in->op2, t, c, 0.0);
}

static inline float glint__apply_instr_f32(const glint__instr *in, float a, float b, float c)
{
    if (in->op != GLINT__OP_FUSED)
        return glint__apply_f32((glint__op)in->op, a, b, c);
    float t = glint__apply_f32((glint__op)in->op1, a, b, 0.0f);
    return in->right ? glint__apply_f32((glint__op)in->op2, c, t, 0.0f)
                     : glint__apply_f32((glint__op)in->op2, t, c, 0.0f);
}

#endif
