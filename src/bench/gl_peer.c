#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "gl_peer.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/osmesa.h>
#include <GL/glext.h>

#include "../common/error.h"
#include "shader.h"
#include "timing.h"

/* OSMesa is opened when the peer first draws, not linked: libOSMesa brings
 * libLLVM with it, and mapping that costs every glint process (most never
 * draw with OpenGL) several times its whole start-up. Its own entry points
 * and OpenGL 1.1's come from the library by name; those beyond 1.1 from
 * OSMesaGetProcAddress, as OpenGL wants. */
#define GLINT__OSMESA_SONAMES "libOSMesa.so.8", "libOSMesa.so"

typedef void (*generic_fn)(void); /* casts to any function pointer type without a warning */

#define GLINT__OSMESA_FUNCTIONS(X)                                                                 \
    X(OSMesaContext, OSMesaCreateContextAttribs, (const int *, OSMesaContext))                     \
    X(GLboolean, OSMesaMakeCurrent, (OSMesaContext, void *, GLenum, GLsizei, GLsizei))             \
    X(void, OSMesaDestroyContext, (OSMesaContext))                                                 \
    X(OSMESAproc, OSMesaGetProcAddress, (const char *))                                            \
    X(void, glViewport, (GLint, GLint, GLsizei, GLsizei))                                          \
    X(void, glEnable, (GLenum))                                                                    \
    X(void, glDisable, (GLenum))                                                                   \
    X(void, glDepthFunc, (GLenum))                                                                 \
    X(void, glFrontFace, (GLenum))                                                                 \
    X(void, glCullFace, (GLenum))                                                                  \
    X(void, glClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                                    \
    X(void, glClearDepth, (GLclampd))                                                              \
    X(void, glClear, (GLbitfield))                                                                 \
    X(void, glDrawElements, (GLenum, GLsizei, GLenum, const void *))                               \
    X(void, glFinish, (void))                                                                      \
    X(void, glPixelStorei, (GLenum, GLint))                                                        \
    X(void, glReadBuffer, (GLenum))                                                                \
    X(void, glReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *))

/* The entry points beyond OpenGL 1.1, fetched from OSMesaGetProcAddress. */
#define GLINT__GL_FUNCTIONS(X)                                                                     \
    X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                                                 \
    X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                                                 \
    X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                                           \
    X(PFNGLGENBUFFERSPROC, glGenBuffers)                                                           \
    X(PFNGLBINDBUFFERPROC, glBindBuffer)                                                           \
    X(PFNGLBUFFERDATAPROC, glBufferData)                                                           \
    X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                                     \
    X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                                         \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)                                 \
    X(PFNGLCREATESHADERPROC, glCreateShader)                                                       \
    X(PFNGLSHADERSOURCEPROC, glShaderSource)                                                       \
    X(PFNGLCOMPILESHADERPROC, glCompileShader)                                                     \
    X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                                         \
    X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                                               \
    X(PFNGLDELETESHADERPROC, glDeleteShader)                                                       \
    X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                                     \
    X(PFNGLATTACHSHADERPROC, glAttachShader)                                                       \
    X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                                         \
    X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                                       \
    X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                                             \
    X(PFNGLUSEPROGRAMPROC, glUseProgram)                                                           \
    X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                                     \
    X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                                           \
    X(PFNGLUNIFORM1IPROC, glUniform1i)                                                             \
    X(PFNGLUNIFORM1IVPROC, glUniform1iv)                                                           \
    X(PFNGLUNIFORM1FPROC, glUniform1f)                                                             \
    X(PFNGLUNIFORM3FVPROC, glUniform3fv)                                                           \
    X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                                               \
    X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                                                 \
    X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                                                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                                           \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)                                 \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                                   \
    X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                                               \
    X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                                               \
    X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)                                         \
    X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)

