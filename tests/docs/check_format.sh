#!/bin/sh
# Every C++ source of the repository is as .clang-format lays it out (`make format` applies it).
# Skipped (77) where clang-format is not installed.
root=${1:?usage: check_format.sh SOURCE_DIR}
command -v clang-format >/dev/null || { echo "clang-format not installed: skipped"; exit 77; }
cd "$root" || exit 1
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "not a git checkout: skipped"; exit 77; }
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror
