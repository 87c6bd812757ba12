/* glint render: an image of a 3D object lit with one model. */
#include <stdlib.h>

#include "../src/bench/bench.h"
#include "../src/image/image.h"
#include "render_cli.h"

static const cli_option options[] = {
    {CLI_OPT_MODEL, 'm', "model", CLI_LIST, "MODEL",
     "the specular lobe, a name or a formula (default schlick-mod)"},
    CLI_MODEL_OPTION_ROWS,
    CLI_FIXED_OPTION_ROW,
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "FILE.png", "the image, 8-bit sRGB"},
    CLI_RENDER_OPTION_ROWS,
    {0},
};

/* The model: the one -m names (schlick-mod when none), or with --fixed its
 * integer form's wrapper. 0, or the exit status (printed). */
static int take_model(const cli_command *cmd, cli_render_args *a, cli_models *models,
                      glint_render_desc *d)
{
    int status;
    if (a->fx.on) {
        /* the integer form: n whole, the model its glint_model_fixed wrapper */
        uint32_t n;
        if ((status = cli_fixed_exponent(cmd, a->n_opt, d->n ? d->n : 50, &n)) != 0)
            return status;
        if (models->spec_count == 0 &&
            (status = cli_models_take(cmd, models, CLI_OPT_MODEL,
                                      &(cli_match){.name = "-m", .value = "schlick-mod"})) != 0)
            return status;
        if ((status = cli_fixed_resolve(cmd, models, &a->fx, 0)) != 0)
            return status;
        d->model = a->fx.model[0];
        return 0;
    }
    if ((status = cli_models_resolve(cmd, models, 0, 1)) != 0)
        return status;
    d->model = cli_models_single(models, "schlick-mod");
    return 0;
}

static int run_with(const cli_command *cmd, int argc, char **argv, cli_models *models)
{
    cli_render_args a = {0};
    int status = cli_render_parse(cmd, argc, argv, models, "image", NULL, NULL, &a);
    if (status != CLI_RENDER_GO_ON)
        return status;
    glint_render_desc d = a.d;
    if (models->spec_count > 1)
        return cli_usage_error(cmd, "-m given %zu times: render takes one model (glint compare "
                                    "takes several)",
                               models->spec_count);
    glint_render_desc sized = glint_render_desc_resolved(&d);
    uint8_t *srgb = NULL;
    if (!a.pfm && sized.width > 0 && sized.height > 0 && sized.width <= GLINT_RENDER_MAX_SIZE &&
        sized.height <= GLINT_RENDER_MAX_SIZE) {
        /* a PNG alone: the render resolves each tile straight to the PNG's
         * sRGB bytes, and no float frame is made (12 bytes a pixel, and
         * their first touch, a PNG never needs) */
        srgb = glint_image_alloc(3 * (size_t)sized.width * (size_t)sized.height);
        if (!srgb)
            return cli_fail(cmd, "out of memory for a %dx%d image", sized.width, sized.height);
        d.srgb = srgb;
        d.skip_coverage = 1;
    }
    /* The model, the outputs' check and a built-in scene's build run on
     * one core; the other meanwhile opens the chart's font for its labels
     * and takes the bytes' first touch until they are done. Not beside a
     * mesh file's import, which forks: no thread may run then. */
    cli_warmup *warm =
        glint_bench_scene_exists(a.mesh_name)
            ? cli_warmup_start(glint_scene_labelled(a.mesh_name)
                                   ? glint_image_label_size(sized.height)
                                   : 0.0,
                               srgb, srgb ? 3 * (size_t)sized.width * (size_t)sized.height : 0)
            : NULL;
    status = take_model(cmd, &a, models, &d);
    /* a file that cannot be written is found before the render, not after */
    if (!status)
        status = cli_check_outputs(cmd, a.output, a.pfm);
    glint_mesh mesh = {0};
    if (!status)
        status = cli_load_mesh(cmd, a.mesh_name, d.max_triangles, &mesh);
    cli_warmup_wait(warm);
    if (status) {
        free(srgb);
        return status;
    }
    d.mesh = &mesh;
    cli_progress bar;
    cli_progress_start(&bar, "glint render", 1);
    d.progress = cli_progress_callback;
    d.progress_ctx = &bar;
    d.skip_specular = 1; /* the files take the colour alone */
    glint_frame frame;
    glint_error err;
    glint_result r = glint_render(&d, &frame, &err);
    /* the bar's total is the tile count, known once the render has begun */
    cli_progress_end(&bar);
    if (r != GLINT_OK) {
        free(srgb);
        glint_mesh_free(&mesh);
        return r == GLINT_ERR_DOMAIN ? cli_usage_error(cmd, "%s", err.message)
                                     : cli_fail(cmd, "%s", err.message);
    }
    status = cli_write_frame(cmd, &frame, &d, srgb, a.output, a.pfm);
    free(srgb);
    glint_frame_free(&frame);
    glint_mesh_free(&mesh);
    return status;
}

const cli_command cli_cmd_render = {
    .name = "render",
    .summary = "an image of a 3D object lit with one model",
    .synopsis = "[SCENE|MESHFILE] [-m MODEL] [-n N] [options] -o FILE.png",
    .description =
        "Renders a built-in scene (sphere, torus, teapot, chart; sphere-1m, the\n"
        "sphere at 1000 segments and 501 rings, 1 M triangles, as glint bench\n"
        "draws it) or a mesh file\n"
        "(OBJ, PLY, STL, glTF/GLB, whatever assimp reads; default: teapot) with\n"
        "ambient + Lambert diffuse + a specular lobe (any model: a name or a\n"
        "formula), the Blinn model of the paper by default. Shading is in linear light; the PNG\n"
        "is sRGB. With --fixed the lobe is the model's integer form (glint/fixed.h):\n"
        "c rounded to Q0.16, the result a multiple of 1/65536, n whole from 1 to 4096.\n"
        "The mesh is framed from its bounding sphere unless --camera is given.\n"
        "The same command gives the same bytes for any thread count.",
    .options = options,
    .run_models = run_with,
};
