#!/usr/bin/env bash
# Issue 10's sweep: every bundled compliant scenario (and each peg from a start tilted on one
# bottom edge) planned compliant for seeds 0-49 (CFPLAN_PLAN_SEEDS to change), each plan's dense
# path re-checked by contact identification (tests/planning/compliant_scenarios_test.cc). ctest
# runs all 50 seeds of the cheaper cases only. Seeds run on CFPLAN_TEST_THREADS threads (default:
# every core); prints per case the seeds solved and the CPU time per plan (median, max).
# Usage: scripts/plan_sweep.sh [gtest filter, default every case]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j"$(nproc)" --target planning_tests
CFPLAN_PLAN_SEEDS="${CFPLAN_PLAN_SEEDS:-0-49}" \
  build/tests/planning_tests --gtest_filter="Issue10/CompliantScenario.*${1:-}*"
