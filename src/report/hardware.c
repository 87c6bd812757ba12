/* The report's section "In hardware": the integer forms measured over
 * every input at the figure's exponents. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../table/table.h"
#include "report.h"

static const uint32_t table_n[GLINT_REPORT_FIXED_TABLE_N] = {10, 100, 1000};

static void set_forms(glint_report_fixed *f)
{
    static const glint_fixed_kind rational[] = {GLINT_FIXED_SCHLICK, GLINT_FIXED_SCHLICK_MOD,
                                                GLINT_FIXED_SCHLICK2};
    /* form 2 i + v: kind i, divided as v says (the enum of report.h) */
    _Static_assert(GLINT_REPORT_FIXED_SCHLICK2_NEWTON == 2 * 2 + GLINT_FIXED_NEWTON &&
                       GLINT_REPORT_FIXED_RATIONAL == 2 * 3,
                   "the rational forms are kind by kind, division then Newton's step");
    for (size_t i = 0; i < 3; i++)
        for (int v = 0; v < 2; v++) {
            size_t k = 2 * i + (size_t)v;
            f->form[k] = (glint_fixed_form){.kind = rational[i],
                                            .divider = (glint_fixed_divider)v};
            f->model[k] = glint_model_find(glint_fixed_kind_name(rational[i]));
            snprintf(f->label[k], sizeof f->label[k], "%s %s",
                     glint_fixed_kind_name(rational[i]),
                     glint_fixed_divider_name((glint_fixed_divider)v));
        }
    /* lyon: pow-trunc with m = 4 and a = n / 4 */
    size_t k = GLINT_REPORT_FIXED_LYON;
    f->model[k] = glint_model_find("lyon");
    if (!f->model[k] ||
        glint_fixed_form_of(f->model[k], GLINT_FIXED_DIVIDE, &f->form[k], NULL) != GLINT_OK)
        f->form[k] = (glint_fixed_form){.kind = GLINT_FIXED_POW_TRUNC};
    snprintf(f->label[k], sizeof f->label[k], "lyon (pow-trunc m=4)");
    static const size_t lut[] = {GLINT_REPORT_FIXED_LUT256, GLINT_REPORT_FIXED_LUT256_12};
    static const unsigned bits[] = {16, 12};
    for (size_t i = 0; i < 2; i++) {
        k = lut[i];
        f->form[k] = (glint_fixed_form){.kind = GLINT_FIXED_LUT256, .entry_bits = bits[i]};
        glint_fixed_form_label(&f->form[k], f->label[k], sizeof f->label[k]);
    }
}

glint_result glint_report_fixed_compute(glint_report_fixed *f, const uint32_t *n,
                                        size_t n_count, glint_error *err)
{
    memset(f, 0, sizeof *f);
    set_forms(f);
    if (!n || n_count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "no exponents for the integer forms");
    for (size_t t = 0; t < GLINT_REPORT_FIXED_TABLE_N; t++) {
        size_t j = 0;
        while (j < n_count && n[j] != table_n[t])
            j++;
        if (j == n_count)
            return glint__fail(err, GLINT_ERR_INVALID,
                               "the integer forms' exponents lack n = %u", (unsigned)table_n[t]);
        f->table_n[t] = j;
    }
    f->n = malloc(n_count * sizeof *f->n);
    f->error = malloc(GLINT_REPORT_FIXED_FORMS * n_count * sizeof *f->error);
    if (!f->n || !f->error)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    memcpy(f->n, n, n_count * sizeof *n);
    f->n_count = n_count;
    glint_fixed_sweep_desc desc = {.forms = f->form, .form_count = GLINT_REPORT_FIXED_FORMS,
                                   .n = f->n, .n_count = n_count};
    glint_result r = glint_fixed_sweep(&desc, f->error, err);
    if (r != GLINT_OK)
        return r;
    glint_fixed_form wide = {.kind = GLINT_FIXED_LUT256, .entry_bits = GLINT_FIXED_MAX_ENTRY_BITS};
    glint_q16_lobe lobe;
    if ((r = glint_q16_lobe_prepare(&wide, 1000, &lobe, err)) != GLINT_OK)
        return r;
    return glint_fixed_measure(&lobe, 1, &f->lut24_at_1000, err);
}

void glint_report_fixed_free(glint_report_fixed *f)
{
    free(f->n);
    free(f->error);
    f->n = NULL;
    f->error = NULL;
    f->n_count = 0;
}

double glint_report_fixed_worst_lsb(const glint_report_fixed *f, size_t i)
{
    double worst = 0;
    for (size_t j = 0; j < f->n_count; j++)
        worst = fmax(worst, glint_report_fixed_at(f, i, j)->max_lsb);
    return worst;
}

int glint_report_fixed_table(glint_table *t, const glint_report_fixed *f,
                             glint_table_format format)
{
    static const glint_column cols[] = {
        {"form", GLINT_COLUMN_TEXT},
        {"lsb_n10", GLINT_COLUMN_NUMBER},     {"lsb_n100", GLINT_COLUMN_NUMBER},
        {"lsb_n1000", GLINT_COLUMN_NUMBER},   {"max_abs_n10", GLINT_COLUMN_NUMBER},
        {"max_abs_n100", GLINT_COLUMN_NUMBER}, {"max_abs_n1000", GLINT_COLUMN_NUMBER},
    };
    glint_table_init(t, cols, sizeof cols / sizeof cols[0]);
    int people = glint_table_for_people(format), bad = 0;
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        bad |= glint_table_cell(t, "%s", f->label[i]);
        for (int abs = 0; abs < 2; abs++)
            for (size_t k = 0; k < GLINT_REPORT_FIXED_TABLE_N; k++) {
                const glint_fixed_error *e = glint_report_fixed_at(f, i, f->table_n[k]);
                double v = abs ? e->metrics.max_abs : e->max_lsb;
                char buf[32];
                if (people)
                    snprintf(buf, sizeof buf, abs ? "%.3g" : "%.2f", v);
                else
                    glint_format_g9(buf, sizeof buf, v);
                bad |= glint_table_cell(t, "%s", buf);
            }
    }
    return bad;
}
