/* glint bench: the lobe batch functions against their peers, as ratios. */
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/bench/bench.h"
#include "cli.h"

enum { OPT_JSON = 1, OPT_QUICK, OPT_N, OPT_ONLY, OPT_SIZE };

static const cli_option options[] = {
    {OPT_JSON, 0, "json", CLI_FLAG, NULL, "one JSON object for tools instead of the tables"},
    {OPT_QUICK, 0, "quick", CLI_FLAG, NULL,
     "a run of seconds (a 4 Mi-float memory array, fewer repeats) instead of\n"
     "about a minute"},
    {OPT_N, 'n', "exponent", CLI_VALUE, "N", "the exponent the lobes run at (default 50)"},
    {OPT_SIZE, 0, "size", CLI_LIST, "WxH",
     "the renderer's image size (repeat for several, at most 4; default\n"
     "1920x1080 and 3840x2160); for scaling, the size its tables centre on"},
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to time besides the table's (repeat for several): a name or a\n"
     "formula, whose batch form is compiled and run over blocks"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_ONLY, 0, "only", CLI_VALUE, "PART",
     "lobe (the batch functions and their peers), render (the renderer\n"
     "against llvmpipe), scaling (the renderers' frame time against\n"
     "resolution and triangle count) or command (glint render as a new\n"
     "process against the sum of its parts); default lobe and render"},
    {0},
};

enum { PART_LOBE = 1, PART_RENDER = 2, PART_SCALING = 4, PART_COMMAND = 8 };

/* A JSON number, or null for NaN and infinities. */
static void json_number(const char *format, double v)
{
    if (isfinite(v))
        printf(format, v);
    else
        printf("null");
}

/* One renderer row's JSON members, without the object's braces. */
static void print_render_row(const glint_bench_render *r)
{
    printf("\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"triangles\": %zu, "
           "\"glint_ms\": ",
           r->scene, r->width, r->height, r->triangles);
    json_number("%.4g", r->glint_ms);
    printf(", \"glint_first_frame_ms\": ");
    json_number("%.4g", r->glint_first_ms);
    printf(", \"llvmpipe_ms\": ");
    json_number("%.4g", r->llvmpipe_ms);
    printf(", \"speedup\": ");
    json_number("%.4g", r->speedup);
    printf(", \"psnr_db\": ");
    json_number("%.4g", r->psnr_db);
}

/* ,\n "render": [...] */
static void print_render_json(const glint_bench_render *rows, size_t count)
{
    printf(",\n \"render\": [");
    for (size_t i = 0; i < count; i++) {
        const glint_bench_render *r = &rows[i];
        printf("%s\n  {", i ? "," : "");
        print_render_row(r);
        printf(", \"srgb_ms\": ");
        json_number("%.4g", r->srgb_ms);
        printf(", \"png_ms\": ");
        json_number("%.4g", r->png_ms);
        printf(", \"png_bytes\": %zu}", r->png_bytes);
    }
    printf("]");
}

/* A row's cells of its own: the first column's, or those after the times. */
typedef int (*row_cells)(glint_table *t, const glint_bench_render *r,
                         const glint_bench_render *first);

/* One table of the renderers' rows [from, to) under its title: each row's
 * first cell, its triangles and both renderers' times ("-" for llvmpipe's
 * where there is no peer), then the table's own cells. 0, or the exit
 * status when it could not be made. */
static int print_rows(const cli_command *cmd, const char *title, const glint_column *cols,
                      size_t col_count, const glint_bench_render *rows, size_t from, size_t to,
                      row_cells first_cell, row_cells own_cells)
{
    fputs(title, stdout);
    glint_table t;
    glint_table_init(&t, cols, col_count);
    int bad = 0;
    for (size_t i = from; i < to; i++) {
        const glint_bench_render *r = &rows[i];
        bad |= first_cell(&t, r, &rows[from]);
        bad |= glint_table_cell(&t, "%zu", r->triangles);
        bad |= glint_table_cell(&t, "%.1f", r->glint_ms);
        bad |= r->have_llvmpipe ? glint_table_cell(&t, "%.1f", r->llvmpipe_ms)
                                : glint_table_cell(&t, "-");
        bad |= r->have_llvmpipe ? glint_table_cell(&t, "%.2fx", r->speedup)
                                : glint_table_cell(&t, "-");
        bad |= own_cells(&t, r, &rows[from]);
    }
    return cli_table_finish(cmd, &t, bad, GLINT_TABLE_ALIGNED);
}

