#!/usr/bin/env bash
# glint shader as a user runs it: every model's function, bare function
# (--bare) and full program, in GLSL, GLSL ES and HLSL, compiles with
# glslangValidator (which takes a source whose first line is
# "#version 300 es" as ES 3.00, with ES's rules); the functions, run as C,
# keep the domain rules; wrong input is refused.
#   test_shader_cli.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"
command -v glslangValidator >/dev/null || { fail "glslangValidator is missing (scripts/deps.sh installs glslang-tools)"; finish "shader cli"; }

# compiles FILE ARGS...: glslangValidator accepts it
compiles() {
    local file=$1
    shift
    glslangValidator "$@" "$file" >"$tmp/log" 2>&1 || fail "$file does not compile: $(cat "$tmp/log")"
}
# glsl FILE: a GLSL or GLSL ES stage (.vert, .frag: the name gives the
# stage), compiled with the others in one glslangValidator run at the end
# (each on its own, not linked: one start instead of a hundred)
glsl_files=()
glsl() { glsl_files+=("$1"); }
# bare_names: the functions glint_* of stdin renamed bare_*
bare_names() { sed -E 's/\<glint_([A-Za-z0-9_]+)\(/bare_\1(/g'; }

# C with the GPU's pow (exp2(y log2 x): NaN for x < 0, which GLSL and HLSL
# leave undefined), for running emitted functions: gpu.h, before the
# function; domain.h's check(f, bare), after it, runs f at the inputs the
# domain rules are for (NaN gives NaN, c < 0 and -inf give 0, c > 1 and
# +inf give f(1)) and the bare function at c in [0, 1] (the same bits)
cc=${CC:-cc}
command -v "$cc" >/dev/null || cc=
cat >"$tmp/gpu.h" <<'C'
#include <math.h>
#include <stdio.h>
static float gpu_pow(float x, float y) { return exp2f(y * log2f(x)); }
#define pow(x, y) gpu_pow((float)(x), (float)(y))
#define abs(x) fabsf((float)(x))
#define min(a, b) fminf((float)(a), (float)(b))
#define max(a, b) fmaxf((float)(a), (float)(b))
#define clamp(x, lo, hi) fminf(fmaxf((float)(x), (float)(lo)), (float)(hi))
C
cat >"$tmp/domain.h" <<'C'
static int same(float a, float b) { return a == b || (isnan(a) && isnan(b)); }
static int check(float (*f)(float, float), float (*bare)(float, float))
{
    const float n = 10.0f, one = f(1.0f, n);
    const float neg[] = {-0.25f, -1.0f, -1e30f, -INFINITY}, big[] = {1.5f, 1e30f, INFINITY};
    const float in[] = {0.0f, 0.25f, 0.5f, 0.999f, 1.0f};
    int bad = 0;
    if (!isnan(f(NAN, n)))
        bad = printf("c = NaN gives %g, not NaN\n", f(NAN, n));
    for (int i = 0; i < 4; i++)
        if (f(neg[i], n) != 0.0f || signbit(f(neg[i], n)))
            bad = printf("c = %g gives %g, not 0\n", neg[i], f(neg[i], n));
    for (int i = 0; i < 3; i++)
        if (!same(f(big[i], n), one))
            bad = printf("c = %g gives %g, not f(1) = %g\n", big[i], f(big[i], n), one);
    for (int i = 0; i < 5; i++)
        if (!same(f(in[i], n), bare(in[i], n)))
            bad = printf("c = %g gives %g, the bare function %g\n", in[i], f(in[i], n),
                         bare(in[i], n));
    return bad != 0;
}
C

