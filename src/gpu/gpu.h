/* gpu.h — what a lobe costs where shaders run, as a GPU compiler reports
 * it: Mesa's RADV compiles for AMD GPUs that are not present (its null
 * winsys, RADV_FORCE_FAMILY), and VK_KHR_pipeline_executable_properties
 * hands back ACO's statistics and machine code. docs/GPU.md says how the
 * harness makes a figure mean the lobe.
 *
 *     glint_gpu_request rq = {.models = models, .model_count = 2,
 *                             .targets = all, .target_count = 5};
 *     glint_gpu_report *r;
 *     glint_error err;
 *     if (glint_gpu_measure(&rq, &r, &err) == GLINT_OK) {
 *         ... r->cost[model * r->target_count + target].exported.valu ...
 *         glint_gpu_report_free(r);
 *     }
 *
 * Nothing is measured without the compiler: glint_gpu_available says what
 * is missing (built without the Vulkan loader and glslang, no RADV driver
 * file), and glint_gpu_measure fails with that message. Internal to the
 * tool (not installed).
 */
#ifndef GLINT_GPU_H
#define GLINT_GPU_H

/* What a build without the Vulkan loader and glslang says it lacks. */
#define GLINT__NO_GPU_COMPILER                                                              \
    "this glint was built without the GPU compiler (the Vulkan loader, libvulkan-dev, and " \
    "glslang, glslang-dev: install them and build again)"

#include <stddef.h>

#include "glint/lobe.h"
#include "glint/result.h"

/* ---- targets ---- */

typedef struct glint_gpu_target {
    const char *name;       /* the Mesa family name glint passes: "navi21" */
    const char *generation; /* "RDNA 2" */
    const char *alias;      /* the generation's alias: "rdna2"; NULL for a second
                             * family of a generation */
    const char *isa;        /* the instruction set: "gfx1030" */
    const char *also;       /* the name other Mesa versions give the family
                             * ("navi31" for gfx1100), tried when RADV does
                             * not know `name`; NULL if none */
} glint_gpu_target;

/* The families glint measures on, the five defaults first (polaris10,
 * vega10, navi10, navi21, gfx1100). */
size_t glint_gpu_target_count(void);
size_t glint_gpu_default_target_count(void);
const glint_gpu_target *glint_gpu_target_at(size_t i);
/* The target named (family, generation alias, or ISA name such as
 * "gfx1030", any case), or -1. */
int glint_gpu_target_find(const char *name);
/* The known names, comma separated, for a message. */
void glint_gpu_target_names(char *buf, size_t size);

/* 1 when this build can measure and the driver is here; otherwise 0 and
 * why in `why` ("built without the Vulkan loader and glslang", "no RADV
 * driver file (radeon_icd.*.json) in ..."). The environment variable
 * GLINT_VULKAN_DRIVER, when set, names the driver file to use instead of
 * the loader's folders: set and empty, or naming no readable file, there
 * is no driver. */
int glint_gpu_available(char *why, size_t size);

/* ---- what is measured ---- */

/* Per evaluation of the lobe: the harness's total minus the baseline
 * harness's, divided by the evaluations (docs/GPU.md). */
typedef struct glint_gpu_counts {
    double valu;        /* vector ALU instructions */
    double trans;       /* of them transcendental: exp, log, rcp, rsq, sqrt, sin, cos */
    double salu;        /* scalar ALU instructions */
    double branches;    /* branch instructions */
    double code_bytes;  /* machine code */
    double latency;     /* ACO's estimate: issue plus stall cycles */
    double throughput;  /* ACO's estimate: busy cycles of one wave (inverse throughput) */
    int vgprs, sgprs;   /* the one-evaluation shader's register demand */
} glint_gpu_counts;

/* SPIR-V as the driver got it (glslang, optimised), per evaluation. */
typedef struct glint_gpu_spirv {
    double instructions;          /* in function bodies */
    double ext_calls;             /* GLSL.std.450 extended instructions */
    char ext_text[160];           /* "Exp2 1, Log2 1" (per evaluation) */
} glint_gpu_spirv;

typedef struct glint_gpu_cost {
    glint_gpu_counts exported;    /* the function glint shader exports */
    glint_gpu_counts bare;        /* the bare formula on a clamped c */
    glint_gpu_spirv spirv_exported, spirv_bare;
    /* the whole --full fragment program: static counts */
    double program_valu, program_instructions;
    int carries_nan;              /* the exported function's NaN rule comes through the formula */
} glint_gpu_cost;

typedef struct glint_gpu_request {
    const glint_model *const *models;
    size_t model_count;
    const int *targets;  /* indices for glint_gpu_target_at */
    size_t target_count;
    int program;         /* also the --full fragment program per model */
    /* --isa: the machine code of models[0]'s exported function, one
     * evaluation, on targets[0] */
    int want_isa;
    /* progress: called from the calling thread (done targets of all) */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_gpu_request;

typedef struct glint_gpu_report {
    size_t model_count, target_count;
    glint_gpu_cost *cost;        /* [model * target_count + target] */
    glint_gpu_cost *reference;   /* [target]: phong, measured always, for the ratios */
    int *targets;                /* as requested */
    unsigned *wave_size;         /* per target: the compute shader's subgroup size */
    char driver[96];             /* "radv, Mesa 22.3.6" */
    int evaluations;             /* per lane in the harness */
    char *isa;                   /* want_isa: the assembly text; else NULL */
} glint_gpu_report;

glint_result glint_gpu_measure(const glint_gpu_request *rq, glint_gpu_report **out,
                               glint_error *err);
void glint_gpu_report_free(glint_gpu_report *r);

/* glint_gpu_measure in a process of its own, beside the caller's work:
 * glint_gpu_measure_start forks it (after fflush(NULL)) and returns;
 * glint_gpu_measure_finish reads its answer, what glint_gpu_measure
 * would have returned. Start it while no other thread runs: the process
 * forks the driver's children, and a fork beside running threads may
 * leave a child waiting for ever on a lock a thread of the parent held.
 * rq's models must live until finish (the request is copied, without its
 * progress, which a process of its own cannot call). Where no process
 * started (no driver: nothing to measure; or no fork), or it gave no
 * whole answer (killed, out of memory), finish measures in turn, as
 * glint_gpu_measure does: no other thread may run then either. finish
 * frees the pending process in any case. */
enum { GLINT_GPU_PENDING_MAX_TARGETS = 64 };
typedef struct glint_gpu_pending {
    long pid; /* 0: none */
    int fd;
    glint_gpu_request rq;
    int targets[GLINT_GPU_PENDING_MAX_TARGETS];
} glint_gpu_pending;
void glint_gpu_measure_start(glint_gpu_pending *p, const glint_gpu_request *rq);
glint_result glint_gpu_measure_finish(glint_gpu_pending *p, glint_gpu_report **out,
                                      glint_error *err);

/* ---- the parts, for the tests ---- */

/* The harness for a lobe function's source (float NAME(float c, float n)
 * and whatever it needs), `evaluations` independent calls per lane:
 * GLSL 4.50 compute source, malloc'ed. */
char *glint_gpu_harness(const char *function_source, const char *function_name,
                        int evaluations);

/* Counts of one assembly listing (ACO's text): vector ALU, of them
 * transcendental, scalar ALU, branches. */
typedef struct glint_gpu_isa_counts {
    int valu, trans, salu, branches;
} glint_gpu_isa_counts;
glint_gpu_isa_counts glint_gpu_count_isa(const char *assembly);

#endif
