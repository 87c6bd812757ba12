/* Shader export: every model's emitted function carries the domain rules
 * (as selects: the form chosen by whether the formula carries a NaN c
 * through), the bare form without them, the form glint computes (the
 * stable one for the table's rows), its parameters as constants or
 * locals, whole powers as products, min, max and clamp as selects, and the
 * names the languages accept. (tests/test_shader_cli.sh compiles every
 * emitted shader with glslangValidator; tests/gl draws with them.) */
#include <ctype.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shader.h"
#include "testutil.h"

static char *emit(const glint_model *m, glint_shader_lang lang, int full)
{
    char *src = NULL;
    glint_error err;
    if (glint_shader_emit(m, lang, full, &src, &err) != GLINT_OK)
        fail_msg("%s: %s", m->name, err.message);
    return src;
}

static char *emit_bare(const glint_model *m, glint_shader_lang lang)
{
    char *src = NULL;
    glint_error err;
    if (glint_shader_emit_bare(m, lang, &src, &err) != GLINT_OK)
        fail_msg("%s: %s", m->name, err.message);
    return src;
}

/* The domain rules' lines of the two forms (the comments after them are
 * the emitter's). */
#define FORM_A_FIRST "    float glint_c = c > 1.0 ? 1.0 : c;"
#define FORM_A_LAST "    return c < 0.0 ? 0.0 : glint_r;"
#define FORM_B_FIRST "    float glint_c = clamp(c, 0.0, 1.0);"
#define FORM_B_LAST "    return isnan(c) ? c : (c < 0.0 ? 0.0 : glint_r);"
#define BARE_FIRST FORM_B_FIRST

/* The line of text that starts with prefix, or NULL. */
static const char *line_starting(const char *text, const char *prefix)
{
    size_t len = strlen(prefix);
    for (const char *p = text; p && *p; p = strchr(p, '\n'), p = p ? p + 1 : NULL)
        if (strncmp(p, prefix, len) == 0)
            return p;
    return NULL;
}

/* 1 when the code of text (comments dropped) names identifier id. */
static int names(const char *text, const char *id)
{
    size_t len = strlen(id);
    for (const char *p = text; *p; p++) {
        if (p[0] == '/' && p[1] == '/') {
            p = strchr(p, '\n');
            if (!p)
                return 0;
            continue;
        }
        int start = p == text || !(isalnum((unsigned char)p[-1]) || p[-1] == '_');
        if (start && strncmp(p, id, len) == 0 &&
            !(isalnum((unsigned char)p[len]) || p[len] == '_'))
            return 1;
    }
    return 0;
}

/* The text of the function's body, from the line after "{" to the "}" that
 * ends it (malloc'ed). */
static char *body_of(const char *src, const char *sig)
{
    const char *start = strstr(src, sig);
    assert_non_null(start);
    start = strstr(start, "{\n");
    assert_non_null(start);
    start += 2;
    const char *end = strstr(start, "\n}\n");
    assert_non_null(end);
    char *body = malloc((size_t)(end - start) + 2);
    assert_non_null(body);
    memcpy(body, start, (size_t)(end - start) + 1);
    body[end - start + 1] = '\0';
    return body;
}

/* The function of a model with a formula (no scaled one): its name, the
 * domain rules of the form glint_shader_carries_nan gives as selects and
 * no branch, the formula in glint_c (c itself only in the rules), and in
 * the code (the comments quote the formula) powers as pow() or products,
 * min and max as selects. */
static void check_function(const glint_model *m, const char *src)
{
    char name[72], sig[128];
    glint_shader_function_name(m, name, sizeof name);
    snprintf(sig, sizeof sig, "float %s(float c, float n)", name);
    if (!strstr(src, sig))
        fail_msg("%s: no '%s' in\n%s", m->name, sig, src);
    char *body = body_of(src, sig);
    int a = glint_shader_carries_nan(m);
    const char *first = a ? FORM_A_FIRST : FORM_B_FIRST, *last = a ? FORM_A_LAST : FORM_B_LAST;
    if (strncmp(body, first, strlen(first)) != 0)
        fail_msg("%s: the function does not start with '%s':\n%s", m->name, first, body);
    const char *ret = line_starting(body, "    return ");
    if (!ret || strncmp(ret, last, strlen(last)) != 0 || strchr(ret, '\n') != strrchr(body, '\n'))
        fail_msg("%s: the function does not end with '%s':\n%s", m->name, last, body);
    if (names(body, "if") || names(body, "min") || names(body, "max"))
        fail_msg("%s: a branch, min or max in\n%s", m->name, body);
    assert_int_equal(names(body, "isnan"), !a);
    /* between the rules, the formula sees glint_c alone */
    char *formula = strchr(body, '\n') + 1;
    char *rules = strstr(formula, last);
    assert_non_null(rules);
    *rules = '\0';
    if (names(formula, "c"))
        fail_msg("%s: the formula names c, not glint_c:\n%s", m->name, formula);
    assert_non_null(line_starting(formula, "    float glint_r = "));
    assert_null(strchr(formula, '^'));
    free(body);
}

static void every_row_emits_its_function_with_the_domain_rules(void **state)
{
    (void)state;
    for (size_t r = 0; r < glint_model_count(); r++)
        for (int lang = 0; lang < 3; lang++) {
            const glint_model *m = glint_model_at(r);
            char *src = emit(m, (glint_shader_lang)lang, 0);
            check_function(m, src);
            free(src);
            src = emit(m, (glint_shader_lang)lang, 1);
            check_function(m, src);
            free(src);
        }
}

/* Whether a formula carries a NaN c through (its emitted value NaN
 * whenever c is NaN, for every n and parameter value). */
static int carries(const char *spec)
{
    glint_model *m = test_model_parse(spec);
    int r = glint_shader_carries_nan(m);
    glint_model_free(m);
    return r;
}

