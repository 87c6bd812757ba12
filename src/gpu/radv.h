/* Private to the gpu module: pipelines compiled by RADV on its null device
 * for a family that is not present, and what its compiler says of them. */
#ifndef GLINT_GPU_RADV_H
#define GLINT_GPU_RADV_H

#include <stddef.h>
#include <stdint.h>

#include "glint/result.h"
#include "gpu.h"
#include "spirv.h"

/* A compute shader (fragment.code NULL), or a vertex and fragment pair
 * compiled as a graphics pipeline (its fragment shader measured). */
typedef struct glint__radv_job {
    glint__spirv compute, vertex, fragment;
    int want_assembly;
} glint__radv_job;

typedef struct glint__radv_result {
    int ok;
    char error[240];
    unsigned subgroup;                 /* the executable's subgroup (wave) size */
    glint_gpu_isa_counts isa;          /* from the assembly */
    uint64_t code_size, latency, throughput, instructions, branches;
    uint64_t vgprs, sgprs;             /* demand before scheduling where the driver says */
    char *assembly;                    /* want_assembly: malloc'ed; else NULL */
} glint__radv_result;

/* Every job on every target (targets: glint_gpu_target_at indices), each
 * target in a child process of its own (RADV reads its family from the
 * environment when a Vulkan instance is made, and a driver that fails
 * takes only that child with it), as many at once as there are cores.
 * results[t * count + j]; driver: "radv, Mesa 22.3.6". Fails (with the
 * target and the driver's words) when a target's device cannot be made. */
glint_result glint__radv_run(const glint__radv_job *jobs, size_t count, const int *targets,
                             size_t target_count, glint__radv_result *results, char *driver,
                             size_t driver_size, void (*progress)(size_t, size_t, void *),
                             void *progress_ctx, glint_error *err);

/* The RADV driver file (radeon_icd.*.json) where the Vulkan loader looks
 * for drivers, in path; 0, or -1 (why in path). GLINT_VULKAN_DRIVER, when
 * set, is the file, and nothing is searched: set and empty, or naming a
 * file that cannot be read, it is no driver. */
int glint__radv_driver_file(char *path, size_t size);

/* The same search for any Mesa driver: the first PREFIX*.json (this
 * machine's, "x86_64", first) where the loader looks, or the file the
 * environment variable env names; label names the driver in messages. */
int glint__vulkan_driver_file(const char *prefix, const char *env, const char *label,
                              char *path, size_t size);

#endif
