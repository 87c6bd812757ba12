/* render.h — 3D objects lit by the Blinn/Phong model, the specular term
 * computed by any model (a row of the table or a formula).
 *
 * A mesh is triangles with smooth vertex normals: imported through assimp
 * (OBJ, PLY, STL, glTF/GLB, ...) or built in (sphere, torus, teapot,
 * chart). The renderer rasterises it with a z-buffer, interpolates normals
 * and positions per pixel and shades ambient + Lambert diffuse + specular,
 * in linear light, tile by tile over several threads; every pixel's value
 * depends only on the scene, never on the thread count.
 *
 *     glint_mesh mesh;
 *     glint_error err;
 *     if (glint_scene_build("sphere", &mesh, &err) != GLINT_OK)
 *         return fail(err.message);
 *     glint_render_desc desc = {.mesh = &mesh, .model = glint_model_find("schlick-mod"),
 *                               .n = 50};
 *     glint_frame frame;
 *     if (glint_render(&desc, &frame, &err) == GLINT_OK) {
 *         ... frame.rgb[3 * (y * frame.width + x) + k], linear, 0..1 and beyond
 *         glint_frame_free(&frame);
 *     }
 *     glint_mesh_free(&mesh);
 *
 * Ownership: a glint_mesh and a glint_frame own their arrays; free them
 * with glint_mesh_free and glint_frame_free. Descs are the caller's.
 */
#ifndef GLINT_RENDER_H
#define GLINT_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "glint/lobe.h"
#include "glint/result.h"

typedef struct glint_vec3 {
    double x, y, z;
} glint_vec3;

/* ---- meshes ---- */

#define GLINT_MESH_MAX_GROUPS 16
#define GLINT_MESH_LABEL_SIZE 32

/* A group of triangles with its own specular exponent (the chart's
 * spheres), and an optional label anchored below it. */
typedef struct glint_mesh_group {
    double n;                           /* 0: the render's n */
    char label[GLINT_MESH_LABEL_SIZE];  /* "" : none */
    glint_vec3 label_at;                /* world position of the label's top centre */
} glint_mesh_group;

typedef struct glint_mesh {
    glint_vec3 *positions; /* vertex_count */
    glint_vec3 *normals;   /* vertex_count, unit length */
    uint32_t *indices;     /* 3 * triangle_count, counter-clockwise seen from outside */
    uint8_t *groups;       /* triangle_count group numbers, or NULL: all group 0 */
    size_t vertex_count, triangle_count;
    glint_mesh_group group[GLINT_MESH_MAX_GROUPS];
    size_t group_count; /* 0 counts as one group with n = 0 */
    /* 1: the triangles close the surface, every edge (a, b) of one met by
     * the edge (b, a) of exactly one other, so that from outside nothing
     * seen from behind shows; the renderer then skips those while every
     * vertex is beyond its near plane. Set by the built-in scenes; 0
     * (draw every side) for the caller's and imported meshes. */
    int closed;
} glint_mesh;

/* Imports the file through assimp: triangulated, identical vertices
 * joined, smooth normals computed where the file has none, every mesh of
 * the file in one. Only regular files are read, side files (glTF buffers
 * and images, OBJ materials) only inside the file's folder; the import runs
 * in a child process under limits of memory and time that grow with the
 * file's size, and a PLY, OFF or binary STL whose counts promise more than
 * it holds is refused before it starts (docs/MESHES.md). GLINT_ERR_IO when
 * the file cannot be read, GLINT_ERR_INVALID when it is not a mesh assimp
 * reads, breaks those rules, has no triangles or has coordinates that are
 * not finite; the message names the file. */
glint_result glint_mesh_load(const char *path, glint_mesh *out, glint_error *err);

/* The default of glint_mesh_load's limit on triangles (after
 * triangulation). */
#define GLINT_MESH_MAX_TRIANGLES ((size_t)50000000)

/* glint_mesh_load with a limit on the triangles: a file over it is refused
 * (GLINT_ERR_INVALID, the message names the count and the limit), before
 * the import allocates for them where the file's header declares them. */
glint_result glint_mesh_load_max(const char *path, size_t max_triangles, glint_mesh *out, glint_error *err);

/* The built-in scenes: "sphere", "torus", "teapot" (the Utah teapot from
 * its Bezier patches) and "chart" (a row of spheres with n = 1, 5, 10, 50,
 * 100, 500, 1000, labelled). GLINT_ERR_INVALID for another name, with the
 * list. */
