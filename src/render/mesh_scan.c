/* The pre-scan of the mesh formats that carry counts (PLY, OFF, STL,
 * binary glTF): a file whose header promises more than its bytes hold is refused
 * before assimp believes it and reserves memory for the promise; and what
 * is known to crash assimp's readers (OBJ, glTF) is refused too. Each scan
 * walks the file once, in time linear in its size, and allocates nothing. */
#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../common/error.h"
#include "mesh_internal.h"

static int has_extension(const char *name, const char *ext)
{
    size_t a = strlen(name), b = strlen(ext);
    return a > b && name[a - b - 1] == '.' && strcasecmp(name + a - b, ext) == 0;
}

/* ---- a cursor over the bytes ---------------------------------------------------- */

typedef struct cursor {
    const unsigned char *at, *end;
} cursor;

static int is_space(unsigned char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/* The next whitespace-separated word on the current line (not past '\n');
 * 0 at the end of the line. */
static int line_word(cursor *c, const unsigned char **word, size_t *len)
{
    while (c->at < c->end && *c->at != '\n' && is_space(*c->at))
        c->at++;
    if (c->at == c->end || *c->at == '\n')
        return 0;
    *word = c->at;
    while (c->at < c->end && !is_space(*c->at))
        c->at++;
    *len = (size_t)(c->at - *word);
    return 1;
}

static void next_line(cursor *c)
{
    while (c->at < c->end && *c->at != '\n')
        c->at++;
    if (c->at < c->end)
        c->at++;
}

static int word_is(const unsigned char *word, size_t len, const char *s)
{
    return len == strlen(s) && memcmp(word, s, len) == 0;
}

/* A count: decimal digits only, at most 2^63. 0 when it is not one. */
static int word_count(const unsigned char *word, size_t len, unsigned long long *out)
{
    if (len == 0 || len > 19)
        return 0;
    unsigned long long v = 0;
    for (size_t i = 0; i < len; i++) {
        if (!isdigit(word[i]))
            return 0;
        v = 10 * v + (unsigned long long)(word[i] - '0');
    }
    *out = v;
    return 1;
}

/* The next word anywhere (across lines); 0 at the end of the bytes. */
static int any_word(cursor *c, const unsigned char **word, size_t *len)
{
    while (c->at < c->end && is_space(*c->at))
        c->at++;
    if (c->at == c->end)
        return 0;
    *word = c->at;
    while (c->at < c->end && !is_space(*c->at))
        c->at++;
    *len = (size_t)(c->at - *word);
    return 1;
}

static void add_triangles(unsigned long long corners, unsigned long long *triangles)
{
    if (corners >= 3)
        *triangles += corners - 2;
}

/* ---- PLY -------------------------------------------------------------------------- */

enum { PLY_MAX_ELEMENTS = 64, PLY_MAX_PROPERTIES = 64 };

typedef struct ply_property {
    int size;       /* bytes of the value (binary) */
    int count_size; /* list: bytes of its count; 0: a scalar */
    int integer;    /* the values are whole numbers */
    char name[32];
} ply_property;

typedef struct ply_element {
    char name[32];
    unsigned long long count;
    ply_property property[PLY_MAX_PROPERTIES];
    int property_count;
    int is_face;
    int first_list; /* the index of its first list property; -1: none */
} ply_element;

static int ply_type_size(const unsigned char *word, size_t len)
{
    static const struct {
        const char *name;
        int size;
    } types[] = {{"char", 1},  {"int8", 1},   {"uchar", 1},  {"uint8", 1},   {"short", 2},
                 {"int16", 2}, {"ushort", 2}, {"uint16", 2}, {"int", 4},     {"int32", 4},
                 {"uint", 4},  {"uint32", 4}, {"float", 4},  {"float32", 4}, {"double", 8},
                 {"float64", 8}};
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (word_is(word, len, types[i].name))
            return types[i].size;
    return 0;
}

static unsigned long long read_unsigned(const unsigned char *p, int size, int big_endian)
{
    unsigned long long v = 0;
    for (int i = 0; i < size; i++)
        v |= (unsigned long long)p[big_endian ? size - 1 - i : i] << (8 * i);
    return v;
}

static glint_result ply_fail(const char *name, glint_error *err, const char *what)
{
    return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is not a PLY file glint reads: %s", name, what);
}

static glint_result ply_short(const char *name, const ply_element *e, unsigned long long held, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s' declares %llu %s elements but holds %llu (its counts do not match its content)",
                       name, e->count, e->name, held);
}

