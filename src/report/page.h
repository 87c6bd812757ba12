/* page.h — the files of glint report: the tables as CSV and Markdown,
 * every figure as PNG and SVG, the compare sheets of the renders with
 * their CSV, and index.html, the page that shows them in order (the
 * paper's figures first) with the verdicts written from the numbers.
 *
 *     glint_report_files files = {.dir = dir, .report = &d, .fixed = &fixed, .gpu = &gpu};
 *     if (glint_report_files_write(&files, &err) != GLINT_OK ||
 *         glint_report_files_write_gpu(&files, &err) != GLINT_OK) ...
 *     glint_report_page page = {.report = &d, .fixed = &fixed, .gpu = &gpu,
 *                               .renders = files.renders, .flip = &files.flip,
 *                               .render_count = files.render_count, .explorer = 1};
 *     if (glint_report_page_write(&page, dir, &err) != GLINT_OK) ...
 *     glint_report_files_free(&files);
 *
 * Nothing here prints but into the files. Internal to the tool.
 */
#ifndef GLINT_REPORT_PAGE_H
#define GLINT_REPORT_PAGE_H

#include <stddef.h>
#include <stdio.h>

#include "report.h"

/* The figures of the page, in its order: the paper's four first, then
 * glint's; the last, fixed-error, in the section "In hardware". */
#define GLINT_REPORT_FIGURES 8
#define GLINT_REPORT_PAPER_FIGURES 4
/* The name of figure k (glint_figure_find's), NULL past the end. */
const char *glint_report_figure(size_t k);

/* The compare sheets: each scene at each exponent, scene by scene. */
#define GLINT_REPORT_RENDERS 6
typedef struct glint_report_render {
    const char *scene; /* "teapot", "chart" */
    double n;          /* 10, 50, 500 */
} glint_report_render;
/* Sheet i (< GLINT_REPORT_RENDERS). */
glint_report_render glint_report_render_at(size_t i);

/* The figure "FLIP against n" (fig-flip-n.png and .svg, its numbers in
 * flip-n.csv): every model's render of each scene of the sheets against
 * phong's, at GLINT_REPORT_FLIP_N exponents (the sheets' among them),
 * rendered as the sheets are, so that at a sheet's n the values are its
 * table's. */
#define GLINT_REPORT_FLIP_SCENES 2 /* the sheets' scenes, in their order */
#define GLINT_REPORT_FLIP_N 7      /* 1, 5, 10, 50, 100, 500, 1000: the chart's */
typedef struct glint_report_flip {
    const char *scene[GLINT_REPORT_FLIP_SCENES];
    /* 0 where every group of the scene's mesh has its own exponent (the
     * chart's spheres): the render's n changes nothing, and the values at
     * n are FLIP over the pixels of the group whose n it is, in one render
     * (glint_study_group_pixels) */
    int uses_n[GLINT_REPORT_FLIP_SCENES];
    double n[GLINT_REPORT_FLIP_N];
    /* the report's models, the reference first (its r->all), and their
     * FLIP mean and weighted median against the reference's render at
     * [(scene * GLINT_REPORT_FLIP_N + j) * model_count + model], owned */
    const glint_model *const *models;
    size_t model_count;
    double *mean, *median;
} glint_report_flip;

/* The values of model m (of f->models) at f->n[j] on scene s; NULL when m
 * is not one of them. */
const double *glint_report_flip_mean(const glint_report_flip *f, size_t s, size_t j,
                                     const glint_model *m);

/* flip-n.csv: a row per scene, model (the reference left out) and n:
 * scene,model,n,flip_mean,flip_median, %.9g. Returns 0, or -1 when out of
 * memory. */
int glint_report_flip_table(glint_table *t, const glint_report_flip *f);

/* What the page shows and links to. */
typedef struct glint_report_page {
    const glint_report *report;      /* the numbers */
    const glint_report_fixed *fixed; /* the section "In hardware" */
    /* the section "On a GPU": its numbers, or why there are none (NULL:
     * the page says it was not measured) */
    const glint_report_gpu *gpu;
    /* the first render_count sheets' tables (glint_compare_table, HTML) */
    const glint_table *renders;
    size_t render_count;
    /* the figure FLIP against n and its verdict (NULL: neither) */
    const glint_report_flip *flip;
    int explorer; /* explorer/index.html is written beside the page */
    /* why it is not, when explorer is 0: words that end a sentence */
    const char *explorer_missing;
} glint_report_page;

/* Writes the page to `to`. Returns 0, or -1 when a table ran out of
 * memory (the page is then incomplete). */
int glint_report_page_print(const glint_report_page *p, FILE *to);
/* The page as DIR/index.html, written atomically. GLINT_ERR_IO naming the
 * file and the cause. */
glint_result glint_report_page_write(const glint_report_page *p, const char *dir,
                                     glint_error *err);

/* The files beside the page: metrics.csv, metrics.md, fits.csv, fits.md,
 * fig-NAME.png and .svg for every figure, compare-SCENE-nN.png and .csv for
 * every sheet, fig-flip-n.png, .svg and flip-n.csv; where the GPU was measured gpu.csv, gpu.md and
 * fig-gpu-cost.png and .svg; each written atomically into dir. */
typedef struct glint_report_files {
    const char *dir;
    const glint_report *report;
    const glint_report_fixed *fixed;
    const glint_report_gpu *gpu; /* NULL, or not measured: none of its files */
    size_t max_triangles; /* of the renders' meshes; 0: the default */
    void (*step)(const char *what, void *ctx); /* told each file's name first (optional) */
    void *step_ctx;
    /* out: the sheets' tables (HTML), for the page; free with
     * glint_report_files_free */
    glint_table renders[GLINT_REPORT_RENDERS];
    size_t render_count;
    /* out: the figure FLIP against n's numbers, every one measured once
     * glint_report_files_write succeeds (freed by glint_report_files_free) */
    glint_report_flip flip;
} glint_report_files;

/* Every file but the GPU's, then the GPU's (apart, so that the GPU may
 * still be measured while the others are written: f->gpu is read by the
 * second alone). Fail as the figures, the renders and glint_atomic_commit
 * do, with GLINT_ERR_NO_MEMORY when out of memory; what was written stays
 * (the caller writes into a temporary folder). */
glint_result glint_report_files_write(glint_report_files *f, glint_error *err);
glint_result glint_report_files_write_gpu(glint_report_files *f, glint_error *err);
void glint_report_files_free(glint_report_files *f);

#endif
