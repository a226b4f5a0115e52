#!/usr/bin/env bash
# Formats every tracked C++ file of cfplan with its .clang-format (clang-format 14).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files '*.cc' '*.h' | grep -v '^apps/viewer/' | xargs clang-format -i
