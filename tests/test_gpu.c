/* The parts of glint gpu that need no driver: the targets and their
 * names, the harness's text, the counting of ACO's listings and of SPIR-V
 * modules (on listings and modules written out here by hand, from the
 * instruction sets' and SPIR-V's specifications); and that a measurement
 * in a process of its own is the one made in turn, with the driver where
 * there is one, or the same refusal without it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../src/gpu/gpu.h"
#include "../src/gpu/spirv.h"

static void targets_by_family_alias_and_isa(void **state)
{
    (void)state;
    assert_int_equal(glint_gpu_default_target_count(), 5);
    const char *defaults[] = {"polaris10", "vega10", "navi10", "navi21", "gfx1100"};
    const char *aliases[] = {"gcn4", "gcn5", "rdna1", "rdna2", "rdna3"};
    for (int i = 0; i < 5; i++) {
        assert_string_equal(glint_gpu_target_at((size_t)i)->name, defaults[i]);
        assert_int_equal(glint_gpu_target_find(defaults[i]), i);
        assert_int_equal(glint_gpu_target_find(aliases[i]), i);
    }
    assert_int_equal(glint_gpu_target_find("NAVI21"), 3);
    assert_int_equal(glint_gpu_target_find("gfx1030"), 3); /* the ISA: its first family */
    assert_int_equal(glint_gpu_target_find("gfx900"), 1);
    assert_true(glint_gpu_target_find("navi22") >= 5);
    assert_int_equal(glint_gpu_target_find("navi31"), 4); /* later Mesa's name for gfx1100 */
    assert_int_equal(glint_gpu_target_find("navi99"), -1);
    assert_int_equal(glint_gpu_target_find("bogus"), -1);
    assert_int_equal(glint_gpu_target_find(""), -1);
    assert_int_equal(glint_gpu_target_find(NULL), -1);
    assert_null(glint_gpu_target_at(glint_gpu_target_count()));
    char names[600];
    glint_gpu_target_names(names, sizeof names);
    assert_non_null(strstr(names, "polaris10 (gcn4)"));
    assert_non_null(strstr(names, "gfx1102"));
    char tiny[8];
    glint_gpu_target_names(tiny, sizeof tiny); /* cut, terminated */
    assert_true(strlen(tiny) < sizeof tiny);
}

static void harness_is_straight_line(void **state)
{
    (void)state;
    const char *fn = "float glint_x(float c, float n)\n{\n    return c;\n}\n";
    char *src = glint_gpu_harness(fn, "glint_x", 16);
    assert_non_null(src);
    assert_non_null(strstr(src, fn));
    int calls = 0;
    for (const char *p = src; (p = strstr(p, "= glint_x(glint_cs.v[i + ")); p++)
        calls++;
    assert_int_equal(calls, 16);
    assert_non_null(strstr(src, "glint_rs.v[i + 15u] = glint_x(glint_cs.v[i + 15u], glint_u.n);"));
    assert_null(strstr(src, "for ("));  /* no loop */
    assert_null(strstr(src, "+= "));   /* nothing summed after the lobe */
    free(src);
}

static void listings_are_counted(void **state)
{
    (void)state;
    /* ACO's listing as the driver gives it: a label, instructions after a
     * tab, their encodings after ';' */
    const char *text =
        "BB0:\n"
        "\ts_mov_b32 s0, s3                        ; be800303\n"
        "\ts_load_dwordx4 s[8:11], s[2:3], null    ; f4080201 fa000000\n"
        "\tv_lshl_add_u32 v0, s4, 6, v0            ; d7460000 04010c04\n"
        "\ts_waitcnt lgkmcnt(0)                    ; bf8cc07f\n"
        "\tbuffer_load_dword v1, v0, s[8:11], 0 offen ; e0301000 80020100\n"
        "\tv_log_f32_e32 v1, v1                    ; 7e024f01\n"
        "\tv_mul_f32_e32 v1, s0, v1                ; 10020200\n"
        "\tv_exp_f32_e32 v1, v1                    ; 7e024b01\n"
        "\tv_rcp_f32_e32 v2, v1                    ; 7e045501\n"
        "\ts_delay_alu instid0(VALU_DEP_1)         ; bf870091\n"
        "\ts_cbranch_execz BB2                     ; bf880003\n"
        "BB1:\n"
        "\tv_sqrt_f32_e32 v3, v2                   ; 7e066702\n"
        "\ts_and_b32 s1, s1, s2                    ; 87010201\n"
        "\ts_branch BB3                            ; bf820001\n"
        "BB2:\n"
        "\texp mrt0 v0, v0, v0, v0 done compr vm   ; f8001c0f 80800000\n"
        "\tv_cos_f16_e32 v4, v3                    ; 7e08c303\n"
        "\ts_endpgm                                ; bf810000\n";
    glint_gpu_isa_counts k = glint_gpu_count_isa(text);
    assert_int_equal(k.valu, 7);    /* lshl_add, log, mul, exp, rcp, sqrt, cos; not "exp mrt0" */
    assert_int_equal(k.trans, 5);   /* log, exp, rcp, sqrt, cos */
    assert_int_equal(k.salu, 2);    /* s_mov, s_and: not loads, waits, hints or the end */
    assert_int_equal(k.branches, 2);
    glint_gpu_isa_counts none = glint_gpu_count_isa("");
    assert_int_equal(none.valu + none.salu + none.trans + none.branches, 0);
}

/* A SPIR-V module by hand: header, the GLSL.std.450 import (id 1), one
 * function with a label, two ExtInst calls (Pow, Exp2), an FMul, a return. */
