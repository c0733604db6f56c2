#!/usr/bin/env bash
# CTest pipeline_tiny: runs the tiny preset (a few taps, two Gamma, 48 grains; two small
# compressed runs) through tapsim, compress, netan, SQL, gnuplot and the report, then checks
# that every figure and the report exist and are not empty, that the summary has one row per
# state and every consumer the same numbers per state (tests/pipeline/tiny_states_check.py),
# that every run is labelled with its role and every documented query returns rows
# (tests/pipeline/doc_queries_check.py), that the results page links only files it wrote, that
# the Python example reads the database, and that running make again does nothing; then
# interrupts a second sweep while it measures and checks that re-running make resumes it without
# redoing anything.
# Usage: test-tiny.sh BUILD_DIR RESULTS_DIR
set -euo pipefail
build=$1
results=$2
here=$(cd "$(dirname "$0")" && pwd)
out=$results/tiny
fail() { echo "pipeline_tiny: FAIL: $*" >&2; exit 1; }
# A parameter of the tiny preset as the rules see it.
preset_value() { make -s --no-print-directory -C "$here" PRESET=tiny "print-$1" 2>/dev/null | tail -n 1; }

rm -rf "$results"
mk=(make --no-print-directory -C "$here" PRESET=tiny BUILD="$build" RESULTS="$results")
"${mk[@]}" -j 2 report > "$results.log" 2>&1 || { cat "$results.log"; fail "make report failed"; }

for stem in fig1_phi fig2_contacts fig2_forces fig3_network fig4_polygons fig5_force_networks \
            fig6_force_distribution fig7_polygon_forces sigma_trace transient; do
  for ext in svg png; do
    [ -s "$out/figures/$stem.$ext" ] || fail "missing or empty figure $stem.$ext"
  done
done
[ -s "$out/report.html" ] || fail "missing or empty report.html"
grep -q 'data:image/svg+xml;base64,' "$out/report.html" || fail "report.html inlines no figure"

