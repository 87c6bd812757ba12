/* --fixed FORMAT: the integer forms (glint/fixed.h) of the -m models, for
 * every command that offers them. */
#ifndef GLINT_CLI_FIXED_H
#define GLINT_CLI_FIXED_H

#include <stdint.h>

#include "cli.h"
#include "glint/fixed.h"

enum { CLI_OPT_FIXED = 1100 };
#define CLI_FIXED_OPTION_ROW {CLI_OPT_FIXED, 0, "fixed", CLI_VALUE, "q16|q16-newton", \
    "the integer forms (glint/fixed.h): q16 divides, q16-newton uses a reciprocal\n" \
    "table and one Newton step; -m takes schlick, schlick-mod, schlick2, lyon,\n"   \
    "pow-trunc, lut256 or lut256:W"}

typedef struct cli_fixed {
    int on;                        /* --fixed given */
    glint_fixed_divider divider;
    glint_fixed_form form[CLI_MAX_MODELS];  /* the -m models' integer forms, in order */
    const glint_model *model[CLI_MAX_MODELS]; /* the same as glint_model_fixed models
                                                 (owned by the cli_models) */
    const glint_model *source[CLI_MAX_MODELS]; /* the float model each came from (NULL:
                                                  lut256) */
    size_t count;
} cli_fixed;

/* --fixed FORMAT: 0, or the exit status after printing why (2 for a bad format). */
int cli_fixed_take(const cli_command *cmd, cli_fixed *fx, const cli_match *m);
/* After all options: resolves the -m specs (lut256 names included) with
   cli_models_resolve and fills fx. defaults: with no -m, every integer form
   (schlick, schlick-mod, schlick2, lyon, lut256, lut256:12). A model without an
   integer form: usage error (2) naming it and the ones that exist. */
int cli_fixed_resolve(const cli_command *cmd, cli_models *models, cli_fixed *fx,
                      int defaults);
/* An exponent for the integer forms: a whole number in [1, 4096], else a usage
   error (2) naming the option and the value. */
int cli_fixed_exponent(const cli_command *cmd, const char *opt, double n, uint32_t *out);

#endif
