/* glint report: every figure, the metric and fit tables, and an index.html
 * that shows them in order: the paper's figures first, then what glint
 * measures beyond them. The files and the page are src/report's; here the
 * options, the explorer beside the page, and the messages. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../src/plot/figures.h"
#include "../src/report/page.h"
#include "cli.h"
#include "explorer_page.h"
#include "render_cli.h"

_Static_assert(CLI_MAX_MODELS <= GLINT_REPORT_MAX_ADDED, "every -m fits in the report");

static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "DIR",
     "the folder to write (created if missing; an earlier report there is\n"
     "replaced whole, a folder of other files refused); default: glint-report"},
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to add to every figure and table, a name or a formula (repeat\n"
     "for several); the verdict compares each with the paper's modification\n"
     "and with Schlick's function"},
    CLI_MODEL_OPTION_ROWS,
    CLI_MAX_TRIANGLES_ROW,
    {OPT_PROGRESS, 0, "progress", CLI_FLAG, NULL,
     "a line on stderr as each step starts, with the time since the start,\n"
     "even when stderr is not a terminal (where it is, the lines come anyway)"},
    {0},
};

/* gpu.csv, gpu.md, fig-gpu-cost.png and .svg */
enum { GPU_FILES = 4 };

typedef struct report {
    const cli_command *cmd;
    const char *dir;    /* where the files go: the temporary folder */
    const char *target; /* the folder asked for, which messages name */
    int step, steps;
    int progress; /* stderr is a terminal, or --progress */
    struct timespec start;
} report;

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* A step begins: its line, with the wall time since the command began
 * (a step's own time is the next line's minus its). */
static void progress(report *r, const char *what)
{
    r->step++;
    if (r->progress)
        fprintf(stderr, "glint report: [%2d/%d] %7.3f s  %s\n", r->step, r->steps,
                seconds_since(&r->start), what);
}

/* A message about a file of the temporary folder names it in the target. */
static int report_fail(const report *r, const char *message)
{
    const char *at = strstr(message, r->dir);
    if (!at)
        return cli_fail(r->cmd, "%s", message);
    return cli_fail(r->cmd, "%.*s%s%s", (int)(at - message), message, r->target,
                    at + strlen(r->dir));
}

static void on_step(const char *what, void *ctx)
{
    progress(ctx, what);
}

/* DIR/explorer: the page glint explore writes, beside the report's own
 * pages (nothing, when this glint was built without it: the page says so). */
static int write_explorer(report *r)
{
    progress(r, "explorer");
    if (cli_explorer_file_count == 0)
        return 0;
    size_t len = strlen(r->dir) + sizeof "/explorer";
    char *path = malloc(len);
    if (!path)
        return cli_fail(r->cmd, "out of memory");
    snprintf(path, len, "%s/explorer", r->dir);
    glint_error err;
    int status = 0;
    if (mkdir(path, 0777) != 0) {
        char message[GLINT_ERROR_MESSAGE_SIZE];
        snprintf(message, sizeof message, "cannot create folder '%s': %s", path, strerror(errno));
        status = report_fail(r, message);
    } else if (cli_explorer_write(path, &err) != GLINT_OK) {
        status = report_fail(r, err.message);
    }
    free(path);
    return status;
}

/* The numbers, the files, the explorer and the page, into r->dir. The
 * GPU's numbers are measured beside the rest in a process of its own,
 * forked before any thread runs (not on a thread: its RADV children are
 * forked, and a fork while other threads hold a lock, the allocator's
 * under the sanitizers, can leave the child waiting on it for ever). */
