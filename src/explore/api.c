/* The explorer page's calls into glint (api.h): thin wrappers that turn
 * glint's structs into JSON text and flat arrays a page can read from the
 * module's heap. Every number comes from the library; nothing here
 * computes a lobe, a metric or a colour of its own. */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#define GX_EXPORT EMSCRIPTEN_KEEPALIVE
#else
#define GX_EXPORT
#endif

#include "../image/flip.h"
#include "../image/image.h"
#include "../plot/ticks.h"
#include "../render/render.h"
#include "../shader/shader.h"
#include "../table/table.h"
#include "api.h"
#include "glint/analysis.h"

/* ---- failures and text ---- */

static glint_error last_error = {GLINT_OK, -1, ""};
static char last_error_text[2 * GLINT_ERROR_MESSAGE_SIZE + 96];

static void fail_with(const glint_error *err)
{
    last_error = *err;
}

static void fail_text(glint_result code, const char *message)
{
    last_error.code = code;
    last_error.position = -1;
    snprintf(last_error.message, sizeof last_error.message, "%s", message);
}

/* A growing text on open_memstream: written with fprintf, closed into a
 * malloc'ed string. */
typedef struct text {
    FILE *f;
    char *buf;
    size_t size;
} text;

static int text_open(text *t)
{
    t->buf = NULL;
    t->size = 0;
    t->f = open_memstream(&t->buf, &t->size);
    if (!t->f)
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
    return t->f ? 0 : -1;
}

static char *text_close(text *t)
{
    int bad = ferror(t->f);
    if (fclose(t->f) != 0 || bad) {
        free(t->buf);
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
        return NULL;
    }
    return t->buf;
}

