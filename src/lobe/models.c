/* The model table (generated from builtins.h), the f64 reference functions
 * of the kernel rows, lookup, and the checked and per-level entry points. */
#include <float.h>
#include <math.h>
#include <stdatomic.h>
#include <string.h>

#include "../common/error.h"
#include "lobe_internal.h"

/* Every kernel row has an id, in glint_model_id order: a row out of place
 * or an id without a row is a compile error. */
#define GLINT__COUNT_ROW(...) +1
enum { GLINT__KERNEL_ROWS = 0 GLINT__MODELS(GLINT__COUNT_ROW) };
_Static_assert((int)GLINT__KERNEL_ROWS == (int)GLINT_MODEL_COUNT,
               "builtins.h and glint_model_id list different kernel rows");
#define GLINT__POSITION(ID, fname, ...) GLINT__POSITION_##fname,
enum { GLINT__MODELS(GLINT__POSITION) };
#define GLINT__CHECK_ORDER(ID, fname, ...)                                     \
    _Static_assert((int)ID == (int)GLINT__POSITION_##fname, #fname ": row out of glint_model_id order");
GLINT__MODELS(GLINT__CHECK_ORDER)

/* Domain rules in f64, the same as the kernels': clamp into [0, 1] (NaN and
 * -0 become +0), evaluate, then c < 0 gives 0 and NaN gives NaN. */
static inline double clamp01(double c)
{
    double x = c > 0.0 ? c : 0.0;
    return x < 1.0 ? x : 1.0;
}

static inline double finish(double c, double r)
{
    if (isnan(c))
        return c;
    return c >= 0.0 ? r : 0.0;
}

/* The f64 forms compute the rows' stable formulas (t = 1 - c; every
 * denominator a sum of non-negative terms); they are the references the
 * f32 forms and all metrics are measured against. */

double glint_phong_f64(double cos, double n)
{
    double x = clamp01(cos);
    return finish(cos, pow(x, n));
}

double glint_schlick_f64(double cos, double n)
{
    double x = clamp01(cos), t = 1.0 - x;
    return finish(cos, x / (x + n * t));
}

double glint_schlick_mod_f64(double cos, double n)
{
    double x = clamp01(cos), t = 1.0 - x;
    return finish(cos, x / (x + n * t * (1.5 + 0.5 * x)));
}

double glint_sg_f64(double cos, double n)
{
    double x = clamp01(cos), t = 1.0 - x;
    return finish(cos, exp(-n * t));
}

double glint_schlick2_f64(double cos, double n)
{
    double x = clamp01(cos), t = 1.0 - x;
    return finish(cos, x / (x + n * t * (1.0 + 0.5 * (n - 1.0) * t)));
}

/* ---- the measured errors, by name ---- */

typedef struct named_ulp {
    const char *name;
    glint_ulp_error e;
} named_ulp;

static const named_ulp ulp_rows[] = {
#define GLINT__ULP_ROW(name, max, wc, wn, got, want, bound) {name, {max, wc, wn, got, want, bound}},
    GLINT_LOBE_ULP_TABLE(GLINT__ULP_ROW)
#undef GLINT__ULP_ROW
};

typedef struct named_fast {
    const char *name;
    glint_fast_error e;
} named_fast;

static const named_fast fast_rows[] = {
#define GLINT__FAST_ROW(name, bound, measured, wc, wn) {name, {bound, measured, wc, wn}},
    GLINT_LOBE_FAST_ULP_TABLE(GLINT__FAST_ROW)
#undef GLINT__FAST_ROW
};

static const glint_ulp_error *ulp_of(const char *name)
{
    for (size_t i = 0; i < sizeof ulp_rows / sizeof ulp_rows[0]; i++)
        if (strcmp(ulp_rows[i].name, name) == 0)
            return &ulp_rows[i].e;
    return NULL;
}

static const glint_fast_error *fast_of(const char *name)
{
    for (size_t i = 0; i < sizeof fast_rows / sizeof fast_rows[0]; i++)
        if (strcmp(fast_rows[i].name, name) == 0)
            return &fast_rows[i].e;
    return NULL;
}

/* ---- the kernel rows' forms ---- */

/* Batch entry points: the best level's function, resolved once per model
 * and kept here, so that a call costs one indirect jump rather than the walk
 * through dispatch.c (several calls: a few percent of a 4096-float batch).
 * Two threads resolving at once store the same pointer; it points to code,
 * so relaxed order is enough. */
static _Atomic(glint_lobe_batch_fn) exact_fn[GLINT_MODEL_COUNT], fast_fn[GLINT_MODEL_COUNT];

/* The function of row id in cache, taken from the table best() gives the
 * first time. */
static glint_lobe_batch_fn cached_batch_fn(_Atomic(glint_lobe_batch_fn) *cache,
                                           const glint__batch_table *(*best)(void), int id)
{
    glint_lobe_batch_fn f = atomic_load_explicit(&cache[id], memory_order_relaxed);
    if (!f) {
        f = (*best())[id];
        atomic_store_explicit(&cache[id], f, memory_order_relaxed);
    }
    return f;
}

static glint_lobe_batch_fn exact_batch_fn(int id)
{
    return cached_batch_fn(exact_fn, glint__batch_best, id);
}

static glint_lobe_batch_fn fast_batch_fn(int id)
{
    return cached_batch_fn(fast_fn, glint__batch_fast_best, id);
}

#define GLINT__DEFINE_BATCH(ID, fname, ...)                                     \
    void glint_##fname##_batch(const float *cos, float n, float *out, size_t count) \
    {                                                                           \
        exact_batch_fn(ID)(cos, n, out, count);                                 \
    }                                                                           \
    static double row_f64_##fname(const glint_model *m, double cos, double n)  \
    {                                                                           \
        (void)m;                                                                \
        return glint_##fname##_f64(cos, n);                                     \
    }                                                                           \
    static float row_f32_##fname(const glint_model *m, float cos, float n)     \
    {                                                                           \
        (void)m;                                                                \
        return glint_##fname##_f32(cos, n);                                     \
    }                                                                           \
    static void row_batch_##fname(const glint_model *m, const float *cos, float n, float *out, \
                                  size_t count)                                 \
    {                                                                           \
        (void)m;                                                                \
        exact_batch_fn(ID)(cos, n, out, count);                                 \
    }                                                                           \
    static void row_fast_##fname(const glint_model *m, const float *cos, float n, float *out, \
                                 size_t count)                                  \
    {                                                                           \
        (void)m;                                                                \
        fast_batch_fn(ID)(cos, n, out, count);                                  \
    }
