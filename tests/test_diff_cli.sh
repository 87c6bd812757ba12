#!/usr/bin/env bash
# glint diff as a user runs it: the pixel metrics against closed forms,
# LDR-FLIP's mean against the reference implementation's values, every
# kind of PNG and a PFM of the same pixels giving the same numbers, the map
# and the histogram, --max-flip as a gate, compare's FLIP equal to diff's on
# the same renders, and every bad input with its message, its exit status
# and no file left behind.
#   test_diff_cli.sh GLINT_BINARY
set -u
glint=$1
data=$(cd "$(dirname "$0")" && pwd)/data/flip
. "$(dirname "$0")/lib.sh"
work_folder
in=$tmp/in
mkdir "$in"

# images written by hand: python3's zlib and struct, nothing of glint's
# mkimage KIND W H FILE FUNC: FUNC(x, y) -> (r, g, b) in 0..255
mkimage() {
    python3 - "$@" <<'EOF'
import struct, sys, zlib
kind, w, h, path, func = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
f = eval("lambda x, y: " + func)
px = [[f(x, y) for x in range(w)] for y in range(h)]
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
def png(ctype, depth, rows, extra=b""):
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0))
            + extra + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
if kind == "rgb8":
    out = png(2, 8, [bytes(v for p in r for v in p) for r in px])
elif kind == "rgb16":  # each byte b as b * 257: read back as b
    out = png(2, 16, [b"".join(struct.pack(">H", v * 257) for p in r for v in p) for r in px])
elif kind == "rgba8":
    out = png(6, 8, [bytes(v for x, p in enumerate(r) for v in p + (x * 37 % 256,)) for r in px])
elif kind == "palette":
    colours = sorted({p for r in px for p in r})
    assert len(colours) <= 256
    index = {c: i for i, c in enumerate(colours)}
    plte = chunk(b"PLTE", b"".join(bytes(c) for c in colours))
    out = png(3, 8, [bytes(index[p] for p in r) for r in px], plte)
elif kind == "pfm":  # linear light whose sRGB code is the byte: the code's middle
    def lin(b):
        e = b / 255.0
        return e / 12.92 if e <= 0.04045 else ((e + 0.055) / 1.055) ** 2.4
    rows = [b"".join(struct.pack("<f", lin(v)) for p in r for v in p) for r in reversed(px)]
    out = b"PF\n%d %d\n-1.0\n" % (w, h) + b"".join(rows)
else:
    sys.exit("unknown kind " + kind)
open(path, "wb").write(out)
EOF
}

# csv_field CSV NAME: the value of column NAME in the first row
csv_field() {
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i } NR == 2 { print $c }' <<<"$1"
}

# ---- the pixel metrics against closed forms ---------------------------------------
# Two flat images, 100 and 110 everywhere: MSE 100, PSNR 10 log10(255^2 / 100);
# the largest difference 10; SSIM of flat windows (2 a b + C1) / (a^2 + b^2 + C1)
# on the luma 100 and 110, C1 = (0.01 * 255)^2.
mkimage rgb8 40 30 "$in/flat100.png" "(100, 100, 100)"
mkimage rgb8 40 30 "$in/flat110.png" "(110, 110, 110)"
run diff "$in/flat100.png" "$in/flat110.png" --format csv
[ "$rc" -eq 0 ] || fail "diff flat: exit $rc: $err"
[ "$(head -1 <<<"$out")" = "psnr_db,ssim,max_abs_diff,flip_mean,flip_median,flip_q1,flip_q3,flip_max,ppd" ] ||
    fail "diff csv header: $(head -1 <<<"$out")"
near "$(csv_field "$out" psnr_db)" "$(awk 'BEGIN { printf "%.17g", 10 * log(255 * 255 / 100) / log(10) }')" 2e-8 ||
    fail "flat psnr $(csv_field "$out" psnr_db)"
