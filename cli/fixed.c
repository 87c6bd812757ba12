/* --fixed and the integer forms of -m (cli/fixed.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fixed.h"

int cli_fixed_take(const cli_command *cmd, cli_fixed *fx, const cli_match *m)
{
    glint_error err;
    if (glint_fixed_format_parse(m->value, &fx->divider, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s: %s", m->name, err.message);
    fx->on = 1;
    return 0;
}

static int add_form(const cli_command *cmd, cli_models *models, cli_fixed *fx,
                    const glint_fixed_form *form, const glint_model *source)
{
    if (fx->count == CLI_MAX_MODELS)
        return cli_usage_error(cmd, "more than %d models", CLI_MAX_MODELS);
    glint_model *made;
    glint_error err;
    if (glint_model_fixed(form, &made, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s", err.message);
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
                                      "lut256",  "lut256:12"};
    /* lut256 names are not models: set them aside, resolve the rest, then
     * put the forms back in the order given. */
    int is_lut[CLI_MAX_MODELS] = {0};
    glint_fixed_form lut[CLI_MAX_MODELS];
    size_t specs = models->spec_count, kept = 0;
    int status;
    glint_error err;
    const char *text[CLI_MAX_MODELS];
    char opt[CLI_MAX_MODELS][48];
    for (size_t i = 0; i < specs; i++) {
        text[i] = models->spec[i].text;
        memcpy(opt[i], models->spec[i].opt, sizeof opt[i]);
        glint_result r = glint_fixed_lut_parse(text[i], &lut[i], &err);
        if (r == GLINT_OK) {
            is_lut[i] = 1;
            continue;
        }
        if (r != GLINT_ERR_UNKNOWN_MODEL)
            return cli_usage_error(cmd, "%s %s: %s", opt[i], text[i], err.message);
        models->spec[kept++] = models->spec[i];
    }
    models->spec_count = kept;
    if (defaults && specs == 0) {
        for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
            models->spec[i].text = all[i];
            snprintf(models->spec[i].opt, sizeof models->spec[i].opt, "-m");
        }
        models->spec_count = sizeof all / sizeof all[0];
        return cli_fixed_resolve(cmd, models, fx, 0);
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    size_t next_model = 0;
    for (size_t i = 0; i < specs; i++) {
        if (is_lut[i]) {
            if ((status = add_form(cmd, models, fx, &lut[i], NULL)) != 0)
                return status;
            continue;
        }
        if (next_model >= models->count)
            continue; /* a repeat, dropped by cli_models_resolve */
        const glint_model *src = models->list[next_model++];
        glint_fixed_form form;
        if (glint_fixed_form_of(src, fx->divider, &form, &err) != GLINT_OK)
            return cli_usage_error(cmd, "%s %s: %s", opt[i], text[i], err.message);
        if ((status = add_form(cmd, models, fx, &form, src)) != 0)
            return status;
    }
    return 0;
}

int cli_fixed_exponent(const cli_command *cmd, const char *opt, double n, uint32_t *out)
{
    if (!(n >= GLINT_FIXED_MIN_EXPONENT && n <= GLINT_FIXED_MAX_EXPONENT) || n != floor(n))
        return cli_usage_error(cmd, "%s %.9g: the integer forms take a whole n in [%u, %u]", opt,
                               n, GLINT_FIXED_MIN_EXPONENT, GLINT_FIXED_MAX_EXPONENT);
    *out = (uint32_t)n;
    return 0;
}
