/* glint/result.h — how every fallible glint call reports failure.
 *
 * A fallible function returns a glint_result and, when the caller passes a
 * glint_error, fills it with a message that names the value that was wrong.
 * Passing NULL for the error is always allowed. The message is owned by the
 * caller's struct; glint keeps no pointer to it. A message holds no control
 * bytes: those of the input it quotes are written out (\t, \n, \r, \x1b).
 *
 *     glint_error err;
 *     float y;
 *     if (glint_model_f32_checked(glint_model_find("sg"), 0.5f, -3.0f, &y, &err) != GLINT_OK)
 *         fprintf(stderr, "%s\n", err.message);   // "exponent n = -3 ..."
 */
#ifndef GLINT_RESULT_H
#define GLINT_RESULT_H

#include "glint/export.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum glint_result {
    GLINT_OK = 0,
    GLINT_ERR_DOMAIN,        /* a number outside its domain (n <= 0, NaN, inf) */
    GLINT_ERR_UNKNOWN_MODEL, /* a model name or id that is not in the table */
    GLINT_ERR_UNSUPPORTED,   /* e.g. a SIMD level this CPU or build lacks */
    GLINT_ERR_INVALID,       /* a NULL pointer or an inconsistent argument */
    GLINT_ERR_IO,            /* a file could not be read or written */
    GLINT_ERR_SYNTAX,        /* a formula or model spec that does not parse */
    GLINT_ERR_NOT_FINITE,    /* a model that gives inf or NaN where a lobe must be finite */
    GLINT_ERR_NO_MEMORY      /* an allocation failed: nothing was made, nothing is leaked */
} glint_result;

#define GLINT_ERROR_MESSAGE_SIZE 256

typedef struct glint_error {
    glint_result code;
    /* For GLINT_ERR_SYNTAX: the 0-based offset, in the text as given (the
     * message quotes it), of the place it names (so that a caller can put a
     * caret under it); -1 for every other error. */
    long position;
    char message[GLINT_ERROR_MESSAGE_SIZE];
} glint_error;

/* A short constant name for a result: "ok", "domain error", ... */
GLINT_API const char *glint_result_name(glint_result result);

#ifdef __cplusplus
}
#endif

#endif
