/* The table writer (src/table): each format against text written out by
 * hand, and the metrics' table against values formatted here. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../src/table/table.h"

static const glint_column cols[] = {{"model", GLINT_COLUMN_TEXT}, {"v", GLINT_COLUMN_NUMBER}};

/* The table printed in `format`, as a string (the caller frees it). */
static char *printed(const glint_table *t, glint_table_format format)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    assert_non_null(f);
    glint_table_print(t, format, f);
    fclose(f);
    return buf;
}

/* Two rows: a name that needs quoting everywhere, and a NaN. */
static void fill_two(glint_table *t)
{
    glint_table_init(t, cols, 2);
    assert_int_equal(glint_table_cell(t, "%s", "a,\"b\"|c"), 0);
    assert_int_equal(glint_table_cell(t, "%d", 12), 0);
    assert_int_equal(glint_table_cell(t, "%s", "x"), 0);
    assert_int_equal(glint_table_cell(t, "%s", "nan"), 0);
}

static void csv_quotes_as_rfc4180(void **state)
{
    (void)state;
    glint_table t;
    fill_two(&t);
    char *s = printed(&t, GLINT_TABLE_CSV);
    assert_string_equal(s, "model,v\n\"a,\"\"b\"\"|c\",12\nx,nan\n");
    free(s);
    glint_table_free(&t);
}

static void json_numbers_bare_and_nan_null(void **state)
{
    (void)state;
    glint_table t;
    fill_two(&t);
    char *s = printed(&t, GLINT_TABLE_JSON);
    assert_string_equal(s, "[\n  {\"model\": \"a,\\\"b\\\"|c\", \"v\": 12},\n"
                           "  {\"model\": \"x\", \"v\": null}\n]\n");
    free(s);
    glint_table_free(&t);
}

static void markdown_escapes_pipes_and_aligns_numbers_right(void **state)
{
    (void)state;
    glint_table t;
    fill_two(&t);
    char *s = printed(&t, GLINT_TABLE_MARKDOWN);
    assert_string_equal(s, "| model | v |\n| --- | ---: |\n| a,\"b\"\\|c | 12 |\n| x | nan |\n");
    free(s);
    glint_table_free(&t);
}

static void html_escapes_text(void **state)
{
    (void)state;
    glint_table t;
    glint_table_init(&t, cols, 2);
    assert_int_equal(glint_table_cell(&t, "%s", "<a&b>"), 0);
    assert_int_equal(glint_table_cell(&t, "%s", "1"), 0);
    char *s = printed(&t, GLINT_TABLE_HTML);
    assert_string_equal(s, "<table>\n<thead><tr><th>model</th><th>v</th></tr></thead>\n<tbody>\n"
                           "<tr><td>&lt;a&amp;b&gt;</td><td class=\"num\">1</td></tr>\n"
                           "</tbody>\n</table>\n");
    free(s);
    glint_table_free(&t);
}

/* Text to the left, padded to the widest cell; numbers to the right; the
 * last text column unpadded. */
static void aligned_pads_to_the_widest_cell(void **state)
{
    (void)state;
    glint_table t;
    glint_table_init(&t, cols, 2);
    assert_int_equal(glint_table_cell(&t, "%s", "schlick"), 0);
    assert_int_equal(glint_table_cell(&t, "%s", "1.5"), 0);
    assert_int_equal(glint_table_cell(&t, "%s", "sg"), 0);
    assert_int_equal(glint_table_cell(&t, "%s", "-12.25"), 0);
    char *s = printed(&t, GLINT_TABLE_ALIGNED);
    assert_string_equal(s, "model         v\n"
                           "schlick     1.5\n"
                           "sg       -12.25\n");
    free(s);
    glint_table_free(&t);
}

/* Rows written a block at a time: the same text as the whole table at once
 * in every format (each written out by hand above); the aligned format's
 * width from the header and the rows so far, or from what the caller says
 * of rows to come. */
