/* SLEEF powf, avx2 (flags set per file in CMakeLists.txt). */
#define GLINT_SLEEF_LEVEL_AVX2
#include "sleef_levels.inc"
