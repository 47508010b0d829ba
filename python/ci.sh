#!/usr/bin/env bash
# CI of the Python package, from this checkout, in a fresh virtual environment under a
# temporary directory:
#   1. build the wheel (pip wheel ./python: scikit-build-core + nanobind, the system CMake)
#   2. make it self-contained: auditwheel repair, then auditwheel show
#   3. install the repaired wheel with its extras [batch,test] (= pip install ./python[batch,test],
#      but the wheel a user would be given)
#   4. check that the installed extension needs nothing outside the wheel but libc, libm,
#      libstdc++, libgcc and the loader
#   5. run the tests (python/tests) against the installed package
# WFC_CLI=path/to/wfc: the CLI built from this same tree, for the "same bytes as the CLI" tests
# (.ci/run passes the one it has just built); without it the tests build one themselves.
# PYTHON: the interpreter to use (default python3).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
python=${PYTHON:-python3}
work=$(mktemp -d /tmp/py-ci.XXXXXX)
trap 'rm -rf "$work"' EXIT
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
export PYTHONDONTWRITEBYTECODE=1 PIP_DISABLE_PIP_VERSION_CHECK=1
t0=$(date +%s)
say() { printf 'python/ci.sh: %s (%d s)\n' "$*" "$(($(date +%s) - t0))"; }

"$python" -m venv "$work/venv"
# shellcheck disable=SC1091
. "$work/venv/bin/activate"
pip install -q auditwheel patchelf

say "building the wheel"
pip wheel -q --no-deps -w "$work/dist" "$repo/python"

# The codec needs nothing but the C++ runtime: repair only retags the wheel
# manylinux (and would vendor any other library, which the check below forbids).
say "auditwheel repair"
auditwheel repair -w "$work/wheelhouse" "$work/dist"/wfc-*.whl >"$work/repair.log" 2>&1 || {
  cat "$work/repair.log"; exit 1; }
wheel=$(ls "$work/wheelhouse"/wfc-*.whl)
auditwheel show "$wheel"

say "installing $(basename "$wheel")[batch,test]"
pip install -q "$wheel[batch,test]"

say "checking the extension's shared libraries"
site=$(python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
ext=$(cd "$work" && python -c "import wfc._wfc as m; print(m.__file__)")
case "$ext" in "$site"/*) ;; *) echo "python/ci.sh: wfc imported from $ext, not the venv" >&2; exit 1 ;; esac
ldd "$ext"
bad=""
while read -r name arrow path _; do
  case "$name" in
    linux-vdso.so.* | libc.so.* | libm.so.* | libstdc++.so.* | libgcc_s.so.* | /lib64/ld-linux* | ld-linux*) continue ;;
  esac
  bad+="$name $arrow $path"$'\n'
done < <(ldd "$ext")
if [ -n "$bad" ]; then
  echo "python/ci.sh: the extension needs libraries beyond the C and C++ runtimes:" >&2
  echo "$bad" >&2
  exit 1
fi

say "pytest"
cd "$work"
python -m pytest -p no:cacheprovider -q "$repo/python/tests"
say "done"
