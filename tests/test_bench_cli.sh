#!/usr/bin/env bash
# glint bench --quick as a tool reads it: the JSON's shape, every model,
# exact and fast, on both arrays, every scene of the renderer's, and ratios
# that are the quotients they claim to be (no assertion on speed: that is
# measured, not tested).
#   test_bench_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"

# one size: the default's 4K rows would add seconds (the rows by size are
# checked below, at small sizes)
run bench --quick --json --size 1920x1080
[ "$rc" -eq 0 ] || fail "bench --quick --json: exit $rc: $err"
jq -e . >/dev/null 2>&1 <<<"$out" || fail "bench --json is not JSON: $out"
[ -n "$(jq -r '.machine' <<<"$out")" ] || fail "bench: no machine"
# every row of the table but the families, exact; those with kernels, fast too
table=$("$glint" models --format json)
models=$(jq -r '[.[] | select(.kind != "family") | .name] | join(" ")' <<<"$table")
kernels=$(jq -r '[.[] | select(.kind == "kernel" or .kind == "reference") | .name] | join(" ")' <<<"$table")
for array in l1 mem; do
    for variant in exact fast; do
        got=$(jq -r --arg a "$array" --arg v "$variant" \
            '[.lobe[] | select(.array == $a and .variant == $v) | .model] | join(" ")' <<<"$out")
        want=$models
        [ "$variant" = fast ] && want=$kernels
        [ "$got" = "$want" ] || fail "bench: $variant models on $array: '$got', want '$want'"
    done
    [ "$(jq --arg a "$array" '[.lobe[] | select(.array == $a)] | length' <<<"$out")" \
        = "$(( $(wc -w <<<"$models") + $(wc -w <<<"$kernels") ))" ] || fail "bench: rows on $array"
    # vs_stream, vs_powf, vs_sleef_powf are geval_per_s over the peer's rate
    bad=$(jq -r --arg a "$array" '
        (.peers[] | select(.array == $a)) as $p
        | [.lobe[] | select(.array == $a)
           | select(.geval_per_s <= 0
                    or ((.vs_stream - .geval_per_s / $p.stream_geval_per_s) | fabs) > 1e-4 * .vs_stream
                    or ((.vs_powf - .geval_per_s / $p.powf_geval_per_s) | fabs) > 1e-4 * .vs_powf
                    or ((.vs_sleef_powf - .geval_per_s / $p.sleef_powf_geval_per_s) | fabs) > 1e-4 * .vs_sleef_powf)
           | .model] | join(" ")' <<<"$out")
    [ -z "$bad" ] || fail "bench: ratios on $array do not match the rates for: $bad"
done
[ "$(jq '.peers | length' <<<"$out")" = 2 ] || fail "bench: two peer rows"
[ "$(jq '[.peers[] | select(.clamp_geval_per_s > 0)] | length' <<<"$out")" = 2 ] \
    || fail "bench: the clamp's rate on both arrays"
[ "$(jq '[.latency[] | select(.ns_per_call > 0)] | length' <<<"$out")" = "$(( $(wc -w <<<"$models") + 1 ))" ] ||
    fail "bench: latency rows"
[ "$(jq -r '[.lobe[] | select(.kernels == false) | .variant] | unique | join(" ")' <<<"$out")" = exact ] ||
    fail "bench: the formula rows have one (exact) form"

# the renderer against llvmpipe: one row per scene, the size asked for, the
# speedup the quotient of the two frame times, and images that agree
# (the cross-check's 40 dB over the pixels both cover). The JSON's times
# and speedups have 4 significant digits: each rounding is within 5e-4 of
# its value, so the quotient of two printed times is within 1.5e-3 of the
# printed speedup, and the checks allow 2e-3.
render=$(jq -c '[.render[] | .scene]' <<<"$out")
[ "$render" = '["teapot","sphere-1m","chart"]' ] || fail "bench: render rows $render"
bad=$(jq -r '[.render[] | select(.width != 1920 or .height != 1080 or .glint_ms <= 0
                                 or .glint_first_frame_ms <= 0
                                 or .llvmpipe_ms <= 0 or .triangles <= 0
                                 or ((.speedup - .llvmpipe_ms / .glint_ms) | fabs) > 2e-3 * .speedup
                                 or .psnr_db < 40) | .scene] | join(" ")' <<<"$out")
[ -z "$bad" ] || fail "bench: render rows that do not add up: $bad: $(jq -c .render <<<"$out")"
[ "$(jq -r '.render[] | select(.scene == "sphere-1m") | .triangles' <<<"$out")" = 1000000 ] ||
    fail "bench: sphere-1m is not 1 M triangles"

# a typed formula adds its rows, after the table's
run bench --quick --only lobe --json -m 'c / (n - n c + c)' -m 'mine = c^n'
[ "$rc" -eq 0 ] || fail "bench -m: exit $rc: $err"
[ "$(jq -r '[.lobe[] | select(.array == "l1") | .model] | .[-2:] | join(",")' <<<"$out")" = "c / (n - n c + c),mine" ] ||
    fail "bench -m: the typed models' rows: $(jq -c '[.lobe[] | .model]' <<<"$out")"
[ "$(jq -r '.latency[-2].function' <<<"$out")" = mine ] || fail "bench -m: latency of the typed model"
lobe_only=$out
expect_error 2 "formula 'c / \\(': expected" bench --quick -m 'c / ('

