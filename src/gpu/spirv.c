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

static void init_once(void)
{
    if (!initialised) {
        glslang_initialize_process();
        initialised = 1;
    }
}

static glslang_input_t input_for(glslang_stage_t stage, const char *code)
{
    glslang_input_t in = {
        .language = GLSLANG_SOURCE_GLSL,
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

static glint_result compile_many(const char *const *sources, const int *stages, int count,
                                 glint__spirv *out, glint_error *err)
{
    memset(out, 0, (size_t)count * sizeof *out);
    init_once();
    glslang_shader_t *shader[2] = {NULL, NULL};
    glslang_program_t *program = NULL;
    glint_result rc = GLINT_OK;
    char log[400];
    if (count < 1 || count > 2)
        return glint__fail(err, GLINT_ERR_INVALID, "one or two stages");
    glslang_input_t in[2];
    program = glslang_program_create();
    if (!program)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    for (int k = 0; k < count; k++) {
        glslang_stage_t st = stages[k] == GLINT__SPIRV_COMPUTE    ? GLSLANG_STAGE_COMPUTE
                             : stages[k] == GLINT__SPIRV_VERTEX ? GLSLANG_STAGE_VERTEX
                                                                : GLSLANG_STAGE_FRAGMENT;
        in[k] = input_for(st, sources[k]);
        shader[k] = glslang_shader_create(&in[k]);
        if (!shader[k]) {
            rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
            goto done;
        }
        /* the --full program's plain uniforms, as OpenGL takes them: in
         * one default uniform block, bindings and locations assigned */
        glslang_shader_set_options(shader[k], GLSLANG_SHADER_AUTO_MAP_BINDINGS |
                                                  GLSLANG_SHADER_AUTO_MAP_LOCATIONS |
                                                  GLSLANG_SHADER_VULKAN_RULES_RELAXED);
        if (!glslang_shader_preprocess(shader[k], &in[k]) ||
            !glslang_shader_parse(shader[k], &in[k])) {
            first_lines(glslang_shader_get_info_log(shader[k]), log, sizeof log);
            rc = glint__fail(err, GLINT_ERR_INVALID, "glslang: %s", log);
            goto done;
        }
        glslang_program_add_shader(program, shader[k]);
    }
    if (!glslang_program_link(program, GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT) ||
        !glslang_program_map_io(program)) {
        first_lines(glslang_program_get_info_log(program), log, sizeof log);
        rc = glint__fail(err, GLINT_ERR_INVALID, "glslang (link): %s", log);
        goto done;
    }
    for (int k = 0; k < count; k++) {
        glslang_spv_options_t opt = {
            .disable_optimizer = 0, /* spirv-opt's performance passes, as glslc -O */
            .validate = 1,
        };
        glslang_program_SPIRV_generate_with_options(program, in[k].stage, &opt);
        const char *msg = glslang_program_SPIRV_get_messages(program);
        size_t words = glslang_program_SPIRV_get_size(program);
        if (!words) {
            first_lines(msg, log, sizeof log);
            rc = glint__fail(err, GLINT_ERR_INVALID, "glslang (SPIR-V): %s", log);
            goto done;
        }
        out[k].words = words;
        out[k].code = malloc(words * sizeof(uint32_t));
        if (!out[k].code) {
            rc = glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
            goto done;
        }
        glslang_program_SPIRV_get(program, out[k].code);
    }
done:
    if (program)
        glslang_program_delete(program);
    for (int k = 0; k < count; k++)
        if (shader[k])
            glslang_shader_delete(shader[k]);
    if (rc != GLINT_OK)
        for (int k = 0; k < count; k++) {
            free(out[k].code);
            out[k].code = NULL;
            out[k].words = 0;
        }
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
        glint_result rc = compile_many(&sources[k], &stages[k], 1, &out[k], err);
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