/* A double that reads back as itself, or null. */
static void put_double(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

static void put_float(FILE *f, float v)
{
    if (isfinite(v))
        fprintf(f, "%.9g", (double)v);
    else
        fputs("null", f);
}

/* [v, ...] */
static void put_doubles(FILE *f, const double *v, size_t count)
{
    fputc('[', f);
    for (size_t i = 0; i < count; i++) {
        if (i)
            fputs(", ", f);
        put_double(f, v[i]);
    }
    fputc(']', f);
}

static void put_string_or_null(FILE *f, const char *s)
{
    if (s)
        glint_json_string(s, f);
    else
        fputs("null", f);
}

static void put_vec3(FILE *f, glint_vec3 v)
{
    fputc('[', f);
    put_double(f, v.x);
    fputs(", ", f);
    put_double(f, v.y);
    fputs(", ", f);
    put_double(f, v.z);
    fputc(']', f);
}

GX_EXPORT void gx_free(void *p)
{
    free(p);
}

GX_EXPORT const char *gx_error_json(void)
{
    /* escaped by hand into static storage: the message may hold quotes
     * (a formula's text) and backslashes */
    char msg[2 * GLINT_ERROR_MESSAGE_SIZE];
    size_t k = 0;
    for (const char *p = last_error.message; *p && k + 7 < sizeof msg; p++) {
        unsigned char c = (unsigned char)*p;
        if (c == '"' || c == '\\') {
            msg[k++] = '\\';
            msg[k++] = (char)c;
        } else if (c < 0x20) {
            k += (size_t)snprintf(msg + k, sizeof msg - k, "\\u%04x", c);
        } else {
            msg[k++] = (char)c;
        }
    }
    msg[k] = '\0';
    snprintf(last_error_text, sizeof last_error_text,
             "{\"code\": \"%s\", \"message\": \"%s\", \"position\": %ld}",
             glint_result_name(last_error.code), msg, last_error.position);
    return last_error_text;
}

/* ---- models ---- */

static void put_model(FILE *f, const glint_model *m)
{
    fputs("{\"name\": ", f);
    glint_json_string(m->name, f);
    fputs(", \"formula\": ", f);
    put_string_or_null(f, m->formula);
    fputs(", \"stable\": ", f);
    put_string_or_null(f, m->stable);
    fputs(", \"origin\": ", f);
    put_string_or_null(f, m->origin);
    fprintf(f, ", \"colour\": \"#%06x\", \"family\": %d, \"kernels\": %d, \"params\": [",
            (unsigned)(m->color & 0xffffffu), (m->flags & GLINT_MODEL_FAMILY) ? 1 : 0,
            glint_model_has_kernels(m));
    for (size_t i = 0; i < m->param_count; i++) {
        const glint_model_param *p = &m->params[i];
        fputs(i ? ", {\"name\": " : "{\"name\": ", f);
        glint_json_string(p->name, f);
        fputs(", \"value\": ", f);
        put_double(f, p->expr ? NAN : p->value);
        fputs(", \"expr\": ", f);
        put_string_or_null(f, p->expr);
        fputs(", \"lo\": ", f);
        put_double(f, p->lo);
        fputs(", \"hi\": ", f);
        put_double(f, p->hi);
        fprintf(f, ", \"log_scale\": %d}", p->log_scale ? 1 : 0);
    }
    fputs("]}", f);
}

GX_EXPORT char *gx_models_json(void)
{
    text t;
    if (text_open(&t))
        return NULL;
    fputc('[', t.f);
    for (size_t i = 0; i < glint_model_count(); i++) {
        fputs(i ? ",\n " : "\n ", t.f);
        put_model(t.f, glint_model_at(i));
    }
    fputs("\n]\n", t.f);
    return text_close(&t);
}

GX_EXPORT char *gx_model_json(const glint_model *m)
{
    if (!m) {
        fail_text(GLINT_ERR_INVALID, "no model");
        return NULL;
    }
    text t;
    if (text_open(&t))
        return NULL;
    put_model(t.f, m);
    return text_close(&t);
}

GX_EXPORT uint32_t gx_palette(int i)
{
    return glint_model_palette(i < 0 ? 0 : (size_t)i) & 0xffffffu;
}

GX_EXPORT const glint_model *gx_model_builtin(const char *name)
{
    const glint_model *m = NULL;
    glint_error err;
    if (!name || glint_model_lookup(name, &m, &err) != GLINT_OK) {
        if (name)
            fail_with(&err);
        else
            fail_text(GLINT_ERR_INVALID, "no model name");
        return NULL;
    }
    return m;
}

GX_EXPORT glint_model *gx_model_parse(const char *spec)
{
    glint_error err;
    if (!spec) {
        fail_text(GLINT_ERR_INVALID, "no model spec");
        return NULL;
    }
    /* the page changes parameters on what it gets: a row comes as a copy */
    glint_model_resolve_desc desc = {.unknown_hint = "; or a formula in c and n",
                                     .always_owned = 1};
    glint_model_resolved got;
    if (glint_model_resolve(spec, &desc, &got, &err) != GLINT_OK) {
        fail_with(&err);
        return NULL;
    }
    return got.owned;
}

GX_EXPORT int gx_model_set_param(glint_model *m, const char *name, double value)
{
    glint_error err;
    if (!m || !name) {
        fail_text(GLINT_ERR_INVALID, "no model or parameter");
        return -1;
    }
    if (glint_model_set_param(m, name, value, &err) != GLINT_OK) {
        fail_with(&err);
        return -1;
    }
    return 0;
}

GX_EXPORT void gx_model_free(glint_model *m)
{
    glint_model_free(m); /* ignores NULL and the table's rows, refuses copies */
}

/* ---- curves and zones ---- */

static const glint_model *or_reference(const glint_model *m)
{
    return m ? m : glint_model_reference();
}

GX_EXPORT int gx_curve(const glint_model *m, double n, const double *angle_deg, double *out,
                       int count)
{
    glint_error err;
    if (glint_lobe_check_exponent(n, &err) != GLINT_OK) {
        fail_with(&err);
        return -1;
    }
    if (count < 0 || (count > 0 && (!angle_deg || !out))) {
        fail_text(GLINT_ERR_INVALID, "no arrays for the curve");
        return -1;
    }
    m = or_reference(m);
    for (int i = 0; i < count; i++)
        out[i] = m->f64(m, glint_cos_deg(angle_deg[i]), n);
    return 0;
}

static const double degrees_per_radian = 180.0 / 3.14159265358979323846;

GX_EXPORT double gx_zone_epicenter_deg(double n)
{
    return isfinite(n) && n > 0 ? glint_zone_epicenter(n) * degrees_per_radian : NAN;
}

GX_EXPORT double gx_zone_visible_deg(double n)
{
    return isfinite(n) && n > 0 ? glint_zone_visible(n) * degrees_per_radian : NAN;
}

/* ---- metrics and fits ---- */

GX_EXPORT char *gx_metrics_json(const glint_model *const *models, int model_count, const double *n,
                                int n_count)
{
    if (model_count < 0 || n_count < 0 || (model_count && !models) || (n_count && !n)) {
        fail_text(GLINT_ERR_INVALID, "no models or exponents");
        return NULL;
    }
    size_t rows = (size_t)model_count * (size_t)n_count;
    glint_metrics *metrics = malloc((rows ? rows : 1) * sizeof *metrics);
    if (!metrics) {
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
        return NULL;
    }
    /* row by row, as glint_sweep orders them: the first failure is the
     * one glint error reports */
    for (size_t i = 0; i < (size_t)model_count; i++)
        for (size_t j = 0; j < (size_t)n_count; j++) {
            glint_error err;
            if (glint_metrics_compute(models[i], n[j], &metrics[i * (size_t)n_count + j], &err) !=
                GLINT_OK) {
                fail_with(&err);
                free(metrics);
                return NULL;
            }
        }
    glint_table table;
    int bad = glint_metrics_table(&table, models, (size_t)model_count, n, (size_t)n_count,
                                  metrics, GLINT_TABLE_JSON);
    free(metrics);
    char *out = NULL;
    text t;
    if (!bad && text_open(&t) == 0) {
        glint_table_print(&table, GLINT_TABLE_JSON, t.f);
        out = text_close(&t);
    } else if (bad) {
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
    }
    glint_table_free(&table);
    return out;
}

GX_EXPORT int gx_epi_curve(const glint_model *m, const double *n, double *out, int count)
{
    if (!m || count < 0 || (count && (!n || !out))) {
        fail_text(GLINT_ERR_INVALID, "no model or arrays for the curve");
        return -1;
    }
    int good = 0;
    for (int j = 0; j < count; j++) {
        glint_metrics mt;
        glint_error err;
        if (glint_metrics_compute(m, n[j], &mt, &err) == GLINT_OK) {
            out[j] = mt.epi_max_rel;
            good++;
        } else {
            out[j] = NAN;
            fail_with(&err);
        }
    }
    return good || count == 0 ? 0 : -1;
}

GX_EXPORT int gx_metric_valid(const char *metric)
{
    glint_metric k;
    glint_error err;
    return metric && glint_metric_lookup(metric, &k, &err) == GLINT_OK;
}

GX_EXPORT char *gx_metric_names_json(void)
{
    text t;
    if (text_open(&t))
        return NULL;
    fputc('[', t.f);
    for (int k = 0; k < GLINT_METRIC_COUNT; k++) {
        if (k)
            fputs(", ", t.f);
        glint_json_string(glint_metric_name((glint_metric)k), t.f);
    }
    fputc(']', t.f);
    return text_close(&t);
}

GX_EXPORT int gx_check_exponent(double n)
{
    glint_error err;
    if (glint_analysis_check_exponent(n, &err) != GLINT_OK ||
        glint_lobe_check_exponent_f32(n, &err) != GLINT_OK) {
        fail_with(&err);
        return -1;
    }
    return 0;
}

GX_EXPORT char *gx_param_values_json(const glint_model *m, double n)
{
    if (!m) {
        fail_text(GLINT_ERR_INVALID, "no model");
        return NULL;
    }
    double v[GLINT_MODEL_MAX_PARAMS];
    glint_model_param_values(m, n, v);
    text t;
    if (text_open(&t))
        return NULL;
    put_doubles(t.f, v, m->param_count);
    return text_close(&t);
}

GX_EXPORT char *gx_fit_json(const glint_model *m, const char *param, const char *metric, double n)
{
    glint_error err;
    glint_metric k;
    if (!m || !param || !metric) {
        fail_text(GLINT_ERR_INVALID, "no model, parameter or metric");
        return NULL;
    }
    if (glint_metric_lookup(metric, &k, &err) != GLINT_OK) {
        fail_with(&err);
        return NULL;
    }
    const char *names[1] = {param};
    glint_fit_desc desc = {.model = m, .n = n, .metric = k, .params = names, .param_count = 1};
    glint_fit_result r;
    if (glint_fit(&desc, &r, &err) != GLINT_OK) {
        fail_with(&err);
        return NULL;
    }
    text t;
    if (text_open(&t))
        return NULL;
    fputs("{\"param\": ", t.f);
    glint_json_string(param, t.f);
    fputs(", \"value\": ", t.f);
    put_double(t.f, r.param[0]);
    fputs(", \"metric\": ", t.f);
    glint_json_string(glint_metric_name(k), t.f);
    fputs(", \"metric_value\": ", t.f);
    put_double(t.f, r.value);
    fputs(", \"published_value\": ", t.f);
    put_double(t.f, r.published_value);
    fprintf(t.f, ", \"at_bound\": %d}", r.at_bound ? 1 : 0);
    return text_close(&t);
}

/* ---- axes ---- */

#define GX_MAX_TICKS 64

GX_EXPORT char *gx_ticks_json(int scale, int format, double lo, double hi, int max_ticks)
{
    if ((scale != GLINT_PLOT_LINEAR && scale != GLINT_PLOT_LOG) ||
        (format != GLINT_PLOT_TICKS_PLAIN && format != GLINT_PLOT_TICKS_PERCENT &&
         format != GLINT_PLOT_TICKS_DEGREES)) {
        fail_text(GLINT_ERR_INVALID, "no such axis scale or tick format");
        return NULL;
    }
    glint_plot_scale sc = (glint_plot_scale)scale;
    glint_plot_tick_format fmt = (glint_plot_tick_format)format;
    double major[GX_MAX_TICKS], minor[GX_MAX_TICKS * 8];
    size_t count = glint_plot_ticks(sc, fmt, lo, hi, max_ticks < 2 ? 2 : (size_t)max_ticks, major,
                                    GX_MAX_TICKS);
    if (count == 0) {
        fail_text(GLINT_ERR_DOMAIN, "no ticks for this range");
        return NULL;
    }
    if (count > GX_MAX_TICKS)
        count = GX_MAX_TICKS;
    size_t minors = glint_plot_minor_ticks(sc, lo, hi, major, count, minor, GX_MAX_TICKS * 8);
    if (minors > GX_MAX_TICKS * 8)
        minors = GX_MAX_TICKS * 8;
    double step = glint_plot_tick_step(sc, major, count);
    text t;
    if (text_open(&t))
        return NULL;
    fputs("{\"values\": ", t.f);
    put_doubles(t.f, major, count);
    fputs(", \"labels\": [", t.f);
    for (size_t i = 0; i < count; i++) {
        char label[64];
        fputs(i ? ", " : "", t.f);
        glint_json_string(glint_plot_tick_label(fmt, major[i], step, label, sizeof label), t.f);
    }
    fputs("], \"minor\": ", t.f);
    put_doubles(t.f, minor, minors);
    fputs(", \"step\": ", t.f);
    put_double(t.f, step);
    fputc('}', t.f);
    return text_close(&t);
}

/* ---- shaders ---- */

GX_EXPORT char *gx_shader_glsl_es(const glint_model *m)
{
    char *src = NULL;
    glint_error err;
    if (glint_shader_emit(or_reference(m), GLINT_SHADER_GLSL_ES, 1, &src, &err) != GLINT_OK) {
        fail_with(&err);
        return NULL;
    }
    return src;
}

/* ---- scenes ---- */

struct gx_scene {
    glint_mesh mesh;
    glint_mesh_packed packed; /* group g: indices first[g] .. first[g + 1] */
};

GX_EXPORT void gx_scene_free(gx_scene *s)
{
    if (!s)
        return;
    glint_mesh_free(&s->mesh);
    glint_mesh_packed_free(&s->packed);
    free(s);
}

GX_EXPORT gx_scene *gx_scene_new(const char *name)
{
    glint_error err;
    gx_scene *s = calloc(1, sizeof *s);
    if (!s) {
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
        return NULL;
    }
    if (!name || glint_scene_build(name, &s->mesh, &err) != GLINT_OK) {
        if (name)
            fail_with(&err);
        else
            fail_text(GLINT_ERR_INVALID, "no scene name");
        free(s);
        return NULL;
    }
    /* each group's triangles in one run, so that the page draws a group
     * with one call at its own exponent */
    if (glint_mesh_pack(&s->mesh, &s->packed, &err) != GLINT_OK) {
        fail_with(&err);
        gx_scene_free(s);
        return NULL;
    }
    return s;
}

GX_EXPORT const float *gx_scene_vertices(const gx_scene *s)
{
    return s ? s->packed.vertices : NULL;
}

GX_EXPORT int gx_scene_vertex_count(const gx_scene *s)
{
    return s ? (int)s->mesh.vertex_count : 0;
}

GX_EXPORT const uint32_t *gx_scene_indices(const gx_scene *s)
{
    return s ? s->packed.indices : NULL;
}

GX_EXPORT int gx_scene_index_count(const gx_scene *s)
{
    return s ? (int)s->packed.first[s->packed.group_count] : 0;
}

GX_EXPORT char *gx_scene_groups_json(const gx_scene *s)
{
    if (!s) {
        fail_text(GLINT_ERR_INVALID, "no scene");
        return NULL;
    }
    text t;
    if (text_open(&t))
        return NULL;
    fputc('[', t.f);
    for (size_t g = 0; g < s->packed.group_count; g++) {
        const glint_mesh_group *gr = &s->mesh.group[g];
        int has = s->mesh.group_count > 0;
        fprintf(t.f, "%s{\"first\": %zu, \"count\": %zu, \"n\": ", g ? ", " : "", s->packed.first[g],
                s->packed.first[g + 1] - s->packed.first[g]);
        put_double(t.f, has ? gr->n : 0.0);
        fputs(", \"label\": ", t.f);
        glint_json_string(has ? gr->label : "", t.f);
        fputc('}', t.f);
    }
    fputs("]", t.f);
    return text_close(&t);
}

/* ---- the view ---- */

/* The desc glint render builds from the same options. */
static int view_desc(const gx_view_state *v, glint_render_desc *d)
{
    glint_error err;
    if (!v || !v->scene) {
        fail_text(GLINT_ERR_INVALID, "no scene");
        return -1;
    }
    if (glint_lobe_check_exponent_f32(v->n, &err) != GLINT_OK) {
        fail_with(&err);
        return -1;
    }
    if (v->width < 1 || v->height < 1 || v->width > GLINT_RENDER_MAX_SIZE ||
        v->height > GLINT_RENDER_MAX_SIZE) {
        fail_text(GLINT_ERR_DOMAIN, "the size must be from 1 to 16384 pixels a side");
        return -1;
    }
    if (!isfinite(v->azimuth_deg) || !(v->elevation_deg >= -90 && v->elevation_deg <= 90) ||
        !(v->distance > 0) || !isfinite(v->distance)) {
        fail_text(GLINT_ERR_DOMAIN, "the camera needs a finite azimuth, an elevation from -90 "
                                    "to 90 degrees and a distance > 0");
        return -1;
    }
    memset(d, 0, sizeof *d);
    d->mesh = &v->scene->mesh;
    d->width = v->width;
    d->height = v->height;
    d->model = v->model;
    d->n = v->n;
    d->camera_set = 1;
    d->azimuth_deg = fmod(v->azimuth_deg, 360.0); /* as --camera reduces it */
    d->elevation_deg = v->elevation_deg;
    d->distance = v->distance;
    if (v->light_set) {
        /* the library makes any finite nonzero direction unit, as --light
         * dir:X,Y,Z does */
        d->lights[0] = (glint_light){.kind = GLINT_LIGHT_DIRECTIONAL,
                                     .v = {v->light[0], v->light[1], v->light[2]}};
        d->light_count = 1;
    }
    d->geometry = v->geometry ? GLINT_GEOMETRY_PHONG : GLINT_GEOMETRY_BLINN;
    d->ssaa = 1;
    d->threads = 1;
    return 0;
}

GX_EXPORT char *gx_view_state_layout_json(void)
{
    static const struct {
        const char *name, *type;
        size_t offset;
        int count;
    } fields[] = {
        {"scene", "pointer", offsetof(gx_view_state, scene), 1},
        {"model", "pointer", offsetof(gx_view_state, model), 1},
        {"n", "f64", offsetof(gx_view_state, n), 1},
        {"width", "i32", offsetof(gx_view_state, width), 1},
        {"height", "i32", offsetof(gx_view_state, height), 1},
        {"azimuth_deg", "f64", offsetof(gx_view_state, azimuth_deg), 1},
        {"elevation_deg", "f64", offsetof(gx_view_state, elevation_deg), 1},
        {"distance", "f64", offsetof(gx_view_state, distance), 1},
        {"light_set", "i32", offsetof(gx_view_state, light_set), 1},
        {"light", "f64", offsetof(gx_view_state, light), 3},
        {"geometry", "i32", offsetof(gx_view_state, geometry), 1},
    };
    text t;
    if (text_open(&t))
        return NULL;
    fprintf(t.f, "{\"size\": %zu, \"pointer_size\": %zu, \"fields\": {", sizeof(gx_view_state),
            sizeof(void *));
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        fprintf(t.f, "%s\"%s\": {\"offset\": %zu, \"type\": \"%s\"", i ? ", " : "",
                fields[i].name, fields[i].offset, fields[i].type);
        if (fields[i].count > 1)
            fprintf(t.f, ", \"count\": %d", fields[i].count);
        fputc('}', t.f);
    }
    fputs("}}", t.f);
    return text_close(&t);
}

