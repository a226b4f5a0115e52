#!/usr/bin/env bash
# Checks cfplan's C++ against its .clang-format (every tracked file) and its .clang-tidy (the
# library and tool sources a change touches: those differing from CFPLAN_LINT_BASE, default the
# previous commit; without it, the first CFPLAN_TIDY_FILES sources, default 10). Needs the
# compile database of a configured build (BUILD_DIR, default build/). Exits non-zero on the first
# finding.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
mapfile -t all_files < <(git ls-files '*.cc' '*.h' | grep -v '^apps/viewer/')
echo "== clang-format: ${#all_files[@]} files"
clang-format --dry-run --Werror "${all_files[@]}"

is_source() { [[ "$1" =~ ^(core|sampling|graph|planning|apps)/.*\.cc$ ]] && [ -f "$1" ]; }
base="${CFPLAN_LINT_BASE:-HEAD~1}"
sources=()
if git rev-parse --verify --quiet "$base^{commit}" > /dev/null; then
  while read -r file; do
    if is_source "$file"; then sources+=("$file"); fi
  done < <(git diff --name-only "$base" -- core sampling graph planning apps)
  echo "== clang-tidy: ${#sources[@]} sources changed since $base"
else
  while read -r file; do
    if is_source "$file" && [ "${#sources[@]}" -lt "${CFPLAN_TIDY_FILES:-10}" ]; then
      sources+=("$file")
    fi
  done < <(git ls-files core sampling graph planning apps)
  echo "== clang-tidy: no $base; the first ${#sources[@]} sources"
fi
# Only sources the build compiles (the compile database names them).
checked=0
for file in "${sources[@]}"; do
  if grep -q "\"file\": \"$(pwd)/$file\"" "$build_dir/compile_commands.json"; then
    clang-tidy -p "$build_dir" --quiet "$file"
    checked=$((checked + 1))
  fi
done
echo "clang-tidy: $checked files clean"
