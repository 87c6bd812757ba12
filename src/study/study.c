/* The comparison study: every model rendered, compared with the reference,
 * and laid out on one sheet. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../image/flip.h"
#include "study.h"

glint_result glint_study_check(const glint_study_desc *desc, glint_error *err)
{
    if (!desc || !desc->models || desc->count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "a comparison needs at least one model");
    const glint_render_desc *d = &desc->render;
    if (d->width < 1 || d->height < 1)
        return glint__fail(err, GLINT_ERR_INVALID, "a comparison needs its render's size");
    size_t width, height;
    glint_montage_size(desc->count, d->width, d->height, 1, desc->flip_maps, &width, &height);
    if (width > GLINT_MONTAGE_MAX_SIDE || height > GLINT_MONTAGE_MAX_SIDE)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "a sheet of %zu tiles of %dx%d would be %zux%zu pixels: over the "
                           "limit of %d pixels a side",
                           desc->count, d->width, d->height, width, height,
                           GLINT_MONTAGE_MAX_SIDE);
    return GLINT_OK;
}

double glint_study_scale(const glint_image_diff *diffs, size_t count)
{
    double worst = 1;
    for (size_t i = 0; i < count; i++)
        worst = fmax(worst, diffs[i].max_abs_diff);
    return glint_image_error_scale(worst);
}

void glint_study_label_frame(const glint_render_desc *d, const glint_frame *frame, uint8_t *rgb8,
                             int width, int height)
{
    const glint_mesh *mesh = d->mesh;
    const char *text[GLINT_MESH_MAX_GROUPS];
    glint_vec3 at[GLINT_MESH_MAX_GROUPS];
    double px[GLINT_MESH_MAX_GROUPS], py[GLINT_MESH_MAX_GROUPS];
    double x[GLINT_MESH_MAX_GROUPS], y[GLINT_MESH_MAX_GROUPS];
    int ok[GLINT_MESH_MAX_GROUPS];
    size_t labelled = 0, count = 0;
    size_t groups = mesh->group_count < GLINT_MESH_MAX_GROUPS ? mesh->group_count
                                                              : GLINT_MESH_MAX_GROUPS;
    for (size_t g = 0; g < groups; g++)
        if (mesh->group[g].label[0]) {
            at[labelled] = mesh->group[g].label_at;
            text[labelled++] = mesh->group[g].label;
        }
    /* one camera for every label (its framing the frame's, or read from
     * the whole mesh) */
    if (!labelled ||
        (frame ? glint_render_project_points_framed(d, frame->bounds_centre, frame->bounds_radius,
                                                    at, labelled, px, py, ok, NULL)
               : glint_render_project_points(d, at, labelled, px, py, ok, NULL)) != GLINT_OK)
        return;
    for (size_t i = 0; i < labelled; i++)
        if (ok[i]) {
            text[count] = text[i];
            x[count] = px[i];
            y[count++] = py[i];
        }
    glint_image_draw_labels(rgb8, width, height, text, x, y, count,
                            glint_image_label_size(height));
}

/* The title names a mesh by its file, not its whole path. */
static const char *scene_label(const char *name)
{
    const char *slash = strrchr(name, '/');
    return slash ? slash + 1 : name;
}

/* Each model's render (sRGB with the labels, and its specular term), the
 * pixels the reference covers. */
typedef struct renders {
    uint8_t *rgb8;  /* count * 3 * pixels */
    float *spec;    /* count * pixels */
    uint8_t *object; /* pixels */
    float **flip;    /* count FLIP maps (flip_maps), else NULL */
} renders;

/* One kept renderer for every model (its arrays and pages made once), each
 * frame resolved straight to its sRGB bytes in out->rgb8: the float colour
 * is never made; the specular term and the coverage are. */
static glint_result render_all(const glint_study_desc *desc, renders *out, glint_error *err)
{
    glint_render_desc d = desc->render;
    int w = d.width, h = d.height;
    size_t pixels = (size_t)w * (size_t)h;
    glint_renderer *rd = glint_renderer_create();
    if (!rd)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    glint_frame f = {0};
    glint_result r = GLINT_OK;
    d.skip_specular = 0; /* the error maps' specular term, the first's coverage */
    d.skip_coverage = 0;
    for (size_t i = 0; i < desc->count && r == GLINT_OK; i++) {
        d.model = desc->models[i];
        d.srgb = out->rgb8 + i * 3 * pixels;
        if ((r = glint_renderer_draw(rd, &d, &f, err)) != GLINT_OK)
            break;
        if (i == 0) {
            size_t covered = 0;
            for (size_t k = 0; k < pixels; k++)
                covered += out->object[k] = f.coverage[k] > 0;
            if (!covered) {
                r = glint__fail(err, GLINT_ERR_INVALID,
                                "the object covers no pixel of the %dx%d image (is the "
                                "camera too far from it?): nothing to compare",
                                w, h);
                break;
            }
        }
        glint_study_label_frame(&d, &f, out->rgb8 + i * 3 * pixels, w, h);
        memcpy(out->spec + i * pixels, f.specular, pixels * sizeof *out->spec);
        if (desc->progress)
            desc->progress(i + 1, desc->count, desc->progress_ctx);
    }
    glint_frame_free(&f);
    glint_renderer_destroy(rd);
    return r;
}

