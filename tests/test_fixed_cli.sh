#!/usr/bin/env bash
# The integer forms on the command line (--fixed): glint error's columns
# against closed forms where the form is c itself, eval against the
# division written out here, glint models --fixed's tables, and every bad
# format, exponent and model refused with exit 2 and a message naming it.
#   test_fixed_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
cd "$tmp" || exit 1

# ---- refusals ----------------------------------------------------------------------
expect_error 2 "--fixed: unknown fixed-point format 'q8'" error --fixed q8
expect_error 2 "'q8'" eval --fixed q8 -m schlick -n 10 --cos 0.5
expect_error 2 "-n 4097: the integer forms take a whole exponent n from 1 to 4096" \
    error --fixed q16 -n 4097
expect_error 2 "-n 2.5: the integer forms take a whole exponent" error --fixed q16 -n 2.5
# the value as given, not rounded to 9 digits (which read 4096, a valid n)
expect_error 2 "-n 4096\.0000001: the integer forms take a whole exponent" eval --fixed q16 -m schlick -n 4096.0000001 --cos 0.5
expect_error 2 "-n 1\.0000000000000002: the integer forms" error --fixed q16 -n 1.0000000000000002
expect_error 2 "-n 0" error --fixed q16 -n 0
expect_error 2 "--n-range 1.5: the integer forms take a whole exponent" \
    error --fixed q16 --n-range 1:3:0.5
expect_error 2 "sg has no integer form \(those that do: schlick, schlick-mod, schlick2, lyon" \
    error -m sg --fixed q16
expect_error 2 "lut256:7: the entry width W of lut256:W must be a whole number of bits from 8 to 24" \
    error --fixed q16 -m lut256:7
expect_error 2 "m = 3: the integer form takes m = 2\^j" \
    error --fixed q16 -m pow-trunc --param m=3
expect_error 2 "-n 10.5: the integer forms take a whole exponent" \
    eval --fixed q16 -m schlick -n 10.5 --cos 0.5
expect_error 2 "--f32 and --fixed" eval --fixed q16 -m schlick -n 10 --f32 --cos 0.5
expect_error 2 "--fixed lists every integer form" models --fixed -m schlick

# shader's integer languages take the forms without --fixed: its refusal
# names no --fixed the user did not give
run shader -m sg --lang verilog
[ "$rc" -eq 2 ] && grep -q "sg has no integer form" <<<"$err" || fail "shader -m sg --lang verilog: exit $rc: $err"
grep -q -- "--fixed" <<<"$err" && fail "shader -m sg --lang verilog names --fixed: $err"
# a out of range: named once, and no n when a does not depend on it; an a
# defined in n is checked at the n given, not at n = 1
expect_error 2 "^glint shader: pow-trunc: a = -1: the integer form takes a in \[0, 65536\)" \
    shader -m pow-trunc --param a=-1 --fixed q16 -n 100 --lang verilog
expect_error 2 "^glint error: pow-trunc: a = -1: the integer form" error --fixed q16 -m pow-trunc --param a=-1 -n 10
pt_n='pt = max(0, 1 - a (1 - c))^m ; m = 8, a = n - 2'
expect_error 2 "^glint shader: -n 1: pt: a = -1 at n = 1: the integer form" shader -m "$pt_n" --lang c-fixed -n 1
run shader -m "$pt_n" --lang c-fixed -n 100
[ "$rc" -eq 0 ] && grep -q "A = round(65536 a) = $((98 * 65536)) (Q16.16), a at n = 100" <<<"$out" ||
    fail "shader -m '$pt_n' -n 100: exit $rc: $err"

# a pow-trunc whose a does not depend on n is one lobe for every n: no -n,
# no n port or argument, A = 3 * 65536 baked in
pt3='pt = max(0, 1 - a (1 - c))^m ; m = 8, a = 3'
for lang in verilog c-fixed; do
    run shader -m "$pt3" --lang $lang
    [ "$rc" -eq 0 ] || fail "shader -m '$pt3' --lang $lang: exit $rc: $err"
    grep -q "A = round(65536 a) = $((3 * 65536)) (Q16.16), a = 3 at every n" <<<"$out" ||
        fail "shader -m '$pt3' --lang $lang: A: $out"
    expect_error 2 "-n 100: pt is the same at every n \(its a does not depend on n\)" \
        shader -m "$pt3" --lang $lang -n 100
done
run shader -m "$pt3" --lang verilog
grep -qE '^ *input +(wire +)?\[12:0\] +n' <<<"$out" && fail "shader -m '$pt3' --lang verilog: an n port: $out"
run shader -m "$pt3" --lang c-fixed
grep -qx 'uint32_t glint_pt_q16(int32_t c);' <<<"$out" || fail "shader -m '$pt3' --lang c-fixed: $out"
# its C against the arithmetic written out here: t = (A x + 2^15) >> 16,
# b = max(0, 2^16 - t), three squarings rounded to nearest (exact in awk)
if command -v "${CC:-cc}" >/dev/null; then
    printf '%s\n' "$out" >pt.c
    cat >pt_main.c <<'C'
#include <stdint.h>
#include <stdio.h>
uint32_t glint_pt_q16(int32_t c);
int main(void)
{
    for (int32_t c = -1; c <= 65537; c += 97)
        printf("%d %u\n", c, glint_pt_q16(c));
    return 0;
}
C
    "${CC:-cc}" -std=c99 -o pt pt.c pt_main.c 2>cc.err || fail "pt.c does not compile: $(cat cc.err)"
    want=$(awk 'BEGIN { for (c = -1; c <= 65537; c += 97) {
        if (c < 0) { print c, 0; continue }
        cc = c > 65536 ? 65536 : c; t = int((3 * 65536 * (65536 - cc) + 32768) / 65536)
        b = t >= 65536 ? 0 : 65536 - t
        for (i = 0; i < 3; i++) b = int((b * b + 32768) / 65536)
        print c, b } }')
    [ "$(./pt)" = "$want" ] || fail "pt's C is not the arithmetic of its comment: $(diff <(./pt) <(echo "$want") | head -5)"
