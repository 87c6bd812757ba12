/* Built against an installed glint, the way another project would use it. */
#include <glint/glint.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    const glint_model *m = glint_model_find("schlick-mod");
    if (!m)
        return 1;
    /* the paper's formula (1) at c = 0.9, n = 10, by hand: 0.9 / 2.85 */
    double want = 0.9 / 2.85, got = m->f64(m, 0.9, 10.0);
    float in[3] = {0.9f, -1.0f, 1.0f}, out[3];
    glint_error err;
    if (glint_model_batch_checked(m, in, 10.0f, out, 3, &err) != GLINT_OK)
        return 1;
    if (glint_model_batch_checked(m, in, -1.0f, out, 3, &err) != GLINT_ERR_DOMAIN ||
        !strstr(err.message, "exponent"))
        return 1;
    /* the same as a formula of one's own, with a parameter */
    glint_model *mine;
    if (glint_model_parse("mine = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5", &mine, &err) !=
        GLINT_OK)
        return 1;
    double typed = mine->f64(mine, 0.9, 10.0);
    glint_model_free(mine);
    int ok = got > want - 1e-15 && got < want + 1e-15 && out[1] == 0.0f && out[2] == 1.0f &&
             typed > want - 1e-15 && typed < want + 1e-15;
    printf("glint %s: %s(0.9; 10) = %.9g (%s)\n", GLINT_VERSION_STRING, m->name, got,
           ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
