/* report.h — the numbers behind glint report and its verdicts: every
 * model's metrics at the default exponents, the families' fitted
 * parameters, which of two models is better metric by metric, and the
 * report's folder, published all at once.
 *
 *     glint_report r;
 *     glint_error err;
 *     if (glint_report_compute(&r, added, added_count, NULL, NULL, &err) != GLINT_OK)
 *         return fail(err.message);
 *     glint_verdict v;
 *     glint_report_verdict(&r, glint_model_find("schlick-mod"), glint_model_find("schlick"), &v);
 *     ... v.metric[GLINT_METRIC_EPI_MAX_REL].worse == r.n_count: worse at every n
 *     glint_report_free(&r);
 *
 * Nothing here prints. Internal to the tool (not installed).
 */
#ifndef GLINT_REPORT_H
#define GLINT_REPORT_H

#include <stddef.h>
#include <stdint.h>

#include "../gpu/gpu.h"
#include "../io/folder.h"
#include "../table/table.h"
#include "glint/analysis.h"
#include "glint/fixed.h"

/* The models a report adds to the table's (-m), at most. */
#define GLINT_REPORT_MAX_ADDED 64
/* The table's approximations (fewer than 32), then the added ones. */
#define GLINT_REPORT_MAX_MODELS (32 + GLINT_REPORT_MAX_ADDED)
/* The families fitted for max_abs at every exponent, each with the one
 * parameter to fit (NULL: every one); then every added model with
 * parameters. */
#define GLINT_REPORT_FAMILY_COUNT 7
#define GLINT_REPORT_MAX_FITS (GLINT_REPORT_FAMILY_COUNT + GLINT_REPORT_MAX_ADDED)
/* The most exponents a verdict looks at. */
#define GLINT_REPORT_MAX_N 64

typedef struct glint_report {
    /* the default exponents (glint_default_exponents) */
    const double *n;
    size_t n_count;
    /* the reference, then the approximations: the table's (but the
     * families), then the added ones that are not the table's */
    const glint_model *all[1 + GLINT_REPORT_MAX_MODELS];
    const glint_model **models; /* all + 1 */
    size_t model_count, table_count;
    const glint_model *added[GLINT_REPORT_MAX_ADDED]; /* as given, the reference left out */
    size_t added_count;
    glint_metrics *metrics;   /* model_count * n_count, owned */
    glint_metrics *reference; /* n_count, owned */
    const glint_model *fitted[GLINT_REPORT_MAX_FITS];
    const char *fitted_param[GLINT_REPORT_MAX_FITS]; /* NULL: every parameter */
    glint_model *owned[GLINT_REPORT_FAMILY_COUNT];
    size_t fit_count;
    glint_fit_result *fits; /* fit_count * n_count, owned */
} glint_report;

/* Fills r (zeroed first): the models, every metric, every fit. `step` is
 * told what starts (optional). added: the models to add (up to
 * GLINT_REPORT_MAX_ADDED; the reference among them is skipped). Fails as
 * glint_sweep and glint_fit do, GLINT_ERR_NO_MEMORY when out of memory,
 * GLINT_ERR_INVALID when given too many models; free r with
 * glint_report_free in any case. */
glint_result glint_report_compute(glint_report *r, const glint_model *const *added,
                                  size_t added_count, void (*step)(const char *what, void *ctx),
                                  void *step_ctx, glint_error *err);
/* The same in two parts: the models (r zeroed first; no thread runs),
 * then every metric and fit (on every core). */
glint_result glint_report_select(glint_report *r, const glint_model *const *added,
                                 size_t added_count, glint_error *err);
glint_result glint_report_measure(glint_report *r, void (*step)(const char *what, void *ctx),
                                  void *step_ctx, glint_error *err);
void glint_report_free(glint_report *r);

/* The metrics of model m (one of r->models) at r->n[j]; NULL for a model
 * that is not one of them. */
const glint_metrics *glint_report_metrics_of(const glint_report *r, const glint_model *m,
                                             size_t j);
/* The index of n in r->n; 0 when it is not there. */
size_t glint_report_n_index(const glint_report *r, double n);

/* Model a against model b, metric by metric, at every exponent: which[j]
 * is 1 where a is nearer right (glint_metric_distance against cos^n's own
 * value), -1 where b is, 0 where they differ by no more than the metrics'
 * accuracy (a relative 1e-6). */
typedef struct glint_verdict_metric {
    int which[GLINT_REPORT_MAX_N];
    size_t better, worse; /* how many 1s and -1s */
} glint_verdict_metric;

typedef struct glint_verdict {
    glint_verdict_metric metric[GLINT_METRIC_COUNT];
    size_t n_count; /* the exponents looked at */
} glint_verdict;

