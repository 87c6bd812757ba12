#!/usr/bin/env bash
# The glint command as a user runs it: documented examples, values checked
# against awk's own arithmetic, every error case with its exit status and
# message, and the machine-readable outputs.
#   test_cli.sh GLINT_BINARY SOURCE_DIR
set -u
glint=$1
src=$2
. "$(dirname "$0")/lib.sh"

# awk_eval FORMULA N VALUES...: the printed formula in awk's doubles, %.9g.
# FORMULA is awk code in c and n; values are cosines.
awk_eval() {
    local formula=$1 n=$2
    shift 2
    printf '%s\n' "$@" | awk -v n="$n" "{ c = \$1; printf \"%.9g\\n\", $formula }"
}
awk_cos_deg() {
    printf '%s\n' "$@" | awk '{ printf "%.17g\n", cos($1 * atan2(0, -1) / 180) }'
}

# ---- documented examples ---------------------------------------------------
expect_out 0.315789474 eval -m schlick-mod -n 10 --cos 0.9
expect_out "$(awk_eval 'c / (n - n*c + c)' 100 $(awk_cos_deg 0 5 10))" \
    eval -m schlick -n 100 --angle 0 5 10
expect_error 2 '(^| )-n( |:)' eval -m sg -n -3 --cos 0.5

# ---- values, each model against awk's arithmetic -----------------------------
cosines="0 0.1 0.5 0.8 0.9 0.95 0.99 0.999 1"
for n in 1 10 250; do
    expect_out "$(awk_eval 'c ^ n' $n $cosines)" eval -m phong -n $n --cos $cosines
    expect_out "$(awk_eval 'c / (n - n*c + c)' $n $cosines)" eval -m schlick -n $n --cos $cosines
    expect_out "$(awk_eval 'c / (0.5*n*(1 - c*c) + n - n*c + c)' $n $cosines)" \
        eval -m schlick-mod -n $n --cos $cosines
    expect_out "$(awk_eval 'exp(n * (c - 1))' $n $cosines)" eval -m sg -n $n --cos $cosines
    expect_out "$(awk_eval 'c / (n - n*c + c + 0.5*n*(n-1)*(1-c)*(1-c))' $n $cosines)" \
        eval -m schlick2 -n $n --cos $cosines
done

# ---- domain rules --------------------------------------------------------------
expect_out "$(printf '0\n1\nnan\n0')" eval -m schlick -n 10 --cos -0.5 1.5 nan -0
expect_out "$(printf '0\n1\nnan')" eval -m schlick -n 10 --f32 --cos -0.5 1.5 nan
expect_out "$(awk 'BEGIN { printf "%.9g\n%.9g\n", exp(-3), 0 }')" eval -m sg -n 3 --cos 0 -0.001
expect_out 0 eval -m schlick-mod -n 5 --angle 90
expect_out 0 eval -m phong -n 5 --angle 135
expect_out 1 eval -m sg -n 5 --angle 0
# schlick at n = 1 is c itself, in f32 too: float(0.3) printed with %.9g
expect_out 0.300000012 eval -m schlick -n 1 --f32 --cos 0.3
expect_out 0.3 eval -m schlick -n 1 --cos 0.3
# options in any order, long forms and inline values
expect_out 0.315789474 eval --cos 0.9 --exponent=10 --model=schlick-mod
expect_out 0.315789474 eval -mschlick-mod -n10 --cos=0.9
expect_out "$(printf '1\n0.5')" eval -m schlick -n 1 --cos 1 --cos 0.5

# ---- bad input -----------------------------------------------------------------
expect_error 2 "-n 0: exponent n = 0" eval -m sg -n 0 --cos 0.5
expect_error 2 "-n nan: exponent n = nan" eval -m sg -n nan --cos 0.5
expect_error 2 "-n inf: exponent n = inf" eval -m sg -n inf --cos 0.5
expect_error 2 "-n: '1e400' is too large" eval -m sg -n 1e400 --cos 0.5
expect_error 2 "--exponent -1: exponent n = -1" eval -m sg --exponent -1 --cos 0.5
expect_error 2 "-n: 'ten' is not a number" eval -m sg -n ten --cos 0.5
expect_error 2 "-n 1e39: exponent n = 1e\\+39: too large for float" eval -m sg -n 1e39 --f32 --cos 0.5
expect_error 2 "-m: unknown model 'blinn' \\(valid: phong, schlick, schlick-mod, sg, schlick2, ue4-mobile, lyon, kuijk-blake, schlick-mod-k, sg-a, pow-trunc\\); or a formula" \
    eval -m blinn -n 10 --cos 0.5