static void the_formulas_that_carry_a_nan_through(void **state)
{
    (void)state;
    static const struct {
        const char *spec;
        int carries;
    } cases[] = {
        {"c", 1},
        {"2 c", 1},
        {"c^0", 0},                /* 1.0 */
        {"c^k ; k = 0", 0},        /* the same */
        {"c^n", 1},
        {"c^2 - c", 1},
        {"exp(-n (1 - c))", 1},
        {"acos(c) + sqrt(c) + log2(c)", 1},
        {"c < 0.5 ? c : 0", 0},    /* false for a NaN: 0 */
        {"c > 0.5 ? 0 : c", 1},    /* false for a NaN: c */
        {"0.5 < c ? 0 : c", 1},
        {"n > 2 ? c : c^2", 1},    /* a condition without c: both sides */
        {"n > 2 ? c : 0", 0},
        {"c - 0.5 ? 0 : c", 0},    /* NaN != 0 is true: 0 */
        {"c - 0.5 ? c : 0", 1},
        {"(c < 0.5) * c", 1},      /* 0 * NaN */
        {"(c < 0.5) + (c > 0.2)", 0},
        {"max(0, c)", 1},          /* max(a, b) is b where either is NaN */
        {"max(c, 0)", 0},
        {"min(1, c)", 1},
        {"min(c, 1)", 0},
        {"max(0, 1 - n (1 - c))^4", 1},
        {"clamp(c, 0, 1)", 0},     /* clamp gives hi */
        {"clamp(0.5, 0, c)", 1},
        /* in n alone (a model must name c: here in a comparison, 0 or 1) */
        {"exp(-n) + (c > 2)", 0},
        {"k n (c <= 1) ; k = 2", 0},
        {"k + (c > 2) ; k = n / 2", 0},
        {"c^a ; a = n / 2", 1},    /* a parameter defined in n */
        {"0 c", 0},                /* the compilers fold x * 0 to 0 */
        {"(1 - 1) / c + c 0", 0},
        {"c + 0 c", 1},
        {"pow(1, c)", 0},          /* pow(1, y) folds to 1 */
        {"pow(2, c)", 1},
        {"(c - 1)^m ; m = 3", 1},  /* the power of its magnitude, its sign */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        if (carries(cases[i].spec) != cases[i].carries)
            fail_msg("'%s': carries a NaN: %d, want %d", cases[i].spec, !cases[i].carries,
                     cases[i].carries);
    /* a scaled model: its base's */
    assert_int_equal(carries("scaled:lyon"), 1);
    assert_int_equal(carries("scaled:kuijk-blake"), 0);
    assert_int_equal(glint_shader_carries_nan(NULL), 0);
}

/* The table's rows: phong, schlick, lyon and pow-trunc (max(0, x) gives x,
 * a NaN included) carry a NaN through and test none; kuijk-blake, whose
 * last branch is the constant 0, tests it. */
static void rows_get_the_form_their_formula_allows(void **state)
{
    (void)state;
    static const struct {
        const char *name;
        int carries;
    } rows[] = {{"phong", 1}, {"schlick", 1}, {"lyon", 1}, {"pow-trunc", 1}, {"kuijk-blake", 0}};
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const glint_model *m = glint_model_find(rows[i].name);
        assert_non_null(m);
        assert_int_equal(glint_shader_carries_nan(m), rows[i].carries);
        char *src = emit(m, GLINT_SHADER_GLSL, 0);
        const char *first = rows[i].carries ? FORM_A_FIRST : FORM_B_FIRST;
        const char *last = rows[i].carries ? FORM_A_LAST : FORM_B_LAST;
        if (!strstr(src, first) || !strstr(src, last))
            fail_msg("%s: not the form '%s' ... '%s':\n%s", rows[i].name, first, last, src);
        free(src);
    }
    char *src = emit(glint_model_find("schlick"), GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "float glint_schlick(float c, float n)\n{\n" FORM_A_FIRST));
    assert_non_null(strstr(src, FORM_A_FIRST " // c > 1 counts as 1; a NaN stays NaN\n"
                                "    float glint_r = "
                                "(glint_c / (glint_c + (n * (1.0 - glint_c))));\n" FORM_A_LAST));
    assert_non_null(strstr(src, "// Domain as in glint: NaN gives NaN, c < 0 gives 0"));
    free(src);
    src = emit(glint_model_find("kuijk-blake"), GLINT_SHADER_HLSL, 0);
    assert_non_null(strstr(src, "float glint_kuijk_blake(float c, float n)\n{\n" FORM_B_FIRST));
    assert_non_null(strstr(src, ": 0.0));\n" FORM_B_LAST));
    free(src);
}

/* The bare form: the clamp, then the guarded function's parameters,
 * temporaries and formula, returned; nothing else. */
