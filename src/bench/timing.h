/* What every benchmark here needs: a monotonic clock and a comparison for
 * qsort, to take medians of repeated runs. Include after defining
 * _POSIX_C_SOURCE (clock_gettime). */
#ifndef GLINT_BENCH_TIMING_H
#define GLINT_BENCH_TIMING_H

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

#endif
