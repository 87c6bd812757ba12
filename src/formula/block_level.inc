/* The block loops of one SIMD level for float and double: the file that
 * includes this one defines GLINT__BLOCK_LEVEL (portable, sse2, avx2,
 * avx512) and is compiled with that level's target options. */
#include <math.h>
#include <stddef.h>

#include "ops.h"
#include "program.h"

#define GLINT__CAT3(a, b, c) a##b##c
#define GLINT__NAME3(a, b, c) GLINT__CAT3(a, b, c)

#define T float
#define NAME(stem) GLINT__NAME3(glint__##stem##_f32_, GLINT__BLOCK_LEVEL, )
#define F(name) name##f
#define EVAL glint__program_eval_f32
#define GLINT__APPLY_INSTR glint__apply_instr_f32
#define BLOCK_SCRATCH GLINT__BLOCK_SCRATCH_FLOATS
#define BLOCK_MAX 512
#define BLOCK_FUSED_LOOPS 1
#include "block.inc"
#undef T
#undef NAME
#undef F
#undef EVAL
#undef GLINT__APPLY_INSTR
#undef BLOCK_SCRATCH
#undef BLOCK_MAX
#undef BLOCK_FUSED_LOOPS

#define T double
#define NAME(stem) GLINT__NAME3(glint__##stem##_f64_, GLINT__BLOCK_LEVEL, )
#define F(name) name
#define EVAL glint__program_eval_f64
#define GLINT__APPLY_INSTR glint__apply_instr_f64
#define BLOCK_SCRATCH (GLINT__BLOCK_SCRATCH_FLOATS / 2)
#define BLOCK_MAX 256
#define BLOCK_FUSED_LOOPS 0
#include "block.inc"
