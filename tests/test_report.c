/* The report (src/report): verdicts on metric sets made up here with
 * known answers, the fits' table, what compute gathers, the page written
 * from numbers made up here, and the report's folder put in place all at
 * once or not at all. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "../src/report/page.h"
#include "../src/report/report.h"
#include "testutil.h"

/* A report of two models at n = 10 and 100, every metric 0 unless set. */
typedef struct fake {
    glint_report r;
    glint_metrics metrics[2 * 2], reference[2];
    double n[2];
} fake;

static void fake_init(fake *f, const glint_model *a, const glint_model *b)
{
    memset(f, 0, sizeof *f);
    f->n[0] = 10;
    f->n[1] = 100;
    f->r.n = f->n;
    f->r.n_count = 2;
    f->r.all[0] = glint_model_reference();
    f->r.all[1] = a;
    f->r.all[2] = b;
    f->r.models = f->r.all + 1;
    f->r.model_count = f->r.table_count = 2;
    f->r.metrics = f->metrics;
    f->r.reference = f->reference;
    for (int j = 0; j < 2; j++) {
        f->reference[j].energy_ratio = 1;
        f->reference[j].half_width_deg = 20;
        f->reference[j].extent_deg = 40;
        for (int i = 0; i < 2; i++) {
            f->metrics[i * 2 + j].energy_ratio = 1;
            f->metrics[i * 2 + j].half_width_deg = 20;
            f->metrics[i * 2 + j].extent_deg = 40;
        }
    }
}

/* metrics of model i (0: a, 1: b) at n[j] */
static glint_metrics *at(fake *f, int i, int j) { return &f->metrics[i * 2 + j]; }

static void verdict_on_known_metric_sets(void **state)
{
    (void)state;
    const glint_model *a = glint_model_find("schlick-mod"), *b = glint_model_find("schlick");
    fake f;
    fake_init(&f, a, b);
    /* an error: a smaller at n = 10, larger at n = 100 */
    at(&f, 0, 0)->max_abs = 0.1, at(&f, 1, 0)->max_abs = 0.2;
    at(&f, 0, 1)->max_abs = 0.3, at(&f, 1, 1)->max_abs = 0.2;
    /* the energy: 1.8 times the light is nearer right than half of it
     * (ln 1.8 = 0.588 < ln 2 = 0.693), though |v - 1| would say 0.8 > 0.5;
     * 1.25 times against 0.8 times: ln 1.25 = -ln 0.8, the same */
    at(&f, 0, 0)->energy_ratio = 1.8, at(&f, 1, 0)->energy_ratio = 0.5;
    at(&f, 0, 1)->energy_ratio = 1.25, at(&f, 1, 1)->energy_ratio = 0.8;
    /* an angle: 21 degrees is nearer cos^n's 20 than 18 is, at both n */
    at(&f, 0, 0)->half_width_deg = 21, at(&f, 1, 0)->half_width_deg = 18;
    at(&f, 0, 1)->half_width_deg = 21, at(&f, 1, 1)->half_width_deg = 18;
    /* within the metrics' accuracy (a relative 1e-6): the same */
    at(&f, 0, 0)->rms = 1e-3, at(&f, 1, 0)->rms = 1e-3 * (1 + 1e-7);
    at(&f, 0, 1)->rms = 1e-3, at(&f, 1, 1)->rms = 1e-3 * (1 + 1e-5);
    glint_verdict v;
    assert_int_equal(glint_report_verdict(&f.r, a, b, &v, NULL), GLINT_OK);
    assert_int_equal(v.n_count, 2);
    const glint_verdict_metric *m = &v.metric[GLINT_METRIC_MAX_ABS];
    assert_int_equal(m->which[0], 1);
    assert_int_equal(m->which[1], -1);
    assert_int_equal(m->better, 1);
    assert_int_equal(m->worse, 1);
    m = &v.metric[GLINT_METRIC_ENERGY_RATIO];
    assert_int_equal(m->which[0], 1);
    assert_int_equal(m->which[1], 0);
    m = &v.metric[GLINT_METRIC_HALF_WIDTH_DEG];
    assert_int_equal(m->better, 2);
    assert_int_equal(m->worse, 0);
    m = &v.metric[GLINT_METRIC_RMS];
    assert_int_equal(m->which[0], 0);
    assert_int_equal(m->which[1], 1);
    /* untouched metrics: equal everywhere */
    m = &v.metric[GLINT_METRIC_TAIL_MAX];
    assert_int_equal(m->better + m->worse, 0);
    /* b against a: every answer turned round */
    glint_verdict w;
    assert_int_equal(glint_report_verdict(&f.r, b, a, &w, NULL), GLINT_OK);
    for (int k = 0; k < GLINT_METRIC_COUNT; k++)
        for (int j = 0; j < 2; j++)
            assert_int_equal(w.metric[k].which[j], -v.metric[k].which[j]);
    glint_error err;
    assert_int_equal(glint_report_verdict(&f.r, a, glint_model_find("sg"), &v, &err),
                     GLINT_ERR_INVALID);
}

static void fits_table_writes_the_parameters_as_text(void **state)
{
    (void)state;
    const glint_model *fam = glint_model_find("schlick-mod-k");
    assert_non_null(fam);
    fake f;
    fake_init(&f, glint_model_find("schlick-mod"), glint_model_find("schlick"));
    glint_fit_result fits[2] = {{.count = 1, .param = {0.4375}, .value = 0.015625,
                                 .published_param = {0.5}, .published_value = 0.03125,
                                 .at_bound = 0},
                                {.count = 1, .param = {0}, .value = 0.25,
                                 .published_param = {0.5}, .published_value = 0.5,
                                 .at_bound = 1}};
    f.r.fitted[0] = fam;
    f.r.fit_count = 1;
    f.r.fits = fits;
    glint_table t;
    assert_int_equal(glint_report_fits_table(&t, &f.r, GLINT_TABLE_CSV), 0);
    const char *want[16] = {"schlick-mod-k", "10", "max_abs", "k=0.4375", "0.015625", "k=0.5",
                            "0.03125", "0", "schlick-mod-k", "100", "max_abs", "k=0", "0.25",
                            "k=0.5", "0.5", "1"};
    assert_int_equal(t.ncells, 16);
    for (int i = 0; i < 16; i++)
        assert_string_equal(t.cells[i], want[i]);
    glint_table_free(&t);
    assert_int_equal(glint_report_fits_table(&t, &f.r, GLINT_TABLE_MARKDOWN), 0);
    assert_string_equal(t.cells[3], "k = 0.4375");
    assert_string_equal(t.cells[15], "yes");
    glint_table_free(&t);
}

/* The models: the table's but the reference and the families, then an
 * added formula (the reference and a table row added again are not
 * repeated); the metrics those of glint_metrics_compute. */
static void compute_gathers_the_models_and_their_numbers(void **state)
{
    (void)state;
    glint_model *mine = test_model_parse("mine = c^n * (2 - c^n)");
    const glint_model *added[3] = {glint_model_reference(), glint_model_find("sg"), mine};
    glint_report r;
    glint_error err;
    assert_int_equal(glint_report_compute(&r, added, 3, NULL, NULL, &err), GLINT_OK);
    size_t table = 0;
    for (size_t i = 0; i < glint_model_count(); i++) {
        const glint_model *m = glint_model_at(i);
        if (m != glint_model_reference() && !(m->flags & GLINT_MODEL_FAMILY))
            assert_ptr_equal(r.models[table++], m);
    }
    assert_int_equal(r.table_count, table);
    assert_int_equal(r.model_count, table + 1);
    assert_ptr_equal(r.models[table], mine);
    assert_int_equal(r.added_count, 2);
    assert_int_equal(r.fit_count, GLINT_REPORT_FAMILY_COUNT); /* mine has no parameter */
    size_t j = glint_report_n_index(&r, 100);
    assert_true(r.n[j] == 100);
    glint_metrics want;
    assert_int_equal(glint_metrics_compute(mine, 100, &want, NULL), GLINT_OK);
    const glint_metrics *got = glint_report_metrics_of(&r, mine, j);
    assert_non_null(got);
    assert_true(got->max_abs == want.max_abs && got->energy_ratio == want.energy_ratio);
    assert_null(glint_report_metrics_of(&r, glint_model_find("sg-a"), 0));

    /* On a GPU, with the driver hidden (GLINT_VULKAN_DRIVER set and empty,
     * or a build without the compiler): nothing measured, the reason
     * kept, and it is no failure; the errors are the metrics' at n = 50 */
    char *saved = getenv("GLINT_VULKAN_DRIVER") ? strdup(getenv("GLINT_VULKAN_DRIVER")) : NULL;
    assert_int_equal(setenv("GLINT_VULKAN_DRIVER", "", 1), 0);
    glint_report_gpu g;
    assert_int_equal(glint_report_gpu_compute(&g, &r, &err), GLINT_OK);
    assert_null(g.measured);
    assert_true(strstr(g.missing, "GLINT_VULKAN_DRIVER") || strstr(g.missing, "built without"));
    assert_int_equal(g.model_count, 1 + r.model_count);
    assert_ptr_equal(g.models, r.all);
    j = glint_report_n_index(&r, GLINT_REPORT_GPU_N);
    assert_true(r.n[j] == GLINT_REPORT_GPU_N);
    assert_true(g.error[0] == r.reference[j].max_abs);
    for (size_t i = 1; i < g.model_count; i++)
        assert_true(g.error[i] == glint_report_metrics_of(&r, r.all[i], j)->max_abs);
    glint_report_gpu_free(&g);
    if (saved)
        setenv("GLINT_VULKAN_DRIVER", saved, 1);
    else
        unsetenv("GLINT_VULKAN_DRIVER");
    free(saved);
    glint_report_free(&r);
    glint_model_free(mine);
}

