#!/usr/bin/env bash
# A user's own lobe in every command: formulas, named formulas, --param,
# --models FILE and scaled:NAME give the same numbers, pixels and shaders as
# the table's rows they equal; every bad input is refused with its exit
# status, its message and, for a formula, a caret under the place.
#   test_formula_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
cd "$tmp" || exit 1

mod='c / (0.5 n (1 - c^2) + n - n c + c)'
kmod='kmod = c / (k n (1 - c^2) + n - n c + c)'

# ---- eval --------------------------------------------------------------------------
expect_out 0.473684211 eval -m 'c / (n - n c + c)' -n 10 --cos 0.9
expect_out "$("$glint" eval -m schlick -n 10 --cos 0.9)" eval -m 'c / (n - n c + c)' -n 10 --cos 0.9
expect_out 0.315789474 eval -m "mine = $mod" -n 10 --cos 0.9
expect_out 0.315789474 eval -m "$kmod" --param k=0.5 -n 10 --cos 0.9
expect_out 0.315789474 eval -m "$kmod ; k = 0.5" -n 10 --cos 0.9
expect_out 0.315789474 eval -m schlick-mod-k -n 10 --cos 0.9
# --param replaces a family's published value: k = 0 is Schlick's function
expect_out 0.473684211 eval -m schlick-mod-k --param k=0 -n 10 --cos 0.9
# scaled:NAME is NAME at s n
expect_out "$("$glint" eval -m schlick -n 25 --cos 0.9)" eval -m scaled:schlick --param s=2.5 -n 10 --cos 0.9
# the domain rules come before the formula
expect_out "$(printf '0\n1\nnan\n2')" eval -m '2 - c' -n 3 --cos -0.5 1.5 nan 0
expect_out "$(printf '0\n1')" eval -m '2 - c' -n 3 --f32 --cos -0.5 1.5
# every operator, as awk computes it
expect_out "$(awk 'BEGIN { c = 0.3; n = 7; printf "%.9g\n", (c < 0.5 ? exp(-n * (1 - c)) : 0) + sqrt(c) / (1 + n) - 0.25 * c^3 }')" \
    eval -m '(c < 0.5 ? exp(-n (1 - c)) : 0) + sqrt(c) / (1 + n) - 0.25 c^3' -n 7 --cos 0.3
# ?: is the loosest: its else takes all that follows
expect_out "$(awk 'BEGIN { c = 0.7; n = 7; printf "%.9g\n", 0 + sqrt(c) / (1 + n) }')" \
    eval -m 'c < 0.5 ? 1 : 0 + sqrt(c) / (1 + n)' -n 7 --cos 0.7

# ---- error: a formula's row is its table row's, to the printed digits ------------------
run error -m schlick-mod -n 100
row=$(grep '^schlick-mod ' <<<"$out" | sed 's/^schlick-mod *//')
run error -m "mine = $mod" -n 100
[ "$rc" -eq 0 ] || fail "error -m mine: exit $rc: $err"
[ "$(grep '^mine ' <<<"$out" | sed 's/^mine *//')" = "$row" ] || fail "error: mine is not schlick-mod's row: $out"
[ -z "$err" ] || fail "error -m mine: stderr $err"
run error -m 'c / (n - n c + c)' -n 10 --format csv
[ "$(sed -n 2p <<<"$out" | cut -d, -f1)" = "c / (n - n c + c)" ] || fail "an unnamed formula is named by its text: $out"
# not 1 at c = 1: measured, and said once
run error -m 'half = 0.5 c^n' -n 10 100
[ "$rc" -eq 0 ] || fail "error on a scaled peak: exit $rc: $err"
[ "$(grep -c 'note: half is 0.5 at c = 1 for n = 10, not 1' <<<"$err")" -eq 1 ] || fail "the peak note: '$err'"
[ "$(grep -c note <<<"$err")" -eq 1 ] || fail "the peak note more than once: '$err'"
# not finite: exit 1, the model, n and c named, no table
expect_error 1 "c / \(n \(1 - c\)\): n = 10 gives inf at c = 1" error -m 'c / (n (1 - c))' -n 10
expect_error 1 "bad: n = 5 gives NaN at c = 0" error -m 'bad = c / c' -n 5

