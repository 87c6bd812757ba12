/* api.h — what the explorer page calls: glint's model table, formula
 * parser, curves, metrics, fitter, shader export, scenes, camera, lighting
 * and image comparison behind a few functions with plain arguments, so
 * that the page computes nothing of its own. Compiled to WebAssembly
 * (each function exported); it builds natively too, for its tests.
 *
 * Conventions:
 *   - A function that returns char * returns malloc'ed text (JSON unless
 *     said otherwise), the caller's to free with gx_free; NULL on failure.
 *   - A function that can fail returns NULL, or -1 for an int, and leaves
 *     the reason in gx_error_json(), which stays until the next failure.
 *   - Numbers in JSON: %.17g for doubles the page computes with (they read
 *     back to the same double), %.9g for floats; NaN and infinities as
 *     null.
 *   - Models: a handle from gx_model_parse (the caller's, freed with
 *     gx_model_free) or gx_model_builtin (a row of the table: static;
 *     gx_model_free ignores it). NULL stands for phong, the reference
 *     cos^n, where a model is asked for.
 *   - Arrays are the caller's (the page's, in the module's heap).
 */
#ifndef GLINT_EXPLORE_API_H
#define GLINT_EXPLORE_API_H

#include <stddef.h>
#include <stdint.h>

#include "glint/lobe.h"

/* Frees what the functions below return as char * (and any block the page
 * took from the module's malloc). */
void gx_free(void *p);

/* The last failure: {"code": "syntax error", "message": "...",
 * "position": P} (position -1 unless the message names a place in a
 * spec), or {"code": "ok", ...} when nothing failed yet. Static storage:
 * not freed. */
const char *gx_error_json(void);

/* ---- models ---- */

/* The table's rows in table order, phong first, as an array of
 *   {"name", "formula", "stable", "origin", "colour": "#rrggbb",
 *    "family": 0|1, "kernels": 0|1,
 *    "params": [{"name", "value", "expr", "lo", "hi", "log_scale"}]}
 * (value null when the parameter is a definition, expr null when it is a
 * number, lo and hi null when unbounded). */
char *gx_models_json(void);

/* One model in the same shape (a parsed one too). */
char *gx_model_json(const glint_model *m);

/* glint_model_palette(i) as 0xRRGGBB: the colours of formula models. */
uint32_t gx_palette(int i);

/* A row of the table by its name (static; NULL with the list of names in
 * gx_error_json when unknown). */
const glint_model *gx_model_builtin(const char *name);

/* A model from a spec as `-m` takes it ("mine = c^k ; k = 0.5"). NULL when
 * it does not parse: gx_error_json() then has the parser's message and its
 * position in spec. */
glint_model *gx_model_parse(const char *spec);

/* Sets a parsed model's parameter to a number (a definition is replaced):
 * 0, or -1 (unknown name, a table row, a value that is not finite). */
int gx_model_set_param(glint_model *m, const char *name, double value);

void gx_model_free(glint_model *m);

/* ---- curves and zones ---- */

/* out[i] = the model's f64 form at c = cos(angle_deg[i]) (glint_cos_deg),
 * exponent n. 0, or -1 for a bad n. */
int gx_curve(const glint_model *m, double n, const double *angle_deg, double *out, int count);

/* The zone boundaries at n, in degrees: where cos^n = 0.6 (the epicenter's
 * end) and where cos^n = 1/255 (the attenuation zone's end, the tail's
 * start). NaN for a bad n. */
double gx_zone_epicenter_deg(double n);
double gx_zone_visible_deg(double n);

/* ---- metrics and fits ---- */

/* The table of `glint error --format json` for models[i] at n[j] (rows in
 * that order), its very text: the same columns, the same digits. NULL on
 * the first (model, n) that fails (gx_error_json names them). */
char *gx_metrics_json(const glint_model *const *models, int model_count, const double *n,
                      int n_count);

/* out[j] = epi_max_rel of the model at n[j] (the epicenter view); NaN where
 * the metrics fail. 0, or -1 when every point failed. */
int gx_epi_curve(const glint_model *m, const double *n, double *out, int count);

/* glint_fit of one parameter under a metric named as `glint fit --metric`
 * takes it, at n:
 *   {"param": "k", "value": V (the minimiser), "metric": "max_abs",
 *    "metric_value": M, "published_value": P, "at_bound": 0|1}
 * The model is left as it was: the page sets the value it chooses. */
char *gx_fit_json(const glint_model *m, const char *param, const char *metric, double n);

/* 1 when the metric name is one glint fit takes. */
int gx_metric_valid(const char *metric);

/* The metrics' names in their order (what --metric takes): ["epi_max_rel",
 * ...]. */
char *gx_metric_names_json(void);

/* 0 when n is an exponent every view takes (the metrics' range and a
 * finite float > 0 for the shaders), else -1 with glint's message. */
int gx_check_exponent(double n);

/* Every parameter's value at exponent n, definitions evaluated: [v, ...]. */
char *gx_param_values_json(const glint_model *m, double n);

/* ---- axes ---- */

/* The ticks of an axis over [lo, hi] as glint plot marks and labels them
 * (src/plot/ticks.h): scale 0 linear, 1 log; format 0 plain, 1 percent, 2
 * degrees; at most max_ticks major ticks:
 *   {"values": [...], "labels": ["0.25", "45°", "10⁴", ...],
 *    "minor": [...], "step": S}
 * (minor: a log axis's unlabelled ticks between the decades; step: the
 * one the labels are written with, 0 on a log axis). NULL for a bad
 * range, scale or format. */