/* Two measurements of the same models agree, every byte of every cost
 * (RADV's compiler is deterministic), or both say the same missing. */
static void assert_same_gpu(const glint_report_gpu *a, const glint_report_gpu *b)
{
    assert_string_equal(a->missing, b->missing);
    assert_int_equal(a->model_count, b->model_count);
    for (size_t i = 0; i < a->model_count; i++)
        assert_true(a->error[i] == b->error[i]);
    assert_int_equal(a->measured != NULL, b->measured != NULL);
    if (!a->measured)
        return;
    const glint_gpu_report *x = a->measured, *y = b->measured;
    assert_int_equal(x->model_count, y->model_count);
    assert_int_equal(x->target_count, y->target_count);
    assert_int_equal(x->evaluations, y->evaluations);
    assert_string_equal(x->driver, y->driver);
    size_t t = x->target_count;
    assert_memory_equal(x->cost, y->cost, (x->model_count * t + 1) * sizeof *x->cost);
    assert_memory_equal(x->reference, y->reference, t * sizeof *x->reference);
    assert_memory_equal(x->targets, y->targets, t * sizeof *x->targets);
    assert_memory_equal(x->wave_size, y->wave_size, t * sizeof *x->wave_size);
}

/* The GPU's section measured in a process of its own (glint_report_gpu_start
 * and _finish, over glint_gpu_measure_start and _finish) gives what
 * glint_report_gpu_compute gives in turn; so does finish where the process
 * was killed before it answered, or is gone (both measure in turn). The report is cut to the reference and
 * one model, to keep each measurement short. */
static void gpu_measured_apart_is_the_same(void **state)
{
    (void)state;
    glint_report r;
    glint_error err;
    assert_int_equal(glint_report_compute(&r, NULL, 0, NULL, NULL, &err), GLINT_OK);
    glint_report t = r;
    t.model_count = 1;
    glint_report_gpu in_turn, apart;
    assert_int_equal(glint_report_gpu_compute(&in_turn, &t, &err), GLINT_OK);
    assert_int_equal(in_turn.model_count, 2);

    glint_report_gpu_pending p;
    glint_report_gpu_start(&p, &t);
    /* a process where there is a driver to measure with, none where not */
    char why[GLINT_ERROR_MESSAGE_SIZE];
    assert_int_equal(p.pid > 0, glint_gpu_available(why, sizeof why));
    assert_int_equal(glint_report_gpu_finish(&p, &apart, &t, &err), GLINT_OK);
    assert_int_equal(p.pid, 0);
    assert_same_gpu(&in_turn, &apart);
    glint_report_gpu_free(&apart);

    glint_report_gpu_start(&p, &t);
    if (p.pid > 0)
        assert_int_equal(kill((pid_t)p.pid, SIGKILL), 0);
    assert_int_equal(glint_report_gpu_finish(&p, &apart, &t, &err), GLINT_OK);
    assert_same_gpu(&in_turn, &apart);
    glint_report_gpu_free(&apart);

    /* as where no process could start: the one started is put away first */
    glint_report_gpu_start(&p, &t);
    if (p.pid > 0) {
        assert_int_equal(kill((pid_t)p.pid, SIGKILL), 0);
        assert_int_equal(waitpid((pid_t)p.pid, NULL, 0), (pid_t)p.pid);
        close(p.fd);
        p.pid = 0;
        p.fd = -1;
    }
    assert_int_equal(glint_report_gpu_finish(&p, &apart, &t, &err), GLINT_OK);
    assert_same_gpu(&in_turn, &apart);
    glint_report_gpu_free(&apart);

    glint_report_gpu_free(&in_turn);
    glint_report_free(&r);
}

/* The section "In hardware": every form's numbers are glint_fixed_measure's
 * for that form prepared here at that n; the divide forms keep the bound of
 * correct rounding (0.5 LSB), lut256 at n = 1 is exact (its entries are
 * 256 i, its interpolation c itself), and the 24-bit table at n = 1000 is
 * as far from cos^1000 as the straight line from (255/256)^1000 to 1 over
 * the top interval, computed here in f64. */
static void fixed_section_numbers_are_the_measured_ones(void **state)
{
    (void)state;
    static const uint32_t n[] = {1, 10, 100, 1000};
    glint_report_fixed f;
    glint_error err;
    assert_int_equal(glint_report_fixed_compute(&f, n, 4, &err), GLINT_OK);
    assert_int_equal(f.n_count, 4);
    assert_true(f.table_n[0] == 1 && f.table_n[1] == 2 && f.table_n[2] == 3);
    const char *labels[GLINT_REPORT_FIXED_FORMS] = {
        "schlick q16", "schlick q16-newton", "schlick-mod q16", "schlick-mod q16-newton",
        "schlick2 q16", "schlick2 q16-newton", "lyon (pow-trunc m=4)", "lut256", "lut256:12"};
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        assert_string_equal(f.label[i], labels[i]);
        double worst = 0;
        for (size_t j = 0; j < 4; j++) {
            glint_q16_lobe lobe;
            glint_fixed_error want;
            assert_int_equal(glint_q16_lobe_prepare(&f.form[i], n[j], &lobe, NULL), GLINT_OK);
            assert_int_equal(glint_fixed_measure(&lobe, 1, &want, NULL), GLINT_OK);
            const glint_fixed_error *got = glint_report_fixed_at(&f, i, j);
            if (got->max_lsb != want.max_lsb || got->metrics.max_abs != want.metrics.max_abs)
                fail_msg("%s at n = %u: %.9g LSB, max_abs %.9g; measured %.9g, %.9g", labels[i],
                         n[j], got->max_lsb, got->metrics.max_abs, want.max_lsb,
                         want.metrics.max_abs);
            worst = fmax(worst, want.max_lsb);
            if (i % 2 == 0 && i < 6)
                assert_true(got->max_lsb <= 0.5);
        }
        assert_true(glint_report_fixed_worst_lsb(&f, i) == worst);
    }
    /* the indices the section is read by */
    assert_string_equal(f.label[GLINT_REPORT_FIXED_SCHLICK_MOD], "schlick-mod q16");
    assert_string_equal(f.label[GLINT_REPORT_FIXED_LYON], "lyon (pow-trunc m=4)");
    assert_string_equal(f.label[GLINT_REPORT_FIXED_LUT256], "lut256");
    assert_string_equal(f.label[GLINT_REPORT_FIXED_LUT256_12], "lut256:12");
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        assert_int_equal(f.form[i].kind == GLINT_FIXED_LUT256, i >= GLINT_REPORT_FIXED_LUT256);
        if (i < GLINT_REPORT_FIXED_RATIONAL)
            assert_int_equal(f.form[i].divider, i % 2 ? GLINT_FIXED_NEWTON : GLINT_FIXED_DIVIDE);
    }
    assert_int_equal(f.form[GLINT_REPORT_FIXED_LYON].kind, GLINT_FIXED_POW_TRUNC);
    assert_true(glint_report_fixed_at(&f, GLINT_REPORT_FIXED_LUT256, 0)->max_lsb == 0);
    assert_true(glint_report_fixed_at(&f, GLINT_REPORT_FIXED_LUT256, 0)->metrics.max_abs == 0);
    double v = pow(255.0 / 256.0, 1000.0), line = 0;
    for (int k = 0; k <= 256; k++) {
        double c = (65280.0 + k) / 65536.0;
        line = fmax(line, fabs(v + (1 - v) * k / 256.0 - pow(c, 1000.0)));
    }
    assert_true(fabs(f.lut24_at_1000.metrics.max_abs - line) < 1e-4);
    /* the table: a row per form, the cells the numbers above as printed */
    glint_table t;
    assert_int_equal(glint_report_fixed_table(&t, &f, GLINT_TABLE_CSV), 0);
    assert_int_equal(t.ncells, GLINT_REPORT_FIXED_FORMS * 7);
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        assert_string_equal(t.cells[i * 7], labels[i]);
        for (size_t k = 0; k < 3; k++) {
            const glint_fixed_error *e = glint_report_fixed_at(&f, i, k + 1);
            assert_true(strtod(t.cells[i * 7 + 1 + k], NULL) == e->max_lsb ||
                        fabs(strtod(t.cells[i * 7 + 1 + k], NULL) / e->max_lsb - 1) < 1e-8);
            assert_true(fabs(strtod(t.cells[i * 7 + 4 + k], NULL) - e->metrics.max_abs) <=
                        1e-8 * e->metrics.max_abs);
        }
    }
    glint_table_free(&t);
    glint_report_fixed_free(&f);
    /* exponents without the table's */
    static const uint32_t lacking[] = {10, 1000};
    assert_int_equal(glint_report_fixed_compute(&f, lacking, 2, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "lack n = 100"));
    glint_report_fixed_free(&f);
}

