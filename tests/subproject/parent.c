/* A program of the parent project: it uses glint, and its own code is not
 * written for glint's warnings (the conversions below are implicit). */
#include <glint/glint.h>
#include <stdio.h>

int main(void)
{
    const glint_model *m = glint_model_find("schlick-mod");
    if (!m)
        return 1;
    double wide = m->f64(m, 0.9, 10.0);
    float narrow = wide;          /* -Wconversion: double to float */
    int percent = narrow * 100.0; /* -Wconversion: double to int */
    /* the paper's formula (1) at c = 0.9, n = 10: 0.9 / 2.85 = 0.31578... */
    double want = 0.9 / 2.85;
    printf("parent: schlick-mod(0.9; 10) = %.9g (%d %%)\n", wide, percent);
    return wide > want - 1e-15 && wide < want + 1e-15 && percent == 31 ? 0 : 1;
}
