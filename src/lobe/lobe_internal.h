/* Private to the lobe layer: the model list that the SIMD kernels are
 * instantiated from, and the per-level batch tables. */
#ifndef GLINT_LOBE_INTERNAL_H
#define GLINT_LOBE_INTERNAL_H

#include "glint/lobe.h"

/* X(ID, fname): one line per model, in glint_model_id order. fname names the
 * public functions glint_<fname>_f32/_batch and the kernel glint__k_<fname>. */
#define GLINT__MODELS(X)                                                        \
    X(GLINT_MODEL_PHONG, phong)                                                 \
    X(GLINT_MODEL_SCHLICK, schlick)                                             \
    X(GLINT_MODEL_SCHLICK_MOD, schlick_mod)                                     \
    X(GLINT_MODEL_SG, sg)                                                       \
    X(GLINT_MODEL_SCHLICK2, schlick2)

/* One table of batch functions per SIMD level, indexed by model id. */
typedef glint_lobe_batch_fn glint__batch_table[GLINT_MODEL_COUNT];

extern const glint__batch_table glint__batch_portable;
#if GLINT_HAVE_X86_SIMD
extern const glint__batch_table glint__batch_sse2;
extern const glint__batch_table glint__batch_avx2;
extern const glint__batch_table glint__batch_avx512;
/* The fast forms (kernels_fast.inc); the other levels use their exact ones. */
extern const glint__batch_table glint__batch_fast_avx2;
extern const glint__batch_table glint__batch_fast_avx512;
#endif

/* The table of the best level this CPU supports (resolved once). */
const glint__batch_table *glint__batch_best(void);
const glint__batch_table *glint__batch_fast_best(void);

#endif
