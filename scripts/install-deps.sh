#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian bookworm packages lumigraph builds and tests with; idempotent, installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libhdf5-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libpng-dev libjpeg62-turbo-dev libhwy-dev libsquish-dev libzstd-dev libdeflate-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libepoxy-dev libegl-mesa0 libgl1-mesa-dri
  libglfw3-dev libimgui-dev libgl1 libglx-mesa0 xvfb xauth xdotool
  clang libclang-rt-14-dev clang-format
  python3-dev pybind11-dev python3-numpy python3-pytest python3-h5py python3-matplotlib
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
