#!/usr/bin/env python3
"""Load a sweep's states and one packing from a results database into pandas DataFrames.

    python3 docs/examples/load_results.py results/quick/results.db [SWEEP]

SWEEP is the preset's name (default quick). Prints the measurement states of the sweep (phi,
triangles and hexagons, each with its mean and both 95% CIs), then the last packing of the run
at the highest Gamma: its contacts, the mean degree recomputed here from them, and the mean
degree netan analyze stored for it (the two agree). Reads the database only. Needs Debian's
python3-pandas; sqlite3 is Python's own.
"""
import sqlite3
import sys

import pandas as pd


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[2].strip())
    db, sweep = sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else "quick"
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)

    # One row per state: every quantity q has q_mean, q_ci (allowing for correlated taps),
    # q_ci_paper (taps taken as independent), q_tau, q_n_eff and q_reliable.
    states = pd.read_sql_query(
        "SELECT state_run, gamma, n, phi_mean, phi_ci, phi_ci_paper, phi_reliable,"
        "       n3_mean, n3_ci, n6_mean, n6_ci"
        " FROM state_summary WHERE sweep = ? AND role = 'measurement'"
        "   AND analysis_id = (SELECT max(analysis_id) FROM analyses)"
        " ORDER BY gamma", con, params=(sweep,))
    if states.empty:
        sys.exit(f"{db}: no analysed measurement states in sweep '{sweep}'")
    print(f"{len(states)} states of sweep {sweep}")
    print(states.drop(columns="state_run").to_string(index=False))

    # The last packing of the run at the highest Gamma, and its contacts (j < 0: a wall).
    run = int(states.iloc[-1]["state_run"])
    snapshot, n_grains = con.execute(
        "SELECT snapshot_id, n_particles FROM snapshots WHERE run_id = ? ORDER BY seq DESC LIMIT 1",
        (run,)).fetchone()
    contacts = pd.read_sql_query("SELECT i, j, fn, ft FROM contacts WHERE snapshot_id = ?", con,
                                 params=(snapshot,))
    grain_grain = contacts[contacts.j >= 0]
    stored = con.execute(
        "SELECT mean_degree FROM network_metrics WHERE snapshot_id = ?"
        " AND analysis_id = (SELECT max(analysis_id) FROM analyses)", (snapshot,)).fetchone()
    print(f"\nsnapshot {snapshot} (run {run}): {n_grains} grains, {len(grain_grain)} grain-grain "
          f"and {len(contacts) - len(grain_grain)} wall contacts, mean F_n "
          f"{grain_grain.fn.mean():.4g} mg")
    print(f"mean degree 2E/N from the contacts: {2 * len(grain_grain) / n_grains:.12g}")
    print(f"mean degree stored by netan:        {stored[0]:.12g}")


if __name__ == "__main__":
    main()
