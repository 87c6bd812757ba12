/* The compute shader that makes a compiler's figures mean the lobe, and
 * the counting of the machine code it gives back (docs/GPU.md). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../shader/sink.h"
#include "gpu.h"

/* Straight-line code (no loop: ACO weights loop bodies by a fixed factor),
 * each evaluation's c loaded from its own element (nothing the compiler
 * can fold or share between evaluations), n a push constant (a uniform,
 * as a material's exponent is), each result stored to its own element
 * (kept live, and not summed: an add after the lobe could fuse with its
 * last multiply). */
char *glint_gpu_harness(const char *function_source, const char *function_name,
                        int evaluations)
{
    glint__sink s = {0};
    glint__sink_put(&s,
                    "#version 450\n"
                    "// glint gpu: %d evaluations of %s per lane\n"
                    "layout(local_size_x = 64) in;\n"
                    "layout(std430, set = 0, binding = 0) readonly buffer glint_in { float v[]; } "
                    "glint_cs;\n"
                    "layout(std430, set = 0, binding = 1) writeonly buffer glint_out { float v[]; "
                    "} glint_rs;\n"
                    "layout(push_constant) uniform glint_push { float n; } glint_u;\n\n"
                    "%s\n"
                    "void main()\n{\n"
                    "    uint i = gl_GlobalInvocationID.x * %du;\n",
                    evaluations, function_name, function_source, evaluations);
    for (int k = 0; k < evaluations; k++)
        glint__sink_put(&s, "    glint_rs.v[i + %du] = %s(glint_cs.v[i + %du], glint_u.n);\n", k,
                        function_name, k);
    glint__sink_put(&s, "}\n");
    if (s.failed) {
        free(s.buf);
        return NULL;
    }
    return s.buf;
}

static int starts(const char *m, const char *prefix)
{
    return strncmp(m, prefix, strlen(prefix)) == 0;
}

/* Scalar instructions that are not ALU work: waits, hints, memory and the
 * program's end. */
static int scalar_other(const char *m)
{
    static const char *const prefixes[] = {
        "s_waitcnt", "s_nop",    "s_endpgm",  "s_clause", "s_delay_alu", "s_code_end",
        "s_inst_prefetch", "s_set_inst_prefetch", "s_sendmsg", "s_load_", "s_buffer_",
        "s_store_", "s_dcache", "s_icache", "s_memtime", "s_memrealtime", "s_sleep",
        "s_setprio", "s_barrier", "s_ttrace", "s_trap"};
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
        if (starts(m, prefixes[i]))
            return 1;
    return 0;
}

static int is_branch(const char *m)
{
    return starts(m, "s_branch") || starts(m, "s_cbranch") || starts(m, "s_setpc") ||
           starts(m, "s_swappc");
}

static int is_transcendental(const char *m)
{
    static const char *const ops[] = {"v_exp_", "v_log_", "v_rcp_", "v_rsq_",
                                      "v_sqrt_", "v_sin_", "v_cos_"};
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
        if (starts(m, ops[i]))
            return 1;
    return 0;
}

/* ACO's listing: a label line ("BB0:"), or an instruction after a tab,
 * its encoding after ';'. */
glint_gpu_isa_counts glint_gpu_count_isa(const char *text)
{
    glint_gpu_isa_counts k = {0};
    for (const char *line = text; line && *line;) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        const char *p = line;
        while (p < line + len && (*p == ' ' || *p == '\t'))
            p++;
        char m[48];
        size_t w = 0;
        while (p < line + len && w + 1 < sizeof m && (isalnum((unsigned char)*p) || *p == '_'))
            m[w++] = *p++;
        m[w] = '\0';
        int instruction = w > 2 && m[1] == '_' && p < line + len && *p != ':';
        if (instruction || (w > 2 && m[1] == '_' && p == line + len)) {
            if (m[0] == 'v')
                k.valu++, k.trans += is_transcendental(m);
            else if (m[0] == 's' && is_branch(m))
                k.branches++;
            else if (m[0] == 's' && !scalar_other(m))
                k.salu++;
        }
        line += len + (end != NULL);
    }
    return k;
}
