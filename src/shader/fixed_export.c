/* The integer forms of glint/fixed.h as C99 and Verilog-2001: the same
 * steps as src/lobe/fixed.c, so that the tests can hold all three to the
 * same bits (tests/hardware). */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/error.h"
#include "sink.h"
#include "fixed_export.h"

/* ---- text ---- */

typedef glint__sink sink;
#define put glint__sink_put
#define vput glint__sink_vput

/* ---- what a form is ---- */

static int is_rational(const glint_fixed_form *f)
{
    return f->kind == GLINT_FIXED_SCHLICK || f->kind == GLINT_FIXED_SCHLICK_MOD ||
           f->kind == GLINT_FIXED_SCHLICK2;
}

static unsigned squarings_of(const glint_fixed_form *f)
{
    return f->pow_m_set || f->pow_squarings ? f->pow_squarings : 2u;
}

/* pow-trunc with a = n / m (lyon, the default): A = n << (16 - j) exactly,
 * so n can stay an input. Any other a is baked for one n. A model without
 * a parameter a (lyon) takes a = a_scale n / m, as glint_q16_lobe_prepare does. */
static int pow_takes_n(const glint_fixed_form *f)
{
    return f->kind == GLINT_FIXED_POW_TRUNC &&
           (!f->a_model || glint_model_param_index(f->a_model, "a") < 0) &&
           (f->a_scale == 0.0 || f->a_scale == 1.0);
}

static unsigned entry_bits_of(const glint_fixed_form *f)
{
    return f->entry_bits ? f->entry_bits : GLINT_FIXED_DEFAULT_ENTRY_BITS;
}

/* pow-trunc with an a that does not depend on n: one A for every n, and no n. */
static int pow_same_every_n(const glint_fixed_form *f)
{
    return f->kind == GLINT_FIXED_POW_TRUNC && !glint_fixed_form_uses_exponent(f);
}

int glint_fixed_export_needs_n(const glint_fixed_form *form, glint_fixed_lang lang)
{
    if (form->kind == GLINT_FIXED_POW_TRUNC)
        return !pow_takes_n(form) && !pow_same_every_n(form);
    return form->kind == GLINT_FIXED_LUT256 && lang == GLINT_FIXED_LANG_C;
}

static void ident(const char *from, char *buf, size_t size, size_t *at)
{
    int gap = *at > 0;
    for (const char *p = from; *p && *at + 2 < size; p++) {
        if (isalnum((unsigned char)*p)) {
            if (gap && *at > 0 && buf[*at - 1] != '_')
                buf[(*at)++] = '_';
            buf[(*at)++] = (char)tolower((unsigned char)*p);
            gap = 0;
        } else {
            gap = 1;
        }
    }
    buf[*at] = '\0';
}

void glint_fixed_export_name(const glint_fixed_form *form, glint_fixed_lang lang, int pipelined,
                             char *buf, size_t size)
{
    char base[80];
    if (form->kind == GLINT_FIXED_POW_TRUNC && form->a_model)
        snprintf(base, sizeof base, "%s", form->a_model->name);
    else if (form->kind == GLINT_FIXED_POW_TRUNC && squarings_of(form) == 2)
        snprintf(base, sizeof base, "lyon");
    else if (form->kind == GLINT_FIXED_POW_TRUNC)
        snprintf(base, sizeof base, "pow_trunc_m%u", 1u << squarings_of(form));
    else
        glint_fixed_form_label(form, base, sizeof base); /* "lut256:12", "schlick (newton)" */
    char *paren = strchr(base, '(');
    if (paren)
        *paren = '\0';
    size_t at = 0;
    ident("glint ", buf, size, &at);
    ident(base, buf, size, &at);
    char tail[40];
    snprintf(tail, sizeof tail, "_q16%s%s",
             is_rational(form) && form->divider == GLINT_FIXED_NEWTON ? "_newton" : "",
             lang == GLINT_FIXED_LANG_VERILOG && pipelined ? "_pipe" : "");
    snprintf(buf + at, size > at ? size - at : 0, "%s", tail);
}

/* ---- the rational forms' sizes ---- */

/* Bits of N and D (D < 2^29, 2^46, 2^57: see the widths in put_rational). */
static unsigned num_bits(glint_fixed_kind k)
{
    return k == GLINT_FIXED_SCHLICK ? 17u : 34u;
}

static unsigned den_bits(glint_fixed_kind k)
{
    return k == GLINT_FIXED_SCHLICK ? 29u : k == GLINT_FIXED_SCHLICK_MOD ? 46u : 57u;
}

/* The divider's pipeline takes two quotient bits a stage. */
enum { DIV_BITS = 17, DIV_STEPS_PER_STAGE = 2 };

/* ---- Verilog: a datapath in stages ---- */

/* A datapath is a list of signals, each defined by an expression over
 * earlier ones ("$name" refers to a signal) in a stage. Combinational, a
 * signal is a wire; pipelined, every signal still read after its stage
 * is carried in a register at each stage boundary, so one result leaves
 * per cycle, as many cycles after its input as there are stages. */
