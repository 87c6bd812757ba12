#!/usr/bin/env bash
# The integer forms exported by glint shader, held bit for bit to the
# library (fixed_expect prints what glint_q16_lobe_eval gives):
#   test_fixed_hw.sh c GLINT EXPECT CC        every C form compiled with the
#       strictest flags, over every c in [0, 65536] and beyond, at several n
#   test_fixed_hw.sh sim GLINT EXPECT MODEL DIVIDER   the Verilog module,
#       combinational and pipelined, simulated by Icarus Verilog over every c
#   test_fixed_hw.sh lint GLINT               verilator --lint-only -Wall on
#       every module: no warning
#   test_fixed_hw.sh usage GLINT              the bad combinations: exit 2
glint=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../lib.sh"

# The forms: MODEL DIVIDER (the rows of src/shader/fixed_gates.h).
forms="schlick:q16 schlick:q16-newton schlick-mod:q16 schlick-mod:q16-newton schlick2:q16
schlick2:q16-newton lyon:q16 lut256:q16 lut256:12:q16"

# emit FILE ARGS...: glint shader ARGS... into FILE, or fail
emit() {
    local file=$1
    shift
    "$glint" shader "$@" >"$file" 2>"$tmp/emit.err" || { fail "glint shader $*: $(cat "$tmp/emit.err")"; return 1; }
}

model_of() { echo "${1%:*}"; }
divider_of() { echo "${1##*:}"; }

case $1 in
c)
    expect=$3 cc=$4
    # pow-trunc (the model, its a baked for each n) besides the rows
    for f in $forms pow-trunc:q16; do
        model=$(model_of "$f") div=$(divider_of "$f")
        takes_n=1
        case $model in lut256* | pow-trunc) takes_n=0 ;; esac
        # a form with n an argument is compiled once; one with a constant per n
        # once for each n
        if [ $takes_n = 1 ]; then ns="0 1 2 100 1000 4096 5000"; else ns="1 100 4096"; fi
        for n in $ns; do
            # a form with a constant per n is generated for each n, the others once
            if [ $takes_n = 0 ] || [ "$n" = 0 ]; then
                extra=()
                [ $takes_n = 0 ] && extra=(-n "$n")
                emit "$tmp/form.c" -m "$model" --fixed "$div" --lang c-fixed "${extra[@]}" || continue
                name=$(sed -n 's/^uint32_t \([a-z0-9_]*\)(.*/\1/p' "$tmp/form.c" | head -1)
                if [ $takes_n = 1 ]; then call="$name(c, n)"; else call="$name(c)"; fi
                cat >"$tmp/driver.c" <<DRIVER
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include "form.c"
int main(int argc, char **argv)
{
    static const int32_t extra[] = {-1, -65536, INT32_MIN, 65537, 100000, INT32_MAX};
    uint32_t n = argc > 1 ? (uint32_t)strtoul(argv[1], NULL, 10) : 1u;
    int32_t c;
    unsigned i;
    (void)n;
    for (c = 0; c <= 65536; c++)
        printf("%u\n", (unsigned)$call);
    for (i = 0; i < sizeof extra / sizeof extra[0]; i++) {
        c = extra[i];
        printf("%u\n", (unsigned)$call);
    }
    return 0;
}
DRIVER
                "$cc" -std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wsign-conversion \
                    -Wmissing-prototypes -O1 -c "$tmp/form.c" -o "$tmp/form.o" 2>"$tmp/cc.err" ||
                    { fail "$model $div: the C form does not compile cleanly: $(head -20 "$tmp/cc.err")"; continue; }
                "$cc" -std=c99 -O1 -I"$tmp" "$tmp/driver.c" -o "$tmp/driver" 2>"$tmp/cc.err" ||
                    { fail "$model $div: the driver does not build: $(head -20 "$tmp/cc.err")"; continue; }
                if [ "$div" = q16-newton ]; then
                    # code without comments: no '/' operator, no floating point
                    sed -e 's#/\*.*\*/##g' -e '/^\/\*/,/\*\//d' -e '/^ \*/d' "$tmp/form.c" >"$tmp/code.c"
                    grep -n '/' "$tmp/code.c" && fail "$model $div: the newton C form divides"
                    grep -nwE 'float|double|long double' "$tmp/code.c" && fail "$model $div: floating point"
                fi
                grep -nwE 'float|double' <(sed -e 's#/\*.*\*/##g' -e '/^ \*/d' "$tmp/form.c") &&
                    fail "$model $div: floating point in the C form"
                grep -q '^#include <stdint.h>$' "$tmp/form.c" &&
                    [ "$(grep -c '^#include' "$tmp/form.c")" = 1 ] || fail "$model $div: includes more than <stdint.h>"
            fi
            "$tmp/driver" "$n" >"$tmp/got" || fail "$model $div n=$n: the driver failed"
            "$expect" "$model" "$div" "$n" c >"$tmp/want" || fail "$model $div n=$n: fixed_expect failed"
            if ! cmp -s "$tmp/got" "$tmp/want"; then
                fail "$model $div n=$n: the C form differs from the library (first lines: line: got | library)"
                paste -d'|' "$tmp/got" "$tmp/want" | awk -F'|' '$1 != $2 { print NR ": " $0; if (++k == 5) exit }'
            fi
        done
    done
    finish "fixed C"
    ;;