typedef struct gl_api {
#define GLINT__GL_MEMBER(type, name) type name;
    GLINT__GL_FUNCTIONS(GLINT__GL_MEMBER)
#undef GLINT__GL_MEMBER
} gl_api;

typedef struct osmesa_lib {
#define GLINT__OSMESA_MEMBER(ret, name, args) ret(*name) args;
    GLINT__OSMESA_FUNCTIONS(GLINT__OSMESA_MEMBER)
#undef GLINT__OSMESA_MEMBER
} osmesa_lib;

/* Opened once for the process and never closed (OSMesa keeps process-wide
 * state); `osmesa_why` says why it could not be. */
static osmesa_lib osmesa;
static int osmesa_ok;
static char osmesa_why[200];
static pthread_once_t osmesa_once = PTHREAD_ONCE_INIT;

static void osmesa_open(void)
{
    static const char *const names[] = {GLINT__OSMESA_SONAMES};
    void *lib = NULL;
    const char *why = "not found";
    for (size_t i = 0; i < sizeof names / sizeof *names && !lib; i++)
        if (!(lib = dlopen(names[i], RTLD_NOW | RTLD_LOCAL)))
            why = dlerror();
    if (!lib) {
        snprintf(osmesa_why, sizeof osmesa_why, "OSMesa cannot be loaded (%s)",
                 why ? why : "not found");
        return;
    }
    /* dlsym gives an object pointer; POSIX guarantees it converts to a
     * function pointer, which memcpy does without a cast ISO C lacks. */
#define GLINT__OSMESA_LOAD(ret, name, args)                                                             \
    {                                                                                              \
        void *sym = dlsym(lib, #name);                                                             \
        if (!sym) {                                                                                \
            snprintf(osmesa_why, sizeof osmesa_why, "OSMesa has no %s", #name);                    \
            return;                                                                                \
        }                                                                                          \
        memcpy(&osmesa.name, &sym, sizeof osmesa.name);                                            \
    }
    GLINT__OSMESA_FUNCTIONS(GLINT__OSMESA_LOAD)
#undef GLINT__OSMESA_LOAD
    osmesa_ok = 1;
}

static glint_result osmesa_load(glint_error *err)
{
    pthread_once(&osmesa_once, osmesa_open);
    return osmesa_ok ? GLINT_OK : glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", osmesa_why);
}

static glint_result load_api(gl_api *gl, glint_error *err)
{
#define GLINT__GL_LOAD(type, name)                                                                 \
    gl->name = (type)(generic_fn)osmesa.OSMesaGetProcAddress(#name);                               \
    if (!gl->name)                                                                                 \
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "OSMesa has no %s", #name);
    GLINT__GL_FUNCTIONS(GLINT__GL_LOAD)
#undef GLINT__GL_LOAD
    return GLINT_OK;
}

static glint_result compile(const gl_api *gl, GLenum kind, const char *src, GLint len,
                            GLuint *out, glint_error *err)
{
    GLuint s = gl->glCreateShader(kind);
    gl->glShaderSource(s, 1, &src, &len);
    gl->glCompileShader(s);
    GLint ok = 0;
    gl->glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        gl->glGetShaderInfoLog(s, (GLsizei)sizeof log, NULL, log);
        gl->glDeleteShader(s);
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "llvmpipe rejects the %s shader: %s",
                           kind == GL_VERTEX_SHADER ? "vertex" : "fragment", log);
    }
    *out = s;
    return GLINT_OK;
}

/* The emitted text holds the vertex shader, a marker line, then the
 * fragment shader. */
static glint_result build_program(const gl_api *gl, const glint_model *model, GLuint *out,
                                  glint_error *err)
{
    char *src = NULL;
    glint_result r = glint_shader_emit(model, GLINT_SHADER_GLSL, 1, &src, err);
    if (r != GLINT_OK)
        return r;
    static const char marker[] = "// ---- fragment ----\n";
    const char *frag = strstr(src, marker);
    if (!frag) {
        free(src);
        return glint__fail(err, GLINT_ERR_INVALID, "the emitted shader has no fragment marker");
    }
    GLuint vs = 0, fs = 0;
    r = compile(gl, GL_VERTEX_SHADER, src, (GLint)(frag - src), &vs, err);
    if (r == GLINT_OK)
        r = compile(gl, GL_FRAGMENT_SHADER, frag, (GLint)strlen(frag), &fs, err);
    free(src);
    if (r != GLINT_OK) {
        if (vs)
            gl->glDeleteShader(vs);
        return r;
    }
    GLuint p = gl->glCreateProgram();
    gl->glAttachShader(p, vs);
    gl->glAttachShader(p, fs);
    gl->glLinkProgram(p);
    gl->glDeleteShader(vs);
    gl->glDeleteShader(fs);
    GLint ok = 0;
    gl->glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        gl->glGetProgramInfoLog(p, (GLsizei)sizeof log, NULL, log);
        gl->glDeleteProgram(p);
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "llvmpipe cannot link the shaders: %s", log);
    }
    *out = p;
    return GLINT_OK;
}