/* After the tables: why llvmpipe's columns are empty, when they are. */
static void peer_note(const glint_bench_render *rows, size_t count)
{
    if (count && !rows[0].have_llvmpipe)
        printf("(this build has no OpenGL peer: OSMesa was not found)\n");
}

static int scene_cell(glint_table *t, const glint_bench_render *r,
                      const glint_bench_render *first)
{
    (void)first;
    return glint_table_cell(t, "%s", r->scene);
}

/* the PSNR between the two renderers' images, then glint render's steps
 * after the frame */
static int render_cells(glint_table *t, const glint_bench_render *r,
                        const glint_bench_render *first)
{
    (void)first;
    int bad = r->have_llvmpipe ? glint_table_cell(t, "%.2f", r->psnr_db)
                               : glint_table_cell(t, "-");
    bad |= glint_table_cell(t, "%.1f", r->srgb_ms);
    bad |= glint_table_cell(t, "%.1f", r->png_ms);
    bad |= glint_table_cell(t, "%.0f", (double)r->png_bytes / 1024.0);
    return bad;
}

/* The renderer's tables, one a size; 0, or the exit status when one could
 * not be made. */
static int print_render_table(const cli_command *cmd, const glint_bench_render *rows,
                              size_t count)
{
    static const glint_column cols[] = {
        {"scene", GLINT_COLUMN_TEXT},         {"triangles", GLINT_COLUMN_NUMBER},
        {"glint ms", GLINT_COLUMN_NUMBER},    {"llvmpipe ms", GLINT_COLUMN_NUMBER},
        {"speedup", GLINT_COLUMN_NUMBER},     {"psnr_db", GLINT_COLUMN_NUMBER},
        {"srgb ms", GLINT_COLUMN_NUMBER},     {"png ms", GLINT_COLUMN_NUMBER},
        {"png KiB", GLINT_COLUMN_NUMBER},
    };
    for (size_t start = 0; start < count; start += GLINT_BENCH_RENDER_SCENES) {
        char title[256];
        snprintf(title, sizeof title,
                 "\nrenderer, %dx%d, schlick-mod n = 50, every core, no file output; median "
                 "frame;\nglint's frame to sRGB bytes (srgb), those to a PNG in memory (png), "
                 "every core:\n",
                 rows[start].width, rows[start].height);
        size_t end = start + GLINT_BENCH_RENDER_SCENES < count ? start + GLINT_BENCH_RENDER_SCENES
                                                               : count;
        int status = print_rows(cmd, title, cols, 9, rows, start, end, scene_cell, render_cells);
        if (status)
            return status;
    }
    peer_note(rows, count);
    return 0;
}

/* ,\n "scaling": [...]: the rows with their table's name */
static void print_scaling_json(const glint_bench_render *rows, size_t count)
{
    printf(",\n \"scaling\": [");
    for (size_t i = 0; i < count; i++) {
        printf("%s\n  {\"table\": \"%s\", ", i ? "," : "",
               i < GLINT_BENCH_SCALING_RESOLUTION_ROWS ? "resolution" : "triangles");
        print_render_row(&rows[i]);
        printf("}");
    }
    printf("]");
}

static int size_cell(glint_table *t, const glint_bench_render *r,
                     const glint_bench_render *first)
{
    (void)first;
    return glint_table_cell(t, "%dx%d", r->width, r->height);
}

/* how much the work and each frame time grew from the table's first row */
static int growth_cells(glint_table *t, const glint_bench_render *r,
                        const glint_bench_render *first, double work)
{
    int bad = glint_table_cell(t, "%.2f", work);
    bad |= glint_table_cell(t, "%.2f", r->glint_ms / first->glint_ms);
    bad |= r->have_llvmpipe ? glint_table_cell(t, "%.2f", r->llvmpipe_ms / first->llvmpipe_ms)
                            : glint_table_cell(t, "-");
    return bad;
}

static int pixel_growth_cells(glint_table *t, const glint_bench_render *r,
                              const glint_bench_render *first)
{
    return growth_cells(t, r, first,
                        (double)r->width * r->height / ((double)first->width * first->height));
}

