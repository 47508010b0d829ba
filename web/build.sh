#!/usr/bin/env bash
# Builds the browser package from a fresh clone:
#   web/dist/wfc.mjs      the ES module (emscripten glue + web/src/wfc_api.js): createDecoder, info, WfcError, DecoderPool
#   web/dist/wfc.wasm     the decoder, compiled from codec/ by the codec's own CMake (WFC_CODEC_ONLY)
#   web/dist/wfc_worker.mjs, wfc.d.mts, demo.wfc (the demo's default stream, encoded by this tree)
# and installs the node packages of web/package-lock.json (npm ci) when node_modules is missing or stale.
#
# Needs Debian's emscripten (3.1.6), cmake, xz-utils and node + npm; installs the Debian ones
# with apt-get when missing. Intermediate files go to web/build/ (WFC_WEB_BUILD to move it).
# Usage: web/build.sh [--no-npm]
set -euo pipefail
web=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$web/.." && pwd)
build=${WFC_WEB_BUILD:-$web/build}
dist=$web/dist
jobs=${WFC_WEB_JOBS:-2}
run_npm=1
[ "${1:-}" = "--no-npm" ] && run_npm=0

log() { printf 'web/build.sh: %s\n' "$*" >&2; }

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

apt_updated=0
need_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  log "installing ${missing[*]}"
  if ((apt_updated == 0)); then as_root apt-get update -qq; apt_updated=1; fi
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "${missing[@]}" >/dev/null
}

need_packages emscripten cmake make xz-utils
command -v node >/dev/null || need_packages nodejs
command -v npm >/dev/null || need_packages npm

# Debian's emcc: its JS tools come from /usr/share/nodejs, and its cache is
# frozen read-only, so a writable copy lives in the build directory.
export NODE_PATH=/usr/share/nodejs
export EM_CACHE=$build/emcache
export EM_FROZEN_CACHE=
mkdir -p "$build" "$dist"
if [ ! -f "$EM_CACHE/sysroot_install.stamp" ]; then
  log "copying emscripten's cache to $EM_CACHE"
  rm -rf "$EM_CACHE"
  cp -r /usr/share/emscripten/cache "$EM_CACHE"
fi


# The codec library, by the codec's CMake: a change of codec/'s source list
# needs no change here.
log "building the codec library for wasm"
emcmake cmake -S "$repo" -B "$build/codec" -DCMAKE_BUILD_TYPE=Release -DWFC_CODEC_ONLY=ON >/dev/null
cmake --build "$build/codec" -j"$jobs" --target wfc >/dev/null
libwfc=$build/codec/codec/libwfc.a

# The decoder module. Memory: the heap grows on demand up to MAXIMUM_MEMORY
# (2 GiB, wasm32's signed-pointer-safe maximum); wfc_api.js's default
# DecodeLimits refuse a stream before it could ask for that much (web/README.md).
exported='_malloc,_free,_wfc_decode,_wfc_result_code,_wfc_result_message,_wfc_result_positions,'
exported+='_wfc_result_vertex_count,_wfc_result_indices,_wfc_result_triangle_count,_wfc_result_attribute_count,'
exported+='_wfc_result_attribute,_wfc_result_free,_wfc_error_name,_wfc_info,_wfc_info_code,_wfc_info_message,'
exported+='_wfc_info_fields,_wfc_info_stream_count,_wfc_info_stream_name,_wfc_info_attribute_count,'
exported+='_wfc_info_attribute,_wfc_info_free,_wfc_heap_bytes'
log "linking dist/wfc.mjs + dist/wfc.wasm"
em++ -std=c++17 -O3 -Wall -Wextra -I"$repo/codec/include" -I"$repo/codec/src" "$web/src/wfc_wasm.cpp" "$libwfc" \
  -o "$dist/wfc.mjs" \
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createWfcModule -sENVIRONMENT=web,worker \
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=16MB -sMAXIMUM_MEMORY=2GB \
  -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0 -sEXIT_RUNTIME=0 -sINVOKE_RUN=0 \
  -sEXPORTED_FUNCTIONS="$exported" -sEXPORTED_RUNTIME_METHODS=[] \
  -sINCOMING_MODULE_JS_API=[instantiateWasm,print,printErr,onAbort] \
  --extern-post-js "$web/src/wfc_api.js"
cp "$web/src/wfc_worker.mjs" "$web/src/wfc.d.mts" "$dist/"

# The demo's default stream: the codec's built-in mesh (a trefoil knot tube),
# encoded by this tree's encoder (compiled to wasm and run in node), so that it
# always has the current format version.
log "encoding dist/demo.wfc"
# (Its glue is CommonJS, and web/package.json says "type": "module": hence .cjs.)
em++ -std=c++17 -O2 -I"$repo/codec/include" "$web/tools/make_demo_stream.cpp" "$libwfc" \
  -o "$build/make_demo_stream.js" -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node
mv "$build/make_demo_stream.js" "$build/make_demo_stream.cjs"
node --no-experimental-fetch "$build/make_demo_stream.cjs" "$dist/demo.wfc"

if ((run_npm)); then
  stamp=$web/node_modules/.package-lock.json
  if [ ! -f "$stamp" ] || [ "$web/package-lock.json" -nt "$stamp" ]; then
    log "npm ci"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
ls -l "$dist" >&2
