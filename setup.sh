#!/usr/bin/env bash
# One entry point for a new user and for CI.
#   ./setup.sh        install what is missing, build (Release), run `wfc demo`
#   ./setup.sh test   install what is missing, build (Release), run every test through ctest
# Packages come from Debian/Ubuntu; apt-get runs only when one is missing.
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make pkg-config libdraco-dev draco libopenmesh-dev libzstd-dev libgtest-dev libmeshoptimizer-dev
          libtinygltf-dev nlohmann-json3-dev)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "setup: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$(nproc)"
}

install_missing
build
case "${1:-demo}" in
  demo) ./build/codec/wfc demo ;;
  test) ctest --test-dir build --output-on-failure -j"$(nproc)" ;;
  *) echo "usage: ./setup.sh [demo|test]" >&2; exit 2 ;;
esac