expect_error 2 "missing -m" eval -n 10 --cos 0.5
expect_error 2 "missing -n" eval -m sg --cos 0.5
expect_error 2 "missing --cos" eval -m sg -n 10
expect_error 2 "not both" eval -m sg -n 10 --cos 0.5 --angle 10
expect_error 2 "--cos: 'x' is not a number" eval -m sg -n 10 --cos x
expect_error 2 "--cos.*needs at least one number" eval -m sg -n 10 --cos
# what the user typed is quoted with its control bytes written out (. for a quote)
expect_error 2 '-n: .1\\x1b\[31m. is not a number' eval -m sg -n $'1\033[31m' --cos 0.5
[[ $err != *$'\033'* ]] || fail "-n: an ESC byte reached stderr"
expect_error 2 '--cos: .0.5\\r. is not a number' eval -m sg -n 10 --cos $'0.5\r'
[[ $err != *$'\r'* ]] || fail "--cos: a CR reached stderr"
expect_error 2 'unknown command .ev\\x1bal.' $'ev\033al'
[[ $err != *$'\033'* ]] || fail "an unknown command's ESC byte reached stderr"
expect_error 2 "unknown option '--bogus'" eval -m sg -n 10 --cos 0.5 --bogus
expect_error 2 "unexpected argument 'extra'" eval -m sg -n 10 --cos 0.5 extra
expect_error 2 "option '-m' needs a value" eval -n 10 --cos 0.5 -m
expect_error 2 "option '--f32' takes no value" eval -m sg -n 10 --cos 0.5 --f32=yes
expect_error 2 "unknown command 'evaluate'" evaluate -m sg
expect_error 2 "--format: unknown format 'xml'" models --format xml
expect_error 2 "unknown option '--bogus'" models --format csv --bogus
expect_error 2 "unknown command 'nope'" help nope
run
[ "$rc" -eq 2 ] || fail "glint with no command: exit $rc, want 2"
grep -q "usage: glint <command>" <<<"$err" || fail "glint with no command: no usage on stderr"
if [ -w /dev/full ]; then
    "$glint" models >/dev/full 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 1 ] || fail "glint models >/dev/full: exit $rc, want 1"
    grep -q "writing standard output" "$tmp/err" || fail "glint models >/dev/full: no message"
fi

# ---- numbers: one syntax, the formulas' -------------------------------------------------
# decimal, with a sign, one '.' at most, an exponent; inf and nan
expect_out "$(awk_eval 'c / (n - n*c + c)' 10 0.9 0.5)" eval -m schlick -n +10 --cos .9 +5e-1
expect_out "$(awk_eval 'c / (n - n*c + c)' 10 0.9)" eval -m schlick -n 10. --cos 0.9
expect_out nan eval -m schlick -n 10 --cos NaN
for bad in ' 5' '5 ' '1 0' 0x10 0X1p3 1.2.3 1e5.0 '' . e5 1e infinity; do
    expect_error 2 "-n: '$bad' is not a number" eval -m sg -n "$bad" --cos 0.5
done
expect_error 2 "-n: ' 5' is not a number: a number has no blanks" eval -m sg -n ' 5' --cos 0.5
expect_error 2 "-n: '0x10' is not a number: numbers are decimal" eval -m sg -n 0x10 --cos 0.5
expect_error 2 "--cos: '0x1' is not a number" eval -m sg -n 10 --cos 0x1
expect_error 2 "unknown name 'x10'" eval -m 'c * 0x10' -n 10 --cos 0.5
# beyond a double's range: refused as in a formula, not inf or 0
expect_error 2 "--cos: '1e-400' is too small: not 0, but below the smallest double" \
    eval -m sg -n 10 --cos 1e-400
