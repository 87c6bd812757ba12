/* Private to glint: a formula compiled for evaluation over blocks.
 *
 * Compiling folds the parts made of numbers alone (in double), hoists the
 * parts that depend on n and the parameters alone into a uniform section
 * (computed once per call, in double), merges repeated subexpressions, and
 * lays the rest (the parts that depend on c) out as a list of element-wise
 * operations over blocks of floats or doubles: one vectorisable loop per
 * operation. Every form (f64 and f32, scalar and batch, every SIMD level)
 * runs this one list, so that the f32 scalar form and the f32 batch form
 * at every level give the same bits, and the f64 forms likewise.
 *
 * A parameter's value is either a number given at call time or its own
 * definition (a formula in n and the parameters before it), computed at
 * call time in the uniform section. */
#ifndef GLINT_FORMULA_PROGRAM_H
#define GLINT_FORMULA_PROGRAM_H

#include <stddef.h>
#include <stdint.h>

#include "glint/formula.h"

/* A program is compiled from at most GLINT_FORMULA_MAX_NODES nodes in all
 * (the formula and its definitions together). A node makes at most one
 * instruction, but for a whole power x^k, which makes up to 8 and takes a
 * literal node of its own: at most 4 instructions a node. */
enum {
    GLINT__PROGRAM_MAX_INSTR = 4 * GLINT_FORMULA_MAX_NODES,
    /* n, the parameters, numbers and hoisted values */
    GLINT__PROGRAM_MAX_UNIFORMS =
        1 + GLINT_FORMULA_MAX_PARAMS + GLINT_FORMULA_MAX_NODES + GLINT__PROGRAM_MAX_INSTR,
    /* scratch of a batch call, in floats (the block length follows from the
     * slots a formula needs); the f64 forms take half as many doubles */
    GLINT__BLOCK_SCRATCH_FLOATS = 8192
};

/* The operations, each element-wise. */
typedef enum glint__op {
    GLINT__OP_ADD, GLINT__OP_SUB, GLINT__OP_MUL, GLINT__OP_DIV, GLINT__OP_POW,
    GLINT__OP_LT, GLINT__OP_LE, GLINT__OP_GT, GLINT__OP_GE, GLINT__OP_MIN, GLINT__OP_MAX,
    GLINT__OP_NEG, GLINT__OP_EXP, GLINT__OP_EXP2, GLINT__OP_LOG, GLINT__OP_LOG2,
    GLINT__OP_SQRT, GLINT__OP_ABS, GLINT__OP_ACOS,
    GLINT__OP_SELECT, /* a != 0 ? b : c */
    GLINT__OP_COPY,   /* a (a uniform into a varying slot, or a parameter's value) */
    /* Two of ADD SUB MUL DIV in one loop (one store instead of two): with
     * t = a op1 b, the value is t op2 c, or c op2 t when `right` is set.
     * Each operation rounds as it would alone: the same bits. */
    GLINT__OP_FUSED,
    GLINT__OP_COUNT
} glint__op;

/* Operand a, b or c is a uniform (bit 0, 1, 2 of `uniform`) or a varying
 * slot. Uniform instructions have every operand uniform. */
typedef struct glint__instr {
    uint8_t op, uniform;
    uint8_t op1, op2, right; /* GLINT__OP_FUSED */
    uint16_t dst, a, b, c;
} glint__instr;

typedef struct glint__program {
    int param_count;
    /* The uniform instructions: parameter p's definition is
     * [def_begin[p], def_begin[p + 1]) and ends by writing uniform 1 + p
     * (empty for a parameter without one); the formula's own hoisted part
     * is [def_begin[param_count], uinstr_count). */
    int def_begin[GLINT_FORMULA_MAX_PARAMS + 1];
    int uinstr_count;
    glint__instr uinstr[GLINT__PROGRAM_MAX_INSTR];
    /* uniform 0 is n, 1 + p parameter p, then numbers (preset) and
     * computed values */
    int uniform_count;
    double preset[GLINT__PROGRAM_MAX_UNIFORMS];
    /* The varying instructions over slots; slot 0 holds the clamped cosine
     * when they start. No instruction's destination is one of its
     * operands. */
    int vinstr_count;
    glint__instr vinstr[GLINT__PROGRAM_MAX_INSTR];
    int slot_count;
    int result_uniform; /* 1: the value is uniform `result` (it does not depend on c) */
    int result;
} glint__program;

/* Compiles f (whose parameters are 0..param_count-1) with the definitions
 * defs[p] (NULL where parameter p is given a number at call time; a
 * definition may use n and the parameters before p). GLINT_ERR_INVALID
 * when the trees have more than GLINT_FORMULA_MAX_NODES nodes in all. */
glint_result glint__program_compile(const glint_formula *f, const glint_formula *const *defs,
                                    int param_count, glint__program *out, glint_error *err);

/* The uniforms for exponent n: values[p] for each parameter p whose
 * defined[p] is 0, its definition where defined[p] is 1. u has
 * uniform_count entries. */
void glint__program_uniforms(const glint__program *p, double n, const double *values,
                             const unsigned char *defined, double *u);

/* The value at one cosine x, already clamped to [0, 1], from the uniforms;
 * the same bits as the batch forms give. */
double glint__program_eval_f64(const glint__program *p, const double *u, double x);
float glint__program_eval_f32(const glint__program *p, const double *u, float x);

/* The batch forms with the domain rules (clamp before, c < 0 gives 0 and
 * NaN gives NaN after), over any count; out may be cos. One per SIMD
 * level, all with the same results (block_<level>.c). */
typedef void (*glint__block_f32_fn)(const glint__program *p, const double *u, const float *cos,
                                    float *out, size_t count);
typedef void (*glint__block_f64_fn)(const glint__program *p, const double *u, const double *cos,
                                    double *out, size_t count);
void glint__block_f32_portable(const glint__program *p, const double *u, const float *cos,
                               float *out, size_t count);
void glint__block_f64_portable(const glint__program *p, const double *u, const double *cos,
                               double *out, size_t count);
#if GLINT_HAVE_X86_SIMD
void glint__block_f32_sse2(const glint__program *p, const double *u, const float *cos,
                           float *out, size_t count);
void glint__block_f64_sse2(const glint__program *p, const double *u, const double *cos,
                           double *out, size_t count);
void glint__block_f32_avx2(const glint__program *p, const double *u, const float *cos,
                           float *out, size_t count);
void glint__block_f64_avx2(const glint__program *p, const double *u, const double *cos,
                           double *out, size_t count);
void glint__block_f32_avx512(const glint__program *p, const double *u, const float *cos,
                             float *out, size_t count);
void glint__block_f64_avx512(const glint__program *p, const double *u, const double *cos,
                             double *out, size_t count);
#endif
#if GLINT_HAVE_NEON
void glint__block_f32_neon(const glint__program *p, const double *u, const float *cos,
                           float *out, size_t count);
void glint__block_f64_neon(const glint__program *p, const double *u, const double *cos,
                           double *out, size_t count);
#endif

/* The literal exponent k of a whole power x^k that the language computes
 * by multiplications (2 <= k <= 32), or 0 (parse.c). */
double glint__formula_whole_power(const glint_formula *f, int node);

#endif