enum { MAX_SIGNALS = 320 };

typedef struct signal {
    char name[24];
    unsigned width;
    int stage, input, output, collect;
    int last; /* the last stage that reads it */
    char *expr;
    char cur[40];
} signal;

typedef struct datapath {
    signal sig[MAX_SIGNALS];
    int count, stage, failed;
    int pipelined;
    const char *q;    /* the signal that is the output q */
    const char *addr; /* lut256: the address output, in stage 0 */
    int uses_recip;
    unsigned div_bits; /* the divider's width, when there is one */
    unsigned div_whole; /* N's width, when the division is one function */
} datapath;

static signal *find(datapath *d, const char *name, size_t len)
{
    for (int i = d->count - 1; i >= 0; i--)
        if (strlen(d->sig[i].name) == len && strncmp(d->sig[i].name, name, len) == 0)
            return &d->sig[i];
    return NULL;
}

static signal *add(datapath *d, const char *name, unsigned width)
{
    if (d->count == MAX_SIGNALS) {
        d->failed = 1;
        return NULL;
    }
    signal *s = &d->sig[d->count++];
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", name);
    s->width = width;
    s->stage = d->stage;
    s->last = d->stage;
    return s;
}

static void input(datapath *d, const char *name, unsigned width)
{
    signal *s = add(d, name, width);
    if (s) {
        s->input = 1;
        snprintf(s->cur, sizeof s->cur, "%s", name);
    }
}

/* name = expression (printf-style, "$x" for signal x), width bits. */
static void def(datapath *d, const char *name, unsigned width, const char *fmt, ...)
    GLINT__PRINTF(4, 5);
static void def(datapath *d, const char *name, unsigned width, const char *fmt, ...)
{
    sink text = {0};
    va_list ap;
    va_start(ap, fmt);
    vput(&text, fmt, ap);
    va_end(ap);
    if (text.failed) {
        d->failed = 1;
        return;
    }
    for (const char *p = text.buf; *p; p++) {
        if (*p != '$')
            continue;
        size_t len = strspn(p + 1, "abcdefghijklmnopqrstuvwxyz0123456789_");
        signal *r = find(d, p + 1, len);
        if (!r) {
            d->failed = 1; /* an emitter bug: the tests see it */
            break;
        }
        if (r->last < d->stage)
            r->last = d->stage;
    }
    signal *s = add(d, name, width);
    if (!s) {
        free(text.buf);
        return;
    }
    s->expr = text.buf;
}

/* The bits of the last signal defined that are not all read: named in
 * unused_bits, the way Verilator's lint is told so. */
static void partly_read(datapath *d)
{
    if (d->count > 0)
        d->sig[d->count - 1].collect = 1;
}

static void next_stage(datapath *d)
{
    d->stage++;
}

/* "{{k{1'b0}}, $x}": x (w bits) widened to `to` bits. */
static const char *zx(const char *x, unsigned w, unsigned to)
{
    static char buf[8][64];
    static int next;
    char *b = buf[next++ & 7];
    if (to <= w)
        snprintf(b, 64, "$%s", x);
    else
        snprintf(b, 64, "{{%u{1'b0}}, $%s}", to - w, x);
    return b;
}

static void put_resolved(sink *s, datapath *d, const char *expr)
{
    for (const char *p = expr; *p;) {
        if (*p == '$') {
            size_t len = strspn(p + 1, "abcdefghijklmnopqrstuvwxyz0123456789_");
            signal *r = find(d, p + 1, len);
            put(s, "%s", r ? r->cur : "?");
            p += 1 + len;
        } else {
            size_t len = strcspn(p, "$");
            put(s, "%.*s", (int)len, p);
            p += len;
        }
    }
}

static void put_recip_function(sink *s)
{
    const uint16_t *t = glint_fixed_recip_table();
    put(s,
        "    // r0 = round(4096 / (1 + (i + 0.5) / 256)): 1/m at the middle of the\n"
        "    // interval, Q1.11\n"
        "    function [11:0] recip;\n"
        "        input [7:0] i;\n"
        "        begin\n"
        "            case (i)\n");
    for (int i = 0; i < 256; i++)
        put(s, "%s8'd%d: recip = 12'd%u;%s", i % 4 == 0 ? "            " : " ", i, t[i],
            i % 4 == 3 ? "\n" : "");
    put(s,
        "            endcase\n"
        "        end\n"
        "    endfunction\n\n");
}

/* Declarations, stages, registers, outputs. */
static void put_dstep_function(sink *s, unsigned wd);
static void put_divide_function(sink *s, unsigned wd, unsigned wn);

