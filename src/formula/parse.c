/* The formula language: text to tree, by recursive descent with bounded
 * nesting; the tree evaluated as written. */
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "glint/formula.h"
#include "program.h"
#include "syntax.h"

/* ---- the functions ---- */

static const struct {
    const char *name;
    glint_formula_op op;
    int arity;
} functions[] = {
    {"exp", GLINT_F_EXP, 1},   {"exp2", GLINT_F_EXP2, 1}, {"log", GLINT_F_LOG, 1},
    {"log2", GLINT_F_LOG2, 1}, {"sqrt", GLINT_F_SQRT, 1}, {"pow", GLINT_F_POW, 2},
    {"min", GLINT_F_MIN, 2},   {"max", GLINT_F_MAX, 2},   {"abs", GLINT_F_ABS, 1},
    {"clamp", GLINT_F_CLAMP, 3}, {"acos", GLINT_F_ACOS, 1},
};
#define FUNCTION_COUNT (sizeof functions / sizeof functions[0])
#define FUNCTION_LIST "exp, exp2, log, log2, sqrt, pow, min, max, abs, clamp, acos"

const char *glint_formula_op_name(glint_formula_op op)
{
    static const char *const names[GLINT_F_OP_COUNT] = {
        [GLINT_F_NUMBER] = "number", [GLINT_F_COS] = "c",     [GLINT_F_EXPONENT] = "n",
        [GLINT_F_PARAM] = "parameter", [GLINT_F_NEG] = "-",   [GLINT_F_ADD] = "+",
        [GLINT_F_SUB] = "-",         [GLINT_F_MUL] = "*",     [GLINT_F_DIV] = "/",
        [GLINT_F_POW] = "^",         [GLINT_F_LT] = "<",      [GLINT_F_LE] = "<=",
        [GLINT_F_GT] = ">",          [GLINT_F_GE] = ">=",     [GLINT_F_SELECT] = "?:",
        [GLINT_F_EXP] = "exp",       [GLINT_F_EXP2] = "exp2", [GLINT_F_LOG] = "log",
        [GLINT_F_LOG2] = "log2",     [GLINT_F_SQRT] = "sqrt", [GLINT_F_ABS] = "abs",
        [GLINT_F_ACOS] = "acos",     [GLINT_F_MIN] = "min",   [GLINT_F_MAX] = "max",
        [GLINT_F_CLAMP] = "clamp",
    };
    return (unsigned)op < GLINT_F_OP_COUNT ? names[op] : "?";
}

/* ---- tokens ---- */

typedef enum token_kind {
    T_END, T_NUMBER, T_NAME, T_LPAREN, T_RPAREN, T_COMMA, T_PLUS, T_MINUS, T_STAR, T_SLASH,
    T_CARET, T_LT, T_LE, T_GT, T_GE, T_QUESTION, T_COLON, T_BAD
} token_kind;

typedef struct token {
    token_kind kind;
    size_t start, len;
    double number;
    int nonzero;   /* T_NUMBER: a digit before the exponent is not 0 */
    size_t spelled; /* T_NUMBER: len and the digits and '.'s that follow it ("1.2.3") */
} token;

typedef struct parser {
    const char *text;
    size_t end; /* the span's end */
    size_t pos; /* the next character */
    token tok;  /* the current token */
    token_kind prev; /* the token's before it (T_END at the start) */
    glint_formula *f;
    const glint_formula_scope *scope;
    int nesting;
    /* the first error */
    int failed;
    size_t err_pos;
    char err_what[160];
} parser;

static void fail_at(parser *ps, size_t pos, const char *fmt, ...) GLINT__PRINTF(3, 4);

static void fail_at(parser *ps, size_t pos, const char *fmt, ...)
{
    if (ps->failed)
        return;
    ps->failed = 1;
    ps->err_pos = pos;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ps->err_what, sizeof ps->err_what, fmt, ap);
    va_end(ap);
}

/* A decimal number: digits [. digits] [e [+-] digits], or . digits. The
 * exponent is taken only when digits follow, so that "2exp(c)" is 2 exp(c).
 * Converted by strtod in the C locale's sense whatever the caller's locale;
 * *nonzero: whether a digit before the exponent is not 0 (to tell a number
 * that underflows from 0). */
