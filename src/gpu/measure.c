/* glint_gpu_measure: the harnesses for every model, compiled to SPIR-V
 * here and to each target's machine code by RADV, and the differences
 * that are the lobe's cost (docs/GPU.md). */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../common/error.h"
#include "../common/fd.h"
#include "../shader/shader.h"
#include "gpu.h"

#ifdef GLINT_HAVE_GPU
#include "radv.h"
#include "spirv.h"
#endif

/* evaluations per lane: enough that what a lobe computes once for all of
 * them (its work on n alone) is a sixteenth of a figure, few enough that
 * sixteen chains fit the registers without spilling */
enum { EVALUATIONS = 16 };

int glint_gpu_available(char *why, size_t size)
{
#ifdef GLINT_HAVE_GPU
    char path[4096];
    if (glint__radv_driver_file(path, sizeof path) != 0) {
        snprintf(why, size, "%s", path);
        return 0;
    }
    snprintf(why, size, "%s", "");
    return 1;
#else
    snprintf(why, size, "%s", GLINT__NO_GPU_COMPILER);
    return 0;
#endif
}

void glint_gpu_report_free(glint_gpu_report *r)
{
    if (!r)
        return;
    free(r->cost);
    free(r->reference);
    free(r->targets);
    free(r->wave_size);
    free(r->isa);
    free(r);
}

#ifndef GLINT_HAVE_GPU

glint_result glint_gpu_measure(const glint_gpu_request *rq, glint_gpu_report **out,
                               glint_error *err)
{
    (void)rq;
    *out = NULL;
    char why[300];
    glint_gpu_available(why, sizeof why);
    return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", why);
}

#else

/* The shaders of one model, in SPIR-V. */
typedef struct model_spv {
    glint__spirv exported, exported_one, bare, bare_one, vertex, fragment;
} model_spv;

static void free_model_spv(model_spv *m)
{
    free(m->exported.code);
    free(m->exported_one.code);
    free(m->bare.code);
    free(m->bare_one.code);
    free(m->vertex.code);
    free(m->fragment.code);
}

static glint_result compute_spv(const char *function, const char *name, int evaluations,
                                glint__spirv *out, glint_error *err)
{
    char *src = glint_gpu_harness(function, name, evaluations);
    if (!src)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    int stage = GLINT__SPIRV_COMPUTE;
    const char *sources[1] = {src};
    glint_result rc = glint__spirv_compile(sources, &stage, 1, out, err);
    free(src);
    return rc;
}

/* A model's exported and bare harnesses, and (program) its --full pair. */
static glint_result model_shaders(const glint_model *m, int program, model_spv *out,
                                  glint_error *err)
{
    memset(out, 0, sizeof *out);
    char name[72];
    glint_shader_function_name(m, name, sizeof name);
    char *exported = NULL, *bare = NULL, *full = NULL;
    glint_result rc = glint_shader_emit(m, GLINT_SHADER_GLSL, 0, &exported, err);
    if (rc == GLINT_OK)
        rc = glint_shader_emit_bare(m, GLINT_SHADER_GLSL, &bare, err);
    if (rc == GLINT_OK)
        rc = compute_spv(exported, name, EVALUATIONS, &out->exported, err);
    if (rc == GLINT_OK)
        rc = compute_spv(exported, name, 1, &out->exported_one, err);
    if (rc == GLINT_OK)
        rc = compute_spv(bare, name, EVALUATIONS, &out->bare, err);
    if (rc == GLINT_OK)
        rc = compute_spv(bare, name, 1, &out->bare_one, err);
    if (rc == GLINT_OK && program)
        rc = glint_shader_emit(m, GLINT_SHADER_GLSL, 1, &full, err);
    if (rc == GLINT_OK && program) {
        const char *mark = "// ---- fragment ----\n";
        char *split = strstr(full, mark);
        if (!split) {
            rc = glint__fail(err, GLINT_ERR_INVALID, "the full program of %s has no fragment part",
                             m->name);
        } else {
            *split = '\0';
            const char *sources[2] = {full, split + strlen(mark)};
            int stages[2] = {GLINT__SPIRV_VERTEX, GLINT__SPIRV_FRAGMENT};
            glint__spirv pair[2];
            rc = glint__spirv_compile(sources, stages, 2, pair, err);
            if (rc == GLINT_OK) {
                out->vertex = pair[0];
                out->fragment = pair[1];
            }
        }
    }
    if (rc != GLINT_OK && err && m) {
        /* name the model: a formula's shader that a compiler refuses */
        glint_error keep = *err;
        glint__fail(err, keep.code, "%s: %s", m->name, keep.message);
    }
    free(exported);
    free(bare);
    free(full);
    if (rc != GLINT_OK)
        free_model_spv(out);
    return rc;
}

