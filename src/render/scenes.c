/* The built-in scenes: sphere, torus, the Utah teapot and the chart of
 * exponents. World units, centred near the origin, y up; triangles
 * counter-clockwise seen from outside; normals analytic where the shape
 * has a formula, from the patches' derivatives for the teapot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "../image/image.h"
#include "mesh_internal.h"
#include "render.h"

#define PI 3.14159265358979323846

/* Fine enough that the highlight of n = 1000 (about 5 degrees across) spans
 * several triangles: 1.9 degrees per segment. */
#define SPHERE_SEGMENTS 192 /* around y */
#define SPHERE_RINGS 96     /* pole to pole */
#define TORUS_MAJOR_SEGMENTS 192
#define TORUS_MINOR_SEGMENTS 96
#define TORUS_MAJOR_RADIUS 1.0
#define TORUS_MINOR_RADIUS 0.35
#define TEAPOT_STEPS 16 /* quads per patch side */
#define CHART_SPACING 2.5

/* ---- a mesh under construction ------------------------------------------------ */

typedef struct builder {
    glint_vec3 *positions, *normals;
    uint32_t *indices;
    size_t vertex_count, triangle_count, vertex_cap, triangle_cap;
} builder;

static int builder_init(builder *b, size_t vertices, size_t triangles)
{
    memset(b, 0, sizeof *b);
    /* huge pages for a large mesh (glint_image_alloc): its first touch
     * costs a fault every 2 MiB, not every 4 KiB */
    b->positions = glint_image_alloc(vertices * sizeof *b->positions);
    b->normals = glint_image_alloc(vertices * sizeof *b->normals);
    b->indices = glint_image_alloc(3 * triangles * sizeof *b->indices);
    b->vertex_cap = vertices;
    b->triangle_cap = triangles;
    return b->positions && b->normals && b->indices;
}

static void builder_free(builder *b)
{
    free(b->positions);
    free(b->normals);
    free(b->indices);
    memset(b, 0, sizeof *b);
}

/* Moves the arrays into out (one group, n = 0; the caller may add more). */
static void builder_finish(builder *b, glint_mesh *out)
{
    memset(out, 0, sizeof *out);
    out->positions = b->positions;
    out->normals = b->normals;
    out->indices = b->indices;
    out->vertex_count = b->vertex_count;
    out->triangle_count = b->triangle_count;
    out->group_count = 1;
    memset(b, 0, sizeof *b);
}

/* Callers reserve the room: the counts of every shape are known. */
static uint32_t add_vertex(builder *b, glint_vec3 p, glint_vec3 n)
{
    size_t i = b->vertex_count++;
    b->positions[i] = p;
    b->normals[i] = n;
    return (uint32_t)i;
}

/* Skips triangles with a repeated corner: the quads that touch a pole. */
static void add_triangle(builder *b, uint32_t i0, uint32_t i1, uint32_t i2)
{
    if (i0 == i1 || i1 == i2 || i2 == i0)
        return;
    uint32_t *t = b->indices + 3 * b->triangle_count++;
    t[0] = i0;
    t[1] = i1;
    t[2] = i2;
}

/* The quads of a (rows + 1) x (cols + 1) table of vertex indices, two
 * triangles each, counter-clockwise seen from the side that
 * cross(dP/dcol, dP/drow) points to. */
static void add_grid(builder *b, const uint32_t *table, size_t rows, size_t cols)
{
    for (size_t i = 0; i < rows; i++)
        for (size_t j = 0; j < cols; j++) {
            uint32_t a = table[i * (cols + 1) + j], c = table[(i + 1) * (cols + 1) + j + 1];
            uint32_t bb = table[i * (cols + 1) + j + 1], d = table[(i + 1) * (cols + 1) + j];
            add_triangle(b, a, bb, c);
            add_triangle(b, a, c, d);
        }
}

/* ---- sphere and torus ------------------------------------------------------------ */

#define UV_SPHERE_VERTICES(segments, rings) ((size_t)((rings) - 1) * (size_t)(segments) + 2)
#define UV_SPHERE_TRIANGLES(segments, rings) ((size_t)2 * (size_t)(segments) * (size_t)((rings) - 1))
#define SPHERE_VERTICES UV_SPHERE_VERTICES(SPHERE_SEGMENTS, SPHERE_RINGS)
#define SPHERE_TRIANGLES UV_SPHERE_TRIANGLES(SPHERE_SEGMENTS, SPHERE_RINGS)