static glint_result ply_short_line(const char *name, const ply_element *e, unsigned long long k, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s': line %llu of the %s elements holds fewer values than its properties (an element"
                       " a line)",
                       name, k + 1, e->name);
}

static glint_result scan_ply_with(const char *name, const unsigned char *data, size_t size, ply_element *elements,
                                  unsigned long long *triangles, glint_error *err);

static glint_result scan_ply(const char *name, const unsigned char *data, size_t size,
                             unsigned long long *triangles, glint_error *err)
{
    ply_element *elements = malloc(PLY_MAX_ELEMENTS * sizeof *elements);
    if (!elements)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot import '%s': out of memory", name);
    glint_result r = scan_ply_with(name, data, size, elements, triangles, err);
    free(elements);
    return r;
}

static glint_result scan_ply_with(const char *name, const unsigned char *data, size_t size, ply_element *elements,
                                  unsigned long long *triangles, glint_error *err)
{
    cursor c = {data, data + size};
    const unsigned char *w;
    size_t len;
    int format = -1; /* 0 ascii, 1 binary little-endian, 2 big-endian */
    int count = 0, ended = 0;
    /* the header: printable text in lines (a vertical tab in "end_header"
     * made assimp loop forever) */
    for (const unsigned char *p = data; p < c.end; p++) {
        if (*p == '\n' && p - data >= 10 && memcmp(p - 10, "end_header", 10) == 0)
            break;
        if (*p == '\n' && p - data >= 11 && memcmp(p - 11, "end_header\r", 11) == 0)
            break;
        if (!((*p >= 0x20 && *p < 0x7f) || *p == '\t' || *p == '\r' || *p == '\n'))
            return ply_fail(name, err, "a header that is not plain text");
    }
    next_line(&c); /* "ply" */
    while (c.at < c.end && !ended) {
        if (!line_word(&c, &w, &len)) {
            next_line(&c);
            continue;
        }
        if (word_is(w, len, "format")) {
            if (!line_word(&c, &w, &len))
                return ply_fail(name, err, "a format line without a format");
            const unsigned char *version;
            size_t version_len;
            cursor rest = c;
            if (!line_word(&rest, &version, &version_len) || !word_is(version, version_len, "1.0") ||
                line_word(&rest, &version, &version_len))
                return ply_fail(name, err, "a format line that is not 'format FORMAT 1.0'");
            if (word_is(w, len, "ascii"))
                format = 0;
            else if (word_is(w, len, "binary_little_endian"))
                format = 1;
            else if (word_is(w, len, "binary_big_endian"))
                format = 2;
            else
                return ply_fail(name, err, "an unknown format");
        } else if (word_is(w, len, "element")) {
            if (count == PLY_MAX_ELEMENTS)
                return ply_fail(name, err, "more than 64 elements");
            ply_element *e = &elements[count++];
            memset(e, 0, sizeof *e);
            if (!line_word(&c, &w, &len))
                return ply_fail(name, err, "an element without a name");
            size_t n = len < sizeof e->name - 1 ? len : sizeof e->name - 1;
            memcpy(e->name, w, n);
            e->name[n] = '\0';
            e->is_face = word_is(w, len, "face");
            e->first_list = -1;
            for (int i = 0; i + 1 < count; i++)
                if (strcmp(elements[i].name, e->name) == 0) /* assimp writes the second into the first's room */
                    return ply_fail(name, err, "two elements of one name");
            if (!line_word(&c, &w, &len) || !word_count(w, len, &e->count))
                return ply_fail(name, err, "an element without a count");
        } else if (word_is(w, len, "property")) {
            if (count == 0)
                return ply_fail(name, err, "a property before any element");
            ply_element *e = &elements[count - 1];
            if (e->property_count == PLY_MAX_PROPERTIES)
                return ply_fail(name, err, "more than 64 properties in an element");
            ply_property *p = &e->property[e->property_count++];
            if (!line_word(&c, &w, &len))
                return ply_fail(name, err, "a property without a type");
            if (word_is(w, len, "list")) {
                if (e->first_list < 0)
                    e->first_list = e->property_count - 1;
                if (!line_word(&c, &w, &len) || !(p->count_size = ply_type_size(w, len)) ||
                    !line_word(&c, &w, &len) || !(p->size = ply_type_size(w, len)))
                    return ply_fail(name, err, "a list property of an unknown type");
                p->integer = !word_is(w, len, "float") && !word_is(w, len, "float32") &&
                             !word_is(w, len, "double") && !word_is(w, len, "float64");
            } else if (!(p->size = ply_type_size(w, len))) {
                return ply_fail(name, err, "a property of an unknown type");
            }
            if (!line_word(&c, &w, &len))
                return ply_fail(name, err, "a property without a name");
            size_t n = len < sizeof p->name - 1 ? len : sizeof p->name - 1;
            memcpy(p->name, w, n);
            p->name[n] = '\0';
            if (line_word(&c, &w, &len))
                return ply_fail(name, err, "a property line with more than a type and a name");
        } else if (word_is(w, len, "end_header")) {
            if (line_word(&c, &w, &len))
                return ply_fail(name, err, "more on the end_header line");
            ended = 1;
        } else if (!word_is(w, len, "comment") && !word_is(w, len, "obj_info")) {
            return ply_fail(name, err, "an unknown header line");
        }
        next_line(&c);
    }
    if (!ended)
        return ply_fail(name, err, "no end_header line");
    if (format < 0)
        return ply_fail(name, err, "no format line");
    /* the layout glint documents (assimp 5.2's reader corrupts its heap
     * on some others): vertices with scalar x, y and z, faces with a list
     * of whole-number vertex_indices (or vertex_index) first */
    /* an ASCII body is plain text whose lines end in "\n" or "\r\n" (assimp
     * breaks lines at a lone "\r" too, and then read a run of digits after
     * one as a list count of 15 GB) */
    for (const unsigned char *p = c.at; format == 0 && p < c.end; p++)
        if (!((*p >= 0x20 && *p < 0x7f) || *p == '\t' || *p == '\n' || (*p == '\r' && p + 1 < c.end && p[1] == '\n')))
            return ply_fail(name, err, "an ASCII body that is not plain text in lines");
    int has_vertex = 0, has_face = 0;
    for (int i = 0; i < count; i++) {
        const ply_element *e = &elements[i];
        has_vertex |= strcmp(e->name, "vertex") == 0;
        has_face |= e->is_face;
        if (strcmp(e->name, "vertex") == 0) {
            static const char *const axes[3] = {"x", "y", "z"};
            int xyz = 0;
            for (int j = 0; j < e->property_count; j++)
                for (int k = 0; k < 3; k++)
                    if (!e->property[j].count_size && strcmp(e->property[j].name, axes[k]) == 0)
                        xyz |= 1 << k;
            if (xyz != 7)
                return ply_fail(name, err, "a vertex element without scalar x, y and z");
        } else if (e->is_face) {
            const ply_property *p = e->first_list >= 0 ? &e->property[e->first_list] : NULL;
            if (!p || !p->integer ||
                (strcmp(p->name, "vertex_indices") != 0 && strcmp(p->name, "vertex_index") != 0))
                return ply_fail(name, err, "a face element whose first list is not whole-number vertex_indices");
        }
    }
    if (!has_vertex || !has_face)
        return ply_fail(name, err, "no vertex or no face element");

    /* The body, element by element: each instance of an element with
     * properties takes at least one byte (binary) or one line (ASCII), so
     * the walk is linear in the size whatever the counts say. */
    for (int i = 0; i < count; i++) {
        ply_element *e = &elements[i];
        if (e->count > 0 && e->property_count == 0)
            return glint__fail(err, GLINT_ERR_INVALID,
                               "mesh file '%s' declares %llu %s elements with no properties", name, e->count,
                               e->name);
        for (unsigned long long k = 0; k < e->count; k++) {
            if (format == 0) { /* ASCII: an instance a line, as assimp reads it */
                /* empty lines are skipped (by assimp too); a line of
                 * nothing but blanks is not (assimp takes it for an
                 * instance and shifts the rest: refused) */
                for (;;) {
                    const unsigned char *p = c.at;
                    while (p < c.end && *p != '\n' && is_space(*p))
                        p++;
                    if (p < c.end && *p != '\n')
                        break; /* a line with a word */
                    if (p > c.at && !(p == c.at + 1 && *c.at == '\r') && p < c.end)
                        return glint__fail(err, GLINT_ERR_INVALID,
                                           "mesh file '%s': a line of only blanks where %s element %llu should be",
                                           name, e->name, k);
                    if (p == c.end) {
                        c.at = p;
                        break;
                    }
                    c.at = p + 1;
                }
                if (c.at == c.end)
                    return ply_short(name, e, k, err);
            }
            for (int j = 0; j < e->property_count; j++) {
                const ply_property *p = &e->property[j];
                unsigned long long items = 1;
                if (format == 0) {
                    if (!line_word(&c, &w, &len))
                        return ply_short_line(name, e, k, err);
                    if (p->count_size) {
                        if (!word_count(w, len, &items))
                            return glint__fail(err, GLINT_ERR_INVALID,
                                               "mesh file '%s': %s element %llu has a list count that is not a "
                                               "count",
                                               name, e->name, k);
                        if (p->count_size < 8 && items >> (8 * p->count_size) != 0)
                            return glint__fail(err, GLINT_ERR_INVALID,
                                               "mesh file '%s': %s element %llu has a list count of %llu, more "
                                               "than its %d-byte type holds",
                                               name, e->name, k, items, p->count_size);
                        for (unsigned long long m = 0; m < items; m++)
                            if (!line_word(&c, &w, &len))
                                return ply_short_line(name, e, k, err);
                    }
                } else {
                    if (p->count_size) {
                        if ((size_t)(c.end - c.at) < (size_t)p->count_size)
                            return ply_short(name, e, k, err);
                        items = read_unsigned(c.at, p->count_size, format == 2);
                        c.at += p->count_size;
                    }
                    if (items > (unsigned long long)(c.end - c.at) / (unsigned long long)p->size)
                        return ply_short(name, e, k, err);
                    c.at += items * (unsigned long long)p->size;
                }
                if (e->is_face && j == e->first_list)
                    add_triangles(items, triangles);
            }
            if (format == 0)
                next_line(&c);
        }
    }
    return GLINT_OK;
}

