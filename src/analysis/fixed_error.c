/* The integer forms measured over every input (glint/analysis.h,
 * glint_fixed_measure): one pass from c = 1 down to c = 0, each input's
 * c^n computed once for all the forms at that n. */
#include <math.h>
#include <string.h>

#include "../common/error.h"
#include "../common/parallel.h"
#include "glint/analysis.h"

enum { CHUNK = 8 }; /* forms measured together (their state is on the stack) */

typedef struct form_state {
    const glint_q16_lobe *lobe;
    double knots[257]; /* lut256: the exact c^n at i / 256 */
    double max_lsb, want_there;
    int32_t worst_c;
    uint32_t got_there;
    double epi, att, tail, max_abs, sq_sum, f_sum;
    double prev_f; /* f at the input above (c + 2^-16) */
    double half_c, extent_c; /* where f first fell to the level; NaN: not yet */
} form_state;

/* F(c) at input i: the formula, with lut256's knots precomputed. */
static double formula_at(const form_state *s, uint32_t i)
{
    if (s->lobe->kind != GLINT_FIXED_LUT256)
        return glint_q16_lobe_formula(s->lobe, i / 65536.0);
    if (i >= 65536u)
        return 1.0;
    uint32_t k = i >> 8;
    return s->knots[k] + (s->knots[k + 1] - s->knots[k]) * ((i & 255u) / 256.0);
}

static double crossing(double level, double c, double f, double prev_f)
{
    /* f <= level at c, prev_f > level at c + h: where the line between
     * them meets the level */
    double h = 1.0 / 65536.0;
    return c + h * (level - f) / (prev_f - f);
}

static double angle_deg(double c)
{
    if (c >= 1.0)
        return 0.0;
    return acos(c) * (180.0 / 3.14159265358979323846);
}

static void measure_chunk(const glint_q16_lobe *lobes, size_t count, glint_fixed_error *out)
{
    form_state st[CHUNK];
    for (size_t k = 0; k < count; k++) {
        form_state *s = &st[k];
        memset(s, 0, sizeof *s);
        s->lobe = &lobes[k];
        s->worst_c = GLINT_Q16_ONE;
        s->half_c = s->extent_c = NAN;
        s->prev_f = NAN;
        if (lobes[k].kind == GLINT_FIXED_LUT256)
            for (int i = 0; i <= 256; i++)
                s->knots[i] = pow(i / 256.0, (double)lobes[k].n);
    }
    const double hw = 1.0 / 65536.0;
    for (int64_t i = GLINT_Q16_ONE; i >= 0; i--) {
        double c = (double)i / 65536.0;
        double w = i == 0 || i == GLINT_Q16_ONE ? 0.5 * hw : hw;
        uint32_t last_n = 0;
        double r = 0.0;
        for (size_t k = 0; k < count; k++) {
            form_state *s = &st[k];
            if (k == 0 || s->lobe->n != last_n) {
                last_n = s->lobe->n;
                r = pow(c, (double)last_n);
            }
            uint32_t q = glint_q16_lobe_eval(s->lobe, (int32_t)i);
            double f = q / 65536.0, want = 65536.0 * formula_at(s, (uint32_t)i);
            double lsb = fabs((double)q - want);
            if (lsb > s->max_lsb) {
                s->max_lsb = lsb;
                s->worst_c = (int32_t)i;
                s->got_there = q;
                s->want_there = want;
            }
            double d = fabs(f - r);
            if (r >= GLINT_EPICENTER_LEVEL && r > 0.0 && d / r > s->epi)
                s->epi = d / r;
            if (r >= GLINT_VISIBLE_LEVEL && r <= GLINT_EPICENTER_LEVEL && d > s->att)
                s->att = d;
            if (r <= GLINT_VISIBLE_LEVEL && f > s->tail)
                s->tail = f;
            if (d > s->max_abs)
                s->max_abs = d;
            s->sq_sum += w * (f - r) * (f - r);
            s->f_sum += w * f;
            if (isnan(s->half_c) && f <= 0.5)
                s->half_c = i == GLINT_Q16_ONE ? 1.0 : crossing(0.5, c, f, s->prev_f);
            if (isnan(s->extent_c) && f <= GLINT_VISIBLE_LEVEL)
                s->extent_c =
                    i == GLINT_Q16_ONE ? 1.0 : crossing(GLINT_VISIBLE_LEVEL, c, f, s->prev_f);
            s->prev_f = f;
        }
    }
    for (size_t k = 0; k < count; k++) {
        const form_state *s = &st[k];
        glint_fixed_error e;
        memset(&e, 0, sizeof e);
        e.max_lsb = s->max_lsb;
        e.worst_c = s->worst_c;
        e.got = s->got_there;
        e.want = s->want_there;
        if (s->max_lsb == 0.0) {
            e.got = glint_q16_lobe_eval(s->lobe, GLINT_Q16_ONE);
            e.want = 65536.0;
        }
        e.metrics.epi_max_rel = s->epi;
        e.metrics.att_max_abs = s->att;
        e.metrics.tail_max = s->tail;
        e.metrics.max_abs = s->max_abs;
        e.metrics.rms = sqrt(s->sq_sum);
        e.metrics.energy_ratio = ((double)s->lobe->n + 1.0) * s->f_sum;
        e.metrics.half_width_deg = isnan(s->half_c) ? 90.0 : angle_deg(s->half_c);
        e.metrics.extent_deg = isnan(s->extent_c) ? 90.0 : angle_deg(s->extent_c);
        out[k] = e;
    }
}