/* An explorer's folder for the tests: two files, one in a folder. */
static glint_folder_entry page_entry(const glint_folder_kind *kind, const char *path)
{
    (void)kind;
    glint_folder_entry a = glint_folder_name_entry("index.html", path);
    return a != GLINT_FOLDER_FOREIGN ? a : glint_folder_name_entry("assets/page.js", path);
}
static const glint_folder_kind page_kind = {"an explorer", "explorer", page_entry, NULL};

static void report_file_names(void **state)
{
    (void)state;
    const char *yes[] = {"index.html", "metrics.csv", "fits.md", "fig-lobe.png", "fig-polar.svg",
                         "gpu.csv", "gpu.md", "fig-gpu-cost.png", "fig-gpu-cost.svg",
                         "compare-teapot-n10.png", "compare-chart-n500.csv",
                         "fig-flip-n.png", "fig-flip-n.svg", "flip-n.csv",
                         "explorer/index.html", "explorer/assets/page.js"};
    const char *dirs[] = {"explorer", "explorer/assets"};
    const char *temporaries[] = {".index.html.12345-0000abcd.tmp", ".fig-lobe.svg.1-deadbeef.tmp",
                                 "explorer/.index.html.7-0123abcd.tmp",
                                 "explorer/assets/.page.js.99-ffffffff.tmp",
                                 ".explorer.5-01234567.tmp"};
    const char *no[] = {"notes.txt", "index.htm", "fig-.png", "compare-x.svg", ".index.html.tmp",
                        "flip-n.md", "flip-n.png", "fig-flip-n.csv",
                        ".index.html.12-0000abc.tmp", ".index.html.-0000abcd.tmp",
                        ".notes.txt.12345-0000abcd.tmp", "..12345-0000abcd.tmp", "metrics.csv~",
                        "explorers", "explorer.html", "explorer/notes.txt", "explorer/pictures",
                        "explorer/assets/page.js/x", "explorer/assets/other.js",
                        "explorer/.notes.txt.7-0123abcd.tmp", "explorer/metrics.csv",
                        "sub/index.html", "explorer/"};
    for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++)
        if (glint_report_entry(&page_kind, yes[i]) != GLINT_FOLDER_FILE)
            fail_msg("'%s' should be a report's file", yes[i]);
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++)
        if (glint_report_entry(&page_kind, dirs[i]) != GLINT_FOLDER_DIR)
            fail_msg("'%s' should be a report's folder", dirs[i]);
    for (size_t i = 0; i < sizeof temporaries / sizeof temporaries[0]; i++)
        if (glint_report_entry(&page_kind, temporaries[i]) != GLINT_FOLDER_TEMPORARY)
            fail_msg("'%s' should be a report's temporary", temporaries[i]);
    for (size_t i = 0; i < sizeof no / sizeof no[0]; i++)
        if (glint_report_entry(&page_kind, no[i]) != GLINT_FOLDER_FOREIGN)
            fail_msg("'%s' should not be a report's file", no[i]);
    /* without an explorer, nothing in explorer/ is the report's */
    assert_int_equal(glint_report_entry(NULL, "explorer/index.html"), GLINT_FOLDER_FOREIGN);
}

/* ---- the page ---- */

/* A page's numbers, made up: schlick-mod, schlick and a model added with a
 * name and formula HTML must escape, at n = 10, 100 and 1000; the integer
 * forms at the same exponents; two render sheets. */
typedef struct page_fake {
    glint_report r;
    glint_metrics metrics[3 * 3], reference[3];
    double n[3];
    glint_model odd;
    glint_report_fixed fixed;
    uint32_t fixed_n[3];
    glint_fixed_error error[GLINT_REPORT_FIXED_FORMS * 3];
    glint_table renders[2];
    /* FLIP against n: the teapot (its n matters) and the chart (it does not) */
    glint_report_flip flip;
    double flip_mean[GLINT_REPORT_FLIP_SCENES * GLINT_REPORT_FLIP_N * 4];
    double flip_median[GLINT_REPORT_FLIP_SCENES * GLINT_REPORT_FLIP_N * 4];
    /* on a GPU: the four models on polaris10 and navi21 */
    glint_report_gpu gpu;
    glint_gpu_report gpu_report;
    glint_gpu_cost gpu_cost[4 * 2], gpu_reference[2];
    int gpu_targets[2];
    glint_report_page page;
} page_fake;

/* model i on target k: inverse throughput, vector instructions, the bare
 * formula's, the whole program's */
static void gpu_set(page_fake *f, size_t i, size_t k, double throughput, double valu,
                    double bare_valu, double program_valu)
{
    glint_gpu_cost *c = &f->gpu_cost[i * 2 + k];
    c->exported.throughput = throughput;
    c->exported.valu = valu;
    c->bare.valu = bare_valu;
    c->program_valu = program_valu;
    if (i == 0)
        f->gpu_reference[k] = *c;
}

static glint_metrics *page_at(page_fake *f, int i, int j) { return &f->metrics[i * 3 + j]; }

