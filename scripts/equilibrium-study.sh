#!/usr/bin/env bash
# Sensitivity of the steady state to the equilibrium detector (the equilibrium detector, docs/model.md).
# Two parts (docs/studies/equilibrium.md):
#  1. paired: every snapshot of the default run is relaxed further until each 10x stricter
#     criterion is met too (tapsim-relax-check); the shifts of phi and <k> show whether the
#     default detector cuts relaxations short, free of tap-to-tap noise;
#  2. independent runs: tapsim with each threshold tightened 10x; per variant the mean and 95%
#     CI (allowing for correlated taps) of phi and <k> (grain-grain contacts, 2E/N) over the taps
#     after the transient, from the database's state_summary.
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

# The state of every run is its taps after the first DISCARD: recorded once, read by both parts.
"$build/apps/netan/netan" transient --db "$db" --discard "$discard"
echo "== 1. paired: default snapshots relaxed further under each stricter criterion"
for id in $(sqlite3 "$db" "SELECT r.run_id FROM runs r JOIN run_params s ON s.run_id = r.run_id
      AND s.name = 'stable-steps' AND s.value = '2000' JOIN run_params v ON v.run_id = r.run_id
      AND v.name = 'v-tol' AND v.value = '0.001' JOIN run_params c ON c.run_id = r.run_id
      AND c.name = 'check-every' AND c.value = '100' ORDER BY r.run_id"); do
  "$build/apps/tapsim/tapsim-relax-check" --db "$db" --run "$id" 2>/dev/null
done
echo
# <k> is netan's mean degree of the whole bed's contact network (grain-grain contacts, 2E/N); the
# means and their 95% CIs (allowing for correlated taps, docs/statistics.md) are state_summary's.
"$build/apps/netan/netan" analyze --db "$db" -q
echo "== 2. independent runs per variant (95% CIs allowing for correlated taps; ? = unreliable)"
sqlite3 -header -column "$db" <<SQL
WITH params AS (
  SELECT run_id,
         max(CASE WHEN name = 'stable-steps' THEN value END) AS stable_steps,
         max(CASE WHEN name = 'v-tol' THEN value END) AS v_tol,
         max(CASE WHEN name = 'check-every' THEN value END) AS check_every
  FROM run_params GROUP BY run_id),
relax AS (
  SELECT st.run_id, avg(s.relax_time) AS relax, max(s.relax_time) AS relax_max
  FROM state_snapshots st JOIN snapshots s USING (snapshot_id) GROUP BY st.run_id),
labelled AS (
  SELECT st.state_run AS run_id, st.gamma, st.n, st.n_capped AS capped,
         st.phi_mean AS phi, st.phi_ci, st.phi_reliable,
         st.mean_degree_mean AS k, st.mean_degree_ci AS k_ci, st.mean_degree_reliable AS k_reliable,
         r.relax, r.relax_max,
         CASE WHEN stable_steps = '20000' THEN 'stable-steps x10'
              WHEN v_tol = '0.0001' THEN 'v-tol /10'
              WHEN check_every = '10' THEN 'check-every /10'
              ELSE 'default' END AS variant
  FROM state_summary st JOIN params p ON p.run_id = st.state_run
  JOIN relax r ON r.run_id = st.state_run
  WHERE st.state_kind = 'tapped')
SELECT l.gamma, l.variant, l.n,
       printf('%.4f', l.phi) AS phi,
       printf('%.4f', l.phi_ci) || CASE WHEN l.phi_reliable THEN '' ELSE '?' END AS phi_ci95,
       printf('%+.4f', l.phi - d.phi) AS dphi,
       printf('%.3f', l.k) AS k,
       printf('%.3f', l.k_ci) || CASE WHEN l.k_reliable THEN '' ELSE '?' END AS k_ci95,
       printf('%+.3f', l.k - d.k) AS dk,
       CASE WHEN abs(l.phi - d.phi) < d.phi_ci AND abs(l.k - d.k) < d.k_ci THEN 'yes' ELSE 'NO' END
         AS within_ci,
       printf('%.1f', l.relax) AS relax, printf('%.1f', l.relax_max) AS relax_max,
       CAST(l.capped AS INTEGER) AS capped
FROM labelled l JOIN labelled d ON d.gamma = l.gamma AND d.variant = 'default'
ORDER BY l.gamma, l.variant <> 'default', l.variant;
SQL
