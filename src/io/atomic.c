/* Atomic file output: temporary file beside the target, then rename; the
 * registry of live temporaries that a signal removes. */
#define _POSIX_C_SOURCE 200809L /* fsync, getpid, kill, strerror_r, openat, strndup */
#define _DEFAULT_SOURCE         /* syscall (getdents64), DT_DIR */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/syscall.h>
#endif

#include "../common/error.h"
#include "atomic.h"

#ifndef NAME_MAX
#define NAME_MAX 255
#endif
#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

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

/* ---- the registry and the signal handler ----
 *
 * The handler may run on any thread while others go on, so the registry
 * is fixed storage with one atomic state per slot (lock-free atomics are
 * safe in a handler; malloc and locks are not): a slot's path is written
 * while the slot is CLAIMED, which the handler skips, and the handler
 * takes a LIVE slot for itself (TAKEN) before reading it, so that nobody
 * rewrites the path under it. `gate` counts the group commits under way
 * (-1: the process is dying): a signal during one is left pending in
 * `pending_signal`, and the last commit out finishes the job. */

enum { SLOT_FREE, SLOT_CLAIMED, SLOT_FILE, SLOT_DIR, SLOT_TAKEN };

static char slot_path[GLINT_ATOMIC_REGISTRY_SIZE][PATH_MAX];
static atomic_int slot_state[GLINT_ATOMIC_REGISTRY_SIZE];
static atomic_int gate;
static atomic_int pending_signal;

static const int handled_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
#define HANDLED_COUNT (sizeof handled_signals / sizeof handled_signals[0])

int glint_atomic_register(const char *path, int is_dir)
{
    size_t len = strlen(path);
    if (len >= PATH_MAX)
        return -1;
    for (int i = 0; i < GLINT_ATOMIC_REGISTRY_SIZE; i++) {
        int expected = SLOT_FREE;
        if (!atomic_compare_exchange_strong(&slot_state[i], &expected, SLOT_CLAIMED))
            continue;
        memcpy(slot_path[i], path, len + 1);
        atomic_store(&slot_state[i], is_dir ? SLOT_DIR : SLOT_FILE);
        return i;
    }
    return -1;
}

void glint_atomic_unregister(int handle)
{
    if (handle < 0 || handle >= GLINT_ATOMIC_REGISTRY_SIZE)
        return;
    /* a slot the handler has taken stays taken: the process is dying */
    int expected = SLOT_FILE;
    if (!atomic_compare_exchange_strong(&slot_state[handle], &expected, SLOT_FREE)) {
        expected = SLOT_DIR;
        atomic_compare_exchange_strong(&slot_state[handle], &expected, SLOT_FREE);
    }
}

#if defined(__linux__)
/* getdents64's record; opendir and readdir allocate, so a handler cannot
 * use them, while the system call beneath them is safe anywhere. */
struct dirent_record {
    uint64_t ino;
    int64_t off;
    unsigned short reclen;
    unsigned char type;
    char name[];
};
#endif

enum { TREE_MAX_DEPTH = 16 };

/* Removes parent_fd/name, a folder, with what is in it: only openat,
 * getdents64, unlinkat and close, which a signal handler may call. The
 * buffers are on the stack (2 KiB a level), so that two threads may remove
 * trees at once. Entries are unlinked as they are read; a pass that
 * removed something is followed by another from the start, until a pass
 * finds the folder empty. */
static int remove_tree_at(int parent_fd, const char *name, int depth)
{
    if (unlinkat(parent_fd, name, AT_REMOVEDIR) == 0)
        return 0;
    if (errno != ENOTEMPTY && errno != EEXIST)
        return -1;
#if defined(__linux__)
    if (depth >= TREE_MAX_DEPTH) {
        errno = ELOOP;
        return -1;
    }
    int fd = openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return -1;
    _Alignas(8) char buf[2048];
    for (int pass = 0; pass < 64; pass++) {
        int removed = 0;
        if (lseek(fd, 0, SEEK_SET) != 0)
            break;
        for (;;) {
            long got = syscall(SYS_getdents64, fd, buf, sizeof buf);
            if (got <= 0)
                break;
            for (long at = 0; at < got;) {
                const struct dirent_record *e = (const struct dirent_record *)(void *)(buf + at);
                at += e->reclen;
                if (e->name[0] == '.' &&
                    (e->name[1] == '\0' || (e->name[1] == '.' && e->name[2] == '\0')))
                    continue;
                int gone = e->type != DT_DIR && unlinkat(fd, e->name, 0) == 0;
                if (!gone && (e->type == DT_DIR || errno == EISDIR || errno == EPERM))
                    gone = remove_tree_at(fd, e->name, depth + 1) == 0;
                removed += gone;
            }
        }
        if (!removed)
            break;
    }
    close(fd);
    return unlinkat(parent_fd, name, AT_REMOVEDIR);
#else
    (void)depth;
    return -1; /* without a handler-safe directory listing, only an empty folder goes */
#endif
}

