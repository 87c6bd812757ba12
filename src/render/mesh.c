/* Meshes from files (assimp's C API) under limits. The grouping by
 * position, smooth normals, bounds and glint_mesh_free are in
 * mesh_common.c, which needs no assimp. */
#define _XOPEN_SOURCE 700 /* realpath, fstat, fork, setrlimit */

#include <assimp/cfileio.h>
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../common/error.h"
#include "../common/fd.h"
#include "mesh_internal.h"
#include "render.h"

/* ---- import ------------------------------------------------------------------- */

/* STL stores one normal per facet, not per vertex: its triangles are
 * shaded smooth like those of a file without normals. assimp chooses the
 * reader by the extension too. */
static int is_stl(const char *path)
{
    size_t len = strlen(path);
    if (len < 4 || path[len - 4] != '.')
        return 0;
    return tolower((unsigned char)path[len - 3]) == 's' && tolower((unsigned char)path[len - 2]) == 't' &&
           tolower((unsigned char)path[len - 1]) == 'l';
}

static glint_result not_finite(const char *path, glint_vec3 q, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has a coordinate that is not finite (%g %g %g)", path,
                       q.x, q.y, q.z);
}

static int is_triangle_mesh(const struct aiMesh *m)
{
    return (m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) != 0 && m->mNumFaces > 0;
}

static glint_result too_many_triangles(const char *path, unsigned long long count, size_t max, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_INVALID,
                       "mesh file '%s' has %llu triangles, more than the limit of %zu (--max-triangles)", path, count,
                       max);
}

static glint_result out_of_memory(const char *path, glint_error *err)
{
    return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot import '%s': out of memory", path);
}

/* Vertices with the same position and normal become one (the readers give
 * one per face corner, or one per corner and texture coordinate), in the
 * order of their first use. Done here rather than by assimp's
 * aiProcess_JoinIdenticalVertices, which folds a NaN vertex into another. */
static glint_result join_identical(glint_vec3 *positions, glint_vec3 *normals, unsigned char *needs_normal,
                                   size_t *vertex_count, uint32_t *indices, size_t triangle_count, const char *path,
                                   glint_error *err)
{
    size_t nv = *vertex_count, joined = 0;
    uint32_t *rep = malloc(nv * sizeof *rep);
    if (!rep || !glint__group_vertices(positions, normals, nv, 0.0, rep)) {
        free(rep);
        return out_of_memory(path, err);
    }
    /* rep[v] <= v: new numbers never pass old ones, so the move is in place */
    for (size_t v = 0; v < nv; v++) {
        if (rep[v] == v) {
            positions[joined] = positions[v];
            normals[joined] = normals[v];
            needs_normal[joined] = needs_normal[v];
            rep[v] = (uint32_t)joined++;
        } else {
            rep[v] = rep[rep[v]];
        }
    }
    for (size_t i = 0; i < 3 * triangle_count; i++)
        indices[i] = rep[indices[i]];
    free(rep);
    *vertex_count = joined;
    return GLINT_OK;
}

/* Smooth normals where the file has none, or a zero or non-finite one. */
static glint_result fill_normals(const glint_vec3 *positions, glint_vec3 *normals, const unsigned char *needs_normal,
                                 size_t nv, const uint32_t *indices, size_t nt, const char *path, glint_error *err)
{
    uint32_t *rep = malloc(nv * sizeof *rep);
    glint_vec3 *smooth = malloc(nv * sizeof *smooth);
    glint_result r = GLINT_OK;
    if (!rep || !smooth || !glint__group_vertices(positions, NULL, nv, 0.0, rep) ||
        !glint__smooth_normals(positions, nv, indices, nt, rep, smooth))
        r = out_of_memory(path, err);
    else
        for (size_t v = 0; v < nv; v++)
            if (needs_normal[v])
                normals[v] = smooth[v];
    free(rep);
    free(smooth);
    return r;
}

/* Every triangle mesh of the scene in one: vertices that a triangle uses,
 * in the order of first use; file normals where they are usable, else
 * smooth ones from the faces. */
