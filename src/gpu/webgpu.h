/* Private to the gpu module: WGSL compute shaders run on WebGPU in the
 * system's Chromium, headless, on SwiftShader (its WebGPU for the CPU).
 * glint drives the browser itself over the DevTools protocol on a pipe
 * (--remote-debugging-pipe: JSON messages, each ended by a NUL byte, on
 * the child's descriptors 3 and 4), from a page in a temporary folder
 * that is the browser's profile too, removed at the end. Nothing but
 * Chromium is needed: no Vulkan loader, no glslang, no Node.
 *
 *     glint__webgpu *w;
 *     if (glint__webgpu_open(c, count, &w, &err) == GLINT_OK) {
 *         glint__webgpu_run(w, module, ns, 4, out, &err);
 *         ... out[k * count + i] ...
 *         glint__webgpu_close(w);
 *     }
 *
 * The browser is GLINT_CHROMIUM when that is set, else the first of
 * chromium, chromium-browser, google-chrome on PATH. */
#ifndef GLINT_GPU_WEBGPU_H
#define GLINT_GPU_WEBGPU_H

#include <stddef.h>

#include "glint/result.h"

typedef struct glint__webgpu glint__webgpu;

/* The browser's path, 0; or -1 with why in path. */
int glint__webgpu_browser(char *path, size_t size);

/* The browser started, a WebGPU device made, c[0..count) in a storage
 * buffer on it. */
glint_result glint__webgpu_open(const float *c, size_t count, glint__webgpu **out,
                                glint_error *err);

/* "Chromium 156.0.8078.149, WebGPU on swiftshader (google)" */
const char *glint__webgpu_driver(const glint__webgpu *w);

/* A WGSL module (entry point glint_main, 64 lanes a workgroup, a 2D grid
 * of workgroups: i = id.x + id.y * 65535 * 64; binding 0 the c values,
 * 1 the results, 2 a uniform vec4 whose x is n) run at each of n[0..
 * n_count): out[k * count + i]. Tint's messages when it does not
 * compile. */
glint_result glint__webgpu_run(glint__webgpu *w, const char *module, const float *n,
                               size_t n_count, float *out, glint_error *err);

/* The browser closed (killed if it does not go), its folder removed. */
void glint__webgpu_close(glint__webgpu *w);

#endif
