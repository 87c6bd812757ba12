/* Fitting a model's parameters to cos^n under one metric: one parameter by
 * a bracket found walking downhill and golden section search, several by
 * NLopt's Subplex. One code path for every model: the table's families,
 * scaled:MODEL and a user's formulas alike. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#if GLINT_HAVE_NLOPT
#include <nlopt.h>
#endif

#include "../common/error.h"
#include "glint/analysis.h"

int glint_fit_has_multi(void)
{
    return GLINT_HAVE_NLOPT;
}

typedef struct objective {
    const glint_model *model;
    double n;
    glint_metric metric;
    double target; /* the reference's own value, for the shape metrics */
    size_t count;
    const int *index;
    const int *log_scale;
} objective;

/* Error metrics are minimised as they are; energy_ratio, half_width_deg and
 * extent_deg describe a shape, so the fit brings them to the reference's
 * value (1 for the energy). */
static int metric_is_error(glint_metric metric)
{
    return metric != GLINT_METRIC_ENERGY_RATIO && metric != GLINT_METRIC_HALF_WIDTH_DEG &&
           metric != GLINT_METRIC_EXTENT_DEG;
}

/* The definitions and why: include/glint/analysis.h. */
double glint_metric_distance(glint_metric metric, double value, double reference_value)
{
    if (metric_is_error(metric) || isnan(value))
        return value;
    if (metric == GLINT_METRIC_ENERGY_RATIO) {
        if (!(value > 0.0) || !(reference_value > 0.0))
            return value == reference_value ? 0.0 : INFINITY;
        /* the difference of the logarithms: no overflow of the quotient */
        return fabs(log(value) - log(reference_value));
    }
    return fabs(value - reference_value);
}

static double param_of(const objective *o, size_t k, double u)
{
    return o->log_scale[k] ? exp(u) : u;
}

/* 1 if fitted parameter k may take value v: finite, in [lo, hi], and for
 * an exponent scale positive with s n finite (an s whose exponent
 * overflows has left the range). */
static int value_in_range(const objective *o, size_t k, double v)
{
    const glint_model_param *p = &o->model->params[o->index[k]];
    return isfinite(v) && v >= p->lo && v <= p->hi &&
           (!p->log_scale || (v > 0.0 && isfinite(v * o->n)));
}

static int in_range(const objective *o, size_t k, double u)
{
    return value_in_range(o, k, param_of(o, k, u));
}

/* The objective at search point u (one coordinate a fitted parameter):
 * the model copied by value with those values (the copy shares the
 * original's compiled form), its metrics. INFINITY where a parameter
 * leaves its range or the metrics cannot be computed. */
static double evaluate(objective *o, const double *u, glint_metrics *all)
{
    glint_model trial = *o->model;
    for (size_t k = 0; k < o->count; k++) {
        if (!in_range(o, k, u[k]))
            return INFINITY;
        glint_model_param *p = &trial.params[o->index[k]];
        p->value = param_of(o, k, u[k]);
        p->expr = NULL;
    }
    glint_metrics m;
    if (glint_metrics_compute(&trial, o->n, &m, NULL) != GLINT_OK)
        return INFINITY;
    if (all)
        *all = m;
    double v = glint_metric_distance(o->metric, glint_metrics_value(&m, o->metric), o->target);
    return isnan(v) ? INFINITY : v;
}

static double evaluate1(objective *o, double u)
{
    return evaluate(o, &u, NULL);
}

/* The first step from search point u of fitted parameter k: 5 % of the
 * parameter (a 5 % change of it, in ln p). */
static double initial_step(const objective *o, size_t k, double u)
{
    return o->log_scale[k] ? 0.05 : 0.05 * (fabs(u) > 1.0 ? fabs(u) : 1.0);
}

/* How far from its start u0 a search goes before it concludes that the
 * metric falls without end: a million times the parameter's scale, or in
 * ln p a factor of a million (ln 1 = 0 would leave no scale to be relative
 * to, and the exponent would overflow long before 1e6 in ln s). */
static double reach_of(const objective *o, size_t k, double u0)
{
    return o->log_scale[k] ? log(1e6) : 1e6 * (fabs(u0) > 1.0 ? fabs(u0) : 1.0);
}