/* ---- OFF ------------------------------------------------------------------------- */

/* The next line that holds a word and is not a comment; 0 at the end. */
static int content_line(cursor *c)
{
    for (;;) {
        const unsigned char *w;
        size_t len;
        cursor look = *c;
        if (look.at == look.end)
            return 0;
        if (line_word(&look, &w, &len) && w[0] != '#')
            return 1;
        next_line(c);
    }
}

static glint_result off_short(const char *name, unsigned long long vertices, unsigned long long faces,
                              const char *what, unsigned long long held, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s' declares %llu vertices and %llu faces but holds %llu %s (its counts do not "
                       "match its content)",
                       name, vertices, faces, held, what);
}

static glint_result scan_off(const char *name, const unsigned char *data, size_t size,
                             unsigned long long *triangles, glint_error *err)
{
    cursor c = {data, data + size};
    const unsigned char *w;
    size_t len;
    unsigned long long n[2] = {0, 0};
    int got = 0;
    /* the header word (OFF, COFF, NOFF, ...), then the counts, on its line
     * or the next ones */
    if (!content_line(&c) || !line_word(&c, &w, &len))
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is an OFF file without counts", name);
    if (len >= 3 && memcmp(w + len - 3, "OFF", 3) == 0) {
        if (!line_word(&c, &w, &len)) {
            next_line(&c);
            if (!content_line(&c) || !line_word(&c, &w, &len))
                return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is an OFF file without counts", name);
        }
    }
    for (;;) {
        if (!word_count(w, len, &n[got]))
            return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': the OFF counts are not counts", name);
        if (++got == 2 || !line_word(&c, &w, &len))
            break;
    }
    if (got < 2)
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is an OFF file without a face count", name);
    next_line(&c);
    /* a line a vertex, a line a face: "K i1 ... iK" */
    for (unsigned long long v = 0; v < n[0]; v++) {
        if (!content_line(&c))
            return off_short(name, n[0], n[1], "vertices", v, err);
        next_line(&c);
    }
    for (unsigned long long f = 0; f < n[1]; f++) {
        unsigned long long k;
        if (!content_line(&c))
            return off_short(name, n[0], n[1], "faces", f, err);
        if (!line_word(&c, &w, &len) || !word_count(w, len, &k))
            return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': face %llu has no corner count", name, f);
        for (unsigned long long i = 0; i < k; i++)
            if (!line_word(&c, &w, &len))
                return glint__fail(err, GLINT_ERR_INVALID,
                                   "mesh file '%s': face %llu declares %llu corners but holds %llu", name, f, k, i);
        add_triangles(k, triangles);
        next_line(&c);
    }
    return GLINT_OK;
}

