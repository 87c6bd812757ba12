/* The model table, the f64 reference functions, lookup and the checked
 * entry points. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "../common/error.h"
#include "lobe_internal.h"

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

/* The f64 forms are the formulas rearranged so that no subtraction cancels
 * (t = 1 - c; every denominator a sum of non-negative terms); they are the
 * references the f32 forms and all metrics are measured against. */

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

static const glint_ulp_error ulp_table[GLINT_MODEL_COUNT] = {
#define GLINT__ULP_ROW(id, max, wc, wn, got, want) [id] = {max, wc, wn, got, want},
    GLINT_LOBE_ULP_TABLE(GLINT__ULP_ROW)
#undef GLINT__ULP_ROW
};

static const glint_fast_error fast_ulp_table[GLINT_MODEL_COUNT] = {
#define GLINT__FAST_ROW(id, bound, measured, wc, wn) [id] = {bound, measured, wc, wn},
    GLINT_LOBE_FAST_ULP_TABLE(GLINT__FAST_ROW)
#undef GLINT__FAST_ROW
};

/* Batch entry points: the best level's table, resolved once. */
#define GLINT__DEFINE_BATCH(ID, fname)                                          \
    void glint_##fname##_batch(const float *cos, float n, float *out, size_t count) \
    {                                                                           \
        (*glint__batch_best())[ID](cos, n, out, count);                         \
    }
GLINT__MODELS(GLINT__DEFINE_BATCH)
#undef GLINT__DEFINE_BATCH

static const glint_model models[GLINT_MODEL_COUNT] = {
    [GLINT_MODEL_PHONG] = {
        .id = GLINT_MODEL_PHONG,
        .name = "phong",
        .formula = "c^n",
        .origin = "the reference lobe: B. T. Phong, Illumination for computer generated "
                  "pictures, CACM 18(6), 1975; with c = N.H, J. F. Blinn, Models of light "
                  "reflection for computer synthesized pictures, SIGGRAPH 1977",
        .ops = {0, 0, 0, 1},
        .color = 0x000000,
        .f64 = glint_phong_f64,
        .f32 = glint_phong_f32,
        .batch = glint_phong_batch,
        .ulp = &ulp_table[GLINT_MODEL_PHONG],
        .fast_ulp = &fast_ulp_table[GLINT_MODEL_PHONG],
    },
    [GLINT_MODEL_SCHLICK] = {
        .id = GLINT_MODEL_SCHLICK,
        .name = "schlick",
        .formula = "c / (n - n c + c)",
        .origin = "C. Schlick, A fast alternative to Phong's specular model, "
                  "Graphics Gems IV, 1994",
        .ops = {1, 2, 1, 0},
        .color = 0x0072B2,
        .f64 = glint_schlick_f64,
        .f32 = glint_schlick_f32,
        .batch = glint_schlick_batch,
        .ulp = &ulp_table[GLINT_MODEL_SCHLICK],
        .fast_ulp = &fast_ulp_table[GLINT_MODEL_SCHLICK],
    },
    [GLINT_MODEL_SCHLICK_MOD] = {
        .id = GLINT_MODEL_SCHLICK_MOD,
        .name = "schlick-mod",
        .formula = "c / (0.5 n (1 - c^2) + n - n c + c)",
        .origin = "the seed paper, Modification of Schlick's BRDF (in Ukrainian), "
                  "formula (1)",
        .ops = {3, 3, 1, 0},
        .color = 0xD55E00,
        .f64 = glint_schlick_mod_f64,
        .f32 = glint_schlick_mod_f32,
        .batch = glint_schlick_mod_batch,
        .ulp = &ulp_table[GLINT_MODEL_SCHLICK_MOD],
        .fast_ulp = &fast_ulp_table[GLINT_MODEL_SCHLICK_MOD],
    },
    [GLINT_MODEL_SG] = {
        .id = GLINT_MODEL_SG,
        .name = "sg",
        .formula = "exp(n (c - 1))",
        .origin = "spherical-Gaussian form (S. Lagarde, 2012)",
        .ops = {1, 1, 0, 1},
        .color = 0x009E73,
        .f64 = glint_sg_f64,
        .f32 = glint_sg_f32,
        .batch = glint_sg_batch,
        .ulp = &ulp_table[GLINT_MODEL_SG],
        .fast_ulp = &fast_ulp_table[GLINT_MODEL_SG],
    },
    [GLINT_MODEL_SCHLICK2] = {
        .id = GLINT_MODEL_SCHLICK2,
        .name = "schlick2",
        .formula = "c / (n - n c + c + 0.5 n (n - 1) (1 - c)^2)",
        .origin = "glint: the rational of Schlick's form whose expansion at c = 1 "
                  "matches c^n to second order",
        .ops = {3, 3, 1, 0},
        .color = 0xCC79A7,
        .f64 = glint_schlick2_f64,
        .f32 = glint_schlick2_f32,
        .batch = glint_schlick2_batch,
        .ulp = &ulp_table[GLINT_MODEL_SCHLICK2],
        .fast_ulp = &fast_ulp_table[GLINT_MODEL_SCHLICK2],
    },
};