static void set_lighting(const gl_api *gl, GLuint p, const glint_render_lighting *li,
                         const float view_projection[16], glint_vec3 eye)
{
    GLint kind[GLINT_RENDER_MAX_LIGHTS] = {0};
    float vector[3 * GLINT_RENDER_MAX_LIGHTS] = {0}, color[3 * GLINT_RENDER_MAX_LIGHTS] = {0};
    for (size_t i = 0; i < li->light_count; i++) {
        const glint_light *l = &li->lights[i];
        kind[i] = l->kind == GLINT_LIGHT_POINT;
        vector[3 * i] = (float)l->v.x;
        vector[3 * i + 1] = (float)l->v.y;
        vector[3 * i + 2] = (float)l->v.z;
        color[3 * i] = (float)(l->color.x * l->intensity);
        color[3 * i + 1] = (float)(l->color.y * l->intensity);
        color[3 * i + 2] = (float)(l->color.z * l->intensity);
    }
    float e[3] = {(float)eye.x, (float)eye.y, (float)eye.z};
    float kd[3] = {(float)li->diffuse.x, (float)li->diffuse.y, (float)li->diffuse.z};
    float ks[3] = {(float)li->specular.x, (float)li->specular.y, (float)li->specular.z};
    gl->glUniformMatrix4fv(gl->glGetUniformLocation(p, "view_projection"), 1, GL_FALSE,
                           view_projection);
    gl->glUniform3fv(gl->glGetUniformLocation(p, "eye"), 1, e);
    gl->glUniform1i(gl->glGetUniformLocation(p, "light_count"), (GLint)li->light_count);
    gl->glUniform1iv(gl->glGetUniformLocation(p, "light_kind"), GLINT_RENDER_MAX_LIGHTS, kind);
    gl->glUniform3fv(gl->glGetUniformLocation(p, "light_vector"), GLINT_RENDER_MAX_LIGHTS, vector);
    gl->glUniform3fv(gl->glGetUniformLocation(p, "light_color"), GLINT_RENDER_MAX_LIGHTS, color);
    gl->glUniform3fv(gl->glGetUniformLocation(p, "diffuse"), 1, kd);
    gl->glUniform3fv(gl->glGetUniformLocation(p, "specular"), 1, ks);
    gl->glUniform1f(gl->glGetUniformLocation(p, "ambient"), (float)li->ambient);
    gl->glUniform1i(gl->glGetUniformLocation(p, "phong_geometry"),
                    li->geometry == GLINT_GEOMETRY_PHONG);
}

