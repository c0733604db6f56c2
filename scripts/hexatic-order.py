#!/usr/bin/env python3
"""How crystalline the stored packings of tapsim runs are: the local hexatic order.

For every grain of a packing, its neighbours are the grains whose centres are closer than
CUTOFF x (r_i + r_j) (1.2 by default: beyond the first shell of a triangular lattice, which is
at 1, and well short of the second, at sqrt 3), and its local bond order is

    psi6_i = | (1 / n_i) sum_j exp(6 i theta_ij) |,

theta_ij the angle of the bond i -> j: 1 for a grain at the centre of a perfect hexagon of
neighbours, about 0.3-0.5 in an amorphous packing of disks. Printed per run: the mean of psi6_i
over the grains of the slab that phi is measured in (half the column height, centred on the
centre of mass), and the share of those grains that sit in a crystal (6 neighbours and
psi6_i > 0.8), each as mean and 95% CI over the sampled packings.

    scripts/hexatic-order.py DB [--run ID ...] [--from SEQ] [--to SEQ] [--every K]

Without --run: every finished tapsim run with more than --from snapshots. Reads the database
only (SQLite, read-only); standard library only.
"""
import argparse
import cmath
import math
import sqlite3
import statistics
import sys


def packing_order(grains, cutoff, column_height):
    """(mean psi6, crystalline share) over the grains of the phi slab; grains: (x, y, r).

    The slab is tapsim's (gn::dem::slab_packing_fraction): column_height / 2 high, centred on
    the centre of mass. The column height is the one tapsim stored with the packing; the centre
    of mass is weighted by area, which is tapsim's mass (proportional to r^2)."""
    area = [r * r for _, _, r in grains]
    y_cm = sum(a * y for a, (_, y, _) in zip(area, grains)) / sum(area)
    lo, hi = y_cm - column_height / 4.0, y_cm + column_height / 4.0
    cell = cutoff * 2.0 * max(r for _, _, r in grains)
    cells = {}
    for k, (x, y, _) in enumerate(grains):
        cells.setdefault((int(x // cell), int(y // cell)), []).append(k)
    psi, crystal, counted = 0.0, 0, 0
    for k, (x, y, r) in enumerate(grains):
        if not lo <= y <= hi:
            continue
        cx, cy = int(x // cell), int(y // cell)
        s, n = 0j, 0
        for ox in (-1, 0, 1):
            for oy in (-1, 0, 1):
                for j in cells.get((cx + ox, cy + oy), ()):
                    if j == k:
                        continue
                    xj, yj, rj = grains[j]
                    dx, dy = xj - x, yj - y
                    if dx * dx + dy * dy < (cutoff * (r + rj)) ** 2:
                        s += cmath.exp(6j * math.atan2(dy, dx))
                        n += 1
        if n == 0:
            continue
        order = abs(s) / n
        psi += order
        crystal += n == 6 and order > 0.8
        counted += 1
    return psi / counted, crystal / counted


def mean_ci(values):
    m = statistics.fmean(values)
    ci = 1.96 * statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else math.nan
    return m, ci


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("db")
    ap.add_argument("--run", type=int, action="append", help="tapsim run id (repeatable)")
    ap.add_argument("--from", dest="first", type=int, default=501,
                    help="first seq sampled (default 501: after the paper's 500-tap transient)")
    ap.add_argument("--to", type=int, help="last seq sampled (default: the run's last)")
    ap.add_argument("--every", type=int, default=10, help="sample every K-th packing (default 10)")
    ap.add_argument("--cutoff", type=float, default=1.2,
                    help="neighbour cutoff in units of r_i + r_j (default 1.2)")
    a = ap.parse_args()
    last = sys.maxsize if a.to is None else a.to
    if a.every < 1 or a.first < 0 or last < a.first or not 1.0 < a.cutoff < math.sqrt(3.0):
        sys.exit("hexatic-order: --every >= 1, 0 <= --from <= --to and 1 < --cutoff < sqrt 3")
    db = sqlite3.connect(f"file:{a.db}?mode=ro", uri=True)
    runs = a.run or [r for (r,) in db.execute(
        "SELECT run_id FROM runs r WHERE tool = 'tapsim' AND status = 'finished' AND"
        " (SELECT max(seq) FROM snapshots s WHERE s.run_id = r.run_id) >= ? ORDER BY run_id",
        (a.first,))]
    if not runs:
        sys.exit(f"hexatic-order: no finished tapsim run in {a.db} reaches seq {a.first}")
    print("run  gamma  packings  mean_psi6 +-ci     crystalline +-ci   phi +-ci")
    for run in runs:
        rows = db.execute(
            "SELECT snapshot_id, gamma, phi, column_height FROM snapshots"
            " WHERE run_id = ? AND seq BETWEEN ? AND ?"
            " AND (seq - ?) % ? = 0 ORDER BY seq", (run, a.first, last, a.first, a.every)).fetchall()
        if not rows:
            sys.exit(f"hexatic-order: run {run} has no snapshot in the seq range sampled")
        psi, crystal, phi = [], [], []
        for snapshot, _, p, height in rows:
            grains = db.execute("SELECT x, y, r FROM particles WHERE snapshot_id = ?",
                                (snapshot,)).fetchall()
            o, c = packing_order(grains, a.cutoff, height)
            psi.append(o)
            crystal.append(c)
            phi.append(p)
        (pm, pc), (cm, cc), (fm, fc) = mean_ci(psi), mean_ci(crystal), mean_ci(phi)
        print(f"{run:3d} {rows[0][1]:6g} {len(rows):9d}  {pm:.3f} {pc:.3f}      "
              f"{cm:.3f} {cc:.3f}      {fm:.4f} {fc:.4f}")


if __name__ == "__main__":
    main()