# ---- fit --------------------------------------------------------------------------
run fit -m "$kmod" --param k=0.5 -n 100 --format csv
[ "$rc" -eq 0 ] || fail "fit kmod: exit $rc: $err"
typed=$(sed -n 2p <<<"$out" | cut -d, -f2-)
run fit -f schlick-mod-k -n 100 --format csv
[ "$(sed -n 2p <<<"$out" | cut -d, -f2-)" = "$typed" ] || fail "fit: kmod $typed, schlick-mod-k $(sed -n 2p <<<"$out")"
run fit -m "$kmod" --param k=0.5 -n 100
grep -qE '^kmod +100 +max_abs +0\.437 ' <<<"$out" || fail "fit kmod: k = 0.437: $out"
# two parameters at once; one of two with --fit
run fit -m 'two = exp(-(s n + a) (1 - c)) ; s = 1, a = 0.775' -n 50 --metric rms --format csv
[ "$(head -1 <<<"$out")" = "model,n,metric,s,a,value,published_s,published_a,published_value,at_bound" ] ||
    fail "fit of two: header $(head -1 <<<"$out")"
IFS=, read -r _ _ _ s a value _ _ pv _ <<<"$(sed -n 2p <<<"$out")"
awk -v v="$value" -v p="$pv" 'BEGIN { exit !(v + 0 <= p + 0) }' || fail "fit of two: $value above the start's $pv"
two=$out
run fit -m 'two = exp(-(s n + a) (1 - c))' --param s=1 --param a=0.775 -n 50 --metric rms --format csv
[ "$out" = "$two" ] || fail "fit of two with --param: $out, with '; ...': $two"
run fit -m pow-trunc --fit a -n 100 --format csv
[ "$(head -1 <<<"$out" | cut -d, -f4)" = a ] || fail "fit --fit a: $(head -1 <<<"$out")"
[ "$(sed -n 2p <<<"$out" | cut -d, -f6)" = 25 ] || fail "fit --fit a: Lyon's a = n / 4 is 25 at n = 100"
expect_error 2 "--fit z: pow-trunc has no parameter 'z'" fit -m pow-trunc --fit z -n 100
expect_error 2 "--fit k: given twice" fit -m "$kmod ; k = 0.5" --fit k --fit k -n 100
# never worse than the start: cos^n itself comes back as it is (0 exactly)
for spec in 'x = c^(k n) ; k = 1' 'x = c^n + k ; k = 0'; do
    run fit -m "$spec" -n 10 --format csv
    IFS=, read -r _ _ _ k value pk pv _ <<<"$(sed -n 2p <<<"$out")"
    [ "$rc" -eq 0 ] && [ "$k" = "$pk" ] && [ "$value" = 0 ] && [ "$pv" = 0 ] ||
        fail "fit of $spec: k = $k, value $value; the start k = $pk gives $pv"
done
run fit -m pow-trunc -n 10 --metric tail_max --format csv
[ "$(sed -n 2p <<<"$out")" = "pow-trunc,10,tail_max,4,2.5,0,4,2.5,0,0" ] ||
    fail "fit of two from an exact start (pow-trunc's tail is 0 below c = 0.6): $out"
# exp(k (c - 1)) from k = 1, where extent_deg is flat at 90, to cos^10's
# extent at k = ln 255 / (1 - 255^-0.1)
run fit -m 'div = exp(k (c - 1)) ; k = 1' -n 10 --metric extent_deg --format csv
IFS=, read -r _ _ _ k value _ _ _ <<<"$(sed -n 2p <<<"$out")"
near "$k" "$(awk 'BEGIN { printf "%.17g", log(255) / (1 - 255 ^ -0.1) }')" 1e-6 ||
    fail "fit from a flat start: k = $k ($err)"
