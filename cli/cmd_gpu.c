/* glint gpu: what each lobe costs on AMD GPUs, as RADV's compiler reports
 * it (src/gpu; the method is docs/GPU.md's). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/gpu/gpu.h"
#include "cli.h"

enum { OPT_TARGET = 1, OPT_FORMAT, OPT_ISA, OPT_NO_PROGRAM };

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model (repeat for more): a name ('glint models' lists them) or a formula;\n"
     "default: the table's rows"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_TARGET, 't', "target", CLI_LIST, "T",
     "an AMD family (repeat for more): polaris10 (gcn4), vega10 (gcn5), navi10\n"
     "(rdna1), navi21 (rdna2), gfx1100 (rdna3), or another family Mesa knows\n"
     "(polaris11, polaris12, vega12, vega20, raven, navi12, navi14, navi22,\n"
     "navi23, navi24, gfx1101, gfx1102); an ISA name such as gfx1030 is its first\n"
     "family. Default: the five generations"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "table|csv|json|markdown",
     "how to print the table (default: table); json is one object with the\n"
     "driver, the targets and their wave size, and a row per model and target\n"
     "(docs/GPU.md has its schema)"},
    {OPT_ISA, 0, "isa", CLI_FLAG, NULL,
     "print the machine code of one model's exported function (one -m) on one\n"
     "target (default navi21) instead: one evaluation per lane, in the harness\n"
     "that loads c and stores the result"},
    {OPT_NO_PROGRAM, 0, "no-program", CLI_FLAG, NULL,
     "leave out the whole --full fragment program (its columns empty): faster"},
    {0},
};

typedef struct gpu_progress {
    cli_progress bar;
} gpu_progress;

static void on_progress(size_t done, size_t total, void *ctx)
{
    gpu_progress *p = ctx;
    if (done == 0 || !p->bar.total)
        cli_progress_start(&p->bar, "compiling", total);
    cli_progress_update(&p->bar, done);
}

static double ratio(double a, double b)
{
    return b > 0 ? a / b : NAN;
}

static const glint_column columns[] = {
    {"model", GLINT_COLUMN_TEXT},          {"target", GLINT_COLUMN_TEXT},
    {"generation", GLINT_COLUMN_TEXT},     {"valu", GLINT_COLUMN_NUMBER},
    {"transcendental", GLINT_COLUMN_NUMBER}, {"salu", GLINT_COLUMN_NUMBER},
    {"branches", GLINT_COLUMN_NUMBER},     {"vgprs", GLINT_COLUMN_NUMBER},
    {"sgprs", GLINT_COLUMN_NUMBER},        {"code_bytes", GLINT_COLUMN_NUMBER},
    {"latency", GLINT_COLUMN_NUMBER},      {"inverse_throughput", GLINT_COLUMN_NUMBER},
    {"relative_to_phong", GLINT_COLUMN_NUMBER}, {"bare_valu", GLINT_COLUMN_NUMBER},
    {"bare_inverse_throughput", GLINT_COLUMN_NUMBER}, {"domain_rules_valu", GLINT_COLUMN_NUMBER},
    {"spirv_instructions", GLINT_COLUMN_NUMBER}, {"spirv_ext", GLINT_COLUMN_TEXT},
    {"program_valu", GLINT_COLUMN_NUMBER}, {"program_saves_valu", GLINT_COLUMN_NUMBER},
};

/* The aligned table, for people: the columns that answer "is it cheaper
 * than pow, and what do the rules cost"; CSV, JSON and Markdown have them all. */
static const glint_column compact_columns[] = {
    {"model", GLINT_COLUMN_TEXT},           {"target", GLINT_COLUMN_TEXT},
    {"valu", GLINT_COLUMN_NUMBER},          {"trans", GLINT_COLUMN_NUMBER},
    {"salu", GLINT_COLUMN_NUMBER},          {"branches", GLINT_COLUMN_NUMBER},
    {"vgprs", GLINT_COLUMN_NUMBER},         {"bytes", GLINT_COLUMN_NUMBER},
    {"inv_throughput", GLINT_COLUMN_NUMBER}, {"vs_phong", GLINT_COLUMN_NUMBER},
    {"bare_valu", GLINT_COLUMN_NUMBER},     {"rules_valu", GLINT_COLUMN_NUMBER},
    {"spirv_ext", GLINT_COLUMN_TEXT},       {"program_valu", GLINT_COLUMN_NUMBER},
    {"saves", GLINT_COLUMN_NUMBER},
};