expect_out "$(printf '%.9g' 1e-310)" eval -m c -n 10 --cos 1e-310
expect_error 2 "--cos: '-1e999' is too large" eval -m sg -n 10 --cos -1e999
expect_out "$(printf '0\n0')" eval -m schlick -n 10 --cos 0e-999 -0.0
expect_error 2 "--camera 30, 20,3: expected 3 finite numbers" render sphere --camera '30, 20,3' -o x.png
expect_error 2 "--camera 0x1,20,3: expected 3 finite numbers" render sphere --camera 0x1,20,3 -o x.png
expect_error 2 "--n-range ' 1:10': A ' 1' is not a number" error --n-range ' 1:10'
expect_error 2 "--n-range '1:1e999': B '1e999' is too large" error --n-range 1:1e999
expect_error 2 "--range 0x0:45: not A:B" plot lobe --range 0x0:45 -o x.png
# an option of one value given twice is refused, not the last taken
expect_error 2 "^glint eval: -n 20: -n was given already \(-n 10\): it takes one value$" \
    eval -m sg -n 10 -n 20 --cos 0.5
expect_error 2 "--exponent 20: -n was given already \(-n 10\)" eval -m sg -n 10 --exponent 20 --cos 0.5
expect_error 2 "-n 10: --exponent was given already \(--exponent 10\)" eval -m sg --exponent=10 -n10 --cos 0.5
expect_error 2 "--format json: --format was given already \(--format csv\)" error --format csv --format json
expect_error 2 "-j 2: -j was given already" error -j 1 -j 2
expect_error 2 "--metric rms: --metric was given already" fit -m schlick-mod-k --metric rms --metric rms
expect_error 2 "--format csv: --format was given already" models --format csv --format csv
expect_error 2 "--sample 3: --sample was given already" models --errors --sample 3 --sample 3
expect_error 2 "-o b.png: -o was given already" render sphere -o a.png -o b.png
expect_error 2 "--ssaa 2: --ssaa was given already" compare sphere --ssaa 2 --ssaa 2 -o a.png
expect_error 2 "--size 64x64: --size was given already" plot lobe --size 64x64 --size 64x64
expect_error 2 "--lang glsl: --lang was given already" shader -m schlick --lang hlsl --lang glsl
expect_error 2 "-n 5: -n was given already" shader -m schlick -n 5 -n 5
expect_error 2 "-n 5: -n was given already" bench --quick -n 5 -n 5
expect_error 2 "--only lobe: --only was given already" bench --only lobe --only lobe
expect_error 2 "-o b: -o was given already" report -o a -o b
expect_error 2 "-o b: -o was given already" explore -o a -o b
[ ! -e a.png ] && [ ! -e b.png ] && [ ! -e a ] && [ ! -e b ] || fail "a refused option wrote a file"
# options that take a list, or one of several each time, keep taking them
expect_out "$(printf '1\n0.5')" eval -m schlick -n 1 --cos 1 --cos 0.5
run error -m schlick -n 10 -n 20 --n-range 30:31 --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f2 | tr '\n' ' ')" = "10 20 30 31 " ] ||
    fail "error -n 10 -n 20 --n-range 30:31: the exponents $(tail -n +2 <<<"$out" | cut -d, -f2)"

# ---- help -------------------------------------------------------------------------
for args in "help" "--help" "-h"; do
    run $args
    [ "$rc" -eq 0 ] || fail "glint $args: exit $rc"
    for cmd in models eval error fit help; do
        grep -qE "^  $cmd " <<<"$out" || fail "glint $args does not list '$cmd'"
    done
done
for cmd in models eval error fit help; do
    run $cmd --help
    [ "$rc" -eq 0 ] && grep -q "^usage: glint $cmd" <<<"$out" || fail "glint $cmd --help"
    run help $cmd
    [ "$rc" -eq 0 ] && grep -q "^usage: glint $cmd" <<<"$out" || fail "glint help $cmd"
done
run eval --help
for opt in --model --exponent --cos --angle --f32 --help; do
    grep -q -- "$opt" <<<"$out" || fail "glint eval --help does not mention $opt"
done
run --version
grep -qE '^glint [0-9]+\.[0-9]+\.[0-9]+$' <<<"$out" || fail "glint --version: '$out'"

# ---- models ------------------------------------------------------------------------
names="phong schlick schlick-mod sg schlick2 ue4-mobile lyon kuijk-blake schlick-mod-k sg-a pow-trunc"
run models --format csv
[ "$(head -1 <<<"$out")" = "name,kind,formula,params,mul,add,div,transcendental,origin" ] ||
    fail "models csv header: $(head -1 <<<"$out")"