static void page_fake_init(page_fake *f)
{
    memset(f, 0, sizeof *f);
    const double n[3] = {10, 100, 1000};
    const glint_model *mod = glint_model_find("schlick-mod");
    const glint_model *schlick = glint_model_find("schlick");
    f->odd = *glint_model_find("schlick-mod-k"); /* one parameter, k = 0.5 */
    f->odd.name = "a<b&c>";
    f->odd.formula = "c^2 <&> c";
    f->odd.origin = "";
    glint_report *r = &f->r;
    memcpy(f->n, n, sizeof n);
    r->n = f->n;
    r->n_count = 3;
    r->all[0] = glint_model_reference();
    r->all[1] = mod;
    r->all[2] = schlick;
    r->all[3] = &f->odd;
    r->models = r->all + 1;
    r->model_count = 3;
    r->table_count = 2;
    r->added[0] = &f->odd;
    r->added_count = 1;
    r->metrics = f->metrics;
    r->reference = f->reference;
    for (int j = 0; j < 3; j++) {
        f->reference[j] = (glint_metrics){.energy_ratio = 1, .half_width_deg = 20 + j,
                                          .extent_deg = 40 + j};
        for (int i = 0; i < 3; i++)
            *page_at(f, i, j) = f->reference[j];
        /* the modification: better on max_abs at every n, worse on
         * epi_max_rel at every n; the added model between them on max_abs,
         * 0 on the others */
        page_at(f, 0, j)->max_abs = 0.125, page_at(f, 1, j)->max_abs = 0.25;
        page_at(f, 2, j)->max_abs = 0.2;
        page_at(f, 1, j)->epi_max_rel = 0.1 * (j + 1);
        page_at(f, 0, j)->epi_max_rel = 0.1 * (j + 4);
        page_at(f, 1, j)->rms = 0.02;
    }
    /* rms: better at 10, worse at 100, the same at 1000 */
    page_at(f, 0, 0)->rms = 0.01, page_at(f, 0, 1)->rms = 0.03, page_at(f, 0, 2)->rms = 0.02;

    glint_report_fixed *x = &f->fixed;
    for (int j = 0; j < 3; j++) {
        f->fixed_n[j] = (uint32_t)n[j];
        x->table_n[j] = (size_t)j;
    }
    x->n = f->fixed_n;
    x->n_count = 3;
    x->error = f->error;
    /* the largest LSB of each form over n (put at n = 1000 for one form) and
     * max_abs at n = 100; schlick-mod's and lut256's at n = 1000 */
    const double lsb[GLINT_REPORT_FIXED_FORMS] = {0.5, 0.75, 0.25, 1.5, 0.375,
                                                  1.25, 2.5, 0.75, 4.25};
    const double abs100[GLINT_REPORT_FIXED_FORMS] = {0.5, 0.4, 0.3, 0.6, 0.05, 0.7, 0.8, 0.9, 0.01};
    for (size_t i = 0; i < GLINT_REPORT_FIXED_FORMS; i++) {
        snprintf(x->label[i], sizeof x->label[i], "form %zu", i);
        for (int j = 0; j < 3; j++) {
            glint_fixed_error *e = &f->error[i * 3 + (size_t)j];
            e->max_lsb = i == GLINT_REPORT_FIXED_SCHLICK_MOD_NEWTON && j < 2 ? 0.5 : lsb[i];
            e->metrics.max_abs = j == 1 ? abs100[i] : 0.75;
        }
    }
    f->error[GLINT_REPORT_FIXED_SCHLICK_MOD * 3 + 2].metrics.max_abs = 0.25;
    f->error[GLINT_REPORT_FIXED_LUT256 * 3 + 2].metrics.max_abs = 0.125;
    x->lut24_at_1000.metrics.max_abs = 0.375;

    static const glint_column col[] = {{"sheet", GLINT_COLUMN_TEXT}};
    for (int i = 0; i < 2; i++) {
        glint_table_init(&f->renders[i], col, 1);
        assert_int_equal(glint_table_cell(&f->renders[i], "the sheet's row %d", i), 0);
    }
    /* phong, schlick-mod, schlick and the odd model; the odd one alone
     * within max_abs 0.01, and cheaper than phong on polaris10 only */
    glint_report_gpu *g = &f->gpu;
    g->models = r->all;
    g->model_count = 4;
    const double error[4] = {0, 0.125, 0.25, 0.005};
    memcpy(g->error, error, sizeof error);
    f->gpu_targets[0] = glint_gpu_target_find("polaris10");
    f->gpu_targets[1] = glint_gpu_target_find("navi21");
    f->gpu_report = (glint_gpu_report){.model_count = 4, .target_count = 2,
                                       .cost = f->gpu_cost, .reference = f->gpu_reference,
                                       .targets = f->gpu_targets, .evaluations = 16};
    snprintf(f->gpu_report.driver, sizeof f->gpu_report.driver, "radv <Mesa> & co");
    gpu_set(f, 0, 0, 50, 7, 3, 512), gpu_set(f, 0, 1, 13.5, 7, 3, 504);
    gpu_set(f, 1, 0, 34, 9, 6, 500), gpu_set(f, 1, 1, 21.25, 9, 6, 542);
    gpu_set(f, 2, 0, 42, 8, 4, 520), gpu_set(f, 2, 1, 15, 8, 4, 512);
    gpu_set(f, 3, 0, 38, 12, 4, 530), gpu_set(f, 3, 1, 14, 12, 2, 515);
    g->measured = &f->gpu_report;
    /* FLIP: r->all's four models (phong 0, mod, schlick, odd); on the
     * teapot the modification is not closer at n = 1, the same at n = 5,
     * closer at 10 to 1000; on the chart's spheres not closer below
     * n = 50, closer from 50 */
    glint_report_flip *fl = &f->flip;
    const double flip_n[GLINT_REPORT_FLIP_N] = {1, 5, 10, 50, 100, 500, 1000};
    *fl = (glint_report_flip){.scene = {"teapot", "chart"}, .uses_n = {1, 0}, .models = r->all,
                              .model_count = 4, .mean = f->flip_mean,
                              .median = f->flip_median};
    memcpy(fl->n, flip_n, sizeof flip_n);
    for (size_t s = 0; s < GLINT_REPORT_FLIP_SCENES; s++)
        for (size_t j = 0; j < GLINT_REPORT_FLIP_N; j++) {
            double *m = &f->flip_mean[(s * GLINT_REPORT_FLIP_N + j) * 4];
            double mod_v = s == 1 ? (j >= 3 ? 0.01 : 0.03) : j == 0 ? 0.04 : j == 1 ? 0.05 : 0.02;
            double schlick_v = s == 1 ? 0.02 : j == 0 ? 0.03 : j == 1 ? 0.05 : 0.04;
            m[0] = 0, m[1] = mod_v, m[2] = schlick_v, m[3] = 0.01 * (double)(j + 1);
            for (int i = 0; i < 4; i++)
                f->flip_median[(s * GLINT_REPORT_FLIP_N + j) * 4 + (size_t)i] = 2 * m[i];
        }
    f->page = (glint_report_page){.report = r, .fixed = x, .gpu = g, .renders = f->renders,
                                  .render_count = 2, .flip = fl, .explorer = 1};
}

static void page_fake_free(page_fake *f)
{
    for (int i = 0; i < 2; i++)
        glint_table_free(&f->renders[i]);
}

/* The page as a string, the caller's to free. */
static char *page_text(const glint_report_page *p)
{
    char *text = NULL;
    size_t size = 0;
    FILE *to = open_memstream(&text, &size);
    assert_non_null(to);
    assert_int_equal(glint_report_page_print(p, to), 0);
    assert_int_equal(fclose(to), 0);
    assert_int_equal(strlen(text), size);
    char *copy = malloc(size + 1);
    assert_non_null(copy);
    memcpy(copy, text, size + 1);
    free(text);
    return copy;
}

/* Where part first is in text; fails when it is not there. */
static size_t place_of(const char *text, const char *part)
{
    const char *at = strstr(text, part);
    if (!at)
        fail_msg("the page lacks: %s", part);
    return (size_t)(at - text);
}

static void assert_has(const char *text, const char *part)
{
    if (!strstr(text, part))
        fail_msg("the page lacks: %s", part);
}

static void assert_lacks(const char *text, const char *part)
{
    if (strstr(text, part))
        fail_msg("the page has: %s", part);
}

/* Every file of the page's links: the tables, the figures' PNG and SVG,
 * the two sheets given (teapot at n = 10 and 50) and the explorer. */
