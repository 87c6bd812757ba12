/* glint render: an image of a 3D object lit with one model. */
#include <string.h>

#include "render_cli.h"

static const cli_option options[] = {
    {OPT_MODEL, 'm', "model", CLI_VALUE, "MODEL", "the specular lobe (default schlick-mod)"},
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "FILE.png", "the image, 8-bit sRGB"},
    CLI_RENDER_OPTION_ROWS,
    {0},
};

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    glint_render_desc d = {.model = GLINT_MODEL_SCHLICK_MOD};
    const char *mesh_name = NULL, *output = NULL, *pfm = NULL;
    cli_parser_init(&p, cmd, argc, argv);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        if (id == CLI_HELP)
            return CLI_EXIT_OK;
        if (id == CLI_ERROR)
            return CLI_EXIT_USAGE;
        if (id == OPT_MODEL) {
            const glint_model *model;
            glint_error err;
            if (glint_model_lookup(m.value, &model, &err) != GLINT_OK)
                return cli_usage_error(cmd, "%s: %s", m.name, err.message);
            d.model = model->id;
            continue;
        }
        if (id == OPT_OUTPUT) {
            if (!cli_ends_with(m.value, ".png"))
                return cli_usage_error(cmd, "%s %s: the image must end in .png", m.name, m.value);
            output = m.value;
            continue;
        }
        int status = cli_render_options(cmd, id, &m, &d, &mesh_name, &pfm);
        if (status)
            return status;
    }
    if (!output)
        return cli_usage_error(cmd, "missing -o FILE.png");

    glint_mesh mesh = {0};
    int status = cli_load_mesh(cmd, mesh_name ? mesh_name : "teapot", &mesh);
    if (status)
        return status;
    d.mesh = &mesh;
    cli_progress bar;
    cli_progress_start(&bar, "glint render", 1);
    d.progress = cli_render_progress;
    d.progress_ctx = &bar;
    glint_frame frame;
    glint_error err;
    glint_result r = glint_render(&d, &frame, &err);
    /* the bar's total is the tile count, known once the render has begun */
    cli_progress_end(&bar);
    if (r != GLINT_OK) {
        glint_mesh_free(&mesh);
        return r == GLINT_ERR_DOMAIN ? cli_usage_error(cmd, "%s", err.message)
                                     : cli_fail(cmd, "%s", err.message);
    }
    status = cli_write_frame(cmd, &frame, &d, output, pfm);
    glint_frame_free(&frame);
    glint_mesh_free(&mesh);
    return status;
}

const cli_command cli_cmd_render = {
    .name = "render",
    .summary = "an image of a 3D object lit with one model",
    .synopsis = "[SCENE|MESHFILE] [-m MODEL] [-n N] [options] -o FILE.png",
    .description =
        "Renders a built-in scene (sphere, torus, teapot, chart) or a mesh file\n"
        "(OBJ, PLY, STL, glTF/GLB, whatever assimp reads; default: teapot) with\n"
        "ambient + Lambert diffuse + a specular lobe from the model table, the\n"
        "Blinn model of the paper by default. Shading is in linear light; the PNG\n"
        "is sRGB. The mesh is framed from its bounding sphere unless --camera is\n"
        "given. The same command gives the same bytes for any thread count.",
    .options = options,
    .run = run,
};
