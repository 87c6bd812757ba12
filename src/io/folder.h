/* folder.h — a folder of outputs written all or nothing (the report's,
 * the explorer's): into a hidden temporary folder beside the target,
 * `.NAME.PID-XXXXXXXX.tmp` (glint_atomic_dir), put in place only when it
 * is complete. An existing target is replaced only when it holds nothing
 * but files of the same kind (or is empty), so that a typo in -o cannot
 * remove a folder of other things; the old folder goes, whole, once the
 * new one is in place.
 *
 *     static const glint_folder_kind kind = {"a report", "report", report_name};
 *     glint_output_folder f;
 *     if (glint_output_folder_begin(&f, "glint-report", &kind, &err) != GLINT_OK)
 *         return fail(err.message);
 *     ... write files under f.temporary ...
 *     if (ok)
 *         r = glint_output_folder_commit(&f, &err);
 *     else
 *         glint_output_folder_abort(&f);
 */
#ifndef GLINT_IO_FOLDER_H
#define GLINT_IO_FOLDER_H

#include <stddef.h>

#include "atomic.h"

typedef struct glint_folder_kind {
    const char *a_noun; /* "a report": "... which is not a report's file" */
    const char *noun;   /* "report": "... or an earlier report's" */
    /* 1 if name[0..len) is a file or folder this kind writes at its top */
    int (*own_name)(const char *name, size_t len);
} glint_folder_kind;

/* 1 if name is one of kind's own names, or the hidden temporary of one
 * (".NAME.PID-XXXXXXXX.tmp", left by a run that was killed). */
int glint_folder_own_name(const glint_folder_kind *kind, const char *name);

typedef struct glint_output_folder {
    char *target;    /* the folder written (owned): a link's or "."'s resolved */
    char *temporary; /* where the files go until commit (dir's) */
    glint_atomic_dir dir; /* the temporary folder, removed on SIGINT/SIGTERM */
} glint_output_folder;

/* Creates the folders above the target that are missing, checks that an
 * existing target is a folder of this kind that may be replaced
 * (GLINT_ERR_INVALID naming the first file that is not the kind's, or
 * saying it is not a folder, or that it holds the current folder;
 * GLINT_ERR_IO when it cannot be read or written), and creates the
 * temporary folder. A link to a folder (or "." or "..") stands for the
 * folder it names. */
glint_result glint_output_folder_begin(glint_output_folder *f, const char *target,
                                       const glint_folder_kind *kind, glint_error *err);
/* Puts the temporary folder in the target's place (the old target's
 * permissions kept) and removes the old one; on failure everything is as
 * it was before begin (the temporary removed). */
glint_result glint_output_folder_commit(glint_output_folder *f, glint_error *err);
/* Removes the temporary folder and everything in it; the target is left
 * as it was. Safe to call after commit (it does nothing then). */
void glint_output_folder_abort(glint_output_folder *f);

#endif
