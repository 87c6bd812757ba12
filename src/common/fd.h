/* Private: a whole buffer written to or read from a file descriptor (a
 * pipe to or from a child process), through short counts and signals, in
 * one place for the layers that talk to their children. */
#ifndef GLINT_COMMON_FD_H
#define GLINT_COMMON_FD_H

#include <errno.h>
#include <stddef.h>
#include <unistd.h>

/* 0 once all n bytes are written; -1 when the descriptor fails first. */
static inline int glint__write_all(int fd, const void *p, size_t n)
{
    const char *b = p;
    while (n) {
        ssize_t k = write(fd, b, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

/* 0 once all n bytes are read; -1 at the end of the data or a failure
 * first. */
static inline int glint__read_all(int fd, void *p, size_t n)
{
    char *b = p;
    while (n) {
        ssize_t k = read(fd, b, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

#endif
