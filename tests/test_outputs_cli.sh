#!/usr/bin/env bash
# Outputs and values under stress: a command's files appear all or none
# (on failure and on SIGINT/SIGTERM, at several moments of a big write),
# names up to NAME_MAX, messages that keep their reason however long the
# path, and the numeric values that used to overflow silently: each is
# refused (exit 2, naming the option and the value) or gives a documented,
# finite result, checked against a value computed here.
#   test_outputs_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
work_folder

# ---- nothing partial on failure -------------------------------------------------
expect_error 1 "cannot write 'nope/x.pfm': No such file or directory" \
    render sphere --size 16x16 --pfm nope/x.pfm -o x.png
expect_error 1 "cannot write 'nope/x.png': No such file or directory" \
    render sphere --size 16x16 --pfm x.pfm -o nope/x.png
mkdir dir.pfm
run render sphere --size 16x16 --pfm dir.pfm -o x.png
[ "$rc" -eq 1 ] && grep -q "dir.pfm': Is a directory" <<<"$err" || fail "--pfm a folder: $rc $err"
[ "$(left)" = "dir.pfm " ] || fail "--pfm a folder: left $(left)"
clean
# an old pair of files stays as it was when the new pair cannot be written
echo old >keep.png
expect_error_keeps() {
    run "$@"
    [ "$rc" -eq 1 ] || fail "glint $*: exit $rc"
    [ "$(cat keep.png)" = old ] || fail "glint $*: the old file changed"
    [ "$(left)" = "keep.png " ] || fail "glint $*: left $(left)"
}
expect_error_keeps render sphere --size 16x16 --pfm nope/k.pfm -o keep.png
clean

