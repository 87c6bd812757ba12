/* The files beside the report's page: the tables, the figures and the
 * compare sheets of the renders, each written atomically. */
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
static glint_result write_figure(const glint_report_files *f, const glint_figure *fig,
                                 const char *path, glint_error *err)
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
        return glint_figure_fixed_error_write(&data, 0, 0, path, err);
    }
    glint_figure_request req = {.models = shown, .model_count = count};
    glint_result r = glint_figure_check(fig, &req, err);
    return r != GLINT_OK ? r : fig->build(fig, &req, path, err);
}

static glint_result write_figures(const glint_report_files *f, glint_error *err)
{
    for (size_t k = 0; k < GLINT_REPORT_FIGURES; k++) {
        const glint_figure *fig = glint_figure_find(glint_report_figure(k));
        if (!fig)
            return glint__fail(err, GLINT_ERR_INVALID, "no figure '%s'", glint_report_figure(k));
        for (int svg = 0; svg < 2; svg++) {
            char name[64];
            snprintf(name, sizeof name, "fig-%s.%s", fig->name, svg ? "svg" : "png");
            step(f, name);
            char *path = join(f->dir, name);
            if (!path)
                return out_of_memory(err);
            glint_result r = write_figure(f, fig, path, err);
            free(path);
            if (r != GLINT_OK)
                return r;
        }
    }
    return GLINT_OK;
}

/* Sheet i as its PNG and CSV; its table for the page in *html. */
static glint_result write_render(const glint_report_files *f, size_t i, glint_table *html,
                                 glint_error *err)
{
    /* the reference first, then every model of the tables */
    const glint_model *const *models = f->report->all;
    size_t count = 1 + f->report->model_count;
    glint_report_render c = glint_report_render_at(i);
    int chart = strcmp(c.scene, "chart") == 0;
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
    /* the chart is wide: seven spheres in a row */
    glint_render_desc d = {.n = c.n, .width = chart ? 600 : 400, .height = chart ? 180 : 300,
                           .ssaa = 2, .max_triangles = f->max_triangles};
    if (chart) { /* straight on, narrow: no perspective stretch at the ends of the row */
        d.camera_set = 1;
        d.azimuth_deg = 0;
        d.elevation_deg = 8;
        d.distance = 2.4;
        d.fov_deg = 20;
    }
    glint_image_diff diffs[1 + GLINT_REPORT_MAX_MODELS];
    glint_mesh mesh = {0};
    int made = 0;
    if ((r = glint_scene_build(c.scene, &mesh, err)) == GLINT_OK) {
        d.mesh = &mesh;
        glint_study_desc study = {.render = d, .models = models, .count = count,
                                  .scene = c.scene, .sheet = path};
        if ((r = glint_study_run(&study, diffs, err)) == GLINT_OK) {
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
    glint_result r = write_tables(f, err);
    if (r == GLINT_OK)
        r = write_figures(f, err);
    for (size_t i = 0; r == GLINT_OK && i < GLINT_REPORT_RENDERS; i++)
        if ((r = write_render(f, i, &f->renders[i], err)) == GLINT_OK)
            f->render_count++;
    if (r == GLINT_OK)
        r = write_gpu(f, err);
    return r;
}

void glint_report_files_free(glint_report_files *f)
{
    for (size_t i = 0; i < f->render_count; i++)
        glint_table_free(&f->renders[i]);
    f->render_count = 0;
}
