#!/usr/bin/env bash
# glint gpu as a user runs it, on RADV's null device (no GPU needed): the
# counts per evaluation that the machine code itself decides (how many
# transcendental instructions each lobe's formula needs), the harness
# cancelling out (a typed identity costs nothing, a typed c^n is phong's
# code), the guards' bound, repeatability, the JSON's schema, --isa, and
# wrong input.
#   test_gpu_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
command -v jq >/dev/null || { fail "jq is missing (scripts/deps.sh installs it)"; finish "gpu cli"; }

targets=(polaris10 vega10 navi10 navi21 gfx1100)

# ---- wrong input first: no driver needed ----
expect_error 2 "unknown target 'navi99'.*polaris10.*gfx1100" gpu --target navi99
expect_error 2 "navi21 is given twice" gpu --target navi21 --target rdna2
expect_error 2 "--isa takes one -m" gpu --isa
expect_error 2 "--isa takes one --target" gpu --isa -m phong --target navi10 --target navi21
expect_error 2 "unknown format" gpu --format xml
expect_error 2 "unexpected argument" gpu navi21
run gpu --help
[ "$rc" -eq 0 ] && grep -q "RADV" <<<"$out" || fail "gpu --help: exit $rc, $out"

# a driver that is not there: a clear failure, nothing on stdout
GLINT_VULKAN_DRIVER=$tmp/none.json expect_error 1 "no RADV driver|$tmp/none.json" gpu -m phong --target navi21

# ---- the table's rows and the families, every default target ----
models=$("$glint" models --format csv | tail -n +2 | cut -d, -f1)
margs=()
for m in $models; do margs+=(-m "$m"); done
"$glint" gpu "${margs[@]}" -m 'c' -m 'c^n' -m 'c^n * c' --format json >"$tmp/a.json" 2>"$tmp/err" ||
    { fail "gpu --format json: $(cat "$tmp/err")"; finish "gpu cli"; }
jq -e . "$tmp/a.json" >/dev/null || fail "gpu --format json is not JSON"

# the schema: the driver (Mesa's version), the targets with their wave size
jq -e '.schema == "glint-gpu-1" and (.driver | test("Mesa [0-9]+\\.[0-9]+")) and
       .evaluations_per_lane == 16 and (.targets | length) == 5 and
       all(.targets[]; (.wave_size == 32 or .wave_size == 64) and (.isa | test("^gfx")))' \
    "$tmp/a.json" >/dev/null || fail "gpu json: schema, driver or targets wrong: $(jq -c '{schema, driver, targets}' "$tmp/a.json")"
n_rows=$(jq '.rows | length' "$tmp/a.json")
n_models=$(($(wc -w <<<"$models") + 3))
[ "$n_rows" -eq $((n_models * 5)) ] || fail "gpu json: $n_rows rows, want $((n_models * 5))"

# value MODEL TARGET PATH: one number of the JSON
value() { jq -r --arg m "$1" --arg t "$2" ".rows[] | select(.model == \$m and .target == \$t) | $3" "$tmp/a.json"; }

