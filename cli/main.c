/* glint: one table of subcommands; the usage text is generated from it. */
#include <stdio.h>
#include <string.h>

#include "../src/io/atomic.h"
#include "cli.h"
#include "glint/formula.h"
#include "glint/version.h"

static int run_help(const cli_command *cmd, int argc, char **argv);

static const cli_option help_options[] = {{0}};

static const cli_command cli_cmd_help = {
    .name = "help",
    .summary = "this overview, a command's options (glint help COMMAND), or a topic",
    .synopsis = "[COMMAND | TOPIC]",
    .description = "Without an argument, lists the commands; with a COMMAND, shows its options\n"
                   "(the same as 'glint COMMAND --help'); with a TOPIC ('formula': the\n"
                   "language in which models are written), explains it.",
    .options = help_options,
    .run = run_help,
};

const cli_command *const cli_commands[] = {
    &cli_cmd_models,
    &cli_cmd_eval,
    &cli_cmd_error,
    &cli_cmd_fit,
    &cli_cmd_plot,
    &cli_cmd_render,
    &cli_cmd_compare,
    &cli_cmd_diff,
    &cli_cmd_shader,
    &cli_cmd_bench,
    &cli_cmd_gpu,
    &cli_cmd_report,
    &cli_cmd_explore,
    &cli_cmd_help,
};
const size_t cli_command_count = sizeof cli_commands / sizeof cli_commands[0];

static const cli_topic topics[] = {
    {"formula", "the formula language: how to write a model of your own", glint_formula_help},
};
#define TOPIC_COUNT (sizeof topics / sizeof topics[0])

static const cli_command *find_command(const char *name)
{
    for (size_t i = 0; i < cli_command_count; i++)
        if (strcmp(cli_commands[i]->name, name) == 0)
            return cli_commands[i];
    return NULL;
}

static void print_usage(FILE *to)
{
    fprintf(to,
            "glint %s: the specular highlight of the Blinn/Phong model, cos^n,\n"
            "and the cheap functions that replace it.\n\n"
            "usage: glint <command> [options]\n\ncommands:\n",
            GLINT_VERSION_STRING);
    size_t width = 0;
    for (size_t i = 0; i < cli_command_count; i++) {
        size_t w = strlen(cli_commands[i]->name);
        width = w > width ? w : width;
    }
    for (size_t i = 0; i < cli_command_count; i++)
        fprintf(to, "  %-*s  %s\n", (int)width, cli_commands[i]->name,
                cli_commands[i]->summary);
    fputs("\ntopics:\n", to);
    for (size_t i = 0; i < TOPIC_COUNT; i++)
        fprintf(to, "  %-*s  %s\n", (int)width, topics[i].name, topics[i].summary);
    fputs("\n'glint <command> --help' shows a command's options, 'glint help TOPIC' a\n"
          "topic.\n", to);
}

/* "PREFIX: unknown command 'NAME' (commands: ...)" on stderr; returns 2. */
static int unknown_command(const char *prefix, const char *name)
{
    fprintf(stderr, "%s: unknown command '", prefix);
    cli_put_escaped(stderr, name);
    fputs("' (commands: ", stderr);
    for (size_t i = 0; i < cli_command_count; i++)
        fprintf(stderr, "%s%s", i ? ", " : "", cli_commands[i]->name);
    fputs(")\nTry 'glint help'.\n", stderr);
    return CLI_EXIT_USAGE;
}

static int run_help(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    const char *topic = NULL;
    cli_parser_init(&p, cmd, argc, argv, NULL);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        if (id == CLI_HELP)
            return CLI_EXIT_OK;
        if (id == CLI_ERROR)
            return CLI_EXIT_USAGE;
        if (topic)
            return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        topic = m.value;
    }
    if (!topic) {
        print_usage(stdout);
        return CLI_EXIT_OK;
    }
    for (size_t i = 0; i < TOPIC_COUNT; i++)
        if (strcmp(topics[i].name, topic) == 0) {
            fputs(topics[i].text(), stdout);
            return CLI_EXIT_OK;
        }
    const cli_command *c = find_command(topic);
    if (!c)
        return unknown_command("glint help", topic);
    cli_print_help(c, stdout);
    return CLI_EXIT_OK;
}

static int finish(int status)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        perror("glint: writing standard output");
        return CLI_EXIT_FAIL;
    }
    return status;
}

static int run_command(const cli_command *cmd, int argc, char **argv)
{
    if (cmd->run)
        return cmd->run(cmd, argc, argv);
    cli_models models = {0};
    int status = cmd->run_models(cmd, argc, argv, &models);
    cli_models_free(&models);
    return status;
}

int main(int argc, char **argv)
{
    /* SIGINT and the like remove the temporaries of unfinished outputs */
    glint_atomic_handle_signals();
    if (argc < 2) {
        print_usage(stderr);
        return CLI_EXIT_USAGE;
    }
    const char *name = argv[1];
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0) {
        print_usage(stdout);
        return finish(CLI_EXIT_OK);
    }
    if (strcmp(name, "--version") == 0) {
        printf("glint %s\n", GLINT_VERSION_STRING);
        return finish(CLI_EXIT_OK);
    }
    const cli_command *cmd = find_command(name);
    if (!cmd)
        return unknown_command("glint", name);
    return finish(run_command(cmd, argc - 1, argv + 1));
}
