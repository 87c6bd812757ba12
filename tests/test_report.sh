#!/usr/bin/env bash
# glint report as a user runs it: every file the page names exists, the
# paper's four figures come first, the page needs nothing from outside, and
# its verdict agrees with the metric table.
#   test_report.sh GLINT_BINARY [GLINT_WITHOUT_EXPLORER]
set -u
glint=$1
nopage=${2:-}
. "$(dirname "$0")/lib.sh"

dir="$tmp/out/report"
"$glint" report -o "$dir" >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[ "$rc" -eq 0 ] || fail "glint report: exit $rc: $(cat "$tmp/stderr")"
[ "$(cat "$tmp/stdout")" = "$dir/index.html" ] || fail "glint report stdout: $(cat "$tmp/stdout")"
page="$dir/index.html"
[ -s "$page" ] || { fail "no index.html"; exit 1; }

# Every link and image of the page is a file of the report.
refs=$(grep -oE '(href|src)="[^"]*"' "$page" | sed -E 's/^(href|src)="(.*)"$/\2/' | sort -u)
[ -n "$refs" ] || fail "the page references nothing"
for ref in $refs; do
    case "$ref" in
    *://* | //*) fail "the page fetches from outside: $ref" ;;
    \#*) ;;
    *) [ -s "$dir/$ref" ] || fail "index.html references '$ref', which is not in the report" ;;
    esac
done
grep -qi '<script' "$page" && fail "the page has a script"

# The explorer beside the report: the page glint explore writes, file for
# file, which index.html links to; from a glint built without it (this
# build's, or the test's glint without the page), a report that says why
# in its place and is complete otherwise.
no_explorer() { # GLINT REPORT_DIR
    local why
    "$1" explore -o "$tmp/no-explorer" >/dev/null 2>"$tmp/explore.err" && fail "$1 explore succeeded"
    [ ! -e "$2/explorer" ] || fail "a glint without the explorer wrote explorer/ into the report"
    why=$(sed 's/^glint explore: //; s/&/\&amp;/g' "$tmp/explore.err")
    grep -qF "<p id=\"explorer\">This report has no explorer (the interactive page of <code>glint explore</code>): $why.</p>" "$2/index.html" ||
        fail "$2/index.html does not say why it has no explorer ($why)"
    grep -q 'href="explorer/' "$2/index.html" && fail "$2/index.html links to an explorer it does not have"
}
if "$glint" explore -o "$tmp/explorer" >/dev/null 2>&1; then
    diff -r "$tmp/explorer" "$dir/explorer" >"$tmp/diff" || fail "the report's explorer differs from glint explore's: $(head -3 "$tmp/diff")"
    grep -q '<p id="explorer">.*<a href="explorer/index.html">the explorer</a>' "$page" || fail "index.html does not link to the explorer"
else
    no_explorer "$glint" "$dir"
fi
if [ -n "$nopage" ]; then
    "$nopage" report -o "$tmp/nopage" >"$tmp/stdout" 2>"$tmp/stderr" || fail "report without the explorer: exit $?: $(cat "$tmp/stderr")"
    [ "$(cat "$tmp/stdout")" = "$tmp/nopage/index.html" ] || fail "report without the explorer: stdout $(cat "$tmp/stdout")"
    cmp -s "$tmp/nopage/metrics.csv" "$dir/metrics.csv" || fail "report without the explorer: metrics.csv"
    no_explorer "$nopage" "$tmp/nopage"
    rm -rf "$tmp/nopage"
fi
grep -qiE '@import|url\(' "$page" && fail "the page's style loads something"

# The paper's Figs. 2-5, in that order, before anything else is shown.
order=$(grep -oE '<img src="fig-[a-z-]+\.png"' "$page" | sed -E 's/.*fig-([a-z-]+)\.png"/\1/' | head -4 | tr '\n' ' ')
[ "$order" = "lobe approx epi-error compare " ] || fail "first four figures: '$order'"
for k in 2 3 4 5; do
    grep -q "the paper's Fig. $k)" "$page" || fail "no caption for the paper's Fig. $k"
done
for f in lobe approx epi-error compare error-angle polar energy fixed-error; do
    for ext in png svg; do
        [ -s "$dir/fig-$f.$ext" ] || fail "missing fig-$f.$ext"
    done
done
head -c 8 "$dir/fig-lobe.png" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' || fail "fig-lobe.png is not a PNG"

