/* The integer forms of glint/fixed.h: Q0.16 in, Q0.16 out, integer
 * operations only. The arithmetic is stated step by step in the header;
 * the C and Verilog export (src/shader/fixed_export.c) emits the same
 * steps, and the tests hold the three to the same bits. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/error.h"
#include "glint/fixed.h"
#include "lobe_internal.h"

/* ---- inputs ---- */

static uint32_t clamp_c(int32_t c)
{
    return c <= 0 ? 0u : c >= GLINT_Q16_ONE ? (uint32_t)GLINT_Q16_ONE : (uint32_t)c;
}

static uint64_t clamp_n(uint32_t n)
{
    return n < GLINT_FIXED_MIN_EXPONENT   ? GLINT_FIXED_MIN_EXPONENT
           : n > GLINT_FIXED_MAX_EXPONENT ? GLINT_FIXED_MAX_EXPONENT
                                          : n;
}

/* ---- the rational forms ---- */

static void rational(glint_fixed_kind kind, uint64_t c, uint64_t n, uint64_t *num, uint64_t *den)
{
    uint64_t x = GLINT_Q16_ONE - c;
    switch (kind) {
    case GLINT_FIXED_SCHLICK_MOD:
        *num = c << 17;
        *den = (c << 17) + n * x * (3u * 65536u + c);
        return;
    case GLINT_FIXED_SCHLICK2:
        *num = c << 17;
        *den = (c << 17) + ((n * x) << 17) + n * (n - 1) * x * x;
        return;
    default:
        *num = c;
        *den = c + n * x;
        return;
    }
}

void glint_fixed_rational(glint_fixed_kind kind, int32_t c, uint32_t n, uint64_t *num,
                          uint64_t *den)
{
    rational(kind, clamp_c(c), clamp_n(n), num, den);
}

/* round(2^16 num / den), ties up: num <= den < 2^57, den > 0. */
static uint32_t divide(uint64_t num, uint64_t den)
{
    return (uint32_t)(((num << 17) + den) / (den << 1));
}

/* r0 = round(4096 / (1 + (i + 0.5) / 256)) = round(2^21 / (512 + 2 i + 1)),
 * computed in integers so that the table is the same everywhere. */
static const uint16_t *recip_table(void)
{
    static uint16_t table[256];
    static int built; /* idempotent: racing threads write the same values */
    if (!__atomic_load_n(&built, __ATOMIC_ACQUIRE)) {
        for (uint32_t i = 0; i < 256; i++) {
            uint32_t d = 513u + 2u * i;
            table[i] = (uint16_t)(((1u << 22) + d) / (2u * d));
        }
        __atomic_store_n(&built, 1, __ATOMIC_RELEASE);
    }
    return table;
}

const uint16_t *glint_fixed_recip_table(void)
{
    return recip_table();
}

static unsigned bit_length(uint64_t v)
{
    unsigned b = 0;
    while (v) {
        b++;
        v >>= 1;
    }
    return b;
}

static uint32_t newton(uint64_t num, uint64_t den)
{
    int k = (int)bit_length(den) - 24; /* s - 23, s the leading one's position */
    uint64_t m = k >= 0 ? den >> k : den << -k;
    uint64_t np = k >= 0 ? num >> k : num << -k;
    uint64_t r0 = recip_table()[(m >> 15) & 255u];
    uint64_t e = (UINT64_C(1) << 36) - m * r0;
    uint64_t r1 = (r0 * e) >> 27;
    return (uint32_t)((np * r1 + (UINT64_C(1) << 26)) >> 27);
}

static uint32_t rational_q16(glint_fixed_kind kind, glint_fixed_divider divider, int32_t c,
                             uint32_t n)
{
    if (c <= 0)
        return 0;
    uint64_t num, den;
    rational(kind, clamp_c(c), clamp_n(n), &num, &den);
    return divider == GLINT_FIXED_NEWTON ? newton(num, den) : divide(num, den);
}

/* The public rational forms: name, kind, divider. */
#define GLINT__Q16_RATIONAL_FNS(X)                                                             \
    X(glint_schlick_q16, SCHLICK, DIVIDE)                                                      \
    X(glint_schlick_mod_q16, SCHLICK_MOD, DIVIDE)                                              \
    X(glint_schlick2_q16, SCHLICK2, DIVIDE)                                                    \
    X(glint_schlick_q16_newton, SCHLICK, NEWTON)                                               \
    X(glint_schlick_mod_q16_newton, SCHLICK_MOD, NEWTON)                                       \
    X(glint_schlick2_q16_newton, SCHLICK2, NEWTON)