static void put_datapath(sink *s, datapath *d)
{
    signal *q = find(d, d->q, strlen(d->q));
    if (!q) {
        d->failed = 1;
        return;
    }
    int stages = d->stage + 1;
    if (d->pipelined)
        q->last = stages; /* registered at the last boundary too */
    if (d->uses_recip)
        put_recip_function(s);
    if (d->div_bits)
        put_dstep_function(s, d->div_bits);
    if (d->div_whole)
        put_divide_function(s, d->div_bits, d->div_whole);
    for (int st = 0; st < stages; st++) {
        put(s, "    // stage %d\n", st);
        for (int i = 0; i < d->count; i++) {
            signal *g = &d->sig[i];
            if (g->input || g->stage != st)
                continue;
            snprintf(g->cur, sizeof g->cur, "%s_s%d", g->name, st);
            put(s, "    wire [%u:0] %s = ", g->width - 1, g->cur);
            put_resolved(s, d, g->expr);
            put(s, ";\n");
        }
        if (!d->pipelined)
            continue;
        int any = 0;
        for (int i = 0; i < d->count; i++) {
            signal *g = &d->sig[i];
            if (g->stage <= st && g->last > st) {
                put(s, "    reg [%u:0] %s_r%d;\n", g->width - 1, g->name, st);
                any = 1;
            }
        }
        if (!any)
            continue;
        put(s, "    always @(posedge clk) begin\n");
        for (int i = 0; i < d->count; i++) {
            signal *g = &d->sig[i];
            if (g->stage <= st && g->last > st) {
                put(s, "        %s_r%d <= %s;\n", g->name, st, g->cur);
                snprintf(g->cur, sizeof g->cur, "%s_r%d", g->name, st);
            }
        }
        put(s, "    end\n");
    }
    put(s, "\n    assign q = %s;\n", q->cur);
    if (d->addr) {
        signal *a = find(d, d->addr, strlen(d->addr));
        if (a)
            put(s, "    assign addr = %s_s%d;\n", a->name, a->stage);
    }
    int collected = 0;
    for (int i = 0; i < d->count; i++) {
        signal *g = &d->sig[i];
        if (!g->collect)
            continue;
        put(s, "%s%s_s%d", collected ? ", " : "    // bits the arithmetic drops (they are\n"
                                              "    // zero or below the rounding point)\n"
                                              "    wire unused_bits = &{1'b0, ",
            g->name, g->stage);
        collected = 1;
    }
    if (collected)
        put(s, "};\n");
}

/* ---- Verilog: the forms' datapaths ---- */

static void v_clamp(datapath *d, int with_n)
{
    input(d, "c", 17);
    def(d, "cc", 17, "($c > 17'd65536) ? 17'd65536 : $c");
    if (with_n) {
        input(d, "n", 13);
        def(d, "nn", 13, "($n == 13'd0) ? 13'd1 : ($n > 13'd4096) ? 13'd4096 : $n");
    }
    def(d, "x", 17, "17'd65536 - $cc");
}

/* N and D of a rational form (widths: glint/fixed.h). */
static void v_rational(datapath *d, glint_fixed_kind k)
{
    next_stage(d);
    switch (k) {
    case GLINT_FIXED_SCHLICK:
        def(d, "nx", 29, "%s * %s", zx("nn", 13, 29), zx("x", 17, 29));
        def(d, "num", 17, "$cc");
        def(d, "den", 29, "%s + $nx", zx("cc", 17, 29));
        break;
    case GLINT_FIXED_SCHLICK_MOD:
        /* x (3 2^16 + c) < 3 2^32; n times it < 3 2^44 */
        def(d, "t", 34, "%s * (34'd196608 + %s)", zx("x", 17, 34), zx("cc", 17, 34));
        next_stage(d);
        def(d, "nt", 46, "%s * %s", zx("nn", 13, 46), zx("t", 34, 46));
        def(d, "num", 34, "{$cc, 17'd0}");
        def(d, "den", 46, "%s + $nt", zx("num", 34, 46));
        break;
    default:
        /* n (n - 1) x^2 = (n x) ((n - 1) x) = nx (nx - x): two multipliers */
        def(d, "nx", 29, "%s * %s", zx("nn", 13, 29), zx("x", 17, 29));
        def(d, "nx1", 29, "$nx - %s", zx("x", 17, 29));
        next_stage(d);
        def(d, "sq", 57, "%s * %s", zx("nx", 29, 57), zx("nx1", 29, 57));
        def(d, "num", 34, "{$cc, 17'd0}");
        def(d, "den", 57, "%s + {11'd0, $nx, 17'd0} + $sq", zx("num", 34, 57));
        break;
    }
}

/* Restoring division of 2^16 N by D (N <= D): quotient bit 16 is N >= D,
 * then 16 times shift the remainder, compare, subtract; then the round
 * step q0 + (2 rem >= D). The remainder stays below D, so its difference
 * with D fits its own width. Each step is a call of the function dstep
 * (one net a step: an event-driven simulator evaluates it once). */
