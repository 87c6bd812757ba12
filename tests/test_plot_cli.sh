#!/usr/bin/env bash
# 'glint plot' as a user runs it: the figure list, files of each format at
# the size asked for, and every wrong input with its exit status, its
# message and no file left behind.
#   test_plot_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
work_folder # where the figures go; after every expect_error, no file made

# expect_written FILE ARGS...: exit 0, stdout and stderr empty, FILE there
# and nothing else
expect_written() {
    local file=$1
    shift
    run "$@"
    [ "$rc" -eq 0 ] || fail "glint $*: exit $rc (stderr: $err)"
    [ -z "$out" ] || fail "glint $*: stdout should be empty, got '$out'"
    [ -z "$err" ] || fail "glint $*: stderr should be empty, got '$err'"
    [ "$(left)" = "$file " ] || fail "glint $*: folder holds '$(left)', want '$file'"
}

# png_size FILE: "W H" from the IHDR chunk
png_size() {
    od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%d %d\n", $1*16777216 + $2*65536 + $3*256 + $4, $5*16777216 + $6*65536 + $7*256 + $8 }'
}

figures="lobe approx epi-error compare error-angle polar energy fixed-error"

# ---- the list -------------------------------------------------------------------
run plot --list
[ "$rc" -eq 0 ] || fail "plot --list: exit $rc"
[ -z "$err" ] || fail "plot --list: stderr '$err'"
[ "$(awk '{ print $1 }' <<<"$out" | tr '\n' ' ')" = "$figures " ] ||
    fail "plot --list names: $(awk '{ print $1 }' <<<"$out" | tr '\n' ' ')"
