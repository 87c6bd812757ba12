/* The metrics of docs/METRICS.md: zone maxima by dense sampling and
 * golden section refinement, roots by bisection, integrals by adaptive
 * Gauss-Kronrod. Everything on the stack; nothing printed. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "../common/error.h"
#include "glint/analysis.h"

#define HALF_PI 1.57079632679489661923

/* Samples per zone. Every curve here is smooth on the scale of its zone
 * (the zones are cut where cos^n reaches 0.6 and 1/255, so they follow the
 * lobe's width at every n); a feature must span about two samples to be
 * found, and the refinement then makes the value exact. */
enum { ZONE_SAMPLES = 96, MAX_REFINE = 4, MAX_BREAKS = 40, MAX_INTERVALS = 512 };

/* ---- the metric table ---- */

static const char *const metric_names[GLINT_METRIC_COUNT] = {
#define GLINT__METRIC_NAME(ID, name, help) #name,
    GLINT_METRICS(GLINT__METRIC_NAME)
#undef GLINT__METRIC_NAME
};

static const char *const metric_helps[GLINT_METRIC_COUNT] = {
#define GLINT__METRIC_HELP(ID, name, help) help,
    GLINT_METRICS(GLINT__METRIC_HELP)
#undef GLINT__METRIC_HELP
};

const char *glint_metric_name(glint_metric metric)
{
    return (unsigned)metric < GLINT_METRIC_COUNT ? metric_names[metric] : NULL;
}

const char *glint_metric_help(glint_metric metric)
{
    return (unsigned)metric < GLINT_METRIC_COUNT ? metric_helps[metric] : NULL;
}

int glint_metric_is_relative(glint_metric metric)
{
    return metric == GLINT_METRIC_EPI_MAX_REL;
}

double glint_metrics_value(const glint_metrics *m, glint_metric metric)
{
    switch (metric) {
#define GLINT__METRIC_CASE(ID, name, help)                                                  \
    case GLINT_METRIC_##ID: return m->name;
        GLINT_METRICS(GLINT__METRIC_CASE)
#undef GLINT__METRIC_CASE
    default: return NAN;
    }
}

glint_result glint_metric_lookup(const char *name, glint_metric *metric, glint_error *err)
{
    for (int i = 0; i < GLINT_METRIC_COUNT; i++)
        if (name && strcmp(name, metric_names[i]) == 0) {
            *metric = (glint_metric)i;
            return GLINT_OK;
        }
    char list[256] = "";
    size_t used = 0;
    for (int i = 0; i < GLINT_METRIC_COUNT && used < sizeof list; i++) {
        int w = snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "",
                         metric_names[i]);
        used += w > 0 ? (size_t)w : 0;
    }
    return glint__fail(err, GLINT_ERR_INVALID, "unknown metric '%s' (metrics: %s)",
                       name ? name : "", list);
}

/* ---- zone boundaries ---- */

/* γ where cos^n γ = level: 1 - cos γ = -expm1(ln(level) / n), and
 * γ = 2 asin(sqrt((1 - cos γ) / 2)) keeps full precision when γ is small. */
static double level_angle(double level, double n)
{
    double t = -expm1(log(level) / n);
    double g = 2.0 * asin(sqrt(0.5 * t));
    return g < HALF_PI ? g : HALF_PI;
}

/* The cosine there, exact also where it is tiny (small n) or close to 1
 * (large n). */
static double level_cos(double level, double n)
{
    double e = log(level) / n;
    return e < -0.7 ? exp(e) : 1.0 + expm1(e);
}

double glint_zone_epicenter(double n)
{
    return level_angle(GLINT_EPICENTER_LEVEL, n);
}

double glint_zone_visible(double n)
{
    return level_angle(GLINT_VISIBLE_LEVEL, n);
}

/* ---- the curve under study ---- */

