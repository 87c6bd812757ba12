/* glint shader: a model as GLSL, GLSL ES, HLSL or WGSL, generated from its
 * formula; or an integer form as C or Verilog. */
#include <stdlib.h>
#include <string.h>

#include "../src/shader/fixed_export.h"
#include "../src/shader/shader.h"
#include "cli.h"
#include "fixed.h"
#include "shader_check.h"

enum { OPT_LANG = 1, OPT_FULL, OPT_BARE, OPT_N, OPT_PIPELINED, OPT_CHECK, OPT_FORMAT, OPT_STRIDE };
enum { LANG_C_FIXED = 100, LANG_VERILOG };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "the model: a name ('glint models' lists them) or a formula"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_LANG, 0, "lang", CLI_LIST, "glsl|glsl-es|hlsl|wgsl|c-fixed|verilog",
     "the language: glsl (GLSL 4.50, the default), glsl-es (GLSL ES 3.00, for\n"
     "WebGL 2 and OpenGL ES 3), hlsl or wgsl (WebGPU); c-fixed (C99, integers\n"
     "only) or verilog (Verilog-2001) for the model's integer form"},
    CLI_FIXED_OPTION_ROW,
    {OPT_N, 'n', "exponent", CLI_VALUE, "N",
     "c-fixed and verilog: the n to build in, for the forms with a constant per n\n"
     "(lut256's table in C; a pow-trunc model whose a is defined in n); a whole\n"
     "number in [1, 4096]. The others take n at run time, or (a pow-trunc a that\n"
     "does not depend on n) are the same at every n"},
    {OPT_PIPELINED, 0, "pipelined", CLI_FLAG, NULL,
     "verilog: a pipelined module with a clock (clk), a result every cycle; its\n"
     "comment states the latency (glint models --fixed lists it)"},
    {OPT_FULL, 0, "full", CLI_FLAG, NULL,
     "a complete program with the inputs and lighting of glint render: GLSL's\n"
     "vertex shader, a line '// ---- fragment ----', then the fragment shader\n"
     "(in GLSL ES each starts with '#version 300 es' and declares highp);\n"
     "HLSL's vs_main and ps_main in one file; WGSL's vs_main (@vertex) and\n"
     "fs_main (@fragment) in one module, the inputs in one uniform buffer"},
    {OPT_BARE, 0, "bare", CLI_FLAG, NULL,
     "the function without glint's domain rules: c clamped into [0, 1] and the\n"
     "formula, nothing else (NaN and c < 0 give what the clamp and the formula\n"
     "make of them); what the rules cost is the difference. Not with --full"},
    {OPT_CHECK, 0, "check", CLI_FLAG, NULL,
     "run each model's function (default: every row of the table) in glsl,\n"
     "hlsl and wgsl (or the --lang given, repeatable), value by value, glsl and\n"
     "hlsl on lavapipe, wgsl on WebGPU in Chromium, and compare it with glint's\n"
     "f32 within a bound from the language's precision rules (docs/SHADERS.md);\n"
     "exit 1 if a row fails"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "table|csv|json|markdown",
     "--check: how to print its table (default: table)"},
    {OPT_STRIDE, 0, "stride", CLI_VALUE, "K",
     "--check: every K-th float bit pattern in [0, 1] (default 1024, about a\n"
     "million values; a whole number from 1 to 2^24)"},
    {0},
};

