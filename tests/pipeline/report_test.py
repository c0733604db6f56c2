#!/usr/bin/env python3
"""Unit tests of pipeline/report.py's analysis (the branch test at equal phi, the stdout summary
and the stationarity check) and of its state table, on small synthetic states whose answers are
worked out by hand in the comments."""
import html
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "pipeline"))
import report  # noqa: E402
from report import Estimate  # noqa: E402


# The quantities and their names, as the schema's view `quantities` gives them (a subset).
LABELS = {"phi": "φ", "mean_degree": "⟨k⟩", "n3": "triangles", "n4": "squares",
          "n6": "hexagons", "crystalline_slab": "crystalline (φ slab)"}


def state(gamma, phi, n3=(0.0, 0.0), n4=(0.0, 0.0), n=10, halves=(), phi_range=(0.0, 0.01),
          capped=0):
    """A tapped state with phi = (mean, ci[, ci_paper, n_eff, reliable]), the given triangles and
    squares, the rest 0 ± 0."""
    values = {stem: Estimate(0.0, 0.0) for stem in LABELS}
    values.update(phi=Estimate(*phi), n3=Estimate(*n3), n4=Estimate(*n4))
    return report.State(kind="tapped", run=int(gamma * 10), seq=0, gamma=gamma, n=n, runs=1,
                        discard=5, n_capped=capped, phi_min=phi_range[0],
                        phi_max=phi_range[1], values=values,
                        halves=tuple(Estimate(*h) for h in halves))


# phi falls from Gamma = 1 to a minimum at Gamma = 4 and rises again.
SWEEP = [
    state(1, (0.86, 0.002)),
    state(2, (0.82, 0.002), n3=(8, 1), n4=(10, 1)),
    state(4, (0.80, 0.002)),
    state(6, (0.81, 0.002), n3=(10, 1), n4=(10.5, 0.5)),
    state(10, (0.85, 0.002), n3=(14, 3), n4=(12.5, 0.5)),
]