static int linked_file(const char *name, int explorer)
{
    static const char *const figures[] = {"lobe",  "approx", "epi-error", "compare",
                                          "error-angle", "polar", "energy", "fixed-error"};
    static const char *const files[] = {"metrics.csv", "metrics.md", "fits.csv", "fits.md",
                                        "gpu.csv", "gpu.md", "fig-gpu-cost.png",
                                        "fig-gpu-cost.svg",
                                        "compare-teapot-n10.png", "compare-teapot-n10.csv",
                                        "compare-teapot-n50.png", "compare-teapot-n50.csv",
                                        "fig-flip-n.png", "fig-flip-n.svg", "flip-n.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (strcmp(name, files[i]) == 0)
            return 1;
    for (size_t i = 0; i < sizeof figures / sizeof figures[0]; i++) {
        char png[64], svg[64];
        snprintf(png, sizeof png, "fig-%s.png", figures[i]);
        snprintf(svg, sizeof svg, "fig-%s.svg", figures[i]);
        if (strcmp(name, png) == 0 || strcmp(name, svg) == 0)
            return 1;
    }
    return explorer && strcmp(name, "explorer/index.html") == 0;
}

/* Checks every href="..." and src="..." of the page; returns how many. */
static int check_links(const char *text, int explorer)
{
    int count = 0;
    for (const char *at = text; (at = strpbrk(at, "hs")) != NULL; at++) {
        size_t skip = strncmp(at, "href=\"", 6) == 0 ? 6 : strncmp(at, "src=\"", 5) == 0 ? 5 : 0;
        if (!skip || (at > text && at[-1] != ' '))
            continue;
        const char *end = strchr(at + skip, '"');
        assert_non_null(end);
        char name[512];
        snprintf(name, sizeof name, "%.*s", (int)(end - at) - (int)skip, at + skip);
        name[strcspn(name, "#")] = '\0'; /* the file, without the address's fragment */
        if (!linked_file(name, explorer))
            fail_msg("the page links to '%s', which the report does not write", name);
        count++;
    }
    return count;
}

static void page_links_only_the_files_written(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    char *text = page_text(&f.page);
    assert_true(strncmp(text, "<!DOCTYPE html>\n", 16) == 0);
    size_t len = strlen(text);
    assert_true(len > 7 && strcmp(text + len - 8, "</html>\n") == 0);
    assert_true(check_links(text, 1) > 40);
    /* each figure shown where its section says, and its files linked */
    static const char *const order[] = {"lobe",  "approx", "epi-error", "compare",
                                        "error-angle", "polar", "energy", "fixed-error"};
    size_t last = 0;
    for (size_t k = 0; k < 8; k++) {
        assert_string_equal(glint_report_figure(k), order[k]);
        char want[128];
        snprintf(want, sizeof want, "<figure id=\"fig-%s\">\n<a href=\"fig-%s.svg\"><img "
                                    "src=\"fig-%s.png\"", order[k], order[k], order[k]);
        size_t at = place_of(text, want);
        if (at < last)
            fail_msg("figure %s missing or out of order", order[k]);
        last = at;
        snprintf(want, sizeof want, "<li><a href=\"fig-%s.png\">", order[k]);
        assert_has(text, want);
    }
    assert_null(glint_report_figure(8));
    /* the sections in order, "In hardware" after the renders, "On a GPU"
     * after it, with its figure and files */
    static const char *const sections[] = {"paper", "measured", "fits", "renders", "hardware",
                                           "gpu", "files"};
    last = 0;
    for (size_t i = 0; i < 7; i++) {
        char want[64];
        snprintf(want, sizeof want, "<h2 id=\"%s\">", sections[i]);
        size_t at = place_of(text, want);
        if (at < last)
            fail_msg("section %s missing or out of order", sections[i]);
        last = at;
    }
    /* the two sheets given, each with its table; not the others */
    assert_has(text, "<img src=\"compare-teapot-n10.png\" alt=\"teapot at n = 10 under every "
                     "model\">");
    assert_has(text, "<b>teapot, n = 50.</b>");
    assert_has(text, "the sheet's row 0");
    assert_has(text, "the sheet's row 1");
    assert_lacks(text, "n500");
    assert_lacks(text, "compare-chart");
    assert_true(place_of(text, "<figure id=\"fig-gpu-cost\">\n<a href=\"fig-gpu-cost.svg\"><img "
                               "src=\"fig-gpu-cost.png\"") > place_of(text, "<h2 id=\"gpu\">"));
    assert_has(text, "<b>Figure 10.</b>");
    assert_has(text, "<li><a href=\"gpu.csv\">gpu.csv</a>, <a href=\"gpu.md\">gpu.md</a></li>");
    assert_has(text, "<li><a href=\"fig-gpu-cost.png\">fig-gpu-cost.png</a>");
    /* the explorer beside the page */
    assert_has(text, "<a href=\"explorer/index.html#m=schlick&amp;m=schlick-mod&amp;"
                     "m=a%3Cb%26c%3E\">the explorer</a>");
    assert_has(text, "<li><a href=\"explorer/index.html\">explorer/</a>: the explorer</li>");
    assert_lacks(text, "has no explorer");
    free(text);

    /* the same page written as DIR/index.html; a folder that is not there
     * is named */
    char dir[] = "/tmp/glint-test-page-XXXXXX";
    assert_non_null(mkdtemp(dir));
    glint_error err;
    assert_int_equal(glint_report_page_write(&f.page, dir, &err), GLINT_OK);
    text = page_text(&f.page);
    char path[64];
    snprintf(path, sizeof path, "%s/index.html", dir);
    FILE *in = fopen(path, "rb");
    assert_non_null(in);
    char *got = calloc(1, strlen(text) + 2);
    assert_non_null(got);
    assert_int_equal(fread(got, 1, strlen(text) + 1, in), strlen(text));
    fclose(in);
    assert_string_equal(got, text);
    free(got);
    free(text);
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rmdir(dir), 0);
    assert_int_equal(glint_report_page_write(&f.page, dir, &err), GLINT_ERR_IO);
    assert_non_null(strstr(err.message, dir));
    page_fake_free(&f);
}

/* The explorer opens with the report's added models beside its own pair,
 * in the form its address takes (m=ROW, f=SPEC percent-encoded, written
 * out here by hand); a report without added models links the page alone. */
static void page_opens_the_explorer_with_the_added_models(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    glint_model *mine, *scaled;
    glint_error err;
    assert_int_equal(glint_model_parse("mine = c^k ; k = 0.5", &mine, &err), GLINT_OK);
    assert_int_equal(glint_model_scaled(glint_model_find("sg"), &scaled, &err), GLINT_OK);
    const glint_model *added[] = {mine, glint_model_find("lyon"), glint_model_find("schlick"),
                                  scaled};
    memcpy(f.r.added, added, sizeof added);
    f.r.added_count = 4;
    char *text = page_text(&f.page);
    assert_has(text, "<a href=\"explorer/index.html#m=schlick&amp;m=schlick-mod&amp;"
                     "f=mine%20%3D%20c%5Ek%20%3B%20k%20%3D%200.5&amp;m=lyon&amp;"
                     "f=scaled%3Asg\">the explorer</a>");
    free(text);
    f.r.added_count = 0;
    text = page_text(&f.page);
    assert_has(text, "<a href=\"explorer/index.html\">the explorer</a>");
    free(text);
    glint_model_free(mine);
    glint_model_free(scaled);
    page_fake_free(&f);
}

static void page_without_the_explorer_says_why(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    f.page.explorer = 0;
    f.page.explorer_missing = "it was built <without> it & so has none";
    f.page.render_count = 0;
    char *text = page_text(&f.page);
    check_links(text, 0);
    assert_has(text, "<p id=\"explorer\">This report has no explorer (the interactive page of "
                     "<code>glint explore</code>): it was built &lt;without&gt; it &amp; so has "
                     "none.</p>\n");
    assert_lacks(text, "explorer/");
    assert_lacks(text, "compare-teapot");
    free(text);
    page_fake_free(&f);
}

/* FLIP against n: the figure in "Rendered", after the sheets, with its
 * files; the verdict scene by scene from its numbers (closer, not closer,
 * the same, each n with both values), a scene that ignores n by its
 * spheres; the summary in runs of n; without the numbers, neither. */
static void page_flip_figure_and_verdict_follow_the_numbers(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    char *text = page_text(&f.page);
    size_t figure = place_of(text, "<figure id=\"fig-flip-n\">\n<a href=\"fig-flip-n.svg\"><img "
                                   "src=\"fig-flip-n.png\"");
    assert_true(figure > place_of(text, "<b>teapot, n = 50.</b>"));
    assert_true(figure < place_of(text, "<h2 id=\"hardware\">"));
    assert_true(place_of(text, "<b>Figure 8.</b> LDR-FLIP") > figure);
    assert_true(place_of(text, "<b>Figure 9.</b> Above: each integer form") >
                place_of(text, "<h2 id=\"hardware\">"));
    assert_has(text, "at the sheets' n (10, 50, 500) the values are the tables'.");
    assert_has(text, "The chart's spheres each have their own n, whatever the render's: its "
                     "value at n is FLIP's mean over the pixels of the sphere of that n");
    assert_has(text, "At n = 50 on the teapot: Schlick's function 0.04000, the modification "
                     "0.02000.");
    assert_has(text, "<li><a href=\"fig-flip-n.png\">fig-flip-n.png</a>, <a href=\"fig-flip-n."
                     "svg\">fig-flip-n.svg</a>, <a href=\"flip-n.csv\">flip-n.csv</a></li>");
    /* the verdict, in the verdicts' section */
    size_t verdict = place_of(text, "<p id=\"flip-verdict\">");
    assert_true(verdict > place_of(text, "<h2 id=\"measured\">"));
    assert_true(verdict < place_of(text, "<h2 id=\"fits\">"));
    assert_has(text, "<li id=\"flip-verdict-teapot\">teapot: <span class=\"better\">closer"
                     "</span> at n = 10 (0.02000 against 0.04000), 50 (0.02000 against 0.04000), "
                     "100 (0.02000 against 0.04000), 500 (0.02000 against 0.04000), 1000 (0.02000 "
                     "against 0.04000); <span class=\"worse\">not closer</span> at n = 1 "
                     "(0.04000 against 0.03000); the same at n = 5 (0.05000 against 0.05000).</li>");
    assert_has(text, "<li id=\"flip-verdict-chart\">chart (each sphere at its own n, FLIP over "
                     "its pixels): <span class=\"better\">closer</span> at n = 50 (0.01000 "
                     "against 0.02000), 100 (0.01000 against 0.02000), 500 (0.01000 against "
                     "0.02000), 1000 (0.01000 against 0.02000); <span class=\"worse\">not "
                     "closer</span> at n = 1 (0.03000 against 0.02000), 5 (0.03000 against "
                     "0.02000), 10 (0.03000 against 0.02000).</li>");
    assert_has(text, "In short, by FLIP the modification looks closer to phong than Schlick's "
                     "function at n = 10..1000 on the teapot, not at n = 1, the same at n = 5; "
                     "at n = 50..1000 on the chart's spheres, not at n = 1..10.</p>");
    free(text);
    /* closer everywhere: said once */
    for (size_t k = 0; k < GLINT_REPORT_FLIP_SCENES * GLINT_REPORT_FLIP_N; k++)
        f.flip_mean[k * 4 + 1] = 0.001;
    text = page_text(&f.page);
    assert_has(text, "function at every n on the teapot; at every n on the chart's "
                     "spheres.</p>");
    assert_lacks(text, "not closer");
    free(text);
    /* no numbers: no figure, no verdict, no files */
    f.page.flip = NULL;
    text = page_text(&f.page);
    check_links(text, 1);
    assert_lacks(text, "flip-n");
    assert_lacks(text, "flip-verdict");
    assert_has(text, "<b>Figure 9.</b> Above: each integer form");
    free(text);
    page_fake_free(&f);
}

