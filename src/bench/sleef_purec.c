/* SLEEF powf, purec (flags set per file in CMakeLists.txt). */
#define GLINT_SLEEF_LEVEL_PUREC
#include "sleef_levels.inc"