static glint_result merge_meshes(const struct aiScene *scene, const char *path, size_t max_triangles, glint_mesh *out,
                                 glint_error *err)
{
    size_t vertex_total = 0, triangle_total = 0, largest = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!is_triangle_mesh(mesh))
            continue;
        for (unsigned f = 0; f < mesh->mNumFaces; f++)
            triangle_total += mesh->mFaces[f].mNumIndices == 3;
        vertex_total += mesh->mNumVertices;
        if (mesh->mNumVertices > largest)
            largest = mesh->mNumVertices;
    }
    if (triangle_total == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has no triangles", path);
    if (triangle_total > max_triangles)
        return too_many_triangles(path, triangle_total, max_triangles, err);
    if (vertex_total > UINT32_MAX || triangle_total > SIZE_MAX / 3 / sizeof(uint32_t))
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' has too many vertices (%zu)", path, vertex_total);

    glint_vec3 *positions = malloc(vertex_total * sizeof *positions);
    glint_vec3 *normals = malloc(vertex_total * sizeof *normals);
    unsigned char *needs_normal = malloc(vertex_total);
    uint32_t *indices = malloc(3 * triangle_total * sizeof *indices);
    uint32_t *remap = malloc(largest * sizeof *remap);
    if (!positions || !normals || !needs_normal || !indices || !remap) {
        free(positions);
        free(normals);
        free(needs_normal);
        free(indices);
        free(remap);
        return out_of_memory(path, err);
    }

    size_t nv = 0, nt = 0, missing = 0;
    glint_result r = GLINT_OK;
    for (unsigned m = 0; m < scene->mNumMeshes && r == GLINT_OK; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!is_triangle_mesh(mesh))
            continue;
        for (unsigned v = 0; v < mesh->mNumVertices; v++)
            remap[v] = UINT32_MAX;
        for (unsigned f = 0; f < mesh->mNumFaces && r == GLINT_OK; f++) {
            const struct aiFace *face = &mesh->mFaces[f];
            if (face->mNumIndices != 3)
                continue;
            for (int k = 0; k < 3; k++) {
                unsigned v = face->mIndices[k];
                if (v >= mesh->mNumVertices) {
                    r = glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': a face refers to vertex %u of %u",
                                    path, v, mesh->mNumVertices);
                    break;
                }
                if (remap[v] == UINT32_MAX) {
                    const struct aiVector3D *p = &mesh->mVertices[v];
                    glint_vec3 q = glint__v3(p->x, p->y, p->z);
                    if (!glint__v3_finite(q)) {
                        r = not_finite(path, q, err);
                        break;
                    }
                    glint_vec3 n = glint__v3(0.0, 0.0, 0.0);
                    if (mesh->mNormals)
                        n = glint__v3(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
                    needs_normal[nv] = !glint__v3_normalize(&n);
                    if (needs_normal[nv])
                        n = glint__v3(0.0, 0.0, 0.0); /* a NaN would not sort */
                    missing += needs_normal[nv];
                    remap[v] = (uint32_t)nv;
                    positions[nv] = q;
                    normals[nv] = n;
                    nv++;
                }
                indices[3 * nt + (size_t)k] = remap[v];
            }
            nt++;
        }
    }
    free(remap);

    if (r == GLINT_OK)
        r = join_identical(positions, normals, needs_normal, &nv, indices, nt, path, err);
    if (r == GLINT_OK && missing > 0)
        r = fill_normals(positions, normals, needs_normal, nv, indices, nt, path, err);
    free(needs_normal);
    if (r != GLINT_OK) {
        free(positions);
        free(normals);
        free(indices);
        return r;
    }
    out->positions = positions;
    out->normals = normals;
    out->indices = indices;
    out->vertex_count = nv;
    out->triangle_count = nt;
    out->group_count = 1;
    return GLINT_OK;
}

/* ---- the files assimp opens ---------------------------------------------------- */

/* Every file assimp opens goes through these: the mesh file itself from
 * the bytes read already, and its side files (glTF buffers and images, OBJ
 * materials) only when they are regular files inside the mesh's own
 * folder. A side file that breaks the rule refuses the whole import: the
 * first refusal is kept and reported in place of assimp's message. */
