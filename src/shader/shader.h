/* shader.h — the models as shader source, generated from the model table.
 *
 * Each model's formula text ("c / (0.5 n (1 - c^2) + n - n c + c)") is
 * parsed into an expression tree once and emitted as GLSL or HLSL; the
 * same tree evaluates in C, which is how the tests hold the formula text
 * to the model's f64 function. The emitted function applies the domain
 * rules of every other form: NaN gives NaN, c < 0 gives 0, c > 1 counts as
 * 1.
 *
 *     char *src = NULL;
 *     glint_error err;
 *     if (glint_shader_emit(GLINT_MODEL_SCHLICK, GLINT_SHADER_GLSL, 0, &src, &err) == GLINT_OK) {
 *         fputs(src, stdout);
 *         free(src);
 *     }
 *
 * The returned text is malloc'ed and the caller's to free.
 */
#ifndef GLINT_SHADER_H
#define GLINT_SHADER_H

#include <stddef.h>

#include "glint/lobe.h"
#include "glint/result.h"

typedef enum glint_shader_lang { GLINT_SHADER_GLSL = 0, GLINT_SHADER_HLSL } glint_shader_lang;

/* The formula of a model as a tree; nodes live in the struct. */
enum { GLINT_FORMULA_MAX_NODES = 96 };

typedef enum glint_formula_op {
    GLINT_F_NUMBER, GLINT_F_COS, GLINT_F_EXPONENT, GLINT_F_ADD, GLINT_F_SUB, GLINT_F_MUL,
    GLINT_F_DIV, GLINT_F_POW, GLINT_F_NEG, GLINT_F_EXP
} glint_formula_op;

typedef struct glint_formula_node {
    glint_formula_op op;
    double value; /* GLINT_F_NUMBER */
    int a, b;     /* operands (node indices), -1 if none */
} glint_formula_node;

typedef struct glint_formula {
    glint_formula_node node[GLINT_FORMULA_MAX_NODES];
    int count, root;
} glint_formula;

/* Parses the table's formula syntax: numbers, c, n, + - * / ^, exp(...),
 * parentheses, and multiplication by juxtaposition ("0.5 n (1 - c)").
 * GLINT_ERR_INVALID with the position of the first thing it cannot read. */
glint_result glint_formula_parse(const char *text, glint_formula *out, glint_error *err);

/* The tree's value at c and n, in double (c is used as given). */
double glint_formula_eval(const glint_formula *f, double c, double n);

/* The model as a function `float glint_NAME(float c, float n)` (dashes as
 * underscores), or with full set a complete program: for GLSL a vertex and
 * a fragment shader (separated by a line "// ---- fragment ----"), for HLSL
 * both entry points (vs_main, ps_main) in one file, with the inputs and the
 * lighting of glint render. */
glint_result glint_shader_emit(glint_model_id model, glint_shader_lang lang, int full, char **out,
                               glint_error *err);

/* The shader function's name for a model: "glint_schlick_mod". */
void glint_shader_function_name(glint_model_id model, char *buf, size_t size);

#endif
