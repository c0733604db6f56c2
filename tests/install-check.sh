#!/usr/bin/env bash
# CTest install: cmake --install puts the four tools in PREFIX/bin, and from there, found on
# PATH, they are the tools of this build (the same identities) and run a small chain.
# Usage: install-check.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
fail() { echo "install: FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" ||
  { cat "$work/install.log"; fail "cmake --install failed"; }
installed=$(cd "$work/prefix/bin" && ls | sort | tr '\n' ' ')
[ "$installed" = "compress netan tapsim tapsim-relax-check " ] || fail "bin holds: $installed"
export PATH=$work/prefix/bin:$PATH
for tool in tapsim compress netan; do
  [ "$(command -v "$tool")" = "$work/prefix/bin/$tool" ] || fail "$tool is not found on PATH"
  [ "$("$tool" --identity)" = "$("$build/apps/$tool/$tool" --identity)" ] ||
    fail "the installed $tool has other identities than the build's"
done
cd "$work"
tapsim --db r.db --n 16 --width 6 --gamma 4 --taps 3 -q > run.txt || fail "tapsim failed"
netan analyze --db r.db -q || fail "netan analyze failed"
netan transient --db r.db --discard 1 || fail "netan transient failed"
[ "$(netan summary --db r.db --csv | wc -l)" -eq 2 ] || fail "netan summary has not one state"
