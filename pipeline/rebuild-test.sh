#!/usr/bin/env bash
# CTest pipeline_rebuild: the pipeline follows the code, not only the parameters. A second
# build of a copy of the sources (the tools only) is changed three times and the tiny preset
# run again each time against the results of this build:
#   1. a comment in libs/dem: the same model identity, and make has nothing to do;
#   2. one constant of the physics (the tap's angular frequency 2 pi nu, in libs/dem): another
#      model identity; make makes every run again beside the old ones, labels the new ones, and
#      the sweep's numbers change; a run of the old model killed half way is refused (exit 2, one
#      line naming both models, its rows unchanged) when the new tapsim is asked to go on;
#   3. one line of the polygon census (libs/network): another analysis identity; make analyses
#      every snapshot again in a new analysis, whose polygon forces differ, and makes no run.
# The copy is built with ccache when there is one (a cold build of the tools otherwise). Not in
# the sanitizer suite: it tests what the pipeline decides, not the tools' memory.
# Usage: rebuild-test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
fail() { echo "pipeline_rebuild: FAIL: $*" >&2; exit 1; }
git -C "$root" rev-parse --show-toplevel > /dev/null 2>&1 ||
  { echo "pipeline_rebuild: $root is not a git checkout (the copy takes its files): skipped" >&2; exit 77; }
start=$(date +%s)
rm -rf "$work"
mkdir -p "$work/src"
src=$work/src
copy=$src/build
results=$work/results
out=$results/tiny
db=$out/results.db