typedef struct file_guard {
    const char *name; /* the mesh file, as assimp is given it */
    const unsigned char *data;
    size_t size;
    size_t dir_len;     /* name's folder: its first dir_len bytes (0: the current folder) */
    char root[PATH_MAX]; /* that folder, resolved; "" when it does not exist */
    void (*on_side_file)(size_t bytes);
    char refused[GLINT_ERROR_MESSAGE_SIZE];
} file_guard;

typedef struct memory_file {
    const unsigned char *data;
    size_t size, pos;
    unsigned char *owned;
} memory_file;

static memory_file *file_of(struct aiFile *f)
{
    return (memory_file *)(void *)f->UserData;
}

static size_t file_read(struct aiFile *f, char *buffer, size_t size, size_t count)
{
    memory_file *m = file_of(f);
    if (size == 0)
        return 0;
    size_t items = (m->size - m->pos) / size;
    if (items > count)
        items = count;
    memcpy(buffer, m->data + m->pos, items * size);
    m->pos += items * size;
    return items;
}

static size_t file_write(struct aiFile *f, const char *buffer, size_t size, size_t count)
{
    (void)f;
    (void)buffer;
    (void)size;
    (void)count;
    return 0;
}

static size_t file_tell(struct aiFile *f)
{
    return file_of(f)->pos;
}

static size_t file_size(struct aiFile *f)
{
    return file_of(f)->size;
}

static enum aiReturn file_seek(struct aiFile *f, size_t offset, enum aiOrigin origin)
{
    memory_file *m = file_of(f);
    size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? m->pos : m->size;
    if (origin == aiOrigin_END) {
        if (offset > m->size) /* assimp passes a non-positive offset from the end as size_t */
            offset = (size_t)0 - offset;
        if (offset > m->size)
            return aiReturn_FAILURE;
        m->pos = m->size - offset;
        return aiReturn_SUCCESS;
    }
    if (offset > m->size - base)
        return aiReturn_FAILURE;
    m->pos = base + offset;
    return aiReturn_SUCCESS;
}

static void file_flush(struct aiFile *f)
{
    (void)f;
}

static struct aiFile *memory_open(const unsigned char *data, size_t size, unsigned char *owned)
{
    struct aiFile *f = calloc(1, sizeof *f);
    memory_file *m = calloc(1, sizeof *m);
    if (!f || !m) {
        free(f);
        free(m);
        free(owned);
        return NULL;
    }
    m->data = data;
    m->size = size;
    m->owned = owned;
    f->ReadProc = file_read;
    f->WriteProc = file_write;
    f->TellProc = file_tell;
    f->FileSizeProc = file_size;
    f->SeekProc = file_seek;
    f->FlushProc = file_flush;
    f->UserData = (aiUserData)(void *)m;
    return f;
}

static void guard_close(struct aiFileIO *io, struct aiFile *f)
{
    (void)io;
    if (!f)
        return;
    memory_file *m = file_of(f);
    free(m->owned);
    free(m);
    free(f);
}

static void refuse(file_guard *g, const char *fmt, const char *uri)
{
    if (!g->refused[0])
        snprintf(g->refused, sizeof g->refused, fmt, g->name, uri);
}

/* 1 when the relative path climbs out of its folder ("..", "a/../..") */
static int climbs_out(const char *rel)
{
    long depth = 0;
    for (const char *p = rel; *p;) {
        const char *slash = strchr(p, '/');
        size_t len = slash ? (size_t)(slash - p) : strlen(p);
        if (len == 2 && p[0] == '.' && p[1] == '.') {
            if (--depth < 0)
                return 1;
        } else if (len > 0 && !(len == 1 && p[0] == '.')) {
            depth++;
        }
        p += len + (slash != NULL);
    }
    return 0;
}

/* Reads the whole of a regular file: opened without blocking (a FIFO
 * would wait for a writer forever) and checked by fstat. 0 and errno
 * (EINVAL: not a regular file; EFBIG: too large) on failure. */
