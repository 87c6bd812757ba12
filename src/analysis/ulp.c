/* The implementation error of a model's f32 batch form against its f64
 * form, over every float in [0, 1], in worker threads. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "../common/error.h"
#include "../common/parallel.h"
#include "glint/analysis.h"

static const float default_n[] = {1, 2, 5, 10, 50, 100, 1000};

enum { CHUNK = 4096 };
#define LAST_BITS 0x3F800000u /* 1.0f */

/* 1 / (the spacing of floats at |w|): 2^(23-e) for |w| in [2^e, 2^(e+1)),
 * 2^149 below FLT_MIN. */
static double inv_ulp(double w)
{
    /* from the bits (w finite): the sweeps call this for every float, and
     * frexp and ldexp were most of their time */
    uint64_t bits;
    memcpy(&bits, &w, sizeof bits);
    int e = (int)((bits >> 52) & 0x7ffu) - 1023; /* 0 and subnormals: -1023 */
    if (e < -126)
        return 0x1p149;
    uint64_t inv = (uint64_t)(23 - e + 1023) << 52;
    double r;
    memcpy(&r, &inv, sizeof r);
    return r;
}

typedef struct worst {
    double ulp;
    float c, n, got;
    double want;
    int bad; /* not finite: c, n, got, want say where */
} worst;

/* Is a better than b as the worst: larger error, then smaller n index and c
 * (so that the result does not depend on which thread found it). */
static int beats(const worst *a, size_t an, const worst *b, size_t bn)
{
    if (a->bad != b->bad)
        return a->bad > b->bad;
    if (a->bad)
        return an < bn || (an == bn && a->c < b->c);
    if (a->ulp != b->ulp)
        return a->ulp > b->ulp;
    return an < bn || (an == bn && a->c < b->c);
}

typedef struct job {
    const glint_ulp_desc *desc;
    const float *n;
    size_t n_count, chunks_per_n, total;
    uint64_t stride, values; /* values an n: every stride-th float, and 1 */
    pthread_mutex_t lock;
    worst best; /* of the chunks done */
    size_t best_n; /* its n's index; SIZE_MAX: none yet */
} job;

/* Chunk k: CHUNK floats at one n, the worst of them kept if it beats the
 * worst so far. */
static void run_chunk(size_t k, void *ctx)
{
    job *j = ctx;
    size_t ni = k / j->chunks_per_n, chunk = k % j->chunks_per_n;
    float n = j->n[ni];
    /* value v is the float of bits v * stride, the last one 1 itself */
    uint64_t first = (uint64_t)chunk * CHUNK;
    float c[CHUNK], got[CHUNK];
    double cd[CHUNK], want[CHUNK];
    size_t count = 0;
    for (uint64_t v = first; count < CHUNK && v < j->values; v++) {
        uint64_t bits = v * j->stride;
        uint32_t b = bits < LAST_BITS ? (uint32_t)bits : LAST_BITS;
        memcpy(&c[count], &b, sizeof b);
        cd[count] = c[count];
        count++;
    }
    if (count == 0)
        return;
    const glint_model *m = j->desc->model;
    m->batch(m, c, n, got, count);
    glint_model_batch_f64(m, cd, (double)n, want, count);
    /* within the chunk n is one: beats() comes down to the larger error,
     * then the smaller c, and the first input not finite ends the chunk */
    worst w = {-1.0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < count; i++) {
        if (!isfinite(got[i]) || !isfinite(want[i])) {
            w = (worst){0, c[i], n, got[i], want[i], 1};
            break;
        }
        double u = fabs((double)got[i] - want[i]) * inv_ulp(want[i]);
        if (u > w.ulp || (u == w.ulp && c[i] < w.c))
            w = (worst){u, c[i], n, got[i], want[i], 0};
    }
    pthread_mutex_lock(&j->lock);
    if (j->best_n == SIZE_MAX || beats(&w, ni, &j->best, j->best_n)) {
        j->best = w;
        j->best_n = ni;
    }
    pthread_mutex_unlock(&j->lock);
}

glint_result glint_ulp_measure(const glint_ulp_desc *desc, glint_ulp_error *out,
                               glint_error *err)
{
    if (!desc || !out || !desc->model || !desc->model->batch)
        return glint__fail(err, GLINT_ERR_INVALID, "no model or no output given");
    const float *n = desc->n ? desc->n : default_n;
    size_t n_count = desc->n ? desc->n_count : sizeof default_n / sizeof default_n[0];
    if (n_count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "no exponents given");
    for (size_t i = 0; i < n_count; i++) {
        glint_result r = glint_lobe_check_exponent_f32(n[i], err);
        if (r != GLINT_OK)
            return r;
    }
    job j;
    memset(&j, 0, sizeof j);
    j.desc = desc;
    j.n = n;
    j.n_count = n_count;
    j.stride = desc->stride > 1 ? desc->stride : 1;
    j.values = (LAST_BITS + j.stride - 1) / j.stride + 1;
    j.chunks_per_n = (size_t)((j.values + CHUNK - 1) / CHUNK);
    j.total = j.chunks_per_n * n_count;
    j.best_n = SIZE_MAX;
    pthread_mutex_init(&j.lock, NULL);
    glint__parallel_for(j.total, desc->threads, run_chunk, &j, desc->progress,
                        desc->progress_ctx);
    pthread_mutex_destroy(&j.lock);
    if (desc->progress)
        desc->progress(j.total, j.total, desc->progress_ctx);
    const worst *w = &j.best;
    if (w->bad)
        return glint__fail(err, GLINT_ERR_NOT_FINITE,
                           "%s: n = %.9g gives %.9g in f32 and %.17g in f64 at c = %.9g",
                           desc->model->name, (double)w->n, (double)w->got, w->want,
                           (double)w->c);
    out->max_ulp = w->ulp;
    out->worst_cos = w->c;
    out->worst_n = w->n;
    out->got = w->got;
    out->want = w->want;
    out->bound = desc->model->ulp ? desc->model->ulp->bound : NAN;
    return GLINT_OK;
}