class KeyTest(unittest.TestCase):
    def test_minimum_is_the_interior_state_of_lowest_phi(self):
        self.assertEqual(report.phi_minimum(SWEEP), 2)
        # At an end of the sweep, or with fewer than three states, there is no minimum.
        self.assertIsNone(report.phi_minimum(SWEEP[2:]))
        self.assertIsNone(report.phi_minimum(SWEEP[:2]))

    def test_interpolation_weights_between_the_bracketing_states(self):
        # phi = 0.82 lies between Gamma = 6 (0.81) and 10 (0.85): t = 0.01 / 0.04 = 0.25.
        weighted, how = report.partner(0.82, SWEEP[3:])
        self.assertEqual([s.gamma for s, _ in weighted], [6, 10])
        self.assertAlmostEqual(weighted[0][1], 0.75, places=12)
        self.assertAlmostEqual(weighted[1][1], 0.25, places=12)
        self.assertEqual(how, "interpolated Γ 6–10")
        # phi = 0.86 is outside the branch: the closest state, Gamma = 10.
        weighted, how = report.partner(0.86, SWEEP[3:])
        self.assertEqual([(s.gamma, w) for s, w in weighted], [(10, 1.0)])
        self.assertEqual(how, "closest, Γ = 10")

    def test_relative_differences_and_ci_separation(self):
        rows = report.key_test(SWEEP, 2, LABELS)
        self.assertEqual([r.label for r in rows], ["Γ = 1", "Γ = 2"])
        cells = {c.name: c for c in rows[1].cells}
        # triangles: branch 0.75 * 10 + 0.25 * 14 = 11, CI 0.75 * 1 + 0.25 * 3 = 1.5;
        # (11 - 8) / 8 = +37.5%; |11 - 8| = 3 > 1 + 1.5: the CIs separate.
        t = cells["triangles"]
        self.assertAlmostEqual(t.b.mean, 11.0, places=12)
        self.assertAlmostEqual(t.b.ci, 1.5, places=12)
        self.assertAlmostEqual(t.rel, 0.375, places=12)
        self.assertTrue(t.separate)
        # squares: branch 0.75 * 10.5 + 0.25 * 12.5 = 11 ± 0.5 against 10 ± 1: +10%, and
        # |11 - 10| = 1 < 1 + 0.5: they overlap.
        q = cells["squares"]
        self.assertAlmostEqual(q.b.mean, 11.0, places=12)
        self.assertAlmostEqual(q.rel, 0.1, places=12)
        self.assertFalse(q.separate)
        # phi itself: the branch at 0.75 * 0.81 + 0.25 * 0.85 = 0.82, the pairing overlaps.
        self.assertAlmostEqual(cells["φ"].b.mean, 0.82, places=12)
        self.assertFalse(cells["φ"].separate)

    def test_equal_phi_pairs_are_the_overlapping_cis(self):
        # In SWEEP no two phi CIs overlap (closest: 2 vs 6, |0.82 - 0.81| = 0.01 > 0.004).
        # With Gamma = 6 at 0.815 ± 0.004: 2 vs 6 overlap (0.005 <= 0.002 + 0.004); 4 vs 6 do
        # not (0.015 > 0.006), nor 1 vs 10 (0.01 > 0.004).
        sweep = SWEEP[:3] + [state(6, (0.815, 0.004))] + SWEEP[4:]
        self.assertEqual([r.label for r in report.equal_phi_pairs(sweep, LABELS)], ["Γ = 2 vs 6"])
        self.assertEqual(report.equal_phi_pairs(SWEEP, LABELS), [])

    def test_an_unreliable_ci_marks_a_separation_as_unsure(self):
        # As above, triangles 8 ± 1 against the branch's 11 ± 1.5 separate; with Gamma = 2's CI
        # from fewer than 40 effective taps the verdict is 'unsure' (? on stdout), not '*'.
        sweep = list(SWEEP)
        sweep[1] = state(2, (0.82, 0.002), n3=(8, 1, 0.5, 12.0, False), n4=(10, 1))
        cells = {c.name: c for c in report.key_test(sweep, 2, LABELS)[1].cells}
        self.assertEqual(cells["triangles"].verdict, "unsure")
        self.assertFalse(cells["triangles"].separate)
        self.assertIn("triangles +37.5%?", report.comparison_line(
            report.key_test(sweep, 2, LABELS)[1]))

    def test_the_papers_ci_is_asked_separately(self):
        # Triangles 8 ± 1 (paper's CI 0.5) against the branch's 11 ± 1.5 (paper's 0.5) separate
        # by both CIs; with a correlation-aware CI of 3 they overlap, the paper's still separate.
        sweep = list(SWEEP)
        sweep[3] = state(6, (0.81, 0.002), n3=(10, 1, 0.5), n4=(10.5, 0.5))
        sweep[4] = state(10, (0.85, 0.002), n3=(14, 3, 0.5), n4=(12.5, 0.5))
        sweep[1] = state(2, (0.82, 0.002), n3=(8, 3, 0.5), n4=(10, 1))
        cells = {c.name: c for c in report.key_test(sweep, 2, LABELS)[1].cells}
        self.assertEqual((cells["triangles"].verdict, cells["triangles"].verdict_paper),
                         ("ovl", "sep"))
        sweep[1] = state(2, (0.82, 0.002), n3=(8, 1, 0.5), n4=(10, 1))
        cells = {c.name: c for c in report.key_test(sweep, 2, LABELS)[1].cells}
        self.assertEqual((cells["triangles"].verdict, cells["triangles"].verdict_paper),
                         ("sep", "sep"))

    def test_one_snapshot_has_no_ci_and_is_never_marked(self):
        # One kept tap: no CI (None, shown as '—'); its difference is not marked, however large.
        sweep = list(SWEEP)
        sweep[1] = state(2, (0.82, 0.002), n3=(30.0, None), n4=(10, 1), n=1)
        cells = {c.name: c for c in report.key_test(sweep, 2, LABELS)[1].cells}
        self.assertEqual(cells["triangles"].verdict, "none")
        self.assertEqual(report.fmt(cells["triangles"].a), "30 ± —")
        self.assertNotIn("*", report.comparison_line(report.key_test(sweep, 2, LABELS)[1]))

    def test_a_constant_is_exact(self):
        # A value the protocol sets (no CI, but a variance at rounding level) is shown without a
        # CI and counts as exact: 0.82 against 0.83 ± 0.005 separates.
        const = Estimate(0.82, None, None, None, True, constant=True)
        self.assertEqual(report.fmt(const), "0.82")
        self.assertEqual(report.verdict(const, Estimate(0.83, 0.005)), "sep")
        self.assertEqual(report.verdict(const, Estimate(0.823, 0.005)), "ovl")


