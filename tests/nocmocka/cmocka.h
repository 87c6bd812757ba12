/* The part of cmocka's interface that the library's own tests use, for a
 * build without cmocka (-DGLINT_TOOLS=OFF on a machine that has nothing but
 * a C compiler, CMake and libm). The build puts this folder on the include
 * path only when cmocka is not found; with cmocka, the tests use it.
 *
 * The same semantics as cmocka where the tests rely on them: a failed
 * assertion prints its file, line and values, ends that test (longjmp back
 * to the runner) and the next test runs; cmocka_run_group_tests returns the
 * number of tests that failed, so that main's status fails the ctest test.
 * What it does not do: catch signals (a crash ends the program, which ctest
 * counts as a failure), check allocations (test_malloc), mocks. */
#ifndef GLINT_NOCMOCKA_H
#define GLINT_NOCMOCKA_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef void (*CMUnitTestFunction)(void **state);
typedef int (*CMFixtureFunction)(void **state);

struct CMUnitTest {
    const char *name;
    CMUnitTestFunction test_func;
    CMFixtureFunction setup_func;
    CMFixtureFunction teardown_func;
    void *initial_state;
};

#define cmocka_unit_test(f) {#f, f, NULL, NULL, NULL}

/* One jump target for the test that runs now (the runner's). */
static jmp_buf nocmocka_jump;
static int nocmocka_failed;

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static inline void print_message(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    vprintf(format, ap);
    va_end(ap);
    fflush(stdout);
}

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static inline void print_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    vfprintf(stderr, format, ap);
    va_end(ap);
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4), noreturn))
#endif
static inline void nocmocka_fail(const char *file, int line, const char *format, ...)
{
    va_list ap;
    fflush(stdout);
    fprintf(stderr, "%s:%d: error: ", file, line);
    va_start(ap, format);
    vfprintf(stderr, format, ap);
    va_end(ap);
    fputc('\n', stderr);
    nocmocka_failed = 1;
    longjmp(nocmocka_jump, 1);
}

#define fail() nocmocka_fail(__FILE__, __LINE__, "failure")
#define fail_msg(...) nocmocka_fail(__FILE__, __LINE__, __VA_ARGS__)

#define assert_true(c)                                                                     \
    ((c) ? (void)0 : nocmocka_fail(__FILE__, __LINE__, "%s is not true", #c))
#define assert_false(c)                                                                    \
    (!(c) ? (void)0 : nocmocka_fail(__FILE__, __LINE__, "%s is not false", #c))
#define assert_non_null(p)                                                                 \
    ((p) != NULL ? (void)0 : nocmocka_fail(__FILE__, __LINE__, "%s is NULL", #p))
#define assert_null(p)                                                                     \
    ((p) == NULL ? (void)0 : nocmocka_fail(__FILE__, __LINE__, "%s is not NULL", #p))

/* cmocka compares integers as its largest unsigned type; so does this. */
static inline void nocmocka_int(uintmax_t a, uintmax_t b, int want_equal, const char *ea,
                                const char *eb, const char *file, int line)
{
    if ((a == b) != want_equal)
        nocmocka_fail(file, line, "%s (%jd, %#jx) %s %s (%jd, %#jx)", ea, (intmax_t)a, a,
                      want_equal ? "!=" : "==", eb, (intmax_t)b, b);
}
#define assert_int_equal(a, b)                                                             \
    nocmocka_int((uintmax_t)(a), (uintmax_t)(b), 1, #a, #b, __FILE__, __LINE__)
#define assert_int_not_equal(a, b)                                                         \
    nocmocka_int((uintmax_t)(a), (uintmax_t)(b), 0, #a, #b, __FILE__, __LINE__)

static inline void nocmocka_ptr(const void *a, const void *b, const char *ea, const char *eb,
                                const char *file, int line)
{
    if (a != b)
        nocmocka_fail(file, line, "%s (%p) != %s (%p)", ea, a, eb, b);
}
#define assert_ptr_equal(a, b)                                                             \
    nocmocka_ptr((const void *)(a), (const void *)(b), #a, #b, __FILE__, __LINE__)

static inline void nocmocka_str(const char *a, const char *b, int want_equal, const char *ea,
                                const char *eb, const char *file, int line)
{
    int equal = a && b ? strcmp(a, b) == 0 : a == b;
    if (equal != want_equal)
        nocmocka_fail(file, line, "%s (\"%s\") %s %s (\"%s\")", ea, a ? a : "(null)",
                      want_equal ? "!=" : "==", eb, b ? b : "(null)");
}
#define assert_string_equal(a, b)                                                          \
    nocmocka_str((const char *)(a), (const char *)(b), 1, #a, #b, __FILE__, __LINE__)
#define assert_string_not_equal(a, b)                                                      \
    nocmocka_str((const char *)(a), (const char *)(b), 0, #a, #b, __FILE__, __LINE__)

static inline void nocmocka_mem(const void *a, const void *b, size_t size, const char *ea,
                                const char *eb, const char *file, int line)
{
    const unsigned char *x = a, *y = b;
    for (size_t i = 0; i < size; i++)
        if (x[i] != y[i])
            nocmocka_fail(file, line, "%s and %s differ at byte %zu of %zu (0x%02x, 0x%02x)", ea,
                          eb, i, size, x[i], y[i]);
}
#define assert_memory_equal(a, b, size)                                                    \
    nocmocka_mem((a), (b), (size_t)(size), #a, #b, __FILE__, __LINE__)

/* 1 when the test ran to its end, 0 when an assertion failed in it. Its own
 * function, so that no local of the runner lives across the longjmp. */
static inline int nocmocka_call(CMUnitTestFunction f, void **state)
{
    if (setjmp(nocmocka_jump) != 0)
        return 0;
    f(state);
    return 1;
}

/* Runs every test (each with its own setup and teardown, and the group's
 * around them all); returns how many failed. */
static inline int nocmocka_run(const char *group, const struct CMUnitTest *tests, size_t count,
                               CMFixtureFunction group_setup, CMFixtureFunction group_teardown)
{
    void *group_state = NULL;
    size_t failures = 0;
    printf("[==========] %s: running %zu test(s).\n", group, count);
    if (group_setup && group_setup(&group_state) != 0) {
        printf("[  ERROR   ] %s: group setup failed\n", group);
        return (int)count;
    }
    for (size_t i = 0; i < count; i++) {
        void *state = tests[i].initial_state;
        int ok = 1;
        printf("[ RUN      ] %s\n", tests[i].name);
        fflush(stdout);
        nocmocka_failed = 0;
        if (tests[i].setup_func && tests[i].setup_func(&state) != 0) {
            ok = 0;
        } else {
            ok = nocmocka_call(tests[i].test_func, &state);
        }
        if (tests[i].teardown_func && tests[i].teardown_func(&state) != 0)
            ok = 0;
        if (ok && !nocmocka_failed) {
            printf("[       OK ] %s\n", tests[i].name);
        } else {
            printf("[  FAILED  ] %s\n", tests[i].name);
            failures++;
        }
        fflush(stdout);
    }
    if (group_teardown && group_teardown(&group_state) != 0)
        failures++;
    printf("[==========] %s: %zu test(s) run, %zu failed.\n", group, count, failures);
    return (int)failures;
}
#define cmocka_run_group_tests(tests, setup, teardown)                                     \
    nocmocka_run(#tests, (tests), sizeof(tests) / sizeof((tests)[0]), (setup), (teardown))

#endif
