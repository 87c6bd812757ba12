/* WGSL on WebGPU in a headless Chromium, driven over the DevTools
 * protocol on a pipe (webgpu.h). */
#define _GNU_SOURCE /* mkdtemp, nftw's FTW_PHYS */
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../common/error.h"
#include "../shader/sink.h"
#include "webgpu.h"

/* How long one answer may take: a million values at four n on SwiftShader
 * take seconds; a browser that says nothing for this long is stuck. */
enum { ANSWER_SECONDS = 300, CLOSE_SECONDS = 5 };

struct glint__webgpu {
    pid_t pid;           /* the browser, leading its own process group */
    int fd;              /* our end of the socket: the browser's 3 and 4 */
    FILE *noise;         /* its stderr */
    char dir[64];        /* its profile and the page */
    char session[64];    /* the page's DevTools session */
    int next_id;
    char *in;            /* what has been read and not yet taken */
    size_t in_len, in_cap;
    size_t count;        /* values of c on the device */
    char driver[160];
};

/* ---- the browser ---- */

static int executable(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

int glint__webgpu_browser(char *path, size_t size)
{
    const char *given = getenv("GLINT_CHROMIUM");
    if (given && *given) {
        if (executable(given)) {
            snprintf(path, size, "%s", given);
            return 0;
        }
        snprintf(path, size, "GLINT_CHROMIUM names '%s', which is not a program", given);
        return -1;
    }
    static const char *const names[] = {"chromium", "chromium-browser", "google-chrome"};
    const char *dirs = getenv("PATH");
    if (!dirs || !*dirs)
        dirs = "/usr/local/bin:/usr/bin:/bin";
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        for (const char *p = dirs; *p;) {
            size_t len = strcspn(p, ":");
            char cand[4096];
            if (len && len + strlen(names[k]) + 2 < sizeof cand) {
                memcpy(cand, p, len);
                snprintf(cand + len, sizeof cand - len, "/%s", names[k]);
                if (executable(cand)) {
                    snprintf(path, size, "%s", cand);
                    return 0;
                }
            }
            p += len;
            if (*p == ':')
                p++;
        }
    }
    snprintf(path, size, "no Chromium to run WGSL in (chromium on PATH, or GLINT_CHROMIUM "
                         "naming it; Debian's package is chromium)");
    return -1;
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    remove(path);
    return 0;
}

/* The browser's last words on stderr, for a message ("" when none). The
 * D-Bus complaints of a machine without a session bus are not words. */
static void last_words(glint__webgpu *w, char *buf, size_t size)
{
    buf[0] = '\0';
    if (!w->noise || fseek(w->noise, 0, SEEK_SET) != 0)
        return;
    char line[512];
    while (fgets(line, sizeof line, w->noise)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[0] && !strstr(line, "dbus") && !strstr(line, "D-Bus") &&
            !strstr(line, "unexpected operator"))
            snprintf(buf, size, "%.*s", (int)(size > 1 ? size - 1 : 0), line);
    }
}

/* ---- the protocol: NUL-ended JSON messages ---- */

static glint_result lost(glint__webgpu *w, glint_error *err, const char *what)
{
    char words[300];
    last_words(w, words, sizeof words);
    return glint__fail(err, GLINT_ERR_IO, "Chromium %s%s%s", what, words[0] ? ": " : "", words);
}

static glint_result send_all(glint__webgpu *w, const char *p, size_t n, glint_error *err)
{
    while (n) {
        ssize_t k = send(w->fd, p, n, MSG_NOSIGNAL);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return lost(w, err, "stopped");
        p += k;
        n -= (size_t)k;
    }
    return GLINT_OK;
}

/* The next whole message (in w->in, NUL-ended, *len bytes with the NUL);
 * waits at most ANSWER_SECONDS. */