GX_EXPORT char *gx_view_json(const gx_view_state *v)
{
    glint_render_desc d;
    if (view_desc(v, &d))
        return NULL;
    glint_error err;
    glint_render_lighting li;
    float vp[16];
    glint_vec3 eye;
    if (glint_render_lighting_of(&d, &li, &err) != GLINT_OK ||
        glint_render_view_projection(&d, vp, &eye, &err) != GLINT_OK) {
        fail_with(&err);
        return NULL;
    }
    text t;
    if (text_open(&t))
        return NULL;
    FILE *f = t.f;
    fputs("{\"view_projection\": [", f);
    for (int i = 0; i < 16; i++) {
        if (i)
            fputs(", ", f);
        put_float(f, vp[i]);
    }
    fputs("], \"eye\": ", f);
    put_vec3(f, eye);
    fputs(", \"lights\": [", f);
    for (size_t i = 0; i < li.light_count; i++) {
        const glint_light *l = &li.lights[i];
        glint_vec3 c = {l->color.x * l->intensity, l->color.y * l->intensity,
                        l->color.z * l->intensity};
        fprintf(f, "%s{\"kind\": %d, \"vector\": ", i ? ", " : "", l->kind == GLINT_LIGHT_POINT);
        put_vec3(f, l->v);
        fputs(", \"colour\": ", f);
        put_vec3(f, c);
        fputc('}', f);
    }
    fputs("], \"diffuse\": ", f);
    put_vec3(f, li.diffuse);
    fputs(", \"specular\": ", f);
    put_vec3(f, li.specular);
    fputs(", \"ambient\": ", f);
    put_double(f, li.ambient);
    fprintf(f, ", \"geometry\": %d, \"groups\": [", li.geometry == GLINT_GEOMETRY_PHONG);
    size_t groups = li.group_count ? li.group_count : 1;
    for (size_t g = 0; g < groups; g++) {
        fputs(g ? ", {\"n\": " : "{\"n\": ", f);
        put_double(f, li.group_count ? li.n[g] : v->n);
        fputs(", \"lobe_scale\": ", f);
        put_double(f, li.group_count ? li.lobe_scale[g] : 1.0);
        fputc('}', f);
    }
    fputs("], \"labels\": [", f);
    int first = 1;
    const glint_mesh *mesh = &v->scene->mesh;
    for (size_t g = 0; g < mesh->group_count && g < GLINT_MESH_MAX_GROUPS; g++) {
        const glint_mesh_group *gr = &mesh->group[g];
        double x, y;
        if (!gr->label[0] || glint_render_project(&d, gr->label_at, &x, &y, NULL) != GLINT_OK)
            continue;
        fputs(first ? "{\"text\": " : ", {\"text\": ", f);
        first = 0;
        glint_json_string(gr->label, f);
        fputs(", \"x\": ", f);
        put_double(f, x);
        fputs(", \"y\": ", f);
        put_double(f, y);
        fputc('}', f);
    }
    fputs("]}", f);
    return text_close(&t);
}