static int triangle_growth_cells(glint_table *t, const glint_bench_render *r,
                                 const glint_bench_render *first)
{
    return growth_cells(t, r, first, (double)r->triangles / (double)first->triangles);
}

/* The two scaling tables: each row's frame times, and how much each grew
 * from the table's first row beside how much the work did (pixels or
 * triangles). */
static int print_scaling_tables(const cli_command *cmd, const glint_bench_render *rows,
                                size_t count)
{
    static const glint_column cols[] = {
        {"size", GLINT_COLUMN_TEXT},          {"triangles", GLINT_COLUMN_NUMBER},
        {"glint ms", GLINT_COLUMN_NUMBER},    {"llvmpipe ms", GLINT_COLUMN_NUMBER},
        {"speedup", GLINT_COLUMN_NUMBER},     {"work x", GLINT_COLUMN_NUMBER},
        {"glint x", GLINT_COLUMN_NUMBER},     {"llvmpipe x", GLINT_COLUMN_NUMBER},
    };
    static const char *const what[2] = {
        "the teapot against resolution",
        "the uv sphere against triangle count",
    };
    size_t from[2] = {0, GLINT_BENCH_SCALING_RESOLUTION_ROWS}, to[2] = {from[1], count};
    for (int k = 0; k < 2; k++) {
        char title[256];
        snprintf(title, sizeof title,
                 "\nscaling: %s, schlick-mod n = 50, every core, no file output; median "
                 "frame;\nx: against the first row (work: pixels, or triangles):\n",
                 what[k]);
        int status = print_rows(cmd, title, cols, 8, rows, from[k], to[k], size_cell,
                                k == 0 ? pixel_growth_cells : triangle_growth_cells);
        if (status)
            return status;
    }
    peer_note(rows, count);
    return 0;
}

/* A progress bar for one of the benchmarks (part: "renderer", "scaling",
 * "command"), driven by desc's progress. */
typedef struct part_bar {
    char label[64];
    cli_progress bar;
} part_bar;

static void part_start(part_bar *b, glint_bench_desc *desc, const char *part, size_t steps)
{
    snprintf(b->label, sizeof b->label, "glint bench: %s", part);
    cli_progress_start(&b->bar, b->label, steps);
    desc->progress = cli_progress_callback;
    desc->progress_ctx = &b->bar;
}

/* The bar's end; 0, or 1 after printing why the part failed. */
static int part_end(const cli_command *cmd, part_bar *b, const char *part, glint_result r,
                    const glint_error *err)
{
    cli_progress_end(&b->bar);
    return r == GLINT_OK ? 0 : cli_fail(cmd, "%s benchmark: %s", part, err->message);
}

/* One of the renderers' benchmarks into its count rows under a bar. */
static int run_rows(const cli_command *cmd, glint_bench_desc *desc, const char *part,
                    size_t count,
                    glint_result (*bench)(const glint_bench_desc *, glint_bench_render *,
                                          glint_error *),
                    glint_bench_render *rows)
{
    part_bar b;
    part_start(&b, desc, part, count);
    glint_error err;
    glint_result r = bench(desc, rows, &err);
    return part_end(cmd, &b, part, r, &err);
}

/* A run of the renderers' rows alone: the machine and the rows as one JSON
 * object, or its line and the tables. */
static int print_rows_alone(const cli_command *cmd, int json, const glint_bench_render *rows,
                            size_t count,
                            void (*as_json)(const glint_bench_render *rows, size_t count),
                            int (*as_tables)(const cli_command *cmd,
                                             const glint_bench_render *rows, size_t count))
{
    char machine[256];
    glint_bench_machine(machine, sizeof machine);
    if (json) {
        printf("{\"machine\": ");
        glint_json_string(machine, stdout);
        as_json(rows, count);
        printf("}\n");
        return CLI_EXIT_OK;
    }
    printf("%s\n", machine);
    return as_tables(cmd, rows, count) ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}

/* ---- the whole command (--only command) ---- */

