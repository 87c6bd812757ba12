/* The report's folder, all or nothing (src/io/folder.h): the names a
 * report writes. */
#include <string.h>

#include "../common/text.h"
#include "report.h"

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* The names the report writes: index.html, metrics.csv, metrics.md,
 * fits.csv, fits.md, gpu.csv, gpu.md, flip-n.csv, fig-*.png, fig-*.svg,
 * compare-*.png, compare-*.csv,
 * and the folder explorer (the page of glint explore, kind->inner's). */
static glint_folder_entry written_entry(const glint_folder_kind *kind, const char *name)
{
    size_t len = strlen(name);
    if (starts_with(name, "explorer/"))
        return kind->inner ? kind->inner->entry(kind->inner, name + 9) : GLINT_FOLDER_FOREIGN;
    if (strchr(name, '/'))
        return GLINT_FOLDER_FOREIGN;
    if (strcmp(name, "explorer") == 0)
        return GLINT_FOLDER_DIR;
    static const char *const fixed[] = {"index.html", "metrics.csv", "metrics.md", "fits.csv",
                                        "fits.md",    "gpu.csv",     "gpu.md",   "flip-n.csv"};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        if (strcmp(name, fixed[i]) == 0)
            return GLINT_FOLDER_FILE;
    if (starts_with(name, "fig-") && len > 8 &&
        (glint__ends_with(name, ".png") || glint__ends_with(name, ".svg")))
        return GLINT_FOLDER_FILE;
    if (starts_with(name, "compare-") && len > 12 &&
        (glint__ends_with(name, ".png") || glint__ends_with(name, ".csv")))
        return GLINT_FOLDER_FILE;
    return GLINT_FOLDER_FOREIGN;
}

static const glint_folder_kind report_kind = {"a report", "report", written_entry, NULL};

glint_folder_entry glint_report_entry(const glint_folder_kind *explorer, const char *path)
{
    glint_folder_kind kind = report_kind;
    kind.inner = explorer;
    return glint_folder_entry_of(&kind, path);
}

glint_result glint_report_folder_begin(glint_report_folder *f, const char *target,
                                       const glint_folder_kind *explorer, glint_error *err)
{
    glint_folder_kind kind = report_kind;
    kind.inner = explorer;
    return glint_output_folder_begin(f, target, &kind, err);
}