/* A UV sphere: rows from the north pole (theta = 0, +y) to the south one,
 * columns around y; one vertex per pole, the seam shared. The normal is the
 * unit direction itself. */
static int add_sphere(builder *b, glint_vec3 centre, double radius, size_t cols, size_t rows)
{
    uint32_t *table = malloc((rows + 1) * (cols + 1) * sizeof *table);
    /* each column's cosine and sine, once (not once a vertex) */
    double *cos_phi = malloc(2 * cols * sizeof *cos_phi), *sin_phi = cos_phi + cols;
    if (!table || !cos_phi) {
        free(table);
        free(cos_phi);
        return 0;
    }
    for (size_t j = 0; j < cols; j++) {
        double phi = 2.0 * PI * (double)j / (double)cols;
        cos_phi[j] = cos(phi);
        sin_phi[j] = sin(phi);
    }
    glint_vec3 up = glint__v3(0.0, 1.0, 0.0), down = glint__v3(0.0, -1.0, 0.0);
    uint32_t north = add_vertex(b, glint__v3_add(centre, glint__v3_scale(up, radius)), up);
    for (size_t j = 0; j <= cols; j++)
        table[j] = north;
    for (size_t i = 1; i < rows; i++) {
        double theta = PI * (double)i / (double)rows;
        double sin_theta = sin(theta), cos_theta = cos(theta);
        for (size_t j = 0; j < cols; j++) {
            glint_vec3 u = glint__v3(sin_theta * cos_phi[j], cos_theta, sin_theta * sin_phi[j]);
            table[i * (cols + 1) + j] = add_vertex(b, glint__v3_add(centre, glint__v3_scale(u, radius)), u);
        }
        table[i * (cols + 1) + cols] = table[i * (cols + 1)];
    }
    free(cos_phi);
    uint32_t south = add_vertex(b, glint__v3_add(centre, glint__v3_scale(down, radius)), down);
    for (size_t j = 0; j <= cols; j++)
        table[rows * (cols + 1) + j] = south;
    add_grid(b, table, rows, cols);
    free(table);
    return 1;
}

static int build_uv_sphere(glint_mesh *out, int segments, int rings)
{
    builder b;
    if (!builder_init(&b, UV_SPHERE_VERTICES(segments, rings), UV_SPHERE_TRIANGLES(segments, rings)) ||
        !add_sphere(&b, glint__v3(0.0, 0.0, 0.0), 1.0, (size_t)segments, (size_t)rings)) {
        builder_free(&b);
        return 0;
    }
    builder_finish(&b, out);
    out->closed = 1; /* the poles are fans, the seam shares its vertices */
    return 1;
}

static int build_sphere(glint_mesh *out)
{
    return build_uv_sphere(out, SPHERE_SEGMENTS, SPHERE_RINGS);
}

glint_result glint_scene_uv_sphere(int segments, int rings, glint_mesh *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (segments < 3 || rings < 2 || segments > 100000 || rings > 100000)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "a sphere of %d segments and %d rings: 3 to 100000 and 2 to 100000",
                           segments, rings);
    if (!build_uv_sphere(out, segments, rings))
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for a sphere of %zu triangles",
                           UV_SPHERE_TRIANGLES(segments, rings));
    return GLINT_OK;
}

/* Rows around the y axis (angle a), columns around the tube (angle t):
 * P = ((R + r cos t) cos a, r sin t, (R + r cos t) sin a), whose unit
 * normal (cos t cos a, sin t, cos t sin a) is the implicit form's gradient
 * direction. */
