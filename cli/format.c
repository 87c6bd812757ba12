/* --format's values, and printing a command's one table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int cli_parse_format(const cli_command *cmd, const char *opt, const char *s,
                     glint_table_format *out)
{
    static const cli_choice formats[] = {{"table", GLINT_TABLE_ALIGNED},
                                         {"csv", GLINT_TABLE_CSV},
                                         {"json", GLINT_TABLE_JSON},
                                         {"markdown", GLINT_TABLE_MARKDOWN},
                                         {NULL, 0}};
    int format;
    int status = cli_parse_choice(cmd, opt, s, "format", formats, &format);
    if (!status)
        *out = (glint_table_format)format;
    return status;
}

int cli_table_finish(const cli_command *cmd, glint_table *t, int fill_failed,
                     glint_table_format format)
{
    if (!fill_failed)
        glint_table_print(t, format, stdout);
    glint_table_free(t);
    return fill_failed ? cli_fail(cmd, "out of memory") : CLI_EXIT_OK;
}

const char *cli_number_text(double v, char *buf, size_t size)
{
    for (int digits = 1; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, v);
        if (strtod(buf, NULL) == v || v != v) /* NaN: one digit says it */
            break;
    }
    return buf;
}