static glint_result next_message(glint__webgpu *w, size_t *len, glint_error *err)
{
    time_t start = time(NULL);
    for (;;) {
        char *end = w->in_len ? memchr(w->in, '\0', w->in_len) : NULL;
        if (end) {
            *len = (size_t)(end - w->in) + 1;
            return GLINT_OK;
        }
        if (w->in_cap - w->in_len < 65536) {
            size_t cap = w->in_cap ? w->in_cap * 2 : 1 << 20;
            char *grown = realloc(w->in, cap);
            if (!grown)
                return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
            w->in = grown;
            w->in_cap = cap;
        }
        struct pollfd p = {.fd = w->fd, .events = POLLIN};
        int left = ANSWER_SECONDS - (int)(time(NULL) - start);
        int r = left > 0 ? poll(&p, 1, left * 1000) : 0;
        if (r < 0 && errno == EINTR)
            continue;
        if (r == 0)
            return glint__fail(err, GLINT_ERR_IO, "Chromium gave no answer in %d s",
                               ANSWER_SECONDS);
        ssize_t k = recv(w->fd, w->in + w->in_len, w->in_cap - w->in_len, 0);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return lost(w, err, "stopped");
        w->in_len += (size_t)k;
    }
}

static void take(glint__webgpu *w, size_t len)
{
    memmove(w->in, w->in + len, w->in_len - len);
    w->in_len -= len;
}

/* ---- just enough JSON to read the answers ---- */

static const char *space(const char *p)
{
    while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')
        p++;
    return p;
}

/* Past the string at p (at its opening quote); NULL when it does not end. */
static const char *skip_string(const char *p)
{
    for (p++; *p; p++) {
        if (*p == '\\') {
            if (!*++p)
                return NULL;
        } else if (*p == '"') {
            return p + 1;
        }
    }
    return NULL;
}

/* Past the value at p; NULL when it is not one. */
static const char *skip_value(const char *p)
{
    p = space(p);
    if (*p == '"')
        return skip_string(p);
    if (*p == '{' || *p == '[') {
        char close = *p == '{' ? '}' : ']';
        p = space(p + 1);
        if (*p == close)
            return p + 1;
        for (;;) {
            if (close == '}') {
                if (*p != '"' || !(p = skip_string(p)))
                    return NULL;
                p = space(p);
                if (*p++ != ':')
                    return NULL;
            }
            if (!(p = skip_value(p)))
                return NULL;
            p = space(p);
            if (*p == close)
                return p + 1;
            if (*p++ != ',')
                return NULL;
            p = space(p);
        }
    }
    const char *start = p;
    while (*p && !strchr(",}] \n\r\t", *p))
        p++;
    return p > start ? p : NULL;
}

/* The value of key in the object at p; NULL when there is none. */
static const char *member(const char *p, const char *key)
{
    if (!p || *(p = space(p)) != '{')
        return NULL;
    p = space(p + 1);
    size_t klen = strlen(key);
    while (*p == '"') {
        const char *name = p + 1, *after = skip_string(p);
        if (!after)
            return NULL;
        p = space(after);
        if (*p++ != ':')
            return NULL;
        p = space(p);
        if ((size_t)(after - 1 - name) == klen && memcmp(name, key, klen) == 0)
            return p;
        if (!(p = skip_value(p)))
            return NULL;
        p = space(p);
        if (*p != ',')
            return NULL;
        p = space(p + 1);
    }
    return NULL;
}

/* The string at p decoded (malloc'ed; \u escapes of the BMP as UTF-8);
 * NULL when p is not a string or memory is short. */