static int build_torus(glint_mesh *out)
{
    const size_t rows = TORUS_MAJOR_SEGMENTS, cols = TORUS_MINOR_SEGMENTS;
    const double major = TORUS_MAJOR_RADIUS, minor = TORUS_MINOR_RADIUS;
    builder b;
    uint32_t *table = malloc((rows + 1) * (cols + 1) * sizeof *table);
    if (!table || !builder_init(&b, rows * cols, 2 * rows * cols)) {
        free(table);
        if (table)
            builder_free(&b);
        return 0;
    }
    for (size_t i = 0; i < rows; i++) {
        double a = 2.0 * PI * (double)i / (double)rows;
        for (size_t j = 0; j < cols; j++) {
            double t = 2.0 * PI * (double)j / (double)cols;
            glint_vec3 n = glint__v3(cos(t) * cos(a), sin(t), cos(t) * sin(a));
            double ring = major + minor * cos(t);
            glint_vec3 p = glint__v3(ring * cos(a), minor * sin(t), ring * sin(a));
            table[i * (cols + 1) + j] = add_vertex(&b, p, n);
        }
        table[i * (cols + 1) + cols] = table[i * (cols + 1)];
    }
    memcpy(table + rows * (cols + 1), table, (cols + 1) * sizeof *table);
    add_grid(&b, table, rows, cols);
    free(table);
    builder_finish(&b, out);
    out->closed = 1; /* the grid wraps both ways */
    return 1;
}

/* ---- the teapot --------------------------------------------------------------------- */

/* Martin Newell's teapot (1975): 32 bicubic Bezier patches over 306 control
 * points, as published in F. C. Crow, "The Origins of the Teapot", IEEE
 * Computer Graphics and Applications 7(1), January 1987, pp. 8-19. Patches
 * list 4 x 4 point numbers (from 1, as published), row by row; the points
 * are in Newell's units with z up. The four bottom patches close the base.
 * Four points (near the lid's top) are in the data but in no patch. */
#define TEAPOT_PATCHES 32
#define TEAPOT_POINTS 306

static const unsigned short teapot_patches[TEAPOT_PATCHES][16] = {
    /* rim */
    {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16},
    {4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28},
    {19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40},
    {31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13},
    /* body */
    {13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60},
    {16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69},
    {28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78},
    {40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57},
    {57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96},
    {60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105},
    {69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114},
    {78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93},
    /* handle */
    {121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136},
    {124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133},
    {133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155},
    {136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69},
    /* spout */
    {162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177},
    {165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174},
    {174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197},
    {177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194},
    /* lid */
    {204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215},
    {204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222},
    {204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229},
    {204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212},
    {212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245},
    {215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254},
    {222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263},
    {229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242},
    /* bottom */
    {270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274},
    {270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285},
    {270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294},
    {270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271},
};

