/* Built against an installed glint, the way another project would use it. */
#include <glint/glint.h>
#include <math.h>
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
    /* the metrics: sg = exp(n (c - 1)) falls to 0.5 at c = 1 - ln 2 / n, and
     * its energy over cos^n's is (n + 1)(1 - e^-n) / n */
    glint_metrics mt;
    if (glint_metrics_compute(glint_model_find("sg"), 10.0, &mt, &err) != GLINT_OK)
        return 1;
    double half = acos(1.0 - log(2.0) / 10.0) * 180.0 / acos(-1.0);
    double energy = 11.0 * (1.0 - exp(-10.0)) / 10.0;
    int metrics_ok = fabs(mt.half_width_deg - half) <= 1e-6 * half &&
                     fabs(mt.energy_ratio - energy) <= 1e-6 * energy;
    /* fitting: sg-a = exp((n + a)(c - 1)) has energy ratio 1 where
     * k = n + a solves k = (n + 1)(1 - e^-k), found here by iteration */
    glint_fit_desc fd = {.model = glint_model_find("sg-a"), .n = 10.0,
                         .metric = GLINT_METRIC_ENERGY_RATIO};
    glint_fit_result fit;
    if (glint_fit(&fd, &fit, &err) != GLINT_OK)
        return 1;
    double k = 11.0;
    for (int i = 0; i < 50; i++)
        k = 11.0 * (1.0 - exp(-k));
    int fit_ok = fit.count == 1 && fabs(fit.param[0] - (k - 10.0)) <= 1e-4 &&
                 fabs(fit.value - 1.0) <= 1e-6;
    int ok = got > want - 1e-15 && got < want + 1e-15 && out[1] == 0.0f && out[2] == 1.0f &&
             typed > want - 1e-15 && typed < want + 1e-15 && metrics_ok && fit_ok;
    printf("glint %s: %s(0.9; 10) = %.9g, sg half width %.9g (%.9g), sg-a fitted a = %.9g "
           "(%.9g): %s\n",
           GLINT_VERSION_STRING, m->name, got, mt.half_width_deg, half, fit.param[0], k - 10.0,
           ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