static int fill_table(glint_table *t, const glint_gpu_report *r, const glint_model *const *models,
                      glint_table_format format)
{
    int bad = 0, all = format != GLINT_TABLE_ALIGNED;
    for (size_t i = 0; i < r->model_count; i++)
        for (size_t k = 0; k < r->target_count; k++) {
            const glint_gpu_cost *c = &r->cost[i * r->target_count + k];
            const glint_gpu_cost *ph = &r->reference[k];
            const glint_gpu_target *tg = glint_gpu_target_at((size_t)r->targets[k]);
            const glint_gpu_counts *e = &c->exported;
            bad |= glint_table_cell(t, "%s", models[i]->name);
            bad |= glint_table_cell(t, "%s", tg->name);
            if (all)
                bad |= glint_table_cell(t, "%s", tg->generation);
            bad |= glint_table_number(t, format, e->valu);
            bad |= glint_table_number(t, format, e->trans);
            bad |= glint_table_number(t, format, e->salu);
            bad |= glint_table_number(t, format, e->branches);
            bad |= glint_table_number(t, format, e->vgprs);
            if (all)
                bad |= glint_table_number(t, format, e->sgprs);
            bad |= glint_table_number(t, format, e->code_bytes);
            if (all)
                bad |= glint_table_number(t, format, e->latency);
            bad |= glint_table_number(t, format, e->throughput);
            bad |= glint_table_number(t, format, ratio(e->throughput, ph->exported.throughput));
            bad |= glint_table_number(t, format, c->bare.valu);
            if (all)
                bad |= glint_table_number(t, format, c->bare.throughput);
            bad |= glint_table_number(t, format, e->valu - c->bare.valu);
            if (all)
                bad |= glint_table_number(t, format, c->spirv_exported.instructions);
            bad |= glint_table_cell(t, "%s", c->spirv_exported.ext_text);
            bad |= glint_table_number(t, format, c->program_valu);
            bad |= glint_table_number(t, format, ph->program_valu - c->program_valu);
        }
    return bad;
}

static void json_counts(const glint_gpu_counts *c, FILE *to)
{
    char b[9][40];
    glint_format_g9(b[0], sizeof b[0], c->valu);
    glint_format_g9(b[1], sizeof b[1], c->trans);
    glint_format_g9(b[2], sizeof b[2], c->salu);
    glint_format_g9(b[3], sizeof b[3], c->branches);
    glint_format_g9(b[4], sizeof b[4], c->code_bytes);
    glint_format_g9(b[5], sizeof b[5], c->latency);
    glint_format_g9(b[6], sizeof b[6], c->throughput);
    fprintf(to,
            "{\"valu\": %s, \"transcendental\": %s, \"salu\": %s, \"branches\": %s, "
            "\"code_bytes\": %s, \"latency\": %s, \"inverse_throughput\": %s, \"vgprs\": %d, "
            "\"sgprs\": %d}",
            b[0], b[1], b[2], b[3], b[4], b[5], b[6], c->vgprs, c->sgprs);
}

static void json_spirv(const glint_gpu_spirv *s, FILE *to)
{
    char a[40], b[40];
    glint_format_g9(a, sizeof a, s->instructions);
    glint_format_g9(b, sizeof b, s->ext_calls);
    fprintf(to, "{\"instructions\": %s, \"ext_calls\": %s, \"ext\": ", a, b);
    glint_json_string(s->ext_text, to);
    fputc('}', to);
}

static void json_number(double v, FILE *to)
{
    char b[40];
    if (isnan(v)) {
        fputs("null", to);
        return;
    }
    glint_format_g9(b, sizeof b, v);
    fputs(b, to);
}

