#!/usr/bin/env python3
"""Writes a preset's self-contained report.html: the figures (inlined), a table per state and the
paper's key test as numbers (states of equal phi on the two sides of the phi minimum compared
descriptor by descriptor). Python 3 standard library only. Also prints phi per Gamma on stdout.

Usage: report.py --preset P --db results.db --data DIR --figures DIR --discard K -o report.html
"""
import argparse
import base64
import collections
import csv
import datetime
import html
import math
import os
import sqlite3

# (column stem in netan summary's CSV, name in the report, sign): Sigma is stored negative under
# compression, the report shows -Tr Sigma.
DESCRIPTORS = [
    ("mean_degree", "⟨k⟩", 1), ("mean_path", "⟨l⟩", 1), ("diameter", "D", 1),
    ("n3", "triangles", 1), ("n4", "squares", 1), ("n5", "pentagons", 1),
    ("n6", "hexagons", 1), ("n7", "heptagons", 1), ("n8plus", "8+ polygons", 1),
    ("sigma_trace", "−Tr Σ", -1),
]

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
    ("sigma_trace", "Beyond the paper: −Tr Σ of the force moment tensor in the force slab "
     "against Γ and φ."),
    ("transient", "The transient: φ after every tap of the annealing chain and of each "
     "measurement run (dashed line: the end of the discarded transient)."),
]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def value(state, stem):
    sign = next((s for c, _, s in DESCRIPTORS if c == stem), 1)
    return sign * float(state[stem + "_mean"]), float(state[stem + "_ci"] or 0)


def fmt(mean, ci, digits=4):
    return f"{mean:.{digits}g} ± {ci:.2g}"


def phi_minimum(states):
    """Index of the state of lowest phi, if it is an interior point of the Gamma sweep."""
    if len(states) < 3:
        return None
    m = min(range(len(states)), key=lambda i: float(states[i]["phi_mean"]))
    return m if 0 < m < len(states) - 1 else None


def partner(phi, high):
    """The high-Gamma branch at this phi: interpolated between the first two neighbouring states
    (by Gamma) that bracket it, else the state of closest phi. Returns (weights, how)."""
    for a, b in zip(high, high[1:]):
        pa, pb = float(a["phi_mean"]), float(b["phi_mean"])
        if min(pa, pb) <= phi <= max(pa, pb) and pa != pb:
            t = (phi - pa) / (pb - pa)
            return [(a, 1 - t), (b, t)], f"interpolated Γ {a['gamma']}–{b['gamma']}"
    best = min(high, key=lambda s: abs(float(s["phi_mean"]) - phi))
    return [(best, 1.0)], f"closest, Γ = {best['gamma']}"


def mix(weighted, stem):
    """Weighted mean and CI (CIs mixed linearly, a conservative bound for interpolation)."""
    mean = sum(w * value(s, stem)[0] for s, w in weighted)
    ci = sum(w * value(s, stem)[1] for s, w in weighted)
    return mean, ci


def compare(state, weighted):
    """Cells (name, a, ci_a, b, ci_b, relative difference, CIs separate) of phi and every
    descriptor: `state` against the weighted mix of other states."""
    cells = []
    for stem, name, _ in [("phi", "φ", 1)] + DESCRIPTORS:
        a, ca = value(state, stem)
        b, cb = mix(weighted, stem)
        rel = (b - a) / abs(a) if a else float("nan")
        cells.append((name, a, ca, b, cb, rel, abs(b - a) > ca + cb))
    return cells


def key_test(states, m):
    """Rows of the equal-phi comparison: each low-Gamma state against the high-Gamma branch."""
    rows = []
    for s in states[:m]:
        weighted, how = partner(float(s["phi_mean"]), states[m + 1:])
        rows.append((f"Γ = {s['gamma']}", how, compare(s, weighted)))
    return rows


def equal_phi_pairs(states):
    """Every pair of tapped states at different Gamma whose phi CIs overlap."""
    rows = []
    for i, s in enumerate(states):
        for t in states[i + 1:]:
            (a, ca), (b, cb) = value(s, "phi"), value(t, "phi")
            if abs(b - a) <= ca + cb:
                rows.append((f"Γ = {s['gamma']} vs {t['gamma']}", "", compare(s, [(t, 1.0)])))
    return rows