/* One command row's JSON object. */
static void print_command_row(const glint_bench_command *r)
{
    printf("{\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"triangles\": %zu, "
           "\"runs\": %d, \"command_ms\": %.4g, \"command_min_ms\": %.4g, "
           "\"peak_rss_mb\": %.4g, \"startup_ms\": %.4g, \"startup_rss_mb\": %.4g",
           r->scene, r->width, r->height, r->triangles, r->runs, r->command_ms,
           r->command_min_ms, r->command_rss_mb, r->startup_ms, r->startup_rss_mb);
    static const char *const name[] = {"frame_ms", "srgb_ms",  "png_ms",        "sum_ms",
                                       "ratio",    "scene_ms", "first_frame_ms"};
    const double value[] = {r->frame_ms, r->srgb_ms,  r->png_ms,        r->sum_ms,
                            r->ratio,    r->scene_ms, r->first_frame_ms};
    for (int k = 0; k < 7; k++) {
        printf(", \"%s\": ", name[k]);
        json_number("%.4g", value[k]);
    }
    if (isfinite(r->ratio))
        printf(", \"within_target\": %s", r->within ? "true" : "false");
    printf("}");
}

/* ,\n "NAME": [...] */
static void print_command_json(const char *name, const glint_bench_command *rows, size_t count)
{
    printf(",\n \"%s\": [", name);
    for (size_t i = 0; i < count; i++) {
        printf("%s\n  ", i ? "," : "");
        print_command_row(&rows[i]);
    }
    printf("]");
}

/* The rows of one size: the command, its parts, their sum and the ratio. */
static int print_command_table(const cli_command *cmd, const glint_bench_command *rows,
                               size_t from, size_t to)
{
    static const glint_column cols[] = {
        {"scene", GLINT_COLUMN_TEXT},       {"triangles", GLINT_COLUMN_NUMBER},
        {"command ms", GLINT_COLUMN_NUMBER}, {"min ms", GLINT_COLUMN_NUMBER},
        {"peak MB", GLINT_COLUMN_NUMBER},   {"start-up ms", GLINT_COLUMN_NUMBER},
        {"frame ms", GLINT_COLUMN_NUMBER},  {"srgb ms", GLINT_COLUMN_NUMBER},
        {"png ms", GLINT_COLUMN_NUMBER},    {"sum ms", GLINT_COLUMN_NUMBER},
        {"ratio", GLINT_COLUMN_NUMBER},     {"within", GLINT_COLUMN_TEXT},
        {"scene ms", GLINT_COLUMN_NUMBER},  {"1st frame ms", GLINT_COLUMN_NUMBER},
    };
    printf("\nthe whole command, %dx%d: glint render SCENE -m schlick-mod -n 50 --size %dx%d "
           "-o TMP/out.png,\na new process each of %d runs (median, least, peak resident "
           "size); its parts: glint --version\nas a new process (start-up), in this process "
           "a kept renderer's median frame, srgb, png;\nratio = command / sum, within %.1f; besides, not in the sum: the mesh's build (scene)\nand a fresh renderer's first frame:\n",
           rows[from].width, rows[from].height, rows[from].width, rows[from].height,
           rows[from].runs, GLINT_BENCH_COMMAND_TARGET);
    glint_table t;
    glint_table_init(&t, cols, 14);
    int bad = 0;
    for (size_t i = from; i < to; i++) {
        const glint_bench_command *r = &rows[i];
        bad |= glint_table_cell(&t, "%s", r->scene);
        bad |= glint_table_cell(&t, "%zu", r->triangles);
        const double ms[] = {r->command_ms, r->command_min_ms, r->command_rss_mb, r->startup_ms,
                             r->frame_ms,   r->srgb_ms,        r->png_ms,         r->sum_ms};
        for (int k = 0; k < 8; k++)
            bad |= glint_table_cell(&t, k == 2 ? "%.1f" : "%.2f", ms[k]);
        bad |= glint_table_cell(&t, "%.2f", r->ratio);
        bad |= glint_table_cell(&t, "%s", r->within ? "yes" : "no");
        bad |= glint_table_cell(&t, "%.2f", r->scene_ms);
        bad |= glint_table_cell(&t, "%.2f", r->first_frame_ms);
    }
    return cli_table_finish(cmd, &t, bad, GLINT_TABLE_ALIGNED);
}

/* The teapot against resolution: the command's time and peak against the
 * pixels, each as a growth from the first row too. */