typedef struct lobe_pair {
    glint_curve_fn f;
    const void *ctx;
    double n;
    /* the first cosine where f was not finite, if any */
    int bad;
    double bad_c, bad_f;
} lobe_pair;

/* f at c, watched: a value that is not finite is remembered (the metrics
 * are then refused), and counts as 0 meanwhile so that every search still
 * ends. */
static double lobe_at(lobe_pair *lp, double c)
{
    double f = lp->f(c, lp->n, lp->ctx);
    if (isfinite(f))
        return f;
    if (!lp->bad) {
        lp->bad = 1;
        lp->bad_c = c;
        lp->bad_f = f;
    }
    return 0.0;
}

typedef enum quantity { Q_ABS, Q_REL, Q_F } quantity;

/* cos γ, exact at π/2 (cos of the double nearest π/2 is 6e-17, not 0). */
static double cos_angle(double g)
{
    return g >= HALF_PI ? 0.0 : cos(g);
}

/* q at angle g, its cosine kept within [clo, chi] (the zone's). */
static double quantity_at(lobe_pair *lp, quantity q, double g, double clo, double chi)
{
    double c = cos_angle(g);
    c = c < clo ? clo : c > chi ? chi : c;
    double f = lobe_at(lp, c);
    if (q == Q_F)
        return f;
    double r = glint_phong_f64(c, lp->n);
    double d = fabs(f - r);
    return q == Q_REL ? d / r : d;
}

/* Golden section search for the maximum of q on [a, b], starting from the
 * best sample; returns the largest value seen. */
static double refine_max(lobe_pair *lp, quantity q, double a, double b, double best,
                         double clo, double chi)
{
    const double inv_phi = 0.61803398874989484820;
    double x1 = b - inv_phi * (b - a), x2 = a + inv_phi * (b - a);
    double f1 = quantity_at(lp, q, x1, clo, chi), f2 = quantity_at(lp, q, x2, clo, chi);
    double width0 = b - a;
    while (b - a > 1e-10 * width0 && b - a > 1e-15) {
        if (f1 >= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - inv_phi * (b - a);
            f1 = quantity_at(lp, q, x1, clo, chi);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + inv_phi * (b - a);
            f2 = quantity_at(lp, q, x2, clo, chi);
        }
    }
    /* The bracket's ends are samples, already in best (with their exact
     * cosines, which an angle near 90 degrees may not carry). */
    double m = f1 > f2 ? f1 : f2;
    return m > best ? m : best;
}

typedef struct zone {
    double g[ZONE_SAMPLES + 1];
    double f[ZONE_SAMPLES + 1];
    double r[ZONE_SAMPLES + 1];
    double c_lo, c_hi; /* the zone's cosines */
} zone;

/* Evenly spaced samples, or (geometric) spaced evenly in ln γ: the tail,
 * which starts at the lobe's own width and runs to π/2, is sampled as
 * finely near its start as the zones before it. */
/* c0 and c1 are the cosines of the ends, given exactly: near 90 degrees the
 * angle in a double cannot carry a cosine such as 0.6^(1/n) for small n. */
static void zone_sample(lobe_pair *lp, double g0, double g1, double c0, double c1,
                        int geometric, zone *z)
{
    double ratio = geometric && g0 > 0.0 ? log(g1 / g0) : 0.0;
    z->c_lo = c0 < c1 ? c0 : c1;
    z->c_hi = c0 < c1 ? c1 : c0;
    for (int i = 0; i <= ZONE_SAMPLES; i++) {
        double g = i == ZONE_SAMPLES ? g1
                   : ratio > 0.0     ? g0 * exp(ratio * i / ZONE_SAMPLES)
                                     : g0 + (g1 - g0) * i / ZONE_SAMPLES;
        double c = i == 0 ? c0 : i == ZONE_SAMPLES ? c1 : cos_angle(g);
        /* Kept inside the zone's cosines: where an angle near 90 degrees
         * rounds, its cosine could fall outside (small n). */
        c = c < z->c_lo ? z->c_lo : c > z->c_hi ? z->c_hi : c;
        z->g[i] = g;
        z->f[i] = lobe_at(lp, c);
        z->r[i] = glint_phong_f64(c, lp->n);
    }
}