static const double teapot_points[TEAPOT_POINTS][3] = {
    {1.4, 0.0, 2.4}, {1.4, -0.784, 2.4}, {0.784, -1.4, 2.4},
    {0.0, -1.4, 2.4}, {1.3375, 0.0, 2.53125}, {1.3375, -0.749, 2.53125},
    {0.749, -1.3375, 2.53125}, {0.0, -1.3375, 2.53125}, {1.4375, 0.0, 2.53125},
    {1.4375, -0.805, 2.53125}, {0.805, -1.4375, 2.53125}, {0.0, -1.4375, 2.53125},
    {1.5, 0.0, 2.4}, {1.5, -0.84, 2.4}, {0.84, -1.5, 2.4},
    {0.0, -1.5, 2.4}, {-0.784, -1.4, 2.4}, {-1.4, -0.784, 2.4},
    {-1.4, 0.0, 2.4}, {-0.749, -1.3375, 2.53125}, {-1.3375, -0.749, 2.53125},
    {-1.3375, 0.0, 2.53125}, {-0.805, -1.4375, 2.53125}, {-1.4375, -0.805, 2.53125},
    {-1.4375, 0.0, 2.53125}, {-0.84, -1.5, 2.4}, {-1.5, -0.84, 2.4},
    {-1.5, 0.0, 2.4}, {-1.4, 0.784, 2.4}, {-0.784, 1.4, 2.4},
    {0.0, 1.4, 2.4}, {-1.3375, 0.749, 2.53125}, {-0.749, 1.3375, 2.53125},
    {0.0, 1.3375, 2.53125}, {-1.4375, 0.805, 2.53125}, {-0.805, 1.4375, 2.53125},
    {0.0, 1.4375, 2.53125}, {-1.5, 0.84, 2.4}, {-0.84, 1.5, 2.4},
    {0.0, 1.5, 2.4}, {0.784, 1.4, 2.4}, {1.4, 0.784, 2.4},
    {0.749, 1.3375, 2.53125}, {1.3375, 0.749, 2.53125}, {0.805, 1.4375, 2.53125},
    {1.4375, 0.805, 2.53125}, {0.84, 1.5, 2.4}, {1.5, 0.84, 2.4},
    {1.75, 0.0, 1.875}, {1.75, -0.98, 1.875}, {0.98, -1.75, 1.875},
    {0.0, -1.75, 1.875}, {2.0, 0.0, 1.35}, {2.0, -1.12, 1.35},
    {1.12, -2.0, 1.35}, {0.0, -2.0, 1.35}, {2.0, 0.0, 0.9},
    {2.0, -1.12, 0.9}, {1.12, -2.0, 0.9}, {0.0, -2.0, 0.9},
    {-0.98, -1.75, 1.875}, {-1.75, -0.98, 1.875}, {-1.75, 0.0, 1.875},
    {-1.12, -2.0, 1.35}, {-2.0, -1.12, 1.35}, {-2.0, 0.0, 1.35},
    {-1.12, -2.0, 0.9}, {-2.0, -1.12, 0.9}, {-2.0, 0.0, 0.9},
    {-1.75, 0.98, 1.875}, {-0.98, 1.75, 1.875}, {0.0, 1.75, 1.875},
    {-2.0, 1.12, 1.35}, {-1.12, 2.0, 1.35}, {0.0, 2.0, 1.35},
    {-2.0, 1.12, 0.9}, {-1.12, 2.0, 0.9}, {0.0, 2.0, 0.9},
    {0.98, 1.75, 1.875}, {1.75, 0.98, 1.875}, {1.12, 2.0, 1.35},
    {2.0, 1.12, 1.35}, {1.12, 2.0, 0.9}, {2.0, 1.12, 0.9},
    {2.0, 0.0, 0.45}, {2.0, -1.12, 0.45}, {1.12, -2.0, 0.45},
    {0.0, -2.0, 0.45}, {1.5, 0.0, 0.225}, {1.5, -0.84, 0.225},
    {0.84, -1.5, 0.225}, {0.0, -1.5, 0.225}, {1.5, 0.0, 0.15},
    {1.5, -0.84, 0.15}, {0.84, -1.5, 0.15}, {0.0, -1.5, 0.15},
    {-1.12, -2.0, 0.45}, {-2.0, -1.12, 0.45}, {-2.0, 0.0, 0.45},
    {-0.84, -1.5, 0.225}, {-1.5, -0.84, 0.225}, {-1.5, 0.0, 0.225},
    {-0.84, -1.5, 0.15}, {-1.5, -0.84, 0.15}, {-1.5, 0.0, 0.15},
    {-2.0, 1.12, 0.45}, {-1.12, 2.0, 0.45}, {0.0, 2.0, 0.45},
    {-1.5, 0.84, 0.225}, {-0.84, 1.5, 0.225}, {0.0, 1.5, 0.225},
    {-1.5, 0.84, 0.15}, {-0.84, 1.5, 0.15}, {0.0, 1.5, 0.15},
    {1.12, 2.0, 0.45}, {2.0, 1.12, 0.45}, {0.84, 1.5, 0.225},
    {1.5, 0.84, 0.225}, {0.84, 1.5, 0.15}, {1.5, 0.84, 0.15},
    {-1.6, 0.0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25},
    {-1.5, 0.0, 2.25}, {-2.3, 0.0, 2.025}, {-2.3, -0.3, 2.025},
    {-2.5, -0.3, 2.25}, {-2.5, 0.0, 2.25}, {-2.7, 0.0, 2.025},
    {-2.7, -0.3, 2.025}, {-3.0, -0.3, 2.25}, {-3.0, 0.0, 2.25},
    {-2.7, 0.0, 1.8}, {-2.7, -0.3, 1.8}, {-3.0, -0.3, 1.8},
    {-3.0, 0.0, 1.8}, {-1.5, 0.3, 2.25}, {-1.6, 0.3, 2.025},
    {-2.5, 0.3, 2.25}, {-2.3, 0.3, 2.025}, {-3.0, 0.3, 2.25},
    {-2.7, 0.3, 2.025}, {-3.0, 0.3, 1.8}, {-2.7, 0.3, 1.8},
    {-2.7, 0.0, 1.575}, {-2.7, -0.3, 1.575}, {-3.0, -0.3, 1.35},
    {-3.0, 0.0, 1.35}, {-2.5, 0.0, 1.125}, {-2.5, -0.3, 1.125},
    {-2.65, -0.3, 0.9375}, {-2.65, 0.0, 0.9375}, {-2.0, -0.3, 0.9},
    {-1.9, -0.3, 0.6}, {-1.9, 0.0, 0.6}, {-3.0, 0.3, 1.35},
    {-2.7, 0.3, 1.575}, {-2.65, 0.3, 0.9375}, {-2.5, 0.3, 1.125},
    {-1.9, 0.3, 0.6}, {-2.0, 0.3, 0.9}, {1.7, 0.0, 1.425},
    {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0.0, 0.6},
    {2.6, 0.0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825},
    {3.1, 0.0, 0.825}, {2.3, 0.0, 2.1}, {2.3, -0.25, 2.1},
    {2.4, -0.25, 2.025}, {2.4, 0.0, 2.025}, {2.7, 0.0, 2.4},
    {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0.0, 2.4},
    {1.7, 0.66, 0.6}, {1.7, 0.66, 1.425}, {3.1, 0.66, 0.825},
    {2.6, 0.66, 1.425}, {2.4, 0.25, 2.025}, {2.3, 0.25, 2.1},
    {3.3, 0.25, 2.4}, {2.7, 0.25, 2.4}, {2.8, 0.0, 2.475},
    {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0.0, 2.49375},
    {2.9, 0.0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125},
    {3.45, 0.0, 2.5125}, {2.8, 0.0, 2.4}, {2.8, -0.15, 2.4},
    {3.2, -0.15, 2.4}, {3.2, 0.0, 2.4}, {3.525, 0.25, 2.49375},
    {2.8, 0.25, 2.475}, {3.45, 0.15, 2.5125}, {2.9, 0.15, 2.475},
    {3.2, 0.15, 2.4}, {2.8, 0.15, 2.4}, {0.0, 0.0, 3.15},
    {0.0, -0.002, 3.15}, {0.002, 0.0, 3.15}, {0.8, 0.0, 3.15},
    {0.8, -0.45, 3.15}, {0.45, -0.8, 3.15}, {0.0, -0.8, 3.15},
    {0.0, 0.0, 2.85}, {0.2, 0.0, 2.7}, {0.2, -0.112, 2.7},
    {0.112, -0.2, 2.7}, {0.0, -0.2, 2.7}, {-0.002, 0.0, 3.15},
    {-0.45, -0.8, 3.15}, {-0.8, -0.45, 3.15}, {-0.8, 0.0, 3.15},
    {-0.112, -0.2, 2.7}, {-0.2, -0.112, 2.7}, {-0.2, 0.0, 2.7},
    {0.0, 0.002, 3.15}, {-0.8, 0.45, 3.15}, {-0.45, 0.8, 3.15},
    {0.0, 0.8, 3.15}, {-0.2, 0.112, 2.7}, {-0.112, 0.2, 2.7},
    {0.0, 0.2, 2.7}, {0.45, 0.8, 3.15}, {0.8, 0.45, 3.15},
    {0.112, 0.2, 2.7}, {0.2, 0.112, 2.7}, {0.4, 0.0, 2.55},
    {0.4, -0.224, 2.55}, {0.224, -0.4, 2.55}, {0.0, -0.4, 2.55},
    {1.3, 0.0, 2.55}, {1.3, -0.728, 2.55}, {0.728, -1.3, 2.55},
    {0.0, -1.3, 2.55}, {1.3, 0.0, 2.4}, {1.3, -0.728, 2.4},
    {0.728, -1.3, 2.4}, {0.0, -1.3, 2.4}, {-0.224, -0.4, 2.55},
    {-0.4, -0.224, 2.55}, {-0.4, 0.0, 2.55}, {-0.728, -1.3, 2.55},
    {-1.3, -0.728, 2.55}, {-1.3, 0.0, 2.55}, {-0.728, -1.3, 2.4},
    {-1.3, -0.728, 2.4}, {-1.3, 0.0, 2.4}, {-0.4, 0.224, 2.55},
    {-0.224, 0.4, 2.55}, {0.0, 0.4, 2.55}, {-1.3, 0.728, 2.55},
    {-0.728, 1.3, 2.55}, {0.0, 1.3, 2.55}, {-1.3, 0.728, 2.4},
    {-0.728, 1.3, 2.4}, {0.0, 1.3, 2.4}, {0.224, 0.4, 2.55},
    {0.4, 0.224, 2.55}, {0.728, 1.3, 2.55}, {1.3, 0.728, 2.55},
    {0.728, 1.3, 2.4}, {1.3, 0.728, 2.4}, {0.0, 0.0, 0.0},
    {1.5, 0.0, 0.15}, {1.5, 0.84, 0.15}, {0.84, 1.5, 0.15},
    {0.0, 1.5, 0.15}, {1.5, 0.0, 0.075}, {1.5, 0.84, 0.075},
    {0.84, 1.5, 0.075}, {0.0, 1.5, 0.075}, {1.425, 0.0, 0.0},
    {1.425, 0.798, 0.0}, {0.798, 1.425, 0.0}, {0.0, 1.425, 0.0},
    {-0.84, 1.5, 0.15}, {-1.5, 0.84, 0.15}, {-1.5, 0.0, 0.15},
    {-0.84, 1.5, 0.075}, {-1.5, 0.84, 0.075}, {-1.5, 0.0, 0.075},
    {-0.798, 1.425, 0.0}, {-1.425, 0.798, 0.0}, {-1.425, 0.0, 0.0},
    {-1.5, -0.84, 0.15}, {-0.84, -1.5, 0.15}, {0.0, -1.5, 0.15},
    {-1.5, -0.84, 0.075}, {-0.84, -1.5, 0.075}, {0.0, -1.5, 0.075},
    {-1.425, -0.798, 0.0}, {-0.798, -1.425, 0.0}, {0.0, -1.425, 0.0},
    {0.84, -1.5, 0.15}, {1.5, -0.84, 0.15}, {0.84, -1.5, 0.075},
    {1.5, -0.84, 0.075}, {0.798, -1.425, 0.0}, {1.425, -0.798, 0.0},
};

