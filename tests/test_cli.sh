#!/usr/bin/env bash
# The glint command as a user runs it: documented examples, values checked
# against awk's own arithmetic, every error case with its exit status and
# message, and the machine-readable outputs.
#   test_cli.sh GLINT_BINARY SOURCE_DIR
set -u
glint=$1
src=$2
failures=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run ARGS...: sets $out, $err, $rc
run() {
    "$glint" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    out=$(cat "$tmp/out")
    err=$(cat "$tmp/err")
}

# expect_out EXPECTED ARGS...: exit 0, stdout exactly EXPECTED, stderr empty
expect_out() {
    local want=$1
    shift
    run "$@"
    [ "$rc" -eq 0 ] || fail "glint $*: exit $rc, stderr: $err"
    [ "$out" = "$want" ] || fail "glint $*: stdout '$out', want '$want'"
    [ -z "$err" ] || fail "glint $*: unexpected stderr: $err"
}

# expect_error STATUS PATTERN ARGS...: exit STATUS, nothing on stdout,
# stderr matching the grep -E PATTERN
expect_error() {
    local status=$1 pattern=$2
    shift 2
    run "$@"
    [ "$rc" -eq "$status" ] || fail "glint $*: exit $rc, want $status (stderr: $err)"
    [ -z "$out" ] || fail "glint $*: stdout should be empty on error, got '$out'"
    grep -qE -e "$pattern" <<<"$err" || fail "glint $*: stderr '$err' does not match /$pattern/"
}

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
expect_error 2 "-n 1e400: exponent n = inf" eval -m sg -n 1e400 --cos 0.5
expect_error 2 "--exponent -1: exponent n = -1" eval -m sg --exponent -1 --cos 0.5
expect_error 2 "-n: 'ten' is not a number" eval -m sg -n ten --cos 0.5
expect_error 2 "-n 1e39: exponent n = 1e\\+39: too large for float" eval -m sg -n 1e39 --f32 --cos 0.5
expect_error 2 "-m: unknown model 'blinn' \\(valid: phong, schlick, schlick-mod, sg, schlick2\\)" \
    eval -m blinn -n 10 --cos 0.5
expect_error 2 "missing -m" eval -n 10 --cos 0.5
expect_error 2 "missing -n" eval -m sg --cos 0.5
expect_error 2 "missing --cos" eval -m sg -n 10
expect_error 2 "not both" eval -m sg -n 10 --cos 0.5 --angle 10
expect_error 2 "--cos: 'x' is not a number" eval -m sg -n 10 --cos x
expect_error 2 "--cos.*needs at least one number" eval -m sg -n 10 --cos
expect_error 2 "unknown option '--bogus'" eval -m sg -n 10 --cos 0.5 --bogus
expect_error 2 "unexpected argument 'extra'" eval -m sg -n 10 --cos 0.5 extra
expect_error 2 "option '-m' needs a value" eval -n 10 --cos 0.5 -m
expect_error 2 "option '--f32' takes no value" eval -m sg -n 10 --cos 0.5 --f32=yes
expect_error 2 "unknown command 'evaluate'" evaluate -m sg
expect_error 2 "--format: unknown format 'xml'" models --format xml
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

# ---- help -------------------------------------------------------------------------
for args in "help" "--help" "-h"; do
    run $args
    [ "$rc" -eq 0 ] || fail "glint $args: exit $rc"
    for cmd in models eval help; do
        grep -qE "^  $cmd " <<<"$out" || fail "glint $args does not list '$cmd'"
    done
done
for cmd in models eval help; do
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
names="phong schlick schlick-mod sg schlick2"
run models --format csv
[ "$(head -1 <<<"$out")" = "name,formula,mul,add,div,transcendental,origin" ] ||
    fail "models csv header: $(head -1 <<<"$out")"
[ "$(cut -d, -f1 <<<"$out" | tail -n +2 | tr '\n' ' ')" = "$names " ] ||
    fail "models csv names: $(cut -d, -f1 <<<"$out" | tail -n +2 | tr '\n' ' ')"
grep -q '^schlick-mod,c / (0.5 n (1 - c^2) + n - n c + c),' <<<"$out" || fail "models csv formula"
run models
for name in $names; do
    grep -qE "^$name " <<<"$out" || fail "models table lacks $name"
done
if command -v jq >/dev/null; then
    run models --format json
    [ "$(jq -r '.[].name' <<<"$out" | tr '\n' ' ')" = "$names " ] || fail "models json: $out"
    [ "$(jq -r '.[] | select(.name == "sg") | .transcendental' <<<"$out")" = 1 ] ||
        fail "models json: sg transcendental count"
    run models --errors --format json
    [ "$(jq length <<<"$out")" = 5 ] || fail "models --errors json: $out"
else
    fail "jq is missing (scripts/deps.sh installs it)"
fi

# --errors prints GLINT_LOBE_ULP_TABLE, and the comment table in lobe.h
# says the same: both compared with the X-macro rows of the header.
header="$src/include/glint/lobe.h"
xrows=$(sed -n 's/^ *X(GLINT_MODEL_[A-Z0-9_]*, *\([0-9.]*\), *\([-0-9.e]*\)f, *\([0-9.e+]*\)f,.*/\1 \2 \3/p' "$header")
[ "$(wc -l <<<"$xrows")" -eq 5 ] || fail "could not read GLINT_LOBE_ULP_TABLE from lobe.h"
run models --errors --format csv
[ "$(head -1 <<<"$out")" = "model,max_ulp,worst_cos,worst_n,f32,f64" ] || fail "errors csv header"
i=0
while IFS=' ' read -r ulp wc wn; do
    i=$((i + 1))
    row=$(sed -n "$((i + 1))p" <<<"$out")
    name=$(cut -d, -f1 <<<"$row")
    got=$(cut -d, -f2-4 <<<"$row")
    want=$(awk -v u="$ulp" -v c="$wc" -v n="$wn" 'BEGIN { printf "%.9g,%.9g,%.9g", u, c, n }')
    [ "$got" = "$want" ] || fail "models --errors row $name: '$got', header says '$want'"
    comment=$(grep -E "^ \*   $name +[0-9]" "$header" | awk '{ print $3, $4, $5 }')
    [ "$comment" = "$(awk -v u="$ulp" -v c="$wc" -v n="$wn" 'BEGIN { printf "%.3f %.9g %.9g", u, c, n }')" ] ||
        fail "lobe.h comment table row $name '$comment' differs from GLINT_LOBE_ULP_TABLE ($ulp $wc $wn)"
done <<<"$xrows"

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "cli: all checks passed"