int glint_atomic_remove_tree(const char *path)
{
    return remove_tree_at(AT_FDCWD, path, 0);
}

static void remove_registered(void)
{
    for (int i = 0; i < GLINT_ATOMIC_REGISTRY_SIZE; i++) {
        int state = atomic_load(&slot_state[i]);
        if ((state != SLOT_FILE && state != SLOT_DIR) ||
            !atomic_compare_exchange_strong(&slot_state[i], &state, SLOT_TAKEN))
            continue;
        if (state == SLOT_FILE)
            unlink(slot_path[i]);
        else
            remove_tree_at(AT_FDCWD, slot_path[i], 0);
    }
}

/* The signal's default action, now: the process ends as if glint had not
 * caught it (the exit status a shell sees is the same). */
static void die_of(int sig)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = SIG_DFL;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, NULL);
    raise(sig);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, sig);
    pthread_sigmask(SIG_UNBLOCK, &set, NULL); /* in a handler: delivered here */
    _exit(128 + sig);
}

static void on_signal(int sig)
{
    int saved = errno;
    atomic_store(&pending_signal, sig);
    int g = atomic_load(&gate);
    while (g == 0 && !atomic_compare_exchange_weak(&gate, &g, -1)) {
    }
    if (g == 0) {
        remove_registered();
        die_of(sig);
    }
    /* g > 0: a group commit finishes, then dies; g < 0: already dying */
    errno = saved;
}

