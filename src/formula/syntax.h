/* Private to glint: what the formula language's text is made of, for the
 * parser and for the model layer, which reads a model's spec around its
 * formulas ("NAME = FORMULA ; P = V"): the character classes, the names the
 * language keeps for itself, and its syntax errors' wording. */
#ifndef GLINT_FORMULA_SYNTAX_H
#define GLINT_FORMULA_SYNTAX_H

#include <stddef.h>

#include "glint/result.h"

static inline int glint__is_space(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\v' || ch == '\f';
}

static inline int glint__is_digit(char ch)
{
    return ch >= '0' && ch <= '9';
}

static inline int glint__is_name_start(char ch)
{
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
}

static inline int glint__is_name_char(char ch)
{
    return glint__is_name_start(ch) || glint__is_digit(ch);
}

/* 1 if name[0, len) is c, n, pi or a function of the language: it cannot
 * name a parameter (parse.c). */
int glint__formula_reserved(const char *name, size_t len);

/* GLINT_ERR_SYNTAX, with err (when not NULL) set to "formula 'TEXT': WHAT
 * at position P" (a long TEXT shortened in the middle) and err->position
 * to pos: every syntax error in these words (parse.c). */
glint_result glint__formula_syntax_error(glint_error *err, const char *text, size_t pos,
                                         const char *what);

#endif
