#!/usr/bin/env python3
"""pipeline/results_page.py: the measures its scorecard draws from the data files, on curves
whose answer is known by hand, and its verdicts on states built here. Standard library only."""
import csv
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "pipeline"))
import report  # noqa: E402
import results_page as page  # noqa: E402


def curve(*pairs):
    return [(x, y, None) for x, y in pairs]


def state(gamma, phi, **values):
    """A tapped state with phi and other quantities given as (mean, ci) pairs."""
    est = {"phi": report.Estimate(*phi, ci_paper=phi[1])}
    est.update({k: report.Estimate(*v, ci_paper=v[1]) for k, v in values.items()})
    return report.State(kind="tapped", run=int(gamma * 10), seq=0, gamma=gamma, n=500, runs=1,
                        discard=500, n_capped=0, phi_min=0, phi_max=1, values=est)


class Measures(unittest.TestCase):
    def test_crossing_interpolates_between_the_bracketing_points(self):
        # From 1 at x = 0 to 0 at x = 2, linearly: 0.5 at x = 1, 0.9 at 0.2, 0.1 at 1.8.
        c = curve((0, 1.0), (1, 0.5), (2, 0.0))
        self.assertAlmostEqual(page.crossing(c, 0.5), 1.0)
        self.assertAlmostEqual(page.crossing(c, 0.9), 0.2)
        self.assertAlmostEqual(page.crossing(c, 0.1), 1.8)
        self.assertAlmostEqual(page.width_of(c), 1.6)
        self.assertIsNone(page.crossing(curve((0, 0.4), (1, 0.3)), 0.5))

    def test_tail_fraction_sums_density_times_width_from_the_bin_edge(self):
        # Bins of width 0.5 from 1 to 3 with densities 0.8, 0.6, 0.4, 0.2 (shares 0.4, 0.3, 0.2,
        # 0.1): the share above 2 is the last two bins, 0.2 + 0.1.
        c = curve((1.25, 0.8), (1.75, 0.6), (2.25, 0.4), (2.75, 0.2))
        self.assertAlmostEqual(page.tail_fraction(c, 2.0), 0.3)
        self.assertAlmostEqual(page.tail_fraction(c, 0.0), 1.0)

    def test_peak_and_increasing(self):
        self.assertEqual(page.peak(curve((0.05, 1.0), (0.15, 2.0), (0.25, 0.5))), 0.15)
        self.assertTrue(page.increasing(curve((3, 0.9), (4, 1.0), (5, 1.1))))
        self.assertFalse(page.increasing(curve((3, 0.9), (4, 1.0), (5, 1.0))))

    def test_phi_of_reads_the_state_label(self):
        self.assertEqual(page.phi_of("Γ = 2.5 (φ = 0.8263)"), 0.8263)


class Verdicts(unittest.TestCase):
    def sweep(self, states):
        return report.Sweep(db="", tapped=states, compressed=[], runs=[],
                            labels={"mean_degree": "⟨k⟩", "n3": "triangles", "n6": "hexagons"})

    def test_a_minimum_separated_from_both_ends_agrees_and_too_few_states_are_not_comparable(self):
        s = self.sweep([state(1, (0.86, 0.002)), state(4, (0.80, 0.002)),
                        state(30, (0.85, 0.002))])
        f = page.phi_findings(s, report.analyse(s))
        self.assertEqual([x.verdict for x in f], ["agree", "agree"])  # 0.85 < 0.86: below
        two = self.sweep([state(1, (0.86, 0.002)), state(4, (0.80, 0.002))])
        self.assertEqual(page.phi_findings(two, report.analyse(two))[0].verdict, "not comparable")

    def test_a_minimum_within_the_ends_ci_is_not_comparable(self):
        # phi at Gamma = 30 is within the CIs of the minimum's: not shown to rise again.
        s = self.sweep([state(1, (0.86, 0.002)), state(4, (0.80, 0.002)),
                        state(30, (0.801, 0.002))])
        self.assertEqual(page.phi_findings(s, report.analyse(s))[0].verdict, "not comparable")

    def test_branch_test_signs(self):
        # Gamma = 2 at phi 0.83 against the high branch at Gamma 10 (0.82) and 20 (0.84): the
        # interpolation at 0.83 is their average. Triangles 100 -> 130 (+30%), hexagons 50 -> 40.
        low = state(2, (0.83, 0.001), mean_degree=(3.0, 0.01), n3=(100, 2), n6=(50, 2))
        mid = state(4, (0.80, 0.001), mean_degree=(2.9, 0.01), n3=(90, 2), n6=(55, 2))
        h1 = state(10, (0.82, 0.001), mean_degree=(3.0, 0.01), n3=(120, 2), n6=(42, 2))
        h2 = state(20, (0.84, 0.001), mean_degree=(3.02, 0.01), n3=(140, 2), n6=(38, 2))
        s = self.sweep([low, mid, h1, h2])
        polygons, contrast = page.branch_findings(report.analyse(s))
        self.assertEqual(polygons.verdict, "agree")
        self.assertIn("triangles +30%", polygons.ours)
        self.assertIn("hexagons -20%", polygons.ours)
        self.assertEqual(contrast.verdict, "agree")
        # The reverse sign is a difference.
        h1.values["n3"], h2.values["n3"] = (report.Estimate(80, 2, ci_paper=2),
                                            report.Estimate(80, 2, ci_paper=2))
        polygons, _ = page.branch_findings(report.analyse(s))
        self.assertEqual(polygons.verdict, "differ")


    def test_unreliable_cis_qualify_and_a_partner_at_other_phi_is_not_comparable(self):
        unreliable = lambda mean, ci: report.Estimate(mean, ci, ci_paper=ci, reliable=False)  # noqa
        low = state(2, (0.83, 0.001), mean_degree=(3.0, 0.01), n3=(100, 2), n6=(50, 2))
        mid = state(4, (0.80, 0.001), mean_degree=(2.9, 0.01), n3=(90, 2), n6=(55, 2))
        h1 = state(10, (0.82, 0.001), mean_degree=(3.0, 0.01), n3=(120, 2), n6=(42, 2))
        h2 = state(20, (0.84, 0.001), mean_degree=(3.02, 0.01), n3=(140, 2), n6=(38, 2))
        low.values["n3"] = unreliable(100, 2)
        s = self.sweep([low, mid, h1, h2])
        self.assertEqual(page.branch_findings(report.analyse(s))[0].verdict, "agree?")
        # The low state now lies above the whole high branch (0.86 > 0.84 + CIs): its partner
        # is the closest state, not one at equal phi.
        low.values["phi"] = report.Estimate(0.86, 0.001, ci_paper=0.001)
        polygons, contrast = page.branch_findings(report.analyse(s))
        self.assertEqual((polygons.verdict, contrast.verdict), ("not comparable",) * 2)


