/* A compiled formula's block loops at AVX2 (-mavx2; no FMA: the build contracts nothing). */
#define GLINT__BLOCK_LEVEL avx2
#define GLINT__BLOCK_SQRT_AVX
#include "block_level.inc"