glint_result glint_fixed_measure(const glint_q16_lobe *lobes, size_t count,
                                 glint_fixed_error *out, glint_error *err)
{
    if ((!lobes || !out) && count > 0)
        return glint__fail(err, GLINT_ERR_INVALID, "no forms or no output given");
    for (size_t k = 0; k < count; k++)
        if ((unsigned)lobes[k].kind >= GLINT_FIXED_KIND_COUNT)
            return glint__fail(err, GLINT_ERR_INVALID, "form %zu: not a prepared form", k);
    for (size_t done = 0; done < count; done += CHUNK)
        measure_chunk(lobes + done, count - done < CHUNK ? count - done : CHUNK, out + done);
    return GLINT_OK;
}

typedef struct sweep_job {
    const glint_fixed_sweep_desc *d;
    glint_fixed_error *out;
} sweep_job;

static void sweep_item(size_t j, void *ctx)
{
    const sweep_job *job = ctx;
    const glint_fixed_sweep_desc *d = job->d;
    for (size_t i0 = 0; i0 < d->form_count; i0 += CHUNK) {
        size_t k = d->form_count - i0 < CHUNK ? d->form_count - i0 : CHUNK;
        glint_q16_lobe lobes[CHUNK];
        glint_fixed_error res[CHUNK];
        for (size_t i = 0; i < k; i++) /* each (form, n) was checked before */
            glint_q16_lobe_prepare(&d->forms[i0 + i], d->n[j], &lobes[i], NULL);
        measure_chunk(lobes, k, res);
        for (size_t i = 0; i < k; i++)
            job->out[(i0 + i) * d->n_count + j] = res[i];
    }
}

glint_result glint_fixed_sweep(const glint_fixed_sweep_desc *desc, glint_fixed_error *out,
                               glint_error *err)
{
    if (!desc || !out || (!desc->forms && desc->form_count) || (!desc->n && desc->n_count))
        return glint__fail(err, GLINT_ERR_INVALID, "no description, forms, exponents or output");
    for (size_t i = 0; i < desc->form_count; i++)
        for (size_t j = 0; j < desc->n_count; j++) {
            glint_q16_lobe probe;
            glint_result r = glint_q16_lobe_prepare(&desc->forms[i], desc->n[j], &probe, err);
            if (r != GLINT_OK)
                return r;
        }
    sweep_job job = {desc, out};
    glint__parallel_for(desc->n_count, desc->threads, sweep_item, &job, desc->progress,
                        desc->progress_ctx);
    return GLINT_OK;
}