static size_t scan_number(const char *s, size_t avail, double *value, int *nonzero)
{
    size_t i = 0;
    *nonzero = 0;
    while (i < avail && glint__is_digit(s[i]))
        *nonzero |= s[i++] != '0';
    if (i < avail && s[i] == '.') {
        i++;
        while (i < avail && glint__is_digit(s[i]))
            *nonzero |= s[i++] != '0';
    }
    if (i < avail && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (j < avail && (s[j] == '+' || s[j] == '-'))
            j++;
        if (j < avail && glint__is_digit(s[j])) {
            while (j < avail && glint__is_digit(s[j]))
                j++;
            i = j;
        }
    }
    char buf[80];
    if (i >= sizeof buf) { /* no double needs more digits than this */
        *value = NAN;
        return i;
    }
    memcpy(buf, s, i);
    buf[i] = '\0';
    const char *point = localeconv()->decimal_point;
    if (point && point[0] && point[0] != '.' && !point[1]) {
        char *dot = strchr(buf, '.');
        if (dot)
            *dot = point[0];
    }
    *value = strtod(buf, NULL);
    return i;
}

static void next_token(parser *ps)
{
    const char *t = ps->text;
    while (ps->pos < ps->end && glint__is_space(t[ps->pos]))
        ps->pos++;
    token *k = &ps->tok;
    ps->prev = k->kind;
    k->start = ps->pos;
    k->len = 1;
    if (ps->pos >= ps->end) {
        k->kind = T_END;
        k->len = 0;
        return;
    }
    char ch = t[ps->pos];
    if (glint__is_digit(ch) ||
        (ch == '.' && ps->pos + 1 < ps->end && glint__is_digit(t[ps->pos + 1]))) {
        k->kind = T_NUMBER;
        k->len = scan_number(t + ps->pos, ps->end - ps->pos, &k->number, &k->nonzero);
        size_t e = ps->pos + k->len;
        while (e < ps->end && (glint__is_digit(t[e]) || t[e] == '.'))
            e++;
        k->spelled = e - ps->pos;
    } else if (glint__is_name_start(ch)) {
        k->kind = T_NAME;
        size_t i = ps->pos;
        while (i < ps->end && glint__is_name_char(t[i]))
            i++;
        k->len = i - ps->pos;
    } else {
        char next = ps->pos + 1 < ps->end ? t[ps->pos + 1] : '\0';
        switch (ch) {
        case '(': k->kind = T_LPAREN; break;
        case ')': k->kind = T_RPAREN; break;
        case ',': k->kind = T_COMMA; break;
        case '+': k->kind = T_PLUS; break;
        case '-': k->kind = T_MINUS; break;
        case '*': k->kind = T_STAR; break;
        case '/': k->kind = T_SLASH; break;
        case '^': k->kind = T_CARET; break;
        case '?': k->kind = T_QUESTION; break;
        case ':': k->kind = T_COLON; break;
        case '<':
        case '>':
            k->kind = next == '=' ? (ch == '<' ? T_LE : T_GE) : (ch == '<' ? T_LT : T_GT);
            k->len = next == '=' ? 2 : 1;
            break;
        default: k->kind = T_BAD; break;
        }
    }
    ps->pos += k->len;
}

/* The current token as the user wrote it, for messages. */
static void tok_text(const parser *ps, char *buf, size_t size)
{
    const token *k = &ps->tok;
    if (k->kind == T_END) {
        snprintf(buf, size, "the end");
        return;
    }
    unsigned char ch = (unsigned char)ps->text[k->start];
    if (k->kind == T_BAD && (ch < 0x20 || ch >= 0x7f)) {
        snprintf(buf, size, "byte 0x%02x", ch);
        return;
    }
    size_t len = k->len < 40 ? k->len : 40;
    snprintf(buf, size, "'%.*s%s'", (int)len, ps->text + k->start, k->len > len ? "..." : "");
}

/* ---- the tree ---- */

