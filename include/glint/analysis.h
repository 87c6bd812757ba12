/* glint/analysis.h — how far each lobe is from cos^n: metrics, sweeps over
 * the exponent, and fitting of parameterised families.
 *
 * The metrics (docs/METRICS.md) compare a lobe f(c; n) with the
 * reference R = cos^n over γ in [0, π/2], c = cos γ. They are computed from
 * the f64 forms of the lobe layer to a relative accuracy of 1e-6 or better:
 * each zone is sampled densely, every sampled extremum is refined by golden
 * section search and every root by bisection, and the integrals are
 * adaptive Gauss-Kronrod (7/15 points) split at the zone boundaries.
 *
 *     #include <glint/analysis.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         glint_metrics m;
 *         glint_error err;
 *         const glint_model *mod = glint_model_find("schlick-mod");
 *         if (glint_metrics_compute(mod, 100.0, &m, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);
 *             return 1;
 *         }
 *         printf("epicenter error %.1f %%, visible up to %.1f deg\n",
 *                100.0 * m.epi_max_rel, m.extent_deg);
 *
 *         glint_fit_desc fd = {.model = glint_model_find("schlick-mod-k"), .n = 100.0,
 *                              .metric = GLINT_METRIC_MAX_ABS};  // the paper's k = 0.5, refitted
 *         glint_fit_result fit;
 *         if (glint_fit(&fd, &fit, &err) != GLINT_OK) {
 *             fprintf(stderr, "%s\n", err.message);
 *             return 1;
 *         }
 *         printf("best k %.4f: max_abs %.4f (k = 0.5: %.4f)\n", fit.param[0], fit.value,
 *                fit.published_value);
 *         return 0;
 *     }
 *
 * Nothing here prints or allocates. glint_sweep starts worker threads
 * (POSIX threads) when asked for more than one and joins them before it
 * returns; every other function runs in the caller's thread and is safe to
 * call from several threads at once (the models' forms are).
 */
#ifndef GLINT_ANALYSIS_H
#define GLINT_ANALYSIS_H

#include <stddef.h>

#include "glint/export.h"
#include "glint/fixed.h"
#include "glint/lobe.h"
#include "glint/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The metrics, in the order of docs/METRICS.md (and of `glint error`'s CSV
 * columns). */
#define GLINT_METRICS(X)                                                                    \
    X(EPI_MAX_REL, epi_max_rel, "max |f - R| / R where R >= 0.6 (the epicenter)")          \
    X(ATT_MAX_ABS, att_max_abs, "max |f - R| where 1/255 <= R <= 0.6 (the attenuation zone)") \
    X(TAIL_MAX, tail_max, "max f where R <= 1/255 (light leaked where cos^n is invisible)") \
    X(MAX_ABS, max_abs, "max |f - R| over the whole lobe")                                 \
    X(RMS, rms, "sqrt of the integral of (f - R)^2 sin g dg (solid-angle weighted)")        \
    X(ENERGY_RATIO, energy_ratio, "integral of f sin g dg over that of R (1/(n+1))")        \
    X(HALF_WIDTH_DEG, half_width_deg, "angle in degrees where f = 0.5 (90 if never)")      \
    X(EXTENT_DEG, extent_deg, "angle in degrees where f = 1/255 (90 if never)")

typedef enum glint_metric {
#define GLINT__METRIC_ENUM(ID, name, help) GLINT_METRIC_##ID,
    GLINT_METRICS(GLINT__METRIC_ENUM)
#undef GLINT__METRIC_ENUM
    GLINT_METRIC_COUNT
} glint_metric;

typedef struct glint_metrics {
#define GLINT__METRIC_FIELD(ID, name, help) double name;
    GLINT_METRICS(GLINT__METRIC_FIELD)
#undef GLINT__METRIC_FIELD
} glint_metrics;

