/* Option parsing for every subcommand, from its cli_option list. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_parser_init(cli_parser *p, const cli_command *cmd, int argc, char **argv,
                     struct cli_models *models)
{
    p->cmd = cmd;
    p->argc = argc;
    p->argv = argv;
    p->next = 1;
    p->positional_only = 0;
    p->models = models;
    p->seen_count = 0;
}

void cli_put_escaped(FILE *to, const char *text)
{
    for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
        if (*p == '\t' || *p == '\n' || *p == '\r')
            fprintf(to, "\\%c", *p == '\t' ? 't' : *p == '\n' ? 'n' : 'r');
        else if (*p < 0x20 || *p == 0x7f)
            fprintf(to, "\\x%02x", *p);
        else if (*p == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f) /* a C1 control in UTF-8 */
            fprintf(to, "\\u%04x", *++p);
        else
            fputc(*p, to);
    }
}

/* "glint CMD: message": the message formatted, then written with its
 * control bytes escaped (it quotes what the user typed, or a file held). */
static void vreport(const cli_command *cmd, const char *fmt, va_list ap)
{
    char local[1024], *text = local;
    va_list again;
    va_copy(again, ap);
    int len = vsnprintf(local, sizeof local, fmt, ap);
    if (len >= (int)sizeof local && (text = malloc((size_t)len + 1)) != NULL)
        vsnprintf(text, (size_t)len + 1, fmt, again);
    va_end(again);
    fprintf(stderr, "glint %s: ", cmd->name);
    cli_put_escaped(stderr, text ? text : local);
    fputc('\n', stderr);
    if (text && text != local)
        free(text);
}

void cli_message(const cli_command *cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport(cmd, fmt, ap);
    va_end(ap);
}

int cli_usage_error(const cli_command *cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport(cmd, fmt, ap);
    va_end(ap);
    fprintf(stderr, "Try 'glint %s --help'.\n", cmd->name);
    return CLI_EXIT_USAGE;
}

int cli_fail(const cli_command *cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport(cmd, fmt, ap);
    va_end(ap);
    return CLI_EXIT_FAIL;
}

/* The length of the number s starts with in the formula language's
 * syntax (digits [. digits] [e [+-] digits], or . digits) after an optional
 * sign, or the words inf and nan; 0 if none. *nonzero: a digit before the
 * exponent is not 0. */