ext=$(awk 'BEGIN { c = 255 ^ -0.1; printf "%.17g", atan2(sqrt(1 - c * c), c) * 45 / atan2(1, 1) }')
near "$value" "$ext" 1e-6 ||
    fail "fit from a flat start: extent $value"
# flat and exact (0): the answer, with a note
run fit -m 'flat = c^n + 0 * k ; k = 3' -n 10 --format csv
[ "$rc" -eq 0 ] && [ "$(sed -n 2p <<<"$out")" = "flat,10,max_abs,3,0,3,0,0" ] ||
    fail "fit of a flat exact start: exit $rc: $out"
grep -q "note: max_abs at n = 10 is flat around k = 3, and 0 there" <<<"$err" ||
    fail "fit of a flat exact start: no note: $err"
expect_error 1 "c / \(k n \(1 - c\)\): n = 10 gives inf at c = 1" fit -m 'c / (k n (1 - c))' --param k=1 -n 10

# ---- render and compare ---------------------------------------------------------------
run render sphere -m 'c^n' -n 50 --size 97x71 -o typed.png
[ "$rc" -eq 0 ] || fail "render -m c^n: exit $rc: $err"
run render sphere -m phong -n 50 --size 97x71 -o phong.png
cmp -s typed.png phong.png || fail "render: c^n is not phong's image"
run compare teapot -m "mine = $mod" -m schlick -n 50 --size 81x61 -o sheet.png --format csv
[ "$rc" -eq 0 ] || fail "compare -m mine: exit $rc: $err"
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' ' ')" = "phong mine schlick " ] || fail "compare rows: $out"
mine_row=$(grep '^mine,' <<<"$out" | cut -d, -f2-)
run compare teapot -m schlick-mod -n 50 --size 81x61 -o sheet2.png --format csv
[ "$mine_row" = "$(grep '^schlick-mod,' <<<"$out" | cut -d, -f2-)" ] ||
    fail "compare: mine ($mine_row) is not schlick-mod's row: $out"
[ -s sheet.png ] || fail "compare wrote no sheet"
# a lobe that is not finite is refused, not shaded black
expect_error 1 "log\(c - 2\): n = 50 gives NaN at c = 0" render sphere -m 'log(c - 2)' --size 64x48 -o nan.png
[ -e nan.png ] && fail "a refused render left its file"
expect_error 1 "n = 50 gives inf at c = 1" compare sphere -m 'c / (n (1 - c))' --size 64x48 -o inf.png
[ -e inf.png ] && fail "a refused compare left its sheet"
# finite in f64 (c 1e300 1e-300 is c: 0 at c = 0, in double) but not in f32
# (1e300 is inf as a float, inf 0 is NaN): the message says which form fails
expect_out 0 eval -m 'c * 1e300 * 1e-300' -n 50 --cos 0
expect_error 1 "c \* 1e300 \* 1e-300: n = 50: its f32 form gives NaN at c = 0 \(f64 gives 0\)" \
    render sphere -m 'c * 1e300 * 1e-300' --size 64x48 -o f32.png
[ -e f32.png ] && fail "a refused render left its file"

# ---- plot ------------------------------------------------------------------------------
run plot compare -n 50 -m schlick -m "mine = $mod" -o x.svg
[ "$rc" -eq 0 ] || fail "plot -m mine: exit $rc: $err"
xmllint --noout x.svg 2>/dev/null || fail "plot -m mine: not SVG"
for fig in lobe approx epi-error error-angle polar energy; do
    run plot "$fig" -m "mine = $mod" -o "$fig.png"
    [ "$rc" -eq 0 ] && [ -s "$fig.png" ] || fail "plot $fig -m mine: exit $rc: $err"
