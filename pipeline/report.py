#!/usr/bin/env python3
"""Writes a preset's self-contained report.html: the figures (inlined), a table per state and the
paper's branch test as numbers (states of equal phi on the two sides of the phi minimum compared
descriptor by descriptor). Python 3 standard library only. Also prints phi per Gamma on stdout.

Three stages: load() reads the sweep from the database over one read-only connection into plain
dataclasses (the states, their quantities and their statistics are the schema's state views,
schemas/views.sql, selected for the sweep by sql/states.sql, as for every data file); analyse()
runs the branch test and the stationarity check on them; the render functions write HTML and the
stdout summary. Every decision (the branch test's marks, the verdicts) uses the CI that allows
for correlated taps; the paper's CI (taps independent) is shown beside it.

Usage: report.py --preset P --db results.db --sweep S --states-sql sql/states.sql
                 --figures DIR -o report.html
"""
import argparse
import base64
import dataclasses
import datetime
import html
import math
import os
import sqlite3
from typing import Optional

# The quantities of a state and their names are the schema's view `quantities`; a state's
# values dict holds them in its order, phi first.

FIGURES = [
    ("fig1_phi", "Fig. 1. Steady-state packing fraction φ (slab of height H/2 centred at the "
     "centre of mass) against the tap intensity Γ. The paper finds a minimum near Γ ≈ 4."),
    ("fig2_contacts", "Fig. 2 (left). A tapped packing (the last snapshot of the run nearest "
     "FIG2_GAMMA): contact network, edge width ∝ F_n, polygons shaded by size."),
    ("fig2_forces", "Fig. 2 (right). The same packing with the force network at f* = 0.4 "
     "(contacts with F_n > 0.4 ⟨F_n⟩, red)."),
    ("fig3_network", "Fig. 3. Mean shortest path ⟨l⟩, diameter D and mean degree ⟨k⟩ of the "
     "contact network against Γ (a–c) and against φ (d–f); arrows point to increasing Γ."),
    ("fig4_polygons", "Fig. 4. Polygons (3–7 sides) of the contact network per packing against "
     "Γ (a–e) and φ (f–j). Two branches against φ mean that polygons tell apart states that φ "
     "does not."),
    ("fig5_force_networks", "Fig. 5. Force networks (contacts with F_n > f*⟨F_n⟩): ⟨l⟩, giant "
     "component and polygons against f*, for the jammed compressed packings (left) and the "
     "tapped states (right)."),
    ("fig6_force_distribution", "Fig. 6. P(f_n), f_n = F_n/⟨F_n⟩: (a) compressed below and "
     "above jamming, (b) tapped states in the force slab (legend in order of increasing Γ)."),
    ("fig7_polygon_forces", "Fig. 7. Mean normal force on a polygon's contacts, relative to "
     "⟨F_n⟩, against the polygon size (force slab for tapped states)."),
    ("sigma_trace", "Beyond the paper: Tr Σ of the force moment tensor in the force slab "
     "against Γ and φ."),
    ("transient", "The transient: φ after every tap of the annealing chain and of each "
     "measurement run (dashed line: the end of the discarded transient)."),
]

# The stationarity check: phi moving by less than this over the kept taps is 'frozen' (a few
# times less than the tap-to-tap spread of packings that rearrange).
FROZEN_SPREAD = 1e-3


# ---- data ---------------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Estimate:
    """A state's mean of one quantity: ci, the 95% CI allowing for correlated taps (the one that
    decides), and ci_paper, the paper's 1.96 s/sqrt(n); None where undefined (n = 1). A constant
    (a value the protocol sets, e.g. a requested phi) has no CI and is exact: it counts as 0 in a
    comparison. reliable: the CI rests on n_eff >= 40 effective taps; tau, the integrated
    autocorrelation time they come from (n_eff = n / (2 tau)). mean is None when the
    analysis did not measure the quantity (the hexatic order before schema 10): shown as '—',
    never compared."""
    mean: Optional[float]
    ci: Optional[float]
    ci_paper: Optional[float] = None
    n_eff: Optional[float] = None
    reliable: bool = True
    constant: bool = False
    tau: Optional[float] = None

    def bound(self, paper=False):
        """The half-width that comparisons use: the CI (with paper: the paper's), 0 for a
        constant, None if unknown."""
        return 0.0 if self.constant else self.ci_paper if paper else self.ci


