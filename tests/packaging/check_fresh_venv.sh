#!/usr/bin/env bash
# Packaging check: `pip install` cwpy into a fresh venv from a clean copy of the source tree, with
# build isolation on (pip fetches scikit-build-core, pybind11 and cmeel-eigen from PyPI), then
# import it. Needs network access to PyPI and a C++17 compiler; CMake/Ninja come from PyPI if the
# system has none.
#
#   tests/packaging/check_fresh_venv.sh            # "compiler-only machine": system Eigen hidden
#                                                  # (Eigen from cmeel-eigen), SUNDIALS disabled;
#                                                  # expects cwpy.HAS_CVODE == False
#   tests/packaging/check_fresh_venv.sh --system   # this machine as is: system Eigen and SUNDIALS;
#                                                  # expects HAS_CVODE == True and no libsundials*.so
#                                                  # in the extension's ldd
#
# Environment: PYTHON (default python3) is the interpreter the venv is made from; KEEP=1 keeps the
# temporary directory (venv, source copy, build log).
set -euo pipefail

mode=fresh
case "${1:-}" in
  "") ;;
  --system) mode=system ;;
  -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
  *) echo "usage: $0 [--system]" >&2; exit 2 ;;
esac

src_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="${PYTHON:-python3}"
work="$(mktemp -d "${TMPDIR:-/tmp}/cwpy-venv-check.XXXXXX")"
cleanup() {
  if [[ "${KEEP:-0}" == 1 ]]; then echo "kept: $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

fail() { echo "check_fresh_venv: FAIL: $*" >&2; exit 1; }

# 1. Clean copy of the source tree: the files git knows about (tracked, plus untracked but not
#    ignored, so uncommitted work is checked too), minus build trees and caches.
mkdir -p "$work/src"
if git -C "$src_root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  (cd "$src_root" && git ls-files -z --cached --others --exclude-standard) |
    (cd "$src_root" && while IFS= read -r -d '' f; do
       case "$f" in
         build*/*|_skbuild/*|dist/*|*.egg-info/*|*/__pycache__/*|*.pyc|*.so) continue ;;
       esac
       [[ -f "$f" ]] && printf '%s\0' "$f"
     done) |
    tar -C "$src_root" --null -T - -cf - | tar -C "$work/src" -xf -
else
  tar -C "$src_root" --exclude='./build*' --exclude=./_skbuild --exclude=./dist \
      --exclude='*.egg-info' --exclude=__pycache__ --exclude='*.so' -cf - . | tar -C "$work/src" -xf -
fi
[[ -f "$work/src/pyproject.toml" ]] || fail "no pyproject.toml in the source copy"

# 2. Fresh venv.
"$python" -m venv "$work/venv"
vpy="$work/venv/bin/python"
"$vpy" -m pip install --quiet --upgrade pip

# 3. Install (build isolation on).
settings=()
if [[ "$mode" == fresh ]]; then
  settings+=(--config-settings=cmake.define.CW_EIGEN_FROM_SYSTEM=OFF
             --config-settings=cmake.define.CMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON)
  expect_cvode=False
else
  expect_cvode=True
fi
log="$work/pip-install.log"
echo "check_fresh_venv: mode=$mode, pip install from $work/src (log: $log)"
start=$(date +%s)
if ! "$vpy" -m pip install -v "${settings[@]}" "$work/src" >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  fail "pip install failed"
fi
echo "check_fresh_venv: pip install took $(( $(date +%s) - start )) s"
grep -E -- '-- cw: ' "$log" | sed 's/^ */  /' || true

if [[ "$mode" == fresh ]]; then
  grep -Eq -- '-- cw: Eigen .*cmeel\.prefix' "$log" || fail "Eigen did not come from cmeel-eigen"
fi

# 4. Import it, outside the source tree.
cd "$work"
got="$("$vpy" -c 'import cwpy; print(cwpy.HAS_CVODE)')" || fail "import cwpy failed"
echo "check_fresh_venv: cwpy.HAS_CVODE = $got"
[[ "$got" == "$expect_cvode" ]] || fail "expected cwpy.HAS_CVODE == $expect_cvode"

so="$("$vpy" -c 'import cwpy._core as c; print(c.__file__)')"
if command -v ldd >/dev/null; then
  if ldd "$so" | grep -q libsundials; then
    ldd "$so" >&2
    fail "$so depends on a shared libsundials"
  fi
fi
echo "check_fresh_venv: OK ($mode)"
