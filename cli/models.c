/* Models on the command line: -m (a row of the table, a formula, a named
 * formula, scaled:NAME, a name from --models FILE), --param NAME=V and
 * --models FILE, resolved once every option is read. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

/* Files of models: at most this much, a line at most GLINT_FORMULA_MAX_TEXT. */
#define CLI_MODELS_FILE_MAX (1 << 20)

int cli_model_error(const cli_command *cmd, const char *opt, const char *text,
                    const glint_error *err, int status)
{
    cli_message(cmd, "%s: %s", opt, err->message);
    if (err->code != GLINT_ERR_SYNTAX || err->position < 0 || !text)
        return status;
    /* the text on one line (tabs and line ends as spaces), a window of it
     * around the place when it is long, and a caret under the place */
    size_t len = strlen(text), pos = (size_t)err->position;
    pos = pos > len ? len : pos;
    size_t from = 0, to = len;
    enum { WIDTH = 100, BEFORE = 60 };
    if (len > WIDTH) {
        from = pos > BEFORE ? pos - BEFORE : 0;
        to = from + WIDTH < len ? from + WIDTH : len;
    }
    fputs("  ", stderr);
    if (from > 0)
        fputs("...", stderr);
    for (size_t i = from; i < to; i++) {
        unsigned char ch = (unsigned char)text[i];
        int c1 = ch == 0xc2 && (unsigned char)text[i + 1] >= 0x80 &&
                 (unsigned char)text[i + 1] <= 0x9f; /* a C1 control in UTF-8: two bytes */
        if (c1 && i + 1 < to)
            fputc(' ', stderr), i++;
        fputc(ch < 0x20 || ch == 0x7f || c1 ? ' ' : ch, stderr);
    }
    if (to < len)
        fputs("...", stderr);
    fputs("\n  ", stderr);
    for (size_t i = from > 0 ? from - 3 : 0; i < pos; i++)
        fputc(' ', stderr);
    fputs("^\n", stderr);
    if (strstr(err->message, "a parameter with a value"))
        fputs("  (a parameter takes its value from --param NAME=V, or from '; NAME = V' after\n"
              "  the formula; 'glint help formula' gives the language)\n",
              stderr);
    return status;
}

static int take_spec(const cli_command *cmd, cli_models *s, const char *opt, const char *text)
{
    if (s->spec_count == CLI_MAX_MODELS)
        return cli_usage_error(cmd, "%s: more than %d models", opt, CLI_MAX_MODELS);
    if (!*text)
        return cli_usage_error(cmd, "%s: the model is empty", opt);
    s->spec[s->spec_count].text = text;
    snprintf(s->spec[s->spec_count].opt, sizeof s->spec[s->spec_count].opt, "%s", opt);
    s->spec_count++;
    return 0;
}

static int take_param(const cli_command *cmd, cli_models *s, const char *opt, const char *text)
{
    const char *eq = strchr(text, '=');
    if (!eq)
        return cli_usage_error(cmd, "%s %s: expected NAME=VALUE (for example k=0.5): "
                               "parameter '%s' has no value", opt, text, text);
    /* blanks are refused as in every number an option takes */
    if (strpbrk(text, " \t\n\r\v\f"))
        return cli_usage_error(cmd, "%s '%s': expected NAME=VALUE without blanks (for example "
                               "k=0.5)", opt, text);
    size_t len = (size_t)(eq - text);
    if (len == 0 || len >= GLINT_FORMULA_NAME_SIZE)
        return cli_usage_error(cmd, "%s %s: expected NAME=VALUE with a name of 1 to %d "
                               "characters", opt, text, GLINT_FORMULA_NAME_SIZE - 1);
    const char *value = eq + 1;
    if (!*value)
        return cli_usage_error(cmd, "%s %s: parameter '%.*s' has no value", opt, text,
                               (int)len, text);
    double v;
    const char *why = cli_read_number(value, &v);
    if (why)
        return cli_usage_error(cmd, "%s %s: '%s' %s", opt, text, value, why);
    if (!isfinite(v))
        return cli_usage_error(cmd, "%s %s: the value must be finite", opt, text);
    if (s->param_count == CLI_MAX_PARAMS)
        return cli_usage_error(cmd, "%s: more than %d parameters", opt, CLI_MAX_PARAMS);
    /* the name, kept in the storage of the text it came from */
    char *name = malloc(len + 1);
    if (!name)
        return cli_fail(cmd, "out of memory");
    memcpy(name, text, len);
    name[len] = '\0';
    for (size_t i = 0; i < s->param_count; i++)
        if (strcmp(s->param[i].name, name) == 0) { /* one value a parameter, as -n */
            free(name);
            return cli_usage_error(cmd, "%s %s: %s was given already (%s %s)", opt, text,
                                   s->param[i].name, s->param_opt[i], s->param_text[i]);
        }
    s->param[s->param_count].name = name;
    s->param[s->param_count].value = v;
    s->param_text[s->param_count] = text;
    snprintf(s->param_opt[s->param_count], sizeof s->param_opt[s->param_count], "%s", opt);
    s->param_count++;
    return 0;
}

