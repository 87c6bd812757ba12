/* Files written atomically: the data goes to a temporary file in the same
 * folder, which replaces the target only once everything is written and
 * flushed. A failure (or an abort) removes the temporary: no partial file
 * is ever left under the target's name, and an existing file stays as it
 * was.
 *
 *     glint_atomic_file out;
 *     glint_error err;
 *     if (glint_atomic_open(&out, "table.csv", &err) != GLINT_OK)
 *         return report(err.message);
 *     fprintf(out.file, "model,n\n");
 *     if (glint_atomic_commit(&out, &err) != GLINT_OK)   // closes in any case
 *         return report(err.message);
 */
#ifndef GLINT_IO_ATOMIC_H
#define GLINT_IO_ATOMIC_H

#include <stdio.h>

#include "glint/result.h"

typedef struct glint_atomic_file {
    FILE *file;      /* write here */
    char *path;      /* the target (owned copy) */
    char *temporary; /* the temporary's name (owned) */
    int error;       /* an errno seen while writing (0: none) */
} glint_atomic_file;

/* GLINT_ERR_IO, naming the file, when the temporary cannot be created. */
glint_result glint_atomic_open(glint_atomic_file *out, const char *path, glint_error *err);

/* Flushes, syncs, closes and renames onto the target; on any failure the
 * temporary is removed and GLINT_ERR_IO names the file and the cause. The
 * caller may record a write error of its own in `error` first. */
glint_result glint_atomic_commit(glint_atomic_file *out, glint_error *err);

/* Closes and removes the temporary; the target is left untouched. */
void glint_atomic_abort(glint_atomic_file *out);

#endif