class StdoutSummary(unittest.TestCase):
    def test_leads_with_the_branch_test_then_the_secondary_pairs(self):
        # Minimum at Gamma = 4; Gamma = 6 at 0.815 ± 0.004 overlaps Gamma = 2 (a secondary pair).
        # Branch test of Gamma = 2 (phi 0.82): between 6 (0.815) and 10 (0.85), t = 0.005/0.035
        # = 1/7, triangles of the branch (6/7) 0 + (1/7) 14 = 2 against 8: -75.0%, CIs 1 and
        # 3/7 separate (6 > 1.43). Gamma = 1 (0.86) is above the branch: the closest, 10.
        tapped = SWEEP[:3] + [state(6, (0.815, 0.004))] + SWEEP[4:]
        sweep = report.Sweep(db="x.db", tapped=tapped, compressed=[], runs=[], labels=LABELS)
        lines = report.stdout_summary("t", sweep, report.analyse(sweep)).splitlines()
        self.assertIn("the branch test", lines[0])
        self.assertTrue(lines[1].startswith("  Γ = 1 vs closest, Γ = 10: "), lines[1])
        self.assertTrue(lines[2].startswith("  Γ = 2 vs interpolated Γ 6–10: "), lines[2])
        self.assertIn("triangles -75.0%*", lines[2])
        self.assertTrue(lines[3].startswith("phi per Gamma"), lines[3])
        self.assertIn("<- minimum", lines[3 + 3])
        self.assertTrue(lines[9].startswith("secondary pairs"), lines[9])
        self.assertTrue(lines[10].startswith("  Γ = 2 vs 6: "), lines[10])
        self.assertEqual(len(lines), 11)


def table_cells(page):
    """The header and the cells of each row of one state table, as displayed."""
    rows = re.findall(r"<tr>(.*?)</tr>", page, re.S)
    head = [html.unescape(h) for h in re.findall(r"<th>(.*?)</th>", rows[0], re.S)]
    return head, [[html.unescape(c) for c in re.findall(r"<td>(.*?)</td>", r, re.S)]
                  for r in rows[1:]]