/* 1 if u lies on (within a relative 1e-6 of) a finite end of [lo, hi]. */
static int near_bound(double u, double lo, double hi)
{
    return (lo > -INFINITY && u - lo <= 1e-6 * (fabs(lo) > 1.0 ? fabs(lo) : 1.0)) ||
           (hi < INFINITY && hi - u <= 1e-6 * (fabs(hi) > 1.0 ? fabs(hi) : 1.0));
}

/* The search variable's range for fitted parameter k. */
static void bounds_of(const objective *o, size_t k, double *lo, double *hi)
{
    const glint_model_param *p = &o->model->params[o->index[k]];
    if (o->log_scale[k]) {
        *lo = p->lo > 0.0 ? log(p->lo) : -INFINITY;
        *hi = p->hi < INFINITY ? log(p->hi) : INFINITY;
    } else {
        *lo = p->lo;
        *hi = p->hi;
    }
}

/* The start u0 lies on a flat stretch (its first steps change nothing),
 * where walking downhill goes nowhere: look further out both ways for a
 * lower value than f0, at distances that double from step h (in ln p a
 * quarter of a decade apart), out to the reach and the bounds; where the
 * stretch ends in a rise, its edge is found by bisection and looked past
 * (a dip there is narrower than the steps). 1 with the lowest point found
 * in *u1, *f1; 0 if none is lower, with the ends looked at in *from, *to. */
static int scan_flat(objective *o, double u0, double f0, double h, double reach, double *u1,
                     double *f1, double *step1, double *from, double *to)
{
    *step1 = 0.0;
    double lo, hi;
    bounds_of(o, 0, &lo, &hi);
    *u1 = u0;
    *f1 = f0;
    *from = *to = u0;
    for (int side = -1; side <= 1; side += 2) {
        double flat_end = u0; /* the last point of the start's value on this side */
        int edge_seen = 0;
        for (int j = 1;; j++) {
            double d = o->log_scale[0] ? j * log(10.0) / 4.0 : fabs(h) * ldexp(1.0, j);
            if (d > reach)
                break;
            double u = u0 + side * d;
            int last = u <= lo || u >= hi;
            u = u < lo ? lo : u > hi ? hi : u;
            if (!in_range(o, 0, u))
                break;
            double f = evaluate1(o, u);
            if (f == f0)
                flat_end = u;
            else if (f > f0 && !edge_seen) {
                /* The stretch ends between flat_end and u, rising at u:
                 * just past its edge the metric may dip below f0 first (a
                 * lobe that starts to narrow). Bisect to the edge. */
                edge_seen = 1;
                double p = flat_end, q = u;
                for (int it = 0; it < 80 && fabs(q - p) > 1e-13 * (fabs(p) > 1.0 ? fabs(p) : 1.0);
                     it++) {
                    double mid = 0.5 * (p + q), fmid = evaluate1(o, mid);
                    if (fmid == f0)
                        p = mid;
                    else if (fmid < f0) {
                        /* lower: the walk goes on from here, in steps as
                         * fine as the edge (a larger one jumps the dip) */
                        u = mid;
                        f = fmid;
                        if (f < *f1)
                            *step1 = 1e-6 * (fabs(mid) > 1.0 ? fabs(mid) : 1.0);
                        break;
                    } else
                        q = mid;
                }
            }
            if (f < *f1) {
                *u1 = u;
                *f1 = f;
            }
            if (u < *from)
                *from = u;
            if (u > *to)
                *to = u;
            if (last)
                break;
        }
    }
    return *f1 < f0;
}

/* One parameter. Bracket: a < b < c with f(b) <= f(a), f(c); walk downhill
 * from u0 with a step that doubles; a bound met on the way closes the
 * bracket. A start on a flat stretch first looks further out for lower
 * values (scan_flat); if there are none, the start is the answer when its
 * value is 0 (res->flat says so) and there is none otherwise. Then golden
 * section to a relative width of 1e-7. */