/* ---- the composite ---- */

/* The last pair of frames, encoded: the display and the image metrics
 * both read them, so that the page can show the image at once and ask for
 * the metrics (the SSIM's windows and FLIP cost most) a moment later. */
static struct {
    int width, height;
    uint8_t *ref8, *img8, *map8, *object;
    float *spec;
    int have_diff;
    glint_image_diff diff;
    float *flip; /* the FLIP map of the pair, or NULL until asked for */
    glint_flip_stats flip_stats;
} frames;

/* WebGL's RGBA rows from the bottom to linear RGB rows from the top, and
 * the coverage from alpha. */
static void unpack_frame(const float *rgba, int w, int h, float *rgb, uint8_t *covered)
{
    for (int y = 0; y < h; y++) {
        const float *src = rgba + 4 * (size_t)(h - 1 - y) * (size_t)w;
        float *dst = rgb + 3 * (size_t)y * (size_t)w;
        for (int x = 0; x < w; x++) {
            dst[3 * x] = src[4 * x];
            dst[3 * x + 1] = src[4 * x + 1];
            dst[3 * x + 2] = src[4 * x + 2];
            if (covered)
                covered[(size_t)y * (size_t)w + (size_t)x] = src[4 * x + 3] > 0.5f ? 255 : 0;
        }
    }
}