def comparison_table(rows, first):
    if not rows:
        return "<p><em>none</em></p>"
    head = "".join(f"<th>{html.escape(c[0])}</th>" for c in rows[0][2])
    body = []
    for label, how, cells in rows:
        tds = "".join(
            f'<td class="{"sep" if sep else "ovl"}">{rel:+.1%}<br><small>{a:.4g}±{ca:.2g} vs '
            f'{b:.4g}±{cb:.2g}</small></td>' for _, a, ca, b, cb, rel, sep in cells)
        body.append(f"<tr><td>{html.escape(label)}<br><small>{html.escape(how)}</small></td>"
                    f"{tds}</tr>")
    return f"<table><tr><th>{first}</th>{head}</tr>{''.join(body)}</table>"


def ci95(xs):
    n = len(xs)
    if n < 2:
        return sum(xs) / max(n, 1), 0.0
    m = sum(xs) / n
    return m, 1.96 * (sum((x - m) ** 2 for x in xs) / (n - 1) / n) ** 0.5


# The stationarity check of one tapped state (see stationarity()); UNCHECKED for a state with
# too few kept taps to check.
Check = collections.namedtuple("Check", "status drift spread capped")
UNCHECKED = Check("", 0.0, 0.0, 0)


def stationarity(db, states, discard):
    """Per tapped state, whether its kept taps look like a steady state: 'frozen' when phi
    moves by less than 0.001 over them (a few times less than the tap-to-tap spread of packings
    that rearrange: the taps are too weak, the state is its start packing, not a steady state), 'drifting' when the means of the first and second half differ by more
    than the sum of their 95% CIs, else 'steady'; and how many kept snapshots are flagged as
    not in equilibrium (relaxation stopped at max_relax). Returns {run_id: Check}."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    out = {}
    for s in states:
        rows = con.execute("SELECT phi, flags & 1 FROM snapshots WHERE run_id = ? AND seq > ? "
                           "ORDER BY seq", (int(s["run_id"]), discard)).fetchall()
        phis = [phi for phi, _ in rows]
        if len(phis) < 4:
            continue
        (m1, c1), (m2, c2) = ci95(phis[:len(phis) // 2]), ci95(phis[len(phis) // 2:])
        spread = max(phis) - min(phis)
        status = ("frozen" if spread < 1e-3 else
                  "drifting" if abs(m2 - m1) > c1 + c2 else "steady")
        out[s["run_id"]] = Check(status, m2 - m1, spread, sum(capped for _, capped in rows))
    con.close()
    return out


def run_times(db, run_ids):
    """Wall time and tap rate of each finished run, from runs.created_at / finished_at."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    out = {}
    for rid in run_ids:
        row = con.execute(
            "SELECT created_at, finished_at, (SELECT max(seq) FROM snapshots s WHERE s.run_id = "
            "r.run_id) FROM runs r WHERE run_id = ?", (rid,)).fetchone()
        if row and row[1]:
            t0, t1 = (datetime.datetime.fromisoformat(t.replace("Z", "+00:00")) for t in row[:2])
            out[rid] = ((t1 - t0).total_seconds(), row[2])
    con.close()
    return out