static void bernstein(double t, double b[4], double db[4])
{
    double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    db[0] = -3.0 * s * s;
    db[1] = 3.0 * s * s - 6.0 * t * s;
    db[2] = 6.0 * t * s - 3.0 * t * t;
    db[3] = 3.0 * t * t;
}

/* The point at (u, v) of the patch (u along its rows of control points, v
 * along a row) and the partial derivatives there. */
static void patch_eval(const glint_vec3 c[16], double u, double v, glint_vec3 *p, glint_vec3 *pu, glint_vec3 *pv)
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bernstein(u, bu, dbu);
    bernstein(v, bv, dbv);
    glint_vec3 zero = glint__v3(0.0, 0.0, 0.0);
    *p = *pu = *pv = zero;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            glint_vec3 q = c[4 * i + j];
            *p = glint__v3_add(*p, glint__v3_scale(q, bu[i] * bv[j]));
            *pu = glint__v3_add(*pu, glint__v3_scale(q, dbu[i] * bv[j]));
            *pv = glint__v3_add(*pv, glint__v3_scale(q, bu[i] * dbv[j]));
        }
}

/* Outward unit normal: in Newell's data cross(dP/du, dP/dv) points into
 * the teapot on every patch. Where a patch edge shrinks to a point (the
 * lid's top, the bottom's centre) one derivative vanishes; the normal is
 * then taken a little inside the patch, where both exist. */
