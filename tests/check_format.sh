#!/usr/bin/env bash
# Fails when any C++ source differs from the committed .clang-format style.
set -euo pipefail
clang_format=${1:-clang-format}
mapfile -t files < <(git ls-files '*.h' '*.cpp' 2>/dev/null || find app core stroke_extraction walkthrough tests bench -name '*.h' -o -name '*.cpp')
if [ "${#files[@]}" -eq 0 ]; then
  mapfile -t files < <(find app core stroke_extraction walkthrough tests bench \( -name '*.h' -o -name '*.cpp' \))
fi
"$clang_format" --dry-run --Werror "${files[@]}"
echo "clang-format: ${#files[@]} files clean"