static char *string_at(const char *p)
{
    if (!p || *(p = space(p)) != '"')
        return NULL;
    const char *end = skip_string(p);
    if (!end)
        return NULL;
    char *s = malloc((size_t)(end - p)), *o = s;
    if (!s)
        return NULL;
    for (p++; p < end - 1; p++) {
        if (*p != '\\') {
            *o++ = *p;
            continue;
        }
        char e = *++p;
        switch (e) {
        case 'n': *o++ = '\n'; break;
        case 't': *o++ = '\t'; break;
        case 'r': *o++ = '\r'; break;
        case 'b': *o++ = '\b'; break;
        case 'f': *o++ = '\f'; break;
        case 'u': {
            unsigned u = 0;
            for (int k = 0; k < 4 && p[1]; k++) {
                char h = *++p;
                u = u * 16 + (unsigned)(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
            }
            if (u < 0x80) {
                *o++ = (char)u;
            } else if (u < 0x800) {
                *o++ = (char)(0xc0 | u >> 6);
                *o++ = (char)(0x80 | (u & 0x3f));
            } else {
                *o++ = (char)(0xe0 | u >> 12);
                *o++ = (char)(0x80 | ((u >> 6) & 0x3f));
                *o++ = (char)(0x80 | (u & 0x3f));
            }
            break;
        }
        default: *o++ = e; break;
        }
    }
    *o = '\0';
    return s;
}

/* text as a JSON string, quotes and all */
static void put_json_string(glint__sink *s, const char *text)
{
    glint__sink_put(s, "\"");
    for (const char *p = text; *p;) {
        size_t run = 0; /* the characters that need no escape, at once */
        while (p[run] && p[run] != '"' && p[run] != '\\' && (unsigned char)p[run] >= 0x20)
            run++;
        if (run)
            glint__sink_put(s, "%.*s", (int)run, p);
        p += run;
        if (!*p)
            break;
        unsigned char ch = (unsigned char)*p++;
        if (ch == '"' || ch == '\\')
            glint__sink_put(s, "\\%c", ch);
        else if (ch == '\n')
            glint__sink_put(s, "\\n");
        else
            glint__sink_put(s, "\\u%04x", ch);
    }
    glint__sink_put(s, "\"");
}

/* ---- base64, how bytes cross the protocol ---- */

static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void put_base64(glint__sink *s, const void *data, size_t n)
{
    const unsigned char *b = data;
    char chunk[4096];
    size_t used = 0;
    for (size_t i = 0; i < n && !s->failed; i += 3) {
        uint32_t v = (uint32_t)b[i] << 16 | (i + 1 < n ? (uint32_t)b[i + 1] << 8 : 0) |
                     (i + 2 < n ? b[i + 2] : 0);
        chunk[used++] = b64[v >> 18];
        chunk[used++] = b64[(v >> 12) & 63];
        chunk[used++] = i + 1 < n ? b64[(v >> 6) & 63] : '=';
        chunk[used++] = i + 2 < n ? b64[v & 63] : '=';
        if (used == sizeof chunk || i + 3 >= n) {
            glint__sink_put(s, "%.*s", (int)used, chunk);
            used = 0;
        }
    }
}

/* text into out (n bytes exactly); -1 when it is not that. */
static int from_base64(const char *text, void *out, size_t n)
{
    signed char digit[256];
    memset(digit, -1, sizeof digit);
    for (int k = 0; k < 64; k++)
        digit[(unsigned char)b64[k]] = (signed char)k;
    unsigned char *o = out;
    size_t got = 0;
    uint32_t v = 0;
    int bits = 0;
    for (const char *t = text; *t && *t != '='; t++) {
        int d = digit[(unsigned char)*t];
        if (d < 0)
            return -1;
        v = v << 6 | (uint32_t)d;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            if (got == n)
                return -1;
            o[got++] = (unsigned char)(v >> bits);
        }
    }
    return got == n ? 0 : -1;
}

/* ---- commands ---- */

/* Sends method with params (a JSON object's text, or NULL) to the page's
 * session (page) or the browser; *reply: the answer's "result" (in w->in,
 * valid until the next call; its length in *reply_len for take). */