static const cli_choice langs[] = {
    {"glsl", GLINT_SHADER_GLSL}, {"glsl-es", GLINT_SHADER_GLSL_ES}, {"hlsl", GLINT_SHADER_HLSL},
    {"wgsl", GLINT_SHADER_WGSL}, {"c-fixed", LANG_C_FIXED},         {"verilog", LANG_VERILOG},
    {NULL, 0},
};

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    int lang = GLINT_SHADER_GLSL;
    int full = 0, bare = 0, pipelined = 0, status;
    const char *n_text = NULL;
    char n_opt[48] = "";
    char fixed_opt[48] = "";
    cli_fixed fx = {0};
    int check = 0, check_langs[8];
    size_t lang_count = 0;
    glint_table_format format = GLINT_TABLE_ALIGNED;
    char format_opt[48] = "", stride_opt[48] = "";
    char lang_given[2][96] = {"", ""}; /* the first two --lang, as written */
    double stride = 0;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_LANG:
            if ((status = cli_parse_choice(cmd, m.name, m.value, "language", langs, &lang)) != 0)
                return status;
            if (lang_count < sizeof check_langs / sizeof check_langs[0])
                check_langs[lang_count] = lang;
            if (lang_count < 2)
                snprintf(lang_given[lang_count], sizeof lang_given[0], "%s %s", m.name, m.value);
            lang_count++;
            break;
        case OPT_CHECK: check = 1; break;
        case OPT_FORMAT:
            if ((status = cli_parse_format(cmd, m.name, m.value, &format)) != 0)
                return status;
            snprintf(format_opt, sizeof format_opt, "%s", m.name);
            break;
        case OPT_STRIDE:
            if ((status = cli_parse_number(cmd, m.name, m.value, &stride)) != 0)
                return status;
            if (stride != (double)(unsigned)stride || stride < 1 || stride > 16777216)
                return cli_usage_error(cmd, "%s %s: a whole number from 1 to 16777216", m.name,
                                       m.value);
            snprintf(stride_opt, sizeof stride_opt, "%s", m.name);
            break;
        case OPT_FULL: full = 1; break;
        case OPT_BARE: bare = 1; break;
        case OPT_N:
            n_text = m.value;
            snprintf(n_opt, sizeof n_opt, "%s", m.name);
            break;
        case OPT_PIPELINED: pipelined = 1; break;
        case CLI_OPT_FIXED:
            if ((status = cli_fixed_take(cmd, &fx, &m)) != 0)
                return status;
            snprintf(fixed_opt, sizeof fixed_opt, "%s", m.name);
            break;
        }
    }
    if (check) {
        if (full || bare || n_text || fx.on || pipelined)
            return cli_usage_error(cmd, "--check runs the function: not with --full, --bare, "
                                        "-n, --fixed or --pipelined");
        if (lang_count > sizeof check_langs / sizeof check_langs[0])
            return cli_usage_error(cmd, "--lang given %zu times", lang_count);
        return cli_shader_check(cmd, models, check_langs, lang_count, format,
                                (unsigned)stride);
    }
    if (format_opt[0] || stride_opt[0])
        return cli_usage_error(cmd, "%s is for --check", format_opt[0] ? format_opt : stride_opt);
    if (lang_count > 1) /* repeatable for --check only: the parser's words for a value */
        return cli_usage_error(cmd, "%s: --lang was given already (%s): it takes one value",
                               lang_given[1], lang_given[0]);
    int integer = lang == LANG_C_FIXED || lang == LANG_VERILOG;
    if (!integer && fx.on)
        return cli_usage_error(cmd, "%s is for --lang c-fixed or verilog", fixed_opt);
    if (!integer && n_text)
        return cli_usage_error(cmd, "%s is for --lang c-fixed or verilog", n_opt);
    if (pipelined && lang != LANG_VERILOG)
        return cli_usage_error(cmd, "--pipelined is for --lang verilog");
    if (integer && full)
        return cli_usage_error(cmd, "--full is for glsl, glsl-es, hlsl and wgsl");
    if (integer && bare)
        return cli_usage_error(cmd, "--bare is for glsl, glsl-es, hlsl and wgsl");
    if (bare && full)
        return cli_usage_error(cmd, "--bare is the function alone: not with --full");
    if (models->spec_count == 0)
        return cli_usage_error(cmd, "missing -m MODEL");
    if (models->spec_count > 1)
        return cli_usage_error(cmd, "-m given %zu times: shader takes one model",
                               models->spec_count);
    char *src;
    glint_error err;
    if (integer) {
        if ((status = cli_fixed_resolve(cmd, models, &fx, 0)) != 0)
            return status;
        if (fx.count != 1)
            return cli_usage_error(cmd, "-m: shader takes one model");
        const glint_fixed_form *form = &fx.form[0];
        glint_fixed_lang fl = lang == LANG_C_FIXED ? GLINT_FIXED_LANG_C : GLINT_FIXED_LANG_VERILOG;
        const char *lang_name = lang == LANG_C_FIXED ? "c-fixed" : "verilog";
        char label[96];
        glint_fixed_form_label(form, label, sizeof label);
        int needs_n = glint_fixed_export_needs_n(form, fl);
        uint32_t n = 0;
        if (needs_n && !n_text)
            return cli_usage_error(cmd,
                                   "-n N missing: %s in %s has a constant per n (%s); give "
                                   "the n to build in",
                                   label, lang_name,
                                   form->kind == GLINT_FIXED_LUT256 ? "its table" : "its A");
        if (!needs_n && n_text && !glint_fixed_form_uses_exponent(form))
            return cli_usage_error(cmd,
                                   "%s %s: %s is the same at every n (its a does not depend "
                                   "on n); -n is for the forms with a constant per n",
                                   n_opt, n_text, label);
        if (!needs_n && n_text)
            return cli_usage_error(cmd,
                                   "%s %s: %s in %s takes n at run time%s; -n is for the "
                                   "forms with a constant per n",
                                   n_opt, n_text, label, lang_name,
                                   form->kind == GLINT_FIXED_LUT256
                                       ? " (the table is a memory outside the module)"
                                       : "");
        if (n_text) {
            double v;
            glint_q16_lobe probe;
            if ((status = cli_parse_number(cmd, n_opt, n_text, &v)) != 0 ||
                (status = cli_fixed_exponent(cmd, n_opt, v, &n)) != 0)
                return status;
            /* an a defined in n, out of range at this n */
            if (glint_q16_lobe_prepare(form, n, &probe, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s %s: %s", n_opt, n_text, err.message);
        }
        if (glint_fixed_export(form, fl, pipelined, n, &src, &err) != GLINT_OK)
            return cli_fail(cmd, "%s", err.message);
        fputs(src, stdout);
        free(src);
        return CLI_EXIT_OK;
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    char *notes;
    const glint_model *model = cli_models_single(models, NULL);
    if (glint_shader_emit_noted(model, (glint_shader_lang)lang, full, &src, &notes, &err) !=
        GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    if (bare) { /* the same notes: the formula is the same */
        free(src);
        if (glint_shader_emit_bare(model, (glint_shader_lang)lang, &src, &err) != GLINT_OK) {
            free(notes);
            return cli_fail(cmd, "%s", err.message);
        }
    }
    /* each line "MODEL: what" */
    for (const char *line = notes; line && *line;) {
        const char *end = strchr(line, '\n');
        int len = end ? (int)(end - line) : (int)strlen(line);
        fprintf(stderr, "glint %s: warning: %.*s\n", cmd->name, len, line);
        line += len + (end != NULL);
    }
    free(notes);
    fputs(src, stdout);
    free(src);
    return CLI_EXIT_OK;
}

const cli_command cli_cmd_shader = {
    .name = "shader",
    .summary = "a model as shader source (GLSL, HLSL, WGSL), or its integer form as C or Verilog",
    .synopsis = "-m MODEL [--param NAME=V]... [--lang LANG] [--full | --bare]\n"
                "    [--fixed q16|q16-newton] [-n N] [--pipelined]\n"
                "    | --check [-m MODEL]... [--lang glsl|hlsl|wgsl]... [--format F] [--stride K]",
    .description =
        "Prints the model as a shader function, float glint_NAME(float c, float n),\n"
        "generated from its formula (for the table's rows, the form glint computes,\n"
        "without cancellation), with glint's domain rules (NaN gives NaN, c < 0 gives\n"
        "0, c > 1 counts as 1) as selects, not branches: where the formula carries a\n"
        "NaN c through (its value is NaN whenever c is), c > 1 counts as 1 before it\n"
        "and c < 0 gives 0 after it; else c is clamped into [0, 1] before it and NaN\n"
        "and c < 0 are tested after it. --bare leaves out all but the clamp. min, max\n"
        "and clamp in a formula are glint's (min(a, b) is a < b ? a : b: b where either\n"
        "is NaN), as selects, since the languages' own leave NaN undefined. Parameters\n"
        "become constants, or locals where they are defined in n. GLSL and GLSL ES get\n"
        "the same function (an ES fragment shader declares its default float precision\n"
        "before it). WGSL (WebGPU) gets fn glint_NAME(c: f32, n: f32) -> f32, the\n"
        "same tree with f32 literals and select(f, t, cond) for ?:; WGSL lets an\n"
        "implementation assume no NaN or infinity, so for finite c the rules c < 0\n"
        "and c > 1 hold, and the NaN test (c != c) may be folded away. With --full, a\n"
        "complete Blinn/Phong program with the same inputs and lighting as glint\n"
        "render; in GLSL ES, the program WebGL 2 takes. The\n"
        "languages' pow is undefined for a negative base: a whole power known here (a\n"
        "number, or made of numbers and parameters that are numbers) of a base that can\n"
        "be negative is the power of its magnitude with the base's sign, as glint\n"
        "computes it; any other pow() of such a base is warned of on stderr, naming the\n"
        "model and the sub-expression, as is a constant float cannot hold (exit 0 all\n"
        "the same).\n"
        "\n"
        "With --lang c-fixed or verilog, the model's integer form (glint/fixed.h; -m\n"
        "schlick, schlick-mod, schlick2, lyon, pow-trunc, lut256 or lut256:W), bit for\n"
        "bit what glint_q16_lobe_eval computes: c and the result in Q0.16, n a whole number\n"
        "in [1, 4096], rounded to nearest. --fixed q16 (the default) divides once;\n"
        "q16-newton has no division (a 256-entry reciprocal table and one Newton\n"
        "step). c-fixed is one C99 function using <stdint.h> alone, no floating\n"
        "point. verilog is a synthesisable Verilog-2001 module: c (17 bits, > 65536\n"
        "saturates), n (13 bits, 0 counts as 1, > 4096 as 4096), q (17 bits); its\n"
        "divider is a restoring division; lut256's table is a memory outside the\n"
        "module (it puts out the address and takes the entry). Combinational, or\n"
        "with --pipelined a result every clock, the latency in its comment.\n"
        "\n"
        "With --check, each model's function runs as a compute shader: GLSL (through\n"
        "glslang's SPIR-V) and HLSL (glslang's HLSL front end) on lavapipe, Mesa's\n"
        "Vulkan driver for the CPU (GLINT_LAVAPIPE_DRIVER=FILE names its driver\n"
        "file); WGSL on WebGPU in a headless Chromium on SwiftShader, its CPU\n"
        "WebGPU (GLINT_CHROMIUM=PATH names the browser), over a dense set of c in\n"
        "[0, 1] and the domain's edges (-0, negatives, denormals, 1, above 1, and\n"
        "but for WGSL infinities and NaN) at n = 1, 10, 100 and 1000. Each result is\n"
        "compared with glint's f32 against a bound derived from the language's\n"
        "precision rules (Vulkan's, WGSL's) through the formula (docs/SHADERS.md),\n"
        "and the domain rules are checked exactly; a table per language, model and\n"
        "n: the largest error in ULP and absolute, the worst c and its bits, the\n"
        "bound there, pass or FAIL. Exit 1 when a row fails, or lavapipe or Chromium\n"
        "is missing.",
    .options = options,
    .run_models = run_with,
};
