/* Private: work shared out over threads. */
#ifndef GLINT_COMMON_PARALLEL_H
#define GLINT_COMMON_PARALLEL_H

#include <stddef.h>

/* `requested` threads, or one per online core when it is 0; at most max. */
unsigned glint__thread_count(unsigned requested, unsigned max);

/* Calls item(k, ctx) once for every k in [0, total), on `threads` threads
 * (0: one per online core; never more than total or GLINT__MAX_THREADS),
 * the calling thread one of them, items handed out in order as threads
 * come free. progress (optional) is called from the calling thread only,
 * after each item it finishes, with how many items are done in all. A
 * thread that cannot be started leaves its share to the others. */
enum { GLINT__MAX_THREADS = 256 };
void glint__parallel_for(size_t total, unsigned threads, void (*item)(size_t k, void *ctx),
                         void *ctx, void (*progress)(size_t done, size_t total, void *ctx),
                         void *progress_ctx);

#endif
