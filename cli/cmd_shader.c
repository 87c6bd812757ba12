/* glint shader: a model as GLSL, GLSL ES or HLSL, generated from its
 * formula. */
#include <stdlib.h>
#include <string.h>

#include "../src/shader/shader.h"
#include "cli.h"

enum { OPT_LANG = 1, OPT_FULL };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_VALUE, "MODEL",
     "the model: a name ('glint models' lists them) or a formula"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_LANG, 0, "lang", CLI_VALUE, "glsl|glsl-es|hlsl",
     "the language: glsl (GLSL 4.50, the default), glsl-es (GLSL ES 3.00, for\n"
     "WebGL 2 and OpenGL ES 3) or hlsl"},
    {OPT_FULL, 0, "full", CLI_FLAG, NULL,
     "a complete program with the inputs and lighting of glint render: GLSL's\n"
     "vertex shader, a line '// ---- fragment ----', then the fragment shader\n"
     "(in GLSL ES each starts with '#version 300 es' and declares highp);\n"
     "HLSL's vs_main and ps_main in one file"},
    {0},
};

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    glint_shader_lang lang = GLINT_SHADER_GLSL;
    int full = 0, status;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_LANG:
            if (strcmp(m.value, "glsl") == 0)
                lang = GLINT_SHADER_GLSL;
            else if (strcmp(m.value, "glsl-es") == 0)
                lang = GLINT_SHADER_GLSL_ES;
            else if (strcmp(m.value, "hlsl") == 0)
                lang = GLINT_SHADER_HLSL;
            else
                return cli_usage_error(cmd,
                                       "%s: unknown language '%s' (valid: glsl, glsl-es, hlsl)",
                                       m.name, m.value);
            break;
        case OPT_FULL: full = 1; break;
        }
    }
    if (models->spec_count == 0)
        return cli_usage_error(cmd, "missing -m MODEL");
    if (models->spec_count > 1)
        return cli_usage_error(cmd, "-m given %zu times: shader takes one model",
                               models->spec_count);
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    char *src;
    glint_error err;
    if (glint_shader_emit(cli_models_single(models, NULL), lang, full, &src, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    fputs(src, stdout);
    free(src);
    return CLI_EXIT_OK;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_models models = {0};
    int status = run_with(cmd, argc, argv, &models);
    cli_models_free(&models);
    return status;
}

const cli_command cli_cmd_shader = {
    .name = "shader",
    .summary = "a model as shader source (GLSL, GLSL ES or HLSL)",
    .synopsis = "-m MODEL [--param NAME=V]... [--lang glsl|glsl-es|hlsl] [--full]",
    .description =
        "Prints the model as a shader function, float glint_NAME(float c, float n),\n"
        "generated from its formula (for the table's rows, the form glint computes,\n"
        "without cancellation), with glint's domain rules (NaN gives NaN, c < 0\n"
        "gives 0, c > 1 counts as 1). Parameters become constants, or locals where\n"
        "they are defined in n. GLSL and GLSL ES get the same function (an ES\n"
        "fragment shader declares its default float precision before it). With\n"
        "--full, a complete Blinn/Phong program with the same inputs and lighting as\n"
        "glint render; in GLSL ES, the program WebGL 2 takes.",
    .options = options,
    .run = run,
};