# "In hardware": after the renders, its figure, a row per integer form
# with max LSB and max_abs at n = 10, 100, 1000, and findings that agree
# with the table and with bounds worked out here: correct rounding (0.5
# LSB) for the divide forms, at most 0.5 + 0.5 LSB (entry, then
# interpolation) for the 16-bit table, 8 + 0.5 + 0.5 for the 12-bit one;
# cos^1000 at c = 255/256 from awk.
hw=$(sed -n '/<h2 id="hardware">In hardware<\/h2>/,/<h2 id="files">/p' "$page")
[ -n "$hw" ] || fail "no section 'In hardware'"
[ "$(grep -oE '<h2 id="[a-z]+"' "$page" | tail -4 | tr '\n' ' ')" = '<h2 id="renders" <h2 id="hardware" <h2 id="gpu" <h2 id="files" ' ] ||
    fail "'In hardware' should follow the renders, 'On a GPU' it"
grep -q '<img src="fig-fixed-error.png"' <<<"$hw" || fail "'In hardware' lacks its figure"
rows=$(sed '/What each costs in gates/,$d' <<<"$hw" | grep -E '^<tr><td>' | sed -E 's|</td><td class="num">|,|g; s|^<tr><td>||; s|</td></tr>$||')
[ "$(cut -d, -f1 <<<"$rows" | tr '\n' '|')" = "schlick q16|schlick q16-newton|schlick-mod q16|schlick-mod q16-newton|schlick2 q16|schlick2 q16-newton|lyon (pow-trunc m=4)|lut256|lut256:12|" ] ||
    fail "'In hardware' table rows: $rows"
awk -F, '$1 ~ / q16$/ && !($2 == "0.50" && $3 == "0.50" && $4 == "0.50") { bad = 1 }
    $1 ~ /newton/ && !($2 > 0.5 && $2 < 1) { bad = 1 }
    $1 == "lut256" && !($2 <= 1 && $3 <= 1 && $4 <= 1) { bad = 1 }
    $1 == "lut256:12" && !($2 <= 9 && $3 <= 9 && $4 <= 9 && $2 > 1) { bad = 1 }
    END { exit bad }' <<<"$rows" || fail "'In hardware' table against the bounds: $rows"
lut=$(awk -F, '$1 == "lut256" { print $7 }' <<<"$rows")
smod=$(awk -F, '$1 == "schlick-mod q16" { print $7 }' <<<"$rows")
top=$(awk 'BEGIN { printf "%.4f", (255 / 256) ^ 1000 }')
grep -qF "At n = 1000 lut256's max_abs is $lut against schlick-mod's $smod" <<<"$hw" &&
    grep -qF "(where cos^1000 is already $top)" <<<"$hw" ||
    fail "'In hardware' finding at n = 1000 (lut256 $lut, schlick-mod $smod, cos^1000 $top): $(grep -F 'At n = 1000' <<<"$hw")"
best=$(awk -F, 'NR == 1 || $6 + 0 < v { v = $6 + 0; b = $1 } END { print b }' <<<"$rows")
grep -qF "Closest to cos^n at n = 100: $best," <<<"$hw" || fail "'In hardware': the closest at n = 100 should be $best"
grep -qF "are within 0.500 LSB of their formulas at every exponent measured: correctly rounded" <<<"$hw" ||
    fail "'In hardware': the divide forms' finding"

