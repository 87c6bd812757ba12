/* The block loops of a compiled formula, written once for one element type
 * and compiled per SIMD level (block_<level>.c defines the level's name and
 * includes this file for float and for double). Each operation is one loop
 * over distinct arrays that the compiler vectorises for the level it is
 * built for; the functions without a vector form (exp, log, pow, acos) are
 * the C library's, element by element. Every level therefore performs the
 * same IEEE operations on every element.
 *
 * Expects: T (float or double), NAME(stem) (the function's name), F(name)
 * (the C library function for T: expf or exp), BLOCK_SCRATCH (elements of
 * T in the scratch), EVAL, the scalar form (glint__program_eval_f32 or
 * _f64), GLINT__APPLY_INSTR (glint__apply_instr_f32 or _f64), BLOCK_MAX
 * (the longest block) and BLOCK_FUSED_LOOPS (1: a loop of its own for
 * every fused pair). */

/* A fused pair (see GLINT__OP_FUSED): one loop for each of the 32 pairs of
 * operations and each of the 6 operand forms (a and b cannot both be
 * uniforms), so that every loop is straight element-wise code. */
static void NAME(fused)(const glint__instr *in, T *restrict d, const T *restrict a,
                        const T *restrict b, const T *restrict c, T ua, T ub, T uc, size_t len)
{
    unsigned form = in->uniform;
#if !BLOCK_FUSED_LOOPS
    /* the f64 forms are for measuring, not speed: one general loop */
    for (size_t i = 0; i < len; i++)
        d[i] = GLINT__APPLY_INSTR(in, form & 1u ? ua : a[i], form & 2u ? ub : b[i],
                                  form & 4u ? uc : c[i]);
    return;
#else
#define FUSED_FORM(F, X, Y, Z, EXPR)                                           \
    case F:                                                                    \
        for (size_t i = 0; i < len; i++) {                                     \
            T x = X, y = Y, z = Z;                                             \
            d[i] = EXPR;                                                       \
        }                                                                      \
        break;
#define FUSED(EXPR)                                                            \
    switch (form) {                                                            \
        FUSED_FORM(0u, a[i], b[i], c[i], EXPR)                                 \
        FUSED_FORM(1u, ua, b[i], c[i], EXPR)                                   \
        FUSED_FORM(2u, a[i], ub, c[i], EXPR)                                   \
        FUSED_FORM(4u, a[i], b[i], uc, EXPR)                                   \
        FUSED_FORM(5u, ua, b[i], uc, EXPR)                                     \
        FUSED_FORM(6u, a[i], ub, uc, EXPR)                                     \
    default: break;                                                            \
    }                                                                          \
    break;
#define KEY(o1, o2, r) (((unsigned)(o1) * 4u + (unsigned)(o2)) * 2u + (r))
#define PAIR(O1, S1, O2, S2)                                                   \
    case KEY(O1, O2, 0): FUSED((x S1 y) S2 z)                                  \
    case KEY(O1, O2, 1): FUSED(z S2 (x S1 y))
#define ROW(O1, S1)                                                            \
    PAIR(O1, S1, GLINT__OP_ADD, +)                                             \
    PAIR(O1, S1, GLINT__OP_SUB, -)                                             \
    PAIR(O1, S1, GLINT__OP_MUL, *)                                             \
    PAIR(O1, S1, GLINT__OP_DIV, /)
    switch (KEY(in->op1, in->op2, in->right ? 1u : 0u)) {
        ROW(GLINT__OP_ADD, +)
        ROW(GLINT__OP_SUB, -)
        ROW(GLINT__OP_MUL, *)
        ROW(GLINT__OP_DIV, /)
    default: break;
    }
#undef FUSED_FORM
#undef FUSED
#undef KEY
#undef PAIR
#undef ROW
#endif
}

/* One operation over len elements. Operands are slots (s + index * stride)
 * or uniforms (ut[index], the same value for every element). */