static int make(parser *ps, glint_formula_op op, int a, int b, int c, double value, size_t pos)
{
    if (ps->failed)
        return -1;
    glint_formula *f = ps->f;
    if (f->count >= GLINT_FORMULA_MAX_NODES) {
        fail_at(ps, pos, "the formula is too long: more than %d nodes",
                GLINT_FORMULA_MAX_NODES);
        return -1;
    }
    glint_formula_node *nd = &f->node[f->count];
    nd->op = op;
    nd->arg[0] = a;
    nd->arg[1] = b;
    nd->arg[2] = c;
    nd->value = value;
    nd->position = (int)pos;
    return f->count++;
}

/* One more level of nesting, opened by the token at pos. */
static int enter(parser *ps, size_t pos)
{
    if (++ps->nesting > GLINT_FORMULA_MAX_NESTING) {
        fail_at(ps, pos, "nested too deeply: more than %d levels", GLINT_FORMULA_MAX_NESTING);
        return 0;
    }
    return 1;
}

static void leave(parser *ps)
{
    ps->nesting--;
}

static int conditional(parser *ps);
static int unary(parser *ps);

static int starts_primary(const parser *ps)
{
    token_kind k = ps->tok.kind;
    return k == T_NUMBER || k == T_NAME || k == T_LPAREN;
}

static void expect_primary(parser *ps)
{
    char what[64];
    tok_text(ps, what, sizeof what);
    if (ps->tok.kind == T_BAD)
        fail_at(ps, ps->tok.start, "unexpected %s", what);
    else
        fail_at(ps, ps->tok.start, "expected a number, a name, a function or '('");
}

/* name '(' args ')' : the function's node */
static int call(parser *ps, size_t name_pos, size_t name_len)
{
    const char *name = ps->text + name_pos;
    size_t which = FUNCTION_COUNT;
    for (size_t i = 0; i < FUNCTION_COUNT; i++)
        if (strlen(functions[i].name) == name_len &&
            strncmp(functions[i].name, name, name_len) == 0)
            which = i;
    if (which == FUNCTION_COUNT)
        return -1; /* the caller checked the name */
    int arity = functions[which].arity, args[3] = {-1, -1, -1}, count = 0;
    if (!enter(ps, ps->tok.start))
        return -1;
    next_token(ps); /* past '(' */
    for (;;) {
        int a = conditional(ps);
        if (a < 0)
            break;
        if (count < 3)
            args[count] = a;
        count++;
        if (ps->tok.kind != T_COMMA)
            break;
        next_token(ps);
    }
    leave(ps);
    if (ps->failed)
        return -1;
    if (ps->tok.kind != T_RPAREN) {
        fail_at(ps, ps->tok.start, "expected ',' or ')' in the call of %s from position %zu",
                functions[which].name, name_pos);
        return -1;
    }
    if (count != arity) {
        fail_at(ps, name_pos, "%s takes %d argument%s, not %d", functions[which].name, arity,
                arity == 1 ? "" : "s", count);
        return -1;
    }
    next_token(ps);
    return make(ps, functions[which].op, args[0], args[1], args[2], 0.0, name_pos);
}

static int is_function_name(const char *name, size_t len)
{
    for (size_t i = 0; i < FUNCTION_COUNT; i++)
        if (strlen(functions[i].name) == len && strncmp(functions[i].name, name, len) == 0)
            return 1;
    return 0;
}

int glint__formula_reserved(const char *name, size_t len)
{
    return (len == 1 && (name[0] == 'c' || name[0] == 'n')) ||
           (len == 2 && strncmp(name, "pi", 2) == 0) || is_function_name(name, len);
}