static void spirv_is_counted(void **state)
{
    (void)state;
    uint32_t w[64];
    size_t n = 0;
    w[n++] = 0x07230203;
    w[n++] = 0x00010300;
    w[n++] = 0;
    w[n++] = 100;
    w[n++] = 0;
    /* OpExtInstImport %1 "GLSL.std.450": 2 + 4 words of string */
    w[n++] = (6u << 16) | 11;
    w[n++] = 1;
    memcpy(&w[n], "GLSL.std.450\0\0\0\0", 16);
    n += 4;
    /* OpFunction %void %f None %fnty */
    w[n++] = (5u << 16) | 54, w[n++] = 2, w[n++] = 3, w[n++] = 0, w[n++] = 4;
    w[n++] = (2u << 16) | 248, w[n++] = 5;                                  /* OpLabel */
    w[n++] = (7u << 16) | 12, w[n++] = 6, w[n++] = 7, w[n++] = 1, w[n++] = 26, w[n++] = 8,
    w[n++] = 9;                                                             /* Pow */
    w[n++] = (6u << 16) | 12, w[n++] = 6, w[n++] = 10, w[n++] = 1, w[n++] = 29, w[n++] = 7;
    w[n++] = (5u << 16) | 133, w[n++] = 6, w[n++] = 11, w[n++] = 10, w[n++] = 10; /* OpFMul */
    w[n++] = (1u << 16) | 253;                                              /* OpReturn */
    w[n++] = (1u << 16) | 56;                                               /* OpFunctionEnd */
    glint__spirv_counts c;
    assert_int_equal(glint__spirv_count(w, n, &c), 0);
    assert_int_equal(c.instructions, 4); /* Pow, Exp2, FMul, Return: not the label */
    assert_int_equal(c.ext_calls, 2);
    assert_int_equal(c.ext[26], 1);
    assert_int_equal(c.ext[29], 1);
    assert_string_equal(glint__spirv_ext_name(26), "Pow");
    assert_string_equal(glint__spirv_ext_name(30), "Log2");
    assert_null(glint__spirv_ext_name(0));
    assert_null(glint__spirv_ext_name(500));
    /* not a module, a word count running past the end */
    w[0] = 0;
    assert_int_equal(glint__spirv_count(w, n, &c), -1);
    w[0] = 0x07230203;
    w[n - 1] = (9u << 16) | 56;
    assert_int_equal(glint__spirv_count(w, n, &c), -1);
    assert_int_equal(glint__spirv_count(w, 3, &c), -1);
}

/* glint_gpu_measure_start and _finish give glint_gpu_measure's answer:
 * every cost's bytes, the driver, the machine code (want_isa); or, without
 * a driver, the same result and message. */
static void measured_apart_is_measured_in_turn(void **state)
{
    (void)state;
    const glint_model *models[2] = {glint_model_find("schlick"), glint_model_find("phong")};
    int targets[2] = {0, 4};
    glint_gpu_request rq = {.models = models, .model_count = 2, .targets = targets,
                            .target_count = 2, .want_isa = 1};
    glint_gpu_report *a = NULL, *b = NULL;
    glint_error ea = {0}, eb = {0};
    glint_result ra = glint_gpu_measure(&rq, &a, &ea);
    glint_gpu_pending p;
    glint_gpu_measure_start(&p, &rq);
    char why[GLINT_ERROR_MESSAGE_SIZE];
    int available = glint_gpu_available(why, sizeof why);
    assert_int_equal(p.pid > 0, available);
    /* the request was copied: the caller's array may change; and the
     * driver hidden from here on, so that only the process's answer can
     * be the measurement (a measurement in turn now would be refused) */
    targets[0] = 3;
    char *saved = getenv("GLINT_VULKAN_DRIVER") ? strdup(getenv("GLINT_VULKAN_DRIVER")) : NULL;
    assert_int_equal(setenv("GLINT_VULKAN_DRIVER", "", 1), 0);
    glint_result rb = glint_gpu_measure_finish(&p, &b, &eb);
    if (saved)
        setenv("GLINT_VULKAN_DRIVER", saved, 1);
    else
        unsetenv("GLINT_VULKAN_DRIVER");
    free(saved);
    targets[0] = 0;
    assert_int_equal(ra, rb);
    assert_string_equal(ea.message, eb.message);
    assert_int_equal(a != NULL, b != NULL);
    if (a) {
        assert_int_equal(a->model_count, b->model_count);
        assert_int_equal(a->target_count, b->target_count);
        assert_memory_equal(a->cost, b->cost, (2 * 2 + 1) * sizeof *a->cost);
        assert_memory_equal(a->reference, b->reference, 2 * sizeof *a->reference);
        assert_memory_equal(a->targets, b->targets, 2 * sizeof *a->targets);
        assert_memory_equal(a->wave_size, b->wave_size, 2 * sizeof *a->wave_size);
        assert_string_equal(a->driver, b->driver);
        assert_non_null(a->isa);
        assert_non_null(b->isa);
        assert_string_equal(a->isa, b->isa);
        assert_true(a->cost[0].exported.valu > 0);
    }
    glint_gpu_report_free(a);
    glint_gpu_report_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(targets_by_family_alias_and_isa),
        cmocka_unit_test(harness_is_straight_line),
        cmocka_unit_test(listings_are_counted),
        cmocka_unit_test(spirv_is_counted),
        cmocka_unit_test(measured_apart_is_measured_in_turn),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
