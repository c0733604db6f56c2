#!/usr/bin/env bash
# CTest pipeline_slurm (label slurm): the tiny preset through a real single-node Slurm started
# here (cluster.sh), against a local make of the same sweep. Checks that the merged database's
# snapshots, grains and contacts are identical to the local ones (runs matched by tool and
# parameters, init-run by the run it names), that the report and figures exist, that an array
# task killed mid-run (scancel --signal=KILL) and requeued resumes to the same rows, and that a
# second `make slurm` submits nothing. Every daemon it started is stopped by pid on exit.
# Needs root (the daemons); elsewhere it skips with one line (exit 77).
# Usage: test-slurm.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")/.." && pwd)
fail() { echo "pipeline_slurm: FAIL: $*" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then
  echo "pipeline_slurm: SKIP: needs root to start a private Slurm (munged, slurmctld, slurmd)"
  exit 77
fi
"$here/../scripts/setup-slurm.sh" || fail "cannot install slurm-wlm and munge"

rm -rf "$work"
mkdir -p "$work"
# shellcheck source=cluster.sh
source "$here/slurm/cluster.sh"
trap cluster_stop EXIT
cluster_start "$work/cluster" || fail "the private cluster did not start"

# The tiny preset with 30 taps per Gamma, so that a measurement task lives long enough to be
# killed in the middle of its run: its 48 grains tap at about 7 taps per second (2026-12-25), and
# with 10 taps a kill sent after the second snapshot arrived after the last one on a busy
# machine (the poll, scancel and the daemons' delivery take a few tenths of a second each).
sweep=(PRESET=tiny TAPS=30 BUILD="$build" PROGRESS_EVERY=1)
t0=$(date +%s.%N)
make --no-print-directory -C "$here" "${sweep[@]}" RESULTS="$work/local" -j 2 report \
  > "$work/local.log" 2>&1 || { tail -n 20 "$work/local.log"; fail "local make failed"; }
t1=$(date +%s.%N)
slurm_make=(make --no-print-directory -C "$here" "${sweep[@]}" SLURM_RESULTS="$work/slurm" SLURM_NO_BUILD=1 slurm)
"${slurm_make[@]}" > "$work/submit.log" 2>&1 || { cat "$work/submit.log"; fail "make slurm failed"; }
grep -q "report (when the jobs are done): $work/slurm/tiny/report.html" "$work/submit.log" ||
  { cat "$work/submit.log"; fail "make slurm did not say where the report will be"; }

# Kill the first measurement task (Gamma 8) once its run has stored a tap, then requeue it.
shard=$work/slurm/tiny/shards/tap-g8.db
own_run="SELECT count(*) FROM snapshots WHERE run_id = (SELECT max(run_id) FROM runs) AND
         (SELECT status FROM runs ORDER BY run_id DESC LIMIT 1) = 'running'"
tap_job=$(squeue -h --name=gn-tiny-tap -o %F | head -n 1)
[ -n "$tap_job" ] || fail "no measurement array in the queue"
stored=0
for _ in $(seq 1 3000); do
  [ -e "$shard" ] && stored=$(sqlite3 -readonly "$shard" ".timeout 2000" "$own_run" 2>/dev/null || echo 0)
  [ "$stored" -ge 2 ] && break
  sleep 0.1
done
[ "$stored" -ge 2 ] || fail "the Gamma 8 task never stored a tap"
scancel --signal=KILL "${tap_job}_1"
for _ in $(seq 1 100); do
  [ -z "$(squeue -h -j "${tap_job}_1" -t RUNNING,COMPLETING 2>/dev/null)" ] && break
  sleep 0.1
done
# Read-write: a kill in the middle of a write leaves a hot journal, which only a connection that
# may write rolls back (a read-only one fails with "attempt to write a readonly database"); the
# requeued task's own open would roll it back the same way.
left=$(sqlite3 "$shard" ".timeout 2000" "$own_run")
[ "$left" -ge 2 ] || fail "the killed task's run is not left unfinished (the kill came too late)"
scontrol requeue "${tap_job}_1" || fail "scontrol requeue ${tap_job}_1 failed"
# Once it has finished, the user's recovery: make slurm again. The merge waiting on the killed
# task may have been given up by Slurm (DependencyNeverSatisfied); the re-run submits it and
# the report again if so, and no run: every run is done or queued.
for _ in $(seq 1 3000); do
  [ -e "$work/slurm/tiny/shards/tap-g8.done" ] && break
  sleep 0.2
done
[ -e "$work/slurm/tiny/shards/tap-g8.done" ] || fail "the requeued task did not finish"
"${slurm_make[@]}" > "$work/recover.log" 2>&1 || { cat "$work/recover.log"; fail "make slurm after the requeue failed"; }
! grep -E "submitted gn-tiny-(anneal|tap|compress)" "$work/recover.log" ||
  fail "make slurm after the requeue submitted a run again"

for _ in $(seq 1 3000); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.2
done
t2=$(date +%s.%N)
[ -z "$(squeue -h)" ] || { squeue; fail "jobs still queued after 10 min"; }
out=$work/slurm/tiny
grep -q "resuming after snapshot" "$out"/logs/gn-tiny-tap-*_1.log || fail "the requeued task did not resume"
[ -s "$out/report.html" ] || { tail -n 20 "$out"/logs/*.log; fail "no report.html"; }
for stem in fig1_phi fig2_contacts fig2_forces fig3_network fig4_polygons fig5_force_networks \
            fig6_force_distribution fig7_polygon_forces sigma_trace transient; do
  [ -s "$out/figures/$stem.svg" ] || fail "missing figure $stem.svg"
done

# The same rows in both databases: runs matched by tool and parameters (init-run aside), then
# every snapshot, grain and contact column compared exactly (EXCEPT both ways).
compare=$(sqlite3 -readonly "$work/local/tiny/results.db" ".timeout 10000" "
  ATTACH '$out/results.db' AS s;
  CREATE TEMP TABLE key_main AS SELECT r.run_id, r.tool || ':' || (SELECT group_concat(name || '=' || value, ';')
    FROM (SELECT name, value FROM main.run_params p WHERE p.run_id = r.run_id AND name != 'init-run' ORDER BY name)) AS k
    FROM main.runs r;
  CREATE TEMP TABLE key_s AS SELECT r.run_id, r.tool || ':' || (SELECT group_concat(name || '=' || value, ';')
    FROM (SELECT name, value FROM s.run_params p WHERE p.run_id = r.run_id AND name != 'init-run' ORDER BY name)) AS k
    FROM s.runs r;
  CREATE TEMP VIEW rows_main AS
    SELECT 'init', k.k, i.k, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 FROM main.run_params p JOIN key_main k USING (run_id)
      JOIN key_main i ON i.run_id = CAST(p.value AS INTEGER) WHERE p.name = 'init-run'
    UNION ALL SELECT 'snapshot', k.k, x.seq, x.phi, x.steps, x.sim_time, x.relax_time, x.n_contacts, x.n_rattlers,
      x.flags, x.column_height, x.pressure, x.z, x.gamma FROM main.snapshots x JOIN key_main k USING (run_id)
    UNION ALL SELECT 'particle', k.k, s.seq, p.particle_id, p.x, p.y, p.r, p.theta, p.vx, p.vy, p.omega, p.fx, p.fy,
      p.torque FROM main.particles p JOIN main.snapshots s USING (snapshot_id) JOIN key_main k ON k.run_id = s.run_id
    UNION ALL SELECT 'contact', k.k, s.seq, c.i, c.j, c.fn, c.ft, c.xi, c.cx, c.cy, 0, 0, 0, 0
      FROM main.contacts c JOIN main.snapshots s USING (snapshot_id) JOIN key_main k ON k.run_id = s.run_id;
  CREATE TEMP VIEW rows_s AS
    SELECT 'init', k.k, i.k, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 FROM s.run_params p JOIN key_s k USING (run_id)
      JOIN key_s i ON i.run_id = CAST(p.value AS INTEGER) WHERE p.name = 'init-run'
    UNION ALL SELECT 'snapshot', k.k, x.seq, x.phi, x.steps, x.sim_time, x.relax_time, x.n_contacts, x.n_rattlers,
      x.flags, x.column_height, x.pressure, x.z, x.gamma FROM s.snapshots x JOIN key_s k USING (run_id)
    UNION ALL SELECT 'particle', k.k, s.seq, p.particle_id, p.x, p.y, p.r, p.theta, p.vx, p.vy, p.omega, p.fx, p.fy,
      p.torque FROM s.particles p JOIN s.snapshots s USING (snapshot_id) JOIN key_s k ON k.run_id = s.run_id
    UNION ALL SELECT 'contact', k.k, s.seq, c.i, c.j, c.fn, c.ft, c.xi, c.cx, c.cy, 0, 0, 0, 0
      FROM s.contacts c JOIN s.snapshots s USING (snapshot_id) JOIN key_s k ON k.run_id = s.run_id;
  SELECT (SELECT count(*) FROM rows_main), (SELECT count(*) FROM rows_s),
         (SELECT count(*) FROM (SELECT * FROM rows_main EXCEPT SELECT * FROM rows_s)),
         (SELECT count(*) FROM (SELECT * FROM rows_s EXCEPT SELECT * FROM rows_main)),
         (SELECT count(*) FROM main.runs), (SELECT count(*) FROM s.runs);")
IFS='|' read -r n_local n_slurm only_local only_slurm runs_local runs_slurm <<< "$compare"
[ "$n_local" -gt 1000 ] || fail "the local database has only $n_local rows"
[ "$n_local" = "$n_slurm" ] && [ "$only_local" = 0 ] && [ "$only_slurm" = 0 ] && [ "$runs_local" = "$runs_slurm" ] ||
  fail "merged database differs from the local one: $n_local vs $n_slurm rows, $only_local only local, $only_slurm only merged, runs $runs_local vs $runs_slurm"

# Everything is done: a second make slurm submits nothing.
"${slurm_make[@]}" > "$work/resubmit.log" 2>&1 || { cat "$work/resubmit.log"; fail "second make slurm failed"; }
grep -q "nothing to submit" "$work/resubmit.log" || { cat "$work/resubmit.log"; fail "the second make slurm submitted jobs"; }
[ -z "$(squeue -h)" ] || fail "jobs in the queue after the second make slurm"

awk -v n="$n_local" -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "pipeline_slurm: ok (%d rows identical; local make -j2 %.0f s, Slurm with a killed and requeued task %.0f s)\n", n, b - a, c - b }'
