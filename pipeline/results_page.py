#!/usr/bin/env python3
"""Writes a preset's results page: a Markdown page (README.md) with a scorecard of the paper's
findings, the branch test with both CIs, the tapped states, the figures (SVG, copied beside it)
and the data files behind them (copied too), all from one results database. Python 3 standard
library only; the sweep is read as report.py reads it (load, analyse), the force data from the
preset's data files (data/*.csv, made by the SQL of pipeline/sql/).

Every number carries the 95% CI that allows for correlated taps (docs/statistics.md); the branch
test also shows what the paper's CI (taps taken as independent) would have concluded.

Usage: results_page.py --preset P --db results.db --sweep S --states-sql sql/states.sql
                       --data DIR --figures DIR -o OUT_DIR
"""
import argparse
import csv
import dataclasses
import datetime
import os
import shutil
from typing import Optional

import report

# The data files the page copies (and links), beside the figures they are drawn from.
DATA_FILES = ("tapped", "compressed", "force_networks", "force_histograms", "polygon_forces",
              "phi_per_tap", "summary_all")
# The descriptors of the branch test on the page, in this order.
BRANCH_COLUMNS = ("⟨k⟩", "⟨l⟩", "D", "triangles", "squares", "pentagons", "hexagons",
                  "heptagons", "8+ polygons", "Tr Σ", "crystalline (φ slab)")
POLYGONS = ("triangles", "squares", "pentagons", "hexagons", "heptagons", "8+ polygons")


@dataclasses.dataclass
class Finding:
    """One row of the scorecard: where the paper says it, what it says, what we find (with its
    CI), the verdict ('agree', 'differ' or 'not comparable'; with '?' when it rests on CIs from
    fewer than 40 effective taps) and where the difference is studied."""
    where: str
    paper: str
    ours: str
    verdict: str
    why: str = ""


# ---- the force data -----------------------------------------------------------------------------

def read_series(data, name, quantity=None):
    """A data file as {(role, label): [(x, mean, ci)]} in its order; quantity selects the rows of
    force_networks.csv (its column q)."""
    series = {}
    with open(os.path.join(data, name + ".csv"), newline="") as f:
        for r in csv.DictReader(f):
            if quantity is not None and r["q"] != quantity:
                continue
            ci = float(r["ci"]) if r["ci"] not in ("", None) else None
            series.setdefault((r["role"], r["label"]), []).append(
                (float(r["x"]), float(r["mean"]), ci))
    return series


def crossing(points, level):
    """The first x at which the curve, scanned by increasing x, falls to `level` (linear
    interpolation between the two points that bracket it); None if it never does."""
    for (x0, y0, _), (x1, y1, _) in zip(points, points[1:]):
        if y0 >= level > y1:
            return x0 + (y0 - level) / (y0 - y1) * (x1 - x0)
    return None


def width_of(points):
    """The f* range over which the curve falls from 0.9 to 0.1; None if it does not."""
    hi, lo = crossing(points, 0.9), crossing(points, 0.1)
    return lo - hi if hi is not None and lo is not None else None


def tail_fraction(points, start):
    """The share of the forces with f_n above `start`: the histogram's density times the bin
    width, summed over the bins at or above it (points: bin centres, equally spaced)."""
    if len(points) < 2:
        return None
    width = points[1][0] - points[0][0]
    return sum(m * width for x, m, _ in points if x - width / 2 >= start - 1e-9)


def peak(points):
    """The bin centre of the histogram's largest density."""
    return max(points, key=lambda p: p[1])[0]


def increasing(points):
    """Whether the means rise from each x to the next (a polygon's force against its sides)."""
    return all(b[1] > a[1] for a, b in zip(points, points[1:]))


# ---- the scorecard ------------------------------------------------------------------------------

def apart(v):
    """Whether a report.verdict says the CIs separate, reliably or not."""
    return v in ("sep", "unsure")


def qualified(verdict, *verdicts):
    """The verdict, with '?' if any separation it rests on has an unreliable CI."""
    return verdict + ("?" if "unsure" in verdicts and verdict != "not comparable" else "")