static int take_file(const cli_command *cmd, cli_models *s, const char *opt, const char *path)
{
    if (s->file_count == CLI_MAX_MODEL_FILES)
        return cli_usage_error(cmd, "%s: more than %d files", opt, CLI_MAX_MODEL_FILES);
    if (!*path)
        return cli_usage_error(cmd, "%s: the file name is empty", opt);
    s->file[s->file_count++] = path;
    return 0;
}

int cli_models_take(const cli_command *cmd, cli_models *s, int id, const cli_match *m)
{
    switch (id) {
    case CLI_OPT_MODEL: return take_spec(cmd, s, m->name, m->value);
    case CLI_OPT_PARAM: return take_param(cmd, s, m->name, m->value);
    case CLI_OPT_MODELS: return take_file(cmd, s, m->name, m->value);
    default: return -1;
    }
}

int cli_models_adopt(const cli_command *cmd, cli_models *s, glint_model *m)
{
    if (s->owned_count == sizeof s->owned / sizeof s->owned[0]) {
        glint_model_free(m);
        return cli_fail(cmd, "too many models");
    }
    s->owned[s->owned_count++] = m;
    return 0;
}

static const glint_model *library_find(const cli_models *s, const char *name)
{
    for (size_t i = 0; i < s->library_count; i++)
        if (strcmp(s->library[i]->name, name) == 0)
            return s->library[i];
    return NULL;
}

static const glint_model *find_in_files(const char *name, void *ctx)
{
    return library_find(ctx, name);
}

/* How the library reads -m: --models names first, then the table; the
 * --param values (a file's models were made with them). */
static glint_model_resolve_desc resolve_desc(cli_models *s)
{
    return (glint_model_resolve_desc){
        .values = s->param,
        .value_count = s->param_count,
        .lookup = find_in_files,
        .lookup_ctx = s,
        .unknown_hint = s->library_count
                            ? ", or a name from --models; or a formula in c and n ('glint "
                              "help formula')"
                            : "; or a formula in c and n ('glint help formula')",
    };
}

/* A model of the command's own: distinct plot colours, in order. */
static void colour(cli_models *s, glint_model *m)
{
    m->color = glint_model_palette(s->palette_next++);
}

/* What holds a name that a formula may not take, or NULL: a row of the
 * table, or the integer forms' lut256 (which -m names with --fixed). */
static const char *taken_by(const char *name)
{
    if (glint_model_find(name))
        return "a model of the table";
    if (glint_fixed_lut_parse(name, &(glint_fixed_form){0}, NULL) == GLINT_OK)
        return "the integer forms' lookup table (-m lut256 with --fixed)";
    return NULL;
}

/* One line of a models file: its model, named. */
static int load_line(const cli_command *cmd, cli_models *s, const char *path, int line_no,
                     const char *line)
{
    /* the path whole (a file that opened is no longer than PATH_MAX), so
     * that its line number stays */
    char where[PATH_MAX + 32];
    snprintf(where, sizeof where, "--models %s:%d", path, line_no);
    glint_model_resolve_desc desc = {.values = s->param, .value_count = s->param_count,
                                     .always_owned = 1};
    glint_model_resolved got;
    glint_error err;
    if (glint_model_resolve(line, &desc, &got, &err) != GLINT_OK)
        return cli_model_error(cmd, where, line, &err, CLI_EXIT_FAIL);
    glint_model *m = got.owned;
    const char *taken = taken_by(m->name);
    if (taken || !got.formula || strcmp(m->name, m->formula) == 0) {
        /* a row's name, or a line that is no named formula (scaled:NAME) */
        int status = taken ? cli_fail(cmd, "%s: the name is taken by %s", where, taken)
                           : cli_fail(cmd, "%s: a model in a file needs a name: NAME = FORMULA",
                                      where);
        glint_model_free(m);
        return status;
    }
    if (library_find(s, m->name)) {
        int status = cli_fail(cmd, "%s: '%s' is defined twice", where, m->name);
        glint_model_free(m);
        return status;
    }
    if (s->library_count == CLI_MAX_MODELS) {
        glint_model_free(m);
        return cli_fail(cmd, "%s: more than %d models in the files", where, CLI_MAX_MODELS);
    }
    colour(s, m);
    s->library[s->library_count++] = m;
    return 0;
}