/* The one-evaluation harness's SPIR-V against that of `return c;`: the
 * lobe's function once (glslang leaves functions as they are, the
 * optimiser does not inline them) and its call. */
static void spirv_per_evaluation(const glint__spirv *harness, const glint__spirv *baseline,
                                 glint_gpu_spirv *out)
{
    glint__spirv_counts h, b;
    memset(out, 0, sizeof *out);
    if (glint__spirv_count(harness->code, harness->words, &h) != 0 ||
        glint__spirv_count(baseline->code, baseline->words, &b) != 0)
        return;
    out->instructions = (double)(h.instructions - b.instructions);
    out->ext_calls = (double)(h.ext_calls - b.ext_calls);
    size_t w = 0;
    for (int k = 1; k < GLINT__SPIRV_EXT_MAX; k++) {
        int d = h.ext[k] - b.ext[k];
        if (d == 0 || w >= sizeof out->ext_text)
            continue;
        const char *name = glint__spirv_ext_name(k);
        char number[16];
        if (!name) {
            snprintf(number, sizeof number, "GLSL.std.450#%d", k);
            name = number;
        }
        int n = snprintf(out->ext_text + w, sizeof out->ext_text - w, "%s%s %d", w ? ", " : "",
                         name, d);
        if (n > 0)
            w += (size_t)n;
    }
}

static void per_evaluation(const glint__radv_result *h, const glint__radv_result *b,
                           const glint__radv_result *one, glint_gpu_counts *out)
{
    double k = EVALUATIONS;
    out->valu = (h->isa.valu - b->isa.valu) / k;
    out->trans = (h->isa.trans - b->isa.trans) / k;
    out->salu = (h->isa.salu - b->isa.salu) / k;
    out->branches = ((double)h->branches - (double)b->branches) / k;
    out->code_bytes = ((double)h->code_size - (double)b->code_size) / k;
    out->latency = ((double)h->latency - (double)b->latency) / k;
    out->throughput = ((double)h->throughput - (double)b->throughput) / k;
    out->vgprs = one ? (int)one->vgprs : 0;
    out->sgprs = one ? (int)one->sgprs : 0;
}

/* jobs per model: exported (16), exported (1), bare (16), and with
 * rq->program the --full program */
enum { BASELINE = 0, BASELINE_ONE = 1, FIRST_MODEL = 2 };

