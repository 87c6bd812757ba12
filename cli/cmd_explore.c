/* glint explore: writes the explorer, the interactive page that runs
 * glint's own C code compiled to WebAssembly, into a folder. The page's
 * files are built into glint (cli/explorer_page.h): nothing is read from
 * an installation. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../src/common/text.h"
#include "../src/io/folder.h"
#include "cli.h"
#include "explorer_page.h"

enum { OPT_OUTPUT = 1, OPT_STATE };

static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "DIR",
     "the folder to write (created if missing; an earlier explorer there is\n"
     "replaced whole, a folder of other files refused); default: glint-explorer"},
    {OPT_STATE, 0, "state", CLI_VALUE, "FRAGMENT",
     "print a file:// address of the page that opens it in this state, e.g.\n"
     "'m=schlick-mod&n=100&scene=teapot' (the page's own address after '#')\n"
     "instead of the path of index.html"},
    {0},
};

/* A message about a file of the temporary folder names it in the target. */
static int write_fail(const cli_command *cmd, const glint_output_folder *f, const char *message)
{
    const char *at = strstr(message, f->temporary);
    if (!at)
        return cli_fail(cmd, "%s", message);
    return cli_fail(cmd, "%.*s%s%s", (int)(at - message), message, f->target,
                    at + strlen(f->temporary));
}

/* "file://" and the path, with every byte that an address may not hold
 * as it is written %XX; then '#' and the fragment, likewise (a '%' the
 * user wrote is kept: the fragment may come encoded already). */
static void print_address(const char *path, const char *fragment)
{
    static const char plain[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"
                                "-._~/";
    static const char fragment_too[] = "!$&'()*+,;=:@?%";
    fputs("file://", stdout);
    for (const unsigned char *s = (const unsigned char *)path; *s; s++)
        if (strchr(plain, *s))
            putchar(*s);
        else
            printf("%%%02X", *s);
    putchar('#');
    for (const unsigned char *s = (const unsigned char *)fragment; *s; s++)
        if (strchr(plain, *s) || strchr(fragment_too, *s))
            putchar(*s);
        else
            printf("%%%02X", *s);
    putchar('\n');
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    cli_parser p;
    cli_match m;
    const char *target = "glint-explorer", *state = NULL;
    cli_parser_init(&p, cmd, argc, argv, NULL);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL: return cli_usage_error(cmd, "unexpected argument '%s'", m.value);
        case OPT_OUTPUT:
            if (!*m.value)
                return cli_usage_error(cmd, "%s: the folder name is empty", m.name);
            target = m.value;
            break;
        case OPT_STATE:
            state = m.value[0] == '#' ? m.value + 1 : m.value;
            break;
        }
    }
    if (cli_explorer_file_count == 0)
        return cli_fail(cmd, "%s", cli_explorer_missing);

    /* "out/" is the folder "out" */
    size_t len = strlen(target);
    while (len > 1 && target[len - 1] == '/')
        len--;
    char *dir_name = malloc(len + 1);
    if (!dir_name)
        return cli_fail(cmd, "out of memory");
    memcpy(dir_name, target, len);
    dir_name[len] = '\0';
    int status = 0;
    const char *base = strrchr(dir_name, '/') ? strrchr(dir_name, '/') + 1 : dir_name;
    if (strcmp(base, ".") == 0 || strcmp(base, "..") == 0 || strcmp(dir_name, "/") == 0 ||
        glint__ends_with(dir_name, "/."))
        status = cli_fail(cmd, "'%s': give the folder to write by its name", target);
    /* Every file goes into a hidden folder beside the target, which takes
     * its place once the page is complete; a link to a folder stands for
     * the folder it names (the path printed stays the one given). */
    glint_output_folder f;
    glint_error err;
    if (!status && glint_output_folder_begin(&f, dir_name, &cli_explorer_kind, &err) != GLINT_OK)
        status = cli_fail(cmd, "%s", err.message);
    else if (!status) {
        if (cli_explorer_write(f.temporary, &err) != GLINT_OK) {
            status = write_fail(cmd, &f, err.message);
            glint_output_folder_abort(&f);
        } else if (glint_output_folder_commit(&f, &err) != GLINT_OK) {
            status = cli_fail(cmd, "%s", err.message);
        }
    }
    const char *given = dir_name;
    if (!status && state) {
        size_t size = strlen(dir_name) + sizeof "/index.html";
        char *page = malloc(size), *real = NULL;
        if (page) {
            snprintf(page, size, "%s/index.html", dir_name);
            real = realpath(page, NULL);
        }
        if (real)
            print_address(real, state);
        else
            status = cli_fail(cmd, "cannot find '%s/index.html': %s", given, strerror(errno));
        free(real);
        free(page);
    } else if (!status) {
        printf("%s/index.html\n", given);
    }
    free(dir_name);
    return status;
}

const cli_command cli_cmd_explore = {
    .name = "explore",
    .summary = "the explorer: an interactive page that runs glint's own code",
    .synopsis = "[-o DIR] [--state FRAGMENT]",
    .description =
        "Writes the explorer into DIR (default glint-explorer) and prints the path\n"
        "of its index.html. The page runs glint's model table, formula language,\n"
        "metrics and fitter, compiled to WebAssembly, and lights the built-in scenes\n"
        "with the shaders 'glint shader' writes (WebGL 2): pick models, type\n"
        "formulas, move n and the parameters, fit them, and see the lobe, the error,\n"
        "the metrics table of 'glint error' (the same digits) and a lit object\n"
        "change at once. Its whole state is in the address after '#', and it gives\n"
        "the 'glint error' and 'glint compare' commands that reproduce what it\n"
        "shows. It opens from the file system and fetches nothing. The page is built\n"
        "into glint (emscripten is needed to build it, not to run this). The folder\n"
        "is written under a hidden name beside DIR (.DIR.PID-XXXXXXXX.tmp) and takes\n"
        "DIR's place only when it is complete.",
    .options = options,
    .run = run,
};