class Order(unittest.TestCase):
    def test_a_tenth_of_the_slab_in_crystals_is_an_ordered_bed(self):
        # 5% and 8% crystalline: disordered as the paper says; 30% at one Gamma: ordered.
        a = state(2, (0.83, 0.001), crystalline_slab=(0.05, 0.01))
        b = state(4, (0.80, 0.001), crystalline_slab=(0.08, 0.01))
        sweep = report.Sweep(db="", tapped=[a, b], compressed=[], runs=[])
        self.assertEqual(page.order_findings(sweep)[0].verdict, "agree")
        b.values["crystalline_slab"] = report.Estimate(0.3, 0.02, ci_paper=0.02)
        self.assertEqual(page.order_findings(sweep)[0].verdict, "differ")
        # An analysis without the order has no row.
        del a.values["crystalline_slab"], b.values["crystalline_slab"]
        self.assertEqual(page.order_findings(sweep), [])


class Marks(unittest.TestCase):
    def test_a_dagger_only_where_the_papers_ci_alone_separates(self):
        e = report.Estimate
        overlap = report.Cell("triangles", e(8, 3, 0.5), e(11, 1.5, 0.5), 0.375, "ovl", "sep")
        unsure = report.Cell("triangles", e(8, 1, 0.5, reliable=False), e(11, 1.5, 0.5), 0.375,
                             "unsure", "sep")
        both = report.Cell("triangles", e(8, 1, 0.5), e(11, 1.5, 0.5), 0.375, "sep", "sep")
        self.assertEqual([page.mark(c) for c in (overlap, unsure, both)], ["†", "?", "*"])


class ForceFindings(unittest.TestCase):
    def write(self, folder, name, header, rows):
        with open(os.path.join(folder, name + ".csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows(rows)

    def test_from_data_files(self):
        with tempfile.TemporaryDirectory() as d:
            jam, tap = "compressed φ = 0.850 (above φ_J = 0.83)", "Γ = 4 (φ = 0.8000)"
            head = ["role", "k", "label", "x", "q", "n", "mean", "ci", "ci_paper", "n_eff",
                    "reliable"]
            # The jammed network falls from 1 to 0 between f* = 0.9 and 1.1 (half at 1.0); the
            # tapped one from 1 to 0 between 0 and 2.
            rows = [["compressed", 0, jam, x, "gc", 5, y, 0.01, 0.01, 5, 1]
                    for x, y in ((0.9, 1.0), (1.0, 0.5), (1.1, 0.0))]
            rows += [["tapped", 0, tap, x, "gc", 500, y, 0.01, 0.01, 100, 1]
                     for x, y in ((0.0, 1.0), (1.0, 0.5), (2.0, 0.0))]
            self.write(d, "force_networks", head, rows)
            head = head[:4] + head[5:]
            self.write(d, "force_histograms", head,
                       [["compressed", 0, jam, 0.05, 5, 0.1, "", "", "", 1],
                        ["compressed", 0, jam, 0.95, 5, 0.9, "", "", "", 1],
                        ["tapped", 0, tap, 0.05, 500, 0.9, "", "", "", 1],
                        ["tapped", 0, tap, 0.95, 500, 0.1, "", "", "", 1]])
            self.write(d, "polygon_forces", head,
                       [["tapped", 0, tap, x, 500, y, "", "", "", 1]
                        for x, y in ((3, 0.9), (4, 1.0), (5, 1.05), (6, 1.1))])
            found = {f.paper: f for f in page.force_findings(d)}
        sharp = next(f for p, f in found.items() if p.startswith("the jammed"))
        self.assertEqual(sharp.verdict, "agree")
        self.assertIn("f* = 1.00", sharp.ours)
        self.assertIn("Δf* = 0.16", sharp.ours)  # 0.9 at 0.92, 0.1 at 1.08
        smooth = next(f for p, f in found.items() if p.startswith("the tapped force"))
        self.assertEqual(smooth.verdict, "agree")
        self.assertEqual(next(f for p, f in found.items() if "jammed (φ = 0.85)" in p).verdict,
                         "agree")  # its peak bin is at 0.95
        self.assertEqual(next(f for p, f in found.items() if p.startswith("the mean normal")
                              ).verdict, "agree")


if __name__ == "__main__":
    unittest.main()
