/* The report's section "On a GPU": every model of the report as RADV's
 * compiler builds it for the five default AMD targets (src/gpu), the
 * section's table and figure, and the numbers its sentences quote. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* fork, pipe, waitpid */
#endif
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

/* The measurement of g's models, or why there is none. */
static glint_result measure(glint_report_gpu *g, glint_error *err)
{
    if (!glint_gpu_available(g->missing, sizeof g->missing))
        return GLINT_OK;
    int targets[16];
    size_t count = glint_gpu_default_target_count();
    if (count > sizeof targets / sizeof targets[0])
        count = sizeof targets / sizeof targets[0];
    for (size_t k = 0; k < count; k++)
        targets[k] = (int)k;
    glint_gpu_request rq = {.models = g->models, .model_count = g->model_count,
                            .targets = targets, .target_count = count, .program = 1};
    glint_error e = {0};
    glint_result res = glint_gpu_measure(&rq, &g->measured, &e);
    if (res == GLINT_ERR_UNSUPPORTED || res == GLINT_ERR_IO) {
        snprintf(g->missing, sizeof g->missing, "%s", e.message);
        g->measured = NULL;
        return GLINT_OK;
    }
    if (res != GLINT_OK)
        return glint__fail(err, res, "%s", e.message);
    g->missing[0] = '\0';
    return GLINT_OK;
}

glint_result glint_report_gpu_compute(glint_report_gpu *g, const glint_report *r,
                                      glint_error *err)
{
    memset(g, 0, sizeof *g);
    models_of(g, r);
    errors_of(g, r);
    return measure(g, err);
}

/* ---- the same in a process of its own ---- */

/* What the process sends: its result and message, why nothing was
 * measured, and with a measurement its arrays after it (the same binary
 * reads them: the structures' own bytes). */
typedef struct answer_head {
    uint32_t magic;
    int32_t result;
    glint_error error;
    char missing[GLINT_ERROR_MESSAGE_SIZE];
    int32_t measured;
    glint_gpu_report report; /* its pointers are not read */
    uint64_t isa_len;
} answer_head;
enum { ANSWER_MAGIC = 0x67707521 };