static void v_divide(datapath *d, unsigned wd, unsigned wn)
{
    d->div_bits = wd;
    if (!d->pipelined) {
        /* all 17 steps in one function: the same gates, one net */
        next_stage(d);
        d->div_whole = wn;
        def(d, "qr", 17 + wd, "divide($num, $den)");
        def(d, "up", 1, "({$qr[%u:0], 1'b0} >= %s)", wd - 1, zx("den", wd, wd + 1));
        def(d, "q", 17, "$qr[%u:%u] + {16'd0, $up}", 16 + wd, wd);
        return;
    }
    char prev[24] = "", name[24], rem[24], bits[24], pbits[24];
    for (int k = DIV_BITS - 1; k >= 0; k--) {
        int step = DIV_BITS - 1 - k;
        if (step % DIV_STEPS_PER_STAGE == 0)
            next_stage(d);
        snprintf(name, sizeof name, "s%d", k);
        if (!prev[0])
            def(d, name, wd + 1, "dstep(%s, $den)", zx("num", wn, wd + 1));
        else
            def(d, name, wd + 1, "dstep({$%s, 1'b0}, $den)", prev);
        snprintf(rem, sizeof rem, "r%d", k);
        def(d, rem, wd, "$%s[%u:0]", name, wd - 1);
        snprintf(bits, sizeof bits, "qb%d", k);
        if (k == DIV_BITS - 1)
            def(d, bits, 1, "$%s[%u]", name, wd);
        else
            def(d, bits, (unsigned)(DIV_BITS - k), "{$%s, $%s[%u]}", pbits, name, wd);
        snprintf(pbits, sizeof pbits, "%s", bits);
        snprintf(prev, sizeof prev, "%s", rem);
    }
    def(d, "up", 1, "({$%s, 1'b0} >= %s)", prev, zx("den", wd, wd + 1));
    def(d, "q", 17, "$%s + {16'd0, $up}", pbits);
}

/* divide(N, D) = {q0, rem}: the 17 steps of dstep in a loop. */
static void put_divide_function(sink *s, unsigned wd, unsigned wn)
{
    put(s,
        "    // the whole division: {q0, rem}, q0 = floor(2^16 N / D)\n"
        "    function [%u:0] divide;\n"
        "        input [%u:0] nm;\n"
        "        input [%u:0] dd;\n"
        "        reg [%u:0] st;\n"
        "        reg [16:0] qq;\n"
        "        integer k;\n"
        "        begin\n"
        "            st = dstep({%u'd0, nm}, dd);\n"
        "            qq = {16'd0, st[%u]};\n"
        "            for (k = 0; k < 16; k = k + 1) begin\n"
        "                st = dstep({st[%u:0], 1'b0}, dd);\n"
        "                qq = {qq[15:0], st[%u]};\n"
        "            end\n"
        "            divide = {qq, st[%u:0]};\n"
        "        end\n"
        "    endfunction\n\n",
        16 + wd, wn - 1, wd - 1, wd, wd + 1 - wn, wd, wd - 1, wd, wd - 1);
}

static void put_dstep_function(sink *s, unsigned wd)
{
    put(s,
        "    // one step of the restoring division: t = 2 rem (rem < D), out\n"
        "    // {t >= D, t - D or t}\n"
        "    function [%u:0] dstep;\n"
        "        input [%u:0] t;\n"
        "        input [%u:0] dd;\n"
        "        begin\n"
        "            if (t >= {1'b0, dd})\n"
        "                dstep = {1'b1, t[%u:0] - dd};\n"
        "            else\n"
        "                dstep = {1'b0, t[%u:0]};\n"
        "        end\n"
        "    endfunction\n\n",
        wd, wd, wd - 1, wd - 1, wd - 1);
}

/* The leading one of D (at s >= 16, D >= 65536) normalises D and N to
 * M = D 2^-k and N' = N 2^-k, k = s - 23, as one right shift of 2^7 D by
 * s - 16; then the table, the Newton step and the multiply. */
static void v_newton(datapath *d, unsigned wd, unsigned wn)
{
    next_stage(d);
    sink chain = {0};
    for (unsigned b = wd - 1; b >= 16; b--)
        put(&chain, "$den[%u] ? 6'd%u : ", b, b - 16);
    put(&chain, "6'd0");
    def(d, "sh", 6, "%s", chain.failed ? "?" : chain.buf);
    free(chain.buf);
    def(d, "mw", wd + 7, "{$den, 7'd0} >> $sh");
    partly_read(d);
    def(d, "m", 24, "$mw[23:0]");
    def(d, "nw", wd + 7, "{%s, 7'd0} >> $sh", zx("num", wn, wd));
    partly_read(d);
    def(d, "np", 24, "$nw[23:0]");
    d->uses_recip = 1;
    def(d, "r0", 12, "recip($m[22:15])");
    next_stage(d);
    def(d, "mr", 36, "%s * %s", zx("m", 24, 36), zx("r0", 12, 36));
    def(d, "e", 36, "36'd0 - $mr"); /* 2^36 - M r0, 0 < M r0 < 2^36 */
    next_stage(d);
    def(d, "re", 48, "%s * %s", zx("r0", 12, 48), zx("e", 36, 48));
    partly_read(d);
    def(d, "r1", 21, "$re[47:27]");
    next_stage(d);
    def(d, "nr", 46, "%s * %s + 46'd67108864", zx("np", 24, 46), zx("r1", 21, 46));
    partly_read(d);
    def(d, "q", 17, "$nr[43:27]");
}

