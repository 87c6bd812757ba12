/* A folder of outputs, all or nothing: written beside the target under a
 * hidden name, then put in its place (folder.h). */
#define _GNU_SOURCE /* realpath */
#include "folder.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/error.h"
#include "../common/text.h"

/* 1 if name[0..len) is src/io/atomic.c's temporary of a name:
 * ".NAME.PID-XXXXXXXX.tmp"; *base and *base_len give NAME. */
static int temporary_of(const char *name, size_t len, const char **base, size_t *base_len)
{
    if (len < 16 || name[0] != '.' || memcmp(name + len - 4, ".tmp", 4) != 0)
        return 0;
    size_t hex = len - 4 - 8; /* the first of the eight hex digits */
    if (strspn(name + hex, "0123456789abcdef") < 8 || name[hex - 1] != '-')
        return 0;
    size_t pid = hex - 1; /* the PID's digits end here */
    while (pid > 0 && name[pid - 1] >= '0' && name[pid - 1] <= '9')
        pid--;
    if (pid == hex - 1 || pid < 3 || name[pid - 1] != '.')
        return 0;
    *base = name + 1;
    *base_len = pid - 2;
    return 1;
}

glint_folder_entry glint_folder_entry_of(const glint_folder_kind *kind, const char *path)
{
    glint_folder_entry e = kind->entry(kind, path);
    if (e != GLINT_FOLDER_FOREIGN)
        return e;
    const char *slash = strrchr(path, '/');
    const char *name = slash ? slash + 1 : path, *base;
    size_t dir_len = (size_t)(name - path), base_len;
    if (!temporary_of(name, strlen(name), &base, &base_len) || base_len == 0)
        return GLINT_FOLDER_FOREIGN;
    char *own = malloc(dir_len + base_len + 1);
    if (!own)
        return GLINT_FOLDER_FOREIGN;
    memcpy(own, path, dir_len);
    memcpy(own + dir_len, base, base_len);
    own[dir_len + base_len] = '\0';
    e = kind->entry(kind, own);
    free(own);
    return e == GLINT_FOLDER_FOREIGN ? e : GLINT_FOLDER_TEMPORARY;
}

glint_folder_entry glint_folder_name_entry(const char *name, const char *path)
{
    size_t len = strlen(path);
    if (len == 0 || strncmp(name, path, len) != 0)
        return GLINT_FOLDER_FOREIGN;
    return name[len] == '\0' ? GLINT_FOLDER_FILE
           : name[len] == '/' ? GLINT_FOLDER_DIR
                              : GLINT_FOLDER_FOREIGN;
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
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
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

/* Deeper than this, a folder is not one glint wrote. */
#define FOLDER_DEPTH_MAX 16

/* Every entry under the folder `fd` (at `rel` in the target, "" at its
 * top) is the kind's, of the type the kind writes there. */
static glint_result check_entries(int fd, const char *target, const char *rel, int depth,
                                  const glint_folder_kind *kind, glint_error *err)
{
    DIR *d = fdopendir(fd);
    if (!d) {
        close(fd);
        return glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s%s%s': %s", target,
                           *rel ? "/" : "", rel, strerror(errno));
    }
    glint_result r = GLINT_OK;
    errno = 0;
    for (struct dirent *e; r == GLINT_OK && (e = readdir(d)) != NULL; errno = 0) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        size_t size = strlen(rel) + strlen(e->d_name) + 2;
        char *path = malloc(size);
        if (!path) {
            r = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
            break;
        }
        snprintf(path, size, "%s%s%s", rel, *rel ? "/" : "", e->d_name);
        glint_folder_entry own = glint_folder_entry_of(kind, path);
        struct stat st;
        const char *why = NULL;
        if (own == GLINT_FOLDER_FOREIGN)
            why = "file";
        else if (own != GLINT_FOLDER_TEMPORARY) {
            if (fstatat(dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0)
                r = glint__fail(err, GLINT_ERR_IO, "cannot read '%s/%s': %s", target, path,
                                strerror(errno));
            else if (own == GLINT_FOLDER_FILE && !S_ISREG(st.st_mode))
                why = S_ISDIR(st.st_mode) ? "file (it writes a file there, not a folder)"
                                          : "file (it writes a plain file there)";
            else if (own == GLINT_FOLDER_DIR && !S_ISDIR(st.st_mode))
                why = "file (it writes a folder there)";
            else if (own == GLINT_FOLDER_DIR && depth >= FOLDER_DEPTH_MAX)
                why = "file (too deep)";
        }
        if (why)
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "'%s' holds '%.200s', which is not %s's %s; nothing was "
                            "written (give a new or empty folder, or an earlier %s's)",
                            target, path, kind->a_noun, why, kind->noun);
        else if (r == GLINT_OK && own == GLINT_FOLDER_DIR) {
            int sub = openat(dirfd(d), e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            r = sub < 0 ? glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s/%s': %s",
                                      target, path, strerror(errno))
                        : check_entries(sub, target, path, depth + 1, kind, err);
        }
        free(path);
    }
    if (r == GLINT_OK && errno != 0)
        r = glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s%s%s': %s", target,
                        *rel ? "/" : "", rel, strerror(errno));
    closedir(d);
    return r;
}

/* An existing target: a folder that holds nothing but the kind's files. */
static glint_result check_target(const char *target, const glint_folder_kind *kind,
                                 glint_error *err)
{
    int fd = open(target, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return glint__fail(err, GLINT_ERR_IO, "cannot read folder '%s': %s", target,
                           strerror(errno));
    glint_result r = check_entries(fd, target, "", 0, kind, err);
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
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    glint_result r = GLINT_OK;
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (S_ISLNK(st.st_mode) || strcmp(path, ".") == 0 || strcmp(path, "..") == 0 ||
            glint__ends_with(path, "/.") || glint__ends_with(path, "/..")) {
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
                       : glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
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
    f->kind = *kind;
    return GLINT_OK;
}

glint_result glint_output_folder_commit(glint_output_folder *f, glint_error *err)
{
    if (!f->temporary)
        return glint__fail(err, GLINT_ERR_INVALID, "no folder to put in place");
    struct stat st;
    glint_result r = GLINT_OK;
    if (stat(f->target, &st) == 0) {
        /* what was put there while the files were written is not removed */
        if (S_ISDIR(st.st_mode) && (r = check_target(f->target, &f->kind, err)) != GLINT_OK) {
            glint_output_folder_abort(f);
            return r;
        }
        chmod(f->temporary, st.st_mode & 07777); /* the old folder's permissions */
    }
    /* an existing target holds only the kind's files: it is replaced whole */
    r = glint_atomic_dir_commit(&f->dir, 1, err);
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