static int print_command_resolution(const cli_command *cmd, const glint_bench_command *rows)
{
    static const glint_column cols[] = {
        {"size", GLINT_COLUMN_TEXT},          {"command ms", GLINT_COLUMN_NUMBER},
        {"min ms", GLINT_COLUMN_NUMBER},      {"peak MB", GLINT_COLUMN_NUMBER},
        {"start-up ms", GLINT_COLUMN_NUMBER}, {"pixels x", GLINT_COLUMN_NUMBER},
        {"command x", GLINT_COLUMN_NUMBER},   {"peak x", GLINT_COLUMN_NUMBER},
    };
    printf("\nthe whole command against resolution: the teapot as above, %d runs each;\n"
           "x: against the first row:\n",
           rows[0].runs);
    glint_table t;
    glint_table_init(&t, cols, 8);
    int bad = 0;
    for (size_t i = 0; i < GLINT_BENCH_COMMAND_RESOLUTION_ROWS; i++) {
        const glint_bench_command *r = &rows[i];
        bad |= glint_table_cell(&t, "%dx%d", r->width, r->height);
        bad |= glint_table_cell(&t, "%.2f", r->command_ms);
        bad |= glint_table_cell(&t, "%.2f", r->command_min_ms);
        bad |= glint_table_cell(&t, "%.1f", r->command_rss_mb);
        bad |= glint_table_cell(&t, "%.2f", r->startup_ms);
        bad |= glint_table_cell(&t, "%.2f", (double)r->width * r->height /
                                                ((double)rows[0].width * rows[0].height));
        bad |= glint_table_cell(&t, "%.2f", r->command_ms / rows[0].command_ms);
        bad |= glint_table_cell(&t, "%.2f", r->command_rss_mb / rows[0].command_rss_mb);
    }
    return cli_table_finish(cmd, &t, bad, GLINT_TABLE_ALIGNED);
}

/* --only command: the resolution rows first (children alone), then the
 * scenes' (children, then the in-process parts), so that every child is
 * spawned from a process that has not rendered yet; then the tables or
 * one JSON object. */
