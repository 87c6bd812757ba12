/* SLEEF's powf at one x86 width, included once per width by sleef_*.c
 * (CMake sets each file's instruction set); the widest the CPU runs is
 * chosen at run time. */
#include <stddef.h>

/* The streaming multiply at this file's width: a plain loop the compiler
 * vectorises with this file's instruction set. */
#define GLINT__STREAM(suffix)                                                         \
    void glint__stream_##suffix(const float *in, float n, float *out, size_t count)   \
    {                                                                                 \
        float k = 1.0f / n;                                                           \
        for (size_t i = 0; i < count; i++)                                            \
            out[i] = in[i] * k;                                                       \
    }

#if defined(GLINT_SLEEF_LEVEL_AVX512)
GLINT__STREAM(avx512)
#include <immintrin.h>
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
void glint__sleef_powf_purec(const float *in, float n, float *out, size_t count)
{
    for (size_t i = 0; i < count; i++)
        out[i] = Sleef_powf1_u10purec(in[i], n);
}
#endif
