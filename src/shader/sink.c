/* The emitters' text buffer (sink.h). */
#include "sink.h"

#include <stdio.h>
#include <stdlib.h>

void glint__sink_vput(glint__sink *s, const char *fmt, va_list ap)
{
    if (s->failed)
        return;
    va_list copy;
    va_copy(copy, ap);
    int need = vsnprintf(NULL, 0, fmt, copy);
    va_end(copy);
    if (need < 0) {
        s->failed = 1;
        return;
    }
    if (s->len + (size_t)need + 1 > s->cap) {
        size_t cap = s->cap ? s->cap : 1024;
        while (cap < s->len + (size_t)need + 1)
            cap *= 2;
        char *grown = realloc(s->buf, cap);
        if (!grown) {
            s->failed = 1;
            return;
        }
        s->buf = grown;
        s->cap = cap;
    }
    vsnprintf(s->buf + s->len, s->cap - s->len, fmt, ap);
    s->len += (size_t)need;
}

void glint__sink_put(glint__sink *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    glint__sink_vput(s, fmt, ap);
    va_end(ap);
}