static void NAME(run)(const glint__program *p, const T *ut, T *s, size_t stride, size_t len)
{
    for (int k = 0; k < p->vinstr_count; k++) {
        const glint__instr *in = &p->vinstr[k];
        unsigned form = in->uniform;
        int nargs = glint__op_arity((glint__op)in->op);
        /* each operand is a slot or a uniform, never both */
        T *restrict d = s + (size_t)in->dst * stride;
        const T *restrict a = form & 1u ? NULL : s + (size_t)in->a * stride;
        const T *restrict b = nargs < 2 || form & 2u ? NULL : s + (size_t)in->b * stride;
        const T *restrict c = nargs < 3 || form & 4u ? NULL : s + (size_t)in->c * stride;
        const T ua = form & 1u ? ut[in->a] : (T)0;
        const T ub = nargs >= 2 && form & 2u ? ut[in->b] : (T)0;
        const T uc = nargs >= 3 && form & 4u ? ut[in->c] : (T)0;
/* the three forms of a binary operation: both slots, a uniform, b uniform */
#define BINARY(OP, EXPR)                                                       \
    case OP:                                                                   \
        if (form == 0)                                                         \
            for (size_t i = 0; i < len; i++) {                                 \
                T x = a[i], y = b[i];                                          \
                d[i] = EXPR;                                                   \
            }                                                                  \
        else if (form == 1)                                                    \
            for (size_t i = 0; i < len; i++) {                                 \
                T x = ua, y = b[i];                                            \
                d[i] = EXPR;                                                   \
            }                                                                  \
        else                                                                   \
            for (size_t i = 0; i < len; i++) {                                 \
                T x = a[i], y = ub;                                            \
                d[i] = EXPR;                                                   \
            }                                                                  \
        break;
#define UNARY(OP, EXPR)                                                        \
    case OP:                                                                   \
        for (size_t i = 0; i < len; i++) {                                     \
            T x = a[i];                                                        \
            d[i] = EXPR;                                                       \
        }                                                                      \
        break;
        switch ((glint__op)in->op) {
            BINARY(GLINT__OP_ADD, x + y)
            BINARY(GLINT__OP_SUB, x - y)
            BINARY(GLINT__OP_MUL, x * y)
            BINARY(GLINT__OP_DIV, x / y)
            BINARY(GLINT__OP_POW, F(pow)(x, y))
            BINARY(GLINT__OP_LT, x < y ? (T)1 : (T)0)
            BINARY(GLINT__OP_LE, x <= y ? (T)1 : (T)0)
            BINARY(GLINT__OP_GT, x > y ? (T)1 : (T)0)
            BINARY(GLINT__OP_GE, x >= y ? (T)1 : (T)0)
            BINARY(GLINT__OP_MIN, x < y ? x : y)
            BINARY(GLINT__OP_MAX, x > y ? x : y)
            UNARY(GLINT__OP_NEG, -x)
            UNARY(GLINT__OP_EXP, F(exp)(x))
            UNARY(GLINT__OP_EXP2, F(exp2)(x))
            UNARY(GLINT__OP_LOG, F(log)(x))
            UNARY(GLINT__OP_LOG2, F(log2)(x))
        case GLINT__OP_SQRT: SQRT_BLOCK(d, a, len); break;
            UNARY(GLINT__OP_ABS, F(fabs)(x))
            UNARY(GLINT__OP_ACOS, F(acos)(x))
        case GLINT__OP_SELECT:
            for (size_t i = 0; i < len; i++) {
                T x = form & 1u ? ua : a[i];
                T y = form & 2u ? ub : b[i];
                T z = form & 4u ? uc : c[i];
                d[i] = x != (T)0 ? y : z;
            }
            break;
        case GLINT__OP_COPY:
            for (size_t i = 0; i < len; i++)
                d[i] = form & 1u ? ua : a[i];
            break;
        case GLINT__OP_FUSED: NAME(fused)(in, d, a, b, c, ua, ub, uc, len); break;
        case GLINT__OP_COUNT: break;
        }
#undef BINARY
#undef UNARY
    }
}

void NAME(block)(const glint__program *p, const double *u, const T *cos, T *out, size_t count)
{
    /* The scratch holds the uniforms, then a block of each slot: as long a
     * block as it holds for the formula's slots, a multiple of 16
     * elements. A formula too large for that (hundreds of live values)
     * takes the scalar form instead, element by element: the same
     * operations, so the same results. */
    _Alignas(64) T s[BLOCK_SCRATCH];
    size_t uniforms = ((size_t)p->uniform_count + 15) / 16 * 16;
    size_t slots = p->slot_count > 0 ? (size_t)p->slot_count : 1;
    size_t block = uniforms < BLOCK_SCRATCH ? (BLOCK_SCRATCH - uniforms) / slots / 16 * 16 : 0;
    block = block > BLOCK_MAX ? BLOCK_MAX : block;
    if (block == 0) {
        for (size_t i = 0; i < count; i++) {
            T ci = cos[i];
            T v = ci > (T)0 ? ci : (T)0;
            T y = EVAL(p, u, v < (T)1 ? v : (T)1);
            y = y != y ? (T)NAN : y;
            y = ci >= (T)0 ? y : (T)0;
            out[i] = ci != ci ? ci : y;
        }
        return;
    }
    T *ut = s, *slot = s + uniforms;
    for (int i = 0; i < p->uniform_count; i++)
        ut[i] = (T)u[i];
    for (size_t start = 0; start < count; start += block) {
        size_t len = count - start < block ? count - start : block;
        const T *c = cos + start;
        T *x = slot;
        for (size_t i = 0; i < len; i++) { /* clamp to [0, 1]; NaN and -0 give +0 */
            T v = c[i] > (T)0 ? c[i] : (T)0;
            x[i] = v < (T)1 ? v : (T)1;
        }
        NAME(run)(p, ut, slot, block, len);
        T *o = out + start;
        /* the domain rules after the formula; a NaN the formula makes is
         * the one quiet NaN (its payload would depend on the order the
         * compiler gave commutative operands) */
        if (p->result_uniform) {
            T v = ut[p->result];
            v = v != v ? (T)NAN : v;
            for (size_t i = 0; i < len; i++) {
                T ci = c[i];
                T y = ci >= (T)0 ? v : (T)0;
                o[i] = ci != ci ? ci : y;
            }
        } else {
            const T *r = slot + (size_t)p->result * block;
            for (size_t i = 0; i < len; i++) {
                T ci = c[i], y = r[i];
                y = y != y ? (T)NAN : y;
                y = ci >= (T)0 ? y : (T)0;
                o[i] = ci != ci ? ci : y;
            }
        }
    }
}