/* ---- STL ------------------------------------------------------------------------- */

static int contains(const unsigned char *text, size_t len, const char *word)
{
    size_t w = strlen(word);
    for (size_t i = 0; i + w <= len; i++)
        if (memcmp(text + i, word, w) == 0)
            return 1;
    return 0;
}

static int next_is(cursor *c, const char *word)
{
    const unsigned char *w;
    size_t len;
    return any_word(c, &w, &len) && word_is(w, len, word);
}

static int skip_words(cursor *c, int n)
{
    const unsigned char *w;
    size_t len;
    for (int i = 0; i < n; i++)
        if (!any_word(c, &w, &len))
            return 0;
    return 1;
}

/* Text STL, word by word: solids of facets, each "facet normal X Y Z outer
 * loop" and three "vertex X Y Z", then "endloop endfacet" (assimp leaks
 * what it read of a facet it cannot finish). */
static glint_result scan_stl_text(const char *name, const unsigned char *data, size_t size,
                                  unsigned long long *triangles, glint_error *err)
{
    cursor c = {data, data + size};
    const unsigned char *w;
    size_t len;
    unsigned long long facets = 0;
    while (any_word(&c, &w, &len)) {
        if (!word_is(w, len, "solid"))
            return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': text STL expects 'solid' after facet %llu",
                               name, facets);
        next_line(&c); /* the solid's name */
        for (;;) {
            if (!any_word(&c, &w, &len))
                return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': text STL without 'endsolid'", name);
            if (word_is(w, len, "endsolid")) {
                next_line(&c);
                break;
            }
            int ok = word_is(w, len, "facet") && next_is(&c, "normal") && skip_words(&c, 3) && next_is(&c, "outer") &&
                     next_is(&c, "loop");
            for (int k = 0; ok && k < 3; k++)
                ok = next_is(&c, "vertex") && skip_words(&c, 3);
            ok = ok && next_is(&c, "endloop") && next_is(&c, "endfacet");
            if (!ok)
                return glint__fail(err, GLINT_ERR_INVALID,
                                   "mesh file '%s': text STL facet %llu is not 'facet normal X Y Z outer loop', three"
                                   " 'vertex X Y Z', 'endloop endfacet'",
                                   name, facets + 1);
            facets++;
        }
    }
    *triangles = facets;
    return GLINT_OK;
}