static size_t number_length(const char *s, int *nonzero)
{
    size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
    *nonzero = 1;
    for (int w = 0; w < 2; w++) {
        const char *word = w ? "nan" : "inf";
        size_t k = 0;
        while (k < 3 && tolower((unsigned char)s[i + k]) == word[k])
            k++;
        if (k == 3)
            return i + 3;
    }
    *nonzero = 0;
    size_t start = i;
    for (int point = 0; isdigit((unsigned char)s[i]) || (s[i] == '.' && !point); i++) {
        point |= s[i] == '.';
        *nonzero |= isdigit((unsigned char)s[i]) && s[i] != '0';
    }
    if (i == start || (i == start + 1 && s[start] == '.'))
        return 0; /* no digit */
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1 + (s[i + 1] == '+' || s[i + 1] == '-');
        if (isdigit((unsigned char)s[j])) {
            while (isdigit((unsigned char)s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

int cli_is_number(const char *s)
{
    int nonzero;
    size_t len = s ? number_length(s, &nonzero) : 0;
    return len > 0 && s[len] == '\0';
}

const char *cli_read_number(const char *s, double *out)
{
    int nonzero;
    size_t len = s ? number_length(s, &nonzero) : 0;
    if (len == 0 || s[len] != '\0') {
        if (s && strpbrk(s, " \t\n\r\v\f"))
            return "is not a number: a number has no blanks around or in it";
        if (s && (s[len] == 'x' || s[len] == 'X') && len > 0 && s[len - 1] == '0')
            return "is not a number: numbers are decimal (16, not 0x10)";
        return "is not a number";
    }
    double v = strtod(s, NULL);
    if (isinf(v) && !isalpha((unsigned char)s[len - 1]))
        return "is too large: beyond a double's range";
    if (nonzero && v == 0)
        return "is too small: not 0, but below the smallest double (4.9e-324)";
    *out = v;
    return NULL;
}

int cli_parse_number(const cli_command *cmd, const char *opt, const char *s, double *out)
{
    const char *why = cli_read_number(s, out);
    if (why)
        return cli_usage_error(cmd, "%s: '%s' %s", opt, s, why);
    return 0;
}

int cli_parse_choice(const cli_command *cmd, const char *opt, const char *s, const char *what,
                     const cli_choice *choices, int *out)
{
    char valid[256] = "";
    size_t used = 0;
    for (const cli_choice *c = choices; c->name; c++) {
        if (strcmp(s, c->name) == 0) {
            *out = c->value;
            return 0;
        }
        int len = snprintf(valid + used, sizeof valid - used, "%s%s", c == choices ? "" : ", ",
                           c->name);
        if (len > 0 && (size_t)len < sizeof valid - used)
            used += (size_t)len;
    }
    return cli_usage_error(cmd, "%s: unknown %s '%s' (valid: %s)", opt, what, s, valid);
}

int cli_parse_threads(const cli_command *cmd, const char *opt, const char *s, double *out)
{
    double v = 0.0;
    int status = cli_parse_number(cmd, opt, s, &v);
    if (status)
        return status;
    if (!(v >= 1.0 && v <= 256.0) || v != (double)(long)v)
        return cli_usage_error(cmd, "%s %s: threads must be a whole number from 1 to 256", opt,
                               s);
    *out = v;
    return 0;
}

int cli_parse_size(const cli_command *cmd, const char *opt, const char *s, int min_side,
                   int max_side, int *w, int *h)
{
    const char *p = s;
    long side[2];
    for (int i = 0; i < 2; i++) {
        if (*p < '0' || *p > '9')
            return cli_usage_error(cmd, "%s %s: not WxH (for example 1200x800)", opt, s);
        char *end;
        side[i] = strtol(p, &end, 10);
        p = end;
        if (i == 0 && *p != 'x' && *p != 'X')
            return cli_usage_error(cmd, "%s %s: not WxH (for example 1200x800)", opt, s);
        if (i == 0)
            p++;
    }
    if (*p)
        return cli_usage_error(cmd, "%s %s: not WxH (for example 1200x800)", opt, s);
    for (int i = 0; i < 2; i++)
        if (side[i] < min_side || side[i] > max_side)
            return cli_usage_error(cmd, "%s %s: each side must be %d to %d pixels", opt, s,
                                   min_side, max_side);
    *w = (int)side[0];
    *h = (int)side[1];
    return 0;
}

int cli_read_tuple(const char *s, double *out, int count)
{
    const char *p = s;
    for (int i = 0; i < count; i++) {
        const char *end = i + 1 < count ? strchr(p, ',') : p + strlen(p);
        char part[64];
        if (!end || (size_t)(end - p) >= sizeof part)
            return -1;
        memcpy(part, p, (size_t)(end - p));
        part[end - p] = '\0';
        double v;
        if (cli_read_number(part, &v) || !isfinite(v))
            return -1;
        out[i] = v;
        p = end + 1;
    }
    return 0;
}

int cli_parse_tuple(const cli_command *cmd, const char *opt, const char *s, double *out,
                    int count)
{
    if (cli_read_tuple(s, out, count) != 0)
        return cli_usage_error(cmd, "%s %s: expected %d finite numbers separated by commas", opt,
                               s, count);
    return 0;
}

int cli_parse_angle_range(const cli_command *cmd, const char *opt, const char *s, double *a,
                          double *b)
{
    const char *colon = strchr(s, ':');
    char first[64];
    if (!colon || (size_t)(colon - s) >= sizeof first)
        return cli_usage_error(cmd, "%s %s: not A:B (for example 0:45)", opt, s);
    memcpy(first, s, (size_t)(colon - s));
    first[colon - s] = '\0';
    const char *bad = first, *why = cli_read_number(first, a);
    if (!why)
        why = cli_read_number(bad = colon + 1, b);
    if (why)
        return cli_usage_error(cmd, "%s %s: not A:B (for example 0:45): '%s' %s", opt, s, bad,
                               why);
    if (!(*a >= 0 && *a < *b && *b <= 90))
        return cli_usage_error(cmd, "%s %s: the angles must satisfy 0 <= A < B <= 90", opt, s);
    return 0;
}

static const cli_option *find_long(const cli_option *opts, const char *name, size_t len)
{
    for (; opts->id; opts++)
        if (opts->long_name && strlen(opts->long_name) == len &&
            strncmp(opts->long_name, name, len) == 0)
            return opts;
    return NULL;
}

static const cli_option *find_short(const cli_option *opts, char c)
{
    for (; opts->id; opts++)
        if (opts->short_name == c)
            return opts;
    return NULL;
}

static int next_option(cli_parser *p, cli_match *m);

int cli_next(cli_parser *p, cli_match *m)
{
    for (;;) {
        int id = next_option(p, m);
        if (!p->models || id <= 0)
            return id;
        int taken = cli_models_take(p->cmd, p->models, id, m);
        if (taken < 0)
            return id;
        if (taken > 0)
            return CLI_ERROR;
    }
}

static int next_option(cli_parser *p, cli_match *m)
{
    memset(m, 0, sizeof *m);
    if (p->next >= p->argc)
        return CLI_END;
    char *a = p->argv[p->next++];

    if (!p->positional_only && strcmp(a, "--") == 0) {
        p->positional_only = 1;
        return next_option(p, m);
    }
    if (p->positional_only || a[0] != '-' || a[1] == '\0' || cli_is_number(a)) {
        m->value = a;
        m->values = &p->argv[p->next - 1];
        m->count = 1;
        return CLI_POSITIONAL;
    }

    const cli_option *opt;
    char *inline_value = NULL;
    if (a[1] == '-') {
        const char *name = a + 2;
        char *eq = strchr(name, '=');
        size_t len = eq ? (size_t)(eq - name) : strlen(name);
        opt = find_long(p->cmd->options, name, len);
        if (!opt && len == 4 && strncmp(name, "help", 4) == 0 && !eq) {
            cli_print_help(p->cmd, stdout);
            return CLI_HELP;
        }
        snprintf(m->name, sizeof m->name, "--%.*s", (int)(len < 40 ? len : 40), name);
        if (!opt)
            return cli_usage_error(p->cmd, "unknown option '%s'", m->name), CLI_ERROR;
        if (eq)
            inline_value = eq + 1;
    } else {
        opt = find_short(p->cmd->options, a[1]);
        if (!opt && a[1] == 'h' && a[2] == '\0') {
            cli_print_help(p->cmd, stdout);
            return CLI_HELP;
        }
        snprintf(m->name, sizeof m->name, "-%c", a[1]);
        if (!opt)
            return cli_usage_error(p->cmd, "unknown option '%s'", m->name), CLI_ERROR;
        if (a[2] != '\0') {
            if (opt->arg == CLI_FLAG)
                return cli_usage_error(p->cmd, "unknown option '%s'", a), CLI_ERROR;
            inline_value = a + 2;
        }
    }
    m->opt = opt;
    if (opt->arg == CLI_VALUE) { /* one value: a second would silently replace it */
        size_t i = 0;
        while (i < p->seen_count && p->seen[i].id != opt->id)
            i++;
        const char *value = inline_value ? inline_value
                            : p->next < p->argc ? p->argv[p->next] : "";
        if (i < p->seen_count)
            return cli_usage_error(p->cmd, "%s %s: %s was given already (%s %s): it takes one "
                                   "value", m->name, value, p->seen[i].name, p->seen[i].name,
                                   p->seen[i].value),
                   CLI_ERROR;
        if (p->seen_count < sizeof p->seen / sizeof p->seen[0]) {
            p->seen[p->seen_count].id = opt->id;
            p->seen[p->seen_count].value = value;
            snprintf(p->seen[p->seen_count].name, sizeof p->seen[0].name, "%s", m->name);
            p->seen_count++;
        }
    }

    switch (opt->arg) {
    case CLI_FLAG:
        if (inline_value)
            return cli_usage_error(p->cmd, "option '%s' takes no value", m->name), CLI_ERROR;
        return opt->id;
    case CLI_VALUE:
    case CLI_LIST:
        if (!inline_value) {
            if (p->next >= p->argc)
                return cli_usage_error(p->cmd, "option '%s' needs a value (%s)", m->name,
                                       opt->metavar),
                       CLI_ERROR;
            inline_value = p->argv[p->next++];
        }
        m->value = inline_value;
        m->count = 1;
        return opt->id;
    case CLI_NUMBERS:
        if (inline_value) {
            m->inline_value = inline_value;
            m->values = &m->inline_value;
            m->count = 1;
        } else {
            m->values = &p->argv[p->next];
            while (p->next < p->argc && cli_is_number(p->argv[p->next])) {
                p->next++;
                m->count++;
            }
            if (m->count == 0) {
                if (p->next < p->argc)
                    return cli_usage_error(p->cmd, "%s: '%s' is not a number", m->name,
                                           p->argv[p->next]),
                           CLI_ERROR;
                return cli_usage_error(p->cmd, "option '%s' needs at least one number (%s)",
                                       m->name, opt->metavar),
                       CLI_ERROR;
            }
        }
        m->value = m->values[0];
        return opt->id;
    }
    return CLI_ERROR;
}

static int option_label(const cli_option *o, char *buf, size_t size)
{
    char shrt[8] = "    ";
    if (o->short_name)
        snprintf(shrt, sizeof shrt, "-%c, ", o->short_name);
    return snprintf(buf, size, "  %s%s%s%s%s", shrt, o->long_name ? "--" : "",
                    o->long_name ? o->long_name : "", o->metavar ? " " : "",
                    o->metavar ? o->metavar : "");
}

void cli_print_help(const cli_command *cmd, FILE *to)
{
    fprintf(to, "usage: glint %s%s%s\n\n%s\n", cmd->name, cmd->synopsis[0] ? " " : "",
            cmd->synopsis, cmd->description);
    static const cli_option help = {1, 'h', "help", CLI_FLAG, NULL, "show this help"};
    int width = 0;
    char label[128];
    for (const cli_option *o = cmd->options; o->id; o++) {
        int w = option_label(o, label, sizeof label);
        width = w > width ? w : width;
    }
    fputs("\noptions:\n", to);
    for (const cli_option *o = cmd->options;; o++) {
        const cli_option *row = o->id ? o : &help;
        option_label(row, label, sizeof label);
        fprintf(to, "%-*s  ", width, label);
        for (const char *h = row->help; *h; h++) {
            fputc(*h, to);
            if (*h == '\n')
                fprintf(to, "%-*s  ", width, "");
        }
        fputc('\n', to);
        if (!o->id)
            break;
    }
}
