#!/usr/bin/env bash
# What glint's build and tests need (make demo and make test run this first).
# Each need is looked for the way the build will look for it: a library by
# its pkg-config module (so that a Debian-like machine whose packages have
# other names passes), a program on PATH, the fuzzer's runtime by compiling
# with it. Only what is still missing is then asked of dpkg, by its Debian
# name, and installed with apt-get (as root, or through sudo). Without
# apt-get, it prints what to install and fails.
#   deps.sh           look, install what is missing (Debian), say what is not
#   deps.sh --check   look only: list what is missing, exit 1 if anything is
# Then the browser test's one npm package, puppeteer-core (it drives the
# system's Chromium and downloads no browser), at the version
# tests/explorer/package-lock.json pins, from the npm registry into
# tests/explorer/node_modules with npm ci, when it is not there yet.
# Safe to run again: when everything is there it does nothing.
set -euo pipefail

check_only=0
case ${1:-} in
    --check) check_only=1 ;;
    "") ;;
    *) echo "usage: scripts/deps.sh [--check]" >&2; exit 2 ;;
esac

# Debian package | how to find it | what for
#   pc:MODULE    pkg-config --exists MODULE
#   cmd:NAME     command -v NAME
#   fuzzer       clang links a program with -fsanitize=fuzzer
#   links:CC     the (cross) compiler CC links a C program: its C library is there
#   font:FAMILY  fc-list knows FAMILY
#   file:GLOB    a file matching GLOB exists (a header, a driver file)
needs=(
    "gcc|cmd:cc|the build"
    "make|cmd:make|the build"
    "cmake|cmd:cmake|the build"
    "pkg-config|cmd:pkg-config|the build finds the libraries below with it"
    "libcairo2-dev|pc:cairo|plots"
    "libspng-dev|pc:spng|PNG input"
    "zlib1g-dev|pc:zlib|PNG output (deflate)"
    "libassimp-dev|pc:assimp|mesh import"
    "libcmocka-dev|pc:cmocka|unit tests"
    "libsleef-dev|pc:sleef|speed peer: vectorised powf"
    "libosmesa6-dev|pc:osmesa|OpenGL peer: Mesa llvmpipe through OSMesa"
    "libnlopt-dev|pc:nlopt|fitting several parameters at once (Subplex)"
    "gcc-aarch64-linux-gnu|cmd:aarch64-linux-gnu-gcc|make test-aarch64: the NEON level, cross-compiled"
    "libc6-dev-arm64-cross|links:aarch64-linux-gnu-gcc|make test-aarch64: the AArch64 C library"
    "qemu-user|cmd:qemu-aarch64|make test-aarch64 runs the AArch64 tests under it"
    "clang|cmd:clang|the fuzz targets"
    "libclang-rt-dev|fuzzer|the fuzz targets' runtime (libFuzzer)"
    "glslang-tools|cmd:glslangValidator|shader validation"
    "libvulkan-dev|pc:vulkan|glint gpu: the Vulkan loader"
    "mesa-vulkan-drivers|file:/usr/share/vulkan/icd.d/radeon_icd.*.json|glint gpu: RADV, whose null device compiles for AMD GPUs"
    "mesa-vulkan-drivers|file:/usr/share/vulkan/icd.d/lvp_icd.*.json|glint shader --check: lavapipe, Mesa's Vulkan driver for the CPU, runs the shaders"
    "glslang-dev|file:/usr/include/glslang/Include/glslang_c_interface.h|glint gpu: GLSL to SPIR-V in process (glslang's C interface)"
    "spirv-tools|file:/usr/lib/*/libSPIRV-Tools-opt.a|glint gpu: glslang's SPIR-V optimiser"
    "g++|cmd:g++|glint gpu: glslang's C++ runtime (libstdc++) to link, and HLSL's entry point before glslang 13"
    "iverilog|cmd:iverilog|the integer forms' Verilog, simulated (Icarus Verilog)"
    "verilator|cmd:verilator|the integer forms' Verilog, linted"
    "yosys|cmd:yosys|the integer forms' gate counts (synthesis to generic gates)"
    "jq|cmd:jq|tests read the JSON outputs"
    "libxml2-utils|cmd:xmllint|tests check the SVG figures"
    "fonts-dejavu-core|font:DejaVu Sans|the figures' font"
    "help2man|cmd:help2man|the man page, made from glint --help"
    "groff-base|cmd:groff|the man page's test renders it"
    "emscripten|cmd:emcc|the explorer: glint's C compiled to WebAssembly"
    "chromium|cmd:chromium|the explorer's browser test (headless)"
    "nodejs|cmd:node|the explorer's browser test runs on node"
    "npm|cmd:npm|installs the browser test's puppeteer-core (below)"
    "python3-dev|file:/usr/include/python3*/Python.h|the Python module (python/): CPython's headers"
    "python3-venv|file:/usr/share/python-wheels/pip-*.whl|the Python module's test: a virtual environment with pip"
    "python3-setuptools|file:/usr/lib/python3/dist-packages/setuptools/__init__.py|the Python module: its build (setup.py)"
    "python3-numpy|file:/usr/lib/python3/dist-packages/numpy/core/include/numpy/arrayobject.h|the Python module: NumPy and its C API"
    "python3-pytest|file:/usr/lib/python3/dist-packages/pytest/__init__.py|the Python module's tests"
    "python3-matplotlib|file:/usr/lib/python3/dist-packages/matplotlib/__init__.py|the Python module's example (the lobes figure)"
)

have_dpkg=0
command -v dpkg-query >/dev/null && have_dpkg=1