static void bare_functions_are_the_formula_alone(void **state)
{
    (void)state;
    char *bare = emit_bare(glint_model_find("schlick"), GLINT_SHADER_GLSL);
    assert_non_null(strstr(bare, "float glint_schlick(float c, float n)\n{\n"
                                 BARE_FIRST " // c into [0, 1], nothing else\n"
                                 "    return (glint_c / (glint_c + (n * (1.0 - glint_c))));\n}\n"));
    assert_non_null(strstr(bare, "// Bare: c clamped into [0, 1] and the formula"));
    assert_null(strstr(bare, "isnan"));
    assert_null(strstr(bare, "glint_r"));
    free(bare);
    const char *formulas[] = {"mine = c < 0.5 ? sqrt(c) : (c > 0.9) * exp2(-n (1 - c))",
                              "c^(float + in + k2) ; float = 1, in = 2, k2 = n",
                              "mm = clamp(c - 0.1, min(0.5, n c), max(c, 0.9)) + (c - 1)^m ; m = 3",
                              "c / (n - n c + c)"};
    size_t rows = glint_model_count(), count = rows + sizeof formulas / sizeof formulas[0];
    for (size_t r = 0; r < count; r++) {
        glint_model *parsed = r < rows ? NULL : test_model_parse(formulas[r - rows]);
        const glint_model *m = parsed ? parsed : glint_model_at(r);
        char name[72], sig[128];
        glint_shader_function_name(m, name, sizeof name);
        snprintf(sig, sizeof sig, "float %s(float c, float n)", name);
        for (int lang = 0; lang < 3; lang++) {
            char *guarded = emit(m, (glint_shader_lang)lang, 0);
            bare = emit_bare(m, (glint_shader_lang)lang);
            char *g = body_of(guarded, sig), *b = body_of(bare, sig);
            if (strncmp(b, BARE_FIRST, strlen(BARE_FIRST)) != 0)
                fail_msg("%s: the bare function does not start with the clamp:\n%s", m->name, b);
            /* the guarded body less its first and last lines, with
             * "float glint_r = " for "return ": the bare body less its first */
            char *g_inner = strchr(g, '\n') + 1, *b_inner = strchr(b, '\n') + 1;
            char *g_last = (char *)line_starting(g_inner, "    return ");
            assert_non_null(g_last);
            *g_last = '\0';
            char *decl = (char *)line_starting(g_inner, "    float glint_r = ");
            assert_non_null(decl);
            size_t head = (size_t)(decl - g_inner);
            assert_true(strncmp(b_inner, g_inner, head) == 0);
            assert_true(strncmp(b_inner + head, "    return ", 11) == 0);
            assert_string_equal(b_inner + head + 11, decl + strlen("    float glint_r = "));
            assert_null(strstr(b, "isnan"));
            free(g);
            free(b);
            free(guarded);
            free(bare);
        }
        char *glsl = emit_bare(m, GLINT_SHADER_GLSL), *es = emit_bare(m, GLINT_SHADER_GLSL_ES);
        assert_string_equal(es, glsl);
        free(glsl);
        free(es);
        glint_model_free(parsed);
    }
    /* a scaled model: its base's bare function, and the wrapper */
    glint_model *m = test_model_parse("scaled:lyon");
    assert_int_equal(glint_model_set_param(m, "s", 2.5, NULL), GLINT_OK);
    bare = emit_bare(m, GLINT_SHADER_HLSL);
    assert_non_null(strstr(bare, "float glint_lyon(float c, float n)\n{\n" BARE_FIRST));
    assert_non_null(strstr(bare, "    return glint_t3;\n}\n"));
    assert_non_null(strstr(bare, "float glint_scaled_lyon(float c, float n)\n{\n"
                                 "    return glint_lyon(c, 2.5 * n);"));
    assert_null(strstr(bare, "glint_r"));
    free(bare);
    glint_model_free(m);
    char *src = (char *)1;
    glint_error err;
    assert_int_equal(glint_shader_emit_bare(NULL, GLINT_SHADER_GLSL, &src, NULL),
                     GLINT_ERR_INVALID);
    assert_null(src);
    assert_int_equal(glint_shader_emit_bare(glint_model_find("sg"), (glint_shader_lang)4, &src,
                                            &err),
                     GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "unknown shader language 4"));
}

/* min, max and clamp are glint's, as selects, each operand that is no
 * leaf in a temporary (inner ones first), so that nesting does not
 * repeat text. */
static void min_max_and_clamp_are_selects(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("mm = clamp(c - 0.1, min(0.5, n c), max(c, 0.9))");
    char *src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "    float glint_t0 = (n * glint_c);\n"
                                "    float glint_t1 = (glint_c - 0.1);\n"
                                "    float glint_t2 = (0.5 < glint_t0 ? 0.5 : glint_t0);\n"
                                "    float glint_t3 = (glint_c > 0.9 ? glint_c : 0.9);\n"
                                "    float glint_t4 = "
                                "(glint_t1 > glint_t2 ? glint_t1 : glint_t2);\n"
                                "    float glint_r = "
                                "(glint_t4 < glint_t3 ? glint_t4 : glint_t3);\n"));
    free(src);
    glint_model_free(m);
    /* 40 nested max: text that grows with the nesting, not doubles */
    char spec[512] = "";
    for (int i = 0; i < 40; i++)
        strcat(spec, "max(");
    strcat(spec, "c - 0.5");
    for (int i = 0; i < 40; i++)
        strcat(spec, ", 0.01)");
    m = test_model_parse(spec);
    src = emit(m, GLINT_SHADER_HLSL, 0);
    assert_true(strlen(src) < 8000);
    assert_non_null(strstr(src, "    float glint_t39 = (glint_t38 > 0.01 ? glint_t38 : 0.01);\n"
                                "    float glint_r = (glint_t39 > 0.01 ? glint_t39 : 0.01);\n"));
    free(src);
    glint_model_free(m);
}

/* The table's rows emit what glint computes, not the printed form that
 * cancels as n grows. */
static void rows_emit_their_stable_form(void **state)
{
    (void)state;
    char *src = emit(glint_model_find("schlick-mod"), GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "float glint_r = (glint_c / (glint_c + ((n * (1.0 - glint_c)) * "
                                "(1.5 + (0.5 * glint_c)))));"));
    assert_non_null(strstr(src, "// computed as c / (c + n (1 - c) (1.5 + 0.5 c))"));
    free(src);
    src = emit(glint_model_find("schlick"), GLINT_SHADER_HLSL, 0);
    assert_non_null(strstr(src, "float glint_r = (glint_c / (glint_c + (n * (1.0 - glint_c))));"));
    free(src);
    /* a constant parameter, and definitions as locals in order */
    src = emit(glint_model_find("schlick-mod-k"), GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "const float k = 0.5;"));
    free(src);
    src = emit(glint_model_find("pow-trunc"), GLINT_SHADER_GLSL, 0);
    const char *m = strstr(src, "const float m = 4.0;"), *a = strstr(src, "float a = (n / m);");
    assert_true(m && a && m < a);
    free(src);
}