static void a_stream_of_blocks_writes_the_same_text(void **state)
{
    (void)state;
    const glint_table_format formats[] = {GLINT_TABLE_CSV, GLINT_TABLE_JSON,
                                          GLINT_TABLE_MARKDOWN, GLINT_TABLE_HTML,
                                          GLINT_TABLE_ALIGNED};
    for (size_t k = 0; k < sizeof formats / sizeof formats[0]; k++) {
        glint_table whole;
        fill_two(&whole);
        char *want = printed(&whole, formats[k]);
        glint_table_free(&whole);
        char *buf = NULL;
        size_t size = 0;
        FILE *f = open_memstream(&buf, &size);
        assert_non_null(f);
        glint_table_stream st;
        glint_table_stream_begin(&st, formats[k], f);
        glint_table_stream_widen(&st, 0, strlen("a,\"b\"|c"));
        glint_table_stream_widen(&st, 1, strlen("nan")); /* the second block's */
        glint_table t;
        glint_table_init(&t, cols, 2);
        assert_int_equal(glint_table_cell(&t, "%s", "a,\"b\"|c") | glint_table_cell(&t, "12"), 0);
        glint_table_stream_rows(&st, &t);
        assert_int_equal(t.ncells, 0);
        assert_int_equal(glint_table_cell(&t, "x") | glint_table_cell(&t, "nan"), 0);
        glint_table_stream_rows(&st, &t);
        glint_table_stream_end(&st, &t);
        glint_table_free(&t);
        fclose(f);
        if (strcmp(buf, want) != 0)
            fail_msg("format %d: streamed\n%s\nwhole\n%s", (int)formats[k], buf, want);
        free(buf);
        free(want);
    }
    /* no rows at all: the header, and JSON's empty array */
    glint_table t;
    glint_table_init(&t, cols, 2);
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    glint_table_stream st;
    glint_table_stream_begin(&st, GLINT_TABLE_JSON, f);
    glint_table_stream_end(&st, &t);
    fclose(f);
    assert_string_equal(buf, "[]\n");
    free(buf);
}

static void g9_names_nan_and_infinities(void **state)
{
    (void)state;
    char buf[32];
    glint_format_g9(buf, sizeof buf, NAN);
    assert_string_equal(buf, "nan");
    glint_format_g9(buf, sizeof buf, -NAN);
    assert_string_equal(buf, "nan");
    glint_format_g9(buf, sizeof buf, -INFINITY);
    assert_string_equal(buf, "-inf");
    glint_format_g9(buf, sizeof buf, 1.0 / 3.0);
    assert_string_equal(buf, "0.333333333");
}

/* One model, one n: the metrics' row in CSV is each value as %.9g, and
 * for people epi_max_rel is a percentage with three decimals. */
static void metrics_table_formats_each_metric(void **state)
{
    (void)state;
    glint_metrics m;
#define SET_METRIC(ID, name, help) m.name = 0.125 * (GLINT_METRIC_##ID + 1);
    GLINT_METRICS(SET_METRIC)
#undef SET_METRIC
    const glint_model *model = glint_model_find("schlick");
    const double n = 20;
    glint_table t;
    assert_int_equal(glint_metrics_table(&t, &model, 1, &n, 1, &m, GLINT_TABLE_CSV), 0);
    assert_int_equal(t.ncols, 2 + GLINT_METRIC_COUNT);
    assert_string_equal(t.cells[0], "schlick");
    assert_string_equal(t.cells[1], "20");
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        char want[32];
        snprintf(want, sizeof want, "%.9g", 0.125 * (k + 1));
        assert_string_equal(t.cells[2 + k], want);
        assert_string_equal(t.columns[2 + k].name, glint_metric_name((glint_metric)k));
    }
    glint_table_free(&t);
    assert_int_equal(glint_metrics_table(&t, &model, 1, &n, 1, &m, GLINT_TABLE_ALIGNED), 0);
    assert_string_equal(t.cells[2 + GLINT_METRIC_EPI_MAX_REL], "12.500 %");
    glint_table_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(csv_quotes_as_rfc4180),
        cmocka_unit_test(json_numbers_bare_and_nan_null),
        cmocka_unit_test(markdown_escapes_pipes_and_aligns_numbers_right),
        cmocka_unit_test(html_escapes_text),
        cmocka_unit_test(aligned_pads_to_the_widest_cell),
        cmocka_unit_test(a_stream_of_blocks_writes_the_same_text),
        cmocka_unit_test(g9_names_nan_and_infinities),
        cmocka_unit_test(metrics_table_formats_each_metric),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
