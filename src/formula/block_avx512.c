/* A compiled formula's block loops at AVX-512F (-mavx512f). */
#define GLINT__BLOCK_LEVEL avx512
#define GLINT__BLOCK_SQRT_AVX512
#include "block_level.inc"