glint_result glint_scene_build(const char *name, glint_mesh *out, glint_error *err);
/* The built-in sphere's mesh (a UV sphere of radius 1, one vertex at each
 * pole, the seam shared) at another resolution: segments around the y axis
 * (3 to 100000), rings from pole to pole (2 to 100000); 2 segments (rings -
 * 1) triangles. GLINT_ERR_DOMAIN outside those counts. */
glint_result glint_scene_uv_sphere(int segments, int rings, glint_mesh *out, glint_error *err);
/* 1 if name is a built-in scene. */
int glint_scene_exists(const char *name);
/* 1 if name is a built-in scene whose groups carry labels (the chart). */
int glint_scene_labelled(const char *name);
/* The names, for help texts: "sphere, torus, teapot, chart". */
const char *glint_scene_names(void);

/* The smallest sphere found around the vertices (centre, radius > 0). */
void glint_mesh_bounds(const glint_mesh *mesh, glint_vec3 *centre, double *radius);

void glint_mesh_free(glint_mesh *mesh);

/* A mesh as a GPU draws it (the OpenGL peer, the explorer's WebGL view):
 * vertices as 6 floats (position, normal), triangle indices sorted by
 * group, group g's from first[g] to first[g + 1] (a group number past the
 * mesh's groups counts as group 0, as the renderer takes it). */
typedef struct glint_mesh_packed {
    float *vertices;    /* 6 * vertex_count */
    uint32_t *indices;  /* first[group_count] */
    size_t first[GLINT_MESH_MAX_GROUPS + 1];
    size_t group_count; /* at least 1 */
} glint_mesh_packed;

/* GLINT_ERR_NO_MEMORY when out of memory (out then holds nothing). */
glint_result glint_mesh_pack(const glint_mesh *mesh, glint_mesh_packed *out, glint_error *err);
void glint_mesh_packed_free(glint_mesh_packed *p);

/* ---- rendering ---- */

typedef enum glint_light_kind { GLINT_LIGHT_DIRECTIONAL = 0, GLINT_LIGHT_POINT } glint_light_kind;

typedef struct glint_light {
    glint_light_kind kind;
    /* directional: the direction towards the light (any length);
     * point: its position in world units */
    glint_vec3 v;
    glint_vec3 color; /* linear RGB; all 0: white */
    double intensity; /* 0: 1 */
} glint_light;

typedef enum glint_geometry {
    GLINT_GEOMETRY_BLINN = 0, /* the lobe of N.H, as in the paper */
    GLINT_GEOMETRY_PHONG      /* the lobe of R.V */
} glint_geometry;

#define GLINT_RENDER_MAX_LIGHTS 8
#define GLINT_RENDER_MAX_SIZE 16384
/* The ranges of a description's values, which the renderer checks
 * (GLINT_ERR_DOMAIN): within them every product it forms stays a finite
 * float. */
#define GLINT_RENDER_COLOUR_MAX 10000.0 /* each component of a light's and the material's colours */
#define GLINT_RENDER_INTENSITY_MAX 1e6  /* a light's intensity (> 0; 0: 1) */
#define GLINT_RENDER_POSITION_MAX 1e150 /* each coordinate of a point light */
/* ambient: 0 to 1 */

/* What a description's zero fields stand for (glint_render_desc_resolved
 * fills them in; the renderer, the camera calls and the peers resolve a
 * description through it, and the command states these in its help). */
#define GLINT_RENDER_DEFAULT_WIDTH 800
#define GLINT_RENDER_DEFAULT_HEIGHT 600
#define GLINT_RENDER_DEFAULT_N 50.0
#define GLINT_RENDER_DEFAULT_AZIMUTH 30.0 /* degrees */
#define GLINT_RENDER_DEFAULT_ELEVATION 20.0
#define GLINT_RENDER_DEFAULT_DISTANCE 3.0 /* bounding radii */
#define GLINT_RENDER_DEFAULT_FOV 40.0     /* degrees, vertical */
#define GLINT_RENDER_DEFAULT_DIFFUSE_R 0.5
#define GLINT_RENDER_DEFAULT_DIFFUSE_G 0.12
#define GLINT_RENDER_DEFAULT_DIFFUSE_B 0.08
#define GLINT_RENDER_DEFAULT_SPECULAR 1.0 /* each component */
#define GLINT_RENDER_DEFAULT_AMBIENT 0.04

