/* The names of 0.1 that 0.2 renamed, called as an older program calls
 * them: they must still link against the installed library and give what
 * the new names give. run.sh also compiles this with
 * -Werror=deprecated-declarations, which must fail: each carries the
 * deprecation attribute. */
#include <glint/fixed.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    int ok = 1;
    glint_fixed_divider div = GLINT_FIXED_DIVIDE;
    glint_error err;
    /* the divider's names, both ways */
    ok &= glint_fixed_format_parse("q16-newton", &div, &err) == GLINT_OK &&
          div == GLINT_FIXED_NEWTON;
    ok &= glint_fixed_format_parse("q17", &div, &err) == GLINT_ERR_DOMAIN;
    ok &= strcmp(glint_fixed_divider_format(GLINT_FIXED_NEWTON), "q16-newton") == 0 &&
          strcmp(glint_fixed_divider_format(GLINT_FIXED_DIVIDE), "q16") == 0;
    /* schlick at n = 1 is c / (c + (1 - c)) = c: every input gives itself,
     * through the old and the new names alike */
    glint_fixed_form form = {.kind = GLINT_FIXED_SCHLICK};
    glint_q16_lobe old_lobe, new_lobe;
    ok &= glint_q16_prepare(&form, 1, &old_lobe, &err) == GLINT_OK;
    ok &= glint_q16_lobe_prepare(&form, 1, &new_lobe, &err) == GLINT_OK;
    ok &= glint_q16_prepare(&form, 0, &old_lobe, &err) == GLINT_ERR_DOMAIN;
    ok &= glint_q16_prepare(&form, 1, &old_lobe, &err) == GLINT_OK;
    int32_t c[5] = {0, 1, 32768, 65535, 65536};
    uint32_t got[5];
    glint_lobe_q16_batch(&old_lobe, c, got, 5);
    for (int i = 0; i < 5; i++) {
        ok &= got[i] == (uint32_t)c[i] && glint_lobe_q16(&old_lobe, c[i]) == (uint32_t)c[i] &&
              glint_q16_lobe_eval(&new_lobe, c[i]) == (uint32_t)c[i];
        double f = c[i] / 65536.0;
        ok &= glint_q16_formula(&old_lobe, f) == glint_q16_lobe_formula(&new_lobe, f);
    }
    ok &= glint_q16_formula(&old_lobe, 0.25) == 0.25;
    printf("glint's 0.1 names: %s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
