#!/usr/bin/env bash
# A glint built without the GPU compiler (GLINT_GPU=OFF, or no Vulkan
# loader and glslang): glint gpu says what is missing and exits 1, prints
# nothing on stdout, and still refuses wrong input with 2; its help is there.
# glint shader --check the same.
#   test_gpu_missing.sh GLINT_BINARY
set -u
glint=$1
. "$(dirname "$0")/lib.sh"

expect_error 1 "built without the GPU compiler.*libvulkan-dev.*glslang-dev" gpu
expect_error 1 "built without the GPU compiler" gpu -m schlick --target rdna2 --format json
expect_error 2 "unknown target 'navi99'" gpu --target navi99
expect_error 1 "--check: .*built without the GPU compiler.*libvulkan-dev.*glslang-dev" shader --check
expect_error 1 "built without the GPU compiler" shader --check -m schlick --lang hlsl --format csv
run gpu --help
[ "$rc" -eq 0 ] && grep -q "RADV" <<<"$out" || fail "gpu --help: exit $rc"

finish "gpu missing"