# every row of the table, then formulas of every kind (a name is the
# function's; an unnamed formula is glint_lobe)
models=$("$glint" models --format csv | tail -n +2 | cut -d, -f1)
formulas=(
    "mine = c / (n - n c + c)"
    "split = c > t ? c / (k n (1 - c^2) + n - n c + c) : 0.5 exp(-n (1 - c)) ; k = 0.4, t = 0.97"
    "fn = clamp(sqrt(abs(c))^3, 0, 1) * exp2(-n (1 - c)) + min(0.01, log(1 + c) / n) - log2(2 - c^0.5) pow(c, a) ; a = n / 2"
    "cmp = (c <= 0.5) * c + (c >= 0.5) * acos(1 - c)"
    "float = c^(in + 2) ; in = 3"
    "tiny = c^n + 1e-7 c + 3e20 (1 - c)^3"
    "types = c^(ivec2 + float3) + packed + webgl_k ; ivec2 = 1, float3 = n / 2, packed = 0.5, webgl_k = 0"
    "c / (0.5 n (1 - c^2) + n - n c + c)"
    "scaled:schlick-mod"
    "signed = (c - 1)^m + (c - 0.5)^(-2) + (c - 0.5)^k + (c - 0.5)^0 ; m = 3, k = 1"
    "mm = max(c, 0.1) + min(c - 0.5, 0.2) + clamp(2 c, 0.1, max(0.8, n / 100)) + c^0"
    "mx = max(0.1, c) min(1, c^2) + clamp(c, 0, min(1, c + 0.5))"
    "step = c > 0.9 ? c : 0"
)
IFS=$'\n' # the list is split once, on lines: $models has a name a line
for m in $models "${formulas[@]}"; do
    unset IFS
    name=${m%% =*}
    [ "$name" = "$m" ] && case "$m" in *" "*) name=lobe ;; esac
    fn=glint_$(sed -E 's/[^A-Za-z0-9]+/_/g; s/_$//' <<<"$name")
    # the function alone, called from a minimal shader
    run shader -m "$m"
    [ "$rc" -eq 0 ] || fail "shader -m $m: exit $rc: $err"
    f=$tmp/$fn
    { echo "#version 450 core"; echo "$out"; echo "layout(location = 0) out vec4 o;"
      echo "void main() { o = vec4($fn(0.5, 10.0)); }"; } >"$f.frag"
    glsl "$f.frag"
    glsl=$out
    # GLSL ES: the same function, in an ES fragment shader (which must give
    # floats a default precision first)
    run shader -m "$m" --lang glsl-es
    [ "$rc" -eq 0 ] || fail "shader -m $m --lang glsl-es: exit $rc: $err"
    [ "$out" = "$glsl" ] || fail "shader -m $m: the GLSL ES function is not the GLSL one"
    { echo "#version 300 es"; echo "precision highp float;"; echo "$out"
      echo "layout(location = 0) out vec4 o;"
      echo "void main() { o = vec4($fn(0.5, 10.0)); }"; } >"$f-es.frag"
    glsl "$f-es.frag"
    # the bare function, in GLSL and GLSL ES the same way
    run shader -m "$m" --bare
    [ "$rc" -eq 0 ] || fail "shader -m $m --bare: exit $rc: $err"
    grep -q 'float glint_c = clamp(c, 0.0, 1.0);' <<<"$out" && ! grep -q isnan <<<"$out" ||
        fail "shader -m $m --bare: not the bare form: $out"
    { echo "#version 450 core"; echo "$out"; echo "layout(location = 0) out vec4 o;"
      echo "void main() { o = vec4($fn(0.5, 10.0)); }"; } >"$f-bare.frag"
    glsl "$f-bare.frag"
    bare=$out
    run shader -m "$m" --bare --lang glsl-es
    [ "$out" = "$bare" ] || fail "shader -m $m --bare: the GLSL ES function is not the GLSL one"
    { echo "#version 300 es"; echo "precision highp float;"; echo "$out"
      echo "layout(location = 0) out vec4 o;"
      echo "void main() { o = vec4($fn(0.5, 10.0)); }"; } >"$f-bare-es.frag"
    glsl "$f-bare-es.frag"
    # the rules and the bare function, run as C
    if [ -n "$cc" ]; then
        { echo '#include "gpu.h"'; echo "$glsl"; bare_names <<<"$bare"; echo '#include "domain.h"'
          echo "int main(void) { return check($fn, bare_${fn#glint_}); }"; } >"$tmp/domain.c"
        if "$cc" -std=c99 -o "$tmp/domain" "$tmp/domain.c" -lm 2>"$tmp/cc.err"; then
            "$tmp/domain" >"$tmp/domain.out" || fail "shader -m '$m': the domain rules, as C: $(cat "$tmp/domain.out")"
        else
            fail "shader -m '$m' as C: $(cat "$tmp/cc.err")"
        fi
    fi
    # HLSL: the function and the bare one (its names bare_*) in one shader
    run shader -m "$m" --lang hlsl
    hlsl=$out
    run shader -m "$m" --bare --lang hlsl
    [ "$rc" -eq 0 ] || fail "shader -m $m --bare --lang hlsl: exit $rc: $err"
    { echo "$hlsl"; bare_names <<<"$out"
      echo "float4 main() : SV_Target { return ($fn(0.5, 10.0) + bare_${fn#glint_}(0.5, 10.0)).xxxx; }"; } >"$f.hlsl"
    compiles "$f.hlsl" -D -V -e main -S frag -o /dev/null
    # the full programs
    run shader -m "$m" --full
    [ "$(grep -c '^// ---- fragment ----$' <<<"$out")" -eq 1 ] || fail "shader --full -m $m: no fragment marker"
    awk '/^\/\/ ---- fragment ----$/ { exit } { print }' <<<"$out" >"$f-full.vert"
    awk 'f { print } /^\/\/ ---- fragment ----$/ { f = 1 }' <<<"$out" >"$f-full.frag"
    glsl "$f-full.vert"
    glsl "$f-full.frag"
    grep -q "$fn(c, exponent)" "$f-full.frag" || fail "shader --full -m $m: the lobe is not called"
    # the ES program: each stage's first line "#version 300 es" (WebGL 2
    # reads anything else as ES 1.00), highp declared, the same uniforms
    run shader -m "$m" --full --lang glsl-es
    [ "$rc" -eq 0 ] || fail "shader --full -m $m --lang glsl-es: exit $rc: $err"
    [ "$(grep -c '^// ---- fragment ----$' <<<"$out")" -eq 1 ] || fail "shader --full --lang glsl-es -m $m: no fragment marker"
    awk '/^\/\/ ---- fragment ----$/ { exit } { print }' <<<"$out" >"$f-es-full.vert"
    awk 'f { print } /^\/\/ ---- fragment ----$/ { f = 1 }' <<<"$out" >"$f-es-full.frag"
    for stage in vert frag; do
        s=$f-es-full.$stage
        [ "$(head -n 1 "$s")" = "#version 300 es" ] || fail "shader --full --lang glsl-es -m $m: the $stage stage starts with '$(head -n 1 "$s")'"
        grep -qx 'precision highp float;' "$s" && grep -qx 'precision highp int;' "$s" ||
            fail "shader --full --lang glsl-es -m $m: the $stage stage declares no highp"
        glsl "$s"
        [ "$(grep '^uniform ' "$s")" = "$(grep '^uniform ' "$f-full.$stage")" ] ||
            fail "shader --full --lang glsl-es -m $m: the $stage stage's uniforms are not GLSL's"
    done
    grep -qx 'layout(location = 0) out vec4 frag_color;' "$f-es-full.frag" ||
        fail "shader --full --lang glsl-es -m $m: no frag_color at location 0"
    grep -q "$fn(c, exponent)" "$f-es-full.frag" || fail "shader --full --lang glsl-es -m $m: the lobe is not called"
    run shader -m "$m" --full --lang hlsl
    printf '%s\n' "$out" >"$f-full.hlsl"
    compiles "$f-full.hlsl" -D -V -e vs_main -S vert -o /dev/null
    compiles "$f-full.hlsl" -D -V -e ps_main -S frag -o /dev/null