sim)
    expect=$3 model=$4 div=$5
    command -v iverilog >/dev/null || { fail "iverilog is missing (scripts/deps.sh installs it)"; finish "fixed sim"; }
    defs=(-DHAS_N)
    case $model in
    lut256) defs=(-DLUT -DW=16) ;;
    lut256:*) defs=(-DLUT -DW="${model#lut256:}") ;;
    esac
    for pipe in 0 1; do
        flag=()
        [ $pipe = 1 ] && flag=(--pipelined)
        emit "$tmp/m.v" -m "$model" --fixed "$div" --lang verilog "${flag[@]}" || continue
        name=$(sed -n 's/^module \([a-z0-9_]*\) (.*/\1/p' "$tmp/m.v")
        pdefs=()
        if [ $pipe = 1 ]; then
            lat=$(sed -n 's/.* q \([0-9]*\) clocks after.*/\1/p' "$tmp/m.v")
            [ -n "$lat" ] || { fail "$name: no latency stated"; continue; }
            pdefs=(-DPIPE -DLAT="$lat")
        fi
        iverilog -g2001 -o "$tmp/sim" -DDUT="$name" "${defs[@]}" "${pdefs[@]}" "$here/tb.v" "$tmp/m.v" \
            2>"$tmp/iv.err" || { fail "$name: iverilog: $(head -20 "$tmp/iv.err")"; continue; }
        [ -s "$tmp/iv.err" ] && fail "$name: iverilog warns: $(head -20 "$tmp/iv.err")"
        # the two ends of n (the narrowest and the widest products); the
        # pipelined module is the same datapath with registers between its
        # stages: the widest n checks those and the latency
        ns="1 4096"
        [ $pipe = 1 ] && ns="4096"
        # n = 0 and 8191 check the n port's clamp (to 1 and 4096): the same
        # text in every module, so checked where the simulation is quick
        if [ $pipe = 0 ] && { [ "$div" = q16-newton ] || [ "$model" = lyon ]; }; then ns="$ns 0 8191"; fi
        for n in $ns; do
            mkdir -p "$tmp/v$n"
            "$expect" "$model" "$div" "$n" v "$tmp/v$n" || { fail "fixed_expect $model $div $n failed"; continue; }
            vvp -n "$tmp/sim" +dir="$tmp/v$n" +n="$n" >"$tmp/sim.out" 2>&1
            grep -q '^mismatches 0$' "$tmp/sim.out" ||
                fail "$name n=$n: the simulation differs from the library: $(head -12 "$tmp/sim.out")"
        done
    done
    finish "fixed sim $model $div"
    ;;
