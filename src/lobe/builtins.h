/* Private to the lobe layer: the built-in model table, one row a model, in
 * table order. Everything per model is generated from this list: the
 * table's rows (models.c), the kernels and batch tables of every SIMD level
 * (kernels.inc, kernels_fast.inc), the public per-model functions. Adding a
 * model is one row (plus its kernels for a K row, which must then define
 * glint__k_<fname> and glint__kf_<fname>, and its id in glint_model_id:
 * a missing one is a compile error).
 *
 * K(ID, fname, name, printed, stable, mul, add, div, transc, color, origin)
 *   a row with hand-written kernels; `stable` is the formula the kernels and
 *   the f64 function compute (sums of non-negative terms in 1 - c, so that
 *   nothing cancels as n grows), `printed` the one published.
 * F(name, printed, stable, params, bounds, flags, color, origin)
 *   a row computed from its formula (glint/formula.h); `params` the
 *   parameters' values or definitions ("m = 4, a = n / m"), `bounds` where a
 *   fit may take them ("a >= 0, m >= 1"). Its operation count is counted
 *   from the compiled formula.
 * Operation counts are per evaluation with what depends on n alone hoisted
 * (see glint_op_count); comparisons, min, max and selects count as adds. */
#ifndef GLINT_LOBE_BUILTINS_H
#define GLINT_LOBE_BUILTINS_H

#define GLINT__BUILTINS(K, F)                                                                  \
    K(GLINT_MODEL_PHONG, phong, "phong", "c^n", "c^n", 0, 0, 0, 1, 0x000000,                   \
      "the reference lobe: B. T. Phong, Illumination for computer generated pictures, "         \
      "CACM 18(6), 1975; with c = N.H, J. F. Blinn, Models of light reflection for computer "  \
      "synthesized pictures, SIGGRAPH 1977")                                                    \
    K(GLINT_MODEL_SCHLICK, schlick, "schlick", "c / (n - n c + c)", "c / (c + n (1 - c))", 1,  \
      2, 1, 0, 0x0072B2,                                                                        \
      "C. Schlick, A fast alternative to Phong's specular model, Graphics Gems IV, 1994 "      \
      "(lygia's powFast is this function)")                                                     \
    K(GLINT_MODEL_SCHLICK_MOD, schlick_mod, "schlick-mod", "c / (0.5 n (1 - c^2) + n - n c + c)", \
      "c / (c + n (1 - c) (1.5 + 0.5 c))", 3, 3, 1, 0, 0xD55E00,                               \
      "the seed paper, Modification of Schlick's BRDF (in Ukrainian), formula (1)")            \
    K(GLINT_MODEL_SG, sg, "sg", "exp(n (c - 1))", "exp(-n (1 - c))", 1, 1, 0, 1, 0x009E73,     \
      "spherical-Gaussian form (S. Lagarde, 2012)")                                             \
    K(GLINT_MODEL_SCHLICK2, schlick2, "schlick2", "c / (n - n c + c + 0.5 n (n - 1) (1 - c)^2)", \
      "c / (c + n (1 - c) (1 + 0.5 (n - 1) (1 - c)))", 3, 3, 1, 0, 0xCC79A7,                   \
      "glint: the rational of Schlick's form whose expansion at c = 1 matches c^n to second "  \
      "order")                                                                                  \
    F("ue4-mobile", "exp((n + 0.775) (c - 1))", "exp(-(n + 0.775) (1 - c))", "", "", 0u,         \
      0xE69F00, "Unreal Engine 4's mobile PhongApprox (Epic Games): the sg-a family at a = 0.775") \
    F("lyon", "max(0, 1 - (n / 4) (1 - c))^4", "max(0, 1 - (n / 4) (1 - c))^4", "", "", 0u,       \
      0x56B4E9,                                                                                 \
      "R. F. Lyon, Phong shading reformulation for hardware renderer simplification, Apple "    \
      "Technical Report 43, 1993 (its gamma = 2^k, here 4)")                                    \
    F("kuijk-blake",                                                                            \
      "acos(c) < a ? 1 - acos(c)^2 / (a b) : acos(c) < b ? (acos(c) - b)^2 / (b (b - a)) : 0",  \
      "acos(c) < a ? 1 - acos(c)^2 / (a b) : acos(c) < b ? (acos(c) - b)^2 / (b (b - a)) : 0",  \
      "a = (n + 5.6) / (n (0.09 n + 5.2)), b = (n + 65) / (5 n + 31.7)", "", 0u, 0x999933,       \
      "A. A. M. Kuijk, E. H. Blake, Faster Phong shading via angular interpolation, Computer "  \
      "Graphics Forum 8(4), 1989 (the angle acos c in radians; continuous at a)")               \
    F("schlick-mod-k", "c / (k n (1 - c^2) + n - n c + c)",                                     \
      "c / (c + n (1 - c) (1 + k (1 + c)))", "k = 0.5", "k >= 0", GLINT_MODEL_FAMILY, 0x882255, \
      "the seed paper's formula (1) with its 0.5 as a parameter k")                            \
    F("sg-a", "exp((n + a) (c - 1))", "exp(-(n + a) (1 - c))", "a = 0.775", "",                \
      GLINT_MODEL_FAMILY, 0x44AA99,                                                             \
      "the spherical Gaussian with an exponent offset a; Unreal Engine 4's mobile "             \
      "PhongApprox is a = 0.775")                                                               \
    F("pow-trunc", "max(0, 1 - a (1 - c))^m", "max(0, 1 - a (1 - c))^m", "m = 4, a = n / m",   \
      "a >= 0, m >= 1", GLINT_MODEL_FAMILY, 0x332288,                                           \
      "a truncated power, m a power of two (log2 m squarings): a = n / m is Lyon's; "           \
      "C. Guardado and P. Beaudoin (ShaderX, 2002) choose a by minimax, as glint fit does")

#endif