static void frames_free(void)
{
    free(frames.ref8);
    free(frames.object);
    free(frames.spec);
    free(frames.flip);
    memset(&frames, 0, sizeof frames);
}

GX_EXPORT int gx_frames_load(const float *ref, const float *img, int width, int height)
{
    if (!ref || !img || width < 1 || height < 1 || width > GLINT_RENDER_MAX_SIZE ||
        height > GLINT_RENDER_MAX_SIZE) {
        fail_text(GLINT_ERR_INVALID, "bad frames or size");
        return -1;
    }
    size_t pixels = (size_t)width * (size_t)height;
    if (frames.width != width || frames.height != height) {
        frames_free();
        frames.ref8 = malloc(3 * 3 * pixels);
        frames.object = malloc(pixels);
        /* The specular terms are not read back; they only feed the
         * highlight-area ratio, which the page does not show. */
        frames.spec = calloc(pixels, sizeof *frames.spec);
        if (!frames.ref8 || !frames.object || !frames.spec) {
            frames_free();
            fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
            return -1;
        }
        frames.img8 = frames.ref8 + 3 * pixels;
        frames.map8 = frames.ref8 + 6 * pixels;
        frames.width = width;
        frames.height = height;
    }
    float *lin = malloc(3 * pixels * sizeof *lin);
    if (!lin) {
        fail_text(GLINT_ERR_NO_MEMORY, "out of memory");
        return -1;
    }
    /* sRGB exactly as glint render's PNG */
    unpack_frame(ref, width, height, lin, frames.object);
    glint_image_encode_srgb(lin, width, height, frames.ref8);
    unpack_frame(img, width, height, lin, NULL);
    glint_image_encode_srgb(lin, width, height, frames.img8);
    free(lin);
    frames.have_diff = 0;
    free(frames.flip);
    frames.flip = NULL;
    return 0;
}

