/* A compiled formula's block loops at the portable level: what the compiler vectorises for without target options. */
#define GLINT__BLOCK_LEVEL portable
#include "block_level.inc"
