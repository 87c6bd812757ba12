/* glint/glint.h — everything glint offers, in one include.
 *
 * glint evaluates the specular lobe of the Blinn/Phong model, cos^n, and its
 * cheap approximations. Link with `pkg-config --cflags --libs glint` or
 * `find_package(glint)` and `target_link_libraries(app glint::glint)`.
 *
 *     #include <glint/glint.h>
 *     #include <stdio.h>
 *
 *     int main(void) {
 *         const glint_model *m = glint_model_find("schlick-mod");
 *         printf("%s at cos 0.9, n 10: %.9g\n", m->name, m->f64(0.9, 10.0));
 *         return 0;
 *     }
 */
#ifndef GLINT_GLINT_H
#define GLINT_GLINT_H

#include "glint/version.h"
#include "glint/result.h"
#include "glint/lobe.h"
#include "glint/analysis.h"

#endif
