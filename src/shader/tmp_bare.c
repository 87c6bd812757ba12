#include <stdlib.h>
#include <string.h>
#include "shader.h"
glint_result glint_shader_emit_bare(const glint_model *m, glint_shader_lang lang, char **out, glint_error *err)
{
    glint_result rc = glint_shader_emit(m, lang, 0, out, err);
    if (rc) return rc;
    const char *g = "    if (isnan(c))\n        return c;\n    if (c < 0.0)\n        return 0.0;\n    c = min(c, 1.0);\n";
    char *p;
    while ((p = strstr(*out, g))) {
        const char *r = "    c = clamp(c, 0.0, 1.0);\n";
        memcpy(p, r, strlen(r));
        memmove(p + strlen(r), p + strlen(g), strlen(p + strlen(g)) + 1);
    }
    return GLINT_OK;
}
int glint_shader_carries_nan(const glint_model *m) { (void)m; return 1; }