@dataclasses.dataclass
class State:
    """One row of the schema's state_summary for this sweep (see schemas/004_states.sql)."""
    kind: str          # 'tapped' or 'compressed'
    run: int           # state_run: the tapsim run; for compressed, the lowest run id pooled
    seq: int           # state_seq: 0 for tapped, the requested phi's number for compressed
    gamma: float
    n: int
    runs: int
    discard: int
    n_capped: int
    phi_min: float
    phi_max: float
    values: dict       # quantity -> Estimate, in the order of the schema's `quantities`
    halves: tuple = ()  # (first, second) phi Estimates, when the state has two halves


@dataclasses.dataclass
class Run:
    role: str          # 'anneal', 'measurement' or 'reference' (sweep_runs, netan label)
    stage: int
    run_id: int
    gamma: float
    taps: Optional[int]        # the last seq
    wall_s: Optional[float]    # finished_at - created_at
    phi_j: Optional[float]
    params: dict


@dataclasses.dataclass
class Sweep:
    db: str
    tapped: list       # State, by increasing Gamma
    compressed: list   # State, by increasing phi
    runs: list         # Run: the anneal stages in order, then by Gamma, then the references
    labels: dict = dataclasses.field(default_factory=dict)  # quantity -> its name
    models: list = dataclasses.field(default_factory=list)  # model identities of the runs
    analysis: str = ""  # the analysis identity of the metrics shown


def estimate(row, stem):
    """A quantity's Estimate from a row of state_part_summary (or the states view over it)."""
    ci, var = row[stem + "_ci"], row[stem + "_var"]
    return Estimate(row[stem + "_mean"], ci, row[stem + "_ci_paper"], row[stem + "_n_eff"],
                    bool(row[stem + "_reliable"]), constant=ci is None and var is not None,
                    tau=row[stem + "_tau"])