/* Zero is the default everywhere. */
typedef struct glint_render_desc {
    const glint_mesh *mesh;
    int width, height; /* 0: 800 x 600 */
    const glint_model *model; /* its batch form shades; NULL: phong (cos^n) */
    double n; /* 0: 50 */
    /* The camera orbits the mesh's bounding sphere: azimuth and elevation
     * in degrees, distance in bounding radii. camera_set 0: 30, 20, 3. */
    int camera_set;
    double azimuth_deg, elevation_deg, distance;
    double fov_deg; /* vertical; 0: 40 */
    glint_light lights[GLINT_RENDER_MAX_LIGHTS];
    size_t light_count; /* 0: one white directional light from the upper left, behind the camera */
    int material_set;   /* 0: diffuse 0.5 0.12 0.08, specular 1 1 1, ambient 0.04 */
    glint_vec3 diffuse, specular;
    double ambient;
    glint_geometry geometry;
    int normalize; /* scale the lobe by 1 / energy_ratio: the same total light as cos^n */
    int ssaa;      /* samples per side, 1 to 8; 0: 1 */
    unsigned threads; /* 0: every core */
    /* The limit on the mesh's triangles when it is loaded (--max-triangles;
     * the renderer does not read it); 0: GLINT_MESH_MAX_TRIANGLES. */
    size_t max_triangles;
    /* Optional: called from the calling thread now and then with the
     * tiles done so far, last with done == total. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
    /* 1: the frame's specular array is not written (NULL): 13 bytes go
     * out a pixel instead of 17, for callers that read only the colour
     * and the coverage. */
    int skip_specular;
    /* 1: nor its coverage (NULL), for callers that read only the colour. */
    int skip_coverage;
    /* Optional: the colour as 8-bit sRGB instead of linear floats, into
     * 3 * width * height bytes the caller owns, row by row from the top,
     * each tile's as it resolves (each byte glint_image_encode_srgb's of
     * the float it stands for: the same bytes as encoding rgb after the
     * frame). The frame's rgb is then not made (NULL): a PNG needs 3
     * bytes a pixel where the floats are 12, and the conversion is done
     * on every core, in the tiles, while they are in the cache. The
     * frame's nonfinite_index says whether a colour overflowed. */
    uint8_t *srgb;
    /* Optional: filled with where the frame's time went (a clock read per
     * stage and tile, which the frame pays only when this is set). */
    struct glint_render_stages *stages;
} glint_render_desc;

/* Where one frame's time went. Every stage's time is thread time summed
 * over the frame's threads, in ms; their sum over all the fields but
 * wall_ms is about threads * wall_ms. */
typedef enum glint_render_stage {
    GLINT_STAGE_PREPARE = 0, /* one thread: camera (the mesh's bounds), lights, arrays, threads */
    GLINT_STAGE_PROJECT,     /* vertex transform, projection, snapping */
    GLINT_STAGE_SETUP,       /* triangle culling, setup and bin counts */
    GLINT_STAGE_CLIP,        /* clipping and the bins' layout (one thread; the others wait) */
    GLINT_STAGE_BIN,         /* filling the bins */
    GLINT_STAGE_RASTER,      /* edge functions and the z-buffer, per tile */
    GLINT_STAGE_SHADE,       /* interpolation and lighting of the covered samples */
    GLINT_STAGE_RESOLVE,     /* samples to pixels, written to the frame */
    GLINT_STAGE_BACKGROUND,  /* tiles no triangle reaches */
    GLINT_STAGE_WAIT,        /* for the last chunk of a stage, and after the last tile */
    GLINT_STAGE_COUNT
} glint_render_stage;

typedef struct glint_render_stages {
    double ms[GLINT_STAGE_COUNT];
    double wall_ms; /* the whole glint_renderer_draw call */
    unsigned threads;
    size_t tiles, empty_tiles, covered_samples;
} glint_render_stages;

/* The stage's name for tables ("project", "setup", ...). */
const char *glint_render_stage_name(glint_render_stage stage);

/* The background's linear value, the same in every render. */
#define GLINT_RENDER_BACKGROUND 0.012f

/* Linear RGB, row by row from the top; plus, per pixel, the specular term
 * (the lobe's value before colour and light, the largest over the lights)
 * and whether the object covers it. */
