#!/usr/bin/env bash
# Round-trips every mesh of a corpus directory through the wfc CLI and checks
# the decoded file against the original with `wfc compare`:
#   tests/corpus_roundtrip.sh CORPUS_DIR [WFC_BINARY] > report.tsv
# Modes: q=14 canonical, q=11 canonical, q=14 at --level 10 (the vertex stream
# in prediction order where that is smaller, format-spec 9.4), lossless +
# keep-order. Also checks that
# decoding and re-encoding gives the identical stream (canonical streams).
# Not a ctest: a user's clone has no corpus.
set -uo pipefail
corpus=${1:?usage: corpus_roundtrip.sh CORPUS_DIR [WFC_BINARY]}
wfc=${2:-"$(dirname "$0")/../build/codec/wfc"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
printf 'file\tmode\tresult\tvertices\ttriangles\tbytes\tcorrections\tbpv_vertex\tbpv_edge\tbpv_correction\tbpv_winding\tbpv_order\tbpv_hint\tbpv_total\n'
for f in "$corpus"/*.{ply,obj,off,stl}; do
  [ -e "$f" ] || continue
  name=$(basename "$f")
  for mode in q14 q11 q14-level10 lossless-keep-order; do
    case $mode in
      q14) opts=(-q 14) ;;
      q11) opts=(-q 11) ;;
      q14-level10) opts=(-q 14 --level 10) ;;
      lossless-keep-order) opts=(--lossless --keep-order) ;;
    esac
    # compare takes what defines the decoded mesh, not the effort level.
    compare_opts=("${opts[@]}")
    [ "$mode" = q14-level10 ] && compare_opts=(-q 14)
    result=ok
    if ! "$wfc" encode -i "$f" -o "$tmp/a.wfc" "${opts[@]}" --quiet 2>"$tmp/err"; then
      result="encode-failed: $(head -c 200 "$tmp/err")"
    elif ! "$wfc" decode -i "$tmp/a.wfc" -o "$tmp/b.ply" 2>"$tmp/err"; then
      result="decode-failed: $(head -c 200 "$tmp/err")"
    elif ! "$wfc" compare -i "$f" -d "$tmp/b.ply" "${compare_opts[@]}" >/dev/null 2>"$tmp/err"; then
      result="differs: $(head -c 200 "$tmp/err")"
    elif [ "$mode" != lossless-keep-order ]; then
      # decode -> encode must give the identical stream (format-spec 5).
      "$wfc" encode -i "$tmp/b.ply" -o "$tmp/c.wfc" "${opts[@]}" --quiet 2>/dev/null
      cmp -s "$tmp/a.wfc" "$tmp/c.wfc" || result="re-encode-differs"
    fi
    [ "$result" = ok ] || failures=$((failures + 1))
    if [ -s "$tmp/a.wfc" ] && "$wfc" info -i "$tmp/a.wfc" --json >"$tmp/info.json" 2>/dev/null; then
      python3 - "$name" "$mode" "$result" "$tmp/info.json" <<'PY'
import json, sys
name, mode, result, path = sys.argv[1:5]
j = json.load(open(path))
s = j["streams"]
cols = [name, mode, result, j["vertices"], j["triangles"], j["total_bytes"], j["corrections"]]
cols += ["%.3f" % s[k]["bits_per_vertex"] for k in ("vertex", "edge", "correction", "winding", "order", "hint")]
cols.append("%.3f" % j["bits_per_vertex"])
print("\t".join(str(c) for c in cols))
PY
    else
      printf '%s\t%s\t%s\n' "$name" "$mode" "$result"
    fi
    rm -f "$tmp/a.wfc" "$tmp/b.ply" "$tmp/c.wfc"
  done
done
echo "failures: $failures" >&2
[ "$failures" -eq 0 ]