def phi_findings(sweep, analysis):
    """Fig. 1: the minimum of phi, and where the high-Gamma branch ends."""
    if analysis.minimum is None:
        few = len(sweep.tapped) < 3
        return [Finding("Fig. 1", "φ is not monotonic in Γ: it falls to a minimum and rises "
                        "again", f"{len(sweep.tapped)} tapped states: " +
                        ("too few for a minimum" if few else "no interior minimum"),
                        "not comparable" if few else "differ")]
    tapped, m = sweep.tapped, analysis.minimum
    low, minimum, high = tapped[:m], tapped[m], tapped[m + 1:]
    phi = lambda s: s.values["phi"]  # noqa: E731
    ends = [report.verdict(phi(minimum), phi(s)) for s in (tapped[0], tapped[-1])]
    found = [Finding(
        "Fig. 1", "φ is not monotonic in Γ: it falls to a minimum φ_min at Γ_min and rises again "
        "(Γ_min ≈ 4 by the trends of Fig. 3)",
        f"minimum at Γ = {minimum.gamma:g}, φ = {report.fmt(phi(minimum), 5)}; Γ = "
        f"{tapped[0].gamma:g}: {report.fmt(phi(tapped[0]), 5)}, Γ = {tapped[-1].gamma:g}: "
        f"{report.fmt(phi(tapped[-1]), 5)}",
        qualified("agree", *ends) if all(apart(v) for v in ends) else "not comparable")]
    top_low = max(low, key=lambda s: phi(s).mean)
    top_high = max(high, key=lambda s: phi(s).mean)
    below = phi(top_high).mean < phi(top_low).mean
    found.append(Finding(
        "Fig. 1", "above the minimum φ rises up to values slightly below those of the weak taps",
        f"highest above: {report.fmt(phi(top_high), 5)} (Γ = {top_high.gamma:g}); below: "
        f"{report.fmt(phi(top_low), 5)} (Γ = {top_low.gamma:g})",
        "agree" if below else "differ"))
    return found


def trend_findings(sweep, analysis):
    """Fig. 3 and 4 against Gamma: the reversal at the minimum, and the hexagons' monotony."""
    if analysis.minimum is None:
        return []
    tapped, m = sweep.tapped, analysis.minimum
    k = lambda s: s.values["mean_degree"]  # noqa: E731
    lowest_k = min(range(len(tapped)), key=lambda i: k(tapped[i]).mean)
    reversal = Finding(
        "Fig. 3", "⟨k⟩ falls with Γ below the minimum of φ and rises above it; ⟨l⟩ and D the "
        "reverse; the trends turn around Γ ≈ 4",
        f"⟨k⟩ lowest at Γ = {tapped[lowest_k].gamma:g} ({report.fmt(k(tapped[lowest_k]))}); φ "
        f"lowest at Γ = {tapped[m].gamma:g}",
        "agree" if abs(lowest_k - m) <= 1 else "differ")
    hexagons = [s.values["n6"] for s in tapped]
    steps = [report.verdict(a, b) for a, b in zip(hexagons, hexagons[1:])]
    turns = [i for i in range(1, len(tapped) - 1)
             if apart(steps[i - 1]) and apart(steps[i])
             and (hexagons[i].mean - hexagons[i - 1].mean) * (hexagons[i + 1].mean -
                                                               hexagons[i].mean) < 0]
    used = [v for i in turns for v in (steps[i - 1], steps[i])]
    monotonic = Finding(
        "Fig. 4", "hexagons are monotonic in Γ, unlike every other descriptor",
        "hexagons per packing " + ", ".join(f"{s.gamma:g}: {report.fmt(h, 3)}"
                                            for s, h in zip(tapped, hexagons)),
        qualified("differ", *used) if turns else "agree",
        "the bed of equal disks orders at weak and strong taps: docs/studies/paper-run.md, "
        "\"How crystalline the beds are\"" if turns else "")
    return [reversal, monotonic]


