/* glint shader: a model as GLSL or HLSL, generated from the model table. */
#include <stdlib.h>
#include <string.h>

#include "../src/shader/shader.h"
#include "cli.h"

enum { OPT_MODEL = 1, OPT_LANG, OPT_FULL };

static const cli_option options[] = {
    {OPT_MODEL, 'm', "model", CLI_VALUE, "MODEL", "the model ('glint models' lists them)"},
    {OPT_LANG, 0, "lang", CLI_VALUE, "glsl|hlsl", "the language (default glsl: GLSL 4.50)"},
    {OPT_FULL, 0, "full", CLI_FLAG, NULL,
     "a complete program with the inputs and lighting of glint render: GLSL's\n"
     "vertex shader, a line '// ---- fragment ----', then the fragment shader;\n"
     "HLSL's vs_main and ps_main in one file"},
    {0},
};

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    const glint_model *model = NULL;
    glint_shader_lang lang = GLINT_SHADER_GLSL;
    int full = 0;
    cli_parser_init(&p, cmd, argc, argv);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_MODEL: {
            glint_error err;
            if (glint_model_lookup(m.value, &model, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s: %s", m.name, err.message);
            break;
        }
        case OPT_LANG:
            if (strcmp(m.value, "glsl") == 0)
                lang = GLINT_SHADER_GLSL;
            else if (strcmp(m.value, "hlsl") == 0)
                lang = GLINT_SHADER_HLSL;
            else
                return cli_usage_error(cmd, "%s: unknown language '%s' (valid: glsl, hlsl)", m.name,
                                       m.value);
            break;
        case OPT_FULL: full = 1; break;
        }
    }
    if (!model)
        return cli_usage_error(cmd, "missing -m MODEL");
    char *src;
    glint_error err;
    if (glint_shader_emit(model->id, lang, full, &src, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    fputs(src, stdout);
    free(src);
    return CLI_EXIT_OK;
}

const cli_command cli_cmd_shader = {
    .name = "shader",
    .summary = "a model as shader source (GLSL or HLSL)",
    .synopsis = "-m MODEL [--lang glsl|hlsl] [--full]",
    .description =
        "Prints the model as a shader function, float glint_NAME(float c, float n),\n"
        "generated from the model table's formula, with glint's domain rules (NaN\n"
        "gives NaN, c < 0 gives 0, c > 1 counts as 1). With --full, a complete\n"
        "Blinn/Phong program with the same inputs and lighting as glint render.",
    .options = options,
    .run = run,
};