/* flip-n.csv: a row per scene, model and n, the reference left out, %.9g. */
static void flip_table_lists_every_model_but_the_reference(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    glint_table t;
    assert_int_equal(glint_report_flip_table(&t, &f.flip), 0);
    char *text = NULL;
    size_t size = 0;
    FILE *to = open_memstream(&text, &size);
    assert_non_null(to);
    glint_table_print(&t, GLINT_TABLE_CSV, to);
    assert_int_equal(fclose(to), 0);
    glint_table_free(&t);
    assert_true(strncmp(text, "scene,model,n,flip_mean,flip_median\nteapot,schlick-mod,1,0.04,"
                              "0.08\nteapot,schlick-mod,5,0.05,0.1\n",
                        64) == 0);
    assert_has(text, "\nchart,schlick,1000,0.02,0.04\n");
    assert_has(text, "\nteapot,a<b&c>,1000,0.07,0.14\n");
    assert_lacks(text, "phong");
    size_t lines = 0;
    for (const char *c = text; *c; c++)
        lines += *c == '\n';
    assert_int_equal(lines, 1 + GLINT_REPORT_FLIP_SCENES * 3 * GLINT_REPORT_FLIP_N);
    free(text);
    /* the lookup: a model of the report, or NULL */
    assert_true(*glint_report_flip_mean(&f.flip, 1, 3, glint_model_find("schlick")) == 0.02);
    assert_null(glint_report_flip_mean(&f.flip, 0, 0, glint_model_find("sg")));
    assert_null(glint_report_flip_mean(&f.flip, 2, 0, glint_model_find("schlick")));
    page_fake_free(&f);
}

/* The sentences with numbers say what the numbers given say. */
static void page_sentences_follow_the_numbers(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    char *text = page_text(&f.page);
    /* the verdict on the modification */
    assert_has(text, "<p class=\"summary\">In short, at every exponent of the table the paper's "
                     "modification is better on <code>max_abs</code> and worse on "
                     "<code>epi_max_rel</code>; on the other metrics it depends on n, as "
                     "listed.");
    assert_has(text, "<span class=\"better\">better</span> at every n in the table. At n = 100: "
                     "0.125 against Schlick's 0.25.</li>");
    assert_has(text, "<span class=\"better\">better</span> at n = 10; <span class=\"worse\">"
                     "worse</span> at n = 100; the same at n = 1000. At n = 100: 0.03 against "
                     "Schlick's 0.02.</li>");
    assert_has(text, "<span class=\"worse\">worse</span> at every n in the table. At n = 100: "
                     "50.0 % against Schlick's 20.0 %.</li>");
    assert_has(text, "the same at every n in the table. At n = 100: 21.0&deg; against "
                     "Schlick's 21.0&deg; (cos^n: 21.0&deg;).</li>");
    /* the added model against each: worse than the modification on max_abs,
     * better than Schlick's; 0 is nearer right wherever the others are not 0 */
    assert_has(text, "<h3>a&lt;b&amp;c&gt;</h3>\n<p>a&lt;b&amp;c&gt; against the paper's "
                     "modification, metric by metric");
    assert_has(text, "In short, at every exponent of the table a&lt;b&amp;c&gt; is better on "
                     "<code>epi_max_rel</code>, <code>rms</code> and worse on "
                     "<code>max_abs</code>;");
    assert_has(text, "In short, at every exponent of the table a&lt;b&amp;c&gt; is better on "
                     "<code>epi_max_rel</code>, <code>max_abs</code>, <code>rms</code> and worse "
                     "on none;");
    /* the models, escaped, with their parameters */
    assert_has(text, "<li><code>a&lt;b&amp;c&gt;</code>: <code>c^2 &lt;&amp;&gt; c ; k = "
                     "0.5</code>; added with -m</li>");
    assert_lacks(text, "a<b&c>");
    assert_lacks(text, "<&>");
    /* the reference's angles and the epicenter's caption */
    assert_has(text, "The reference's own angles, for comparison: n = 10: half width "
                     "20.00&deg;, extent 40.00&deg;; n = 100: half width 21.00&deg;, extent "
                     "41.00&deg;; n = 1000: half width 22.00&deg;, extent 42.00&deg;.</p>");
    char want[512];
    snprintf(want, sizeof want, "Schlick's function is off by 10.0 %%, 20.0 %% and 30.0 %% at n "
                                "= 10, 100 and 1000 (tending to 1 / (0.6 (1 - ln 0.6)) - 1 = "
                                "%.2f %%), the paper's modification by 40.0 %%, 50.0 %% and "
                                "60.0 %%.",
             100 * (1 / (0.6 * (1 - log(0.6))) - 1));
    assert_has(text, want);
    /* "In hardware": each number is the form's the enum names */
    assert_has(text, "at 3 exponents from 10 to 1000");
    assert_has(text, "At n = 1000 the 16-bit table is 0.125 from cos^n, schlick-mod 0.250.");
    assert_has(text, "within 0.500 LSB of their formulas at every exponent measured: correctly "
                     "rounded, the least any rounded form can promise.</li>");
    assert_has(text, "(q16-newton, no division) they are within 1.50 LSB.</li>");
    assert_has(text, "is within 2.50 LSB; lut256 within 0.75 LSB with 16-bit entries and 4.25 "
                     "with 12-bit ones (the PICA200's: an entry's rounding alone is up to 8 "
                     "LSB).</li>");
    assert_has(text, "At n = 1000 lut256's max_abs is 0.125 against schlick-mod's 0.250, and "
                     "0.375 with 24-bit entries");
    assert_has(text, "so no entry width catches up there.</li>");
    assert_has(text, "Closest to cos^n at n = 100: form 8, max_abs 0.01; of the rational forms "
                     "form 4, 0.05 (schlick-mod: 0.3).</li>");
    free(text);
    /* a division beyond half an LSB is not said to round correctly; the
     * widest table nearer than schlick-mod is */
    f.error[GLINT_REPORT_FIXED_SCHLICK2 * 3 + 1].max_lsb = 0.625;
    f.fixed.lut24_at_1000.metrics.max_abs = 0.0625;
    text = page_text(&f.page);
    assert_has(text, "within 0.625 LSB of their formulas at every exponent measured.</li>");
    assert_has(text, "0.062 with 24-bit entries");
    assert_has(text, "which wider entries shrink.</li>");
    free(text);
    page_fake_free(&f);
}

/* "On a GPU": the table, the figure's caption and every sentence from the
 * numbers made up in page_fake_init (worked out here by hand); without
 * the measurements, one sentence that says why, and nothing else of it. */