/* Whole powers are products of temporaries holding the base, by binary
 * powering: x^4 is (x^2)^2, x^3 is x * x^2. */
static void whole_powers_are_products(void **state)
{
    (void)state;
    char *src = emit(glint_model_find("lyon"), GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "    float glint_t0 = (1.0 - ((n / 4.0) * (1.0 - glint_c)));\n"
                                "    float glint_t1 = (0.0 > glint_t0 ? 0.0 : glint_t0);\n"
                                "    float glint_t2 = glint_t1 * glint_t1;\n"
                                "    float glint_t3 = glint_t2 * glint_t2;\n"
                                "    float glint_r = glint_t3;\n"));
    free(src);
    glint_model *m = test_model_parse("cube = (c - 0.5)^3 + 0.125");
    src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "float glint_r = ((glint_t0 * glint_t1) + 0.125);"));
    free(src);
    glint_model_free(m);
}

/* The notes of a model's export (NULL: none). */
static char *notes_of(const char *spec)
{
    glint_model *m = test_model_parse(spec);
    char *src = NULL, *notes = (char *)1;
    glint_error err;
    if (glint_shader_emit_noted(m, GLINT_SHADER_GLSL, 0, &src, &notes, &err) != GLINT_OK)
        fail_msg("%s: %s", spec, err.message);
    free(src);
    glint_model_free(m);
    return notes;
}

/* A power of a base that can be negative, whose exponent is whole and
 * known here, is the power of its magnitude with the base's sign for odd
 * exponents (pow() of a negative base is undefined in the languages); a
 * negative exponent is 1 over the positive power (C's pow(0, -k) is inf). */
static void whole_powers_of_negative_bases_are_sign_safe(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("odd = (c - 1)^m ; m = 3");
    char *src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "    float glint_t0 = (glint_c - 1.0);\n"
                                "    float glint_t1 = pow(abs(glint_t0), 3.0);\n"
                                "    float glint_r = (glint_t0 < 0.0 ? -glint_t1 : glint_t1);"));
    assert_null(strstr(src, "pow((glint_c - 1.0)"));
    free(src);
    glint_model_free(m);
    m = test_model_parse("even = (c - 0.5)^(-2)");
    src = emit(m, GLINT_SHADER_HLSL, 0);
    assert_non_null(strstr(src, "    float glint_t1 = 1.0 / pow(abs(glint_t0), 2.0);\n"
                                "    float glint_r = glint_t1;"));
    free(src);
    glint_model_free(m);
    /* x^0 is 1 and x^1 is x, as C's pow gives them for any x (and a base
     * that cannot be negative to the power 0 too: GLSL's pow(0, 0) is
     * undefined) */
    m = test_model_parse("c + (c - 0.5)^0 + (c - 0.5)^(3 - 2) + c^0 + c^k ; k = 0");
    src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(
        strstr(src, "float glint_r = ((((glint_c + 1.0) + (glint_c - 0.5)) + 1.0) + 1.0);"));
    free(src);
    glint_model_free(m);
    /* a base that cannot be negative keeps pow() */
    m = test_model_parse("c^m + (1 - c)^m + max(0, c - 0.5)^m + abs(c - 0.5)^n ; m = 3");
    src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "    float glint_t0 = (glint_c - 0.5);\n"
                                "    float glint_r = "
                                "(((pow(glint_c, m) + pow((1.0 - glint_c), m)) + "
                                "pow((0.0 > glint_t0 ? 0.0 : glint_t0), m)) + "
                                "pow(abs((glint_c - 0.5)), n));"));
    free(src);
    glint_model_free(m);
}

/* What the shader may not compute as glint does is said, naming the model
 * and the part of the shader: pow() of a base that can be negative where
 * the exponent is not known to be whole, and constants float cannot hold. */
static void exports_note_negative_bases_and_constants_float_cannot_hold(void **state)
{
    (void)state;
    char *notes = notes_of("neg = (c - 1)^n + (c - 0.5)^2.5");
    assert_non_null(notes);
    assert_non_null(strstr(notes, "neg: pow((glint_c - 1.0), n): its base can be negative"));
    assert_non_null(strstr(notes, "neg: pow((glint_c - 0.5), 2.5): its base can be negative"));
    free(notes);
    notes = notes_of("big = c * 1e300 * 1e-300 + 1e20 * 1e20 * c + c^k ; k = 1e-40");
    assert_non_null(notes);
    assert_non_null(strstr(notes, "big: the constant 1e+300 is beyond float's range"));
    assert_non_null(strstr(notes, "big: the constant 1e-300 is below float's normal range: 0"));
    assert_non_null(strstr(notes, "big: the constant (1e+20 * 1e+20) = 1e+40 is beyond"));
    assert_non_null(strstr(notes, "big: the parameter k = 1e-40 is below float's normal range"));
    /* one note a constant: not one for each node above it */
    size_t lines = 0;
    for (const char *p = notes; *p; p++)
        lines += *p == '\n';
    assert_int_equal(lines, 4);
    free(notes);
    /* nothing to say: bases that cannot be negative, whole powers made
     * safe, constants float holds, and every row of the table */
    assert_null(notes_of("c^n + (1 - c)^n + max(0, c - 0.5)^n + (c - 1)^k + 3e38 c ; k = 5"));
    for (size_t r = 0; r < glint_model_count(); r++) {
        char *src, *said = (char *)1;
        assert_int_equal(glint_shader_emit_noted(glint_model_at(r), GLINT_SHADER_GLSL, 1, &src,
                                                 &said, NULL),
                         GLINT_OK);
        if (said)
            fail_msg("%s: %s", glint_model_at(r)->name, said);
        free(src);
    }
}

