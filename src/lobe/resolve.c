/* A model's text read once, for the command line, its files of models and
 * the explorer alike: a name (the caller's own or the table's), scaled:NAME,
 * or a formula, with the values given for parameters. */
#include <stdio.h>
#include <string.h>

#include "../common/error.h"
#include "../formula/syntax.h"
#include "lobe_internal.h"

/* A word that reads as a model's name rather than a formula: "blinn",
 * "schlick-mod", "scaled:sg". c alone is a formula. */
static int is_name_word(const char *w)
{
    if (!glint__is_name_start(w[0]))
        return 0;
    for (size_t i = 0; w[i]; i++)
        if (!(glint__is_name_char(w[i]) || strchr("-.:", w[i])))
            return 0;
    return strcmp(w, "c") != 0;
}

/* The caller's model of that name, else the table's row, else NULL. */
static const glint_model *find(const glint_model_resolve_desc *d, const char *name,
                               int *from_lookup)
{
    const glint_model *m = d->lookup ? d->lookup(name, d->lookup_ctx) : NULL;
    *from_lookup = m != NULL;
    return m ? m : glint_model_find(name);
}

static int values_apply(const glint_model *m, const glint_model_resolve_desc *d)
{
    for (size_t i = 0; i < d->value_count; i++)
        if (glint_model_param_index(m, d->values[i].name) >= 0)
            return 1;
    return 0;
}

/* m with the values for its parameters; m is the caller's either way. */
static glint_result set_values(glint_model *m, const glint_model_resolve_desc *d,
                               glint_error *err)
{
    for (size_t i = 0; i < d->value_count; i++) {
        if (glint_model_param_index(m, d->values[i].name) < 0)
            continue; /* another model's */
        glint_result r = glint_model_set_param(m, d->values[i].name, d->values[i].value, err);
        if (r != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

/* scaled:NAME: the model of NAME with its exponent scaled. */
static glint_result resolve_scaled(const char *name, const glint_model_resolve_desc *d,
                                   glint_model_resolved *out, glint_error *err)
{
    int from_lookup;
    const glint_model *base = find(d, name, &from_lookup);
    glint_result r = base ? GLINT_OK : glint_model_lookup(name, &base, err);
    if (r == GLINT_OK)
        r = glint_model_scaled(base, &out->owned, err);
    if (r == GLINT_OK)
        r = set_values(out->owned, d, err);
    return r;
}

/* NAME, found as m (NULL: neither the lookup nor the table has it): the
 * lookup's model as it is; a row, copied when values apply or the caller
 * wants a model of its own. */
static glint_result resolve_name(const char *name, const glint_model *m, int from_lookup,
                                 const glint_model_resolve_desc *d, glint_model_resolved *out,
                                 glint_error *err)
{
    if (!m) {
        glint_result r = glint_model_lookup(name, NULL, err);
        if (err && d->unknown_hint) {
            size_t used = strlen(err->message);
            snprintf(err->message + used, sizeof err->message - used, "%s", d->unknown_hint);
        }
        return r;
    }
    if (!d->always_owned && (from_lookup || !values_apply(m, d))) {
        out->model = m;
        return GLINT_OK;
    }
    glint_result r = glint_model_copy(m, &out->owned, err);
    if (r == GLINT_OK && !from_lookup)
        r = set_values(out->owned, d, err);
    return r;
}

glint_result glint_model_resolve(const char *spec, const glint_model_resolve_desc *desc,
                                 glint_model_resolved *out, glint_error *err)
{
    static const glint_model_resolve_desc none;
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    memset(out, 0, sizeof *out);
    const glint_model_resolve_desc *d = desc ? desc : &none;
    if (!spec)
        return glint__fail(err, GLINT_ERR_INVALID, "no model text given");
    if (d->value_count && !d->values)
        return glint__fail(err, GLINT_ERR_INVALID, "%zu values and no array", d->value_count);
    size_t e = strlen(spec);
    if (e > GLINT_FORMULA_MAX_TEXT) {
        char what[80];
        snprintf(what, sizeof what, "the text is too long: more than %d characters",
                 GLINT_FORMULA_MAX_TEXT);
        return glint__formula_syntax_error(err, spec, GLINT_FORMULA_MAX_TEXT, what);
    }
    size_t b = 0;
    while (b < e && glint__is_space(spec[b]))
        b++;
    while (e > b && glint__is_space(spec[e - 1]))
        e--;
    char word[GLINT_FORMULA_MAX_TEXT + 1];
    memcpy(word, spec + b, e - b);
    word[e - b] = '\0';
    /* a name the caller or the table has, then scaled:ANY, then the look of
     * a name; the rest is a formula */
    glint_result r;
    int from_lookup;
    const glint_model *found = find(d, word, &from_lookup);
    size_t prefix = strlen(GLINT__SCALED_PREFIX);
    if (!found && strncmp(word, GLINT__SCALED_PREFIX, prefix) == 0) {
        r = resolve_scaled(word + prefix, d, out, err);
    } else if (found || is_name_word(word)) {
        r = resolve_name(word, found, from_lookup, d, out, err);
    } else {
        out->formula = 1;
        r = glint__model_parse_formula(spec, d->values, d->value_count, &out->owned, err);
    }
    if (r != GLINT_OK) {
        glint_model_free(out->owned);
        memset(out, 0, sizeof *out);
        return r;
    }
    if (out->owned)
        out->model = out->owned;
    return GLINT_OK;
}

glint_result glint_model_parse_with(const char *spec, const glint_param_value *values,
                                    size_t value_count, glint_model **out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    glint_model_resolve_desc d = {.values = values, .value_count = value_count,
                                  .always_owned = 1};
    glint_model_resolved got;
    glint_result r = glint_model_resolve(spec, &d, &got, err);
    *out = got.owned;
    return r;
}

glint_result glint_model_parse(const char *spec, glint_model **out, glint_error *err)
{
    return glint_model_parse_with(spec, NULL, 0, out, err);
}