/* The sheet: a column per model, its label (a long formula cut to its
 * start and "..."), one colour scale for every map. */
static glint_result write_sheet(const glint_study_desc *desc, const renders *rs,
                                const glint_image_diff *diffs, glint_error *err)
{
    const glint_render_desc *d = &desc->render;
    size_t count = desc->count, pixels = (size_t)d->width * (size_t)d->height;
    glint_montage_tile *tiles = malloc(count * sizeof *tiles);
    char (*labels)[64] = malloc(count * sizeof *labels);
    glint_result r;
    if (!tiles || !labels) {
        r = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    } else {
        for (size_t i = 0; i < count; i++) {
            const char *mn = desc->models[i]->name;
            int cut = strlen(mn) > 40;
            snprintf(labels[i], sizeof labels[i], "%.*s%s%s", cut ? 37 : 40, mn,
                     cut ? "..." : "", i == 0 ? " (reference)" : "");
            tiles[i].label = labels[i];
            tiles[i].render = rs->rgb8 + i * 3 * pixels;
            tiles[i].flip = rs->flip ? rs->flip[i] : NULL;
        }
        char title[160];
        snprintf(title, sizeof title, "%s, n = %g, %s geometry%s", scene_label(desc->scene),
                 d->n ? d->n : GLINT_RENDER_DEFAULT_N,
                 d->geometry == GLINT_GEOMETRY_PHONG ? "R.V (phong)" : "N.H (blinn)",
                 d->normalize ? ", normalized" : "");
        r = glint_montage_write(desc->sheet, tiles, count, d->width, d->height, title,
                                glint_study_scale(diffs, count), err);
    }
    free(tiles);
    free(labels);
    return r;
}

void glint_study_group_pixels(const glint_render_desc *d, const uint8_t *object, int width,
                              int height, uint8_t *group)
{
    size_t pixels = (size_t)width * (size_t)height;
    memset(group, 255, pixels);
    const glint_mesh *mesh = d->mesh;
    size_t groups = mesh->group_count < GLINT_MESH_MAX_GROUPS ? mesh->group_count
                                                              : GLINT_MESH_MAX_GROUPS;
    if (groups < 2)
        return;
    double x[GLINT_MESH_MAX_GROUPS];
    for (size_t g = 0; g < groups; g++) {
        double y;
        if (glint_render_project(d, mesh->group[g].label_at, &x[g], &y, NULL) != GLINT_OK)
            return;
    }
    for (int py = 0; py < height; py++)
        for (int px = 0; px < width; px++) {
            size_t i = (size_t)py * (size_t)width + (size_t)px;
            if (!object[i])
                continue;
            size_t best = 0;
            for (size_t g = 1; g < groups; g++)
                if (fabs(px + 0.5 - x[g]) < fabs(px + 0.5 - x[best]))
                    best = g;
            group[i] = (uint8_t)best;
        }
}

/* FLIP's map pooled over each group's pixels, into out[0 ..
 * GLINT_MESH_MAX_GROUPS - 1]; values: room for the map's. */
static glint_result pool_groups(const float *map, const uint8_t *group, size_t pixels,
                                float *values, glint_study_group_flip *out, glint_error *err)
{
    for (size_t g = 0; g < GLINT_MESH_MAX_GROUPS; g++) {
        size_t k = 0;
        for (size_t i = 0; i < pixels; i++)
            if (group[i] == g)
                values[k++] = map[i];
        glint_flip_stats st = {NAN, NAN, NAN, NAN, NAN};
        if (k) {
            glint_result r = glint_flip_stats_of(values, k, &st, err);
            if (r != GLINT_OK)
                return r;
        }
        out[g] = (glint_study_group_flip){st.mean, st.weighted_median, k};
    }
    return GLINT_OK;
}