done
[ "${#glsl_files[@]}" -gt 0 ] || fail "no GLSL stage was written"
glslangValidator "${glsl_files[@]}" >"$tmp/log" 2>&1 ||
    fail "GLSL that does not compile (each file's messages under its name): $(grep -B1 -A3 ERROR "$tmp/log")"

# the table's rows emit the form glint computes, not the printed one
run shader -m schlick-mod
grep -q 'float glint_r = (glint_c / (glint_c + ((n \* (1.0 - glint_c)) \* (1.5 + (0.5 \* glint_c)))));' <<<"$out" ||
    fail "shader -m schlick-mod: not the stable form: $out"
# the bare form: the clamp and the formula, returned
run shader -m schlick-mod --bare
grep -q '^    return (glint_c / (glint_c + ((n \* (1.0 - glint_c)) \* (1.5 + (0.5 \* glint_c)))));$' <<<"$out" &&
    ! grep -q glint_r <<<"$out" || fail "shader -m schlick-mod --bare: $out"
expect_error 2 "--bare is the function alone: not with --full" shader -m sg --bare --full
expect_error 2 "--bare is for glsl, glsl-es, hlsl and wgsl" shader -m schlick --bare --lang c-fixed
# WGSL: the function, --bare and --full as the user asks for them (Tint
# compiles them in the browser test, shader_wgsl); a parameter named fn
run shader -m schlick --lang wgsl
grep -q '^fn glint_schlick(c: f32, n: f32) -> f32$' <<<"$out" && ! grep -q 'float' <<<"$out" ||
    fail "shader --lang wgsl: $out"
