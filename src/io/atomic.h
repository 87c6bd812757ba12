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
 *
 * Several outputs of one command appear together or not at all through a
 * group: every file opened by the thread between glint_atomic_group_begin
 * and the group's commit is written and synced as usual, but renamed onto
 * its target only when the group commits, after every member succeeded.
 *
 *     glint_atomic_group g;
 *     glint_atomic_group_begin(&g);
 *     if (write_png("a.png") != GLINT_OK || write_pfm("a.pfm") != GLINT_OK) {
 *         glint_atomic_group_abort(&g);   // neither file appears
 *         return ...;
 *     }
 *     if (glint_atomic_group_commit(&g, &err) != GLINT_OK) ...  // both, or neither
 *
 * Temporaries are named ".NAME.PID-XXXXXXXX.tmp" beside their target (NAME
 * cut short, at a character boundary, where the whole would not fit in
 * NAME_MAX bytes). Every live temporary (file or folder) is registered:
 * after glint_atomic_handle_signals, SIGINT, SIGTERM, SIGHUP, SIGQUIT and
 * SIGPIPE remove them before the process dies of the signal as it would
 * have (same exit status). A process killed outright (SIGKILL, out of
 * memory) cannot: the next glint_atomic_open or glint_atomic_dir_open of
 * the same target removes the target's temporaries whose PID no longer
 * runs. A signal that arrives while a group's renames are
 * under way waits until they are done, so it never leaves half a group.
 * Registered paths are used as given: the process must not chdir while
 * relative ones are live.
 */
#ifndef GLINT_IO_ATOMIC_H
#define GLINT_IO_ATOMIC_H

#include <stddef.h>
#include <stdio.h>

#include "glint/result.h"

typedef struct glint_atomic_file {
    FILE *file;      /* write here */
    char *path;      /* the target (owned copy) */
    char *temporary; /* the temporary's name (owned) */
    int error;       /* an errno seen while writing (0: none) */
    int slot;        /* its place in the signal registry */
    struct glint_atomic_group *group; /* the group it joined, or NULL */
} glint_atomic_file;

/* GLINT_ERR_IO, naming the file, when the temporary cannot be created.
 * Joins the calling thread's current group, if there is one. */
glint_result glint_atomic_open(glint_atomic_file *out, const char *path, glint_error *err);

/* Flushes, syncs, closes and renames onto the target; on any failure the
 * temporary is removed and GLINT_ERR_IO names the file and the cause. The
 * caller may record a write error of its own in `error` first. In a group,
 * the rename waits for the group's commit. */
glint_result glint_atomic_commit(glint_atomic_file *out, glint_error *err);

/* Closes and removes the temporary; the target is left untouched. In a
 * group, the group is marked failed (its commit then writes nothing). */
void glint_atomic_abort(glint_atomic_file *out);

/* Checks, before any work, that a file could be written at path: its
 * folder exists and takes a new file (one is created and removed), and
 * path is not a folder. GLINT_ERR_IO naming the file and the cause. */
glint_result glint_atomic_check(const char *path, glint_error *err);

/* ---- groups ---- */

#define GLINT_ATOMIC_GROUP_MAX 16

typedef struct glint_atomic_group {
    struct {
        char *path, *temporary; /* owned */
        int slot;
    } member[GLINT_ATOMIC_GROUP_MAX];
    size_t count;
    int failed;                       /* a member failed or was aborted */
    struct glint_atomic_group *outer; /* the thread's previous group */
} glint_atomic_group;

/* Makes g the calling thread's current group (groups nest). */
void glint_atomic_group_begin(glint_atomic_group *g);
/* Ends the group: renames every member onto its target, or, when a member
 * failed or a rename fails, removes every temporary and puts back every
 * target already replaced (an existing target is kept under a hidden link
 * until all renames are done; on a file system without hard links it
 * cannot be put back, which the message then says). GLINT_ERR_IO names
 * the file and the cause; a member's own failure was reported by it. */
glint_result glint_atomic_group_commit(glint_atomic_group *g, glint_error *err);
/* Ends the group and removes every member's temporary. */
void glint_atomic_group_abort(glint_atomic_group *g);

/* ---- temporary folders ---- */

/* A folder written in full under a hidden temporary name beside its
 * target, then renamed onto it. */
typedef struct glint_atomic_dir {
    char *path;      /* the target (owned copy) */
    char *temporary; /* write the files here (owned) */
    int slot;
} glint_atomic_dir;

/* Creates the temporary folder (mode 0777 less the umask), registered for
 * removal on a signal. GLINT_ERR_IO naming the folder and the cause. */
glint_result glint_atomic_dir_open(glint_atomic_dir *d, const char *path, glint_error *err);
/* Renames the temporary onto the target. A target that does not exist or
 * is an empty folder is replaced in one rename. An existing folder with
 * files in it is replaced only with `replace` set: it is moved aside to a
 * hidden name, the new one put in its place, then the old one is removed
 * with everything in it (put back if the second rename fails). Otherwise
 * GLINT_ERR_IO. On failure the temporary is removed. */
glint_result glint_atomic_dir_commit(glint_atomic_dir *d, int replace, glint_error *err);
/* Removes the temporary folder and everything in it. */
void glint_atomic_dir_abort(glint_atomic_dir *d);
/* The rename glint_atomic_dir_commit calls (rename(2)): a test replaces it
 * to make one of the renames fail, the put-back path among them. */
extern int (*glint__atomic_dir_rename)(const char *from, const char *to);

/* The registry itself, for a temporary made by other means: a file
 * (is_dir 0) or a folder (is_dir 1, removed with everything in it) to be
 * removed on a signal. Returns a handle >= 0, or -1 when the registry is
 * full (GLINT_ATOMIC_REGISTRY_SIZE live paths) or the path is longer than
 * PATH_MAX. The path is copied. */
#define GLINT_ATOMIC_REGISTRY_SIZE 64
int glint_atomic_register(const char *path, int is_dir);
/* Forgets a handle (-1 is ignored); the path itself is left as it is. */
void glint_atomic_unregister(int handle);

/* Removes a folder and everything in it (symbolic links are removed, not
 * followed), up to 16 levels deep; 0, or -1 with errno set. */
int glint_atomic_remove_tree(const char *path);

/* Installs the handlers of SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE that
 * remove the registered temporaries, then die of the signal with its default
 * action. A signal that was ignored stays ignored. Call once, from main,
 * before any thread starts. */
void glint_atomic_handle_signals(void);

#endif