static int primary(parser *ps)
{
    token k = ps->tok;
    if (k.kind == T_NUMBER) {
        int shown = (int)(k.spelled < 40 ? k.spelled : 40);
        if (k.spelled > k.len) { /* "1.2.3", "1..2": not two numbers multiplied */
            fail_at(ps, k.start + k.len, "malformed number '%.*s': '.' after '%.*s'", shown,
                    ps->text + k.start, (int)(k.len < 40 ? k.len : 40), ps->text + k.start);
            return -1;
        }
        if (!isfinite(k.number)) {
            fail_at(ps, k.start, "the number '%.*s' is too large", shown, ps->text + k.start);
            return -1;
        }
        /* a literal that is not 0 but reads as 0, as one too large reads as inf */
        if (k.nonzero && k.number == 0) {
            fail_at(ps, k.start, "the number '%.*s' is too small: not 0, but below the "
                    "smallest double (4.9e-324)", shown, ps->text + k.start);
            return -1;
        }
        next_token(ps);
        return make(ps, GLINT_F_NUMBER, -1, -1, -1, k.number, k.start);
    }
    if (k.kind == T_LPAREN) {
        if (!enter(ps, k.start))
            return -1;
        next_token(ps);
        int a = conditional(ps);
        leave(ps);
        if (a < 0)
            return -1;
        if (ps->tok.kind != T_RPAREN) {
            fail_at(ps, ps->tok.start, "expected ')' to match the '(' from position %zu", k.start);
            return -1;
        }
        next_token(ps);
        return a;
    }
    if (k.kind != T_NAME) {
        expect_primary(ps);
        return -1;
    }
    const char *name = ps->text + k.start;
    if (k.len >= GLINT_FORMULA_NAME_SIZE) {
        fail_at(ps, k.start, "the name '%.*s...' is too long (at most %d characters)", 20, name,
                GLINT_FORMULA_NAME_SIZE - 1);
        return -1;
    }
    next_token(ps);
    if (is_function_name(name, k.len)) {
        if (ps->tok.kind == T_LPAREN)
            return call(ps, k.start, k.len);
        fail_at(ps, k.start, "the function '%.*s' needs its argument in parentheses",
                (int)k.len, name);
        return -1;
    }
    if (k.len == 1 && name[0] == 'c') {
        if (ps->scope && !ps->scope->allow_cos) {
            fail_at(ps, k.start, "c cannot appear here: a parameter's value depends on n alone");
            return -1;
        }
        ps->f->uses_cos = 1;
        return make(ps, GLINT_F_COS, -1, -1, -1, 0.0, k.start);
    }
    if (k.len == 1 && name[0] == 'n') {
        ps->f->uses_exponent = 1;
        return make(ps, GLINT_F_EXPONENT, -1, -1, -1, 0.0, k.start);
    }
    if (k.len == 2 && strncmp(name, "pi", 2) == 0)
        return make(ps, GLINT_F_NUMBER, -1, -1, -1, 3.14159265358979323846, k.start);
    size_t count = ps->scope ? ps->scope->param_count : 0;
    for (size_t i = 0; i < count && i < GLINT_FORMULA_MAX_PARAMS; i++) {
        const char *p = ps->scope->params[i];
        if (p && strlen(p) == k.len && strncmp(p, name, k.len) == 0)
            return make(ps, GLINT_F_PARAM, (int)i, -1, -1, 0.0, k.start);
    }
    if (ps->tok.kind == T_LPAREN)
        fail_at(ps, k.start, "unknown function '%.*s' (functions: " FUNCTION_LIST ")",
                (int)k.len, name);
    else
        fail_at(ps, k.start, "unknown name '%.*s': not c, n, pi or a parameter with a value",
                (int)k.len, name);
    return -1;
}

/* power = primary ['^' unary] (right-associative through unary) */
static int power(parser *ps)
{
    int a = primary(ps);
    if (a < 0 || ps->tok.kind != T_CARET)
        return a;
    size_t pos = ps->tok.start;
    if (!enter(ps, pos))
        return -1;
    next_token(ps);
    int b = unary(ps);
    leave(ps);
    return b < 0 ? -1 : make(ps, GLINT_F_POW, a, b, -1, 0.0, pos);
}

static int unary(parser *ps)
{
    if (ps->tok.kind != T_MINUS && ps->tok.kind != T_PLUS)
        return power(ps);
    token k = ps->tok;
    if (!enter(ps, k.start))
        return -1;
    next_token(ps);
    int a = unary(ps);
    leave(ps);
    if (a < 0 || k.kind == T_PLUS)
        return a;
    return make(ps, GLINT_F_NEG, a, -1, -1, 0.0, k.start);
}