static glint_vec3 patch_normal(const glint_vec3 c[16], double u, double v)
{
    glint_vec3 p, pu, pv;
    patch_eval(c, u, v, &p, &pu, &pv);
    glint_vec3 n = glint__v3_cross(pv, pu);
    if (glint__v3_length(n) <= 1e-9 * glint__v3_length(pu) * glint__v3_length(pv) || !glint__v3_normalize(&n)) {
        const double h = 1e-4;
        patch_eval(c, u < 0.5 ? u + h : u - h, v < 0.5 ? v + h : v - h, &p, &pu, &pv);
        n = glint__v3_cross(pv, pu);
        if (!glint__v3_normalize(&n))
            n = glint__v3(0.0, 1.0, 0.0);
    }
    return n;
}

/* The welded vertex's normal: the mean of its copies' normals. Where
 * copies disagree by more than 60 degrees the position is a junction of
 * two surfaces (the handle's end touches the body at one point), not a
 * seam: the largest agreeing set wins, so that the body's normal there
 * is not bent towards the handle's. */
static glint_vec3 weld_normal(const glint_vec3 *normals, const uint32_t *copies, size_t count)
{
    const double agree = 0.5;
    size_t best = 0, best_votes = 0;
    for (size_t i = 0; i < count; i++) {
        size_t votes = 0;
        for (size_t j = 0; j < count; j++)
            votes += glint__v3_dot(normals[copies[i]], normals[copies[j]]) > agree;
        if (votes > best_votes) {
            best_votes = votes;
            best = i;
        }
    }
    glint_vec3 sum = glint__v3(0.0, 0.0, 0.0);
    for (size_t j = 0; j < count; j++)
        if (glint__v3_dot(normals[copies[best]], normals[copies[j]]) > agree)
            sum = glint__v3_add(sum, normals[copies[j]]);
    if (!glint__v3_normalize(&sum))
        sum = normals[copies[best]];
    return sum;
}