def load(db, sweep_name, states_sql):
    """The sweep `sweep_name` from the database (one read-only connection) and its runs."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    con.row_factory = sqlite3.Row
    try:
        con.execute("CREATE TEMP TABLE cfg AS SELECT ? AS sweep", (sweep_name,))
        with open(states_sql) as f:
            con.executescript(f.read())
        labels = dict(con.execute("SELECT quantity, label FROM quantities WHERE x_kind IS NULL "
                                  "ORDER BY position").fetchall())
        halves = {}
        for h in con.execute(
                "SELECT p.state_kind, p.state_run, p.state_seq, p.part, p.phi_mean, p.phi_ci, "
                "p.phi_ci_paper, p.phi_var, p.phi_tau, p.phi_n_eff, p.phi_reliable "
                "FROM state_part_summary p JOIN sweep_states ss ON ss.role = p.state_kind AND "
                "ss.state_run = p.state_run WHERE p.part > 0 AND p.analysis_id = "
                "(SELECT max(analysis_id) FROM analyses) ORDER BY p.part"):
            halves.setdefault((h["state_kind"], h["state_run"], h["state_seq"]), []).append(
                estimate(h, "phi"))
        states = {"tapped": [], "compressed": []}
        for r in con.execute("SELECT * FROM states ORDER BY role, k"):
            key = (r["state_kind"], r["state_run"], r["state_seq"])
            states[r["role"]].append(State(
                kind=r["role"], run=r["state_run"], seq=r["state_seq"], gamma=r["gamma"],
                n=r["n"], runs=r["runs"], discard=r["discard"], n_capped=int(r["n_capped"]),
                phi_min=r["phi_min"], phi_max=r["phi_max"],
                values={stem: estimate(r, stem) for stem in labels},
                halves=tuple(halves.get(key, ())) if len(halves.get(key, ())) == 2 else ()))
        listed = con.execute(
            "SELECT * FROM sel ORDER BY CASE role WHEN 'anneal' THEN 0 WHEN 'measurement' THEN 1 "
            "ELSE 2 END, stage, gamma, run_id").fetchall()
        runs = []
        for r in listed:
            rid = int(r["run_id"])
            row = con.execute(
                "SELECT created_at, finished_at, phi_j, (SELECT max(seq) FROM snapshots s "
                "WHERE s.run_id = r.run_id) AS taps FROM runs r WHERE run_id = ?",
                (rid,)).fetchone()
            wall = None
            if row["finished_at"]:
                t0, t1 = (datetime.datetime.fromisoformat(t.replace("Z", "+00:00"))
                          for t in (row["created_at"], row["finished_at"]))
                wall = (t1 - t0).total_seconds()
            params = dict(con.execute("SELECT name, value FROM run_params WHERE run_id = ?",
                                      (rid,)).fetchall())
            runs.append(Run(role=r["role"], stage=int(r["stage"]), run_id=rid,
                            gamma=float(r["gamma"]), taps=row["taps"], wall_s=wall,
                            phi_j=row["phi_j"], params=params))
        models = [m for (m,) in con.execute(
            "SELECT DISTINCT model_identity FROM state_runs WHERE sweep = (SELECT sweep FROM cfg) "
            "ORDER BY model_identity")]
        analysis = con.execute("SELECT analysis_identity FROM analyses WHERE analysis_id = "
                               "(SELECT max(analysis_id) FROM analyses)").fetchone()
    finally:
        con.close()
    return Sweep(db=db, tapped=states["tapped"], compressed=states["compressed"], runs=runs,
                 labels=labels, models=models, analysis=analysis[0] if analysis else "")


# ---- analysis -----------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Cell:
    """One descriptor of a comparison: a against b, (b - a)/|a|, and whether the CIs separate:
    'sep' (they do, both reliable), 'unsure' (they do, but a CI is unreliable), 'ovl' (they
    overlap) or 'none' (a CI is undefined); verdict_paper: the same by the paper's CIs."""
    name: str
    a: Estimate
    b: Estimate
    rel: float
    verdict: str
    verdict_paper: str = "none"

    @property
    def separate(self):
        return self.verdict == "sep"


@dataclasses.dataclass
class Comparison:
    label: str
    how: str
    cells: list        # Cell: phi first, then the other quantities of the state


@dataclasses.dataclass(frozen=True)
class Check:
    """The stationarity check of one tapped state (see stationarity())."""
    status: str        # 'frozen', 'drifting' or 'steady'
    drift: float       # phi: mean of the second half - mean of the first
    spread: float      # phi: max - min over the kept taps
    capped: int        # kept snapshots whose relaxation stopped at max_relax


@dataclasses.dataclass
class Analysis:
    minimum: Optional[int]     # index into sweep.tapped of the interior phi minimum
    key_test: list             # Comparison: each low-Gamma state against the high-Gamma branch
    pairs: list                # Comparison: every two tapped states whose phi CIs overlap
    checks: dict               # state run -> Check (states with two halves only)
    rate: Optional[float]      # tapsim taps per second per process


def phi_minimum(states):
    """Index of the state of lowest phi, if it is an interior point of the Gamma sweep."""
    if len(states) < 3:
        return None
    m = min(range(len(states)), key=lambda i: states[i].values["phi"].mean)
    return m if 0 < m < len(states) - 1 else None


def partner(phi, high):
    """The high-Gamma branch at this phi: interpolated between the first two neighbouring states
    (by Gamma) that bracket it, else the state of closest phi. Returns (weights, how)."""
    for a, b in zip(high, high[1:]):
        pa, pb = a.values["phi"].mean, b.values["phi"].mean
        if min(pa, pb) <= phi <= max(pa, pb) and pa != pb:
            t = (phi - pa) / (pb - pa)
            return [(a, 1 - t), (b, t)], f"interpolated Γ {a.gamma:g}–{b.gamma:g}"
    best = min(high, key=lambda s: abs(s.values["phi"].mean - phi))
    return [(best, 1.0)], f"closest, Γ = {best.gamma:g}"


