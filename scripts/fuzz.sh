#!/usr/bin/env bash
# Builds cfplan's libFuzzer targets (clang, ASan+UBSan) into build-fuzz/ and runs each for a fixed
# budget: scripts/fuzz.sh [SECONDS per target, default 60], as many targets at once as cores.
#   CFPLAN_FUZZ_TARGETS="scenario cf"   run only these targets (default: all, see tests/fuzz/)
#   CFPLAN_FUZZ_RUNS=N                  stop each target after N executions instead of SECONDS
#   CFPLAN_FUZZ_TIMEOUT=S               a single input slower than S s (wall) fails (default 10;
#                                       raise it for a long run beside other work, e.g. under nice)
# The corpus of each target is build-fuzz/corpus/<target>: the committed seeds of
# tests/fuzz/corpus/<target>, the matching files of data/ and what earlier runs found. A crash,
# leak, timeout or broken invariant stops the script with a non-zero exit; the input is in
# build-fuzz/artifacts/<target>/. Once the bug is fixed, commit the input to
# tests/fuzz/regressions/<target>/ (replayed by fuzz_replay_tests in every test build).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets="${CFPLAN_FUZZ_TARGETS:-scenario mesh_obj mesh_stl_ascii mesh_stl_binary mesh_off mesh_ply cf pose}"
jobs="$(nproc)"
mkdir -p build-fuzz

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DCFPLAN_FUZZ=ON \
      -DCFPLAN_BUILD_TESTS=OFF -DCFPLAN_BUILD_BENCHMARKS=OFF > build-fuzz/build.log
targets_to_build=()
for target in $targets; do targets_to_build+=(--target "fuzz_$target"); done
cmake --build build-fuzz -j"$jobs" "${targets_to_build[@]}" >> build-fuzz/build.log

# Seeds from data/: each mesh file to the target of its format, scenarios to the parser.
seed() {  # seed TARGET FILE...
  mkdir -p "build-fuzz/corpus/$1"
  local target="$1"
  shift
  for file in "$@"; do cp -f "$file" "build-fuzz/corpus/$target/"; done
}
for target in $targets; do
  mkdir -p "build-fuzz/corpus/$target" "build-fuzz/artifacts/$target"
  cp -f tests/fuzz/corpus/"$target"/* "build-fuzz/corpus/$target/"
done
seed scenario data/scenarios/*.yaml
seed mesh_obj $(find data -name '*.obj')
seed mesh_ply $(find data -name '*.ply')
seed mesh_off $(find data -name '*.off')
for stl in $(find data -name '*.stl'); do
  if head -c 5 "$stl" | grep -q '^solid'; then
    seed mesh_stl_ascii "$stl"
  else  # the target writes its own 80-byte header
    mkdir -p build-fuzz/corpus/mesh_stl_binary
    tail -c +81 "$stl" > "build-fuzz/corpus/mesh_stl_binary/$(basename "$stl").body"
  fi
done

budget=(-max_total_time="$seconds")
# A wedged fuzzer is killed: libFuzzer's timeout handler can deadlock in the allocator when a
# timeout strikes inside a huge allocation (seen with malformed PLY counts in assimp).
watchdog=$((seconds + 300))
if [ -n "${CFPLAN_FUZZ_RUNS:-}" ]; then
  budget=(-runs="$CFPLAN_FUZZ_RUNS")
  watchdog=$((24 * 3600))
fi
# Each target runs on one core; as many run at once as there are cores.
run_target() {  # run_target TARGET: 0 when it ran its budget without a finding
  local target="$1" log="build-fuzz/artifacts/$1/fuzz.log"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=tests/fuzz/lsan_suppressions.txt \
  timeout --signal=KILL "$watchdog" \
    "build-fuzz/tests/fuzz/fuzz_$target" "${budget[@]}" -timeout="${CFPLAN_FUZZ_TIMEOUT:-10}" \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$target/" \
      "build-fuzz/corpus/$target" > "$log" 2>&1
}
for target in $targets; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  echo "== fuzz $target (${CFPLAN_FUZZ_RUNS:-$seconds s})"
  rm -f "build-fuzz/artifacts/$target/status"
  (if run_target "$target"; then echo 0; else echo 1; fi > "build-fuzz/artifacts/$target/status") &
done
wait
status=0
for target in $targets; do
  log="build-fuzz/artifacts/$target/fuzz.log"
  if [ "$(cat "build-fuzz/artifacts/$target/status" 2>/dev/null)" = "0" ]; then
    echo "fuzz $target: $(grep -E "Done [0-9]+ runs" "$log" | tail -1)"
  else
    status=1
    echo "fuzz $target FAILED; last lines of $log:"
    tail -40 "$log"
  fi
done
exit "$status"
