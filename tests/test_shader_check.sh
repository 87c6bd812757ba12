#!/usr/bin/env bash
# glint shader --check on lavapipe: the table's shape in csv and json, both
# languages by default, scaled models and formulas passing, the refusals,
# and no driver saying so (exit 1). A coarse stride: the default is dense.
#   test_shader_check.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"

coarse=(--stride 65536)
# run, the CSV's line ends (RFC 4180's CRLF) made \n
run_csv() {
    run "$@"
    out=$(tr -d '\r' <<<"$out")
}

run_csv shader --check -m schlick -m 'c^(n + 0.5)' --lang glsl --format csv "${coarse[@]}"
[ "$rc" -eq 0 ] || fail "check csv: exit $rc ($err)"
head -1 <<<"$out" | grep -q '^lang,model,n,max_ulp,max_abs,worst_c,worst_c_bits,shader,glint_f32,bound_ulp,worst_use,over,domain,pass$' ||
    fail "check csv: header $(head -1 <<<"$out")"
[ "$(tail -n +2 <<<"$out" | grep -c ',pass$')" -eq 8 ] || fail "check csv: want 8 passing rows: $out"
grep -q '^glsl,schlick,1000,' <<<"$out" || fail "check csv: no schlick row at n = 1000"
grep -q '^hlsl' <<<"$out" && fail "check csv: hlsl row without --lang hlsl"

# both languages without --lang; the worst c's bits as hex
run_csv shader --check -m sg --format csv "${coarse[@]}"
[ "$rc" -eq 0 ] || fail "check both: exit $rc ($err)"
[ "$(grep -c '^glsl,sg,' <<<"$out")" -eq 4 ] && [ "$(grep -c '^hlsl,sg,' <<<"$out")" -eq 4 ] ||
    fail "check both: want 4 rows a language: $out"
awk -F, 'NR > 1 && ($7 !~ /^0x[0-9a-f]+$/ || length($7) != 10) { bad = 1 } END { exit bad }' <<<"$out" ||
    fail "check both: worst_c_bits not hex: $out"

# json: one object a row
run shader --check -m scaled:schlick --param s=0.5 --lang hlsl --format json "${coarse[@]}"
[ "$rc" -eq 0 ] || fail "check json: exit $rc ($err)"
[ "$(grep -o '"pass": *"pass"' <<<"$out" | wc -l)" -eq 4 ] || fail "check json: $out"

# the aligned table names the driver
run shader --check -m schlick-mod --lang glsl "${coarse[@]}"
[ "$rc" -eq 0 ] && grep -q 'llvmpipe' <<<"$out" || fail "check table: exit $rc, $out"

expect_error 2 "--check runs the function" shader --check --full -m schlick
expect_error 2 "--check runs glsl and hlsl" shader --check --lang glsl-es -m schlick
expect_error 2 "--format is for --check" shader -m schlick --format csv
expect_error 2 "--stride is for --check" shader -m schlick --stride 64
expect_error 2 "--lang hlsl: --lang was given already \(--lang glsl\)" shader -m schlick --lang glsl --lang hlsl
expect_error 2 "--stride 0: a whole number" shader --check --stride 0

# no lavapipe: said, exit 1
GLINT_LAVAPIPE_DRIVER= expect_error 1 "no lavapipe driver: GLINT_LAVAPIPE_DRIVER is set and empty" \
    shader --check -m schlick
GLINT_LAVAPIPE_DRIVER=/nonexistent/lvp.json expect_error 1 "GLINT_LAVAPIPE_DRIVER names '/nonexistent/lvp.json'" \
    shader --check -m schlick

finish "shader check"
