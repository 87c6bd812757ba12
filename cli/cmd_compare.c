/* glint compare: the same object under several models side by side, with
 * error maps against phong and a table of image metrics. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/image/image.h"
#include "render_cli.h"

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_VALUE, "MODEL",
     "a model to compare, a name or a formula (repeat for several); default:\n"
     "every model of the table but the families. phong, the reference, always\n"
     "comes first"},
    CLI_MODEL_OPTION_ROWS,
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "FILE.png", "the comparison sheet"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "the metrics as table (default), csv or json"},
    CLI_RENDER_OPTION_ROWS,
    {0},
};

static const char *scene_label(const char *name)
{
    const char *slash = strrchr(name, '/');
    return slash ? slash + 1 : name;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_parser p;
    cli_match m;
    glint_render_desc d = {.width = 400, .height = 300};
    const char *mesh_name = NULL, *output = NULL, *pfm = NULL;
    cli_format format = CLI_FORMAT_TABLE;
    int status;
    cli_parser_init(&p, cmd, argc, argv, models);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        if (id == CLI_HELP)
            return CLI_EXIT_OK;
        if (id == CLI_ERROR)
            return CLI_EXIT_USAGE;
        if (id == OPT_OUTPUT) {
            if (!cli_ends_with(m.value, ".png"))
                return cli_usage_error(cmd, "%s %s: the sheet must end in .png", m.name, m.value);
            output = m.value;
            continue;
        }
        if (id == OPT_FORMAT) {
            if ((status = cli_parse_format(cmd, m.name, m.value, &format)) != 0)
                return status;
            continue;
        }
        if (id == OPT_PFM)
            return cli_usage_error(cmd, "%s: compare writes no PFM (glint render does)", m.name);
        if ((status = cli_render_options(cmd, id, &m, &d, &mesh_name, &pfm)) != 0)
            return status;
    }
    if (!output)
        return cli_usage_error(cmd, "missing -o FILE.png");
    if ((status = cli_models_resolve(cmd, models, 1, 1)) != 0 ||
        (status = cli_models_reference_first(cmd, models)) != 0)
        return status;
    return cli_compare(cmd, d, mesh_name ? mesh_name : "teapot", models->list, models->count,
                       output, format, NULL, NULL);
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_models models = {0};
    int status = run_with(cmd, argc, argv, &models);
    cli_models_free(&models);
    return status;
}

int cli_compare_table(const glint_model *const *models, size_t count,
                      const glint_image_diff *diff, cli_format format, cli_table *t)
{
    static const cli_column cols[] = {
        {"model", CLI_TEXT},            {"psnr_db", CLI_NUMBER},
        {"ssim", CLI_NUMBER},           {"max_abs_diff", CLI_NUMBER},
        {"pct_pixels_off", CLI_NUMBER}, {"highlight_area_ratio", CLI_NUMBER},
    };
    cli_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int people = format == CLI_FORMAT_TABLE || format == CLI_FORMAT_MARKDOWN ||
                 format == CLI_FORMAT_HTML;
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const glint_image_diff *e = &diff[i];
        bad |= cli_table_cell(t, "%s", models[i]->name);
        if (people) {
            bad |= cli_table_cell(t, isinf(e->psnr_db) ? "inf" : "%.2f", e->psnr_db);
            bad |= cli_table_cell(t, "%.5f", e->ssim);
            bad |= cli_table_cell(t, "%.0f", e->max_abs_diff);
            bad |= cli_table_cell(t, "%.2f", e->pct_pixels_off);
            bad |= cli_table_cell(t, "%.3f", e->highlight_area_ratio);
        } else {
            const double v[5] = {e->psnr_db, e->ssim, e->max_abs_diff, e->pct_pixels_off,
                                 e->highlight_area_ratio};
            for (int k = 0; k < 5; k++) {
                char buf[32];
                cli_format_g9(buf, sizeof buf, v[k]);
                bad |= cli_table_cell(t, "%s", buf);
            }
        }
    }
    return bad;
}

int cli_compare(const cli_command *cmd, glint_render_desc d, const char *name,
                const glint_model *const *models, size_t count, const char *output,
                cli_format format, cli_table *table, glint_image_diff *diffs_out)
{
    int status;
    glint_mesh mesh = {0};
    if ((status = cli_load_mesh(cmd, name, d.max_triangles, &mesh)) != 0)
        return status;
    d.mesh = &mesh;

    int w = d.width, h = d.height;
    size_t pixels = (size_t)w * (size_t)h;
    uint8_t *rgb8 = malloc(count * 3 * pixels);
    float *spec = malloc(count * pixels * sizeof *spec);
    uint8_t *object = malloc(pixels);
    glint_image_diff *diff = malloc(count * sizeof *diff);
    glint_montage_tile *tiles = malloc(count * sizeof *tiles);
    char (*labels)[64] = malloc(count * sizeof *labels);
    status = CLI_EXIT_OK;
    if (!rgb8 || !spec || !object || !diff || !tiles || !labels)
        status = cli_fail(cmd, "out of memory");
    cli_progress bar;
    cli_progress_start(&bar, "glint compare", count);
    for (size_t i = 0; i < count && !status; i++) {
        d.model = models[i];
        glint_frame f;
        glint_error err;
        glint_result r = glint_render(&d, &f, &err);
        if (r != GLINT_OK) {
            status = r == GLINT_ERR_DOMAIN ? cli_usage_error(cmd, "%s", err.message)
                                           : cli_fail(cmd, "%s", err.message);
            break;
        }
        glint_image_encode_srgb(f.rgb, w, h, rgb8 + i * 3 * pixels);
        cli_label_frame(&d, rgb8 + i * 3 * pixels, w, h);
        memcpy(spec + i * pixels, f.specular, pixels * sizeof *spec);
        if (i == 0)
            for (size_t k = 0; k < pixels; k++)
                object[k] = f.coverage[k] > 0;
        glint_frame_free(&f);
        cli_progress_update(&bar, i + 1);
    }
    cli_progress_end(&bar);

    double worst = 1;
    for (size_t i = 0; i < count && !status; i++) {
        glint_image_compare(rgb8, rgb8 + i * 3 * pixels, spec, spec + i * pixels, object, w, h,
                            &diff[i]);
        worst = fmax(worst, diff[i].max_abs_diff);
        /* a formula's text can be long: its start, then "..." */
        const char *mn = models[i]->name;
        snprintf(labels[i], sizeof labels[i], "%.*s%s%s", (int)(strlen(mn) > 40 ? 37 : 40), mn,
                 strlen(mn) > 40 ? "..." : "", i == 0 ? " (reference)" : "");
        tiles[i].label = labels[i];
        tiles[i].render = rgb8 + i * 3 * pixels;
    }
    if (!status) {
        /* One scale for every map: the largest difference, rounded up to a
         * power of two (at least 4/255). */
        double scale_max = 4;
        while (scale_max < worst && scale_max < 256)
            scale_max *= 2;
        scale_max = scale_max > 255 ? 255 : scale_max;
        char title[160];
        glint_render_desc shown = d;
        snprintf(title, sizeof title, "%s, n = %g, %s geometry%s", scene_label(name),
                 shown.n ? shown.n : 50.0,
                 shown.geometry == GLINT_GEOMETRY_PHONG ? "R.V (phong)" : "N.H (blinn)",
                 shown.normalize ? ", normalized" : "");
        glint_error err;
        if (glint_montage_write(output, tiles, count, w, h, title, scale_max, &err) != GLINT_OK)
            status = cli_fail(cmd, "%s", err.message);
    }
    if (!status && diffs_out)
        memcpy(diffs_out, diff, count * sizeof *diff);
    if (!status) {
        cli_table t, *tp = table ? table : &t;
        if (cli_compare_table(models, count, diff, format, tp)) {
            status = cli_fail(cmd, "out of memory");
            cli_table_free(tp);
        } else if (!table) {
            cli_table_print(tp, format, stdout);
            cli_table_free(tp);
        }
    }
    glint_mesh_free(&mesh);
    free(rgb8);
    free(spec);
    free(object);
    free(diff);
    free(tiles);
    free(labels);
    return status;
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
        "term exceeds 1/255, over phong's: the paper's bloom zone, measured).",
    .options = options,
    .run = run,
};
