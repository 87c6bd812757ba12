/* The report's section "On a GPU": every model of the report as RADV's
 * compiler builds it for the five default AMD targets (src/gpu), the
 * section's table and figure, and the numbers its sentences quote. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../plot/figures.h"
#include "report.h"

/* g's models: the report's, the reference first. */
static void models_of(glint_report_gpu *g, const glint_report *r)
{
    g->models = r->all;
    g->model_count = 1 + r->model_count;
}

/* Each model's max_abs at GLINT_REPORT_GPU_N (r's metrics). */
static void errors_of(glint_report_gpu *g, const glint_report *r)
{
    size_t j = glint_report_n_index(r, GLINT_REPORT_GPU_N);
    g->error[0] = r->reference[j].max_abs;
    for (size_t i = 1; i < g->model_count; i++)
        g->error[i] = glint_report_metrics_of(r, g->models[i], j)->max_abs;
}

/* The request for g's models: the five default targets, the --full
 * program too. */
static glint_gpu_request request_of(const glint_model *const *models, size_t model_count,
                                    int targets[16])
{
    size_t count = glint_gpu_default_target_count();
    if (count > 16)
        count = 16;
    for (size_t k = 0; k < count; k++)
        targets[k] = (int)k;
    return (glint_gpu_request){.models = models, .model_count = model_count,
                               .targets = targets, .target_count = count, .program = 1};
}

/* What glint_gpu_measure gave into g: the report, or why there is none. */
static glint_result take(glint_report_gpu *g, glint_result res, glint_gpu_report *measured,
                         const glint_error *e, glint_error *err)
{
    g->measured = measured;
    if (res == GLINT_ERR_UNSUPPORTED || res == GLINT_ERR_IO) {
        snprintf(g->missing, sizeof g->missing, "%s", e->message);
        g->measured = NULL;
        return GLINT_OK;
    }
    if (res != GLINT_OK)
        return glint__fail(err, res, "%s", e->message);
    g->missing[0] = '\0';
    return GLINT_OK;
}

glint_result glint_report_gpu_compute(glint_report_gpu *g, const glint_report *r,
                                      glint_error *err)
{
    memset(g, 0, sizeof *g);
    models_of(g, r);
    errors_of(g, r);
    if (!glint_gpu_available(g->missing, sizeof g->missing))
        return GLINT_OK;
    int targets[16];
    glint_gpu_request rq = request_of(g->models, g->model_count, targets);
    glint_gpu_report *measured = NULL;
    glint_error e = {0};
    glint_result res = glint_gpu_measure(&rq, &measured, &e);
    return take(g, res, measured, &e, err);
}

void glint_report_gpu_start(glint_report_gpu_pending *p, const glint_report *r)
{
    int targets[16];
    glint_gpu_request rq = request_of(r->all, 1 + r->model_count, targets); /* copied */
    glint_gpu_measure_start(p, &rq);
}

glint_result glint_report_gpu_finish(glint_report_gpu_pending *p, glint_report_gpu *g,
                                     const glint_report *r, glint_error *err)
{
    memset(g, 0, sizeof *g);
    models_of(g, r);
    errors_of(g, r);
    glint_gpu_report *measured = NULL;
    glint_error e = {0};
    glint_result res = glint_gpu_measure_finish(p, &measured, &e);
    return take(g, res, measured, &e, err);
}

void glint_report_gpu_free(glint_report_gpu *g)
{
    glint_gpu_report_free(g->measured);
    g->measured = NULL;
}

const glint_gpu_target *glint_report_gpu_target(const glint_report_gpu *g, size_t k)
{
    return glint_gpu_target_at((size_t)g->measured->targets[k]);
}

size_t glint_report_gpu_cheaper_within(const glint_report_gpu *g, size_t k, double bound,
                                       size_t *out)
{
    size_t n = 0;
    double pow_cost = g->measured->reference[k].exported.throughput;
    for (size_t i = 0; i < g->model_count; i++)
        if (g->models[i] != glint_model_reference() &&
            glint_report_gpu_cost(g, i, k)->exported.throughput < pow_cost &&
            g->error[i] <= bound)
            out[n++] = i;
    return n;
}

static double domain_rules(const glint_gpu_cost *c)
{
    return c->exported.valu - c->bare.valu;
}

