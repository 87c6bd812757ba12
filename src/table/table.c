/* Output for people (aligned tables, Markdown, HTML) and for tools (CSV,
 * JSON), from one table of preformatted cells. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "table.h"

int glint_table_for_people(glint_table_format format)
{
    return format == GLINT_TABLE_ALIGNED || format == GLINT_TABLE_MARKDOWN ||
           format == GLINT_TABLE_HTML;
}

void glint_format_g9(char *buf, size_t size, double v)
{
    if (isnan(v))
        snprintf(buf, size, "nan");
    else if (isinf(v))
        snprintf(buf, size, v > 0 ? "inf" : "-inf");
    else
        snprintf(buf, size, "%.9g", v);
}

int glint_table_number(glint_table *t, glint_table_format format, double v)
{
    if (isnan(v))
        return glint_table_cell(t, "%s", "");
    if (glint_table_for_people(format))
        return glint_table_cell(t, "%.4g", v);
    char buf[40];
    glint_format_g9(buf, sizeof buf, v);
    return glint_table_cell(t, "%s", buf);
}

void glint_table_init(glint_table *t, const glint_column *columns, size_t ncols)
{
    t->columns = columns;
    t->ncols = ncols;
    t->cells = NULL;
    t->ncells = 0;
    t->cap = 0;
}

int glint_table_cell(glint_table *t, const char *fmt, ...)
{
    size_t used = t->ncells;
    if (used == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 64;
        char **cells = realloc(t->cells, cap * sizeof *cells);
        if (!cells)
            return -1;
        t->cells = cells;
        t->cap = cap;
    }
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (len < 0)
        return -1;
    char *cell = malloc((size_t)len + 1);
    if (!cell)
        return -1;
    va_start(ap, fmt);
    vsnprintf(cell, (size_t)len + 1, fmt, ap);
    va_end(ap);
    t->cells[t->ncells++] = cell;
    return 0;
}

void glint_table_free(glint_table *t)
{
    for (size_t i = 0; i < t->ncells; i++)
        free(t->cells[i]);
    free(t->cells);
    t->cells = NULL;
    t->ncells = t->cap = 0;
}

static void print_csv_cell(const char *s, FILE *to)
{
    if (!strpbrk(s, ",\"\r\n")) {
        fputs(s, to);
        return;
    }
    fputc('"', to);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', to);
        fputc(*s, to);
    }
    fputc('"', to);
}

void glint_json_string(const char *s, FILE *to)
{
    fputc('"', to);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(to, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", to);
        else if (c < 0x20)
            fprintf(to, "\\u%04x", c);
        else
            fputc(c, to);
    }
    fputc('"', to);
}

static void print_json_number(const char *s, FILE *to)
{
    if (strcmp(s, "nan") == 0 || strcmp(s, "inf") == 0 || strcmp(s, "-inf") == 0)
        fputs("null", to);
    else
        fputs(s, to);
}

void glint_html_text(const char *s, FILE *to)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", to); break;
        case '>': fputs("&gt;", to); break;
        case '&': fputs("&amp;", to); break;
        case '"': fputs("&quot;", to); break;
        default: fputc(*s, to);
        }
    }
}

void glint_table_stream_begin(glint_table_stream *s, glint_table_format format, FILE *to)
{
    memset(s, 0, sizeof *s);
    s->format = format;
    s->to = to;
}

void glint_table_stream_widen(glint_table_stream *s, size_t column, size_t width)
{
    if (column < GLINT_TABLE_MAX_COLUMNS && width > s->width[column])
        s->width[column] = width;
}

/* The aligned table's widths: the header's, then each block's widest. */
static void widen(glint_table_stream *s, const glint_table *t, size_t rows)
{
    for (size_t c = 0; c < t->ncols && c < GLINT_TABLE_MAX_COLUMNS; c++) {
        size_t w = strlen(t->columns[c].name);
        w = s->width[c] > w ? s->width[c] : w;
        for (size_t r = 0; r < rows; r++) {
            size_t len = strlen(t->cells[r * t->ncols + c]);
            w = len > w ? len : w;
        }
        s->width[c] = w;
    }
}

static void print_aligned_row(const glint_table_stream *s, const glint_table *t,
                              const char *const *row)
{
    for (size_t c = 0; c < t->ncols; c++) {
        const char *cell = row ? row[c] : t->columns[c].name;
        int w = c < GLINT_TABLE_MAX_COLUMNS ? (int)s->width[c] : 0;
        if (c)
            fputs("  ", s->to);
        if (t->columns[c].kind == GLINT_COLUMN_NUMBER)
            fprintf(s->to, "%*s", w, cell);
        else if (c + 1 == t->ncols)
            fputs(cell, s->to);
        else
            fprintf(s->to, "%-*s", w, cell);
    }
    fputc('\n', s->to);
}