static int load_file(const cli_command *cmd, cli_models *s, const char *path)
{
    /* a regular file only, opened without blocking: a FIFO with no writer
     * would wait forever, a device never end */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    struct stat st = {0};
    if (fd < 0)
        return cli_fail(cmd, "--models %s: cannot read it: %s", path, strerror(errno));
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return cli_fail(cmd, "--models %s: cannot read it: %s", path,
                        S_ISDIR(st.st_mode) ? "it is a folder, not a file of models"
                                            : "not a regular file");
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        return cli_fail(cmd, "--models %s: cannot read it: %s", path, strerror(errno));
    }
    char *text = malloc(CLI_MODELS_FILE_MAX + 1);
    if (!text) {
        fclose(f);
        return cli_fail(cmd, "out of memory");
    }
    size_t got = fread(text, 1, CLI_MODELS_FILE_MAX + 1, f);
    int bad = ferror(f);
    fclose(f);
    int status = 0;
    if (bad)
        status = cli_fail(cmd, "--models %s: cannot read it", path);
    else if (got > CLI_MODELS_FILE_MAX)
        status = cli_fail(cmd, "--models %s: larger than %d bytes", path, CLI_MODELS_FILE_MAX);
    else if (memchr(text, '\0', got))
        status = cli_fail(cmd, "--models %s: not a text file (it has NUL bytes)", path);
    text[got < CLI_MODELS_FILE_MAX ? got : CLI_MODELS_FILE_MAX] = '\0';
    int line_no = 0;
    char *start = text;
    if (strncmp(start, "\xef\xbb\xbf", 3) == 0) /* a UTF-8 byte-order mark, as editors save */
        start += 3;
    for (char *p = start; !status && *p;) {
        char *end = strchr(p, '\n');
        char *next = end ? end + 1 : p + strlen(p);
        if (end)
            *end = '\0';
        line_no++;
        char *hash = strchr(p, '#');
        if (hash)
            *hash = '\0';
        size_t len = strlen(p);
        while (len && (p[len - 1] == '\r' || p[len - 1] == ' ' || p[len - 1] == '\t'))
            p[--len] = '\0';
        char *q = p;
        while (*q == ' ' || *q == '\t')
            q++;
        if (*q) {
            if (strlen(q) > GLINT_FORMULA_MAX_TEXT)
                status = cli_fail(cmd, "--models %s:%d: longer than %d characters", path,
                                  line_no, GLINT_FORMULA_MAX_TEXT);
            else
                status = load_line(cmd, s, path, line_no, q);
        }
        p = next;
    }
    free(text);
    return status;
}

/* m, from spec number `spec` (spec_count: a default), at the end of the
 * list. A name already there is refused, naming both specs: one row of
 * two models would show only one of them. */
static int add_to_list(const cli_command *cmd, cli_models *s, const glint_model *m, size_t spec)
{
    for (size_t i = 0; i < s->count; i++)
        if (s->list[i] == m || strcmp(s->list[i]->name, m->name) == 0) {
            size_t first = s->list_spec[i];
            if (first >= s->spec_count || spec >= s->spec_count)
                return cli_usage_error(cmd, "the model '%s' is given twice", m->name);
            return cli_usage_error(cmd, "%s '%s' and %s '%s' both give the model '%s': give "
                                   "each model once, with a name of its own",
                                   s->spec[first].opt, s->spec[first].text, s->spec[spec].opt,
                                   s->spec[spec].text, m->name);
        }
    if (s->count == CLI_MAX_MODELS)
        return cli_usage_error(cmd, "more than %d models", CLI_MAX_MODELS);
    s->list_spec[s->count] = spec;
    s->list[s->count++] = m;
    return 0;
}

/* One model of -m, or of the defaults (spec == spec_count, text a row's
 * name): the library reads it; a formula's name must be free. */