lint)
    command -v verilator >/dev/null || { fail "verilator is missing (scripts/deps.sh installs it)"; finish "fixed lint"; }
    for f in $forms; do
        model=$(model_of "$f") div=$(divider_of "$f")
        for flag in "" --pipelined; do
            emit "$tmp/m.v" -m "$model" --fixed "$div" --lang verilog $flag || continue
            name=$(sed -n 's/^module \([a-z0-9_]*\) (.*/\1/p' "$tmp/m.v")
            cp "$tmp/m.v" "$tmp/$name.v"
            (cd "$tmp" && verilator --lint-only -Wall "$name.v") >"$tmp/lint.out" 2>&1 ||
                fail "$name: verilator --lint-only -Wall: $(head -20 "$tmp/lint.out")"
            [ -s "$tmp/lint.out" ] && fail "$name: verilator says: $(head -20 "$tmp/lint.out")"
        done
    done
    # a pow-trunc model baked for one n has no n port
    if emit "$tmp/m.v" -m pow-trunc --lang verilog -n 100; then
        grep -q 'input wire \[12:0\] n' "$tmp/m.v" && fail "pow-trunc -n 100: an n port"
        cp "$tmp/m.v" "$tmp/glint_pow_trunc_q16.v"
        (cd "$tmp" && verilator --lint-only -Wall glint_pow_trunc_q16.v) >"$tmp/lint.out" 2>&1 ||
            fail "pow-trunc: verilator --lint-only -Wall: $(head -20 "$tmp/lint.out")"
        [ -s "$tmp/lint.out" ] && fail "pow-trunc: verilator says: $(head -20 "$tmp/lint.out")"
    fi
    finish "fixed lint"
    ;;
usage)
    expect_error 2 'no integer form' shader -m phong --lang verilog
    expect_error 2 'no integer form' shader -m sg --lang c-fixed
    expect_error 2 '--fixed is for --lang c-fixed or verilog' shader -m schlick --fixed q16
    expect_error 2 '--fixed is for --lang c-fixed or verilog' shader -m schlick --lang hlsl --fixed q16-newton
    expect_error 2 '--pipelined is for --lang verilog' shader -m schlick --pipelined
    expect_error 2 '--pipelined is for --lang verilog' shader -m schlick --lang c-fixed --pipelined
    expect_error 2 '(-n|--exponent) is for --lang c-fixed or verilog' shader -m schlick -n 10
    expect_error 2 'unknown fixed-point format' shader -m schlick --lang verilog --fixed q8
    expect_error 2 '-n N missing: lut256 in c-fixed' shader -m lut256 --lang c-fixed
    expect_error 2 '-n N missing' shader -m pow-trunc --lang verilog
    expect_error 2 '-n 0: the integer forms take a whole exponent n from 1 to 4096' shader -m lut256 --lang c-fixed -n 0
    expect_error 2 '-n 4097' shader -m lut256 --lang c-fixed -n 4097
    expect_error 2 '-n 2.5' shader -m lut256:12 --lang c-fixed -n 2.5
    expect_error 2 "'x' is not a number" shader -m lut256 --lang c-fixed -n x
    expect_error 2 'takes n at run time' shader -m schlick-mod --lang verilog -n 100
    expect_error 2 'memory outside the module' shader -m lut256 --lang verilog -n 100
    expect_error 2 'lut256:W must be' shader -m lut256:30 --lang verilog
    expect_error 2 '--full is for' shader -m schlick --lang verilog --full
    expect_error 2 'unknown language' shader -m schlick --lang vhdl
    finish "fixed usage"
    ;;
*)
    echo "usage: test_fixed_hw.sh c|sim|lint|usage GLINT ..." >&2
    exit 2
    ;;
esac
