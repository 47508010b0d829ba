#!/usr/bin/env bash
# The wfc CLI's usage contract (a ctest: tests/CMakeLists.txt): --version,
# --help against README.md, exit codes of usage mistakes, stdin and stdout,
# warnings and --strict, messages that say what is wrong, decode's options
# and the progress display.
#   cli_usage.sh WFC_BINARY SOURCE_DIR
# WFC_CLI_VERBOSE=1 prints every check. Needs bash, coreutils, awk and
# script (util-linux, for a terminal on stderr).
set -uo pipefail
wfc=${1:?usage: cli_usage.sh WFC_BINARY SOURCE_DIR}
src=${2:?usage: cli_usage.sh WFC_BINARY SOURCE_DIR}
wfc=$(cd "$(dirname "$wfc")" && pwd)/$(basename "$wfc")
src=$(cd "$src" && pwd)
readme=$src/README.md
[ -x "$wfc" ] || { echo "cli_usage: $wfc is not executable" >&2; exit 1; }
[ -f "$readme" ] || { echo "cli_usage: no $readme" >&2; exit 1; }
command -v script >/dev/null || { echo "cli_usage: needs script(1) (util-linux) for the terminal checks" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

failures=0
checks=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# run ARGS...: runs wfc, stdout in out.txt, stderr in err.txt, exit code in $rc.
run() {
  checks=$((checks + 1))
  "$wfc" "$@" >out.txt 2>err.txt
  rc=$?
  [ -n "${WFC_CLI_VERBOSE:-}" ] && printf '%s\t%s\t%s\n' "$*" "$rc" "$(head -1 err.txt)"
  return 0
}
want_rc() {  # want_rc CODE WHAT
  [ "$rc" -eq "$1" ] || fail "$2: exit $rc, want $1; stderr: $(head -c 400 err.txt)"
}
want_err() {  # want_err EXTENDED_REGEX WHAT
  grep -qE -- "$1" err.txt || fail "$2: stderr does not match '$1': $(head -c 400 err.txt)"
}
want_no_err() {  # want_no_err EXTENDED_REGEX WHAT
  grep -qE -- "$1" err.txt && fail "$2: stderr matches '$1': $(head -c 400 err.txt)"
  return 0
}

printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >good.off
"$wfc" encode -i good.off -o good.wfc --quiet || fail "encode good.off: exit $?"
"$wfc" decode -i good.wfc -o decoded.ply || fail "decode good.wfc: exit $?"

# ---------------------------------------------------------------------------
# --version comes from the code: the project version and the format version
# the encoder writes (issue 16.2).
run --version
want_rc 0 "wfc --version"
grep -qE '^wfc [0-9]+\.[0-9]+\.[0-9]+ \(format version [0-9]+\)$' out.txt ||
  fail "wfc --version: '$(cat out.txt)' is not 'wfc X.Y.Z (format version N)'"
[ "$(wc -l <out.txt)" -eq 1 ] || fail "wfc --version prints more than one line"
version_format=$(sed -n 's/.*(format version \([0-9]*\))$/\1/p' out.txt)
project_version=$(sed -n 's/^project(wfc VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
grep -q "^wfc $project_version " out.txt || fail "wfc --version does not say the project version $project_version"
"$wfc" info -i good.wfc >info.txt || fail "wfc info good.wfc: exit $?"
info_format=$(sed -n 's/^wfc stream, format version \([0-9]*\)$/\1/p' info.txt)
[ -n "$info_format" ] && [ "$version_format" = "$info_format" ] ||
  fail "wfc --version says format version '$version_format', wfc info of a new stream '$info_format'"
"$wfc" info -i good.wfc --json | grep -q "\"format_version\": $info_format," || fail "info --json disagrees with info"
run --help
grep -qE '^ +wfc --version' out.txt || fail "wfc --help does not list --version"

# ---------------------------------------------------------------------------
# A missing option is a usage error, exit 2, for every command (issue 16.3).
usage_error() {  # usage_error WHAT ARGS... (stdin from good.off)
  local what=$1
  shift
  run "$@" <good.off
  want_rc 2 "$what"
  want_err '^wfc: error: .*--format' "$what"
  want_err '^usage: wfc ' "$what"
  [ ! -e out.wfc ] || fail "$what: left an output file"
  rm -f out.wfc
}
usage_error "encode from stdin without --format" encode -i - -o out.wfc
usage_error "decode to stdout without --format" decode -i good.wfc -o -
usage_error "check from stdin without --format" check -i -
usage_error "compare from stdin without --format" compare -i - -d decoded.ply

# ---------------------------------------------------------------------------
# compare reads a mesh from stdin (issue 16.4).
checks=$((checks + 1))
"$wfc" compare -i - -d decoded.ply --format off <good.off >out.txt 2>err.txt
rc=$?
want_rc 0 "compare -i - --format off"
grep -q '^equal:' out.txt || fail "compare -i -: stdout lacks 'equal:': $(cat out.txt)"
checks=$((checks + 1))
"$wfc" compare -i good.off -d - --format ply <decoded.ply >out.txt 2>err.txt
rc=$?
want_rc 0 "compare -d - --format ply"
run compare -i - -d - --format off
want_rc 2 "compare with both inputs on stdin"

# ---------------------------------------------------------------------------
# README's command lines and exit codes are the --help texts' (issue 16.5).
# The command lines: README's first code block under "## The command line",
# one command per line starting with "wfc ", continued by indented lines.
awk '/^## The command line/ {in_section = 1; next}
     in_section && /^```/ {if (in_block) exit; in_block = 1; next}
     in_block {sub(/#.*/, ""); print}' "$readme" >readme_commands.txt
options_of() {  # the options (-x, --name) named in stdin, one per line, sorted
  grep -oE -- '(^|[][ |(])--?[a-z][a-z-]*' | sed 's/^[][ |(]*//' | sort -u
}
commands=$(grep -oE '^wfc [a-z]+' readme_commands.txt | cut -d' ' -f2)
[ "$(echo "$commands" | wc -w)" -ge 6 ] || fail "README's command block lists only: $commands"
"$wfc" --help >top_help.txt
for command in $commands; do
  awk -v c="$command" '/^wfc / {on = ($2 == c)} on' readme_commands.txt | options_of >readme_options.txt
  # The help: its usage lines and the option lines ("  -x ..." at two spaces).
  "$wfc" "$command" --help >help.txt || fail "wfc $command --help: exit $?"
  awk '/^usage:/ {on = 1; print; next} on && /^ +\[/ {print; next} {on = 0} /^  -/ {print $1}' help.txt |
    options_of >help_options.txt
  diff readme_options.txt help_options.txt >diff.txt ||
    fail "README's 'wfc $command' line and 'wfc $command --help' differ (< README, > help): $(tr '\n' ' ' <diff.txt)"
  # And the command's line in 'wfc --help'.
  awk -v c="$command" '/^  [a-z]+ / {on = ($1 == c)} /^[^ ]/ || /^$/ {on = 0} on' top_help.txt | options_of >top_options.txt
  diff readme_options.txt top_options.txt >diff.txt ||
    fail "README's 'wfc $command' line and its line in 'wfc --help' differ (< README, > help): $(tr '\n' ' ' <diff.txt)"
done
# The exit codes: README's table rows against the "exit codes:" part of
# 'wfc --help': the same codes, the library errors by number and name.
awk '/^### Exit codes/ {on = 1; next} on && /^#/ {exit} on && /^\| [0-9]/' "$readme" >readme_exit.txt
awk '/^exit codes:/ {on = 1; next} on && /^[^ ]/ {exit} on' top_help.txt >help_exit.txt
[ -s help_exit.txt ] || fail "wfc --help has no 'exit codes:' part"
grep -oE '^\| [0-9]+ ' readme_exit.txt | tr -d '| ' | sort -n >readme_codes.txt
grep -oE '^  [0-9]+ ' help_exit.txt | tr -d ' ' | sort -n >help_codes.txt
diff readme_codes.txt help_codes.txt >diff.txt || fail "exit codes in README and --help differ: $(tr '\n' ' ' <diff.txt)"
grep -oE '\b[0-9]{2} [a-z_]+' readme_exit.txt | sort -u >readme_errors.txt
grep -oE '\b[0-9]{2} [a-z_]+' help_exit.txt | sort -u >help_errors.txt
[ "$(wc -l <readme_errors.txt)" -ge 15 ] || fail "README's exit-code table names only $(wc -l <readme_errors.txt) library errors"
diff readme_errors.txt help_errors.txt >diff.txt ||
  fail "library exit codes in README and --help differ: $(tr '\n' ' ' <diff.txt)"

# ---------------------------------------------------------------------------
# The output may not be the input: through the same name, another name, a
# symbolic or a hard link (issue 16.7). The input keeps its bytes.
cp good.off same.off
ln -s same.off symlink.off
ln same.off hardlink.off
for out in same.off ./same.off "$tmp/same.off" symlink.off hardlink.off; do
  run encode -i same.off -o "$out"
  want_rc 11 "encode -i same.off -o $out"
  want_err '^wfc: error: .*input.*same\.off.*\(invalid_argument\)$' "encode -i same.off -o $out"
  cmp -s same.off good.off || { fail "encode -i same.off -o $out changed the input"; cp good.off same.off; }
done
cp good.wfc stream.ply
run decode -i stream.ply -o stream.ply
want_rc 11 "decode -i stream.ply -o stream.ply"
cmp -s stream.ply good.wfc || fail "decode -i stream.ply -o stream.ply changed the input"
run encode -i - -o - --format off <good.off
want_rc 0 "encode -i - -o - (stdin and stdout are not one file)"

# ---------------------------------------------------------------------------
# Messages that say what is wrong (issue 16.9).
run encode -i good.off -o missing-dir/out.wfc
want_rc 23 "output in a missing folder"
want_err "missing-dir.*does not exist" "output in a missing folder"
want_no_err "temporary" "output in a missing folder"
mkdir folder.off
run encode -i folder.off -o out.wfc
want_rc 23 "a folder as input"
want_err "folder\.off: .*is a directory" "a folder as input"
for ext in drc xyz; do
  cp good.off "mesh.$ext"
  run encode -i "mesh.$ext" -o out.wfc
  want_rc 24 "encode -i mesh.$ext"
  want_err "mesh\.$ext: .*\.ply.*\.obj.*\.off.*\.stl.*\.gltf.*\.glb" "encode -i mesh.$ext (lists the supported extensions)"
done
# glTF is read: an OFF named .gltf or .glb is a malformed glTF (exit 25).
for ext in gltf glb; do
  cp good.off "mesh.$ext"
  run encode -i "mesh.$ext" -o out.wfc
  want_rc 25 "encode -i mesh.$ext (an OFF file)"
done
for pair in drc:Draco; do
  cp good.off "mesh.${pair%%:*}"
  run encode -i "mesh.${pair%%:*}" -o out.wfc
  want_err "${pair#*:}" "encode -i mesh.${pair%%:*} (names the format)"
done
run decode -i good.wfc -o out.xyz
want_rc 24 "decode -o out.xyz"
want_err "\.ply.*\.obj.*\.off.*\.stl" "decode -o out.xyz (lists the supported extensions)"
printf 'DRACO\x02\x02\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00' >mesh.drc
run decode -i mesh.drc -o out.ply
want_rc 15 "decode -i mesh.drc"
want_err '^wfc: error: mesh\.drc: .*Draco.*not a wfc stream.*\(bad_magic\)$' "decode -i mesh.drc"
run decode -i good.off -o out.ply
want_err '^wfc: error: good\.off: .*OFF.*not a wfc stream.*\(bad_magic\)$' "decode -i good.off"

# ---------------------------------------------------------------------------
# OBJ messages count as the file does, from 1 (issue 16.6).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4 5\n' >index-5.obj
run encode -i index-5.obj -o out.wfc
want_rc 12 "OBJ index 5 of 4 vertices"
want_err "line 5: vertex index 5 out of range" "OBJ index 5 of 4 vertices"

# ---------------------------------------------------------------------------
# What the loader skips, drops or changes is a warning naming the count and
# the first line; --strict refuses it with exit 26 (issues 16.1, 16.8).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nF 1 2 3\n' >typo.obj
run encode -i typo.obj -o out.wfc
want_rc 0 "OBJ with a typo"
want_err '^wfc: warning: typo\.obj: 1 line .*line 4.*\(unknown_lines\)$' "OBJ with a typo"
rm -f out.wfc
run encode -i typo.obj -o out.wfc --strict
want_rc 26 "OBJ with a typo, --strict"
want_err '^wfc: warning: typo\.obj: .*\(unknown_lines\)$' "OBJ with a typo, --strict"
want_err '^wfc: error: typo\.obj: .*--strict.*\(strict_violation\)$' "OBJ with a typo, --strict"
[ ! -e out.wfc ] || fail "encode --strict of a file with warnings wrote an output"
run check -i typo.obj --strict
want_rc 26 "check --strict of an OBJ with a typo"
# vt and vn are kept when each vertex has one; with seams (a vertex with two)
# they are dropped, and the warning says why.
printf 'v 0 0 0\nvt 0 0\nvn 0 0 1\nv 1 0 0\nv 0 1 0\nf 1/1/1 2/1/1 3/1/1\n' >attributes.obj
run encode -i attributes.obj -o out.wfc --quiet --strict
want_rc 0 "OBJ with one vt and vn per vertex, --strict"
[ ! -s err.txt ] || fail "OBJ with one vt and vn per vertex printed: $(cat err.txt)"
printf 'v 0 0 0\nvt 0 0\nvn 0 0 1\nv 1 0 0\nv 0 1 0\nvt 1 1\nvn 1 0 0\nf 1/1/1 2/1/1 3/1/1\nf 1/2/2 3/1/1 2/1/1\n' >seams.obj
run encode -i seams.obj -o out.wfc --quiet
want_rc 0 "OBJ with seams, --quiet"
want_err '^wfc: warning: seams\.obj: 1 vertex added at seams and creases.*line 9 \(vertex 1: vt 1 and vt 2\).*3 v lines give 4 vertices \(vertices_split\)$' "OBJ seams split"
run decode -i out.wfc -o seams-back.obj
run compare -i seams.obj -d seams-back.obj
want_rc 0 "OBJ with seams: the split mesh, its vt and vn included, round-trips"
run encode -i seams.obj -o out.wfc --quiet --strict
want_rc 26 "OBJ with seams, --strict (the vertex count is not the file's)"
printf 'v 123456.789012 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >precise.obj
run encode -i precise.obj -o out.wfc --lossless
want_rc 0 "--lossless of a coordinate float32 cannot hold"
want_err '^wfc: warning: precise\.obj: 1 coordinate.*float32.*line 1.*\(precision_narrowed\)$' "--lossless narrowing"
run encode -i precise.obj -o out.wfc --lossless --strict
want_rc 26 "--lossless --strict of a coordinate float32 cannot hold"
# Quantized, the grid step (7.5 here) is far above float32's rounding: no word.
run encode -i precise.obj -o out.wfc
want_rc 0 "quantized encode of precise.obj"
want_no_err 'precision_narrowed' "quantized encode of precise.obj"
# Far from the origin float32 is coarser than the grid: said even when quantized.
printf 'v 4000000.4 0 0\nv 4000010.1 0 0\nv 4000000.4 10 0\nf 1 2 3\n' >far.obj
run encode -i far.obj -o out.wfc
want_err '^wfc: warning: far\.obj: 3 coordinates.*\(precision_narrowed\)$' "coordinates far from the origin"
run encode -i - -o out.wfc --format off --strict --quiet <good.off
want_rc 0 "--strict on a clean file"
[ ! -s err.txt ] || fail "--strict on a clean file printed: $(cat err.txt)"

# ---------------------------------------------------------------------------
# decode --quiet and --ascii (issue 16.11).
run decode -i good.wfc -o quiet.off --quiet
want_rc 0 "decode --quiet"
[ ! -s err.txt ] || fail "decode --quiet printed: $(cat err.txt)"
run decode -i good.wfc -o ascii.ply --ascii
want_rc 0 "decode --ascii to PLY"
[ "$(sed -n 2p ascii.ply 2>/dev/null)" = "format ascii 1.0" ] || fail "decode --ascii did not write an ASCII PLY: $(head -3 ascii.ply)"
run compare -i good.off -d ascii.ply
want_rc 0 "compare with the ASCII PLY"
run decode -i good.wfc -o ascii.stl --ascii
want_rc 0 "decode --ascii to STL"
head -1 ascii.stl | grep -q '^solid' || fail "decode --ascii did not write an ASCII STL"
# STL keeps no vertex identity (compare cannot match it): the ASCII and the
# binary STL must hold the same mesh, the same stream when encoded again.
"$wfc" decode -i good.wfc -o binary.stl && "$wfc" encode -i binary.stl -o binary-stl.wfc --quiet &&
  "$wfc" encode -i ascii.stl -o ascii-stl.wfc --quiet && cmp -s binary-stl.wfc ascii-stl.wfc ||
  fail "the ASCII STL does not hold the binary STL's mesh"
run decode -i good.wfc -o - --format ply --ascii
grep -q '^format ascii 1.0$' out.txt || fail "decode -o - --format ply --ascii did not write an ASCII PLY"

# decode --max-memory (issue 12: the memory budget, raisable from the CLI).
# good.wfc's counts alone take more than 1 MiB (format-spec 13).
run decode -i good.wfc -o budget.off --max-memory 1M
want_rc 21 "decode --max-memory 1M"
want_err 'max_memory_bytes.*raise it with --max-memory' "decode --max-memory 1M"
[ ! -e budget.off ] || fail "decode past the memory budget wrote budget.off"
run decode -i good.wfc -o budget.off --max-memory 1048577K
want_rc 0 "decode --max-memory 1048577K"
cmp -s budget.off quiet.off || fail "decode --max-memory 1048577K wrote another mesh than the default"
for bad in 0 -5 12Q 1.5G '' M 99999999999999999999; do
  run decode -i good.wfc -o budget.off --max-memory "$bad"
  want_rc 2 "decode --max-memory '$bad'"
  want_err 'max-memory' "decode --max-memory '$bad'"
done

# ---------------------------------------------------------------------------
# Vertex attributes (issue 13): the bits flags, info, what decode cannot
# write, --no-attributes, normals that are not unit vectors.
cat >attr.ply <<'PLY'
ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
property float nx
property float ny
property float nz
property uchar red
property uchar green
property uchar blue
property float quality
element face 4
property list uchar int vertex_indices
end_header
0 0 0 -0.57735 -0.57735 -0.57735 255 0 0 0.5
1 0 0 1 0 0 0 255 0 1.5
0 1 0 0 2 0 0 0 255 2.5
0 0 1 0 0 1 9 9 9 3.5
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
PLY
run encode -i attr.ply -o attr.wfc -qn 10 -qg 12
want_rc 0 "encode attr.ply"
want_err 'warning: attr\.ply: 1 normal of attribute .normal. is not a unit vector .*\(normals_rescaled\)$' "a normal of length 2"
run info -i attr.wfc
for row in 'normal .* octahedral 10 bits' 'color .* integer' 'quality .* grid 12 bits'; do
  grep -qE "$row" out.txt || fail "info lists no attribute row matching '$row': $(cat out.txt)"
done
run info -i attr.wfc --json
grep -q '"attributes": \[{"name": "normal", "kind": "normal", "type": "float32", "components": 3, "coding": "octahedral", "bits": 10' out.txt ||
  fail "info --json lists no normal attribute: $(cat out.txt)"
run decode -i attr.wfc -o attr-back.ply
want_rc 0 "decode attr.wfc to PLY"
[ ! -s err.txt ] || fail "decode to PLY warned: $(cat err.txt)"
run compare -i attr.ply -d attr-back.ply -qn 10 -qg 12
want_rc 0 "compare the PLY with attributes"
"$wfc" encode -i attr.ply -o coarse.wfc -qn 3 --quiet 2>/dev/null && "$wfc" decode -i coarse.wfc -o coarse.ply ||
  fail "encode and decode at -qn 3"
run compare -i attr.ply -d coarse.ply
want_rc 12 "compare normals of -qn 3 against the default -qn 8 bound"
want_err "attribute 0 \('normal'\)" "compare names the attribute that differs"
run decode -i attr.wfc -o attr-back.obj
want_rc 0 "decode attr.wfc to OBJ"
want_err "warning: attr-back\.obj: .*attribute 'quality' .*not written.*\(properties_dropped\)$" "OBJ has no place for 'quality'"
run encode -i attr.ply -o attr.wfc --strict
want_rc 26 "encode --strict with a normal of length 2"
run encode -i attr.ply -o attr.wfc --strict -qn 0
want_rc 0 "encode --strict -qn 0 (normals bit for bit)"
run encode -i attr.ply -o bare.wfc --no-attributes --strict
want_rc 0 "encode --no-attributes"
run info -i bare.wfc --json
grep -q '"attributes": \[\]' out.txt || fail "--no-attributes left attributes: $(cat out.txt)"
# --weld merges copies with equal position and attributes only: a quad split
# into two triangles of its own vertices (6 at 4 positions), one corner's copy
# with another texture coordinate (a seam), so 5 vertices are left.
printf 'OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n' >split.off
run encode -i split.off -o split.wfc --weld
want_rc 0 "encode --weld"
want_err '^wfc: welded: 2 vertices merged .*, 4 left$' "encode --weld names the merged vertices"
run decode -i split.wfc -o split-back.off
want_rc 0 "decode a welded stream"
grep -q '^4 2 ' split-back.off || fail "--weld: the decoded quad is not 4 vertices, 2 faces: $(head -3 split-back.off | tr '\n' ' ')"
run compare -i split.off -d split-back.off
[ "$rc" -ne 0 ] || fail "compare of a welded decode against its input says equal"
run encode -i split.off -o split.wfc
want_no_err 'welded' "encode without --weld welds nothing"
printf 'STOFF\n6 2 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 0 0 0.5 0\n1 1 0 1 1\n0 1 0 0 1\n3 0 1 2\n3 3 4 5\n' >seam.off
run encode -i seam.off -o seam.wfc --weld
want_rc 0 "encode --weld with texture coordinates"
want_err '^wfc: welded: 1 vertices merged .*, 5 left$' "--weld keeps copies whose texture coordinates differ"
for bad in '-qn 1' '-qn 17' '-qt 31' '-qc -1' '-qg x'; do
  run encode -i attr.ply -o attr.wfc $bad
  want_rc 2 "encode $bad"
  want_err "${bad%% *} takes" "encode $bad"
done

# ---------------------------------------------------------------------------
# Progress on a terminal for meshes over a million faces, never in a pipe,
# with --quiet or on small meshes (issue 16.11). script(1) gives wfc a
# terminal; its typescript goes to /dev/null and the terminal's text to
# stdout.
awk 'BEGIN {n = 710; printf "OFF\n%d %d 0\n", n * n, 2 * (n - 1) * (n - 1)
            for (j = 0; j < n; j++) for (i = 0; i < n; i++) printf "%d %d %d\n", i, j, (i * j) % 7
            for (j = 0; j < n - 1; j++) for (i = 0; i < n - 1; i++) {a = j * n + i
              printf "3 %d %d %d\n3 %d %d %d\n", a, a + 1, a + n + 1, a, a + n + 1, a + n}}' >big.off
on_terminal() {  # on_terminal ARGS...: wfc ARGS on a terminal, its text in tty.txt
  checks=$((checks + 1))
  local quoted
  printf -v quoted '%q ' "$wfc" "$@"
  script -qec "$quoted" /dev/null >tty.txt 2>&1 </dev/null
}
has_progress() { grep -q $'\r' "$1" && grep -qE '[0-9]+%' "$1"; }
on_terminal encode -i big.off -o big.wfc --level 0
has_progress tty.txt || fail "encode of 1005362 faces on a terminal showed no progress: $(head -c 300 tty.txt | cat -v)"
grep -q 'encoded 504100 vertices' tty.txt || fail "encode on a terminal lost its summary: $(cat -v tty.txt | head -c 300)"
on_terminal decode -i big.wfc -o big.ply
has_progress tty.txt || fail "decode of 1005362 faces on a terminal showed no progress: $(head -c 300 tty.txt | cat -v)"
on_terminal encode -i big.off -o big.wfc --level 0 --quiet
has_progress tty.txt && fail "encode --quiet on a terminal showed progress"
on_terminal decode -i big.wfc -o big.ply --quiet
has_progress tty.txt && fail "decode --quiet on a terminal showed progress"
on_terminal encode -i good.off -o out.wfc
has_progress tty.txt && fail "encode of one triangle showed progress"
run encode -i big.off -o big.wfc --level 0
has_progress err.txt && fail "encode with stderr in a file showed progress"

echo "cli_usage: $checks checks, $failures failure(s)"
[ "$failures" -eq 0 ]