static int resolve_one(const cli_command *cmd, cli_models *s, size_t spec, const char *text)
{
    const char *opt = spec < s->spec_count ? s->spec[spec].opt : "-m";
    glint_model_resolve_desc desc = resolve_desc(s);
    glint_model_resolved got;
    glint_error err;
    if (glint_model_resolve(text, &desc, &got, &err) != GLINT_OK) {
        if (err.code == GLINT_ERR_SYNTAX)
            return cli_model_error(cmd, opt, text, &err, CLI_EXIT_USAGE);
        if (err.code == GLINT_ERR_NO_MEMORY)
            return cli_fail(cmd, "%s: %s", opt, err.message);
        return cli_usage_error(cmd, "%s: %s", opt, err.message);
    }
    if (!got.owned)
        return add_to_list(cmd, s, got.model, spec);
    glint_model *made = got.owned;
    int status = cli_models_adopt(cmd, s, made);
    if (status)
        return status;
    if (!got.formula && !glint_model_scaled_base(made))
        return add_to_list(cmd, s, made, spec); /* a row with --param values: its colour */
    if (taken_by(made->name) || library_find(s, made->name))
        return cli_usage_error(cmd, "%s: the name '%s' is taken by %s", opt, made->name,
                               taken_by(made->name) ? taken_by(made->name)
                                                    : "a model of --models");
    colour(s, made);
    return add_to_list(cmd, s, made, spec);
}

static int param_used(const cli_models *s, const char *name)
{
    for (size_t i = 0; i < s->count; i++)
        if (glint_model_param_index(s->list[i], name) >= 0)
            return 1;
    for (size_t i = 0; i < s->library_count; i++)
        if (glint_model_param_index(s->library[i], name) >= 0)
            return 1;
    return 0;
}

int cli_models_resolve(const cli_command *cmd, cli_models *s, int defaults, int with_reference)
{
    int status;
    /* a --param whose name no formula could have is its own error, not the
     * first formula's: the library's rules, on a formula of its own */
    for (size_t i = 0; i < s->param_count; i++) {
        glint_model *probe;
        glint_error err;
        if (glint_model_parse_with("c", &s->param[i], 1, &probe, &err) != GLINT_OK)
            return cli_usage_error(cmd, "%s %s: %s", s->param_opt[i], s->param_text[i],
                                   err.message);
        glint_model_free(probe);
    }
    for (size_t i = 0; i < s->file_count; i++)
        if ((status = load_file(cmd, s, s->file[i])) != 0)
            return status;
    for (size_t i = 0; i < s->spec_count; i++)
        if ((status = resolve_one(cmd, s, i, s->spec[i].text)) != 0)
            return status;
    if (defaults && s->spec_count == 0) {
        for (size_t i = 0; i < glint_model_count(); i++) {
            const glint_model *m = glint_model_at(i);
            if ((m->flags & GLINT_MODEL_FAMILY) || (!with_reference && m == glint_model_reference()))
                continue;
            if ((status = resolve_one(cmd, s, s->spec_count, m->name)) != 0)
                return status;
        }
    }
    for (size_t i = 0; i < s->param_count; i++)
        if (!param_used(s, s->param[i].name))
            return cli_usage_error(cmd, "%s %s: no model here has a parameter '%s'",
                                   s->param_opt[i], s->param_text[i], s->param[i].name);
    return 0;
}

const glint_model *cli_models_single(cli_models *s, const char *fallback)
{
    if (s->count)
        return s->list[s->count - 1];
    return glint_model_find(fallback);
}

int cli_models_reference_first(const cli_command *cmd, cli_models *s)
{
    const glint_model *ref = glint_model_reference();
    size_t w = 0;
    for (size_t i = 0; i < s->count; i++)
        if (s->list[i] != ref)
            s->list[w++] = s->list[i];
    if (w == CLI_MAX_MODELS)
        return cli_usage_error(cmd, "more than %d models", CLI_MAX_MODELS - 1);
    memmove(s->list + 1, s->list, w * sizeof *s->list);
    s->list[0] = ref;
    s->count = w + 1;
    return 0;
}

void cli_models_free(cli_models *s)
{
    for (size_t i = 0; i < s->owned_count; i++)
        glint_model_free(s->owned[i]);
    for (size_t i = 0; i < s->library_count; i++)
        glint_model_free(s->library[i]);
    for (size_t i = 0; i < s->param_count; i++)
        free((char *)s->param[i].name);
    memset(s, 0, sizeof *s);
}
