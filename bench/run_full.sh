#!/usr/bin/env bash
# The full benchmark: build wfc_bench (Release), run it on the corpus, the
# generated families and the large subdivided meshes, and plot. Writes
# bench/RESULTS.md (with target 5 of wfc_reconstruction_speed appended),
# bench/results.csv and bench/*.png. About 30-40 minutes on
# 2 cores. Then wfc_bench_attributes (about a minute): bench/ATTRIBUTES.md,
# bench/attributes.csv and bench/attributes_*.png.
#   bench/run_full.sh [CORPUS_DIR]          (default /work/shared/corpus)
# Environment: WFC_BENCH_BUILD (build dir, default /tmp/bench_build),
# WFC_BENCH_CMAKE_ARGS (extra cmake arguments, e.g. -DWFC_BUILD_TESTS=OFF).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
corpus="${1:-/work/shared/corpus}"
build="${WFC_BENCH_BUILD:-/tmp/bench_build}"

# shellcheck disable=SC2086  # WFC_BENCH_CMAKE_ARGS is a list of arguments
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${WFC_BENCH_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)" --target wfc_bench wfc_bench_attributes wfc_reconstruction_speed

rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$root" status --porcelain -- codec 2>/dev/null)" ]; then
  rev="$rev with uncommitted changes in codec/"
fi
"$build/bench/wfc_bench" --corpus "$corpus" --families --large --out "$here" --note "git $rev"
# Issue 12's target 5 on the sizes of the large meshes (arm.obj Loop-subdivided
# 2, 3 and 4 times: 266k, 1.06M and 4.25M faces), appended to RESULTS.md.
{
  printf '\n## Target 5: edge graph + listing + reconstruction throughput\n\n'
  printf 'What the decoder does after reading the edge stream, timed alone (median of 5 runs, one core), on the canonical vertex order a stream carries; `wfc_reconstruction_speed %s/arm.obj --steps 2,3,4 --target5` (bench/reconstruction_speed.cpp).\n\n' "$corpus"
  "$build/bench/wfc_reconstruction_speed" "$corpus/arm.obj" --steps 2,3,4 --target5
} >> "$here/RESULTS.md"
python3 "$here/plot.py" "$here/results.csv"
"$build/bench/wfc_bench_attributes" --corpus "$corpus" --runs 9 --out "$here" --note "git $rev"
python3 "$here/plot_attributes.py" "$here/attributes.csv"
