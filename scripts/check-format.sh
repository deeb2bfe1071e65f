#!/usr/bin/env bash
# Fails when a C++ file of the repository is not clang-formatted (the root
# .clang-format). With --fix, formats them in place instead. The files are
# the tracked ones and the untracked ones git does not ignore, so a new
# file is checked before its first commit.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h')
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run --Werror "${files[@]}"
echo "check-format: ${#files[@]} files are formatted"
