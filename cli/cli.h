/* The glint command: the subcommand table, option parsing and output
 * helpers shared by every cmd_<name>.c (the tables they print are
 * src/table's). Everything here may print and exit codes are decided
 * here; the library never does either. */
#ifndef GLINT_CLI_H
#define GLINT_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "../src/table/table.h"
#include "glint/analysis.h"
#include "glint/lobe.h"

#if defined(__GNUC__)
#define CLI_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define CLI_PRINTF(f, a)
#endif

enum { CLI_EXIT_OK = 0, CLI_EXIT_FAIL = 1, CLI_EXIT_USAGE = 2 };

typedef enum cli_arg {
    CLI_FLAG,   /* no value */
    CLI_VALUE,  /* one value: "-m X", "-mX", "--model X", "--model=X"; given once (a
                 * second is a usage error naming both) */
    CLI_LIST,   /* one value, as CLI_VALUE, each time it is given: "--light A --light B" */
    CLI_NUMBERS /* one or more values, each a number: "--cos 0.5 -0.25 1"; repeatable */
} cli_arg;

typedef struct cli_option {
    int id;                /* > 0; a row with id 0 ends the list */
    char short_name;       /* 0 if none */
    const char *long_name; /* without "--"; NULL if none */
    cli_arg arg;
    const char *metavar; /* "MODEL", "C..." */
    const char *help;
} cli_option;

struct cli_models;

typedef struct cli_command {
    const char *name;
    const char *summary;     /* one line for 'glint help' */
    const char *synopsis;    /* what follows "glint NAME" in the usage line */
    const char *description; /* the paragraph of '--help' */
    const cli_option *options;
    int (*run)(const struct cli_command *cmd, int argc, char **argv);
    /* instead of run, for a command that takes models: run with a
     * cli_models that main.c frees after it */
    int (*run_models)(const struct cli_command *cmd, int argc, char **argv,
                      struct cli_models *models);
} cli_command;

/* The command table (main.c), in the order 'glint help' lists it. */
extern const cli_command *const cli_commands[];
extern const size_t cli_command_count;

extern const cli_command cli_cmd_models;
extern const cli_command cli_cmd_eval;
extern const cli_command cli_cmd_error;
extern const cli_command cli_cmd_fit;
extern const cli_command cli_cmd_plot;
extern const cli_command cli_cmd_report;
extern const cli_command cli_cmd_render;
extern const cli_command cli_cmd_compare;
extern const cli_command cli_cmd_diff;
extern const cli_command cli_cmd_shader;
extern const cli_command cli_cmd_bench;
extern const cli_command cli_cmd_gpu;
extern const cli_command cli_cmd_explore;

/* The topics of 'glint help TOPIC' that are not commands. */
typedef struct cli_topic {
    const char *name, *summary;
    const char *(*text)(void);
} cli_topic;

/* ---- option parsing ---- */

typedef struct cli_parser {
    const cli_command *cmd;
    int argc;
    char **argv;
    int next;
    int positional_only; /* after "--" */
    /* Where -m, --param and --models go (CLI_OPT_MODEL, _PARAM, _MODELS):
     * cli_next takes them itself and returns the next option; NULL for a
     * command without models. */
    struct cli_models *models;
    /* the CLI_VALUE options given so far, to refuse a second */
    struct {
        int id;
        const char *value;
        char name[48];
    } seen[64];
    size_t seen_count;
} cli_parser;

typedef struct cli_match {
    const cli_option *opt;
    char name[48];      /* the option as the user wrote it: "-n", "--exponent" */
    const char *value;  /* CLI_VALUE, CLI_POSITIONAL; the first of values */
    char **values;      /* CLI_NUMBERS */
    int count;          /* how many values */
    char *inline_value; /* "--cos=0.5": storage for a single inline value */
} cli_match;

enum { CLI_END = 0, CLI_POSITIONAL = -1, CLI_ERROR = -2, CLI_HELP = -3 };

/* argv[0] is the command's name; parsing starts at argv[1]. models: where
 * -m, --param and --models go, or NULL. */
void cli_parser_init(cli_parser *p, const cli_command *cmd, int argc, char **argv,
                     struct cli_models *models);

/* The next option's id, or CLI_POSITIONAL (m->value), CLI_END, CLI_HELP
 * (help already printed on stdout: exit 0), or CLI_ERROR (message already
 * printed: exit 2). */
int cli_next(cli_parser *p, cli_match *m);

void cli_print_help(const cli_command *cmd, FILE *to);

