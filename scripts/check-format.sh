#!/usr/bin/env bash
# Fails, listing the files, when a C++ source differs from what clang-format makes of it with the
# repository's .clang-format. Fix with: clang-format-14 -i FILE... (the version matters: another
# clang-format can wrap lines differently).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
format="${CLANG_FORMAT:-clang-format-14}"
# Exit 77 (CTest's "skipped") without the formatter: a build on another system without it runs
# the rest of the suite; scripts/setup-deps.sh installs it.
command -v "$format" >/dev/null || { echo "check-format: $format not found: skipped" >&2; exit 77; }
cd "$root"
bad=()
while IFS= read -r -d '' f; do
  "$format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(find apps libs tests bench \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check-format: %d file(s) differ from clang-format:\n' "${#bad[@]}" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: all files formatted"