def mix(weighted, stem):
    """Weighted mean and CIs (mixed linearly, a conservative bound for interpolation); a CI is
    None if any state's is, reliable only if every state's is."""
    parts = [(s.values[stem], w) for s, w in weighted]
    if any(e.mean is None for e, _ in parts):
        return Estimate(None, None)
    bounds = [e.bound() for e, _ in parts]
    papers = [0.0 if e.constant else e.ci_paper for e, _ in parts]
    return Estimate(sum(w * e.mean for e, w in parts),
                    None if None in bounds else sum(w * b for (_, w), b in zip(parts, bounds)),
                    None if None in papers else sum(w * b for (_, w), b in zip(parts, papers)),
                    reliable=all(e.reliable for e, _ in parts),
                    constant=all(e.constant for e, _ in parts))


def verdict(a, b, paper=False):
    """Whether two estimates' CIs separate ('sep', 'unsure' with an unreliable CI), overlap
    ('ovl'), or cannot be compared ('none': a CI or a mean is undefined). The CIs that allow for
    correlated taps decide; with paper, the paper's (taps taken as independent, whose reliability
    is not asked: 'sep' or 'ovl'), to show what the paper's convention would have concluded."""
    if a.mean is None or b.mean is None or a.bound(paper) is None or b.bound(paper) is None:
        return "none"
    if abs(b.mean - a.mean) <= a.bound(paper) + b.bound(paper):
        return "ovl"
    return "sep" if paper or (a.reliable and b.reliable) else "unsure"


def compare(state, weighted, labels):
    """phi and every descriptor of `state` against the weighted mix of other states."""
    cells = []
    for stem in state.values:
        a, b = state.values[stem], mix(weighted, stem)
        rel = (b.mean - a.mean) / abs(a.mean) if a.mean and b.mean is not None else float("nan")
        cells.append(Cell(labels.get(stem, stem), a, b, rel, verdict(a, b),
                          verdict(a, b, paper=True)))
    return cells


def key_test(states, m, labels):
    """Each low-Gamma state against the high-Gamma branch at its phi."""
    rows = []
    for s in states[:m]:
        weighted, how = partner(s.values["phi"].mean, states[m + 1:])
        rows.append(Comparison(f"Γ = {s.gamma:g}", how, compare(s, weighted, labels)))
    return rows


def equal_phi_pairs(states, labels):
    """Every pair of tapped states at different Gamma whose phi CIs overlap."""
    rows = []
    for i, s in enumerate(states):
        for t in states[i + 1:]:
            if verdict(s.values["phi"], t.values["phi"]) == "ovl":
                rows.append(Comparison(f"Γ = {s.gamma:g} vs {t.gamma:g}", "",
                                       compare(s, [(t, 1.0)], labels)))
    return rows


def stationarity(state):
    """Whether a tapped state's kept taps look like a steady state: 'frozen' when phi moves by
    less than FROZEN_SPREAD over them (the taps are too weak, the state is its start packing, not
    a steady state), 'drifting' when the means of the first and second half differ by more than
    the sum of their 95% CIs (each allowing for correlated taps with the whole state's tau), else
    'steady'; with '?' when that CI is unreliable. None for a state too short to split (n < 4)."""
    if state.n < 4 or len(state.halves) != 2:
        return None
    first, second = state.halves
    spread = state.phi_max - state.phi_min
    if spread < FROZEN_SPREAD:
        status = "frozen"
    else:
        v = verdict(first, second)
        status = ("drifting" if v in ("sep", "unsure") else "steady") + \
            ("?" if v in ("unsure", "none") or not first.reliable else "")
    return Check(status, second.mean - first.mean, spread, state.n_capped)


def tap_rate(runs):
    """Taps per second per process over the finished tapsim runs (anneal and measurement)."""
    work = [(r.wall_s, r.taps) for r in runs
            if r.role in ("anneal", "measurement") and r.wall_s is not None and r.taps]
    wall = sum(w for w, _ in work)
    return sum(t for _, t in work) / wall if wall > 0 else None


