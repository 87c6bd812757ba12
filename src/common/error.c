#include "error.h"

#include <stdarg.h>
#include <stdio.h>

glint_result glint__fail(glint_error *err, glint_result code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        err->code = code;
        err->position = -1;
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return code;
}

const char *glint_result_name(glint_result result)
{
    switch (result) {
    case GLINT_OK: return "ok";
    case GLINT_ERR_DOMAIN: return "domain error";
    case GLINT_ERR_UNKNOWN_MODEL: return "unknown model";
    case GLINT_ERR_UNSUPPORTED: return "unsupported";
    case GLINT_ERR_INVALID: return "invalid argument";
    case GLINT_ERR_IO: return "input/output error";
    case GLINT_ERR_SYNTAX: return "syntax error";
    case GLINT_ERR_NOT_FINITE: return "not finite";
    }
    return "unknown result";
}