static unsigned bit_length(uint64_t v)
{
    unsigned b = 0;
    for (; v; v >>= 1)
        b++;
    return b;
}

/* b = max(0, 65536 - ((A x + 2^15) >> 16)), then j times
 * b = (b b + 2^15) >> 16. */
static void v_pow(datapath *d, unsigned j, int takes_n, uint32_t a_q16)
{
    unsigned wa;
    next_stage(d);
    if (takes_n) {
        wa = 13 + 16 - j;
        def(d, "a", wa, "{$nn, %u'd0}", 16 - j);
    } else {
        wa = bit_length(a_q16) > 17 ? bit_length(a_q16) : 17; /* t at least as wide as b */
        def(d, "a", wa, "%u'd%u", wa, a_q16);
    }
    unsigned w = wa + 17;
    def(d, "ax", w, "%s * %s + %u'd32768", zx("a", wa, w), zx("x", 17, w), w);
    partly_read(d);
    def(d, "t", w - 16, "$ax[%u:16]", w - 1);
    if (w - 16 > 17) {
        def(d, "b", 17, "($t >= %u'd65536) ? 17'd0 : 17'd65536 - $t[16:0]", w - 16);
    } else {
        def(d, "b", 17, "($t >= 17'd65536) ? 17'd0 : 17'd65536 - $t");
    }
    char prev[16] = "b", name[16] = "b";
    for (unsigned i = 0; i < j; i++) {
        next_stage(d);
        char sq[16];
        snprintf(sq, sizeof sq, "bb%u", i);
        def(d, sq, 33, "%s * %s + 33'd32768", zx(prev, 17, 33), zx(prev, 17, 33));
        partly_read(d);
        snprintf(name, sizeof name, "b%u", i + 1);
        def(d, name, 17, "$%s[32:16]", sq);
        snprintf(prev, sizeof prev, "%s", name);
    }
    def(d, "q", 17, "$%s", name);
}

/* lut256: the module puts out addr = c[15:8]; value and delta (the
 * table's entry) come back from the memory, the same cycle when
 * combinational, the next when pipelined (a synchronous memory). */
static void v_lut(datapath *d, unsigned w)
{
    input(d, "c", 17);
    def(d, "sat", 1, "$c[16]");
    def(d, "f", 8, "$c[7:0]");
    def(d, "ad", 8, "$c[15:8]");
    d->addr = "ad";
    if (d->pipelined)
        next_stage(d);
    input(d, "value", w);
    input(d, "delta", w + 1);
    unsigned wy = w + 9;
    def(d, "y", wy, "{%s, 8'd0} + %s * %s", zx("value", w, wy - 8), zx("delta", w + 1, wy),
        zx("f", 8, wy));
    if (w == 8) {
        def(d, "qi", 17, "$y");
    } else {
        def(d, "yr", wy, "$y + %u'd%u", wy, 1u << (w - 9));
        partly_read(d);
        def(d, "qi", 17, "$yr[%u:%u]", w + 8, w - 8);
    }
    def(d, "q", 17, "$sat ? 17'd65536 : $qi");
}

static void build(datapath *d, const glint_fixed_form *f, uint32_t a_q16)
{
    d->q = "q";
    if (f->kind == GLINT_FIXED_LUT256) {
        v_lut(d, entry_bits_of(f));
        return;
    }
    if (f->kind == GLINT_FIXED_POW_TRUNC) {
        v_clamp(d, pow_takes_n(f));
        v_pow(d, squarings_of(f), pow_takes_n(f), a_q16);
        return;
    }
    v_clamp(d, 1);
    v_rational(d, f->kind);
    if (f->divider == GLINT_FIXED_NEWTON)
        v_newton(d, den_bits(f->kind), num_bits(f->kind));
    else
        v_divide(d, den_bits(f->kind), num_bits(f->kind));
}

static void free_datapath(datapath *d)
{
    for (int i = 0; i < d->count; i++)
        free(d->sig[i].expr);
}

unsigned glint_fixed_export_latency(const glint_fixed_form *form, int pipelined)
{
    if (!pipelined)
        return 0;
    datapath *d = calloc(1, sizeof *d);
    if (!d)
        return 0;
    d->pipelined = 1;
    build(d, form, 1);
    unsigned stages = (unsigned)d->stage + 1;
    free_datapath(d);
    free(d);
    return stages;
}

/* ---- the comments ---- */

