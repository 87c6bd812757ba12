/* glint plot: one figure (docs/ARCHITECTURE.md, section Figures) as PNG, SVG or PDF. */
#include <stdlib.h>
#include <string.h>

#include "../src/io/atomic.h"
#include "cli.h"
#include "figures.h"
#include "glint/analysis.h"
#include "glint/lobe.h"
#include "plot.h"

enum { OPT_OUTPUT = 1, OPT_N, OPT_SIZE, OPT_RANGE, OPT_LIST, OPT_VERBOSE };

#define MIN_SIDE 64
#define MAX_SIDE 16384

static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "FILE",
     "where to write: .png, .svg or .pdf (default FIGURE.png here)"},
    {OPT_N, 'n', "exponent", CLI_NUMBERS, "N...",
     "the exponents (finite, > 0); the sweeps over n (epi-error,\n"
     "energy) span the smallest to the largest, each 0.01 to 1e9 (default:\n"
     "the figure's)"},
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to draw, a name or a formula; repeat for more (default: the\n"
     "figure's)"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_SIZE, 0, "size", CLI_VALUE, "WxH", "in pixels, 64 to 16384 a side (default 1200x800)"},
    {OPT_RANGE, 0, "range", CLI_VALUE, "A:B",
     "the angles to show, in degrees, 0 <= A < B <= 90 (default 0:90)"},
    {OPT_LIST, 0, "list", CLI_FLAG, NULL, "list the figures and exit"},
    {OPT_VERBOSE, 'v', "verbose", CLI_FLAG, NULL, "say on stderr what was written"},
    {0},
};

static void list_figures(void)
{
    int width = 0;
    for (size_t i = 0; i < glint_figure_count(); i++) {
        int w = (int)strlen(glint_figure_get(i)->name);
        width = w > width ? w : width;
    }
    for (size_t i = 0; i < glint_figure_count(); i++) {
        const glint_figure *f = glint_figure_get(i);
        char paper[16] = "-";
        if (f->paper_figure)
            snprintf(paper, sizeof paper, "Fig. %d", f->paper_figure);
        printf("%-*s  %-6s  %s\n", width, f->name, paper, f->summary);
    }
}

static int run(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    const glint_figure *fig = NULL;
    const char *output = NULL;
    glint_figure_request req = {0};
    double *n = NULL;
    int list = 0, verbose = 0;
    char default_output[64];
    int status = CLI_EXIT_USAGE;
    glint_error err;

    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: status = CLI_EXIT_OK; goto done;
        case CLI_ERROR: goto done;
        case CLI_POSITIONAL:
            if (fig) {
                cli_usage_error(cmd, "unexpected argument '%s'", m.value);
                goto done;
            }
            if (glint_figure_lookup(m.value, &fig, &err) != GLINT_OK) {
                cli_usage_error(cmd, "%s", err.message);
                goto done;
            }
            break;
        case OPT_OUTPUT:
            if (!*m.value) {
                cli_usage_error(cmd, "%s: the file name is empty", m.name);
                goto done;
            }
            output = m.value;
            break;
        case OPT_N: {
            double *grown = realloc(n, (req.n_count + (size_t)m.count) * sizeof *n);
            if (!grown) {
                status = cli_fail(cmd, "out of memory");
                goto done;
            }
            n = grown;
            for (int i = 0; i < m.count; i++) {
                double v;
                if (cli_parse_number(cmd, m.name, m.values[i], &v))
                    goto done;
                if (glint_lobe_check_exponent(v, &err) != GLINT_OK) {
                    cli_usage_error(cmd, "%s %s: %s", m.name, m.values[i], err.message);
                    goto done;
                }
                n[req.n_count++] = v;
            }
            break;
        }
        case OPT_SIZE:
            if (cli_parse_size(cmd, m.name, m.value, MIN_SIDE, MAX_SIDE, &req.width, &req.height))
                goto done;
            break;
        case OPT_RANGE:
            if (cli_parse_angle_range(cmd, m.name, m.value, &req.angle_min, &req.angle_max))
                goto done;
            break;
        case OPT_LIST: list = 1; break;
        case OPT_VERBOSE: verbose = 1; break;
        }
    }

    if (list) {
        if (fig) {
            cli_usage_error(cmd, "--list takes no FIGURE");
            goto done;
        }
        list_figures();
        status = CLI_EXIT_OK;
        goto done;
    }
    if (!fig) {
        cli_usage_error(cmd, "missing FIGURE ('glint plot --list' shows them)");
        goto done;
    }
    req.n = n;
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        goto done;
    status = CLI_EXIT_USAGE;
    req.models = models->list;
    req.model_count = models->count;
    if (glint_figure_check(fig, &req, &err) != GLINT_OK) {
        cli_usage_error(cmd, "%s", err.message);
        goto done;
    }
    /* a sweep's metrics exist only where the analysis computes them: an
     * exponent outside would give an empty figure */
    for (size_t i = 0; fig->exponents == GLINT_FIGURE_N_SPAN && i < req.n_count; i++)
        if (glint_analysis_check_exponent(n[i], &err) != GLINT_OK) {
            char text[32];
            glint_format_g9(text, sizeof text, n[i]);
            cli_usage_error(cmd, "-n %s: %s", text, err.message);
            goto done;
        }
    if (!output) {
        snprintf(default_output, sizeof default_output, "%s.png", fig->name);
        output = default_output;
    }
    if (glint_plot_format_from_path(output, NULL, &err) != GLINT_OK) {
        cli_usage_error(cmd, "%s", err.message);
        goto done;
    }
    /* an unwritable file is found before the figure's sweeps, not after */
    if (glint_atomic_check(output, &err) != GLINT_OK) {
        status = cli_fail(cmd, "%s", err.message);
        goto done;
    }
    if (fig->build(fig, &req, output, &err) != GLINT_OK) {
        status = cli_fail(cmd, "%s", err.message);
        goto done;
    }
    if (verbose)
        cli_message(cmd, "wrote %s (%dx%d)", output,
                    req.width ? req.width : GLINT_PLOT_DEFAULT_WIDTH,
                    req.height ? req.height : GLINT_PLOT_DEFAULT_HEIGHT);
    status = CLI_EXIT_OK;
done:
    free(n);
    return status;
}

const cli_command cli_cmd_plot = {
    .name = "plot",
    .summary = "a figure (lobes, approximations, errors, energy) as PNG, SVG or PDF",
    .synopsis = "FIGURE [-o FILE.png|.svg|.pdf] [-n N...] [-m MODEL]... [--size WxH] "
                "[--range A:B] | --list",
    .description =
        "Draws one figure and writes it to FILE, in the format its extension names.\n"
        "'glint plot --list' lists the figures with the paper's figure each redraws.\n"
        "Figures against the angle take --range; the sweeps over n (epi-error, energy)\n"
        "span the smallest to the largest -n given. The file is written atomically:\n"
        "a failed run leaves none behind. Nothing is printed on success but with -v.\n"
        "A model that gives inf or NaN for some c in [0, 1] at one of the n drawn\n"
        "is refused (exit 1), naming the model, n and c.",
    .options = options,
    .run_models = run,
};