done
expect_error 1 "n = .* gives inf at c = 1" plot epi-error -m 'c / (n (1 - c))' -o bad.png
[ -e bad.png ] && fail "a failed plot left its file"

# ---- models ------------------------------------------------------------------------------
run models -m "mine = $mod" --format csv
[ "$(sed -n 2p <<<"$out" | cut -d, -f1-2)" = "mine,formula" ] || fail "models -m mine: $out"
# its operations as typed, counted by hand: c^2, (0.5 n)(...), n c; 1 - c^2, + n, - n c, + c; /
[ "$(sed -n 2p <<<"$out" | cut -d, -f5-8)" = "3,4,1,0" ] || fail "models -m mine: its operation count: $out"
# --errors measures the formula now: c^n typed is powf per element, as phong
run models --errors -m 'c^n' --sample 257 --format csv
a=$(sed -n 2p <<<"$out" | cut -d, -f2-6)
run models --errors -m phong --sample 257 --format csv
[ "$(sed -n 2p <<<"$out" | cut -d, -f2-6)" = "$a" ] || fail "models --errors: c^n $a, phong $(sed -n 2p <<<"$out")"
run models --errors -m c --sample 1031 --format csv
[ "$(sed -n 2p <<<"$out" | cut -d, -f2)" = 0 ] || fail "models --errors: the identity is exact: $out"
expect_error 2 "--sample measures" models --sample 4
expect_error 1 "n = 1 gives inf in f32 and inf in f64 at c = 1" models --errors -m 'c / (n (1 - c))' --sample 100001

# ---- shader ------------------------------------------------------------------------------
run shader -m "mine = c / (n - n c + c)"
grep -q 'float glint_mine(float c, float n)' <<<"$out" || fail "shader -m mine: $out"

# ---- report ------------------------------------------------------------------------------
run report -m "mine = $mod" -o rep
[ "$rc" -eq 0 ] || fail "report -m mine: exit $rc: $err"
grep -q '^mine,100,' rep/metrics.csv || fail "report: mine in metrics.csv"
[ "$(grep -c '<h3>mine</h3>' rep/index.html)" -eq 1 ] || fail "report: no verdict on mine"
grep -q 'mine against the paper' rep/index.html || fail "report: mine against the modification"
grep -q "mine against Schlick" rep/index.html || fail "report: mine against Schlick's function"
grep -q '^mine,' rep/compare-teapot-n50.csv || fail "report: mine in the renders"
expect_error 1 "n = 1 gives inf at c = 1" report -m 'c / (n (1 - c))' -o rep2
[ -e rep2/index.html ] && fail "a failed report wrote its page"

# ---- --models FILE ----------------------------------------------------------------------
cat >lib.txt <<'EOF'
# my candidates
mine = c / (0.5 n (1 - c^2) + n - n c + c)   # the paper's, typed
kmod = c / (k n (1 - c^2) + n - n c + c) ; k = 0.5