GLINT__MODELS(GLINT__DEFINE_BATCH)
#undef GLINT__DEFINE_BATCH

/* ---- the table ---- */

/* The formula rows get their forms when the table is built (every
 * accessor builds it first). */
static glint_model rows[] = {
#define GLINT__K_ROW(ID, fname, name_, printed, stable_, mul, add, div, tr, color_, origin_) \
    {.id = ID, .name = name_, .formula = printed, .stable = stable_, .origin = origin_,     \
     .ops = {mul, add, div, tr}, .color = color_, .flags = GLINT_MODEL_TABLE,                \
     .f64 = row_f64_##fname, .f32 = row_f32_##fname, .batch = row_batch_##fname,             \
     .batch_fast = row_fast_##fname},
#define GLINT__F_ROW(name_, printed, stable_, params_, bounds_, flags_, color_, origin_)     \
    {.id = GLINT_MODEL_NONE, .name = name_, .formula = printed, .stable = stable_,          \
     .origin = origin_, .color = color_, .flags = GLINT_MODEL_TABLE | (flags_)},
    GLINT__BUILTINS(GLINT__K_ROW, GLINT__F_ROW)
#undef GLINT__K_ROW
#undef GLINT__F_ROW
};
#define ROW_COUNT (sizeof rows / sizeof rows[0])

static const struct {
    const char *params, *bounds;
} row_formula_parts[ROW_COUNT] = {
#define GLINT__K_PARTS(...) {NULL, NULL},
#define GLINT__F_PARTS(name_, printed, stable_, params_, bounds_, ...) {params_, bounds_},
    GLINT__BUILTINS(GLINT__K_PARTS, GLINT__F_PARTS)
#undef GLINT__K_PARTS
#undef GLINT__F_PARTS
};

/* Each row's formula is compiled once, on the row's first use. A row
 * that does not build (a mistake in builtins.h, which the tests catch)
 * keeps NaN-returning forms rather than crashing. */
static double broken_f64(const glint_model *m, double c, double n)
{
    (void)m, (void)c, (void)n;
    return NAN;
}
static float broken_f32(const glint_model *m, float c, float n)
{
    (void)m, (void)c, (void)n;
    return NAN;
}
static void broken_batch(const glint_model *m, const float *c, float n, float *out, size_t count)
{
    (void)m, (void)c, (void)n;
    for (size_t i = 0; i < count; i++)
        out[i] = NAN;
}

static void build_row(size_t i)
{
    glint_model *r = &rows[i];
    r->ulp = ulp_of(r->name);
    r->fast_ulp = fast_of(r->name);
    /* every row gets its formula compiled: the kernel rows keep their
     * kernels and use it for shader export */
    if (glint__formula_row_build(r, r->stable, row_formula_parts[i].params,
                                 row_formula_parts[i].bounds, NULL) != GLINT_OK &&
        r->id == GLINT_MODEL_NONE) {
        r->f64 = broken_f64;
        r->f32 = broken_f32;
        r->batch = r->batch_fast = broken_batch;
    }
}

/* Each row is compiled on its first use, not the whole table: a command
 * that takes one model compiles one formula (a compiled program is about
 * 80 KB, zeroed and filled). The first caller builds; one that comes while
 * it does waits for it. 0: not built, 1: building, 2: built. */
static atomic_int row_state[ROW_COUNT];
static void ensure_row(size_t i)
{
    if (atomic_load_explicit(&row_state[i], memory_order_acquire) == 2)
        return;
    int expected = 0;
    if (atomic_compare_exchange_strong(&row_state[i], &expected, 1)) {
        build_row(i);
        atomic_store_explicit(&row_state[i], 2, memory_order_release);
    }
    while (atomic_load_explicit(&row_state[i], memory_order_acquire) != 2) {
    }
}

size_t glint_model_count(void)
{
    return ROW_COUNT;
}

const glint_model *glint_model_at(size_t index)
{
    if (index >= ROW_COUNT)
        return NULL;
    ensure_row(index);
    return &rows[index];
}

const glint_model *glint_model_get(glint_model_id id)
{
    if ((unsigned)id >= GLINT_MODEL_COUNT)
        return NULL;
    ensure_row((size_t)id);
    return &rows[id]; /* the kernel rows come first, in id order */
}

const glint_model *glint_model_reference(void)
{
    return glint_model_get(GLINT_MODEL_REFERENCE);
}

const glint_model *glint_model_find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < ROW_COUNT; i++)
        if (strcmp(rows[i].name, name) == 0)
            return glint_model_at(i);
    return NULL;
}