fi

# ---- error --fixed -------------------------------------------------------------------
header=model,n,epi_max_rel,att_max_abs,tail_max,max_abs,rms,energy_ratio,half_width_deg,extent_deg,max_lsb,worst_c
run error --fixed q16 -m schlick -n 1 --format csv
[ "$rc" -eq 0 ] || fail "error --fixed q16 -m schlick -n 1: exit $rc: $err"
[ "$(sed -n 1p <<<"$out")" = "$header" ] || fail "the csv header: $(sed -n 1p <<<"$out")"
# schlick at n = 1 is c / (c + 1 - c) = c: q = c exactly, so no error at
# all, the energy of c itself, f = 0.5 at 60 degrees, f = 1/255 at acos(1/255)
# and the tail's largest f the largest input <= 1/255, 257 / 65536
want=$(awk 'BEGIN { printf "schlick q16,1,0,0,%.9g,0,0,1,60,%.9g,0,", 257 / 65536, atan2(sqrt(1 - 1 / 255^2), 1 / 255) * 45 / atan2(1, 1) }')
row=$(sed -n 2p <<<"$out")
[ "${row%,*}," = "$want" ] || fail "schlick at n = 1: '$row', want '$want...'"
[ "$(wc -l <<<"$out")" -eq 2 ] || fail "one row: $out"
# every default form, each n
run error --fixed q16-newton -n 10 1000 --format csv
[ "$rc" -eq 0 ] || fail "error --fixed q16-newton: exit $rc: $err"
[ "$(cut -d, -f1 <<<"$out" | tail -n +2 | uniq | tr '\n' '|')" = \
  "schlick q16-newton|schlick-mod q16-newton|schlick2 q16-newton|lyon q16|lut256 q16|lut256:12 q16|" ] ||
    fail "the default forms: $(cut -d, -f1 <<<"$out" | uniq | tr '\n' '|')"
[ "$(wc -l <<<"$out")" -eq 13 ] || fail "six forms at two n: $out"
# the divide variants round correctly: at most half an LSB
run error --fixed q16 -m schlick-mod -m schlick2 -n 3 77 4096 --format csv
awk -F, 'NR > 1 && $11 > 0.5 + 1e-6 { bad = 1 } END { exit bad }' <<<"$out" ||
    fail "a divide variant beyond 0.5 LSB: $out"
# json: the same columns
run error --fixed q16 -m lut256 -n 10 --format json
grep -q '"model": "lut256 q16", "n": 10, ' <<<"$out" || fail "json: $out"
grep -q '"max_lsb": [0-9.e-]*, "worst_c": [0-9]*}' <<<"$out" || fail "json: max_lsb, worst_c: $out"

# ---- eval --fixed ------------------------------------------------------------------
# schlick at n = 10, c = 0.9: c rounds to 58982, x = 65536 - c, D = c + 10 x,
# q = floor((2^17 c + D) / (2 D)) (every step exact in awk's doubles)
want=$(awk 'BEGIN { c = 58982; d = c + 10 * (65536 - c); q = int((131072 * c + d) / (2 * d));
                    printf "%.9g %d", q / 65536, q }')
expect_out "$want" eval --fixed q16 -m schlick -n 10 --cos 0.9
expect_out "$(printf '0.25 16384\n1 65536\n0 0\nnan nan')" \
    eval --fixed q16 -m schlick -n 1 --cos 0.25 1.5 -0.5 nan

# ---- models --fixed --------------------------------------------------------------------
run models --fixed --format csv
[ "$rc" -eq 0 ] || fail "models --fixed: exit $rc: $err"
[ "$(sed -n 1p <<<"$out")" = \
  "model,cells,pipe_cells,latency,multipliers,dividers,table_bits,max_lsb,max_abs_n10,max_abs_n100,max_abs_n1000" ] ||
    fail "models --fixed header: $(sed -n 1p <<<"$out")"
# lut256's table is 256 values and deltas of w bits: 512 w
for w in 8 12 24; do
    [ "$(grep "^lut256:$w q16," <<<"$out" | cut -d, -f7)" = "$((512 * w))" ] ||
        fail "lut256:$w's table bits: $(grep "^lut256:$w " <<<"$out")"
done
[ "$(grep '^lut256 q16,' <<<"$out" | cut -d, -f7)" = 8192 ] || fail "lut256's table bits"
[ "$(grep -c . <<<"$out")" -eq 18 ] || fail "nine forms and eight more widths: $out"
# docs/METRICS.md: at n = 1000 lut256's max_abs is above 0.4 at every width
awk -F, '/^lut256/ && !($11 > 0.4) { bad = 1 } END { exit bad }' <<<"$out" ||
    fail "a lut256 width with max_abs <= 0.4 at n = 1000: $out"
run models --fixed
grep -qE '^  n = 1000: none' <<<"$out" || fail "models --fixed: no width is as good at n = 1000: $out"
grep -qE '^  n = 10: w = 8 \(4096 bits\)' <<<"$out" || fail "models --fixed at n = 10: $out"
grep -qE '^  n = 100: w = 8 \(4096 bits\)' <<<"$out" || fail "models --fixed at n = 100: $out"

finish fixed_cli