static int read_regular(const char *path, int flags, unsigned char **data, size_t *size)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY | flags);
    if (fd < 0)
        return 0;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        int e = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
        close(fd);
        errno = e;
        return 0;
    }
    if ((unsigned long long)st.st_size >= SIZE_MAX / 2) {
        close(fd);
        errno = EFBIG;
        return 0;
    }
    size_t want = (size_t)st.st_size, got = 0;
    unsigned char *buf = malloc(want ? want : 1);
    if (!buf) {
        close(fd);
        errno = ENOMEM;
        return 0;
    }
    while (got < want) {
        ssize_t n = read(fd, buf + got, want - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            int e = errno;
            free(buf);
            close(fd);
            errno = e;
            return 0;
        }
        if (n == 0)
            break; /* it shrank: what is there */
        got += (size_t)n;
    }
    close(fd);
    *data = buf;
    *size = got;
    return 1;
}

#define ABSOLUTE_SIDE_FILE \
    "mesh file '%s' names '%s', an absolute path: its side files (buffers, images, materials) must be in its own" \
    " folder"
#define OUTSIDE_SIDE_FILE \
    "mesh file '%s' names '%s', outside its folder: its side files (buffers, images, materials) must be in its own" \
    " folder"

static struct aiFile *guard_open(struct aiFileIO *io, const char *name, const char *mode)
{
    file_guard *g = (file_guard *)(void *)io->UserData;
    if (!name || !mode || strpbrk(mode, "wa+"))
        return NULL;
    if (strcmp(name, g->name) == 0)
        return memory_open(g->data, g->size, NULL);
    /* a side file: assimp names it by the mesh's folder and the URI */
    /* (assimp also tries names of its own for a file that is not there,
     * such as "/" and the URI: a name that breaks the rules is refused when
     * there is something by that name, and is simply not found otherwise) */
    struct stat st;
    int exists = lstat(name, &st) == 0;
    const char *rel = name;
    if (g->dir_len > 0 && strncmp(name, g->name, g->dir_len) == 0)
        rel = name + g->dir_len;
    else if (g->dir_len > 0 || name[0] == '/') {
        if (exists)
            refuse(g, ABSOLUTE_SIDE_FILE, name);
        return NULL;
    }
    if (rel[0] == '/') {
        if (exists || lstat(rel, &st) == 0)
            refuse(g, ABSOLUTE_SIDE_FILE, rel);
        return NULL;
    }
    if (climbs_out(rel)) {
        if (exists)
            refuse(g, OUTSIDE_SIDE_FILE, rel);
        return NULL;
    }
    char resolved[PATH_MAX];
    if (!g->root[0] || !realpath(name, resolved))
        return NULL; /* not there: assimp says what is missing */
    size_t root_len = strlen(g->root);
    if (strncmp(resolved, g->root, root_len) != 0 || (resolved[root_len] != '/' && g->root[root_len - 1] != '/')) {
        refuse(g, "mesh file '%s' names '%s', a link that leads outside its folder: its side files must be in its own folder",
               rel);
        return NULL;
    }
    unsigned char *data;
    size_t size;
    if (!read_regular(resolved, O_NOFOLLOW, &data, &size)) {
        if (errno == EINVAL || errno == EISDIR)
            refuse(g, "mesh file '%s' names '%s', which is not a regular file", rel);
        return NULL;
    }
    if (g->on_side_file)
        g->on_side_file(size);
    return memory_open(data, size, data);
}

/* ---- import in this process ---------------------------------------------------- */

/* What assimp's post-processing takes for granted and some readers do not
 * ensure (PLY): every face's indices name vertices of its mesh, and the
 * nodes name meshes of the scene. (aiProcess_ValidateDataStructure checks
 * it too, but when it fails aiApplyPostProcessing frees the scene twice in
 * assimp 5.2.) The node tree is walked without recursion, and at most
 * GLINT_MESH_MAX_NODES nodes. */
#define GLINT_MESH_MAX_NODES 1000000