#define GLINT__Q16_RATIONAL_FN(fname, KIND, DIV)                                               \
    uint32_t fname(int32_t c, uint32_t n)                                                      \
    {                                                                                          \
        return rational_q16(GLINT_FIXED_##KIND, GLINT_FIXED_##DIV, c, n);                      \
    }
GLINT__Q16_RATIONAL_FNS(GLINT__Q16_RATIONAL_FN)
#undef GLINT__Q16_RATIONAL_FN

/* ---- pow-trunc and the table ---- */

uint32_t glint_pow_trunc_q16(int32_t c, uint32_t a_q16, unsigned squarings)
{
    if (c < 0)
        return 0;
    uint64_t x = GLINT_Q16_ONE - clamp_c(c);
    uint64_t t = ((uint64_t)a_q16 * x + (1u << 15)) >> 16;
    uint64_t b = t >= GLINT_Q16_ONE ? 0 : GLINT_Q16_ONE - t;
    if (squarings > GLINT_FIXED_MAX_POW_SQUARINGS)
        squarings = GLINT_FIXED_MAX_POW_SQUARINGS;
    for (unsigned j = 0; j < squarings; j++)
        b = (b * b + (1u << 15)) >> 16;
    return (uint32_t)b;
}

/* 0^n is 0 for n >= 1, so c <= 0 needs no case of its own beyond the rule. */
static uint32_t lut_q16(const glint_q16_lobe *l, int32_t c)
{
    if (c <= 0)
        return 0;
    if (c >= GLINT_Q16_ONE)
        return GLINT_Q16_ONE;
    uint32_t i = (uint32_t)c >> 8, f = (uint32_t)c & 255u;
    uint64_t y = ((uint64_t)l->value[i] << 8) + (uint64_t)l->delta[i] * f;
    unsigned w = l->entry_bits;
    return w == 8 ? (uint32_t)y : (uint32_t)((y + (UINT64_C(1) << (w - 9))) >> (w - 8));
}

uint32_t glint_q16_lobe_eval(const glint_q16_lobe *lobe, int32_t c)
{
    switch (lobe->kind) {
    case GLINT_FIXED_POW_TRUNC: return glint_pow_trunc_q16(c, lobe->pow_a, lobe->pow_squarings);
    case GLINT_FIXED_LUT256: return lut_q16(lobe, c);
    default: return rational_q16(lobe->kind, lobe->divider, c, lobe->n);
    }
}

void glint_q16_lobe_batch(const glint_q16_lobe *lobe, const int32_t *c, uint32_t *out,
                          size_t count)
{
    switch (lobe->kind) {
    case GLINT_FIXED_POW_TRUNC:
        for (size_t i = 0; i < count; i++)
            out[i] = glint_pow_trunc_q16(c[i], lobe->pow_a, lobe->pow_squarings);
        return;
    case GLINT_FIXED_LUT256:
        for (size_t i = 0; i < count; i++)
            out[i] = lut_q16(lobe, c[i]);
        return;
    default:
        for (size_t i = 0; i < count; i++)
            out[i] = rational_q16(lobe->kind, lobe->divider, c[i], lobe->n);
        return;
    }
}

/* ---- preparing ---- */

static unsigned pow_squarings_of(const glint_fixed_form *form)
{
    return form->pow_m_set || form->pow_squarings ? form->pow_squarings : 2u;
}

/* pow-trunc's a at n: the model's parameter, or a_scale n / m. */
static double pow_a_at(const glint_fixed_form *form, double n)
{
    unsigned j = pow_squarings_of(form);
    const glint_model *m = form->a_model;
    if (m) {
        int ia = glint_model_param_index(m, "a");
        if (ia >= 0) {
            double v[GLINT_MODEL_MAX_PARAMS];
            glint_model_param_values(m, n, v);
            return v[ia];
        }
        /* lyon: a = n / 4 */
    }
    double scale = form->a_scale != 0.0 ? form->a_scale : 1.0;
    return scale * n / (double)(1u << j);
}

/* 1 when pow-trunc's a changes with n: a = a_scale n / m, or a model's
 * parameter a defined in n. */
static int pow_a_uses_n(const glint_fixed_form *form)
{
    const glint_model *m = form->a_model;
    int ia = m ? glint_model_param_index(m, "a") : -1;
    return ia < 0 || glint_model_param_uses_exponent(m, (size_t)ia);
}

/* 1 for a model's parameter a defined in n: whether it is in range depends
 * on n in any way (a_scale n / m is out of range at n = 1 only if it is at
 * every n). */
static int pow_a_defined_in_n(const glint_fixed_form *form)
{
    const glint_model *m = form->a_model;
    int ia = m ? glint_model_param_index(m, "a") : -1;
    return ia >= 0 && glint_model_param_uses_exponent(m, (size_t)ia);
}

/* The name a pow-trunc form's messages start with: its model's. */
static const char *pow_name(const glint_fixed_form *form)
{
    return form->a_model ? form->a_model->name : "pow-trunc";
}

/* glint_q16_lobe_prepare; with check_a 0, an a out of range is left for the
 * caller (the lobe's a and A are then not to be used). */
static glint_result prepare(const glint_fixed_form *form, uint32_t n, int check_a,
                            glint_q16_lobe *out, glint_error *err)
{
    if (!form || !out)
        return glint__fail(err, GLINT_ERR_INVALID, "no form or no output given");
    if ((unsigned)form->kind >= GLINT_FIXED_KIND_COUNT)
        return glint__fail(err, GLINT_ERR_INVALID, "unknown integer form %d", (int)form->kind);
    if (n < GLINT_FIXED_MIN_EXPONENT || n > GLINT_FIXED_MAX_EXPONENT)
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "exponent n = %u: the integer forms take a whole n in [%u, %u]", n,
                           GLINT_FIXED_MIN_EXPONENT, GLINT_FIXED_MAX_EXPONENT);
    glint_q16_lobe l;
    memset(&l, 0, sizeof l);
    l.kind = form->kind;
    l.divider = form->divider == GLINT_FIXED_NEWTON ? GLINT_FIXED_NEWTON : GLINT_FIXED_DIVIDE;
    l.n = n;
    if (form->kind == GLINT_FIXED_POW_TRUNC) {
        unsigned j = pow_squarings_of(form);
        if (j > GLINT_FIXED_MAX_POW_SQUARINGS)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "%s: m = 2^%u: the integer form takes m = 2^j, j in 0..%d",
                               pow_name(form), j, GLINT_FIXED_MAX_POW_SQUARINGS);
        double a = pow_a_at(form, (double)n);
        int a_ok = a >= 0.0 && a < 65536.0;
        /* "at n" only where a depends on it */
        char at[32] = "";
        if (pow_a_uses_n(form))
            snprintf(at, sizeof at, " at n = %u", n);
        if (!a_ok && check_a)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "%s: a = %.9g%s: the integer form takes a in [0, 65536) "
                               "(Q16.16)",
                               pow_name(form), a, at);
        l.pow_squarings = j;
        l.a = a;
        l.pow_a = a_ok ? (uint32_t)llround(a * 65536.0) : 0;
    } else if (form->kind == GLINT_FIXED_LUT256) {
        unsigned w = form->entry_bits ? form->entry_bits : GLINT_FIXED_DEFAULT_ENTRY_BITS;
        if (w < GLINT_FIXED_MIN_ENTRY_BITS || w > GLINT_FIXED_MAX_ENTRY_BITS)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "lut256: entry width %u bits: it must be %u to %u", w,
                               GLINT_FIXED_MIN_ENTRY_BITS, GLINT_FIXED_MAX_ENTRY_BITS);
        l.entry_bits = w;
        double one = ldexp(1.0, (int)w);
        for (int i = 0; i < 256; i++)
            l.value[i] = (uint32_t)llround(one * pow(i / 256.0, (double)n));
        for (int i = 0; i < 256; i++)
            l.delta[i] = (i < 255 ? l.value[i + 1] : (uint32_t)one) - l.value[i];
    }
    *out = l;
    return GLINT_OK;
}

