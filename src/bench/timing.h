/* What every benchmark needs: a monotonic clock, and the median of
 * repeated runs. Include after defining _POSIX_C_SOURCE (clock_gettime). */
#ifndef GLINT_BENCH_TIMING_H
#define GLINT_BENCH_TIMING_H

#include <stdlib.h>
#include <time.h>

static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of t[0 .. count - 1] (count >= 1), which it sorts. */
static inline double median(double *t, size_t count)
{
    qsort(t, count, sizeof t[0], cmp);
    return t[count / 2];
}

#endif
