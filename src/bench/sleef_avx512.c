/* SLEEF powf, avx512 (flags set per file in CMakeLists.txt). */
#define GLINT_SLEEF_LEVEL_AVX512
#include "sleef_levels.inc"
