#!/usr/bin/env bash
# The wfc CLI against bad inputs (a ctest: tests/CMakeLists.txt).
#   cli_bad_inputs.sh WFC_BINARY GOLDEN_DIR
# For every bad mesh file given to `wfc encode`, and every must-fail stream
# (GOLDEN_DIR/must-fail/) given to `wfc decode`: the exit code is 10 + the
# wfc::Error the case names, stderr says "wfc: error: <file>: ... (<name>)",
# and no output file is left behind: none when there was none, and a
# pre-existing output file keeps its bytes. No temporary file is left either.
# WFC_CLI_VERBOSE=1 lists every case with its exit code and message.
# Bash and coreutils only: the bad files are written with printf.
set -uo pipefail
wfc=${1:?usage: cli_bad_inputs.sh WFC_BINARY GOLDEN_DIR}
golden=${2:?usage: cli_bad_inputs.sh WFC_BINARY GOLDEN_DIR}
# Absolute paths: the cases run in a scratch directory.
wfc=$(cd "$(dirname "$wfc")" && pwd)/$(basename "$wfc")
golden=$(cd "$golden" && pwd)
[ -x "$wfc" ] || { echo "cli_bad_inputs: $wfc is not executable" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

failures=0
cases=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

declare -A code_of=(
  [invalid_argument]=11 [invalid_mesh]=12 [unrepresentable]=13 [truncated]=14 [bad_magic]=15
  [unsupported_version]=16 [reserved_bits_set]=17 [checksum_mismatch]=18 [corrupt_stream]=19
  [trailing_bytes]=20 [limit_exceeded]=21 [decompression_failed]=22 [io_error]=23
  [unsupported_file_format]=24 [malformed_file]=25)

# expect ERROR_NAME NAMED OUTPUT -- wfc ARGS...
# Runs twice: without OUTPUT, then with a pre-existing OUTPUT that must keep
# its bytes. NAMED is the text stderr must contain (the file's name).
expect() {
  local name=$1 named=$2 out=$3
  shift 4
  local want=${code_of[$name]}
  cases=$((cases + 1))
  for pre_existing in no yes; do
    # (An output in a missing directory cannot pre-exist.)
    [ "$pre_existing" = yes ] && [ ! -d "$(dirname "$out")" ] && continue
    rm -f "$out"
    [ "$pre_existing" = yes ] && printf 'keep me\n' >"$out"
    "$wfc" "$@" 2>stderr.txt >/dev/null
    local rc=$?
    local what="wfc $* (output $([ $pre_existing = yes ] && echo existed || echo absent))"
    # WFC_CLI_VERBOSE=1: list every case with its exit code and message.
    [ -n "${WFC_CLI_VERBOSE:-}" ] && [ "$pre_existing" = no ] && printf '%s\t%s\t%s\n' "$*" "$rc" "$(head -1 stderr.txt)"
    [ "$rc" -eq "$want" ] || fail "$what: exit $rc, want $want ($name); stderr: $(head -c 300 stderr.txt)"
    grep -q "^wfc: error: .*($name)\$" stderr.txt || fail "$what: stderr lacks 'wfc: error: ... ($name)': $(head -c 300 stderr.txt)"
    grep -qF -- "$named" stderr.txt || fail "$what: stderr does not name '$named': $(head -c 300 stderr.txt)"
    if [ "$pre_existing" = yes ]; then
      [ "$(cat "$out" 2>/dev/null)" = "keep me" ] || fail "$what: the pre-existing output file was changed"
    else
      [ ! -e "$out" ] || fail "$what: left an output file"
    fi
    compgen -G "$out.tmp-*" >/dev/null && fail "$what: left a temporary file: $(echo "$out".tmp-*)"
  done
}

# ---------------------------------------------------------------------------
# Bad mesh files for `wfc encode`.

ply_header() {  # ply_header FORMAT VERTICES FACES
  printf 'ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\n' "$1" "$2"
  printf 'element face %s\nproperty list uchar int vertex_indices\nend_header\n' "$3"
}
xyz='\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
nan_xyz='\x00\x00\xc0\x7f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
face012='\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00'
stl_binary() {  # stl_binary COUNT_BYTES TRIANGLE_XYZ
  printf '%080d' 0
  printf '%b' "$1"
  printf '%b' '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00'"$2"'\x00\x00'
}

printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >good.off
{ ply_header binary_little_endian 3 1; printf '%b' "$xyz$face012"; } >good-binary.ply
stl_binary '\x01\x00\x00\x00' "$xyz" >good-binary.stl

: >empty.ply; : >empty.obj; : >empty.off; : >empty.stl
mkdir directory.off
cp good.off no-extension
cp good.off unknown-extension.xyz
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n' >no-end-header.ply
head -c 300 /dev/zero | tr '\0' 'z' >not-a-ply.ply
ply_header binary_little_endian 1000000000 1 >vertex-count-beyond-file.ply
head -c -3 good-binary.ply >truncated-binary.ply
{ ply_header binary_little_endian 3 1; printf '%b' "$nan_xyz$face012"; } >nan-binary.ply
{ ply_header binary_little_endian 3 1; printf '%b' "$xyz"'\x03\x00\x00\x00\x00\x01\x00\x00\x00\x05\x00\x00\x00'; } >index-out-of-range-binary.ply
{ ply_header binary_little_endian 3 1; printf '%b' "$xyz"'\x03\x00\x00\x00\x00\x01\x00\x00\x00\xff\xff\xff\xff'; } >negative-index-binary.ply
{ ply_header binary_little_endian 3 1; printf '%b' "$xyz"'\x02\x00\x00\x00\x00\x01\x00\x00\x00'; } >two-corners-binary.ply
{ ply_header ascii 3 1; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n'; } >index-out-of-range-ascii.ply
{ ply_header ascii 3 1; printf '0 0 0\n1 0 0\n0 1 0\n'; } >face-missing-ascii.ply
head -c 110 good-binary.stl >truncated-binary.stl
stl_binary '\x40\x42\x0f\x00' "$xyz" >facet-count-beyond-file.stl
stl_binary '\x01\x00\x00\x00' "$nan_xyz" >nan-binary.stl
printf 'solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex inf 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n' >infinite-ascii.stl
printf 'solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n' >truncated-ascii.stl
printf 'OFF\n1000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >counts-beyond-file.off
printf 'OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >broken-header.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >index-out-of-range.off
printf 'OFF\n3 1 0\ninf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >infinite.off
printf 'OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >nan.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n' >two-corners.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' >index-out-of-range.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n' >relative-index-out-of-range.obj
printf 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >nan.obj
printf 'v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >infinite.obj
printf 'v 0 0 0\nv 1 0 0\nf 1 2\n' >two-corners.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n' >bad-face.obj

# The good files encode: the cases below fail for their own reason.
for f in good.off good-binary.ply good-binary.stl; do
  "$wfc" encode -i "$f" -o good.wfc --quiet || fail "encode $f: exit $?"
done

encode_fails() {  # encode_fails ERROR FILE [OPTIONS...]
  local name=$1 file=$2
  shift 2
  expect "$name" "$file" out.wfc -- encode -i "$file" -o out.wfc "$@"
}
encode_fails io_error missing.off
encode_fails io_error directory.off
encode_fails unsupported_file_format no-extension
encode_fails unsupported_file_format unknown-extension.xyz
for f in empty.ply empty.obj empty.off empty.stl no-end-header.ply not-a-ply.ply vertex-count-beyond-file.ply \
         truncated-binary.ply face-missing-ascii.ply truncated-binary.stl facet-count-beyond-file.stl \
         truncated-ascii.stl counts-beyond-file.off broken-header.off bad-face.obj; do
  encode_fails malformed_file "$f"
done
for f in nan-binary.ply index-out-of-range-binary.ply negative-index-binary.ply two-corners-binary.ply \
         index-out-of-range-ascii.ply nan-binary.stl infinite-ascii.stl index-out-of-range.off infinite.off nan.off \
         two-corners.off index-out-of-range.obj relative-index-out-of-range.obj nan.obj infinite.obj two-corners.obj; do
  encode_fails invalid_mesh "$f"
done
# Encoder errors name the input file too.
encode_fails unrepresentable good.off --grid 0,0,0,1e-30

# Bytes that are not the format at all are malformed, not an empty mesh:
# binary bytes in a text format, another format's signature, a text with no
# statement of the format. The message says what the bytes look like.
cp good-binary.ply ply-bytes.obj
cp good-binary.stl stl-bytes.off
printf 'glTF\x02\x00\x00\x00\x14\x00\x00\x00\x00\x00\x00\x00JSON' >glb.obj
printf 'DRACO\x02\x02\x01\x01\x00\x00\x00\x00' >draco.obj
printf '{\n  "asset": {"version": "2.0"},\n  "meshes": []\n}\n' >gltf.obj
{ ply_header ascii 3 1; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n'; } >ascii-ply.obj
cp good.off off-text.obj
printf 'these are words\nnot statements\n' >words.obj
cp good.wfc wfc-stream.obj
cp good.wfc wfc-stream.ply
declare -A content_of=([ply-bytes.obj]=binary [stl-bytes.off]=binary [glb.obj]=glTF [draco.obj]=Draco
                       [gltf.obj]=glTF [ascii-ply.obj]=PLY [off-text.obj]="OFF file" [words.obj]="no OBJ statement"
                       [wfc-stream.obj]="wfc stream" [wfc-stream.ply]="wfc stream")
for f in "${!content_of[@]}"; do
  encode_fails malformed_file "$f"
  grep -qF -- "${content_of[$f]}" stderr.txt || fail "encode -i $f: stderr does not say '${content_of[$f]}': $(cat stderr.txt)"
done
expect malformed_file good-binary.ply out.wfc -- encode -i good-binary.ply -o out.wfc --format obj
expect io_error "missing-dir/out.wfc" missing-dir/out.wfc -- encode -i good.off -o missing-dir/out.wfc

# ---------------------------------------------------------------------------
# Corrupt streams for `wfc decode` (and the header errors for `wfc info`).

n_must_fail=0
for f in "$golden"/must-fail/*.wfc; do
  [ -e "$f" ] || continue
  n_must_fail=$((n_must_fail + 1))
  base=$(basename "$f" .wfc)
  name=${base%%-*}
  expect "$name" "$f" out.ply -- decode -i "$f" -o out.ply
  # info reads the header only: its errors are the header's.
  "$wfc" info -i "$f" >/dev/null 2>stderr.txt
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq "${code_of[$name]}" ] || fail "wfc info -i $f: exit $rc, want 0 or ${code_of[$name]}"
done
[ "$n_must_fail" -ge 80 ] || fail "only $n_must_fail must-fail streams in $golden/must-fail"
expect io_error missing.wfc out.ply -- decode -i missing.wfc -o out.ply
expect bad_magic good.off out.ply -- decode -i good.off -o out.ply
expect unsupported_file_format out.xyz out.xyz -- decode -i good.wfc -o out.xyz
expect io_error "missing-dir/out.off" missing-dir/out.off -- decode -i good.wfc -o missing-dir/out.off
expect truncated stdin out.off -- decode -i - -o out.off </dev/null

# A good stream decodes over a pre-existing file (the atomic rename).
printf 'old\n' >out.off
"$wfc" decode -i good.wfc -o out.off || fail "decode good.wfc: exit $?"
head -1 out.off | grep -q '^OFF' || fail "decode good.wfc did not replace out.off"

echo "cli_bad_inputs: $cases cases, $failures failure(s)"
[ "$failures" -eq 0 ]
