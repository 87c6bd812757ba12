/* Work shared out over threads: an atomic counter hands out the items. */
#include "parallel.h"

#include <pthread.h>
#include <stdatomic.h>
#include <unistd.h>

unsigned glint__thread_count(unsigned requested, unsigned max)
{
    unsigned threads = requested;
    if (threads == 0) {
        long online = sysconf(_SC_NPROCESSORS_ONLN);
        threads = online > 0 ? (unsigned)online : 1u;
    }
    return threads > max ? max : threads;
}

typedef struct pool {
    size_t total;
    void (*item)(size_t k, void *ctx);
    void *ctx;
    atomic_size_t next, done;
} pool;

/* Takes items until none is left; the calling thread reports progress. */
static void drain(pool *p, void (*progress)(size_t, size_t, void *), void *progress_ctx)
{
    for (;;) {
        size_t k = atomic_fetch_add(&p->next, 1);
        if (k >= p->total)
            return;
        p->item(k, p->ctx);
        size_t done = atomic_fetch_add(&p->done, 1) + 1;
        if (progress)
            progress(done, p->total, progress_ctx);
    }
}

static void *worker(void *arg)
{
    drain(arg, NULL, NULL);
    return NULL;
}

void glint__parallel_for(size_t total, unsigned threads, void (*item)(size_t k, void *ctx),
                         void *ctx, void (*progress)(size_t done, size_t total, void *ctx),
                         void *progress_ctx)
{
    threads = glint__thread_count(threads, GLINT__MAX_THREADS);
    if (threads > total)
        threads = total > 0 ? (unsigned)total : 1u;
    pool p = {.total = total, .item = item, .ctx = ctx};
    atomic_init(&p.next, 0);
    atomic_init(&p.done, 0);
    pthread_t tid[GLINT__MAX_THREADS];
    unsigned started = 0;
    for (unsigned t = 1; t < threads; t++) {
        if (pthread_create(&tid[started], NULL, worker, &p) != 0)
            break; /* fewer workers: the same result, later */
        started++;
    }
    drain(&p, progress, progress_ctx);
    for (unsigned t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
}
