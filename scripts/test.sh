#!/usr/bin/env bash
# Builds cfplan in Release and runs the whole test suite; then the sanitizer (ASan+UBSan) build's
# unit tests and the find_package(cfplan) consumer check.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