void glint_report_gpu_domain_rules(const glint_report_gpu *g, glint_report_gpu_extreme *least,
                                   glint_report_gpu_extreme *most)
{
    *least = (glint_report_gpu_extreme){INFINITY, 0, 0};
    *most = (glint_report_gpu_extreme){-INFINITY, 0, 0};
    for (size_t i = 0; i < g->model_count; i++)
        for (size_t k = 0; k < glint_report_gpu_targets(g); k++) {
            double v = domain_rules(glint_report_gpu_cost(g, i, k));
            if (v < least->value)
                *least = (glint_report_gpu_extreme){v, i, k};
            if (v > most->value)
                *most = (glint_report_gpu_extreme){v, i, k};
        }
}

int glint_report_gpu_table(glint_table *t, const glint_report_gpu *g, glint_table_format format)
{
    static const glint_column cols[] = {
        {"model", GLINT_COLUMN_TEXT},           {"target", GLINT_COLUMN_TEXT},
        {"generation", GLINT_COLUMN_TEXT},      {"valu", GLINT_COLUMN_NUMBER},
        {"transcendental", GLINT_COLUMN_NUMBER}, {"inverse_throughput", GLINT_COLUMN_NUMBER},
        {"relative_to_phong", GLINT_COLUMN_NUMBER}, {"bare_valu", GLINT_COLUMN_NUMBER},
        {"domain_rules_valu", GLINT_COLUMN_NUMBER}, {"program_valu", GLINT_COLUMN_NUMBER},
        {"program_saves_valu", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int bad = 0;
    for (size_t i = 0; i < g->model_count; i++)
        for (size_t k = 0; k < glint_report_gpu_targets(g); k++) {
            const glint_gpu_cost *c = glint_report_gpu_cost(g, i, k);
            const glint_gpu_cost *pow_cost = &g->measured->reference[k];
            const glint_gpu_target *tg = glint_report_gpu_target(g, k);
            double ratio = pow_cost->exported.throughput > 0
                               ? c->exported.throughput / pow_cost->exported.throughput
                               : NAN;
            bad |= glint_table_cell(t, "%s", g->models[i]->name);
            bad |= glint_table_cell(t, "%s", tg->name);
            bad |= glint_table_cell(t, "%s", tg->generation);
            bad |= glint_table_number(t, format, c->exported.valu);
            bad |= glint_table_number(t, format, c->exported.trans);
            bad |= glint_table_number(t, format, c->exported.throughput);
            bad |= glint_table_number(t, format, ratio);
            bad |= glint_table_number(t, format, c->bare.valu);
            bad |= glint_table_number(t, format, domain_rules(c));
            bad |= glint_table_number(t, format, c->program_valu);
            bad |= glint_table_number(t, format, pow_cost->program_valu - c->program_valu);
        }
    return bad;
}

glint_result glint_report_gpu_figure(const glint_report_gpu *g, const char *path,
                                     glint_error *err)
{
    if (!g->measured)
        return glint__fail(err, GLINT_ERR_INVALID, "no GPU measurements to draw");
    size_t targets = glint_report_gpu_targets(g), m = g->model_count;
    if (targets > GLINT_FIGURE_MAX_COST_PANELS)
        targets = GLINT_FIGURE_MAX_COST_PANELS;
    double *cost = malloc(targets * m * sizeof *cost);
    if (!cost)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    char titles[GLINT_FIGURE_MAX_COST_PANELS][64];
    const char *title[GLINT_FIGURE_MAX_COST_PANELS];
    for (size_t k = 0; k < targets; k++) {
        const glint_gpu_target *tg = glint_report_gpu_target(g, k);
        snprintf(titles[k], sizeof titles[k], "%s (%s)", tg->name, tg->generation);
        title[k] = titles[k];
        for (size_t i = 0; i < m; i++)
            cost[k * m + i] = glint_report_gpu_cost(g, i, k)->exported.throughput;
    }
    glint_figure_cost_data d = {.models = g->models, .model_count = m, .error = g->error,
                                .error_n = GLINT_REPORT_GPU_N, .panel_count = targets,
                                .panel_titles = title, .cost = cost};
    glint_result r = glint_figure_cost_error_write(&d, 0, 0, path, err);
    free(cost);
    return r;
}
