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
# One clang-format process for every file; with --dry-run -Werror it prints
# "FILE:LINE:COL: error: code should be clang-formatted" for each difference.
mapfile -d '' files < <(find apps libs tests bench \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
status=0
report="$("$format" --dry-run -Werror "${files[@]}" 2>&1)" || status=$?
mapfile -t bad < <(sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' <<<"$report" | sort -u)
if [ "$status" -ne 0 ] && [ ${#bad[@]} -eq 0 ]; then
  printf 'check-format: %s failed:\n%s\n' "$format" "$report" >&2
  exit 1
fi
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check-format: %d file(s) differ from clang-format:\n' "${#bad[@]}" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} files formatted"