static int scene_is_sound(const struct aiScene *scene)
{
    if (scene->mNumMeshes > 0 && !scene->mMeshes)
        return 0;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) || (mesh->mNumFaces > 0 && !mesh->mFaces))
            return 0;
        for (unsigned f = 0; f < mesh->mNumFaces; f++) {
            const struct aiFace *face = &mesh->mFaces[f];
            if (face->mNumIndices == 0 || !face->mIndices)
                return 0;
            for (unsigned k = 0; k < face->mNumIndices; k++)
                if (face->mIndices[k] >= mesh->mNumVertices)
                    return 0;
        }
    }
    if (!scene->mRootNode)
        return 1;
    /* depth first, with a stack of its own: a node tree as deep as the
     * file likes does not overflow the C stack */
    typedef struct frame {
        const struct aiNode *node;
        unsigned next;
    } frame;
    size_t depth = 1, capacity = 64, visited = 1;
    frame *stack = malloc(capacity * sizeof *stack);
    if (!stack)
        return 0;
    stack[0].node = scene->mRootNode;
    stack[0].next = 0;
    int sound = 1;
    while (depth > 0 && sound) {
        frame *top = &stack[depth - 1];
        const struct aiNode *node = top->node;
        if (top->next == 0) { /* first visit */
            if ((node->mNumMeshes > 0 && !node->mMeshes) || (node->mNumChildren > 0 && !node->mChildren)) {
                sound = 0;
                break;
            }
            for (unsigned i = 0; i < node->mNumMeshes; i++)
                if (node->mMeshes[i] >= scene->mNumMeshes)
                    sound = 0;
        }
        if (top->next == node->mNumChildren) {
            depth--;
            continue;
        }
        const struct aiNode *child = node->mChildren[top->next++];
        if (!child || ++visited > GLINT_MESH_MAX_NODES) {
            sound = 0;
            break;
        }
        if (depth == capacity) {
            frame *grown = realloc(stack, 2 * capacity * sizeof *stack);
            if (!grown) {
                sound = 0;
                break;
            }
            stack = grown;
            capacity *= 2;
        }
        stack[depth].node = child;
        stack[depth].next = 0;
        depth++;
    }
    free(stack);
    return sound;
}

static void mark_primitive_types(const struct aiScene *scene)
{
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        struct aiMesh *mesh = scene->mMeshes[m];
        unsigned types = 0;
        for (unsigned f = 0; f < mesh->mNumFaces; f++) {
            unsigned n = mesh->mFaces[f].mNumIndices;
            types |= n <= 1 ? aiPrimitiveType_POINT
                   : n == 2 ? aiPrimitiveType_LINE
                   : n == 3 ? aiPrimitiveType_TRIANGLE
                            : aiPrimitiveType_POLYGON;
        }
        mesh->mPrimitiveTypes = types;
    }
}

