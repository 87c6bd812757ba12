/* Atomic outputs (src/io/atomic.c): groups that write all or nothing, the
 * removal of temporaries on a signal (files and folders), temporary names
 * that fit NAME_MAX, and messages that keep their reason however long the
 * path. Each test works in a fresh folder of its own. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "../src/common/error.h"
#include "../src/io/atomic.h"

static char folder[PATH_MAX];

static int fresh_folder(void **state)
{
    (void)state;
    snprintf(folder, sizeof folder, "%s/glint_atomic_XXXXXX",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    return mkdtemp(folder) ? 0 : -1;
}

static int remove_folder(void **state)
{
    (void)state;
    return glint_atomic_remove_tree(folder);
}

static void path_in(char *out, size_t size, const char *name)
{
    size_t a = strlen(folder), b = strlen(name);
    assert_true(a + 1 + b < size);
    memcpy(out, folder, a);
    out[a] = '/';
    memcpy(out + a + 1, name, b + 1);
}

/* The names in the folder, sorted, space-separated ("" when empty). */
static void listing(char *out, size_t size)
{
    struct dirent **names;
    int n = scandir(folder, &names, NULL, alphasort);
    assert_true(n >= 0);
    out[0] = '\0';
    for (int i = 0; i < n; i++) {
        if (strcmp(names[i]->d_name, ".") && strcmp(names[i]->d_name, "..")) {
            size_t used = strlen(out);
            snprintf(out + used, size - used, "%s%s", used ? " " : "", names[i]->d_name);
        }
        free(names[i]);
    }
    free(names);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static void assert_content(const char *path, const char *want)
{
    char got[256] = "";
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t n = fread(got, 1, sizeof got - 1, f);
    got[n] = '\0';
    fclose(f);
    assert_string_equal(got, want);
}

static void write_atomic(const char *path, const char *text, glint_result want)
{
    glint_atomic_file out;
    glint_error err;
    glint_result r = glint_atomic_open(&out, path, &err);
    if (r == GLINT_OK) {
        fputs(text, out.file);
        r = glint_atomic_commit(&out, &err);
    }
    assert_int_equal(r, want);
}

static void a_group_appears_whole(void **state)
{
    (void)state;
    char a[PATH_MAX], b[PATH_MAX], list[1024];
    path_in(a, sizeof a, "a.txt");
    path_in(b, sizeof b, "b.txt");
    glint_atomic_group g;
    glint_atomic_group_begin(&g);
    write_atomic(a, "new a", GLINT_OK);
    /* written, but not yet under its name */
    assert_int_equal(access(a, F_OK), -1);
    write_atomic(b, "new b", GLINT_OK);
    glint_error err;
    assert_int_equal(glint_atomic_group_commit(&g, &err), GLINT_OK);
    assert_content(a, "new a");
    assert_content(b, "new b");
    listing(list, sizeof list);
    assert_string_equal(list, "a.txt b.txt");
}

static void a_group_with_a_failed_member_writes_nothing(void **state)
{
    (void)state;
    char a[PATH_MAX], bad[PATH_MAX], list[1024];
    path_in(a, sizeof a, "a.txt");
    path_in(bad, sizeof bad, "no/such/folder/b.txt");
    write_text(a, "old a");
    glint_atomic_group g;
    glint_atomic_group_begin(&g);
    write_atomic(a, "new a", GLINT_OK);
    write_atomic(bad, "new b", GLINT_ERR_IO);
    glint_error err;
    assert_int_equal(glint_atomic_group_commit(&g, &err), GLINT_ERR_IO);
    assert_content(a, "old a");
    listing(list, sizeof list);
    assert_string_equal(list, "a.txt");
}

/* The second rename fails (its target is a folder with a file in it):
 * the first target, already replaced, gets its old content back, and a
 * target that did not exist before does not stay. */
static void a_failed_rename_puts_the_group_back(void **state)
{
    (void)state;
    char a[PATH_MAX], c[PATH_MAX], b[PATH_MAX], inside[PATH_MAX], list[1024];
    path_in(a, sizeof a, "a.txt");
    path_in(c, sizeof c, "c.txt");
    path_in(b, sizeof b, "b.txt");
    path_in(inside, sizeof inside, "b.txt/keep");
    write_text(a, "old a");
    assert_int_equal(mkdir(b, 0777), 0);
    write_text(inside, "kept");
    glint_atomic_group g;
    glint_atomic_group_begin(&g);
    write_atomic(a, "new a", GLINT_OK);
    write_atomic(c, "new c", GLINT_OK);
    write_atomic(b, "new b", GLINT_OK);
    glint_error err;
    assert_int_equal(glint_atomic_group_commit(&g, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "b.txt"));
    assert_content(a, "old a");
    assert_content(inside, "kept");
    listing(list, sizeof list);
    assert_string_equal(list, "a.txt b.txt");
}

static void an_aborted_group_leaves_nothing(void **state)
{
    (void)state;
    char a[PATH_MAX], list[1024];
    path_in(a, sizeof a, "a.txt");
    glint_atomic_group g;
    glint_atomic_group_begin(&g);
    write_atomic(a, "new a", GLINT_OK);
    glint_atomic_group_abort(&g);
    listing(list, sizeof list);
    assert_string_equal(list, "");
    /* and the thread has no group any more: a plain write renames at once */
    write_atomic(a, "plain", GLINT_OK);
    assert_content(a, "plain");
}

/* Every name up to NAME_MAX bytes, ASCII and with multi-byte characters
 * (the temporary's cut must not split one). */
static void names_up_to_name_max_are_written(void **state)
{
    (void)state;
    static const char *const units[] = {"a", "\xc3\xa9", "\xe2\x82\xac"}; /* a, é, € */
    for (int u = 0; u < 3; u++)
        for (size_t len = NAME_MAX - 30; len <= NAME_MAX; len++) {
            char name[NAME_MAX + 8] = "";
            size_t unit = strlen(units[u]);
            while (strlen(name) + unit + 4 <= len)
                strcat(name, units[u]);
            while (strlen(name) + 4 < len)
                strcat(name, "a");
            strcat(name, ".txt");
            assert_int_equal(strlen(name), len);
            char path[PATH_MAX];
            path_in(path, sizeof path, name);
            write_atomic(path, "x", GLINT_OK);
            assert_content(path, "x");
            assert_int_equal(unlink(path), 0);
        }
}

/* A message longer than the field keeps its start and its end (the reason),
 * with "..." between, cut at character boundaries. */
static void a_long_message_keeps_its_reason(void **state)
{
    (void)state;
    char path[2048] = "/";
    for (int i = 0; i < 600; i++)
        strcat(path, i % 3 ? "\xc3\xa9" : "d");
    glint_error err;
    glint__fail(&err, GLINT_ERR_IO, "cannot write '%s/x.png': %s", path, strerror(ENOENT));
    size_t len = strlen(err.message);
    assert_true(len < GLINT_ERROR_MESSAGE_SIZE);
    const char *tail = "/x.png': No such file or directory";
    assert_string_equal(err.message + len - strlen(tail), tail);
    assert_memory_equal(err.message, "cannot write '/d", 16);
    assert_non_null(strstr(err.message, "..."));
    /* valid UTF-8 throughout: no continuation byte without its lead */
    for (size_t i = 0; i < len; i++)
        if (((unsigned char)err.message[i] & 0xC0) == 0x80)
            assert_true(((unsigned char)err.message[i - 1] & 0x80) != 0);
    /* a short message is whole */
    glint__fail(&err, GLINT_ERR_IO, "cannot write '%s': %s", "x.png", "why");
    assert_string_equal(err.message, "cannot write 'x.png': why");
}

static void the_check_finds_what_cannot_be_written(void **state)
{
    (void)state;
    char ok[PATH_MAX], missing[PATH_MAX], list[1024];
    glint_error err;
    path_in(ok, sizeof ok, "fine.png");
    assert_int_equal(glint_atomic_check(ok, &err), GLINT_OK);
    path_in(missing, sizeof missing, "nope/x.pfm");
    assert_int_equal(glint_atomic_check(missing, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "nope/x.pfm': No such file or directory"));
    assert_int_equal(glint_atomic_check(folder, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "Is a directory"));
    listing(list, sizeof list);
    assert_string_equal(list, "");
}

/* In a child: a temporary file and a temporary folder with files and a
 * subfolder are live when SIGTERM (INT, HUP, QUIT) arrives; the child must die
 * of the signal and leave the parent's folder empty. */
static void a_signal_removes_every_temporary(void **state)
{
    (void)state;
    static const int sigs[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT};
    for (int s = 0; s < 4; s++) {
        pid_t pid = fork();
        assert_true(pid >= 0);
        if (pid == 0) {
            glint_atomic_handle_signals();
            char path[PATH_MAX];
            glint_atomic_file out;
            path_in(path, sizeof path, "file.bin");
            if (glint_atomic_open(&out, path, NULL) != GLINT_OK)
                _exit(3);
            fputs("partial", out.file);
            fflush(out.file);
            glint_atomic_dir d;
            path_in(path, sizeof path, "report");
            if (glint_atomic_dir_open(&d, path, NULL) != GLINT_OK)
                _exit(4);
            char inner[PATH_MAX + 64];
            snprintf(inner, sizeof inner, "%s/index.html", d.temporary);
            write_text(inner, "<html>");
            snprintf(inner, sizeof inner, "%s/figures", d.temporary);
            mkdir(inner, 0777);
            snprintf(inner, sizeof inner, "%s/figures/a.png", d.temporary);
            write_text(inner, "png");
            raise(sigs[s]);
            _exit(5); /* not reached: the signal kills */
        }
        int status;
        assert_int_equal(waitpid(pid, &status, 0), pid);
        if (!WIFSIGNALED(status))
            fail_msg("signal %d: the child exited with %d", sigs[s], WEXITSTATUS(status));
        assert_int_equal(WTERMSIG(status), sigs[s]);
        char list[1024];
        listing(list, sizeof list);
        assert_string_equal(list, "");
    }
}

/* A PID that no process has: a child's, once it has been waited for. */
static long dead_pid(void)
{
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0)
        _exit(0);
    assert_int_equal(waitpid(pid, NULL, 0), pid);
    return (long)pid;
}