GLINT_API const char *glint_metric_name(glint_metric metric); /* "max_abs"; NULL if out of range */
GLINT_API const char *glint_metric_help(glint_metric metric); /* one line */
/* 1 for the relative metric (epi_max_rel), which tables show as a percentage. */
GLINT_API int glint_metric_is_relative(glint_metric metric);
GLINT_API double glint_metrics_value(const glint_metrics *m, glint_metric metric);
/* How far a value of `metric` is from right, reference_value being the
 * reference's own value of it at the same n (cos^n's: 0 for the errors, 1
 * for energy_ratio, its angles for half_width_deg and extent_deg). Both the
 * fit (what it minimises) and the report (which model is better) use it:
 *   - the errors (epi_max_rel, att_max_abs, tail_max, max_abs, rms) are
 *     distances already: the value itself;
 *   - energy_ratio: |ln(value / reference_value)|. The ratio is a factor,
 *     so the distance is symmetric in it: twice the light and half of it
 *     are equally far (ln 2), as a renderer's normalisation by 1 / ratio
 *     corrects either by the same factor. |value - 1| would count twice
 *     the light (1) as far as no light at all, and half of it (0.5) as
 *     nearer than 1.5 times it; |ln| has no such bias. A value <= 0 (a
 *     lobe that reflects nothing, or less) is infinitely far;
 *   - half_width_deg, extent_deg: |value - reference_value| in degrees.
 * NaN for a NaN value. */
GLINT_API double glint_metric_distance(glint_metric metric, double value, double reference_value);
/* By name, with a message that lists the valid names. */
GLINT_API glint_result glint_metric_lookup(const char *name, glint_metric *metric,
                                           glint_error *err);

/* The zone boundaries, in radians, in closed form: cos^n γe = 0.6 and
 * cos^n γz = 1/255, computed as 2 asin(sqrt(-expm1(ln(level) / n) / 2)) so
 * that they stay exact for large n. n must be finite and > 0. */
GLINT_API double glint_zone_epicenter(double n);
GLINT_API double glint_zone_visible(double n);
#define GLINT_EPICENTER_LEVEL 0.6
#define GLINT_VISIBLE_LEVEL (1.0 / 255.0)

/* The exponents the metrics are computed for: below 0.01 the zone
 * boundary's cosine (1/255)^(1/n) underflows; above 1e9 the lobe is so
 * narrow that the cosines of doubles near 0 degrees no longer resolve it to
 * 1e-6. Below n = 1 the zones reach cosines so close to 0 that angles in
 * doubles cannot step through them; there the zones' ends are evaluated at
 * their exact cosines and the inside at the angles doubles hold (the tests
 * check the 1e-6 accuracy from n = 0.5 up). Every function here that takes
 * n refuses others with GLINT_ERR_DOMAIN. */
#define GLINT_ANALYSIS_MIN_EXPONENT 0.01
#define GLINT_ANALYSIS_MAX_EXPONENT 1e9
GLINT_API glint_result glint_analysis_check_exponent(double n, glint_error *err);

/* Any lobe: f(c; n) for c in [0, 1], with the caller's context. It must be
 * the same for the same inputs; the metrics assume it continuous (a jump
 * is measured only as finely as the sampling finds it). */
typedef double (*glint_curve_fn)(double cos, double n, const void *ctx);

/* The metrics of a model from its f64 form. GLINT_ERR_INVALID for a NULL
 * model, GLINT_ERR_DOMAIN for n outside the range above,
 * GLINT_ERR_NOT_FINITE when the lobe gives inf or NaN at a cosine in
 * [0, 1] that the computation looks at (every 1/1024th, the zones' ends,
 * and every point sampled, refined or integrated): the message names the
 * model, n and that cosine. */
GLINT_API glint_result glint_metrics_compute(const glint_model *model, double n,
                                             glint_metrics *out, glint_error *err);
GLINT_API glint_result glint_metrics_compute_curve(glint_curve_fn f, const void *ctx, double n,
                                                   glint_metrics *out, glint_error *err);

/* ---- exponent lists ---- */

/* n = a, a + step, ... up to b (b itself when it is reached to within a
 * millionth of a step). Writes at most cap values and returns how many
 * there are in all (call with cap 0 to size the array); 0 for a bad range
 * (a or b not finite and > 0, a > b, step not finite and > 0). */