def analyse(sweep):
    m = phi_minimum(sweep.tapped)
    checks = {s.run: c for s in sweep.tapped if (c := stationarity(s)) is not None}
    labels = {"phi": "φ", **{k: v for k, v in sweep.labels.items() if k != "phi"}}
    return Analysis(minimum=m,
                    key_test=key_test(sweep.tapped, m, labels) if m is not None else [],
                    pairs=equal_phi_pairs(sweep.tapped, labels), checks=checks,
                    rate=tap_rate(sweep.runs))


# ---- rendering ----------------------------------------------------------------------------------

def fmt(e, digits=4):
    """mean ± CI (the correlation-aware one; '?' when unreliable, '—' when undefined); a
    constant without a CI; '—' alone for a quantity the analysis did not measure."""
    if e.mean is None:
        return "—"
    if e.constant:
        return f"{e.mean:.{digits}g}"
    if e.ci is None:
        return f"{e.mean:.{digits}g} ± —"
    return f"{e.mean:.{digits}g} ± {e.ci:.2g}{'' if e.reliable else '?'}"


def fmt_paper(e):
    """The paper's CI of an estimate, as the state tables show it beside the other."""
    return "—" if e.ci_paper is None else f"{e.ci_paper:.2g}"


def fmt_n_eff(e):
    """The effective number of independent taps behind an estimate's CI."""
    return "—" if e.n_eff is None else f"{e.n_eff:.0f}"


def comparison_table(rows, first):
    if not rows:
        return "<p><em>none</em></p>"
    head = "".join(f"<th>{html.escape(c.name)}</th>" for c in rows[0].cells)
    body = []
    for row in rows:
        tds = "".join(
            f'<td class="{c.verdict}">{c.rel:+.1%}<br><small>'
            f'{html.escape(fmt(c.a))} vs {html.escape(fmt(c.b))}</small></td>'
            for c in row.cells)
        body.append(f"<tr><td>{html.escape(row.label)}<br><small>{html.escape(row.how)}</small>"
                    f"</td>{tds}</tr>")
    return f"<table><tr><th>{first}</th>{head}</tr>{''.join(body)}</table>"


def tap_model(runs):
    """One sentence on the tap and the bed of the tapsim runs, from their stored parameters."""
    tapsim = [r for r in runs if r.role in ("anneal", "measurement")]
    values = {}
    for name in ("nu", "n", "width", "mu", "polydispersity"):
        found = sorted({r.params[name] for r in tapsim if name in r.params})
        if found:
            values[name] = found
    if "nu" not in values:
        return ""
    taps = " and ".join(f"ν = {nu:g} √(g/d) (2πν = {2 * math.pi * nu:.4g}, lasting "
                        f"{0.5 / nu:.3g} √(d/g))" for nu in sorted(float(v) for v in values["nu"]))
    bed = ", ".join(f"{label} {' / '.join(values[name])}" for name, label in
                    (("n", "N ="), ("width", "width"), ("mu", "μ ="),
                     ("polydispersity", "polydispersity")) if name in values)
    return (f"<p>Taps: the box follows A sin(2πνt) for half a period, {taps}; "
            f"Γ = A(2πν)²/g. Bed: {bed}.</p>")


