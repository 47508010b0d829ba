#!/usr/bin/env bash
# The install test (ctest install_consumer): for a static and a shared build
# of the codec alone,
#   1. configure, build and install wfc (WFC_CODEC_ONLY=ON) into a prefix,
#   2. build tests/install_consumer against it with find_package(wfc CONFIG)
#      and OpenMesh disabled, and run it (an encode/decode round trip),
#   3. check that nothing installed or linked names OpenMesh, Draco or
#      GoogleTest, and that the shared library exports the public API only.
# and, given the build directory of a full build, that its install holds the
# CLI and wfc::io as well.
#   run.sh SOURCE_DIR WORK_DIR [FULL_BUILD_DIR]
set -euo pipefail
src=${1:?usage: run.sh SOURCE_DIR WORK_DIR [FULL_BUILD_DIR]}
work=${2:?usage: run.sh SOURCE_DIR WORK_DIR [FULL_BUILD_DIR]}
full=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "install_consumer: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

for kind in static shared; do
  shared=OFF
  [ "$kind" = shared ] && shared=ON
  prefix="$work/$kind/prefix"
  mkdir -p "$work/$kind"
  cmake -S "$src" -B "$work/$kind/build" -DWFC_CODEC_ONLY=ON -DBUILD_SHARED_LIBS=$shared \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" >"$work/$kind/configure.log"
  cmake --build "$work/$kind/build" -j"$(nproc)" >"$work/$kind/build.log"
  cmake --install "$work/$kind/build" >"$work/$kind/install.log"
  for f in include/wfc/wfc.h lib/cmake/wfc/wfcConfig.cmake lib/cmake/wfc/wfcConfigVersion.cmake \
           lib/cmake/wfc/wfcTargets.cmake lib/pkgconfig/wfc.pc; do
    [ -e "$prefix/$f" ] || fail "$kind: $f not installed"
  done
  if grep -rilE 'openmesh|draco|gtest' "$prefix/lib/cmake" "$prefix/lib/pkgconfig"; then
    fail "$kind: the installed package's link interface names OpenMesh, Draco or GoogleTest"
  fi
  if grep -rhE '^#include' "$prefix/include" | grep -viE '^#include <(cstddef|cstdint|string|vector)>$|"wfc/'; then
    fail "$kind: an installed header includes more than the standard library and wfc's own headers"
  fi
  cmake -S "$here" -B "$work/$kind/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenMesh=ON >"$work/$kind/consumer-configure.log"
  cmake --build "$work/$kind/consumer" >"$work/$kind/consumer-build.log"
  LD_LIBRARY_PATH="$prefix/lib" "$work/$kind/consumer/consumer" || fail "$kind: the consumer's round trip failed"
  binary="$work/$kind/consumer/consumer"
  if nm -C "$binary" | grep -qiE 'openmesh|draco'; then fail "$kind: the consumer holds OpenMesh or Draco symbols"; fi
  if LD_LIBRARY_PATH="$prefix/lib" ldd "$binary" | grep -qiE 'openmesh|draco|gtest'; then
    fail "$kind: the consumer links OpenMesh, Draco or GoogleTest"
  fi
  if [ "$kind" = shared ]; then
    lib=$(ls "$prefix"/lib/libwfc.so.* | head -n 1)
    exported=$(nm -DC --defined-only "$lib" | grep ' T ' | sed 's/^.* T //' | grep '^wfc::' | sed 's/(.*//' | sort -u)
    expected=$(printf '%s\n' wfc::analyze wfc::attributeKindName wfc::attributeTypeName wfc::attributeTypeSize \
                 wfc::decode wfc::defaultMesh wfc::encode wfc::errorName \
                 wfc::formatVersion wfc::gridStep wfc::maxPositionError wfc::readInfo wfc::verifyDecoded \
                 wfc::weldVertices | sort -u)
    [ "$exported" = "$expected" ] || fail "shared: exported functions differ from the public API:
$exported"
    if nm -DC --defined-only "$lib" | grep -qi 'zstd'; then fail "shared: libwfc.so exports zstd symbols"; fi
  fi
  echo "install_consumer: $kind: installed, consumed, clean"
done

if [ -n "$full" ]; then
  prefix="$work/full/prefix"
  mkdir -p "$work/full"
  cmake --install "$full" --prefix "$prefix" >"$work/full/install.log"
  for f in bin/wfc include/wfc/mesh_io.h lib/pkgconfig/wfc-io.pc; do
    [ -e "$prefix/$f" ] || fail "full: $f not installed"
  done
  grep -q 'add_library(wfc::io ' "$prefix/lib/cmake/wfc/wfcTargets.cmake" || fail "full: no wfc::io target"
  "$prefix/bin/wfc" demo >/dev/null || fail "full: the installed wfc demo failed"
  echo "install_consumer: full: CLI, wfc::io and the package installed"
fi