void glint_atomic_handle_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < HANDLED_COUNT; i++)
        sigaddset(&sa.sa_mask, handled_signals[i]);
    for (size_t i = 0; i < HANDLED_COUNT; i++) {
        struct sigaction old;
        if (sigaction(handled_signals[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;
        sigaction(handled_signals[i], &sa, NULL);
    }
}

/* Stops signals from acting until gate_leave: 0, or -1 when the process
 * is already dying (another thread is removing the temporaries). */
static int gate_enter(void)
{
    int g = atomic_load(&gate);
    do {
        if (g < 0)
            return -1;
    } while (!atomic_compare_exchange_weak(&gate, &g, g + 1));
    return 0;
}

static void gate_leave(void)
{
    if (atomic_fetch_sub(&gate, 1) != 1)
        return;
    int sig = atomic_load(&pending_signal);
    int zero = 0;
    if (sig && atomic_compare_exchange_strong(&gate, &zero, -1)) {
        remove_registered();
        die_of(sig);
    }
}

/* Another thread is removing the temporaries and the process is about to
 * die of a signal: wait for it, creating nothing more. */
static void wait_for_death(void)
{
    for (;;)
        pause();
}

/* ---- temporary names ---- */

/* ".NAME.PID-XXXXXXXX.tmp" in path's folder; NAME is cut (at a UTF-8
 * character boundary) so that the whole fits in NAME_MAX bytes: the pid
 * and the random part keep it unique, O_EXCL makes it ours. */
static void temporary_name(const char *path, unsigned salt, char *out, size_t size)
{
    const char *slash = strrchr(path, '/');
    size_t dir_len = slash ? (size_t)(slash - path + 1) : 0;
    const char *name = path + dir_len;
    char tail[48];
    int tail_len = snprintf(tail, sizeof tail, ".%ld-%08x.tmp", (long)getpid(), salt);
    size_t keep = strlen(name);
    size_t room = NAME_MAX - 1 - (size_t)tail_len; /* the leading dot */
    if (keep > room) {
        keep = room;
        while (keep > 0 && ((unsigned char)name[keep] & 0xC0) == 0x80)
            keep--;
    }
    snprintf(out, size, "%.*s.%.*s%s", (int)dir_len, path, (int)keep, name, tail);
}

static unsigned next_salt(void)
{
    static atomic_uint counter;
    unsigned c = atomic_fetch_add(&counter, 1u);
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    unsigned x = (unsigned)ts.tv_nsec ^ (unsigned)ts.tv_sec * 2654435761u ^
                 (unsigned)getpid() * 40503u ^ c * 0x9E3779B9u;
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    return x;
}

/* The PID of the temporary name[0..len) of the target `base` (".BASE.PID-
 * XXXXXXXX.tmp", BASE possibly cut as temporary_name cuts it), or 0. */
static long temporary_pid(const char *name, size_t len, const char *base)
{
    if (len < 16 || name[0] != '.' || memcmp(name + len - 4, ".tmp", 4) != 0)
        return 0;
    size_t hex = len - 12;
    if (strspn(name + hex, "0123456789abcdef") < 8 || name[hex - 1] != '-')
        return 0;
    size_t digits = hex - 1;
    while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9')
        digits--;
    if (digits == hex - 1 || digits < 3 || name[digits - 1] != '.' || hex - 1 - digits > 9)
        return 0;
    size_t kept = digits - 2; /* BASE's bytes */
    size_t base_len = strlen(base);
    if (kept == 0 || kept > base_len || memcmp(name + 1, base, kept) != 0 ||
        (kept < base_len && len < NAME_MAX - 1)) /* cut only where the whole did not fit */
        return 0;
    return strtol(name + digits, NULL, 10);
}

/* Removes the temporaries of path (files and folders) that a process
 * killed outright (SIGKILL, out of memory) could not remove: those whose
 * PID no longer runs. A running process's, and this one's, are left. */
static void remove_stale(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char *dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path)) : strdup(".");
    DIR *d = dir ? opendir(dir) : NULL;
    if (!d) {
        free(dir);
        return;
    }
    long self = (long)getpid();
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        long pid = temporary_pid(e->d_name, strlen(e->d_name), base);
        if (pid <= 0 || pid == self || pid > INT_MAX || kill((pid_t)pid, 0) == 0 ||
            errno != ESRCH)
            continue;
        if (unlinkat(dirfd(d), e->d_name, 0) != 0 && (errno == EISDIR || errno == EPERM))
            remove_tree_at(dirfd(d), e->d_name, 0);
    }
    closedir(d);
    free(dir);
}

/* Creates a fresh temporary for path (a file, or with is_dir a folder),
 * registered. Returns the descriptor (files) or 0 (folders), or -1 with
 * errno set. */
static int create_temporary(const char *path, int is_dir, char **name_out, int *slot_out)
{
    size_t size = strlen(path) + NAME_MAX + 2;
    char *name = malloc(size);
    if (!name) {
        errno = ENOMEM;
        return -1;
    }
    int error = EEXIST;
    for (unsigned attempt = 0; attempt < 100; attempt++) {
        temporary_name(path, next_salt(), name, size);
        /* registered before it exists, so that no moment leaves it unregistered */
        int slot = glint_atomic_register(name, is_dir);
        if (slot < 0) {
            error = strlen(name) >= PATH_MAX ? ENAMETOOLONG : EMFILE;
            break;
        }
        int fd = is_dir ? mkdir(name, 0777)
                        : open(name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            if (atomic_load(&gate) < 0) {
                /* a signal's cleanup may have missed it */
                if (is_dir)
                    rmdir(name);
                else
                    unlink(name);
                wait_for_death();
            }
            *name_out = name;
            *slot_out = slot;
            return fd;
        }
        error = errno;
        glint_atomic_unregister(slot);
        if (error != EEXIST)
            break;
    }
    free(name);
    errno = error;
    return -1;
}

/* ---- files ---- */

static _Thread_local glint_atomic_group *current_group;

static glint_result open_file(glint_atomic_file *out, const char *path, glint_error *err)
{
    memset(out, 0, sizeof *out);
    out->slot = -1;
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_IO, "no file name given");
    out->path = copy(path);
    if (!out->path)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
    remove_stale(path);
    int fd = create_temporary(path, 0, &out->temporary, &out->slot);
    int error = errno;
    if (fd >= 0) {
        out->file = fdopen(fd, "wb");
        if (out->file)
            return GLINT_OK;
        error = errno;
        close(fd);
        unlink(out->temporary);
        glint_atomic_unregister(out->slot);
        free(out->temporary);
    }
    char why[128];
    glint_result r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                                 error == EMFILE ? "too many files being written at once"
                                                 : error_text(error, why, sizeof why));
    free(out->path);
    memset(out, 0, sizeof *out);
    out->slot = -1;
    return r;
}