/* Binary STL is 84 bytes and 50 a facet, exactly; text STL begins with
 * "solid" and ends with "endsolid" (cut short, assimp reads it in part or,
 * cut inside a facet, refuses it while leaking what it had read). Binary
 * STL may also begin with "solid": it is told apart by its size. */
static glint_result scan_stl(const char *name, const unsigned char *data, size_t size,
                             unsigned long long *triangles, glint_error *err)
{
    unsigned long long facets = 0;
    if (size >= 84) {
        facets = read_unsigned(data + 80, 4, 0);
        if (size == 84 + 50 * facets) {
            *triangles = facets;
            return GLINT_OK;
        }
    }
    size_t start = 0;
    while (start < size && start < 84 && is_space(data[start]))
        start++;
    if (size - start >= 5 && memcmp(data + start, "solid", 5) == 0) {
        size_t tail = size > 4096 ? 4096 : size;
        if (!contains(data + size - tail, tail, "endsolid"))
            return glint__fail(err, GLINT_ERR_INVALID,
                               "mesh file '%s' is an STL cut short (not 84 bytes and 50 a facet as binary STL,"
                               " no 'endsolid' as text)",
                               name);
        return scan_stl_text(name, data, size, triangles, err);
    }
    if (size < 84)
        return glint__fail(err, GLINT_ERR_INVALID,
                           "mesh file '%s' is an STL of %zu bytes: neither text ('solid') nor binary (84 bytes and"
                           " 50 a facet)",
                           name, size);
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s' is a binary STL that declares %llu facets (%llu bytes) but holds %zu bytes"
                       " (its counts do not match its content)",
                       name, facets, 84 + 50 * facets, size);
}