/* term = unary (('*' | '/' | juxtaposition) unary)* */
static int term(parser *ps)
{
    int a = unary(ps);
    while (a >= 0) {
        token_kind k = ps->tok.kind;
        size_t pos = ps->tok.start;
        glint_formula_op op;
        if (k == T_STAR || k == T_SLASH) {
            op = k == T_STAR ? GLINT_F_MUL : GLINT_F_DIV;
            next_token(ps);
        } else if (starts_primary(ps)) {
            /* "2 3" is a slip, not a product: juxtaposition multiplies a number by
             * a name or a parenthesis, never by another number */
            if (ps->tok.kind == T_NUMBER && ps->prev == T_NUMBER) {
                fail_at(ps, pos, "a number right after a number: write '*' between them");
                return -1;
            }
            op = GLINT_F_MUL;
        } else {
            break;
        }
        int b = unary(ps);
        a = b < 0 ? -1 : make(ps, op, a, b, -1, 0.0, pos);
    }
    return a;
}

static int additive(parser *ps)
{
    int a = term(ps);
    while (a >= 0 && (ps->tok.kind == T_PLUS || ps->tok.kind == T_MINUS)) {
        glint_formula_op op = ps->tok.kind == T_PLUS ? GLINT_F_ADD : GLINT_F_SUB;
        size_t pos = ps->tok.start;
        next_token(ps);
        int b = term(ps);
        a = b < 0 ? -1 : make(ps, op, a, b, -1, 0.0, pos);
    }
    return a;
}

static int comparison(parser *ps)
{
    int a = additive(ps);
    for (;;) {
        glint_formula_op op;
        switch (ps->tok.kind) {
        case T_LT: op = GLINT_F_LT; break;
        case T_LE: op = GLINT_F_LE; break;
        case T_GT: op = GLINT_F_GT; break;
        case T_GE: op = GLINT_F_GE; break;
        default: return a;
        }
        if (a < 0)
            return a;
        size_t pos = ps->tok.start;
        next_token(ps);
        int b = additive(ps);
        a = b < 0 ? -1 : make(ps, op, a, b, -1, 0.0, pos);
    }
}

/* conditional = comparison ['?' conditional ':' conditional] */
static int conditional(parser *ps)
{
    int a = comparison(ps);
    if (a < 0 || ps->tok.kind != T_QUESTION)
        return a;
    size_t pos = ps->tok.start;
    if (!enter(ps, pos))
        return -1;
    next_token(ps);
    int b = conditional(ps);
    int c = -1;
    if (b >= 0) {
        if (ps->tok.kind != T_COLON) {
            fail_at(ps, ps->tok.start, "expected ':' to match the '?' from position %zu", pos);
        } else {
            next_token(ps);
            c = conditional(ps);
        }
    }
    leave(ps);
    return c < 0 ? -1 : make(ps, GLINT_F_SELECT, a, b, c, 0.0, pos);
}

/* ---- entry points ---- */

glint_result glint_formula_parse_span(const char *text, size_t begin, size_t end,
                                      const glint_formula_scope *scope, glint_formula *out,
                                      glint_error *err)
{
    if (!text || !out || begin > end)
        return glint__fail(err, GLINT_ERR_INVALID, "no formula text or no output given");
    size_t full = strlen(text);
    if (end > full)
        return glint__fail(err, GLINT_ERR_INVALID, "formula span %zu..%zu past the text's end",
                           begin, end);
    out->count = 0;
    out->root = -1;
    out->uses_cos = out->uses_exponent = 0;
    parser ps = {.text = text, .end = end, .pos = begin, .f = out, .scope = scope};
    if (full > GLINT_FORMULA_MAX_TEXT) {
        fail_at(&ps, GLINT_FORMULA_MAX_TEXT, "the text is too long: more than %d characters",
                GLINT_FORMULA_MAX_TEXT);
    } else {
        next_token(&ps);
        int root = conditional(&ps);
        if (root >= 0 && ps.tok.kind != T_END) {
            char what[64];
            tok_text(&ps, what, sizeof what);
            fail_at(&ps, ps.tok.start, "unexpected %s: expected an operator or the end",
                    what);
        }
        out->root = root;
    }
    if (!ps.failed)
        return GLINT_OK;
    out->count = 0;
    out->root = -1;
    return glint__formula_syntax_error(err, text, ps.err_pos, ps.err_what);
}