/* What a run killed outright left beside its targets (a file's temporary,
 * a folder's with files in it) goes when the next run writes the same
 * target; a live process's temporaries, and other targets', stay. */
static void a_killed_runs_temporaries_go_with_the_next_write(void **state)
{
    (void)state;
    long dead = dead_pid(), live = (long)getppid();
    char name[128], path[PATH_MAX], list[1024];
    const char *stale[] = {".file.bin.%ld-0123abcd.tmp", ".report.%ld-89abcdef.tmp"};
    const char *kept[] = {".file.bin.%ld-00000001.tmp", ".report.%ld-00000002.tmp"};
    for (int i = 0; i < 2; i++) {
        snprintf(name, sizeof name, stale[i], dead);
        path_in(path, sizeof path, name);
        if (i == 0)
            write_text(path, "partial");
        else {
            assert_int_equal(mkdir(path, 0777), 0);
            char inner[PATH_MAX + 32];
            snprintf(inner, sizeof inner, "%s/index.html", path);
            write_text(inner, "<html>");
        }
        snprintf(name, sizeof name, kept[i], live);
        path_in(path, sizeof path, name);
        write_text(path, "a live run's");
    }
    snprintf(name, sizeof name, ".file.binx.%ld-0123abcd.tmp", dead); /* another target's */
    path_in(path, sizeof path, name);
    write_text(path, "other");
    glint_error err;
    glint_atomic_file out;
    path_in(path, sizeof path, "file.bin");
    assert_int_equal(glint_atomic_open(&out, path, &err), GLINT_OK);
    fputs("whole", out.file);
    assert_int_equal(glint_atomic_commit(&out, &err), GLINT_OK);
    glint_atomic_dir d;
    path_in(path, sizeof path, "report");
    assert_int_equal(glint_atomic_dir_open(&d, path, &err), GLINT_OK);
    assert_int_equal(glint_atomic_dir_commit(&d, 0, &err), GLINT_OK);
    char want[1024];
    snprintf(want, sizeof want, ".file.bin.%ld-00000001.tmp .file.binx.%ld-0123abcd.tmp "
             ".report.%ld-00000002.tmp file.bin report", live, dead, live);
    listing(list, sizeof list);
    assert_string_equal(list, want);
}