/* a and b: two of r->models. GLINT_ERR_INVALID for a model that is not. */
glint_result glint_report_verdict(const glint_report *r, const glint_model *a,
                                  const glint_model *b, glint_verdict *out, glint_error *err);

/* The fits of every fitted model in one table, the parameters as text
 * ("k = 0.437" for people, "k=0.437" for tools): the families have
 * different parameters. Returns 0, or -1 when out of memory. */
int glint_report_fits_table(glint_table *t, const glint_report *r, glint_table_format format);

/* ---- in hardware: the integer forms (glint/fixed.h) ---- */

/* The forms of the section, in this order (the index of each in
 * glint_report_fixed's arrays): schlick, schlick-mod, schlick2 by division
 * and by Newton's step, lyon (pow-trunc, m = 4), lut256 at 16 and 12 bits
 * an entry; then the exponents of its table. */
enum {
    GLINT_REPORT_FIXED_SCHLICK,
    GLINT_REPORT_FIXED_SCHLICK_NEWTON,
    GLINT_REPORT_FIXED_SCHLICK_MOD,
    GLINT_REPORT_FIXED_SCHLICK_MOD_NEWTON,
    GLINT_REPORT_FIXED_SCHLICK2,
    GLINT_REPORT_FIXED_SCHLICK2_NEWTON,
    GLINT_REPORT_FIXED_LYON,
    GLINT_REPORT_FIXED_LUT256,
    GLINT_REPORT_FIXED_LUT256_12,
    GLINT_REPORT_FIXED_FORMS
};
/* The rational forms (the first six): form i divides as i % 2 says. */
#define GLINT_REPORT_FIXED_RATIONAL 6
#define GLINT_REPORT_FIXED_TABLE_N 3 /* 10, 100, 1000 */

typedef struct glint_report_fixed {
    glint_fixed_form form[GLINT_REPORT_FIXED_FORMS];
    char label[GLINT_REPORT_FIXED_FORMS][48]; /* "schlick-mod q16", "lut256:12" */
    const glint_model *model[GLINT_REPORT_FIXED_FORMS]; /* the float model; NULL: lut256 */
    /* the figure's exponents (glint_figure_fixed_exponents over [1, 1000]),
     * which hold the table's */
    uint32_t *n;
    size_t n_count;
    glint_fixed_error *error; /* form_count * n_count, form by form, owned */
    size_t table_n[GLINT_REPORT_FIXED_TABLE_N]; /* indices into n of 10, 100, 1000 */
    /* lut256 with 24-bit entries at n = 1000: what the widest table gives */
    glint_fixed_error lut24_at_1000;
} glint_report_fixed;

/* Measures every form at every exponent of n (n_count whole exponents in
 * [1, 4096], increasing, holding 10, 100 and 1000: GLINT_ERR_INVALID
 * otherwise), exhaustively (glint_fixed_sweep). Free with
 * glint_report_fixed_free in any case. */
glint_result glint_report_fixed_compute(glint_report_fixed *f, const uint32_t *n,
                                        size_t n_count, glint_error *err);
void glint_report_fixed_free(glint_report_fixed *f);
/* The error of form i at n[j]. */
static inline const glint_fixed_error *glint_report_fixed_at(const glint_report_fixed *f,
                                                             size_t i, size_t j)
{
    return &f->error[i * f->n_count + j];
}
/* The largest max_lsb of form i over every n. */
double glint_report_fixed_worst_lsb(const glint_report_fixed *f, size_t i);

/* The section's table: a row per form, max LSB and max_abs at n = 10, 100
 * and 1000 (for people: LSB to 2 decimals, max_abs to 3 significant
 * digits; for tools %.9g). Returns 0, or -1 when out of memory. */
int glint_report_fixed_table(glint_table *t, const glint_report_fixed *f,
                             glint_table_format format);

/* ---- on a GPU: every model's cost as RADV's compiler reports it (src/gpu) ---- */

/* The exponent whose max_abs the section sets against the cost, and the
 * error a model must stay within to count as a replacement for pow. */
#define GLINT_REPORT_GPU_N 50
#define GLINT_REPORT_GPU_BOUND 0.01

typedef struct glint_report_gpu {
    /* the measurements (owned), or NULL: then missing says why, words
     * that end a sentence */
    glint_gpu_report *measured;
    char missing[GLINT_ERROR_MESSAGE_SIZE];
    /* the report's models (its r->all: the reference first), the
     * measured rows in this order */
    const glint_model *const *models;
    size_t model_count;
    double error[1 + GLINT_REPORT_MAX_MODELS]; /* max_abs at GLINT_REPORT_GPU_N, by model */
} glint_report_gpu;

