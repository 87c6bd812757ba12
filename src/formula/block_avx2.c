/* A compiled formula's block loops at AVX2 (-mavx2; no FMA: the build contracts nothing). */
#define GLINT__BLOCK_LEVEL avx2
#include "block_level.inc"