static void formulas_emit_comparisons_selects_and_functions(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("mine = c < 0.5 ? sqrt(c) : (c > 0.9) * exp2(-n (1 - c))");
    char *src = emit(m, GLINT_SHADER_GLSL, 0);
    check_function(m, src);
    assert_non_null(strstr(src, "float glint_mine(float c, float n)"));
    assert_non_null(strstr(src, "((glint_c < 0.5) ? sqrt(glint_c) : (((glint_c > 0.9) ? 1.0 : 0.0) "
                                "* exp2(((-n) * (1.0 - glint_c)))))"));
    free(src);
    glint_model_free(m);
}

/* Parameters keep their names unless a language reserves them. */
static void parameter_names_are_safe_in_both_languages(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("c^(float + in + k2) ; float = 1, in = 2, k2 = n");
    char *src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "const float p0 = 1.0;"));
    assert_non_null(strstr(src, "const float p1 = 2.0;"));
    assert_non_null(strstr(src, "float k2 = n;"));
    assert_non_null(strstr(src, "pow(glint_c, ((p0 + p1) + k2))"));
    free(src);
    glint_model_free(m);
    /* the emitter's own names (glint_c, glint_r, glint_t0) are no
     * parameter's: a name that starts with glint is renamed */
    m = test_model_parse("c^glint_c + glint_r + glint_t0 ; glint_c = 2, glint_r = n, glint_t0 = 1");
    src = emit(m, GLINT_SHADER_GLSL, 0);
    assert_non_null(strstr(src, "    const float p0 = 2.0;\n    float p1 = n;\n"
                                "    const float p2 = 1.0;\n"
                                "    float glint_r = ((pow(glint_c, p0) + p1) + p2);\n"));
    free(src);
    glint_model_free(m);
}

/* The type names come in families (vectors and matrices of each element
 * type, samplers, images): every member is renamed, and a name that only
 * starts like one is kept. */
static void parameter_names_that_are_type_names(void **state)
{
    (void)state;
    const char *renamed[] = {"ivec2", "vec4", "bvec3", "uvec2", "dmat2x3", "mat4", "mat3x2",
                             "int3", "uint1", "half4x4", "float2x3", "bool2", "min16float4",
                             "sampler2D", "isampler3D", "uimage2D", "atomic_uint", "packed",
                             "webgl_k"};
    const char *kept[] = {"vec", "vec5", "mat1", "int5", "ivec", "mat2x5", "vector2", "k2"};
    for (size_t i = 0; i < sizeof renamed / sizeof renamed[0] + sizeof kept / sizeof kept[0];
         i++) {
        int rename = i < sizeof renamed / sizeof renamed[0];
        const char *name = rename ? renamed[i] : kept[i - sizeof renamed / sizeof renamed[0]];
        char text[96], want[64];
        snprintf(text, sizeof text, "c^%s ; %s = 2", name, name);
        glint_model *m = test_model_parse(text);
        for (int lang = 0; lang < 3; lang++) {
            char *src = emit(m, (glint_shader_lang)lang, 0);
            snprintf(want, sizeof want, "const float %s = 2.0;", rename ? "p0" : name);
            if (!strstr(src, want))
                fail_msg("%s: no '%s' in\n%s", name, want, src);
            free(src);
        }
        glint_model_free(m);
    }
}

static void function_names(void **state)
{
    (void)state;
    char name[72];
    glint_shader_function_name(glint_model_find("schlick-mod"), name, sizeof name);
    assert_string_equal(name, "glint_schlick_mod");
    glint_model *m = test_model_parse("c / (n - n c + c)"); /* unnamed */
    glint_shader_function_name(m, name, sizeof name);
    assert_string_equal(name, "glint_lobe");
    glint_model_free(m);
    m = test_model_parse("a--b..x_ = c");
    glint_shader_function_name(m, name, sizeof name);
    assert_string_equal(name, "glint_a_b_x");
    glint_model_free(m);
}

/* scaled:MODEL calls MODEL's function at s n. */
static void scaled_models_call_their_base(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("scaled:schlick");
    assert_int_equal(glint_model_set_param(m, "s", 2.5, NULL), GLINT_OK);
    char *src = emit(m, GLINT_SHADER_HLSL, 0);
    assert_non_null(strstr(src, "float glint_schlick(float c, float n)"));
    assert_non_null(strstr(src, "float glint_scaled_schlick(float c, float n)\n{\n"
                                "    return glint_schlick(c, 2.5 * n);"));
    free(src);
    glint_model_free(m);
}

static void full_programs_call_the_function(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("mine = c / (n - n c + c)");
    char *glsl = emit(m, GLINT_SHADER_GLSL, 1), *hlsl = emit(m, GLINT_SHADER_HLSL, 1);
    assert_non_null(strstr(glsl, "// ---- fragment ----"));
    assert_non_null(strstr(glsl, "float s = glint_mine(c, exponent);"));
    assert_non_null(strstr(hlsl, "float4 ps_main("));
    assert_non_null(strstr(hlsl, "float s = glint_mine(c, exponent);"));
    free(glsl);
    free(hlsl);
    glint_model_free(m);
    char *src = (char *)1;
    assert_int_equal(glint_shader_emit(NULL, GLINT_SHADER_GLSL, 0, &src, NULL), GLINT_ERR_INVALID);
    assert_null(src);
}

/* GLSL ES gets GLSL's function, character for character, for every row and
 * for formulas of every kind. */