/* Draws into the bound framebuffer; the context is current. */
static glint_result draw(const gl_api *gl, const glint_render_desc *desc, int width, int height,
                         int frames, double *frame_ms, glint_error *err)
{
    glint_render_lighting li;
    float vp[16];
    glint_vec3 eye;
    glint_result r = glint_render_lighting_of(desc, &li, err);
    if (r == GLINT_OK)
        r = glint_render_view_projection(desc, vp, &eye, err);
    if (r != GLINT_OK)
        return r;
    glint_mesh_packed pm;
    r = glint_mesh_pack(desc->mesh, &pm, err);
    if (r != GLINT_OK)
        return r;
    GLuint program = 0;
    r = build_program(gl, desc->model ? desc->model : glint_model_reference(), &program, err);
    if (r != GLINT_OK) {
        glint_mesh_packed_free(&pm);
        return r;
    }
    GLuint vao = 0, buf[2] = {0, 0};
    gl->glGenVertexArrays(1, &vao);
    gl->glBindVertexArray(vao);
    gl->glGenBuffers(2, buf);
    gl->glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    gl->glBufferData(GL_ARRAY_BUFFER,
                     (GLsizeiptr)(6 * desc->mesh->vertex_count * sizeof *pm.vertices), pm.vertices,
                     GL_STATIC_DRAW);
    gl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    gl->glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     (GLsizeiptr)(pm.first[pm.group_count] * sizeof *pm.indices), pm.indices,
                     GL_STATIC_DRAW);
    gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (const void *)0);
    gl->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                              (const void *)(3 * sizeof(float)));
    gl->glEnableVertexAttribArray(0);
    gl->glEnableVertexAttribArray(1);

    osmesa.glViewport(0, 0, width, height);
    osmesa.glEnable(GL_DEPTH_TEST);
    osmesa.glDepthFunc(GL_LESS);
    /* A closed mesh seen from outside shows nothing of its back: glint's
     * renderer skips those triangles, and so does the peer, as any
     * application drawing a closed mesh would. */
    if (desc->mesh->closed) {
        osmesa.glEnable(GL_CULL_FACE);
        osmesa.glCullFace(GL_BACK);
    } else {
        osmesa.glDisable(GL_CULL_FACE);
    }
    osmesa.glFrontFace(GL_CCW);
    osmesa.glClearColor(GLINT_RENDER_BACKGROUND, GLINT_RENDER_BACKGROUND, GLINT_RENDER_BACKGROUND, 1.0f);
    osmesa.glClearDepth(1.0);

    gl->glUseProgram(program);
    set_lighting(gl, program, &li, vp, eye);
    GLint exponent = gl->glGetUniformLocation(program, "exponent");
    GLint lobe_scale = gl->glGetUniformLocation(program, "lobe_scale");
    /* Each frame: clear, draw, finish; the mesh and program are resident,
     * as in an application drawing frame after frame. */
    double times[64];
    int runs = frames < 1 ? 1 : frames > 64 ? 64 : frames;
    for (int f = -1; f < runs; f++) { /* frame -1 warms llvmpipe's buffers, untimed */
        double t0 = now();
        osmesa.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (size_t g = 0; g < pm.group_count; g++) {
            size_t count = pm.first[g + 1] - pm.first[g];
            if (!count)
                continue;
            gl->glUniform1f(exponent, (float)li.n[g]);
            gl->glUniform1f(lobe_scale, (float)li.lobe_scale[g]);
            osmesa.glDrawElements(GL_TRIANGLES, (GLsizei)count, GL_UNSIGNED_INT,
                           (const void *)(pm.first[g] * sizeof *pm.indices));
        }
        osmesa.glFinish();
        if (f >= 0)
            times[f] = 1e3 * (now() - t0);
    }
    if (frame_ms)
        *frame_ms = median(times, (size_t)runs);
    gl->glUseProgram(0);
    gl->glDeleteBuffers(2, buf);
    gl->glDeleteVertexArrays(1, &vao);
    gl->glDeleteProgram(program);
    glint_mesh_packed_free(&pm);
    return GLINT_OK;
}

