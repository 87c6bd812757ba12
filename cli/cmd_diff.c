/* glint diff: how different two images look. PSNR, SSIM and the largest
 * difference of their 8-bit sRGB pixels, and LDR-FLIP (src/image/flip.h),
 * the perceptual difference: its mean, weighted median, quartiles and
 * maximum, its error map and its weighted histogram. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../src/image/flip.h"
#include "../src/image/image.h"
#include "../src/io/atomic.h"
#include "../src/plot/figures.h"
#include "../src/plot/plot.h"
#include "cli.h"

enum { OPT_OUTPUT = 1, OPT_HISTOGRAM, OPT_PPD, OPT_MONITOR, OPT_FORMAT, OPT_MAX_FLIP };

static const cli_option options[] = {
    {OPT_OUTPUT, 'o', "output", CLI_VALUE, "MAP.png",
     "the FLIP error map: each pixel's error in magma, black for none, pale\n"
     "yellow for 1"},
    {OPT_HISTOGRAM, 0, "histogram", CLI_VALUE, "H.png",
     "FLIP's weighted histogram (.png, .svg or .pdf), with the mean and the\n"
     "weighted median"},
    {OPT_PPD, 0, "ppd", CLI_VALUE, "N",
     "pixels per degree of visual angle (default 67.02: a 0.7 m wide 3840-pixel\n"
     "monitor seen from 0.7 m)"},
    {OPT_MONITOR, 0, "monitor", CLI_VALUE, "W,R,D",
     "the pixels per degree of a monitor W metres wide with R pixels across,\n"
     "seen from D metres (instead of --ppd)"},
    {OPT_FORMAT, 0, "format", CLI_VALUE, "FMT", "table (default), csv, json or markdown"},
    {OPT_MAX_FLIP, 0, "max-flip", CLI_VALUE, "X",
     "exit 1 when FLIP's mean is over X (in [0, 1]): a gate for a test"},
    {0},
};

/* 1 when a and b name one file (both exist). */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

typedef struct diff_args {
    const char *path[2]; /* reference, test */
    const char *map, *histogram;
    char ppd_opt[48];
    double ppd;
    double max_flip; /* NAN: none */
    glint_table_format format;
} diff_args;

/* Reads the command line into a; returns -1 to go on, else the exit
 * status. */
static int parse(const cli_command *cmd, int argc, char **argv, diff_args *a)
{
    cli_parser p;
    cli_match m;
    int inputs = 0, status;
    cli_parser_init(&p, cmd, argc, argv, NULL);
    for (int id; (id = cli_next(&p, &m)) != CLI_END;) {
        switch (id) {
        case CLI_HELP: return CLI_EXIT_OK;
        case CLI_ERROR: return CLI_EXIT_USAGE;
        case CLI_POSITIONAL:
            if (inputs == 2)
                return cli_usage_error(cmd, "unexpected argument '%s': diff compares two images",
                                       m.value);
            a->path[inputs++] = m.value;
            break;
        case OPT_OUTPUT: a->map = m.value; break;
        case OPT_HISTOGRAM: a->histogram = m.value; break;
        case OPT_PPD:
        case OPT_MONITOR: {
            if (a->ppd_opt[0])
                return cli_usage_error(cmd, "%s and %s: give the pixels per degree once",
                                       a->ppd_opt, m.name);
            snprintf(a->ppd_opt, sizeof a->ppd_opt, "%s", m.name);
            if (id == OPT_PPD) {
                if ((status = cli_parse_number(cmd, m.name, m.value, &a->ppd)) != 0)
                    return status;
                if (!(a->ppd >= 0.001 && a->ppd <= 100000))
                    return cli_usage_error(cmd, "%s: %s pixels per degree is out of range "
                                                "(0.001 to 100000)",
                                           m.name, m.value);
            } else {
                double v[3];
                if ((status = cli_parse_tuple(cmd, m.name, m.value, v, 3)) != 0)
                    return status;
                a->ppd = glint_flip_ppd(v[0], v[1], v[2]);
                if (!(v[0] > 0 && v[1] > 0 && v[2] > 0))
                    return cli_usage_error(cmd, "%s: width, resolution and distance must each "
                                                "be > 0 (W metres, R pixels, D metres)",
                                           m.name);
                if (!(a->ppd >= 0.001 && a->ppd <= 100000))
                    return cli_usage_error(cmd, "%s: %s gives %g pixels per degree: out of "
                                                "range (0.001 to 100000)",
                                           m.name, m.value, a->ppd);
            }
            break;
        }
        case OPT_FORMAT:
            if ((status = cli_parse_format(cmd, m.name, m.value, &a->format)) != 0)
                return status;
            break;
        case OPT_MAX_FLIP:
            if ((status = cli_parse_number(cmd, m.name, m.value, &a->max_flip)) != 0)
                return status;
            if (!(a->max_flip >= 0 && a->max_flip <= 1))
                return cli_usage_error(cmd, "%s: '%s' is not a FLIP value in [0, 1]", m.name,
                                       m.value);
            break;
        default: return cli_usage_error(cmd, "unhandled option %s", m.name);
        }
    }
    if (inputs < 2)
        return cli_usage_error(cmd, "give two images: REFERENCE TEST (PNG or PFM)");
    const char *out[2] = {a->map, a->histogram};
    if (out[0] && out[1] && (strcmp(out[0], out[1]) == 0 || same_file(out[0], out[1])))
        return cli_usage_error(cmd, "-o and --histogram name one file, '%s'", out[0]);
    for (int i = 0; i < 2; i++)
        for (int k = 0; k < 2; k++)
            if (out[i] && (strcmp(out[i], a->path[k]) == 0 || same_file(out[i], a->path[k])))
                return cli_usage_error(cmd, "%s '%s' is the %s image: it would be overwritten",
                                       i ? "--histogram" : "-o", out[i],
                                       k ? "test" : "reference");
    if (a->map) {
        const char *dot = strrchr(a->map, '.');
        if (!dot || strcmp(dot, ".png") != 0)
            return cli_usage_error(cmd, "-o '%s': the map is a PNG (name it .png)", a->map);
    }
    if (a->histogram) {
        glint_plot_format f;
        glint_error err;
        if (glint_plot_format_from_path(a->histogram, &f, &err) != GLINT_OK)
            return cli_usage_error(cmd, "--histogram: %s", err.message);
    }
    return -1;
}