/* ---- GLB ------------------------------------------------------------------------ */

static glint_result glb_short(const char *name, const char *what, unsigned long long declared, size_t held,
                              glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s' is a binary glTF whose %s declares %llu bytes but holds %zu (its counts do not"
                       " match its content)",
                       name, what, declared, held);
}

/* "glTF", a version, the total length (the file's, exactly), then chunks
 * of a length, a type and that many bytes (version 2), or one content
 * length (version 1). */
static glint_result scan_glb(const char *name, const unsigned char *data, size_t size, glint_error *err)
{
    if (size < 12 || memcmp(data, "glTF", 4) != 0)
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is not a binary glTF (no 'glTF' header)", name);
    unsigned long long version = read_unsigned(data + 4, 4, 0), length = read_unsigned(data + 8, 4, 0);
    if (length != size)
        return glb_short(name, "header", length, size, err);
    if (version == 1) {
        if (size < 20)
            return glb_short(name, "header", 20, size, err);
        unsigned long long content = read_unsigned(data + 12, 4, 0);
        if (content > size - 20)
            return glb_short(name, "content", content, size - 20, err);
        return GLINT_OK;
    }
    size_t at = 12;
    while (at < size) {
        if (size - at < 8)
            return glb_short(name, "chunk header", 8, size - at, err);
        unsigned long long chunk = read_unsigned(data + at, 4, 0);
        if (chunk > size - at - 8)
            return glb_short(name, "chunk", chunk, size - at - 8, err);
        at += 8 + (size_t)chunk;
    }
    return GLINT_OK;
}

/* ---- OBJ ------------------------------------------------------------------------- */

/* OBJ carries no counts, but assimp's OBJ reader crashes on a material
 * library named like a URI ("mtllib a://": a read past its buffer), also
 * when the name hides behind bytes its parser skips. So: an OBJ is text
 * (no control byte but whitespace), and a line where "mtllib" is followed
 * by "://" is refused, wherever they stand on it (such a name is no file in
 * the mesh's folder anyway). Linear in the file's size. */
