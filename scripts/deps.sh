#!/usr/bin/env bash
# Installs the Debian packages glint's build and tests need, if any is
# missing. Safe to run again: it changes nothing when all are there.
set -euo pipefail

packages=(
    gcc make cmake pkg-config   # the build
    libcairo2-dev               # plots
    libspng-dev                 # PNG
    libassimp-dev               # mesh import
    libcmocka-dev               # unit tests
    libsleef-dev                # speed peer: vectorised powf
    libosmesa6-dev              # OpenGL peer: Mesa llvmpipe through OSMesa
    libnlopt-dev                # fitting several parameters at once (Subplex)
    clang libclang-rt-dev       # the formula parser's fuzz target (libFuzzer)
    glslang-tools               # shader validation
    jq                          # tests read the JSON outputs
    libxml2-utils               # tests check the SVG figures with xmllint
    fonts-dejavu-core           # the figures' font
)

installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing=()
for p in "${packages[@]}"; do
    installed "$p" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "scripts/deps.sh: installing ${missing[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "scripts/deps.sh: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
# the package lists may be absent or stale on a fresh machine: update once
# if the first attempt cannot find what it needs
if ! "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}" >&2; then
    "${sudo[@]}" apt-get update >&2
    "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}" >&2
fi
for p in "${missing[@]}"; do
    installed "$p" || { echo "scripts/deps.sh: $p did not install" >&2; exit 1; }
done