/* GL's rows run from the bottom, the frame's from the top. */
static glint_result read_back(int width, int height, glint_frame *out, glint_error *err)
{
    size_t pixels = (size_t)width * (size_t)height;
    float *rgba = malloc(4 * pixels * sizeof *rgba);
    float *depth = malloc(pixels * sizeof *depth);
    out->width = width;
    out->height = height;
    out->rgb = malloc(3 * pixels * sizeof *out->rgb);
    out->specular = calloc(pixels, sizeof *out->specular);
    out->coverage = malloc(pixels);
    if (!rgba || !depth || !out->rgb || !out->specular || !out->coverage) {
        free(rgba);
        free(depth);
        glint_frame_free(out);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory for a %dx%d frame", width,
                           height);
    }
    osmesa.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    osmesa.glReadBuffer(GL_COLOR_ATTACHMENT0);
    osmesa.glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba);
    osmesa.glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    for (int y = 0; y < height; y++) {
        size_t src = (size_t)(height - 1 - y) * (size_t)width, dst = (size_t)y * (size_t)width;
        for (int x = 0; x < width; x++) {
            memcpy(out->rgb + 3 * (dst + (size_t)x), rgba + 4 * (src + (size_t)x),
                   3 * sizeof(float));
            out->coverage[dst + (size_t)x] = depth[src + (size_t)x] < 1.0f ? 255 : 0;
        }
    }
    free(rgba);
    free(depth);
    return GLINT_OK;
}

glint_result glint_gl_render(const glint_render_desc *desc, glint_frame *out, glint_error *err)
{
    return glint_gl_render_timed(desc, 1, NULL, out, err);
}

glint_result glint_gl_render_timed(const glint_render_desc *desc, int frames, double *frame_ms,
                                   glint_frame *out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_gl_render: out is NULL");
    memset(out, 0, sizeof *out);
    if (!desc || !desc->mesh)
        return glint__fail(err, GLINT_ERR_INVALID, "glint_gl_render: no mesh");
    const glint_render_desc resolved = glint_render_desc_resolved(desc);
    int width = resolved.width, height = resolved.height;
    if (width < 1 || height < 1 || width > GLINT_RENDER_MAX_SIZE || height > GLINT_RENDER_MAX_SIZE)
        return glint__fail(err, GLINT_ERR_INVALID, "size %dx%d is outside 1..%d", width, height,
                           GLINT_RENDER_MAX_SIZE);

    static const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 4,
                                  OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    glint_result r = osmesa_load(err);
    if (r != GLINT_OK)
        return r;
    OSMesaContext ctx = osmesa.OSMesaCreateContextAttribs(attribs, NULL);
    if (!ctx)
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "OSMesa gives no OpenGL 4.5 core context");
    /* The context wants a window buffer; the pixels go to a float FBO. */
    unsigned char window[4 * 4 * 4];
    if (!osmesa.OSMesaMakeCurrent(ctx, window, GL_UNSIGNED_BYTE, 4, 4)) {
        osmesa.OSMesaDestroyContext(ctx);
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "OSMesa cannot make its context current");
    }
    gl_api gl;
    r = load_api(&gl, err);
    if (r != GLINT_OK) {
        osmesa.OSMesaDestroyContext(ctx);
        return r;
    }
    GLuint fbo = 0, rb[2] = {0, 0};
    gl.glGenFramebuffers(1, &fbo);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.glGenRenderbuffers(2, rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        r = glint__fail(err, GLINT_ERR_UNSUPPORTED,
                        "llvmpipe cannot render into an RGBA32F %dx%d framebuffer", width, height);
    if (r == GLINT_OK)
        r = draw(&gl, desc, width, height, frames, frame_ms, err);
    if (r == GLINT_OK)
        r = read_back(width, height, out, err);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.glDeleteRenderbuffers(2, rb);
    gl.glDeleteFramebuffers(1, &fbo);
    osmesa.OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    osmesa.OSMesaDestroyContext(ctx);
    return r;
}
