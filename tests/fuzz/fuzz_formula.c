/* libFuzzer target for the formula language and model specs: any bytes
 * are a spec for glint_model_parse. It must never crash or leak, an error
 * must name a place inside the text, and a model that parses must keep the
 * promises of its forms: the f32 batch form at every SIMD level gives the
 * scalar f32 form's bits, the f64 batch form the f64 form's, and its
 * shaders are emitted. Run (README, "Fuzzing"):
 *   make fuzz        or   build-fuzz/fuzz_formula -max_total_time=60 CORPUS */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glint/glint.h"
#include "shader.h"

static int same(float a, float b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void check(int ok, const char *what, const char *text)
{
    if (!ok) {
        fprintf(stderr, "fuzz_formula: %s for spec '%s'\n", what, text);
        abort();
    }
}

static void exercise(glint_model *m, const char *text)
{
    static const float cs[] = {-1.0f, -0.0f, 0.0f, 1e-30f, 0.25f, 0.5f, 0.9f, 0.999f, 1.0f, 2.0f, NAN};
    static const float ns[] = {0.5f, 1.0f, 10.0f, 1000.0f};
    enum { K = sizeof cs / sizeof cs[0] };
    for (size_t j = 0; j < sizeof ns / sizeof ns[0]; j++) {
        float n = ns[j], out[K];
        double cd[K], od[K];
        for (int i = 0; i < K; i++)
            cd[i] = cs[i];
        glint_model_batch_f64(m, cd, n, od, K);
        for (int i = 0; i < K; i++) {
            double d = m->f64(m, cd[i], n);
            check(memcmp(&d, &od[i], sizeof d) == 0 || (isnan(d) && isnan(od[i])),
                  "f64 batch differs from f64", text);
        }
        for (int level = 0; level < GLINT_SIMD_COUNT; level++) {
            if (glint_model_batch_simd((glint_simd)level, m, cs, n, out, K) != GLINT_OK)
                continue;
            for (int i = 0; i < K; i++)
                check(same(out[i], m->f32(m, cs[i], n)), "batch differs from f32", text);
        }
    }
    for (int lang = 0; lang < 2; lang++)
        for (int full = 0; full < 2; full++) {
            char *src = NULL;
            if (glint_shader_emit(m, (glint_shader_lang)lang, full, &src, NULL) == GLINT_OK)
                free(src);
        }
    glint_model *copy;
    if (glint_model_copy(m, &copy, NULL) == GLINT_OK) {
        for (size_t i = 0; i < copy->param_count; i++)
            glint_model_set_param(copy, copy->params[i].name, 0.75, NULL);
        (void)copy->f64(copy, 0.5, 3.0);
        glint_model_free(copy);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 3 * GLINT_FORMULA_MAX_TEXT)
        return 0;
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    /* the caller's values for parameters, as --param gives them */
    static const glint_param_value values[] = {{"k", 0.5}, {"a", 2.0}};
    glint_model *m = NULL;
    glint_error err;
    glint_result r = glint_model_parse_with(text, values, size % 3, &m, &err);
    if (r == GLINT_OK) {
        check(m != NULL, "no model", text);
        exercise(m, text);
        glint_model_free(m);
    } else {
        check(m == NULL, "a model left on failure", text);
        check(err.message[0] != '\0', "an empty message", text);
        check(r != GLINT_ERR_SYNTAX || (err.position >= 0 && (size_t)err.position <= strlen(text)),
              "an error outside the text", text);
    }
    free(text);
    return 0;
}