for row in "lobe Fig. 2" "approx Fig. 3" "epi-error Fig. 4" "compare Fig. 5" "error-angle -" \
    "polar -" "energy -" "fixed-error -"; do
    name=${row%% *} paper=${row#* }
    grep -qE "^$name +$paper +[a-z]" <<<"$out" || fail "plot --list: no row '$name $paper summary'"
done
[ -z "$(left)" ] || fail "plot --list wrote files: $(left)"

# ---- files ----------------------------------------------------------------------
for f in $figures; do
    expect_written "$f.png" plot "$f" --size 200x150
    [ "$(png_size "$f.png")" = "200 150" ] || fail "plot $f: PNG size $(png_size "$f.png")"
    rm -f "$f.png"
done
expect_written lobe.png plot lobe # the default name and size
[ "$(png_size lobe.png)" = "1200 800" ] || fail "plot lobe: default size $(png_size lobe.png)"
rm -f lobe.png
expect_written out.SVG plot polar -o out.SVG --size 301x203
head -c 5 out.SVG | grep -q '^<?xml' || fail "plot -o out.SVG: not XML"
if command -v xmllint >/dev/null; then
    xmllint --noout out.SVG || fail "plot -o out.SVG: xmllint rejects it"
else
    fail "xmllint is missing (scripts/deps.sh installs libxml2-utils)"
fi
rm -f out.SVG
expect_written e.pdf plot energy -o e.pdf -n 2 500
[ "$(head -c 5 e.pdf)" = "%PDF-" ] || fail "plot -o e.pdf: no PDF header"
rm -f e.pdf
mkdir sub
run plot compare -m schlick -m sg -n 50 --range 0:30 -o sub/c.png -v
[ "$rc" -eq 0 ] && [ -z "$out" ] && grep -q "wrote sub/c.png (1200x800)" <<<"$err" ||
    fail "plot -v: exit $rc, stdout '$out', stderr '$err'"
[ -f sub/c.png ] || fail "plot -o sub/c.png: no file"
rm -rf sub
# an existing file is replaced whole
echo old >lobe.png
expect_written lobe.png plot lobe --size 100x80
[ "$(png_size lobe.png)" = "100 80" ] || fail "plot lobe over an old file"
rm -f lobe.png

# ---- wrong input: exit 2 ----------------------------------------------------------
expect_error 2 "missing FIGURE" plot
expect_error 2 "unknown figure 'fig2' \\(valid: lobe, approx, epi-error, compare, error-angle, polar, energy, fixed-error\\)" plot fig2
expect_error 2 "unexpected argument 'approx'" plot lobe approx
expect_error 2 "--list takes no FIGURE" plot lobe --list
expect_error 2 "-m: unknown model 'blinn' \\(valid: phong, schlick, schlick-mod, sg, schlick2, ue4-mobile, lyon, kuijk-blake, schlick-mod-k, sg-a, pow-trunc\\)" plot compare -m blinn
expect_error 2 "-n 0: exponent n = 0" plot lobe -n 10 0
expect_error 2 "-n -5: exponent n = -5" plot lobe -n -5
expect_error 2 "-n nan: exponent n = nan" plot lobe -n nan
expect_error 2 "-n inf: exponent n = inf" plot compare -n inf
expect_error 2 "-n: 'ten' is not a number" plot lobe -n ten
expect_error 2 "compare draws one n \\(2 given\\)" plot compare -n 10 20
expect_error 2 "polar draws one n" plot polar -n 10 20
expect_error 2 "lobe draws at most 12" plot lobe -n 1 2 3 4 5 6 7 8 9 10 11 12 13
expect_error 2 "epi-error sweeps n .*two different values \\(got only 10\\)" plot epi-error -n 10
expect_error 2 "energy has no angle axis" plot energy --range 0:45
expect_error 2 "fixed-error: n = 5000: the integer forms take whole exponents from 1 to 4096" plot fixed-error -n 1 5000
expect_error 2 "fixed-error: sg has no integer form" plot fixed-error -m sg
for size in 10x10 63x800 800x63 16385x800 0x0; do
    expect_error 2 "--size $size: each side must be 64 to 16384 pixels" plot lobe --size $size
done
for size in 1200 1200x x800 12a0x800 1200x800x2 -1200x800 " 1200x800"; do
    expect_error 2 "--size $size: not WxH" plot lobe --size "$size"
done
for range in 50:20 0:100 -5:10 10:10 nan:20; do
    expect_error 2 "--range $range: the angles must satisfy 0 <= A < B <= 90" plot lobe --range $range
done
for range in 10 a:b 10:20:30 :20 10:; do
    expect_error 2 "--range $range: not A:B" plot lobe --range $range
done
expect_error 2 "'lobe.jpg': unknown extension '.jpg' \\(use .png, .svg or .pdf\\)" plot lobe -o lobe.jpg
expect_error 2 "'lobe': no file extension" plot lobe -o lobe
expect_error 2 "unknown option '--bogus'" plot lobe --bogus
expect_error 2 "option '-o' needs a value" plot lobe -o
expect_error 2 "-o: the file name is empty" plot lobe -o ""

# ---- failures: exit 1 ---------------------------------------------------------------
# a model that is inf or NaN somewhere in [0, 1] is refused by every figure,
# naming the first n and c: log(c) is -inf at c = 0, c / (n (1 - c)) inf at
# c = 1, sqrt(0.5 - c) NaN from the first 1/1024th past 0.5 (513 / 1024);
# the first n is the figure's first (lobe: 1, approx: 5, the others at one n)
first_past_half=$(awk 'BEGIN { printf "%.9g", 513 / 1024 }')
for row in "lobe 1" "approx 5" "compare 100" "error-angle 100" "polar 20" "epi-error 1" "energy 1"; do
    f=${row% *} n=${row#* }
    expect_error 1 "log\\(c\\): n = $n gives -inf at c = 0\$" plot "$f" -m 'log(c)'
    case $f in epi-error | energy) continue ;; esac # the metrics' own words
    expect_error 1 "c / \\(n \\(1 - c\\)\\): n = $n gives inf at c = 1\$" plot "$f" -m 'c / (n (1 - c))'
    expect_error 1 "sqrt\\(0.5 - c\\): n = $n gives NaN at c = $first_past_half\$" plot "$f" -m 'sqrt(0.5 - c)'
    # outside the angles drawn too: [0, 1] is what every command checks
    expect_error 1 "log\\(c\\): n = $n gives -inf at c = 0\$" plot "$f" -m schlick -m 'log(c)' --range 0:30
done
expect_error 1 "cannot write 'missing/lobe.png': No such file or directory" plot lobe -o missing/lobe.png
touch plain
run plot lobe -o plain/lobe.png
[ "$rc" -eq 1 ] && grep -q "cannot write 'plain/lobe.png': Not a directory" <<<"$err" ||
    fail "plot -o plain/lobe.png: exit $rc, stderr '$err'"
[ "$(left)" = "plain " ] || fail "plot -o plain/lobe.png left '$(left)'"
rm -f plain
mkdir taken.png
run plot lobe -o taken.png
[ "$rc" -eq 1 ] && grep -q "cannot write 'taken.png': Is a directory" <<<"$err" ||
    fail "plot -o taken.png (a folder): exit $rc, stderr '$err'"
[ "$(left)" = "taken.png " ] || fail "plot -o taken.png (a folder) left '$(left)'"
rmdir taken.png
if [ "$(id -u)" -ne 0 ]; then # root may write anywhere
    mkdir locked && chmod 555 locked
    run plot lobe -o locked/lobe.png
    [ "$rc" -eq 1 ] && grep -q "cannot write 'locked/lobe.png': Permission denied" <<<"$err" ||
        fail "plot -o locked/lobe.png: exit $rc, stderr '$err'"
    [ -z "$(ls -A locked)" ] || fail "plot -o locked/lobe.png left files"
    chmod 755 locked && rmdir locked
fi

# ---- help -----------------------------------------------------------------------------
run plot --help
[ "$rc" -eq 0 ] && grep -q "^usage: glint plot FIGURE" <<<"$out" || fail "plot --help: exit $rc"
for opt in --output --exponent --model --size --range --list --verbose --help; do
    grep -q -- "$opt" <<<"$out" || fail "plot --help does not mention $opt"
done
run help
grep -qE "^  plot " <<<"$out" || fail "glint help does not list plot"
[ -z "$(left)" ] || fail "help wrote files: $(left)"

finish "plot cli"