def tap_model(db, run_ids):
    """One sentence on the tap and the bed of the tapsim runs, from their stored parameters."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    marks = ",".join("?" * len(run_ids))
    values = {}
    for name, value in con.execute(
            f"SELECT DISTINCT name, value FROM run_params WHERE run_id IN ({marks}) AND name IN "
            "('nu', 'n', 'width', 'mu', 'polydispersity') ORDER BY value", run_ids):
        values.setdefault(name, []).append(value)
    con.close()
    if "nu" not in values:
        return ""
    nus = [float(v) for v in values["nu"]]
    taps = " and ".join(f"ν = {nu:g} √(g/d) (2πν = {2 * math.pi * nu:.4g}, lasting "
                        f"{0.5 / nu:.3g} √(d/g))" for nu in nus)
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


def state_table(states, title, key, stat=None):
    head = "".join(f"<th>{html.escape(n)}</th>" for _, n, _ in DESCRIPTORS)
    if stat is not None:
        head += "<th>φ: 2nd − 1st half</th><th>φ range</th><th>kept taps</th><th>capped</th>"
    rows = []
    for s in states:
        cells = "".join(f"<td>{fmt(*value(s, c))}</td>" for c, _, _ in DESCRIPTORS)
        if stat is not None:
            c = stat.get(s["run_id"], UNCHECKED)
            cells += (f"<td>{c.drift:+.2g}</td><td>{c.spread:.2g}</td><td>{c.status}</td>"
                      f"<td>{c.capped}</td>")
        rows.append(f"<tr><td>{html.escape(s[key] or '')}</td><td>{s['n']}</td>"
                    f"<td>{fmt(*value(s, 'phi'), digits=5)}</td>{cells}</tr>")
    return (f"<h2>{title}</h2><table><tr><th>{'Γ' if key == 'gamma' else 'seq'}</th><th>n</th>"
            f"<th>φ</th>{head}</tr>{''.join(rows)}</table>")


LEGEND = ("A cell is the relative difference (second − first)/|first|; <span class=\"sep\">"
          "green</span>: the two 95% CIs do not overlap (the descriptor tells the states apart), "
          "<span class=\"ovl\">grey</span>: they overlap. The φ column checks the pairing: it "
          "should overlap.")


def key_test_html(states, m):
    pairs = ("<h3>Pairs of states at equal φ anywhere in the sweep</h3><p>Every two tapped "
             "states at different Γ whose φ CIs overlap: the paper's question (are states of "
             "equal φ reached with different Γ the same?) without the minimum. " + LEGEND +
             "</p>" + comparison_table(equal_phi_pairs(states), "states"))
    if m is None:
        return ("<p><strong>No interior φ minimum in this sweep</strong> (the lowest φ is at an "
                "end of the Γ range, or there are fewer than three states): there are no two "
                "branches to compare.</p>" + pairs)
    mins = states[m]
    return (f"<p>φ has its minimum at <strong>Γ = {mins['gamma']}</strong> (φ = "
            f"{fmt(*value(mins, 'phi'), digits=5)}). Each state of the low-Γ branch is compared "
            "with the high-Γ branch at the same φ (interpolated linearly between the two "
            "neighbouring high-Γ states that bracket its φ, else the closest one). " + LEGEND +
            "</p>" + comparison_table(key_test(states, m), "low-Γ state") + pairs)


def capped_note(states, stat):
    capped = [(s["gamma"], stat[s["run_id"]].capped) for s in states
              if stat.get(s["run_id"], UNCHECKED).capped]
    if not capped:
        return ""
    listed = ", ".join(f"Γ = {g}: {n}" for g, n in capped)
    return ("<p class=\"warn\"><strong>Relaxation capped:</strong> " + html.escape(listed) +
            " of the kept snapshots stopped at tapsim's <code>max_relax</code> with some grains "
            "still moving faster than <code>v_tol</code> (<code>snapshots.flags &amp; 1</code>). "
            "They are included in the means above; query them to judge (a few grains rolling "
            "freely in a cavity leave the load-bearing network unchanged).</p>")


def stationarity_note(states, stat):
    bad = [(s["gamma"], stat[s["run_id"]].status) for s in states
           if s["run_id"] in stat and stat[s["run_id"]].status != "steady"]
    if not bad:
        return "<p>Every tapped state passes the stationarity check (table below).</p>"
    listed = ", ".join(f"Γ = {g} ({st})" for g, st in bad)
    return ("<p class=\"warn\"><strong>Not steady:</strong> " + html.escape(listed) + ". "
            "<em>frozen</em>: φ moved by less than 0.001 over the kept taps, the taps are too "
            "weak to rearrange the packing, so its φ is that of its start packing (the anneal's "
            "end), not of a steady state of that Γ (contacts may still open and close: compare "
            "the polygon counts); <em>drifting</em>: the first and second half "
            "of the kept taps differ by more than their 95% CIs. Conclusions from these states "
            "(the minimum, the pairs) are about the protocol, not the steady states.</p>")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--preset", "--db", "--data", "--figures", "-o"):
        p.add_argument(name, required=True)
    p.add_argument("--discard", type=int, required=True)
    args = p.parse_args()

    tapped = read_csv(os.path.join(args.data, "tapped.csv"))
    compressed = read_csv(os.path.join(args.data, "compressed.csv"))
    runs = read_csv(os.path.join(args.data, "runs.csv"))
    m = phi_minimum(tapped)
    stat = stationarity(args.db, tapped, args.discard)
    times = run_times(args.db, [int(r["run_id"]) for r in runs if r["run_id"]])

    print(f"{args.preset}: phi per Gamma (taps after the first {args.discard}; mean ± 95% CI)")
    for s in tapped:
        mark = "  <- minimum" if m is not None and s is tapped[m] else ""
        c = stat.get(s["run_id"], UNCHECKED)
        print(f"  Gamma {float(s['gamma']):6g}  n {int(s['n']):4d}  phi "
              f"{fmt(*value(s, 'phi'), digits=5)}  {c.status}{mark}"
              + (f"  (relaxation capped in {c.capped} kept taps)" if c.capped else ""))
    if m is None:
        print("  no interior minimum of phi in this sweep")
    for label, _, cells in equal_phi_pairs(tapped):
        shown = ", ".join(f"{n} {rel:+.1%}{'*' if sep else ''}" for n, _, _, _, _, rel, sep in cells
                          if n in ("⟨k⟩", "⟨l⟩", "D", "triangles", "hexagons"))
        print(f"  equal phi, {label}: {shown}  (* = 95% CIs separate)")

    run_rows = "".join(
        f"<tr><td>{r['role']}</td><td>{r['stage'] if r['role'] == 'anneal' else ''}</td>"
        f"<td>{r['run_id']}</td><td>{r['gamma'] if r['role'] != 'compressed' else ''}</td>"
        + (f"<td>{times[int(r['run_id'])][1]}</td><td>{times[int(r['run_id'])][0]:.0f}</td>"
           if int(r["run_id"]) in times else "<td></td><td></td>") + "</tr>"
        for r in runs if r["run_id"])
    tapped_work = [times[int(r["run_id"])] for r in runs
                   if r["role"] in ("anneal", "tapped") and int(r["run_id"]) in times]
    rate = (sum(t for _, t in tapped_work) / sum(s for s, _ in tapped_work)
            if tapped_work and sum(s for s, _ in tapped_work) > 0 else None)

    style = ("body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
             "table{border-collapse:collapse;font-size:85%;margin:1em 0}"
             "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}"
             "figure{margin:2em 0}img{max-width:100%}figcaption{font-size:90%;color:#333}"
             ".sep{background:#c8f0c8}.ovl{background:#eee}.warn{background:#fff3cd;padding:.5em}")
    parts = [
        f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>granular-networks: "
        f"{args.preset}</title><style>{style}</style></head><body>",
        f"<h1>Tapped granular packings as complex networks: preset “{args.preset}”</h1>",
        f"<p>Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC from "
        f"<code>{html.escape(os.path.abspath(args.db))}</code>. Steady state: the taps after the "
        f"first {args.discard} of each measurement run; mean ± 95% confidence interval "
        "(1.96 s/√n over the snapshots, which are correlated from tap to tap: the true "
        "uncertainty is larger).</p>",
        tap_model(args.db, [int(r["run_id"]) for r in runs
                            if r["run_id"] and r["role"] in ("anneal", "tapped")]),
        "<h2>Key test: equal φ on the two sides of the minimum</h2>", key_test_html(tapped, m),
        stationarity_note(tapped, stat), capped_note(tapped, stat),
        state_table(tapped, "Tapped states", "gamma", stat),
    ]
    if compressed:
        parts.append(state_table(compressed, "Compressed states", "state_seq"))
        con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
        for rid in sorted({s["run_id"] for s in compressed}):
            phi_j, mu = con.execute(
                "SELECT phi_j, (SELECT value FROM run_params p WHERE p.run_id = r.run_id AND "
                "p.name = 'mu') FROM runs r WHERE run_id = ?", (int(rid),)).fetchone()
            parts.append(f"<p>Compress run {rid} (μ = {mu}): jamming point φ_J = "
                         f"{phi_j if phi_j is None else f'{phi_j:.4f}'}; one snapshot per "
                         "requested φ (n = 1, so no CI).</p>")
        con.close()
    else:
        parts.append("<p>No compressed run in this sweep (compress is not built in this tree).</p>")
    parts.append("<h2>Figures</h2>")
    parts += [figure_html(args.figures, n, c) for n, c in FIGURES]
    parts.append("<h2>Runs</h2><p>The annealing chain (each stage from the last packing of the "
                 "one before), the measurement runs (each from the anneal's last packing) and "
                 "the compressed run. Wall time from the database (a resumed run counts from its "
                 "first start).</p><table><tr><th>role</th><th>stage</th><th>run</th><th>Γ</th>"
                 f"<th>taps</th><th>wall s</th></tr>{run_rows}</table>")
    if rate:
        parts.append(f"<p>Measured tapsim rate: {rate:.2f} taps per second per process.</p>")
    parts.append("</body></html>")
    with open(args.o, "w") as f:
        f.write("\n".join(parts))


if __name__ == "__main__":
    main()