char *gx_ticks_json(int scale, int format, double lo, double hi, int max_ticks);

/* ---- shaders ---- */

/* The complete GLSL ES 3.00 program for the model: the vertex shader, a
 * line "// ---- fragment ----", the fragment shader (plain text). */
char *gx_shader_glsl_es(const glint_model *m);

/* ---- scenes ---- */

typedef struct gx_scene gx_scene;

/* A built-in scene (sphere, torus, teapot, chart) ready for WebGL:
 * positions and normals interleaved as 6 floats a vertex, triangle indices
 * sorted by group. NULL for an unknown name. */
gx_scene *gx_scene_new(const char *name);
void gx_scene_free(gx_scene *s);
const float *gx_scene_vertices(const gx_scene *s); /* 6 * vertex count */
int gx_scene_vertex_count(const gx_scene *s);
const uint32_t *gx_scene_indices(const gx_scene *s); /* index count */
int gx_scene_index_count(const gx_scene *s);
/* [{"first": F, "count": C, "n": N, "label": "n = 5"}]: each group's run
 * of indices, its own exponent (0: the view's n) and its label ("" none). */
char *gx_scene_groups_json(const gx_scene *s);

/* ---- the view ---- */

/* The state of the view: the options of glint render (--size W x H,
 * --camera AZ,EL,DIST, --light dir:X,Y,Z when light_set, --geometry
 * blinn (0) | phong (1), -m MODEL, -n N) and the scene. The page writes it
 * in the module's heap at the places gx_view_state_layout_json gives. */
typedef struct gx_view_state {
    const gx_scene *scene;
    const glint_model *model; /* NULL: phong */
    double n;
    int width, height;
    double azimuth_deg, elevation_deg, distance;
    int light_set;
    double light[3];
    int geometry;
} gx_view_state;

/* Where each field of gx_view_state lies, for a page that writes one:
 *   {"size": S, "pointer_size": 4 (in WebAssembly), "fields":
 *    {"scene": {"offset": O, "type": "pointer"},
 *    "n": {"offset": O, "type": "f64"}, "width": {..., "type": "i32"},
 *    "light": {"offset": O, "type": "f64", "count": 3}, ...}} */
char *gx_view_state_layout_json(void);

/* What glint render would light and see for the scene at this state:
 *   {"view_projection": [16 floats, column-major], "eye": [x, y, z],
 *    "lights": [{"kind": 0|1, "vector": [x, y, z], "colour": [r, g, b]}],
 *    "diffuse": [...], "specular": [...], "ambient": A, "geometry": 0|1,
 *    "groups": [{"n": N, "lobe_scale": S}],
 *    "labels": [{"text": "n = 5", "x": X, "y": Y}]}
 * colour is the light's colour times its intensity, as the shader takes
 * it; labels are the groups' labels projected to pixels from the top left
 * (those behind the camera left out). */
char *gx_view_json(const gx_view_state *v);

/* ---- the composite ---- */

enum { GX_VIEW_MODEL = 0, GX_VIEW_REFERENCE, GX_VIEW_SPLIT, GX_VIEW_ERROR, GX_VIEW_FLIP };

/* ref and img: the two renders read back from WebGL, 4 floats (linear RGB
 * and coverage: alpha 1 on the object, 0 on the background) a pixel, rows
 * from the bottom. Encoded to 8-bit sRGB as glint render's PNG and kept
 * (one pair at a time, in the module) for the two calls after it. 0, or
 * -1 for a bad size or when out of memory. */
int gx_frames_load(const float *ref, const float *img, int width, int height);

/* The loaded pair for display: out gets 4 bytes a pixel, rows from the
 * top, in mode GX_VIEW_MODEL (img), GX_VIEW_REFERENCE (ref), GX_VIEW_SPLIT
 * (the reference's left half beside the model's right half),
 * GX_VIEW_ERROR (glint compare's error map: the largest channel
 * difference through the false-colour scale, its top from
 * glint_image_error_scale) or GX_VIEW_FLIP (glint diff's --flip-map: the
 * LDR-FLIP map in magma, computed once per loaded pair). 0, or -1 when
 * nothing is loaded (or out of memory for the FLIP map). */
int gx_frames_show(int mode, uint8_t *out);

/* The image metrics of img against ref over the reference's object pixels
 * (glint_image_compare), and LDR-FLIP's over the whole image as glint diff
 * gives them for the two PNGs (glint_flip_ldr at GLINT_FLIP_DEFAULT_PPD,
 * its mean and weighted median); computed once per loaded pair:
 *   {"psnr_db": P, "max_abs_diff": D, "pct_pixels_off": Q, "ssim": S,
 *    "scale_max": M, "flip_mean": F, "flip_median": G,
 *    "flip_mean_text": "0.01234", "flip_median_text": "0.00056"}
 * (psnr_db null when the images are equal on the object; scale_max the
 * error map's top; the texts are F and G as glint diff's table prints
 * them, "%.5f", for the page to show as they are). NULL when out of
 * memory. */
char *gx_frames_metrics(void);

/* The three in one: load, show in mode, and the metrics' JSON. */
char *gx_composite(const float *ref, const float *img, int width, int height, int mode,
                   uint8_t *out);

#endif
