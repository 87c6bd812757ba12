/* The integer forms' names of 0.1 (glint/fixed.h): each is the renamed
 * function under its old name, so that callers keep linking for a release. */
#include "glint/fixed.h"

glint_result glint_q16_prepare(const glint_fixed_form *form, uint32_t n, glint_q16_lobe *out,
                               glint_error *err)
{
    return glint_q16_lobe_prepare(form, n, out, err);
}

uint32_t glint_lobe_q16(const glint_q16_lobe *lobe, int32_t c)
{
    return glint_q16_lobe_eval(lobe, c);
}

void glint_lobe_q16_batch(const glint_q16_lobe *lobe, const int32_t *c, uint32_t *out,
                          size_t count)
{
    glint_q16_lobe_batch(lobe, c, out, count);
}

double glint_q16_formula(const glint_q16_lobe *lobe, double c)
{
    return glint_q16_lobe_formula(lobe, c);
}

const char *glint_fixed_divider_format(glint_fixed_divider divider)
{
    return glint_fixed_divider_name(divider);
}

glint_result glint_fixed_format_parse(const char *format, glint_fixed_divider *out,
                                      glint_error *err)
{
    return glint_fixed_divider_parse(format, out, err);
}
