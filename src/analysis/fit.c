/* The parameterised families of DESIGN.md section 2 and the fitting of
 * their parameter: a bracket found by walking downhill, then golden section
 * search. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/error.h"
#include "glint/analysis.h"

#define SCALED_PREFIX "scaled:"

glint_result glint_family_parse(const char *name, glint_family *out, glint_error *err)
{
    if (!name)
        name = "";
    glint_family f = {GLINT_FAMILY_SCHLICK_MOD_K, GLINT_MODEL_PHONG};
    if (strcmp(name, "schlick-mod-k") == 0) {
        f.kind = GLINT_FAMILY_SCHLICK_MOD_K;
    } else if (strcmp(name, "sg-a") == 0) {
        f.kind = GLINT_FAMILY_SG_A;
    } else if (strncmp(name, SCALED_PREFIX, strlen(SCALED_PREFIX)) == 0) {
        const glint_model *m = NULL;
        glint_error inner;
        if (glint_model_lookup(name + strlen(SCALED_PREFIX), &m, &inner) != GLINT_OK)
            return glint__fail(err, GLINT_ERR_INVALID, "family '%s': %s", name, inner.message);
        f.kind = GLINT_FAMILY_SCALED;
        f.model = m->id;
    } else {
        return glint__fail(err, GLINT_ERR_INVALID,
                           "unknown family '%s' (families: schlick-mod-k, sg-a, "
                           "scaled:MODEL)",
                           name);
    }
    *out = f;
    return GLINT_OK;
}

static int family_ok(const glint_family *family)
{
    return family && (unsigned)family->kind < GLINT_FAMILY_KIND_COUNT &&
           (family->kind != GLINT_FAMILY_SCALED || glint_model_get(family->model));
}

const char *glint_family_name(const glint_family *family, char *buf, size_t size)
{
    if (!size)
        return buf;
    if (!family_ok(family)) {
        snprintf(buf, size, "?");
        return buf;
    }
    switch (family->kind) {
    case GLINT_FAMILY_SCHLICK_MOD_K: snprintf(buf, size, "schlick-mod-k"); break;
    case GLINT_FAMILY_SG_A: snprintf(buf, size, "sg-a"); break;
    default:
        snprintf(buf, size, SCALED_PREFIX "%s", glint_model_get(family->model)->name);
        break;
    }
    return buf;
}

const char *glint_family_param_name(const glint_family *family)
{
    if (!family_ok(family))
        return "?";
    return family->kind == GLINT_FAMILY_SCHLICK_MOD_K ? "k"
           : family->kind == GLINT_FAMILY_SG_A       ? "a"
                                                      : "s";
}

double glint_family_published(const glint_family *family)
{
    if (!family_ok(family))
        return NAN;
    return family->kind == GLINT_FAMILY_SCHLICK_MOD_K ? 0.5
           : family->kind == GLINT_FAMILY_SG_A       ? 0.775
                                                      : 1.0;
}

int glint_family_param_ok(const glint_family *family, double n, double p)
{
    if (!family_ok(family) || !isfinite(p))
        return 0;
    switch (family->kind) {
    case GLINT_FAMILY_SCHLICK_MOD_K: return p >= 0.0;
    case GLINT_FAMILY_SG_A: return n + p > 0.0;
    default: return p > 0.0 && isfinite(p * n);
    }
}

double glint_family_eval(const glint_family *family, double cos, double n, double p)
{
    if (!family_ok(family))
        return NAN;
    if (family->kind == GLINT_FAMILY_SCALED)
        return glint_model_get(family->model)->f64(cos, p * n);
    if (isnan(cos))
        return cos;
    if (!(cos >= 0.0))
        return 0.0;
    double x = cos < 1.0 ? cos : 1.0, t = 1.0 - x;
    if (family->kind == GLINT_FAMILY_SG_A)
        return exp(-(n + p) * t);
    /* k n (1 - c^2) = k n t (1 + c): a sum of non-negative terms, as in the
     * table's schlick-mod (k = 0.5). */
    return x / (x + n * t * (1.0 + p * (1.0 + x)));
}

/* ---- minimisation ---- */

typedef struct family_at {
    const glint_family *family;
    double p;
} family_at;

static double family_curve(double cos, double n, const void *ctx)
{
    const family_at *fa = ctx;
    return glint_family_eval(fa->family, cos, n, fa->p);
}

typedef struct objective {
    const glint_family *family;
    double n;
    glint_metric metric;
    int log_param; /* the search runs over u = ln p (scaled: s > 0) */
    double target; /* the reference's own value, for the non-error metrics */
} objective;

/* Error metrics are minimised as they are; energy_ratio, half_width_deg and
 * extent_deg describe a shape, so the fit brings them to the reference's
 * value (1 for the energy). */
static int metric_is_error(glint_metric metric)
{
    return metric != GLINT_METRIC_ENERGY_RATIO && metric != GLINT_METRIC_HALF_WIDTH_DEG &&
           metric != GLINT_METRIC_EXTENT_DEG;
}

static double param_of(const objective *o, double u)
{
    return o->log_param ? exp(u) : u;
}

static double evaluate(const objective *o, double u, glint_metrics *all)
{
    family_at fa = {o->family, param_of(o, u)};
    glint_metrics m;
    if (!glint_family_param_ok(o->family, o->n, fa.p) ||
        glint_metrics_compute_curve(family_curve, &fa, o->n, &m, NULL) != GLINT_OK)
        return INFINITY;
    if (all)
        *all = m;
    double v = glint_metrics_value(&m, o->metric);
    if (!metric_is_error(o->metric))
        v = fabs(v - o->target);
    return isnan(v) ? INFINITY : v;
}