glint_result glint_gpu_measure(const glint_gpu_request *rq, glint_gpu_report **out,
                               glint_error *err)
{
    *out = NULL;
    char why[300];
    if (!glint_gpu_available(why, sizeof why))
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", why);
    if (!rq || rq->target_count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "no target");
    for (size_t t = 0; t < rq->target_count; t++)
        if (!glint_gpu_target_at((size_t)rq->targets[t]))
            return glint__fail(err, GLINT_ERR_INVALID, "unknown target %d", rq->targets[t]);
    const glint_model *phong = glint_model_find("phong");
    /* phong, for the ratios: one of the models asked for, measured once,
     * or one more, last */
    size_t ref = rq->model_count;
    for (size_t i = 0; i < rq->model_count && ref == rq->model_count; i++)
        if (rq->models[i] == phong)
            ref = i;
    size_t models = rq->model_count + (ref == rq->model_count);
    size_t per_model = rq->program ? 4 : 3;
    size_t jobs_count = FIRST_MODEL + models * per_model;
    glint_result rc = GLINT_OK;
    model_spv *spv = calloc(models, sizeof *spv);
    glint__radv_job *jobs = calloc(jobs_count, sizeof *jobs);
    glint__radv_result *res = calloc(jobs_count * rq->target_count, sizeof *res);
    glint_gpu_report *r = calloc(1, sizeof *r);
    glint__spirv base = {0}, base_one = {0}, plain_one = {0};
    if (!spv || !jobs || !res || !r) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    r->model_count = rq->model_count;
    r->target_count = rq->target_count;
    r->evaluations = EVALUATIONS;
    r->cost = calloc(rq->model_count * rq->target_count + 1, sizeof *r->cost);
    r->reference = calloc(rq->target_count, sizeof *r->reference);
    r->targets = calloc(rq->target_count, sizeof *r->targets);
    r->wave_size = calloc(rq->target_count, sizeof *r->wave_size);
    if (!r->cost || !r->reference || !r->targets || !r->wave_size) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    memcpy(r->targets, rq->targets, rq->target_count * sizeof *r->targets);

    /* the baseline: the identity lobe on c clamped into [0, 1], the least
     * a lobe with glint's range computes */
    static const char identity[] =
        "float glint_identity(float c, float n)\n{\n    return clamp(c, 0.0, 1.0);\n}\n";
    /* and for the SPIR-V, the identity itself: what a function's body
     * calls, its clamp included, is counted */
    static const char plain[] = "float glint_identity(float c, float n)\n{\n    return c;\n}\n";
    if ((rc = compute_spv(identity, "glint_identity", EVALUATIONS, &base, err)) != GLINT_OK ||
        (rc = compute_spv(identity, "glint_identity", 1, &base_one, err)) != GLINT_OK ||
        (rc = compute_spv(plain, "glint_identity", 1, &plain_one, err)) != GLINT_OK)
        goto done;
    jobs[BASELINE].compute = base;
    jobs[BASELINE_ONE].compute = base_one;
    for (size_t i = 0; i < models; i++) {
        const glint_model *m = i < rq->model_count ? rq->models[i] : phong;
        if ((rc = model_shaders(m, rq->program, &spv[i], err)) != GLINT_OK)
            goto done;
        glint__radv_job *j = &jobs[FIRST_MODEL + i * per_model];
        j[0].compute = spv[i].exported;
        j[1].compute = spv[i].exported_one;
        j[1].want_assembly = rq->want_isa && i == 0;
        j[2].compute = spv[i].bare;
        if (rq->program) {
            j[3].vertex = spv[i].vertex;
            j[3].fragment = spv[i].fragment;
        }
    }
    rc = glint__radv_run(jobs, jobs_count, rq->targets, rq->target_count, res, r->driver,
                         sizeof r->driver, rq->progress, rq->progress_ctx, err);
    if (rc != GLINT_OK)
        goto done;
    for (size_t t = 0; t < rq->target_count; t++) {
        const glint__radv_result *tr = &res[t * jobs_count];
        r->wave_size[t] = tr[BASELINE].subgroup;
        for (size_t i = 0; i < models; i++) {
            const glint__radv_result *mr = &tr[FIRST_MODEL + i * per_model];
            glint_gpu_cost *c = i < rq->model_count ? &r->cost[i * rq->target_count + t]
                                                    : &r->reference[t];
            const glint_model *m = i < rq->model_count ? rq->models[i] : phong;
            per_evaluation(&mr[0], &tr[BASELINE], &mr[1], &c->exported);
            per_evaluation(&mr[2], &tr[BASELINE], &mr[1], &c->bare);
            spirv_per_evaluation(&spv[i].exported_one, &plain_one, &c->spirv_exported);
            spirv_per_evaluation(&spv[i].bare_one, &plain_one, &c->spirv_bare);
            c->carries_nan = glint_shader_carries_nan(m);
            if (rq->program) {
                c->program_valu = mr[3].isa.valu;
                c->program_instructions = (double)mr[3].instructions;
            } else {
                c->program_valu = c->program_instructions = NAN;
            }
            if (i == 0 && rq->want_isa && t == 0 && mr[1].assembly) {
                r->isa = mr[1].assembly;
                ((glint__radv_result *)mr)[1].assembly = NULL;
            }
            if (i == ref && i < rq->model_count)
                r->reference[t] = *c;
        }
    }
done:
    if (res)
        for (size_t k = 0; k < jobs_count * rq->target_count; k++)
            free(res[k].assembly);
    free(res);
    free(jobs);
    if (spv)
        for (size_t i = 0; i < models; i++)
            free_model_spv(&spv[i]);
    free(spv);
    free(base.code);
    free(base_one.code);
    free(plain_one.code);
    if (rc != GLINT_OK) {
        glint_gpu_report_free(r);
        return rc;
    }
    *out = r;
    return GLINT_OK;
}