def branch_findings(analysis):
    """Figs. 3 and 4 against phi: the branch test at equal phi."""
    cell = lambda row, name: next(c for c in row.cells if c.name == name)  # noqa: E731
    # Only the pairs at equal phi: a low-Gamma state above the whole high branch is compared
    # with its closest state, whose phi differs.
    rows = [r for r in analysis.key_test if cell(r, "φ").verdict == "ovl"]
    paper = ("at equal φ the branch of higher Γ has more triangles and fewer hexagons than the "
             "branch of lower Γ, by up to 50%")
    contrast_paper = ("the polygons tell equal-φ states apart far better than ⟨l⟩, D and ⟨k⟩, "
                      "whose differences are small")
    if not rows:
        none = "no low-Γ state has a high-branch partner at equal φ"
        return [Finding("Fig. 4", paper, none, "not comparable"),
                Finding("Figs. 3, 4", contrast_paper, none, "not comparable")]
    # The low-Gamma state whose triangles differ most from its partner, CIs apart first.
    best = max(rows, key=lambda r: (apart(cell(r, "triangles").verdict),
                                    abs(cell(r, "triangles").rel)))
    t, h = cell(best, "triangles"), cell(best, "hexagons")
    both = apart(t.verdict) and apart(h.verdict)
    polygons = Finding(
        "Fig. 4", paper,
        f"{best.label} against the high branch ({best.how}): triangles {t.rel:+.0%} "
        f"({report.fmt(t.a, 3)} vs {report.fmt(t.b, 3)}), hexagons {h.rel:+.0%} "
        f"({report.fmt(h.a, 3)} vs {report.fmt(h.b, 3)})",
        qualified("agree" if t.rel > 0 > h.rel else "differ", t.verdict, h.verdict) if both
        else "not comparable")
    cells = [c for r in rows for c in r.cells if apart(c.verdict)]
    small = [c for c in cells if c.name in ("⟨k⟩", "⟨l⟩", "D")]
    large = [c for c in cells if c.name in POLYGONS]
    biggest = lambda cs: max((abs(c.rel) for c in cs), default=0.0)  # noqa: E731
    contrast = Finding(
        "Figs. 3, 4", contrast_paper,
        f"largest difference whose CIs are apart: polygons {biggest(large):.0%}, ⟨l⟩, D, ⟨k⟩ "
        f"{biggest(small):.0%}",
        qualified("agree" if biggest(large) > 2 * biggest(small) else "differ",
                  *(c.verdict for c in cells)) if large else "not comparable")
    return [polygons, contrast]


# A bed counts as ordered when more than this share of its phi slab's grains is crystalline
# (six neighbours and psi6 > 0.8, docs/network.md): a tenth of the grains in hexagonal patches.
ORDERED = 0.1


def order_findings(sweep):
    """Section 2 of the paper: the incommensurate box keeps the bed of equal disks disordered."""
    values = [(s, s.values.get("crystalline_slab")) for s in sweep.tapped]
    values = [(s, e) for s, e in values if e is not None and e.mean is not None]
    if not values:
        return []
    top = max(values, key=lambda se: se[1].mean)
    reference = [e for s in sweep.compressed
                 if (e := s.values.get("crystalline_slab")) is not None and e.mean is not None]
    scale = (f"; the compressed (bidisperse) references: {report.fmt(reference[0], 2)}"
             if reference else "")
    return [Finding(
        "§2", "the box of 13.39 d, incommensurate with the grains, prevents a regular network "
        "of contacts (crystallisation) in spite of the grains being monosized",
        "crystalline share of the φ slab's grains " +
        ", ".join(f"{s.gamma:g}: {report.fmt(e, 2)}" for s, e in values) + scale,
        "differ" if top[1].mean > ORDERED else "agree",
        "the bed of equal disks orders at weak and strong taps: docs/studies/paper-run.md, "
        "\"How crystalline the beds are\"")]


def force_findings(data):
    """Figs. 5, 6 and 7 from the data files."""
    giant = read_series(data, "force_networks", "gc")
    histograms = read_series(data, "force_histograms")
    polygon_forces = read_series(data, "polygon_forces")
    found = []
    compressed = [(key, pts) for key, pts in giant.items() if key[0] == "compressed"]
    tapped = [(key, pts) for key, pts in giant.items() if key[0] == "tapped"]
    jammed = [(key, pts) for key, pts in compressed if "above φ_J" in key[1]]
    if jammed:
        key, pts = jammed[-1]
        half, width = crossing(pts, 0.5), width_of(pts)
        widths = [w for _, p in tapped if (w := width_of(p)) is not None]
        found.append(Finding(
            "Fig. 5", "the jammed compressed packing's force network falls apart sharply at "
            "f* ≈ 1 (giant component from near 1 to near 0 in a narrow range)",
            f"{key[1]}: half the grains at f* = {fmt_optional(half)}, from 0.9 to 0.1 over Δf* = "
            f"{fmt_optional(width)} (from the mean curve)",
            "agree" if half is not None and abs(half - 1) < 0.15 else "differ",
            "docs/studies/compressed-force-network/: the strong contacts line up in chains; the "
            "same forces shuffled over the same contacts fall apart at f* ≈ 1"))
        if widths and width is not None:
            found.append(Finding(
                "Fig. 5", "the tapped force networks change smoothly with f*, without the sharp "
                "transition", f"giant component from 0.9 to 0.1 over Δf* = {min(widths):.2f}–"
                f"{max(widths):.2f} for the tapped states, {width:.2f} for the jammed one",
                "agree" if min(widths) > width else "differ"))
    for key, pts in histograms.items():
        if key[0] != "compressed":
            continue
        above = "above φ_J" in key[1]
        found.append(Finding(
            "Fig. 6a", "compressed, jammed (φ = 0.85): P(f_n) has a maximum near f_n = 1" if above
            else "compressed, not jammed (φ = 0.82): P(f_n) decreases monotonically",
            f"{key[1]}: largest density in the bin at f_n = {peak(pts):.2f}",
            ("agree" if 0.5 <= peak(pts) <= 1.5 else "differ") if above else
            ("agree" if peak(pts) == pts[0][0] else "differ")))
    tapped_h = [(key, pts) for key, pts in histograms.items() if key[0] == "tapped"]
    if tapped_h:
        first_bin = [key for key, pts in tapped_h if peak(pts) != pts[0][0]]
        found.append(Finding(
            "Fig. 6b", "tapped: P(f_n) is monotonic (no maximum) at every density: the tapped "
            "packings are not jammed",
            f"largest density in the first bin for {len(tapped_h) - len(first_bin)} of "
            f"{len(tapped_h)} tapped states", "agree" if not first_bin else "differ"))
        by_phi = sorted(tapped_h, key=lambda kp: phi_of(kp[0][1]))
        loose, dense = by_phi[0], by_phi[-1]
        t_loose, t_dense = tail_fraction(loose[1], 2.0), tail_fraction(dense[1], 2.0)
        found.append(Finding(
            "Fig. 6b", "large forces are enhanced in the densest tapped states (the loosest decay "
            "exponentially)",
            f"share of forces above 2⟨F_n⟩: {t_dense:.3f} in the densest state ({dense[0][1]}), "
            f"{t_loose:.3f} in the loosest ({loose[0][1]}), from the mean histograms",
            "agree" if t_dense > t_loose else "differ",
            "docs/studies/paper-run.md, \"Figs. 5 and 6\""))
    tapped_p = [(key, [p for p in pts if 3 <= p[0] <= 6]) for key, pts in polygon_forces.items()
                if key[0] == "tapped"]
    if tapped_p:
        # The paper's "general trend": the force averaged over the tapped states, by sides.
        sides = sorted({p[0] for _, pts in tapped_p for p in pts})
        trend = [(x, sum(p[1] for _, pts in tapped_p for p in pts if p[0] == x) /
                  sum(1 for _, pts in tapped_p for p in pts if p[0] == x), None) for x in sides]
        rising = [key for key, pts in tapped_p if increasing(pts)]
        found.append(Finding(
            "Fig. 7", "the mean normal force on a polygon's contacts increases with its number of "
            "sides (the general trend)",
            "averaged over the tapped states: " +
            ", ".join(f"{x:g} sides {m:.3f}" for x, m, _ in trend) +
            f" ⟨F_n⟩; rising from triangles to hexagons in {len(rising)} of {len(tapped_p)} "
            "states (means)", "agree" if increasing(trend) else "differ"))
    return found


def phi_of(label):
    """The phi in a tapped state's label 'Γ = g (φ = x)'."""
    return float(label.rsplit("φ = ", 1)[1].rstrip(")"))


def fmt_optional(v: Optional[float]):
    return "—" if v is None else f"{v:.2f}"


# ---- the page -----------------------------------------------------------------------------------

def mark(c):
    """A branch-test cell's marks: * where the CIs that allow for correlated taps separate, ?
    where they do but one is unreliable, † where only the paper's CIs would separate."""
    return report.MARKS[c.verdict] + ("†" if c.verdict_paper == "sep" and c.verdict == "ovl"
                                      else "")


def branch_table(analysis):
    lines = ["| low-Γ state | high branch at its φ | φ | " + " | ".join(BRANCH_COLUMNS) + " |",
             "|---" * (3 + len(BRANCH_COLUMNS)) + "|"]
    for row in analysis.key_test:
        cells = {c.name: c for c in row.cells}
        phi = cells["φ"]
        lines.append(f"| {row.label} | {row.how} | {report.fmt(phi.a, 4)} vs {report.fmt(phi.b, 4)} | "
                     + " | ".join(f"{cells[n].rel:+.1%}{mark(cells[n])}" if n in cells else ""
                                  for n in BRANCH_COLUMNS) + " |")
    return "\n".join(lines)