static glint_result command(glint__webgpu *w, int page, const char *method, const char *params,
                            const char **result, size_t *reply_len, glint_error *err)
{
    int id = ++w->next_id;
    *result = NULL;
    *reply_len = 0;
    glint__sink s = {0};
    glint__sink_put(&s, "{\"id\":%d,", id);
    if (page)
        glint__sink_put(&s, "\"sessionId\":\"%s\",", w->session);
    glint__sink_put(&s, "\"method\":\"%s\"", method);
    if (params)
        glint__sink_put(&s, ",\"params\":%s", params);
    glint__sink_put(&s, "}");
    if (s.failed) {
        free(s.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    glint_result rc = send_all(w, s.buf, s.len + 1, err); /* with the NUL */
    free(s.buf);
    while (rc == GLINT_OK) {
        size_t len = 0;
        if ((rc = next_message(w, &len, err)) != GLINT_OK)
            break;
        const char *idv = member(w->in, "id");
        if (!idv || atoi(idv) != id) { /* an event, or another answer */
            take(w, len);
            continue;
        }
        const char *e = member(w->in, "error");
        if (e) {
            char *words = string_at(member(e, "message"));
            rc = glint__fail(err, GLINT_ERR_IO, "Chromium refused %s: %s", method,
                             words ? words : "(no message)");
            free(words);
            take(w, len);
            break;
        }
        *result = member(w->in, "result");
        *reply_len = len;
        if (!*result) {
            take(w, len);
            rc = glint__fail(err, GLINT_ERR_IO, "Chromium's answer to %s has no result", method);
        }
        return rc;
    }
    return rc;
}

/* The page's script; each function gives a string: "R" and the result, or
 * "E" and what went wrong. */
static const char script[] =
    "window.glintOpen = async (b64) => {\n"
    "  if (!navigator.gpu) return 'Ethe browser offers no WebGPU (navigator.gpu)';\n"
    "  const a = await navigator.gpu.requestAdapter();\n"
    "  if (!a) return 'Ethe browser has no WebGPU adapter';\n"
    "  const d = await a.requestDevice();\n"
    "  const lost = [];\n"
    "  d.addEventListener('uncapturederror', (e) => lost.push(e.error.message));\n"
    "  const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));\n"
    "  const S = GPUBufferUsage;\n"
    "  const input = d.createBuffer({ size: bytes.byteLength, usage: S.STORAGE | S.COPY_DST });\n"
    "  d.queue.writeBuffer(input, 0, bytes);\n"
    "  window.glint = { d, input, count: bytes.byteLength / 4, lost,\n"
    "    output: d.createBuffer({ size: bytes.byteLength, usage: S.STORAGE | S.COPY_SRC }),\n"
    "    readback: d.createBuffer({ size: bytes.byteLength, usage: S.MAP_READ | S.COPY_DST }),\n"
    "    uniform: d.createBuffer({ size: 16, usage: S.UNIFORM | S.COPY_DST }) };\n"
    "  const i = a.info || {};\n"
    "  return 'R' + [i.description || i.architecture, i.vendor].filter((x) => x).join(', ');\n"
    "};\n"
    "window.glintRun = async (code, ns) => {\n"
    "  const g = window.glint, d = g.d;\n"
    "  d.pushErrorScope('validation');\n"
    "  const module = d.createShaderModule({ code });\n"
    "  const info = await module.getCompilationInfo();\n"
    "  const errors = info.messages.filter((m) => m.type === 'error');\n"
    "  if (errors.length) {\n"
    "    await d.popErrorScope();\n"
    "    return 'ETint: ' + errors.map((m) => `line ${m.lineNum}: ${m.message}`).join('; ');\n"
    "  }\n"
    "  const pipeline = d.createComputePipeline({ layout: 'auto',\n"
    "    compute: { module, entryPoint: 'glint_main' } });\n"
    "  const bind = d.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries: [\n"
    "    { binding: 0, resource: { buffer: g.input } },\n"
    "    { binding: 1, resource: { buffer: g.output } },\n"
    "    { binding: 2, resource: { buffer: g.uniform } }] });\n"
    "  const groups = Math.ceil(g.count / 64), bytes = g.count * 4;\n"
    "  const all = new Uint8Array(bytes * ns.length);\n"
    "  for (let k = 0; k < ns.length; k++) {\n"
    "    d.queue.writeBuffer(g.uniform, 0, new Float32Array([ns[k], 0, 0, 0]));\n"
    "    const enc = d.createCommandEncoder();\n"
    "    const pass = enc.beginComputePass();\n"
    "    pass.setPipeline(pipeline);\n"
    "    pass.setBindGroup(0, bind);\n"
    "    pass.dispatchWorkgroups(Math.min(groups, 65535), Math.ceil(groups / 65535));\n"
    "    pass.end();\n"
    "    enc.copyBufferToBuffer(g.output, 0, g.readback, 0, bytes);\n"
    "    d.queue.submit([enc.finish()]);\n"
    "    await g.readback.mapAsync(GPUMapMode.READ);\n"
    "    all.set(new Uint8Array(g.readback.getMappedRange()), k * bytes);\n"
    "    g.readback.unmap();\n"
    "  }\n"
    "  const error = await d.popErrorScope();\n"
    "  if (error) return 'EWebGPU: ' + error.message;\n"
    "  if (g.lost.length) return 'EWebGPU: ' + g.lost.join('; ');\n"
    "  let s = '';\n"
    "  for (let i = 0; i < all.length; i += 0x8000)\n"
    "    s += String.fromCharCode.apply(null, all.subarray(i, i + 0x8000));\n"
    "  return 'R' + btoa(s);\n"
    "};\n"
    "'Rready'\n";

/* Runs expression (a promise of a string) in the page; *text: the string
 * without its first letter (malloc'ed) when it starts with R; an error
 * with what follows E otherwise. */
static glint_result evaluate(glint__webgpu *w, const char *expression, const char *what,
                             char **text, glint_error *err)
{
    *text = NULL;
    glint__sink p = {0};
    glint__sink_put(&p, "{\"expression\":");
    put_json_string(&p, expression);
    glint__sink_put(&p, ",\"awaitPromise\":true,\"returnByValue\":true}");
    if (p.failed) {
        free(p.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    const char *result;
    size_t len = 0;
    glint_result rc = command(w, 1, "Runtime.evaluate", p.buf, &result, &len, err);
    free(p.buf);
    if (rc != GLINT_OK)
        return rc;
    const char *thrown = member(result, "exceptionDetails");
    char *value = string_at(member(member(result, "result"), "value"));
    if (thrown || !value) {
        const char *ex = thrown ? member(thrown, "exception") : NULL;
        char *words = string_at(member(ex, "description"));
        if (!words)
            words = string_at(member(thrown, "text"));
        rc = glint__fail(err, GLINT_ERR_IO, "WebGPU in Chromium, %s: %s", what,
                         words ? words : "no answer");
        free(words);
    } else if (value[0] != 'R') {
        rc = glint__fail(err, GLINT_ERR_IO, "WebGPU in Chromium, %s: %s", what,
                         value[0] ? value + 1 : "no answer");
    } else {
        memmove(value, value + 1, strlen(value));
        *text = value;
        value = NULL;
    }
    free(value);
    take(w, len);
    return rc;
}

static glint_result start(glint__webgpu *w, glint_error *err)
{
    char browser[4096];
    if (glint__webgpu_browser(browser, sizeof browser) != 0)
        return glint__fail(err, GLINT_ERR_UNSUPPORTED, "%s", browser);
    const char *tmp = getenv("TMPDIR");
    snprintf(w->dir, sizeof w->dir, "%s/glint-webgpu-XXXXXX",
             tmp && *tmp && strlen(tmp) < 40 ? tmp : "/tmp");
    if (!mkdtemp(w->dir)) {
        w->dir[0] = '\0';
        return glint__fail(err, GLINT_ERR_IO, "cannot make a folder for Chromium's profile: %s",
                           strerror(errno));
    }
    char page[128], profile[96];
    snprintf(page, sizeof page, "%s/glint.html", w->dir);
    snprintf(profile, sizeof profile, "--user-data-dir=%s/profile", w->dir);
    FILE *f = fopen(page, "w");
    if (!f || fputs("<!doctype html><meta charset=\"utf-8\"><title>glint shader --check"
                    "</title>\n", f) < 0 || fclose(f) != 0) {
        if (f)
            fclose(f);
        return glint__fail(err, GLINT_ERR_IO, "cannot write %s", page);
    }
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
        return glint__fail(err, GLINT_ERR_IO, "cannot make a pipe to Chromium");
    w->noise = tmpfile();
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        close(sv[0]);
        close(sv[1]);
        return glint__fail(err, GLINT_ERR_IO, "cannot start a process for Chromium");
    }
    if (pid == 0) {
        setpgid(0, 0);
        /* descriptors 3 and 4, the protocol's, both the child's end; fresh
         * copies first, so that neither is one of 3 and 4 (and closed) */
        int a = dup(sv[1]), b = dup(sv[1]);
        if (a < 0 || b < 0 || dup2(a, 3) < 0 || dup2(b, 4) < 0)
            _exit(126);
        if (a > 4)
            close(a);
        if (b > 4)
            close(b);
        int devnull = open("/dev/null", O_RDWR);
        if (devnull >= 0) {
            dup2(devnull, STDIN_FILENO);
            dup2(devnull, STDOUT_FILENO);
        }
        if (w->noise)
            dup2(fileno(w->noise), STDERR_FILENO);
        char *argv[] = {browser,
                        "--headless=new",
                        "--no-sandbox",
                        "--enable-unsafe-webgpu",
                        "--use-webgpu-adapter=swiftshader",
                        "--remote-debugging-pipe",
                        profile,
                        "--no-first-run",
                        "--no-default-browser-check",
                        "--disable-extensions",
                        "--disable-background-networking",
                        "--disable-component-update",
                        "about:blank",
                        NULL};
        execv(browser, argv);
        _exit(127);
    }
    close(sv[1]);
    w->pid = pid;
    w->fd = sv[0];

    const char *result;
    size_t len = 0;
    glint_result rc = command(w, 0, "Browser.getVersion", NULL, &result, &len, err);
    if (rc != GLINT_OK)
        return rc;
    char *product = string_at(member(result, "product")); /* "HeadlessChrome/156.0..." */
    const char *slash = product ? strchr(product, '/') : NULL;
    snprintf(w->driver, sizeof w->driver, "Chromium %s", slash ? slash + 1 : "(version unknown)");
    free(product);
    take(w, len);

    /* the page: the first target of type "page", attached flat */
    if ((rc = command(w, 0, "Target.getTargets", NULL, &result, &len, err)) != GLINT_OK)
        return rc;
    char target[64] = "";
    const char *infos = member(result, "targetInfos");
    if (infos && *(infos = space(infos)) == '[') {
        for (const char *p = space(infos + 1); *p == '{' && !target[0];) {
            char *type = string_at(member(p, "type")), *id = string_at(member(p, "targetId"));
            if (type && id && strcmp(type, "page") == 0)
                snprintf(target, sizeof target, "%.60s", id);
            free(type);
            free(id);
            if (!(p = skip_value(p)))
                break;
            p = space(p);
            if (*p == ',')
                p = space(p + 1);
        }
    }
    take(w, len);
    if (!target[0])
        return glint__fail(err, GLINT_ERR_IO, "Chromium opened no page");
    char params[320];
    snprintf(params, sizeof params, "{\"targetId\":\"%s\",\"flatten\":true}", target);
    if ((rc = command(w, 0, "Target.attachToTarget", params, &result, &len, err)) != GLINT_OK)
        return rc;
    char *session = string_at(member(result, "sessionId"));
    snprintf(w->session, sizeof w->session, "%.60s", session ? session : "");
    free(session);
    take(w, len);
    if (!w->session[0])
        return glint__fail(err, GLINT_ERR_IO, "Chromium gave no session for its page");
    /* a page from file:// is a secure context, as WebGPU wants */
    snprintf(params, sizeof params, "{\"url\":\"file://%s\"}", page);
    if ((rc = command(w, 1, "Page.navigate", params, &result, &len, err)) != GLINT_OK)
        return rc;
    take(w, len);
    char *ready;
    if ((rc = evaluate(w,
                       "new Promise((ok) => document.readyState === 'complete' ? ok('R') : "
                       "addEventListener('load', () => ok('R')))",
                       "loading the page", &ready, err)) != GLINT_OK)
        return rc;
    free(ready);
    return GLINT_OK;
}

void glint__webgpu_close(glint__webgpu *w)
{
    if (!w)
        return;
    if (w->pid > 0) {
        if (w->fd >= 0) {
            static const char bye[] = "{\"id\":999999,\"method\":\"Browser.close\"}";
            send(w->fd, bye, sizeof bye, MSG_NOSIGNAL); /* with the NUL */
        }
        int status;
        for (int k = 0; k < CLOSE_SECONDS * 20; k++) {
            pid_t r = waitpid(w->pid, &status, WNOHANG);
            if (r == w->pid || (r < 0 && errno != EINTR))
                break;
            struct timespec tick = {0, 50000000};
            nanosleep(&tick, NULL);
            if (k + 1 == CLOSE_SECONDS * 20) {
                kill(-w->pid, SIGKILL);
                waitpid(w->pid, &status, 0);
            }
        }
        kill(-w->pid, SIGKILL); /* what it left behind in its group */
    }
    if (w->fd >= 0)
        close(w->fd);
    if (w->noise)
        fclose(w->noise);
    if (w->dir[0])
        nftw(w->dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(w->in);
    free(w);
}

glint_result glint__webgpu_open(const float *c, size_t count, glint__webgpu **out,
                                glint_error *err)
{
    *out = NULL;
    if (count == 0 || count > ((size_t)1 << 26))
        return glint__fail(err, GLINT_ERR_INVALID, "WebGPU: %zu values", count);
    glint__webgpu *w = calloc(1, sizeof *w);
    if (!w)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    w->fd = -1;
    w->count = count;
    glint_result rc = start(w, err);
    char *said = NULL;
    if (rc == GLINT_OK)
        rc = evaluate(w, script, "its script", &said, err);
    free(said);
    said = NULL;
    if (rc == GLINT_OK) {
        glint__sink e = {0};
        glint__sink_put(&e, "glintOpen('");
        put_base64(&e, c, count * sizeof *c);
        glint__sink_put(&e, "')");
        if (e.failed)
            rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        else
            rc = evaluate(w, e.buf, "making the device", &said, err);
        free(e.buf);
    }
    if (rc != GLINT_OK) {
        glint__webgpu_close(w);
        return rc;
    }
    size_t len = strlen(w->driver);
    snprintf(w->driver + len, sizeof w->driver - len, ", WebGPU on %s", said[0] ? said : "?");
    free(said);
    *out = w;
    return GLINT_OK;
}

const char *glint__webgpu_driver(const glint__webgpu *w)
{
    return w->driver;
}

glint_result glint__webgpu_run(glint__webgpu *w, const char *module, const float *n,
                               size_t n_count, float *out, glint_error *err)
{
    glint__sink e = {0};
    glint__sink_put(&e, "glintRun(");
    put_json_string(&e, module);
    glint__sink_put(&e, ", [");
    for (size_t k = 0; k < n_count; k++)
        glint__sink_put(&e, "%s%.9g", k ? ", " : "", (double)n[k]);
    glint__sink_put(&e, "])");
    if (e.failed) {
        free(e.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    char *text;
    glint_result rc = evaluate(w, e.buf, "running the shader", &text, err);
    free(e.buf);
    if (rc != GLINT_OK)
        return rc;
    if (from_base64(text, out, n_count * w->count * sizeof *out) != 0)
        rc = glint__fail(err, GLINT_ERR_IO, "WebGPU in Chromium: the results were cut short");
    free(text);
    return rc;
}
