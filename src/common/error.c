#include "error.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* How much of a message that does not fit is kept from its start; the rest
 * of the room goes to its end, where the reason is ("cannot write 'PATH':
 * No such file or directory"). */
#define KEEP_HEAD 80

/* n, moved back to the start of the UTF-8 character that holds byte n. */
static size_t char_start(const char *s, size_t n)
{
    while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80)
        n--;
    return n;
}

/* text (len bytes) into out (GLINT_ERROR_MESSAGE_SIZE): whole when it fits,
 * else its start, "...", and its end, cut at character boundaries. */
static void shorten(const char *text, size_t len, char *out)
{
    const size_t size = GLINT_ERROR_MESSAGE_SIZE;
    if (len < size) {
        memcpy(out, text, len + 1);
        return;
    }
    size_t head = char_start(text, KEEP_HEAD);
    size_t tail_room = size - 1 - head - 3;
    size_t tail_at = len - tail_room;
    while (tail_at < len && ((unsigned char)text[tail_at] & 0xC0) == 0x80)
        tail_at++;
    memcpy(out, text, head);
    memcpy(out + head, "...", 3);
    memcpy(out + head + 3, text + tail_at, len - tail_at + 1);
}

/* text (len bytes) with its control bytes written out (\t, \n, \r, \xHH;
 * a UTF-8 C1 control as \u0080 to \u009f): a message quotes what users
 * typed or files held, and those bytes would move the cursor or colour the
 * terminal that shows it. Then shortened into out. */
static void escape_and_shorten(const char *text, size_t len, char *out)
{
    char local[4 * 1024 + 1];
    char *esc = len < 1024 ? local : malloc(4 * len + 1);
    if (!esc) {
        shorten(text, len, out);
        for (char *p = out; *p; p++) /* at least harmless */
            if ((unsigned char)*p < 0x20 || *p == 0x7f)
                *p = '?';
        return;
    }
    size_t w = 0;
    for (size_t i = 0; i < len; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (ch == '\t' || ch == '\n' || ch == '\r') {
            esc[w++] = '\\';
            esc[w++] = ch == '\t' ? 't' : ch == '\n' ? 'n' : 'r';
        } else if (ch < 0x20 || ch == 0x7f) {
            w += (size_t)snprintf(esc + w, 5, "\\x%02x", ch);
        } else if (ch == 0xc2 && i + 1 < len && (unsigned char)text[i + 1] >= 0x80 &&
                   (unsigned char)text[i + 1] <= 0x9f) {
            w += (size_t)snprintf(esc + w, 7, "\\u%04x", (unsigned char)text[++i]);
        } else {
            esc[w++] = (char)ch;
        }
    }
    esc[w] = '\0';
    shorten(esc, w, out);
    if (esc != local)
        free(esc);
}

glint_result glint__fail(glint_error *err, glint_result code, const char *fmt, ...)
{
    if (!err)
        return code;
    err->code = code;
    err->position = -1;
    char local[1024];
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(local, sizeof local, fmt, ap);
    va_end(ap);
    if (len < 0) {
        snprintf(err->message, sizeof err->message, "%s", glint_result_name(code));
        return code;
    }
    if ((size_t)len < sizeof local) {
        escape_and_shorten(local, (size_t)len, err->message);
        return code;
    }
    /* a long path or formula: the whole text, to keep its end */
    char *whole = malloc((size_t)len + 1);
    if (whole) {
        va_start(ap, fmt);
        vsnprintf(whole, (size_t)len + 1, fmt, ap);
        va_end(ap);
        escape_and_shorten(whole, (size_t)len, err->message);
        free(whole);
    } else {
        escape_and_shorten(local, sizeof local - 1, err->message);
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
    case GLINT_ERR_NO_MEMORY: return "out of memory";
    }
    return "unknown result";
}