static void put_formula_comment(sink *s, const glint_fixed_form *f, const char *lead, uint32_t n,
                                const glint_q16_lobe *lobe)
{
    uint32_t a_q16 = lobe->pow_a;
    const char *L = lead;
    switch (f->kind) {
    case GLINT_FIXED_SCHLICK:
        put(s, "%s schlick: f = N / D, x = 65536 - c, N = c, D = c + n x (D < 2^29).\n", L);
        break;
    case GLINT_FIXED_SCHLICK_MOD:
        put(s,
            "%s schlick-mod: f = N / D, x = 65536 - c, N = 2^17 c,\n"
            "%s D = 2^17 c + n x (3 2^16 + c) (D < 2^46).\n",
            L, L);
        break;
    case GLINT_FIXED_SCHLICK2:
        put(s,
            "%s schlick2: f = N / D, x = 65536 - c, N = 2^17 c,\n"
            "%s D = 2^17 c + 2^17 n x + n (n - 1) x^2 (D < 2^57).\n",
            L, L);
        break;
    case GLINT_FIXED_POW_TRUNC:
        put(s, "%s pow-trunc: max(0, 1 - a (1 - c))^m, m = 2^%u (%u squarings),\n", L,
            squarings_of(f), squarings_of(f));
        if (pow_takes_n(f))
            put(s, "%s a = n / m exactly: A = n << %u (Q16.16).\n", L, 16 - squarings_of(f));
        else if (pow_same_every_n(f))
            put(s, "%s A = round(65536 a) = %u (Q16.16), a = %.9g at every n, baked in.\n", L,
                a_q16, lobe->a);
        else
            put(s, "%s A = round(65536 a) = %u (Q16.16), a at n = %u, baked in.\n", L, a_q16,
                n);
        put(s,
            "%s t = (A x + 2^15) >> 16, x = 65536 - c; b = max(0, 65536 - t);\n"
            "%s then each squaring b = (b b + 2^15) >> 16.\n",
            L, L);
        return;
    case GLINT_FIXED_LUT256: {
        unsigned w = entry_bits_of(f);
        put(s,
            "%s lut256, w = %u: a 256-entry table of c^n, v_i = round(2^%u (i / 256)^n),\n"
            "%s d_i = v_(i+1) - v_i (v_256 = 2^%u), indexed by c >> 8;\n"
            "%s q = (256 v_i + d_i (c & 255)%s) >> %u; c >= 65536 gives 65536.\n"
            "%s The table holds 256 * 2 * %u bits; d_255 reaches 2^%u (w + 1 bits)\n"
            "%s when n is large (about n > 178 (w + 1)).\n",
            L, w, w, L, w, L, w == 8 ? "" : " + 2^(w - 9)", w - 8, L, w, w, L);
        return;
    }
    default: return;
    }
    if (f->divider == GLINT_FIXED_NEWTON)
        put(s,
            "%s Without division: s = the position of D's leading one (>= 16),\n"
            "%s M = (2^7 D) >> (s - 16) in [2^23, 2^24), N' = (2^7 N) >> (s - 16),\n"
            "%s r0 = RECIP[(M >> 15) & 255] (12 bits), E = 2^36 - M r0,\n"
            "%s R1 = (r0 E) >> 27, q = (N' R1 + 2^26) >> 27: within 0.79 LSB of\n"
            "%s 2^16 N / D, never above 65536.\n",
            L, L, L, L, L);
    else
        put(s,
            "%s q = round(2^16 N / D), ties up: the correctly rounded quotient\n"
            "%s (within 0.5 LSB).\n",
            L, L);
}

static void put_common_comment(sink *s, const glint_fixed_form *f, const char *L)
{
    char label[96];
    glint_fixed_form_label(f, label, sizeof label);
    put(s,
        "%s %s, generated by glint shader: bit for bit the integer form of\n"
        "%s glint/fixed.h (glint_q16_lobe_eval).\n"
        "%s Formats: c and the result q are Q0.16 (65536 is 1.0); q is in\n"
        "%s [0, 65536], rounded to nearest, and c = 65536 gives exactly 65536.\n",
        L, label, L, L, L);
}

/* ---- C ---- */

static void put_c_clamps(sink *s, int with_n, int zero_is_formula)
{
    put(s, "    if (c %s 0)\n        return 0;\n", zero_is_formula ? "<" : "<=");
    put(s, "    cc = c >= 65536 ? UINT64_C(65536) : (uint64_t)c;\n");
    if (with_n)
        put(s, "    nn = n < 1u ? 1u : n > 4096u ? 4096u : n;\n");
    put(s, "    x = UINT64_C(65536) - cc;\n");
}