static glint_result fit_one(objective *o, double u0, double *best_u, glint_fit_result *res,
                            glint_error *err)
{
    const char *pname = o->model->params[o->index[0]].name;
    double lo, hi;
    bounds_of(o, 0, &lo, &hi);
    u0 = u0 < lo ? lo : u0 > hi ? hi : u0;
    double reach = reach_of(o, 0, u0), origin = u0;
    double h, a, fa, b, fb;
    /* Each scan that finds a lower point starts again from there; the
     * value falls each time, and a few rounds are plenty. */
    double step1 = 0.0; /* a finer first step, from the edge of a flat stretch */
    for (int round = 0;; round++) {
        h = step1 > 0.0 ? step1 : initial_step(o, 0, u0);
        if (u0 + h > hi)
            h = -h;
        a = u0;
        fa = evaluate1(o, a);
        b = u0 + h;
        fb = evaluate1(o, b);
        if (!(isfinite(fa) && fb == fa))
            break;
        double m = u0 - h, fm = m >= lo && m <= hi ? evaluate1(o, m) : INFINITY;
        if (fm < fa) { /* flat one way only: the other is downhill */
            b = m;
            fb = fm;
            h = -h;
            break;
        }
        double u1, f1, from, to;
        int lower = scan_flat(o, u0, fa, h, reach, &u1, &f1, &step1, &from, &to);
        if (lower && round < 8) {
            u0 = u1;
            continue;
        }
        if (lower)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "no minimum of %s found at n = %.9g: flat stretches one below "
                               "the other down to %s = %.9g",
                               glint_metric_name(o->metric), o->n, pname, param_of(o, 0, u1));
        /* Nothing lower where it was looked for: an answer only if it is
         * exact (nothing is below 0); a narrow dip between the points
         * tried may hold a lower value. */
        if (f1 > 0.0)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "no minimum of %s found at n = %.9g: it is flat around %s = "
                               "%.9g, and no lower value was found from %s = %.9g to %.9g",
                               glint_metric_name(o->metric), o->n, pname,
                               param_of(o, 0, u1), pname, param_of(o, 0, from),
                               param_of(o, 0, to));
        *best_u = u1;
        res->at_bound = near_bound(u1, lo, hi);
        res->flat = 1;
        return GLINT_OK;
    }
    if (fb > fa) { /* downhill is the other way */
        double t = a;
        a = b;
        b = t;
        t = fa;
        fa = fb;
        fb = t;
        h = -h;
    }
    double c = b + h, fc;
    int bound = 0;
    if (c <= lo || c >= hi) {
        c = c <= lo ? lo : hi;
        bound = 1;
    }
    /* A walk that goes this far, or to where the parameter leaves the
     * values the model can take, finds no minimum: the metric keeps
     * falling as the parameter grows (or shrinks). */
    for (int step = 0;; step++) {
        int outside = !in_range(o, 0, c);
        fc = outside ? INFINITY : evaluate1(o, c);
        if (!(fc < fb) && !(outside && fb < fa))
            break; /* risen: the bracket */
        if (bound && !outside)
            break; /* still falling at the bound: the minimum is the bound */
        if (outside || fabs(c - origin) > reach || step > 60)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "no minimum of %s at n = %.9g: it keeps falling as %s %s",
                               glint_metric_name(o->metric), o->n, pname,
                               h > 0 ? "grows" : "shrinks");
        a = b;
        fa = fb;
        b = c;
        fb = fc;
        h *= 2.0;
        c = b + h;
        if (c <= lo || c >= hi) {
            c = c <= lo ? lo : hi;
            bound = 1;
        }
    }
    if (!isfinite(fb))
        return glint__fail(err, GLINT_ERR_DOMAIN, "%s cannot be computed near %s = %.9g",
                           glint_metric_name(o->metric), pname, param_of(o, 0, u0));
    if (bound && fc <= fb) {
        a = b;
        b = c; /* the search below converges onto the bound */
    }
    double left = a < c ? a : c, right = a < c ? c : a;

    const double inv_phi = 0.61803398874989484820;
    double x1 = right - inv_phi * (right - left), x2 = left + inv_phi * (right - left);
    double f1 = evaluate1(o, x1), f2 = evaluate1(o, x2);
    for (int it = 0; it < 200; it++) {
        double scale = fabs(0.5 * (left + right));
        double tol = 1e-7 * (scale > 1e-3 ? scale : 1e-3);
        if (right - left <= tol)
            break;
        if (f1 <= f2) {
            right = x2;
            x2 = x1;
            f2 = f1;
            x1 = right - inv_phi * (right - left);
            f1 = evaluate1(o, x1);
        } else {
            left = x1;
            x1 = x2;
            f1 = f2;
            x2 = left + inv_phi * (right - left);
            f2 = evaluate1(o, x2);
        }
    }
    /* The best point evaluated, bracket ends included (a minimum on the
     * bound is reached only at the end). */
    double cand[4] = {x1, x2, left, right};
    double value[4] = {f1, f2, evaluate1(o, left), evaluate1(o, right)}, best = INFINITY;
    *best_u = x1;
    for (int i = 0; i < 4; i++)
        if (value[i] < best) {
            best = value[i];
            *best_u = cand[i];
        }
    res->at_bound = near_bound(*best_u, lo, hi);
    return GLINT_OK;
}

