/* study.h — the comparison study behind glint compare and the report's
 * renders: one scene rendered once per model, each render compared with
 * the reference's (the first model), the error maps on one colour scale,
 * and the sheet that shows them side by side.
 *
 *     glint_study_desc s = {.render = {.mesh = &mesh, .width = 400, .height = 300},
 *                           .models = models, .count = count,
 *                           .scene = "teapot", .sheet = "sheet.png"};
 *     glint_image_diff diff[count];
 *     if (glint_study_run(&s, diff, &err) != GLINT_OK)   // checks the sheet's size first
 *         return fail(err.message);
 *     glint_table t;
 *     glint_compare_table(&t, models, count, diff, GLINT_TABLE_CSV);
 *
 * Nothing here prints. Internal to the tool (not installed).
 */
#ifndef GLINT_STUDY_H
#define GLINT_STUDY_H

#include <stddef.h>
#include <stdint.h>

#include "../image/image.h"
#include "../render/render.h"
#include "../table/table.h"

typedef struct glint_study_desc {
    /* The scene: its mesh, width and height set (no default size here);
     * its model is ignored (each of models in turn). */
    glint_render_desc render;
    const glint_model *const *models; /* count models; models[0] is the reference */
    size_t count;
    const char *scene; /* a built-in scene's name or a mesh's path: the title names its file */
    const char *sheet; /* the PNG to write; NULL: none (the numbers alone) */
    /* FLIP's pixels per degree (0: GLINT_FLIP_DEFAULT_PPD, 67), and
     * whether the sheet shows each model's FLIP map under its error map. */
    double ppd;
    int flip_maps;
    /* Optional, for a mesh whose groups stand side by side across the
     * image (the chart's spheres in their row): FLIP per group, over the
     * pixels of the group, [model * GLINT_MESH_MAX_GROUPS + group] for the
     * mesh's groups (glint_study_group_pixels says which pixels). */
    struct glint_study_group_flip *group_flip;
    /* Optional: called after each render with how many are done. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_study_desc;

/* FLIP over one group's pixels: the mean and weighted median of the
 * whole image's map there (glint_flip_stats_of), and how many pixels;
 * both NAN and 0 pixels for a group that covers none. */
typedef struct glint_study_group_flip {
    double mean, median;
    size_t pixels;
} glint_study_group_flip;

/* Which group each pixel the object covers (object nonzero) belongs to:
 * the group whose label's anchor (glint_mesh_group.label_at), projected,
 * lies nearest across the image, a group at most GLINT_MESH_MAX_GROUPS;
 * 255 for a pixel off the object, and for every pixel when the mesh has
 * fewer than two groups or a label's anchor does not project. Meant for
 * groups that stand side by side, as the chart's spheres with their
 * labels under them: a sphere's pixels are nearer its own label across
 * than any other's. */
void glint_study_group_pixels(const glint_render_desc *d, const uint8_t *object, int width,
                              int height, uint8_t *group);

/* GLINT_ERR_DOMAIN, naming the limit, when the sheet of count tiles of the
 * render's size would be over GLINT_MONTAGE_MAX_SIDE a side;
 * GLINT_ERR_INVALID for no models or a size not set. Cheap, and needs no
 * mesh yet: glint_study_run calls it before it renders anything. */
glint_result glint_study_check(const glint_study_desc *desc, glint_error *err);

/* Renders every model, compares each render with the reference's over the
 * pixels the object covers in the reference's (and with LDR-FLIP over the
 * whole image, as glint diff does on the two PNGs), writes the sheet and
 * fills diffs[0 .. count-1]. Fails as glint_study_check (and GLINT_ERR_INVALID
 * without a mesh or scene), as glint_render, and
 * with GLINT_ERR_INVALID when the object covers no pixel of the
 * reference's render (every metric would be 0 / 0): then nothing is
 * written. */
glint_result glint_study_run(const glint_study_desc *desc, glint_image_diff *diffs,
                             glint_error *err);

/* The error maps' scale, in 1/255: glint_image_error_scale of the largest
 * max_abs_diff of diffs (a power of two, at least 4 and at most 255). */
double glint_study_scale(const glint_image_diff *diffs, size_t count);

/* The mesh's group labels (the chart's "n = 50") drawn into the 8-bit
 * sRGB image of the render d describes. frame: that render's frame, whose
 * camera's framing (bounds_centre, bounds_radius) places them without
 * reading the mesh again; NULL: found from d's mesh. */
void glint_study_label_frame(const glint_render_desc *d, const glint_frame *frame, uint8_t *rgb8,
                             int width, int height);

/* The models of a comparison of integer forms: the reference, then for
 * each form its float model (when it has one: lut256 has none) and the
 * form itself (a glint_model_fixed model), so that each integer panel
 * stands right of its float one. Writes at most cap models to out and
 * returns how many there are in all (1 + count + those with a source). */
size_t glint_study_fixed_models(const glint_model *reference, const glint_model *const *source,
                                const glint_model *const *fixed, size_t count,
                                const glint_model **out, size_t cap);

/* compare's table: a row per model (psnr_db inf for the reference itself),
 * rounded for people, %.9g for tools. Returns 0, or -1 when out of
 * memory. */
int glint_compare_table(glint_table *t, const glint_model *const *models, size_t count,
                        const glint_image_diff *diffs, glint_table_format format);

#endif
