/* Private to the gpu module: GLSL to SPIR-V (glslang), and what a SPIR-V
 * module holds. */
#ifndef GLINT_GPU_SPIRV_H
#define GLINT_GPU_SPIRV_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"

enum { GLINT__SPIRV_COMPUTE, GLINT__SPIRV_VERTEX, GLINT__SPIRV_FRAGMENT };

typedef struct glint__spirv {
    uint32_t *code; /* malloc'ed words */
    size_t words;
} glint__spirv;

/* One compute shader, or a vertex and a fragment shader linked as one
 * program (count 2): GLSL 4.50 for Vulkan 1.1, plain uniforms allowed
 * (glslang's relaxed Vulkan rules), optimised. out[k] for sources[k]. */
glint_result glint__spirv_compile(const char *const *sources, const int *stages, int count,
                                  glint__spirv *out, glint_error *err);

/* One HLSL compute shader (entry point main, shader model 5 rules as
 * glslang's HLSL front end takes them) for Vulkan 1.1, optimised. */
glint_result glint__spirv_compile_hlsl(const char *source, glint__spirv *out, glint_error *err);

/* What the functions of a module hold. */
enum { GLINT__SPIRV_EXT_MAX = 82 };
typedef struct glint__spirv_counts {
    int instructions;                 /* in function bodies (labels not counted) */
    int ext_calls;                    /* GLSL.std.450 extended instructions */
    int ext[GLINT__SPIRV_EXT_MAX];    /* by GLSL.std.450 number */
} glint__spirv_counts;

/* 0, or -1 for words that are not a SPIR-V module. */
int glint__spirv_count(const uint32_t *code, size_t words, glint__spirv_counts *out);
/* GLSL.std.450 instruction k's name ("Pow"), or NULL. */
const char *glint__spirv_ext_name(int k);

#endif