static void print_json(const glint_gpu_report *r, const glint_model *const *models, FILE *to)
{
    fputs("{\n  \"schema\": \"glint-gpu-1\",\n  \"driver\": ", to);
    glint_json_string(r->driver, to);
    fprintf(to, ",\n  \"evaluations_per_lane\": %d,\n  \"baseline\": \"clamp(c, 0.0, 1.0)\",\n"
                "  \"targets\": [",
            r->evaluations);
    for (size_t k = 0; k < r->target_count; k++) {
        const glint_gpu_target *tg = glint_gpu_target_at((size_t)r->targets[k]);
        fprintf(to, "%s\n    {\"name\": \"%s\", \"generation\": \"%s\", \"isa\": \"%s\", "
                    "\"wave_size\": %u}",
                k ? "," : "", tg->name, tg->generation, tg->isa, r->wave_size[k]);
    }
    fputs("\n  ],\n  \"rows\": [", to);
    for (size_t i = 0; i < r->model_count; i++)
        for (size_t k = 0; k < r->target_count; k++) {
            const glint_gpu_cost *c = &r->cost[i * r->target_count + k];
            const glint_gpu_cost *ph = &r->reference[k];
            const glint_gpu_target *tg = glint_gpu_target_at((size_t)r->targets[k]);
            fprintf(to, "%s\n    {\"model\": ", i || k ? "," : "");
            glint_json_string(models[i]->name, to);
            fputs(", \"formula\": ", to);
            glint_json_string(models[i]->formula, to);
            fprintf(to, ", \"target\": \"%s\", \"carries_nan\": %s,\n     \"exported\": ", tg->name,
                    c->carries_nan ? "true" : "false");
            json_counts(&c->exported, to);
            fputs(",\n     \"bare\": ", to);
            json_counts(&c->bare, to);
            fputs(",\n     \"domain_rules_valu\": ", to);
            json_number(c->exported.valu - c->bare.valu, to);
            fputs(", \"relative_to_phong\": ", to);
            json_number(ratio(c->exported.throughput, ph->exported.throughput), to);
            fputs(",\n     \"spirv\": {\"exported\": ", to);
            json_spirv(&c->spirv_exported, to);
            fputs(", \"bare\": ", to);
            json_spirv(&c->spirv_bare, to);
            fputs("},\n     \"program\": {\"valu\": ", to);
            json_number(c->program_valu, to);
            fputs(", \"instructions\": ", to);
            json_number(c->program_instructions, to);
            fputs(", \"saves_valu_vs_phong\": ", to);
            json_number(ph->program_valu - c->program_valu, to);
            fputs("}}", to);
        }
    fputs("\n  ]\n}\n", to);
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    glint_table_format format = GLINT_TABLE_ALIGNED;
    int isa = 0, program = 1, status;
    int targets[64];
    size_t target_count = 0;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_FORMAT:
            if ((status = cli_parse_format(cmd, m.name, m.value, &format)) != 0)
                return status;
            break;
        case OPT_ISA: isa = 1; break;
        case OPT_NO_PROGRAM: program = 0; break;
        case OPT_TARGET: {
            int t = glint_gpu_target_find(m.value);
            if (t < 0) {
                char names[600];
                glint_gpu_target_names(names, sizeof names);
                return cli_usage_error(cmd, "%s: unknown target '%s' (known: %s)", m.name,
                                       m.value, names);
            }
            for (size_t k = 0; k < target_count; k++)
                if (targets[k] == t)
                    return cli_usage_error(cmd, "%s %s: %s is given twice", m.name, m.value,
                                           glint_gpu_target_at((size_t)t)->name);
            if (target_count == sizeof targets / sizeof targets[0])
                return cli_usage_error(cmd, "%s: too many targets", m.name);
            targets[target_count++] = t;
            break;
        }
        }
    }
    if (isa) {
        if (models->spec_count != 1)
            return cli_usage_error(cmd, "--isa takes one -m MODEL (given %zu)", models->spec_count);
        if (target_count > 1)
            return cli_usage_error(cmd, "--isa takes one --target (given %zu)", target_count);
        if (target_count == 0)
            targets[target_count++] = glint_gpu_target_find("navi21");
    }
    if (target_count == 0)
        for (size_t k = 0; k < glint_gpu_default_target_count(); k++)
            targets[target_count++] = (int)k;
    if ((status = cli_models_resolve(cmd, models, 1, 1)) != 0)
        return status;
    char why[400];
    if (!glint_gpu_available(why, sizeof why))
        return cli_fail(cmd, "%s", why);
    glint_gpu_request rq = {.models = models->list,
                            .model_count = models->count,
                            .targets = targets,
                            .target_count = target_count,
                            .program = program && !isa,
                            .want_isa = isa};
    gpu_progress prog = {0};
    rq.progress = on_progress;
    rq.progress_ctx = &prog;
    glint_gpu_report *r;
    glint_error err;
    glint_result rc = glint_gpu_measure(&rq, &r, &err);
    cli_progress_end(&prog.bar);
    if (rc == GLINT_ERR_NO_MEMORY)
        return cli_fail(cmd, "out of memory");
    if (rc != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    if (isa) {
        const glint_gpu_target *tg = glint_gpu_target_at((size_t)targets[0]);
        const glint_gpu_counts *e = &r->cost[0].exported;
        printf("; glint gpu --isa: %s (%s), the function glint shader exports\n"
               "; %s (%s, %s), %s, wave%u: one evaluation per lane, c loaded from a buffer,\n"
               "; n a push constant, the result stored\n"
               "; per evaluation (%d-evaluation harness minus the clamp(c, 0, 1) baseline):\n"
               ";   %.4g vector ALU (%.4g transcendental), %.4g scalar ALU, %.4g branches;\n"
               ";   the bare formula %.4g vector ALU; ACO's inverse throughput %.4g cycles\n",
               models->list[0]->name, models->list[0]->formula, tg->name, tg->generation,
               tg->isa, r->driver, r->wave_size[0], r->evaluations, e->valu, e->trans, e->salu,
               e->branches, r->cost[0].bare.valu, e->throughput);
        fputs(r->isa ? r->isa : "", stdout);
        glint_gpu_report_free(r);
        return CLI_EXIT_OK;
    }
    if (format == GLINT_TABLE_JSON) {
        print_json(r, models->list, stdout);
        glint_gpu_report_free(r);
        return CLI_EXIT_OK;
    }
    glint_table t;
    if (format == GLINT_TABLE_ALIGNED)
        glint_table_init(&t, compact_columns, sizeof compact_columns / sizeof compact_columns[0]);
    else
        glint_table_init(&t, columns, sizeof columns / sizeof columns[0]);
    int bad = fill_table(&t, r, models->list, format);
    if (format == GLINT_TABLE_ALIGNED)
        printf("# %s. Per evaluation of the lobe (%d per lane, minus the clamp(c, 0, 1)\n"
               "# baseline): vector and scalar ALU instructions, transcendental among them,\n"
               "# ACO's inverse throughput (cycles) and its ratio to phong's; rules_valu: what\n"
               "# the domain rules add to the bare formula; program_valu: the whole --full\n"
               "# fragment shader, and how many fewer than phong's it has (saves).\n"
               "# --format csv or json for every column (docs/GPU.md)\n",
               r->driver, r->evaluations);
    glint_gpu_report_free(r);
    return cli_table_finish(cmd, &t, bad, format);
}

