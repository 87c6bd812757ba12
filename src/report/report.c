/* The report's numbers: the models, their metrics, the fits, and the
 * verdict of one model against another. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "report.h"

/* The families fitted in the report, each for max_abs at every exponent. */
static const struct {
    const char *model, *param; /* param: the one to fit; NULL: every one */
} fit_families[GLINT_REPORT_FAMILY_COUNT] = {
    {"schlick-mod-k", NULL},  {"sg-a", NULL},      {"pow-trunc", "a"},
    {"scaled:schlick", NULL}, {"scaled:schlick-mod", NULL}, {"scaled:sg", NULL},
    {"scaled:schlick2", NULL},
};

static void tell(void (*step)(const char *, void *), void *ctx, const char *what)
{
    if (step)
        step(what, ctx);
}

glint_result glint_report_select(glint_report *r, const glint_model *const *added,
                                 size_t added_count, glint_error *err)
{
    memset(r, 0, sizeof *r);
    r->n_count = glint_default_exponents(&r->n);
    if (r->n_count > GLINT_REPORT_MAX_N)
        r->n_count = GLINT_REPORT_MAX_N;
    const glint_model *ref = glint_model_reference();
    for (size_t i = 0; i < added_count; i++) {
        if (added[i] == ref)
            continue;
        if (r->added_count == GLINT_REPORT_MAX_ADDED)
            return glint__fail(err, GLINT_ERR_INVALID, "a report adds at most %d models",
                               GLINT_REPORT_MAX_ADDED);
        r->added[r->added_count++] = added[i];
    }
    r->all[0] = ref;
    r->models = r->all + 1;
    for (size_t i = 0; i < glint_model_count() && r->model_count < GLINT_REPORT_MAX_MODELS; i++) {
        const glint_model *m = glint_model_at(i);
        if (m != ref && !(m->flags & GLINT_MODEL_FAMILY))
            r->models[r->model_count++] = m;
    }
    r->table_count = r->model_count;
    for (size_t i = 0; i < r->added_count; i++) {
        int seen = 0;
        for (size_t k = 0; k < r->model_count; k++)
            seen |= strcmp(r->models[k]->name, r->added[i]->name) == 0;
        if (!seen && r->model_count < GLINT_REPORT_MAX_MODELS)
            r->models[r->model_count++] = r->added[i];
    }
    glint_result res;
    for (size_t f = 0; f < GLINT_REPORT_FAMILY_COUNT; f++) {
        if ((res = glint_model_parse(fit_families[f].model, &r->owned[f], err)) != GLINT_OK)
            return res;
        r->fitted_param[r->fit_count] = fit_families[f].param;
        r->fitted[r->fit_count++] = r->owned[f];
    }
    for (size_t i = 0; i < r->added_count; i++)
        if (r->added[i]->param_count && (r->added[i]->param_count == 1 || glint_fit_has_multi())) {
            r->fitted_param[r->fit_count] = NULL;
            r->fitted[r->fit_count++] = r->added[i];
        }
    r->metrics = malloc(r->model_count * r->n_count * sizeof *r->metrics);
    r->reference = malloc(r->n_count * sizeof *r->reference);
    r->fits = malloc(r->fit_count * r->n_count * sizeof *r->fits);
    if (!r->metrics || !r->reference || !r->fits)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    return GLINT_OK;
}

glint_result glint_report_measure(glint_report *r, void (*step)(const char *what, void *ctx),
                                  void *step_ctx, glint_error *err)
{
    glint_result res;
    glint_sweep_desc desc = {.models = r->models, .model_count = r->model_count,
                             .n = r->n, .n_count = r->n_count};
    glint_sweep_desc refs = {.models = r->all, .model_count = 1, .n = r->n,
                             .n_count = r->n_count};
    tell(step, step_ctx, "metrics of every model at the default exponents");
    if ((res = glint_sweep(&desc, r->metrics, err)) != GLINT_OK ||
        (res = glint_sweep(&refs, r->reference, err)) != GLINT_OK)
        return res;
    tell(step, step_ctx, "fitting the families' parameters");
    for (size_t f = 0; f < r->fit_count; f++)
        for (size_t j = 0; j < r->n_count; j++) {
            glint_fit_desc fd = {.model = r->fitted[f], .n = r->n[j],
                                 .metric = GLINT_METRIC_MAX_ABS,
                                 .params = r->fitted_param[f] ? &r->fitted_param[f] : NULL,
                                 .param_count = r->fitted_param[f] ? 1 : 0};
            if ((res = glint_fit(&fd, &r->fits[f * r->n_count + j], err)) != GLINT_OK)
                return res;
        }
    return GLINT_OK;
}

