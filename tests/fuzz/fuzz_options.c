/* libFuzzer target for the option parser (cli/args.c): the input is a
 * command (its first byte picks one of glint's commands) and an argument
 * vector (the rest, split at NUL bytes), parsed with the command's own
 * option table as the command parses it, -m/--param/--models recorded
 * (cli_models_take), and the values of the options every command shares
 * read by their parsers (--size, --threads, -n, --n-range, --format,
 * --range, --fixed, and render's and compare's scene options) — without running
 * the command.
 * It must never crash, leak, read outside argv or loop, and each option it
 * returns must be one of the table's, with the values its kind promises.
 * Run (README, "Fuzzing"): make test-fuzz, or
 *   build-fuzz/fuzz_options -max_total_time=60 tests/fuzz/corpus_options */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../cli/cli.h"
#include "../../cli/fixed.h"
#include "../../cli/render_cli.h"

/* main.c is not linked (libFuzzer has the main): the commands, as there */
const cli_command *const cli_commands[] = {
    &cli_cmd_models, &cli_cmd_eval,    &cli_cmd_error,  &cli_cmd_fit,   &cli_cmd_plot,
    &cli_cmd_render, &cli_cmd_compare, &cli_cmd_shader, &cli_cmd_bench, &cli_cmd_report,
    &cli_cmd_gpu,
};
const size_t cli_command_count = sizeof cli_commands / sizeof cli_commands[0];

enum { MAX_ARGS = 64, MAX_INPUT = 4096 };

static void check(int ok, const char *what)
{
    if (!ok) {
        dprintf(2, "fuzz_options: %s\n", what);
        abort();
    }
}

/* LLVMFuzzerInitialize: tests/fuzz/quiet_streams.c */

static int takes_models(const cli_command *cmd)
{
    for (const cli_option *o = cmd->options; o->id; o++)
        if (o->id == CLI_OPT_MODEL)
            return 1;
    return 0;
}

static int is_render(const cli_command *cmd)
{
    return cmd == &cli_cmd_render || cmd == &cli_cmd_compare;
}

/* An --n-range of more than 100000 exponents (glint allows 10 million):
 * correct but slow (seconds under ASan), which would only make the fuzzer
 * time out; estimated from A, B and the step read here, as the parser
 * reads them. */
static int huge_range(const char *text)
{
    char *end;
    double a = strtod(text, &end);
    if (*end != ':')
        return 0;
    double b = strtod(end + 1, &end), step = 1;
    if (*end == ':') {
        const char *s = end + 1;
        if (strncmp(s, "log", 3) == 0)
            return strtod(s + 3, NULL) * fabs(log10(fabs(b / a))) > 1e5;
        step = strtod(s, NULL);
    }
    return step != 0 && fabs((b - a) / step) > 1e5; /* a step of 0 is the parser's to refuse */
}

