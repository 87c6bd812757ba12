/* SLEEF powf, sse2 (flags set per file in CMakeLists.txt). */
#define GLINT_SLEEF_LEVEL_SSE2
#include "sleef_levels.inc"
