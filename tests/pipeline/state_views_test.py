#!/usr/bin/env python3
"""The state views of schemas/views.sql on a database built from schemas/*.sql with hand-made
rows, their statistics computed by `netan statistics` (the path in GN_NETAN): which snapshots make
a state (transient from `sweep_runs`, else 500; compress seeds pooled, other parameters not), n,
mean, var, both CIs and the halves computed by hand, the runs' sweep and role, and the migration
of a version-4 `transients` table."""
import math
import os
import re
import sqlite3
import subprocess
import tempfile
import unittest

SCHEMAS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "schemas")
NETAN = os.environ.get("GN_NETAN", "netan")
# gn::store's PRAGMA application_id (libs/store/src/database.cpp), which netan checks.
APPLICATION_ID = 0x474E4554


def database(before=None, path=":memory:"):
    """The schema of schemas/*.sql (only the files named before `before`, if given), stamped as
    gn::store stamps it."""
    con = sqlite3.connect(path, isolation_level=None)
    names = [n for n in sorted(os.listdir(SCHEMAS))
             if n.endswith(".sql") and (before is None or n < before)]
    for name in names:
        with open(os.path.join(SCHEMAS, name)) as f:
            con.executescript(f.read())
    migrations = [n for n in names if re.match(r"\d{3}_", n)]
    con.execute(f"PRAGMA application_id = {APPLICATION_ID}")
    con.execute(f"PRAGMA user_version = {len(migrations)}")
    con.execute("INSERT INTO analyses (analysis_id, params, created_at, code_version)"
                " VALUES (1, 'a', 't', 'v')")
    return con


def add_run(con, run_id, tool, seed, params):
    con.execute("INSERT INTO runs (run_id, tool, uuid, seed, code_version, created_at, status,"
                " params_key, host, pid) VALUES (?, ?, ?, ?, 'v', 't', 'finished', ?, 'h', 1)",
                (run_id, tool, f"u{run_id}", seed, params))


def add_snapshot(con, run_id, seq, phi, k=4.0, flags=0, order=(None, None, None, None)):
    """A snapshot and its metrics; order: (psi6_slab, crystalline_slab, psi6_bed,
    crystalline_bed), NULL by default (as an analysis made before schema 010)."""
    cur = con.execute("INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time, steps,"
                      " relax_time, n_particles, n_contacts, n_rattlers, flags, box_width)"
                      " VALUES (?, ?, 2, ?, 0, 0, 0, 10, 20, 0, ?, 5)",
                      (run_id, seq, phi, flags))
    con.execute("INSERT INTO network_metrics (snapshot_id, analysis_id, n_nodes, n_edges,"
                " mean_degree, n_components, giant_size, sum_dist, n_pairs, mean_path, diameter,"
                " mean_fn, sigma_xx, sigma_xy, sigma_yx, sigma_yy, sigma_trace, psi6_slab,"
                " crystalline_slab, psi6_bed, crystalline_bed)"
                " VALUES (?, 1, 10, 20, ?, 1, 10, 45, 45, 1.0, 1, 1.0, 1, 0, 0, 1, 2, ?, ?, ?, ?)",
                (cur.lastrowid, k, *order))


