/* table.h — rows of preformatted cells, written for people (an aligned
 * table, Markdown, HTML) or for tools (CSV, JSON), and the tables of the
 * metrics and of the fits that the commands and the report print.
 *
 *     static const glint_column cols[] = {{"model", GLINT_COLUMN_TEXT},
 *                                         {"psnr_db", GLINT_COLUMN_NUMBER}};
 *     glint_table t;
 *     glint_table_init(&t, cols, 2);
 *     int bad = glint_table_cell(&t, "%s", "schlick") | glint_table_cell(&t, "%.2f", 41.5);
 *     if (!bad)
 *         glint_table_print(&t, GLINT_TABLE_CSV, stdout);
 *     glint_table_free(&t);
 *
 * Nothing here reads options or decides exit statuses: that is the
 * command's. Internal to the tool (not installed).
 */
#ifndef GLINT_TABLE_H
#define GLINT_TABLE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "glint/analysis.h"

#if defined(__GNUC__)
#define GLINT_TABLE_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define GLINT_TABLE_PRINTF(f, a)
#endif

/* The first four in the order of the commands' --format values. */
typedef enum glint_table_format {
    GLINT_TABLE_ALIGNED,  /* columns padded to one width, numbers to the right */
    GLINT_TABLE_CSV,      /* RFC 4180 quoting, a header row of names */
    GLINT_TABLE_JSON,     /* an array of objects keyed by column name */
    GLINT_TABLE_MARKDOWN, /* a GitHub-style pipe table */
    GLINT_TABLE_HTML      /* a <table> (for the report) */
} glint_table_format;

/* 1 for the formats meant for people (aligned, Markdown, HTML): their cells
 * are rounded; CSV and JSON give every value as %.9g. */
int glint_table_for_people(glint_table_format format);

typedef enum glint_column_kind { GLINT_COLUMN_TEXT, GLINT_COLUMN_NUMBER } glint_column_kind;

typedef struct glint_column {
    const char *name;
    glint_column_kind kind;
} glint_column;

/* JSON prints a number column's cells bare, "nan", "inf" and "-inf" as
 * null. */
typedef struct glint_table {
    const glint_column *columns;
    size_t ncols;
    char **cells;       /* nrows * ncols, owned */
    size_t ncells, cap; /* cells filled so far; rows are ncells / ncols */
} glint_table;

void glint_table_init(glint_table *t, const glint_column *columns, size_t ncols);
/* Appends one cell to the current row (rows fill left to right). Returns 0,
 * or -1 when out of memory. */
int glint_table_cell(glint_table *t, const char *fmt, ...) GLINT_TABLE_PRINTF(2, 3);
void glint_table_print(const glint_table *t, glint_table_format format, FILE *to);
/* A number cell: four significant digits for people (aligned, Markdown,
 * HTML), %.9g for tools, empty for NaN (a value not measured). 0, or -1
 * when out of memory. */
int glint_table_number(glint_table *t, glint_table_format format, double v);
void glint_table_free(glint_table *t);

/* A table too long to hold, written a block of rows at a time: the same
 * bytes as glint_table_print of all the rows, but that the aligned
 * format's widths are those of the header and the rows so far (a later,
 * wider cell pushes its row out of line).
 *
 *     glint_table_stream st;
 *     glint_table_stream_begin(&st, GLINT_TABLE_CSV, stdout);
 *     for (each block) { fill t; glint_table_stream_rows(&st, &t); }
 *     glint_table_stream_end(&st, &t);   // t: for the header of no rows
 */
enum { GLINT_TABLE_MAX_COLUMNS = 64 }; /* aligned: columns past this are not padded */
typedef struct glint_table_stream {
    glint_table_format format;
    FILE *to;
    int started;  /* the header is out */
    size_t rows;  /* rows written */
    size_t width[GLINT_TABLE_MAX_COLUMNS];
} glint_table_stream;
void glint_table_stream_begin(glint_table_stream *s, glint_table_format format, FILE *to);
/* The aligned format: column `column` at least `width` wide (what the
 * caller knows of rows to come: the longest name). */
void glint_table_stream_widen(glint_table_stream *s, size_t column, size_t width);
/* Writes t's rows (the header first, once) and empties t, keeping its
 * columns and storage for the next block. */
void glint_table_stream_rows(glint_table_stream *s, glint_table *t);
/* What closes the table (JSON's ']', HTML's end tags; the header of a
 * table that had no rows). */
void glint_table_stream_end(glint_table_stream *s, const glint_table *t);

/* s with <, >, & and " escaped for HTML. */
void glint_html_text(const char *s, FILE *to);
/* s as a JSON string, quoted and escaped. */
void glint_json_string(const char *s, FILE *to);
/* %.9g, with NaN always printed as "nan" and infinities as "inf"/"-inf". */
void glint_format_g9(char *buf, size_t size, double v);

/* ---- the tables of the metrics and of the fits ---- */

/* The rows of 'glint error' (metrics[i * n_count + j] for models[i] at
 * n[j]), formatted for `format`: %.9g for tools, percentages and rounded
 * values for people. Returns 0, or -1 when out of memory. */
int glint_metrics_table(glint_table *t, const glint_model *const *models, size_t model_count,
                        const double *n, size_t n_count, const glint_metrics *metrics,
                        glint_table_format format);
/* The rows of 'glint error --fixed' (errors[i * n_count + j] for forms[i],
 * integer forms as models, at n[j]): the metrics' columns as above, then
 * max_lsb (the implementation error, LSB of Q0.16) and worst_c (the Q0.16
 * input where it occurs). Returns 0, or -1 when out of memory. */
int glint_fixed_error_table(glint_table *t, const glint_model *const *forms, size_t form_count,
                            const uint32_t *n, size_t n_count, const glint_fixed_error *errors,
                            glint_table_format format);
/* The rows of 'glint fit', one per n: model, n, metric, one column per
 * fitted parameter (named by it), value, published_NAME per parameter,
 * published_value, at_bound. Every fit must have fitted the same
 * parameters. The column names live in static storage: one such table at
 * a time. */
int glint_fit_table(glint_table *t, const glint_model *model, glint_metric metric,
                    const double *n, const glint_fit_result *fits, size_t count,
                    glint_table_format format);

#endif
