/* The formula language: every operator and function against values
 * computed by hand, precedence and associativity, every error with its
 * position, the limits; and models written in it: specs with names and
 * parameters, their errors, copies, parameters and the domain rules; one
 * reading of a model's text (names, the caller's lookup, scaled:, formulas)
 * and what releasing a copy by value does. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/glint.h"
#include "testutil.h"

#define PI_D 3.14159265358979323846
#define E_D 2.71828182845904523536

static glint_formula tree;

/* text at c and n (params: the scope's values) */
static double value_of(const char *text, double c, double n, const glint_formula_scope *scope,
                       const double *params)
{
    glint_error err;
    if (glint_formula_parse(text, scope, &tree, &err) != GLINT_OK)
        fail_msg("'%s': %s", text, err.message);
    return glint_formula_eval(&tree, c, n, params);
}

static void expect(const char *text, double c, double n, double want)
{
    double got = value_of(text, c, n, NULL, NULL);
    if (!(got == want || fabs(got - want) <= 1e-15 * fabs(want)))
        fail_msg("'%s' at c = %g, n = %g: %.17g, want %.17g", text, c, n, got, want);
}

static void every_operator_and_function(void **state)
{
    (void)state;
    expect("1 + 2", 0, 0, 3);
    expect("7 - 2.5", 0, 0, 4.5);
    expect("3 * 4", 0, 0, 12);
    expect("9 / 4", 0, 0, 2.25);
    expect("2 ^ 10", 0, 0, 1024);
    expect("-3", 0, 0, -3);
    expect("+3", 0, 0, 3);
    expect("2 c", 0.25, 0, 0.5);
    expect("c n", 0.5, 8, 4);
    expect("pi", 0, 0, PI_D);
    expect("exp(1)", 0, 0, E_D);
    expect("exp2(3)", 0, 0, 8);
    expect("log(exp(2))", 0, 0, 2);
    expect("log2(8)", 0, 0, 3);
    expect("sqrt(16)", 0, 0, 4);
    expect("pow(2, 0.5)", 0, 0, sqrt(2));
    expect("min(3, 4)", 0, 0, 3);
    expect("max(3, 4)", 0, 0, 4);
    expect("abs(-2)", 0, 0, 2);
    expect("clamp(5, 0, 1)", 0, 0, 1);
    expect("clamp(-1, 0, 1)", 0, 0, 0);
    expect("clamp(0.3, 0, 1)", 0, 0, 0.3);
    expect("acos(0)", 0, 0, PI_D / 2);
    expect("acos(c)", 1, 0, 0);
    expect("1 < 2", 0, 0, 1);
    expect("2 < 1", 0, 0, 0);
    expect("1 <= 1", 0, 0, 1);
    expect("2 > 1", 0, 0, 1);
    expect("1 >= 2", 0, 0, 0);
    expect("1 ? 2 : 3", 0, 0, 2);
    expect("0 ? 2 : 3", 0, 0, 3);
    expect("c < 0.5 ? 10 : 20", 0.25, 0, 10);
    expect("c < 0.5 ? 10 : 20", 0.75, 0, 20);
    /* numbers */
    expect("1e-3", 0, 0, 0.001);
    expect(".5", 0, 0, 0.5);
    expect("2e3", 0, 0, 2000);
    expect("2E+2", 0, 0, 200);
    expect("1.5e-2", 0, 0, 0.015);
    expect("2exp(0)", 0, 0, 2); /* "2e" takes no exponent without digits */
    /* min and max as MINPS and MAXPS: the second operand when either is NaN */
    assert_true(value_of("min(0 / 0, 1)", 0, 0, NULL, NULL) == 1);
    assert_true(isnan(value_of("min(1, 0 / 0)", 0, 0, NULL, NULL)));
    assert_true(value_of("max(0 / 0, 1)", 0, 0, NULL, NULL) == 1);
}