trunc = max(0, 1 - a (1 - c))^m ; m = 8, a = n / m
EOF
expect_out 0.315789474 eval --models lib.txt -m mine -n 10 --cos 0.9
expect_out 0.315789474 eval --models lib.txt -m kmod -n 10 --cos 0.9
expect_out 0.473684211 eval --models lib.txt -m kmod --param k=0 -n 10 --cos 0.9
run error --models lib.txt -m mine -m trunc -n 100 --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' ' ')" = "mine trunc " ] || fail "error --models: $out"
run models --models lib.txt --format csv
[ "$(tail -n +2 <<<"$out" | cut -d, -f1 | tr '\n' ' ')" = "mine kmod trunc " ] || fail "models --models: $out"
expect_out "$("$glint" eval -m schlick-mod -n 20 --cos 0.9)" eval --models lib.txt -m scaled:mine --param s=2 -n 10 --cos 0.9
printf 'a = c\nb = c / (n - \n' >bad.txt
expect_error 1 "^glint eval: --models bad.txt:2: formula 'b = c / \(n -': expected a number.* at position 12" eval --models bad.txt -m a -n 1 --cos 1
grep -q "^              ^$" "$tmp/err" || fail "--models: no caret under the place: $(cat "$tmp/err")"
printf 'schlick = c\n' >taken.txt
expect_error 1 "taken.txt:1: the name is taken by a model of the table" eval --models taken.txt -m schlick -n 1 --cos 1
printf 'x = c\nx = c^2\n' >twice.txt
expect_error 1 "twice.txt:2: 'x' is defined twice" eval --models twice.txt -m x -n 1 --cos 1
printf 'scaled:sg\n' >scaledline.txt
expect_error 1 "scaledline.txt:1: a model in a file needs a name: NAME = FORMULA" eval --models scaledline.txt -m sg -n 1 --cos 1
printf 'c^2\n' >unnamed.txt
expect_error 1 "unnamed.txt:1: a model in a file needs a name" eval --models unnamed.txt -m c -n 1 --cos 1
expect_error 1 "--models missing.txt: cannot read it" eval --models missing.txt -m c -n 1 --cos 1
# a long path keeps the line number (a message of a bounded size cut it off)
long=.
for i in 1 2 3 4 5 6 7 8; do long=$long/$(printf '%0200d' 0); done
mkdir -p "$long" && printf 'a = c\nb = c / (n - \n' >"$long/bad.txt"
expect_error 1 "/bad.txt:2: formula 'b = c / \(n -': expected a number" eval --models "$long/bad.txt" -m a -n 1 --cos 1
# only a regular file: a FIFO with no writer is refused at once, not waited on
mkfifo fifo.txt && mkdir folder.txt
timeout 10 "$glint" eval --models fifo.txt -m a -n 1 --cos 1 >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] || fail "--models FIFO: exit $rc, want 1 (124: it waited for a writer)"
grep -q -- "--models fifo.txt: cannot read it: not a regular file" "$tmp/err" || fail "--models FIFO: $(cat "$tmp/err")"
expect_error 1 "--models folder.txt/: cannot read it: it is a folder" eval --models folder.txt/ -m a -n 1 --cos 1
printf 'a = c\0\n' >nul.txt
expect_error 1 "not a text file" eval --models nul.txt -m a -n 1 --cos 1
expect_error 2 "the name 'schlick' is taken by a model of the table" eval -m 'schlick = c^2' -n 1 --cos 1
# the integer forms' names are reserved too: -m lut256 means their table
expect_error 2 "the name 'lut256' is taken by the integer forms' lookup table" eval -m 'lut256 = c^2' -n 1 --cos 1
printf 'lut256 = c^2\n' >lut.txt
expect_error 1 "lut.txt:1: the name is taken by the integer forms' lookup table" error --models lut.txt -m schlick -n 10
expect_out 0.25 eval -m 'lut2560 = c^2' -n 1 --cos 0.5
# a --param whose name no parameter can have is reported as the --param's
expect_error 2 "^glint eval: --param exp=1: 'exp' cannot name a parameter" eval -m 'x = c^k ; k = 1' --param exp=1 -n 2 --cos 0.5
# a file's control bytes are quoted escaped: an escape sequence would colour the
# terminal, a lone CR send the cursor back over the message (. for a quote below)
printf 'x = \033[31mc\n' >esc.txt
expect_error 1 'esc.txt:1: formula .x = \\x1b\[31mc.: unexpected byte 0x1b at position 4' \
    eval --models esc.txt -m x -n 1 --cos 1