static void a_folder_is_renamed_whole(void **state)
{
    (void)state;
    char target[PATH_MAX], file[PATH_MAX + 64], list[1024];
    path_in(target, sizeof target, "report");
    glint_error err;
    for (int round = 0; round < 2; round++) {
        glint_atomic_dir d;
        assert_int_equal(glint_atomic_dir_open(&d, target, &err), GLINT_OK);
        snprintf(file, sizeof file, "%s/index.html", d.temporary);
        write_text(file, round ? "second" : "first");
        /* the second round replaces a folder with files in it: refused
         * without replace, done with it */
        if (round) {
            assert_int_equal(glint_atomic_dir_commit(&d, 0, &err), GLINT_ERR_IO);
            assert_non_null(strstr(err.message, "a folder with files in it is there"));
            snprintf(file, sizeof file, "%s/index.html", target);
            assert_content(file, "first");
            assert_int_equal(glint_atomic_dir_open(&d, target, &err), GLINT_OK);
            snprintf(file, sizeof file, "%s/index.html", d.temporary);
            write_text(file, "second");
        }
        assert_int_equal(glint_atomic_dir_commit(&d, round, &err), GLINT_OK);
        snprintf(file, sizeof file, "%s/index.html", target);
        assert_content(file, round ? "second" : "first");
        listing(list, sizeof list);
        assert_string_equal(list, "report");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(a_group_appears_whole, fresh_folder, remove_folder),
        cmocka_unit_test_setup_teardown(a_group_with_a_failed_member_writes_nothing, fresh_folder,
                                        remove_folder),
        cmocka_unit_test_setup_teardown(a_failed_rename_puts_the_group_back, fresh_folder,
                                        remove_folder),
        cmocka_unit_test_setup_teardown(an_aborted_group_leaves_nothing, fresh_folder,
                                        remove_folder),
        cmocka_unit_test_setup_teardown(names_up_to_name_max_are_written, fresh_folder,
                                        remove_folder),
        cmocka_unit_test(a_long_message_keeps_its_reason),
        cmocka_unit_test_setup_teardown(the_check_finds_what_cannot_be_written, fresh_folder,
                                        remove_folder),
        cmocka_unit_test_setup_teardown(a_signal_removes_every_temporary, fresh_folder,
                                        remove_folder),
        cmocka_unit_test_setup_teardown(a_killed_runs_temporaries_go_with_the_next_write,
                                        fresh_folder, remove_folder),
        cmocka_unit_test_setup_teardown(a_folder_is_renamed_whole, fresh_folder, remove_folder),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