static void page_gpu_section_follows_the_numbers(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    char *text = page_text(&f.page);
    assert_has(text, "compiles the function <code>glint shader</code> exports for 2 AMD GPUs");
    assert_has(text, "a compute shader of 16 straight-line evaluations per lane, minus one that "
                     "computes the identity clamp(c, 0, 1) as many times, divided by 16;");
    assert_has(text, "Driver: radv &lt;Mesa&gt; &amp; co.</p>");
    /* the table: valu, transcendental, inverse_throughput, relative_to_phong,
     * bare_valu, domain_rules_valu, program_valu, program_saves_valu */
    assert_has(text, "<th>model</th><th>target</th><th>generation</th><th>valu</th>"
                     "<th>transcendental</th><th>inverse_throughput</th><th>relative_to_phong</th>"
                     "<th>bare_valu</th><th>domain_rules_valu</th><th>program_valu</th>"
                     "<th>program_saves_valu</th>");
    assert_has(text, "<tr><td>a&lt;b&amp;c&gt;</td><td>navi21</td><td>RDNA 2</td><td "
                     "class=\"num\">12</td><td class=\"num\">0</td><td class=\"num\">14</td><td "
                     "class=\"num\">1.037</td><td class=\"num\">2</td><td class=\"num\">10</td>"
                     "<td class=\"num\">515</td><td class=\"num\">-11</td></tr>");
    assert_has(text, "phong (pow) is exact: its max_abs of 0 is drawn at 0.0001, the floor of "
                     "the axis (as any smaller one would be).");
    /* (a) cheaper than pow within the bound */
    assert_has(text, "within max_abs 0.01 of cos^n at n = 50, target by target:");
    assert_has(text, "<li>polaris10 (GCN 4), where phong costs 50 cycles: a&lt;b&amp;c&gt; "
                     "(38).</li>");
    assert_has(text, "<li>navi21 (RDNA 2), where phong costs 13.5 cycles: none (pow is the "
                     "cheapest within the bound).</li>");
    /* (b) the modification against pow */
    assert_has(text, "<li>polaris10 (GCN 4): schlick-mod costs 0.68 times phong's inverse "
                     "throughput (34 against 50 cycles: cheaper); in the whole program, "
                     "schlick-mod instead of pow saves 12 of 512 vector instructions.</li>");
    assert_has(text, "<li>navi21 (RDNA 2): schlick-mod costs 1.57 times phong's inverse "
                     "throughput (21.25 against 13.5 cycles: dearer); in the whole program, "
                     "schlick-mod instead of pow costs 38 more vector instructions than pow's "
                     "504.</li>");
    assert_has(text, "In short, of the 2 targets schlick-mod is cheaper than pow by ACO's "
                     "estimate on 1 (polaris10), and has fewer vector instructions than pow in "
                     "the whole program on 1 (polaris10).</p>");
    /* (c) the domain rules: 3 for schlick-mod on both, 10 for the odd one on navi21 */
    assert_has(text, "cost from 3 (schlick-mod on polaris10) to 10 (a&lt;b&amp;c&gt; on navi21) "
                     "vector instructions per evaluation over the 4 models and 2 targets.</p>");
    free(text);
    /* the same program: nothing saved; dearer everywhere */
    f.gpu_cost[1 * 2 + 0].program_valu = 512;
    f.gpu_cost[1 * 2 + 0].exported.throughput = 60;
    text = page_text(&f.page);
    assert_has(text, "schlick-mod instead of pow saves none of pow's 512 vector instructions.");
    assert_has(text, "schlick-mod is cheaper than pow by ACO's estimate on none, and has fewer "
                     "vector instructions than pow in the whole program on none.</p>");
    free(text);
    /* not measured: why, in one sentence; no table, figure or files */
    f.gpu.measured = NULL;
    snprintf(f.gpu.missing, sizeof f.gpu.missing, "no <driver> & such");
    text = page_text(&f.page);
    check_links(text, 1);
    assert_has(text, "<h2 id=\"gpu\">On a GPU</h2>\n<p id=\"gpu-missing\">This report has no "
                     "measurement on a GPU: no &lt;driver&gt; &amp; such.</p>\n<h2 id=\"files\">");
    assert_lacks(text, "gpu-cost");
    assert_lacks(text, "gpu.csv");
    assert_lacks(text, "Figure 10");
    free(text);
    f.page.gpu = NULL;
    text = page_text(&f.page);
    assert_has(text, "This report has no measurement on a GPU: it was not measured.</p>");
    free(text);
    page_fake_free(&f);
}

/* gpu.csv: the columns of glint gpu --format csv that the section shows,
 * %.9g; gpu.md the same for people. */
static void gpu_table_has_glint_gpus_columns(void **state)
{
    (void)state;
    page_fake f;
    page_fake_init(&f);
    f.gpu_cost[3 * 2 + 1].exported.trans = 1.0 / 3;
    glint_table t;
    assert_int_equal(glint_report_gpu_table(&t, &f.gpu, GLINT_TABLE_CSV), 0);
    char *text = NULL;
    size_t size = 0;
    FILE *to = open_memstream(&text, &size);
    assert_non_null(to);
    glint_table_print(&t, GLINT_TABLE_CSV, to);
    fclose(to);
    glint_table_free(&t);
    assert_true(strncmp(text, "model,target,generation,valu,transcendental,inverse_throughput,"
                              "relative_to_phong,bare_valu,domain_rules_valu,program_valu,"
                              "program_saves_valu\nphong,polaris10,GCN 4,7,0,50,1,3,4,512,0\n",
                        strlen("model,target,generation,valu,transcendental,inverse_throughput,"
                               "relative_to_phong,bare_valu,domain_rules_valu,program_valu,"
                               "program_saves_valu\nphong,polaris10,GCN 4,7,0,50,1,3,4,512,0\n")) ==
                0);
    assert_has(text, "\na<b&c>,navi21,RDNA 2,12,0.333333333,14,1.03703704,2,10,515,-11\n");
    free(text);
    page_fake_free(&f);
}

/* ---- the folder ---- */

static char work[] = "/tmp/glint-test-report-XXXXXX";

static void put(const char *dir, const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

/* The file's text, "" when there is none. */
static const char *text_of(const char *dir, const char *name)
{
    static char buf[64];
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "r");
    buf[0] = '\0';
    if (f) {
        size_t k = fread(buf, 1, sizeof buf - 1, f);
        buf[k] = '\0';
        fclose(f);
    }
    return buf;
}

/* How many entries of dir (but . and ..). */
static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    int count = 0;
    for (struct dirent *e; d && (e = readdir(d)) != NULL;)
        count += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    if (d)
        closedir(d);
    return count;
}

static void folder_new_target(void **state)
{
    (void)state;
    char target[128];
    snprintf(target, sizeof target, "%s/a/b/report", work);
    glint_report_folder f;
    glint_error err;
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    /* beside the target, hidden: .report.PID-XXXXXXXX.tmp */
    char want[160];
    snprintf(want, sizeof want, "%s/a/b/.report.%ld-", work, (long)getpid());
    assert_int_equal(strncmp(f.temporary, want, strlen(want)), 0);
    assert_int_equal(strlen(f.temporary), strlen(want) + 8 + 4);
    assert_string_equal(f.temporary + strlen(f.temporary) - 4, ".tmp");
    assert_int_equal(access(target, F_OK), -1); /* not yet */
    put(f.temporary, "index.html", "one");
    assert_int_equal(glint_report_folder_commit(&f, &err), GLINT_OK);
    assert_string_equal(text_of(target, "index.html"), "one");
    char parent[160];
    snprintf(parent, sizeof parent, "%s/a/b", work);
    assert_int_equal(entries(parent), 1); /* the report alone */
}

static void folder_replaces_an_old_report_whole(void **state)
{
    (void)state;
    char target[128], parent[128];
    snprintf(parent, sizeof parent, "%s/a/b", work);
    snprintf(target, sizeof target, "%s/a/b/report", work); /* folder_new_target's */
    put(target, "fig-gone.png", "old");
    chmod(target, 0750);
    glint_report_folder f;
    glint_error err;
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "two");
    /* until commit, the old report is as it was */
    assert_string_equal(text_of(target, "index.html"), "one");
    assert_int_equal(glint_report_folder_commit(&f, &err), GLINT_OK);
    assert_string_equal(text_of(target, "index.html"), "two");
    assert_int_equal(entries(target), 1); /* fig-gone.png went with the old report */
    assert_int_equal(entries(parent), 1);
    struct stat st;
    assert_int_equal(stat(target, &st), 0);
    assert_int_equal(st.st_mode & 0777, 0750);
}

static void folder_abort_leaves_the_target_as_it_was(void **state)
{
    (void)state;
    char target[128], parent[128];
    snprintf(parent, sizeof parent, "%s/a/b", work);
    snprintf(target, sizeof target, "%s/a/b/report/", work); /* a trailing slash */
    glint_report_folder f;
    glint_error err;
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "three");
    put(f.temporary, "metrics.csv", "three");
    glint_report_folder_abort(&f);
    snprintf(target, sizeof target, "%s/a/b/report", work);
    assert_string_equal(text_of(target, "index.html"), "two");
    assert_int_equal(entries(target), 1);
    assert_int_equal(entries(parent), 1);
}

