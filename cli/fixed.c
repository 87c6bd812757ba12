/* --fixed and the integer forms of the -m models (cli/fixed.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fixed.h"

int cli_fixed_take(const cli_command *cmd, cli_fixed *fx, const cli_match *m)
{
    glint_error err;
    if (glint_fixed_divider_parse(m->value, &fx->divider, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s: %s", m->name, err.message);
    fx->on = 1;
    return 0;
}

int cli_fixed_exponent(const cli_command *cmd, const char *opt, double n, uint32_t *out)
{
    char given[CLI_NUMBER_TEXT];
    if (!(n >= GLINT_FIXED_MIN_EXPONENT && n <= GLINT_FIXED_MAX_EXPONENT) || n != floor(n))
        return cli_usage_error(cmd, "%s %s: the integer forms take a whole exponent n from "
                               "%u to %u",
                               opt, cli_number_text(n, given, sizeof given),
                               GLINT_FIXED_MIN_EXPONENT, GLINT_FIXED_MAX_EXPONENT);
    *out = (uint32_t)n;
    return 0;
}

static int is_lut_name(const char *text)
{
    return strncmp(text, "lut256", 6) == 0 && (text[6] == '\0' || text[6] == ':');
}

/* One integer form, as a model the cli_models own; a form already in the
 * list (the same name) is shown once. */
static int add_form(const cli_command *cmd, cli_models *models, cli_fixed *fx,
                    const glint_fixed_form *form, const glint_model *source)
{
    glint_model *m;
    glint_error err;
    if (glint_model_fixed(form, &m, &err) != GLINT_OK) /* the message names the form */
        return cli_usage_error(cmd, "%s", err.message);
    for (size_t i = 0; i < fx->count; i++)
        if (strcmp(fx->model[i]->name, m->name) == 0) {
            glint_model_free(m);
            return 0;
        }
    if (fx->count == CLI_MAX_MODELS) {
        glint_model_free(m);
        return cli_usage_error(cmd, "more than %d integer forms", CLI_MAX_MODELS);
    }
    /* the tables have no float model's colour to share: one each */
    if (!source)
        m->color = glint_model_palette(models->palette_next++);
    int status = cli_models_adopt(cmd, models, m);
    if (status)
        return status;
    fx->form[fx->count] = *form;
    fx->model[fx->count] = m;
    fx->source[fx->count] = source;
    fx->count++;
    return 0;
}

int cli_fixed_resolve(const cli_command *cmd, cli_models *models, cli_fixed *fx, int defaults)
{
    static const char *const default_models[] = {"schlick", "schlick-mod", "schlick2", "lyon"};
    static const char *const default_tables[] = {"lut256", "lut256:12"};
    /* the tables are no models of the table: taken out of the specs, each
     * kept with how many model specs come before it, so that the order of
     * -m holds */
    glint_fixed_form lut[CLI_MAX_MODELS];
    size_t lut_at[CLI_MAX_MODELS], lut_count = 0, kept = 0;
    glint_error err;
    fx->count = 0;
    for (size_t i = 0; i < models->spec_count; i++) {
        const char *text = models->spec[i].text;
        if (!is_lut_name(text)) {
            models->spec[kept++] = models->spec[i];
            continue;
        }
        if (glint_fixed_lut_parse(text, &lut[lut_count], &err) != GLINT_OK)
            return cli_usage_error(cmd, "%s: %s", models->spec[i].opt, err.message);
        lut_at[lut_count++] = kept;
    }
    if (defaults && kept == 0 && lut_count == 0) {
        for (size_t i = 0; i < sizeof default_models / sizeof default_models[0]; i++) {
            models->spec[i].text = default_models[i];
            snprintf(models->spec[i].opt, sizeof models->spec[i].opt, "%s", "--fixed");
        }
        kept = sizeof default_models / sizeof default_models[0];
        for (size_t i = 0; i < sizeof default_tables / sizeof default_tables[0]; i++) {
            glint_fixed_lut_parse(default_tables[i], &lut[lut_count], NULL);
            lut_at[lut_count++] = kept;
        }
    }
    models->spec_count = kept;
    int status = cli_models_resolve(cmd, models, 0, 0);
    if (status)
        return status;
    /* a model asked for twice is in the list once: the tables after it
     * then come a place early, at worst */
    size_t next_lut = 0;
    for (size_t pos = 0; pos <= models->count; pos++) {
        for (; next_lut < lut_count && (lut_at[next_lut] <= pos || pos == models->count);
             next_lut++)
            if ((status = add_form(cmd, models, fx, &lut[next_lut], NULL)) != 0)
                return status;
        if (pos == models->count)
            break;
        const glint_model *src = models->list[pos];
        glint_fixed_form form;
        /* the format named only where the user gave it (shader --lang
         * verilog takes the integer forms without --fixed) */
        if (glint_fixed_form_of(src, fx->divider, &form, &err) != GLINT_OK) {
            if (fx->on)
                return cli_usage_error(cmd, "--fixed %s: %s",
                                       glint_fixed_divider_name(fx->divider), err.message);
            return cli_usage_error(cmd, "-m: %s", err.message);
        }
        /* lyon by its own name (a = n / 4 is its definition, evaluated per n) */
        if (form.kind == GLINT_FIXED_POW_TRUNC && !form.a_model)
            form.a_model = src;
        if ((status = add_form(cmd, models, fx, &form, src)) != 0)
            return status;
    }
    return 0;
}
