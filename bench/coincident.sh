#!/usr/bin/env bash
# The coincident-vertex families (bench/coincident.cpp) through wfc and
# Debian's draco_encoder, on the same PLY files: a markdown table of bytes per
# mesh and q, wfc's bytes per stream, Draco cl 7, and wfc on the welded twin
# (COINCIDENT.md has the results and the commands).
#
#   bench/coincident.sh BUILD_DIR [OUT_DIR] [WFC_ENCODE_FLAGS...]
#
# BUILD_DIR holds codec/wfc and bench/wfc_coincident_meshes. Every wfc stream
# is decoded and compared with its input (wfc compare) before it is counted.
set -euo pipefail
build=${1:?usage: bench/coincident.sh BUILD_DIR [OUT_DIR] [WFC_ENCODE_FLAGS...]}
out=${2:-/tmp/wfc_coincident}
shift $(( $# >= 2 ? 2 : 1 ))
wfc=$build/codec/wfc
mkdir -p "$out"
"$build/bench/wfc_coincident_meshes" "$out" >&2
command -v draco_encoder >/dev/null || { echo "draco_encoder missing (apt-get install draco)" >&2; exit 1; }

bytes() { stat -c %s "$1"; }
streams() {  # vertex edge correction winding hint bytes of a stream
  "$wfc" info -i "$1" --json | python3 -c '
import json, sys
s = json.load(sys.stdin)["streams"]
print(" ".join(str(s[k]["bytes"]) for k in ("vertex", "edge", "correction", "winding", "hint")))'
}

echo "| mesh | V | positions | q | wfc | vertex | edge | corr | wind | hint | Draco cl 7 | wfc / Draco | wfc welded | wfc welded / Draco |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for ply in "$out"/*.ply; do
  name=$(basename "$ply" .ply)
  case $name in *-welded) continue ;; esac
  welded=$out/$name-welded.ply
  v=$(python3 -c 'import sys; f=open(sys.argv[1],"rb").read(400).decode("latin1"); print(f.split("element vertex ")[1].split()[0])' "$ply")
  p=$(python3 -c 'import sys; f=open(sys.argv[1],"rb").read(400).decode("latin1"); print(f.split("element vertex ")[1].split()[0])' "$welded")
  for q in 11 14; do
    "$wfc" encode -i "$ply" -o "$out/$name.q$q.wfc" -q "$q" --quiet "$@"
    "$wfc" decode -i "$out/$name.q$q.wfc" -o "$out/$name.q$q.decoded.ply" --quiet
    "$wfc" compare -i "$ply" -d "$out/$name.q$q.decoded.ply" -q "$q" >/dev/null
    "$wfc" encode -i "$welded" -o "$out/$name-welded.q$q.wfc" -q "$q" --quiet "$@"
    draco_encoder -i "$ply" -o "$out/$name.q$q.drc" -cl 7 -qp "$q" >/dev/null
    w=$(bytes "$out/$name.q$q.wfc")
    ww=$(bytes "$out/$name-welded.q$q.wfc")
    d=$(bytes "$out/$name.q$q.drc")
    read -r sv se sc sw sh < <(streams "$out/$name.q$q.wfc")
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %s | %.2f |\n' \
      "$name" "$v" "$p" "$q" "$w" "$sv" "$se" "$sc" "$sw" "$sh" "$d" \
      "$(python3 -c "print($w/$d)")" "$ww" "$(python3 -c "print($ww/$d)")"
  done
done
