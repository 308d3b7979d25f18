#!/usr/bin/env bash
# Builds and runs the libFuzzer target over the header-only entry points (tests/fuzz/
# fuzz_entry_points.cpp) under ASan + UBSan for a bounded time. Exits non-zero on any finding
# (crash, sanitizer report, failed contract check, timeout of a single input).
#   bash tests/fuzz/run.sh [seconds]        (default 60; FUZZ_JOBS=k for k parallel workers)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-60}
out=${FUZZ_BUILD_DIR:-$root/build/fuzz}
mkdir -p "$out/corpus" "$out/artifacts"
cxx=${CLANGXX:-clang++}
command -v "$cxx" >/dev/null || { echo "run.sh: $cxx not found (apt-get install clang)" >&2; exit 2; }
eigen=${EIGEN_INCLUDE:-/usr/include/eigen3}
"$cxx" -std=c++17 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -I"$root/include" -isystem "$eigen" \
  "$here/fuzz_entry_points.cpp" -o "$out/fuzz_entry_points"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1
# Every input a run has found (tests/fuzz/regressions/, one file per finding) runs first, each CI
# run: libFuzzer explores by time, so a finding is not otherwise sure to come back.
"$out/fuzz_entry_points" "$here"/regressions/*
# Fixed seed: the same inputs each CI run (plus the saved corpus, when the build dir persists).
exec "$out/fuzz_entry_points" -seed=20261214 -max_total_time="$seconds" -timeout=10 \
  -max_len=512 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$out/artifacts/" ${FUZZ_JOBS:+-jobs=$FUZZ_JOBS -workers=$FUZZ_JOBS} \
  "$out/corpus"
