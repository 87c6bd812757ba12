/* Exponent lists from -n N... and --n-range A:B[:STEP|:logK], shared by the
 * commands that sweep. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "glint/analysis.h"

/* More rows than this is a typing mistake, not a study. */
#define CLI_MAX_EXPONENTS 10000000u

static int grow(const cli_command *cmd, cli_exponents *e, size_t more)
{
    if (e->count + more > CLI_MAX_EXPONENTS)
        return cli_usage_error(cmd, "more than %u exponents asked for", CLI_MAX_EXPONENTS);
    if (e->count + more <= e->cap)
        return 0;
    size_t cap = e->cap ? e->cap : 16;
    while (cap < e->count + more)
        cap *= 2;
    double *n = realloc(e->n, cap * sizeof *n);
    if (!n)
        return cli_fail(cmd, "out of memory");
    e->n = n;
    e->cap = cap;
    return 0;
}

int cli_exponents_add(const cli_command *cmd, cli_exponents *e, const char *opt,
                      const char *text)
{
    double n;
    int status = cli_parse_number(cmd, opt, text, &n);
    if (status)
        return status;
    glint_error err;
    if (glint_analysis_check_exponent(n, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s %s: %s", opt, text, err.message);
    if ((status = grow(cmd, e, 1)) != 0)
        return status;
    e->n[e->count++] = n;
    return 0;
}

/* Splits "A:B[:C]" into up to three parts (copies in buf). */
static int split_range(char *buf, char **parts)
{
    int count = 0;
    for (char *s = buf;; ) {
        if (count == 3)
            return -1;
        parts[count++] = s;
        char *colon = strchr(s, ':');
        if (!colon)
            break;
        *colon = '\0';
        s = colon + 1;
    }
    return count;
}

int cli_exponents_add_range(const cli_command *cmd, cli_exponents *e, const char *opt,
                            const char *text)
{
    char buf[128], *parts[3];
    const char *form = "A:B, A:B:STEP or A:B:logK (K values per decade)";
    if (strlen(text) >= sizeof buf)
        return cli_usage_error(cmd, "%s '%s': too long", opt, text);
    strcpy(buf, text);
    int count = split_range(buf, parts);
    if (count < 2)
        return cli_usage_error(cmd, "%s '%s': expected %s", opt, text, form);
    double a, b, step = 1.0;
    int log_steps = 0;
    for (int i = 0; i < 2; i++) {
        const char *why = cli_read_number(parts[i], i ? &b : &a);
        if (why)
            return cli_usage_error(cmd, "%s '%s': %s '%s' %s (%s)", opt, text, i ? "B" : "A",
                                   parts[i], why, form);
    }
    if (count == 3) {
        const char *s = parts[2];
        if (strncmp(s, "log", 3) == 0) {
            log_steps = 1;
            s += 3;
        }
        const char *why = cli_read_number(s, &step);
        if (why)
            return cli_usage_error(cmd, "%s '%s': %s '%s' %s (%s)", opt, text,
                                   log_steps ? "K" : "STEP", s, why, form);
    }
    glint_error err;
    if (glint_analysis_check_exponent(a, &err) != GLINT_OK ||
        glint_analysis_check_exponent(b, &err) != GLINT_OK)
        return cli_usage_error(cmd, "%s '%s': %s", opt, text, err.message);
    if (a > b)
        return cli_usage_error(cmd, "%s '%s': A must not exceed B", opt, text);
    size_t total = log_steps ? glint_n_range_log(a, b, step, NULL, 0)
                             : glint_n_range_linear(a, b, step, NULL, 0);
    if (total == 0)
        return cli_usage_error(cmd, "%s '%s': %s must be %s", opt, text,
                               log_steps ? "K" : "STEP",
                               log_steps ? "a whole number >= 1" : "finite and > 0, and not so "
                                                                    "small that the range has "
                                                                    "billions of values");
    int status = grow(cmd, e, total);
    if (status)
        return status;
    if (log_steps)
        glint_n_range_log(a, b, step, e->n + e->count, total);
    else
        glint_n_range_linear(a, b, step, e->n + e->count, total);
    e->count += total;
    return 0;
}

int cli_exponents_default(const cli_command *cmd, cli_exponents *e)
{
    const double *def;
    size_t count = glint_default_exponents(&def);
    int status = grow(cmd, e, count);
    if (status)
        return status;
    for (size_t i = 0; i < count; i++)
        e->n[e->count++] = def[i];
    return 0;
}

void cli_exponents_free(cli_exponents *e)
{
    free(e->n);
    e->n = NULL;
    e->count = e->cap = 0;
}
