/* A compiled formula's block loops at NEON (AArch64: no target option, no FMA: the build
 * contracts nothing). */
#define GLINT__BLOCK_LEVEL neon
#define GLINT__BLOCK_SQRT_NEON
#include "block_level.inc"
