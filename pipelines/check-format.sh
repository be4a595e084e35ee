#!/usr/bin/env bash
# Checks that every C++ file of the repository follows .clang-format (the project's style), and
# names the files that do not. Exit 0: all follow it; 1: some do not (run
# `git ls-files '*.cpp' '*.hpp' | xargs clang-format -i` to reformat them); 77: no clang-format
# on this machine (the test that runs this script reports it skipped, not passed).
#   pipelines/check-format.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
command -v clang-format >/dev/null || { echo "check-format: clang-format not installed: skipped" >&2; exit 77; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find libdel tools tests -name '*.cpp' -o -name '*.hpp')
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files do not follow .clang-format:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