#define TEAPOT_PATCH_VERTICES ((size_t)(TEAPOT_STEPS + 1) * (TEAPOT_STEPS + 1))
#define TEAPOT_RAW_VERTICES (TEAPOT_PATCHES * TEAPOT_PATCH_VERTICES)

/* Every patch sampled on a (TEAPOT_STEPS + 1)^2 grid, y up; then the
 * copies of each position along the patches' shared edges welded into one
 * vertex, so that no crack can open between patches; centred on its box. */
static int build_teapot(glint_mesh *out)
{
    const size_t steps = TEAPOT_STEPS, side = TEAPOT_STEPS + 1, raw = TEAPOT_RAW_VERTICES;
    glint_vec3 *pos = malloc(raw * sizeof *pos);
    glint_vec3 *nrm = malloc(raw * sizeof *nrm);
    uint32_t *rep = malloc(raw * sizeof *rep);
    uint32_t *id = malloc(raw * sizeof *id);
    uint32_t *start = calloc(raw + 1, sizeof *start);
    uint32_t *copies = malloc(raw * sizeof *copies);
    uint32_t *table = malloc(TEAPOT_PATCH_VERTICES * sizeof *table);
    builder b = {0};
    int ok = pos && nrm && rep && id && start && copies && table;

    for (size_t k = 0; ok && k < TEAPOT_PATCHES; k++) {
        glint_vec3 c[16];
        for (int i = 0; i < 16; i++) {
            const double *q = teapot_points[teapot_patches[k][i] - 1];
            c[i] = glint__v3(q[0], q[2], -q[1]); /* z up to y up: a rotation about x */
        }
        for (size_t i = 0; i < side; i++)
            for (size_t j = 0; j < side; j++) {
                double u = (double)i / (double)steps, v = (double)j / (double)steps;
                glint_vec3 pu, pv;
                size_t at = k * TEAPOT_PATCH_VERTICES + i * side + j;
                patch_eval(c, u, v, &pos[at], &pu, &pv);
                nrm[at] = patch_normal(c, u, v);
            }
    }

    /* welding: copies within 1e-9 of each other (the data's units are about 1) */
    ok = ok && glint__group_vertices(pos, NULL, raw, 1e-9, rep);
    size_t welded = 0;
    for (size_t i = 0; ok && i < raw; i++)
        id[i] = rep[i] == i ? (uint32_t)welded++ : id[rep[i]];
    if (ok) { /* the copies of each welded vertex, listed together */
        for (size_t i = 0; i < raw; i++)
            start[id[i] + 1]++;
        for (size_t w = 0; w < welded; w++)
            start[w + 1] += start[w];
        uint32_t *cursor = rep; /* rep is spent once id[] holds the groups */
        for (size_t w = 0; w < welded; w++)
            cursor[w] = start[w];
        for (size_t i = 0; i < raw; i++)
            copies[cursor[id[i]]++] = (uint32_t)i;
    }
    ok = ok && builder_init(&b, welded, (size_t)TEAPOT_PATCHES * steps * steps * 2);
    if (ok) {
        for (size_t w = 0; w < welded; w++) {
            const uint32_t *mine = copies + start[w];
            size_t count = start[w + 1] - start[w];
            add_vertex(&b, pos[mine[0]], weld_normal(nrm, mine, count));
        }
        for (size_t k = 0; k < TEAPOT_PATCHES; k++) {
            for (size_t i = 0; i < TEAPOT_PATCH_VERTICES; i++)
                table[i] = id[k * TEAPOT_PATCH_VERTICES + i];
            add_grid(&b, table, steps, steps);
        }
        glint_vec3 lo = b.positions[0], hi = lo;
        for (size_t v = 1; v < b.vertex_count; v++) {
            glint_vec3 p = b.positions[v];
            lo = glint__v3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
            hi = glint__v3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
        }
        glint_vec3 mid = glint__v3_scale(glint__v3_add(lo, hi), 0.5);
        for (size_t v = 0; v < b.vertex_count; v++)
            b.positions[v] = glint__v3_sub(b.positions[v], mid);
        builder_finish(&b, out);
    }
    builder_free(&b);
    free(pos);
    free(nrm);
    free(rep);
    free(id);
    free(start);
    free(copies);
    free(table);
    return ok;
}

