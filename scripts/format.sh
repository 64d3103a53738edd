#!/usr/bin/env bash
# Formats every tracked C++ file with the repository's .clang-format
# (clang-format 14, Debian's clang-format package). --check: list the files
# that are not formatted and exit 1, changing nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--check" ]; then
  clang-format --dry-run --Werror "${files[@]}"
else
  clang-format -i "${files[@]}"
fi
