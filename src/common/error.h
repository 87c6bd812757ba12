/* Private: filling a glint_error. */
#ifndef GLINT_COMMON_ERROR_H
#define GLINT_COMMON_ERROR_H

#include "glint/result.h"

#if defined(__GNUC__)
#define GLINT__PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define GLINT__PRINTF(f, a)
#endif

/* Sets err (when not NULL) to code and the formatted message; returns code.
 * A message longer than the field keeps its start and its end, where the
 * reason is, with "..." between: a long path never pushes the reason out. */
glint_result glint__fail(glint_error *err, glint_result code, const char *fmt, ...)
    GLINT__PRINTF(3, 4);

#endif
