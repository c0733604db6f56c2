#!/usr/bin/env bash
# Sensitivity of the steady state to the equilibrium detector (the equilibrium detector, docs/model.md).
# Two parts (docs/studies/equilibrium.md):
#  1. paired: every snapshot of the default run is relaxed further until each 10x stricter
#     criterion is met too (tapsim-relax-check); the shifts of phi and <k> show whether the
#     default detector cuts relaxations short, free of tap-to-tap noise;
#  2. independent runs: tapsim with each threshold tightened 10x; per variant the mean and 95%
#     CI of phi and <k> (grain-grain contacts, 2E/N) over the taps after the transient.
#   scripts/equilibrium-study.sh [BUILD_DIR] [OUT_DIR]    (env: GAMMAS, TAPS, DISCARD, NU)
# NU: tapsim's --nu (empty: its default).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/results/equilibrium-study}
gammas=${GAMMAS:-"2 4 10"}
taps=${TAPS:-60}
discard=${DISCARD:-20}
nu=${NU:-}
mkdir -p "$out"
db="$out/study.db"

declare -A variant=(
  [default]=""
  [stable-steps-x10]="--stable-steps 20000"
  [v-tol-div10]="--v-tol 1e-4"
  [check-every-div10]="--check-every 10"
)
jobs=()
for g in $gammas; do
  for v in "${!variant[@]}"; do
    # shellcheck disable=SC2086
    "$build/apps/tapsim/tapsim" --db "$db" --gamma "$g" --taps "$taps" ${nu:+--nu "$nu"} ${variant[$v]} -q \
      > "$out/$v-$g.log" 2>&1 &
    jobs+=($!)
    # two at a time (2 cores)
    if [ $(jobs -rp | wc -l) -ge 2 ]; then wait -n; fi
  done
done
wait

echo "== 1. paired: default snapshots relaxed further under each stricter criterion"
for id in $(sqlite3 "$db" "SELECT r.run_id FROM runs r JOIN run_params s ON s.run_id = r.run_id
      AND s.name = 'stable-steps' AND s.value = '2000' JOIN run_params v ON v.run_id = r.run_id
      AND v.name = 'v-tol' AND v.value = '0.001' JOIN run_params c ON c.run_id = r.run_id
      AND c.name = 'check-every' AND c.value = '100' ORDER BY r.run_id"); do
  "$build/apps/tapsim/tapsim-relax-check" --db "$db" --run "$id" --discard "$discard" 2>/dev/null
done
echo
echo "== 2. independent runs per variant (CI assumes independent taps; see the doc)"
sqlite3 -header -column "$db" <<SQL
WITH params AS (
  SELECT run_id,
         max(CASE WHEN name = 'stable-steps' THEN value END) AS stable_steps,
         max(CASE WHEN name = 'v-tol' THEN value END) AS v_tol,
         max(CASE WHEN name = 'check-every' THEN value END) AS check_every
  FROM run_params GROUP BY run_id),
per_snap AS (
  SELECT s.run_id, s.gamma, s.phi, s.relax_time, s.flags,
         2.0 * (SELECT count(*) FROM contacts c WHERE c.snapshot_id = s.snapshot_id AND c.j >= 0)
             / s.n_particles AS k
  FROM snapshots s WHERE s.seq > $discard),
stats AS (
  SELECT p.run_id, gamma, count(*) AS n, avg(phi) AS phi, avg(k) AS k,
         1.96 * sqrt((sum(phi * phi) - count(*) * avg(phi) * avg(phi)) / (count(*) - 1)) / sqrt(count(*)) AS phi_ci,
         1.96 * sqrt((sum(k * k) - count(*) * avg(k) * avg(k)) / (count(*) - 1)) / sqrt(count(*)) AS k_ci,
         avg(relax_time) AS relax, max(relax_time) AS relax_max, sum(flags & 1) AS capped
  FROM per_snap p GROUP BY p.run_id),
labelled AS (
  SELECT st.*, CASE WHEN stable_steps = '20000' THEN 'stable-steps x10'
                    WHEN v_tol = '0.0001' THEN 'v-tol /10'
                    WHEN check_every = '10' THEN 'check-every /10'
                    ELSE 'default' END AS variant
  FROM stats st JOIN params USING (run_id))
SELECT l.gamma, l.variant, l.n,
       printf('%.4f', l.phi) AS phi, printf('%.4f', l.phi_ci) AS phi_ci95,
       printf('%+.4f', l.phi - d.phi) AS dphi,
       printf('%.3f', l.k) AS k, printf('%.3f', l.k_ci) AS k_ci95,
       printf('%+.3f', l.k - d.k) AS dk,
       CASE WHEN abs(l.phi - d.phi) < d.phi_ci AND abs(l.k - d.k) < d.k_ci THEN 'yes' ELSE 'NO' END
         AS within_ci,
       printf('%.1f', l.relax) AS relax, printf('%.1f', l.relax_max) AS relax_max, l.capped
FROM labelled l JOIN labelled d ON d.gamma = l.gamma AND d.variant = 'default'
ORDER BY l.gamma, l.variant <> 'default', l.variant;
SQL
