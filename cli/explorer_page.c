/* The explorer's page: writing the files the build embedded. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../src/io/atomic.h"
#include "explorer_page.h"

static glint_result io_error(glint_error *err, const char *what, const char *path, int error)
{
    err->code = GLINT_ERR_IO;
    err->position = -1;
    snprintf(err->message, sizeof err->message, "cannot %s '%s': %s", what, path,
             strerror(error));
    return GLINT_ERR_IO;
}

/* dir/name, with the folders of name made under dir. */
static glint_result file_path(const char *dir, const char *name, char **out, glint_error *err)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *path = malloc(len);
    if (!path)
        return io_error(err, "write", name, ENOMEM);
    snprintf(path, len, "%s/%s", dir, name);
    for (char *s = path + strlen(dir) + 1; (s = strchr(s, '/')) != NULL; s++) {
        *s = '\0';
        if (mkdir(path, 0777) != 0 && errno != EEXIST) {
            glint_result r = io_error(err, "create folder", path, errno);
            free(path);
            return r;
        }
        *s = '/';
    }
    *out = path;
    return GLINT_OK;
}

glint_result cli_explorer_write(const char *dir, glint_error *err)
{
    for (size_t i = 0; i < cli_explorer_file_count; i++) {
        const cli_explorer_file *f = &cli_explorer_files[i];
        char *path;
        if (file_path(dir, f->name, &path, err) != GLINT_OK)
            return GLINT_ERR_IO;
        glint_atomic_file out;
        glint_result r = glint_atomic_open(&out, path, err);
        free(path);
        if (r != GLINT_OK)
            return r;
        if (fwrite(f->data, 1, f->size, out.file) != f->size && !out.error)
            out.error = errno ? errno : EIO;
        if ((r = glint_atomic_commit(&out, err)) != GLINT_OK)
            return r;
    }
    return GLINT_OK;
}

/* The page's files and the folders above them. */
static glint_folder_entry page_entry(const glint_folder_kind *kind, const char *path)
{
    (void)kind;
    glint_folder_entry e = GLINT_FOLDER_FOREIGN;
    for (size_t i = 0; i < cli_explorer_file_count && e != GLINT_FOLDER_FILE; i++) {
        glint_folder_entry here = glint_folder_name_entry(cli_explorer_files[i].name, path);
        if (here != GLINT_FOLDER_FOREIGN)
            e = here;
    }
    return e;
}

const glint_folder_kind cli_explorer_kind = {"an explorer", "explorer", page_entry, NULL};