const glint_model *glint_model_get(glint_model_id id)
{
    if ((unsigned)id >= GLINT_MODEL_COUNT)
        return NULL;
    return &models[id];
}

const glint_model *glint_model_find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < GLINT_MODEL_COUNT; i++)
        if (strcmp(models[i].name, name) == 0)
            return &models[i];
    return NULL;
}

glint_result glint_model_lookup(const char *name, const glint_model **model,
                                glint_error *err)
{
    const glint_model *m = glint_model_find(name);
    if (model)
        *model = m;
    if (m)
        return GLINT_OK;
    char valid[128] = "";
    for (size_t i = 0; i < GLINT_MODEL_COUNT; i++) {
        if (i)
            strncat(valid, ", ", sizeof valid - strlen(valid) - 1);
        strncat(valid, models[i].name, sizeof valid - strlen(valid) - 1);
    }
    return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "unknown model '%s' (valid: %s)",
                       name ? name : "(null)", valid);
}

double glint_lobe_f64(glint_model_id id, double cos, double n)
{
    const glint_model *m = glint_model_get(id);
    return m ? m->f64(cos, n) : NAN;
}

float glint_lobe_f32(glint_model_id id, float cos, float n)
{
    const glint_model *m = glint_model_get(id);
    return m ? m->f32(cos, n) : NAN;
}

void glint_lobe_batch(glint_model_id id, const float *cos, float n, float *out, size_t count)
{
    const glint_model *m = glint_model_get(id);
    if (m) {
        m->batch(cos, n, out, count);
        return;
    }
    for (size_t i = 0; i < count; i++)
        out[i] = NAN;
}

void glint_lobe_batch_fast(glint_model_id id, const float *cos, float n, float *out,
                           size_t count)
{
    if ((unsigned)id < GLINT_MODEL_COUNT) {
        (*glint__batch_fast_best())[id](cos, n, out, count);
        return;
    }
    for (size_t i = 0; i < count; i++)
        out[i] = NAN;
}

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

static glint_result check_model(glint_model_id id, glint_error *err)
{
    if (glint_model_get(id))
        return GLINT_OK;
    return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "model id %d is not in the table",
                       (int)id);
}

glint_result glint_lobe_f64_checked(glint_model_id id, double cos, double n, double *out,
                                    glint_error *err)
{
    glint_result r = check_model(id, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent(n, err);
    if (r == GLINT_OK && !out)
        r = glint__fail(err, GLINT_ERR_INVALID, "output pointer is NULL");
    if (r == GLINT_OK)
        *out = glint_model_get(id)->f64(cos, n);
    return r;
}

glint_result glint_lobe_f32_checked(glint_model_id id, float cos, float n, float *out,
                                    glint_error *err)
{
    glint_result r = check_model(id, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent_f32(n, err);
    if (r == GLINT_OK && !out)
        r = glint__fail(err, GLINT_ERR_INVALID, "output pointer is NULL");
    if (r == GLINT_OK)
        *out = glint_model_get(id)->f32(cos, n);
    return r;
}

glint_result glint_lobe_batch_checked(glint_model_id id, const float *cos, float n,
                                      float *out, size_t count, glint_error *err)
{
    glint_result r = check_model(id, err);
    if (r == GLINT_OK)
        r = glint_lobe_check_exponent_f32(n, err);
    if (r == GLINT_OK && count > 0 && (!cos || !out))
        r = glint__fail(err, GLINT_ERR_INVALID, "%s array is NULL with count %zu",
                        cos ? "output" : "input", count);
    if (r == GLINT_OK)
        glint_model_get(id)->batch(cos, n, out, count);
    return r;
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
