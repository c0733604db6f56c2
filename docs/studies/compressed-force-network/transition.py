#!/usr/bin/env python3
"""Where and how sharply the force network of compressed packings falls apart.

Reads a results database made by run.sh (compress runs analysed by `netan analyze`) and prints,
per protocol (N, size ratio, mu, mode, rate) and per distance above the run's own jamming point
phi - phi_J, the f* at which the giant component of the force network F_n > f* <F_n> falls to
one half, and the width over which it falls from 0.9 to 0.1, as mean and 95% CI (1.96 s/sqrt n)
over the seeds. Everything is read from what compress and netan store: phi_J (`runs.phi_j`),
the run's parameters (`run_params`), the snapshots (`snapshot_states`), and per f* the giant
component and node counts (`force_networks`), <F_n> (`network_metrics.mean_fn`) and P(f_n)
(`force_histograms`), of the analysis with the finest f* grid.

Two denominators of the giant component: `all`, the grains of the packing (`n_particles`), and
`f0`, the grains with a contact at f* = 0 (netan's `n_nodes` at f* = 0, what the pipeline's
Fig. 5 divides by). g(f*) never grows with f* (the kept edge sets are nested), so each level is
crossed once; the crossing is interpolated linearly between the two stored f* around it.

Usage: transition.py DB [--targets D1,D2,...] [--markdown]
"""
import argparse
import math
import sqlite3
import statistics
from collections import defaultdict
from dataclasses import dataclass, field

DEFAULT_TARGETS = "-0.005,-0.002,0.001,0.002,0.005,0.01,0.02,0.03,0.05"
DENOMINATORS = ("all", "f0")


@dataclass
class Curve:
    """One analysed snapshot: its run's protocol, its distance to jamming and g(f*)."""
    snapshot_id: int
    run_id: int
    protocol: tuple  # (n, ratio, mu, mode, rate)
    seed: int
    phi: float
    phi_j: float
    z: float
    pressure: float
    fstar: list
    giant: list
    n_nodes0: int
    n_particles: int
    frac_above_mean: float  # fraction of the contacts at f* = 0 with F_n > <F_n>
    hist: list = field(default_factory=list)  # (lo, hi, count)

    def g(self, denominator):
        den = self.n_particles if denominator == "all" else self.n_nodes0
        return [x / den if den else 0.0 for x in self.giant]


def crossing(xs, gs, level):
    """The f* at which g falls through `level` (linear between grid points), or None."""
    if not gs or gs[0] < level:
        return None
    for k in range(1, len(xs)):
        if gs[k - 1] >= level > gs[k]:
            w = (gs[k - 1] - level) / (gs[k - 1] - gs[k])
            return xs[k - 1] + w * (xs[k] - xs[k - 1])
    return None


def width(xs, gs):
    """f*(g = 0.1) - f*(g = 0.9), or None when g does not cross both."""
    hi, lo = crossing(xs, gs, 0.9), crossing(xs, gs, 0.1)
    return None if hi is None or lo is None else lo - hi


def mean_ci(values):
    """Mean and 95% CI half-width (1.96 s/sqrt n) of the values that are not None."""
    values = [v for v in values if v is not None]
    if not values:
        return None, None, 0
    if len(values) == 1:
        return values[0], None, 1
    n = len(values)
    return statistics.fmean(values), 1.96 * statistics.stdev(values) / math.sqrt(n), n


def finest_analysis(con):
    """The analysis whose force networks have the most f* values (the finest grid)."""
    row = con.execute(
        "SELECT analysis_id FROM force_networks GROUP BY analysis_id, snapshot_id"
        " ORDER BY count(*) DESC, analysis_id DESC LIMIT 1").fetchone()
    if row is None:
        raise SystemExit("transition.py: no force networks in the database (run netan analyze)")
    return row[0]


def load(con, analysis_id):
    params = defaultdict(dict)
    for run_id, name, value in con.execute("SELECT run_id, name, value FROM run_params"):
        params[run_id][name] = value
    runs = {r: (seed, phi_j) for r, seed, phi_j in con.execute(
        "SELECT run_id, seed, phi_j FROM runs WHERE tool = 'compress'")}
    curves = {}
    for sid, run_id, phi, n, z, p in con.execute(
            "SELECT snapshot_id, run_id, phi, n_particles, z, pressure FROM snapshot_states"
            " WHERE tool = 'compress'"):
        seed, phi_j = runs[run_id]
        if phi_j is None:
            continue
        rp = params[run_id]
        protocol = (int(rp["n"]), float(rp["ratio"]), float(rp["mu"]), rp["mode"],
                    float(rp["rate"]))
        curves[sid] = Curve(sid, run_id, protocol, seed, phi, phi_j, z, p, [], [], 0, n, 0.0)
    edges = {}
    for sid, fstar, giant, nodes, n_edges in con.execute(
            "SELECT snapshot_id, fstar, giant_size, n_nodes, n_edges FROM force_networks"
            " WHERE analysis_id = ? ORDER BY snapshot_id, fstar", (analysis_id,)):
        c = curves.get(sid)
        if c is None:
            continue
        c.fstar.append(fstar)
        c.giant.append(giant)
        if fstar == 0:
            c.n_nodes0 = nodes
            edges[sid] = [n_edges, None]
        if fstar == 1:
            edges[sid][1] = n_edges
    for sid, (e0, e1) in edges.items():
        if e0 and e1 is not None:
            curves[sid].frac_above_mean = e1 / e0
    for sid, lo, hi, count in con.execute(
            "SELECT snapshot_id, lo, hi, count FROM force_histograms WHERE analysis_id = ?"
            " ORDER BY snapshot_id, bin", (analysis_id,)):
        if sid in curves:
            curves[sid].hist.append((lo, hi, count))
    return [c for c in curves.values() if c.fstar and c.fstar[0] == 0]