# One state per tapped Gamma and one per requested phi of compress (pooled over the seeds).
gammas=$(preset_value GAMMAS)
tapped_rows=$(($(wc -l < "$out/data/tapped.csv") - 1))
[ "$tapped_rows" -eq "$(wc -w <<< "$gammas")" ] || fail "tapped.csv has $tapped_rows rows for Gamma = $gammas"
# A preset's NU, if it sets one, reached every tapsim run (empty: tapsim's default nu, whose
# steps tests/apps/tapsim_cli_test.cpp checks).
nu=$(preset_value NU)
if [ -n "$nu" ]; then
  other_nu=$(sqlite3 "$out/results.db" "SELECT count(*) FROM runs r WHERE r.tool = 'tapsim' AND NOT EXISTS
               (SELECT 1 FROM run_params p WHERE p.run_id = r.run_id AND p.name = 'nu' AND p.value = '$nu')")
  [ "$other_nu" -eq 0 ] || fail "$other_nu tapsim runs without the preset's nu = $nu"
fi
phis=$(preset_value COMPRESS_PHIS)
compressed_rows=$(($(wc -l < "$out/data/compressed.csv") - 1))
[ "$compressed_rows" -eq "$(wc -w <<< "${phis//,/ }")" ] || fail "compressed.csv has $compressed_rows rows for phi = $phis"
# Every consumer shows the same states: report.html, netan summary and the SQL data files (n,
# mean and CI per state, the compressed seeds pooled alike), and the report's phi against the
# raw snapshots.
python3 "$here/../tests/pipeline/tiny_states_check.py" "$out" "$(preset_value DISCARD)" \
  "$(wc -w <<< "$(preset_value COMPRESS_SEEDS)")" || fail "the consumers disagree on the states"

# Every documented query (README.md and docs/queries.md) succeeds on this database and returns
# rows; the sweep is the tiny preset's.
python3 "$here/../tests/pipeline/doc_queries_check.py" "$out/results.db" tiny \
  "$here/../README.md" "$here/../docs/queries.md" || fail "a documented query fails or is empty"
# The results page: one make target writes the scorecard, the branch test, the states, the
# figures and the data files behind them (the committed page is the paper preset's).
"${mk[@]}" results-page > "$results.page.log" 2>&1 || { cat "$results.page.log"; fail "make results-page failed"; }
page=$out/results-page
grep -q '^## Scorecard' "$page/README.md" || fail "the results page has no scorecard"
findings=$(grep -c -E '^\| Fig' "$page/README.md")
[ "$findings" -ge 6 ] || fail "the results page's scorecard has $findings findings"
for f in $(sed -n 's/^!\[[^]]*\](\(figures\/[^)]*\))$/\1/p' "$page/README.md") \
         $(grep -o '(data/[^)]*\.csv)' "$page/README.md" | tr -d '()'); do
  [ -s "$page/$f" ] || fail "the results page links $f, which is missing or empty"
done
# The Python example loads the states and a packing with pandas (Debian's python3-pandas, which
# may not be the python3 first on PATH) and recomputes a stored mean degree from the contacts.
py=$(for p in python3 /usr/bin/python3; do "$p" -c 'import pandas' 2>/dev/null && echo "$p" && break; done)
[ -n "$py" ] || fail "no python3 with pandas (scripts/setup-deps.sh installs python3-pandas)"
example=$("$py" "$here/../docs/examples/load_results.py" "$out/results.db" tiny) ||
  fail "docs/examples/load_results.py failed"
[ "$(sed -n 1p <<< "$example")" = "$(wc -w <<< "$gammas") states of sweep tiny" ] ||
  fail "load_results.py: '$(sed -n 1p <<< "$example")'"
k_from_contacts=$(sed -n 's/^mean degree 2E\/N from the contacts: *//p' <<< "$example")
k_stored=$(sed -n 's/^mean degree stored by netan: *//p' <<< "$example")
[ -n "$k_stored" ] && [ "$k_from_contacts" = "$k_stored" ] ||
  fail "load_results.py: mean degree from the contacts '$k_from_contacts', stored '$k_stored'"
# The runs know their roles: the anneal stages, one measurement run per Gamma, the references.
roles=$(sqlite3 "$out/results.db" "SELECT group_concat(role || coalesce(stage, ''), ' ') FROM
          (SELECT role, stage FROM sweep_runs WHERE sweep = 'tiny' ORDER BY role, stage)")
expected="$(for k in $(seq 1 "$(wc -w <<< "$(preset_value ANNEAL)")"); do printf 'anneal%s ' "$k"; done)"
expected+="$(for g in $gammas; do printf 'measurement '; done)"
expected+="$(for s in $(preset_value COMPRESS_SEEDS); do printf 'reference '; done)"
[ "$roles" = "${expected% }" ] || fail "sweep_runs of tiny: '$roles', expected '${expected% }'"

# Nothing to do the second time: make -q says up to date, and a real run changes no file.
"${mk[@]}" -q "$out/report.html" || fail "make -q: the report is not up to date after a full run"
before=$(find "$out" -type f -newer "$out/report.html" | wc -l)
"${mk[@]}" "$out/report.html" > "$results.rerun.log" 2>&1
grep -q "is up to date" "$results.rerun.log" || { cat "$results.rerun.log"; fail "make did work the second time"; }
[ "$(find "$out" -type f -newer "$out/report.html" | wc -l)" -eq "$before" ] || fail "a re-run wrote files"
# Interrupted (SIGINT to make, as Ctrl-C) while measuring, then re-run: the unfinished runs
# resume from their last snapshot, the finished ones are not redone (no two runs with the same
# parameters), every run ends finished.
resume=$results/resume
mk2=(make --no-print-directory -C "$here" PRESET=tiny BUILD="$build" RESULTS="$resume" TAPS=60)
db=$resume/tiny/results.db
( set -m; "${mk2[@]}" -j 2 report > "$results.interrupted.log" 2>&1 & echo $! > "$results.pid"; wait ) &
running_taps() {
  sqlite3 "$db" "SELECT coalesce(max(s.seq), 0) FROM snapshots s JOIN runs r USING (run_id)
                 WHERE r.tool = 'tapsim' AND r.status = 'running' AND s.seq > 0" 2>/dev/null || echo 0
}
for _ in $(seq 1 1200); do
  [ -s "$results.pid" ] && [ "$(running_taps)" -ge 10 ] && break
  sleep 0.1
done
kill -INT -- "-$(cat "$results.pid")"
wait
unfinished=$(sqlite3 "$db" "SELECT count(*) FROM runs WHERE status = 'running'")
[ "$unfinished" -ge 1 ] || fail "the interrupt came too late to leave an unfinished run"
"${mk2[@]}" -j 2 report > "$results.resumed.log" 2>&1 || { cat "$results.resumed.log"; fail "re-run failed"; }
grep -q "resuming after snapshot" "$results.resumed.log" || fail "no run resumed"
twice=$(sqlite3 "$db" "SELECT count(*) FROM (SELECT 1 FROM runs GROUP BY tool, params_key,
                                              model_identity HAVING count(*) > 1)")
[ "$twice" -eq 0 ] || fail "the re-run redid a run"
[ "$(sqlite3 "$db" "SELECT count(*) FROM runs WHERE status = 'running'")" -eq 0 ] || fail "unfinished runs left"
[ -s "$resume/tiny/report.html" ] || fail "no report after the resumed run"

echo "pipeline_tiny: ok ($(wc -l < "$out/data/tapped.csv") lines in tapped.csv)"
