/* The tables of the metrics ('glint error', the report) and of the fits
 * ('glint fit'). */
#include <stdio.h>

#include "glint/formula.h"
#include "table.h"

/* The metrics' cells of one row: %.9g for tools, percentages and rounded
 * values for people. */
static int metric_cells(glint_table *t, const glint_metrics *m, int people)
{
    int bad = 0;
    char buf[32];
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        glint_metric metric = (glint_metric)k;
        double v = glint_metrics_value(m, metric);
        if (!people) {
            glint_format_g9(buf, sizeof buf, v);
            bad |= glint_table_cell(t, "%s", buf);
        } else if (glint_metric_is_relative(metric)) {
            bad |= glint_table_cell(t, "%.3f %%", 100.0 * v);
        } else if (metric == GLINT_METRIC_HALF_WIDTH_DEG || metric == GLINT_METRIC_EXTENT_DEG) {
            bad |= glint_table_cell(t, "%.3f", v);
        } else if (metric == GLINT_METRIC_ENERGY_RATIO) {
            bad |= glint_table_cell(t, "%.5f", v);
        } else {
            bad |= glint_table_cell(t, "%.3e", v);
        }
    }
    return bad;
}

int glint_metrics_table(glint_table *t, const glint_model *const *models, size_t model_count,
                      const double *n, size_t n_count, const glint_metrics *metrics,
                      glint_table_format format)
{
    static glint_column cols[2 + GLINT_METRIC_COUNT];
    cols[0] = (glint_column){"model", GLINT_COLUMN_TEXT};
    cols[1] = (glint_column){"n", GLINT_COLUMN_NUMBER};
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        cols[2 + k] = (glint_column){glint_metric_name((glint_metric)k), GLINT_COLUMN_NUMBER};
    glint_table_init(t, cols, 2 + GLINT_METRIC_COUNT);
    int people = glint_table_for_people(format);
    int bad = 0;
    for (size_t i = 0; i < model_count; i++)
        for (size_t j = 0; j < n_count; j++) {
            const glint_metrics *m = &metrics[i * n_count + j];
            char buf[32];
            bad |= glint_table_cell(t, "%s", models[i]->name);
            glint_format_g9(buf, sizeof buf, n[j]);
            bad |= glint_table_cell(t, "%s", buf);
            bad |= metric_cells(t, m, people);
        }
    return bad;
}

int glint_fixed_error_table(glint_table *t, const glint_model *const *forms, size_t form_count,
                            const uint32_t *n, size_t n_count, const glint_fixed_error *errors,
                            glint_table_format format)
{
    static glint_column cols[4 + GLINT_METRIC_COUNT];
    cols[0] = (glint_column){"model", GLINT_COLUMN_TEXT};
    cols[1] = (glint_column){"n", GLINT_COLUMN_NUMBER};
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        cols[2 + k] = (glint_column){glint_metric_name((glint_metric)k), GLINT_COLUMN_NUMBER};
    cols[2 + GLINT_METRIC_COUNT] = (glint_column){"max_lsb", GLINT_COLUMN_NUMBER};
    cols[3 + GLINT_METRIC_COUNT] = (glint_column){"worst_c", GLINT_COLUMN_NUMBER};
    glint_table_init(t, cols, 4 + GLINT_METRIC_COUNT);
    int people = glint_table_for_people(format);
    int bad = 0;
    for (size_t i = 0; i < form_count; i++)
        for (size_t j = 0; j < n_count; j++) {
            const glint_fixed_error *e = &errors[i * n_count + j];
            bad |= glint_table_cell(t, "%s", forms[i]->name);
            bad |= glint_table_cell(t, "%u", n[j]);
            bad |= metric_cells(t, &e->metrics, people);
            if (people) {
                bad |= glint_table_cell(t, "%.3f", e->max_lsb);
            } else {
                char buf[32];
                glint_format_g9(buf, sizeof buf, e->max_lsb);
                bad |= glint_table_cell(t, "%s", buf);
            }
            bad |= glint_table_cell(t, "%d", (int)e->worst_c);
        }
    return bad;
}

int glint_fit_table(glint_table *t, const glint_model *model, glint_metric metric, const double *n,
                  const glint_fit_result *fits, size_t count, glint_table_format format)
{
    /* the columns: model, n, metric, a column per fitted parameter, value,
     * published_ per parameter, published_value, at_bound */
    size_t k = count ? fits[0].count : 0;
    static glint_column cols[6 + 2 * GLINT_MODEL_MAX_PARAMS];
    static char names[2 * GLINT_MODEL_MAX_PARAMS][GLINT_FORMULA_NAME_SIZE + 16];
    size_t c = 0;
    cols[c++] = (glint_column){"model", GLINT_COLUMN_TEXT};
    cols[c++] = (glint_column){"n", GLINT_COLUMN_NUMBER};
    cols[c++] = (glint_column){"metric", GLINT_COLUMN_TEXT};
    for (size_t j = 0; j < k; j++) {
        snprintf(names[j], sizeof names[j], "%s", model->params[fits[0].index[j]].name);
        cols[c++] = (glint_column){names[j], GLINT_COLUMN_NUMBER};
    }
    cols[c++] = (glint_column){"value", GLINT_COLUMN_NUMBER};
    for (size_t j = 0; j < k; j++) {
        snprintf(names[k + j], sizeof names[k + j], "published_%s",
                 model->params[fits[0].index[j]].name);
        cols[c++] = (glint_column){names[k + j], GLINT_COLUMN_NUMBER};
    }
    cols[c++] = (glint_column){"published_value", GLINT_COLUMN_NUMBER};
    cols[c++] = (glint_column){"at_bound", GLINT_COLUMN_NUMBER};
    glint_table_init(t, cols, c);
    int people = glint_table_for_people(format);
    int pct = people && glint_metric_is_relative(metric);
    int bad = 0;
    for (size_t i = 0; i < count; i++) {
        const glint_fit_result *f = &fits[i];
        char buf[32];
        bad |= glint_table_cell(t, "%s", model->name);
        glint_format_g9(buf, sizeof buf, n[i]);
        bad |= glint_table_cell(t, "%s", buf);
        bad |= glint_table_cell(t, "%s", glint_metric_name(metric));
        for (int pass = 0; pass < 2; pass++) {
            const double *p = pass ? f->published_param : f->param;
            double v = pass ? f->published_value : f->value;
            for (size_t j = 0; j < k; j++) {
                if (people)
                    bad |= glint_table_cell(t, "%.6g", p[j]);
                else {
                    glint_format_g9(buf, sizeof buf, p[j]);
                    bad |= glint_table_cell(t, "%s", buf);
                }
            }
            if (people) {
                bad |= glint_table_cell(t, pct ? "%.4f %%" : "%.6g", (pct ? 100.0 : 1.0) * v);
            } else {
                glint_format_g9(buf, sizeof buf, v);
                bad |= glint_table_cell(t, "%s", buf);
            }
        }
        if (people)
            bad |= glint_table_cell(t, "%s", f->at_bound ? "yes" : "no");
        else
            bad |= glint_table_cell(t, "%d", f->at_bound);
    }
    return bad;
}
