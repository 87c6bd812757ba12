/* Atomic file output: temporary file beside the target, then rename. */
#define _POSIX_C_SOURCE 200809L /* fsync, getpid, strerror_r */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../common/error.h"
#include "atomic.h"

static const char *error_text(int code, char *buf, size_t size)
{
    if (strerror_r(code, buf, size) != 0)
        snprintf(buf, size, "error %d", code);
    return buf;
}

static char *copy(const char *s)
{
    size_t len = strlen(s) + 1;
    char *c = malloc(len);
    if (c)
        memcpy(c, s, len);
    return c;
}

glint_result glint_atomic_open(glint_atomic_file *out, const char *path, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_IO, "no file name given");
    size_t size = strlen(path) + 64;
    out->path = copy(path);
    out->temporary = malloc(size);
    if (!out->path || !out->temporary) {
        free(out->path);
        free(out->temporary);
        memset(out, 0, sizeof *out);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': out of memory", path);
    }
    /* A hidden name in the target's folder, so that rename stays within
     * one file system; O_EXCL makes it ours alone. */
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path + 1) : 0;
    unsigned salt = (unsigned)time(NULL) ^ (unsigned)getpid() * 2654435761u;
    int error = EEXIST;
    for (unsigned attempt = 0; attempt < 100; attempt++) {
        salt = salt * 1103515245u + 12345u + attempt;
        snprintf(out->temporary, size, "%.*s.%s.%ld-%08x.tmp", dir_len, path, path + dir_len,
                 (long)getpid(), salt);
        int fd = open(out->temporary, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            out->file = fdopen(fd, "wb");
            if (out->file)
                return GLINT_OK;
            error = errno;
            close(fd);
            unlink(out->temporary);
            break;
        }
        error = errno;
        if (error != EEXIST)
            break;
    }
    char why[128];
    glint_result r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                                 error_text(error, why, sizeof why));
    free(out->temporary); /* nothing to remove: it was never created */
    free(out->path);
    memset(out, 0, sizeof *out);
    return r;
}

glint_result glint_atomic_commit(glint_atomic_file *out, glint_error *err)
{
    int error = out->error;
    if (!out->file)
        error = error ? error : EBADF;
    if (out->file && ferror(out->file) && !error)
        error = EIO;
    if (out->file && fflush(out->file) != 0 && !error)
        error = errno;
    /* EINVAL/EROFS: a file system without fsync (a pipe, a special file). */
    if (out->file && !error && fsync(fileno(out->file)) != 0 && errno != EINVAL &&
        errno != EROFS)
        error = errno;
    if (out->file && fclose(out->file) != 0 && !error)
        error = errno;
    out->file = NULL;
    if (!error && rename(out->temporary, out->path) != 0)
        error = errno;
    glint_result r = GLINT_OK;
    if (error) {
        char why[128];
        r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", out->path,
                        error_text(error, why, sizeof why));
        unlink(out->temporary);
    }
    free(out->path);
    free(out->temporary);
    out->path = out->temporary = NULL;
    return r;
}

void glint_atomic_abort(glint_atomic_file *out)
{
    if (out->file)
        fclose(out->file);
    if (out->temporary)
        unlink(out->temporary);
    free(out->path);
    free(out->temporary);
    memset(out, 0, sizeof *out);
}