static void precedence_and_associativity(void **state)
{
    (void)state;
    expect("-c^2", 3, 0, -9);   /* ^ tighter than unary minus */
    expect("-2^2", 0, 0, -4);
    expect("2^3^2", 0, 0, 512); /* right-associative */
    expect("2^-1", 0, 0, 0.5);
    expect("2^-c^2", 2, 0, 1.0 / 16);
    expect("2 * 3 + 4", 0, 0, 10);
    expect("2 + 3 * 4", 0, 0, 14);
    expect("2 ^ 2 * 3", 0, 0, 12);
    expect("8 / 2 c", 4, 0, 16); /* juxtaposition multiplies, at * and /'s level */
    expect("8 / 2 / 2", 0, 0, 2);
    expect("10 - 3 - 2", 0, 0, 5);
    expect("0.5 n (1 - c^2)", 0.5, 4, 1.5);
    expect("2 (3)", 0, 0, 6);
    expect("(1)(2)(3)", 0, 0, 6);
    expect("1 + 2 < 4", 0, 0, 1);
    expect("1 < 2 ? 3 : 4", 0, 0, 3);
    expect("1 < 2 < 3", 0, 0, 1); /* (1 < 2) < 3, as in C */
    expect("3 > 2 > 1", 0, 0, 0);
    expect("0 ? 1 : 0 ? 2 : 3", 0, 0, 3); /* ?: right-associative */
    expect("1 ? 0 ? 5 : 6 : 7", 0, 0, 6);
    expect("- - 2", 0, 0, 2);
    expect("2 -c", 1, 0, 1); /* a minus between terms subtracts */
    expect("2 pi c", 3, 0, 6 * PI_D); /* a number multiplies names and parentheses */
    expect("c 2 (3)", 1, 0, 6);
    expect("2 c 3", 1, 0, 6);
    expect("0e-999 + c", 1, 0, 1); /* 0 written small is 0 */
    expect("0.000 + c", 1, 0, 1);
    expect("2.2250738585072014e-308 c", 1, 0, 0x1p-1022); /* the smallest normal double */
    expect("1e-310 c", 1, 0, 1e-310);                     /* a subnormal one, as strtod reads it */
    expect("4.9406564584124654e-324 c", 1, 0, 0x1p-1074); /* the smallest */
    /* whole powers are multiplications, in binary powering's order */
    double c = 1.1;
    assert_true(value_of("c^3", c, 0, NULL, NULL) == c * (c * c));
    assert_true(value_of("c^4", c, 0, NULL, NULL) == (c * c) * (c * c));
    assert_true(value_of("c^2.5", c, 0, NULL, NULL) == pow(c, 2.5));
}

static void parameters_by_name(void **state)
{
    (void)state;
    const char *names[] = {"k", "a_2"};
    glint_formula_scope scope = {names, 2, 1};
    double p[2] = {0.5, 3};
    assert_true(value_of("k n + a_2", 0, 10, &scope, p) == 8);
    glint_formula_scope nc = {names, 2, 0};
    glint_error err;
    assert_int_equal(glint_formula_parse("c + k", &nc, &tree, &err), GLINT_ERR_SYNTAX);
    assert_non_null(strstr(err.message, "c cannot appear here"));
    assert_int_equal(err.position, 0);
}

