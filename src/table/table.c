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

void glint_table_print(const glint_table *t, glint_table_format format, FILE *to)
{
    size_t rows = t->ncols ? t->ncells / t->ncols : 0;
    const glint_column *col = t->columns;
    char *const *cell = t->cells;

    if (format == GLINT_TABLE_CSV) {
        for (size_t c = 0; c < t->ncols; c++) {
            if (c)
                fputc(',', to);
            print_csv_cell(col[c].name, to);
        }
        fputc('\n', to);
        for (size_t r = 0; r < rows; r++) {
            for (size_t c = 0; c < t->ncols; c++) {
                if (c)
                    fputc(',', to);
                print_csv_cell(cell[r * t->ncols + c], to);
            }
            fputc('\n', to);
        }
        return;
    }

    if (format == GLINT_TABLE_JSON) {
        fputs("[", to);
        for (size_t r = 0; r < rows; r++) {
            fputs(r ? ",\n  {" : "\n  {", to);
            for (size_t c = 0; c < t->ncols; c++) {
                if (c)
                    fputs(", ", to);
                glint_json_string(col[c].name, to);
                fputs(": ", to);
                if (col[c].kind == GLINT_COLUMN_NUMBER)
                    print_json_number(cell[r * t->ncols + c], to);
                else
                    glint_json_string(cell[r * t->ncols + c], to);
            }
            fputc('}', to);
        }
        fputs(rows ? "\n]\n" : "]\n", to);
        return;
    }

    if (format == GLINT_TABLE_HTML) {
        fputs("<table>\n<thead><tr>", to);
        for (size_t c = 0; c < t->ncols; c++) {
            fputs("<th>", to);
            glint_html_text(col[c].name, to);
            fputs("</th>", to);
        }
        fputs("</tr></thead>\n<tbody>\n", to);
        for (size_t r = 0; r < rows; r++) {
            fputs("<tr>", to);
            for (size_t c = 0; c < t->ncols; c++) {
                fputs(col[c].kind == GLINT_COLUMN_NUMBER ? "<td class=\"num\">" : "<td>", to);
                glint_html_text(cell[r * t->ncols + c], to);
                fputs("</td>", to);
            }
            fputs("</tr>\n", to);
        }
        fputs("</tbody>\n</table>\n", to);
        return;
    }

    if (format == GLINT_TABLE_MARKDOWN) {
        for (size_t r = 0; r <= rows + 1; r++) {
            fputc('|', to);
            for (size_t c = 0; c < t->ncols; c++) {
                if (r == 1) {
                    fputs(col[c].kind == GLINT_COLUMN_NUMBER ? " ---: |" : " --- |", to);
                    continue;
                }
                const char *s = r == 0 ? col[c].name : cell[(r - 2) * t->ncols + c];
                fputc(' ', to);
                for (; *s; s++) {
                    if (*s == '|')
                        fputc('\\', to);
                    fputc(*s == '\n' ? ' ' : *s, to);
                }
                fputs(" |", to);
            }
            fputc('\n', to);
        }
        return;
    }

    size_t ncols = t->ncols;
    size_t *width = calloc(ncols ? ncols : 1, sizeof *width);
    if (!width) { /* no memory for alignment: print as CSV rather than nothing */
        glint_table_print(t, GLINT_TABLE_CSV, to);
        return;
    }
    for (size_t c = 0; c < ncols; c++) {
        width[c] = strlen(col[c].name);
        for (size_t r = 0; r < rows; r++) {
            size_t w = strlen(cell[r * t->ncols + c]);
            width[c] = w > width[c] ? w : width[c];
        }
    }
    for (size_t r = 0; r <= rows; r++) {
        for (size_t c = 0; c < ncols; c++) {
            const char *s = r == 0 ? col[c].name : cell[(r - 1) * t->ncols + c];
            int w = (int)width[c];
            if (c)
                fputs("  ", to);
            if (col[c].kind == GLINT_COLUMN_NUMBER)
                fprintf(to, "%*s", w, s);
            else if (c + 1 == ncols)
                fputs(s, to);
            else
                fprintf(to, "%-*s", w, s);
        }
        fputc('\n', to);
    }
    free(width);
}