# "On a GPU", after "In hardware". Where glint gpu runs (the RADV driver is
# here): its figure and files, gpu.csv glint gpu's own columns of the same
# names, and the sentences worked out here from glint gpu's table and
# metrics.csv (max_abs at n = 50; phong's is 0): per target, the models
# cheaper than phong within 0.01; what schlick-mod saves in the whole
# program; the least and most the domain rules cost. Where it does not,
# the section says what glint gpu says is missing, and nothing else.
section=$(sed -n '/<h2 id="gpu">On a GPU<\/h2>/,/<h2 id="files">/p' "$page")
[ -n "$section" ] || fail "no section 'On a GPU'"
if "$glint" gpu --format csv >"$tmp/gpu.csv" 2>"$tmp/gpu.err"; then
    for f in gpu.csv gpu.md fig-gpu-cost.png fig-gpu-cost.svg; do
        [ -s "$dir/$f" ] || fail "'On a GPU': no $f"
    done
    head -c 8 "$dir/fig-gpu-cost.png" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' || fail "fig-gpu-cost.png is not a PNG"
    grep -q '<img src="fig-gpu-cost.png"' <<<"$section" || fail "'On a GPU' lacks its figure"
    grep -q '<th>inverse_throughput</th><th>relative_to_phong</th>' <<<"$section" || fail "'On a GPU' lacks its table"
    driver=$("$glint" gpu --format json -m sg --target navi21 --no-program | jq -r .driver)
    grep -qF "Driver: $driver.</p>" <<<"$section" || fail "'On a GPU' does not name the driver '$driver'"
    # glint gpu's table with its one quoted column (spirv_ext) blanked, and
    # cut to the report's columns
    sed -E 's/"[^"]*"/-/g' "$tmp/gpu.csv" >"$tmp/gpu-plain.csv"
    cut -d, -f1-5,12-14,16,19,20 "$tmp/gpu-plain.csv" | cmp -s - "$dir/gpu.csv" ||
        fail "gpu.csv is not glint gpu's columns: $(cut -d, -f1-5,12-14,16,19,20 "$tmp/gpu-plain.csv" | diff - "$dir/gpu.csv" | head -4)"
    head -1 "$dir/gpu.md" | grep -q '^| model | target | generation | valu | transcendental | inverse_throughput |' ||
        fail "gpu.md header: $(head -1 "$dir/gpu.md")"
    targets=$(awk -F, 'NR > 1 && !seen[$2]++ { printf "%s ", $2 }' "$tmp/gpu-plain.csv")
    [ "$targets" = "polaris10 vega10 navi10 navi21 gfx1100 " ] || fail "glint gpu's targets: $targets"
    for t in $targets; do
        want=$(awk -F, -v t="$t" 'NR == FNR { if ($2 == 50) err[$1] = $6; next }
            FNR > 1 && $2 == t { cost[$1] = $12; gen = $3; order[++k] = $1 }
            END { p = cost["phong"]; out = ""
                for (i = 1; i <= k; i++) { m = order[i]
                    if (m != "phong" && cost[m] < p && (m in err) && err[m] <= 0.01)
                        out = out (out == "" ? "" : ", ") sprintf("%s (%.4g)", m, cost[m]) }
                printf "<li>%s (%s), where phong costs %.4g cycles: %s</li>", t, gen, p,
                    out == "" ? "none (pow is the cheapest within the bound)." : out "." }' \
            "$dir/metrics.csv" "$tmp/gpu-plain.csv")
        grep -qF "$want" <<<"$section" || fail "'On a GPU' on $t: want '$want', got '$(grep -F "<li>$t (" <<<"$section" | head -1)'"
        want=$(awk -F, -v t="$t" '$2 == t && $1 == "phong" { pc = $12; pv = $19 }
            $2 == t && $1 == "schlick-mod" { mc = $12; mv = $19; gen = $3 }
            END { x = pv - mv
                printf "<li>%s (%s): schlick-mod costs %.2f times phong%ss inverse throughput (%.4g against %.4g cycles: %s); ",
                    t, gen, mc / pc, "\047", mc, pc, (mc < pc ? "cheaper" : (mc > pc ? "dearer" : "the same"))
                if (x > 0) printf "in the whole program, schlick-mod instead of pow saves %.4g of %.4g vector instructions.</li>", x, pv
                else if (x < 0) printf "in the whole program, schlick-mod instead of pow costs %.4g more vector instructions than pow%ss %.4g.</li>", -x, "\047", pv
                else printf "in the whole program, schlick-mod instead of pow saves none of pow%ss %.4g vector instructions.</li>", "\047", pv }' \
            "$tmp/gpu-plain.csv")
        grep -qF "$want" <<<"$section" || fail "'On a GPU', schlick-mod on $t: want '$want'"
    done
    want=$(awk -F, 'NR > 1 { v = $16 + 0
            if (!lo_set || v < lo) { lo = v; lm = $1; lt = $2; lo_set = 1 }
            if (!hi_set || v > hi) { hi = v; hm = $1; ht = $2; hi_set = 1 } }
        END { printf "cost from %.4g (%s on %s) to %.4g (%s on %s) vector instructions per evaluation over the %d models and 5 targets.", lo, lm, lt, hi, hm, ht, (NR - 1) / 5 }' \
        "$tmp/gpu-plain.csv")
    grep -qF "$want" <<<"$section" || fail "'On a GPU', the domain rules: want '$want'"
    # GLINT_VULKAN_DRIVER names the driver: the one found, or none
    icd=$(ls /usr/share/vulkan/icd.d/radeon_icd.*.json /etc/vulkan/icd.d/radeon_icd.*.json 2>/dev/null | head -1)
    if [ -n "$icd" ]; then
        GLINT_VULKAN_DRIVER=$icd "$glint" gpu -m sg --target navi21 --no-program --format csv >/dev/null 2>"$tmp/err" ||
            fail "glint gpu with GLINT_VULKAN_DRIVER=$icd: $(cat "$tmp/err")"
    fi
    GLINT_VULKAN_DRIVER= "$glint" gpu -m sg >"$tmp/gpu.out" 2>"$tmp/err"
    [ $? -eq 1 ] && [ ! -s "$tmp/gpu.out" ] && grep -qF "glint gpu: no RADV driver: GLINT_VULKAN_DRIVER is set and empty" "$tmp/err" ||
        fail "glint gpu with GLINT_VULKAN_DRIVER empty: $(cat "$tmp/err")"
else
    why=$(sed 's/^glint gpu: //; s/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g' "$tmp/gpu.err")
    grep -qF "<p id=\"gpu-missing\">This report has no measurement on a GPU: $why.</p>" <<<"$section" ||
        fail "'On a GPU' does not say why it has no numbers ($why): $section"
fi
# The driver hidden (GLINT_VULKAN_DRIVER names a file that is not there):
# the report succeeds, says so in its place, has no GPU figure or table,
# and is otherwise the same.
GLINT_VULKAN_DRIVER=$tmp/no-such-driver.json "$glint" gpu -m sg >/dev/null 2>"$tmp/gpu.err" &&
    fail "glint gpu with a missing GLINT_VULKAN_DRIVER file succeeded"
GLINT_VULKAN_DRIVER=$tmp/no-such-driver.json "$glint" report -o "$tmp/nogpu" >"$tmp/stdout" 2>"$tmp/stderr" ||
    fail "report without the GPU driver: exit $?: $(cat "$tmp/stderr")"
[ "$(cat "$tmp/stdout")" = "$tmp/nogpu/index.html" ] || fail "report without the GPU driver: stdout $(cat "$tmp/stdout")"
why=$(sed 's/^glint gpu: //; s/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g' "$tmp/gpu.err")
grep -qF "<h2 id=\"gpu\">On a GPU</h2>
<p id=\"gpu-missing\">This report has no measurement on a GPU: $why.</p>
<h2 id=\"files\">" "$tmp/nogpu/index.html" || fail "report without the GPU driver does not say why ($why)"
grep -qF "no-such-driver.json" <<<"$why" || fail "glint gpu without the driver: $why"
for f in gpu.csv gpu.md fig-gpu-cost.png fig-gpu-cost.svg; do
    [ -e "$tmp/nogpu/$f" ] && fail "report without the GPU driver wrote $f"
done
grep -q 'gpu-cost\|gpu\.csv' "$tmp/nogpu/index.html" && fail "report without the GPU driver links GPU files"
cmp -s "$tmp/nogpu/metrics.csv" "$dir/metrics.csv" || fail "report without the GPU driver: metrics.csv"
[ "$(ls "$tmp/nogpu" | grep -vc gpu)" = "$(ls "$dir" | grep -vc gpu)" ] || fail "report without the GPU driver: other files differ"
rm -rf "$tmp/nogpu"

# The rendered section: a compare sheet and its CSV for each scene and n.
for scene in teapot chart; do
    for n in 10 50 500; do
        grep -q "<img src=\"compare-$scene-n$n.png\"" "$page" || fail "no compare sheet of $scene at n = $n"
        [ "$(head -1 "$dir/compare-$scene-n$n.csv")" = "model,psnr_db,ssim,max_abs_diff,pct_pixels_off,highlight_area_ratio,flip_mean,flip_median" ] ||
            fail "compare-$scene-n$n.csv header"
        [ "$(sed -n 2p "$dir/compare-$scene-n$n.csv")" = "phong,inf,1,0,0,1,0,0" ] || fail "compare-$scene-n$n.csv: phong's row"
    done
done

# FLIP against n: the figure and its numbers. At each teapot sheet's n
# every model's flip_mean and flip_median are its table's, to the digit;
# phong (0 against itself) is not listed; every scene, model and n once.
# The chart's values are per sphere (test_study checks the pooling): no
# more than one n alike (0 where a model is exact, as schlick at n = 1).
flip="$dir/flip-n.csv"
for f in fig-flip-n.png fig-flip-n.svg flip-n.csv; do
    [ -s "$dir/$f" ] || fail "no $f"
done
grep -q '<img src="fig-flip-n.png"' "$page" || fail "the page does not show fig-flip-n"
[ "$(head -1 "$flip")" = "scene,model,n,flip_mean,flip_median" ] || fail "flip-n.csv header: $(head -1 "$flip")"
grep -q '^[^,]*,phong,' "$flip" && fail "flip-n.csv lists phong"
models=$(tail -n +3 "$dir/compare-teapot-n50.csv" | cut -d, -f1 | tr '\n' ' ')
[ "$(tail -n +2 "$flip" | wc -l)" -eq $((2 * $(wc -w <<<"$models") * 7)) ] ||
    fail "flip-n.csv: $(tail -n +2 "$flip" | wc -l) rows for 2 scenes, the models $models and 7 n"
[ "$(tail -n +2 "$flip" | cut -d, -f1,3 | sort -u | tr '\n' ' ')" = "chart,1 chart,10 chart,100 chart,1000 chart,5 chart,50 chart,500 teapot,1 teapot,10 teapot,100 teapot,1000 teapot,5 teapot,50 teapot,500 " ] ||
    fail "flip-n.csv: not n = 1, 5, 10, 50, 100, 500, 1000 a scene"
for m in $models; do
    [ "$(awk -F, -v m="$m" '$1 == "chart" && $2 == m { print $4 }' "$flip" | sort -u | wc -l)" -ge 6 ] ||
        fail "flip-n.csv: $m on the chart has the same value at three n or more"
done
for scene in teapot; do
    for n in 10 50 500; do
        for m in $models; do
            want=$(awk -F, -v m="$m" '$1 == m { print $7 "," $8 }' "$dir/compare-$scene-n$n.csv")
            got=$(awk -F, -v s="$scene" -v m="$m" -v n="$n" '$1 == s && $2 == m && $3 == n { print $4 "," $5 }' "$flip")
            [ -n "$want" ] && [ "$got" = "$want" ] ||
                fail "flip-n.csv: $m on the $scene at n = $n is '$got', its table's '$want'"
        done
    done
done
# Against glint render and glint diff run here on the sheets' settings:
# the teapot at a sheet's n and at ones the sheets lack.
check_flip() { # SCENE N MODEL RENDER_OPTIONS...
    local scene=$1 n=$2 m=$3
    shift 3
    "$glint" render "$scene" -m phong -n "$n" "$@" -o "$tmp/flip-ref.png" &&
        "$glint" render "$scene" -m "$m" -n "$n" "$@" -o "$tmp/flip-test.png" ||
        { fail "glint render $scene $m at n = $n"; return; }
    local want got
    want=$("$glint" diff "$tmp/flip-ref.png" "$tmp/flip-test.png" --format csv | awk -F, 'NR == 2 { print $4 }')
    got=$(awk -F, -v s="$scene" -v m="$m" -v n="$n" '$1 == s && $2 == m && $3 == n { print $4 }' "$flip")
    awk -v a="$want" -v b="$got" 'BEGIN { d = a - b; exit !(b != "" && d <= 1e-6 && d >= -1e-6) }' ||
        fail "flip-n.csv: $m on the $scene at n = $n is '$got'; glint diff on glint render's says $want"
}
check_flip teapot 50 schlick-mod --size 400x300 --ssaa 2
check_flip teapot 100 schlick --size 400x300 --ssaa 2
check_flip teapot 1 sg --size 400x300 --ssaa 2
# The FLIP verdict says, scene by scene, where the modification's mean is
# lower than Schlick's ("closer") and where not: each n it names, as the
# CSV has it; every n named once on the teapot.
for scene in teapot chart; do
    line=$(grep -E "<li id=\"flip-verdict-$scene\">" "$page") || { fail "no FLIP verdict on the $scene"; continue; }
    # "closer</span> at n = 5 (0.04380 against 0.06082), 10 (...); ..." -> "closer 5 10 ...", "not 2"
    for kind in closer not; do
        case $kind in
        closer) part=$(sed -n 's/.*class="better">closer<\/span>\([^;<]*\).*/\1/p' <<<"$line") ;;
        not) part=$(sed -n 's/.*class="worse">not closer<\/span>\([^;<]*\).*/\1/p' <<<"$line") ;;
        esac
        ns=$(sed 's/^ at n = //; s/([^)]*)//g; s/,/ /g; s/[.]$//' <<<"$part")
        for n in $ns; do
            [[ $n =~ ^[0-9]+$ ]] || { fail "the FLIP verdict on the $scene names n = '$n'"; continue; }
            rel=$(awk -F, -v s="$scene" -v n="$n" '$1 == s && $3 == n && $2 == "schlick-mod" { m = $4 }
                $1 == s && $3 == n && $2 == "schlick" { k = $4 } END { print (m < k) ? "closer" : "not" }' "$flip")
            [ "$rel" = "$kind" ] || fail "the FLIP verdict says $kind on the $scene at n = $n; flip-n.csv says $rel"
            named="${named:-} $scene:$n"
        done
    done
done
for scene in teapot chart; do
    [ "$(tr ' ' '\n' <<<"$named" | grep -c "^$scene:")" -eq 7 ] ||
        fail "the FLIP verdict on the $scene names $(tr ' ' '\n' <<<"$named" | grep -c "^$scene:") n, not 7"
done

# The tables: the same numbers glint error gives, in the documented columns.
"$glint" error --format csv >"$tmp/error.csv"
cmp -s "$tmp/error.csv" "$dir/metrics.csv" || fail "metrics.csv differs from 'glint error --format csv'"
head -1 "$dir/metrics.md" | grep -q '^| model | n | epi_max_rel |' || fail "metrics.md header: $(head -1 "$dir/metrics.md")"
[ "$(head -1 "$dir/fits.csv")" = "model,n,metric,param,value,published_param,published_value,at_bound" ] ||
    fail "fits.csv header: $(head -1 "$dir/fits.csv")"
[ "$(tail -n +2 "$dir/fits.csv" | cut -d, -f1 | uniq | tr '\n' ' ')" = \
    "schlick-mod-k sg-a pow-trunc scaled:schlick scaled:schlick-mod scaled:sg scaled:schlick2 " ] ||
    fail "fits.csv: the seven families: $(tail -n +2 "$dir/fits.csv" | cut -d, -f1 | uniq | tr '\n' ' ')"
# the fits are glint fit's, to the digit
"$glint" fit -m schlick-mod-k --format csv >"$tmp/fit.csv"
want=$(tail -n +2 "$tmp/fit.csv" | awk -F, '{ printf "%s,%s,%s,k=%s,%s,k=%s,%s,%s\n", $1, $2, $3, $4, $5, $6, $7, $8 }')
[ "$(grep '^schlick-mod-k,' "$dir/fits.csv")" = "$want" ] || fail "fits.csv schlick-mod-k rows differ from glint fit"
"$glint" fit -m pow-trunc --fit a -n 100 --format csv >"$tmp/fit.csv"
IFS=, read -r _ _ _ a value _ _ _ <<<"$(sed -n 2p "$tmp/fit.csv")"
grep -q "^pow-trunc,100,max_abs,a=$a,$value," "$dir/fits.csv" || fail "fits.csv pow-trunc at n = 100: want a=$a"


# The verdict on epi_max_rel, worked out here from metrics.csv: where the
# modification's error exceeds Schlick's.
worse=$(awk -F, '$1 == "schlick" { s[$2] = $3 } $1 == "schlick-mod" { m[$2] = $3; order[++k] = $2 }
    END { for (i = 1; i <= k; i++) if (m[order[i]] > s[order[i]]) c++; print (c == k) ? "every" : "some" }' "$dir/metrics.csv")
line=$(grep -E '<li><code>epi_max_rel</code>' "$page")
if [ "$worse" = every ]; then
    grep -q 'class="worse">worse</span> at every n in the table' <<<"$line" || fail "verdict on epi_max_rel: $line"
else
    grep -q 'class="better"' <<<"$line" || fail "verdict on epi_max_rel should name where it is better: $line"
fi
# Fig. 4's caption quotes the table's epicenter errors at n = 10, 100, 1000.
for n in 10 100 1000; do
    for m in schlick schlick-mod; do
        pct=$(awk -F, -v m="$m" -v n="$n" '$1 == m && $2 == n { printf "%.1f %%", 100 * $3 }' "$dir/metrics.csv")
        grep -A3 'id="fig-epi-error"' "$page" | grep -qF "$pct" || fail "Fig. 4 caption lacks $m's $pct at n = $n"
    done
done

# Running it again replaces the report whole: a file of an older report
# (a name the report no longer writes, a temporary left by a killed run)
# goes with it; the folder's permissions stay; nothing hidden is left.
: >"$dir/compare-old-n1.png"
: >"$dir/.index.html.12345-0000abcd.tmp"
chmod 750 "$dir"
"$glint" report -o "$dir" >/dev/null 2>&1 || fail "glint report into an existing report"
ls -A "$dir" | grep -q '\.tmp$' && fail "temporary files left in the report"
[ -e "$dir/compare-old-n1.png" ] && fail "a file of the old report is left in the new one"
[ "$(stat -c %a "$dir")" = 750 ] || fail "the report's folder lost its permissions: $(stat -c %a "$dir")"
[ -z "$(ls -A "$tmp/out" | grep -v '^report$')" ] || fail "left beside the report: $(ls -A "$tmp/out")"

# A report that fails halfway: a file size limit (a real EFBIG from write,
# SIGXFSZ ignored) lets the tables through and stops the first large
# figure. The old report stays exactly as it was, a new target is not
# created, and no temporary folder is left beside either.
( cd "$dir" && sha256sum -- * ) >"$tmp/before"
halfway() {
    (trap '' XFSZ; ulimit -f 150; exec "$glint" report -o "$1") >"$tmp/stdout" 2>"$tmp/stderr"
}
halfway "$dir"
rc=$?
[ "$rc" -eq 1 ] || fail "report that fails halfway: exit $rc, want 1"
grep -q "File too large" "$tmp/stderr" || fail "report that fails halfway: $(cat "$tmp/stderr")"
[ -s "$tmp/stdout" ] && fail "report that fails halfway printed on stdout"
( cd "$dir" && sha256sum -- * ) | cmp -s - "$tmp/before" || fail "report that fails halfway changed the old report"
[ -z "$(ls -A "$tmp/out" | grep -v '^report$')" ] || fail "a failed report left beside it: $(ls -A "$tmp/out")"
halfway "$tmp/out/fresh"
[ $? -eq 1 ] || fail "fresh report that fails halfway: want exit 1"
[ -e "$tmp/out/fresh" ] && fail "fresh report that fails halfway created its folder"
[ -z "$(ls -A "$tmp/out" | grep -v '^report$')" ] || fail "a failed report left: $(ls -A "$tmp/out")"

# What a user put into an earlier report, at any depth (a notes file or a
# folder of pictures in its explorer/), is never removed: the report
# refuses, names the file and leaves everything as it was.
if [ -d "$dir/explorer" ]; then
    for put in explorer/notes.txt explorer/pictures/one.png; do
        mkdir -p "$(dirname "$dir/$put")" && echo keep >"$dir/$put"
        ( cd "$dir" && find . -type f -exec sha256sum {} + | sort ) >"$tmp/before"
        "$glint" report -o "$dir" >"$tmp/stdout" 2>"$tmp/stderr"
        rc=$?
        [ "$rc" -eq 1 ] || fail "report over a report with $put in it: exit $rc, want 1"
        want="holds '${put%/one.png}', which is not a report's file"
        grep -qF "$want" "$tmp/stderr" || fail "report over a report with $put: $(cat "$tmp/stderr")"
        ( cd "$dir" && find . -type f -exec sha256sum {} + | sort ) | cmp -s - "$tmp/before" ||
            fail "report over a report with $put in it changed the folder"
        [ -z "$(ls -A "$tmp/out" | grep -v '^report$')" ] || fail "a refused report left: $(ls -A "$tmp/out")"
        rm -r "$dir/explorer/notes.txt" "$dir/explorer/pictures" 2>/dev/null
    done
fi

# Ctrl-\ (SIGQUIT) removes the hidden temporary folder as INT and TERM do;
# what a run killed outright (SIGKILL) leaves, the next run removes.
ulimit -c 0 # no core file from SIGQUIT
mkdir "$tmp/sig"
killed_report() { # SIGNAL: the exit status of a report killed once its temporary exists
    env --default-signal=QUIT "$glint" report -o "$tmp/sig/r" >/dev/null 2>&1 &
    local pid=$! deadline=$((SECONDS + 20)) f seen=0
    shopt -s nullglob
    while [ "$seen" = 0 ] && kill -0 "$pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do
        for f in "$tmp"/sig/.r.*.tmp/*; do seen=1; done
    done
    shopt -u nullglob
    kill -"$1" "$pid" 2>/dev/null
    wait "$pid"
}
killed_report QUIT
rc=$?
[ "$rc" -eq $((128 + $(kill -l QUIT))) ] || fail "report on SIGQUIT: exit $rc"
[ -z "$(ls -A "$tmp/sig")" ] || fail "report on SIGQUIT left: $(ls -A "$tmp/sig")"
killed_report KILL
[ -n "$(ls -A "$tmp/sig")" ] || fail "report on SIGKILL: no temporary left to test with"
"$glint" report -o "$tmp/sig/r" >/dev/null 2>"$tmp/stderr" || fail "report after SIGKILL: $(cat "$tmp/stderr")"
[ "$(ls -A "$tmp/sig")" = r ] || fail "the report after a killed one left: $(ls -A "$tmp/sig")"

# A folder that holds files that are not a report's is not replaced.
mkdir "$tmp/mine" && echo keep >"$tmp/mine/notes.txt"
"$glint" report -o "$tmp/mine" >"$tmp/stdout" 2>"$tmp/stderr"
[ $? -eq 1 ] || fail "report into a folder of other files: want exit 1"
grep -q "holds 'notes.txt', which is not a report's file" "$tmp/stderr" ||
    fail "report into a folder of other files: $(cat "$tmp/stderr")"
[ "$(ls -A "$tmp/mine")" = notes.txt ] && [ "$(cat "$tmp/mine/notes.txt")" = keep ] ||
    fail "report into a folder of other files touched it: $(ls -A "$tmp/mine")"
: >"$tmp/file"
"$glint" report -o "$tmp/file" >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[ "$rc" -eq 1 ] || fail "report into a file: exit $rc"
grep -q "is not a folder" "$tmp/stderr" || fail "report into a file: $(cat "$tmp/stderr")"
[ -s "$tmp/stdout" ] && fail "report into a file printed on stdout"
"$glint" report -o "" >/dev/null 2>"$tmp/stderr"
[ $? -eq 2 ] || fail "report -o '': want exit 2"
"$glint" report -o /proc/glint-report >/dev/null 2>"$tmp/stderr"
[ $? -eq 1 ] || fail "report into /proc: want exit 1"
grep -q "'/proc/glint-report'" "$tmp/stderr" || fail "report into /proc: $(cat "$tmp/stderr")"
if [ "$(id -u)" -ne 0 ]; then
    mkdir "$tmp/ro" && chmod 555 "$tmp/ro"
    "$glint" report -o "$tmp/ro" >/dev/null 2>"$tmp/stderr"
    [ $? -eq 1 ] || fail "report into a read-only folder: want exit 1"
    [ -z "$(ls -A "$tmp/ro")" ] || fail "report into a read-only folder left files"
fi

# Interrupted: SIGINT or SIGTERM while the report is being written removes
# its hidden folder (src/io/atomic.c's registry), and an old report stays.
for sig in INT TERM; do
    mkdir -p "$tmp/sig" && rm -rf "$tmp/sig/"* "$tmp/sig/".[!.]*
    # (a shell starts background jobs with SIGINT ignored, which glint keeps)
    env --default-signal=INT "$glint" report -o "$tmp/sig/r" >/dev/null 2>&1 &
    pid=$!
    # wait for the temporary folder to hold a file, then interrupt
    for _ in $(seq 1 400); do
        ls -A "$tmp/sig"/.r.*.tmp 2>/dev/null | grep -q . && break
        sleep 0.05
    done
    kill -s "$sig" "$pid"
    wait "$pid"
    rc=$?
    want=$((128 + $(kill -l "$sig")))
    [ "$rc" -eq "$want" ] || fail "report interrupted by SIG$sig: exit $rc, want $want"
    [ -z "$(ls -A "$tmp/sig")" ] || fail "report interrupted by SIG$sig left: $(ls -A "$tmp/sig")"
done

finish report
