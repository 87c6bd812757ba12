/* check.h — every exported shader function executed value by value on a
 * real driver: GLSL (through SPIR-V) and HLSL (glslang's HLSL front end)
 * as compute shaders on lavapipe, Mesa's Vulkan driver for the CPU, and
 * WGSL as a compute shader on WebGPU in Chromium (SwiftShader, webgpu.h);
 * each result compared with glint's f32 at the same c and n against a
 * bound derived from the language's precision rules (docs/SHADERS.md,
 * "Every exported function, run").
 *
 *     glint_shader_lang langs[] = {GLINT_SHADER_GLSL, GLINT_SHADER_HLSL, GLINT_SHADER_WGSL};
 *     glint_shader_check_request rq = {.models = models, .model_count = 2,
 *                                      .langs = langs, .lang_count = 3};
 *     glint_shader_check_report *r;
 *     glint_error err;
 *     if (glint_shader_check(&rq, &r, &err) == GLINT_OK) {
 *         ... r->rows[k].pass, r->rows[k].max_ulp ...
 *         glint_shader_check_free(r);
 *     }
 *
 * Without the Vulkan loader and glslang, or without lavapipe's driver
 * file (GLSL, HLSL), or without Chromium (WGSL),
 * glint_shader_check_available says what is missing and
 * glint_shader_check fails with that message. Internal to the tool.
 */
#ifndef GLINT_GPU_CHECK_H
#define GLINT_GPU_CHECK_H

#include <stddef.h>

#include "../shader/shader.h"
#include "glint/lobe.h"
#include "glint/result.h"

/* The default stride of the dense c: every 1024th float bit pattern in
 * [0, 1] (each moved within its stride), about a million values. */
enum { GLINT_SHADER_CHECK_STRIDE = 1024, GLINT_SHADER_CHECK_EXPONENTS = 4 };

/* The exponents every model is checked at: 1, 10, 100, 1000. */
extern const float glint_shader_check_exponents[GLINT_SHADER_CHECK_EXPONENTS];

typedef struct glint_shader_check_request {
    const glint_model *const *models;
    size_t model_count;
    const glint_shader_lang *langs; /* GLINT_SHADER_GLSL, _HLSL, _WGSL; each once */
    size_t lang_count;
    unsigned stride; /* of the dense c, in float bit patterns; 0: the default */
    /* The tests' negative control: each emitted function's text replaced
     * by what edit returns (malloc'ed, freed here; NULL: out of memory).
     * NULL: the text as glint shader prints it. */
    char *(*edit)(const char *source, void *ctx);
    void *edit_ctx;
    /* done models of all, from the calling thread */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_shader_check_request;

/* One language, model and n. */
typedef struct glint_shader_check_row {
    size_t lang, model; /* indices into the request's langs and models */
    float n;
    size_t values;      /* c values judged (WGSL's: no infinity or NaN sent) */
    /* over c in [0, 1]: the largest distance from glint's f32 in float
     * bit patterns (ULP; -0 and 0 the same; none where both are below
     * FLT_MIN: a driver may flush denormals), and the largest absolute one */
    double max_ulp, max_abs;
    float worst_c;       /* where max_ulp is */
    float got, want;     /* the shader's and glint's f32 values there */
    double bound_ulp;    /* the derived bound there, in ULP of want */
    double worst_use;    /* the largest error over its bound, of all c */
    size_t over;         /* values over their bound */
    float over_c;        /* the first of them (when over) */
    /* the domain rules, exactly: NaN gives NaN, c < 0 gives 0, c > 1 the
     * value at 1 */
    int nan_ok, negative_ok, above_ok;
    int pass;            /* over == 0, and c < 0 and c > 1 as the rules say (NaN
                          * is reported: Vulkan lets a driver assume there is
                          * none unless the shader asks SignedZeroInfNanPreserve,
                          * and WGSL always does) */
} glint_shader_check_row;

typedef struct glint_shader_check_report {
    size_t row_count;
    glint_shader_check_row *rows; /* [(lang * model_count + model) * 4 + k] */
    unsigned stride;
    /* [0]: GLSL and HLSL's, "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6";
     * [1]: WGSL's, "Chromium 156.0.8078.149, WebGPU on swiftshader, google";
     * "" where no language ran there */
    char driver[2][160];
    int failed;                   /* rows that did not pass */
} glint_shader_check_report;

/* 1 when the language's functions can run here (GLSL, HLSL: this build
 * has the GPU compiler and lavapipe is here; WGSL: a Chromium is); else 0
 * and why. */
int glint_shader_check_available(glint_shader_lang lang, char *why, size_t size);

glint_result glint_shader_check(const glint_shader_check_request *rq,
                                glint_shader_check_report **out, glint_error *err);
void glint_shader_check_free(glint_shader_check_report *r);

/* The bound (absolute) on how far the shader may be from the exact value
 * of the model's formula at c in [0, 1] and n under the language's
 * precision rules (Vulkan's for GLSL and HLSL, WGSL's), propagated through the formula's tree to first order with the
 * products of errors kept (docs/SHADERS.md). Infinite where the rules
 * promise nothing (a division by a denormal, a log of a value its error
 * could make 0). NaN for a model that is not a formula. */
double glint_shader_check_allowance(const glint_model *m, glint_shader_lang lang, double c,
                                    double n);

/* The compute shader around a function float NAME(float c, float n) in
 * HLSL: c from binding 0, results to binding 1, n a push constant, 64
 * lanes a group. malloc'ed. (GLSL's is glint_gpu_harness's with one
 * evaluation a lane.) */
char *glint_shader_check_hlsl_harness(const char *function_source, const char *function_name);

/* The same in WGSL: glint__webgpu_run's layout (c at binding 0, results
 * at 1, n the x of a uniform vec4 at 2; entry point glint_main). */
char *glint_shader_check_wgsl_harness(const char *function_source, const char *function_name);

#endif