class StateViews(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "t.db")
        self.con = con = database(path=self.path)
        # A tapsim run of 8 taps (seq 0 the start packing) with phi = 0.80 + 0.01 seq and a
        # hexatic order that follows it.
        add_run(con, 1, "tapsim", 1, "gamma=2;seed=1;taps=8")
        for seq in range(9):
            add_snapshot(con, 1, seq, 0.80 + 0.01 * seq, flags=1 if seq == 7 else 0,
                         order=(0.70 + 0.01 * seq, 0.25 + 0.05 * seq, 0.6, 0.2))
        # Two compress runs differing only in the seed, and one with another n whose order was
        # not measured.
        for run_id, seed, n in ((2, 1, 64), (3, 2, 64), (4, 3, 32)):
            add_run(con, run_id, "compress", seed, f"n={n};phi=0.82,0.85;seed={seed}")
            order = (None,) * 4 if run_id == 4 else (0.5, 0.1 * seed, 0.5, 0.1 * seed)
            add_snapshot(con, run_id, 1, 0.82, k=3.0 + seed, order=order)
            add_snapshot(con, run_id, 2, 0.85, k=5.0, order=order)

    def tearDown(self):
        self.con.close()
        self.dir.cleanup()

    def refresh(self):
        """netan statistics: the wide views and state_statistics from the rows as they are."""
        subprocess.run([NETAN, "statistics", "--db", self.path], check=True)

    def summary(self, kind):
        self.refresh()
        self.con.row_factory = sqlite3.Row
        return self.con.execute("SELECT * FROM state_summary WHERE state_kind = ? ORDER BY"
                                " state_run, state_seq", (kind,)).fetchall()

    def test_tapped_state_after_its_transient(self):
        # Without a sweep_runs row the paper's 500 taps: an 8-tap run has no state.
        self.assertEqual(self.summary("tapped"), [])
        self.con.execute("INSERT INTO sweep_runs (run_id, discard) VALUES (1, 3)")
        (s,) = self.summary("tapped")
        # seq 4..8: phi 0.84 .. 0.88, mean 0.86, var = (4 + 1 + 0 + 1 + 4) 1e-4 / 4 = 2.5e-4.
        self.assertEqual((s["n"], s["first_seq"], s["last_seq"], s["discard"]), (5, 4, 8, 3))
        self.assertAlmostEqual(s["phi_mean"], 0.86, places=12)
        self.assertAlmostEqual(s["phi_var"], 2.5e-4, places=15)
        self.assertAlmostEqual(s["phi_ci_paper"], 1.96 * math.sqrt(2.5e-4 / 5), places=12)
        # tau by hand, deviations -2, -1, 0, 1, 2 (x 0.01): c0 = 10/5 = 2; c1 = (2 + 0 + 0 + 2)/5
        # = 0.8, rho(1) = 0.4, tau(1) = 0.9 (1 < 5 tau); c2 = (0 - 1 + 0)/5 = -0.2, rho(2) = -0.1,
        # tau(2) = 0.8 (2 < 5 tau): no window up to n/2 = 2, so tau is the largest, 0.9, and the
        # CI the paper's times sqrt(1.8).
        self.assertAlmostEqual(s["phi_tau"], 0.9, places=12)
        self.assertAlmostEqual(s["phi_ci"], s["phi_ci_paper"] * math.sqrt(1.8), places=12)
        self.assertAlmostEqual(s["phi_n_eff"], 5 / 1.8, places=12)
        self.assertEqual(s["phi_reliable"], 0)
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
        self.con.execute("INSERT INTO sweep_runs (run_id, discard) VALUES (1, 0)")
        (s,) = self.summary("tapped")
        self.assertEqual((s["n"], s["first_seq"]), (8, 1))

    def test_compressed_states_pool_the_seeds_only(self):
        rows = self.summary("compressed")
        # Runs 2 and 3 pool (state_run 2), run 4 (another n) is on its own; one state per seq.
        self.assertEqual([(r["state_run"], r["state_seq"], r["n"], r["runs"]) for r in rows],
                         [(2, 1, 2, 2), (2, 2, 2, 2), (4, 1, 1, 1), (4, 2, 1, 1)])
        # <k> at seq 1 of runs 2 and 3: 4 and 5, mean 4.5, var 0.5, ci 1.96 sqrt(0.5 / 2); the
        # seeds are independent runs, so both CIs are that one.
        self.assertAlmostEqual(rows[0]["mean_degree_mean"], 4.5, places=12)
        self.assertAlmostEqual(rows[0]["mean_degree_ci"], 1.96 * 0.5, places=12)
        self.assertAlmostEqual(rows[0]["mean_degree_ci_paper"], 1.96 * 0.5, places=12)
        self.assertAlmostEqual(rows[0]["mean_degree_tau"], 0.5, places=12)
        # phi at seq 1 is the requested 0.82 in both: a value the protocol sets, no CI.
        self.assertIsNotNone(rows[0]["phi_var"])
        self.assertIsNone(rows[0]["phi_ci"])
        self.assertIsNone(rows[0]["phi_ci_paper"])
        # One packing: no variance, no CI (NULL, never 0), and not reliable.
        for col in ("mean_degree_var", "mean_degree_ci", "mean_degree_ci_paper",
                    "mean_degree_tau", "mean_degree_n_eff"):
            self.assertIsNone(rows[2][col], col)
        self.assertEqual(rows[2]["mean_degree_reliable"], 0)

    def test_the_hexatic_order_is_a_quantity_and_null_where_it_was_not_measured(self):
        self.con.execute("INSERT INTO sweep_runs (run_id, discard) VALUES (1, 3)")
        (s,) = self.summary("tapped")
        # seq 4..8: psi6 0.74 .. 0.78 (phi's series shifted: the same var, tau and CIs),
        # crystalline 0.45 .. 0.65, mean 0.55.
        self.assertAlmostEqual(s["psi6_slab_mean"], 0.76, places=12)
        self.assertAlmostEqual(s["psi6_slab_var"], s["phi_var"], places=15)
        self.assertAlmostEqual(s["psi6_slab_ci"], s["phi_ci"], places=12)
        self.assertAlmostEqual(s["crystalline_slab_mean"], 0.55, places=12)
        self.assertAlmostEqual(s["crystalline_slab_var"], 25 * s["phi_var"], places=12)
        self.assertAlmostEqual(s["psi6_bed_mean"], 0.6, places=12)
        self.assertAlmostEqual(s["crystalline_bed_mean"], 0.2, places=12)
        rows = self.summary("compressed")
        # Seeds 1 and 2 pooled: crystalline 0.1 and 0.2, mean 0.15.
        self.assertAlmostEqual(rows[0]["crystalline_slab_mean"], 0.15, places=12)
        # Run 4's order was not measured: no statistics of it, NULL (never 0) in state_summary,
        # beside its other quantities.
        self.assertEqual(rows[2]["state_run"], 4)
        self.assertAlmostEqual(rows[2]["mean_degree_mean"], 6.0, places=12)
        for q in ("psi6_slab", "crystalline_slab", "psi6_bed", "crystalline_bed"):
            for column in ("mean", "var", "ci", "ci_paper", "tau", "n_eff", "reliable"):
                self.assertIsNone(rows[2][f"{q}_{column}"], f"{q}_{column}")
        self.assertEqual(self.con.execute(
            "SELECT count(*) FROM state_statistics WHERE state_run = 4 AND quantity LIKE"
            " '%slab'").fetchone()[0], 0)
        # The four are quantities of a whole packing, in the schema's list after Tr Sigma.
        self.assertEqual(self.con.execute(
            "SELECT group_concat(quantity, ' ') FROM (SELECT quantity FROM quantities WHERE"
            " position BETWEEN 11 AND 16 ORDER BY position)").fetchone()[0],
            "sigma_trace psi6_slab crystalline_slab psi6_bed crystalline_bed fn_giant")

    def test_sweep_and_role_of_the_states(self):
        con = self.con
        con.execute("INSERT INTO sweep_runs VALUES (1, 'quick', 'measurement', NULL, 3)")
        con.execute("INSERT INTO sweep_runs VALUES (2, 'quick', 'reference', NULL, NULL)")
        con.execute("INSERT INTO sweep_runs VALUES (3, 'quick', 'reference', NULL, NULL)")
        self.refresh()
        rows = con.execute("SELECT state_kind, state_run, state_seq, gamma, n FROM state_summary"
                           " WHERE sweep = 'quick' AND role = 'measurement'").fetchall()
        self.assertEqual(rows, [("tapped", 1, 0, 2.0, 5)])
        # A compressed state has the label of its lowest run (2; run 4 is unlabelled).
        rows = con.execute("SELECT state_run, state_seq FROM state_summary WHERE role ="
                           " 'reference' ORDER BY state_seq").fetchall()
        self.assertEqual(rows, [(2, 1), (2, 2)])
        # state_runs: the run's Gamma from its parameters (compress: 0) beside its label.
        con.execute("INSERT INTO run_params VALUES (1, 'gamma', '2.5')")
        self.assertEqual(con.execute("SELECT run_gamma, sweep, role, discard FROM state_runs"
                                     " WHERE run_id = 1").fetchone(),
                         (2.5, "quick", "measurement", 3))
        self.assertEqual(con.execute("SELECT run_gamma FROM state_runs WHERE run_id = 2")
                         .fetchone(), (0.0,))

    def test_bad_labels_are_refused(self):
        bad = ["(1, 'quick', 'warmup', NULL, NULL)",   # not a role
               "(1, 'quick', 'anneal', NULL, NULL)",   # an anneal stage without its order
               "(1, 'quick', 'measurement', 2, NULL)",  # a stage outside the anneal
               "(1, NULL, 'measurement', NULL, NULL)",  # a role without a sweep
               "(1, '', 'measurement', NULL, NULL)",    # an empty sweep name
               "(1, 'quick', 'measurement', NULL, -1)"]  # a negative transient
        for values in bad:
            with self.assertRaises(sqlite3.IntegrityError, msg=values):
                self.con.execute("INSERT INTO sweep_runs VALUES " + values)
        self.assertEqual(self.con.execute("SELECT count(*) FROM sweep_runs").fetchone(), (0,))


class RolesMigration(unittest.TestCase):
    def test_transients_of_version_4_move_to_sweep_runs(self):
        con = database(before="005")
        add_run(con, 1, "tapsim", 1, "gamma=2;seed=1;taps=8")
        con.execute("INSERT INTO transients VALUES (1, 3)")
        with open(os.path.join(SCHEMAS, "007_roles.sql")) as f:
            con.executescript(f.read())
        self.assertEqual(con.execute("SELECT * FROM sweep_runs").fetchall(),
                         [(1, None, None, None, 3)])
        self.assertEqual(con.execute("SELECT discard, role FROM state_runs").fetchall(),
                         [(3, None)])
        self.assertIsNone(con.execute("SELECT name FROM sqlite_schema WHERE name ="
                                      " 'transients'").fetchone())


if __name__ == "__main__":
    unittest.main()
