/* folder.h — a folder of outputs written all or nothing (the report's,
 * the explorer's): into a hidden temporary folder beside the target,
 * `.NAME.PID-XXXXXXXX.tmp` (glint_atomic_dir), put in place only when it
 * is complete. An existing target is replaced only when it holds nothing
 * but files of the same kind (or is empty), so that a typo in -o cannot
 * remove a folder of other things; the old folder goes, whole, once the
 * new one is in place.
 *
 *     static const glint_folder_kind kind = {"a report", "report", report_entry, NULL};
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

/* What a kind of folder writes at a path inside it. */
typedef enum glint_folder_entry {
    GLINT_FOLDER_FOREIGN = 0, /* not the kind's: never replaced or removed */
    GLINT_FOLDER_FILE,        /* a file the kind writes */
    GLINT_FOLDER_DIR,         /* a folder the kind writes: what it holds is checked in turn */
    GLINT_FOLDER_TEMPORARY    /* the hidden temporary of one of the above, left by a run
                                 that was killed: the kind's, whole */
} glint_folder_entry;

typedef struct glint_folder_kind {
    const char *a_noun; /* "a report": "... which is not a report's file" */
    const char *noun;   /* "report": "... or an earlier report's" */
    /* What the kind writes at path, relative to the folder's top with its
     * parts joined by '/' ("index.html", "explorer/glint-wasm.js"):
     * GLINT_FOLDER_FOREIGN, _FILE or _DIR (never _TEMPORARY). */
    glint_folder_entry (*entry)(const struct glint_folder_kind *kind, const char *path);
    /* A kind of folder this one holds, for entry's use (the report's
     * explorer/ is an explorer's folder), or NULL. */
    const struct glint_folder_kind *inner;
} glint_folder_kind;

/* kind->entry(kind, path), or GLINT_FOLDER_TEMPORARY when path's last part
 * is the hidden temporary of one of the kind's entries
 * ("explorer/.index.html.PID-XXXXXXXX.tmp"). */
glint_folder_entry glint_folder_entry_of(const glint_folder_kind *kind, const char *path);

/* For a kind whose files are listed by name (names that may hold '/', as
 * the explorer's "index.html", "assets/x.js"): GLINT_FOLDER_FILE if path
 * is the file `name`, GLINT_FOLDER_DIR if it is a folder above it. */
glint_folder_entry glint_folder_name_entry(const char *name, const char *path);

typedef struct glint_output_folder {
    char *target;    /* the folder written (owned): a link's or "."'s resolved */
    char *temporary; /* where the files go until commit (dir's) */
    glint_atomic_dir dir; /* the temporary folder, removed on a signal */
    glint_folder_kind kind; /* a copy: begin's and commit's checks */
} glint_output_folder;

/* Creates the folders above the target that are missing, checks that an
 * existing target is a folder of this kind that may be replaced
 * (GLINT_ERR_INVALID naming the first file, at any depth, that is not the
 * kind's or not of the type the kind writes there, or
 * saying it is not a folder, or that it holds the current folder;
 * GLINT_ERR_IO when it cannot be read or written), and creates the
 * temporary folder. A link to a folder (or "." or "..") stands for the
 * folder it names. */
glint_result glint_output_folder_begin(glint_output_folder *f, const char *target,
                                       const glint_folder_kind *kind, glint_error *err);
/* Checks the target once more (something may have been put into it since
 * begin), puts the temporary folder in its place (the old target's
 * permissions kept) and removes the old one; on failure everything is as
 * it was before begin (the temporary removed). */
glint_result glint_output_folder_commit(glint_output_folder *f, glint_error *err);
/* Removes the temporary folder and everything in it; the target is left
 * as it was. Safe to call after commit (it does nothing then). */
void glint_output_folder_abort(glint_output_folder *f);

#endif
