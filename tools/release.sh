#!/usr/bin/env bash
# Builds the cwpy binary wheel that users install without compiling, and tests it as a user would.
#
#   bash tools/release.sh [--out DIR]        (default DIR: build/release/dist)
#
# 1. The build venv (.venv, or $VENV; made from $PYTHON, default python3, if missing) gets
#    pyproject.toml's build requirements plus auditwheel and patchelf.
# 2. `pip wheel --no-build-isolation` into build/release/raw, with the same persistent build dir as
#    setup.sh (build/wheel), so after setup.sh this step only re-packages. SUNDIALS CVODE is linked
#    statically (src/CMakeLists.txt), so the wheel needs no libsundials at run time.
# 3. `auditwheel repair` to the lowest manylinux tag this machine's build satisfies (auditwheel
#    reads the glibc/libstdc++ symbol versions the extension uses); the result goes to DIR.
# 4. A fresh venv outside the source tree installs the repaired wheel (with its test extras from
#    PyPI), checks that cwpy is imported from that venv, has CVODE and no libsundials*.so in its
#    ldd, and runs a copy of tests/python against it.
#
# Stable ABI: the wheel is per CPython version (cp311-cp311 for Python 3.11), not abi3. pybind11
# (3.1.0, the version the build resolves in December 2026) does not support Python's limited API:
# its headers use PyGILState_Check, PyThreadState and PyTypeObject's layout, which Py_LIMITED_API
# hides (a one-function module compiled with Py_LIMITED_API=0x03090000 against pybind11 3.1.0 and
# Python 3.11 gives 244 errors), and its maintainers discuss stable-ABI support only as a
# proposal. A wheel tagged abi3 would be a lie, so another Python needs its own wheel: run this
# script with that Python (PYTHON=python3.X VENV=<new dir> bash tools/release.sh).
#
# Environment: PYTHON, VENV (see 1.), KEEP=1 keeps the temporary test venv.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out=$root/build/release/dist
case "${1:-}" in
  "") ;;
  --out) out=$(realpath -m "${2:?--out needs a directory}") ;;
  -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
  *) echo "usage: $0 [--out DIR]" >&2; exit 2 ;;
esac
say() { echo "release: $*"; }
fail() { echo "release: FAIL: $*" >&2; exit 1; }

# --- 1. build venv ------------------------------------------------------------------------------
venv=${VENV:-$root/.venv}
[ -x "$venv/bin/python" ] || "${PYTHON:-python3}" -m venv "$venv"
py=$venv/bin/python
export PATH="$venv/bin:$PATH"  # auditwheel runs the patchelf that pip put there
mapfile -t build_requires < <("$py" tools/build_requires.py)
"$py" -m pip install -q "${build_requires[@]}" auditwheel patchelf

# --- 2. wheel -----------------------------------------------------------------------------------
start=$(date +%s)
raw=$root/build/release/raw
rm -rf "$raw" "$out"
mkdir -p "$raw" "$out"
"$py" -m pip wheel -q --no-deps --no-build-isolation --config-settings=build-dir=build/wheel \
  -w "$raw" .
wheel=$(ls "$raw"/cwpy-*.whl)
say "built $(basename "$wheel") in $(( $(date +%s) - start )) s"

# --- 3. repair ----------------------------------------------------------------------------------
"$venv/bin/auditwheel" repair -w "$out" "$wheel" >"$root/build/release/auditwheel.log" 2>&1 ||
  { cat "$root/build/release/auditwheel.log" >&2; fail "auditwheel repair"; }
repaired=$(ls "$out"/cwpy-*.whl)
case "$(basename "$repaired")" in
  *manylinux*) ;;
  *) fail "auditwheel gave no manylinux tag: $(basename "$repaired")" ;;
esac
"$venv/bin/auditwheel" show "$repaired" | tr -s '\n' ' ' | fold -s -w 100 | sed 's/^/release:   /'
echo
say "repaired: $(basename "$repaired")"
# The metadata users see: license expression and file, the supported Pythons.
"$py" - "$repaired" <<'PY' || fail "wheel metadata"
import sys, zipfile
wheel = zipfile.ZipFile(sys.argv[1])
names = wheel.namelist()
meta = wheel.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
need = ["License-Expression: MIT", "Requires-Python: >=3.9", "Author: the cw developers"]
need += [f"Classifier: Programming Language :: Python :: 3.{v}" for v in range(9, 14)]
missing = [line for line in need if line not in meta.splitlines()]
if missing or not any(n.endswith(".dist-info/licenses/LICENSE") for n in names):
    sys.exit(f"missing from the wheel: {missing or 'LICENSE'}")
PY

# --- 4. install into a fresh venv and test it there ------------------------------------------------
work=$(mktemp -d "${TMPDIR:-/tmp}/cwpy-wheel-check.XXXXXX")
cleanup() { if [ "${KEEP:-0}" = 1 ]; then say "kept $work"; else rm -rf "$work"; fi; }
trap cleanup EXIT
start=$(date +%s)
"$py" -m venv "$work/venv"
tpy=$work/venv/bin/python
"$tpy" -m pip install -q --upgrade pip
"$tpy" -m pip install -q "$repaired[test,plot]"
# The tests find their data beside them (tests/data, tests/typing, the README), as in the tree.
mkdir -p "$work/repo/tests"
cp -r tests/python tests/data tests/typing "$work/repo/tests/"
cp README.md "$work/repo/"
mkdir -p "$work/repo/python/cwpy" && cp python/cwpy/_core.pyi "$work/repo/python/cwpy/"  # test_core_stub reads it
cd "$work"
where=$("$tpy" -c 'import cwpy, cwpy._core; print(cwpy._core.__file__)')
case "$where" in
  "$work/venv/"*) ;;
  *) fail "cwpy was imported from $where, not from the fresh venv" ;;
esac
[ "$("$tpy" -c 'import cwpy; print(cwpy.HAS_CVODE)')" = True ] || fail "the wheel has no CVODE"
if ldd "$where" | grep -q libsundials; then
  ldd "$where" >&2
  fail "$where needs a shared libsundials"
fi
"$work/venv/bin/cwpy" --help >/dev/null || fail "the cwpy command does not run"
say "installed in a fresh venv in $(( $(date +%s) - start )) s; running tests/python against it"
"$tpy" -m pytest -q -p no:cacheprovider repo/tests/python
say "OK: $repaired"
