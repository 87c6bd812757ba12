/* The lobe benchmark: every model's batch function and the peers over the
 * same arrays, medians of repeated runs, ratios in the same process. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "timing.h"

void glint__sleef_powf_purec(const float *in, float n, float *out, size_t count);
void glint__stream_purec(const float *in, float n, float *out, size_t count);
void glint__clamp_purec(const float *in, float n, float *out, size_t count);
#if GLINT_HAVE_X86_SIMD
void glint__sleef_powf_sse2(const float *in, float n, float *out, size_t count);
void glint__sleef_powf_avx2(const float *in, float n, float *out, size_t count);
void glint__sleef_powf_avx512(const float *in, float n, float *out, size_t count);
void glint__stream_sse2(const float *in, float n, float *out, size_t count);
void glint__stream_avx2(const float *in, float n, float *out, size_t count);
void glint__stream_avx512(const float *in, float n, float *out, size_t count);
void glint__clamp_sse2(const float *in, float n, float *out, size_t count);
void glint__clamp_avx2(const float *in, float n, float *out, size_t count);
void glint__clamp_avx512(const float *in, float n, float *out, size_t count);
#endif
#define GLINT__NAIVE_DECL(suffix)                                                       \
    void glint__naive_schlick_##suffix(const float *c, float n, float *y, size_t count); \
    void glint__naive_schlick_mod_##suffix(const float *c, float n, float *y, size_t count); \
    void glint__naive_schlick2_##suffix(const float *c, float n, float *y, size_t count);
GLINT__NAIVE_DECL(purec)
#if GLINT_HAVE_X86_SIMD
GLINT__NAIVE_DECL(sse2)
GLINT__NAIVE_DECL(avx2)
GLINT__NAIVE_DECL(avx512)
#endif

typedef void (*array_fn)(const float *in, float n, float *out, size_t count);

static void powf_loop(const float *in, float n, float *out, size_t count)
{
    for (size_t i = 0; i < count; i++)
        out[i] = powf(in[i], n);
}

/* SLEEF's powf, the streaming multiply and the clamp, all at the widest
 * level the CPU runs (the same level glint's batch functions use). */
static array_fn widest(const char **level, array_fn *stream, array_fn *clamp)
{
#if GLINT_HAVE_X86_SIMD
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) {
        *level = "avx512f";
        *stream = glint__stream_avx512;
        *clamp = glint__clamp_avx512;
        return glint__sleef_powf_avx512;
    }
    if (__builtin_cpu_supports("avx2")) {
        *level = "avx2";
        *stream = glint__stream_avx2;
        *clamp = glint__clamp_avx2;
        return glint__sleef_powf_avx2;
    }
    if (__builtin_cpu_supports("sse2")) {
        *level = "sse2";
        *stream = glint__stream_sse2;
        *clamp = glint__clamp_sse2;
        return glint__sleef_powf_sse2;
    }
#endif
    *level = "purec";
    *stream = glint__stream_purec;
    *clamp = glint__clamp_purec;
    return glint__sleef_powf_purec;
}

/* The naive loop of a table row's printed formula, built for the level the
 * batch functions run at; NULL for the models without one. */
static array_fn naive_for(const glint_model *m)
{
    if (m != glint_model_get(m->id))
        return NULL; /* a formula or a copy: not the row itself */
#define GLINT__NAIVE_PICK(suffix)                                               \
    switch (m->id) {                                                            \
    case GLINT_MODEL_SCHLICK: return glint__naive_schlick_##suffix;             \
    case GLINT_MODEL_SCHLICK_MOD: return glint__naive_schlick_mod_##suffix;     \
    case GLINT_MODEL_SCHLICK2: return glint__naive_schlick2_##suffix;           \
    default: return NULL;                                                       \
    }
    switch (glint_simd_best()) {
#if GLINT_HAVE_X86_SIMD
    case GLINT_SIMD_AVX512: GLINT__NAIVE_PICK(avx512)
    case GLINT_SIMD_AVX2: GLINT__NAIVE_PICK(avx2)
    case GLINT_SIMD_SSE2: GLINT__NAIVE_PICK(sse2)
#endif
    default: GLINT__NAIVE_PICK(purec)
    }
#undef GLINT__NAIVE_PICK
}

typedef struct job {
    const float *in;
    float *out;
    size_t count;
    float n;
    int runs;
    size_t reps; /* passes a run, so that one run lasts ~10 ms */
} job;

static volatile float sink;

/* Seconds for one pass of fn (or of a model's batch, exact or fast, when fn
 * is NULL), over a run of j->reps passes. */