/* "glint CMD: message" on stderr, and a pointer to --help; returns 2. */
int cli_usage_error(const cli_command *cmd, const char *fmt, ...) CLI_PRINTF(2, 3);
/* "glint CMD: message" on stderr; returns 1. */
int cli_fail(const cli_command *cmd, const char *fmt, ...) CLI_PRINTF(2, 3);
/* "glint CMD: message" on stderr (a note, a warning). Every message of these
 * three is written with its control bytes escaped (cli_put_escaped). */
void cli_message(const cli_command *cmd, const char *fmt, ...) CLI_PRINTF(2, 3);
/* text with its control bytes written out, \t \n \r \xHH (and a UTF-8 C1
 * control as \u0080 to \u009f): what a user typed or a file held, quoted in
 * a message, neither moves the cursor nor colours the terminal. */
void cli_put_escaped(FILE *to, const char *text);

/* 1 if s is a number as the formula language writes one (digits with at
 * most one '.', an exponent: 0.5, 1e-3, .25), with an optional sign, or
 * inf or nan: nothing else, no blanks, no hexadecimal. */
int cli_is_number(const char *s);
/* Its value: NULL, or why not, to follow "'S' " ("is not a number", "is too
 * large: ...", "is too small: ..." for a number beyond a double's range, as
 * the formulas refuse it). */
const char *cli_read_number(const char *s, double *out);
/* Parses s or prints "glint CMD: OPT: 'S' is not a number" (or why not);
 * returns 0 or 2. */
int cli_parse_number(const cli_command *cmd, const char *opt, const char *s, double *out);

/* ---- exponent and model lists (exponents.c) ---- */

typedef struct cli_exponents {
    double *n; /* owned */
    size_t count, cap;
} cli_exponents;

/* Each returns 0, or the exit status after printing why (2: bad value). */
/* One exponent, checked: finite and > 0. */
int cli_exponents_add(const cli_command *cmd, cli_exponents *e, const char *opt,
                      const char *text);
/* "A:B" (step 1), "A:B:STEP", or "A:B:logK" (K values per decade, A and B
 * included). */
int cli_exponents_add_range(const cli_command *cmd, cli_exponents *e, const char *opt,
                            const char *text);
/* The default list: 1 2 5 10 20 50 100 200 500 1000. */
int cli_exponents_default(const cli_command *cmd, cli_exponents *e);
void cli_exponents_free(cli_exponents *e);

/* ---- models from the command line (models.c) ---- */

enum { CLI_MAX_MODELS = 64, CLI_MAX_PARAMS = 32, CLI_MAX_MODEL_FILES = 8 };

/* What -m, --param and --models gave, and the models they resolve to:
 * table rows (static), and the formulas, copies and scaled models made for
 * the command (owned, freed by cli_models_free). */
typedef struct cli_models {
    struct {
        const char *text; /* as given */
        char opt[48];     /* the option's name as written ("-m") */
    } spec[CLI_MAX_MODELS];
    size_t spec_count;
    glint_param_value param[CLI_MAX_PARAMS];
    const char *param_text[CLI_MAX_PARAMS];
    char param_opt[CLI_MAX_PARAMS][48];
    size_t param_count;
    const char *file[CLI_MAX_MODEL_FILES];
    size_t file_count;
    /* --models FILE's models, by name */
    glint_model *library[CLI_MAX_MODELS];
    size_t library_count;
    /* the models made for the command */
    glint_model *owned[2 * CLI_MAX_MODELS];
    size_t owned_count;
    /* the result: -m's models in order (a name given twice is refused) */
    const glint_model *list[CLI_MAX_MODELS];
    size_t list_spec[CLI_MAX_MODELS]; /* while resolving: the spec that gave each */
    size_t count;
    size_t palette_next;
} cli_models;

/* The ids of -m, --param and --models in every command that takes models
 * (its own -m row, with its own help, then CLI_MODEL_OPTION_ROWS). */
enum { CLI_OPT_MODEL = 1000, CLI_OPT_PARAM, CLI_OPT_MODELS };
#define CLI_MODEL_OPTION_ROWS                                                               \
    {CLI_OPT_PARAM, 0, "param", CLI_LIST, "NAME=V",                                         \
     "a parameter's value for every model that has it (repeat for more)"},                  \
    {CLI_OPT_MODELS, 0, "models", CLI_LIST, "FILE",                                         \
     "models to use by name: 'NAME = FORMULA ; P = V' a line, '#' comments"}