#if GLINT_HAVE_NLOPT
static double nlopt_objective(unsigned dim, const double *u, double *grad, void *ctx)
{
    (void)dim;
    (void)grad; /* derivative-free */
    double v = evaluate(ctx, u, NULL);
    return isfinite(v) ? v : HUGE_VAL;
}
#endif

/* Several parameters at once. */
static glint_result fit_many(objective *o, const double *u0, double *best_u, int *at_bound,
                             glint_error *err)
{
#if GLINT_HAVE_NLOPT
    unsigned dim = (unsigned)o->count;
    nlopt_opt opt = nlopt_create(NLOPT_LN_SBPLX, dim);
    if (!opt)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for the minimiser");
    double lo[GLINT_MODEL_MAX_PARAMS], hi[GLINT_MODEL_MAX_PARAMS], step[GLINT_MODEL_MAX_PARAMS];
    for (size_t k = 0; k < o->count; k++) {
        bounds_of(o, k, &lo[k], &hi[k]);
        best_u[k] = u0[k] < lo[k] ? lo[k] : u0[k] > hi[k] ? hi[k] : u0[k];
        step[k] = initial_step(o, k, best_u[k]);
    }
    nlopt_set_lower_bounds(opt, lo);
    nlopt_set_upper_bounds(opt, hi);
    nlopt_set_initial_step(opt, step);
    nlopt_set_min_objective(opt, nlopt_objective, o);
    nlopt_set_xtol_rel(opt, 1e-8);
    nlopt_set_ftol_rel(opt, 1e-12);
    nlopt_set_maxeval(opt, 400 * (int)dim);
    double value = HUGE_VAL;
    nlopt_result r = nlopt_optimize(opt, best_u, &value);
    nlopt_destroy(opt);
    if (r < 0 || !(value < HUGE_VAL))
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "%s at n = %.9g: the minimiser found no finite value (NLopt %d)",
                           glint_metric_name(o->metric), o->n, (int)r);
    *at_bound = 0;
    for (size_t k = 0; k < o->count; k++)
        *at_bound |= near_bound(best_u[k], lo[k], hi[k]);
    return GLINT_OK;
#else
    (void)o, (void)u0, (void)best_u, (void)at_bound;
    return glint__fail(err, GLINT_ERR_UNSUPPORTED,
                       "fitting %zu parameters at once needs NLopt, which this build lacks "
                       "(Debian libnlopt-dev)",
                       o->count);
#endif
}