glint_result glint_q16_lobe_prepare(const glint_fixed_form *form, uint32_t n, glint_q16_lobe *out,
                                    glint_error *err)
{
    return prepare(form, n, 1, out, err);
}

int glint_fixed_form_uses_exponent(const glint_fixed_form *form)
{
    if (!form)
        return 0;
    if (form->kind == GLINT_FIXED_POW_TRUNC)
        return pow_a_uses_n(form);
    return 1; /* the rational forms' n, lut256's table */
}

/* ---- the f64 formulas ---- */

double glint_q16_lobe_formula(const glint_q16_lobe *lobe, double c)
{
    if (isnan(c))
        return c;
    if (c < 0.0)
        return 0.0;
    if (c > 1.0)
        c = 1.0;
    double n = (double)lobe->n, x = 1.0 - c;
    switch (lobe->kind) {
    case GLINT_FIXED_SCHLICK: return c / (c + n * x);
    case GLINT_FIXED_SCHLICK_MOD: return c / (c + n * x * (1.5 + 0.5 * c));
    case GLINT_FIXED_SCHLICK2: return c / (c + n * x * (1.0 + 0.5 * (n - 1.0) * x));
    case GLINT_FIXED_POW_TRUNC: {
        double b = 1.0 - lobe->a * x;
        b = b > 0.0 ? b : 0.0;
        for (unsigned j = 0; j < lobe->pow_squarings; j++)
            b *= b;
        return b;
    }
    case GLINT_FIXED_LUT256: {
        if (c >= 1.0)
            return 1.0;
        double t = c * 256.0;
        int i = (int)t;
        double lo = pow(i / 256.0, n), hi = pow((i + 1) / 256.0, n);
        return lo + (hi - lo) * (t - i);
    }
    default: return NAN;
    }
}