[ "$(cut -d, -f1 <<<"$out" | tail -n +2 | tr '\n' ' ')" = "$names " ] ||
    fail "models csv names: $(cut -d, -f1 <<<"$out" | tail -n +2 | tr '\n' ' ')"
grep -q '^schlick-mod,kernel,c / (0.5 n (1 - c^2) + n - n c + c),,3,3,1,0,' <<<"$out" || fail "models csv formula"
grep -q '^schlick-mod-k,family,c / (k n (1 - c^2) + n - n c + c),k = 0.5,' <<<"$out" || fail "models csv family"
grep -q '^"kuijk-blake",\|^kuijk-blake,formula,.*,"a = (n + 5.6) / (n (0.09 n + 5.2)), b = (n + 65) / (5 n + 31.7)",2,6,2,1,' <<<"$out" ||
    fail "models csv kuijk-blake: $(grep kuijk <<<"$out")"
run models
for name in $names; do
    grep -qE "^$name " <<<"$out" || fail "models table lacks $name"
done
if command -v jq >/dev/null; then
    run models --format json
    [ "$(jq -r '.[].name' <<<"$out" | tr '\n' ' ')" = "$names " ] || fail "models json: $out"
    [ "$(jq -r '.[] | select(.name == "sg") | .transcendental' <<<"$out")" = 1 ] ||
        fail "models json: sg transcendental count"
    [ "$(jq -r '[.[] | select(.kind == "family")] | length' <<<"$out")" = 3 ] || fail "models json: families"
    run models --errors --format json
    [ "$(jq length <<<"$out")" = 8 ] || fail "models --errors json: every row with a stated error: $out"
else
    fail "jq is missing (scripts/deps.sh installs it)"
fi

# --errors prints GLINT_LOBE_ULP_TABLE: compared with the X-macro rows of
# the header, the figures' one source.
header="$src/include/glint/lobe.h"
ulp_table=$(sed -n '/define GLINT_LOBE_ULP_TABLE/,/^$/p' "$header")
xrows=$(sed -n 's/^ *X("[a-z0-9-]*", *\([0-9.]*\), *\([-0-9.e]*\)f, *\([0-9.e+]*\)f,.*/\1 \2 \3/p' <<<"$ulp_table")
[ "$(wc -l <<<"$xrows")" -eq 8 ] || fail "could not read GLINT_LOBE_ULP_TABLE from lobe.h"
run models --errors --format csv
[ "$(head -1 <<<"$out")" = "model,max_ulp,worst_cos,worst_n,f32,f64,fast_bound,fast_max_ulp,bound" ] ||
    fail "errors csv header"
i=0
while IFS=' ' read -r ulp wc wn; do
    i=$((i + 1))
    row=$(sed -n "$((i + 1))p" <<<"$out")
    name=$(cut -d, -f1 <<<"$row")
    got=$(cut -d, -f2-4 <<<"$row")
    want=$(awk -v u="$ulp" -v c="$wc" -v n="$wn" 'BEGIN { printf "%.9g,%.9g,%.9g", u, c, n }')
    [ "$got" = "$want" ] || fail "models --errors row $name: '$got', header says '$want'"
done <<<"$xrows"
# and the fast forms' columns GLINT_LOBE_FAST_ULP_TABLE's bound and measured
# (phong's fast form is its exact one: its bound is the exact one's, an
# expression of GLINT_LIBM_MAX_ULP, checked below against the bound column)
xfast=$(sed -n 's/^ *X("[a-z0-9-]*", *\([0-9A-Z_. +]*\), *\([0-9.]*\), *[-0-9.e]*f, *[0-9.e+]*f).*/\1,\2/p' "$header")
[ "$(wc -l <<<"$xfast")" -eq 5 ] || fail "could not read GLINT_LOBE_FAST_ULP_TABLE from lobe.h"
want=$(awk -F, 'NR > 1 { printf "%.9g,%.9g\n", $1, $2 }' <<<"$xfast")
[ "$(tail -n +3 <<<"$out" | head -4 | cut -d, -f7-8)" = "$want" ] || fail "models --errors fast columns"
phong=$(sed -n 2p <<<"$out")
[ "$(cut -d, -f1 <<<"$phong")" = phong ] || fail "models --errors: phong is not the first row"
[ "$(cut -d, -f7 <<<"$phong")" = "$(cut -d, -f9 <<<"$phong")" ] ||
    fail "models --errors: phong's fast bound is not its exact form's bound"