glint_result glint_study_run(const glint_study_desc *desc, glint_image_diff *diffs,
                             glint_error *err)
{
    glint_result r = glint_study_check(desc, err);
    if (r != GLINT_OK)
        return r;
    if (!desc->render.mesh || !desc->scene)
        return glint__fail(err, GLINT_ERR_INVALID, "a comparison needs a mesh and a scene name");
    size_t count = desc->count;
    int w = desc->render.width, h = desc->render.height;
    size_t pixels = (size_t)w * (size_t)h;
    renders rs = {malloc(count * 3 * pixels), malloc(count * pixels * sizeof(float)),
                  malloc(pixels), desc->flip_maps ? calloc(count, sizeof(float *)) : NULL};
    double ppd = desc->ppd > 0 ? desc->ppd : GLINT_FLIP_DEFAULT_PPD;
    /* per group: which group each pixel is, and room to gather a group's */
    uint8_t *group = desc->group_flip ? malloc(pixels) : NULL;
    float *values = desc->group_flip ? malloc(pixels * sizeof *values) : NULL;
    if (!rs.rgb8 || !rs.spec || !rs.object || (desc->flip_maps && !rs.flip) ||
        (desc->group_flip && (!group || !values))) {
        r = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    } else if ((r = render_all(desc, &rs, err)) == GLINT_OK) {
        if (group)
            glint_study_group_pixels(&desc->render, rs.object, w, h, group);
        for (size_t i = 0; i < count && r == GLINT_OK; i++) {
            const uint8_t *img = rs.rgb8 + i * 3 * pixels;
            glint_image_compare(rs.rgb8, img, rs.spec, rs.spec + i * pixels, rs.object, w, h,
                                &diffs[i]);
            float *map = NULL;
            r = glint_image_flip_diff(rs.rgb8, img, w, h, ppd, &diffs[i],
                                      rs.flip || group ? &map : NULL, err);
            if (r == GLINT_OK && group)
                r = pool_groups(map, group, pixels, values,
                                desc->group_flip + i * GLINT_MESH_MAX_GROUPS, err);
            if (rs.flip)
                rs.flip[i] = map;
            else
                free(map);
        }
        if (r == GLINT_OK && desc->sheet)
            r = write_sheet(desc, &rs, diffs, err);
    }
    for (size_t i = 0; rs.flip && i < count; i++)
        free(rs.flip[i]);
    free(rs.flip);
    free(group);
    free(values);
    free(rs.rgb8);
    free(rs.spec);
    free(rs.object);
    return r;
}

size_t glint_study_fixed_models(const glint_model *reference, const glint_model *const *source,
                                const glint_model *const *fixed, size_t count,
                                const glint_model **out, size_t cap)
{
    size_t used = 0;
    const glint_model *row[2];
    for (size_t i = 0; i <= count; i++) {
        size_t k = 0;
        if (i == 0) {
            row[k++] = reference;
        } else {
            if (source[i - 1])
                row[k++] = source[i - 1];
            row[k++] = fixed[i - 1];
        }
        for (size_t j = 0; j < k; j++, used++)
            if (used < cap)
                out[used] = row[j];
    }
    return used;
}

int glint_compare_table(glint_table *t, const glint_model *const *models, size_t count,
                        const glint_image_diff *diffs, glint_table_format format)
{
    static const glint_column cols[] = {
        {"model", GLINT_COLUMN_TEXT},
        {"psnr_db", GLINT_COLUMN_NUMBER},
        {"ssim", GLINT_COLUMN_NUMBER},
        {"max_abs_diff", GLINT_COLUMN_NUMBER},
        {"pct_pixels_off", GLINT_COLUMN_NUMBER},
        {"highlight_area_ratio", GLINT_COLUMN_NUMBER},
        {"flip_mean", GLINT_COLUMN_NUMBER},
        {"flip_median", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int people = glint_table_for_people(format);
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const glint_image_diff *e = &diffs[i];
        bad |= glint_table_cell(t, "%s", models[i]->name);
        if (people) {
            bad |= glint_table_cell(t, isinf(e->psnr_db) ? "inf" : "%.2f", e->psnr_db);
            bad |= glint_table_cell(t, "%.5f", e->ssim);
            bad |= glint_table_cell(t, "%.0f", e->max_abs_diff);
            bad |= glint_table_cell(t, "%.2f", e->pct_pixels_off);
            bad |= glint_table_cell(t, "%.3f", e->highlight_area_ratio);
            bad |= glint_table_cell(t, "%.5f", e->flip_mean);
            bad |= glint_table_cell(t, "%.5f", e->flip_median);
        } else {
            const double v[7] = {e->psnr_db, e->ssim, e->max_abs_diff, e->pct_pixels_off,
                                 e->highlight_area_ratio, e->flip_mean, e->flip_median};
            for (int k = 0; k < 7; k++) {
                char buf[32];
                glint_format_g9(buf, sizeof buf, v[k]);
                bad |= glint_table_cell(t, "%s", buf);
            }
        }
    }
    return bad;
}
