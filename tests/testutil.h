/* Helpers shared by the tests: ULP distances computed independently of the
 * library, the list of exponents the documented bounds cover, and models
 * from text that must parse. */
#ifndef GLINT_TESTUTIL_H
#define GLINT_TESTUTIL_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glint/lobe.h"

/* The exponents GLINT_LOBE_ULP_TABLE was measured at. */
static const float test_ulp_exponents[] = {1, 2, 5, 10, 50, 100, 1000};
#define TEST_ULP_EXPONENT_COUNT (sizeof test_ulp_exponents / sizeof test_ulp_exponents[0])

/* The spacing of floats at magnitude |x| (x a double, not yet rounded):
 * 2^(e-23) for x in [2^e, 2^(e+1)), and 2^-149 below FLT_MIN. */
static inline double test_float_ulp(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    int e = (int)((bits >> 52) & 0x7ff) - 1023; /* |x| in [2^e, 2^(e+1)) */
    if (e < -126)
        return 0x1p-149;
    uint64_t ulp_bits = (uint64_t)(e - 23 + 1023) << 52;
    double ulp;
    memcpy(&ulp, &ulp_bits, sizeof ulp);
    return ulp;
}

/* 1 / test_float_ulp(x), exactly (a power of two). */
static inline double test_float_inv_ulp(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    int e = (int)((bits >> 52) & 0x7ff) - 1023;
    if (e < -126)
        return 0x1p149;
    uint64_t inv_bits = (uint64_t)(23 - e + 1023) << 52;
    double inv;
    memcpy(&inv, &inv_bits, sizeof inv);
    return inv;
}

/* |got - want| in units of the last place of the float nearest want.
 * Both NaN: 0; one NaN or an infinity that differs: infinity. */
static inline double test_ulp_error(float got, double want)
{
    if (isnan(want) || isnan(got))
        return isnan(want) && isnan(got) ? 0.0 : INFINITY;
    if ((double)got == want)
        return 0.0;
    if (isinf(want) || isinf(got))
        return INFINITY;
    return fabs((double)got - want) / test_float_ulp(want);
}

static inline float test_float_from_bits(unsigned bits)
{
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

/* VAR=K in the environment: check every K-th input of an exhaustive sweep. */
static inline unsigned test_stride(const char *var)
{
    const char *s = getenv(var);
    long k = s ? strtol(s, NULL, 10) : 1;
    return k >= 1 ? (unsigned)k : 1u;
}

/* A model from spec that must parse (the caller frees it): a test whose
 * own model does not parse stops there, with the message. */
static inline glint_model *test_model_parse(const char *spec)
{
    glint_model *m = NULL;
    glint_error err;
    if (glint_model_parse(spec, &m, &err) != GLINT_OK) {
        fprintf(stderr, "'%s': %s\n", spec, err.message);
        abort();
    }
    return m;
}

#endif
