#!/usr/bin/env python3
"""Prints, for every DIR/tap_<i>.dump of in.taps (or any dump with columns id x y radius):
i, phi in the slab of height H/2 centred at the centre of mass (H = top of the highest grain
minus the floor at y = 0; exact disk-slab areas, as tapsim), the fraction of grain-grain
contacts (overlapping pairs) whose centres are less than 0.1 d apart horizontally (vertical
columns), and the number of contacts. Usage: slab_phi.py DIR [WIDTH]"""
import glob
import math
import re
import sys


def below(r, h):
    """Area of a disk of radius r below the chord at height h above its centre."""
    if h <= -r:
        return 0.0
    if h >= r:
        return math.pi * r * r
    return r * r * math.acos(-h / r) + h * math.sqrt(r * r - h * h)


def grains(path):
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return [tuple(float(v) for v in line.split()[1:4]) for line in lines[start:] if line.strip()]


def main(folder, width):
    def tap_number(path):
        return int(re.findall(r"(\d+)", path)[-1])

    for path in sorted(glob.glob(folder + "/tap_*.dump"), key=tap_number):
        g = grains(path)
        height = max(y + r for _, y, r in g)
        y_cm = sum(y * r * r for _, y, r in g) / sum(r * r for _, _, r in g)
        lo, hi = y_cm - height / 4, y_cm + height / 4
        phi = sum(below(r, hi - y) - below(r, lo - y) for _, y, r in g) / (width * (hi - lo))
        contacts = vertical = 0
        for a in range(len(g)):
            for b in range(a + 1, len(g)):
                dx, dy = g[a][0] - g[b][0], g[a][1] - g[b][1]
                if dx * dx + dy * dy < (g[a][2] + g[b][2]) ** 2:
                    contacts += 1
                    vertical += abs(dx) < 0.1
        print(tap_number(path), f"{phi:.4f}", f"{vertical / max(contacts, 1):.3f}", contacts)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3 else 13.39)
