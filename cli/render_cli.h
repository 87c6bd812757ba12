/* What glint render and glint compare share: their scene options, loading
 * the scene or mesh, and writing a frame. */
#ifndef GLINT_CLI_RENDER_H
#define GLINT_CLI_RENDER_H

#include "../src/image/image.h"
#include "../src/render/render.h"
#include "cli.h"

enum cli_render_option {
    OPT_N = 1, OPT_OUTPUT, OPT_SIZE, OPT_CAMERA, OPT_FOV, OPT_LIGHT, OPT_DIFFUSE,
    OPT_SPECULAR, OPT_AMBIENT, OPT_GEOMETRY, OPT_NORMALIZE, OPT_SSAA, OPT_THREADS, OPT_PFM,
    OPT_MAX_TRIANGLES,
    OPT_FORMAT /* compare only */
};

/* The option rows both commands take (everything but -m and -o). */
#define CLI_RENDER_OPTION_ROWS \
    {OPT_N, 'n', "exponent", CLI_VALUE, "N", "the specular exponent (default 50)"}, \
    {OPT_SIZE, 0, "size", CLI_VALUE, "WxH", "in pixels, 1 to 16384 a side (default 800x600)"}, \
    {OPT_CAMERA, 0, "camera", CLI_VALUE, "AZ,EL,DIST", \
     "orbit camera: azimuth and elevation in degrees, distance in bounding\n" \
     "radii (default 30,20,3)"}, \
    {OPT_FOV, 0, "fov", CLI_VALUE, "DEG", "vertical field of view (default 40)"}, \
    {OPT_LIGHT, 0, "light", CLI_VALUE, "KIND:X,Y,Z[:R,G,B[:I]]", \
     "dir:X,Y,Z (towards the light) or point:X,Y,Z (its position), with an\n" \
     "optional linear colour and intensity; repeat for several (up to 8).\n" \
     "Default: one white light from the upper left, on the camera's side"}, \
    {OPT_DIFFUSE, 0, "diffuse", CLI_VALUE, "R,G,B", "diffuse colour, linear (default 0.5,0.12,0.08)"}, \
    {OPT_SPECULAR, 0, "specular", CLI_VALUE, "R,G,B", "specular colour, linear (default 1,1,1)"}, \
    {OPT_AMBIENT, 0, "ambient", CLI_VALUE, "A", "ambient share of the diffuse colour (default 0.04)"}, \
    {OPT_GEOMETRY, 0, "geometry", CLI_VALUE, "blinn|phong", \
     "the lobe of N.H (blinn, default, as in the paper) or of R.V (phong)"}, \
    {OPT_NORMALIZE, 0, "normalize", CLI_FLAG, NULL, \
     "scale the lobe by 1 / energy_ratio, so that every model reflects as\n" \
     "much light in all as cos^n"}, \
    {OPT_SSAA, 0, "ssaa", CLI_VALUE, "K", "K x K samples a pixel, 1 to 8 (default 1)"}, \
    {OPT_THREADS, 'j', "threads", CLI_VALUE, "T", "worker threads (default: one per core)"}, \
    {OPT_PFM, 0, "pfm", CLI_VALUE, "FILE.pfm", "also the linear float image"}, \
    CLI_MAX_TRIANGLES_ROW

/* --max-triangles, which glint report takes too. */
#define CLI_MAX_TRIANGLES_ROW \
    {OPT_MAX_TRIANGLES, 0, "max-triangles", CLI_VALUE, "N", \
     "refuse a scene or mesh file of more than N triangles, 1 to 4294967295\n" \
     "(default 50000000); a file that declares its count (PLY, OFF, STL) is\n" \
     "refused before it is read"}

/* Applies one parsed option (or the positional scene name) of the shared
 * set to d; returns 0 or the exit status after printing why. */
int cli_render_options(const cli_command *cmd, int id, const cli_match *m, glint_render_desc *d,
                       const char **mesh_name, const char **pfm);
/* --max-triangles N into d->max_triangles; returns 0 or 2 (printed). */
int cli_parse_max_triangles(const cli_command *cmd, const cli_match *m, glint_render_desc *d);
/* 1 if s ends with suffix, in any case. */
int cli_ends_with(const char *s, const char *suffix);
/* A glint_render_desc progress callback driving a cli_progress (ctx). */
void cli_render_progress(size_t done, size_t total, void *ctx);
/* A built-in scene by name, else a mesh file, of at most max_triangles
 * triangles (0: GLINT_MESH_MAX_TRIANGLES); returns 0 or 1 (printed). */
int cli_load_mesh(const cli_command *cmd, const char *name, size_t max_triangles, glint_mesh *mesh);
/* The mesh's group labels (the chart's "n = 50"), drawn into the image. */
void cli_label_frame(const glint_render_desc *d, uint8_t *rgb8, int width, int height);
/* The frame as an sRGB PNG with the labels (and a linear PFM when pfm is
 * not NULL). */
int cli_write_frame(const cli_command *cmd, const glint_frame *frame, const glint_render_desc *d,
                    const char *png, const char *pfm);

/* Renders the scene once per model of models (models[0] is the reference
 * every error map is against), writes the sheet to output and the
 * metrics: into table when it is not NULL (the caller prints and frees
 * it, its cells formatted for `format`), else on stdout. Returns 0 or the
 * exit status after printing why. */
int cli_compare(const cli_command *cmd, glint_render_desc d, const char *name,
                const glint_model *const *models, size_t count, const char *output,
                cli_format format, cli_table *table, glint_image_diff *diffs_out);
/* compare's table: a row per model (psnr_db inf for phong itself). Returns
 * 0, or -1 when out of memory. */
int cli_compare_table(const glint_model *const *models, size_t count,
                      const glint_image_diff *diff, cli_format format, cli_table *t);

#endif