static void folder_refusals_name_what_is_wrong(void **state)
{
    (void)state;
    char dir[64], file[128], below[192];
    snprintf(dir, sizeof dir, "%s/mine", work);
    assert_int_equal(mkdir(dir, 0777), 0);
    put(dir, "notes.txt", "keep");
    glint_report_folder f;
    glint_error err;
    assert_int_equal(glint_report_folder_begin(&f, dir, &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "holds 'notes.txt', which is not a report's file"));
    assert_string_equal(text_of(dir, "notes.txt"), "keep");
    assert_int_equal(entries(work), 2); /* a/ and mine/: no temporary */
    /* a file where the folder, or a folder above it, must go */
    snprintf(file, sizeof file, "%s/notes.txt", dir);
    assert_int_equal(glint_report_folder_begin(&f, file, &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "notes.txt' exists and is not a folder"));
    snprintf(below, sizeof below, "%s/sub/report", file);
    assert_int_equal(glint_report_folder_begin(&f, below, &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "notes.txt' exists and is not a folder"));
    assert_int_equal(entries(dir), 1);
    /* the current folder, or one above it: the caller would be left in a
     * removed folder */
    char here[256];
    assert_non_null(getcwd(here, sizeof here));
    char report[128];
    snprintf(report, sizeof report, "%s/a/b/report", work);
    assert_int_equal(chdir(report), 0);
    assert_int_equal(glint_report_folder_begin(&f, ".", &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "holds the current folder"));
    assert_int_equal(glint_report_folder_begin(&f, "../..", &page_kind, &err), GLINT_ERR_INVALID);
    assert_int_equal(chdir(here), 0);
    assert_string_equal(text_of(report, "index.html"), "two");
}

/* What was put into an earlier report's explorer/, at any depth, is
 * never removed: begin refuses and names it, and so does commit when it
 * was put there while the report was being written. */
static void folder_refuses_files_at_every_depth(void **state)
{
    (void)state;
    char target[128], sub[192], deep[224];
    snprintf(target, sizeof target, "%s/deep", work);
    snprintf(sub, sizeof sub, "%s/explorer", target);
    snprintf(deep, sizeof deep, "%s/assets", sub);
    assert_int_equal(mkdir(target, 0777), 0);
    assert_int_equal(mkdir(sub, 0777), 0);
    assert_int_equal(mkdir(deep, 0777), 0);
    put(target, "index.html", "old");
    put(sub, "index.html", "old");
    put(deep, "page.js", "old");
    glint_report_folder f;
    glint_error err;
    struct {
        const char *dir, *name, *what;
    } foreign[] = {{sub, "notes.txt", "'explorer/notes.txt', which is not a report's file"},
                   {deep, "mine.js", "'explorer/assets/mine.js', which is not a report's file"}};
    for (size_t i = 0; i < 2; i++) {
        put(foreign[i].dir, foreign[i].name, "keep");
        assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err),
                         GLINT_ERR_INVALID);
        if (!strstr(err.message, foreign[i].what))
            fail_msg("'%s' does not name %s", err.message, foreign[i].what);
        assert_string_equal(text_of(foreign[i].dir, foreign[i].name), "keep");
        char path[256];
        snprintf(path, sizeof path, "%s/%s", foreign[i].dir, foreign[i].name);
        assert_int_equal(unlink(path), 0);
    }
    /* a folder of pictures where the explorer writes none */
    char pictures[224];
    snprintf(pictures, sizeof pictures, "%s/pictures", sub);
    assert_int_equal(mkdir(pictures, 0777), 0);
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'explorer/pictures', which is not"));
    assert_int_equal(rmdir(pictures), 0);
    /* a folder where the report writes a file, a file where it writes a folder */
    snprintf(pictures, sizeof pictures, "%s/fig-x.png", target);
    assert_int_equal(mkdir(pictures, 0777), 0);
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'fig-x.png', which is not a report's file (it writes "
                                        "a file there, not a folder)"));
    assert_int_equal(rmdir(pictures), 0);
    /* without an explorer kind, explorer/'s files are not the report's */
    assert_int_equal(glint_report_folder_begin(&f, target, NULL, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'explorer/"));
    /* put in while the report is written: commit refuses, nothing is lost */
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "new");
    put(sub, "late.txt", "keep");
    assert_int_equal(glint_report_folder_commit(&f, &err), GLINT_ERR_INVALID);
    assert_non_null(strstr(err.message, "'explorer/late.txt', which is not"));
    assert_string_equal(text_of(sub, "late.txt"), "keep");
    assert_string_equal(text_of(target, "index.html"), "old");
    char late[256];
    snprintf(late, sizeof late, "%s/late.txt", sub);
    assert_int_equal(unlink(late), 0);
    /* the report's own files only: replaced whole */
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "new");
    assert_int_equal(glint_report_folder_commit(&f, &err), GLINT_OK);
    assert_string_equal(text_of(target, "index.html"), "new");
    assert_int_equal(entries(target), 1);
}

/* The renames of a folder commit, the third failing: the old report has
 * been moved aside and the new one does not go in. */
static int renames;
static int third_rename_fails(const char *from, const char *to)
{
    if (++renames == 3) {
        errno = EXDEV;
        return -1;
    }
    return rename(from, to);
}

/* Where the new report cannot take the old one's place once the old one
 * is moved aside, the old one is put back, byte for byte, and nothing else
 * is left beside it. */
static void folder_puts_the_old_report_back(void **state)
{
    (void)state;
    char target[128], parent[64];
    snprintf(parent, sizeof parent, "%s/back", work);
    snprintf(target, sizeof target, "%s/report", parent);
    assert_int_equal(mkdir(parent, 0777), 0);
    glint_report_folder f;
    glint_error err;
    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "old page");
    put(f.temporary, "metrics.csv", "old,table");
    assert_int_equal(glint_report_folder_commit(&f, &err), GLINT_OK);

    assert_int_equal(glint_report_folder_begin(&f, target, &page_kind, &err), GLINT_OK);
    put(f.temporary, "index.html", "new page");
    renames = 0;
    glint__atomic_dir_rename = third_rename_fails;
    glint_result r = glint_report_folder_commit(&f, &err);
    glint__atomic_dir_rename = rename;
    assert_int_equal(renames, 4); /* in (refused), aside, in (fails), back */
    assert_int_equal(r, GLINT_ERR_IO);
    assert_non_null(strstr(err.message, "report"));
    assert_null(strstr(err.message, "could not be put back"));
    assert_string_equal(text_of(target, "index.html"), "old page");
    assert_string_equal(text_of(target, "metrics.csv"), "old,table");
    assert_int_equal(entries(target), 2);
    assert_int_equal(entries(parent), 1); /* no temporary, no old folder aside */
}

static int make_work(void **state)
{
    (void)state;
    return mkdtemp(work) ? 0 : -1;
}

static int remove_work(void **state)
{
    (void)state;
    char cmd[sizeof work + 16];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", work);
    return system(cmd);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(verdict_on_known_metric_sets),
        cmocka_unit_test(fits_table_writes_the_parameters_as_text),
        cmocka_unit_test(compute_gathers_the_models_and_their_numbers),
        cmocka_unit_test(fixed_section_numbers_are_the_measured_ones),
        cmocka_unit_test(report_file_names),
        cmocka_unit_test(page_links_only_the_files_written),
        cmocka_unit_test(page_opens_the_explorer_with_the_added_models),
        cmocka_unit_test(page_without_the_explorer_says_why),
        cmocka_unit_test(page_sentences_follow_the_numbers),
        cmocka_unit_test(page_flip_figure_and_verdict_follow_the_numbers),
        cmocka_unit_test(flip_table_lists_every_model_but_the_reference),
        cmocka_unit_test(page_gpu_section_follows_the_numbers),
        cmocka_unit_test(gpu_table_has_glint_gpus_columns),
    };
    /* in order: each folder test starts from the one before */
    const struct CMUnitTest folder[] = {
        cmocka_unit_test(folder_new_target),
        cmocka_unit_test(gpu_measured_apart_is_the_same),
        cmocka_unit_test(folder_replaces_an_old_report_whole),
        cmocka_unit_test(folder_abort_leaves_the_target_as_it_was),
        cmocka_unit_test(folder_refusals_name_what_is_wrong),
        cmocka_unit_test(folder_refuses_files_at_every_depth),
        cmocka_unit_test(folder_puts_the_old_report_back),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    return failed + cmocka_run_group_tests(folder, make_work, remove_work);
}
