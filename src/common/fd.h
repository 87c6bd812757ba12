/* Private: a whole buffer written to or read from a file descriptor (a
 * pipe to or from a child process), through short counts and signals, in
 * one place for the layers that talk to their children. */
#ifndef GLINT_COMMON_FD_H
#define GLINT_COMMON_FD_H

#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <unistd.h>

/* Both loops in one: n bytes from or into b, 0 once done, -1 when the
 * descriptor fails (or, reading, the data ends) first. */
static inline int glint__fd_all(int fd, char *b, size_t n, int writing)
{
    while (n) {
        ssize_t k = writing ? write(fd, b, n) : read(fd, b, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

/* 0 once all n bytes are written; -1 when the descriptor fails first
 * (write does not change the bytes: the cast only serves the one loop). */
static inline int glint__write_all(int fd, const void *p, size_t n)
{
    return glint__fd_all(fd, (char *)(uintptr_t)p, n, 1);
}

/* 0 once all n bytes are read; -1 at the end of the data or a failure
 * first. */
static inline int glint__read_all(int fd, void *p, size_t n)
{
    return glint__fd_all(fd, p, n, 0);
}

#endif
