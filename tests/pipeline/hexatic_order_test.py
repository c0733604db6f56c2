#!/usr/bin/env python3
"""scripts/hexatic-order.py: psi6 on lattices whose value is known (a triangular lattice: 1 for
every grain; a square one: 0 for every grain with four neighbours), the cell search against a
search over all pairs on a random packing, and the whole script on a database built from
schemas/*.sql."""
import cmath
import importlib.util
import math
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "hexatic-order.py")
SCHEMAS = os.path.join(HERE, "..", "..", "schemas")

spec = importlib.util.spec_from_file_location("hexatic_order", SCRIPT)
hexatic = importlib.util.module_from_spec(spec)
spec.loader.exec_module(hexatic)


def triangular(rows, cols, r=0.5):
    """Rows of touching disks on the floor, every other row shifted by r: a triangular lattice."""
    return [(r + 2 * r * c + (r if k % 2 else 0.0), r + k * r * math.sqrt(3.0), r)
            for k in range(rows) for c in range(cols)]


def square(rows, cols, r=0.5):
    return [(r + 2 * r * c, r + 2 * r * k, r) for k in range(rows) for c in range(cols)]


def height(grains):
    """The column height tapsim stores: the top of the highest grain above the floor at y = 0."""
    return max(y + r for _, y, r in grains)


def slab(grains):
    """The grains packing_order counts (its slab), by the script's own rule restated."""
    area = [r * r for _, _, r in grains]
    y_cm = sum(a * y for a, (_, y, _) in zip(area, grains)) / sum(area)
    return [k for k, (_, y, _) in enumerate(grains) if abs(y - y_cm) <= height(grains) / 4.0]


def brute_force(grains, cutoff):
    """packing_order over all pairs, no cells."""
    orders, crystal = [], 0
    for k in slab(grains):
        x, y, r = grains[k]
        bonds = [math.atan2(yj - y, xj - x) for j, (xj, yj, rj) in enumerate(grains)
                 if j != k and (xj - x) ** 2 + (yj - y) ** 2 < (cutoff * (r + rj)) ** 2]
        if not bonds:
            continue
        o = abs(sum(cmath.exp(6j * t) for t in bonds)) / len(bonds)
        orders.append(o)
        crystal += len(bonds) == 6 and o > 0.8
    return sum(orders) / len(orders), crystal / len(orders)


class Lattices(unittest.TestCase):
    def test_a_triangular_lattice_has_psi6_one_and_its_inner_grains_are_crystalline(self):
        grains = triangular(12, 10)
        psi, share = hexatic.packing_order(grains, 1.2, height(grains))
        # Every bond angle is a multiple of 60 degrees, so every term is exp(2 pi i k) = 1, up to
        # the round-off of atan2 and exp on lattice coordinates (a few 1e-16).
        self.assertAlmostEqual(psi, 1.0, delta=1e-12)
        # In the slab the grains of the two side columns have fewer than six neighbours, the
        # others exactly six: 8 of 10 in every row.
        self.assertAlmostEqual(share, 8 / 10, delta=1e-12)

    def test_a_square_lattice_has_psi6_zero_inside(self):
        grains = square(12, 10)
        psi, share = hexatic.packing_order(grains, 1.2, height(grains))
        # Inner grains: bonds at 0, 90, 180, 270 degrees, exp(6 i theta) = 1, -1, 1, -1: psi6 0.
        # Side grains: three bonds, |1 - 1 + 1| / 3 or |-1 + 1 - 1| / 3 = 1/3. 2 of 10 per row.
        self.assertAlmostEqual(psi, (8 * 0.0 + 2 * (1 / 3)) / 10, delta=1e-12)
        self.assertEqual(share, 0.0)

    def test_the_cell_search_finds_what_a_search_over_all_pairs_finds(self):
        rng = random.Random(7)
        grains = []
        while len(grains) < 200:  # random sequential deposition of radii 0.45 - 0.55, no overlaps
            r = rng.uniform(0.45, 0.55)
            x, y = rng.uniform(r, 14 - r), rng.uniform(r, 30)
            if all((x - a) ** 2 + (y - b) ** 2 >= (r + c) ** 2 for a, b, c in grains):
                grains.append((x, y, r))
        for cutoff in (1.05, 1.2, 1.5):
            got = hexatic.packing_order(grains, cutoff, height(grains))
            want = brute_force(grains, cutoff)
            self.assertAlmostEqual(got[0], want[0], delta=1e-12, msg=cutoff)
            self.assertAlmostEqual(got[1], want[1], delta=1e-12, msg=cutoff)


class Script(unittest.TestCase):
    def test_it_reads_a_results_database_and_prints_a_row_per_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "r.db")
            con = sqlite3.connect(path)
            for name in sorted(os.listdir(SCHEMAS)):
                if name.endswith(".sql"):
                    with open(os.path.join(SCHEMAS, name)) as f:
                        con.executescript(f.read())
            con.execute("INSERT INTO runs (run_id, tool, uuid, seed, code_version, created_at,"
                        " status, params_key, host, pid)"
                        " VALUES (1, 'tapsim', 'u', 1, 'v', 't', 'finished', 'gamma=2', 'h', 1)")
            lattice = triangular(12, 10)
            for seq in range(4):
                cur = con.execute(
                    "INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time, steps, relax_time,"
                    " n_particles, n_contacts, n_rattlers, flags, box_width, column_height)"
                    " VALUES (1, ?, 2, 0.9, 0, 0, 0, ?, 0, 0, 0, 10, ?)",
                    (seq, len(lattice), height(lattice)))
                con.executemany(
                    "INSERT INTO particles VALUES (?, ?, ?, ?, ?, 0, 0, 0, 0, 0, 0, 0)",
                    [(cur.lastrowid, k, x, y, r) for k, (x, y, r) in enumerate(lattice)])
            con.commit()
            con.close()
            out = subprocess.run([sys.executable, SCRIPT, path, "--from", "1", "--every", "1"],
                                 check=True, capture_output=True, text=True).stdout.splitlines()
            self.assertEqual(len(out), 2, out)
            run, gamma, packings, psi = out[1].split()[:4]
            self.assertEqual((run, gamma, packings), ("1", "2", "3"))  # seq 1, 2, 3
            self.assertEqual(psi, "1.000")
            bad = subprocess.run([sys.executable, SCRIPT, path, "--from", "9"],
                                 capture_output=True, text=True)
            self.assertNotEqual(bad.returncode, 0)


if __name__ == "__main__":
    unittest.main()