for t in "${targets[@]}"; do
    # transcendental instructions per evaluation, as the formulas need them:
    # pow is log, multiply, exp; a rational one reciprocal; sg one exp
    for spec in phong:2 schlick:1 schlick-mod:1 schlick2:1 sg:1 ue4-mobile:1 lyon:0; do
        m=${spec%%:*} want=${spec#*:}
        got=$(value "$m" "$t" .exported.transcendental)
        [ "$got" = "$want" ] || fail "gpu $t: $m has $got transcendental instructions per evaluation, want $want"
        got=$(value "$m" "$t" .bare.transcendental)
        [ "$got" = "$want" ] || fail "gpu $t: $m's bare formula has $got transcendental, want $want"
    done
    # the harness cancels: the identity is the baseline itself
    [ "$(value c "$t" .bare.valu)" = 0 ] || fail "gpu $t: a typed identity's bare formula costs $(value c "$t" .bare.valu) vector instructions"
    [ "$(value c "$t" .bare.transcendental)" = 0 ] || fail "gpu $t: a typed identity has transcendental instructions"
    # a typed c^n is phong
    for k in exported.valu exported.inverse_throughput bare.valu exported.code_bytes; do
        [ "$(value 'c^n' "$t" ".$k")" = "$(value phong "$t" ".$k")" ] ||
            fail "gpu $t: c^n's $k $(value 'c^n' "$t" ".$k") is not phong's $(value phong "$t" ".$k")"
    done
    # one more multiply costs at least one more vector instruction
    more=$(value 'c^n * c' "$t" .bare.valu) base=$(value phong "$t" .bare.valu)
    awk -v a="$more" -v b="$base" 'BEGIN { exit !(a >= b + 1) }' ||
        fail "gpu $t: c^n * c costs $more vector instructions, c^n $base: not one more"
    # the domain rules over the bare formula: 3 vector instructions (a
    # compare and a select for c > 1, one pair for c < 0, against the bare
    # formula's clamp) where that clamp is an instruction of its own; one
    # more where ACO folds the bare clamp into the formula's first
    # subtraction (1 - c, as sg, ue4-mobile, lyon and pow-trunc begin) or
    # the formula cannot carry a NaN through (kuijk-blake): never more
    while IFS=$'\t' read -r m d carries; do
        limit=4
        case $m in phong | schlick | schlick-mod | schlick2 | schlick-mod-k | c | 'c^n' | 'c^n * c') limit=3 ;; esac
        awk -v d="$d" -v l="$limit" 'BEGIN { exit !(d <= l) }' ||
            fail "gpu $t: $m's domain rules cost $d vector instructions over the bare formula (at most $limit)"
    done < <(jq -r --arg t "$t" '.rows[] | select(.target == $t) | [.model, .domain_rules_valu, .carries_nan] | @tsv' "$tmp/a.json")
    [ "$(value kuijk-blake "$t" .carries_nan)" = false ] || fail "gpu: kuijk-blake is said to carry a NaN through"
    [ "$(value schlick "$t" .carries_nan)" = true ] || fail "gpu: schlick is said not to carry a NaN through"
    # the whole program is measured, and phong's saves nothing over itself
    [ "$(value phong "$t" .program.saves_valu_vs_phong)" = 0 ] || fail "gpu $t: phong's program saves $(value phong "$t" .program.saves_valu_vs_phong) over itself"
    pv=$(value phong "$t" .program.valu)
    awk -v p="$pv" 'BEGIN { exit !(p > 20) }' || fail "gpu $t: phong's whole program has $pv vector instructions"
done
# the families in the table's table of counts: the same on every run
"$glint" gpu "${margs[@]}" -m 'c' -m 'c^n' -m 'c^n * c' --format json >"$tmp/b.json" 2>/dev/null
cmp -s "$tmp/a.json" "$tmp/b.json" || fail "gpu: two runs differ: $(diff "$tmp/a.json" "$tmp/b.json" | head -5)"

# ---- --isa: the machine code the counts claim ----
for t in "${targets[@]}"; do
    run gpu --isa -m phong --target "$t"
    [ "$rc" -eq 0 ] || fail "gpu --isa -m phong --target $t: exit $rc: $err"
    [ "$(grep -cE '^\s+v_log_f32' <<<"$out")" -eq 1 ] && [ "$(grep -cE '^\s+v_exp_f32' <<<"$out")" -eq 1 ] ||
        fail "gpu --isa phong on $t: not one v_log_f32 and one v_exp_f32: $out"
    grep -q "$t" <<<"$out" || fail "gpu --isa on $t does not name the target"
    run gpu --isa -m schlick --target "$t"
    [ "$(grep -cE '^\s+v_rcp_f32' <<<"$out")" -eq 1 ] || fail "gpu --isa schlick on $t: not one v_rcp_f32"
    ! grep -qE '^\s+v_(exp|log)_f32' <<<"$out" || fail "gpu --isa schlick on $t has exp or log"
    # c^n is phong's code, instruction for instruction
    "$glint" gpu --isa -m phong --target "$t" | grep -E '^\s' | cut -d';' -f1 >"$tmp/p.isa"
    "$glint" gpu --isa -m 'c^n' --target "$t" | grep -E '^\s' | cut -d';' -f1 >"$tmp/c.isa"
    cmp -s "$tmp/p.isa" "$tmp/c.isa" || fail "gpu --isa on $t: c^n's code is not phong's: $(diff "$tmp/p.isa" "$tmp/c.isa" | head -4)"
done
# the aliases name the same families
run gpu --isa -m sg --target rdna2
grep -q "navi21" <<<"$out" || fail "gpu --target rdna2 is not navi21: $out"

# ---- the other formats ----
run gpu -m schlick --target navi21 --format csv
[ "$rc" -eq 0 ] || fail "gpu --format csv: exit $rc: $err"
head -1 <<<"$out" | grep -q '^model,target,generation,valu,transcendental' || fail "gpu csv header: $(head -1 <<<"$out")"
[ "$(wc -l <<<"$out")" -eq 2 ] || fail "gpu csv: $(wc -l <<<"$out") lines for one model and target"
run gpu -m schlick --target navi21
grep -q "Mesa" <<<"$out" || fail "gpu table does not say which driver: $out"

finish "gpu cli"