glint_result glint_atomic_open(glint_atomic_file *out, const char *path, glint_error *err)
{
    glint_atomic_group *g = current_group;
    if (g && g->count == GLINT_ATOMIC_GROUP_MAX) {
        g->failed = 1;
        memset(out, 0, sizeof *out);
        out->slot = -1;
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': more than %d files in one group",
                           path ? path : "", GLINT_ATOMIC_GROUP_MAX);
    }
    glint_result r = open_file(out, path, err);
    if (g && r != GLINT_OK)
        g->failed = 1;
    if (r == GLINT_OK)
        out->group = g;
    return r;
}

static void forget(glint_atomic_file *out)
{
    free(out->path);
    free(out->temporary);
    memset(out, 0, sizeof *out);
    out->slot = -1;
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
    glint_atomic_group *g = out->group;
    if (!error && g) {
        /* the group renames it, with the others */
        g->member[g->count].path = out->path;
        g->member[g->count].temporary = out->temporary;
        g->member[g->count].slot = out->slot;
        g->count++;
        memset(out, 0, sizeof *out);
        out->slot = -1;
        return GLINT_OK;
    }
    if (!error && rename(out->temporary, out->path) != 0)
        error = errno;
    glint_result r = GLINT_OK;
    if (error) {
        char why[128];
        r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", out->path,
                        error_text(error, why, sizeof why));
        if (out->temporary)
            unlink(out->temporary);
        if (g)
            g->failed = 1;
    }
    glint_atomic_unregister(out->slot);
    forget(out);
    return r;
}

void glint_atomic_abort(glint_atomic_file *out)
{
    if (out->file)
        fclose(out->file);
    if (out->temporary)
        unlink(out->temporary);
    if (out->group)
        out->group->failed = 1;
    glint_atomic_unregister(out->slot);
    forget(out);
}

glint_result glint_atomic_check(const char *path, glint_error *err)
{
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_IO, "no file name given");
    struct stat st;
    char why[128];
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                           error_text(EISDIR, why, sizeof why));
    glint_atomic_file probe;
    glint_result r = open_file(&probe, path, err);
    if (r == GLINT_OK)
        glint_atomic_abort(&probe);
    return r;
}

/* ---- groups ---- */

void glint_atomic_group_begin(glint_atomic_group *g)
{
    memset(g, 0, sizeof *g);
    g->outer = current_group;
    current_group = g;
}

static void group_end(glint_atomic_group *g)
{
    /* groups end in the order they began */
    if (current_group == g)
        current_group = g->outer;
    for (size_t i = 0; i < g->count; i++) {
        glint_atomic_unregister(g->member[i].slot);
        free(g->member[i].path);
        free(g->member[i].temporary);
    }
    g->count = 0;
}

void glint_atomic_group_abort(glint_atomic_group *g)
{
    for (size_t i = 0; i < g->count; i++)
        unlink(g->member[i].temporary);
    group_end(g);
}

/* A hidden hard link to an existing target, so that it can be put back;
 * NULL when there is none (no target, or no hard links here). */
static char *keep_old(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return NULL;
    size_t size = strlen(path) + NAME_MAX + 2;
    char *name = malloc(size);
    if (!name)
        return NULL;
    for (int attempt = 0; attempt < 100; attempt++) {
        temporary_name(path, next_salt(), name, size);
        if (link(path, name) == 0)
            return name;
        if (errno != EEXIST)
            break;
    }
    free(name);
    return NULL;
}