/* The search variable's lower bound (there is no upper one). */
static double lower_bound(const objective *o)
{
    switch (o->family->kind) {
    case GLINT_FAMILY_SCHLICK_MOD_K: return 0.0;
    case GLINT_FAMILY_SG_A: return -o->n * (1.0 - 1e-9);
    default: return -INFINITY; /* ln s */
    }
}

glint_result glint_fit(const glint_family *family, double n, glint_metric metric,
                       glint_fit_result *out, glint_error *err)
{
    if (!family_ok(family))
        return glint__fail(err, GLINT_ERR_INVALID, "not a valid family");
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    glint_result r = glint_analysis_check_exponent(n, err);
    if (r != GLINT_OK)
        return r;
    if (!glint_metric_name(metric))
        return glint__fail(err, GLINT_ERR_DOMAIN, "unknown metric id %d", (int)metric);

    objective o = {family, n, metric, family->kind == GLINT_FAMILY_SCALED, 0.0};
    if (!metric_is_error(metric)) {
        glint_metrics ref;
        glint_metrics_compute(GLINT_MODEL_REFERENCE, n, &ref, NULL);
        o.target = glint_metrics_value(&ref, metric);
    }
    double published = glint_family_published(family);
    double lo = lower_bound(&o);
    double u0 = o.log_param ? log(published) : published;
    if (u0 < lo)
        u0 = lo;

    /* Bracket: a < b < c with f(b) <= f(a), f(c); walk downhill from u0
     * with a step that doubles; a bound met on the way closes the bracket. */
    double h = o.log_param ? 0.05 : 0.05 * (fabs(u0) > 1.0 ? fabs(u0) : 1.0);
    double a = u0, fa_ = evaluate(&o, a, NULL);
    double b = u0 + h, fb = evaluate(&o, b, NULL);
    if (fb > fa_) { /* downhill is the other way */
        double t = a;
        a = b;
        b = t;
        t = fa_;
        fa_ = fb;
        fb = t;
        h = -h;
    }
    double c = b + h, fc;
    int at_bound = 0;
    if (c <= lo) {
        c = lo;
        at_bound = 1;
    }
    fc = evaluate(&o, c, NULL);
    /* A walk that goes this far finds no minimum: the metric keeps falling
     * as the parameter grows (or shrinks, for ln s). */
    double reach = 1e6 * (fabs(u0) > 1.0 ? fabs(u0) : 1.0);
    for (int step = 0; fc < fb; step++) {
        if (at_bound)
            break; /* still falling at the bound: the minimum is the bound */
        if (fabs(c - u0) > reach || step > 60)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "no minimum of %s at n = %.9g: it keeps falling as %s %s",
                               glint_metric_name(metric), n, glint_family_param_name(family),
                               h > 0 ? "grows" : "shrinks");
        a = b;
        fa_ = fb;
        b = c;
        fb = fc;
        h *= 2.0;
        c = b + h;
        if (c <= lo) {
            c = lo;
            at_bound = 1;
        }
        fc = evaluate(&o, c, NULL);
    }
    if (!isfinite(fb))
        return glint__fail(err, GLINT_ERR_DOMAIN, "%s cannot be computed near %s = %.9g",
                           glint_metric_name(metric), glint_family_param_name(family),
                           published);
    if (at_bound && fc <= fb) {
        a = b;
        b = c; /* the search below converges onto the bound */
    }
    double left = a < c ? a : c, right = a < c ? c : a;

    /* Golden section on [left, right] to a relative width of 1e-7. */
    const double inv_phi = 0.61803398874989484820;
    double x1 = right - inv_phi * (right - left), x2 = left + inv_phi * (right - left);
    double f1 = evaluate(&o, x1, NULL), f2 = evaluate(&o, x2, NULL);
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
            f1 = evaluate(&o, x1, NULL);
        } else {
            left = x1;
            x1 = x2;
            f1 = f2;
            x2 = left + inv_phi * (right - left);
            f2 = evaluate(&o, x2, NULL);
        }
    }
    /* The best point evaluated, bracket ends included (a minimum on the
     * bound is reached only at the end). */
    double cand[4] = {x1, x2, left, right}, best_u = x1, best = INFINITY;
    for (int i = 0; i < 4; i++) {
        double v = evaluate(&o, cand[i], NULL);
        if (v < best) {
            best = v;
            best_u = cand[i];
        }
    }

    glint_fit_result res;
#define GLINT__NAN_FIELD(ID, name, help) NAN,
    glint_metrics at_published = {GLINT_METRICS(GLINT__NAN_FIELD)};
#undef GLINT__NAN_FIELD
    evaluate(&o, best_u, &res.at_param);
    evaluate(&o, o.log_param ? log(published) : published, &at_published);
    res.param = param_of(&o, best_u);
    res.value = glint_metrics_value(&res.at_param, metric);
    res.published_param = published;
    res.published_value = glint_metrics_value(&at_published, metric);
    res.at_bound = lo > -INFINITY && best_u - lo <= 1e-6 * (fabs(lo) > 1.0 ? fabs(lo) : 1.0);
    *out = res;
    return GLINT_OK;
}