/* The pooled values as a one-row table. */
static int print_table(const cli_command *cmd, const glint_image_diff *d,
                       const glint_flip_stats *st, double ppd, glint_table_format format)
{
    static const glint_column cols[] = {
        {"psnr_db", GLINT_COLUMN_NUMBER},     {"ssim", GLINT_COLUMN_NUMBER},
        {"max_abs_diff", GLINT_COLUMN_NUMBER}, {"flip_mean", GLINT_COLUMN_NUMBER},
        {"flip_median", GLINT_COLUMN_NUMBER}, {"flip_q1", GLINT_COLUMN_NUMBER},
        {"flip_q3", GLINT_COLUMN_NUMBER},     {"flip_max", GLINT_COLUMN_NUMBER},
        {"ppd", GLINT_COLUMN_NUMBER},
    };
    glint_table t;
    glint_table_init(&t, cols, sizeof cols / sizeof cols[0]);
    int people = glint_table_for_people(format), bad = 0;
    const double flip[5] = {st->mean, st->weighted_median, st->first_quartile,
                            st->third_quartile, st->max};
    if (people) {
        bad |= glint_table_cell(&t, isinf(d->psnr_db) ? "inf" : "%.2f", d->psnr_db);
        bad |= glint_table_cell(&t, "%.5f", d->ssim);
        bad |= glint_table_cell(&t, "%.0f", d->max_abs_diff);
        for (int k = 0; k < 5; k++)
            bad |= glint_table_cell(&t, "%.5f", flip[k]);
        bad |= glint_table_cell(&t, "%.2f", ppd);
    } else {
        const double v[3] = {d->psnr_db, d->ssim, d->max_abs_diff};
        char buf[32];
        for (int k = 0; k < 3; k++) {
            glint_format_g9(buf, sizeof buf, v[k]);
            bad |= glint_table_cell(&t, "%s", buf);
        }
        for (int k = 0; k < 5; k++) {
            glint_format_g9(buf, sizeof buf, flip[k]);
            bad |= glint_table_cell(&t, "%s", buf);
        }
        glint_format_g9(buf, sizeof buf, ppd);
        bad |= glint_table_cell(&t, "%s", buf);
    }
    return cli_table_finish(cmd, &t, bad, format);
}

