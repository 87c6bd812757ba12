/* Private to the gpu module: a child process that runs a Mesa Vulkan
 * driver (lavapipe.c, radv.c), so that a driver that fails or aborts takes
 * only the child with it. The loader in the child sees one driver file and
 * Mesa writes nothing to the user's shader cache; the child's stderr goes
 * to a temporary file of its own (the driver's noise, whose last line a
 * message quotes) and its stdout to /dev/null.
 *
 *     static int body(void *ctx) { ...; return 0; }    (the child's exit status)
 *
 *     glint__child c;
 *     const char *env[] = {"RADV_FORCE_FAMILY", "gfx1030", NULL};
 *     if (glint__child_start(&c, driver_file, env, 1, body, &ctx) != 0)
 *         ... no process (-2) or no file for its stderr (-1)
 *     int status = glint__child_wait(&c);
 *     char words[300];
 *     glint__driver_last_line(c.noise, words, sizeof words);
 *     glint__child_close(&c);
 *
 * A caller with several children at once waits for any with waitpid(-1)
 * and finds the one it was by pid. */
#ifndef GLINT_GPU_CHILD_H
#define GLINT_GPU_CHILD_H

#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

/* pid 0 or less: no child. noise: the child's stderr, NULL where no
 * temporary file could be made (the child's stderr is then the parent's). */
typedef struct glint__child {
    pid_t pid;
    FILE *noise;
} glint__child;

/* Forks (after fflush(NULL)) a child that points the Vulkan loader at
 * driver_file (VK_ICD_FILENAMES, VK_DRIVER_FILES), turns Mesa's shader
 * cache off, gives XDG_RUNTIME_DIR a default, sets env's name, value pairs
 * (NULL-terminated; env may be NULL) and then _exits with body(ctx). 0;
 * -1: no temporary file for the child's stderr (only where noise_needed:
 * else the child goes on without one); -2: no process. Nothing is left
 * open after a failure, and c has no child. */
int glint__child_start(glint__child *c, const char *driver_file, const char *const *env,
                       int noise_needed, int (*body)(void *ctx), void *ctx);

/* Waits for c's child (a signal's interruption retried); its status for
 * WIFSIGNALED and the like, 0 where it could not be waited for. */
int glint__child_wait(glint__child *c);

/* Closes c's noise; c has no child after. */
void glint__child_close(glint__child *c);

/* The last line that is not empty of f (a child's noise, the driver's
 * last words), for a message; "" when there is none or f is NULL. */
void glint__driver_last_line(FILE *f, char *buf, size_t size);

#endif
