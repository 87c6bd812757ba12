/* The axes' ticks and their labels (ticks.h): nice steps of 1, 2 and 5
 * (and the degrees' 1.5, 3, 4.5, 9), decades on log axes, and labels with
 * the decimals the step needs. */
#include "ticks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Multiples of step in [lo, hi], as i * step (no accumulated error). */
static size_t multiples(double lo, double hi, double step, double *out, size_t cap)
{
    double eps = 1e-9;
    double first = ceil(lo / step - eps), last = floor(hi / step + eps);
    if (!(last >= first))
        return 0;
    size_t count = (size_t)(last - first) + 1;
    for (size_t i = 0; i < count && i < cap; i++) {
        double v = (first + (double)i) * step;
        out[i] = fabs(v) < step * 1e-9 ? 0.0 : v;
    }
    return count;
}

/* Just the ends of the axis: for a range whose nice steps a double cannot
 * hold (its span not finite, or below about 1e-300, or a step too fine
 * for the size of its values to be a whole multiple). */
static size_t end_ticks(double lo, double hi, double *out, size_t cap)
{
    if (cap > 0)
        out[0] = lo;
    if (cap > 1)
        out[1] = hi;
    return 2;
}

static size_t linear_ticks(glint_plot_tick_format format, double lo, double hi, size_t max_ticks,
                           double *out, size_t cap)
{
    double span = hi - lo;
    double unit = span / (double)max_ticks;
    /* the steps tried are 10^p0 (at least unit / 100) to 9 x 10^(p0 + 3);
     * a tick is first..last times one, exact while below 2^53 */
    if (!isfinite(span) || !(unit >= 1e-300 && unit <= 1e300) ||
        fmax(fabs(lo), fabs(hi)) / unit > 1e13)
        return end_ticks(lo, hi, out, cap);
    int p0 = (int)floor(log10(unit)) - 1;
    double steps[4 * 5];
    size_t nsteps = 0;
    for (int p = p0; p < p0 + 4; p++) {
        /* angles of ten degrees and more step by the ones people read:
         * 10, 15, 30, 45, 90 */
        static const double plain[] = {1, 2, 5}, degree[] = {1, 1.5, 3, 4.5, 9};
        int deg = format == GLINT_PLOT_TICKS_DEGREES && p >= 1;
        const double *mantissa = deg ? degree : plain;
        for (size_t i = 0, count = deg ? 5 : 3; i < count; i++)
            steps[nsteps++] = mantissa[i] * pow(10.0, p);
    }
    for (size_t i = 0; i < nsteps; i++)
        if (multiples(lo, hi, steps[i], NULL, 0) <= max_ticks)
            return multiples(lo, hi, steps[i], out, cap);
    return multiples(lo, hi, steps[nsteps - 1], out, cap);
}

/* Values m x 10^k in [lo, hi] for the given mantissas, in order. */
static size_t mantissa_ticks(double lo, double hi, const double *mantissa, size_t nm, double *out,
                             size_t cap)
{
    size_t count = 0;
    int d0 = (int)floor(log10(lo)) - 1, d1 = (int)ceil(log10(hi)) + 1;
    for (int d = d0; d <= d1; d++)
        for (size_t i = 0; i < nm; i++) {
            double v = mantissa[i] * pow(10.0, d);
            if (isfinite(v) && v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) {
                if (count < cap)
                    out[count] = v;
                count++;
            }
        }
    return count;
}

static size_t log_ticks(double lo, double hi, size_t max_ticks, double *out, size_t cap)
{
    static const double one[] = {1}, one_two_five[] = {1, 2, 5};
    double eps = 1e-9;
    int d_lo = (int)ceil(log10(lo) - eps), d_hi = (int)floor(log10(hi) + eps);
    int decades = d_hi - d_lo + 1;
    if (log10(hi / lo) < 2) {
        size_t count = mantissa_ticks(lo, hi, one_two_five, 3, NULL, 0);
        if (count >= 2 && count <= max_ticks)
            return mantissa_ticks(lo, hi, one_two_five, 3, out, cap);
    }
    if (decades >= 2) {
        if ((size_t)decades <= max_ticks)
            return mantissa_ticks(lo, hi, one, 1, out, cap);
        /* every k-th decade, k the smallest that fits */
        for (int k = 2; k <= decades; k++) {
            int first = (int)ceil((double)d_lo / k) * k;
            size_t count = first <= d_hi ? (size_t)((d_hi - first) / k + 1) : 0;
            if (count <= max_ticks && count >= 2) {
                for (size_t i = 0; i < count && i < cap; i++)
                    out[i] = pow(10.0, first + (int)i * k);
                return count;
            }
        }
    }
    return linear_ticks(GLINT_PLOT_TICKS_PLAIN, lo, hi, max_ticks, out, cap);
}

