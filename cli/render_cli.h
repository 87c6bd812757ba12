/* What glint render and glint compare share: their scene options, loading
 * the scene or mesh, and writing a frame. */
#ifndef GLINT_CLI_RENDER_H
#define GLINT_CLI_RENDER_H

#include "../src/common/text.h"
#include "../src/image/image.h"
#include "../src/render/render.h"
#include "../src/study/study.h"
#include "cli.h"
#include "fixed.h"

enum cli_render_option {
    OPT_N = 1, OPT_OUTPUT, OPT_SIZE, OPT_CAMERA, OPT_FOV, OPT_LIGHT, OPT_DIFFUSE,
    OPT_SPECULAR, OPT_AMBIENT, OPT_GEOMETRY, OPT_NORMALIZE, OPT_SSAA, OPT_THREADS, OPT_PFM,
    OPT_MAX_TRIANGLES,
    OPT_FORMAT, OPT_FLIP_MAP, OPT_PPD, /* compare only */
    OPT_PROGRESS /* report only */
};

/* The ranges of the scene's values, stated in the help: the renderer's
 * own (render.h), and the command's for the camera. */
#define CLI_COLOUR_MAX GLINT_RENDER_COLOUR_MAX       /* each component of a colour */
#define CLI_INTENSITY_MAX GLINT_RENDER_INTENSITY_MAX /* a light's intensity */
#define CLI_POSITION_MAX GLINT_RENDER_POSITION_MAX   /* a point light's coordinates */
#define CLI_CAMERA_DISTANCE_MAX 1e6     /* in bounding radii */
#define CLI_FOV_MIN 0.01
#define CLI_FOV_MAX 179.0

/* The option rows both commands take (everything but -m and -o). */
#define CLI_RENDER_OPTION_ROWS \
    {OPT_N, 'n', "exponent", CLI_VALUE, "N", "the specular exponent (default 50)"}, \
    {OPT_SIZE, 0, "size", CLI_VALUE, "WxH", "in pixels, 1 to 16384 a side (default 800x600)"}, \
    {OPT_CAMERA, 0, "camera", CLI_VALUE, "AZ,EL,DIST", \
     "orbit camera: azimuth (any) and elevation (-90 to 90) in degrees,\n" \
     "distance in bounding radii (> 0, at most 1e6) (default 30,20,3)"}, \
    {OPT_FOV, 0, "fov", CLI_VALUE, "DEG", "vertical field of view, 0.01 to 179 (default 40)"}, \
    {OPT_LIGHT, 0, "light", CLI_LIST, "KIND:X,Y,Z[:R,G,B[:I]]", \
     "dir:X,Y,Z (towards the light: any length but 0) or point:X,Y,Z (its\n" \
     "position, each within +-1e150), with an optional linear colour (each\n" \
     "0 to 10000) and intensity (> 0, at most 1e6); repeat for several (up\n" \
     "to 8). Default: one white light from the upper left, on the camera's\n" \
     "side. An image whose values overflow a float anyway is refused"}, \
    {OPT_DIFFUSE, 0, "diffuse", CLI_VALUE, "R,G,B", \
     "diffuse colour, linear, each 0 to 10000 (default 0.5,0.12,0.08)"}, \
    {OPT_SPECULAR, 0, "specular", CLI_VALUE, "R,G,B", \
     "specular colour, linear, each 0 to 10000 (default 1,1,1)"}, \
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

/* What glint render and glint compare read from their command lines. */
typedef struct cli_render_args {
    glint_render_desc d;   /* the command's defaults going in */
    const char *mesh_name; /* the scene or mesh file: "teapot" when none is given */
    const char *output;    /* -o FILE.png, which must be given */
    const char *pfm;
    char n_opt[48]; /* -n as it was written ("-n" without it): the integer forms' messages */
    cli_fixed fx;
} cli_render_args;

/* A command's own options, seen before the shared ones: -1 for an option
 * that is not its own, 0 when taken, else the exit status (printed). */
typedef int (*cli_render_own_fn)(const cli_command *cmd, int id, const cli_match *m, void *ctx);

enum { CLI_RENDER_GO_ON = -1 };
/* Reads the whole command line into a (its d already holding the command's
 * defaults): the shared rows, -o (whose message calls the PNG `output_what`),
 * --fixed and, through own (or NULL), the command's own options. Returns
 * CLI_RENDER_GO_ON when the command goes on; else the exit status (0 after
 * --help, 2 after a message). */
int cli_render_parse(const cli_command *cmd, int argc, char **argv, cli_models *models,
                     const char *output_what, cli_render_own_fn own, void *ctx,
                     cli_render_args *a);
/* Applies one parsed option (or the positional scene name) of the shared
 * set to d; returns 0 or the exit status after printing why. */
int cli_render_options(const cli_command *cmd, int id, const cli_match *m, glint_render_desc *d,
                       const char **mesh_name, const char **pfm);
/* --max-triangles N into d->max_triangles; returns 0 or 2 (printed). */
int cli_parse_max_triangles(const cli_command *cmd, const cli_match *m, glint_render_desc *d);
/* A built-in scene by name, else a mesh file, of at most max_triangles
 * triangles (0: GLINT_MESH_MAX_TRIANGLES); returns 0 or 1 (printed). */
int cli_load_mesh(const cli_command *cmd, const char *name, size_t max_triangles, glint_mesh *mesh);
/* That each file (pfm may be NULL) can be written, before any work; 0 or 1
 * (printed). */
int cli_check_outputs(const cli_command *cmd, const char *png, const char *pfm);
/* What a render command can do on the second core while the first builds
 * the scene, on one core alone: open the labels' font (font_px > 0), then
 * take the first touch of the image's bytes (size > 0: the system zeroes
 * every new page, about 3 ms for a 1920x1080 PNG's bytes in a virtual
 * machine). NULL when there is nothing to do or no thread starts; the
 * render then pays as before. cli_warmup_wait, once the caller is ready
 * to render, stops the touch where it has got to (the render's threads
 * take the rest), waits for the font, and frees it (NULL: nothing); call
 * it before the render writes those bytes. */
typedef struct cli_warmup cli_warmup;
cli_warmup *cli_warmup_start(double font_px, void *bytes, size_t size);
void cli_warmup_wait(cli_warmup *w);
/* The frame as an sRGB PNG with the labels (and a linear PFM when pfm is
 * not NULL): both files or neither. A frame with a value that is not
 * finite (colours and lights whose product overflows) is refused.
 * srgb: the frame's bytes when the render made them (desc.srgb: the
 * frame has no floats, and pfm is NULL); NULL: encoded here from rgb. */
int cli_write_frame(const cli_command *cmd, const glint_frame *frame, const glint_render_desc *d,
                    uint8_t *srgb, const char *png, const char *pfm);

#endif
