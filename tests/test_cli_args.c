/* The option helpers every command shares (cli/args.c) and the name tests
 * of src/common/text.h: an enumerated option's value found by its name and
 * refused with the list of those that exist, and suffixes in and out of
 * case. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "../cli/cli.h"
#include "../src/common/text.h"

static const cli_option options[] = {{0}};
static const cli_command command = {.name = "args-test", .options = options};

static const cli_choice colours[] = {{"red", 3}, {"green", -1}, {"blue-ish", 70}, {NULL, 0}};

/* What cli_parse_choice wrote on stderr, in text (at most size - 1 bytes). */
static int parse_capturing(const char *s, int *out, char *text, size_t size)
{
    fflush(stderr);
    int saved = dup(2);
    FILE *f = tmpfile();
    assert_non_null(f);
    dup2(fileno(f), 2);
    int status = cli_parse_choice(&command, "--colour", s, "colour", colours, out);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    rewind(f);
    size_t got = fread(text, 1, size - 1, f);
    text[got] = '\0';
    fclose(f);
    return status;
}

static void a_choice_is_found_by_its_whole_name(void **state)
{
    (void)state;
    char text[512];
    int v = 0;
    assert_int_equal(parse_capturing("green", &v, text, sizeof text), 0);
    assert_int_equal(v, -1);
    assert_string_equal(text, "");
    assert_int_equal(parse_capturing("blue-ish", &v, text, sizeof text), 0);
    assert_int_equal(v, 70);
    assert_int_equal(parse_capturing("red", &v, text, sizeof text), 0);
    assert_int_equal(v, 3);
}

static void another_value_is_refused_naming_every_choice(void **state)
{
    (void)state;
    static const char *const bad[] = {"Red", "gree", "greens", "", "blue"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[512], want[512];
        int v = 12345;
        assert_int_equal(parse_capturing(bad[i], &v, text, sizeof text), CLI_EXIT_USAGE);
        assert_int_equal(v, 12345);
        snprintf(want, sizeof want,
                 "glint args-test: --colour: unknown colour '%s' (valid: red, green, blue-ish)\n"
                 "Try 'glint args-test --help'.\n",
                 bad[i]);
        assert_string_equal(text, want);
    }
}

static void suffixes_byte_for_byte_and_in_any_case(void **state)
{
    (void)state;
    assert_true(glint__ends_with("fig-lobe.png", ".png"));
    assert_true(glint__ends_with(".png", ".png"));
    assert_true(glint__ends_with("a/.", "/."));
    assert_true(glint__ends_with("x", ""));
    assert_false(glint__ends_with("png", ".png"));
    assert_false(glint__ends_with("fig.PNG", ".png"));
    assert_false(glint__ends_with("a.png.svg", ".png"));
    assert_true(glint__ends_with_nocase("fig.PNG", ".png"));
    assert_true(glint__ends_with_nocase("x.PfM", ".pfm"));
    assert_false(glint__ends_with_nocase("x.pf", ".pfm"));
    assert_false(glint__ends_with_nocase("x.pfm.txt", ".pfm"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_choice_is_found_by_its_whole_name),
        cmocka_unit_test(another_value_is_refused_naming_every_choice),
        cmocka_unit_test(suffixes_byte_for_byte_and_in_any_case),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