run shader -m schlick --lang wgsl --bare
grep -q '^    return (glint_c / (glint_c + (n \* (1.0f - glint_c))));$' <<<"$out" ||
    fail "shader --lang wgsl --bare: $out"
run shader -m sg --lang wgsl --full
grep -q '^fn vs_main(' <<<"$out" && grep -q '^fn fs_main(' <<<"$out" &&
    grep -q '        let s = glint_sg(c, scene.exponent);' <<<"$out" || fail "shader --lang wgsl --full: $out"
run shader -m 'c / (fn - fn c + c) ; fn = 0.5 n' --lang wgsl
grep -q '^    let p0: f32 = (0.5f \* n);$' <<<"$out" || fail "shader --lang wgsl, a parameter fn: $out"
# a typed formula, the form it was typed in; --param gives its constant
run shader -m 'kmod = c / (k n (1 - c^2) + n - n c + c)' --param k=0.25
grep -q 'const float k = 0.25;' <<<"$out" || fail "shader --param: $out"
grep -q 'float glint_kmod(float c, float n)' <<<"$out" || fail "shader: the named function: $out"

# whole powers of a base that can be negative: the emitted function, compiled
# as C with pow as GPUs compute it (gpu.h), against the closed forms at c = 0.25:
# (c - 1)^3 = -0.421875, (c - 0.5)^-2 = 16, (c - 1)^4 = 0.31640625,
# (c - 0.5)^5 = -0.0009765625; and glint's own value the same
if [ -n "$cc" ]; then
    for row in "(c - 1)^m ; m = 3|-0.421875" "(c - 0.5)^(-2)|16" "(c - 1)^m ; m = 4|0.31640625" \
        "(c - 0.5)^5^1|-0.0009765625"; do
        m=${row%|*} want=$(awk -v v="${row#*|}" 'BEGIN { printf "%.6g", v }')
        run shader -m "$m"
        [ "$rc" -eq 0 ] && [ -z "$err" ] || fail "shader -m '$m': exit $rc, stderr '$err'"
        { echo '#include "gpu.h"'; echo "$out"
          echo 'int main(void) { printf("%.6g\n", glint_lobe(0.25f, 3.0f)); return 0; }'; } >"$tmp/lobe.c"
        "$cc" -std=c99 -o "$tmp/lobe" "$tmp/lobe.c" -lm 2>"$tmp/cc.err" || fail "shader -m '$m' as C: $(cat "$tmp/cc.err")"
        [ "$("$tmp/lobe")" = "$want" ] || fail "shader -m '$m': the shader gives $("$tmp/lobe") at c = 0.25, want $want"
        expect_out "$(awk -v v="${row#*|}" 'BEGIN { printf "%.9g", v }')" eval -m "$m" -n 3 --cos 0.25
    done
fi
# where the exponent is not known to be whole, pow() stays and stderr says
# so, naming the model and the sub-expression; a base that cannot be
# negative says nothing
run shader -m '(c - 1)^n'
[ "$rc" -eq 0 ] && grep -q 'float glint_r = pow((glint_c - 1.0), n);' <<<"$out" || fail "shader -m '(c - 1)^n': exit $rc: $out"
grep -qx "glint shader: warning: (c - 1)^n: pow((glint_c - 1.0), n): its base can be negative, and pow of a negative base is undefined in GLSL and HLSL (NaN on most GPUs, unlike glint's)" <<<"$err" ||
    fail "shader -m '(c - 1)^n': stderr '$err'"
run shader -m 'mine = (c - 0.5)^a ; a = n / 2' --lang hlsl
grep -q "^glint shader: warning: mine: pow((glint_c - 0.5), a): its base can be negative" <<<"$err" || fail "shader -m mine: stderr '$err'"
# --bare warns the same
run shader -m 'mine = (c - 0.5)^a ; a = n / 2' --bare
grep -q "^glint shader: warning: mine: pow((glint_c - 0.5), a): its base can be negative" <<<"$err" || fail "shader -m mine --bare: stderr '$err'"
for m in 'c^n' '(1 - c)^n' 'max(0, c - 0.5)^n' 'sqrt(abs(c - 0.5))^n' 'exp(c - 1)^n' '(c - 1)^k ; k = 7'; do
    run shader -m "$m"
    [ "$rc" -eq 0 ] && [ -z "$err" ] || fail "shader -m '$m': exit $rc, stderr '$err'"
done
# constants float cannot hold
run shader -m 'c * 1e300 * 1e-300'
[ "$rc" -eq 0 ] && [ "$(grep -c warning <<<"$err")" -eq 2 ] &&
    grep -q "warning: c \* 1e300 \* 1e-300: the constant 1e+300 is beyond float's range: inf in the shader" <<<"$err" &&
    grep -q "warning: c \* 1e300 \* 1e-300: the constant 1e-300 is below float's normal range: 0 in the shader" <<<"$err" ||
    fail "shader -m 'c * 1e300 * 1e-300': exit $rc, stderr '$err'"
run shader -m 'c^k ; k = 1e39' --full
grep -q "warning: c^k: the parameter k = 1e+39 is beyond float's range" <<<"$err" || fail "shader -m 'c^k ; k = 1e39': stderr '$err'"

expect_error 2 "missing -m MODEL" shader
expect_error 2 "unknown model 'nope'" shader -m nope
expect_error 2 "-m: formula 'c / \\(n - ': expected a number, a name, a function or '\\(' at position 9" shader -m 'c / (n - '
expect_error 2 "unknown name 'k'" shader -m 'c^k'
expect_error 2 "shader takes one model" shader -m sg -m schlick
expect_error 2 "unknown language 'msl' \(valid: glsl, glsl-es, hlsl, wgsl, c-fixed, verilog\)" shader -m sg --lang msl
expect_error 2 "unknown language 'glsl_es' \(valid: glsl, glsl-es, hlsl, wgsl, c-fixed, verilog\)" shader -m sg --lang glsl_es
expect_error 2 "unexpected argument" shader -m sg extra

finish "shader cli"
