/* SLEEF's powf at one x86 width, included once per width by sleef_*.c
 * (CMake sets each file's instruction set); the widest the CPU runs is
 * chosen at run time. */
#include <stddef.h>

/* The streaming multiply and the clamp at this file's width: plain loops the
 * compiler vectorises with this file's instruction set. */
#define GLINT__STREAM(suffix)                                                         \
    void glint__stream_##suffix(const float *in, float n, float *out, size_t count)   \
    {                                                                                 \
        float k = 1.0f / n;                                                           \
        for (size_t i = 0; i < count; i++)                                            \
            out[i] = in[i] * k;                                                       \
    }

/* The domain clamp alone, min(max(c, 0), 1) with MAXPS / MINPS as the lobe
 * kernels do it (load, max, min, store): what every kernel does besides its
 * formula. */
#define GLINT__CLAMP(suffix, vf, w, loadu, storeu, set1, vmax, vmin)                 \
    void glint__clamp_##suffix(const float *in, float n, float *out, size_t count)   \
    {                                                                                \
        (void)n;                                                                     \
        vf zero = set1(0.0f), one = set1(1.0f);                                      \
        size_t i = 0;                                                                \
        for (; i + w <= count; i += w)                                               \
            storeu(out + i, vmin(vmax(loadu(in + i), zero), one));                   \
        for (; i < count; i++) {                                                     \
            float x = in[i] > 0.0f ? in[i] : 0.0f;                                   \
            out[i] = x < 1.0f ? x : 1.0f;                                            \
        }                                                                            \
    }

#if defined(GLINT_SLEEF_LEVEL_AVX512)
GLINT__STREAM(avx512)
#include <immintrin.h>
GLINT__CLAMP(avx512, __m512, 16, _mm512_loadu_ps, _mm512_storeu_ps, _mm512_set1_ps,
             _mm512_max_ps, _mm512_min_ps)
#include <sleef.h>
void glint__sleef_powf_avx512(const float *in, float n, float *out, size_t count)
{
    __m512 vn = _mm512_set1_ps(n);
    size_t i = 0;
    for (; i + 16 <= count; i += 16)
        _mm512_storeu_ps(out + i, Sleef_powf16_u10avx512f(_mm512_loadu_ps(in + i), vn));
    for (; i < count; i++)
        out[i] = Sleef_powf1_u10purec(in[i], n);
}
#elif defined(GLINT_SLEEF_LEVEL_AVX2)
GLINT__STREAM(avx2)
#include <immintrin.h>
GLINT__CLAMP(avx2, __m256, 8, _mm256_loadu_ps, _mm256_storeu_ps, _mm256_set1_ps,
             _mm256_max_ps, _mm256_min_ps)
#include <sleef.h>
void glint__sleef_powf_avx2(const float *in, float n, float *out, size_t count)
{
    __m256 vn = _mm256_set1_ps(n);
    size_t i = 0;
    for (; i + 8 <= count; i += 8)
        _mm256_storeu_ps(out + i, Sleef_powf8_u10avx2(_mm256_loadu_ps(in + i), vn));
    for (; i < count; i++)
        out[i] = Sleef_powf1_u10purec(in[i], n);
}
#elif defined(GLINT_SLEEF_LEVEL_SSE2)
GLINT__STREAM(sse2)
#include <emmintrin.h>
GLINT__CLAMP(sse2, __m128, 4, _mm_loadu_ps, _mm_storeu_ps, _mm_set1_ps, _mm_max_ps,
             _mm_min_ps)
#include <sleef.h>
void glint__sleef_powf_sse2(const float *in, float n, float *out, size_t count)
{
    __m128 vn = _mm_set1_ps(n);
    size_t i = 0;
    for (; i + 4 <= count; i += 4)
        _mm_storeu_ps(out + i, Sleef_powf4_u10sse2(_mm_loadu_ps(in + i), vn));
    for (; i < count; i++)
        out[i] = Sleef_powf1_u10purec(in[i], n);
}
#else
#include <sleef.h>
GLINT__STREAM(purec)
static inline float glint__id(float x) { return x; }
static inline float glint__max1(float a, float b) { return a > b ? a : b; }
static inline float glint__min1(float a, float b) { return a < b ? a : b; }
static inline float glint__load1(const float *p) { return *p; }
static inline void glint__store1(float *p, float v) { *p = v; }
GLINT__CLAMP(purec, float, 1, glint__load1, glint__store1, glint__id, glint__max1, glint__min1)
void glint__sleef_powf_purec(const float *in, float n, float *out, size_t count)
{
    for (size_t i = 0; i < count; i++)
        out[i] = Sleef_powf1_u10purec(in[i], n);
}
#endif