const cli_command cli_cmd_gpu = {
    .name = "gpu",
    .summary = "what each lobe costs on AMD GPUs, as the driver's compiler (RADV) reports it",
    .synopsis = "[-m MODEL]... [--target T]... [--format table|csv|json|markdown]\n"
                "    | --isa -m MODEL [--target T]",
    .description =
        "Compiles each model's shader function (the one glint shader exports) for AMD\n"
        "GPUs that need not be present: Mesa's Vulkan driver RADV on its null device\n"
        "(RADV_FORCE_FAMILY) compiles with ACO, AMD's production compiler in Mesa,\n"
        "and reports its statistics and machine code. Per evaluation of the lobe:\n"
        "vector ALU instructions (of them transcendental: exp, log, rcp, rsq, sqrt,\n"
        "sin, cos), scalar ALU instructions, branches, registers (of a shader that\n"
        "evaluates once), code bytes, ACO's latency and inverse throughput estimates\n"
        "(cycles), and the inverse throughput relative to phong's on the same target;\n"
        "the bare formula on a clamped c beside it (domain_rules_valu: what glint's\n"
        "domain rules cost); the SPIR-V glslang gave the driver (instructions and\n"
        "GLSL.std.450 calls); and the whole --full fragment program (program_valu,\n"
        "and how many vector instructions fewer than phong's program it has).\n"
        "A figure is a difference of two straight-line harnesses, 16 independent\n"
        "evaluations per lane against the identity clamp(c, 0, 1), divided by 16\n"
        "(docs/GPU.md): work on n alone is done once and counts a sixteenth. Only\n"
        "AMD is measured: no other vendor's compiler runs without its hardware.\n"
        "Needs the Vulkan loader and Mesa's RADV driver (Debian libvulkan1,\n"
        "mesa-vulkan-drivers); a build without them says so and exits 1. The\n"
        "environment variable GLINT_VULKAN_DRIVER, when set, names the RADV driver\n"
        "file (radeon_icd.*.json) to use instead of the Vulkan loader's folders; set\n"
        "and empty, or naming a file that is not there, it leaves glint without a\n"
        "driver (as glint report then is: its section on a GPU says so).",
    .options = options,
    .run_models = run_with,
};
