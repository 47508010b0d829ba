#!/usr/bin/env bash
# glTF file sizes: `wfc gltf` (WFC_mesh_compression) against draco_transcoder
# (KHR_draco_mesh_compression, Debian's draco package) and gltfpack -c
# (EXT_meshopt_compression, Debian's gltfpack), on the same input files, at
# the same quantization (positions 14 bits, normals 8, texture coordinates
# 10, colours 8). Writes bench/GLTF.md.
#
# Inputs: the corpus's OBJ files with texture coordinates or normals, turned
# into GLB by `gltfpack -noq` (no quantization: float accessors, as an
# exporter writes them), and any .glb/.gltf files of the folders given with
# --extra. Every wfc output is checked: `wfc gltf --verify` decodes each
# stream against its primitive, and Khronos' glTF-Validator must report no
# error (tests/gltf/validate.mjs, installed by npm ci as tests/cli_gltf.sh
# does). A failed check stops the run.
#   bench/gltf_sizes.sh [--corpus DIR] [--extra DIR]... [--wfc BINARY] [--out FILE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
corpus=/work/shared/corpus
wfc=$root/build/codec/wfc
out=$here/GLTF.md
extras=()
while (($#)); do
  case "$1" in
    --corpus) corpus=$2; shift 2 ;;
    --extra) extras+=("$2"); shift 2 ;;
    --wfc) wfc=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: bench/gltf_sizes.sh [--corpus DIR] [--extra DIR]... [--wfc BINARY] [--out FILE]" >&2; exit 2 ;;
  esac
done
as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
missing=()
for p in draco gltfpack; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
command -v node >/dev/null && command -v npm >/dev/null || missing+=(nodejs npm)
if ((${#missing[@]} > 0)); then
  echo "gltf_sizes: installing ${missing[*]}" >&2
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "${missing[@]}" >/dev/null
fi
[ -x "$wfc" ] || { echo "gltf_sizes: no wfc CLI at $wfc (./setup.sh builds it, or --wfc)" >&2; exit 1; }
validator=$root/tests/gltf
[ -f "$validator/node_modules/gltf-validator/package.json" ] ||
  (cd "$validator" && npm ci --no-audit --no-fund --loglevel=error >&2)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/in"
for f in "$corpus"/*.obj; do
  grep -q -m1 -E '^(vt|vn) ' "$f" || continue
  name=$(basename "$f" .obj)
  gltfpack -noq -i "$f" -o "$work/in/$name.glb" >/dev/null 2>&1 || echo "gltf_sizes: gltfpack cannot convert $name.obj: left out" >&2
done
for d in "${extras[@]}"; do
  for f in "$d"/*.glb "$d"/*.gltf; do [ -f "$f" ] && cp "$f" "$work/in/"; done
done

rows=$work/rows.tsv
: >"$rows"
for f in "$work"/in/*; do
  name=$(basename "$f")
  stem=${name%.*}
  summary=$("$wfc" gltf -i "$f" -o "$work/$stem.wfc.glb" --verify 2>&1 >/dev/null) ||
    { echo "gltf_sizes: wfc gltf failed on $name: $summary" >&2; exit 1; }
  compressed=$(printf '%s\n' "$summary" | tail -n 1 | sed -E 's/.* ([0-9]+) of ([0-9]+) primitives compressed/\1 of \2/')
  node "$validator/validate.mjs" "$work/$stem.wfc.glb" >"$work/$stem.report" ||
    { echo "gltf_sizes: glTF-Validator reports errors on wfc's $name:" >&2; cat "$work/$stem.report" >&2; exit 1; }
  draco=-
  if draco_transcoder -i "$f" -o "$work/$stem.draco.glb" -qp 14 -qt 10 -qn 8 -qc 8 >/dev/null 2>&1; then
    draco=$(stat -c %s "$work/$stem.draco.glb")
  fi
  meshopt=- meshopt_gz=-
  if gltfpack -i "$f" -o "$work/$stem.meshopt.glb" -c -vp 14 -vt 10 -vn 8 -vc 8 >/dev/null 2>&1; then
    meshopt=$(stat -c %s "$work/$stem.meshopt.glb")
    meshopt_gz=$(gzip -9 -c "$work/$stem.meshopt.glb" | wc -c)
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$(stat -c %s "$f")" "$compressed" \
    "$(stat -c %s "$work/$stem.wfc.glb")" "$(gzip -9 -c "$work/$stem.wfc.glb" | wc -c)" "$draco" "$meshopt" \
    "$meshopt_gz" >>"$rows"
done

python3 - "$rows" "$out" "$(git -C "$root" rev-parse --short HEAD)" "$corpus" <<'EOF'
import math, sys, datetime
rows_path, out_path, rev, corpus = sys.argv[1:5]
rows = [line.rstrip('\n').split('\t') for line in open(rows_path) if line.strip()]
def geo(pairs):
    logs = [math.log(a / b) for a, b in pairs if a and b]
    return (math.exp(sum(logs) / len(logs)), len(logs)) if logs else (float('nan'), 0)
num = lambda s: int(s) if s not in ('-', '') else None
lines = ['# glTF files: wfc against Draco and meshoptimizer', '',
         f'Written by `bench/gltf_sizes.sh` at git {rev}, {datetime.date.today()}, on the OBJ files of {corpus} that carry '
         'texture coordinates or normals, made GLB by `gltfpack -noq` (float accessors). Same input file for all three; '
         'positions 14 bits, normals 8, texture coordinates 10, colours 8:',
         '', '- wfc: `wfc gltf -i IN -o OUT --verify` (WFC_mesh_compression, level 7); every stream decoded and checked '
         'against its primitive, every output 0 errors in Khronos glTF-Validator.',
         '- Draco: `draco_transcoder -qp 14 -qt 10 -qn 8 -qc 8` (KHR_draco_mesh_compression, Debian draco 1.5.5).',
         '- meshopt: `gltfpack -c -vp 14 -vt 10 -vn 8 -vc 8` (EXT_meshopt_compression, Debian gltfpack 0.18); meshopt\'s '
         'buffers are meant to be gzipped in transit, so its gzip -9 size is given too (and wfc\'s, for the same footing).',
         '', 'Sizes are whole files (JSON, other data and the compressed meshes). Note: Draco welds vertices at one position '
         '(it changes the mesh), gltfpack reindexes; wfc keeps every vertex.', '',
         '| file | input bytes | wfc primitives | wfc bytes | wfc gzip | Draco bytes | meshopt bytes | meshopt gzip | wfc / Draco | wfc gzip / meshopt gzip |',
         '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |']
for r in rows:
    name, inb, prims, w, wgz, d, m, mgz = r
    ratio_d = f'{int(w) / int(d):.3f}' if num(d) else '-'
    ratio_m = f'{int(wgz) / int(mgz):.3f}' if num(mgz) else '-'
    lines.append(f'| {name} | {inb} | {prims} | {w} | {wgz} | {d} | {m} | {mgz} | {ratio_d} | {ratio_m} |')
gd, nd = geo([(num(r[3]), num(r[5])) for r in rows])
gm, nm = geo([(num(r[4]), num(r[7])) for r in rows])
lines += ['', f'Geometric means: wfc / Draco **{gd:.3f}** over {nd} files; wfc gzip / meshopt gzip **{gm:.3f}** over {nm} files.', '']
open(out_path, 'w').write('\n'.join(lines))
print(f'gltf_sizes: wrote {out_path}: wfc/Draco {gd:.3f} ({nd}), wfc/meshopt gzip {gm:.3f} ({nm})')
EOF
