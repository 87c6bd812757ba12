/* --fixed: the integer forms of the -m models. A minimal version of the
 * shared interface (cli/fixed.h), enough for render and compare. */
#include <string.h>

#include "fixed.h"

int cli_fixed_take(const cli_command *cmd, cli_fixed *fx, const cli_match *m)
{
    glint_error err;
    if (glint_fixed_format_parse(m->value, &fx->divider, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s %s: %s", m->name, m->value, err.message);
    fx->on = 1;
    return 0;
}

static int is_lut(const char *text)
{
    return strncmp(text, "lut256", 6) == 0 && (text[6] == '\0' || text[6] == ':');
}

static int add_form(const cli_command *cmd, cli_models *models, cli_fixed *fx,
                    const glint_fixed_form *form, const glint_model *source)
{
    if (fx->count == CLI_MAX_MODELS)
        return cli_usage_error(cmd, "more than %d models", CLI_MAX_MODELS);
    glint_model *made;
    glint_error err;
    if (glint_model_fixed(form, &made, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    int status = cli_models_adopt(cmd, models, made);
    if (status)
        return status;
    fx->form[fx->count] = *form;
    fx->model[fx->count] = made;
    fx->source[fx->count] = source;
    fx->count++;
    return 0;
}

int cli_fixed_resolve(const cli_command *cmd, cli_models *models, cli_fixed *fx, int defaults)
{
    static const char *const all[] = {"schlick", "schlick-mod", "schlick2", "lyon",
                                      "lut256", "lut256:12"};
    if (defaults && models->spec_count == 0)
        for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
            models->spec[i].text = all[i];
            snprintf(models->spec[i].opt, sizeof models->spec[i].opt, "-m");
            models->spec_count++;
        }
    /* the lut256 names are no models: set aside while the others resolve */
    size_t spec_count = models->spec_count, kept = 0;
    const char *text[CLI_MAX_MODELS];
    char opt[CLI_MAX_MODELS][48];
    for (size_t i = 0; i < spec_count; i++) {
        text[i] = models->spec[i].text;
        memcpy(opt[i], models->spec[i].opt, sizeof opt[i]);
        if (!is_lut(text[i]))
            models->spec[kept++] = models->spec[i];
    }
    models->spec_count = kept;
    int status = cli_models_resolve(cmd, models, 0, 1);
    if (status)
        return status;
    size_t next = 0;
    glint_error err;
    for (size_t i = 0; i < spec_count; i++) {
        glint_fixed_form form;
        const glint_model *source = NULL;
        if (is_lut(text[i])) {
            if (glint_fixed_lut_parse(text[i], &form, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s %s: %s", opt[i], text[i], err.message);
        } else {
            if (next >= models->count)
                continue; /* a repeat, shown once */
            source = models->list[next++];
            if (glint_fixed_form_of(source, fx->divider, &form, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s %s: %s", opt[i], text[i], err.message);
        }
        if ((status = add_form(cmd, models, fx, &form, source)) != 0)
            return status;
    }
    return 0;
}

int cli_fixed_exponent(const cli_command *cmd, const char *opt, double n, uint32_t *out)
{
    if (!(n >= GLINT_FIXED_MIN_EXPONENT && n <= GLINT_FIXED_MAX_EXPONENT) ||
        n != (double)(uint32_t)n)
        return cli_usage_error(cmd, "%s %g: the integer forms take a whole exponent from %u to %u",
                               opt, n, GLINT_FIXED_MIN_EXPONENT, GLINT_FIXED_MAX_EXPONENT);
    *out = (uint32_t)n;
    return 0;
}
