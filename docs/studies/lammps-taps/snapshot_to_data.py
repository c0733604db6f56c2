#!/usr/bin/env python3
"""Writes a stored tapsim packing as a LAMMPS data file (atom_style sphere, 2D) for in.taps:
each grain's diameter, and a density that gives LAMMPS's mass 4/3 pi r^3 density = (2 r)^2,
tapsim's mass (unit areal density, m = 1 for d = 1); positions only (velocities 0, no springs).
Run in.taps with -var poly 1 so that it keeps these masses.
Usage: snapshot_to_data.py DB RUN_ID SEQ OUT.data"""
import math
import sqlite3
import sys


def main(db_path, run_id, seq, out_path):
    db = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)
    meta = db.execute("SELECT snapshot_id, box_width FROM snapshots WHERE run_id = ? AND seq = ?",
                      (run_id, seq)).fetchone()
    if meta is None:
        sys.exit(f"{db_path}: no snapshot {seq} in run {run_id}")
    snapshot_id, width = meta
    grains = db.execute("SELECT particle_id, x, y, r FROM particles WHERE snapshot_id = ? "
                        "ORDER BY particle_id", (snapshot_id,)).fetchall()
    top = max(y + r for _, _, y, r in grains)
    with open(out_path, "w") as f:
        f.write(f"LAMMPS data file: {db_path} run {run_id} snapshot {seq}\n\n")
        f.write(f"{len(grains)} atoms\n1 atom types\n\n")
        f.write(f"0 {width!r} xlo xhi\n-0.1 {top + 1.0!r} ylo yhi\n-0.5 0.5 zlo zhi\n\n")
        f.write("Atoms # sphere\n\n")
        for pid, x, y, r in grains:
            density = (2.0 * r) ** 2 / (4.0 / 3.0 * math.pi * r ** 3)
            f.write(f"{pid + 1} 1 {2.0 * r!r} {density!r} {x!r} {y!r} 0\n")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