class StateTable(unittest.TestCase):
    def test_shows_the_crystalline_fraction_of_the_slab_with_both_cis(self):
        ordered = state(2, (0.82, 0.002))
        ordered.values["crystalline_slab"] = Estimate(0.4412, 0.031, 0.012, 55.0, True)
        few = state(3, (0.81, 0.002))
        few.values["crystalline_slab"] = Estimate(0.25, 0.04, 0.02, 12.0, False)
        # An analysis made before the order was stored: no value, shown as such (not 0).
        unmeasured = state(4, (0.80, 0.002))
        unmeasured.values["crystalline_slab"] = Estimate(None, None)
        head, rows = table_cells(report.state_table([ordered, few, unmeasured], "Tapped states",
                                                    LABELS, checks={}))
        # Columns: Gamma, n, phi, phi's paper CI, phi's n_eff, then the quantities after phi.
        column = head.index("crystalline (φ slab)")
        self.assertEqual([r[0] for r in rows], ["2", "3", "4"])
        self.assertEqual(rows[0][column], "0.4412 ± 0.031<br><small>paper ± 0.012</small>")
        # From fewer than 40 effective taps: the CI is marked unreliable.
        self.assertEqual(rows[1][column], "0.25 ± 0.04?<br><small>paper ± 0.02</small>")
        self.assertEqual(rows[2][column], "—<br><small>paper ± —</small>")

    def test_a_state_without_the_order_is_never_compared_on_it(self):
        # The branch test of SWEEP with the high branch's order missing: the crystalline cell
        # cannot be compared ('none', no mark), the others are as before.
        sweep = list(SWEEP)
        for k in (3, 4):
            sweep[k] = state(sweep[k].gamma, (sweep[k].values["phi"].mean, 0.002))
            sweep[k].values.update(n3=SWEEP[k].values["n3"], n4=SWEEP[k].values["n4"],
                                   crystalline_slab=Estimate(None, None))
        sweep[1].values["crystalline_slab"] = Estimate(0.5, 0.01)
        cells = {c.name: c for c in report.key_test(sweep, 2, LABELS)[1].cells}
        self.assertEqual(cells["crystalline (φ slab)"].verdict, "none")
        self.assertIsNone(cells["crystalline (φ slab)"].b.mean)
        self.assertTrue(cells["triangles"].separate)
        line = report.comparison_line(report.key_test(sweep, 2, LABELS)[1])
        self.assertTrue(line.endswith("crystalline (φ slab) +nan%"), line)
        self.assertIn("triangles +37.5%*", line)


class Stationarity(unittest.TestCase):
    def test_verdicts(self):
        # phi moves by 0.0005 < 0.001 over the kept taps: frozen, whatever the halves say.
        frozen = state(1, (0.86, 0.0), halves=((0.8600, 0.0), (0.8605, 0.0)),
                       phi_range=(0.8600, 0.8605))
        self.assertEqual(report.stationarity(frozen).status, "frozen")
        # Halves 0.80 ± 0.002 and 0.81 ± 0.002: 0.01 > 0.004, drifting by +0.01.
        drifting = state(4, (0.805, 0.002), halves=((0.80, 0.002), (0.81, 0.002)),
                         phi_range=(0.79, 0.82), capped=2)
        check = report.stationarity(drifting)
        self.assertEqual(check.status, "drifting")
        self.assertAlmostEqual(check.drift, 0.01, places=12)
        self.assertAlmostEqual(check.spread, 0.03, places=12)
        self.assertEqual(check.capped, 2)
        # Halves 0.80 ± 0.003 and 0.805 ± 0.003: 0.005 < 0.006, steady.
        steady = state(4, (0.8025, 0.002), halves=((0.80, 0.003), (0.805, 0.003)),
                       phi_range=(0.79, 0.82))
        self.assertEqual(report.stationarity(steady).status, "steady")
        # The same halves with an unreliable CI: the verdict is marked '?'.
        unsure = state(4, (0.805, 0.002), halves=((0.80, 0.002, 0.001, 12.0, False),
                                                  (0.81, 0.002, 0.001, 12.0, False)),
                       phi_range=(0.79, 0.82))
        self.assertEqual(report.stationarity(unsure).status, "drifting?")
        # Fewer than four kept taps: not checked.
        self.assertIsNone(report.stationarity(state(4, (0.8, 0.0), n=3, halves=((0.8, 0),
                                                                                  (0.8, 0)))))

    def test_tap_rate_is_taps_per_second_of_finished_tapsim_runs(self):
        runs = [report.Run("anneal", 1, 1, 8, taps=10, wall_s=20.0, phi_j=None, params={}),
                report.Run("measurement", 0, 2, 2, taps=30, wall_s=20.0, phi_j=None, params={}),
                report.Run("measurement", 0, 3, 4, taps=5, wall_s=None, phi_j=None, params={}),
                report.Run("reference", 0, 4, 0, taps=2, wall_s=99.0, phi_j=0.84, params={})]
        self.assertAlmostEqual(report.tap_rate(runs), 40 / 40.0, places=12)


if __name__ == "__main__":
    unittest.main()
