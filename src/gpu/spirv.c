/* GLSL to SPIR-V in process (glslang's C interface), and counting what
 * the SPIR-V holds. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>

#include "../common/error.h"
#include "spirv.h"

static int initialised;

#ifndef GLINT_GLSLANG_ENTRY_POINT
/* src/gpu/hlsl_entry.cpp: what glslang 13's C interface does */
void glint__glslang_set_entry_point(glslang_shader_t *shader, const char *name);
#define glslang_shader_set_entry_point glint__glslang_set_entry_point
#endif

static void init_once(void)
{
    if (!initialised) {
        glslang_initialize_process();
        initialised = 1;
    }
}

static glslang_input_t input_for(glslang_source_t language, glslang_stage_t stage,
                                  const char *code)
{
    glslang_input_t in = {
        .language = language,
        .stage = stage,
        .client = GLSLANG_CLIENT_VULKAN,
        .client_version = GLSLANG_TARGET_VULKAN_1_1,
        .target_language = GLSLANG_TARGET_SPV,
        .target_language_version = GLSLANG_TARGET_SPV_1_3,
        .code = code,
        .default_version = 450,
        .default_profile = GLSLANG_CORE_PROFILE,
        .force_default_version_and_profile = 0,
        .forward_compatible = 0,
        .messages = GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT,
        .resource = glslang_default_resource(),
    };
    if (language == GLSLANG_SOURCE_HLSL)
        in.messages = (glslang_messages_t)(in.messages | GLSLANG_MSG_READ_HLSL_BIT);
    return in;
}

/* The log on one line, for a message. */
static void first_lines(const char *log, char *buf, size_t size)
{
    snprintf(buf, size, "%s", log && *log ? log : "(no message)");
    for (char *p = buf; *p; p++)
        if (*p == '\n' && p[1] == '\0')
            *p = '\0';
        else if (*p == '\n')
            *p = ' ';
}

/* One stage, a program of its own. */
static glint_result compile_one(glslang_source_t language, const char *source, int stage,
                                glint__spirv *out, glint_error *err)
{
    memset(out, 0, sizeof *out);
    init_once();
    char log[400];
    glslang_stage_t st = stage == GLINT__SPIRV_COMPUTE  ? GLSLANG_STAGE_COMPUTE
                         : stage == GLINT__SPIRV_VERTEX ? GLSLANG_STAGE_VERTEX
                                                        : GLSLANG_STAGE_FRAGMENT;
    glslang_input_t in = input_for(language, st, source);
    glslang_program_t *program = glslang_program_create();
    glslang_shader_t *shader = program ? glslang_shader_create(&in) : NULL;
    glint_result rc = GLINT_OK;
    if (!shader) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    /* the --full program's plain uniforms, as OpenGL takes them: in one
     * default uniform block, bindings and locations assigned */
    glslang_shader_set_options(shader, GLSLANG_SHADER_AUTO_MAP_BINDINGS |
                                           GLSLANG_SHADER_AUTO_MAP_LOCATIONS |
                                           GLSLANG_SHADER_VULKAN_RULES_RELAXED);
    if (language == GLSLANG_SOURCE_HLSL)
        glslang_shader_set_entry_point(shader, "main");
    if (!glslang_shader_preprocess(shader, &in) || !glslang_shader_parse(shader, &in)) {
        first_lines(glslang_shader_get_info_log(shader), log, sizeof log);
        rc = glint__fail(err, GLINT_ERR_INVALID, "glslang: %s", log);
        goto done;
    }
    glslang_program_add_shader(program, shader);
    if (!glslang_program_link(program, GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT) ||
        !glslang_program_map_io(program)) {
        first_lines(glslang_program_get_info_log(program), log, sizeof log);
        rc = glint__fail(err, GLINT_ERR_INVALID, "glslang (link): %s", log);
        goto done;
    }
    glslang_spv_options_t opt = {
        .disable_optimizer = 0, /* spirv-opt's performance passes, as glslc -O */
        .validate = 1,
    };
    glslang_program_SPIRV_generate_with_options(program, st, &opt);
    size_t words = glslang_program_SPIRV_get_size(program);
    if (!words) {
        first_lines(glslang_program_SPIRV_get_messages(program), log, sizeof log);
        rc = glint__fail(err, GLINT_ERR_INVALID, "glslang (SPIR-V): %s", log);
        goto done;
    }
    out->code = malloc(words * sizeof(uint32_t));
    if (!out->code) {
        rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        goto done;
    }
    out->words = words;
    glslang_program_SPIRV_get(program, out->code);
done:
    if (program)
        glslang_program_delete(program);
    if (shader)
        glslang_shader_delete(shader);
    return rc;
}

/* Each stage a program of its own: glslang's C interface keeps one SPIR-V
 * buffer per program and appends each stage's module to it. */
glint_result glint__spirv_compile(const char *const *sources, const int *stages, int count,
                                  glint__spirv *out, glint_error *err)
{
    if (count < 1 || count > 2)
        return glint__fail(err, GLINT_ERR_INVALID, "one or two stages");
    memset(out, 0, (size_t)count * sizeof *out);
    for (int k = 0; k < count; k++) {
        glint_result rc = compile_one(GLSLANG_SOURCE_GLSL, sources[k], stages[k], &out[k], err);
        if (rc != GLINT_OK) {
            for (int j = 0; j < k; j++) {
                free(out[j].code);
                out[j].code = NULL;
                out[j].words = 0;
            }
            return rc;
        }
    }
    return GLINT_OK;
}

/* glslang's HLSL front end: the compute shader's entry point is main (the
 * C interface names no other). */
glint_result glint__spirv_compile_hlsl(const char *source, glint__spirv *out, glint_error *err)
{
    return compile_one(GLSLANG_SOURCE_HLSL, source, GLINT__SPIRV_COMPUTE, out, err);
}
