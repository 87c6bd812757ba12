/* Private: tests on names that several layers make (a file's extension, a
 * path's last part), in one place so that they agree. */
#ifndef GLINT_COMMON_TEXT_H
#define GLINT_COMMON_TEXT_H

#include <string.h>
#include <strings.h>

/* 1 if s ends with suffix, byte for byte. */
static inline int glint__ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

/* The same in any case of ASCII letters (".PNG" ends in ".png"). */
static inline int glint__ends_with_nocase(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

#endif