static void put_c_rational(sink *s, const glint_fixed_form *f, const char *name)
{
    int nt = f->divider == GLINT_FIXED_NEWTON;
    if (nt) {
        const uint16_t *t = glint_fixed_recip_table();
        put(s, "/* RECIP[i] = round(4096 / (1 + (i + 0.5) / 256)) */\n");
        put(s, "static const uint16_t %s_recip[256] = {\n", name);
        for (int i = 0; i < 256; i++)
            put(s, "%s%u,%s", i % 12 == 0 ? "    " : " ", t[i],
                i % 12 == 11 || i == 255 ? "\n" : "");
        put(s, "};\n\n");
    }
    put(s, "uint32_t %s(int32_t c, uint32_t n);\n\nuint32_t %s(int32_t c, uint32_t n)\n{\n", name,
        name);
    put(s, "    uint64_t cc, nn, x, num, den;\n");
    if (nt)
        put(s, "    uint64_t mw, np, r0, e, r1;\n    unsigned s = 16;\n");
    put_c_clamps(s, 1, 0);
    switch (f->kind) {
    case GLINT_FIXED_SCHLICK:
        put(s, "    num = cc;\n    den = cc + nn * x;\n");
        break;
    case GLINT_FIXED_SCHLICK_MOD:
        put(s, "    num = cc << 17;\n    den = (cc << 17) + nn * (x * (UINT64_C(196608) + cc));\n");
        break;
    default:
        put(s, "    num = cc << 17;\n"
               "    den = (cc << 17) + ((nn * x) << 17) + (nn * x) * (nn * x - x);\n");
        break;
    }
    if (!nt) {
        put(s, "    return (uint32_t)(((num << 17) + den) / (den << 1));\n}\n");
        return;
    }
    put(s,
        "    while (den >> (s + 1))  /* den >= 65536: its leading one is at s >= 16 */\n"
        "        s++;\n"
        "    mw = (den << 7) >> (s - 16);  /* in [2^23, 2^24) */\n"
        "    np = (num << 7) >> (s - 16);\n"
        "    r0 = %s_recip[(mw >> 15) & 255u];\n"
        "    e = (UINT64_C(1) << 36) - mw * r0;\n"
        "    r1 = (r0 * e) >> 27;\n"
        "    return (uint32_t)((np * r1 + (UINT64_C(1) << 26)) >> 27);\n}\n",
        name);
}

static void put_c_pow(sink *s, const glint_fixed_form *f, const char *name, uint32_t a_q16)
{
    unsigned j = squarings_of(f);
    int takes_n = pow_takes_n(f);
    put(s, "uint32_t %s(int32_t c%s);\n\nuint32_t %s(int32_t c%s)\n{\n", name,
        takes_n ? ", uint32_t n" : "", name, takes_n ? ", uint32_t n" : "");
    put(s, "    uint64_t cc, %sx, a, t, b;\n", takes_n ? "nn, " : "");
    if (j)
        put(s, "    unsigned i;\n");
    put_c_clamps(s, takes_n, 1);
    if (takes_n)
        put(s, "    a = nn << %u;\n", 16 - j);
    else
        put(s, "    a = UINT64_C(%u);\n", a_q16);
    put(s,
        "    t = (a * x + (UINT64_C(1) << 15)) >> 16;\n"
        "    b = t >= 65536u ? 0u : UINT64_C(65536) - t;\n");
    if (j)
        put(s, "    for (i = 0; i < %uu; i++)\n        b = (b * b + (UINT64_C(1) << 15)) >> 16;\n",
            j);
    put(s, "    return (uint32_t)b;\n}\n");
}

static void put_c_lut(sink *s, const glint_q16_lobe *l, const char *name)
{
    unsigned w = l->entry_bits;
    put(s, "static const uint32_t %s_value[256] = {\n", name);
    for (int i = 0; i < 256; i++)
        put(s, "%s%u,%s", i % 10 == 0 ? "    " : " ", l->value[i],
            i % 10 == 9 || i == 255 ? "\n" : "");
    put(s, "};\nstatic const uint32_t %s_delta[256] = {\n", name);
    for (int i = 0; i < 256; i++)
        put(s, "%s%u,%s", i % 10 == 0 ? "    " : " ", l->delta[i],
            i % 10 == 9 || i == 255 ? "\n" : "");
    put(s, "};\n\n");
    put(s,
        "uint32_t %s(int32_t c);\n\n"
        "uint32_t %s(int32_t c)\n{\n"
        "    uint32_t i, f;\n"
        "    uint64_t y;\n"
        "    if (c <= 0)\n        return 0;\n"
        "    if (c >= 65536)\n        return 65536;\n"
        "    i = (uint32_t)c >> 8;\n"
        "    f = (uint32_t)c & 255u;\n"
        "    y = ((uint64_t)%s_value[i] << 8) + (uint64_t)%s_delta[i] * f;\n",
        name, name, name, name);
    if (w == 8)
        put(s, "    return (uint32_t)y;\n}\n");
    else
        put(s, "    return (uint32_t)((y + (UINT64_C(1) << %u)) >> %u);\n}\n", w - 9, w - 8);
}

/* ---- the entry point ---- */