static void print_markdown_row(const glint_table *t, const char *const *row, FILE *to)
{
    fputc('|', to);
    for (size_t c = 0; c < t->ncols; c++) {
        fputc(' ', to);
        for (const char *cell = row ? row[c] : t->columns[c].name; *cell; cell++) {
            if (*cell == '|')
                fputc('\\', to);
            fputc(*cell == '\n' ? ' ' : *cell, to);
        }
        fputs(" |", to);
    }
    fputc('\n', to);
}

/* What comes before the first row: the header. */
static void print_head(glint_table_stream *s, const glint_table *t)
{
    FILE *to = s->to;
    const glint_column *col = t->columns;
    s->started = 1;
    switch (s->format) {
    case GLINT_TABLE_CSV:
        for (size_t c = 0; c < t->ncols; c++) {
            if (c)
                fputc(',', to);
            print_csv_cell(col[c].name, to);
        }
        fputc('\n', to);
        break;
    case GLINT_TABLE_JSON: fputs("[", to); break;
    case GLINT_TABLE_HTML:
        fputs("<table>\n<thead><tr>", to);
        for (size_t c = 0; c < t->ncols; c++) {
            fputs("<th>", to);
            glint_html_text(col[c].name, to);
            fputs("</th>", to);
        }
        fputs("</tr></thead>\n<tbody>\n", to);
        break;
    case GLINT_TABLE_MARKDOWN:
        print_markdown_row(t, NULL, to);
        fputc('|', to);
        for (size_t c = 0; c < t->ncols; c++)
            fputs(col[c].kind == GLINT_COLUMN_NUMBER ? " ---: |" : " --- |", to);
        fputc('\n', to);
        break;
    case GLINT_TABLE_ALIGNED: print_aligned_row(s, t, NULL); break;
    }
}

/* t's rows, after the header (printed first if it was not). */
static void print_rows(glint_table_stream *s, const glint_table *t)
{
    size_t rows = t->ncols ? t->ncells / t->ncols : 0;
    FILE *to = s->to;
    const glint_column *col = t->columns;
    if (s->format == GLINT_TABLE_ALIGNED)
        widen(s, t, rows);
    if (!s->started)
        print_head(s, t);
    for (size_t r = 0; r < rows; r++, s->rows++) {
        const char *const *row = (const char *const *)t->cells + r * t->ncols;
        switch (s->format) {
        case GLINT_TABLE_CSV:
            for (size_t c = 0; c < t->ncols; c++) {
                if (c)
                    fputc(',', to);
                print_csv_cell(row[c], to);
            }
            fputc('\n', to);
            break;
        case GLINT_TABLE_JSON:
            fputs(s->rows ? ",\n  {" : "\n  {", to);
            for (size_t c = 0; c < t->ncols; c++) {
                if (c)
                    fputs(", ", to);
                glint_json_string(col[c].name, to);
                fputs(": ", to);
                if (col[c].kind == GLINT_COLUMN_NUMBER)
                    print_json_number(row[c], to);
                else
                    glint_json_string(row[c], to);
            }
            fputc('}', to);
            break;
        case GLINT_TABLE_HTML:
            fputs("<tr>", to);
            for (size_t c = 0; c < t->ncols; c++) {
                fputs(col[c].kind == GLINT_COLUMN_NUMBER ? "<td class=\"num\">" : "<td>", to);
                glint_html_text(row[c], to);
                fputs("</td>", to);
            }
            fputs("</tr>\n", to);
            break;
        case GLINT_TABLE_MARKDOWN: print_markdown_row(t, row, to); break;
        case GLINT_TABLE_ALIGNED: print_aligned_row(s, t, row); break;
        }
    }
}

void glint_table_stream_rows(glint_table_stream *s, glint_table *t)
{
    print_rows(s, t);
    for (size_t i = 0; i < t->ncells; i++)
        free(t->cells[i]);
    t->ncells = 0; /* the storage is kept for the next block */
}

void glint_table_stream_end(glint_table_stream *s, const glint_table *t)
{
    if (!s->started) {
        if (s->format == GLINT_TABLE_ALIGNED)
            widen(s, t, 0);
        print_head(s, t);
    }
    if (s->format == GLINT_TABLE_JSON)
        fputs(s->rows ? "\n]\n" : "]\n", s->to);
    else if (s->format == GLINT_TABLE_HTML)
        fputs("</tbody>\n</table>\n", s->to);
}

void glint_table_print(const glint_table *t, glint_table_format format, FILE *to)
{
    glint_table_stream st;
    glint_table_stream_begin(&st, format, to);
    print_rows(&st, t);
    glint_table_stream_end(&st, t);
}