def pick(curves, targets, absolute=False):
    """Per run and target phi - phi_J (or phi itself when absolute), the snapshot nearest it
    (within half the run's phi step)."""
    by_run = defaultdict(list)
    for c in curves:
        by_run[c.run_id].append(c)
    chosen = defaultdict(list)  # (protocol, target) -> curves, one per run
    for run_curves in by_run.values():
        run_curves.sort(key=lambda c: c.phi)
        phis = [c.phi for c in run_curves]
        steps = [b - a for a, b in zip(phis, phis[1:])]
        tol = (min(steps) / 2 if steps else 0.0005) + 1e-9
        for t in targets:
            def dist(c):
                return abs((c.phi if absolute else c.phi - c.phi_j) - t)
            best = min(run_curves, key=dist)
            if dist(best) <= tol:
                chosen[(best.protocol, t)].append(best)
    return chosen


def peak(curves, merge=2):
    """Of the P(f_n) pooled over the curves, in bins of `merge` stored bins: the centre of the
    highest bin, and the density around f_n = 1 (0.8 <= f_n < 1.2) over that at f_n < 0.2
    (> 1: a peak near the mean stands above the weak forces; ~1: a plateau)."""
    counts = defaultdict(int)
    near, weak = 0, 0
    for c in curves:
        for lo, hi, count in c.hist:
            k = round(lo / (hi - lo))
            counts[k // merge] += count
            if 0.8 - 1e-9 <= lo < 1.2 - 1e-9:
                near += count
            if lo < 0.2 - 1e-9:
                weak += count
        width = (c.hist[0][1] - c.hist[0][0]) * merge if c.hist else 0
    if not counts:
        return None, None
    k, _ = max(counts.items(), key=lambda kv: kv[1])
    return (k + 0.5) * width, (near / 2) / weak if weak else None


def fmt(m, ci, digits=2):
    if m is None:
        return "–"
    if ci is None:
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} ± {ci:.{digits}f}"


def protocol_name(p):
    n, ratio, mu, mode, rate = p
    return f"N={n}{' mono' if ratio == 1 else ''} mu={mu:g} {mode} rate={rate:g}"


def report(chosen, markdown, absolute=False):
    head = ["protocol", "phi" if absolute else "phi-phi_J", "n", "phi_J", "Z", "f>1", "f*_half all", "width all",
            "f*_half f0", "width f0", "P peak", "P(1)/P(0)"]
    rows = []
    for (protocol, t) in sorted(chosen, key=lambda k: (k[0], k[1])):
        cs = chosen[(protocol, t)]
        cells = [protocol_name(protocol), f"{t:g}", str(len(cs)),
                 fmt(*mean_ci([c.phi_j for c in cs])[:2], digits=4),
                 fmt(*mean_ci([c.z for c in cs])[:2]),
                 fmt(*mean_ci([c.frac_above_mean for c in cs])[:2])]
        for d in DENOMINATORS:
            half = [crossing(c.fstar, c.g(d), 0.5) for c in cs]
            mh, ch, nh = mean_ci(half)
            mw, cw, nw = mean_ci([width(c.fstar, c.g(d)) for c in cs])
            cells.append(fmt(mh, ch) + ("" if nh == len(cs) else f" ({nh})"))
            cells.append(fmt(mw, cw) + ("" if nw == len(cs) else f" ({nw})"))
        pk, ratio = peak(cs)
        cells.append("–" if pk is None else f"{pk:.1f}")
        cells.append("–" if ratio is None else f"{ratio:.2f}")
        rows.append(cells)
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        print("\t".join(head))
        for r in rows:
            print("\t".join(r))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--targets", default=DEFAULT_TARGETS,
                    help="distances phi - phi_J to report, comma-separated")
    ap.add_argument("--phi", action="store_true",
                    help="the targets are packing fractions phi, not phi - phi_J")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = ap.parse_args()
    con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
    curves = load(con, finest_analysis(con))
    targets = [float(t) for t in args.targets.split(",")]
    report(pick(curves, targets, args.phi), args.markdown, args.phi)


if __name__ == "__main__":
    main()
