/* Out of memory: every allocation the library makes for a parsed, copied
 * or scaled model is made to fail in turn (the test is linked with
 * --wrap=malloc, calloc and realloc, which reach glint's objects, not the
 * harness), and each failure must come back as GLINT_ERR_NO_MEMORY with
 * nothing made and nothing leaked (the sanitizer pass checks the leaks). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glint/glint.h"

void *__real_malloc(size_t size);
void *__real_calloc(size_t count, size_t size);
void *__real_realloc(void *p, size_t size);
void *__wrap_malloc(size_t size);
void *__wrap_calloc(size_t count, size_t size);
void *__wrap_realloc(void *p, size_t size);

/* -1: every allocation succeeds; k >= 0: the one after k more fails. */
static long fail_in = -1;
static long calls;

static int fails_now(void)
{
    calls++;
    return fail_in >= 0 && fail_in-- == 0;
}

void *__wrap_malloc(size_t size)
{
    return fails_now() ? NULL : __real_malloc(size);
}

void *__wrap_calloc(size_t count, size_t size)
{
    return fails_now() ? NULL : __real_calloc(count, size);
}

void *__wrap_realloc(void *p, size_t size)
{
    return fails_now() ? NULL : __real_realloc(p, size);
}

typedef glint_result (*make_fn)(glint_model **out, glint_error *err);

static glint_result parse(glint_model **out, glint_error *err)
{
    return glint_model_parse("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5", out, err);
}

static glint_result copy(glint_model **out, glint_error *err)
{
    return glint_model_copy(glint_model_find("schlick-mod-k"), out, err);
}

static glint_result scaled(glint_model **out, glint_error *err)
{
    return glint_model_scaled(glint_model_find("schlick"), out, err);
}

/* Fails each of make's allocations in turn: a failure is either
 * GLINT_ERR_NO_MEMORY, which says so and makes nothing, or one the library
 * does without (a cache): then the model it made gives the same values as
 * one made with every allocation. */
static void each_allocation_fails_in_turn(make_fn make, const char *what)
{
    fail_in = -1;
    calls = 0;
    glint_model *whole = NULL, *m;
    glint_error err;
    assert_int_equal(make(&whole, &err), GLINT_OK);
    long needed = calls;
    if (needed == 0)
        fail_msg("%s allocates nothing: the test reaches none of its allocations", what);
    int refused = 0;
    for (long k = 0; k < needed; k++) {
        fail_in = k;
        m = NULL;
        glint_result r = make(&m, &err);
        fail_in = -1;
        if (r == GLINT_OK) {
            for (float c = 0.0f; c <= 1.0f; c += 0.125f)
                for (float n = 1.0f; n <= 1000.0f; n *= 10.0f)
                    if (m->f32(m, c, n) != whole->f32(whole, c, n))
                        fail_msg("%s with allocation %ld failing: %g at c = %g, n = %g", what,
                                 k + 1, (double)m->f32(m, c, n), (double)c, (double)n);
            glint_model_free(m);
            continue;
        }
        if (r != GLINT_ERR_NO_MEMORY)
            fail_msg("%s with allocation %ld of %ld failing: result %s (\"%s\")", what, k + 1,
                     needed, glint_result_name(r), err.message);
        assert_null(m);
        assert_non_null(strstr(err.message, "out of memory"));
        refused++;
    }
    glint_model_free(whole);
    if (refused == 0)
        fail_msg("%s: no allocation failure was refused", what);
}

static void a_parse_out_of_memory_says_so(void **state)
{
    (void)state;
    each_allocation_fails_in_turn(parse, "glint_model_parse");
}

static void a_copy_out_of_memory_says_so(void **state)
{
    (void)state;
    each_allocation_fails_in_turn(copy, "glint_model_copy");
}

static void a_scaled_model_out_of_memory_says_so(void **state)
{
    (void)state;
    each_allocation_fails_in_turn(scaled, "glint_model_scaled");
}

static void the_result_has_a_name(void **state)
{
    (void)state;
    assert_string_equal(glint_result_name(GLINT_ERR_NO_MEMORY), "out of memory");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_parse_out_of_memory_says_so),
        cmocka_unit_test(a_copy_out_of_memory_says_so),
        cmocka_unit_test(a_scaled_model_out_of_memory_says_so),
        cmocka_unit_test(the_result_has_a_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