/* The map and the histogram: both files or neither. */
static int write_outputs(const cli_command *cmd, const diff_args *a, const glint_image *ref,
                         const float *map, const glint_flip_stats *st)
{
    glint_error err;
    glint_result r = GLINT_OK;
    glint_atomic_group outputs;
    glint_atomic_group_begin(&outputs);
    if (a->map) {
        size_t bytes = 3 * (size_t)ref->width * (size_t)ref->height;
        uint8_t *rgb = malloc(bytes);
        if (!rgb) {
            glint_atomic_group_abort(&outputs);
            return cli_fail(cmd, "out of memory for the map of %dx%d", ref->width, ref->height);
        }
        glint_image_flip_map(map, ref->width, ref->height, rgb);
        r = glint_image_write_png(a->map, ref->width, ref->height, rgb, &err);
        free(rgb);
    }
    if (r == GLINT_OK && a->histogram) {
        char title[160];
        snprintf(title, sizeof title, "LDR-FLIP, %dx%d at %.4g pixels per degree", ref->width,
                 ref->height, a->ppd);
        r = glint_figure_flip_histogram_write(map, (size_t)ref->width * (size_t)ref->height, 100,
                                              st->mean, st->weighted_median, title, 0, 0,
                                              a->histogram, &err);
    }
    if (r != GLINT_OK) {
        glint_atomic_group_abort(&outputs);
        return cli_fail(cmd, "%s", err.message);
    }
    if (glint_atomic_group_commit(&outputs, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    return 0;
}

static int run(const cli_command *cmd, int argc, char **argv)
{
    diff_args a = {.ppd = GLINT_FLIP_DEFAULT_PPD, .max_flip = NAN,
                   .format = GLINT_TABLE_ALIGNED};
    int status = parse(cmd, argc, argv, &a);
    if (status >= 0)
        return status;
    glint_error err;
    const char *out[2] = {a.map, a.histogram};
    for (int i = 0; i < 2; i++)
        if (out[i] && glint_atomic_check(out[i], &err) != GLINT_OK)
            return cli_fail(cmd, "%s", err.message);
    glint_image img[2] = {{0}, {0}};
    if (glint_image_read_two(a.path, GLINT_PIXELS_SRGB8, img, &err) != GLINT_OK)
        return cli_fail(cmd, "%s", err.message);
    float *map = NULL;
    uint8_t *everywhere = NULL;
    if (img[0].width != img[1].width || img[0].height != img[1].height) {
        status = cli_fail(cmd, "'%s' is %dx%d and '%s' is %dx%d: diff compares images of one size",
                          a.path[0], img[0].width, img[0].height, a.path[1], img[1].width,
                          img[1].height);
        goto done;
    }
    int w = img[0].width, h = img[0].height;
    size_t pixels = (size_t)w * (size_t)h;
    glint_image_diff d;
    glint_flip_stats st;
    if (glint_flip_ldr(img[0].rgb8, img[1].rgb8, w, h, a.ppd, 0, &map, &err) != GLINT_OK ||
        glint_flip_stats_of(map, pixels, &st, &err) != GLINT_OK) {
        status = cli_fail(cmd, "%s", err.message);
        goto done;
    }
    /* PSNR, SSIM and the largest difference over every pixel */
    if (!(everywhere = malloc(pixels))) {
        status = cli_fail(cmd, "out of memory for two %dx%d images", w, h);
        goto done;
    }
    memset(everywhere, 1, pixels);
    glint_image_compare(img[0].rgb8, img[1].rgb8, NULL, NULL, everywhere, w, h, &d);
    if ((status = write_outputs(cmd, &a, &img[0], map, &st)) != 0)
        goto done;
    status = print_table(cmd, &d, &st, (float)a.ppd, a.format);
    if (!status && !isnan(a.max_flip) && st.mean > a.max_flip) {
        char mean[32], limit[32];
        glint_format_g9(mean, sizeof mean, st.mean);
        cli_message(cmd, "FLIP's mean %s is over --max-flip %s", mean,
                    cli_number_text(a.max_flip, limit, sizeof limit));
        status = CLI_EXIT_FAIL;
    }
done:
    free(everywhere);
    free(map);
    glint_image_free(&img[0]);
    glint_image_free(&img[1]);
    return status;
}

const cli_command cli_cmd_diff = {
    .name = "diff",
    .summary = "how different two images look: PSNR, SSIM and LDR-FLIP",
    .synopsis = "REFERENCE TEST [-o MAP.png] [--histogram H.png] [--ppd N | --monitor W,R,D]\n"
                "    [--format table|csv|json|markdown] [--max-flip X]",
    .description =
        "Compares two images of one size, any PNG (1 to 16 bits, grey, grey and\n"
        "alpha, RGB, RGBA, palette, interlaced) or PFM (docs/IMAGES.md), both read as\n"
        "8-bit sRGB (a PFM's linear values clamped and encoded; alpha ignored).\n"
        "Prints over every pixel: psnr_db (inf when equal), ssim (luminance, 11x11\n"
        "Gaussian), max_abs_diff (the largest channel difference, in 1/255), and\n"
        "LDR-FLIP (Andersson et al., HPG 2020), the difference a viewer sees when\n"
        "flipping between the two at the given viewing distance: its mean (the\n"
        "number FLIP's users quote), weighted median and quartiles (each pixel\n"
        "weighted by its error), and maximum, each in [0, 1], and the pixels per\n"
        "degree it used (ppd, as the float FLIP computes with). -o writes the FLIP\n"
        "map, --histogram its weighted histogram. With --max-flip X the exit status\n"
        "is 1 when the mean is over X, so that a renderer's test can call it.",
    .options = options,
    .run = run,
};