near "$(csv_field "$out" ssim)" "$(awk 'BEGIN { c = (0.01 * 255) ^ 2; printf "%.17g", (2 * 100 * 110 + c) / (100 * 100 + 110 * 110 + c) }')" 2e-8 ||
    fail "flat ssim $(csv_field "$out" ssim)"
[ "$(csv_field "$out" max_abs_diff)" = 10 ] || fail "flat max_abs_diff $(csv_field "$out" max_abs_diff)"
# FLIP of a flat change: the same value at every pixel, so every pooled value is it
mean=$(csv_field "$out" flip_mean)
for k in flip_median flip_q1 flip_q3 flip_max; do
    near "$(csv_field "$out" $k)" "$mean" 1e-6 || fail "flat: $k $(csv_field "$out" $k) is not the mean $mean"
done
awk -v m="$mean" 'BEGIN { exit !(m > 0 && m < 1) }' || fail "flat: FLIP mean $mean"

# An image against itself: every difference 0, PSNR inf, SSIM 1.
mkimage rgb8 37 23 "$in/grad.png" "((x // 4) * 28, (y // 3) * 30, 100)"
mkimage rgb8 37 23 "$in/grad2.png" "((x // 4) * 28, (y // 3) * 30, 100 + 9 * (x > 20))"
run diff "$in/grad.png" "$in/grad.png" --format csv
[ "$(sed -n 2p <<<"$out")" = "inf,1,0,0,0,0,0,0,67.0206451" ] || fail "diff of an image with itself: $out"
run diff "$in/grad.png" "$in/grad.png"
[ "$rc" -eq 0 ] && [ "$(sed -n 2p <<<"$out" | awk '{ print $1, $2, $4 }')" = "inf 1.00000 0.00000" ] ||
    fail "diff table for people: $out"

# ---- FLIP against the reference implementation's means ---------------------------
while read -r ref test want; do
    run diff "$data/$ref" "$data/$test" --format csv
    [ "$rc" -eq 0 ] || fail "diff $ref $test: exit $rc: $err"
    got=$(csv_field "$out" flip_mean)
    awk -v g="$got" -v w="$want" 'BEGIN { d = g - w; exit !(d < 1e-5 && d > -1e-5) }' ||
        fail "diff $ref $test: FLIP mean $got, the reference's $want"
done <<'EOF'
c_phong.png c_schlick.png 0.007878
s_phong.png s_lyon.png 0.041625
t_small.png t_moved.png 0.019590
EOF

# ---- every kind of file of the same pixels: the same numbers ----------------------
run diff "$in/grad.png" "$in/grad2.png" --format csv
want=$out
[ "$rc" -eq 0 ] || fail "diff grad: exit $rc: $err"
for kind in rgb16 rgba8 palette pfm; do
    ext=png
    [ $kind = pfm ] && ext=pfm
    mkimage $kind 37 23 "$in/k.$ext" "((x // 4) * 28, (y // 3) * 30, 100 + 9 * (x > 20))"
    run diff "$in/grad.png" "$in/k.$ext" --format csv
    [ "$out" = "$want" ] || fail "diff against the $kind file: '$out', want '$want'"
done

# ---- --ppd and --monitor ------------------------------------------------------------
run diff "$data/s_phong.png" "$data/s_lyon.png" --monitor 0.7,3840,0.7 --format csv
a=$(csv_field "$out" flip_mean)
run diff "$data/s_phong.png" "$data/s_lyon.png" --format csv
[ "$a" = "$(csv_field "$out" flip_mean)" ] || fail "--monitor 0.7,3840,0.7 is not the default: $a"
run diff "$data/s_phong.png" "$data/s_lyon.png" --ppd 20 --format csv
b=$(csv_field "$out" flip_mean)
[ "$a" != "$b" ] || fail "--ppd 20 changes nothing: $b"
# 0.5 m from a 0.6 m wide 1920-pixel monitor: 0.5 * 1920 / 0.6 * pi / 180 = 27.925 ppd
run diff "$data/s_phong.png" "$data/s_lyon.png" --monitor 0.6,1920,0.5 --format csv
c=$(csv_field "$out" flip_mean)
ppd=$(csv_field "$out" ppd)
near "$ppd" 27.92526803190927 1e-7 || fail "--monitor 0.6,1920,0.5: ppd $ppd"
run diff "$data/s_phong.png" "$data/s_lyon.png" --ppd "$ppd" --format csv
[ "$c" = "$(csv_field "$out" flip_mean)" ] || fail "--monitor 0.6,1920,0.5 is not --ppd $ppd: $c"

