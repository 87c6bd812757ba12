/* glint shader --check (shader_check.c): the models' exported GLSL and
 * HLSL run value by value on lavapipe, their table printed. */
#ifndef GLINT_CLI_SHADER_CHECK_H
#define GLINT_CLI_SHADER_CHECK_H

#include <stddef.h>

#include "../src/table/table.h"
#include "cli.h"

/* langs: the --lang values given (none: glsl and hlsl); models: -m's, the
 * table's rows without; stride 0: the default. Returns the exit status:
 * 1 when a row fails or nothing can run. */
int cli_shader_check(const cli_command *cmd, cli_models *models, const int *langs,
                     size_t lang_count, glint_table_format format, unsigned stride);

#endif