def figure_html(figures, name, caption):
    path = os.path.join(figures, name + ".svg")
    if not os.path.exists(path):
        return f"<p><em>{html.escape(name)}: missing</em></p>"
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode()
    return (f'<figure id="{name}"><img alt="{name}" src="data:image/svg+xml;base64,{data}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def state_table(states, title, labels, checks=None):
    """One row per state: n, phi with both CIs, tau and n_eff of phi, then every descriptor as
    mean ± correlation-aware CI over the paper's CI."""
    tapped = checks is not None
    descriptors = [(q, n) for q, n in labels.items() if q != "phi"]
    head = "".join(f"<th>{html.escape(n)}</th>" for _, n in descriptors)
    if tapped:
        head += "<th>φ: 2nd − 1st half</th><th>φ range</th><th>status</th><th>capped</th>"
    rows = []
    for s in states:
        cells = "".join(f"<td>{html.escape(fmt(s.values[c]))}<br><small>paper ± "
                        f"{fmt_paper(s.values[c])}</small></td>" for c, _ in descriptors)
        if tapped:
            c = checks.get(s.run)
            cells += (f"<td>{c.drift:+.2g}</td><td>{c.spread:.2g}</td><td>{c.status}</td>"
                      f"<td>{c.capped}</td>" if c else "<td></td>" * 3 + f"<td>{s.n_capped}</td>")
        key = f"{s.gamma:g}" if tapped else f"{s.seq}"
        phi = s.values["phi"]
        rows.append(f"<tr><td>{key}</td><td>{s.n}</td><td>{html.escape(fmt(phi, digits=5))}</td>"
                    f"<td>{fmt_paper(phi)}</td><td>{fmt_n_eff(phi)}</td>{cells}</tr>")
    return (f"<h2>{title}</h2><table><tr><th>{'Γ' if tapped else 'requested φ no.'}</th>"
            f"<th>n</th><th>φ ± CI</th><th>φ: paper's CI</th><th>φ: n_eff</th>{head}</tr>"
            f"{''.join(rows)}</table>")


ORDER_NOTE = ("<p>ψ6: a grain's local hexatic order, |mean of exp(6iθ) over its neighbours|, the "
              "grains whose centres are closer than 1.2 (r_i + r_j), θ the angle of the bond "
              "(1 in a perfect hexagon, 0 on a square lattice); crystalline: the fraction of the "
              "grains with 6 neighbours and ψ6 &gt; 0.8; each over the φ slab and over the whole "
              "bed (<code>docs/network.md</code>, \"Hexatic order\").</p>")


LEGEND = ("A cell is the relative difference (second − first)/|first|; <span class=\"sep\">"
          "green</span>: the two 95% CIs that allow for correlated taps do not overlap (the "
          "descriptor tells the states apart), <span class=\"unsure\">amber</span>: they do not "
          "overlap but a CI is unreliable (fewer than 40 effective taps), <span class=\"ovl\">"
          "grey</span>: they overlap, white: a CI is undefined (one packing). The φ column checks "
          "the pairing: it should overlap.")


def key_test_html(sweep, analysis):
    pairs = ("<h3>Secondary: pairs of states at equal φ anywhere in the sweep</h3><p>Every two "
             "tapped states at different Γ whose φ CIs overlap: the paper's question (are states "
             "of equal φ reached with different Γ the same?) without the minimum; not the branch "
             "test above. " + LEGEND +
             "</p>" + comparison_table(analysis.pairs, "states"))
    if analysis.minimum is None:
        return ("<p><strong>No interior φ minimum in this sweep</strong> (the lowest φ is at an "
                "end of the Γ range, or there are fewer than three states): there are no two "
                "branches to compare.</p>" + pairs)
    mins = sweep.tapped[analysis.minimum]
    return (f"<p>φ has its minimum at <strong>Γ = {mins.gamma:g}</strong> (φ = "
            f"{fmt(mins.values['phi'], digits=5)}). Each state of the low-Γ branch is compared "
            "with the high-Γ branch at the same φ (interpolated linearly between the two "
            "neighbouring high-Γ states that bracket its φ, else the closest one). " + LEGEND +
            "</p>" + comparison_table(analysis.key_test, "low-Γ state") + pairs)


def capped_note(states):
    capped = [(s.gamma, s.n_capped) for s in states if s.n_capped]
    if not capped:
        return ""
    listed = ", ".join(f"Γ = {g:g}: {n}" for g, n in capped)
    return ("<p class=\"warn\"><strong>Relaxation capped:</strong> " + html.escape(listed) +
            " of the kept snapshots stopped at tapsim's <code>max_relax</code> with some grains "
            "still moving faster than <code>v_tol</code> (<code>snapshots.flags &amp; 1</code>). "
            "They are included in the means above; query them to judge (a few grains rolling "
            "freely in a cavity leave the load-bearing network unchanged).</p>")


def stationarity_note(states, checks):
    bad = [(s.gamma, checks[s.run].status) for s in states
           if s.run in checks and checks[s.run].status != "steady"]
    if bad and all(st == "steady?" for _, st in bad):
        return ("<p>Every tapped state passes the stationarity check, but with CIs that are "
                "unreliable (fewer than 40 effective taps: '?' in the table below).</p>")
    if not bad:
        return "<p>Every tapped state passes the stationarity check (table below).</p>"
    listed = ", ".join(f"Γ = {g:g} ({st})" for g, st in bad)
    return ("<p class=\"warn\"><strong>Not steady:</strong> " + html.escape(listed) + ". "
            "<em>frozen</em>: φ moved by less than 0.001 over the kept taps, the taps are too "
            "weak to rearrange the packing, so its φ is that of its start packing (the anneal's "
            "end), not of a steady state of that Γ (contacts may still open and close: compare "
            "the polygon counts); <em>drifting</em>: the first and second half "
            "of the kept taps differ by more than their 95% CIs (allowing for correlated taps); "
            "a '?' marks a verdict drawn with an unreliable CI (fewer than 40 effective taps). "
            "Conclusions from these states (the minimum, the pairs) are about the protocol, not "
            "the steady states.</p>")


MARKS = {"sep": "*", "unsure": "?", "ovl": "", "none": ""}


def comparison_line(row, names=None):
    """One comparison as text: each descriptor's (b - a)/|a|, * where the 95% CIs separate, ?
    where they do but a CI is unreliable."""
    return ", ".join(f"{c.name} {c.rel:+.1%}{MARKS[c.verdict]}" for c in row.cells
                     if c.name != "φ" and (names is None or c.name in names))


def stdout_summary(preset, sweep, analysis):
    """What a preset prints at the end: the branch test first (the result, as the report's and
    the README's headline), then phi per Gamma, then the secondary equal-phi pairs."""
    discards = sorted({s.discard for s in sweep.tapped})
    lines = [f"{preset}: the branch test (each state below the phi minimum against the high-Gamma "
             "branch interpolated at its phi; * = 95% CIs separate, ? = they do but a CI is "
             "unreliable; CIs allow for correlated taps)"]
    if analysis.minimum is None:
        lines.append("  no interior minimum of phi in this sweep: no branches to compare")
    for row in analysis.key_test:
        lines.append(f"  {row.label} vs {row.how}: {comparison_line(row)}")
    lines.append(f"phi per Gamma (taps after the first "
                 f"{' / '.join(str(d) for d in discards)}; mean ± 95% CI allowing for correlated "
                 "taps, the paper's CI, n_eff)")
    for i, s in enumerate(sweep.tapped):
        mark = "  <- minimum" if i == analysis.minimum else ""
        c = analysis.checks.get(s.run)
        phi = s.values["phi"]
        lines.append(f"  Gamma {s.gamma:6g}  n {s.n:4d}  phi {fmt(phi, digits=5)}  paper ± "
                     f"{fmt_paper(phi)}  n_eff {fmt_n_eff(phi)}  {c.status if c else ''}{mark}"
                     + (f"  (relaxation capped in {s.n_capped} kept taps)" if s.n_capped else ""))
    if analysis.pairs:
        lines.append("secondary pairs (two tapped states whose phi CIs overlap, anywhere in the "
                     "sweep; not the branch test):")
    for row in analysis.pairs:
        shown = comparison_line(row, ("⟨k⟩", "⟨l⟩", "D", "triangles", "hexagons"))
        lines.append(f"  {row.label}: {shown}")
    return "\n".join(lines)


def report_html(preset, sweep, analysis, figures):
    discards = " / ".join(str(d) for d in sorted({s.discard for s in sweep.tapped}))
    run_rows = "".join(
        f"<tr><td>{r.role}</td><td>{r.stage if r.role == 'anneal' else ''}</td>"
        f"<td>{r.run_id}</td><td>{f'{r.gamma:g}' if r.role != 'reference' else ''}</td>"
        + (f"<td>{r.taps}</td><td>{r.wall_s:.0f}</td>" if r.wall_s is not None
           else "<td></td><td></td>") + "</tr>"
        for r in sweep.runs)
    style = ("body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
             "table{border-collapse:collapse;font-size:85%;margin:1em 0}"
             "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}"
             "figure{margin:2em 0}img{max-width:100%}figcaption{font-size:90%;color:#333}"
             ".sep{background:#c8f0c8}.unsure{background:#fde2b0}.ovl{background:#eee}"
             ".warn{background:#fff3cd;padding:.5em}")
    parts = [
        f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>granular-networks: "
        f"{preset}</title><style>{style}</style></head><body>",
        f"<h1>Tapped granular packings as complex networks: preset “{preset}”</h1>",
        f"<p>Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC from "
        f"<code>{html.escape(os.path.abspath(sweep.db))}</code>. Steady state: the taps after the "
        f"first {discards} of each measurement run; a compressed state pools the packings of one "
        "requested φ over the compress seeds. Mean ± 95% confidence interval allowing for the "
        "correlation of successive taps: 1.96 √(2τ) s/√n over the state's n snapshots, with τ "
        "their integrated autocorrelation time (Sokal's automatic window) and n_eff = n/(2τ) "
        "effective independent taps; '?' marks a CI from fewer than 40 (τ itself then uncertain "
        "by more than ±50%), '—' none (one packing). This CI decides the branch test and the "
        "verdicts and is the figures' error bars; the paper's CI, 1.96 s/√n (taps taken as "
        "independent), is shown beside it. A value the protocol sets (a requested φ) has no "
        "CI.</p>",
        tap_model(sweep.runs),
        "<p>Made by the model " + html.escape(", ".join(sweep.models) or "—") +
        (" (<strong>more than one: states never pool two models, but the sweep mixes them</strong>)"
         if len(sweep.models) > 1 else "") +
        "; metrics of the analysis " + html.escape(sweep.analysis or "—") +
        " (identities: <code>docs/ARCHITECTURE.md</code>).</p>",
        "<h2>The branch test: equal φ on the two sides of the minimum</h2>",
        key_test_html(sweep, analysis),
        stationarity_note(sweep.tapped, analysis.checks), capped_note(sweep.tapped),
        state_table(sweep.tapped, "Tapped states", sweep.labels, analysis.checks),
        ORDER_NOTE if "crystalline_slab" in sweep.labels else "",
    ]
    if sweep.compressed:
        parts.append(state_table(sweep.compressed, "Compressed states", sweep.labels))
        for r in sweep.runs:
            if r.role == "reference":
                phi_j = "none (not jammed)" if r.phi_j is None else f"{r.phi_j:.4f}"
                parts.append(f"<p>Compress run {r.run_id} (μ = {r.params.get('mu')}): jamming "
                             f"point φ_J = {phi_j}.</p>")
    else:
        parts.append("<p>No compressed run in this sweep (COMPRESS_SEEDS is empty).</p>")
    parts.append("<h2>Figures</h2>")
    parts += [figure_html(figures, n, c) for n, c in FIGURES]
    parts.append("<h2>Runs</h2><p>The annealing chain (each stage from the last packing of the "
                 "one before), the measurement runs (each from the anneal's last packing) and "
                 "the compressed runs. Wall time from the database (a resumed run counts from "
                 "its first start).</p><table><tr><th>role</th><th>stage</th><th>run</th>"
                 f"<th>Γ</th><th>taps</th><th>wall s</th></tr>{run_rows}</table>")
    if analysis.rate:
        parts.append(f"<p>Measured tapsim rate: {analysis.rate:.2f} taps per second per "
                     "process.</p>")
    parts.append("</body></html>")
    return "\n".join(parts)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--preset", "--db", "--sweep", "--states-sql", "--figures", "-o"):
        p.add_argument(name, required=True)
    args = p.parse_args()
    sweep = load(args.db, args.sweep, args.states_sql)
    analysis = analyse(sweep)
    print(stdout_summary(args.preset, sweep, analysis))
    with open(args.o, "w") as f:
        f.write(report_html(args.preset, sweep, analysis, args.figures))


if __name__ == "__main__":
    main()