static int run_command(const cli_command *cmd, glint_bench_desc *desc, int json)
{
    glint_bench_command res[GLINT_BENCH_COMMAND_RESOLUTION_ROWS];
    glint_bench_command rows[GLINT_BENCH_RENDER_SCENES * GLINT_BENCH_RENDER_MAX_SIZES];
    size_t count = glint_bench_command_rows(desc);
    part_bar b;
    glint_error err;
    part_start(&b, desc, "command against resolution", GLINT_BENCH_COMMAND_RESOLUTION_ROWS);
    glint_result r = glint_bench_command_resolution_run(desc, res, &err);
    if (part_end(cmd, &b, "command against resolution", r, &err))
        return CLI_EXIT_FAIL;
    part_start(&b, desc, "command", 2 * count);
    r = glint_bench_command_run(desc, rows, &err);
    if (part_end(cmd, &b, "command", r, &err))
        return CLI_EXIT_FAIL;
    char machine[256];
    glint_bench_machine(machine, sizeof machine);
    if (json) {
        printf("{\"machine\": ");
        glint_json_string(machine, stdout);
        printf(", \"command_target\": %g", GLINT_BENCH_COMMAND_TARGET);
        print_command_json("command", rows, count);
        print_command_json("command_resolution", res, GLINT_BENCH_COMMAND_RESOLUTION_ROWS);
        printf("}\n");
        return CLI_EXIT_OK;
    }
    printf("%s\n", machine);
    for (size_t start = 0; start < count; start += GLINT_BENCH_RENDER_SCENES)
        if (print_command_table(cmd, rows, start, start + GLINT_BENCH_RENDER_SCENES))
            return CLI_EXIT_FAIL;
    return print_command_resolution(cmd, res) ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    int json = 0, parts = PART_LOBE | PART_RENDER, status;
    glint_bench_desc desc = {0};
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_ONLY: {
            static const cli_choice only[] = {
                {"lobe", PART_LOBE},       {"render", PART_RENDER},
                {"scaling", PART_SCALING}, {"command", PART_COMMAND},
                {NULL, 0}};
            if ((status = cli_parse_choice(cmd, m.name, m.value, "part", only, &parts)) != 0)
                return status;
            break;
        }
        case OPT_SIZE: {
            if (desc.render_size_count == GLINT_BENCH_RENDER_MAX_SIZES)
                return cli_usage_error(cmd, "%s %s: at most %d sizes", m.name, m.value,
                                       GLINT_BENCH_RENDER_MAX_SIZES);
            int *size = desc.render_size[desc.render_size_count];
            if (cli_parse_size(cmd, m.name, m.value, 1, GLINT_RENDER_MAX_SIZE, &size[0], &size[1]))
                return CLI_EXIT_USAGE;
            desc.render_size_count++;
            break;
        }
        case OPT_JSON: json = 1; break;
        case OPT_QUICK: desc.quick = 1; break;
        case OPT_N: {
            double n;
            glint_error err;
            if (cli_parse_number(cmd, m.name, m.value, &n))
                return CLI_EXIT_USAGE;
            if (glint_lobe_check_exponent_f32(n, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s %s: %s", m.name, m.value, err.message);
            desc.n = (float)n;
            break;
        }
        }
    }
    if ((parts & PART_SCALING) && desc.render_size_count > 1)
        return cli_usage_error(cmd, "--only scaling takes one --size (its tables centre on it)");
    if (parts & PART_COMMAND)
        return run_command(cmd, &desc, json);
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    /* the table's rows but the families are timed anyway: -m adds the
     * others (a family, a copy with --param, a formula) */
    const glint_model *extra[CLI_MAX_MODELS];
    size_t extra_count = 0;
    for (size_t i = 0; i < models->count; i++) {
        const glint_model *model = models->list[i];
        if (model != glint_model_find(model->name) || (model->flags & GLINT_MODEL_FAMILY))
            extra[extra_count++] = model;
    }
    desc.extra_models = extra;
    desc.extra_model_count = extra_count;
    size_t render_count = 0;
    glint_bench_render render[GLINT_BENCH_RENDER_SCENES * GLINT_BENCH_RENDER_MAX_SIZES];
    if (parts & PART_RENDER) {
        render_count = glint_bench_render_rows(&desc);
        if ((status = run_rows(cmd, &desc, "renderer", render_count, glint_bench_render_run,
                               render)) != 0)
            return status;
    }
    if (parts & PART_SCALING) {
        glint_bench_render scaling[GLINT_BENCH_SCALING_RESOLUTION_ROWS +
                                   GLINT_BENCH_SCALING_TRIANGLE_ROWS];
        size_t count = glint_bench_scaling_rows(&desc);
        if ((status = run_rows(cmd, &desc, "scaling", count, glint_bench_scaling_run,
                               scaling)) != 0)
            return status;
        return print_rows_alone(cmd, json, scaling, count, print_scaling_json,
                                print_scaling_tables);
    }
    if (!(parts & PART_LOBE))
        return print_rows_alone(cmd, json, render, render_count, print_render_json,
                                print_render_table);
    glint_bench_peers peers[2];
    size_t model_count = glint_bench_models(&desc, NULL, 0);
    size_t rows = glint_bench_lobe_rows(&desc);
    glint_bench_lobe *lobe = malloc(rows * sizeof *lobe);
    glint_bench_latency *latency = malloc((model_count + 1) * sizeof *latency);
    if (!lobe || !latency) {
        free(lobe);
        free(latency);
        return cli_fail(cmd, "out of memory");
    }
    cli_progress bar;
    cli_progress_start(&bar, "glint bench", 1);
    desc.progress = cli_progress_callback;
    desc.progress_ctx = &bar;
    int r = glint_bench_run(&desc, peers, lobe, latency);
    cli_progress_end(&bar);
    status = CLI_EXIT_OK;
    if (r) {
        status = cli_fail(cmd, "out of memory for the benchmark's arrays");
        goto done;
    }
    char machine[256];
    glint_bench_machine(machine, sizeof machine);
    const char *array_name[2] = {"l1", "mem"};
    const char *variant_name[2] = {"exact", "fast"};
    double n = desc.n > 0 ? desc.n : 50.0;

    if (json) {
        printf("{\"machine\": ");
        glint_json_string(machine, stdout);
        printf(", \"n\": %g, \"sleef_level\": \"%s\", \"naive_level\": \"%s\", "
               "\"alignment_bytes\": %d,\n \"peers\": [",
               n, peers[0].sleef_level, peers[0].naive_level, GLINT_BENCH_ALIGN);
        for (int a = 0; a < 2; a++)
            printf("%s\n  {\"array\": \"%s\", \"count\": %zu, \"stream_geval_per_s\": %.6g, "
                   "\"powf_geval_per_s\": %.6g, \"sleef_powf_geval_per_s\": %.6g, "
                   "\"clamp_geval_per_s\": %.6g}",
                   a ? "," : "", array_name[a], peers[a].count, peers[a].stream_geval,
                   peers[a].powf_geval, peers[a].sleef_geval, peers[a].clamp_geval);
        printf("],\n \"lobe\": [");
        for (size_t i = 0; i < rows; i++) {
            printf("%s\n  {\"model\": ", i ? "," : "");
            glint_json_string(lobe[i].model->name, stdout);
            printf(", \"kernels\": %s, \"variant\": \"%s\", \"array\": \"%s\", "
                   "\"geval_per_s\": %.6g, \"vs_stream\": %.6g, \"vs_powf\": %.6g, "
                   "\"vs_sleef_powf\": %.6g, \"naive_geval_per_s\": ",
                   glint_model_has_kernels(lobe[i].model) ? "true" : "false",
                   variant_name[lobe[i].variant], array_name[lobe[i].array], lobe[i].geval_per_s,
                   lobe[i].vs_stream, lobe[i].vs_powf, lobe[i].vs_sleef_powf);
            json_number("%.6g", lobe[i].naive_geval);
            printf(", \"vs_naive\": ");
            json_number("%.6g", lobe[i].vs_naive);
            printf("}");
        }
        printf("],\n \"latency\": [");
        for (size_t i = 0; i <= model_count; i++) {
            printf("%s\n  {\"function\": ", i ? "," : "");
            glint_json_string(latency[i].model ? latency[i].model->name : "powf", stdout);
            printf(", \"ns_per_call\": %.4g}", latency[i].ns);
        }
        printf("]");
        if (parts & PART_RENDER)
            print_render_json(render, render_count);
        printf("}\n");
        goto done;
    }

    printf("%s; n = %g; arrays %d-byte aligned\n", machine, n, GLINT_BENCH_ALIGN);
    for (int a = 0; a < 2; a++) {
        printf("\n%s array, %zu floats: stream multiply %.3g Geval/s, glibc powf %.3g, SLEEF "
               "powf (%s) %.3g;\n  the domain clamp alone (load, max, min, store) %.3g (%.2fx "
               "stream)\n",
               a ? "memory-sized" : "L1-resident", peers[a].count, peers[a].stream_geval,
               peers[a].powf_geval, peers[a].sleef_level, peers[a].sleef_geval,
               peers[a].clamp_geval, peers[a].clamp_geval / peers[a].stream_geval);
        static const glint_column cols[] = {
            {"model", GLINT_COLUMN_TEXT},      {"variant", GLINT_COLUMN_TEXT},  {"Geval/s", GLINT_COLUMN_NUMBER},
            {"x stream", GLINT_COLUMN_NUMBER}, {"x naive", GLINT_COLUMN_NUMBER}, {"x powf", GLINT_COLUMN_NUMBER},
            {"x sleef powf", GLINT_COLUMN_NUMBER},
        };
        glint_table t;
        glint_table_init(&t, cols, 7);
        int bad = 0;
        for (size_t i = 0; i < rows; i++) {
            const glint_bench_lobe *row = &lobe[i];
            if ((int)row->array != a)
                continue;
            bad |= glint_table_cell(&t, "%s", row->model->name);
            bad |= glint_table_cell(&t, "%s", glint_model_has_kernels(row->model)
                                               ? variant_name[row->variant]
                                               : "formula");
            bad |= glint_table_cell(&t, "%.3f", row->geval_per_s);
            bad |= glint_table_cell(&t, "%.2f", row->vs_stream);
            if (isfinite(row->vs_naive))
                bad |= glint_table_cell(&t, "%.2f", row->vs_naive);
            else
                bad |= glint_table_cell(&t, "-");
            bad |= glint_table_cell(&t, "%.1f", row->vs_powf);
            bad |= glint_table_cell(&t, "%.2f", row->vs_sleef_powf);
        }
        if (cli_table_finish(cmd, &t, bad, GLINT_TABLE_ALIGNED)) {
            status = CLI_EXIT_FAIL;
            goto done;
        }
    }
    printf("\nx naive: against the printed formula as a plain C loop, y[i] = c[i] / (n - n*c[i] +\n"
           "c[i]) for schlick and likewise for schlick-mod and schlick2, no domain rules, built\n"
           "for %s with the build's flags (-ffp-contract=off: no FMA contraction; no\n"
           "fast-math), over the same arrays, timed in turns with the row's form.\n",
           peers[0].naive_level);
    printf("\nscalar latency, a dependent chain of calls (f32):\n");
    int width = 12;
    for (size_t i = 0; i < model_count; i++)
        width = (int)strlen(latency[i].model->name) > width ? (int)strlen(latency[i].model->name)
                                                            : width;
    for (size_t i = 0; i <= model_count; i++)
        printf("  %-*s %6.2f ns\n", width,
               latency[i].model ? latency[i].model->name : "glibc powf", latency[i].ns);
    if ((parts & PART_RENDER) && print_render_table(cmd, render, render_count))
        status = CLI_EXIT_FAIL;
done:
    free(lobe);
    free(latency);
    return status;
}

