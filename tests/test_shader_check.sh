#!/usr/bin/env bash
# glint shader --check on lavapipe and on WebGPU in Chromium: the table's
# shape in csv and json, the three languages by default, scaled models and
# formulas passing, the refusals, and no driver or no browser saying so
# (exit 1). A coarse stride: the default is dense.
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

# the three languages without --lang; the worst c's bits as hex, and they
# are worst_c's
run_csv shader --check -m sg --format csv "${coarse[@]}"
[ "$rc" -eq 0 ] || fail "check all: exit $rc ($err)"
for lang in glsl hlsl wgsl; do
    [ "$(grep -c "^$lang,sg," <<<"$out")" -eq 4 ] || fail "check all: want 4 $lang rows: $out"
done
awk -F, 'NR > 1 && ($7 !~ /^0x[0-9a-f]+$/ || length($7) != 10) { bad = 1 } END { exit bad }' <<<"$out" ||
    fail "check all: worst_c_bits not hex: $out"
while IFS=, read -r _ _ _ _ _ c bits _; do
    [ "$(python3 -c "import struct; print('0x%08x' % struct.unpack('<I', struct.pack('<f', float('$c')))[0])")" = "$bits" ] ||
        fail "check all: worst_c $c is not $bits"
done < <(tail -n +2 <<<"$out")

# WGSL alone: a formula whose parameters are WGSL's keywords runs; the
# table names Chromium and says no NaN was sent
run_csv shader --check -m 'c^(fn + let + var) ; fn = 2, let = 3, var = n' --lang wgsl --format csv "${coarse[@]}"
[ "$rc" -eq 0 ] && [ "$(tail -n +2 <<<"$out" | grep -c '^wgsl,.*,pass$')" -eq 4 ] ||
    fail "check wgsl keywords: exit $rc ($err): $out"
run shader --check -m schlick --lang wgsl "${coarse[@]}"
[ "$rc" -eq 0 ] && grep -q '^# wgsl: Chromium [0-9.]*, WebGPU on ' <<<"$out" && grep -q 'no infinity or NaN' <<<"$out" ||
    fail "check wgsl table: exit $rc, $out"
grep -q '^# glsl' <<<"$out" && fail "check wgsl table: names lavapipe without glsl: $out"

# json: one object a row
run shader --check -m scaled:schlick --param s=0.5 --lang hlsl --format json "${coarse[@]}"
[ "$rc" -eq 0 ] || fail "check json: exit $rc ($err)"
[ "$(grep -o '"pass": *"pass"' <<<"$out" | wc -l)" -eq 4 ] || fail "check json: $out"

# the aligned table names the driver
run shader --check -m schlick-mod --lang glsl "${coarse[@]}"
[ "$rc" -eq 0 ] && grep -q 'llvmpipe' <<<"$out" || fail "check table: exit $rc, $out"

expect_error 2 "--check runs the function" shader --check --full -m schlick
expect_error 2 "--check runs glsl, hlsl and wgsl" shader --check --lang glsl-es -m schlick
expect_error 2 "--format is for --check" shader -m schlick --format csv
expect_error 2 "--stride is for --check" shader -m schlick --stride 64
expect_error 2 "--lang hlsl: --lang was given already \(--lang glsl\)" shader -m schlick --lang glsl --lang hlsl
expect_error 2 "--stride 0: a whole number" shader --check --stride 0

# no lavapipe: said, exit 1
GLINT_LAVAPIPE_DRIVER= expect_error 1 "no lavapipe driver: GLINT_LAVAPIPE_DRIVER is set and empty" \
    shader --check -m schlick
GLINT_LAVAPIPE_DRIVER=/nonexistent/lvp.json expect_error 1 "GLINT_LAVAPIPE_DRIVER names '/nonexistent/lvp.json'" \
    shader --check -m schlick

# no Chromium, or one that stops at once: said, exit 1, nothing left behind
GLINT_CHROMIUM=/nonexistent/chromium expect_error 1 "GLINT_CHROMIUM names '/nonexistent/chromium', which is not a program" \
    shader --check -m schlick --lang wgsl
said=$(PATH=/nonexistent "$glint" shader --check -m schlick --lang wgsl 2>&1)
rc=$?
[ "$rc" -eq 1 ] && grep -q "no Chromium to run WGSL in" <<<"$said" || fail "no Chromium on PATH: exit $rc, $said"
fake="$tmp/chromium"
printf '#!/bin/sh\necho "cannot open the display" >&2\nexit 3\n' >"$fake"
chmod +x "$fake"
before=$(ls -d "${TMPDIR:-/tmp}"/glint-webgpu-* 2>/dev/null | wc -l)
GLINT_CHROMIUM=$fake expect_error 1 "Chromium stopped: cannot open the display" shader --check -m schlick --lang wgsl
[ "$(ls -d "${TMPDIR:-/tmp}"/glint-webgpu-* 2>/dev/null | wc -l)" -eq "$before" ] ||
    fail "a failed Chromium left its folder behind"

finish "shader check"
