#!/usr/bin/env bash
# Configures and builds cfplan in Release into build/ (after installing missing dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