/* Takes the option with this id if it is -m, --param or --models (what
 * cli_next does with them): 0 when taken, the exit status after printing
 * why when its value is wrong, -1 when the id is another option's. It
 * only records: cli_models_resolve makes the models once every option is
 * read. */
int cli_models_take(const cli_command *cmd, cli_models *s, int id, const cli_match *m);
/* Reads the files, makes every -m's model (a table row, a file's model, a
 * formula, scaled:NAME) with the --param values, and checks that every
 * --param was used. A formula that does not parse is a usage error (2)
 * printed with a caret under the place; a file that cannot be read or has
 * a bad line, a failure (1). With `defaults` and no -m, the list is every
 * row of the table but the families (and but the reference, when
 * with_reference is 0); a file's models are used by name only. */
int cli_models_resolve(const cli_command *cmd, cli_models *s, int defaults, int with_reference);
/* The one model of a command that takes one: the last -m's, or `fallback`
 * (a row's name) without -m. Call after cli_models_resolve. */
const glint_model *cli_models_single(cli_models *s, const char *fallback);
/* Puts the reference first, once (compare, report). */
int cli_models_reference_first(const cli_command *cmd, cli_models *s);
/* Adds a model the command made (owned from here). */
int cli_models_adopt(const cli_command *cmd, cli_models *s, glint_model *m);
void cli_models_free(cli_models *s);

/* "glint CMD: OPT: MESSAGE", then the text with a caret under the place
 * the error names (err->position), as the formula errors print; returns
 * status. */
int cli_model_error(const cli_command *cmd, const char *opt, const char *text,
                    const glint_error *err, int status);

/* ---- progress (progress.c) ---- */

/* A bar on stderr for long work, drawn only when stderr is a terminal.
 * Updates are cheap to call often: the bar is redrawn at most when the
 * percentage changes. */
typedef struct cli_progress {
    const char *label;
    size_t total;
    int active, last_percent;
} cli_progress;

void cli_progress_start(cli_progress *p, const char *label, size_t total);
void cli_progress_update(cli_progress *p, size_t done);
void cli_progress_end(cli_progress *p);
/* A library's progress callback (done of total) driving the cli_progress ctx:
 * the total as the library counts it, known once the work has begun. */
void cli_progress_callback(size_t done, size_t total, void *ctx);

/* "1200x800": two whole numbers, each min_side..max_side. Returns 0 or 2. */
int cli_parse_size(const cli_command *cmd, const char *opt, const char *s, int min_side,
                   int max_side, int *w, int *h);
/* "X,Y,Z": exactly count finite numbers separated by commas. Returns 0, or
 * -1 (nothing printed; out may be partly written). */
int cli_read_tuple(const char *s, double *out, int count);
/* The same, or prints why and returns 2. */
int cli_parse_tuple(const cli_command *cmd, const char *opt, const char *s, double *out,
                    int count);
/* "A:B", angles in degrees, 0 <= A < B <= 90 (any such pair: the plots'
 * ticks cope with the narrowest). Returns 0 or 2. */
int cli_parse_angle_range(const cli_command *cmd, const char *opt, const char *s, double *a,
                          double *b);
/* One value of an enumerated option ("--lang glsl"); a row whose name is
 * NULL ends a list of them. */
typedef struct cli_choice {
    const char *name;
    int value;
} cli_choice;
/* s as one of the names, exactly, into *out: returns 0. Otherwise prints
 * "glint CMD: OPT: unknown WHAT 'S' (valid: A, B, C)" and returns 2. */
int cli_parse_choice(const cli_command *cmd, const char *opt, const char *s, const char *what,
                     const cli_choice *choices, int *out);
/* A thread count: a whole number from 1 to 256. Returns 0 or 2. */
int cli_parse_threads(const cli_command *cmd, const char *opt, const char *s, double *out);

/* ---- output ---- */

/* "table", "csv", "json" or "markdown"; otherwise a usage error (returns 2). */
int cli_parse_format(const cli_command *cmd, const char *opt, const char *s,
                     glint_table_format *out);
/* v in the fewest digits that read back as v ("4096.0000001", not the
 * "4096" of %.9g): a value as the user gave it. Returns buf. */
enum { CLI_NUMBER_TEXT = 32 };
const char *cli_number_text(double v, char *buf, size_t size);
/* The end of a command that prints one table: with fill_failed, "out of
 * memory" (returns 1); else the table on stdout (returns 0). Frees it. */
int cli_table_finish(const cli_command *cmd, glint_table *t, int fill_failed,
                     glint_table_format format);

#endif