static const glint_image_diff *frames_diff(void)
{
    if (!frames.have_diff) {
        glint_image_compare(frames.ref8, frames.img8, frames.spec, frames.spec, frames.object,
                            frames.width, frames.height, &frames.diff);
        frames.have_diff = 1;
    }
    return &frames.diff;
}

/* LDR-FLIP of the pair over the whole image, as glint diff computes it on
 * the two PNGs: the default ppd, one thread (a page's WebAssembly has no
 * others). The map and its pooled values are kept until the next load.
 * 0, or -1 with the reason in gx_error_json. */
static int frames_flip(void)
{
    if (frames.flip)
        return 0;
    glint_error err;
    float *map = NULL;
    if (glint_flip_ldr(frames.ref8, frames.img8, frames.width, frames.height,
                       GLINT_FLIP_DEFAULT_PPD, 1, &map, &err) != GLINT_OK ||
        glint_flip_stats_of(map, (size_t)frames.width * (size_t)frames.height,
                            &frames.flip_stats, &err) != GLINT_OK) {
        free(map);
        fail_with(&err);
        return -1;
    }
    frames.flip = map;
    return 0;
}

/* A FLIP value as glint diff's table prints it ("%.5f"), so that the page
 * shows the digits of the command and not JavaScript's own rounding. */
