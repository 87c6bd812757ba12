/* bench.h — speed of the lobe batch functions against the peers people use
 * instead: a streaming multiply over the same arrays (the limit of this
 * access pattern), glibc's powf in a loop, SLEEF's vectorised powf at the
 * widest width this CPU has, and, for the rational models, the printed
 * formula as the plain loop a user writes (naive_levels.inc) at the batch's
 * level. Medians of repeated runs, in one process, reported as ratios; the
 * arrays are GLINT_BENCH_ALIGN-byte aligned.
 */
#ifndef GLINT_BENCH_H
#define GLINT_BENCH_H

#include <stddef.h>

#include "glint/lobe.h"

typedef enum glint_bench_array { GLINT_BENCH_L1 = 0, GLINT_BENCH_MEM } glint_bench_array;

/* The alignment of the benchmark's arrays, in bytes: a cache line, so that
 * no vector of any level straddles two. */
#define GLINT_BENCH_ALIGN 64

typedef struct glint_bench_peers {
    size_t count;          /* floats in the array */
    double stream_geval;   /* 1e9 elements a second */
    double powf_geval;
    double sleef_geval;
    double clamp_geval;      /* the domain clamp alone: load, max, min, store */
    const char *sleef_level; /* "avx512f", "avx2", "sse2", "purec" */
    const char *naive_level; /* the batch's level, glint_simd_name's words */
} glint_bench_peers;

typedef enum glint_bench_variant {
    GLINT_BENCH_EXACT = 0, /* m->batch */
    GLINT_BENCH_FAST       /* m->batch_fast */
} glint_bench_variant;

typedef struct glint_bench_lobe {
    const glint_model *model;
    glint_bench_variant variant;
    glint_bench_array array;
    double geval_per_s; /* 1e9 evaluations a second */
    double vs_stream, vs_powf, vs_sleef_powf;
    /* The naive loop of the model's printed formula (schlick, schlick-mod,
     * schlick2; NaN for the others), timed in turns with this row's form
     * over the same arrays, and geval_per_s over its rate. */
    double naive_geval, vs_naive;
} glint_bench_lobe;

typedef struct glint_bench_latency {
    const glint_model *model; /* NULL: glibc powf itself */
    double ns;                /* per call, in a dependent chain */
} glint_bench_latency;

#define GLINT_BENCH_RENDER_MAX_SIZES 4

typedef struct glint_bench_desc {
    int quick;  /* a run of seconds: smaller memory array, fewer repeats */
    float n;    /* 0: 50 */
    /* the renderer's sizes: none, 1920 x 1080 and 3840 x 2160 */
    size_t render_size_count;
    int render_size[GLINT_BENCH_RENDER_MAX_SIZES][2]; /* width, height */
    /* the lobe part's models: every row of the table but the families,
     * then these (a user's formulas, say) */
    const glint_model *const *extra_models;
    size_t extra_model_count;
    /* the glint binary the command benchmark runs: NULL, this process's */
    const char *exe;
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} glint_bench_desc;

/* The lobe part's models, in order (at most `cap` written; out may be
 * NULL with cap 0); returns how many there are, at most
 * GLINT_BENCH_MAX_MODELS (the others are not timed). */
#define GLINT_BENCH_MAX_MODELS 128
size_t glint_bench_models(const glint_bench_desc *desc, const glint_model **out, size_t cap);
/* Rows of lobe[]: per array, per model its exact form, then its fast one
 * if it has fast kernels. */
size_t glint_bench_lobe_rows(const glint_bench_desc *desc);

/* Fills peers[2] (L1, memory), lobe[glint_bench_lobe_rows(desc)] and
 * latency[glint_bench_models(desc) + 1] (the last: glibc powf). Returns 0,
 * or -1 when the arrays cannot be allocated. */
int glint_bench_run(const glint_bench_desc *desc, glint_bench_peers peers[2],
                    glint_bench_lobe *lobe, glint_bench_latency *latency);

/* ---- the renderer against llvmpipe ---- */

#include "render.h"

#define GLINT_BENCH_RENDER_SCENES 3
/* "teapot", "sphere-1m" (the built-in sphere at 1000 segments and 501 rings:
 * 1 M triangles), "chart" */
extern const char *const glint_bench_render_scenes[GLINT_BENCH_RENDER_SCENES];

typedef struct glint_bench_render {
    const char *scene;
    int width, height;
    size_t triangles;
    double glint_ms;    /* median frame, a kept glint_renderer, every core */
    double glint_first_ms; /* the first frame of a fresh renderer (its arrays' pages too) */
    double llvmpipe_ms; /* median frame, mesh and program resident; NaN without the peer */
    double speedup;     /* llvmpipe_ms / glint_ms */
    double psnr_db;     /* between the two images, over the pixels both cover */
    int have_llvmpipe;
    /* glint's frame to a PNG in memory, as glint render does before its
     * file write, each on every core (medians; NaN in the scaling rows): */
    double srgb_ms;   /* linear floats to 8-bit sRGB */
    double png_ms;    /* those bytes to a PNG (filter, deflate, chunks) */
    size_t png_bytes; /* the PNG's size */
} glint_bench_render;

/* A built-in scene, or "sphere-1m" (glint render takes this name too). */
glint_result glint_bench_scene(const char *name, glint_mesh *mesh, glint_error *err);
/* 1 if glint_bench_scene builds name. */
int glint_bench_scene_exists(const char *name);

/* How many rows glint_bench_render_run fills: a scene a size (1920 x 1080
 * and 3840 x 2160 unless the desc names sizes). */