GLINT_API size_t glint_n_range_linear(double a, double b, double step, double *out, size_t cap);
/* k values per decade, evenly spaced in log n, from a up to b, both
 * included: a * 10^(i / k). Returns as glint_n_range_linear (0 also for k
 * not a whole number >= 1). */
GLINT_API size_t glint_n_range_log(double a, double b, double per_decade, double *out, size_t cap);

/* ---- sweeps ---- */

typedef struct glint_sweep_desc {
    const glint_model *const *models; /* model_count models */
    size_t model_count;
    const double *n; /* n_count exponents, each finite and > 0 */
    size_t n_count;
    unsigned threads; /* 0: one per online core */
    /* Optional: called now and then, from the calling thread only, with
     * how many (model, n) pairs are done; last with done == total. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_sweep_desc;

/* out[i * n_count + j] = the metrics of models[i] at n[j] (out has
 * model_count * n_count entries). The same numbers for any thread count.
 * Fails as glint_metrics_compute for the first (model, n) in that order
 * that fails. */
GLINT_API glint_result glint_sweep(const glint_sweep_desc *desc, glint_metrics *out,
                                   glint_error *err);

/* The default exponents of `glint error` and of the report's tables:
 * 1 2 5 10 20 50 100 200 500 1000. */
GLINT_API size_t glint_default_exponents(const double **n);

/* ---- the f32 forms against the f64 form ---- */

/* The implementation error of a model's f32 batch form: every float c in
 * [0, 1] (or every stride-th, and 1 itself), for each n, against m's f64 form at the
 * same (float) inputs, in ULP of the f32 result (below FLT_MIN the ulp is
 * 2^-149), the worst input kept. What glint_model.ulp states for the
 * table's rows, measured again. */
typedef struct glint_ulp_desc {
    const glint_model *model;
    const float *n; /* n_count exponents; NULL: 1 2 5 10 50 100 1000 */
    size_t n_count;
    unsigned stride;  /* 0 or 1: every float; K: every K-th, and 1 */
    unsigned threads; /* 0: one per online core */
    /* Optional: called from the calling thread with the work done so far
     * (in chunks of floats), last with done == total. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_ulp_desc;

/* GLINT_ERR_NOT_FINITE (naming c and n) when either form is not finite at
 * some c in [0, 1]; the same result for any thread count. */
GLINT_API glint_result glint_ulp_measure(const glint_ulp_desc *desc, glint_ulp_error *out,
                                         glint_error *err);

/* ---- the integer forms (glint/fixed.h) ---- */

/* How far an integer form is from its f64 formula and from cos^n, over
 * every input: c = 0, 1, ..., 65536 (docs/METRICS.md, "Integer forms").
 *   - The implementation error: |q - 65536 F(c)| in LSB of Q0.16, F the
 *     f64 formula the form implements (glint_q16_lobe_formula), the worst input
 *     kept. 0.5 is the least any rounded form can promise.
 *   - The model error: the metrics of section "Metrics", computed on the
 *     integer function f_i = q_i / 65536 at the inputs c_i = i / 65536
 *     against R_i = c_i^n: the maxima over the inputs in each zone (a zone
 *     holds the inputs whose R_i lies in it); the integrals (rms, energy)
 *     as sums with the trapezoid rule's weights 2^-16 (2^-17 at c = 0 and
 *     1): the integral of the step function that a c rounded to the
 *     nearest input sees; the angles where f first falls to the level,
 *     from c = 1 down, between two inputs by linear interpolation in c. */
typedef struct glint_fixed_error {
    double max_lsb;  /* max |q - 65536 F(c)| */
    int32_t worst_c; /* an input where it occurs (Q0.16) */
    uint32_t got;    /* q there */
    double want;     /* 65536 F(c) there */
    glint_metrics metrics;
} glint_fixed_error;

/* Measures count prepared forms (at their own n each) in one pass over
 * the inputs; out has count entries. GLINT_ERR_INVALID for NULL pointers. */
GLINT_API glint_result glint_fixed_measure(const glint_q16_lobe *lobes, size_t count,
                                           glint_fixed_error *out, glint_error *err);

typedef struct glint_fixed_sweep_desc {
    const glint_fixed_form *forms; /* form_count forms */
    size_t form_count;
    const uint32_t *n; /* n_count whole exponents in [1, 4096] */
    size_t n_count;
    unsigned threads; /* 0: one per online core */
    /* Optional, from the calling thread: exponents done so far, last with
     * done == total. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_fixed_sweep_desc;

/* out[i * n_count + j] = forms[i] at n[j]; the same for any thread count.
 * Fails as glint_q16_lobe_prepare for the first (form, n) that it refuses,
 * before measuring anything. */
GLINT_API glint_result glint_fixed_sweep(const glint_fixed_sweep_desc *desc,
                                         glint_fixed_error *out, glint_error *err);

/* ---- fitting ---- */

/* Fits a model's parameters at one exponent: those named in params (every
 * parameter of the model when none are named), starting from the model's
 * own values at n (its published ones, for the table's families). */
typedef struct glint_fit_desc {
    const glint_model *model;
    double n;
    glint_metric metric;
    const char *const *params; /* param_count names; NULL: every parameter */
    size_t param_count;
} glint_fit_desc;

typedef struct glint_fit_result {
    size_t count;                           /* parameters fitted */
    int index[GLINT_MODEL_MAX_PARAMS];      /* their indices in model->params */
    double param[GLINT_MODEL_MAX_PARAMS];   /* the minimiser */
    double value;                           /* the metric there */
    double published_param[GLINT_MODEL_MAX_PARAMS]; /* where the search started */
    double published_value;                 /* the metric there */
    glint_metrics at_param;                 /* every metric at the minimiser */
    int at_bound; /* 1 if the minimum lies on the edge of a parameter's range */
    /* One parameter: 1 if the metric is flat at the minimiser (its first
     * steps change nothing) and 0 there, the least it can be: param is then
     * one value of many as good. */
    int flat;
} glint_fit_result;

/* The parameters that minimise `metric` at exponent n. The error metrics
 * (epi_max_rel, att_max_abs, tail_max, max_abs, rms) are minimised as they
 * are; the shape metrics are brought to the reference's own value
 * (energy_ratio to 1, half_width_deg and extent_deg to cos^n's): what is
 * minimised is glint_metric_distance, and `value` is the metric itself,
 * not its distance. A parameter stays in
 * its range [lo, hi]; one with log_scale is searched in ln p.
 *
 * One parameter: the bracket is found by walking downhill from the start
 * with a doubling step, then narrowed by golden section search to a
 * relative width of 1e-7. Where the first steps leave the metric as it is
 * (a flat stretch), values further out both ways are tried first: at
 * distances that double, in ln p a quarter decade apart, out to the reach
 * below and the bounds; the walk goes on from the lowest. If none is
 * lower, the start is the answer where its value is 0 (`flat` says so);
 * elsewhere the fit fails (GLINT_ERR_DOMAIN, "it is flat around ..."), as
 * a dip narrower than the points tried may hold a lower value. Several:
 * NLopt's Subplex (a derivative-free simplex method on subspaces, suited
 * to metrics that are maxima, hence not smooth) to a relative step of
 * 1e-8; GLINT_ERR_UNSUPPORTED in a build without NLopt. Either way the
 * answer is never worse than the start: where the search ends no lower,
 * the start's values are returned as they are.
 *
 * A walk that is still falling a million times the parameter's scale from
 * the start (a factor of a million in ln p), or where the parameter leaves
 * the values the model can take (s n overflowing, for an exponent scale),
 * finds no minimum: GLINT_ERR_DOMAIN, "it keeps falling as s grows".
 *
 * GLINT_ERR_INVALID for a bad model, a parameter it lacks or one named
 * twice, or a model without parameters; GLINT_ERR_DOMAIN for a bad n or
 * metric, or when the metric keeps falling without a minimum or is flat
 * with none found; GLINT_ERR_NOT_FINITE when the model is not finite at
 * the start (trial points where it is not finite count as worst). */
GLINT_API glint_result glint_fit(const glint_fit_desc *desc, glint_fit_result *out,
                                 glint_error *err);

/* 1 when this build fits several parameters at once (it has NLopt). */
GLINT_API int glint_fit_has_multi(void);

#ifdef __cplusplus
}
#endif

#endif
