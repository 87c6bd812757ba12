/* The report's folder, all or nothing: written beside the target under a
 * hidden name, then put in its place. */
#define _GNU_SOURCE /* realpath */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../common/error.h"
#include "../io/atomic.h"
#include "report.h"

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* The names the report writes: index.html, metrics.csv, metrics.md,
 * fits.csv, fits.md, fig-*.png, fig-*.svg, compare-*.png, compare-*.csv,
 * and the folder explorer (the page of glint explore). */
static int written_name(const char *s, size_t len)
{
    char name[256];
    if (len == 0 || len >= sizeof name)
        return 0;
    memcpy(name, s, len);
    name[len] = '\0';
    if (strchr(name, '/'))
        return 0;
    static const char *const fixed[] = {"index.html", "metrics.csv", "metrics.md", "fits.csv",
                                        "fits.md",    "explorer"};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        if (strcmp(name, fixed[i]) == 0)
            return 1;
    if (starts_with(name, "fig-") && len > 8)
        return ends_with(name, ".png") || ends_with(name, ".svg");
    if (starts_with(name, "compare-") && len > 12)
        return ends_with(name, ".png") || ends_with(name, ".csv");
    return 0;
}

int glint_report_file_name(const char *name)
{
    size_t len = strlen(name);
    if (written_name(name, len))
        return 1;
    /* src/io/atomic.c's temporary of one: ".NAME.PID-XXXXXXXX.tmp" */
    if (len < 16 || name[0] != '.' || !ends_with(name, ".tmp"))
        return 0;
    size_t hex = len - 4 - 8; /* the first of the eight hex digits */
    if (strspn(name + hex, "0123456789abcdef") < 8 || name[hex - 1] != '-')
        return 0;
    size_t pid = hex - 1; /* the PID's digits end here */
    while (pid > 0 && name[pid - 1] >= '0' && name[pid - 1] <= '9')
        pid--;
    if (pid == hex - 1 || pid < 3 || name[pid - 1] != '.')
        return 0;
    return written_name(name + 1, pid - 2);
}

static char *copy_of(const char *s, size_t len)
{
    char *c = malloc(len + 1);
    if (c) {
        memcpy(c, s, len);
        c[len] = '\0';
    }
    return c;
}

/* mkdir -p of the folder `path`; messages name `target`, the folder asked
 * for, or the part that is in the way. */
static glint_result make_folders(const char *path, const char *target, glint_error *err)
{
    char *p = copy_of(path, strlen(path));
    if (!p)
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    glint_result r = GLINT_OK;
    for (char *s = p + 1; r == GLINT_OK; s++) {
        char c = *s;
        if (c != '/' && c != '\0')
            continue;
        *s = '\0';
        struct stat st;
        if (mkdir(p, 0777) != 0 && errno != EEXIST)
            r = glint__fail(err, GLINT_ERR_IO, "cannot create folder '%s': %s", target,
                            strerror(errno));
        else if (stat(p, &st) != 0 || !S_ISDIR(st.st_mode))
            r = glint__fail(err, GLINT_ERR_INVALID, "'%s' exists and is not a folder", p);
        *s = c;
        if (c == '\0')
            break;
    }
    free(p);
    return r;
}

/* 1 if the current folder is the folder at path or inside it: replacing
 * it would leave the caller in a removed folder. */
static int holds_cwd(const char *path)
{
    char *real = realpath(path, NULL), *cwd = realpath(".", NULL);
    size_t len = real ? strlen(real) : 0;
    int inside = real && cwd && strncmp(cwd, real, len) == 0 &&
                 (cwd[len] == '\0' || cwd[len] == '/' || strcmp(real, "/") == 0);
    free(real);
    free(cwd);
    return inside;
}

/* An existing target: a folder that holds nothing but a report's files. */
static glint_result check_target(const char *target, glint_error *err)
{
    DIR *d = opendir(target);
    if (!d)
        return glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s': %s", target,
                           strerror(errno));
    glint_result r = GLINT_OK;
    for (struct dirent *e; r == GLINT_OK && (e = readdir(d)) != NULL;)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0 &&
            !glint_report_file_name(e->d_name))
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "'%s' holds '%.64s', which is not a report's file (give a new "
                            "or empty folder, or an earlier report's)",
                            target, e->d_name);
    closedir(d);
    if (r == GLINT_OK && access(target, W_OK) != 0)
        r = glint__fail(err, GLINT_ERR_IO, "cannot write into '%s': %s", target, strerror(errno));
    return r;
}

glint_result glint_report_folder_begin(glint_report_folder *f, const char *target,
                                       glint_error *err)
{
    memset(f, 0, sizeof *f);
    size_t len = strlen(target);
    while (len > 1 && target[len - 1] == '/')
        len--;
    if (len == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "the folder name is empty");
    char *path = copy_of(target, len);
    if (!path)
        return glint__fail(err, GLINT_ERR_INVALID, "out of memory");
    glint_result r = GLINT_OK;
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (S_ISLNK(st.st_mode) || strcmp(path, ".") == 0 || strcmp(path, "..") == 0 ||
            ends_with(path, "/.") || ends_with(path, "/..")) {
            /* replace the folder it names, not the link or the name */
            char *real = realpath(path, NULL);
            if (real) {
                free(path);
                path = real;
            }
        }
        if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
            r = glint__fail(err, GLINT_ERR_INVALID, "'%s' exists and is not a folder", path);
        else if (holds_cwd(path))
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "'%s' holds the current folder, which a report cannot replace",
                            target);
        else
            r = check_target(path, err);
    } else {
        const char *slash = strrchr(path, '/');
        if (slash && slash > path) {
            char *parent = copy_of(path, (size_t)(slash - path));
            r = parent ? make_folders(parent, path, err)
                       : glint__fail(err, GLINT_ERR_INVALID, "out of memory");
            free(parent);
        }
    }
    /* the temporary folder, removed on a signal (src/io/atomic.c) */
    if (r == GLINT_OK && glint_atomic_dir_open(&f->dir, path, err) != GLINT_OK)
        r = GLINT_ERR_IO;
    if (r != GLINT_OK) {
        free(path);
        memset(f, 0, sizeof *f);
        f->dir.slot = -1;
        return r;
    }
    f->target = path;
    f->temporary = f->dir.temporary;
    return GLINT_OK;
}

glint_result glint_report_folder_commit(glint_report_folder *f, glint_error *err)
{
    if (!f->temporary)
        return glint__fail(err, GLINT_ERR_INVALID, "no report folder to put in place");
    struct stat st;
    if (stat(f->target, &st) == 0) /* the old report's permissions on the new one */
        chmod(f->temporary, st.st_mode & 07777);
    /* an existing target holds only a report's files (checked by begin):
     * it is replaced whole */
    glint_result r = glint_atomic_dir_commit(&f->dir, 1, err);
    free(f->target);
    memset(f, 0, sizeof *f);
    f->dir.slot = -1;
    return r;
}

void glint_report_folder_abort(glint_report_folder *f)
{
    if (f->temporary)
        glint_atomic_dir_abort(&f->dir);
    free(f->target);
    memset(f, 0, sizeof *f);
    f->dir.slot = -1;
}
