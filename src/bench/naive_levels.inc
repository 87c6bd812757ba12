/* The loop a user writes instead of calling glint: each rational model's
 * printed formula (the model table's), element by element, with no domain
 * rules, left to the compiler to vectorise. Included once per x86 level by
 * naive_*.c, which CMake compiles with that level's instruction set and,
 * like every glint file, -ffp-contract=off (no FMA contraction) and no
 * fast-math: the flags of the batch level it is compared with. */
#include <stddef.h>

#define GLINT__NAIVE(suffix)                                                          \
    void glint__naive_schlick_##suffix(const float *c, float n, float *y, size_t count) \
    {                                                                                 \
        for (size_t i = 0; i < count; i++)                                            \
            y[i] = c[i] / (n - n * c[i] + c[i]);                                      \
    }                                                                                 \
    void glint__naive_schlick_mod_##suffix(const float *c, float n, float *y,         \
                                           size_t count)                              \
    {                                                                                 \
        for (size_t i = 0; i < count; i++)                                            \
            y[i] = c[i] / (0.5f * n * (1.0f - c[i] * c[i]) + n - n * c[i] + c[i]);    \
    }                                                                                 \
    void glint__naive_schlick2_##suffix(const float *c, float n, float *y, size_t count) \
    {                                                                                 \
        for (size_t i = 0; i < count; i++)                                            \
            y[i] = c[i] / (n - n * c[i] + c[i] +                                      \
                           0.5f * n * (n - 1.0f) * (1.0f - c[i]) * (1.0f - c[i]));    \
    }

/* one more expansion, so that the suffix is the macro's value */
#define GLINT__NAIVE_AT(suffix) GLINT__NAIVE(suffix)
GLINT__NAIVE_AT(GLINT_NAIVE_SUFFIX)
