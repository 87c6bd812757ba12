/* The naive loops, sse2 (flags set per file in CMakeLists.txt). */
#define GLINT_NAIVE_SUFFIX sse2
#include "naive_levels.inc"