typedef struct glint_frame {
    int width, height;
    float *rgb;       /* 3 * width * height; NULL when the desc asked for srgb */
    float *specular;  /* width * height; NULL when the desc skipped it */
    uint8_t *coverage; /* width * height: 0 background, 255 object, between at edges;
                        * NULL when the desc skipped it */
    /* With the desc's srgb: the first colour value (in rgb's order, three
     * a pixel) that is inf or NaN, and the value; SIZE_MAX when none is
     * (without srgb: SIZE_MAX, the caller looks at rgb itself). */
    size_t nonfinite_index;
    float nonfinite_value;
    /* The sphere the camera framed: the mesh's bounds (glint_mesh_bounds),
     * for glint_render_project_points_framed. */
    glint_vec3 bounds_centre;
    double bounds_radius;
} glint_frame;

/* desc with its zero fields given what they stand for: the size, n, the
 * camera (camera_set 1 after), the field of view, the material
 * (material_set 1 after) and ssaa. The lights are left as they are (the
 * default light is placed from the camera, glint_render_lighting_of);
 * nothing is checked. */
glint_render_desc glint_render_desc_resolved(const glint_render_desc *desc);

glint_result glint_render(const glint_render_desc *desc, glint_frame *out, glint_error *err);

/* A renderer keeps its working memory (projected vertices, bins, tile
 * buffers; the last mesh's bounding sphere, with a copy of its positions
 * to tell whether the next mesh has the same) from one frame to the
 * next, for callers that draw many frames.
 * glint_renderer_draw reuses out's arrays when out already holds a frame
 * of the desc's size, and otherwise (re)allocates them: pass a zeroed
 * glint_frame the first time. glint_render is one frame of a fresh
 * renderer. A renderer draws one frame at a time (it is not shared
 * between threads); its frames are the same as glint_render's. */
typedef struct glint_renderer glint_renderer;
glint_renderer *glint_renderer_create(void); /* NULL when out of memory */
void glint_renderer_destroy(glint_renderer *renderer);
glint_result glint_renderer_draw(glint_renderer *renderer, const glint_render_desc *desc,
                                 glint_frame *out, glint_error *err);
/* What a render shades with, resolved from the description: the lights
 * (defaults filled in, directions unit, colour and intensity set), the
 * material, and per mesh group the exponent and the lobe's scale (1, or
 * 1 / energy_ratio with normalize). For peers that must light alike. */
typedef struct glint_render_lighting {
    glint_light lights[GLINT_RENDER_MAX_LIGHTS];
    size_t light_count;
    glint_vec3 diffuse, specular;
    double ambient;
    glint_geometry geometry;
    double n[GLINT_MESH_MAX_GROUPS], lobe_scale[GLINT_MESH_MAX_GROUPS];
    size_t group_count;
} glint_render_lighting;

glint_result glint_render_lighting_of(const glint_render_desc *desc, glint_render_lighting *out,
                                      glint_error *err);

/* The same camera for OpenGL: the column-major view-projection matrix
 * (right-handed eye space, NDC y up, so that window row 0 is the image's
 * bottom row) and the eye position. */
glint_result glint_render_view_projection(const glint_render_desc *desc, float out[16],
                                          glint_vec3 *eye, glint_error *err);
/* Where a world point lands in the image of desc, in pixels from the top
 * left (for labels). GLINT_ERR_DOMAIN when it is behind the camera. */
glint_result glint_render_project(const glint_render_desc *desc, glint_vec3 p, double *x, double *y,
                                  glint_error *err);
/* The same for count points with one camera (its framing reads the whole
 * mesh once, not once a point): ok[i] 1 where point i is in front of the
 * camera (x[i], y[i] set), 0 where it is behind. */
glint_result glint_render_project_points(const glint_render_desc *desc, const glint_vec3 *p,
                                         size_t count, double *x, double *y, int *ok,
                                         glint_error *err);
/* The same with the sphere the camera frames given, as a frame of desc
 * holds it (glint_frame's bounds_centre and bounds_radius): the mesh's
 * positions are not read again. */
glint_result glint_render_project_points_framed(const glint_render_desc *desc, glint_vec3 centre,
                                                double radius, const glint_vec3 *p, size_t count,
                                                double *x, double *y, int *ok, glint_error *err);
void glint_frame_free(glint_frame *frame);

#endif
