#!/usr/bin/env python3
"""Control: is the transition's location set by P(f_n) alone, or by where the strong forces sit?

For the snapshots transition.py picks (per protocol and phi - phi_J), the normal forces are
permuted at random over the same contact network (SHUFFLES times), which keeps the network and
P(f_n) and destroys every spatial correlation of the forces (force chains). The giant component
of F_n > f* <F_n> is then a random bond dilution keeping the same number of contacts at each f*.
Printed per group: f*_half of the real forces (netan's rows) and of the shuffled ones, and the
fraction of contacts kept at the real f*_half; denominator: the grains with a contact at f* = 0.

The giant component of the shuffled networks is computed here by union-find (adding contacts from
the strongest down); the same code run on the real force order must reproduce netan's stored
`force_networks.giant_size` at every f*, and the script stops if it does not.

Usage: shuffle_control.py DB [--targets D1,D2,...] [--shuffles K] [--seed S]
"""
import argparse
import random
import sqlite3
from collections import defaultdict

import transition


def giant_by_count(n_grains, edges):
    """giant[k] = size of the largest cluster (0 if no edge) of the first k edges."""
    parent = list(range(n_grains))
    size = [1] * n_grains

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    out = [0]
    best = 0
    for i, j in edges:
        a, b = find(i), find(j)
        if a != b:
            if size[a] < size[b]:
                a, b = b, a
            parent[b] = a
            size[a] += size[b]
            best = max(best, size[a])
        out.append(best)
    return out


def kept_counts(fns, fstars, mean_fn):
    """Number of contacts with F_n > f* <F_n>, per f* (netan's strict rule)."""
    return [sum(1 for f in fns if f > x * mean_fn) for x in fstars]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--targets", default="0.002,0.01,0.03")
    ap.add_argument("--shuffles", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
    analysis = transition.finest_analysis(con)
    curves = transition.load(con, analysis)
    chosen = transition.pick(curves, [float(t) for t in args.targets.split(",")])
    print("| protocol | phi-phi_J | n | f*_half real | f*_half shuffled | width real"
          " | width shuffled | kept at real f*_half |")
    print("|---|---|---|---|---|---|---|---|")
    for (protocol, t) in sorted(chosen):
        real, shuffled, kept, w_real, w_shuffled = [], [], [], [], []
        for c in chosen[(protocol, t)]:
            sid = c.snapshot_id
            mean_fn = con.execute("SELECT mean_fn FROM network_metrics WHERE snapshot_id = ?"
                                  " AND analysis_id = ?", (sid, analysis)).fetchone()[0]
            rows = con.execute("SELECT i, j, fn FROM contacts WHERE snapshot_id = ? AND j >= 0",
                               (sid,)).fetchall()
            rows = [r for r in rows if r[2] > 0]
            counts = kept_counts([r[2] for r in rows], c.fstar, mean_fn)
            den = c.n_nodes0
            order = sorted(rows, key=lambda r: -r[2])
            g_real = giant_by_count(c.n_particles, [(i, j) for i, j, _ in order])
            mine = [g_real[k] for k in counts]
            if mine != c.giant:
                raise SystemExit(f"shuffle_control.py: snapshot {sid}: union-find giant {mine[:8]}"
                                 f"... differs from netan's {c.giant[:8]}...")
            h = transition.crossing(c.fstar, [x / den for x in mine], 0.5)
            real.append(h)
            w_real.append(transition.width(c.fstar, [x / den for x in mine]))
            if h is not None:
                k = next(i for i, x in enumerate(c.fstar) if x >= h)
                kept.append(counts[k] / len(rows))
            for _ in range(args.shuffles):
                perm = [(i, j) for i, j, _ in rows]
                rng.shuffle(perm)
                g = giant_by_count(c.n_particles, perm)
                gs = [g[k] / den for k in counts]
                shuffled.append(transition.crossing(c.fstar, gs, 0.5))
                w_shuffled.append(transition.width(c.fstar, gs))
        cells = [transition.protocol_name(protocol), f"{t:g}", str(len(real)),
                 transition.fmt(*transition.mean_ci(real)[:2]),
                 transition.fmt(*transition.mean_ci(shuffled)[:2]),
                 transition.fmt(*transition.mean_ci(w_real)[:2]),
                 transition.fmt(*transition.mean_ci(w_shuffled)[:2]),
                 transition.fmt(*transition.mean_ci(kept)[:2])]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