/* ---- names ---- */

static const char *const kind_names[GLINT_FIXED_KIND_COUNT] = {
#define GLINT__FIXED_KIND_NAME(ID, name, what) name,
    GLINT_FIXED_KINDS(GLINT__FIXED_KIND_NAME)
#undef GLINT__FIXED_KIND_NAME
};

const char *glint_fixed_kind_name(glint_fixed_kind kind)
{
    return (unsigned)kind < GLINT_FIXED_KIND_COUNT ? kind_names[kind] : NULL;
}

const char *glint_fixed_divider_name(glint_fixed_divider divider)
{
    return divider == GLINT_FIXED_NEWTON ? "q16-newton" : "q16";
}

glint_result glint_fixed_divider_parse(const char *format, glint_fixed_divider *out,
                                       glint_error *err)
{
    if (format && strcmp(format, "q16") == 0)
        *out = GLINT_FIXED_DIVIDE;
    else if (format && strcmp(format, "q16-newton") == 0)
        *out = GLINT_FIXED_NEWTON;
    else
        return glint__fail(err, GLINT_ERR_DOMAIN,
                           "unknown fixed-point format '%s' (valid: q16, integer division; "
                           "q16-newton, a reciprocal table and one Newton step)",
                           format ? format : "(null)");
    return GLINT_OK;
}

void glint_fixed_form_label(const glint_fixed_form *form, char *buf, size_t size)
{
    switch (form->kind) {
    case GLINT_FIXED_LUT256: {
        unsigned w = form->entry_bits ? form->entry_bits : GLINT_FIXED_DEFAULT_ENTRY_BITS;
        if (w == GLINT_FIXED_DEFAULT_ENTRY_BITS)
            snprintf(buf, size, "lut256");
        else
            snprintf(buf, size, "lut256:%u", w);
        return;
    }
    case GLINT_FIXED_POW_TRUNC:
        if (form->a_model && strcmp(form->a_model->name, "pow-trunc") != 0)
            snprintf(buf, size, "%s", form->a_model->name);
        else
            snprintf(buf, size, "pow-trunc m=%u", 1u << pow_squarings_of(form));
        return;
    default:
        snprintf(buf, size, "%s%s", glint_fixed_kind_name(form->kind),
                 form->divider == GLINT_FIXED_NEWTON ? " (newton)" : "");
        return;
    }
}

