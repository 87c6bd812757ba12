/* The naive loops, purec (flags set per file in CMakeLists.txt). */
#define GLINT_NAIVE_SUFFIX purec
#include "naive_levels.inc"