/* Measures every model of r on the five default targets
 * (glint_gpu_default_target_count), the whole --full program too. Where
 * there is nothing to measure with (glint_gpu_available says no) or the
 * driver fails (GLINT_ERR_UNSUPPORTED, GLINT_ERR_IO), g->measured is NULL
 * and g->missing says why, and it returns GLINT_OK: the report goes on
 * without the numbers. Fails as glint_gpu_measure does otherwise; free g
 * with glint_report_gpu_free in any case. */
glint_result glint_report_gpu_compute(glint_report_gpu *g, const glint_report *r,
                                      glint_error *err);

/* The same measured beside the rest of the report, in a process of its
 * own: glint_report_gpu_start forks it, for r's models (glint_report_select
 * done), and the caller goes on; glint_report_gpu_finish takes its answer
 * into g, the errors from r's metrics (glint_report_measure done). Start
 * it before any other thread runs: the process forks RADV's children, and
 * a fork beside running threads may leave a child waiting on a lock that
 * a thread of the parent held. Where no process could start, or it gave
 * no whole answer, finish measures in turn, as glint_report_gpu_compute
 * does (no other thread may run then either). finish frees the pending
 * process in any case. */
typedef glint_gpu_pending glint_report_gpu_pending;
void glint_report_gpu_start(glint_report_gpu_pending *p, const glint_report *r);
glint_result glint_report_gpu_finish(glint_report_gpu_pending *p, glint_report_gpu *g,
                                     const glint_report *r, glint_error *err);
void glint_report_gpu_free(glint_report_gpu *g);

static inline size_t glint_report_gpu_targets(const glint_report_gpu *g)
{
    return g->measured ? g->measured->target_count : 0;
}
/* Model i (of g->models) on target k (of the measured ones). */
static inline const glint_gpu_cost *glint_report_gpu_cost(const glint_report_gpu *g, size_t i,
                                                          size_t k)
{
    return &g->measured->cost[i * g->measured->target_count + k];
}
/* The target of column k. */
const glint_gpu_target *glint_report_gpu_target(const glint_report_gpu *g, size_t k);

/* The models (indices into g->models, the reference left out) whose
 * exported function's inverse throughput on target k is below the
 * reference's and whose max_abs at GLINT_REPORT_GPU_N is at most bound, in
 * the models' order; returns how many. */
size_t glint_report_gpu_cheaper_within(const glint_report_gpu *g, size_t k, double bound,
                                       size_t *out);

/* What the domain rules cost (exported.valu - bare.valu) at its least and
 * its most over every model and target, and where (the first in the
 * models' order, target by target). */
typedef struct glint_report_gpu_extreme {
    double value;
    size_t model, target;
} glint_report_gpu_extreme;
void glint_report_gpu_domain_rules(const glint_report_gpu *g, glint_report_gpu_extreme *least,
                                   glint_report_gpu_extreme *most);

/* gpu.csv and gpu.md: a row per model and target, the columns of glint
 * gpu --format csv that the section shows (model, target, generation,
 * valu, transcendental, inverse_throughput, relative_to_phong, bare_valu,
 * domain_rules_valu, program_valu, program_saves_valu), %.4g for people
 * and %.9g for tools as glint gpu writes them. Returns 0, or -1 when out
 * of memory. */
int glint_report_gpu_table(glint_table *t, const glint_report_gpu *g, glint_table_format format);

/* fig-gpu-cost: each model's inverse throughput against its max_abs at
 * GLINT_REPORT_GPU_N, a panel per target (glint_figure_cost_error_write). */
glint_result glint_report_gpu_figure(const glint_report_gpu *g, const char *path,
                                     glint_error *err);

/* ---- the report's folder, all or nothing ---- */

/* The report is written as a folder of outputs (src/io/folder.h): into a
 * hidden temporary folder beside the target, `.NAME.PID-XXXXXXXX.tmp`, put
 * in place only when it is complete. An existing target is replaced only
 * when it holds nothing but a report's files, at every depth (or is
 * empty). */
typedef glint_output_folder glint_report_folder;

/* glint_output_folder_begin for a report's files (glint_report_entry),
 * with explorer/ a folder of kind explorer (NULL: the report has none). */
glint_result glint_report_folder_begin(glint_report_folder *f, const char *target,
                                       const glint_folder_kind *explorer, glint_error *err);
static inline glint_result glint_report_folder_commit(glint_report_folder *f, glint_error *err)
{
    return glint_output_folder_commit(f, err);
}
static inline void glint_report_folder_abort(glint_report_folder *f)
{
    glint_output_folder_abort(f);
}

/* What a report writes at path in its folder (src/io/folder.h): a file, a
 * folder, the hidden temporary of one (left by a run that was killed), or
 * nothing (GLINT_FOLDER_FOREIGN). explorer: the kind of its explorer/
 * folder, or NULL when the report has none. */
glint_folder_entry glint_report_entry(const glint_folder_kind *explorer, const char *path);

#endif