[ "$(cut -d, -f8 <<<"$phong")" = "$(cut -d, -f2 <<<"$phong")" ] ||
    fail "models --errors: phong's fast measurement is not its exact form's"
# every table row's stated bound covers what was measured, and is stated
tail -n +2 <<<"$out" | awk -F, '!($9 + 0 >= $2 + 0) { bad = 1 } END { exit bad }' ||
    fail "models --errors: a bound below its measurement"
# the formula rows have no fast kernels: their fast form is their exact one
tail -n +7 <<<"$out" | awk -F, '$2 != $7 || $2 != $8 { bad = 1 } END { exit bad }' ||
    fail "models --errors: formula rows' fast columns"
# The README shows the command's output: its block is that output, byte for
# byte, but for the SIMD level of the machine that ran it.
readme=$(awk '/^\$ glint models --errors$/ { on = 1; next } on && /^```$/ { exit } on' "$src/README.md")
[ "$(wc -l <<<"$readme")" -gt 10 ] || fail "no 'glint models --errors' block in README.md"
run models --errors
[ "$rc" -eq 0 ] || fail "models --errors: exit $rc ($err)"
level=$(sed -n 's/^batch SIMD level on this machine: //p' <<<"$readme")
[ -n "$level" ] || fail "README's models --errors block names no SIMD level"
got=$(sed "s/^\(batch SIMD level on this machine: \).*/\1$level/" <<<"$out")
# (the bounds that call the C library are glibc's in the README: elsewhere
# GLINT_LIBM_MAX_ULP is another figure, and the block cannot match)
if [ "$(awk '$1 == "phong" { print $NF }' <<<"$out")" = 1.001 ]; then
    [ "$got" = "$readme" ] ||
        fail "README.md's 'glint models --errors' block is not the command's output: $(diff <(echo "$readme") <(echo "$got"))"
else
    echo "cli: not glibc's libm bounds here: README's models --errors block not compared"
fi


# ---- error ----------------------------------------------------------------------
metric_header="model,n,epi_max_rel,att_max_abs,tail_max,max_abs,rms,energy_ratio,half_width_deg,extent_deg"
run error --format csv
[ "$rc" -eq 0 ] || fail "glint error --format csv: exit $rc ($err)"
[ "$(head -1 <<<"$out")" = "$metric_header" ] || fail "error csv header: $(head -1 <<<"$out")"
[ "$(tail -n +2 <<<"$out" | wc -l)" -eq 70 ] || fail "error csv: want 7 models x 10 n rows"
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | uniq | tr '\n' ' ')" = "schlick schlick-mod sg schlick2 ue4-mobile lyon kuijk-blake " ] ||
    fail "error csv: models $(tail -n +2 <<<"$out" | cut -d, -f1 | uniq | tr '\n' ' ')"
[ "$(tail -n +2 <<<"$out" | head -10 | cut -d, -f2 | tr '\n' ' ')" = "1 2 5 10 20 50 100 200 500 1000 " ] ||
    fail "error csv: default n"

# phong against itself: no error, all the energy, cos^n's own widths.
run error -m phong -n 7 --format csv
row=$(sed -n 2p <<<"$out")
IFS=, read -r name n epi att tail maxabs rms energy hw ext <<<"$row"
[ "$name,$n,$epi,$att,$maxabs,$rms" = "phong,7,0,0,0,0" ] || fail "error phong row: $row"
near "$tail" "$(awk 'BEGIN { printf "%.17g", 1 / 255 }')" 1e-8 || fail "phong tail_max $tail"
near "$energy" 1 1e-9 || fail "phong energy_ratio $energy"
near "$hw" "$(awk 'BEGIN { c = 0.5 ^ (1 / 7); printf "%.17g", atan2(sqrt(1 - c * c), c) * 45 / atan2(1, 1) }')" 1e-6 ||
    fail "phong half width $hw"
near "$ext" "$(awk 'BEGIN { c = (1 / 255) ^ (1 / 7); printf "%.17g", atan2(sqrt(1 - c * c), c) * 45 / atan2(1, 1) }')" 1e-6 ||
    fail "phong extent $ext"
# sg's energy: (n + 1)(1 - e^-n)/n
run error -m sg -n 3 --format json
near "$(jq -r '.[0].energy_ratio' <<<"$out")" "$(awk 'BEGIN { printf "%.17g", 4 * (1 - exp(-3)) / 3 }')" 1e-8 ||
    fail "sg energy_ratio: $out"