static void es_functions_are_the_glsl_functions(void **state)
{
    (void)state;
    const char *formulas[] = {"mine = c < 0.5 ? sqrt(c) : (c > 0.9) * exp2(-n (1 - c))",
                              "c^(float + in + k2) ; float = 1, in = 2, k2 = n",
                              "scaled:schlick-mod", "c / (n - n c + c)"};
    size_t rows = glint_model_count(), count = rows + sizeof formulas / sizeof formulas[0];
    for (size_t r = 0; r < count; r++) {
        glint_model *parsed = r < rows ? NULL : test_model_parse(formulas[r - rows]);
        const glint_model *m = parsed ? parsed : glint_model_at(r);
        char *glsl = emit(m, GLINT_SHADER_GLSL, 0), *es = emit(m, GLINT_SHADER_GLSL_ES, 0);
        assert_string_equal(es, glsl);
        free(glsl);
        free(es);
        glint_model_free(parsed);
    }
}

/* Removes from text every line equal to one of lines[] (an array ending in
 * NULL), in place. */
static void drop_lines(char *text, const char *const *lines)
{
    char *w = text;
    for (const char *r = text; *r;) {
        const char *end = strchr(r, '\n');
        size_t len = end ? (size_t)(end - r) : strlen(r);
        int drop = 0;
        for (const char *const *l = lines; *l; l++)
            drop |= strlen(*l) == len && strncmp(*l, r, len) == 0;
        if (!drop) {
            memmove(w, r, len + (end != NULL));
            w += len + (end != NULL);
        }
        r += len + (end != NULL);
    }
    *w = '\0';
}

/* The ES program: "#version 300 es" the first line of each stage (WebGL 2
 * reads any other first line as ES 1.00), both precisions declared in each,
 * the fragment output at location 0; apart from those lines and GLSL's
 * version lines, the text of the GLSL 4.50 program: the same inputs,
 * uniforms, lighting and linear output. */
static char *test_strndup(const char *s, size_t n)
{
    char *copy = malloc(n + 1);
    assert_non_null(copy);
    memcpy(copy, s, n);
    copy[n] = '\0';
    return copy;
}

static void es_programs_are_glsl_programs_with_es_headers(void **state)
{
    (void)state;
    const char *marker = "// ---- fragment ----\n";
    glint_model *mine = test_model_parse("mine = c^k / (n - n c + c) ; k = 0.5");
    const glint_model *models[] = {mine, glint_model_find("schlick-mod"), glint_model_find("sg")};
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++) {
        char *glsl = emit(models[i], GLINT_SHADER_GLSL, 1);
        char *es = emit(models[i], GLINT_SHADER_GLSL_ES, 1);
        /* the stages, apart */
        size_t vertex_len = strlen(es), marker_len = strlen(marker);
        for (size_t k = 0; es[k]; k++)
            if (strncmp(es + k, marker, marker_len) == 0) {
                vertex_len = k;
                break;
            }
        assert_true(es[vertex_len] != '\0');
        const char *rest = es + vertex_len + marker_len;
        char *vertex = test_strndup(es, vertex_len), *fragment = test_strndup(rest, strlen(rest));
        assert_null(strstr(fragment, marker));
        const char *stages[] = {vertex, fragment};
        for (size_t k = 0; k < 2; k++) {
            assert_true(strncmp(stages[k], "#version 300 es\n", 16) == 0);
            assert_non_null(strstr(stages[k], "\nprecision highp float;\n"));
            assert_non_null(strstr(stages[k], "\nprecision highp int;\n"));
        }
        assert_non_null(strstr(es, "layout(location = 0) in vec3 position;"));
        assert_non_null(strstr(es, "layout(location = 1) in vec3 normal;"));
        assert_non_null(strstr(fragment, "\nlayout(location = 0) out vec4 frag_color;\n"));
        free(vertex);
        free(fragment);
        const char *es_only[] = {"#version 300 es", "precision highp float;",
                                 "precision highp int;",
                                 "layout(location = 0) out vec4 frag_color;", NULL};
        const char *glsl_only[] = {"#version 450 core", "out vec4 frag_color;", NULL};
        drop_lines(es, es_only);
        drop_lines(glsl, glsl_only);
        assert_string_equal(es, glsl);
        free(glsl);
        free(es);
    }
    glint_model_free(mine);
}

static void unknown_languages_are_refused(void **state)
{
    (void)state;
    char *src = (char *)1;
    glint_error err;
    glint_shader_lang bad = (glint_shader_lang)(GLINT_SHADER_WGSL + 1);
    assert_int_equal(glint_shader_emit(glint_model_find("sg"), bad, 0, &src, &err),
                     GLINT_ERR_INVALID);
    assert_null(src);
    assert_non_null(strstr(err.message, "unknown shader language 4"));
}

/* WGSL's function: its signature, the domain rules as select(f, t, cond)
 * and c != c (WGSL has no isnan, and no ?:), f32 everywhere and nothing of
 * GLSL's or HLSL's (float, vec3, float3, isnan), for every row and for
 * formulas of every kind; bare too. */
#define WGSL_A_FIRST "    let glint_c: f32 = select(c, 1.0, c > 1.0);"
#define WGSL_A_LAST "    return select(glint_r, 0.0, bitcast<u32>(c) > 0x80000000u);"
#define WGSL_B_FIRST "    let glint_c: f32 = clamp(c, 0.0, 1.0);"
#define WGSL_B_LAST "    return select(select(glint_r, 0.0, bitcast<u32>(c) > 0x80000000u), c, c != c);"