int glint__model_is_row(const glint_model *m)
{
    return m >= rows && m < rows + ROW_COUNT;
}

glint_result glint_model_lookup(const char *name, const glint_model **model,
                                glint_error *err)
{
    const glint_model *m = glint_model_find(name);
    if (model)
        *model = m;
    if (m)
        return GLINT_OK;
    char valid[200] = "";
    for (size_t i = 0; i < ROW_COUNT; i++) {
        if (i)
            strncat(valid, ", ", sizeof valid - strlen(valid) - 1);
        strncat(valid, rows[i].name, sizeof valid - strlen(valid) - 1);
    }
    return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "unknown model '%s' (valid: %s)",
                       name ? name : "(null)", valid);
}

int glint_model_has_kernels(const glint_model *m)
{
    return m && (unsigned)m->id < GLINT_MODEL_COUNT;
}

/* ---- checked and per-level entry points ---- */

glint_result glint_lobe_check_exponent(double n, glint_error *err)
{
    if (isfinite(n) && n > 0.0)
        return GLINT_OK;
    return glint__fail(err, GLINT_ERR_DOMAIN,
                       "exponent n = %.9g: it must be finite and greater than 0", n);
}

glint_result glint_lobe_check_exponent_f32(double n, glint_error *err)
{
    glint_result r = glint_lobe_check_exponent(n, err);
    if (r != GLINT_OK)
        return r;
    if (n > FLT_MAX)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "exponent n = %.9g: too large for float (largest %.9g)", n,
                           (double)FLT_MAX);
    if ((float)n == 0.0f)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "exponent n = %.9g: rounds to 0 as a float (smallest %.9g)", n,
                           (double)FLT_TRUE_MIN);
    return GLINT_OK;
}

static glint_result check_model(const glint_model *m, glint_error *err)
{
    if (m && m->f64 && m->f32 && m->batch)
        return GLINT_OK;
    return glint__fail(err, GLINT_ERR_INVALID, "no model given");
}

