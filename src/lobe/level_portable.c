/* The portable level: one float per "vector", plain C. It is the batch
 * fallback on every machine and, through the same kernels, the scalar f32
 * functions; the SIMD levels are checked against it bit for bit. */
#include <stdint.h>
#include <string.h>

#include "lobe_internal.h"

typedef float glint__vf;
typedef uint32_t glint__vi;
#define GLINT__W 1
#define GLINT__LEVEL_TABLE glint__batch_portable

static inline glint__vf v_set1(float x) { return x; }
static inline glint__vf v_loadu(const float *p) { return *p; }
static inline void v_storeu(float *p, glint__vf v) { *p = v; }
static inline glint__vf v_add(glint__vf a, glint__vf b) { return a + b; }
static inline glint__vf v_sub(glint__vf a, glint__vf b) { return a - b; }
static inline glint__vf v_mul(glint__vf a, glint__vf b) { return a * b; }
static inline glint__vf v_div(glint__vf a, glint__vf b) { return a / b; }
static inline glint__vf v_min(glint__vf a, glint__vf b) { return a < b ? a : b; }
static inline glint__vf v_max(glint__vf a, glint__vf b) { return a > b ? a : b; }
static inline glint__vf v_keep_ge(glint__vf v, glint__vf a, glint__vf b) { return a >= b ? v : 0.0f; }
static inline glint__vf v_nanpass(glint__vf r, glint__vf c) { return c != c ? c : r; }
static inline glint__vf v_domain_pos(glint__vf r, glint__vf c)
{
    return c > 0.0f ? r : c != c ? c : 0.0f;
}
static inline glint__vi v_as_int(glint__vf v) { glint__vi i; memcpy(&i, &v, sizeof i); return i; }
static inline glint__vf v_as_float(glint__vi i) { glint__vf v; memcpy(&v, &i, sizeof v); return v; }
static inline glint__vi vi_set1(int32_t k) { return (glint__vi)k; }
static inline glint__vi vi_sub(glint__vi a, glint__vi b) { return a - b; }
static inline glint__vi vi_shl23(glint__vi a) { return a << 23; }
static inline glint__vi vi_maxu(glint__vi a, glint__vi b) { return a > b ? a : b; }
static inline int vi_all_le(glint__vi a, uint32_t k) { return a <= k; }

#include "kernels.inc"

#define GLINT__DEFINE_SCALAR(ID, fname, ...)                                         \
    float glint_##fname##_f32(float cos, float n)                               \
    {                                                                           \
        glint__vparams p = glint__prepare(n);                                   \
        return glint__eval_##fname(cos, &p);                                    \
    }
GLINT__MODELS(GLINT__DEFINE_SCALAR)