glint_result glint__mesh_import(const char *name, const unsigned char *data, size_t size, size_t max_triangles,
                                int prescan, void (*on_side_file)(size_t bytes), glint_mesh *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    if (size == 0)
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is empty", name);
    if (prescan) {
        unsigned long long declared = 0;
        glint_result r = glint__mesh_prescan(name, data, size, &declared, err);
        if (r != GLINT_OK)
            return r;
        if (declared > max_triangles) /* before assimp allocates for them */
            return too_many_triangles(name, declared, max_triangles, err);
    }
    file_guard *g = calloc(1, sizeof *g);
    if (!g)
        return out_of_memory(name, err);
    g->name = name;
    g->data = data;
    g->size = size;
    g->on_side_file = on_side_file;
    const char *slash = strrchr(name, '/');
    g->dir_len = slash ? (size_t)(slash - name) + 1 : 0;
    char dir[PATH_MAX];
    if (g->dir_len >= sizeof dir) {
        free(g);
        return glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s': the name is too long", name);
    }
    memcpy(dir, name, g->dir_len);
    dir[g->dir_len] = '\0';
    if (!realpath(g->dir_len ? dir : ".", g->root))
        g->root[0] = '\0';

    /* Smooth normals and joined vertices are made here rather than by
     * aiProcess_GenSmoothNormals (in assimp 5.2 it gives each shared vertex
     * the normal of its last face: PLY) and aiProcess_JoinIdenticalVertices
     * (see join_identical). Points and lines are split off by type and
     * skipped when merging, so that a file of lines only is reported as
     * having no triangles. */
    unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType;
    if (is_stl(name))
        flags |= aiProcess_DropNormals;
    struct aiFileIO io = {guard_open, guard_close, (aiUserData)(void *)g};
    /* Read first, processed after: some readers (PLY, OFF) mark a mesh as
     * holding polygons when no face has more than three corners, and the
     * triangulation asserts on it (abort, in Debian's build); the types are
     * set from the faces in between. */
    const struct aiScene *scene = aiImportFileEx(name, aiProcess_ValidateDataStructure, &io);
    if (scene && !g->refused[0] && !scene_is_sound(scene)) {
        aiReleaseImport(scene);
        free(g);
        return glint__fail(err, GLINT_ERR_INVALID,
                           "cannot import mesh file '%s': a face without corners, a corner past the vertices"
                           " or a node past the meshes",
                           name);
    }
    /* one step at a time, the types set again before each */
    static const unsigned steps[] = {aiProcess_DropNormals, aiProcess_PreTransformVertices, aiProcess_Triangulate,
                                     aiProcess_SortByPType};
    for (size_t i = 0; i < sizeof steps / sizeof steps[0] && scene && !g->refused[0]; i++) {
        if (!(flags & steps[i]))
            continue;
        mark_primitive_types(scene);
        scene = aiApplyPostProcessing(scene, steps[i]); /* NULL: it released the scene */
    }
    glint_result r;
    if (g->refused[0])
        r = glint__fail(err, GLINT_ERR_INVALID, "%s", g->refused);
    else if (!scene) {
        /* assimp's message may quote the file at length: its first 120
         * characters, so that the file's name is never shortened away */
        const char *why = aiGetErrorString();
        r = glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': %.120s%s", name, why,
                        strlen(why) > 120 ? "..." : "");
    }
    else if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        r = glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': incomplete scene", name);
    else
        r = merge_meshes(scene, name, max_triangles, out, err);
    if (scene)
        aiReleaseImport(scene);
    free(g);
    return r;
}

/* ---- import in a child process, with limits ------------------------------------ */

/* assimp believes what files say and has loops a malformed file does not
 * end; glint's own code after it is linear (near-linear: sorting) in the
 * file's size. So the import runs in a child process whose address space
 * is limited to what it holds at the fork plus GLINT_MESH_MEMORY_BASE and
 * GLINT_MESH_MEMORY_PER_BYTE times the bytes of the file and its side
 * files, and which is killed after GLINT_MESH_SECONDS_BASE seconds plus
 * GLINT_MESH_SECONDS_PER_MIB a MiB of the file. The mesh comes back
 * through a pipe. Under AddressSanitizer, which reserves terabytes of
 * address space, only the time is limited. */
#if defined(__SANITIZE_ADDRESS__)
#define GLINT_MESH_LIMIT_ADDRESS_SPACE 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_MESH_LIMIT_ADDRESS_SPACE 0
#endif
#endif
#ifndef GLINT_MESH_LIMIT_ADDRESS_SPACE
#define GLINT_MESH_LIMIT_ADDRESS_SPACE 1
#endif

typedef struct child_header {
    int32_t result;
    uint32_t reserved;
    uint64_t vertex_count, triangle_count;
    glint_error err;
} child_header;

static size_t child_memory_limit; /* the child's: its soft RLIMIT_AS, 0 when not set */
static size_t child_per_byte;

static size_t mapped_now(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    if (!f)
        return 0;
    if (fscanf(f, "%llu", &pages) != 1)
        pages = 0;
    fclose(f);
    long page = sysconf(_SC_PAGESIZE);
    return page > 0 ? (size_t)(pages * (unsigned long long)page) : 0;
}

static void raise_memory_limit(size_t bytes)
{
    if (!child_memory_limit)
        return;
    size_t more = bytes + child_per_byte * bytes;
    child_memory_limit = more > SIZE_MAX - child_memory_limit ? SIZE_MAX : child_memory_limit + more;
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0) {
        rl.rlim_cur = child_memory_limit < rl.rlim_max ? (rlim_t)child_memory_limit : rl.rlim_max;
        setrlimit(RLIMIT_AS, &rl);
    }
}