[[ $err != *$'\033'* ]] || fail "--models: an ESC byte reached stderr: $(od -c <<<"$err" | head -3)"
printf 'x = c\rboo\n' >cr.txt
expect_error 1 'cr.txt:1: formula .x = c\\rboo.: unknown name .boo.' eval --models cr.txt -m x -n 1 --cos 1
[[ $err != *$'\r'* ]] || fail "--models: a CR reached stderr: $(od -c <<<"$err" | head -3)"
grep -q "^  x = c boo$" <<<"$err" || fail "--models: the caret line has the CR as a space: $err"
printf 'x = c\302\233\n' >c1.txt
expect_error 1 'c1.txt:1: formula .x = c\\u009b.' eval --models c1.txt -m x -n 1 --cos 1
[[ $err != *$'\302\233'* ]] || fail "--models: a C1 control reached stderr: $(od -c <<<"$err" | head -3)"
expect_error 2 '-m: formula .c\\tc\\x07.: unexpected byte 0x07: .* at position 3' eval -m $'c\tc\a' -n 1 --cos 1
[[ $err != *$'\a'* ]] || fail "-m: a BEL reached stderr"
# a UTF-8 byte-order mark opens the file; anywhere else it is a stray byte
printf '\357\273\277mine = %s\nkmod = 2 c\n' "$mod" >bom.txt
expect_out 0.315789474 eval --models bom.txt -m mine -n 10 --cos 0.9
printf 'a = c\n\357\273\277b = c\n' >bom2.txt
expect_error 1 "bom2.txt:2: formula '.*': unexpected byte 0xef at position 0" eval --models bom2.txt -m a -n 1 --cos 1

# ---- bad input on the command line ------------------------------------------------------
# two -m of one name: refused in every command that takes several, naming
# both (one row would show one of the two models, silently)
for cmd in "error -n 10" "compare -n 10 -o dup.png" "report -o dup" "plot compare -o dup.svg" \
    "bench --quick --only lobe" "models"; do
    # shellcheck disable=SC2086
    expect_error 2 "-m 'm = c\^2' and -m 'm = c\^\(n\)' both give the model 'm'" $cmd -m 'm = c^2' -m 'm = c^(n)'
