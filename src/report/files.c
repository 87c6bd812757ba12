/* The files beside the report's page: the tables, the figures and the
 * compare sheets of the renders, each written atomically. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../io/atomic.h"
#include "../plot/figures.h"
#include "../study/study.h"
#include "page.h"

static void step(const glint_report_files *f, const char *what)
{
    if (f->step)
        f->step(what, f->step_ctx);
}

static glint_result out_of_memory(glint_error *err)
{
    return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
}

static char *join(const char *dir, const char *name)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *p = malloc(len);
    if (p)
        snprintf(p, len, "%s/%s", dir, name);
    return p;
}

/* The table t as dir/name, atomically. */
static glint_result write_table(const char *dir, const char *name, const glint_table *t,
                                glint_table_format format, glint_error *err)
{
    char *path = join(dir, name);
    if (!path)
        return out_of_memory(err);
    glint_atomic_file out;
    glint_result r = glint_atomic_open(&out, path, err);
    free(path);
    if (r != GLINT_OK)
        return r;
    glint_table_print(t, format, out.file);
    return glint_atomic_commit(&out, err);
}

/* The section on a GPU's table and figure, where it was measured. */
static glint_result write_gpu(const glint_report_files *f, glint_error *err)
{
    if (!f->gpu || !f->gpu->measured)
        return GLINT_OK;
    static const struct {
        const char *name;
        glint_table_format format;
    } tables[] = {{"gpu.csv", GLINT_TABLE_CSV}, {"gpu.md", GLINT_TABLE_MARKDOWN}};
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++) {
        step(f, tables[i].name);
        glint_table t;
        glint_result r = glint_report_gpu_table(&t, f->gpu, tables[i].format)
                             ? out_of_memory(err)
                             : write_table(f->dir, tables[i].name, &t, tables[i].format, err);
        glint_table_free(&t);
        if (r != GLINT_OK)
            return r;
    }
    for (int svg = 0; svg < 2; svg++) {
        const char *name = svg ? "fig-gpu-cost.svg" : "fig-gpu-cost.png";
        step(f, name);
        char *path = join(f->dir, name);
        if (!path)
            return out_of_memory(err);
        glint_result r = glint_report_gpu_figure(f->gpu, path, err);
        free(path);
        if (r != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

static glint_result write_tables(const glint_report_files *f, glint_error *err)
{
    static const struct {
        const char *name;
        int fits;
        glint_table_format format;
    } tables[] = {{"metrics.csv", 0, GLINT_TABLE_CSV}, {"metrics.md", 0, GLINT_TABLE_MARKDOWN},
                  {"fits.csv", 1, GLINT_TABLE_CSV},    {"fits.md", 1, GLINT_TABLE_MARKDOWN}};
    const glint_report *d = f->report;
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++) {
        step(f, tables[i].name);
        glint_table t;
        int bad = tables[i].fits ? glint_report_fits_table(&t, d, tables[i].format)
                                 : glint_metrics_table(&t, d->models, d->model_count, d->n,
                                                       d->n_count, d->metrics, tables[i].format);
        glint_result r = bad ? out_of_memory(err)
                             : write_table(f->dir, tables[i].name, &t, tables[i].format, err);
        glint_table_free(&t);
        if (r != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

/* One figure as path: the figure's own models, then the added ones. */
/* The figure's PNG and SVG, the data computed once for both. */
static glint_result write_figure(const glint_report_files *f, const glint_figure *fig,
                                 const char *png, const char *svg, glint_error *err)
{
    const glint_report *d = f->report;
    const glint_model *shown[GLINT_FIGURE_MAX_MODELS];
    size_t count = 0;
    if (d->added_count) {
        if (fig->default_models)
            for (size_t i = 0; i < fig->default_model_count; i++)
                shown[count++] = glint_model_find(fig->default_models[i]);
        else
            for (size_t i = 0; i < d->table_count && count + 1 < GLINT_FIGURE_MAX_MODELS; i++)
                shown[count++] = d->models[i];
        for (size_t i = 0; i < d->added_count && count + 1 < GLINT_FIGURE_MAX_MODELS; i++)
            shown[count++] = d->added[i];
    }
    if (strcmp(fig->name, "fixed-error") == 0) {
        /* from the section's own measurements: the same numbers, measured once */
        const glint_report_fixed *x = f->fixed;
        glint_figure_fixed_data data = {x->form, x->model, GLINT_REPORT_FIXED_FORMS,
                                        x->n,    x->n_count, x->error};
        glint_result r = glint_figure_fixed_error_write(&data, 0, 0, png, err);
        return r != GLINT_OK ? r : glint_figure_fixed_error_write(&data, 0, 0, svg, err);
    }
    glint_figure_request req = {.models = shown, .model_count = count, .also_path = svg};
    glint_result r = glint_figure_check(fig, &req, err);
    return r != GLINT_OK ? r : fig->build(fig, &req, png, err);
}

static glint_result write_figures(const glint_report_files *f, glint_error *err)
{
    for (size_t k = 0; k < GLINT_REPORT_FIGURES; k++) {
        const glint_figure *fig = glint_figure_find(glint_report_figure(k));
        if (!fig)
            return glint__fail(err, GLINT_ERR_INVALID, "no figure '%s'", glint_report_figure(k));
        char png_name[64], svg_name[64];
        snprintf(png_name, sizeof png_name, "fig-%s.png", fig->name);
        snprintf(svg_name, sizeof svg_name, "fig-%s.svg", fig->name);
        char *png = join(f->dir, png_name), *svg = join(f->dir, svg_name);
        glint_result r = png && svg ? GLINT_OK : out_of_memory(err);
        if (r == GLINT_OK) {
            /* one step for both files: they are drawn from one computation */
            step(f, png_name);
            r = write_figure(f, fig, png, svg, err);
            step(f, svg_name);
        }
        free(png);
        free(svg);
        if (r != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

/* How the report renders scene at n: the sheets and the figure FLIP
 * against n alike, so that the figure's values at a sheet's n are its
 * table's. */
static glint_render_desc render_desc(const glint_report_files *f, const char *scene, double n)
{
    int chart = strcmp(scene, "chart") == 0;
    /* the chart is wide: seven spheres in a row */
    glint_render_desc d = {.n = n, .width = chart ? 600 : 400, .height = chart ? 180 : 300,
                           .ssaa = 2, .max_triangles = f->max_triangles};
    if (chart) { /* straight on, narrow: no perspective stretch at the ends of the row */
        d.camera_set = 1;
        d.azimuth_deg = 0;
        d.elevation_deg = 8;
        d.distance = 2.4;
        d.fov_deg = 20;
    }
    return d;
}

/* ---- the figure FLIP against n ---- */

static const double flip_exponents[GLINT_REPORT_FLIP_N] = {1, 5, 10, 50, 100, 500, 1000};

static size_t flip_slot(const glint_report_flip *x, size_t s, size_t j)
{
    return (s * GLINT_REPORT_FLIP_N + j) * x->model_count;
}

const double *glint_report_flip_mean(const glint_report_flip *x, size_t s, size_t j,
                                     const glint_model *m)
{
    if (!x->mean || s >= GLINT_REPORT_FLIP_SCENES || j >= GLINT_REPORT_FLIP_N)
        return NULL;
    for (size_t i = 0; i < x->model_count; i++)
        if (x->models[i] == m)
            return &x->mean[flip_slot(x, s, j) + i];
    return NULL;
}

/* The scenes (the sheets', in order), the exponents and the models; every
 * value NAN, not yet measured. */
static glint_result flip_begin(glint_report_files *f, glint_error *err)
{
    glint_report_flip *x = &f->flip;
    memset(x, 0, sizeof *x);
    size_t scenes = 0;
    for (size_t i = 0; i < GLINT_REPORT_RENDERS; i++) {
        const char *scene = glint_report_render_at(i).scene;
        size_t s = 0;
        while (s < scenes && strcmp(x->scene[s], scene) != 0)
            s++;
        if (s == scenes) {
            if (scenes == GLINT_REPORT_FLIP_SCENES)
                return glint__fail(err, GLINT_ERR_INVALID,
                                   "the sheets have more than %d scenes",
                                   GLINT_REPORT_FLIP_SCENES);
            x->scene[scenes++] = scene;
        }
    }
    if (scenes != GLINT_REPORT_FLIP_SCENES)
        return glint__fail(err, GLINT_ERR_INVALID, "the sheets have %zu scenes, not %d", scenes,
                           GLINT_REPORT_FLIP_SCENES);
    memcpy(x->n, flip_exponents, sizeof x->n);
    x->models = f->report->all;
    x->model_count = 1 + f->report->model_count;
    size_t count = GLINT_REPORT_FLIP_SCENES * GLINT_REPORT_FLIP_N * x->model_count;
    x->mean = malloc(count * sizeof *x->mean);
    x->median = malloc(count * sizeof *x->median);
    if (!x->mean || !x->median)
        return out_of_memory(err);
    for (size_t k = 0; k < count; k++)
        x->mean[k] = x->median[k] = NAN;
    return GLINT_OK;
}

/* A sheet's values, where the figure has its scene and n. */
static void flip_record(glint_report_flip *x, const char *scene, double n,
                        const glint_image_diff *diffs)
{
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES && x->mean; s++)
        for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++)
            if (strcmp(x->scene[s], scene) == 0 && x->n[j] == n)
                for (size_t i = 0, at = flip_slot(x, s, j); i < x->model_count; i++) {
                    x->mean[at + i] = diffs[i].flip_mean;
                    x->median[at + i] = diffs[i].flip_median;
                }
}

/* 1 when the render's n reaches some triangle: a group without its own. */
static int mesh_uses_n(const glint_mesh *mesh)
{
    for (size_t g = 0; g < mesh->group_count; g++)
        if (!(mesh->group[g].n > 0))
            return 1;
    return mesh->group_count == 0;
}

/* A scene whose groups all have their own n (the chart's spheres): one
 * render per model, FLIP over each group's pixels at the group's n. */
static glint_result flip_groups(glint_report_flip *x, size_t s, glint_render_desc d,
                                glint_image_diff *diffs, glint_error *err)
{
    size_t m = x->model_count;
    glint_study_group_flip *gf = malloc(m * GLINT_MESH_MAX_GROUPS * sizeof *gf);
    if (!gf)
        return out_of_memory(err);
    glint_study_desc study = {.render = d, .models = x->models, .count = m,
                              .scene = x->scene[s], .group_flip = gf};
    glint_result r = glint_study_run(&study, diffs, err);
    for (size_t g = 0; r == GLINT_OK && g < d.mesh->group_count && g < GLINT_MESH_MAX_GROUPS;
         g++)
        for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++)
            if (d.mesh->group[g].n == x->n[j])
                for (size_t i = 0, at = flip_slot(x, s, j); i < m; i++) {
                    x->mean[at + i] = gf[i * GLINT_MESH_MAX_GROUPS + g].mean;
                    x->median[at + i] = gf[i * GLINT_MESH_MAX_GROUPS + g].median;
                }
    free(gf);
    return r;
}

/* Every value the sheets did not give: the scene rendered at each other
 * n as the sheets are, without a sheet; a scene whose groups all have
 * their own n once, FLIP over each group's pixels (flip_groups). */
static glint_result flip_fill(glint_report_files *f, glint_error *err)
{
    glint_report_flip *x = &f->flip;
    size_t m = x->model_count;
    glint_image_diff *diffs = malloc(m * sizeof *diffs);
    if (!diffs)
        return out_of_memory(err);
    glint_result r = GLINT_OK;
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES && r == GLINT_OK; s++) {
        char what[64];
        snprintf(what, sizeof what, "FLIP against n: %s", x->scene[s]);
        step(f, what);
        glint_mesh mesh = {0};
        if ((r = glint_scene_build(x->scene[s], &mesh, err)) != GLINT_OK)
            break;
        x->uses_n[s] = mesh_uses_n(&mesh);
        if (!x->uses_n[s]) {
            glint_render_desc d = render_desc(f, x->scene[s], x->n[0]);
            d.mesh = &mesh;
            r = flip_groups(x, s, d, diffs, err);
        }
        for (size_t j = 0; j < GLINT_REPORT_FLIP_N && r == GLINT_OK && x->uses_n[s]; j++) {
            if (!isnan(x->mean[flip_slot(x, s, j)]))
                continue;
            glint_render_desc d = render_desc(f, x->scene[s], x->n[j]);
            d.mesh = &mesh;
            glint_study_desc study = {.render = d, .models = x->models, .count = m,
                                      .scene = x->scene[s]};
            if ((r = glint_study_run(&study, diffs, err)) != GLINT_OK)
                break;
            flip_record(x, x->scene[s], x->n[j], diffs);
        }
        glint_mesh_free(&mesh);
    }
    free(diffs);
    return r;
}

int glint_report_flip_table(glint_table *t, const glint_report_flip *x)
{
    static const glint_column cols[] = {
        {"scene", GLINT_COLUMN_TEXT},     {"model", GLINT_COLUMN_TEXT},
        {"n", GLINT_COLUMN_NUMBER},       {"flip_mean", GLINT_COLUMN_NUMBER},
        {"flip_median", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES; s++)
        for (size_t i = 0; i < x->model_count; i++) {
            if (x->models[i] == glint_model_reference())
                continue;
            for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++) {
                char n[32], mean[32], median[32];
                size_t at = flip_slot(x, s, j) + i;
                glint_format_g9(n, sizeof n, x->n[j]);
                glint_format_g9(mean, sizeof mean, x->mean[at]);
                glint_format_g9(median, sizeof median, x->median[at]);
                bad |= glint_table_cell(t, "%s", x->scene[s]);
                bad |= glint_table_cell(t, "%s", x->models[i]->name);
                bad |= glint_table_cell(t, "%s", n);
                bad |= glint_table_cell(t, "%s", mean);
                bad |= glint_table_cell(t, "%s", median);
            }
        }
    return bad;
}

/* flip-n.csv, fig-flip-n.png and .svg. */
static glint_result write_flip(glint_report_files *f, glint_error *err)
{
    glint_report_flip *x = &f->flip;
    step(f, "flip-n.csv");
    glint_table t;
    glint_result r = glint_report_flip_table(&t, x)
                         ? out_of_memory(err)
                         : write_table(f->dir, "flip-n.csv", &t, GLINT_TABLE_CSV, err);
    glint_table_free(&t);
    char titles[GLINT_REPORT_FLIP_SCENES][96];
    const char *title[GLINT_REPORT_FLIP_SCENES];
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES; s++) {
        snprintf(titles[s], sizeof titles[s], "%s%s", x->scene[s],
                 x->uses_n[s] ? "" : ": each sphere at its own n, FLIP over its pixels");
        title[s] = titles[s];
    }
    glint_figure_flip_n_data data = {.models = x->models, .model_count = x->model_count,
                                     .n = x->n, .n_count = GLINT_REPORT_FLIP_N,
                                     .panel_count = GLINT_REPORT_FLIP_SCENES,
                                     .panel_titles = title, .flip = x->mean};
    for (int svg = 0; svg < 2 && r == GLINT_OK; svg++) {
        const char *name = svg ? "fig-flip-n.svg" : "fig-flip-n.png";
        step(f, name);
        char *path = join(f->dir, name);
        if (!path)
            return out_of_memory(err);
        r = glint_figure_flip_n_write(&data, 0, 0, path, err);
        free(path);
    }
    return r;
}

/* Sheet i as its PNG and CSV; its table for the page in *html; its FLIP
 * values into the figure's. */
static glint_result write_render(glint_report_files *f, size_t i, glint_table *html,
                                 glint_error *err)
{
    /* the reference first, then every model of the tables */
    const glint_model *const *models = f->report->all;
    size_t count = 1 + f->report->model_count;
    glint_report_render c = glint_report_render_at(i);
    char name[64], csv[64];
    snprintf(name, sizeof name, "compare-%s-n%g.png", c.scene, c.n);
    snprintf(csv, sizeof csv, "compare-%s-n%g.csv", c.scene, c.n);
    step(f, name);
    char *path = join(f->dir, name), *csv_path = join(f->dir, csv);
    glint_result r = GLINT_OK;
    if (!path || !csv_path) {
        free(path);
        free(csv_path);
        return out_of_memory(err);
    }
    glint_render_desc d = render_desc(f, c.scene, c.n);
    glint_image_diff diffs[1 + GLINT_REPORT_MAX_MODELS];
    glint_mesh mesh = {0};
    int made = 0;
    if ((r = glint_scene_build(c.scene, &mesh, err)) == GLINT_OK) {
        d.mesh = &mesh;
        glint_study_desc study = {.render = d, .models = models, .count = count,
                                  .scene = c.scene, .sheet = path};
        if ((r = glint_study_run(&study, diffs, err)) == GLINT_OK) {
            /* a scene that ignores n has its figure's values per group */
            if (mesh_uses_n(&mesh))
                flip_record(&f->flip, c.scene, c.n, diffs);
            made = 1;
            if (glint_compare_table(html, models, count, diffs, GLINT_TABLE_HTML)) {
                glint_table_free(html);
                made = 0;
                r = out_of_memory(err);
            }
        }
    }
    glint_mesh_free(&mesh);
    glint_table table;
    if (r == GLINT_OK) {
        if (glint_compare_table(&table, models, count, diffs, GLINT_TABLE_CSV))
            r = out_of_memory(err);
        else
            r = write_table(f->dir, csv, &table, GLINT_TABLE_CSV, err);
        glint_table_free(&table);
    }
    if (r != GLINT_OK && made)
        glint_table_free(html);
    free(path);
    free(csv_path);
    return r;
}

glint_result glint_report_files_write(glint_report_files *f, glint_error *err)
{
    memset(f->renders, 0, sizeof f->renders);
    f->render_count = 0;
    glint_result r = flip_begin(f, err);
    if (r == GLINT_OK)
        r = write_tables(f, err);
    if (r == GLINT_OK)
        r = write_figures(f, err);
    for (size_t i = 0; r == GLINT_OK && i < GLINT_REPORT_RENDERS; i++)
        if ((r = write_render(f, i, &f->renders[i], err)) == GLINT_OK)
            f->render_count++;
    if (r == GLINT_OK)
        r = flip_fill(f, err);
    if (r == GLINT_OK)
        r = write_flip(f, err);
    return r;
}

glint_result glint_report_files_write_gpu(glint_report_files *f, glint_error *err)
{
    return write_gpu(f, err);
}

void glint_report_files_free(glint_report_files *f)
{
    for (size_t i = 0; i < f->render_count; i++)
        glint_table_free(&f->renders[i]);
    f->render_count = 0;
    free(f->flip.mean);
    free(f->flip.median);
    memset(&f->flip, 0, sizeof f->flip);
}