static const unsigned char *find_in(const unsigned char *from, const unsigned char *end, const char *word)
{
    size_t w = strlen(word);
    for (const unsigned char *p = from; p + w <= end; p++)
        if (*p == (unsigned char)word[0] && memcmp(p, word, w) == 0)
            return p;
    return NULL;
}

static glint_result scan_obj(const char *name, const unsigned char *data, size_t size, glint_error *err)
{
    const unsigned char *end = data + size;
    for (const unsigned char *p = data; p < end; p++)
        if ((*p < 0x20 && !is_space(*p)) || *p == 0x7f)
            return glint__fail(err, GLINT_ERR_INVALID,
                               "mesh file '%s' is not OBJ text: it holds the control byte 0x%02x at offset %zu",
                               name, *p, (size_t)(p - data));
    for (const unsigned char *line = data; line < end;) {
        const unsigned char *eol = memchr(line, '\n', (size_t)(end - line));
        if (!eol)
            eol = end;
        const unsigned char *lib = find_in(line, eol, "mtllib");
        const unsigned char *uri = lib ? find_in(lib + 6, eol, "://") : NULL;
        if (uri) {
            char shown[65]; /* what follows "mtllib", its first 64 bytes (unprintable ones as '?') */
            const unsigned char *from = lib + 6;
            while (from < eol && is_space(*from))
                from++;
            size_t n = (size_t)(eol - from) < 64 ? (size_t)(eol - from) : 64;
            for (size_t k = 0; k < n; k++)
                shown[k] = from[k] >= 0x20 && from[k] < 0x7f ? (char)from[k] : '?';
            while (n > 0 && is_space((unsigned char)shown[n - 1]))
                n--;
            shown[n] = '\0';
            return glint__fail(err, GLINT_ERR_INVALID,
                               "mesh file '%s' names the material library '%s', a URI: its side files must be "
                               "files in its own folder",
                               name, shown);
        }
        line = eol + 1;
    }
    return GLINT_OK;
}

/* ---- which ------------------------------------------------------------------------ */

static int starts_with_word(const unsigned char *data, size_t size, const char *word)
{
    size_t w = strlen(word);
    return size >= w && memcmp(data, word, w) == 0 && (size == w || is_space(data[w]));
}

glint_result glint__mesh_prescan(const char *name, const unsigned char *data, size_t size,
                                 unsigned long long *triangles, glint_error *err)
{
    *triangles = 0;
    /* by content as assimp also reads by content, and by extension */
    if (starts_with_word(data, size, "ply") || has_extension(name, "ply"))
        return starts_with_word(data, size, "ply") ? scan_ply(name, data, size, triangles, err)
                                                   : ply_fail(name, err, "it does not begin with 'ply'");
    if (has_extension(name, "off") || starts_with_word(data, size, "OFF") || starts_with_word(data, size, "COFF") ||
        starts_with_word(data, size, "NOFF"))
        return scan_off(name, data, size, triangles, err);
    if (has_extension(name, "gltf")) {
        /* JSON, so that assimp does not try its other readers on it when
         * its glTF reader declines (one of them reads past its buffer) */
        size_t i = size >= 3 && memcmp(data, "\xef\xbb\xbf", 3) == 0 ? 3 : 0;
        while (i < size && is_space(data[i]))
            i++;
        if (i == size || data[i] != '{')
            return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is not glTF (JSON that begins with '{')", name);
        return GLINT_OK;
    }
    if (has_extension(name, "glb") || (size >= 4 && memcmp(data, "glTF", 4) == 0))
        return scan_glb(name, data, size, err);
    if (has_extension(name, "stl"))
        return scan_stl(name, data, size, triangles, err);
    if (has_extension(name, "obj"))
        return scan_obj(name, data, size, err);
    return GLINT_OK;
}
