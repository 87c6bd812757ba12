/* ticks.h — the axes' ticks and their labels: which values a linear or log
 * axis marks over a range, and how each is written. Plain arithmetic with
 * no drawing library, so that the plots of glint plot and the report
 * (plot.c, with cairo) and the explorer's page (through the WebAssembly
 * module, src/explore/api.h) choose and label their ticks alike.
 */
#ifndef GLINT_PLOT_TICKS_H
#define GLINT_PLOT_TICKS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum glint_plot_scale { GLINT_PLOT_LINEAR = 0, GLINT_PLOT_LOG } glint_plot_scale;

/* How tick labels are written. */
typedef enum glint_plot_tick_format {
    GLINT_PLOT_TICKS_PLAIN = 0, /* 0.25, 1000 */
    GLINT_PLOT_TICKS_PERCENT,   /* the value times 100: 0.25 is "25%" */
    GLINT_PLOT_TICKS_DEGREES    /* "45°"; steps of 10° and more are 10, 15, 30, 45, 90 */
} glint_plot_tick_format;

/* The major ticks over [lo, hi], at most max_ticks of them (at least 2
 * allowed). Linear: the multiples of the smallest step in 1, 2, 5 x 10^k
 * that gives at most max_ticks (with GLINT_PLOT_TICKS_DEGREES, steps of 10
 * and more are 1, 1.5, 3, 4.5, 9 x 10^k: [0, 90] gets 0, 30, 60, 90 rather
 * than 0, 20, .., 80). Log: the decades, every k-th when there
 * are too many; within less than two decades also 2 and 5 x 10^k; with
 * fewer than two of those, linear ticks. Writes at most cap values in
 * increasing order and returns how many there are. Any finite range gets
 * ticks: one whose nice steps a double cannot hold (a span that is not
 * finite or below about 1e-300, or values more than 1e13 steps from 0)
 * gets its two ends. 0 for a bad range
 * (not finite, lo >= hi, lo <= 0 on a log axis). */
size_t glint_plot_ticks(glint_plot_scale scale, glint_plot_tick_format format, double lo,
                        double hi, size_t max_ticks, double *out, size_t cap);

/* The step that tick labels are written with: on a linear axis the
 * distance between the first two major ticks, on a log axis (or with fewer
 * than two ticks) 0, so that labels are written as %g (1, 2, 5, 10, 10⁴). */
double glint_plot_tick_step(glint_plot_scale scale, const double *major, size_t major_count);

/* Minor ticks of a log axis over [lo, hi]: 2..9 x 10^k that are not major
 * ticks (none when the major ticks skip decades). Linear axes have none.
 * Returns the count as glint_plot_ticks. */
size_t glint_plot_minor_ticks(glint_plot_scale scale, double lo, double hi, const double *major,
                              size_t major_count, double *out, size_t cap);

/* The label of a tick value, with as many decimals as `step` (the distance
 * to the next tick) needs: "0.25", "25%", "45°", "−0.10" (the minus is
 * U+2212); a step too fine for 12 decimals, or a value of 1e15 and more,
 * gets the significant digits that tell it from its neighbours ("%.*g").
 * Step 0 (a log axis) writes %g, and powers of ten outside
 * [0.001, 10000] as "10⁴". Returns buf. */
const char *glint_plot_tick_label(glint_plot_tick_format format, double value, double step,
                                  char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif
