#!/usr/bin/env bash
# Installs missing dependencies, builds cfplan in Release and runs the whole test suite (unit,
# end-to-end CLI and find_package consumer tests); then builds with ASan+UBSan and runs the
# tests again under the sanitizers. Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${CFPLAN_SKIP_SANITIZER:-0}" != "1" ]; then
  echo "== sanitizer build (ASan+UBSan)"
  # -O1 -g1 keeps the instrumented build fast on two cores and its reports symbolised.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCFPLAN_SANITIZE=ON \
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
        -DCFPLAN_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi
