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
 *         printf("%s at cos 0.9, n 10: %.9g\n", m->name, m->f64(m, 0.9, 10.0));
 *         return 0;
 *     }
 *
 * The public interface is these headers, all installed with the library,
 * and nothing else:
 *   glint/glint.h     this one: includes the others
 *   glint/version.h   GLINT_VERSION_STRING and its parts
 *   glint/export.h    GLINT_API and GLINT_DEPRECATED: how functions are marked
 *   glint/result.h    glint_result, glint_error: how every call fails
 *   glint/formula.h   the formula language: parse, evaluate, the syntax help
 *   glint/lobe.h      the models, built-in and from formulas: f64, f32 and
 *                     batch forms (exact and fast, each SIMD level), the
 *                     domain rules and each form's stated error
 *   glint/fixed.h     the integer forms: Q0.16 in and out, for hardware
 *                     and processors without floating point
 *   glint/analysis.h  the metrics against cos^n, sweeps over n, the f32
 *                     forms' measured error, fitting of parameters
 * They are stable within a minor version: 0.2.x releases keep them source
 * and binary compatible (the CMake package asks for the same minor version,
 * and the shared library's soname is libglint.so.0.2 while the major
 * version is 0). Everything under src/ (its headers included) is internal:
 * not installed, and free to change in any release.
 */
#ifndef GLINT_GLINT_H
#define GLINT_GLINT_H

#include "glint/version.h"
#include "glint/export.h"
#include "glint/result.h"
#include "glint/formula.h"
#include "glint/lobe.h"
#include "glint/fixed.h"
#include "glint/analysis.h"

#endif