static void put_flip_text(FILE *f, double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.5f", v);
    glint_json_string(buf, f);
}

GX_EXPORT char *gx_frames_metrics(void)
{
    if (!frames.ref8) {
        fail_text(GLINT_ERR_INVALID, "no frames loaded");
        return NULL;
    }
    const glint_image_diff *diff = frames_diff();
    if (frames_flip() != 0)
        return NULL;
    text t;
    if (text_open(&t))
        return NULL;
    fputs("{\"psnr_db\": ", t.f);
    put_double(t.f, diff->psnr_db);
    fputs(", \"max_abs_diff\": ", t.f);
    put_double(t.f, diff->max_abs_diff);
    fputs(", \"pct_pixels_off\": ", t.f);
    put_double(t.f, diff->pct_pixels_off);
    fputs(", \"ssim\": ", t.f);
    put_double(t.f, diff->ssim);
    fputs(", \"scale_max\": ", t.f);
    put_double(t.f, glint_image_error_scale(diff->max_abs_diff));
    fputs(", \"flip_mean\": ", t.f);
    put_double(t.f, frames.flip_stats.mean);
    fputs(", \"flip_median\": ", t.f);
    put_double(t.f, frames.flip_stats.weighted_median);
    fputs(", \"flip_mean_text\": ", t.f);
    put_flip_text(t.f, frames.flip_stats.mean);
    fputs(", \"flip_median_text\": ", t.f);
    put_flip_text(t.f, frames.flip_stats.weighted_median);
    fputc('}', t.f);
    return text_close(&t);
}