const cli_command cli_cmd_bench = {
    .name = "bench",
    .summary = "speed: the lobes against stream, powf and SLEEF; the renderer against llvmpipe",
    .synopsis = "[--json] [--quick] [-n N] [-m MODEL]... [--size WxH]... "
                "[--only lobe|render|scaling|command]",
    .description =
        "Measures, in one process, each model's batch f32 function, exact\n"
        "(m->batch) and, for the rows with kernels, fast (m->batch_fast), at the\n"
        "best SIMD level of this CPU (the formula rows and -m's formulas: their\n"
        "compiled form, 'formula' in the variant column), on an L1-resident\n"
        "array (4096 floats) and a memory-sized one (64 Mi floats; 4 Mi with\n"
        "--quick), both 64-byte aligned, against a streaming multiply over the\n"
        "same arrays (the limit of this access pattern), glibc's powf in a loop,\n"
        "SLEEF's powf at the widest vector width the CPU runs, the domain clamp\n"
        "alone (what every kernel does besides its formula) and, for schlick,\n"
        "schlick-mod and schlick2, the printed formula as the plain loop a user\n"
        "writes, built for the batch's level. Medians of\n"
        "repeated runs; the ratios are what to compare across machines. Then the\n"
        "scalar latency of each model in a dependent chain. Then the renderer:\n"
        "the teapot, a 1 M-triangle sphere and the chart at 1920x1080 and\n"
        "3840x2160 (--size), drawn by glint (every core) and by Mesa's llvmpipe\n"
        "(OpenGL 4.5 core through OSMesa, glint's emitted shaders, every core),\n"
        "no file output in either: median frame times, the speedup, the PSNR\n"
        "between the two images, and what glint render does with glint's frame\n"
        "before its file write: the sRGB bytes (srgb ms), and the PNG made of\n"
        "them in memory (png ms: filter and deflate), each on every core, with\n"
        "the PNG's size.\n"
        "With --only scaling (not part of the default run): the frame times of\n"
        "both renderers against resolution (the teapot at 1280x720, 1920x1080\n"
        "and 3840x2160; with --size, 2/3, 1 and 2 times it) and against triangle\n"
        "count (the built-in uv sphere with 16 k, 255 k, 1 M and 4 M triangles\n"
        "at 1920x1080 or --size; --quick stops at 255 k), each with its growth\n"
        "from the table's first row beside the work's.\n"
        "With --only command (not part of the default run): the whole command\n"
        "as a user runs it once, for each scene at each size: glint render\n"
        "SCENE -m schlick-mod -n 50 --size WxH -o TMP/out.png as a new process\n"
        "of this binary (5 runs, 3 with --quick, in a temporary folder removed\n"
        "after): its wall time from spawn to exit (median and least) and its\n"
        "peak resident size (wait4's ru_maxrss, the largest run's), beside the\n"
        "sum of its parts measured in the same run: the start-up (glint\n"
        "--version as a new process, the same way), a kept renderer's median\n"
        "frame, the sRGB bytes and the PNG in memory (as the renderer part\n"
        "times them); ratio = command / sum, and whether it is within 1.5. Then\n"
        "the teapot's command against resolution (1280x720, 1920x1080,\n"
        "3840x2160, 7680x4320; with --size, 2/3, 1, 2 and 4 times the first).",
    .options = options,
    .run_models = run_with,
};