#endif

/* ---- the same in a process of its own ---- */

/* What the process sends: glint_gpu_measure's result and message, and
 * with a report its arrays after it (the same binary reads them: the
 * structures' own bytes). */
typedef struct answer_head {
    uint32_t magic;
    int32_t result;
    glint_error error;
    int32_t measured;
    glint_gpu_report report; /* its pointers are not read */
    uint64_t isa_len;
} answer_head;
enum { ANSWER_MAGIC = 0x67707521 };

static size_t cost_count(const glint_gpu_report *m)
{
    return m->model_count * m->target_count + 1;
}

static void send_answer(int fd, const glint_gpu_request *rq)
{
    answer_head h;
    memset(&h, 0, sizeof h);
    h.magic = ANSWER_MAGIC;
    glint_gpu_report *m = NULL;
    h.result = (int32_t)glint_gpu_measure(rq, &m, &h.error);
    h.measured = m != NULL;
    if (m) {
        h.report = *m;
        h.isa_len = m->isa ? strlen(m->isa) : 0;
    }
    if (glint__write_all(fd, &h, sizeof h) == 0 && m) {
        size_t t = m->target_count;
        if (glint__write_all(fd, m->cost, cost_count(m) * sizeof *m->cost) == 0 &&
            glint__write_all(fd, m->reference, t * sizeof *m->reference) == 0 &&
            glint__write_all(fd, m->targets, t * sizeof *m->targets) == 0 &&
            glint__write_all(fd, m->wave_size, t * sizeof *m->wave_size) == 0 && h.isa_len)
            glint__write_all(fd, m->isa, (size_t)h.isa_len);
    }
    glint_gpu_report_free(m);
}

void glint_gpu_measure_start(glint_gpu_pending *p, const glint_gpu_request *rq)
{
    memset(p, 0, sizeof *p);
    p->fd = -1;
    if (!rq)
        return;
    p->rq = *rq;
    p->rq.progress = NULL;
    p->rq.progress_ctx = NULL;
    if (rq->targets && rq->target_count <= GLINT_GPU_PENDING_MAX_TARGETS) {
        memcpy(p->targets, rq->targets, rq->target_count * sizeof *p->targets);
        p->rq.targets = p->targets;
    }
    char why[GLINT_ERROR_MESSAGE_SIZE];
    if (!glint_gpu_available(why, sizeof why))
        return; /* nothing to measure: finish says why at once */
    int fds[2];
    if (pipe(fds) != 0)
        return;
    fflush(NULL); /* nothing buffered is written twice */
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        send_answer(fds[1], &p->rq);
        _exit(0);
    }
    close(fds[1]);
    if (pid < 0) {
        close(fds[0]);
        return;
    }
    p->pid = (long)pid;
    p->fd = fds[0];
}