/* ---- the chart -------------------------------------------------------------------------- */

static const double chart_exponents[] = {1, 5, 10, 50, 100, 500, 1000};
#define CHART_SPHERES (sizeof chart_exponents / sizeof chart_exponents[0])

/* A row of unit spheres along x, one group each, labelled below. */
static int build_chart(glint_mesh *out)
{
    builder b;
    uint8_t *groups = malloc(CHART_SPHERES * SPHERE_TRIANGLES);
    if (!groups || !builder_init(&b, CHART_SPHERES * SPHERE_VERTICES, CHART_SPHERES * SPHERE_TRIANGLES)) {
        if (groups)
            builder_free(&b);
        free(groups);
        return 0;
    }
    glint_mesh_group group[CHART_SPHERES];
    for (size_t k = 0; k < CHART_SPHERES; k++) {
        double x = CHART_SPACING * ((double)k - 0.5 * (double)(CHART_SPHERES - 1));
        size_t first = b.triangle_count;
        if (!add_sphere(&b, glint__v3(x, 0.0, 0.0), 1.0, SPHERE_SEGMENTS, SPHERE_RINGS)) {
            builder_free(&b);
            free(groups);
            return 0;
        }
        memset(groups + first, (int)k, b.triangle_count - first);
        memset(&group[k], 0, sizeof group[k]);
        group[k].n = chart_exponents[k];
        snprintf(group[k].label, sizeof group[k].label, "n = %g", chart_exponents[k]);
        group[k].label_at = glint__v3(x, -1.15, 0.0);
    }
    builder_finish(&b, out);
    out->groups = groups;
    memcpy(out->group, group, sizeof group);
    out->group_count = CHART_SPHERES;
    out->closed = 1; /* closed spheres */
    return 1;
}

/* ---- the table ------------------------------------------------------------------------------ */

/* Each scene, and whether its groups carry labels (1) */
#define GLINT__SCENES(X) X(sphere, 0) X(torus, 0) X(teapot, 0) X(chart, 1)

typedef int (*scene_builder)(glint_mesh *out);

static const struct {
    const char *name;
    scene_builder build;
    int labelled;
} scenes[] = {
#define GLINT__SCENE_ENTRY(s, labelled) {#s, build_##s, labelled},
    GLINT__SCENES(GLINT__SCENE_ENTRY)
#undef GLINT__SCENE_ENTRY
};

#define GLINT__SCENE_NAME(s, labelled) ", " #s
static const char scene_names[] = GLINT__SCENES(GLINT__SCENE_NAME);
#undef GLINT__SCENE_NAME

const char *glint_scene_names(void)
{
    return scene_names + 2; /* past the first ", " */
}

int glint_scene_exists(const char *name)
{
    for (size_t i = 0; name && i < sizeof scenes / sizeof scenes[0]; i++)
        if (strcmp(name, scenes[i].name) == 0)
            return 1;
    return 0;
}

int glint_scene_labelled(const char *name)
{
    for (size_t i = 0; name && i < sizeof scenes / sizeof scenes[0]; i++)
        if (strcmp(name, scenes[i].name) == 0)
            return scenes[i].labelled;
    return 0;
}

glint_result glint_scene_build(const char *name, glint_mesh *out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_scene_build: out is NULL");
    memset(out, 0, sizeof *out);
    if (!name)
        return glint__fail(err, GLINT_ERR_INVALID, "no scene name (valid: %s)", glint_scene_names());
    for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++)
        if (strcmp(name, scenes[i].name) == 0) {
            if (!scenes[i].build(out))
                return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot build scene '%s': out of memory", name);
            return GLINT_OK;
        }
    return glint__fail(err, GLINT_ERR_INVALID, "unknown scene '%s' (valid: %s)", name, glint_scene_names());
}