glint_result glint_report_compute(glint_report *r, const glint_model *const *added,
                                  size_t added_count, void (*step)(const char *what, void *ctx),
                                  void *step_ctx, glint_error *err)
{
    glint_result res = glint_report_select(r, added, added_count, err);
    return res == GLINT_OK ? glint_report_measure(r, step, step_ctx, err) : res;
}

void glint_report_free(glint_report *r)
{
    for (size_t f = 0; f < GLINT_REPORT_FAMILY_COUNT; f++)
        glint_model_free(r->owned[f]);
    free(r->metrics);
    free(r->reference);
    free(r->fits);
    memset(r, 0, sizeof *r);
}

const glint_metrics *glint_report_metrics_of(const glint_report *r, const glint_model *m,
                                             size_t j)
{
    for (size_t i = 0; i < r->model_count; i++)
        if (r->models[i] == m)
            return &r->metrics[i * r->n_count + j];
    return NULL;
}

size_t glint_report_n_index(const glint_report *r, double n)
{
    for (size_t j = 0; j < r->n_count; j++)
        if (r->n[j] == n)
            return j;
    return 0;
}

glint_result glint_report_verdict(const glint_report *r, const glint_model *a,
                                  const glint_model *b, glint_verdict *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (!glint_report_metrics_of(r, a, 0) || !glint_report_metrics_of(r, b, 0))
        return glint__fail(err, GLINT_ERR_INVALID, "a verdict is on two of the report's models");
    out->n_count = r->n_count;
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric metric = (glint_metric)k;
        glint_verdict_metric *v = &out->metric[k];
        for (size_t j = 0; j < r->n_count; j++) {
            double right = glint_metrics_value(&r->reference[j], metric);
            double da = glint_metric_distance(
                metric, glint_metrics_value(glint_report_metrics_of(r, a, j), metric), right);
            double db = glint_metric_distance(
                metric, glint_metrics_value(glint_report_metrics_of(r, b, j), metric), right);
            /* A difference within the metrics' own accuracy is no difference. */
            double tol = 1e-6 * fmax(fabs(db), fabs(da)) + 1e-12;
            v->which[j] = da < db - tol ? 1 : da > db + tol ? -1 : 0;
            v->better += v->which[j] == 1;
            v->worse += v->which[j] == -1;
        }
    }
    return GLINT_OK;
}

/* "k = 0.437" or "m = 4, a = 2.5" (%.6g for people), "k=0.437;a=2.5"
 * (%.9g for tools). */
static void param_cell(const glint_model *m, const glint_fit_result *f, const double *v,
                       int people, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < f->count && used < size; k++) {
        int w = snprintf(buf + used, size - used, people ? "%s%s = %.6g" : "%s%s=%.9g",
                         k ? (people ? ", " : ";") : "", m->params[f->index[k]].name, v[k]);
        used += w > 0 ? (size_t)w : 0;
    }
}

int glint_report_fits_table(glint_table *t, const glint_report *r, glint_table_format format)
{
    static const glint_column cols[] = {
        {"model", GLINT_COLUMN_TEXT},          {"n", GLINT_COLUMN_NUMBER},
        {"metric", GLINT_COLUMN_TEXT},         {"param", GLINT_COLUMN_TEXT},
        {"value", GLINT_COLUMN_NUMBER},        {"published_param", GLINT_COLUMN_TEXT},
        {"published_value", GLINT_COLUMN_NUMBER}, {"at_bound", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int people = glint_table_for_people(format);
    int bad = 0;
    for (size_t f = 0; f < r->fit_count; f++)
        for (size_t j = 0; j < r->n_count; j++) {
            const glint_fit_result *fit = &r->fits[f * r->n_count + j];
            const glint_model *m = r->fitted[f];
            char cell[256], nbuf[32], v[2][32];
            glint_format_g9(nbuf, sizeof nbuf, r->n[j]);
            bad |= glint_table_cell(t, "%s", m->name);
            bad |= glint_table_cell(t, "%s", nbuf);
            bad |= glint_table_cell(t, "%s", glint_metric_name(GLINT_METRIC_MAX_ABS));
            snprintf(v[0], sizeof v[0], people ? "%.6g" : "%.9g", fit->value);
            snprintf(v[1], sizeof v[1], people ? "%.6g" : "%.9g", fit->published_value);
            param_cell(m, fit, fit->param, people, cell, sizeof cell);
            bad |= glint_table_cell(t, "%s", cell);
            bad |= glint_table_cell(t, "%s", v[0]);
            param_cell(m, fit, fit->published_param, people, cell, sizeof cell);
            bad |= glint_table_cell(t, "%s", cell);
            bad |= glint_table_cell(t, "%s", v[1]);
            bad |= glint_table_cell(t, people ? (fit->at_bound ? "yes" : "no") : "%d",
                                    fit->at_bound);
        }
    return bad;
}