glint_result glint_fixed_lut_parse(const char *name, glint_fixed_form *out, glint_error *err)
{
    if (!name || strncmp(name, "lut256", 6) != 0 || (name[6] != '\0' && name[6] != ':'))
        return glint__fail(err, GLINT_ERR_UNKNOWN_MODEL, "'%s' is not lut256 or lut256:W",
                           name ? name : "(null)");
    glint_fixed_form f;
    memset(&f, 0, sizeof f);
    f.kind = GLINT_FIXED_LUT256;
    f.entry_bits = GLINT_FIXED_DEFAULT_ENTRY_BITS;
    if (name[6] == ':') {
        const char *p = name + 7;
        unsigned w = 0;
        size_t digits = 0;
        for (; *p >= '0' && *p <= '9' && digits < 4; p++, digits++)
            w = 10u * w + (unsigned)(*p - '0');
        if (digits == 0 || *p != '\0' || w < GLINT_FIXED_MIN_ENTRY_BITS ||
            w > GLINT_FIXED_MAX_ENTRY_BITS)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "%s: the entry width W of lut256:W must be a whole number of "
                               "bits from %u to %u",
                               name, GLINT_FIXED_MIN_ENTRY_BITS, GLINT_FIXED_MAX_ENTRY_BITS);
        f.entry_bits = w;
    }
    *out = f;
    return GLINT_OK;
}

glint_result glint_fixed_form_of(const glint_model *model, glint_fixed_divider divider,
                                 glint_fixed_form *out, glint_error *err)
{
    if (!model || !out)
        return glint__fail(err, GLINT_ERR_INVALID, "no model or no output given");
    glint_fixed_form f;
    memset(&f, 0, sizeof f);
    f.divider = divider;
    switch (model->id) {
    case GLINT_MODEL_SCHLICK: f.kind = GLINT_FIXED_SCHLICK; break;
    case GLINT_MODEL_SCHLICK_MOD: f.kind = GLINT_FIXED_SCHLICK_MOD; break;
    case GLINT_MODEL_SCHLICK2: f.kind = GLINT_FIXED_SCHLICK2; break;
    default: {
        int is_lyon = strcmp(model->name, "lyon") == 0;
        int im = glint_model_param_index(model, "m"), ia = glint_model_param_index(model, "a");
        int is_pow = strcmp(model->formula, "max(0, 1 - a (1 - c))^m") == 0 && im >= 0 &&
                     ia >= 0 && !model->params[im].expr;
        if (!is_lyon && !is_pow)
            return glint__fail(err, GLINT_ERR_UNSUPPORTED,
                               "%s has no integer form (those that do: schlick, schlick-mod, "
                               "schlick2, lyon, pow-trunc, lut256, lut256:W)",
                               model->name);
        f.kind = GLINT_FIXED_POW_TRUNC;
        f.pow_m_set = 1;
        if (is_lyon) {
            f.pow_squarings = 2;
            break;
        }
        double m = model->params[im].value;
        unsigned j = 0;
        while (j <= GLINT_FIXED_MAX_POW_SQUARINGS && (double)(1u << j) != m)
            j++;
        if (j > GLINT_FIXED_MAX_POW_SQUARINGS)
            return glint__fail(err, GLINT_ERR_DOMAIN,
                               "%s: m = %.9g: the integer form takes m = 2^j, j in 0..%d "
                               "(1, 2, 4, ..., 256)",
                               model->name, m, GLINT_FIXED_MAX_POW_SQUARINGS);
        f.pow_squarings = j;
        f.a_model = model;
        break;
    }
    }
    *out = f;
    return GLINT_OK;
}

/* ---- the integer form as a model ---- */

static const glint_fixed_form *fixed_of(const glint_model *m)
{
    const glint__model_impl *im = m ? m->impl : NULL;
    return im && im->kind == GLINT__IMPL_FIXED ? &im->fixed : NULL;
}

const glint_fixed_form *glint_model_fixed_form(const glint_model *m)
{
    return fixed_of(m);
}

static uint32_t whole_n(double n)
{
    if (!(n >= 1.5)) /* NaN too */
        return 1;
    if (n >= GLINT_FIXED_MAX_EXPONENT)
        return GLINT_FIXED_MAX_EXPONENT;
    return (uint32_t)lround(n);
}

/* Prepares for n; a form whose preparation fails at this n (pow-trunc's a
 * out of range) gives NaN. */
static int prepare_at(const glint_model *m, double n, glint_q16_lobe *l)
{
    return glint_q16_lobe_prepare(fixed_of(m), whole_n(n), l, NULL) == GLINT_OK;
}

static int32_t to_q16(double c)
{
    return c <= 0.0 ? 0 : c >= 1.0 ? GLINT_Q16_ONE : (int32_t)lround(c * 65536.0);
}