static int write_all(int fd, const void *p, size_t n)
{
    const char *c = p;
    while (n) {
        ssize_t k = write(fd, c, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        c += k;
        n -= (size_t)k;
    }
    return 0;
}

static size_t cost_count(const glint_gpu_report *m)
{
    return m->model_count * m->target_count + 1;
}

static void send_answer(int fd, const glint_report *r)
{
    glint_report_gpu g;
    memset(&g, 0, sizeof g);
    models_of(&g, r);
    answer_head h;
    memset(&h, 0, sizeof h);
    h.magic = ANSWER_MAGIC;
    h.result = (int32_t)measure(&g, &h.error);
    memcpy(h.missing, g.missing, sizeof h.missing);
    const glint_gpu_report *m = g.measured;
    h.measured = m != NULL;
    if (m) {
        h.report = *m;
        h.isa_len = m->isa ? strlen(m->isa) : 0;
    }
    int bad = write_all(fd, &h, sizeof h);
    if (m && !bad)
        bad = write_all(fd, m->cost, cost_count(m) * sizeof *m->cost) ||
              write_all(fd, m->reference, m->target_count * sizeof *m->reference) ||
              write_all(fd, m->targets, m->target_count * sizeof *m->targets) ||
              write_all(fd, m->wave_size, m->target_count * sizeof *m->wave_size) ||
              (h.isa_len && write_all(fd, m->isa, (size_t)h.isa_len));
    (void)bad;
}

void glint_report_gpu_start(glint_report_gpu_pending *p, const glint_report *r)
{
    p->pid = 0;
    p->fd = -1;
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
        send_answer(fds[1], r);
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

/* Reads the answer whole (EOF at its end), or returns NULL. */
static char *read_answer(int fd, size_t *size)
{
    size_t cap = 1 << 16, len = 0;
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

/* The answer into g: 1 when it was whole, 0 when not (g untouched). */
static int take_answer(const char *buf, size_t size, glint_report_gpu *g, glint_result *result,
                       glint_error *err)
{
    answer_head h;
    if (size < sizeof h)
        return 0;
    memcpy(&h, buf, sizeof h);
    if (h.magic != ANSWER_MAGIC)
        return 0;
    const glint_gpu_report *m = &h.report;
    size_t need = sizeof h;
    if (h.measured) {
        if (m->target_count > 64 || m->model_count > 1 + GLINT_REPORT_MAX_MODELS ||
            h.isa_len > size)
            return 0;
        need += cost_count(m) * sizeof(glint_gpu_cost) +
                m->target_count * (sizeof(glint_gpu_cost) + sizeof(int) + sizeof(unsigned)) +
                (size_t)h.isa_len;
    }
    if (size != need)
        return 0;
    if (h.result != GLINT_OK) {
        *result = glint__fail(err, (glint_result)h.result, "%s", h.error.message);
        return 1;
    }
    *result = GLINT_OK;
    memcpy(g->missing, h.missing, sizeof g->missing);
    g->missing[sizeof g->missing - 1] = '\0';
    g->measured = NULL;
    if (!h.measured)
        return 1;
    glint_gpu_report *out = calloc(1, sizeof *out);
    if (!out)
        return 0;
    *out = h.report;
    out->cost = malloc(cost_count(m) * sizeof *out->cost);
    out->reference = malloc(m->target_count * sizeof *out->reference + 1);
    out->targets = malloc(m->target_count * sizeof *out->targets + 1);
    out->wave_size = malloc(m->target_count * sizeof *out->wave_size + 1);
    out->isa = h.isa_len ? malloc((size_t)h.isa_len + 1) : NULL;
    if (!out->cost || !out->reference || !out->targets || !out->wave_size ||
        (h.isa_len && !out->isa)) {
        out->isa = h.isa_len ? out->isa : NULL;
        glint_gpu_report_free(out);
        return 0;
    }
    const char *at = buf + sizeof h;
    memcpy(out->cost, at, cost_count(m) * sizeof *out->cost);
    at += cost_count(m) * sizeof *out->cost;
    memcpy(out->reference, at, m->target_count * sizeof *out->reference);
    at += m->target_count * sizeof *out->reference;
    memcpy(out->targets, at, m->target_count * sizeof *out->targets);
    at += m->target_count * sizeof *out->targets;
    memcpy(out->wave_size, at, m->target_count * sizeof *out->wave_size);
    at += m->target_count * sizeof *out->wave_size;
    if (h.isa_len) {
        memcpy(out->isa, at, (size_t)h.isa_len);
        out->isa[h.isa_len] = '\0';
    }
    out->driver[sizeof out->driver - 1] = '\0';
    g->measured = out;
    return 1;
}

glint_result glint_report_gpu_finish(glint_report_gpu_pending *p, glint_report_gpu *g,
                                     const glint_report *r, glint_error *err)
{
    memset(g, 0, sizeof *g);
    models_of(g, r);
    errors_of(g, r);
    glint_result result = GLINT_OK;
    int taken = 0;
    if (p->pid > 0) {
        size_t size = 0;
        char *buf = read_answer(p->fd, &size);
        close(p->fd);
        int status = 0;
        pid_t got;
        while ((got = waitpid((pid_t)p->pid, &status, 0)) < 0 && errno == EINTR) {
        }
        if (buf && got == (pid_t)p->pid && WIFEXITED(status) && WEXITSTATUS(status) == 0)
            taken = take_answer(buf, size, g, &result, err);
        free(buf);
    }
    p->pid = 0;
    p->fd = -1;
    if (taken)
        return result;
    /* no process, or no whole answer from it: measured here, in turn */
    return measure(g, err);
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