glint_result glint_model_f64_checked(const glint_model *m, double cos, double n, double *out,
                                     glint_error *err)
{
    glint_result r = check_model(m, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent(n, err);
    if (r == GLINT_OK && !out)
        r = glint__fail(err, GLINT_ERR_INVALID, "output pointer is NULL");
    if (r == GLINT_OK)
        *out = m->f64(m, cos, n);
    return r;
}

glint_result glint_model_f32_checked(const glint_model *m, float cos, float n, float *out,
                                     glint_error *err)
{
    glint_result r = check_model(m, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent_f32(n, err);
    if (r == GLINT_OK && !out)
        r = glint__fail(err, GLINT_ERR_INVALID, "output pointer is NULL");
    if (r == GLINT_OK)
        *out = m->f32(m, cos, n);
    return r;
}

glint_result glint_model_batch_checked(const glint_model *m, const float *cos, float n,
                                       float *out, size_t count, glint_error *err)
{
    glint_result r = check_model(m, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent_f32(n, err);
    if (r == GLINT_OK && count > 0 && (!cos || !out))
        r = glint__fail(err, GLINT_ERR_INVALID, "%s array is NULL with count %zu",
                        cos ? "output" : "input", count);
    if (r == GLINT_OK)
        m->batch(m, cos, n, out, count);
    return r;
}

glint_result glint_model_check_finite(const glint_model *m, double n, glint_error *err)
{
    glint_result r = check_model(m, err);
    if (r != GLINT_OK)
        return r;
    enum { STEPS = 1024 };
    float c[STEPS + 1], y[STEPS + 1];
    for (int i = 0; i <= STEPS; i++)
        c[i] = (float)i / STEPS; /* exact: a multiple of 2^-10 */
    m->batch(m, c, (float)n, y, STEPS + 1);
    for (int i = 0; i <= STEPS; i++) {
        double d = m->f64(m, (double)c[i], n);
        if (!isfinite(d))
            return glint__fail(err, GLINT_ERR_NOT_FINITE, "%s: n = %.9g gives %s at c = %.9g",
                               m->name, n, isnan(d) ? "NaN" : "inf", (double)c[i]);
        /* the value a user sees (eval, error) is f64's: say which form fails */
        if (!isfinite(y[i]))
            return glint__fail(err, GLINT_ERR_NOT_FINITE,
                               "%s: n = %.9g: its f32 form gives %s at c = %.9g (f64 gives %.9g)",
                               m->name, n, isnan(y[i]) ? "NaN" : "inf", (double)c[i], d);
    }
    return GLINT_OK;
}

static glint_result batch_at(glint_simd level, int fast, const glint_model *m,
                             const float *cos, float n, float *out, size_t count)
{
    if (!glint_simd_supported(level))
        return GLINT_ERR_UNSUPPORTED;
    if (check_model(m, NULL) != GLINT_OK || (count > 0 && (!cos || !out)))
        return GLINT_ERR_INVALID;
    if (glint_model_has_kernels(m)) {
        const glint__batch_table *t =
            fast ? glint__batch_fast_level(level) : glint__batch_level(level);
        (*t)[m->id](cos, n, out, count);
    } else {
        glint__impl_batch_at(m, level, fast, cos, n, out, count);
    }
    return GLINT_OK;
}

glint_result glint_model_batch_simd(glint_simd level, const glint_model *m, const float *cos,
                                    float n, float *out, size_t count)
{
    return batch_at(level, 0, m, cos, n, out, count);
}

glint_result glint_model_batch_fast_simd(glint_simd level, const glint_model *m,
                                         const float *cos, float n, float *out, size_t count)
{
    return batch_at(level, 1, m, cos, n, out, count);
}

double glint_cos_deg(double degrees)
{
    static const double rad = 3.14159265358979323846 / 180.0;
    if (!isfinite(degrees))
        return NAN;
    double d = fmod(fabs(degrees), 360.0); /* exact */
    if (d > 180.0)
        d = 360.0 - d; /* exact: both in [180, 360] */
    double sign = 1.0;
    if (d > 90.0) {
        d = 180.0 - d;
        sign = -1.0;
    }
    /* d in [0, 90]: use the function whose argument is small */
    return sign * (d > 45.0 ? sin((90.0 - d) * rad) : cos(d * rad));
}
