#!/usr/bin/env bash
# glint bench --only command --quick at small sizes: the whole command's
# table and JSON, their columns, values that are positive, a sum that is
# its parts' and a ratio that is command / sum recomputed from the printed
# columns, the peak resident size, and the children's temporary folder gone
# (no assertion on speed: that is measured, not tested).
#   test_bench_command_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"

# the children's folder goes under TMPDIR: it must be empty again after
export TMPDIR=$tmp/children
mkdir "$TMPDIR"

run bench --only command --quick --size 160x120
[ "$rc" -eq 0 ] || fail "bench --only command: exit $rc: $err"
[ -z "$(ls -A "$TMPDIR")" ] || fail "bench --only command left $(ls -A "$TMPDIR") in TMPDIR"
header="scene triangles command ms min ms peak MB start-up ms frame ms srgb ms png ms sum ms ratio within scene ms 1st frame ms"
[ "$(grep -E '^scene ' <<<"$out" | tr -s ' ')" = "$header" ] ||
    fail "bench --only command: header $(grep -E '^scene ' <<<"$out")"
# the scenes' rows, a field a column
rows=$(grep -E '^(teapot|sphere-1m|chart) ' <<<"$out")
[ "$(awk '{ printf "%s ", $1 }' <<<"$rows")" = "teapot sphere-1m chart " ] ||
    fail "bench --only command: rows $rows"
bad=$(awk '{
    ok = NF == 14 && $2 > 0 && $12 ~ /^(yes|no)$/ && $13 > 0 && $14 > 0
    for (k = 3; k <= 11; k++) ok = ok && $k > 0
    # min <= median; sum = start-up + frame + srgb + png; ratio = command / sum
    ok = ok && $4 <= $3
    s = $6 + $7 + $8 + $9; d = s - $10; if (d < 0) d = -d
    ok = ok && (d <= 0.021)
    r = $3 / $10; d = r - $11; if (d < 0) d = -d
    ok = ok && (d <= 0.005 + 0.01 * r)
    ok = ok && (($11 <= 1.5) == ($12 == "yes"))
    if (!ok) print $1
}' <<<"$rows")
[ -z "$bad" ] || fail "bench --only command: rows that do not add up: $bad: $rows"
grep -Eq '^sphere-1m +1000000 ' <<<"$rows" || fail "bench --only command: sphere-1m's triangles"
# the teapot against resolution: 2/3, 1, 2 and 4 times the size, growth from
# the first row
res=$(grep -E '^[0-9]+x[0-9]+ ' <<<"$out")
[ "$(awk '{ printf "%s ", $1 }' <<<"$res")" = "106x80 160x120 320x240 640x480 " ] ||
    fail "bench --only command: resolution rows $res"
bad=$(awk 'NR == 1 { c0 = $2; p0 = $4 }
    { split($1, s, "x"); if (NR == 1) { w0 = s[1] * s[2] }
      ok = NF == 8 && $2 > 0 && $3 > 0 && $4 > 0 && $5 > 0 && $3 <= $2
      d = $6 - s[1] * s[2] / w0; if (d < 0) d = -d; ok = ok && (d <= 0.01)
      d = $7 - $2 / c0; if (d < 0) d = -d; ok = ok && (d <= 0.005 + 0.01 * $7)
      d = $8 - $4 / p0; if (d < 0) d = -d; ok = ok && (d <= 0.01 + 0.01 * $8)
      if (!ok) print $1 }' <<<"$res")
[ -z "$bad" ] || fail "bench --only command: resolution rows that do not add up: $bad: $res"

# the JSON: the same rows, with the fields tools read
run bench --only command --quick --size 64x48 --json
[ "$rc" -eq 0 ] || fail "bench --only command --json: exit $rc: $err"
jq -e . >/dev/null 2>&1 <<<"$out" || fail "bench --only command --json is not JSON: $out"
[ "$(jq -r '[.command[] | "\(.scene)@\(.width)x\(.height)"] | join(" ")' <<<"$out")" = \
  "teapot@64x48 sphere-1m@64x48 chart@64x48" ] || fail "bench --only command --json: rows $out"
# 4 significant digits a number: sums and quotients of printed values
# within 2e-3 of the printed sum and ratio (three roundings of 5e-4)
bad=$(jq -r '[.command[] | select(.command_ms <= 0 or .command_min_ms > .command_ms
                                  or .peak_rss_mb <= 0 or .startup_ms <= 0 or .startup_rss_mb <= 0
                                  or .frame_ms <= 0 or .srgb_ms <= 0 or .png_ms <= 0 or .runs != 3
                                  or .scene_ms <= 0 or .first_frame_ms <= 0
                                  or ((.sum_ms - (.startup_ms + .frame_ms + .srgb_ms + .png_ms)) | fabs) > 2e-3 * .sum_ms
                                  or ((.ratio - .command_ms / .sum_ms) | fabs) > 2e-3 * .ratio
                                  or .within_target != (.ratio <= $t))
              | .scene] | join(" ")' --argjson t "$(jq '.command_target' <<<"$out")" <<<"$out")
[ -z "$bad" ] || fail "bench --only command --json: rows that do not add up: $bad: $out"
[ "$(jq -r '[.command_resolution[] | select(.scene == "teapot" and .command_ms > 0 and .peak_rss_mb > 0
                                            and .ratio == null) | .width] | join(" ")' <<<"$out")" = "42 64 128 256" ] ||
    fail "bench --only command --json: resolution rows $(jq -c .command_resolution <<<"$out")"
[ -z "$(ls -A "$TMPDIR")" ] || fail "bench --only command --json left $(ls -A "$TMPDIR") in TMPDIR"

# no folder for the children: the error names the folder, nothing is printed
TMPDIR=$tmp/none expect_error 1 "cannot make a temporary folder in $tmp/none \\(TMPDIR\\)" \
    bench --only command --quick --size 16x12

# glint render names the benchmark's sphere as bench does
run render sphere-1m --size 32x24 -o "$tmp/sphere.png"
[ "$rc" -eq 0 ] && [ -s "$tmp/sphere.png" ] || fail "render sphere-1m: exit $rc: $err"

finish "bench command cli"