static void run_child(int fd, const char *path, const unsigned char *data, size_t size,
                      const glint__import_limits *limits, size_t memory)
{
    if (GLINT_MESH_LIMIT_ADDRESS_SPACE && memory > 0) {
        size_t now = mapped_now();
        if (now > 0) {
            child_per_byte = limits->memory_per_byte;
            child_memory_limit = now > SIZE_MAX - memory ? SIZE_MAX : now + memory;
            raise_memory_limit(0);
        }
    }
    child_header h;
    memset(&h, 0, sizeof h);
    glint_mesh m;
    glint_result r = glint__mesh_import(path, data, size, limits->max_triangles, limits->prescan, raise_memory_limit,
                                        &m, &h.err);
    if (r != GLINT_OK && child_memory_limit &&
        (strstr(h.err.message, "bad_alloc") || strstr(h.err.message, "out of memory")))
        glint__fail(&h.err, GLINT_ERR_INVALID,
                    "cannot import mesh file '%s': it needs more than %zu MiB of memory, the limit for a file of %zu bytes",
                    path, memory >> 20, size);
    h.result = (int32_t)r;
    if (r == GLINT_OK) {
        h.vertex_count = m.vertex_count;
        h.triangle_count = m.triangle_count;
    }
    int ok = glint__write_all(fd, &h, sizeof h) == 0;
    if (ok && r == GLINT_OK)
        ok = glint__write_all(fd, m.positions, m.vertex_count * sizeof *m.positions) == 0 &&
             glint__write_all(fd, m.normals, m.vertex_count * sizeof *m.normals) == 0 &&
             glint__write_all(fd, m.indices, 3 * m.triangle_count * sizeof *m.indices) == 0;
    _exit(ok ? 0 : 3);
}

static double now_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* 1: read; 0: the child closed the pipe early; -1: past the deadline. */
static int read_until(int fd, void *buffer, size_t size, double deadline)
{
    unsigned char *p = buffer;
    while (size > 0) {
        double left = deadline - now_seconds();
        if (left <= 0)
            return -1;
        struct pollfd pfd = {fd, POLLIN, 0};
        int ready = poll(&pfd, 1, left > 1e6 ? 1000000000 : (int)(left * 1000.0) + 1);
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready < 0)
            return 0;
        if (ready == 0)
            continue;
        ssize_t n = read(fd, p, size);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (n <= 0)
            return 0;
        p += n;
        size -= (size_t)n;
    }
    return 1;
}

