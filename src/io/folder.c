/* A folder of outputs, all or nothing: written beside the target under a
 * hidden name, then put in its place (folder.h). */
#define _GNU_SOURCE /* realpath */
#include "folder.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/error.h"

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

int glint_folder_own_name(const glint_folder_kind *kind, const char *name)
{
    size_t len = strlen(name);
    if (kind->own_name(name, len))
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
    return kind->own_name(name + 1, pid - 2);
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

/* An existing target: a folder that holds nothing but the kind's files. */
static glint_result check_target(const char *target, const glint_folder_kind *kind,
                                 glint_error *err)
{
    DIR *d = opendir(target);
    if (!d)
        return glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s': %s", target,
                           strerror(errno));
    glint_result r = GLINT_OK;
    for (struct dirent *e; r == GLINT_OK && (e = readdir(d)) != NULL;)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0 &&
            !glint_folder_own_name(kind, e->d_name))
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "'%s' holds '%.64s', which is not %s's file (give a new "
                            "or empty folder, or an earlier %s's)",
                            target, e->d_name, kind->a_noun, kind->noun);
    closedir(d);
    if (r == GLINT_OK && access(target, W_OK) != 0)
        r = glint__fail(err, GLINT_ERR_IO, "cannot write into '%s': %s", target, strerror(errno));
    return r;
}

glint_result glint_output_folder_begin(glint_output_folder *f, const char *target,
                                       const glint_folder_kind *kind, glint_error *err)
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
                            "'%s' holds the current folder, which %s cannot replace",
                            target, kind->a_noun);
        else
            r = check_target(path, kind, err);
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

glint_result glint_output_folder_commit(glint_output_folder *f, glint_error *err)
{
    if (!f->temporary)
        return glint__fail(err, GLINT_ERR_INVALID, "no folder to put in place");
    struct stat st;
    if (stat(f->target, &st) == 0) /* the old report's permissions on the new one */
        chmod(f->temporary, st.st_mode & 07777);
    /* an existing target holds only the kind's files (checked by begin):
     * it is replaced whole */
    glint_result r = glint_atomic_dir_commit(&f->dir, 1, err);
    free(f->target);
    memset(f, 0, sizeof *f);
    f->dir.slot = -1;
    return r;
}

void glint_output_folder_abort(glint_output_folder *f)
{
    if (f->temporary)
        glint_atomic_dir_abort(&f->dir);
    free(f->target);
    memset(f, 0, sizeof *f);
    f->dir.slot = -1;
}
