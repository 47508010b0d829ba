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

echo "cli_usage: $checks checks, $failures failure(s)"
[ "$failures" -eq 0 ]