glint_result glint_atomic_group_commit(glint_atomic_group *g, glint_error *err)
{
    if (g->failed) {
        glint_atomic_group_abort(g);
        return glint__fail(err, GLINT_ERR_IO, "an output failed: nothing was written");
    }
    if (gate_enter() != 0)
        wait_for_death();
    char *old[GLINT_ATOMIC_GROUP_MAX] = {0};
    int existed[GLINT_ATOMIC_GROUP_MAX] = {0};
    size_t done = 0;
    int error = 0;
    for (size_t i = 0; i < g->count; i++) {
        struct stat st;
        existed[i] = lstat(g->member[i].path, &st) == 0;
        old[i] = existed[i] ? keep_old(g->member[i].path) : NULL;
    }
    for (; done < g->count; done++)
        if (rename(g->member[done].temporary, g->member[done].path) != 0) {
            error = errno;
            break;
        }
    int lost = 0;
    if (error)
        for (size_t i = 0; i < done; i++) {
            if (old[i])
                lost |= rename(old[i], g->member[i].path) != 0;
            else if (!existed[i])
                lost |= unlink(g->member[i].path) != 0;
            else
                lost = 1; /* replaced, and no link to put back */
        }
    for (size_t i = 0; i < g->count; i++) {
        if (old[i]) {
            unlink(old[i]); /* gone already when it was put back */
            free(old[i]);
        }
        if (error && i >= done)
            unlink(g->member[i].temporary);
    }
    glint_result r = GLINT_OK;
    if (error) {
        char why[128];
        r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s%s", g->member[done].path,
                        error_text(error, why, sizeof why),
                        lost ? " (and an output already replaced could not be put back)" : "");
    }
    group_end(g);
    gate_leave();
    return r;
}

/* ---- folders ---- */

int (*glint__atomic_dir_rename)(const char *from, const char *to) = rename;

glint_result glint_atomic_dir_open(glint_atomic_dir *d, const char *path, glint_error *err)
{
    memset(d, 0, sizeof *d);
    d->slot = -1;
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_IO, "no folder name given");
    /* "out/" names the folder "out" */
    size_t len = strlen(path);
    while (len > 1 && path[len - 1] == '/')
        len--;
    d->path = malloc(len + 1);
    if (!d->path)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
    memcpy(d->path, path, len);
    d->path[len] = '\0';
    remove_stale(d->path);
    if (create_temporary(d->path, 1, &d->temporary, &d->slot) < 0) {
        int error = errno;
        char why[128];
        glint_result r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                                     error == EMFILE ? "too many files being written at once"
                                                     : error_text(error, why, sizeof why));
        free(d->path);
        memset(d, 0, sizeof *d);
        d->slot = -1;
        return r;
    }
    return GLINT_OK;
}

static void dir_forget(glint_atomic_dir *d)
{
    glint_atomic_unregister(d->slot);
    free(d->path);
    free(d->temporary);
    memset(d, 0, sizeof *d);
    d->slot = -1;
}

void glint_atomic_dir_abort(glint_atomic_dir *d)
{
    if (d->temporary)
        glint_atomic_remove_tree(d->temporary);
    dir_forget(d);
}

glint_result glint_atomic_dir_commit(glint_atomic_dir *d, int replace, glint_error *err)
{
    if (!d->temporary)
        return glint__fail(err, GLINT_ERR_IO, "no folder open");
    if (gate_enter() != 0)
        wait_for_death();
    int error = 0, lost = 0;
    char *old = NULL;
    int old_slot = -1;
    if (glint__atomic_dir_rename(d->temporary, d->path) != 0) {
        error = errno;
        if ((error == ENOTEMPTY || error == EEXIST) && replace) {
            /* move the old folder aside, registered: a signal after the
             * swap removes it; before, only the new one goes */
            error = 0;
            if (create_temporary(d->path, 1, &old, &old_slot) < 0 || rmdir(old) != 0 ||
                glint__atomic_dir_rename(d->path, old) != 0)
                error = errno;
            else if (glint__atomic_dir_rename(d->temporary, d->path) != 0) {
                error = errno;
                lost = glint__atomic_dir_rename(old, d->path) != 0;
            }
        }
    }
    glint_result r = GLINT_OK;
    if (error) {
        char why[128];
        r = glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s%s", d->path,
                        error == ENOTEMPTY || error == EEXIST
                            ? "a folder with files in it is there"
                            : error_text(error, why, sizeof why),
                        lost ? " (and the old folder, moved aside, could not be put back)" : "");
        glint_atomic_remove_tree(d->temporary);
    }
    dir_forget(d);
    gate_leave(); /* the old folder stays registered until it is gone */
    if (old) {
        if (!error)
            glint_atomic_remove_tree(old);
        glint_atomic_unregister(old_slot);
        free(old);
    }
    return r;
}