/* The value parsers the commands call for the options they share. */
static void read_values(const cli_command *cmd, int id, const cli_match *m, glint_render_desc *d,
                        const char **mesh, const char **pfm, cli_exponents *e)
{
    if (is_render(cmd) && id != OPT_OUTPUT && id != OPT_FORMAT) {
        size_t lights = d->light_count;
        int status = cli_render_options(cmd, id, m, d, mesh, pfm);
        check(status == 0 || status == CLI_EXIT_USAGE, "a render option gave another status");
        check(d->light_count == lights + (id == OPT_LIGHT && status == 0) &&
                  d->light_count <= GLINT_RENDER_MAX_LIGHTS,
              "the light count");
        return;
    }
    if (id <= 0 || !m->opt || !m->opt->long_name)
        return;
    const char *name = m->opt->long_name;
    size_t checked = e->count;
    int w, h, status = 0;
    double v;
    glint_table_format f;
    if (strcmp(name, "size") == 0) {
        status = cli_parse_size(cmd, m->name, m->value, 1, 16384, &w, &h);
        check(status || (w >= 1 && w <= 16384 && h >= 1 && h <= 16384), "a size out of range");
    } else if (strcmp(name, "threads") == 0) {
        status = cli_parse_threads(cmd, m->name, m->value, &v);
        check(status || (v >= 1 && v <= 256 && v == (double)(int)v), "a thread count");
    } else if (strcmp(name, "range") == 0) {
        double a, b;
        status = cli_parse_angle_range(cmd, m->name, m->value, &a, &b);
        check(status || (a >= 0 && a < b && b <= 90), "an angle range out of order");
    } else if (strcmp(name, "format") == 0) {
        status = cli_parse_format(cmd, m->name, m->value, &f);
    } else if (strcmp(name, "fixed") == 0 && m->opt->arg == CLI_VALUE) {
        cli_fixed fx = {0};
        status = cli_fixed_take(cmd, &fx, m);
        check(status || (fx.on && (fx.divider == GLINT_FIXED_DIVIDE ||
                                   fx.divider == GLINT_FIXED_NEWTON)),
              "--fixed taken without a divider");
    } else if (strcmp(name, "n-range") == 0 && e->count < 100000 && !huge_range(m->value)) {
        status = cli_exponents_add_range(cmd, e, m->name, m->value);
    } else if (strcmp(name, "exponent") == 0) {
        /* -n is one value in some commands (m->value), several in others */
        char *const *values = m->values ? m->values : (char *const *)&m->value;
        for (int i = 0; i < m->count && !status && e->count < 100000; i++)
            status = cli_exponents_add(cmd, e, m->name, values[i]);
    }
    check(status == 0 || status == CLI_EXIT_USAGE || status == CLI_EXIT_FAIL,
          "a value parser gave another status");
    for (size_t i = checked; i < e->count; i++)
        check(e->n[i] > 0 && e->n[i] <= DBL_MAX, "an exponent that is not finite and > 0");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > MAX_INPUT)
        return 0;
    const cli_command *cmd = cli_commands[data[0] % cli_command_count];
    /* one buffer, NUL-terminated pieces; argv[0] is the command's name */
    char *text = malloc(size);
    if (!text)
        return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    char *argv[MAX_ARGS + 2];
    int argc = 0;
    argv[argc++] = (char *)cmd->name;
    for (char *p = text; p < text + size - 1 && argc <= MAX_ARGS;) {
        argv[argc++] = p;
        p += strlen(p) + 1;
    }
    argv[argc] = NULL;

    cli_models models = {0};
    glint_render_desc d = {0};
    const char *mesh = NULL, *pfm = NULL;
    cli_exponents e = {0};
    cli_parser p;
    cli_match m;
    cli_parser_init(&p, cmd, argc, argv, takes_models(cmd) ? &models : NULL);
    int calls = 0, prev_next = p.next;
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        check(++calls <= argc, "more options than arguments");
        check(p.next > prev_next && p.next <= argc, "the parser did not move on, or ran past argv");
        prev_next = p.next;
        if (id == CLI_HELP || id == CLI_ERROR)
            break;
        if (id == CLI_POSITIONAL) {
            check(m.value && m.count == 1, "a positional argument without its value");
        } else {
            check(id > 0 && m.opt && m.opt->id == id, "an id that is not the option's");
            int in_table = 0;
            for (const cli_option *o = cmd->options; o->id; o++)
                in_table |= o == m.opt;
            check(in_table, "an option from outside the command's table");
            check((m.opt->arg != CLI_VALUE && m.opt->arg != CLI_LIST) ||
                      (m.value && m.count == 1),
                  "a value option's value");
            if (m.opt->arg == CLI_NUMBERS) {
                check(m.count >= 1 && m.values, "a numbers option without numbers");
                for (int i = 0; i < m.count; i++)
                    check(m.values[i] != NULL, "a missing number");
                /* the values that follow are numbers; an inline one may be anything */
                for (int i = 0; i < m.count && !m.inline_value; i++)
                    check(cli_is_number(m.values[i]), "a value that is not a number");
            }
            check(m.name[0] == '-' && strlen(m.name) < sizeof m.name, "the option's name");
        }
        read_values(cmd, id, &m, &d, &mesh, &pfm, &e);
    }
    check(models.spec_count <= CLI_MAX_MODELS && models.param_count <= CLI_MAX_PARAMS &&
              models.file_count <= CLI_MAX_MODEL_FILES,
          "the model lists overflowed");
    cli_exponents_free(&e);
    cli_models_free(&models);
    free(text);
    return 0;
}
