#!/usr/bin/env bash
# glTF through the wfc CLI (a ctest: tests/CMakeLists.txt): every GLB and
# .gltf that `wfc decode` writes, for the golden streams and for a PLY with
# every kind of attribute, must have zero errors in Khronos' glTF-Validator
# (npm package gltf-validator, installed into tests/gltf/node_modules from
# the lockfile; nodejs and npm from apt when missing), and the validator's
# vertex and triangle counts must be wfc's. Then the way back: encode of the
# GLB, compare against the original bit for bit, stdin and stdout with
# --format glb|gltf, --strict on what a glTF reading drops, and the
# Draco-compressed refusal.
#   cli_gltf.sh WFC_BINARY SOURCE_DIR
# WFC_CLI_VERBOSE=1 prints every validator report.
set -uo pipefail
wfc=${1:?usage: cli_gltf.sh WFC_BINARY SOURCE_DIR}
src=${2:?usage: cli_gltf.sh WFC_BINARY SOURCE_DIR}
wfc=$(cd "$(dirname "$wfc")" && pwd)/$(basename "$wfc")
src=$(cd "$src" && pwd)
here=$src/tests/gltf
[ -x "$wfc" ] || { echo "cli_gltf: $wfc is not executable" >&2; exit 1; }

# Node and the validator, as web/ci.sh installs its tools.
as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "cli_gltf: installing nodejs npm" >&2
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq nodejs npm >/dev/null ||
    { echo "cli_gltf: cannot install nodejs and npm" >&2; exit 1; }
fi
if [ ! -f "$here/node_modules/gltf-validator/package.json" ] ||
   [ "$here/package-lock.json" -nt "$here/node_modules/.package-lock.json" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error >&2) ||
    { echo "cli_gltf: npm ci in $here failed (the validator comes from the npm registry)" >&2; exit 1; }
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
failures=0
checks=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# A PLY with every attribute kind wfc carries: normals (unit), two texture
# sets, an RGBA uchar colour, a short and a float generic value.
{
  printf 'ply\nformat ascii 1.0\nelement vertex 5\n'
  printf 'property float x\nproperty float y\nproperty float z\n'
  printf 'property float nx\nproperty float ny\nproperty float nz\n'
  printf 'property float s\nproperty float t\nproperty float s1\nproperty float t1\n'
  printf 'property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n'
  printf 'property short label\nproperty float weight\n'
  printf 'element face 4\nproperty list uchar int vertex_indices\nend_header\n'
  printf '0 0 0 0 0 1 0 0 0 0 255 0 0 255 1 0.5\n'
  printf '1 0 0 0 0 1 1 0 1 0 0 255 0 255 2 0.25\n'
  printf '1 1 0 0.6 0 0.8 1 1 1 1 0 0 255 128 -3 0.125\n'
  printf '0 1 0 0 0.6 0.8 0 1 0 1 10 20 30 40 4 2\n'
  printf '0.5 0.5 1 0 0 1 0.5 0.5 0.5 0.5 1 2 3 4 5 -1\n'
  printf '3 0 1 2\n3 0 2 3\n3 0 1 4\n3 1 2 4\n'
} >attributes.ply

"$wfc" encode -i attributes.ply -o attributes.wfc --lossless -qn 0 -qt 0 -qc 0 -qg 0 --quiet ||
  fail "encode attributes.ply: exit $?"
"$wfc" encode -i attributes.ply -o attributes-q.wfc --quiet || fail "encode attributes.ply (quantized): exit $?"
"$wfc" encode -i attributes.ply -o plain.wfc --no-attributes --quiet || fail "encode --no-attributes: exit $?"
streams=(attributes.wfc attributes-q.wfc plain.wfc)
for f in "$src"/tests/golden/must-decode/*.wfc; do
  case $(basename "$f") in point-cloud*) continue ;; esac  # no triangles: no glTF mesh
  cp "$f" .
  streams+=("$(basename "$f")")
done

outputs=()
for s in "${streams[@]}"; do
  b=${s%.wfc}
  for ext in glb gltf; do
    checks=$((checks + 1))
    "$wfc" decode -i "$s" -o "$b.$ext" 2>"$b.$ext.err" || fail "decode $s -o $b.$ext: exit $?: $(head -c 300 "$b.$ext.err")"
    outputs+=("$b.$ext")
  done
done

# One validator run over every file (a node start per file costs more).
start=$(date +%s.%N)
node "$here/validate.mjs" "${outputs[@]}" >reports.txt
validator_rc=$?
end=$(date +%s.%N)
[ -n "${WFC_CLI_VERBOSE:-}" ] && cat reports.txt
[ "$(wc -l <reports.txt)" -eq "${#outputs[@]}" ] ||
  fail "the validator reported on $(wc -l <reports.txt) of ${#outputs[@]} files"
while IFS= read -r line; do
  checks=$((checks + 1))
  file=$(sed -n 's/^{"file":"\([^"]*\)".*/\1/p' <<<"$line")
  errors=$(sed -n 's/.*"errors":\([0-9]*\).*/\1/p' <<<"$line")
  warnings=$(sed -n 's/.*"warnings":\([0-9]*\).*/\1/p' <<<"$line")
  [ "$errors" = 0 ] || fail "gltf-validator: $file has $errors errors: $line"
  [ "$warnings" = 0 ] || fail "gltf-validator: $file has $warnings warnings: $line"
  # The validator as an independent reader: its counts are the stream's.
  stream=${file%.*}.wfc
  want_v=$("$wfc" info -i "$stream" --json | sed -n 's/.*"vertices": \([0-9]*\).*/\1/p')
  want_t=$("$wfc" info -i "$stream" --json | sed -n 's/.*"triangles": \([0-9]*\).*/\1/p')
  got_v=$(sed -n 's/.*"vertexCount":\([0-9]*\).*/\1/p' <<<"$line")
  got_t=$(sed -n 's/.*"triangleCount":\([0-9]*\).*/\1/p' <<<"$line")
  if [ -n "$want_v" ] && [ "$got_v" != "$want_v" ]; then fail "$file: the validator counts $got_v vertices, wfc info $want_v"; fi
  if [ -n "$want_t" ] && [ "$got_t" != "$want_t" ]; then fail "$file: the validator counts $got_t triangles, wfc info $want_t"; fi