# ---- names up to NAME_MAX, messages with their reason ----------------------------
name255=$(printf 'n%.0s' $(seq 251)).png
pfm255=$(printf 'p%.0s' $(seq 251)).pfm
[ ${#name255} -eq 255 ] || fail "the test's own name is ${#name255} long"
run render sphere --size 16x16 -o "$name255" --pfm "$pfm255"
[ "$rc" -eq 0 ] || fail "255-character names: exit $rc: $err"
[ "$(left)" = "$name255 $pfm255 " ] || fail "255-character names: left $(left)"
clean
# a path of 40 folders of 100 characters that do not exist
long=$work
for i in $(seq 40); do long=$long/$(printf 'd%.0s' $(seq 100)); done
run render sphere --size 16x16 -o "$long/x.png"
[ "$rc" -eq 1 ] || fail "a long path: exit $rc"
[ "${err%/x.png\': No such file or directory}" != "$err" ] ||
    fail "a long path: the message does not end with its reason: $err"
[ ${#err} -lt 400 ] || fail "a long path: a message of ${#err} characters"
run plot lobe -o "$long/x.svg"
[ "${err%/x.svg\': No such file or directory}" != "$err" ] ||
    fail "a long path (plot): the message does not end with its reason: $err"
clean

# ---- SIGINT and SIGTERM during a big write ---------------------------------------
# 1600 x 1600: a 30 MB PFM and a PNG, about a second. Killed as
# soon as a temporary exists (the write has begun), and after fixed delays
# (during the render, during the writes, after the end): the exit status is
# the signal's, no temporary stays, and either neither file exists or both
# are whole.
pfm_bytes=$((1600 * 1600 * 12 + $(printf 'PF\n1600 1600\n-1.0\n' | wc -c)))
kill_at() { # SIGNAL MOMENT
    local sig=$1 moment=$2
    # (a shell starts background jobs with SIGINT ignored, which glint keeps)
    env --default-signal=INT "$glint" render sphere --size 1600x1600 -j 2 -o big.png \
        --pfm big.pfm 2>"$tmp/sigerr" &
    local pid=$!
    if [ "$moment" = tmp ]; then
        # A temporary with bytes in it: glint also makes (and removes at
        # once) an empty one per output before it renders, to check that it
        # can. Polled without a pause (builtins only: no process per look),
        # as the writes take a few milliseconds; until then, glint's end,
        # or 20 s.
        local deadline=$((SECONDS + 20)) seen=0 f
        shopt -s nullglob
        while [ "$seen" = 0 ] && kill -0 "$pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do
            for f in .big.*.tmp; do [ -s "$f" ] && seen=1; done
        done
        shopt -u nullglob
        [ "$seen" = 1 ] || fail "$sig: no temporary seen during the write"
    else
        sleep "$moment"
    fi
    kill -"$sig" "$pid" 2>/dev/null
    wait "$pid"
    local status=$? want=$((128 + $(kill -l "$sig")))
    [ "$status" -eq "$want" ] || [ "$status" -eq 0 -a "$moment" != tmp ] ||
        fail "$sig at $moment: exit $status, want $want"
    local files
    files=$(left)
    case $files in
    "") [ "$status" -ne 0 ] || fail "$sig at $moment: exit 0 and no files" ;;
    "big.pfm big.png ")
        [ "$(stat -c %s big.pfm)" -eq "$pfm_bytes" ] || fail "$sig at $moment: a partial PFM"
        [ "$(tail -c 12 big.png | od -An -c | tr -d ' \n')" = '\0\0\0\0IEND256B`202' ] ||
            fail "$sig at $moment: a partial PNG" ;;
    *) fail "$sig at $moment: left $files" ;;
    esac
    clean
}
for sig in INT TERM; do
    kill_at "$sig" tmp
    for moment in 0.05 0.8; do kill_at "$sig" "$moment"; done
done

# ---- values that used to overflow ------------------------------------------------
# any finite nonzero direction is a direction: the same image as its unit
# vector's (the parser divides by the largest component first)
same_image() { # DESCRIPTION ARGS-A -- ARGS-B
    local what=$1
    shift
    local a=() b=()
    while [ "$1" != -- ]; do a+=("$1"); shift; done
    shift
    b=("$@")
    run render sphere --size 48x36 "${a[@]}" -o a.png
    [ "$rc" -eq 0 ] || fail "$what: exit $rc: $err"
    run render sphere --size 48x36 "${b[@]}" -o b.png
    [ "$rc" -eq 0 ] || fail "$what: exit $rc: $err"
    cmp -s a.png b.png || fail "$what: the images differ"
    clean
}
same_image "dir:1e300,1e300,1e300" --light dir:1e300,1e300,1e300 -- --light dir:1,1,1
same_image "dir:1e-320,0,0" --light dir:1e-320,0,0 -- --light dir:1,0,0
same_image "dir:-1.7e308,0,1.7e308" --light dir:-1.7e308,0,1.7e308 -- --light dir:-1,0,1
# an azimuth of any size: the one fmod reduces it to (computed here)
az=$(python3 -c 'import math; print(repr(math.fmod(1e308, 360.0)))')
same_image "azimuth 1e308" --camera 1e308,20,3 -- --camera "$az",20,3
# and the image of a lit sphere is not the background alone
run render sphere --size 48x36 --light dir:1e300,1e300,1e300 -o lit.png --pfm lit.pfm
python3 - lit.pfm <<'EOF' || fail "dir:1e300: the sphere is not lit"
import struct, sys
data = open(sys.argv[1], 'rb').read()
body = data[len(b'PF\n48 36\n-1.0\n'):]
v = struct.unpack('<%df' % (len(body) // 4), body)
sys.exit(0 if max(v) > 0.2 else 1)
EOF
clean

expect_error 2 "--light dir:0,0,0: a direction of length 0" render sphere --light dir:0,0,0 -o x.png
expect_error 2 "--light point:1e308,0,0: each coordinate must be within" \
    render sphere --light point:1e308,0,0 -o x.png
expect_error 2 "--light dir:1,1,1:1e308,1,1: each colour component must be from 0 to 10000" \
    render sphere --light dir:1,1,1:1e308,1,1 -o x.png
expect_error 2 "--light dir:1,1,1:1,1,1:1e308: the intensity must be > 0 and at most" \
    render sphere --light dir:1,1,1:1,1,1:1e308 -o x.png
expect_error 2 "--light dir:1,1,1:1,x,1: the colour '1,x,1' is not 3 finite numbers" \
    render sphere --light dir:1,1,1:1,x,1 -o x.png
expect_error 2 "--diffuse 1e308,1,1: each colour component must be from 0 to 10000" \
    render sphere --diffuse 1e308,1,1 -o x.png
expect_error 2 "--specular 1,1,20000: each colour component must be from 0 to 10000" \
    render sphere --specular 1,1,20000 -o x.png
expect_error 2 "--camera 0,0,1e308: the distance must be at most 1e\+06" \
    render sphere --camera 0,0,1e308 -o x.png
expect_error 2 "--camera 0,91,3: the elevation must be from -90 to 90" \
    render sphere --camera 0,91,3 -o x.png
expect_error 2 "--fov 1e-300: must be from 0.01 to 179" render sphere --fov 1e-300 -o x.png
expect_error 2 "--fov 179.9999: must be from 0.01 to 179" render sphere --fov 179.9999 -o x.png
expect_error 2 "-n 1e308: exponent n = 1e\+308: too large" render sphere -n 1e308 -o x.png
expect_error 2 "--size 99999999999999999999x10: each side" \
    render sphere --size 99999999999999999999x10 -o x.png
expect_error 2 "--threads 1e308: threads must be a whole number" \
    render sphere --threads 1e308 -o x.png
expect_error 2 "--ssaa 1e308: a whole number from 1 to 8" render sphere --ssaa 1e308 -o x.png

# the largest values allowed together: every pixel of the PFM finite
run render sphere --size 32x24 --diffuse 10000,10000,10000 --specular 10000,10000,10000 \
    --light dir:1,1,1:10000,10000,10000:1e6 --light point:1e150,1e150,1e150:10000,10000,10000:1e6 \
    -o max.png --pfm max.pfm
[ "$rc" -eq 0 ] || fail "the largest values: exit $rc: $err"
python3 - max.pfm <<'EOF' || fail "the largest values: a pixel that is not finite"
import math, struct, sys
data = open(sys.argv[1], 'rb').read()
body = data[len(b'PF\n32 24\n-1.0\n'):]
v = struct.unpack('<%df' % (len(body) // 4), body)
sys.exit(0 if all(math.isfinite(x) for x in v) and max(v) > 1e9 else 1)
EOF
clean

# plot: a range narrower than any nice step draws its two ends; sweeps
# refuse exponents outside the metrics' domain
run plot lobe --range 0:5e-324 -o narrow.svg
[ "$rc" -eq 0 ] && [ -s narrow.svg ] || fail "plot --range 0:5e-324: exit $rc: $err"
clean
expect_error 2 "-n 1e-300: exponent n = 1e-300: below 0.01" plot epi-error -n 1e-300 1e38 -o p.png
expect_error 2 "-n 1e\+38: exponent n = 1e\+38: above 1e\+09" plot energy -n 1 1e38 -o p.png

finish "outputs cli"