def state_table(sweep):
    lines = ["| Γ | n | φ | paper's CI | τ | n_eff | ⟨k⟩ | triangles | hexagons |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s in sweep.tapped:
        phi = s.values["phi"]
        tau = "—" if phi.tau is None else f"{phi.tau:.1f}"
        lines.append(f"| {s.gamma:g} | {s.n} | {report.fmt(phi, 5)} | {report.fmt_paper(phi)} | "
                     f"{tau} | {report.fmt_n_eff(phi)} | {report.fmt(s.values['mean_degree'])} | "
                     f"{report.fmt(s.values['n3'], 3)} | {report.fmt(s.values['n6'], 3)} |")
    return "\n".join(lines)


def page(preset, sweep, analysis, findings, figures, command):
    discards = " / ".join(str(d) for d in sorted({s.discard for s in sweep.tapped}))
    kept = " / ".join(str(n) for n in sorted({s.n for s in sweep.tapped}))
    parts = [
        f"# Results of the {preset} preset",
        "",
        f"Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d} from one results "
        f"database: {len(sweep.tapped)} tapped states, Γ = "
        f"{', '.join(f'{s.gamma:g}' for s in sweep.tapped)} ({kept} packings each, after a "
        f"transient of {discards} taps), and {len(sweep.compressed)} compressed ones. "
        f"Regenerate with `{command}`. "
        f"Model {', '.join(sweep.models) or '—'}, analysis {sweep.analysis or '—'} "
        "(`docs/ARCHITECTURE.md`, \"Provenance\"). Every ± is the 95% CI that allows for the "
        "correlation of successive taps (`docs/statistics.md`); `?` marks one resting on fewer "
        "than 40 effective taps.",
        "",
        "## Scorecard: the paper's findings and ours",
        "",
        "A verdict with `?` rests on CIs from fewer than 40 effective taps.",
        "",
        "| where | the paper | ours | verdict | why it differs |",
        "|---|---|---|---|---|",
    ]
    parts += [f"| {f.where} | {f.paper} | {f.ours} | **{f.verdict}** | "
              f"{'' if f.verdict.startswith('agree') else f.why} |" for f in findings]
    parts += [
        "",
        "## The branch test at equal φ",
        "",
        "Each state below the φ minimum against the states above it at the same φ; a cell is "
        "(high branch − low state) / low state. `*`: the 95% CIs that allow for correlated taps "
        "separate; `?`: they do, but one is unreliable; `†`: only the paper's CIs (taps taken as "
        "independent) would separate.",
        "",
        branch_table(analysis) if analysis.key_test else "No interior φ minimum: no branches.",
        "",
        "## Tapped states",
        "",
        "φ with both CIs, τ its integrated autocorrelation time in taps and n_eff = n/(2τ).",
        "",
        state_table(sweep),
        "",
        "## Figures",
        "",
    ]
    for name, caption in report.FIGURES:
        if os.path.exists(os.path.join(figures, name + ".svg")):
            parts += [f"![{name}](figures/{name}.svg)", "", caption, ""]
    parts += ["## Data", "",
              "The data files behind the figures: " +
              ", ".join(f"[`{d}.csv`](data/{d}.csv)" for d in DATA_FILES) +
              " (`docs/pipeline.md`, \"Outputs\").", ""]
    return "\n".join(parts)


def command(preset, out):
    """The make command that writes this page, with PAGE relative to the checkout when the page
    is in it outside results/ (as the committed one is)."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    rel = os.path.relpath(os.path.abspath(out), root)
    where = "" if rel.startswith(("..", "results" + os.sep)) else f" PAGE=$PWD/{rel}"
    return f"make -C pipeline PRESET={preset} results-page{where}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--preset", "--db", "--sweep", "--states-sql", "--data", "--figures", "-o"):
        p.add_argument(name, required=True)
    args = p.parse_args()
    sweep = report.load(args.db, args.sweep, args.states_sql)
    analysis = report.analyse(sweep)
    findings = (phi_findings(sweep, analysis) + order_findings(sweep) +
                trend_findings(sweep, analysis) + branch_findings(analysis) +
                force_findings(args.data))
    os.makedirs(os.path.join(args.o, "figures"), exist_ok=True)
    os.makedirs(os.path.join(args.o, "data"), exist_ok=True)
    for name, _ in report.FIGURES:
        source = os.path.join(args.figures, name + ".svg")
        if os.path.exists(source):
            shutil.copyfile(source, os.path.join(args.o, "figures", name + ".svg"))
    for name in DATA_FILES:
        shutil.copyfile(os.path.join(args.data, name + ".csv"),
                        os.path.join(args.o, "data", name + ".csv"))
    with open(os.path.join(args.o, "README.md"), "w") as f:
        f.write(page(args.preset, sweep, analysis, findings, args.figures,
                     command(args.preset, args.o)))
    print(f"results page: {os.path.join(args.o, 'README.md')} ({len(findings)} findings)")


if __name__ == "__main__":
    main()
