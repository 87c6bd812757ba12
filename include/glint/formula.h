/* glint/formula.h — the formula language in which lobes are written.
 *
 * A formula is an expression in c (the cosine, N·H), n (the specular
 * exponent), pi, decimal numbers (one '.' at most; neither inf nor 0 when
 * read, unless written as 0) and named parameters:
 *
 *     c / (0.5 n (1 - c^2) + n - n c + c)
 *     acos(c) < a ? 1 - acos(c)^2 / (a b) : 0
 *
 * Operators, loosest first (as in C and the shader languages, with ^ added):
 *   a ? b : c              right-associative; a true when nonzero
 *   < <= > >=              left-associative; 1 when true, 0 when false
 *   + -                    left-associative
 *   * /, juxtaposition     left-associative: "0.5 n (1 - c)" is 0.5 * n * (1 - c),
 *                          and "a / b c" is (a / b) * c; "2 3" and "1.2.3" are
 *                          refused, not products
 *   unary - and +          "-c^2" is -(c^2)
 *   ^                      right-associative: "a^b^c" is a^(b^c); "c^-n" is c^(-n)
 * Functions: exp exp2 log log2 sqrt abs acos (one argument), pow min max
 * (two), clamp(x, lo, hi). min(a, b) is a < b ? a : b and max(a, b) is
 * a > b ? a : b, as the x86 instructions compute them. A whole power
 * x^k with k a literal from 2 to 32 is computed by multiplications (as a
 * shader must, pow() of a negative base being undefined there); any other
 * power is pow().
 *
 * Limits, each refused with a message that names it: GLINT_FORMULA_MAX_TEXT
 * characters, GLINT_FORMULA_MAX_NODES nodes, GLINT_FORMULA_MAX_NESTING
 * levels of nested parentheses, calls, unary operators, powers and
 * conditionals, GLINT_FORMULA_MAX_PARAMS parameters of at most
 * GLINT_FORMULA_NAME_SIZE - 1 characters.
 *
 *     #include <glint/formula.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         const char *names[] = {"k"};
 *         glint_formula_scope scope = {.params = names, .param_count = 1, .allow_cos = 1};
 *         static glint_formula f;           // large (GLINT_FORMULA_MAX_NODES nodes)
 *         glint_error err;
 *         if (glint_formula_parse("c / (k n (1 - c^2) + n - n c + c)", &scope, &f, &err)
 *             != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);   // err.position: where
 *             return 1;
 *         }
 *         double k = 0.5;
 *         printf("%.9g\n", glint_formula_eval(&f, 0.9, 10.0, &k));   // 0.315789474
 *         return 0;
 *     }
 *
 * The tree evaluates as written: no domain rules (the model layer applies
 * them before a formula sees c), no folding. Nothing here allocates or
 * prints; every function is safe from any thread.
 */
#ifndef GLINT_FORMULA_H
#define GLINT_FORMULA_H

#include <stddef.h>

#include "glint/export.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
    GLINT_FORMULA_MAX_TEXT = 4096,
    GLINT_FORMULA_MAX_NODES = 512,
    GLINT_FORMULA_MAX_NESTING = 64,
    GLINT_FORMULA_MAX_PARAMS = 8,
    GLINT_FORMULA_NAME_SIZE = 32
};

/* Leaves, then operators, then functions; each with arg[] as listed. */
typedef enum glint_formula_op {
    GLINT_F_NUMBER,   /* value (pi is a number too) */
    GLINT_F_COS,      /* c */
    GLINT_F_EXPONENT, /* n */
    GLINT_F_PARAM,    /* the scope's parameter number arg[0] */
    GLINT_F_NEG,      /* -arg0 */
    GLINT_F_ADD,      /* arg0 + arg1, and so on */
    GLINT_F_SUB,
    GLINT_F_MUL,
    GLINT_F_DIV,
    GLINT_F_POW, /* arg0 ^ arg1, and pow(arg0, arg1) */
    GLINT_F_LT,
    GLINT_F_LE,
    GLINT_F_GT,
    GLINT_F_GE,
    GLINT_F_SELECT, /* arg0 ? arg1 : arg2 */
    GLINT_F_EXP,
    GLINT_F_EXP2,
    GLINT_F_LOG,
    GLINT_F_LOG2,
    GLINT_F_SQRT,
    GLINT_F_ABS,
    GLINT_F_ACOS,
    GLINT_F_MIN,
    GLINT_F_MAX,
    GLINT_F_CLAMP, /* clamp(arg0, arg1, arg2) = min(max(arg0, arg1), arg2) */
    GLINT_F_OP_COUNT
} glint_formula_op;

typedef struct glint_formula_node {
    glint_formula_op op;
    int arg[3];   /* node indices (earlier than this node), -1 if unused */
    double value; /* GLINT_F_NUMBER */
    int position; /* where the node starts in the parsed text */
} glint_formula_node;

/* A parsed formula: the nodes in the order they were made (every node's
 * arguments come before it), the root last made. */
typedef struct glint_formula {
    int count, root;
    int uses_cos, uses_exponent; /* 1 if c (n) appears */
    glint_formula_node node[GLINT_FORMULA_MAX_NODES];
} glint_formula;

/* The names a formula may use besides c, n and pi. */
typedef struct glint_formula_scope {
    const char *const *params; /* param_count names; GLINT_F_PARAM nodes index them */
    size_t param_count;
    int allow_cos; /* 0: c is refused (a parameter's definition, which depends on n alone) */
} glint_formula_scope;

/* Parses text. GLINT_ERR_SYNTAX with err->position set and a message
 * "formula 'TEXT': WHAT at position P" for text that does not parse, names
 * that are not in scope, and the limits above. A NULL scope allows c, n and
 * pi only. */
GLINT_API glint_result glint_formula_parse(const char *text, const glint_formula_scope *scope,
                                           glint_formula *out, glint_error *err);

/* The same for text[begin, end) of a longer text: positions and the quoted
 * text in messages are those of the whole text (a model spec, say). */
GLINT_API glint_result glint_formula_parse_span(const char *text, size_t begin, size_t end,
                                                const glint_formula_scope *scope,
                                                glint_formula *out, glint_error *err);

/* The tree's value at c and n with the scope's parameters params[0..],
 * in double, exactly as written. */
GLINT_API double glint_formula_eval(const glint_formula *f, double c, double n,
                                    const double *params);

/* The operator's or function's name as the language writes it: "+", "exp". */
GLINT_API const char *glint_formula_op_name(glint_formula_op op);

/* The language as one page of text (what `glint help formula` prints). */
GLINT_API const char *glint_formula_help(void);

#ifdef __cplusplus
}
#endif

#endif
