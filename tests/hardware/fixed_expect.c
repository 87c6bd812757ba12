/* What the library's integer form gives, for the hardware tests to hold
 * the exported C and Verilog to:
 *   fixed_expect MODEL q16|q16-newton N c       the C inputs, one result a line
 *   fixed_expect MODEL q16|q16-newton N v DIR   DIR/cvals.hex, DIR/expect.hex and
 *                                               (lut256) DIR/value.hex, delta.hex
 * N is passed to the exported function as is (0 and 5000 test its clamp);
 * the library is prepared at N clamped into [1, 4096]. The inputs are
 * every c in [0, 65536] and beyond it both ways. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glint/fixed.h"
#include "glint/lobe.h"

static const int32_t c_extra[] = {-1, -65536, INT32_MIN, 65537, 100000, INT32_MAX};
static const uint32_t v_extra[] = {65537, 98304, 131071};

static FILE *open_in(const char *dir, const char *name)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    return f;
}

int main(int argc, char **argv)
{
    if (argc < 5 || (strcmp(argv[4], "v") == 0 && argc < 6)) {
        fprintf(stderr, "usage: fixed_expect MODEL q16|q16-newton N c|v [DIR]\n");
        return 2;
    }
    glint_error err;
    glint_fixed_divider div;
    glint_fixed_form form;
    if (glint_fixed_divider_parse(argv[2], &div, &err) != GLINT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 2;
    }
    if (glint_fixed_lut_parse(argv[1], &form, &err) != GLINT_OK) {
        const glint_model *m = glint_model_find(argv[1]);
        if (!m || glint_fixed_form_of(m, div, &form, &err) != GLINT_OK) {
            fprintf(stderr, "%s: no integer form\n", argv[1]);
            return 2;
        }
    }
    unsigned long n = strtoul(argv[3], NULL, 10);
    uint32_t nl = n < 1 ? 1u : n > 4096 ? 4096u : (uint32_t)n;
    glint_q16_lobe lobe;
    if (glint_q16_lobe_prepare(&form, nl, &lobe, &err) != GLINT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    if (strcmp(argv[4], "c") == 0) {
        for (int32_t c = 0; c <= 65536; c++)
            printf("%u\n", glint_q16_lobe_eval(&lobe, c));
        for (size_t i = 0; i < sizeof c_extra / sizeof c_extra[0]; i++)
            printf("%u\n", glint_q16_lobe_eval(&lobe, c_extra[i]));
        return 0;
    }
    FILE *cv = open_in(argv[5], "cvals.hex"), *ex = open_in(argv[5], "expect.hex");
    for (uint32_t c = 0; c <= 65536; c++) {
        fprintf(cv, "%05x\n", c);
        fprintf(ex, "%05x\n", glint_q16_lobe_eval(&lobe, (int32_t)c));
    }
    for (size_t i = 0; i < sizeof v_extra / sizeof v_extra[0]; i++) {
        fprintf(cv, "%05x\n", v_extra[i]);
        fprintf(ex, "%05x\n", glint_q16_lobe_eval(&lobe, (int32_t)v_extra[i]));
    }
    fclose(cv);
    fclose(ex);
    if (form.kind == GLINT_FIXED_LUT256) {
        FILE *v = open_in(argv[5], "value.hex"), *d = open_in(argv[5], "delta.hex");
        for (int i = 0; i < 256; i++) {
            fprintf(v, "%x\n", lobe.value[i]);
            fprintf(d, "%x\n", lobe.delta[i]);
        }
        fclose(v);
        fclose(d);
    }
    return 0;
}