static int write_report(report *r, const cli_models *models, size_t max_triangles)
{
    glint_report d;
    glint_report_fixed fixed = {0};
    glint_report_gpu gpu = {0};
    glint_report_files files = {.dir = r->dir, .report = &d, .fixed = &fixed, .gpu = &gpu,
                                .max_triangles = max_triangles, .step = on_step, .step_ctx = r};
    glint_error err;
    int status = 0;
    glint_report_gpu_pending pending = {0};
    if (glint_report_select(&d, models->list, models->count, &err) != GLINT_OK) {
        status = cli_fail(r->cmd, "%s", err.message);
    } else {
        /* every model on five AMD targets, from now on in a process of its own */
        glint_report_gpu_start(&pending, &d);
        if (glint_report_measure(&d, on_step, r, &err) != GLINT_OK)
            status = cli_fail(r->cmd, "%s", err.message);
    }
    if (!status) {
        /* the integer forms at the exponents of their figure */
        progress(r, "the integer forms");
        uint32_t n[256];
        size_t count = glint_figure_fixed_exponents(1, 1000, n, sizeof n / sizeof n[0]);
        if (glint_report_fixed_compute(&fixed, n, count, &err) != GLINT_OK)
            status = cli_fail(r->cmd, "%s", err.message);
    }
    if (!status && glint_report_files_write(&files, &err) != GLINT_OK)
        status = report_fail(r, err.message);
    /* the GPU's answer (a wait when it is not done yet); without the
     * driver the page says what is missing, and its four files are not
     * written */
    if (!status || pending.pid) {
        progress(r, "On a GPU (RADV)");
        if (glint_report_gpu_finish(&pending, &gpu, &d, &err) != GLINT_OK) {
            if (!status)
                status = cli_fail(r->cmd, "%s", err.message);
        } else if (!gpu.measured) {
            r->steps -= GPU_FILES;
        }
    }
    if (!status && glint_report_files_write_gpu(&files, &err) != GLINT_OK)
        status = report_fail(r, err.message);
    if (!status)
        status = write_explorer(r);
    if (!status) {
        progress(r, "index.html");
        glint_report_page page = {.report = &d, .fixed = &fixed, .gpu = &gpu,
                                  .renders = files.renders,
                                  .render_count = files.render_count, .flip = &files.flip,
                                  .explorer = cli_explorer_file_count != 0,
                                  .explorer_missing = cli_explorer_missing};
        if (glint_report_page_write(&page, r->dir, &err) != GLINT_OK)
            status = report_fail(r, err.message);
    }
    glint_report_files_free(&files);
    glint_report_free(&d);
    glint_report_fixed_free(&fixed);
    glint_report_gpu_free(&gpu);
    return status;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    report r = {.cmd = cmd};
    clock_gettime(CLOCK_MONOTONIC, &r.start);
    const char *target = "glint-report";
    int forced = 0;
    size_t max_triangles = 0;
    int status;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_MAX_TRIANGLES: {
            glint_render_desc limit = {0};
            if (cli_parse_max_triangles(cmd, &m, &limit))
                return CLI_EXIT_USAGE;
            max_triangles = limit.max_triangles;
            break;
        }
        case OPT_OUTPUT:
            if (!*m.value)
                return cli_usage_error(cmd, "%s: the folder name is empty", m.name);
            target = m.value;
            break;
        case OPT_PROGRESS: forced = 1; break;
        }
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    r.progress = forced || isatty(STDERR_FILENO);
    /* the numbers (2), the integer forms, the GPU, the tables, the
     * figures, the renders, FLIP against n (each scene, its CSV and
     * figure), the GPU's files, the explorer and the page */
    r.steps = 2 + 1 + 1 + 4 + 2 * GLINT_REPORT_FIGURES + GLINT_REPORT_RENDERS +
              GLINT_REPORT_FLIP_SCENES + 3 + GPU_FILES + 2;
    /* Every file goes into a temporary folder beside the target, which
     * takes the target's place only once the report is complete. */
    glint_report_folder folder;
    glint_error err;
    const glint_folder_kind *explorer = cli_explorer_file_count ? &cli_explorer_kind : NULL;
    if (glint_report_folder_begin(&folder, target, explorer, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    r.dir = folder.temporary;
    r.target = target;
    status = write_report(&r, models, max_triangles);
    if (!status && glint_report_folder_commit(&folder, &err) != GLINT_OK)
        status = cli_fail(cmd, "%s", err.message);
    if (status)
        glint_report_folder_abort(&folder);
    else {
        if (r.progress)
            fprintf(stderr, "glint report: done in %.3f s\n", seconds_since(&r.start));
        printf("%s/index.html\n", target);
    }
    return status;
}

const cli_command cli_cmd_report = {
    .name = "report",
    .summary = "every figure, table and fit, with an index.html that shows them",
    .synopsis = "[-o DIR] [-m MODEL]... [--param NAME=V]... [--models FILE] [--progress]",
    .description =
        "Writes into DIR (default glint-report): every figure of 'glint plot --list'\n"
        "as PNG and SVG (fig-NAME.png, fig-NAME.svg); the metrics of every model at\n"
        "n = 1 2 5 10 20 50 100 200 500 1000 (metrics.csv, metrics.md); the fitted\n"
        "parameter of each family for max_abs (fits.csv, fits.md); what each model\n"
        "costs on five AMD GPUs as 'glint gpu' measures it (gpu.csv, gpu.md,\n"
        "fig-gpu-cost.png and .svg; without Mesa's RADV driver, or with\n"
        "GLINT_VULKAN_DRIVER naming none, the page says what is missing instead);\n"
        "the teapot and the chart under every model at n = 10, 50 and 500\n"
        "(compare-SCENE-nN.png, the sheet, and .csv, its table as 'glint compare'\n"
        "prints it); each model's LDR-FLIP mean against phong's render of the same\n"
        "scenes at n = 2 5 10 20 50 100 200 500 1000 (fig-flip-n.png and .svg, the\n"
        "numbers in flip-n.csv: scene,model,n,flip_mean,flip_median);\n"
        "and index.html, which shows them in order, the paper's figures first, with\n"
        "a statement of where the paper's modification is better and where worse\n"
        "than Schlick's function, metric by metric and, scene by scene, by FLIP.\n"
        "Each -m model joins every figure, table and\n"
        "render, is fitted if it has parameters, and is set against the\n"
        "modification and Schlick's function metric by metric. The page has no scripts and fetches nothing: it opens from the\n"
        "file system. Beside it, in DIR/explorer, the page of 'glint explore', which\n"
        "index.html links to (opened with the models -m added, in its address). The\n"
        "report is written into a hidden folder beside DIR\n"
        "(.DIR.PID-XXXXXXXX.tmp) that takes DIR's place only when it is complete: a\n"
        "run that fails leaves DIR as it was. Progress goes to stderr when it is a\n"
        "terminal; the page's path goes to stdout.",
    .options = options,
    .run_models = run_with,
};