/* What a user mistypes: the message and the place. */
static void errors_name_the_place(void **state)
{
    (void)state;
    static char deep[200], wide[2000], huge[5000];
    memset(deep, 0, sizeof deep);
    for (int i = 0; i < 65; i++)
        deep[i] = '(';
    deep[65] = 'c';
    memset(deep + 66, ')', 65);
    size_t w = 0;
    for (int i = 0; i < 300; i++)
        w += (size_t)snprintf(wide + w, sizeof wide - w, "%sc", i ? "+" : "");
    memset(huge, ' ', sizeof huge - 1);
    huge[0] = 'c';
    huge[sizeof huge - 1] = '\0';
    static const struct {
        const char *text;
        long position;
        const char *says;
    } cases[] = {
        {"c / (n - ", 9, "expected a number, a name, a function or '('"},
        {"", 0, "expected a number, a name, a function or '('"},
        {"(c", 2, "expected ')' to match the '(' from position 0"},
        {"c )", 2, "unexpected ')': expected an operator or the end"},
        {"foo(c)", 0, "unknown function 'foo'"},
        {"x", 0, "unknown name 'x': not c, n, pi or a parameter with a value"},
        {"c + k", 4, "unknown name 'k'"},
        {"exp c", 0, "the function 'exp' needs its argument in parentheses"},
        {"pow(c)", 0, "pow takes 2 arguments, not 1"},
        {"max(c, 1, 2)", 0, "max takes 2 arguments, not 3"},
        {"exp(c, 1", 8, "expected ',' or ')' in the call of exp"},
        {"c $ 2", 2, "unexpected '$'"},
        {"c \x01", 2, "unexpected byte 0x01"},
        {"c ? 1", 5, "expected ':' to match the '?' from position 2"},
        {"1e400 c", 0, "the number '1e400' is too large"},
        /* a malformed number is not a product of its pieces (1.2 times .3) */
        {"c*1.2.3", 5, "malformed number '1.2.3': '.' after '1.2'"},
        {"c*1..2", 4, "malformed number '1..2': '.' after '1.'"},
        {"c*3.14.15", 6, "malformed number '3.14.15'"},
        {"c*1.2.", 5, "malformed number '1.2.'"},
        {"c 2 3", 4, "a number right after a number"},
        {"2^3 4 c", 4, "a number right after a number"},
        /* not 0, but read as 0: below the smallest double */
        {"c*1e-999", 2, "the number '1e-999' is too small: not 0"},
        {"c*2e-324", 2, "the number '2e-324' is too small"},
        {"c*.00001e-320", 2, "too small"},
        {"c + abcdefghijklmnopqrstuvwxyz012345", 4, "too long"},
        {deep, 64, "nested too deeply: more than 64 levels"},
        {wide, 511, "too long: more than 512 nodes"},
        {huge, 4096, "the text is too long: more than 4096 characters"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glint_error err;
        if (glint_formula_parse(cases[i].text, NULL, &tree, &err) != GLINT_ERR_SYNTAX)
            fail_msg("'%.40s' parsed", cases[i].text);
        assert_int_equal(err.code, GLINT_ERR_SYNTAX);
        char at[40];
        snprintf(at, sizeof at, "at position %ld", cases[i].position);
        if (err.position != cases[i].position || !strstr(err.message, cases[i].says) ||
            !strstr(err.message, at))
            fail_msg("'%.40s': position %ld, '%s'; want %ld, '%s'", cases[i].text, err.position,
                     err.message, cases[i].position, cases[i].says);
        assert_int_equal(tree.count, 0);
    }
    /* the message quotes the text, shortened when long */
    glint_error err;
    glint_formula_parse("c / (n - ", NULL, &tree, &err);
    assert_string_equal(err.message, "formula 'c / (n - ': expected a number, a name, a function "
                                     "or '(' at position 9");
    glint_formula_parse(wide, NULL, &tree, &err);
    assert_non_null(strstr(err.message, " ... "));
    /* the quoted text's control bytes written out; the position is the text's */
    glint_formula_parse("c\x1b[31m\t\r+", NULL, &tree, &err);
    assert_string_equal(err.message, "formula 'c\\x1b[31m\\t\\r+': unexpected byte 0x1b: "
                                     "expected an operator or the end at position 1");
    assert_int_equal(err.position, 1);
    glint_formula_parse("c \xc2\x9b", NULL, &tree, &err);
    assert_non_null(strstr(err.message, "formula 'c \\u009b'"));
    static char noisy[3000];
    for (size_t i = 0; i + 1 < sizeof noisy; i++)
        noisy[i] = i % 2 ? '\x1b' : '+';
    noisy[0] = 'c';
    glint_formula_parse(noisy, NULL, &tree, &err);
    assert_true(strlen(err.message) < sizeof err.message);
    for (const char *p = err.message; *p; p++)
        assert_false((unsigned char)*p < 0x20 || *p == 0x7f);
}

/* ---- models written as formulas ---- */

static void specs_make_models(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("c / (n - n c + c)");
    assert_string_equal(m->name, "c / (n - n c + c)"); /* unnamed: its text */
    assert_string_equal(m->formula, "c / (n - n c + c)");
    assert_int_equal(m->id, GLINT_MODEL_NONE);
    assert_int_equal(m->param_count, 0);
    assert_true(m->f64(m, 0.9, 10) == 0.9 / 1.9);
    /* its operation count, counted: as Schlick's */
    const glint_model *s = glint_model_find("schlick");
    assert_memory_equal(&m->ops, &s->ops, sizeof m->ops);
    glint_model_free(m);

    m = test_model_parse("  mine = c^n  ");
    assert_string_equal(m->name, "mine");
    assert_string_equal(m->formula, "c^n");
    glint_model_free(m);

    m = test_model_parse("kmod = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5");
    assert_string_equal(m->name, "kmod");
    assert_int_equal(m->param_count, 1);
    assert_string_equal(m->params[0].name, "k");
    assert_true(m->params[0].value == 0.5 && !m->params[0].expr);
    assert_true(isinf(m->params[0].lo) && isinf(m->params[0].hi));
    double want = 0.9 / (0.5 * 10 * (1 - 0.81) + 10 - 9 + 0.9);
    assert_true(fabs(m->f64(m, 0.9, 10) - want) <= 1e-16);
    glint_model_free(m);

    /* definitions in n and the parameters before, separated by , or ; */
    m = test_model_parse("max(0, 1 - a (1 - c))^m ; m = 4; a = n / m");
    assert_int_equal(m->param_count, 2);
    assert_string_equal(m->params[1].expr, "n / m");
    double v[2];
    glint_model_param_values(m, 100, v);
    assert_true(v[0] == 4 && v[1] == 25);
    const glint_model *lyon = glint_model_find("lyon");
    for (double c = 0; c <= 1; c += 1.0 / 64)
        assert_true(fabs(m->f64(m, c, 100) - lyon->f64(lyon, c, 100)) <= 1e-15);
    glint_model_free(m);

    /* a parameter's value, negative, or a number's expression */
    m = test_model_parse("c^(n + d) ; d = -(2 ^ 2) / 8");
    assert_true(m->params[0].value == -0.5 && !m->params[0].expr);
    glint_model_free(m);
}

static void values_replace_and_add(void **state)
{
    (void)state;
    glint_param_value values[] = {{"k", 0.25}, {"q", 7}, {"z", 1}};
    glint_model *m;
    assert_int_equal(glint_model_parse_with("c^(k n) ; k = 2", values, 3, &m, NULL), GLINT_OK);
    assert_int_equal(m->param_count, 1); /* q and z: for other models */
    assert_true(m->params[0].value == 0.25);
    glint_model_free(m);
    assert_int_equal(glint_model_parse_with("c^(k n + q)", values, 2, &m, NULL), GLINT_OK);
    assert_int_equal(m->param_count, 2);
    assert_true(m->f64(m, 0.5, 4) == pow(0.5, 8));
    glint_model_free(m);
    /* a definition replaced by a number */
    glint_param_value a = {"a", 10};
    assert_int_equal(glint_model_parse_with("c^a ; a = n / 2", &a, 1, &m, NULL), GLINT_OK);
    assert_null(m->params[0].expr);
    assert_true(m->f64(m, 0.5, 100) == pow(0.5, 10));
    glint_model_free(m);
    glint_error err;
    glint_param_value bad = {"k", NAN};
    assert_int_equal(glint_model_parse_with("c^k", &bad, 1, &m, &err), GLINT_ERR_DOMAIN);
    assert_null(m);
    glint_param_value reserved = {"exp", 1};
    assert_int_equal(glint_model_parse_with("c^2", &reserved, 1, &m, &err), GLINT_ERR_INVALID);
}

static void spec_errors_name_the_place(void **state)
{
    (void)state;
    static const struct {
        const char *spec;
        long position;
        const char *says;
    } cases[] = {
        {"mine = c / (n - ", 16, "expected a number"},
        {"kmod = c / (k n (1 - c^2) + n - n c + c)", 12, "unknown name 'k'"},
        {"n + 1", 0, "the formula does not use c"},
        {"mine = 0.5", 7, "does not use c"},
        {"c ; k = 0.5", 4, "the parameter 'k' is defined but not used"},
        {"c^k ; k", 7, "expected '=' after the parameter's name 'k'"},
        {"c^k ; k = ", 10, "expected the value of 'k'"},
        {"c^n ; n = 1", 6, "'n' cannot name a parameter"},
        {"c^k ; k = 1 ; k = 2", 14, "the parameter 'k' is defined twice"},
        {"c^k ; k = c", 10, "c cannot appear here"},
        {"c^k ; k = 1e999", 10, "too large"},
        {"c^k ; 2 = 1", 6, "expected a parameter as NAME = VALUE"},
        {"c^(a + b) ; a = b, b = 1", 16, "unknown name 'b'"},
        {"c + = 2", 4, "unexpected '='"},
        {"= c", 0, "unexpected '='"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glint_model *m = (glint_model *)1;
        glint_error err;
        if (glint_model_parse(cases[i].spec, &m, &err) != GLINT_ERR_SYNTAX)
            fail_msg("'%s' parsed", cases[i].spec);
        assert_null(m);
        if (err.position != cases[i].position || !strstr(err.message, cases[i].says))
            fail_msg("'%s': position %ld, '%s'; want %ld, '%s'", cases[i].spec, err.position,
                     err.message, cases[i].position, cases[i].says);
    }
    glint_model *m;
    glint_error err;
    assert_int_equal(glint_model_parse("scaled:nope", &m, &err), GLINT_ERR_UNKNOWN_MODEL);
    assert_non_null(strstr(err.message, "'nope'"));
    /* the formula and its definitions share the node limit */
    static char spec[3000];
    size_t w = (size_t)snprintf(spec, sizeof spec, "c^(a + b) ; a = 1");
    for (int i = 0; i < 200; i++)
        w += (size_t)snprintf(spec + w, sizeof spec - w, " + n");
    w += (size_t)snprintf(spec + w, sizeof spec - w, ", b = 1");
    for (int i = 0; i < 200; i++)
        w += (size_t)snprintf(spec + w, sizeof spec - w, " + n");
    assert_int_equal(glint_model_parse(spec, &m, &err), GLINT_ERR_SYNTAX);
    assert_non_null(strstr(err.message, "nodes in all, more than 512"));
}

static void rows_and_scaled_by_name(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("schlick");
    const glint_model *row = glint_model_find("schlick");
    assert_string_equal(m->name, "schlick");
    assert_int_equal(m->id, GLINT_MODEL_SCHLICK);
    assert_false(m->flags & GLINT_MODEL_TABLE);
    assert_true(m->f64(m, 0.7, 9) == row->f64(row, 0.7, 9));
    glint_model_free(m);
    m = test_model_parse("scaled:schlick");
    assert_string_equal(m->name, "scaled:schlick");
    assert_string_equal(m->formula, "schlick(c; s n)");
    assert_int_equal(m->param_count, 1);
    assert_true(m->params[0].log_scale && m->params[0].value == 1);
    assert_int_equal(glint_model_set_param(m, "s", 2.5, NULL), GLINT_OK);
    assert_true(m->f64(m, 0.9, 10) == row->f64(row, 0.9, 25));
    float c = 0.9f, got;
    m->batch(m, &c, 10.0f, &got, 1);
    assert_true(got == row->f32(row, 0.9f, 25.0f));
    /* its copy is its own */
    glint_model *copy;
    assert_int_equal(glint_model_copy(m, &copy, NULL), GLINT_OK);
    glint_model_free(m);
    assert_true(copy->f64(copy, 0.9, 10) == row->f64(row, 0.9, 25));
    glint_model_free(copy);
}

static void copies_and_parameters(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("pw = c^(k n) ; k = 2");
    glint_model *copy;
    assert_int_equal(glint_model_copy(m, &copy, NULL), GLINT_OK);
    assert_int_equal(glint_model_set_param(copy, "k", 3, NULL), GLINT_OK);
    assert_true(m->f64(m, 0.5, 1) == 0.25);
    assert_true(copy->f64(copy, 0.5, 1) == 0.125);
    glint_model_free(m); /* the copy shares the compiled form, counted */
    assert_true(copy->f64(copy, 0.5, 1) == 0.125);
    /* a copy by value evaluates at other values while the original lives */
    glint_model byvalue = *copy;
    byvalue.params[0].value = 1;
    assert_true(byvalue.f64(&byvalue, 0.5, 1) == 0.5);
    glint_error err;
    assert_int_equal(glint_model_set_param(copy, "z", 1, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'z'"));
    assert_int_equal(glint_model_set_param(copy, "k", INFINITY, &err), GLINT_ERR_DOMAIN);
    assert_int_equal(glint_model_param_index(copy, "k"), 0);
    assert_int_equal(glint_model_param_index(copy, "q"), -1);
    glint_model_free(copy);
    assert_int_equal(glint_model_set_param((glint_model *)glint_model_find("sg-a"), "a", 1, &err),
                     GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "copy it"));
    glint_model_free(NULL);
    glint_model_free((glint_model *)glint_model_find("sg")); /* rows are ignored */
}

/* The domain rules come before the formula: c < 0 gives 0, c > 1 counts as
 * 1, NaN gives NaN, -0 counts as +0, in every form. */
static void formulas_keep_the_domain_rules(void **state)
{
    (void)state;
    glint_model *m = test_model_parse("2 - c"); /* 2 at c = 0, 1 at c = 1 */
    float in[] = {-0.5f, 1.5f, NAN, -0.0f, 0.0f, 1.0f}, out[6];
    const double want[] = {0, 1, NAN, 2, 2, 1};
    m->batch(m, in, 3.0f, out, 6);
    for (int i = 0; i < 6; i++) {
        double d = m->f64(m, in[i], 3), f = m->f32(m, in[i], 3.0f);
        if (isnan(want[i]))
            assert_true(isnan(d) && isnan(f) && isnan(out[i]));
        else
            assert_true(d == want[i] && f == (float)want[i] && out[i] == (float)want[i]);
    }
    glint_model_free(m);
    m = test_model_parse("c - 0.5"); /* negative where the formula says so: it is the formula's */
    assert_true(m->f64(m, 0.25, 1) == -0.25);
    assert_true(m->f64(m, -0.0, 1) == -0.5);
    glint_model_free(m);
}

/* The caller's models by name, for glint_model_resolve; counts its calls. */
typedef struct own_models {
    const glint_model *mine;
    int calls;
} own_models;

static const glint_model *own_lookup(const char *name, void *ctx)
{
    own_models *o = ctx;
    o->calls++;
    return strcmp(name, o->mine->name) == 0 ? o->mine : NULL;
}

static void resolve_reads_each_kind_once(void **state)
{
    (void)state;
    glint_model_resolved got;
    glint_error err;
    /* a row's name: the row itself, blanks or not */
    const glint_model *row = glint_model_find("schlick");
    assert_int_equal(glint_model_resolve("schlick", NULL, &got, &err), GLINT_OK);
    assert_ptr_equal(got.model, row);
    assert_null(got.owned);
    assert_false(got.formula);
    assert_int_equal(glint_model_resolve(" \tschlick ", NULL, &got, &err), GLINT_OK);
    assert_ptr_equal(got.model, row);
    /* a value that concerns the row: a copy with it; c / (k n (1 - c^2) + n - n c + c) */
    glint_param_value k = {"k", 0.25};
    glint_model_resolve_desc desc = {.values = &k, .value_count = 1};
    assert_int_equal(glint_model_resolve("schlick-mod-k", &desc, &got, &err), GLINT_OK);
    assert_non_null(got.owned);
    assert_ptr_equal(got.model, got.owned);
    assert_false(got.formula);
    double want = 0.5 / (0.25 * 10 * (1 - 0.25) + 10 - 5 + 0.5);
    assert_true(fabs(got.model->f64(got.model, 0.5, 10) - want) < 1e-15 * want);
    assert_int_equal(glint_model_release(got.owned, &err), GLINT_OK);
    /* one that does not: the row (schlick has no k) */
    assert_int_equal(glint_model_resolve("schlick", &desc, &got, &err), GLINT_OK);
    assert_ptr_equal(got.model, row);
    /* scaled:NAME, s from the values: sg(c; 2 n) = exp(2 n (c - 1)) */
    glint_param_value s2 = {"s", 2};
    desc = (glint_model_resolve_desc){.values = &s2, .value_count = 1};
    assert_int_equal(glint_model_resolve("scaled:sg", &desc, &got, &err), GLINT_OK);
    assert_string_equal(got.model->name, "scaled:sg");
    assert_false(got.formula);
    want = exp(2 * 10 * (0.9 - 1));
    assert_true(fabs(got.model->f64(got.model, 0.9, 10) - want) < 1e-14 * want);
    glint_model_free(got.owned);
    /* a formula, and c alone is one */
    assert_int_equal(glint_model_resolve("c^k ; k = 3", NULL, &got, &err), GLINT_OK);
    assert_true(got.formula);
    assert_true(got.model->f64(got.model, 0.5, 1) == 0.125);
    glint_model_free(got.owned);
    assert_int_equal(glint_model_resolve("c", NULL, &got, &err), GLINT_OK);
    assert_true(got.formula && got.model->f64(got.model, 0.25, 7) == 0.25);
    glint_model_free(got.owned);
    /* 'name = formula ; p = v', with a value for another model given first:
     * k takes its place (0) once q is dropped; 0.5^(0.5 * 4) = 0.25 */
    glint_param_value values[] = {{"q", 7}, {"k", 0.5}};
    desc = (glint_model_resolve_desc){.values = values, .value_count = 2};
    assert_int_equal(glint_model_resolve("pw = c^(k n) ; k = 2", &desc, &got, &err), GLINT_OK);
    assert_string_equal(got.model->name, "pw");
    assert_int_equal(got.model->param_count, 1);
    assert_true(got.model->params[0].value == 0.5);
    assert_true(got.model->f64(got.model, 0.5, 4) == 0.25);
    glint_model_free(got.owned);
    assert_int_equal(glint_model_resolve("c^(k n + m)", &desc, &got, &err), GLINT_ERR_SYNTAX);
    glint_param_value more[] = {{"q", 7}, {"k", 0.5}, {"m", 1}};
    desc = (glint_model_resolve_desc){.values = more, .value_count = 3};
    assert_int_equal(glint_model_resolve("c^(k n + m)", &desc, &got, &err), GLINT_OK);
    assert_int_equal(got.model->param_count, 2);
    assert_string_equal(got.model->params[0].name, "k");
    assert_string_equal(got.model->params[1].name, "m");
    assert_true(got.model->f64(got.model, 0.5, 2) == 0.25); /* 0.5^(0.5 * 2 + 1) */
    float c = 0.5f, f;
    got.model->batch(got.model, &c, 2.0f, &f, 1);
    assert_true(f == 0.25f);
    glint_model_free(got.owned);
}

static void resolve_asks_the_lookup_first(void **state)
{
    (void)state;
    glint_model *mine = test_model_parse("mine = c^(k n) ; k = 2");
    own_models own = {mine, 0};
    glint_param_value k = {"k", 5};
    glint_model_resolve_desc desc = {.values = &k, .value_count = 1, .lookup = own_lookup,
                                     .lookup_ctx = &own, .unknown_hint = "; or a formula"};
    glint_model_resolved got;
    glint_error err;
    /* a hit: the caller's model as it is, values and all */
    assert_int_equal(glint_model_resolve("mine", &desc, &got, &err), GLINT_OK);
    assert_ptr_equal(got.model, mine);
    assert_null(got.owned);
    assert_true(own.calls > 0);
    desc.always_owned = 1;
    assert_int_equal(glint_model_resolve("mine", &desc, &got, &err), GLINT_OK);
    assert_true(got.owned && got.model == got.owned && got.owned != mine);
    assert_true(got.model->f64(got.model, 0.5, 1) == 0.25); /* k = 2 still */
    glint_model_free(got.owned);
    assert_int_equal(glint_model_resolve("scaled:mine", &desc, &got, &err), GLINT_OK);
    assert_string_equal(got.model->name, "scaled:mine");
    glint_model_free(got.owned);
    /* a miss: the table's names, then the hint */
    own.calls = 0;
    assert_int_equal(glint_model_resolve("blinn", &desc, &got, &err), GLINT_ERR_UNKNOWN_MODEL);
    assert_null(got.model);
    assert_null(got.owned);
    assert_true(own.calls > 0);
    assert_non_null(strstr(err.message, "unknown model 'blinn' (valid: phong, "));
    for (size_t i = 0; i < glint_model_count(); i++) {
        char quoted[64];
        snprintf(quoted, sizeof quoted, " %s%s", glint_model_at(i)->name,
                 i + 1 < glint_model_count() ? "," : ")");
        if (!strstr(err.message, quoted))
            fail_msg("'%s' lacks '%s'", err.message, quoted);
    }
    size_t len = strlen(err.message), hint = strlen("); or a formula");
    assert_true(len > hint && strcmp(err.message + len - hint, "); or a formula") == 0);
    /* scaled: of neither: no hint (it must be a model) */
    assert_int_equal(glint_model_resolve("scaled:blinn", &desc, &got, &err),
                     GLINT_ERR_UNKNOWN_MODEL);
    assert_non_null(strstr(err.message, "unknown model 'blinn' (valid: "));
    assert_null(strstr(err.message, "or a formula"));
    /* the plain parse reads a word the same way */
    glint_model *m = (glint_model *)1;
    assert_int_equal(glint_model_parse("blinn", &m, &err), GLINT_ERR_UNKNOWN_MODEL);
    assert_null(m);
    assert_int_equal(glint_model_resolve("c", &desc, NULL, &err), GLINT_ERR_INVALID);
    glint_model_free(mine);
}

/* A copy by value owns nothing: releasing it is refused and frees nothing. */
static void copies_by_value_are_not_freed(void **state)
{
    (void)state;
    glint_error err;
    glint_model *m = test_model_parse("pw = c^(k n) ; k = 2");
    glint_model byvalue = *m;
    assert_int_equal(glint_model_release(&byvalue, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "copy by value"));
    glint_model_free(&byvalue); /* the same, without the result */
    assert_true(m->f64(m, 0.5, 1) == 0.25);
    /* glint_model_copy of the copy is a model of its own */
    glint_model *own;
    assert_int_equal(glint_model_copy(&byvalue, &own, &err), GLINT_OK);
    assert_int_equal(glint_model_release(m, &err), GLINT_OK);
    assert_true(own->f64(own, 0.5, 1) == 0.25);
    assert_int_equal(glint_model_release(own, &err), GLINT_OK);
    /* a row: its pointer is ignored, a copy of it refused, the row intact */
    const glint_model *row = glint_model_find("sg");
    assert_int_equal(glint_model_release((glint_model *)row, &err), GLINT_OK);
    glint_model rowcopy = *row;
    assert_int_equal(glint_model_release(&rowcopy, &err), GLINT_ERR_INVALID);
    assert_true(row->f64(row, 0.5, 2) == exp(2 * (0.5 - 1)));
    /* a scaled model's copy, and a struct of the caller's */
    assert_int_equal(glint_model_parse("scaled:schlick", &m, &err), GLINT_OK);
    glint_model scaled = *m;
    assert_int_equal(glint_model_release(&scaled, &err), GLINT_ERR_INVALID);
    assert_true(fabs(m->f64(m, 0.5, 2) - 0.5 / (2 - 1 + 0.5)) < 1e-16); /* c / (n - n c + c) */
    assert_int_equal(glint_model_release(m, &err), GLINT_OK);
    glint_model zero;
    memset(&zero, 0, sizeof zero);
    assert_int_equal(glint_model_release(&zero, &err), GLINT_ERR_INVALID);
    assert_int_equal(glint_model_release(NULL, &err), GLINT_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_operator_and_function),
        cmocka_unit_test(precedence_and_associativity),
        cmocka_unit_test(parameters_by_name),
        cmocka_unit_test(errors_name_the_place),
        cmocka_unit_test(specs_make_models),
        cmocka_unit_test(values_replace_and_add),
        cmocka_unit_test(spec_errors_name_the_place),
        cmocka_unit_test(rows_and_scaled_by_name),
        cmocka_unit_test(copies_and_parameters),
        cmocka_unit_test(formulas_keep_the_domain_rules),
        cmocka_unit_test(resolve_reads_each_kind_once),
        cmocka_unit_test(resolve_asks_the_lookup_first),
        cmocka_unit_test(copies_by_value_are_not_freed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