static double zone_value(const zone *z, quantity q, int i)
{
    if (q == Q_F)
        return z->f[i];
    double d = fabs(z->f[i] - z->r[i]);
    return q == Q_REL ? d / z->r[i] : d;
}

/* The maximum of q over the zone: every sampled local maximum (up to
 * MAX_REFINE of the highest) refined on its neighbouring interval. With
 * skip_first, the zone's first point (γ = 0 for the epicenter's open end)
 * is left out. */
static double zone_max(lobe_pair *lp, const zone *z, quantity q, int skip_first)
{
    double v[ZONE_SAMPLES + 1];
    int lo = skip_first ? 1 : 0;
    for (int i = lo; i <= ZONE_SAMPLES; i++)
        v[i] = zone_value(z, q, i);

    int peaks[MAX_REFINE];
    int npeaks = 0;
    double best = 0.0;
    for (int i = lo; i <= ZONE_SAMPLES; i++) {
        best = v[i] > best ? v[i] : best;
        int left_ok = i == lo || v[i] >= v[i - 1];
        int right_ok = i == ZONE_SAMPLES || v[i] >= v[i + 1];
        if (!(left_ok && right_ok))
            continue;
        if (npeaks < MAX_REFINE) {
            peaks[npeaks++] = i;
            continue;
        }
        int low = 0; /* replace the lowest peak kept so far */
        for (int k = 1; k < MAX_REFINE; k++)
            if (v[peaks[k]] < v[peaks[low]])
                low = k;
        if (v[i] > v[peaks[low]])
            peaks[low] = i;
    }
    for (int k = 0; k < npeaks; k++) {
        int i = peaks[k];
        double a = z->g[i > lo ? i - 1 : i];
        double b = z->g[i < ZONE_SAMPLES ? i + 1 : i];
        if (skip_first && i == lo)
            a = 0.5 * (z->g[0] + z->g[lo]); /* approach the open end, not reach it */
        best = refine_max(lp, q, a, b, best, z->c_lo, z->c_hi);
    }
    return best;
}

/* The first angle where f falls to `level`, scanning the zones' samples in
 * order, then bisection on the interval found; 90 degrees if never. */
static double first_crossing_deg(lobe_pair *lp, const zone *zones, int nzones,
                                 double level)
{
    for (int k = 0; k < nzones; k++) {
        const zone *z = &zones[k];
        for (int i = 0; i <= ZONE_SAMPLES; i++) {
            if (!(z->f[i] <= level))
                continue;
            if (k == 0 && i == 0)
                return 0.0;
            double a = i > 0 ? z->g[i - 1] : zones[k - 1].g[ZONE_SAMPLES - 1];
            double b = z->g[i];
            for (int it = 0; it < 200 && b - a > 1e-16; it++) {
                double m = 0.5 * (a + b);
                if (m <= a || m >= b)
                    break;
                if (lobe_at(lp, cos_angle(m)) <= level)
                    b = m;
                else
                    a = m;
            }
            return 0.5 * (a + b) * (180.0 / 3.14159265358979323846);
        }
    }
    return 90.0;
}

/* ---- integration over c = cos γ in [0, 1] (sin γ dγ = dc) ---- */

typedef enum integrand { I_SQUARED_DIFF, I_F } integrand;

static double integrand_at(lobe_pair *lp, integrand which, double c)
{
    double f = lobe_at(lp, c);
    if (which == I_F)
        return f;
    double d = f - glint_phong_f64(c, lp->n);
    return d * d;
}

