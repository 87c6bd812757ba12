#!/usr/bin/env bash
# glint render and glint compare as a user runs them: images of the size
# asked for, the same bytes for any thread count, compare's table against
# what it must say, and every bad input with its message, its exit status
# and no file left behind.
#   test_render_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
work_folder
png_size() {
    od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%d %d\n", $1*16777216 + $2*65536 + $3*256 + $4, $5*16777216 + $6*65536 + $7*256 + $8 }'
}

# ---- render ---------------------------------------------------------------------
for scene in sphere torus teapot chart; do
    run render "$scene" --size 61x47 -o "$scene.png"
    [ "$rc" -eq 0 ] || fail "render $scene: exit $rc: $err"
    [ -z "$out$err" ] || fail "render $scene: printed '$out$err'"
    [ "$(png_size "$scene.png")" = "61 47" ] || fail "render $scene: size $(png_size "$scene.png")"
done
run render sphere --size 97x61 -m sg -n 200 --ssaa 2 -j 1 -o one.png --pfm one.pfm
[ "$rc" -eq 0 ] || fail "render -j 1: $err"
run render sphere --size 97x61 -m sg -n 200 --ssaa 2 -j 2 -o two.png --pfm two.pfm
[ "$rc" -eq 0 ] || fail "render -j 2: $err"
cmp -s one.png two.png || fail "render: 1 and 2 threads give different PNGs"
cmp -s one.pfm two.pfm || fail "render: 1 and 2 threads give different PFMs"
[ "$(head -c 3 one.pfm | od -An -c | tr -d ' ')" = 'PF\n' ] || fail "PFM header"
[ "$(sed -n 2p one.pfm)" = "97 61" ] || fail "PFM size: $(sed -n 2p one.pfm)"
# header + 97 * 61 pixels * 3 floats * 4 bytes
hdr=$(head -3 one.pfm | wc -c)
[ "$(stat -c %s one.pfm)" -eq $((hdr + 97 * 61 * 12)) ] || fail "PFM length $(stat -c %s one.pfm)"
rm -f ./*

# A PNG alone resolves each tile straight to sRGB bytes (no float frame);
# with --pfm the floats are made and encoded after the frame. The two
# routes give the same PNG, byte for byte: one and several samples a
# pixel, tiles cut by the image's edge, the chart's labels, a fixed form.
for case in "teapot --size 131x77" "sphere --size 97x61 -m sg -n 200 --ssaa 3" \
    "chart --size 203x97 -j 1" "torus --size 64x64 -m schlick --fixed q16 -n 30"; do
    read -ra a <<<"$case"
    run render "${a[@]}" -o bytes.png
    [ "$rc" -eq 0 ] || fail "render $case: exit $rc: $err"
    run render "${a[@]}" -o floats.png --pfm floats.pfm
    [ "$rc" -eq 0 ] || fail "render $case --pfm: exit $rc: $err"
    cmp -s bytes.png floats.png || fail "render $case: the PNG differs with and without --pfm"
done
# a colour that overflows a float: the same refusal on both routes, and no file
for pfm in "" "--pfm over.pfm"; do
    # shellcheck disable=SC2086
    run render sphere -m 'exp(80 c)' --specular 10000,10000,10000 --size 64x48 --ssaa 2 -o over.png $pfm
    [ "$rc" -eq 1 ] && grep -q "pixel (25, 12) is inf: the colours and intensities overflow a float" "$tmp/err" ||
        fail "render of an overflowing colour ${pfm:-without --pfm}: exit $rc, $(cat "$tmp/err")"
    [ ! -e over.png ] && [ ! -e over.pfm ] || fail "render of an overflowing colour left a file"
done
rm -f ./*

# The same tetrahedron as OBJ, PLY and STL gives the same image.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$tmp/tet.obj"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$tmp/tet.ply"
stl_facet() { printf ' facet normal 0 0 0\n  outer loop\n   vertex %s\n   vertex %s\n   vertex %s\n  endloop\n endfacet\n' "$1" "$2" "$3"; }
{
    echo "solid tet"
    stl_facet "0 0 0" "0 1 0" "1 0 0"
    stl_facet "0 0 0" "1 0 0" "0 0 1"
    stl_facet "0 0 0" "0 0 1" "0 1 0"
    stl_facet "1 0 0" "0 1 0" "0 0 1"
    echo "endsolid tet"
} >"$tmp/tet.stl"
for ext in obj ply stl; do
    run render "$tmp/tet.$ext" --size 64x48 --camera 20,25,3 -o "tet-$ext.png"
    [ "$rc" -eq 0 ] && [ -s "tet-$ext.png" ] || fail "render tet.$ext: $rc $err"
done
cmp -s tet-obj.png tet-ply.png || fail "the tetrahedron as OBJ and as PLY give different images"
cmp -s tet-obj.png tet-stl.png || fail "the tetrahedron as OBJ and as STL give different images"
rm -f ./*

# ---- render --fixed -------------------------------------------------------------
# The PFM of a scene lit only by the specular term (no ambient, no diffuse,
# one white light of intensity 1) holds the lobe itself on the object; the
# background's colour (the first pixel's, a corner) is left out. Each float
# decoded from its bits exactly (awk's doubles hold it), one a line.
pfm_values() {
    local hdr
    hdr=$(head -3 "$1" | wc -c)
    tail -c +$((hdr + 1)) "$1" | od -An -v -tu4 | tr -s ' ' '\n' | awk 'NF && !bg { bg = $1 }
        NF && $1 != bg {
        b = $1; e = int(b / 8388608) % 256; m = b % 8388608
        v = (e == 0) ? m * 2 ^ -149 : (1 + m / 8388608) * 2 ^ (e - 127)
        printf "%.17g\n", (b >= 2147483648) ? -v : v }'
}
lobe_only="sphere --size 64x48 --ambient 0 --diffuse 0,0,0 --light dir:-1,1,1:1,1,1:1"
# shellcheck disable=SC2086
run render $lobe_only -m schlick-mod -n 40 --fixed q16 -o fx.png --pfm fx.pfm
[ "$rc" -eq 0 ] || fail "render --fixed q16: exit $rc: $err"
# shellcheck disable=SC2086
run render $lobe_only -m schlick-mod -n 40 -o fl.png --pfm fl.pfm
[ "$rc" -eq 0 ] || fail "render without --fixed: exit $rc: $err"
pfm_values fx.pfm >fx.txt
pfm_values fl.pfm >fl.txt
[ "$(wc -l <fx.txt)" -eq "$(wc -l <fl.txt)" ] || fail "render --fixed covers other pixels than the float render"
# banding: every value of the integer form times 65536 is a whole number;
# the float form's are not (and both light enough pixels to tell)
awk '{ q = $1 * 65536; if (q != int(q) || q < 0 || q > 65536) bad++; if (q > 0) lit++ }
     END { exit !(bad == 0 && lit > 300) }' fx.txt || fail "render --fixed: values off the 1/65536 grid"
awk '{ q = $1 * 65536; if (q != int(q)) frac++ } END { exit !(frac > 300) }' fl.txt ||
    fail "render without --fixed: the float lobe should not lie on the 1/65536 grid"
# the image against the float render: PSNR of the linear values (peak 1)
psnr=$(paste fx.txt fl.txt | awk '{ d = $1 - $2; se += d * d; k++ } END { print se ? 10 * log(k / se) / log(10) : 999 }')
awk -v p="$psnr" 'BEGIN { exit !(p > 80 && p < 999) }' ||
    fail "render --fixed against the float render: PSNR $psnr dB, want above 80 and finite"
# where the form is exact (schlick at n = 1: q = c) it is the float render
# of cos^1 = c (phong) with c rounded to the nearest Q0.16 value
# shellcheck disable=SC2086
run render $lobe_only -m schlick -n 1 --fixed q16-newton -o ex.png --pfm ex.pfm
[ "$rc" -eq 0 ] || fail "render --fixed q16-newton -n 1: exit $rc: $err"
# shellcheck disable=SC2086
run render $lobe_only -m phong -n 1 -o c.png --pfm c.pfm
pfm_values ex.pfm >ex.txt
pfm_values c.pfm >c.txt
[ "$(wc -l <ex.txt)" -eq "$(wc -l <c.txt)" ] || fail "render --fixed -n 1 covers other pixels than phong's"
paste ex.txt c.txt | awk '{ w = $2 > 0 ? int($2 * 65536 + 0.5) / 65536 : 0; if ($1 != w) bad++; if (w > 0) lit++ }
    END { exit !(bad == 0 && lit > 300) }' || fail "render --fixed -m schlick -n 1 is not c rounded to Q0.16"
rm -f ./*
expect_error 2 "-n 0: exponent n = 0" render sphere -n 0 --fixed q16 -o x.png
for n in 0.5 10.5 4097; do
    expect_error 2 "-n $n: the integer forms take a whole exponent n from 1 to 4096" render sphere -n "$n" --fixed q16 -o x.png
done
expect_error 2 "--exponent 4097: the integer forms take a whole exponent" render sphere --exponent 4097 --fixed q16 -o x.png
expect_error 2 "--fixed: unknown fixed-point format 'q32'" render sphere --fixed q32 -o x.png
expect_error 2 "sg" render sphere -m sg --fixed q16 -o x.png

# ---- bad input ------------------------------------------------------------------
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/tri.obj"
: >"$tmp/empty.obj"
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n' >"$tmp/lines.obj"
head -c 300 /dev/urandom >"$tmp/garbage.stl"
expect_error 1 "missing.obj" render "$tmp/missing.obj" -o x.png
expect_error 1 "empty.obj" render "$tmp/empty.obj" -o x.png
expect_error 1 "nan.obj" render "$tmp/nan.obj" -o x.png
expect_error 1 "lines.obj" render "$tmp/lines.obj" -o x.png
expect_error 1 "garbage.stl" render "$tmp/garbage.stl" -o x.png
expect_error 2 "each side must be 1 to 16384" render sphere --size 0x10 -o x.png
expect_error 2 "each side must be 1 to 16384" render sphere --size 20000x10 -o x.png
expect_error 2 "not WxH" render sphere --size 10 -o x.png
expect_error 2 "unknown model 'nope' \(valid: phong" render sphere -m nope -o x.png
expect_error 2 "exponent n = nan" render sphere -n nan -o x.png
expect_error 2 "exponent n = -5" render sphere -n -5 -o x.png
expect_error 2 "missing -o" render sphere
expect_error 2 "must end in .png" render sphere -o x.jpg
expect_error 2 "expected dir:X,Y,Z or point:X,Y,Z" render sphere --light up:1,2,3 -o x.png
expect_error 2 "length 0" render sphere --light dir:0,0,0 -o x.png
expect_error 2 "expected 3 finite numbers" render sphere --camera 1,2 -o x.png
expect_error 2 "distance must be > 0" render sphere --camera 1,2,0 -o x.png
expect_error 2 "a whole number from 1 to 8" render sphere --ssaa 9 -o x.png
expect_error 2 "unknown geometry" render sphere --geometry cook -o x.png
expect_error 1 "cannot write '$work/no/such/x.png'" render sphere --size 16x16 -o "$work/no/such/x.png"
expect_error 2 "unexpected argument" render sphere torus -o x.png

# ---- hostile mesh files ------------------------------------------------------------
# Counts the content does not hold (the OFF's 3 billion faces took 24 GB
# before the kernel killed glint), a FIFO (which blocked forever: ctest's
# TIMEOUT bounds it), side files outside the mesh's folder, --max-triangles:
# each refused with the file, the count or the URI, exit 1, no image.
printf 'OFF\n3 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/promise.off"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 30000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0123456789ab' >"$tmp/promise.ply"
mkfifo "$tmp/fifo.obj"
mkdir "$tmp/asset"
printf 'newmtl red\nKd 1 0 0\n' >"$tmp/outside.mtl"
printf 'mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n' >"$tmp/asset/escape.obj"
printf '{"asset":{"version":"2.0"},"buffers":[{"uri":"../../../../../../etc/passwd","byteLength":12}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"bufferViews":[{"buffer":0,"byteLength":12}],"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"VEC3"}]}' >"$tmp/asset/escape.gltf"
expect_error 1 "promise.off' declares 3 vertices and 3000000000 faces" render "$tmp/promise.off" -o x.png
expect_error 1 "promise.ply' declares 30000000 vertex" render "$tmp/promise.ply" -o x.png
expect_error 1 "fifo.obj': not a regular file" render "$tmp/fifo.obj" -o x.png
expect_error 1 "names '../outside.mtl', outside its folder" render "$tmp/asset/escape.obj" -o x.png
expect_error 1 "names '../../../../../../etc/passwd', outside its folder" compare "$tmp/asset/escape.gltf" -o x.png
# --max-triangles: the tetrahedron's 4 triangles against limits of 3 and 4
expect_error 1 "tet.ply' has 4 triangles, more than the limit of 3" render "$tmp/tet.ply" --max-triangles 3 -o x.png
expect_error 1 "tet.obj' has 4 triangles, more than the limit of 3" compare "$tmp/tet.obj" --max-triangles 3 -o x.png
expect_error 1 "scene 'sphere' has [0-9]+ triangles, more than the limit of 10 " render sphere --max-triangles 10 -o x.png
for bad in 0 -1 1.5 x 4294967296 99999999999; do
    expect_error 2 "--max-triangles $bad: a whole number of triangles from 1 to 4294967295" render sphere --max-triangles "$bad" -o x.png
done
run render "$tmp/tet.ply" --max-triangles 4 --size 16x16 -o four.png
[ "$rc" -eq 0 ] && [ -s four.png ] || fail "render --max-triangles 4 of 4 triangles: exit $rc: $err"
rm -f ./*
for cmd in render compare report; do
    "$glint" "$cmd" --help | grep -q -- "--max-triangles N" || fail "glint $cmd --help does not document --max-triangles"
done

# ---- compare --------------------------------------------------------------------
run compare sphere --size 81x61 -n 50 -m schlick -m schlick2 -o sheet.png --format csv
[ "$rc" -eq 0 ] || fail "compare: exit $rc: $err"
[ "$(head -1 <<<"$out")" = "model,psnr_db,ssim,max_abs_diff,pct_pixels_off,highlight_area_ratio,flip_mean,flip_median" ] ||
    fail "compare csv header: $(head -1 <<<"$out")"
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' ' ')" = "phong schlick schlick2 " ] ||
    fail "compare rows: $out"
ref=$(sed -n 2p <<<"$out")
[ "$ref" = "phong,inf,1,0,0,1,0,0" ] || fail "the reference against itself: $ref"
ps=$(awk -F, '$1 == "schlick" { print $2 }' <<<"$out")
p2=$(awk -F, '$1 == "schlick2" { print $2 }' <<<"$out")
awk -v a="$ps" -v b="$p2" 'BEGIN { exit !(a + 0 < b + 0 && a + 0 > 0) }' ||
    fail "at n = 50 schlick's PSNR ($ps) should be finite and below schlick2's ($p2)"
ha=$(awk -F, '$1 == "schlick" { print $6 }' <<<"$out")
awk -v a="$ha" 'BEGIN { exit !(a + 0 > 1) }' || fail "schlick's highlight should be larger than phong's: $ha"
[ -s sheet.png ] || fail "compare wrote no sheet"
run compare sphere --size 81x61 -o sheet.png --format json
rows=$("$glint" models --format json | jq '[.[] | select(.kind != "family")] | length')
[ "$(jq length <<<"$out")" = "$rows" ] || fail "compare json: every model but the families ($rows): $out"
[ "$(jq -r '.[0].psnr_db' <<<"$out")" = null ] || fail "compare json: inf as null"
rm -f ./*
expect_error 2 "missing -o" compare sphere
expect_error 2 "unknown model" compare sphere -m nope -o x.png
expect_error 1 "missing.ply" compare "$tmp/missing.ply" -o x.png
# the sheet's path too is checked before the mesh is read: the error names
# the folder that is missing, not the mesh that is
expect_error 1 "nope/x.png" compare "$tmp/missing.ply" -o nope/x.png
# The sheet's size is checked before anything is read or rendered: two
# 16384x16384 renders would take minutes and gigabytes; the refusal comes
# at once (well inside the timeout), names the limit, and even a mesh that
# does not exist is not looked at first.
timeout 30 "$glint" compare --size 16384x16384 -m schlick -o big.png >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] || fail "compare of a sheet too large: exit $rc, want 2 (124: it rendered first)"
grep -q "32792x32896 pixels: over the limit of 32767 pixels a side" "$tmp/err" ||
    fail "compare of a sheet too large: $(cat "$tmp/err")"
[ ! -e big.png ] && [ ! -s "$tmp/out" ] || fail "compare of a sheet too large left output"
expect_error 2 "over the limit of 32767" compare "$tmp/missing.ply" --size 16000x100 -m sg -m schlick -o x.png
# The object a million radii away covers no pixel: a refusal, not nan and inf.
expect_error 1 "the object covers no pixel of the 41x31 image" \
    compare sphere --size 41x31 --camera 0,0,1e6 -m schlick -o off.png
[ -e off.png ] && fail "compare of an object that covers no pixel wrote a sheet"

# ---- compare --fixed ----------------------------------------------------------------
run compare sphere --size 41x31 -n 30 -m schlick-mod -m lut256:12 --fixed q16 -o fsheet.png --format csv
[ "$rc" -eq 0 ] || fail "compare --fixed: exit $rc: $err"
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' '|')" = "phong|schlick-mod|schlick-mod q16|lut256:12 q16|" ] ||
    fail "compare --fixed rows: each float model, then its integer form (lut256 has no float one): $out"
# the integer form against phong: within a hair of its float form's PSNR
pf=$(awk -F, '$1 == "schlick-mod" { print $2 }' <<<"$out")
pq=$(awk -F, '$1 == "schlick-mod q16" { print $2 }' <<<"$out")
awk -v a="$pf" -v b="$pq" 'BEGIN { d = a - b; exit !(a > 0 && (d < 0 ? -d : d) < 0.5) }' ||
    fail "compare --fixed: schlick-mod's PSNR $pf and its integer form's $pq should agree"
[ "$(png_size fsheet.png)" != "" ] && [ -s fsheet.png ] || fail "compare --fixed wrote no sheet"
run compare sphere --size 21x16 --fixed q16-newton -o all.png --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' '|')" = "phong|schlick|schlick q16-newton|schlick-mod|schlick-mod q16-newton|schlick2|schlick2 q16-newton|lyon|lyon q16|lut256 q16|lut256:12 q16|" ] ||
    fail "compare --fixed without -m: every integer form: $out"
rm -f ./*
expect_error 2 "-n 2.5: the integer forms take a whole exponent" compare sphere -n 2.5 --fixed q16 -o x.png
expect_error 2 "lut256:40" compare sphere -m lut256:40 --fixed q16 -o x.png
expect_error 2 "ue4-mobile" compare sphere -m ue4-mobile --fixed q16 -o x.png

finish "render cli"
