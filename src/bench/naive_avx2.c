/* The naive loops, avx2 (flags set per file in CMakeLists.txt). */
#define GLINT_NAIVE_SUFFIX avx2
#include "naive_levels.inc"