glint_result glint_fit(const glint_fit_desc *desc, glint_fit_result *out, glint_error *err)
{
    if (!desc || !out)
        return glint__fail(err, GLINT_ERR_INVALID, "no fit or no output given");
    const glint_model *m = desc->model;
    if (!m || !m->f64)
        return glint__fail(err, GLINT_ERR_INVALID, "no model given");
    glint_result r = glint_analysis_check_exponent(desc->n, err);
    if (r != GLINT_OK)
        return r;
    if (!glint_metric_name(desc->metric))
        return glint__fail(err, GLINT_ERR_DOMAIN, "unknown metric id %d", (int)desc->metric);
    if (m->param_count == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "%s has no parameters to fit", m->name);

    glint_fit_result res;
    memset(&res, 0, sizeof res);
    int log_scale[GLINT_MODEL_MAX_PARAMS];
    if (desc->param_count == 0) {
        res.count = m->param_count;
        for (size_t k = 0; k < m->param_count; k++)
            res.index[k] = (int)k;
    } else {
        /* Names checked one by one: a name twice is named as such, and
         * distinct known names are never more than the model's. */
        if (!desc->params)
            return glint__fail(err, GLINT_ERR_INVALID, "%zu parameters to fit and no names",
                               desc->param_count);
        for (size_t k = 0; k < desc->param_count; k++) {
            int i = glint_model_param_index(m, desc->params[k]);
            if (i < 0)
                return glint__fail(err, GLINT_ERR_INVALID, "%s has no parameter '%s'",
                                   m->name, desc->params[k] ? desc->params[k] : "(null)");
            for (size_t j = 0; j < k; j++)
                if (res.index[j] == i)
                    return glint__fail(err, GLINT_ERR_INVALID, "'%s' is named twice",
                                       desc->params[k]);
            res.index[res.count++] = i;
        }
    }
    for (size_t k = 0; k < res.count; k++)
        log_scale[k] = m->params[res.index[k]].log_scale;

    objective o = {m, desc->n, desc->metric, 0.0, res.count, res.index, log_scale};
    if (!metric_is_error(desc->metric)) {
        glint_metrics ref;
        glint_metrics_compute(glint_model_reference(), desc->n, &ref, NULL);
        o.target = glint_metrics_value(&ref, desc->metric);
    }
    /* the start: the model's own values at n */
    double values[GLINT_MODEL_MAX_PARAMS], u0[GLINT_MODEL_MAX_PARAMS];
    glint_model_param_values(m, desc->n, values);
    for (size_t k = 0; k < res.count; k++) {
        res.published_param[k] = values[res.index[k]];
        u0[k] = log_scale[k] ? log(res.published_param[k]) : res.published_param[k];
    }
    glint_metrics start;
    if ((r = glint_metrics_compute(m, desc->n, &start, err)) != GLINT_OK)
        return r;

    double best_u[GLINT_MODEL_MAX_PARAMS] = {0}; /* without NLopt, fit_many fails and sets none */
    r = res.count == 1 ? fit_one(&o, u0[0], &best_u[0], &res, err)
                       : fit_many(&o, u0, best_u, &res.at_bound, err);
    if (r != GLINT_OK)
        return r;
    /* Never worse than the start: where the search ends no lower than the
     * model's own values (a last step that strays by a rounding from an
     * exact start, a simplex that does not return to it), they are the
     * answer, as they are. */
    int start_ok = 1;
    for (size_t k = 0; k < res.count; k++)
        start_ok &= value_in_range(&o, k, res.published_param[k]);
    double start_d =
        glint_metric_distance(desc->metric, glint_metrics_value(&start, desc->metric), o.target);
    double best_d = evaluate(&o, best_u, &res.at_param);
    if (start_ok && isfinite(start_d) && !(best_d < start_d)) {
        res.at_bound = 0;
        for (size_t k = 0; k < res.count; k++) {
            double lo, hi;
            bounds_of(&o, k, &lo, &hi);
            res.param[k] = res.published_param[k];
            res.at_bound |= near_bound(u0[k], lo, hi);
        }
        res.at_param = start;
    } else if (!isfinite(best_d)) {
        return glint__fail(err, GLINT_ERR_DOMAIN, "%s at n = %.9g: no finite minimum found",
                           glint_metric_name(desc->metric), desc->n);
    } else {
        for (size_t k = 0; k < res.count; k++)
            res.param[k] = param_of(&o, k, best_u[k]);
    }
    res.value = glint_metrics_value(&res.at_param, desc->metric);
    res.published_value = glint_metrics_value(&start, desc->metric);
    *out = res;
    return GLINT_OK;
}
