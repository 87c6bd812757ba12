/* A compiled formula's block loops at SSE2 (-msse2). */
#define GLINT__BLOCK_LEVEL sse2
#define GLINT__BLOCK_SQRT_SSE2
#include "block_level.inc"