# the table (a small frame: the rows are what is checked, not the speed)
run bench --quick --size 320x200
[ "$rc" -eq 0 ] || fail "bench --quick: exit $rc"
grep -q "L1-resident array, 4096 floats" <<<"$out" || fail "bench table: $out"
grep -q "scalar latency" <<<"$out" || fail "bench table: no latency"
grep -Eq "^ *schlick +fast " <<<"$out" || fail "bench table: no fast row: $out"
grep -Eq "^sphere-1m +1000000 " <<<"$out" || fail "bench table: no renderer rows: $out"

# --only lobe (the run with -m above): no renderer
out=$lobe_only
[ "$(jq -r 'has("render"), (.lobe | length > 0)' <<<"$out" | tr '\n' ' ')" = "false true " ] ||
    fail "bench --only lobe: $out"
# the naive loop: a rate and vs_naive (its quotient) on the rows of schlick,
# schlick-mod and schlick2 (both forms, both arrays), null on every other row
[ "$(jq -r '.alignment_bytes' <<<"$out")" = 64 ] || fail "bench: alignment_bytes"
[ -n "$(jq -r '.naive_level // empty' <<<"$out")" ] || fail "bench: no naive_level"
naive=$(jq -r '[.lobe[] | select(.vs_naive != null) | "\(.model)/\(.variant)/\(.array)"] | join(" ")' <<<"$out")
want=""
for array in l1 mem; do
    for model in schlick schlick-mod schlick2; do
        want="$want $model/exact/$array $model/fast/$array"
    done
done
[ "$naive" = "${want# }" ] || fail "bench: vs_naive on '$naive', want '${want# }'"
bad=$(jq -r '[.lobe[] | select(.vs_naive != null)
               | select(.naive_geval_per_s <= 0
                        or ((.vs_naive - .geval_per_s / .naive_geval_per_s) | fabs) > 1e-4 * .vs_naive)
               | .model] + [.lobe[] | select(.vs_naive == null and .naive_geval_per_s != null) | .model]
             | join(" ")' <<<"$out")
[ -z "$bad" ] || fail "bench: vs_naive is not the quotient of the rates for: $bad"

expect_error 2 "exponent n = -1" bench -n -1
expect_error 2 "unexpected argument" bench now
expect_error 2 "--only: unknown part 'gpu' \(valid: lobe, render, scaling, command\)" bench --only gpu
expect_error 2 "--size" bench --size 0x10 --only render
expect_error 2 "at most 4 sizes" bench --only render --size 8x8 --size 8x8 --size 8x8 --size 8x8 --size 8x8
expect_error 2 "--only scaling takes one --size" bench --only scaling --size 8x8 --size 16x16

# two sizes: every scene at each, size by size; each row's PNG time and
# size beside its frame times, the PNG's size below the raw bytes' (a
# small render is mostly background)
run bench --quick --only render --size 320x200 --size 64x48 --json
[ "$rc" -eq 0 ] || fail "bench --only render: exit $rc: $err"
[ "$(jq -r 'has("lobe"), (.render | length)' <<<"$out" | tr '\n' ' ')" = "false 6 " ] ||
    fail "bench --only render: $out"
[ "$(jq -r '[.render[] | "\(.scene)@\(.width)x\(.height)"] | join(" ")' <<<"$out")" = \
  "teapot@320x200 sphere-1m@320x200 chart@320x200 teapot@64x48 sphere-1m@64x48 chart@64x48" ] ||
    fail "bench --size, two sizes: rows $(jq -c '[.render[] | [.scene, .width, .height]]' <<<"$out")"
bad=$(jq -r '[.render[] | select(.srgb_ms <= 0 or .png_ms <= 0 or .png_bytes <= 57
                                 or .png_bytes >= (3 * .width + 1) * .height
                                 or ((.speedup - .llvmpipe_ms / .glint_ms) | fabs) > 2e-3 * .speedup)
              | "\(.scene)@\(.width)"] | join(" ")' <<<"$out")
[ -z "$bad" ] || fail "bench: png or speedup fields that do not add up: $bad: $(jq -c .render <<<"$out")"

# the scaling tables at a small size (--quick: the sphere up to 255 k): the
# teapot at 2/3, 1 and 2 times the size, the sphere's triangle counts
# (2 segments (rings - 1)) at the size, speedups that are the quotients
run bench --quick --only scaling --size 48x27 --json
[ "$rc" -eq 0 ] || fail "bench --only scaling: exit $rc: $err"
[ "$(jq -r 'has("lobe"), has("render")' <<<"$out" | tr '\n' ' ')" = "false false " ] ||
    fail "bench --only scaling: other parts: $out"
[ "$(jq -r '[.scaling[] | "\(.table):\(.scene)@\(.width)x\(.height):\(.triangles)"] | join(" ")' <<<"$out")" = \
  "resolution:teapot@32x18:16256 resolution:teapot@48x27:16256 resolution:teapot@96x54:16256 triangles:uv-sphere@48x27:$((2 * 128 * 63)) triangles:uv-sphere@48x27:$((2 * 512 * 249))" ] ||
    fail "bench --only scaling: rows $(jq -c '[.scaling[] | [.table, .scene, .width, .height, .triangles]]' <<<"$out")"
bad=$(jq -r '[.scaling[] | select(.glint_ms <= 0 or .llvmpipe_ms <= 0
                                  or ((.speedup - .llvmpipe_ms / .glint_ms) | fabs) > 2e-3 * .speedup)
              | "\(.table):\(.triangles)"] | join(" ")' <<<"$out")
[ -z "$bad" ] || fail "bench --only scaling: rows that do not add up: $bad"

finish "bench cli"