# The copy: every tracked (and new, not ignored) file as it is in the work tree.
(cd "$root" && git ls-files -z --cached --others --exclude-standard |
   tar --null --ignore-failed-read -T - -cf -) | tar -C "$src" -xf -
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths relative to a base above both trees: the copy's compilations are this build's.
  base=$root
  while [[ "$work" != "$base"/* ]]; do base=$(dirname "$base"); done
  export CCACHE_BASEDIR=$base
fi
cmake -S "$src" -B "$copy" -G "$(cache CMAKE_GENERATOR)" -DCMAKE_BUILD_TYPE="$(cache CMAKE_BUILD_TYPE)" \
  -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" -DCMAKE_CXX_FLAGS="$(cache CMAKE_CXX_FLAGS)" \
  -DGN_BUILD_TESTS=OFF -DGN_BUILD_BENCHMARKS=OFF "${launcher[@]}" > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "cannot configure the copy"; }
rebuild() {
  local t0
  t0=$(date +%s)
  cmake --build "$copy" -j 2 --target tapsim compress netan > "$work/build.log" 2>&1 ||
    { tail -n 30 "$work/build.log"; fail "cannot build the copy"; }
  echo "pipeline_rebuild: built the copy's tools in $(($(date +%s) - t0)) s" >&2
}
# change FILE SED-EXPRESSION: a one-line edit of the copy, which must apply.
change() {
  cp "$src/$1" "$work/before"
  sed -i "$2" "$src/$1"
  [ "$(diff "$work/before" "$src/$1" | grep -c '^>')" -eq 1 ] || fail "the edit of $1 did not apply"
}
identity() { "$1/apps/$2/$2" --identity; }
mk() { make --no-print-directory -C "$here" PRESET=tiny RESULTS="$results" BUILD="$1" "${@:2}"; }
q() { sqlite3 -readonly "$db" "$1"; }
up_to_date() {
  local before
  before=$(find "$out" -type f -newer "$out/report.html" | wc -l)
  mk "$1" "$out/report.html" > "$work/$2.log" 2>&1 || { cat "$work/$2.log"; fail "$2: make failed"; }
  grep -q "is up to date" "$work/$2.log" || { cat "$work/$2.log"; fail "$2: make did work"; }
  [ "$(find "$out" -type f -newer "$out/report.html" | wc -l)" -eq "$before" ] || fail "$2: make wrote files"
}

# The results of this build.
mk "$build" -j 2 report > "$work/first.log" 2>&1 || { cat "$work/first.log"; fail "make report failed"; }
model=$(identity "$build" tapsim)
analysis=$(identity "$build" netan)
runs=$(q "SELECT count(*) FROM runs")
cp "$out/data/tapped.csv" "$work/tapped.before"

# 1. A comment: the copy measures the same identities, and nothing is made again.
echo '// A comment changes no number.' >> "$src/libs/dem/src/world.cpp"
rebuild
[ "$(identity "$copy" tapsim)" = "$model" ] || fail "a comment changed the model identity"
[ "$(identity "$copy" netan)" = "$analysis" ] || fail "a comment changed the analysis identity"
up_to_date "$copy" comment

# 2. The physics.
change libs/dem/include/gn/dem/tap_protocol.hpp 's/const double w = 2.0 \* std::numbers::pi \* nu;/const double w = 2.05 * std::numbers::pi * nu;/'
rebuild
new_model=$(identity "$copy" tapsim)
[ "$new_model" != "$model" ] || fail "the changed physics kept the model identity $model"
[ "$(identity "$copy" netan)" = "$analysis" ] || fail "the physics changed the analysis identity"
mk "$copy" -j 2 report > "$work/physics.log" 2>&1 || { cat "$work/physics.log"; fail "make after the physics change failed"; }
[ "$(q "SELECT count(*) FROM runs")" -eq $((2 * runs)) ] || fail "not every run was made again: $(q "SELECT count(*) FROM runs") runs, $runs before"
[ "$(q "SELECT count(*) FROM runs WHERE model_identity = '$model'")" -eq "$runs" ] || fail "the old runs did not stay"
[ "$(q "SELECT count(*) FROM sweep_runs JOIN runs USING (run_id) WHERE sweep = 'tiny' AND model_identity <> '$new_model'")" -eq 0 ] ||
  fail "a run of the old model is still labelled in the sweep"
[ "$(q "SELECT count(*) FROM snapshots s JOIN runs r USING (run_id) WHERE r.tool = 'tapsim' AND s.seq > 0 AND r.model_identity = '$new_model' AND s.phi NOT IN (SELECT phi FROM snapshots JOIN runs USING (run_id) WHERE model_identity = '$model')")" -gt 0 ] ||
  fail "the new model tapped to the same packings"
cmp -s "$out/data/tapped.csv" "$work/tapped.before" && fail "tapped.csv shows the old numbers"
grep -q "was made by model $model" "$work/physics.log" || fail "no warning names the old model"
up_to_date "$copy" physics-again

# A run of the old model killed half way: the new tapsim does not go on with it.
kill_db=$work/killed.db
tapsim=(--db "$kill_db" --n 24 --width 4.39 --gamma 4 --taps 400 -q)
"$build/apps/tapsim/tapsim" "${tapsim[@]}" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ "$(sqlite3 -readonly "$kill_db" "SELECT count(*) FROM snapshots" 2>/dev/null || echo 0)" -ge 3 ] && break
  sleep 0.05
done
kill -KILL "$pid"
wait "$pid" 2> /dev/null || true
rows() { sqlite3 -readonly "$kill_db" .dump | sha256sum; }
[ "$(sqlite3 -readonly "$kill_db" "SELECT status FROM runs")" = running ] || fail "the run finished before the kill"
before=$(rows)
status=0
"$copy/apps/tapsim/tapsim" "${tapsim[@]}" > "$work/resume.out" 2> "$work/resume.err" || status=$?
[ "$status" -eq 2 ] || { cat "$work/resume.err"; fail "the new tapsim went on with the old model's run (exit $status)"; }
[ "$(wc -l < "$work/resume.err")" -eq 1 ] || { cat "$work/resume.err"; fail "the refusal is not one line"; }
grep -q "$model" "$work/resume.err" && grep -q "$new_model" "$work/resume.err" || fail "the refusal does not name both models: $(cat "$work/resume.err")"
[ "$(rows)" = "$before" ] || fail "the refused command changed the rows"

# 3. The analysis.
change libs/network/src/polygon_census.cpp 's/size_sum\[p.size\] += p.mean_fn;/size_sum[p.size] += 2.0 * p.mean_fn;/'
rebuild
new_analysis=$(identity "$copy" netan)
[ "$new_analysis" != "$analysis" ] || fail "the changed census kept the analysis identity $analysis"
[ "$(identity "$copy" tapsim)" = "$new_model" ] || fail "the census changed the model identity"
cp "$out/data/polygon_forces.csv" "$work/polygons.before"
mk "$copy" -j 2 report > "$work/analysis.log" 2>&1 || { cat "$work/analysis.log"; fail "make after the census change failed"; }
[ "$(q "SELECT count(*) FROM runs")" -eq $((2 * runs)) ] || fail "the analysis change made runs"
[ "$(q "SELECT count(*) FROM analyses WHERE analysis_identity = '$new_analysis'")" -eq 1 ] || fail "no analysis of the new identity"
[ "$(q "SELECT count(DISTINCT params) FROM analyses")" -eq 1 ] || fail "the analyses differ in parameters"
new_id=$(q "SELECT analysis_id FROM analyses WHERE analysis_identity = '$new_analysis'")
[ "$(q "SELECT count(*) FROM network_metrics WHERE analysis_id = $new_id")" -eq "$(q "SELECT count(*) FROM snapshots")" ] ||
  fail "the new analysis did not analyse every snapshot"
[ "$(q "SELECT count(*) FROM polygon_counts a JOIN polygon_counts b USING (snapshot_id, fstar, sides) WHERE a.analysis_id <> $new_id AND b.analysis_id = $new_id AND a.mean_fn <> b.mean_fn")" -gt 0 ] ||
  fail "the changed census gave the same polygon forces"
cmp -s "$out/data/polygon_forces.csv" "$work/polygons.before" && fail "polygon_forces.csv shows the old numbers"
up_to_date "$copy" analysis-again

echo "pipeline_rebuild: ok in $(($(date +%s) - start)) s (models $model -> $new_model, analyses $analysis -> $new_analysis)"
