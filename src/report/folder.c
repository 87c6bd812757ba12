/* The report's folder, all or nothing (src/io/folder.h): the names a
 * report writes. */
#include <string.h>

#include "report.h"

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* The names the report writes: index.html, metrics.csv, metrics.md,
 * fits.csv, fits.md, fig-*.png, fig-*.svg, compare-*.png, compare-*.csv,
 * and the folder explorer (the page of glint explore). */
static int written_name(const char *s, size_t len)
{
    char name[256];
    if (len == 0 || len >= sizeof name)
        return 0;
    memcpy(name, s, len);
    name[len] = '\0';
    if (strchr(name, '/'))
        return 0;
    static const char *const fixed[] = {"index.html", "metrics.csv", "metrics.md", "fits.csv",
                                        "fits.md",    "explorer"};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        if (strcmp(name, fixed[i]) == 0)
            return 1;
    if (starts_with(name, "fig-") && len > 8)
        return ends_with(name, ".png") || ends_with(name, ".svg");
    if (starts_with(name, "compare-") && len > 12)
        return ends_with(name, ".png") || ends_with(name, ".csv");
    return 0;
}

static const glint_folder_kind report_kind = {"a report", "report", written_name};

int glint_report_file_name(const char *name)
{
    return glint_folder_own_name(&report_kind, name);
}

glint_result glint_report_folder_begin(glint_report_folder *f, const char *target,
                                       glint_error *err)
{
    return glint_output_folder_begin(f, target, &report_kind, err);
}