# ---- the map and the histogram ------------------------------------------------------
run diff "$in/grad.png" "$in/grad2.png" -o map.png --histogram h.svg
[ "$rc" -eq 0 ] || fail "diff -o: exit $rc: $err"
[ "$(left)" = "h.svg map.png " ] || fail "diff -o left: $(left)"
grep -q "<svg" h.svg || fail "the histogram is not an SVG"
# the map is 37x23; left of x = 21 the images are equal, and FLIP's support is
# small at 67 ppd: the far left columns are magma's 0, (0, 0, 4)
python3 - map.png <<'EOF' || fail "the map: $(cat "$tmp/py" 2>/dev/null)"
import struct, sys, zlib
d = open(sys.argv[1], "rb").read()
w, h, depth, ctype = struct.unpack(">IIBB", d[16:26])
assert (w, h, depth, ctype) == (37, 23, 8, 2), (w, h, depth, ctype)
pos, idat = 8, b""
while pos < len(d):
    n, = struct.unpack(">I", d[pos:pos + 4]); t = d[pos + 4:pos + 8]
    if t == b"IDAT": idat += d[pos + 8:pos + 8 + n]
    pos += 12 + n
raw, stride, prev, rows = zlib.decompress(idat), 3 * w, bytearray(3 * w), []
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - 3] if i >= 3 else 0; b = prev[i]; c = prev[i - 3] if i >= 3 else 0
        p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
        pr = a if pa <= pb and pa <= pc else b if pb <= pc else c
        line[i] = (line[i] + [0, a, b, (a + b) // 2, pr][f]) & 255
    rows.append(line); prev = line
for y in range(h):
    for x in range(3):
        assert tuple(rows[y][3 * x:3 * x + 3]) == (0, 0, 4), (x, y, tuple(rows[y][3 * x:3 * x + 3]))
assert any(tuple(rows[y][3 * x:3 * x + 3]) != (0, 0, 4) for y in range(h) for x in range(21, 37))
EOF
clean

# ---- --max-flip, a gate --------------------------------------------------------------
run diff "$in/flat100.png" "$in/flat110.png" --max-flip "$mean"
[ "$rc" -eq 0 ] || fail "--max-flip at the mean: exit $rc: $err"
run diff "$in/flat100.png" "$in/flat110.png" --max-flip 0
[ "$rc" -eq 1 ] || fail "--max-flip 0: exit $rc"
[ -n "$out" ] || fail "--max-flip 0: the table is printed all the same"
grep -q "is over --max-flip 0" <<<"$err" || fail "--max-flip 0: stderr '$err'"
run diff "$in/grad.png" "$in/grad.png" --max-flip 0
[ "$rc" -eq 0 ] || fail "--max-flip 0 on equal images: exit $rc"

# ---- compare's FLIP is diff's on the same renders ------------------------------------
run compare sphere -m schlick -n 20 --size 120x90 -o "$tmp/sheet.png" --format csv
flip_compare=$(awk -F, '$1 == "schlick" { print $7 }' <<<"$out")
run render sphere -m phong -n 20 --size 120x90 -o "$in/r_phong.png"
run render sphere -m schlick -n 20 --size 120x90 -o "$in/r_schlick.png"
run diff "$in/r_phong.png" "$in/r_schlick.png" --format csv
[ -n "$flip_compare" ] && [ "$flip_compare" = "$(csv_field "$out" flip_mean)" ] ||
    fail "compare's flip_mean '$flip_compare' is not diff's '$(csv_field "$out" flip_mean)'"

# ---- bad input --------------------------------------------------------------------------
expect_error 2 "give two images" diff "$in/grad.png"
expect_error 2 "give two images" diff
expect_error 2 "unexpected argument '.*': diff compares two images" diff "$in/grad.png" "$in/grad.png" "$in/grad.png"
expect_error 2 "pixels per degree is out of range" diff "$in/grad.png" "$in/grad2.png" --ppd 0
expect_error 2 "is not a number" diff "$in/grad.png" "$in/grad2.png" --ppd nanx
expect_error 2 "pixels per degree is out of range" diff "$in/grad.png" "$in/grad2.png" --ppd nan
expect_error 2 "give the pixels per degree once" diff "$in/grad.png" "$in/grad2.png" --ppd 30 --monitor 0.7,3840,0.7
expect_error 2 "must each be > 0" diff "$in/grad.png" "$in/grad2.png" --monitor 0.7,-3840,0.7
expect_error 2 "monitor" diff "$in/grad.png" "$in/grad2.png" --monitor 0.7,3840
expect_error 2 "not a FLIP value in \[0, 1\]" diff "$in/grad.png" "$in/grad2.png" --max-flip 1.5
expect_error 2 "not a FLIP value" diff "$in/grad.png" "$in/grad2.png" --max-flip -0.1
expect_error 2 "unknown|format" diff "$in/grad.png" "$in/grad2.png" --format xml
expect_error 2 "name it .png" diff "$in/grad.png" "$in/grad2.png" -o map.jpg
expect_error 2 "histogram" diff "$in/grad.png" "$in/grad2.png" --histogram h.txt
expect_error 2 "-o and --histogram name one file" diff "$in/grad.png" "$in/grad2.png" -o m.png --histogram m.png
expect_error 2 "is the test image: it would be overwritten" diff "$in/grad.png" "$in/grad2.png" -o "$in/grad2.png"
cp "$in/grad.png" "$in/keep.png"
expect_error 2 "is the reference image" diff "$in/keep.png" "$in/grad2.png" --histogram "$in/../in/keep.png"
cmp -s "$in/keep.png" "$in/grad.png" || fail "the reference was changed"
expect_error 1 "'.*grad.png' is 37x23 and '.*flat100.png' is 40x30: diff compares images of one size" diff "$in/grad.png" "$in/flat100.png" -o map.png
expect_error 1 "cannot (open|read)" diff "$in/grad.png" "$in/missing.png" -o map.png
head -c 120 "$in/grad.png" >"$in/cut.png"
expect_error 1 "cut.png" diff "$in/grad.png" "$in/cut.png" -o map.png --histogram h.png
printf 'not an image\n' >"$in/text.png"
expect_error 1 "neither a PNG nor a PFM" diff "$in/text.png" "$in/grad.png" -o map.png
expect_error 1 "." diff "$in/grad.png" "$in/grad2.png" -o map.png --histogram "$tmp/no/such/h.png"
expect_error 1 "." diff "$in/grad.png" "$in/grad2.png" -o "$tmp/no/such/map.png"
# a PNG whose header claims 60000x60000 pixels in a tiny file
python3 - "$in/huge.png" <<'EOF'
import struct, sys, zlib
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 60000, 60000, 8, 2, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(b"\0" * 1000)) + chunk(b"IEND", b""))
EOF
expect_error 1 "huge.png" diff "$in/huge.png" "$in/huge.png" -o map.png

run diff --help
[ "$rc" -eq 0 ] && grep -q "LDR-FLIP" <<<"$out" && grep -q -- "--max-flip" <<<"$out" || fail "diff --help: $out"

finish "diff cli"