size_t glint_bench_render_rows(const glint_bench_desc *desc);
/* Each scene of glint_bench_render_scenes at each of the desc's sizes
 * (rows size by size, scenes in order within a size), schlick-mod at n =
 * 50 with the default camera and light, no file output: glint's frame time
 * and llvmpipe's (OpenGL 4.5 core through OSMesa, the shaders glint shader
 * --full emits), the PSNR between their images, and the time to make the
 * PNG of glint's frame. Progress counts rows. */
glint_result glint_bench_render_run(const glint_bench_desc *desc, glint_bench_render *rows,
                                    glint_error *err);

/* How the frame time grows: the teapot at 2/3, 1 and 2 times the size (the
 * desc's first, else 1920 x 1080: 1280 x 720, 1920 x 1080, 3840 x 2160),
 * then the built-in uv sphere at the size with 16 128, 254 976, 1 M and
 * 4 M triangles (128 x 64, 512 x 250, 1000 x 501 and 2000 x 1001 segments x
 * rings; --quick stops at 255 k), scene "uv-sphere"; glint and
 * llvmpipe as in glint_bench_render_run, without the PNG. Progress counts
 * rows. */
#define GLINT_BENCH_SCALING_RESOLUTION_ROWS 3
#define GLINT_BENCH_SCALING_TRIANGLE_ROWS 4
size_t glint_bench_scaling_rows(const glint_bench_desc *desc);
glint_result glint_bench_scaling_run(const glint_bench_desc *desc, glint_bench_render *rows,
                                     glint_error *err);
/* The bench modules' own: one row of the mesh at w x h, glint's frame
 * times and, as parts asks, the PNG's (srgb_ms, png_ms, png_bytes) and
 * llvmpipe's with the PSNR (their fields stay NaN otherwise). */
#define GLINT__BENCH_PNG 1u
#define GLINT__BENCH_PEER 2u
glint_result glint__bench_row(const char *scene, const glint_mesh *mesh, int w, int h,
                              int frames, unsigned parts, glint_bench_render *row,
                              glint_error *err);
/* The desc's sizes into size[GLINT_BENCH_RENDER_MAX_SIZES], or the
 * default two; returns how many. */
size_t glint__bench_render_sizes(const glint_bench_desc *desc, int size[][2]);
/* w x h times num / den, each side clamped to 1 .. GLINT_RENDER_MAX_SIZE. */
void glint__bench_scale_size(int w, int h, int num, int den, int size[2]);

/* ---- the whole command, as a user runs it once ---- */

/* The target: a command at most this many times the sum of its parts. */
#define GLINT_BENCH_COMMAND_TARGET 1.5

typedef struct glint_bench_command {
    const char *scene;
    int width, height;
    size_t triangles;
    int runs; /* child processes of each kind */
    /* `glint render SCENE -m schlick-mod -n 50 --size WxH -o DIR/out.png`,
     * a new process each run (posix_spawn to wait4): wall time, median and
     * least, and the largest peak resident size (ru_maxrss) */
    double command_ms, command_min_ms, command_rss_mb;
    /* `glint --version` the same way: a process that starts and exits */
    double startup_ms, startup_rss_mb;
    /* in this process, as glint_bench_render_run measures them (a kept
     * renderer's median frame, the sRGB bytes, the PNG in memory); NaN in
     * the resolution rows, which time the command alone */
    double frame_ms, srgb_ms, png_ms;
    double sum_ms; /* startup_ms + frame_ms + srgb_ms + png_ms */
    /* not in the sum, what the command pays besides (NaN as frame_ms):
     * building the scene's mesh once, and a fresh renderer's first frame
     * (its arrays' pages too) */
    double scene_ms, first_frame_ms;
    double ratio;  /* command_ms / sum_ms */
    int within;    /* ratio <= GLINT_BENCH_COMMAND_TARGET */
} glint_bench_command;

/* How many rows glint_bench_command_run fills: a scene a size, as
 * glint_bench_render_rows. */
size_t glint_bench_command_rows(const glint_bench_desc *desc);
/* Each scene of glint_bench_render_scenes at each of the desc's sizes
 * (rows as glint_bench_render_run's): the command and the start-up, each
 * run 5 times (3 with quick) as child processes of desc->exe (NULL: this
 * process's own binary, /proc/self/exe) writing into a fresh temporary
 * folder that is removed after; then, in this process, the frame, sRGB and
 * PNG times. Every child runs before the in-process work, so that the
 * children's peak resident size, which Linux takes at exec as at least the
 * spawning process's resident size, starts from a small process (so run
 * it, and the resolution rows, before other in-process work). Progress
 * counts each row twice: its children, then its in-process part. */
glint_result glint_bench_command_run(const glint_bench_desc *desc, glint_bench_command *rows,
                                     glint_error *err);
/* The command against resolution: the teapot at 2/3, 1, 2 and 4 times the
 * desc's first size (else 1920 x 1080: 1280 x 720 up to 7680 x 4320), the
 * command and the start-up alone (frame_ms, srgb_ms, png_ms, sum_ms and
 * ratio NaN). Progress counts rows. */
#define GLINT_BENCH_COMMAND_RESOLUTION_ROWS 4
glint_result glint_bench_command_resolution_run(const glint_bench_desc *desc,
                                                glint_bench_command *rows, glint_error *err);

/* 1 when this build has the OpenGL peer. */
int glint_bench_have_llvmpipe(void);

/* "AMD EPYC 9R14, 2 cores" from /proc/cpuinfo and the online cores. */
void glint_bench_machine(char *buf, size_t size);

#endif