GX_EXPORT int gx_frames_show(int mode, uint8_t *out)
{
    if (!frames.ref8 || !out || mode < GX_VIEW_MODEL || mode > GX_VIEW_FLIP) {
        fail_text(GLINT_ERR_INVALID, "no frames loaded, or a bad mode");
        return -1;
    }
    int width = frames.width, height = frames.height;
    size_t pixels = (size_t)width * (size_t)height;
    const uint8_t *shown = frames.img8;
    if (mode == GX_VIEW_REFERENCE) {
        shown = frames.ref8;
    } else if (mode == GX_VIEW_ERROR) {
        /* glint compare's map and scale */
        double scale_max = glint_image_error_scale(frames_diff()->max_abs_diff);
        glint_image_error_map(frames.ref8, frames.img8, width, height, scale_max, frames.map8);
        shown = frames.map8;
    } else if (mode == GX_VIEW_FLIP) {
        /* glint diff's --flip-map */
        if (frames_flip() != 0)
            return -1;
        glint_image_flip_map(frames.flip, width, height, frames.map8);
        shown = frames.map8;
    } else if (mode == GX_VIEW_SPLIT) {
        /* the reference on the left half, the model on the right */
        int half = width / 2;
        for (int y = 0; y < height; y++) {
            size_t row = 3 * (size_t)y * (size_t)width, left = 3 * (size_t)half;
            memcpy(frames.map8 + row, frames.ref8 + row, left);
            memcpy(frames.map8 + row + left, frames.img8 + row + left,
                   3 * (size_t)width - left);
        }
        shown = frames.map8;
    }
    for (size_t i = 0; i < pixels; i++) {
        out[4 * i] = shown[3 * i];
        out[4 * i + 1] = shown[3 * i + 1];
        out[4 * i + 2] = shown[3 * i + 2];
        out[4 * i + 3] = 255;
    }
    return 0;
}

GX_EXPORT char *gx_composite(const float *ref, const float *img, int width, int height, int mode,
                             uint8_t *out)
{
    if (gx_frames_load(ref, img, width, height) != 0 || gx_frames_show(mode, out) != 0)
        return NULL;
    return gx_frames_metrics();
}
