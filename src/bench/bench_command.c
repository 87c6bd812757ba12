/* The whole command, as a user runs it once: glint render in a new process
 * against the sum of its parts (a process's start-up, a kept renderer's
 * frame, the sRGB bytes, the PNG), all measured in the same run. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* wait4 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../common/error.h"
#include "bench.h"
#include "timing.h"

extern char **environ;

/* Where the children run: the binary, and a fresh folder for their files. */
typedef struct command_env {
    char exe[4096];
    char dir[4096];
    char png[4200]; /* dir/out.png */
    char log[4200]; /* dir/stderr.txt: a failed child's message */
} command_env;

static glint_result env_open(const glint_bench_desc *desc, command_env *e, glint_error *err)
{
    memset(e, 0, sizeof *e);
    if (desc->exe) {
        snprintf(e->exe, sizeof e->exe, "%s", desc->exe);
    } else {
        ssize_t n = readlink("/proc/self/exe", e->exe, sizeof e->exe - 1);
        if (n <= 0)
            return glint__fail(err, GLINT_ERR_IO, "/proc/self/exe: %s", strerror(errno));
        e->exe[n] = '\0';
    }
    const char *tmp = getenv("TMPDIR");
    tmp = tmp && *tmp ? tmp : "/tmp";
    snprintf(e->dir, sizeof e->dir, "%s/glint-bench-XXXXXX", tmp);
    if (!mkdtemp(e->dir))
        return glint__fail(err, GLINT_ERR_IO, "cannot make a temporary folder in %s (TMPDIR): %s",
                           tmp, strerror(errno));
    snprintf(e->png, sizeof e->png, "%s/out.png", e->dir);
    snprintf(e->log, sizeof e->log, "%s/stderr.txt", e->dir);
    return GLINT_OK;
}

/* The folder and what the children left in it. */
static void env_close(command_env *e)
{
    unlink(e->png);
    unlink(e->log);
    rmdir(e->dir);
}

/* One child: argv[0] replaced by the binary, stdin and stdout /dev/null,
 * stderr the log. Its wall time from before the spawn to after wait4, and
 * its peak resident size; a failed start or a non-zero exit is an error
 * with the child's first line of stderr. posix_spawn (a vfork, not a copy
 * of this process's pages) keeps the spawn's cost from growing with the
 * spawning process. */
static glint_result run_child(const command_env *e, char **argv, double *ms, double *rss_mb,
                              glint_error *err)
{
    posix_spawn_file_actions_t fa;
    if (posix_spawn_file_actions_init(&fa) != 0)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, e->log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    argv[0] = (char *)e->exe;
    pid_t pid;
    double t0 = now();
    int rc = posix_spawn(&pid, e->exe, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return glint__fail(err, GLINT_ERR_IO, "cannot run %s: %s", e->exe, strerror(rc));
    int status;
    struct rusage ru;
    pid_t got;
    while ((got = wait4(pid, &status, 0, &ru)) < 0 && errno == EINTR)
        ;
    double t1 = now();
    if (got < 0)
        return glint__fail(err, GLINT_ERR_IO, "waiting for %s: %s", e->exe, strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        char line[256] = "";
        FILE *f = fopen(e->log, "r");
        if (f) {
            if (!fgets(line, sizeof line, f))
                line[0] = '\0';
            fclose(f);
        }
        line[strcspn(line, "\n")] = '\0';
        return glint__fail(err, GLINT_ERR_IO, "'glint %s %s' %s %d: %s", argv[1],
                           argv[2] ? argv[2] : "",
                           WIFEXITED(status) ? "exited with status" : "was killed by signal",
                           WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status), line);
    }
    *ms = 1e3 * (t1 - t0);
    *rss_mb = (double)ru.ru_maxrss / 1024.0; /* KiB on Linux */
    return GLINT_OK;
}

/* The row's children: the command and the start-up in turns (both under
 * the same load), runs times each. */
static glint_result time_children(const command_env *e, int runs, glint_bench_command *row,
                                  glint_error *err)
{
    char size[32];
    snprintf(size, sizeof size, "%dx%d", row->width, row->height);
    char *render[] = {NULL,    "render",       (char *)row->scene, "-m",
                      "schlick-mod", "-n",     "50",               "--size",
                      size,    "-o",           (char *)e->png,     NULL};
    char *version[] = {NULL, "--version", NULL};
    double command[16], startup[16];
    row->runs = runs;
    row->command_rss_mb = row->startup_rss_mb = 0.0;
    for (int k = 0; k < runs; k++) {
        double rss;
        glint_result r = run_child(e, version, &startup[k], &rss, err);
        if (r != GLINT_OK)
            return r;
        row->startup_rss_mb = rss > row->startup_rss_mb ? rss : row->startup_rss_mb;
        unlink(e->png); /* each run writes a new file, as the first one does */
        if ((r = run_child(e, render, &command[k], &rss, err)) != GLINT_OK)
            return r;
        row->command_rss_mb = rss > row->command_rss_mb ? rss : row->command_rss_mb;
    }
    row->startup_ms = median(startup, (size_t)runs);
    row->command_ms = median(command, (size_t)runs); /* sorted: the least first */
    row->command_min_ms = command[0];
    return GLINT_OK;
}

