/* Private to the shader module: text built up in a growing buffer, for the
 * emitters (shader.c, fixed_export.c). A write that fails (out of memory)
 * marks the sink failed and every later write does nothing, so an emitter
 * checks once, at the end. */
#ifndef GLINT_SHADER_SINK_H
#define GLINT_SHADER_SINK_H

#include <stdarg.h>
#include <stddef.h>

#include "../common/error.h"

typedef struct glint__sink {
    char *buf; /* malloc'ed, NUL-terminated once anything is written */
    size_t len, cap;
    int failed;
} glint__sink;

void glint__sink_vput(glint__sink *s, const char *fmt, va_list ap);
void glint__sink_put(glint__sink *s, const char *fmt, ...) GLINT__PRINTF(2, 3);

#endif