static void wgsl_has_no_glsl(const char *name, const char *src)
{
    const char *glsl[] = {"float", "float3", "float4", "isnan", "cbuffer", "gl_Position", "mat4",
                          "int",   "in",     "out"};
    for (size_t k = 0; k < sizeof glsl / sizeof glsl[0]; k++)
        if (names(src, glsl[k]))
            fail_msg("%s: WGSL names %s:\n%s", name, glsl[k], src);
    /* WGSL's vectors are vec3<f32>, GLSL's vec3; in the code, not the comments */
    char *code = malloc(strlen(src) + 1), *w = code;
    assert_non_null(code);
    for (const char *p = src; *p; p++) {
        if (p[0] == '/' && p[1] == '/')
            while (p[1] && p[1] != '\n')
                p++;
        else
            *w++ = *p;
    }
    *w = '\0';
    const char *glsl_texts[] = {"vec3 ", "vec3(", "vec4 ", "vec4(", "uniform "};
    for (size_t k = 0; k < sizeof glsl_texts / sizeof glsl_texts[0]; k++)
        if (strstr(code, glsl_texts[k]))
            fail_msg("%s: WGSL has '%s':\n%s", name, glsl_texts[k], src);
    free(code);
    for (const char *p = src; *p; p++) {
        if (p[0] == '/' && p[1] == '/') {
            p = strchr(p, '\n');
            if (!p)
                break;
            continue;
        }
        if (*p == '?')
            fail_msg("%s: a ?: in WGSL:\n%s", name, src);
    }
}

static void wgsl_functions_are_the_tree_with_selects(void **state)
{
    (void)state;
    const char *formulas[] = {"mine = c < 0.5 ? sqrt(c) : (c > 0.9) * exp2(-n (1 - c))",
                              "c^(float + in + k2) ; float = 1, in = 2, k2 = n",
                              "mm = clamp(c - 0.1, min(0.5, n c), max(c, 0.9)) + (c - 1)^m ; m = 3",
                              "scaled:schlick-mod", "c / (n - n c + c)"};
    size_t rows = glint_model_count(), count = rows + sizeof formulas / sizeof formulas[0];
    for (size_t r = 0; r < count; r++) {
        glint_model *parsed = r < rows ? NULL : test_model_parse(formulas[r - rows]);
        const glint_model *m = parsed ? parsed : glint_model_at(r);
        char name[72], sig[128];
        glint_shader_function_name(m, name, sizeof name);
        snprintf(sig, sizeof sig, "fn %s(c: f32, n: f32) -> f32", name);
        char *src = emit(m, GLINT_SHADER_WGSL, 0), *bare = emit_bare(m, GLINT_SHADER_WGSL);
        if (!strstr(src, sig) || !strstr(bare, sig))
            fail_msg("%s: no '%s' in\n%s", m->name, sig, src);
        wgsl_has_no_glsl(m->name, src);
        wgsl_has_no_glsl(m->name, bare);
        if (!glint_model_scaled_base(m)) {
            char *body = body_of(src, sig);
            int a = glint_shader_carries_nan(m);
            const char *first = a ? WGSL_A_FIRST : WGSL_B_FIRST;
            const char *last = a ? WGSL_A_LAST : WGSL_B_LAST;
            if (strncmp(body, first, strlen(first)) != 0 || !line_starting(body, last))
                fail_msg("%s: not the rules '%s' ... '%s':\n%s", m->name, first, last, body);
            assert_non_null(line_starting(body, "    let glint_r: f32 = "));
            free(body);
        }
        /* the same tree: GLSL's text with its words replaced has as many
         * operators */
        char *glsl = emit(m, GLINT_SHADER_GLSL, 0);
        size_t ops[2] = {0, 0};
        const char *texts[2] = {glsl, src};
        for (int k = 0; k < 2; k++)
            for (const char *p = texts[k]; p && *p; p++) {
                if (p[0] == '/' && p[1] == '/') { /* the comments differ */
                    p = strchr(p, '\n');
                    continue;
                }
                ops[k] += (*p == '+' || *p == '*' || *p == '/') && p[1] == ' ';
            }
        if (ops[0] != ops[1])
            fail_msg("%s: %zu operators in GLSL, %zu in WGSL:\n%s\n%s", m->name, ops[0], ops[1],
                     glsl, src);
        free(glsl);
        free(src);
        free(bare);
        glint_model_free(parsed);
    }
}

/* select(f, t, cond): WGSL's argument order, the value when false first. */
static void wgsl_selects_put_the_false_value_first(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("mine = (c < 0.5 ? sqrt(c) : c) + min(c, 0.3) + (c > 0.9) "
                                      "+ clamp(2 c, 0.25, 0.75) + (c - 0.5)^k ; k = 3");
    char *src = emit(m, GLINT_SHADER_WGSL, 0);
    const char *want[] = {
        "select(glint_c, sqrt(glint_c), (glint_c < 0.5f))",
        "select(0.3f, glint_c, glint_c < 0.3f)",
        "select(0.0, 1.0, (glint_c > 0.9f))",
        "    let glint_t1: f32 = select(0.25f, glint_t0, glint_t0 > 0.25f);\n",
        "select(0.75f, glint_t1, glint_t1 < 0.75f)",
        "    let glint_t3: f32 = pow(abs(glint_t2), 3.0f);\n",
        "select(glint_t3, -glint_t3, glint_t2 < 0.0)",
    };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++)
        if (!strstr(src, want[k]))
            fail_msg("no '%s' in\n%s", want[k], src);
    free(src);
    glint_model_free(m);
}

/* WGSL's keywords, reserved words and predeclared types are renamed, in
 * every language (a parameter has one name everywhere). */