glint_result glint__formula_syntax_error(glint_error *err, const char *text, size_t pos,
                                         const char *what)
{
    if (!err)
        return GLINT_ERR_SYNTAX;
    /* the text as quoted: shortened in the middle if it is long */
    size_t full = strlen(text);
    char shown[112];
    if (full < sizeof shown)
        snprintf(shown, sizeof shown, "%s", text);
    else
        snprintf(shown, sizeof shown, "%.50s ... %.50s", text, text + full - 50);
    glint__fail(err, GLINT_ERR_SYNTAX, "formula '%s': %s at position %zu", shown, what, pos);
    err->position = (long)pos;
    return GLINT_ERR_SYNTAX;
}

glint_result glint_formula_parse(const char *text, const glint_formula_scope *scope,
                                 glint_formula *out, glint_error *err)
{
    if (!text)
        return glint__fail(err, GLINT_ERR_INVALID, "no formula text given");
    size_t len = strlen(text);
    return glint_formula_parse_span(text, 0, len, scope, out, err);
}

/* ---- evaluation as written ---- */

static double ipow(double x, int k)
{
    /* binary powering, as the compiled form and the shaders do it */
    double r = 1.0, b = x;
    int first = 1;
    while (k) {
        if (k & 1) {
            r = first ? b : r * b;
            first = 0;
        }
        k >>= 1;
        if (k)
            b = b * b;
    }
    return r;
}

/* The literal exponent k of a whole power x^k computed by multiplications
 * (2 <= k <= 32), or 0. */
double glint__formula_whole_power(const glint_formula *f, int node)
{
    const glint_formula_node *nd = &f->node[node];
    if (nd->op != GLINT_F_POW)
        return 0;
    const glint_formula_node *e = &f->node[nd->arg[1]];
    if (e->op != GLINT_F_NUMBER || e->value != floor(e->value) || e->value < 2 || e->value > 32)
        return 0;
    return e->value;
}

static double eval(const glint_formula *f, int i, double c, double n, const double *params)
{
    const glint_formula_node *nd = &f->node[i];
#define A(k) eval(f, nd->arg[k], c, n, params)
    switch (nd->op) {
    case GLINT_F_NUMBER: return nd->value;
    case GLINT_F_COS: return c;
    case GLINT_F_EXPONENT: return n;
    case GLINT_F_PARAM: return params ? params[nd->arg[0]] : NAN;
    case GLINT_F_NEG: return -A(0);
    case GLINT_F_ADD: return A(0) + A(1);
    case GLINT_F_SUB: return A(0) - A(1);
    case GLINT_F_MUL: return A(0) * A(1);
    case GLINT_F_DIV: return A(0) / A(1);
    case GLINT_F_POW: {
        double k = glint__formula_whole_power(f, i);
        return k != 0 ? ipow(A(0), (int)k) : pow(A(0), A(1));
    }
    case GLINT_F_LT: return A(0) < A(1) ? 1.0 : 0.0;
    case GLINT_F_LE: return A(0) <= A(1) ? 1.0 : 0.0;
    case GLINT_F_GT: return A(0) > A(1) ? 1.0 : 0.0;
    case GLINT_F_GE: return A(0) >= A(1) ? 1.0 : 0.0;
    case GLINT_F_SELECT: return A(0) != 0.0 ? A(1) : A(2);
    case GLINT_F_EXP: return exp(A(0));
    case GLINT_F_EXP2: return exp2(A(0));
    case GLINT_F_LOG: return log(A(0));
    case GLINT_F_LOG2: return log2(A(0));
    case GLINT_F_SQRT: return sqrt(A(0));
    case GLINT_F_ABS: return fabs(A(0));
    case GLINT_F_ACOS: return acos(A(0));
    case GLINT_F_MIN: {
        double a = A(0), b = A(1);
        return a < b ? a : b;
    }
    case GLINT_F_MAX: {
        double a = A(0), b = A(1);
        return a > b ? a : b;
    }
    case GLINT_F_CLAMP: {
        double x = A(0), lo = A(1), hi = A(2);
        x = x > lo ? x : lo;
        return x < hi ? x : hi;
    }
    case GLINT_F_OP_COUNT: break;
    }
#undef A
    return NAN;
}

double glint_formula_eval(const glint_formula *f, double c, double n, const double *params)
{
    if (!f || f->root < 0 || f->root >= f->count)
        return NAN;
    return eval(f, f->root, c, n, params);
}
