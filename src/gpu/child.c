/* A child process for a Mesa Vulkan driver (child.h): the fork, the
 * driver's environment and where its output goes, shared by lavapipe.c
 * and radv.c. */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "child.h"

int glint__child_start(glint__child *c, const char *driver_file, const char *const *env,
                       int noise_needed, int (*body)(void *ctx), void *ctx)
{
    c->pid = -1;
    c->noise = tmpfile();
    if (!c->noise && noise_needed)
        return -1;
    /* what is buffered is written once, by the parent, not again by a child */
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        glint__child_close(c);
        return -2;
    }
    if (pid == 0) {
        if (c->noise)
            dup2(fileno(c->noise), STDERR_FILENO);
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0)
            dup2(devnull, STDOUT_FILENO);
        setenv("VK_ICD_FILENAMES", driver_file, 1);
        setenv("VK_DRIVER_FILES", driver_file, 1);
        /* nothing written to the user's shader cache */
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
        if (!getenv("XDG_RUNTIME_DIR"))
            setenv("XDG_RUNTIME_DIR", P_tmpdir, 1);
        for (size_t i = 0; env && env[i] && env[i + 1]; i += 2)
            setenv(env[i], env[i + 1], 1);
        /* the driver's device and instance go with the process */
        _exit(body(ctx));
    }
    c->pid = pid;
    return 0;
}

int glint__child_wait(glint__child *c)
{
    int status = 0;
    while (waitpid(c->pid, &status, 0) < 0 && errno == EINTR)
        ;
    return status;
}

void glint__child_close(glint__child *c)
{
    if (c->noise)
        fclose(c->noise);
    c->noise = NULL;
    c->pid = -1;
}

void glint__driver_last_line(FILE *f, char *buf, size_t size)
{
    buf[0] = '\0';
    if (!f || fseek(f, 0, SEEK_SET) != 0)
        return;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[0] && snprintf(buf, size, "%s", line) < 0)
            buf[0] = '\0';
    }
}