/* Gauss-Kronrod 7/15 on [a, b]: the Kronrod estimate and |K15 - G7|. */
static double gk15(lobe_pair *lp, integrand which, double a, double b, double *error)
{
    static const double xk[8] = {
        0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
        0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
    static const double wk[8] = {
        0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
    static const double wg[4] = {
        0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
        0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
    double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double fc = integrand_at(lp, which, mid);
    double k = wk[7] * fc, g = wg[3] * fc;
    for (int j = 0; j < 7; j++) {
        double dx = half * xk[j];
        double s = integrand_at(lp, which, mid - dx) + integrand_at(lp, which, mid + dx);
        k += wk[j] * s;
        if (j % 2 == 1)
            g += wg[j / 2] * s;
    }
    *error = fabs((k - g) * half);
    return k * half;
}

typedef struct interval {
    double a, b, value, error;
} interval;

/* Global adaptive integration: split the interval with the largest error
 * estimate until the total error is below rel_tol of the total (or of
 * abs_floor). The breakpoints start the partition. */
static double integrate(lobe_pair *lp, integrand which, const double *breaks, int nbreaks,
                        double rel_tol, double abs_floor)
{
    interval iv[MAX_INTERVALS];
    int count = 0;
    for (int i = 0; i + 1 < nbreaks; i++) {
        if (!(breaks[i + 1] > breaks[i]))
            continue;
        iv[count].a = breaks[i];
        iv[count].b = breaks[i + 1];
        iv[count].value = gk15(lp, which, iv[count].a, iv[count].b, &iv[count].error);
        count++;
    }
    for (;;) {
        double total = 0.0, total_err = 0.0;
        int worst = 0;
        for (int i = 0; i < count; i++) {
            total += iv[i].value;
            total_err += iv[i].error;
            if (iv[i].error > iv[worst].error)
                worst = i;
        }
        double tol = rel_tol * fabs(total);
        tol = tol > abs_floor ? tol : abs_floor;
        if (count == 0 || total_err <= tol || count + 1 > MAX_INTERVALS)
            return total;
        interval w = iv[worst];
        double m = 0.5 * (w.a + w.b);
        if (!(m > w.a && m < w.b))
            return total; /* cannot split further: as precise as doubles get */
        iv[worst].a = w.a;
        iv[worst].b = m;
        iv[worst].value = gk15(lp, which, w.a, m, &iv[worst].error);
        iv[count].a = m;
        iv[count].b = w.b;
        iv[count].value = gk15(lp, which, m, w.b, &iv[count].error);
        count++;
    }
}

/* ---- all metrics ---- */

/* The cosines every computation looks at first: 1/1024 apart. */
enum { SCAN_STEPS = 1024 };

static glint_result compute(lobe_pair *lp, glint_metrics *out, glint_error *err)
{
    double n = lp->n;
    for (int i = 0; i <= SCAN_STEPS && !lp->bad; i++)
        lobe_at(lp, (double)i / SCAN_STEPS);
    double ge = glint_zone_epicenter(n), gz = glint_zone_visible(n);
    zone zones[3];
    double ce = level_cos(GLINT_EPICENTER_LEVEL, n), cz = level_cos(GLINT_VISIBLE_LEVEL, n);
    zone_sample(lp, 0.0, ge, 1.0, ce, 0, &zones[0]);
    zone_sample(lp, ge, gz, ce, cz, 0, &zones[1]);
    zone_sample(lp, gz, HALF_PI, cz, 0.0, 1, &zones[2]);

    glint_metrics m;
    m.epi_max_rel = zone_max(lp, &zones[0], Q_REL, 1);
    m.att_max_abs = zone_max(lp, &zones[1], Q_ABS, 0);
    m.tail_max = zone_max(lp, &zones[2], Q_F, 0);
    double epi_abs = zone_max(lp, &zones[0], Q_ABS, 0);
    double tail_abs = zone_max(lp, &zones[2], Q_ABS, 0);
    m.max_abs = epi_abs > m.att_max_abs ? epi_abs : m.att_max_abs;
    m.max_abs = tail_abs > m.max_abs ? tail_abs : m.max_abs;

    /* In c the zones are [0, cos γz], [cos γz, cos γe], [cos γe, 1]. The
     * tail is cut where 1 - c grows fourfold, so that no piece is much
     * wider than the lobe near it (a piece whose 15 nodes all miss the
     * lobe would report an error of 0). */
    double breaks[MAX_BREAKS];
    int nb = 0;
    breaks[nb++] = 0.0;
    double tail_t[MAX_BREAKS];
    int nt = 0;
    for (double t = 4.0 * (1.0 - cz); t < 1.0 && nt < MAX_BREAKS - 4; t *= 4.0)
        tail_t[nt++] = t;
    while (nt > 0)
        breaks[nb++] = 1.0 - tail_t[--nt];
    breaks[nb++] = cz;
    breaks[nb++] = ce;
    breaks[nb++] = 1.0;
    double sq = integrate(lp, I_SQUARED_DIFF, breaks, nb, 1e-12, 1e-300);
    m.rms = sqrt(sq);
    m.energy_ratio = (n + 1.0) * integrate(lp, I_F, breaks, nb, 1e-12, 1e-300);

    m.half_width_deg = first_crossing_deg(lp, zones, 3, 0.5);
    m.extent_deg = first_crossing_deg(lp, zones, 3, GLINT_VISIBLE_LEVEL);
    if (lp->bad)
        return glint__fail(err, GLINT_ERR_NOT_FINITE, "n = %.9g gives %s at c = %.17g", n,
                           isnan(lp->bad_f) ? "NaN" : lp->bad_f > 0 ? "inf" : "-inf",
                           lp->bad_c);
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        if (!isfinite(glint_metrics_value(&m, (glint_metric)k)))
            return glint__fail(err, GLINT_ERR_NOT_FINITE,
                               "n = %.9g: %s is not finite (the lobe is too large somewhere)",
                               n, glint_metric_name((glint_metric)k));
    *out = m;
    return GLINT_OK;
}

glint_result glint_analysis_check_exponent(double n, glint_error *err)
{
    glint_result r = glint_lobe_check_exponent(n, err);
    if (r != GLINT_OK)
        return r;
    if (n < GLINT_ANALYSIS_MIN_EXPONENT)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "exponent n = %.9g: below %g, where cos^n reaches 1/255 only at a "
                           "cosine smaller than doubles hold",
                           n, GLINT_ANALYSIS_MIN_EXPONENT);
    if (n > GLINT_ANALYSIS_MAX_EXPONENT)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "exponent n = %.9g: above %g, where the lobe is narrower than the "
                           "cosines of doubles resolve to 1e-6",
                           n, GLINT_ANALYSIS_MAX_EXPONENT);
    return GLINT_OK;
}

glint_result glint_metrics_compute_curve(glint_curve_fn f, const void *ctx, double n,
                                         glint_metrics *out, glint_error *err)
{
    if (!f || !out)
        return glint__fail(err, GLINT_ERR_INVALID, "no curve or no output given");
    glint_result r = glint_analysis_check_exponent(n, err);
    if (r != GLINT_OK)
        return r;
    lobe_pair lp = {f, ctx, n, 0, 0.0, 0.0};
    return compute(&lp, out, err);
}

static double model_curve(double c, double n, const void *ctx)
{
    const glint_model *m = ctx;
    return m->f64(m, c, n);
}

glint_result glint_metrics_compute(const glint_model *model, double n, glint_metrics *out,
                                   glint_error *err)
{
    if (!model || !model->f64)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    glint_error inner;
    glint_result r = glint_metrics_compute_curve(model_curve, model, n, out, &inner);
    if (r == GLINT_ERR_NOT_FINITE)
        return glint__fail(err, r, "%s: %s", model->name, inner.message);
    if (r != GLINT_OK && err)
        *err = inner;
    return r;
}
