#!/usr/bin/env bash
# CI of the browser package (called by .ci/run as its last step): installs
# emscripten and chromium (apt) and the node packages of the lockfile (npm ci),
# builds web/dist with web/build.sh, then runs the node tests and the headless
# Chromium tests (a missing Chromium is a failure here, not a skip).
# The race (npm run race) is not part of CI.
set -euo pipefail
web=$(cd "$(dirname "$0")" && pwd)
cd "$web"
start=$(date +%s)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
missing=()
for p in emscripten chromium cmake make xz-utils; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  echo "web/ci.sh: installing ${missing[*]}" >&2
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "${missing[@]}" >/dev/null
fi

npm ci --no-audit --no-fund --loglevel=error
./build.sh --no-npm
WFC_WEB_REQUIRE_BROWSER=1 npm test
echo "web/ci.sh: done in $(( $(date +%s) - start )) s"