[ "$(jq -r '.[0] | keys_unsorted | join(",")' <<<"$out")" = "$metric_header" ] || fail "error json keys"
run error -m schlick --n-range 1:1000:log1 --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f2 | tr '\n' ' ')" = "1 10 100 1000 " ] || fail "--n-range log1: $out"
# A long list is written as it is measured, a block at a time: the first
# 8192 rows of 9 million come in seconds (all at once, at the end, they
# took hours and memory for every row), each at its exponent, phong's
# errors 0 and its energy 1. glint then dies of SIGPIPE, as a filter should.
timeout 60 "$glint" error -m phong --n-range 1:1e9:log1000000 --format csv 2>"$tmp/long.err" |
    head -n 8193 >"$tmp/long.csv"
[ "$(wc -l <"$tmp/long.csv")" -eq 8193 ] || fail "a long --n-range: $(wc -l <"$tmp/long.csv") lines in 60 s"
awk -F, 'NR > 1 { want = exp(log(10) * (NR - 2) / 1e6)
                  if ($1 != "phong" || ($2 - want) / want > 1e-8 || ($2 - want) / want < -1e-8 ||
                      $6 != 0 || $8 != 1) { print "row " NR - 1 ": " $0; exit 1 } }' "$tmp/long.csv" ||
    fail "a long --n-range: a row is wrong: $(awk -F, 'NR > 1' "$tmp/long.csv" | head -1)"
# and its progress bar moves, on a terminal, before the first block is out
timeout 5 script -qec "$glint error -m phong --n-range 1:1e9:log1000000 >/dev/null" /dev/null >"$tmp/bar" 2>&1
grep -qE 'glint error \[[#.]{40}\] +[0-9]+%' "$tmp/bar" || fail "a long --n-range: no progress bar: $(head -c 200 "$tmp/bar")"
run error -m sg -m schlick --n-range 2:4 -n 9 --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f1,2 | tr '\n' ' ')" = "sg,2 sg,3 sg,4 sg,9 schlick,2 schlick,3 schlick,4 schlick,9 " ] ||
    fail "models and n in the order given: $(tail -n +2 <<<"$out" | cut -d, -f1,2 | tr '\n' ' ')"
run error -m schlick-mod -n 100
grep -qE '^schlick-mod +100 +[0-9.]+ %' <<<"$out" || fail "error table: epi_max_rel in percent: $out"
run error -m schlick -n 50 -j 1 --format csv
one=$out
run error -m schlick -n 50 -j 2 --format csv
[ "$out" = "$one" ] || fail "error: -j 1 and -j 2 differ"
expect_error 2 "exponent n = 0" error -n 0
expect_error 2 "below 0.01" error -n 0.005
expect_error 2 "above 1e\+09" error --n-range 1:2e9:log1
expect_error 2 "exponent n = -1" error -n -1
expect_error 2 "exponent n = nan" error -n nan
expect_error 2 "'x' is not a number" error -n x
expect_error 2 "unexpected argument 'x'" error -n 5 x
expect_error 2 "A must not exceed B" error --n-range 5:1
expect_error 2 "STEP must be" error --n-range 1:10:0
expect_error 2 "K must be a whole number" error --n-range 1:10:log0
expect_error 2 "K must be a whole number" error --n-range 1:10:log2.5
expect_error 2 "expected A:B" error --n-range 7
expect_error 2 "--n-range 'a:b': A 'a' is not a number" error --n-range a:b
expect_error 2 "more than" error --n-range 1:1e9
expect_error 2 "unknown model 'nope'" error -m nope
expect_error 2 "unknown format 'xml'" error --format xml
expect_error 2 "threads must be" error -j 0

# ---- fit --------------------------------------------------------------------------
# sg(c; s n) has cos^n's half width when s = ln 2 / (n (1 - 0.5^(1/n))).
run fit -f scaled:sg -n 10 --metric half_width_deg --format csv
[ "$(head -1 <<<"$out")" = "model,n,metric,s,value,published_s,published_value,at_bound" ] ||
    fail "fit csv header: $(head -1 <<<"$out")"
