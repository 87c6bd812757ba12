/* Exponent lists and the parallel sweep over (model, n). */
#include <math.h>
#include <stdatomic.h>
#include <stdint.h>

#include "../common/error.h"
#include "../common/parallel.h"
#include "glint/analysis.h"

static const double default_exponents[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};

size_t glint_default_exponents(const double **n)
{
    if (n)
        *n = default_exponents;
    return sizeof default_exponents / sizeof default_exponents[0];
}

static int exponent_ok(double n)
{
    return isfinite(n) && n > 0.0;
}

size_t glint_n_range_linear(double a, double b, double step, double *out, size_t cap)
{
    if (!exponent_ok(a) || !exponent_ok(b) || a > b || !isfinite(step) || !(step > 0.0))
        return 0;
    double span = (b - a) / step;
    if (!(span < 1e9))
        return 0; /* more values than anyone can want: a bad step, not a sweep */
    size_t count = (size_t)floor(span + 1e-6) + 1;
    for (size_t i = 0; i < count && i < cap; i++) {
        double v = a + step * (double)i;
        out[i] = i + 1 == count && fabs(v - b) <= 1e-6 * step ? b : v;
    }
    return count;
}

size_t glint_n_range_log(double a, double b, double per_decade, double *out, size_t cap)
{
    if (!exponent_ok(a) || !exponent_ok(b) || a > b || !isfinite(per_decade) ||
        per_decade < 1.0 || per_decade != floor(per_decade) || per_decade > 1e6)
        return 0;
    double steps = log10(b / a) * per_decade;
    if (!(steps < 1e9))
        return 0;
    size_t whole = (size_t)floor(steps + 1e-9);
    /* b itself ends the list, whether or not it falls on the grid. */
    int on_grid = fabs(steps - (double)whole) <= 1e-9;
    size_t count = whole + 1 + (on_grid ? 0 : 1);
    for (size_t i = 0; i < count && i < cap; i++)
        out[i] = i + 1 == count ? b : i == 0 ? a : a * pow(10.0, (double)i / per_decade);
    return count;
}

typedef struct sweep_job {
    const glint_sweep_desc *desc;
    glint_metrics *out;
    atomic_size_t failed_at; /* the first failing (model, n) in order; SIZE_MAX: none */
} sweep_job;

static void sweep_item(size_t k, void *ctx)
{
    sweep_job *job = ctx;
    const glint_sweep_desc *d = job->desc;
    /* n was checked before the workers started: what can fail is a model
     * that is not finite somewhere. The earliest failure wins; items after
     * it are not needed. */
    if (k > atomic_load(&job->failed_at))
        return;
    size_t i = k / d->n_count, j = k % d->n_count;
    if (glint_metrics_compute(d->models[i], d->n[j], &job->out[k], NULL) != GLINT_OK) {
        size_t seen = atomic_load(&job->failed_at);
        while (k < seen && !atomic_compare_exchange_weak(&job->failed_at, &seen, k)) {
        }
    }
}

glint_result glint_sweep(const glint_sweep_desc *desc, glint_metrics *out, glint_error *err)
{
    if (!desc || (!out && desc->model_count * desc->n_count > 0))
        return glint__fail(err, GLINT_ERR_INVALID, "no sweep or no output given");
    if ((desc->model_count && !desc->models) || (desc->n_count && !desc->n))
        return glint__fail(err, GLINT_ERR_INVALID, "a sweep needs its model and n arrays");
    for (size_t i = 0; i < desc->model_count; i++)
        if (!desc->models[i] || !desc->models[i]->f64)
            return glint__fail(err, GLINT_ERR_INVALID, "model %zu of the sweep is NULL", i);
    for (size_t j = 0; j < desc->n_count; j++) {
        glint_result r = glint_analysis_check_exponent(desc->n[j], err);
        if (r != GLINT_OK)
            return r;
    }

    size_t total = desc->model_count * desc->n_count;
    sweep_job job;
    job.desc = desc;
    job.out = out;
    atomic_init(&job.failed_at, SIZE_MAX);
    glint__parallel_for(total, desc->threads, sweep_item, &job, desc->progress,
                        desc->progress_ctx);
    size_t failed = atomic_load(&job.failed_at);
    if (failed != SIZE_MAX) { /* the message, again, in this thread */
        glint_metrics scratch;
        return glint_metrics_compute(desc->models[failed / desc->n_count],
                                     desc->n[failed % desc->n_count], &scratch, err);
    }
    if (desc->progress)
        desc->progress(total, total, desc->progress_ctx);
    return GLINT_OK;
}
