/* Private to the gpu module: compute shaders run on lavapipe, Mesa's
 * Vulkan driver for the CPU, in a child process (a driver that fails takes
 * only the child with it). */
#ifndef GLINT_GPU_LAVAPIPE_H
#define GLINT_GPU_LAVAPIPE_H

#include <stddef.h>

#include "glint/result.h"
#include "spirv.h"

/* The lavapipe driver file (lvp_icd.*.json) where the Vulkan loader looks,
 * or the file GLINT_LAVAPIPE_DRIVER names (set and empty, or unreadable:
 * no driver); 0, or -1 with why in path. */
int glint__lavapipe_driver_file(char *path, size_t size);

/* Each shader (glint_gpu_harness's layout: binding 0 the c values,
 * binding 1 the results, n a float push constant at offset 0, 64 lanes a
 * workgroup, one evaluation a lane) run over c[0..count) at each of n[0..
 * n_count): out[(shader * n_count + k) * count + i]. count a multiple of
 * 64. driver: "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6". Fails with
 * the driver's words, naming the shader that could not be made. */
glint_result glint__lavapipe_run(const glint__spirv *shaders, size_t shader_count, const float *c,
                                 size_t count, const float *n, size_t n_count, float *out,
                                 char *driver, size_t driver_size, glint_error *err);

#endif