IFS=, read -r fam n metric param value pp pv bound <<<"$(sed -n 2p <<<"$out")"
near "$param" "$(awk 'BEGIN { printf "%.17g", log(2) / (10 * (1 - 0.5 ^ 0.1)) }')" 1e-6 || fail "fit scaled:sg s = $param"
[ "$fam,$n,$metric,$pp,$bound" = "scaled:sg,10,half_width_deg,1,0" ] || fail "fit row: $fam,$n,$metric,$pp,$bound"
run fit -f schlick-mod-k -n 1 --metric epi_max_rel --format json
[ "$(jq -r '.[0].at_bound' <<<"$out")" = 1 ] || fail "fit at the bound k = 0: $out"
[ "$(jq -r '.[0].published_k' <<<"$out")" = 0.5 ] || fail "fit published k: $out"
run fit -m sg-a -n 10 100
[ "$(grep -c '^sg-a ' <<<"$out")" -eq 2 ] || fail "fit table rows: $out"
awk '$1 == "sg-a" && $6 != "0.775" { bad = 1 } END { exit bad }' <<<"$out" || fail "fit table: published a: $out"
expect_error 2 "missing -m MODEL" fit -n 10
expect_error 2 "unknown model 'nope'" fit -f nope -n 10
expect_error 2 "unknown model 'nope'" fit -f scaled:nope -n 10
expect_error 2 "schlick has no parameters to fit" fit -m schlick -n 10
expect_error 2 "unknown metric 'size'" fit -f sg-a --metric size
expect_error 2 "exponent n = 0" fit -f sg-a -n 0
expect_error 1 "no minimum of tail_max" fit -f schlick-mod-k -n 50 --metric tail_max
expect_error 2 "--fit a: given twice" fit -m sg-a --fit a --fit a -n 10
# scaled:NAME is searched in ln s; a metric still falling must fail there too
# (schlick's tail c_z / (s n (1 - c_z) + c_z) falls in s without end), not
# end where s n overflows
expect_error 1 "no minimum of tail_max at n = 50: it keeps falling as s grows" \
    fit -m scaled:schlick -n 50 --metric tail_max
expect_error 1 "no minimum of tail_max at n = 1: it keeps falling as s grows" \
    fit -m scaled:schlick -n 1 --metric tail_max
# kuijk-blake's extent only approaches 0.2 (1 - 255^-1/2) rad as s grows
expect_error 1 "no minimum of extent_deg at n = 1000: it keeps falling as s grows" \
    fit -m scaled:kuijk-blake -n 1000 --metric extent_deg
# a start where extent_deg is flat (90: above 1/255 at c = 0): exp((n + a)(c - 1))
# has cos^2's extent where n + a = ln 255 / (1 - 255^(-1/2))
run fit -m sg-a -n 2 --metric extent_deg --format csv
[ "$rc" -eq 0 ] || fail "fit sg-a extent_deg from a flat start: exit $rc: $err"
IFS=, read -r _ _ _ param value _ pv _ <<<"$(sed -n 2p <<<"$out")"
near "$param" "$(awk 'BEGIN { printf "%.17g", log(255) / (1 - 255 ^ -0.5) - 2 }')" 1e-6 ||
    fail "fit sg-a from a flat start: a = $param"
ext=$(awk 'BEGIN { c = 255 ^ -0.5; printf "%.17g", atan2(sqrt(1 - c * c), c) * 45 / atan2(1, 1) }')
near "$value" "$ext" 1e-6 ||
    fail "fit sg-a from a flat start: extent $value, want cos^2's"
[ "$pv" = 90 ] || fail "fit sg-a: the start's extent $pv, want 90"
# at n = 1 the minimum lies in a dip just past the flat stretch's edge,
# narrower than the scan's steps: n + a = ln 255 / (1 - 1/255)
run fit -m sg-a -n 1 --metric extent_deg --format csv
[ "$rc" -eq 0 ] || fail "fit sg-a extent_deg at n = 1: exit $rc: $err"
IFS=, read -r _ _ _ param value _ <<<"$(sed -n 2p <<<"$out")"
near "$param" "$(awk 'BEGIN { printf "%.17g", log(255) / (1 - 1 / 255) - 1 }')" 1e-6 ||
    fail "fit sg-a at n = 1: a = $param"
# flat everywhere, and not 0: no answer, and it says so
expect_error 1 "no minimum of max_abs found at n = 10: it is flat around k = 3" \
    fit -m 'off = c^n + 0.5 + 0 * k ; k = 3' -n 10

finish cli
