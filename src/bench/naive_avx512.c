/* The naive loops, avx512 (flags set per file in CMakeLists.txt). */
#define GLINT_NAIVE_SUFFIX avx512
#include "naive_levels.inc"