/* Reads the answer whole (to the end of the pipe), or returns NULL. */
static char *read_answer(int fd, size_t *size)
{
    size_t cap = (size_t)1 << 16, len = 0;
    char *buf = malloc(cap);
    while (buf) {
        if (len == cap) {
            char *grown = realloc(buf, cap * 2);
            if (!grown)
                break;
            buf = grown;
            cap *= 2;
        }
        ssize_t k = read(fd, buf + len, cap - len);
        if (k < 0 && errno == EINTR)
            continue;
        if (k < 0)
            break;
        if (k == 0) {
            *size = len;
            return buf;
        }
        len += (size_t)k;
    }
    free(buf);
    return NULL;
}

/* The answer into *out and *result: 1 when it was whole, 0 when not. */
static int take_answer(const char *buf, size_t size, glint_gpu_report **out,
                       glint_result *result, glint_error *err)
{
    answer_head h;
    if (size < sizeof h)
        return 0;
    memcpy(&h, buf, sizeof h);
    if (h.magic != ANSWER_MAGIC)
        return 0;
    const glint_gpu_report *m = &h.report;
    size_t t = m->target_count, need = sizeof h;
    if (h.measured) {
        if (t > GLINT_GPU_PENDING_MAX_TARGETS || m->model_count > ((size_t)1 << 20) ||
            h.isa_len > size)
            return 0;
        need += cost_count(m) * sizeof(glint_gpu_cost) +
                t * (sizeof(glint_gpu_cost) + sizeof(int) + sizeof(unsigned)) +
                (size_t)h.isa_len;
    }
    if (size != need)
        return 0;
    if (h.result != GLINT_OK) {
        h.error.message[sizeof h.error.message - 1] = '\0';
        *result = glint__fail(err, (glint_result)h.result, "%s", h.error.message);
        return 1;
    }
    if (!h.measured)
        return 0;
    glint_gpu_report *r = calloc(1, sizeof *r);
    if (!r)
        return 0;
    *r = h.report;
    r->cost = malloc(cost_count(m) * sizeof *r->cost);
    r->reference = malloc((t + 1) * sizeof *r->reference);
    r->targets = malloc((t + 1) * sizeof *r->targets);
    r->wave_size = malloc((t + 1) * sizeof *r->wave_size);
    r->isa = h.isa_len ? malloc((size_t)h.isa_len + 1) : NULL;
    if (!r->cost || !r->reference || !r->targets || !r->wave_size || (h.isa_len && !r->isa)) {
        glint_gpu_report_free(r);
        return 0;
    }
    const char *at = buf + sizeof h;
    memcpy(r->cost, at, cost_count(m) * sizeof *r->cost);
    at += cost_count(m) * sizeof *r->cost;
    memcpy(r->reference, at, t * sizeof *r->reference);
    at += t * sizeof *r->reference;
    memcpy(r->targets, at, t * sizeof *r->targets);
    at += t * sizeof *r->targets;
    memcpy(r->wave_size, at, t * sizeof *r->wave_size);
    at += t * sizeof *r->wave_size;
    if (h.isa_len) {
        memcpy(r->isa, at, (size_t)h.isa_len);
        r->isa[h.isa_len] = '\0';
    }
    r->driver[sizeof r->driver - 1] = '\0';
    *out = r;
    *result = GLINT_OK;
    return 1;
}

glint_result glint_gpu_measure_finish(glint_gpu_pending *p, glint_gpu_report **out,
                                      glint_error *err)
{
    *out = NULL;
    if (p->pid > 0) {
        size_t size = 0;
        char *buf = read_answer(p->fd, &size);
        close(p->fd);
        int status = 0;
        pid_t got;
        while ((got = waitpid((pid_t)p->pid, &status, 0)) < 0 && errno == EINTR) {
        }
        glint_result result = GLINT_OK;
        int taken = buf && got == (pid_t)p->pid && WIFEXITED(status) &&
                    WEXITSTATUS(status) == 0 && take_answer(buf, size, out, &result, err);
        free(buf);
        p->pid = 0;
        p->fd = -1;
        if (taken)
            return result;
    }
    /* no process, or no whole answer from it: measured here, in turn */
    return glint_gpu_measure(&p->rq, out, err);
}