static void row_init(glint_bench_command *row, const char *scene, int w, int h)
{
    memset(row, 0, sizeof *row);
    row->scene = scene;
    row->width = w;
    row->height = h;
    row->frame_ms = row->srgb_ms = row->png_ms = row->sum_ms = row->ratio = NAN;
    row->scene_ms = row->first_frame_ms = NAN;
}

static int child_runs(const glint_bench_desc *desc)
{
    return desc->quick ? 3 : 5;
}

size_t glint_bench_command_rows(const glint_bench_desc *desc)
{
    return glint_bench_render_rows(desc);
}

/* Each row's children, rows in order, progress after each. */
static glint_result run_rows_children(const glint_bench_desc *desc, glint_bench_command *rows,
                                      size_t count, size_t total, glint_error *err)
{
    command_env e;
    glint_result r = env_open(desc, &e, err);
    if (r != GLINT_OK)
        return r;
    for (size_t i = 0; i < count && r == GLINT_OK; i++) {
        r = time_children(&e, child_runs(desc), &rows[i], err);
        if (r == GLINT_OK && desc->progress)
            desc->progress(i + 1, total, desc->progress_ctx);
    }
    env_close(&e);
    return r;
}

glint_result glint_bench_command_run(const glint_bench_desc *desc, glint_bench_command *rows,
                                     glint_error *err)
{
    int size[GLINT_BENCH_RENDER_MAX_SIZES][2];
    size_t sizes = glint__bench_render_sizes(desc, size),
           count = sizes * GLINT_BENCH_RENDER_SCENES;
    for (size_t z = 0; z < sizes; z++)
        for (size_t s = 0; s < GLINT_BENCH_RENDER_SCENES; s++)
            row_init(&rows[z * GLINT_BENCH_RENDER_SCENES + s], glint_bench_render_scenes[s],
                     size[z][0], size[z][1]);
    glint_result r = run_rows_children(desc, rows, count, 2 * count, err);
    /* then in this process: the meshes first, each on pages new to the
     * process as the command's are (a mesh built after a frame was freed
     * would reuse its pages), then the rows as glint_bench_render_run
     * times them, without the peer */
    glint_mesh mesh[GLINT_BENCH_RENDER_SCENES] = {{0}};
    double scene_ms[GLINT_BENCH_RENDER_SCENES];
    for (size_t s = 0; s < GLINT_BENCH_RENDER_SCENES && r == GLINT_OK; s++) {
        double t0 = now();
        r = glint_bench_scene(glint_bench_render_scenes[s], &mesh[s], err);
        scene_ms[s] = 1e3 * (now() - t0);
    }
    int frames = desc->quick ? 3 : 7;
    for (size_t i = 0; i < count && r == GLINT_OK; i++) {
        glint_bench_command *row = &rows[i];
        size_t s = i % GLINT_BENCH_RENDER_SCENES;
        glint_bench_render in;
        r = glint__bench_row(row->scene, &mesh[s], row->width, row->height, frames,
                             GLINT__BENCH_PNG, &in, err);
        if (r != GLINT_OK)
            break;
        row->triangles = in.triangles;
        row->scene_ms = scene_ms[s];
        row->first_frame_ms = in.glint_first_ms;
        row->frame_ms = in.glint_ms;
        row->srgb_ms = in.srgb_ms;
        row->png_ms = in.png_ms;
        row->sum_ms = row->startup_ms + row->frame_ms + row->srgb_ms + row->png_ms;
        row->ratio = row->command_ms / row->sum_ms;
        row->within = row->ratio <= GLINT_BENCH_COMMAND_TARGET;
        if (desc->progress)
            desc->progress(count + i + 1, 2 * count, desc->progress_ctx);
    }
    for (size_t s = 0; s < GLINT_BENCH_RENDER_SCENES; s++)
        glint_mesh_free(&mesh[s]);
    return r;
}

glint_result glint_bench_command_resolution_run(const glint_bench_desc *desc,
                                                glint_bench_command *rows, glint_error *err)
{
    int w = 1920, h = 1080;
    if (desc->render_size_count > 0)
        w = desc->render_size[0][0], h = desc->render_size[0][1];
    static const int num[GLINT_BENCH_COMMAND_RESOLUTION_ROWS] = {2, 1, 2, 4},
                     den[GLINT_BENCH_COMMAND_RESOLUTION_ROWS] = {3, 1, 1, 1};
    for (int k = 0; k < GLINT_BENCH_COMMAND_RESOLUTION_ROWS; k++) {
        int s[2];
        glint__bench_scale_size(w, h, num[k], den[k], s);
        row_init(&rows[k], "teapot", s[0], s[1]);
    }
    glint_result r = run_rows_children(desc, rows, GLINT_BENCH_COMMAND_RESOLUTION_ROWS,
                                       GLINT_BENCH_COMMAND_RESOLUTION_ROWS, err);
    glint_mesh mesh; /* after the children: its triangle count */
    if (r == GLINT_OK && (r = glint_bench_scene("teapot", &mesh, err)) == GLINT_OK) {
        for (int k = 0; k < GLINT_BENCH_COMMAND_RESOLUTION_ROWS; k++)
            rows[k].triangles = mesh.triangle_count;
        glint_mesh_free(&mesh);
    }
    return r;
}
