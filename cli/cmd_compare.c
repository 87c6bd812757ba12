/* glint compare: the same object under several models side by side, with
 * error maps against phong and a table of image metrics. */
#include <stdlib.h>

#include "../src/bench/bench.h"
#include "../src/image/image.h"
#include "render_cli.h"

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "a model to compare, a name or a formula (repeat for several); default:\n"
     "every model of the table but the families. phong, the reference, always\n"
     "comes first"},
    CLI_MODEL_OPTION_ROWS,
    CLI_FIXED_OPTION_ROW,
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "FILE.png", "the comparison sheet"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "the metrics as table (default), csv or json"},
    {OPT_FLIP_MAP, 0, "flip-map", CLI_FLAG, NULL,
     "under each error map, the model's LDR-FLIP map against phong (magma)"},
    {OPT_PPD, 0, "ppd", CLI_VALUE, "N",
     "FLIP's pixels per degree (default 67.02, as glint diff)"},
    CLI_RENDER_OPTION_ROWS,
    {0},
};

/* A value out of range (the sheet's size, a render's domain): exit 2; any
 * other failure: 1. */
static int study_fail(const cli_command *cmd, glint_result r, const glint_error *err)
{
    return r == GLINT_ERR_DOMAIN ? cli_usage_error(cmd, "%s", err->message)
                                 : cli_fail(cmd, "%s", err->message);
}

/* The study (src/study): the sheet's size and its path checked before the
 * mesh is read or anything rendered, a progress bar, the errors printed (a value out of
 * range: exit 2; else 1), the table on stdout. */
/* compare's own options' values */
typedef struct compare_opts {
    glint_table_format format;
    int flip_map;
    double ppd;
} compare_opts;

static int compare(const cli_command *cmd, glint_render_desc d, const char *name,
                   const glint_model *const *models, size_t count, const char *output,
                   const compare_opts *o)
{
    glint_table_format format = o->format;
    glint_mesh mesh = {0};
    glint_study_desc study = {.render = d, .models = models, .count = count, .scene = name,
                              .sheet = output, .ppd = o->ppd, .flip_maps = o->flip_map,
                              .progress = cli_progress_callback};
    /* the sheet's size first: a sheet too large is refused before the
     * mesh is read or anything rendered */
    study.render.mesh = &mesh;
    glint_error err;
    glint_result r = glint_study_check(&study, &err);
    if (r != GLINT_OK)
        return study_fail(cmd, r, &err);
    /* and that the sheet can be written where it is asked for; the sheet's
     * text opens fontconfig and a face, on the second core while this one
     * builds a built-in scene (not beside a mesh file's import, which
     * forks) */
    int status = cli_check_outputs(cmd, output, NULL);
    glint_render_desc sized = glint_render_desc_resolved(&d);
    cli_warmup *warm = !status && glint_bench_scene_exists(name)
                           ? cli_warmup_start(glint_image_label_size(sized.height), NULL, 0)
                           : NULL;
    if (!status)
        status = cli_load_mesh(cmd, name, d.max_triangles, &mesh);
    cli_warmup_wait(warm);
    if (status)
        return status;
    glint_image_diff *diff = malloc(count * sizeof *diff);
    cli_progress bar;
    study.progress_ctx = &bar;
    cli_progress_start(&bar, "glint compare", count);
    r = diff ? glint_study_run(&study, diff, &err) : GLINT_ERR_INVALID;
    cli_progress_end(&bar);
    if (!diff)
        status = cli_fail(cmd, "out of memory");
    else if (r != GLINT_OK)
        status = study_fail(cmd, r, &err);
    if (!status) {
        glint_table t;
        status = cli_table_finish(cmd, &t, glint_compare_table(&t, models, count, diff, format),
                                  format);
    }
    glint_mesh_free(&mesh);
    free(diff);
    return status;
}

/* compare's own options: --format, --flip-map, --ppd, and --pfm refused. */
static int own_option(const cli_command *cmd, int id, const cli_match *m, void *ctx)
{
    compare_opts *o = ctx;
    if (id == OPT_FORMAT)
        return cli_parse_format(cmd, m->name, m->value, &o->format);
    if (id == OPT_FLIP_MAP) {
        o->flip_map = 1;
        return 0;
    }
    if (id == OPT_PPD) {
        int status = cli_parse_number(cmd, m->name, m->value, &o->ppd);
        if (!status && !(o->ppd >= 0.001 && o->ppd <= 100000))
            status = cli_usage_error(cmd, "%s: %s pixels per degree is out of range (0.001 to "
                                          "100000)",
                                     m->name, m->value);
        return status;
    }
    if (id == OPT_PFM)
        return cli_usage_error(cmd, "%s: compare writes no PFM (glint render does)", m->name);
    return -1;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_render_args a = {.d = {.width = 400, .height = 300}};
    compare_opts o = {.format = GLINT_TABLE_ALIGNED};
    int status = cli_render_parse(cmd, argc, argv, models, "sheet", own_option, &o, &a);
    if (status != CLI_RENDER_GO_ON)
        return status;
    cli_fixed *fx = &a.fx;
    if (fx->on) {
        /* each model's float panel, then its integer form's (src/study) */
        uint32_t n;
        if ((status = cli_fixed_exponent(cmd, a.n_opt, a.d.n ? a.d.n : 50, &n)) != 0 ||
            (status = cli_fixed_resolve(cmd, models, fx, 1)) != 0)
            return status;
        const glint_model *list[2 * CLI_MAX_MODELS + 1];
        size_t count = glint_study_fixed_models(glint_model_reference(), fx->source, fx->model,
                                                fx->count, list, sizeof list / sizeof list[0]);
        return compare(cmd, a.d, a.mesh_name, list, count, a.output, &o);
    }
    if ((status = cli_models_resolve(cmd, models, 1, 1)) != 0 ||
        (status = cli_models_reference_first(cmd, models)) != 0)
        return status;
    return compare(cmd, a.d, a.mesh_name, models->list, models->count, a.output, &o);
}

const cli_command cli_cmd_compare = {
    .name = "compare",
    .summary = "one object under several models, with error maps against phong",
    .synopsis = "[SCENE|MESHFILE] [-m MODEL]... [--param NAME=V]... [-n N] [options] -o FILE.png",
    .description =
        "Renders the scene (default teapot, 400x300 a tile) once per model, phong\n"
        "first, and writes one sheet: each model's render above its error map,\n"
        "|model - phong| in 8-bit sRGB in a perceptual false-colour scale with its\n"
        "colour bar. On stdout, for each model against phong over the object's\n"
        "pixels: psnr_db (inf when equal), ssim (luminance, 11x11 Gaussian),\n"
        "max_abs_diff (in 1/255), pct_pixels_off (share of pixels off by more\n"
        "than 1/255 in a channel), highlight_area_ratio (pixels where the specular\n"
        "term exceeds 1/255, over phong's: the paper's bloom zone, measured), and\n"
        "over the whole image, as glint diff computes it on the two PNGs, LDR-FLIP's\n"
        "mean and weighted median (flip_mean, flip_median; glint help diff).\n"
        "With --fixed, each model's render is followed by its integer form's\n"
        "(default: every integer form), n whole from 1 to 4096.",
    .options = options,
    .run_models = run_with,
};