done <reports.txt
[ "$validator_rc" -eq 0 ] || [ "$failures" -gt 0 ] || fail "the validator exited $validator_rc"
printf 'cli_gltf: gltf-validator over %d files: %s s\n' "${#outputs[@]}" "$(echo "$end - $start" | bc 2>/dev/null || echo '?')"

# The way back: a GLB wfc wrote encodes to the same stream as its PLY, and
# compares equal bit for bit with the original.
checks=$((checks + 1))
"$wfc" compare -i attributes.ply -d attributes.glb --lossless -qn 0 -qt 0 -qc 0 -qg 0 >cmp.txt 2>&1 ||
  fail "compare attributes.ply attributes.glb: $(cat cmp.txt)"
checks=$((checks + 1))
"$wfc" encode -i attributes.glb -o again.wfc --lossless -qn 0 -qt 0 -qc 0 -qg 0 --quiet 2>err.txt ||
  fail "encode attributes.glb: $(cat err.txt)"
"$wfc" decode -i again.wfc -o again.ply 2>/dev/null && "$wfc" decode -i attributes.wfc -o first.ply 2>/dev/null
cmp -s again.ply first.ply || fail "attributes.ply -> .wfc -> .glb -> .wfc -> .ply differs from attributes.ply -> .wfc -> .ply"
checks=$((checks + 1))
"$wfc" check -i attributes.gltf --strict >/dev/null 2>err.txt || fail "check attributes.gltf --strict: $(cat err.txt)"

# stdin and stdout with --format.
checks=$((checks + 1))
"$wfc" decode -i attributes.wfc -o - --format glb >stdout.glb 2>/dev/null || fail "decode -o - --format glb: exit $?"
cmp -s stdout.glb attributes.glb || fail "decode -o - --format glb differs from -o attributes.glb"
checks=$((checks + 1))
"$wfc" encode -i - --format gltf -o stdin.wfc --lossless -qn 0 -qt 0 -qc 0 -qg 0 --quiet <attributes.gltf 2>err.txt ||
  fail "encode -i - --format gltf: $(cat err.txt)"
cmp -s stdin.wfc again.wfc || fail "encode -i - --format gltf differs from encode -i attributes.glb"

# What a glTF reading drops is a warning, and --strict refuses it (exit 26).
one_triangle_gltf() {  # one_triangle_gltf MEMBERS: a .gltf with one triangle in a data: URI, and MEMBERS (JSON)
  local buffer=AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA
  printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,%s"}],' "$buffer"
  printf '"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],'
  printf '%s}\n' "$1"
}
one_triangle_gltf '"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],"materials":[{}]' >material.gltf
checks=$((checks + 1))
"$wfc" encode -i material.gltf -o m.wfc --quiet 2>err.txt || fail "encode material.gltf: exit $?: $(cat err.txt)"
grep -q 'warning: material.gltf: 1 material dropped (materials_dropped)' err.txt ||
  fail "encode material.gltf: no materials_dropped warning: $(cat err.txt)"
checks=$((checks + 1))
"$wfc" encode -i material.gltf -o m2.wfc --strict --quiet 2>err.txt
rc=$?
[ "$rc" -eq 26 ] || fail "encode material.gltf --strict: exit $rc, want 26"
[ ! -e m2.wfc ] || fail "encode --strict left m2.wfc"
one_triangle_gltf '"meshes":[{"primitives":[{"attributes":{"POSITION":0},"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}}}]}],"extensionsUsed":["KHR_draco_mesh_compression"]' >draco.gltf
checks=$((checks + 1))
"$wfc" encode -i draco.gltf -o d.wfc 2>err.txt
rc=$?
[ "$rc" -eq 24 ] || fail "encode draco.gltf: exit $rc, want 24 (unsupported_file_format)"
grep -q 'Draco-compressed' err.txt || fail "encode draco.gltf: the message does not say Draco-compressed: $(cat err.txt)"

if [ "$failures" -gt 0 ]; then
  echo "cli_gltf: $failures of $checks checks failed" >&2
  exit 1
fi
echo "cli_gltf: $checks checks passed (${#outputs[@]} files, zero validator errors and warnings)"