glint_result glint_fixed_export(const glint_fixed_form *form, glint_fixed_lang lang, int pipelined,
                                uint32_t n, char **out, glint_error *err)
{
    if (!out || !form)
        return glint__fail(err, GLINT_ERR_INVALID, "no form or no output given");
    *out = NULL;
    if (pipelined && lang != GLINT_FIXED_LANG_VERILOG)
        return glint__fail(err, GLINT_ERR_DOMAIN, "only the Verilog module has a pipelined form");
    int needs_n = glint_fixed_export_needs_n(form, lang);
    glint_q16_lobe lobe;
    glint_result r = glint_q16_lobe_prepare(form, needs_n ? n : 1u, &lobe, err);
    if (r != GLINT_OK)
        return r;
    char name[96];
    glint_fixed_export_name(form, lang, pipelined, name, sizeof name);
    sink s = {0};
    const char *L = lang == GLINT_FIXED_LANG_C ? " *" : "//";
    if (lang == GLINT_FIXED_LANG_C)
        put(&s, "/*\n");
    put_common_comment(&s, form, L);
    put_formula_comment(&s, form, L, n, &lobe);
    if (lang == GLINT_FIXED_LANG_C) {
        int takes_n = is_rational(form) || pow_takes_n(form);
        put(&s,
            " * Domain: c is an int32_t, c %s 0 gives 0 and c >= 65536 counts as 65536;\n",
            form->kind == GLINT_FIXED_POW_TRUNC ? "<" : "<=");
        if (takes_n)
            put(&s, " * n is clamped into [1, 4096] (whole).\n");
        else if (pow_same_every_n(form))
            put(&s, " * the same lobe at every n (a does not depend on n): no n argument.\n");
        else
            put(&s, " * made for n = %u (the constants above are that n's).\n", n);
        put(&s, " * Integer operations only, every intermediate below 2^64; %s.\n */\n",
            form->divider == GLINT_FIXED_NEWTON && is_rational(form)
                ? "no division anywhere"
                : is_rational(form) ? "one 64-bit division" : "no division");
        put(&s, "#include <stdint.h>\n\n");
        if (is_rational(form))
            put_c_rational(&s, form, name);
        else if (form->kind == GLINT_FIXED_POW_TRUNC)
            put_c_pow(&s, form, name, lobe.pow_a);
        else
            put_c_lut(&s, &lobe, name);
    } else {
        datapath *d = calloc(1, sizeof *d);
        if (!d) {
            free(s.buf);
            return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
        }
        d->pipelined = pipelined;
        build(d, form, lobe.pow_a);
        int has_n = is_rational(form) || pow_takes_n(form);
        int lut = form->kind == GLINT_FIXED_LUT256;
        unsigned w = entry_bits_of(form);
        put(&s, "// Ports: c, 17 bits unsigned (> 65536 saturates to 65536)%s; q, 17 bits.\n",
            has_n ? "; n, 13 bits (0 counts as 1, > 4096 as 4096)" : "");
        if (pow_same_every_n(form))
            put(&s, "// The same lobe at every n (a does not depend on n): no n port.\n");
        else if (!has_n && !lut)
            put(&s, "// Made for n = %u (A above).\n", n);
        if (lut)
            put(&s,
                "// The table is a memory outside this module: addr = c[15:8] goes out,\n"
                "// the entry comes back as value (v_addr, %u bits) and delta (d_addr,\n"
                "// %u bits: one more than w, for d_255 = 2^w)%s.\n",
                w, w + 1,
                pipelined ? ", one clock after addr (a\n// synchronous memory)"
                          : ", in the same cycle\n// (asynchronous read)");
        if (pipelined)
            put(&s,
                "// Pipelined: a result every clock, q %u clocks after its c%s;\n"
                "// no reset (the pipeline fills in %u clocks).\n",
                (unsigned)d->stage + 1, has_n ? " and n" : "", (unsigned)d->stage + 1);
        else
            put(&s, "// Combinational.\n");
        if (is_rational(form) && form->divider == GLINT_FIXED_DIVIDE)
            put(&s,
                "// The division: 17 restoring steps of 2^16 N by D (two a pipeline\n"
                "// stage), then q = q0 + (2 rem >= D).\n");
        put(&s, "module %s (\n", name);
        if (pipelined)
            put(&s, "    input wire clk,\n");
        put(&s, "    input wire [16:0] c,\n");
        if (has_n)
            put(&s, "    input wire [12:0] n,\n");
        if (lut)
            put(&s,
                "    output wire [7:0] addr,\n    input wire [%u:0] value,\n"
                "    input wire [%u:0] delta,\n",
                w - 1, w);
        put(&s, "    output wire [16:0] q\n);\n");
        put_datapath(&s, d);
        put(&s, "endmodule\n");
        int failed = d->failed;
        free_datapath(d);
        free(d);
        if (failed) {
            free(s.buf);
            return glint__fail(err, GLINT_ERR_INVALID, "the Verilog datapath could not be built");
        }
    }
    if (s.failed) {
        free(s.buf);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
    }
    *out = s.buf;
    return GLINT_OK;
}