dpkg_installed() {
    [ "$have_dpkg" -eq 1 ] &&
        dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

fuzzer_links() {
    command -v clang >/dev/null || return 1
    local dir rc=0
    dir=$(mktemp -d)
    printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n)\n{ (void)d; (void)n; return 0; }\n' >"$dir/f.c"
    clang -fsanitize=fuzzer -o "$dir/f" "$dir/f.c" >/dev/null 2>&1 || rc=1
    rm -rf "$dir"
    return $rc
}

cc_links() {
    command -v "$1" >/dev/null || return 1
    local dir rc=0
    dir=$(mktemp -d)
    printf '#include <stdio.h>\nint main(void) { puts("ok"); return 0; }\n' >"$dir/m.c"
    "$1" -o "$dir/m" "$dir/m.c" >/dev/null 2>&1 || rc=1
    rm -rf "$dir"
    return $rc
}

# present PACKAGE CHECK: 0 when the need is met here
present() {
    local pkg=$1 check=$2
    case $check in
        pc:*)
            if command -v pkg-config >/dev/null && pkg-config --exists "${check#pc:}"; then
                return 0
            fi
            dpkg_installed "$pkg" ;;
        cmd:*) command -v "${check#cmd:}" >/dev/null ;;
        fuzzer) fuzzer_links ;;
        links:*) cc_links "${check#links:}" ;;
        file:*) compgen -G "${check#file:}" >/dev/null ;;
        font:*)
            if command -v fc-list >/dev/null; then
                fc-list "${check#font:}" family | grep -q .
            else
                dpkg_installed "$pkg"
            fi ;;
        *) echo "scripts/deps.sh: bad check '$check'" >&2; return 1 ;;
    esac
}

# missing: the lines of needs that are not met
missing=()
scan() {
    missing=()
    local line pkg check
    for line in "${needs[@]}"; do
        IFS='|' read -r pkg check _ <<<"$line"
        present "$pkg" "$check" || missing+=("$line")
    done
}

# describe: what is missing, by what to look for and by Debian name
describe() {
    local line pkg check why
    for line in "${missing[@]}"; do
        IFS='|' read -r pkg check why <<<"$line"
        case $check in
            pc:*) printf '  library  %-18s (pkg-config module %s; Debian %s): %s\n' \
                "${check#pc:}" "${check#pc:}" "$pkg" "$why" ;;
            cmd:*) printf '  program  %-18s (Debian %s): %s\n' "${check#cmd:}" "$pkg" "$why" ;;
            fuzzer) printf '  runtime  %-18s (Debian %s): %s\n' "libFuzzer" "$pkg" "$why" ;;
            links:*) printf '  library  %-18s (Debian %s): %s\n' "C library for ${check#links:}" "$pkg" "$why" ;;
            font:*) printf '  font     %-18s (Debian %s): %s\n' "${check#font:}" "$pkg" "$why" ;;
            file:*) printf '  file     %-18s (Debian %s): %s\n' "${check#file:}" "$pkg" "$why" ;;
        esac
    done >&2
}

# ---- the npm package of the browser test ----
explorer_tests=$(cd "$(dirname "$0")/../tests/explorer" && pwd)

# 0 when tests/explorer/node_modules holds the puppeteer-core that
# package.json pins
puppeteer_present() {
    local want got
    want=$(sed -n 's/^ *"puppeteer-core": *"\([^"]*\)".*/\1/p' "$explorer_tests/package.json")
    got=$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' \
        "$explorer_tests/node_modules/puppeteer-core/package.json" 2>/dev/null | head -1)
    [ -n "$want" ] && [ "$got" = "$want" ]
}

# npm_part: installs it when missing (reports only, with --check);
# returns 1 when it is still missing
npm_part() {
    puppeteer_present && return 0
    if [ "$check_only" -eq 1 ] || ! command -v npm >/dev/null; then
        echo "scripts/deps.sh: missing: puppeteer-core for the explorer's browser test" \
            "(run 'npm ci' in tests/explorer$(command -v npm >/dev/null || echo ', once npm is installed'))" >&2
        return 1
    fi
    echo "scripts/deps.sh: installing puppeteer-core into tests/explorer/node_modules (npm ci)" >&2
    # the browser is the system's Chromium: nothing else is downloaded
    (cd "$explorer_tests" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund >&2) || return 1
    puppeteer_present || { echo "scripts/deps.sh: npm ci did not install puppeteer-core" >&2; return 1; }
}

scan
if [ ${#missing[@]} -eq 0 ]; then
    npm_part
    exit $?
fi

if [ "$check_only" -eq 1 ] || ! command -v apt-get >/dev/null || [ "$have_dpkg" -eq 0 ]; then
    echo "scripts/deps.sh: missing (install these with your system's package manager):" >&2
    describe
    npm_part || true
    exit 1
fi

pkgs=()
for line in "${missing[@]}"; do
    pkgs+=("${line%%|*}")
done
echo "scripts/deps.sh: installing ${pkgs[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "scripts/deps.sh: need root (or sudo) to install: ${pkgs[*]}" >&2; exit 1; }
    sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
# the package lists may be absent or stale on a fresh machine: update once
# if the first attempt cannot find what it needs
if ! "${sudo[@]}" apt-get install -y --no-install-recommends "${pkgs[@]}" >&2; then
    "${sudo[@]}" apt-get update >&2
    "${sudo[@]}" apt-get install -y --no-install-recommends "${pkgs[@]}" >&2
fi
scan
if [ ${#missing[@]} -ne 0 ]; then
    echo "scripts/deps.sh: still missing after apt-get install:" >&2
    describe
    exit 1
fi
npm_part
