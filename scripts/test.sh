#!/usr/bin/env bash
# Installs missing dependencies, builds cfplan in Release, checks the format and clang-tidy
# (scripts/lint.sh) and runs the whole test suite (unit, end-to-end CLI and find_package consumer
# tests); then runs every libFuzzer target for a short budget (scripts/fuzz.sh;
# CFPLAN_FUZZ_SECONDS per target, default 15; CFPLAN_FUZZ_TARGETS to choose; CFPLAN_SKIP_FUZZ=1
# to skip); then builds with ASan+UBSan and runs the tests again under
# the sanitizers. Exits non-zero on the first failure. Each stage prints its wall time, so a CI
# log shows where the budget (30 minutes on 2 cores) goes. The long sweeps run a few seeds here;
# scripts/plan_sweep.sh and CFPLAN_GRAPH_SEEDS=10 run them whole.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
stage_start=$SECONDS
stage_done() {  # stage_done NAME: prints the stage's wall time
  echo "== $1: $((SECONDS - stage_start)) s"
  stage_start=$SECONDS
}
bash scripts/build.sh
stage_done "Release build"
# The format of every C++ file, and clang-tidy on the sources the last commit touched.
bash scripts/lint.sh
stage_done "lint"
ctest --test-dir build --output-on-failure -j"$jobs"
stage_done "Release tests"

if [ "${CFPLAN_SKIP_FUZZ:-0}" != "1" ]; then
  echo "== fuzzing (libFuzzer + ASan/UBSan, ${CFPLAN_FUZZ_SECONDS:-15} s per target)"
  bash scripts/fuzz.sh "${CFPLAN_FUZZ_SECONDS:-15}"
  stage_done "fuzzing"
fi

if [ "${CFPLAN_SKIP_SANITIZER:-0}" != "1" ]; then
  echo "== sanitizer build (ASan+UBSan)"
  # -O1 -g1 keeps the instrumented build fast on two cores and its reports symbolised; clang
  # (installed for the fuzz targets) compiles it in about half GCC's time (identification.cc:
  # 15 s against 28 s), and the Release build already covers GCC.
  cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCFPLAN_SANITIZE=ON \
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
        -DCFPLAN_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j"$jobs"
  stage_done "sanitizer build"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
  stage_done "sanitizer tests"
fi
