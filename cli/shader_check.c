/* glint shader --check: each model's exported GLSL and HLSL run value by
 * value on lavapipe, its WGSL on WebGPU in Chromium (src/gpu/check.h),
 * printed as a table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/gpu/check.h"
#include "../src/table/table.h"
#include "cli.h"
#include "shader_check.h"

static const glint_column columns[] = {
    {"lang", GLINT_COLUMN_TEXT},         {"model", GLINT_COLUMN_TEXT},
    {"n", GLINT_COLUMN_NUMBER},          {"max_ulp", GLINT_COLUMN_NUMBER},
    {"max_abs", GLINT_COLUMN_NUMBER},    {"worst_c", GLINT_COLUMN_TEXT},
    {"worst_c_bits", GLINT_COLUMN_TEXT}, {"shader", GLINT_COLUMN_TEXT},
    {"glint_f32", GLINT_COLUMN_TEXT},    {"bound_ulp", GLINT_COLUMN_NUMBER},
    {"worst_use", GLINT_COLUMN_NUMBER},  {"over", GLINT_COLUMN_NUMBER},
    {"domain", GLINT_COLUMN_TEXT},       {"pass", GLINT_COLUMN_TEXT},
};

static unsigned bits_of(float f)
{
    unsigned b;
    memcpy(&b, &f, sizeof b);
    return b;
}

/* "ok", or the rules that did not hold. */
static void domain_text(const glint_shader_check_row *row, char *buf, size_t size)
{
    if (row->nan_ok && row->negative_ok && row->above_ok) {
        snprintf(buf, size, "ok");
        return;
    }
    snprintf(buf, size, "%s%s%s", row->nan_ok ? "" : "NaN-lost ",
             row->negative_ok ? "" : "c<0-wrong ", row->above_ok ? "" : "c>1-wrong ");
    buf[strlen(buf) - 1] = '\0';
}

static int fill(glint_table *t, glint_table_format format, const glint_shader_check_report *r,
                const glint_shader_check_request *rq)
{
    int bad = 0;
    for (size_t k = 0; k < r->row_count; k++) {
        const glint_shader_check_row *row = &r->rows[k];
        char dom[32];
        domain_text(row, dom, sizeof dom);
        glint_shader_lang lang = rq->langs[row->lang];
        bad |= glint_table_cell(t, "%s", lang == GLINT_SHADER_HLSL   ? "hlsl"
                                         : lang == GLINT_SHADER_WGSL ? "wgsl"
                                                                     : "glsl");
        bad |= glint_table_cell(t, "%s", rq->models[row->model]->name);
        bad |= glint_table_number(t, format, row->n);
        bad |= glint_table_number(t, format, row->max_ulp);
        bad |= glint_table_cell(t, "%.3g", row->max_abs);
        bad |= glint_table_cell(t, "%.9g", (double)row->worst_c);
        bad |= glint_table_cell(t, "0x%08x", bits_of(row->worst_c));
        bad |= glint_table_cell(t, "%.9g", (double)row->got);
        bad |= glint_table_cell(t, "%.9g", (double)row->want);
        bad |= glint_table_number(t, format, row->bound_ulp);
        bad |= glint_table_cell(t, "%.3g", row->worst_use);
        bad |= glint_table_number(t, format, (double)row->over);
        bad |= glint_table_cell(t, "%s", dom);
        bad |= glint_table_cell(t, "%s", row->pass ? "pass" : "FAIL");
    }
    return bad;
}

int cli_shader_check(const cli_command *cmd, cli_models *models, const int *langs,
                     size_t lang_count, glint_table_format format, unsigned stride)
{
    int status;
    glint_shader_lang chosen[3];
    size_t chosen_count = 0;
    for (size_t l = 0; l < lang_count; l++) {
        if (langs[l] == GLINT_SHADER_GLSL_ES)
            return cli_usage_error(cmd, "--check runs glsl, hlsl and wgsl (the function is the "
                                        "same text in glsl-es as in glsl)");
        int seen = 0;
        for (size_t k = 0; k < chosen_count; k++)
            seen |= chosen[k] == (glint_shader_lang)langs[l];
        if (!seen && chosen_count < 3)
            chosen[chosen_count++] = (glint_shader_lang)langs[l];
    }
    if (chosen_count == 0) {
        chosen[chosen_count++] = GLINT_SHADER_GLSL;
        chosen[chosen_count++] = GLINT_SHADER_HLSL;
        chosen[chosen_count++] = GLINT_SHADER_WGSL;
    }
    if ((status = cli_models_resolve(cmd, models, 1, 1)) != 0)
        return status;
    char why[400];
    for (size_t l = 0; l < chosen_count; l++)
        if (!glint_shader_check_available(chosen[l], why, sizeof why))
            return cli_fail(cmd, "--check: %s", why);
    int web = 0, vulkan = 0;
    for (size_t l = 0; l < chosen_count; l++)
        *(chosen[l] == GLINT_SHADER_WGSL ? &web : &vulkan) = 1;
    cli_progress bar = {0};
    cli_progress_start(&bar,
                       web && vulkan ? "running on lavapipe and WebGPU"
                       : web         ? "running on WebGPU"
                                     : "running on lavapipe",
                       models->count);
    glint_shader_check_request rq = {.models = models->list,
                                     .model_count = models->count,
                                     .langs = chosen,
                                     .lang_count = chosen_count,
                                     .stride = stride,
                                     .progress = cli_progress_callback,
                                     .progress_ctx = &bar};
    glint_shader_check_report *r;
    glint_error err;
    glint_result rc = glint_shader_check(&rq, &r, &err);
    cli_progress_end(&bar);
    if (rc == GLINT_ERR_NO_MEMORY)
        return cli_fail(cmd, "out of memory");
    if (rc != GLINT_OK)
        return cli_fail(cmd, "--check: %s", err.message);
    glint_table t;
    glint_table_init(&t, columns, sizeof columns / sizeof columns[0]);
    int bad = fill(&t, format, r, &rq);
    if (format == GLINT_TABLE_ALIGNED) {
        if (vulkan)
            printf("# glsl, hlsl: %s, %zu values of c a row\n", r->driver[0],
                   r->rows[0].values);
        if (web)
            printf("# wgsl: %s, %zu values of c a row (no infinity or NaN: WGSL\n"
                   "# lets an implementation assume there is none)\n",
                   r->driver[1], r->rows[r->row_count - 1].values);
        printf("# c: every %uth float in [0, 1], and the edges; against glint's f32.\n"
               "# max_ulp: the largest distance in float bit patterns, at worst_c;\n"
               "# bound_ulp: the bound from the language's precision rules there;\n"
               "# worst_use: the largest error over its bound, of all c (over 1 fails);\n"
               "# domain: NaN gives NaN, c < 0 gives 0, c > 1 the value at 1; a NaN lost\n"
               "# does not fail (Vulkan and WGSL let a driver assume no NaN;\n"
               "# docs/SHADERS.md)\n",
               r->stride);
    }
    int failed = r->failed;
    glint_shader_check_free(r);
    status = cli_table_finish(cmd, &t, bad, format);
    if (status == CLI_EXIT_OK && failed) {
        fprintf(stderr, "glint %s: --check: %d of the rows failed\n", cmd->name, failed);
        return CLI_EXIT_FAIL;
    }
    return status;
}