static glint_result import_in_child(const char *path, const unsigned char *data, size_t size,
                                    const glint__import_limits *limits, glint_mesh *out, glint_error *err)
{
    size_t per_byte = limits->memory_per_byte;
    size_t memory = limits->memory_base + (size > (SIZE_MAX - limits->memory_base) / (per_byte + 1)
                                               ? SIZE_MAX - limits->memory_base
                                               : (per_byte + 1) * size);
    double seconds = limits->seconds_base + limits->seconds_per_mib * (double)size / 1048576.0;
    int fds[2];
    if (pipe(fds) != 0 || fcntl(fds[0], F_SETFD, FD_CLOEXEC) != 0 || fcntl(fds[1], F_SETFD, FD_CLOEXEC) != 0)
        return glint__fail(err, GLINT_ERR_IO, "cannot import '%s': %s", path, strerror(errno));
    fflush(NULL); /* nothing buffered is written twice */
    pid_t pid = fork();
    if (pid < 0) {
        int e = errno;
        close(fds[0]);
        close(fds[1]);
        return glint__fail(err, GLINT_ERR_IO, "cannot import '%s': %s", path, strerror(e));
    }
    if (pid == 0) {
        close(fds[0]);
        run_child(fds[1], path, data, size, limits, memory);
    }
    close(fds[1]);
    double deadline = now_seconds() + seconds;
    child_header h;
    int got = read_until(fds[0], &h, sizeof h, deadline);
    glint_result r = GLINT_OK;
    if (got == 1) {
        h.err.message[sizeof h.err.message - 1] = '\0';
        if (h.result != GLINT_OK) {
            r = glint__fail(err, (glint_result)h.result, "%s", h.err.message);
        } else if (h.triangle_count == 0 || h.triangle_count > limits->max_triangles ||
                   h.vertex_count > 3 * h.triangle_count || h.vertex_count > UINT32_MAX) {
            r = glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': the import gave %llu triangles",
                            path, (unsigned long long)h.triangle_count);
        } else {
            out->vertex_count = (size_t)h.vertex_count;
            out->triangle_count = (size_t)h.triangle_count;
            out->positions = malloc(out->vertex_count * sizeof *out->positions);
            out->normals = malloc(out->vertex_count * sizeof *out->normals);
            out->indices = malloc(3 * out->triangle_count * sizeof *out->indices);
            out->group_count = 1;
            if (!out->positions || !out->normals || !out->indices)
                r = out_of_memory(path, err);
            else {
                got = read_until(fds[0], out->positions, out->vertex_count * sizeof *out->positions, deadline);
                if (got == 1)
                    got = read_until(fds[0], out->normals, out->vertex_count * sizeof *out->normals, deadline);
                if (got == 1)
                    got = read_until(fds[0], out->indices, 3 * out->triangle_count * sizeof *out->indices, deadline);
                for (size_t i = 0; got == 1 && i < 3 * out->triangle_count; i++)
                    if (out->indices[i] >= out->vertex_count)
                        got = 0;
            }
        }
    }
    if (got == -1)
        kill(pid, SIGKILL);
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    if (r == GLINT_OK && got == -1)
        r = glint__fail(err, GLINT_ERR_INVALID,
                        "cannot import mesh file '%s': it took longer than %.0f s, the limit for a file of %zu bytes",
                        path, seconds, size);
    else if (r == GLINT_OK && got != 1) {
        if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "cannot import mesh file '%s': it took longer than %.0f s, the limit for a file of %zu bytes",
                            path, seconds, size);
        else if (WIFSIGNALED(status))
            r = glint__fail(err, GLINT_ERR_INVALID,
                            "cannot import mesh file '%s': the importer failed (signal %d, %s; a memory limit of %zu MiB"
                            " for a file of %zu bytes)",
                            path, WTERMSIG(status), strsignal(WTERMSIG(status)), memory >> 20, size);
        else
            r = glint__fail(err, GLINT_ERR_INVALID, "cannot import mesh file '%s': the importer stopped (status %d)",
                            path, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    if (r != GLINT_OK)
        glint_mesh_free(out);
    return r;
}

glint_result glint__mesh_load_limited(const char *path, const glint__import_limits *limits, glint_mesh *out,
                                      glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_mesh_load: out is NULL");
    memset(out, 0, sizeof *out);
    if (!path || !*path)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_mesh_load: no file name");
    unsigned char *data;
    size_t size;
    if (!read_regular(path, 0, &data, &size)) {
        if (errno == EINVAL)
            return glint__fail(err, GLINT_ERR_IO, "cannot read mesh file '%s': not a regular file", path);
        return glint__fail(err, GLINT_ERR_IO, "cannot %s mesh file '%s': %s", errno == EISDIR ? "read" : "open", path,
                           strerror(errno));
    }
    glint_result r = size == 0 ? glint__fail(err, GLINT_ERR_INVALID, "mesh file '%s' is empty", path)
                               : import_in_child(path, data, size, limits, out, err);
    free(data);
    return r;
}

void glint__mesh_default_limits(glint__import_limits *limits, size_t max_triangles)
{
    limits->max_triangles = max_triangles;
    limits->memory_base = GLINT_MESH_MEMORY_BASE;
    limits->memory_per_byte = GLINT_MESH_MEMORY_PER_BYTE;
    limits->seconds_base = GLINT_MESH_SECONDS_BASE;
    limits->seconds_per_mib = GLINT_MESH_SECONDS_PER_MIB;
    limits->prescan = 1;
}

glint_result glint_mesh_load_max(const char *path, size_t max_triangles, glint_mesh *out, glint_error *err)
{
    glint__import_limits limits;
    glint__mesh_default_limits(&limits, max_triangles);
    return glint__mesh_load_limited(path, &limits, out, err);
}

glint_result glint_mesh_load(const char *path, glint_mesh *out, glint_error *err)
{
    return glint_mesh_load_max(path, GLINT_MESH_MAX_TRIANGLES, out, err);
}