size_t glint_plot_ticks(glint_plot_scale scale, glint_plot_tick_format format, double lo,
                        double hi, size_t max_ticks, double *out, size_t cap)
{
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
        return 0;
    if (max_ticks < 2)
        max_ticks = 2;
    if (scale == GLINT_PLOT_LOG)
        return lo > 0 ? log_ticks(lo, hi, max_ticks, out, cap) : 0;
    return linear_ticks(format, lo, hi, max_ticks, out, cap);
}

double glint_plot_tick_step(glint_plot_scale scale, const double *major, size_t major_count)
{
    return scale == GLINT_PLOT_LINEAR && major_count >= 2 ? major[1] - major[0] : 0;
}

/* 1 if v is 10^k for a whole k. */
static int is_decade(double v)
{
    double d = log10(v);
    return fabs(d - round(d)) < 1e-9;
}

size_t glint_plot_minor_ticks(glint_plot_scale scale, double lo, double hi, const double *major,
                              size_t major_count, double *out, size_t cap)
{
    if (scale != GLINT_PLOT_LOG || !isfinite(lo) || !isfinite(hi) || !(lo > 0 && lo < hi))
        return 0;
    /* minor ticks fill the decades only when every decade is a major tick */
    for (size_t i = 0; i < major_count; i++)
        if (!is_decade(major[i]))
            return 0;
    for (size_t i = 1; i < major_count; i++)
        if (fabs(log10(major[i] / major[i - 1]) - 1) > 1e-9)
            return 0;
    static const double m[] = {2, 3, 4, 5, 6, 7, 8, 9};
    return mantissa_ticks(lo, hi, m, 8, out, cap);
}

static const char *const superscript_digit[10] = {"⁰", "¹", "²", "³", "⁴",
                                                  "⁵", "⁶", "⁷", "⁸", "⁹"};

/* "10⁴", "10⁻³" */
static void power_of_ten(int k, char *buf, size_t size)
{
    char digits[16];
    snprintf(digits, sizeof digits, "%d", k < 0 ? -k : k);
    size_t used = (size_t)snprintf(buf, size, "10%s", k < 0 ? "⁻" : "");
    for (const char *d = digits; *d && used < size; d++)
        used += (size_t)snprintf(buf + used, size - used, "%s", superscript_digit[*d - '0']);
}

const char *glint_plot_tick_label(glint_plot_tick_format format, double value, double step,
                                  char *buf, size_t size)
{
    if (!buf || size == 0)
        return buf;
    double scale = format == GLINT_PLOT_TICKS_PERCENT ? 100.0 : 1.0;
    const char *suffix = format == GLINT_PLOT_TICKS_PERCENT   ? "%"
                         : format == GLINT_PLOT_TICKS_DEGREES ? "°"
                                                              : "";
    double v = value * scale;
    char number[48];
    if (!isfinite(v) && isfinite(value)) {
        /* a percentage beyond a double: the value's digits, its exponent + 2 */
        char digits[48];
        snprintf(digits, sizeof digits, "%.5e", fabs(value));
        char *e = strchr(digits, 'e');
        int exponent = e ? atoi(e + 1) + 2 : 0;
        snprintf(number, sizeof number, "%.*se%+03d", e ? (int)(e - digits) : 0, digits,
                 exponent);
    } else if (!isfinite(v)) {
        snprintf(number, sizeof number, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    } else if (step > 0 && isfinite(step * scale)) {
        double s = step * scale;
        int decimals = (int)ceil(-log10(s) - 1e-9); /* s is finite and > 0: |log10| < 330 */
        /* a step such as 0.25 or 1.5 needs one decimal more than its magnitude */
        if (decimals < 0)
            decimals = 0;
        if (decimals <= 12 &&
            fabs(s * pow(10.0, decimals) - round(s * pow(10.0, decimals))) > 1e-6 * s)
            decimals++;
        if (fabs(v) < s * 1e-6)
            v = 0.0;
        if (decimals <= 12 && fabs(v) < 1e15) {
            snprintf(number, sizeof number, "%.*f", decimals, fabs(v));
        } else {
            /* too fine or too large for fixed decimals: the significant
             * digits that tell the value from its neighbours */
            double digits = v == 0 ? 1 : ceil(log10(fabs(v)) - log10(s)) + 2;
            digits = digits < 1 ? 1 : digits > 17 ? 17 : digits;
            snprintf(number, sizeof number, "%.*g", (int)digits, fabs(v));
        }
    } else if (v != 0 && is_decade(fabs(v)) && (fabs(v) >= 1e4 || fabs(v) < 1e-3)) {
        power_of_ten((int)round(log10(fabs(v))), number, sizeof number);
    } else {
        snprintf(number, sizeof number, "%g", fabs(v));
    }
    /* U+2212, the typographic minus */
    snprintf(buf, size, "%s%s%s", v < 0 ? "−" : "", number, suffix);
    return buf;
}