static double one_run(const job *j, array_fn fn, const glint_model *model,
                      glint_bench_variant variant)
{
    /* Called through a volatile pointer, with a barrier after each pass, so
     * that the compiler can neither inline a pass nor merge repeated ones. */
    array_fn volatile call = fn;
    double t0 = now();
    for (size_t k = 0; k < j->reps; k++) {
        if (call)
            call(j->in, j->n, j->out, j->count);
        else if (variant == GLINT_BENCH_FAST)
            model->batch_fast(model, j->in, j->n, j->out, j->count);
        else
            model->batch(model, j->in, j->n, j->out, j->count);
        __asm__ volatile("" : : "r"(j->out) : "memory");
    }
    double t = (now() - t0) / (double)j->reps;
    sink = j->out[j->count / 2];
    return t;
}

/* Median seconds for one pass (run -1 warms caches and pages). */
static double median_pass(const job *j, array_fn fn, const glint_model *model,
                          glint_bench_variant variant)
{
    double t[64];
    int runs = j->runs < 64 ? j->runs : 64;
    for (int r = -1; r < runs; r++) {
        double s = one_run(j, fn, model, variant);
        if (r >= 0)
            t[r] = s;
    }
    return median(t, (size_t)runs);
}

/* The same for a model and its naive loop, their runs taken in turns, so
 * that both see the same state of the machine (clock, neighbours). */
static void median_pair(const job *j, array_fn naive, const glint_model *model,
                        glint_bench_variant variant, double *model_s, double *naive_s)
{
    double t[64], u[64];
    int runs = j->runs < 64 ? j->runs : 64;
    for (int r = -1; r < runs; r++) {
        double s = one_run(j, naive, NULL, variant), m = one_run(j, NULL, model, variant);
        if (r >= 0) {
            u[r] = s;
            t[r] = m;
        }
    }
    *naive_s = median(u, (size_t)runs);
    *model_s = median(t, (size_t)runs);
}

static double chain_ns(const glint_model *m, float n, long steps)
{
    float c = 0.9f;
    double t0 = now();
    for (long i = 0; i < steps; i++) {
        /* each input depends on the last result; the affine step keeps c in
         * (0, 1) where every model does its full work */
        float y = m ? m->f32(m, c, n) : powf(c, n);
        c = 0.5f + 0.45f * y;
    }
    double t = now() - t0;
    sink = c;
    return 1e9 * t / (double)steps;
}

void glint_bench_machine(char *buf, size_t size)
{
    char model[160] = "unknown CPU";
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[256];
        while (fgets(line, sizeof line, f))
            if (strncmp(line, "model name", 10) == 0) {
                const char *colon = strchr(line, ':');
                if (colon) {
                    snprintf(model, sizeof model, "%s", colon + 2);
                    model[strcspn(model, "\n")] = '\0';
                }
                break;
            }
        fclose(f);
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    snprintf(buf, size, "%s, %ld core%s, batch level %s", model, cores, cores == 1 ? "" : "s",
             glint_simd_name(glint_simd_best()));
}

size_t glint_bench_models(const glint_bench_desc *desc, const glint_model **out, size_t cap)
{
    size_t count = 0;
    for (size_t i = 0; i < glint_model_count(); i++) {
        const glint_model *m = glint_model_at(i);
        if (m->flags & GLINT_MODEL_FAMILY)
            continue;
        if (count < cap)
            out[count] = m;
        count++;
    }
    for (size_t i = 0; i < desc->extra_model_count; i++) {
        if (count < cap)
            out[count] = desc->extra_models[i];
        count++;
    }
    return count < GLINT_BENCH_MAX_MODELS ? count : GLINT_BENCH_MAX_MODELS;
}

size_t glint_bench_lobe_rows(const glint_bench_desc *desc)
{
    const glint_model *models[GLINT_BENCH_MAX_MODELS];
    size_t count = glint_bench_models(desc, models, GLINT_BENCH_MAX_MODELS), rows = 0;
    for (size_t i = 0; i < count; i++)
        rows += glint_model_has_kernels(models[i]) ? 2 : 1;
    return 2 * rows;
}

/* The models that call the C library per element (pow, exp, acos: the
 * reference's kernel and the formulas with a transcendental) cost about as
 * much as powf: they get its shorter runs too. The other kernels compute
 * theirs inline. */
static int is_slow(const glint_model *m)
{
    return m->ops.transcendental > 0 &&
           (m == glint_model_reference() || !glint_model_has_kernels(m));
}

int glint_bench_run(const glint_bench_desc *desc, glint_bench_peers peers[2],
                    glint_bench_lobe *lobe, glint_bench_latency *latency)
{
    float n = desc->n > 0 ? desc->n : 50.0f;
    size_t sizes[2] = {4096, desc->quick ? (size_t)4 << 20 : (size_t)64 << 20};
    const glint_model *models[GLINT_BENCH_MAX_MODELS];
    size_t model_count = glint_bench_models(desc, models, GLINT_BENCH_MAX_MODELS);
    size_t rows = glint_bench_lobe_rows(desc);
    size_t total = 2 * 4 + rows + model_count + 1, done = 0;
    /* Aligned to a cache line: malloc's 16 bytes split a 64-byte vector over
     * two lines in three loads out of four, which costs the stream multiply a
     * third of its rate on an L1-resident array. */
    void *in_mem = NULL, *out_mem = NULL;
    if (posix_memalign(&in_mem, GLINT_BENCH_ALIGN, sizes[1] * sizeof(float)) ||
        posix_memalign(&out_mem, GLINT_BENCH_ALIGN, sizes[1] * sizeof(float))) {
        free(in_mem);
        return -1;
    }
    float *in = in_mem, *out = out_mem;
    uint32_t state = 12345u; /* inputs spread over [0, 1], the same every run */
    for (size_t i = 0; i < sizes[1]; i++) {
        state = state * 1664525u + 1013904223u;
        in[i] = (float)(state >> 8) / 16777216.0f;
    }
    const char *level;
    array_fn stream_multiply, clamp;
    array_fn sleef = widest(&level, &stream_multiply, &clamp);
    size_t row_index = 0;
    for (int a = 0; a < 2; a++) {
        job j = {in, out, sizes[a], n, desc->quick ? 5 : 11, 1};
        if (a == 0)
            j.reps = desc->quick ? 200 : 2000;
        else
            j.runs = desc->quick ? 3 : 5;
        glint_bench_peers *p = &peers[a];
        p->count = sizes[a];
        p->sleef_level = level;
        p->naive_level = glint_simd_name(glint_simd_best());
        p->stream_geval = 1e-9 * (double)j.count / median_pass(&j, stream_multiply, NULL, 0);
        if (desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
        job slow = j;
        slow.reps = a == 0 ? j.reps / 20 + 1 : 1; /* powf is ~100x slower */
        p->powf_geval = 1e-9 * (double)j.count / median_pass(&slow, powf_loop, NULL, 0);
        if (desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
        job mid = j;
        mid.reps = a == 0 ? j.reps / 4 + 1 : 1;
        p->sleef_geval = 1e-9 * (double)j.count / median_pass(&mid, sleef, NULL, 0);
        if (desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
        p->clamp_geval = 1e-9 * (double)j.count / median_pass(&j, clamp, NULL, 0);
        if (desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
        for (size_t i = 0; i < model_count; i++)
            for (int variant = 0; variant < 2; variant++) {
                const glint_model *m = models[i];
                if (variant == GLINT_BENCH_FAST && !glint_model_has_kernels(m))
                    continue;
                glint_bench_lobe *row = &lobe[row_index++];
                job mj = is_slow(m) ? slow : j;
                row->model = m;
                row->variant = (glint_bench_variant)variant;
                row->array = (glint_bench_array)a;
                array_fn naive = naive_for(m);
                if (naive) {
                    double model_s, naive_s;
                    median_pair(&mj, naive, m, row->variant, &model_s, &naive_s);
                    row->geval_per_s = 1e-9 * (double)j.count / model_s;
                    row->naive_geval = 1e-9 * (double)j.count / naive_s;
                    row->vs_naive = row->geval_per_s / row->naive_geval;
                } else {
                    row->geval_per_s =
                        1e-9 * (double)j.count / median_pass(&mj, NULL, m, row->variant);
                    row->naive_geval = row->vs_naive = NAN;
                }
                row->vs_stream = row->geval_per_s / p->stream_geval;
                row->vs_powf = row->geval_per_s / p->powf_geval;
                row->vs_sleef_powf = row->geval_per_s / p->sleef_geval;
                if (desc->progress)
                    desc->progress(++done, total, desc->progress_ctx);
            }
    }
    long steps = desc->quick ? 200000 : 2000000;
    for (size_t i = 0; i <= model_count; i++) {
        const glint_model *m = i < model_count ? models[i] : NULL;
        latency[i].model = m;
        double t[5];
        long s = m && is_slow(m) ? steps / 4 : steps;
        for (int r = 0; r < 5; r++)
            t[r] = chain_ns(m, n, s);
        latency[i].ns = median(t, 5);
        if (desc->progress)
            desc->progress(++done, total, desc->progress_ctx);
    }
    free(in);
    free(out);
    return 0;
}
