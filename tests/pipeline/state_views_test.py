#!/usr/bin/env python3
"""The state views of schemas/004_states.sql on a database built from schemas/*.sql with
hand-made rows: which snapshots make a state (transient from `transients`, else 500; compress
seeds pooled, other parameters not), and n, mean, var, ci and the halves computed by hand."""
import math
import os
import sqlite3
import unittest

SCHEMAS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "schemas")


def database():
    con = sqlite3.connect(":memory:")
    for name in sorted(os.listdir(SCHEMAS)):
        if name.endswith(".sql"):
            with open(os.path.join(SCHEMAS, name)) as f:
                con.executescript(f.read())
    con.execute("INSERT INTO analyses VALUES (1, 'a', 't', 'v')")
    return con


def add_run(con, run_id, tool, seed, params):
    con.execute("INSERT INTO runs (run_id, tool, uuid, seed, code_version, created_at, status,"
                " params_key, host, pid) VALUES (?, ?, ?, ?, 'v', 't', 'finished', ?, 'h', 1)",
                (run_id, tool, f"u{run_id}", seed, params))


def add_snapshot(con, run_id, seq, phi, k=4.0, flags=0):
    cur = con.execute("INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time, steps,"
                      " relax_time, n_particles, n_contacts, n_rattlers, flags, box_width)"
                      " VALUES (?, ?, 2, ?, 0, 0, 0, 10, 20, 0, ?, 5)",
                      (run_id, seq, phi, flags))
    con.execute("INSERT INTO network_metrics VALUES (?, 1, 10, 20, ?, 1, 10, 45, 45, 1.0, 1,"
                " 1.0, 1, 0, 0, 1, 2)", (cur.lastrowid, k))


class StateViews(unittest.TestCase):
    def setUp(self):
        self.con = con = database()
        # A tapsim run of 8 taps (seq 0 the start packing) with phi = 0.80 + 0.01 seq.
        add_run(con, 1, "tapsim", 1, "gamma=2;seed=1;taps=8")
        for seq in range(9):
            add_snapshot(con, 1, seq, 0.80 + 0.01 * seq, flags=1 if seq == 7 else 0)
        # Two compress runs differing only in the seed, and one with another n.
        for run_id, seed, n in ((2, 1, 64), (3, 2, 64), (4, 3, 32)):
            add_run(con, run_id, "compress", seed, f"n={n};phi=0.82,0.85;seed={seed}")
            add_snapshot(con, run_id, 1, 0.82, k=3.0 + seed)
            add_snapshot(con, run_id, 2, 0.85, k=5.0)

    def summary(self, kind):
        self.con.row_factory = sqlite3.Row
        return self.con.execute("SELECT * FROM state_summary WHERE state_kind = ? ORDER BY"
                                " state_run, state_seq", (kind,)).fetchall()

    def test_tapped_state_after_its_transient(self):
        # Without a transients row the paper's 500 taps: an 8-tap run has no state.
        self.assertEqual(self.summary("tapped"), [])
        self.con.execute("INSERT INTO transients VALUES (1, 3)")
        (s,) = self.summary("tapped")
        # seq 4..8: phi 0.84 .. 0.88, mean 0.86, var = (4 + 1 + 0 + 1 + 4) 1e-4 / 4 = 2.5e-4.
        self.assertEqual((s["n"], s["first_seq"], s["last_seq"], s["discard"]), (5, 4, 8, 3))
        self.assertAlmostEqual(s["phi_mean"], 0.86, places=12)
        self.assertAlmostEqual(s["phi_var"], 2.5e-4, places=15)
        self.assertAlmostEqual(s["phi_ci"], 1.96 * math.sqrt(2.5e-4 / 5), places=12)
        self.assertAlmostEqual(s["phi_max"] - s["phi_min"], 0.04, places=12)
        self.assertEqual(s["n_capped"], 1)  # seq 7
        self.assertAlmostEqual(s["mean_degree_var"], 0.0, places=15)
        # Halves: seq 4, 5 (0.845) and 6, 7, 8 (0.87).
        halves = self.con.execute("SELECT part, n, phi_mean FROM state_part_summary WHERE"
                                  " state_kind = 'tapped' AND part > 0 ORDER BY part").fetchall()
        self.assertEqual([(h[0], h[1]) for h in halves], [(1, 2), (2, 3)])
        self.assertAlmostEqual(halves[0][2], 0.845, places=12)
        self.assertAlmostEqual(halves[1][2], 0.87, places=12)

    def test_discard_zero_still_drops_the_start_packing(self):
        self.con.execute("INSERT INTO transients VALUES (1, 0)")
        (s,) = self.summary("tapped")
        self.assertEqual((s["n"], s["first_seq"]), (8, 1))

    def test_compressed_states_pool_the_seeds_only(self):
        rows = self.summary("compressed")
        # Runs 2 and 3 pool (state_run 2), run 4 (another n) is on its own; one state per seq.
        self.assertEqual([(r["state_run"], r["state_seq"], r["n"], r["runs"]) for r in rows],
                         [(2, 1, 2, 2), (2, 2, 2, 2), (4, 1, 1, 1), (4, 2, 1, 1)])
        # <k> at seq 1 of runs 2 and 3: 4 and 5, mean 4.5, var 0.5, ci 1.96 sqrt(0.5 / 2).
        self.assertAlmostEqual(rows[0]["mean_degree_mean"], 4.5, places=12)
        self.assertAlmostEqual(rows[0]["mean_degree_ci"], 1.96 * 0.5, places=12)
        # One packing: no variance, no CI.
        self.assertIsNone(rows[2]["mean_degree_var"])
        self.assertIsNone(rows[2]["mean_degree_ci"])


if __name__ == "__main__":
    unittest.main()