done
expect_error 2 "-m 'schlick' and -m 'schlick' both give the model 'schlick'" error -n 10 -m schlick -m schlick
[ ! -e dup.png ] && [ ! -e dup ] && [ ! -e dup.svg ] || fail "a refused -m pair wrote a file"
run eval -m 'c / (n - ' -n 10 --cos 0.5
[ "$rc" -eq 2 ] || fail "a formula that does not parse: exit $rc"
[ -z "$out" ] || fail "a formula that does not parse: stdout '$out'"
want="glint eval: -m: formula 'c / (n - ': expected a number, a name, a function or '(' at position 9
  c / (n - 
           ^"
[ "$err" = "$want" ] || fail "the caret message: '$err'"
run eval -m "$kmod" -n 10 --cos 0.5
[ "$rc" -eq 2 ] || fail "a parameter without a value: exit $rc"
grep -q "unknown name 'k': not c, n, pi or a parameter with a value at position 12" <<<"$err" ||
    fail "a parameter without a value: $err"
grep -q -- "--param NAME=V" <<<"$err" || fail "no hint for --param: $err"
expect_error 2 "--param k: expected NAME=VALUE .*parameter 'k' has no value" eval -m "$kmod" --param k -n 10 --cos 0.5
expect_error 2 "--param k=: parameter 'k' has no value" eval -m "$kmod" --param k= -n 10 --cos 0.5
expect_error 2 "--param k=x: 'x' is not a number" eval -m "$kmod" --param k=x -n 10 --cos 0.5
expect_error 2 "--param k=inf: the value must be finite" eval -m "$kmod" --param k=inf -n 10 --cos 0.5
# a value is a number as -n takes one: no blanks, decimal, within a double's range
for v in 'k= 0.5' 'k=0.5 ' ' k=0.5' 'k =0.5'; do
    expect_error 2 "--param '$v': expected NAME=VALUE without blanks" eval -m "$kmod" --param "$v" -n 10 --cos 0.5
done
expect_error 2 "--param k=0x1: '0x1' is not a number" eval -m "$kmod" --param k=0x1 -n 10 --cos 0.5
expect_error 2 "--param k=1e-400: '1e-400' is too small" eval -m "$kmod" --param k=1e-400 -n 10 --cos 0.5
expect_out 0.315789474 eval -m "$kmod" --param k=+.5 -n 10 --cos 0.9
# one value a parameter, as one -n: the second is refused, not the last taken
expect_error 2 "--param k=0.5: k was given already \(--param k=1\)" \
    eval -m "$kmod" --param k=1 --param k=0.5 -n 10 --cos 0.9
expect_error 2 "--param q=1: no model here has a parameter 'q'" eval -m "$kmod" --param k=1 --param q=1 -n 10 --cos 0.5
expect_error 2 "the formula does not use c" eval -m 'n + 1' -n 10 --cos 0.5
expect_error 2 "unknown function 'foo'" eval -m 'foo(c)' -n 10 --cos 0.5
expect_error 2 "unknown model 'blinn'" eval -m 'blinn' -n 10 --cos 0.5
expect_error 2 "nested too deeply" eval -m "$(printf '(%.0s' {1..70})c$(printf ')%.0s' {1..70})" -n 10 --cos 0.5
expect_error 2 "too long: more than 512 nodes" eval -m "c$(printf '+c%.0s' {1..300})" -n 10 --cos 0.5
expect_error 2 "the text is too long" eval -m "c$(printf ' %.0s' {1..5000})" -n 10 --cos 0.5
expect_error 2 "eval takes one model" eval -m c -m 'c^2' -n 10 --cos 0.5
expect_error 2 "the parameter 'z' is defined but not used" eval -m 'c ; z = 1' -n 10 --cos 0.5
expect_error 2 "-m: the model is empty" eval -m '' -n 10 --cos 0.5
# what would read as two numbers is refused with the place, not multiplied
run eval -m 'c*1.2.3' -n 10 --cos 0.5
want="glint eval: -m: formula 'c*1.2.3': malformed number '1.2.3': '.' after '1.2' at position 5
  c*1.2.3
       ^"
[ "$rc" -eq 2 ] && [ -z "$out" ] && [ "$err" = "$want" ] || fail "c*1.2.3: exit $rc, '$out', '$err'"
expect_error 2 "malformed number '1..2'.* at position 4" eval -m 'c*1..2' -n 10 --cos 0.5
expect_error 2 "malformed number '3.14.15'.* at position 6" eval -m 'c*3.14.15' -n 10 --cos 0.5
expect_error 2 "a number right after a number.* at position 4" eval -m 'c 2 3' -n 10 --cos 0.5
expect_error 2 "malformed number '0.5.1'.* at position 13" eval -m 'k c ; k = 0.5.1' -n 10 --cos 0.5
# a number that would read as 0 is refused as one that would read as inf is
expect_error 2 "the number '1e-999' is too small.* at position 2" eval -m 'c*1e-999' -n 10 --cos 0.5
expect_error 2 "the number '2e-324' is too small" eval -m 'c*2e-324' -n 10 --cos 0.5
expect_out "$(printf '%.9g' 1e-310)" eval -m 'c*1e-310' -n 10 --cos 1
expect_out "$(awk 'BEGIN { printf "%.9g\n", 0.5 * 2 * 3 }')" eval -m 'c 2 (3)' -n 10 --cos 0.5

# ---- the language's help ------------------------------------------------------------------
run help formula
[ "$rc" -eq 0 ] || fail "help formula: exit $rc"
for word in "juxtaposition" "clamp" "acos" "--param" "--models" "scaled:NAME" "512 nodes" \
    "1.2.3" "1e-999" "0x10" "k= 5" "is given once" "inf and nan"; do
    grep -q -- "$word" <<<"$out" || fail "help formula does not mention $word"
done
run help
grep -qE '^  formula ' <<<"$out" || fail "glint help does not list the formula topic"

finish "formula cli"
