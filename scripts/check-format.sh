#!/usr/bin/env bash
# Checks that every C++ file of the project matches its own .clang-format (Google style, 100
# columns), and names the files that do not. CI runs it (.ci/run); to fix what it names:
#
#     scripts/check-format.sh --fix
#
# The files under tests/bad-inputs/ are inputs, not code, and are left as they are.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (scripts/install-deps.sh)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' | grep -v '^tests/bad-inputs/')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run "$f" 2>&1 | grep -q . && bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files do not match .clang-format:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "run scripts/check-format.sh --fix (lessons quoting a changed excerpt must change with it)" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} files match .clang-format"