static double fixed_f64(const glint_model *m, double c, double n)
{
    if (isnan(c))
        return c;
    if (c < 0.0)
        return 0.0;
    glint_q16_lobe l;
    if (!prepare_at(m, n, &l))
        return NAN;
    return glint_q16_lobe_eval(&l, to_q16(c)) / 65536.0;
}

static float fixed_f32(const glint_model *m, float c, float n)
{
    return (float)fixed_f64(m, (double)c, (double)n);
}

enum { FIXED_CHUNK = 256 };

static void fixed_batch(const glint_model *m, const float *cos, float n, float *out,
                        size_t count)
{
    glint_q16_lobe l;
    int ok = prepare_at(m, (double)n, &l);
    int32_t in[FIXED_CHUNK];
    uint32_t q[FIXED_CHUNK];
    for (size_t done = 0; done < count;) {
        size_t k = count - done < FIXED_CHUNK ? count - done : FIXED_CHUNK;
        for (size_t i = 0; i < k; i++)
            in[i] = to_q16((double)cos[done + i]);
        if (ok)
            glint_q16_lobe_batch(&l, in, q, k);
        for (size_t i = 0; i < k; i++) {
            float c = cos[done + i];
            out[done + i] = isnan(c) ? c : c < 0.0f ? 0.0f : ok ? (float)(q[i] / 65536.0) : NAN;
        }
        done += k;
    }
}

glint_result glint_model_fixed(const glint_fixed_form *form, glint_model **out, glint_error *err)
{
    if (!out)
        return glint__fail(err, GLINT_ERR_INVALID, "no output given");
    *out = NULL;
    /* an a defined in n is checked at each n (the model gives NaN where it
     * is out of range): at n = 1 it says nothing of the n asked for */
    glint_q16_lobe probe;
    glint_result r = prepare(form, 1,
                             form->kind != GLINT_FIXED_POW_TRUNC || !pow_a_defined_in_n(form),
                             &probe, err);
    if (r != GLINT_OK)
        return r;
    char label[160];
    glint_fixed_form_label(form, label, sizeof label);
    /* the rational forms are named by kind and divider ("schlick q16-newton"),
     * the others by their label and q16 (they have no divider) */
    int rational_kind = form->kind <= GLINT_FIXED_SCHLICK2;
    const char *fmt = rational_kind ? glint_fixed_divider_name(form->divider) : "q16";
    if (rational_kind)
        snprintf(label, sizeof label, "%s", glint_fixed_kind_name(form->kind));
    size_t name_len = strlen(label) + strlen(fmt) + 2;
    const char *what = NULL;
    switch (form->kind) {
#define GLINT__FIXED_KIND_WHAT(ID, name, w)                                                        case GLINT_FIXED_##ID: what = w; break;
        GLINT_FIXED_KINDS(GLINT__FIXED_KIND_WHAT)
#undef GLINT__FIXED_KIND_WHAT
    default: what = ""; break;
    }
    size_t formula_len = strlen(what) + strlen(fmt) + 16;
    glint__model_impl *im;
    char *strings;
    glint_model *m = glint__model_new(&im, name_len + formula_len, &strings);
    if (!m)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    char *name = strings, *formula = strings + name_len;
    snprintf(name, name_len, "%s %s", label, fmt);
    snprintf(formula, formula_len, "%s, in %s", what, fmt);
    im->kind = GLINT__IMPL_FIXED;
    im->fixed = *form;
    m->id = GLINT_MODEL_NONE;
    m->name = name;
    m->formula = m->stable = formula;
    m->origin = "glint's integer form (glint/fixed.h)";
    const glint_model *base = NULL;
    switch (form->kind) {
    case GLINT_FIXED_SCHLICK: base = glint_model_get(GLINT_MODEL_SCHLICK); break;
    case GLINT_FIXED_SCHLICK_MOD: base = glint_model_get(GLINT_MODEL_SCHLICK_MOD); break;
    case GLINT_FIXED_SCHLICK2: base = glint_model_get(GLINT_MODEL_SCHLICK2); break;
    case GLINT_FIXED_POW_TRUNC: base = form->a_model; break;
    default: break;
    }
    m->color = base ? base->color : glint_model_palette(5);
    m->f64 = fixed_f64;
    m->f32 = fixed_f32;
    m->batch = fixed_batch;
    m->batch_fast = fixed_batch;
    *out = m;
    return GLINT_OK;
}
