#!/usr/bin/env python3
"""Tests of bench/project-paper's schedule on a made-up sample (--replay; standard library only).

The sample is three Gammas whose taps take 0.9, 1.8 and 2.7 s, an anneal stage of 40 taps at
Gamma = 3 and one compress run of 9 s, so that every schedule can be worked out by hand: the
expected hours in each test are derived in its comment, not read from a run of the script.
"""
import pathlib
import subprocess
import tempfile
import unittest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "bench" / "project-paper"

# Gamma -> the seconds of its two sampled taps (mean 0.9, 1.8, 2.7 s).
TAPS = {1: (0.8, 1.0), 2: (1.7, 1.9), 3: (2.6, 2.8)}
# The preset as the tests override it: three measurement runs, one anneal stage, one compress seed.
SMALL = ["GAMMAS=1 2 3", "ANNEAL=3:40", "COMPRESS_SEEDS=1"]


class ProjectPaperTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        work = pathlib.Path(self.dir.name)
        for gamma, seconds in TAPS.items():
            rows = ["gamma,tap,steps,motion_steps,relax_time,capped,seconds"]
            rows += [f"{gamma},{k + 1},100000,20000,8.0,0,{s}" for k, s in enumerate(seconds)]
            (work / f"tap-{gamma}.csv").write_text("\n".join(rows) + "\n")
        (work / "compress.seconds").write_text("9\n")
        (work / "sample.seconds").write_text("12 0.50\n")
        # What compare-lammps prints; 142 ns is twice the reference state's 71 ns.
        (work / "compare-lammps.txt").write_text(
            "  LAMMPS 29 Sep 2021 serial (lmp, in.tap)      142.00 ns per particle-step\n")
        self.work = str(work)

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self, *args):
        return subprocess.run([str(SCRIPT), "--replay", self.work, *args], capture_output=True,
                              text=True, check=False)

    def projected(self, *args):
        result = self.run_script(*args)
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = {line.split(" ")[0]: line for line in result.stdout.splitlines()}
        return result.stdout, lines

    def test_schedule_of_make_j2(self):
        # Slot 1 runs the anneal stage (40 x 2.7 = 108 s); slot 2 the compress run (0-9 s), then
        # it waits for the anneal. Highest Gamma first: Gamma 3 on slot 1, 108 + 2700 = 2808 s;
        # Gamma 2 then Gamma 1 on slot 2, 108 + 1800 + 900 = 2808 s. 2808 s = 0.78 h.
        # Lowest first: Gamma 1 (108-1008) and Gamma 2 (108-1908), then Gamma 3 from 1008 to
        # 3708 s = 1.03 h. No order beats the anneal plus the longest run, 2808 s.
        out, lines = self.projected(*SMALL, "TAPS=1000")
        self.assertIn("highest Gamma first (the pipeline's order) 0.78 h, lowest first 1.03 h, "
                      "no order below 0.78 h", lines["schedule:"])
        self.assertIn("longest run: Gamma 3 0.75 h; the anneal chain 0.03 h", out)
        # Normalised: x 71 / 142 = half of 2808 s, 0.39 h. The overrides are printed as typed.
        self.assertIn('projected make -C pipeline paper GAMMAS="1 2 3" ANNEAL=3:40 '
                      "COMPRESS_SEEDS=1 TAPS=1000 (runs only, make -j 2): 0.78 h",
                      lines["projected"])
        self.assertIn("0.39 h", lines["projected"].split(";")[1])

    def test_the_last_value_of_a_variable_wins(self):
        # As on make's command line: TAPS=2000 then TAPS=1000 is the 0.78 h schedule above.
        _, lines = self.projected(*SMALL, "TAPS=2000", "TAPS=1000")
        self.assertIn("COMPRESS_SEEDS=1 TAPS=1000 (runs only, make -j 2): 0.78 h",
                      lines["projected"])

    def test_taps_override_scales_the_runs(self):
        # TAPS=2000: Gamma 3 runs 108-5508 s on slot 1, Gamma 2 and 1 108-3708-5508 s on slot 2:
        # 5508 s = 1.53 h. DISCARD does not change the time.
        out, _ = self.projected(*SMALL, "TAPS=2000", "DISCARD=100")
        self.assertIn("(runs only, make -j 2): 1.53 h", out)

    def test_per_gamma_table(self):
        # 100 000 steps of 512 grains in 0.9 s: 17.58 ns per particle-step.
        out, _ = self.projected(*SMALL, "TAPS=1000")
        row = next(line.split() for line in out.splitlines() if line.split()[:1] == ["1"])
        self.assertEqual(row, ["1", "100000", "0.90", "0.10", "0", "17.58"])

    def test_gammas_the_sample_lacks_are_an_error(self):
        result = self.run_script(*SMALL[1:], "GAMMAS=1 2 4")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no taps at Gamma 4", result.stderr)
        # The preset's own list (20 Gammas, anneal stages up to 30) is not in this sample either.
        result = self.run_script()
        self.assertEqual(result.returncode, 2)
        self.assertIn("no taps at Gamma", result.stderr)

    def test_bad_overrides_are_refused(self):
        for bad in ("NU=1", "TAPS=0", "TAPS=ten", "GAMMAS=1 x", "ANNEAL=3:40 16", "GAMMAS="):
            with self.subTest(bad=bad):
                result = self.run_script(*SMALL, bad)
                self.assertEqual(result.returncode, 2, result.stdout)
                self.assertTrue(result.stderr.startswith("project-paper: "), result.stderr)


if __name__ == "__main__":
    unittest.main()
