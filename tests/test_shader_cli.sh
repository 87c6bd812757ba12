#!/usr/bin/env bash
# glint shader as a user runs it: every model's function and full program,
# in GLSL and HLSL, compiles with glslangValidator; wrong input is refused.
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

models=$("$glint" models --format csv | tail -n +2 | cut -d, -f1)
for m in $models; do
    fn=glint_$(tr -c 'a-z0-9\n' '_' <<<"$m")
    # the function alone, called from a minimal shader
    run shader -m "$m"
    [ "$rc" -eq 0 ] || fail "shader -m $m: exit $rc: $err"
    { echo "#version 450 core"; echo "$out"; echo "layout(location = 0) out vec4 o;"
      echo "void main() { o = vec4($fn(0.5, 10.0)); }"; } >"$tmp/$m.frag"
    compiles "$tmp/$m.frag"
    run shader -m "$m" --lang hlsl
    { echo "$out"; echo "float4 main() : SV_Target { return $fn(0.5, 10.0).xxxx; }"; } >"$tmp/$m.hlsl"
    compiles "$tmp/$m.hlsl" -D -V -e main -S frag -o /dev/null
    # the full programs
    run shader -m "$m" --full
    [ "$(grep -c '^// ---- fragment ----$' <<<"$out")" -eq 1 ] || fail "shader --full -m $m: no fragment marker"
    awk '/^\/\/ ---- fragment ----$/ { exit } { print }' <<<"$out" >"$tmp/$m-full.vert"
    awk 'f { print } /^\/\/ ---- fragment ----$/ { f = 1 }' <<<"$out" >"$tmp/$m-full.frag"
    compiles "$tmp/$m-full.vert"
    compiles "$tmp/$m-full.frag"
    grep -q "$fn(c, exponent)" "$tmp/$m-full.frag" || fail "shader --full -m $m: the lobe is not called"
    run shader -m "$m" --full --lang hlsl
    printf '%s\n' "$out" >"$tmp/$m-full.hlsl"
    compiles "$tmp/$m-full.hlsl" -D -V -e vs_main -S vert -o /dev/null
    compiles "$tmp/$m-full.hlsl" -D -V -e ps_main -S frag -o /dev/null
done

expect_error 2 "missing -m MODEL" shader
expect_error 2 "unknown model 'nope'" shader -m nope
expect_error 2 "unknown language 'msl'" shader -m sg --lang msl
expect_error 2 "unexpected argument" shader -m sg extra

finish "shader cli"