static void wgsl_keywords_are_renamed(void **state)
{
    (void)state;
    const char *renamed[] = {"fn", "let", "var", "loop", "override", "const_assert", "alias",
                             "enable", "requires", "f32", "i32", "vec3f", "mat4x4f", "select",
                             "texture_2d", "array", "ptr", "self", "type", "mut"};
    const char *kept[] = {"k2", "vec5f", "mat4f", "fnx", "lets", "f64"};
    size_t nr = sizeof renamed / sizeof renamed[0], nk = sizeof kept / sizeof kept[0];
    for (size_t i = 0; i < nr + nk; i++) {
        const char *name = i < nr ? renamed[i] : kept[i - nr];
        char text[96], want[64];
        snprintf(text, sizeof text, "c^%s ; %s = 2", name, name);
        glint_model *m = test_model_parse(text);
        char *src = emit(m, GLINT_SHADER_WGSL, 0);
        snprintf(want, sizeof want, "const %s: f32 = 2.0f;", i < nr ? "p0" : name);
        if (!strstr(src, want))
            fail_msg("%s: no '%s' in\n%s", name, want, src);
        free(src);
        src = emit(m, GLINT_SHADER_GLSL, 0);
        snprintf(want, sizeof want, "const float %s = 2.0;", i < nr ? "p0" : name);
        if (!strstr(src, want))
            fail_msg("%s: no '%s' in\n%s", name, want, src);
        free(src);
        glint_model_free(m);
    }
    glint_model *m = test_model_parse("c^(fn + let + var) ; fn = 2, let = 3, var = n");
    char *src = emit(m, GLINT_SHADER_WGSL, 0);
    assert_non_null(strstr(src, "    const p0: f32 = 2.0f;\n    const p1: f32 = 3.0f;\n"
                                "    let p2: f32 = n;\n"
                                "    let glint_r: f32 = pow(glint_c, ((p0 + p1) + p2));\n"));
    free(src);
    glint_model_free(m);
}

/* The comment names the languages' loose functions where the model calls
 * them: pow() (not the products of a whole power), acos; with WGSL's rules
 * in WGSL, Vulkan's in GLSL and HLSL. */
static void comments_name_pow_and_acos(void **state)
{
    (void)state;
    static const struct {
        const char *spec;
        int pow_call, acos_call;
    } cases[] = {{"phong", 1, 0},           {"schlick", 0, 0},   {"lyon", 0, 0},
                 {"kuijk-blake", 0, 1},     {"sg", 0, 0},        {"(c - 0.5)^k ; k = 3", 1, 0},
                 {"c^4", 0, 0},             {"c^(n / 2)", 1, 0}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glint_model *m = test_model_parse(cases[i].spec);
        for (int lang = 0; lang < 3; lang++) {
            glint_shader_lang l = lang == 0   ? GLINT_SHADER_WGSL
                                  : lang == 1 ? GLINT_SHADER_GLSL
                                              : GLINT_SHADER_HLSL;
            char *src = emit(m, l, 0);
            const char *rules = l == GLINT_SHADER_WGSL ? "WGSL's rules" : "Vulkan's and GLSL ES's rules";
            int said_pow = strstr(src, "// pow(x, y) need only be as accurate as exp2") != NULL;
            int said_acos = strstr(src, "// acos may be 4096 ULP off") != NULL;
            if (said_pow != cases[i].pow_call || said_acos != cases[i].acos_call ||
                ((said_pow || said_acos) && !strstr(src, rules)))
                fail_msg("%s: want pow %d, acos %d, '%s':\n%s", cases[i].spec,
                         cases[i].pow_call, cases[i].acos_call, rules, src);
            if (l != GLINT_SHADER_WGSL)
                assert_null(strstr(src, "WGSL"));
            free(src);
        }
        glint_model_free(m);
    }
}

/* --full in WGSL: one module, vs_main and fs_main, the uniform buffer,
 * the lobe called at scene.exponent; nothing of GLSL's. */
static void wgsl_programs_have_both_entry_points(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("scaled:schlick");
    char *src = emit(m, GLINT_SHADER_WGSL, 1);
    const char *want[] = {"@vertex\nfn vs_main(", "@fragment\nfn fs_main(",
                          "@group(0) @binding(0) var<uniform> scene: glint_scene;",
                          "fn glint_schlick(c: f32, n: f32) -> f32",
                          "fn glint_scaled_schlick(c: f32, n: f32) -> f32",
                          "let s = glint_scaled_schlick(c, scene.exponent);",
                          "@builtin(front_facing) front: bool"};
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++)
        if (!strstr(src, want[k]))
            fail_msg("no '%s' in\n%s", want[k], src);
    assert_null(strstr(src, "---- fragment"));
    wgsl_has_no_glsl("scaled:schlick --full", src);
    free(src);
    glint_model_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_row_emits_its_function_with_the_domain_rules),
        cmocka_unit_test(the_formulas_that_carry_a_nan_through),
        cmocka_unit_test(rows_get_the_form_their_formula_allows),
        cmocka_unit_test(bare_functions_are_the_formula_alone),
        cmocka_unit_test(min_max_and_clamp_are_selects),
        cmocka_unit_test(rows_emit_their_stable_form),
        cmocka_unit_test(whole_powers_are_products),
        cmocka_unit_test(whole_powers_of_negative_bases_are_sign_safe),
        cmocka_unit_test(exports_note_negative_bases_and_constants_float_cannot_hold),
        cmocka_unit_test(formulas_emit_comparisons_selects_and_functions),
        cmocka_unit_test(parameter_names_are_safe_in_both_languages),
        cmocka_unit_test(parameter_names_that_are_type_names),
        cmocka_unit_test(function_names),
        cmocka_unit_test(scaled_models_call_their_base),
        cmocka_unit_test(full_programs_call_the_function),
        cmocka_unit_test(es_functions_are_the_glsl_functions),
        cmocka_unit_test(es_programs_are_glsl_programs_with_es_headers),
        cmocka_unit_test(unknown_languages_are_refused),
        cmocka_unit_test(wgsl_functions_are_the_tree_with_selects),
        cmocka_unit_test(wgsl_selects_put_the_false_value_first),
        cmocka_unit_test(wgsl_keywords_are_renamed),
        cmocka_unit_test(wgsl_programs_have_both_entry_points),
        cmocka_unit_test(comments_name_pow_and_acos),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
