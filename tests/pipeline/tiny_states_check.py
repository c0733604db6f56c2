#!/usr/bin/env python3
"""pipeline_tiny's check that every consumer shows the same states: per state, n, mean and both
95% CIs (the correlation-aware one with tau, n_eff and its reliability, and the paper's) in
report.html (as displayed), netan summary --csv (data/summary_all.csv) and the SQL data files
(data/tapped.csv, data/compressed.csv; the state's n in the figure data), the compressed seeds
pooled alike, every quantity measured in every state (the hexatic order included), and the
report's phi of each tapped state recomputed here from the raw snapshots (mean, the paper's CI,
and tau by Sokal's window written out again below).
Usage: tiny_states_check.py OUT_DIR DISCARD N_SEEDS   (exit 1 with one line per failure)"""
import csv
import html
import math
import os
import re
import sqlite3
import sys

failures = []
COLUMNS = ("mean", "ci", "ci_paper", "tau", "n_eff", "reliable")


def fail(msg):
    failures.append(msg)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def close(a, b):
    if a in ("", None) or b in ("", None):
        return a in ("", None) and b in ("", None)
    return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)


def shown(value, digits):
    """A number as the report displays it (report.fmt)."""
    return float(f"{float(value or 0):.{digits}g}")


def displayed(row, stem, digits):
    """What report.fmt shows for a quantity of a state's netan summary row."""
    if row[stem + "_mean"] in ("", None):
        return "—"
    mean = f"{float(row[stem + '_mean']):.{digits}g}"
    if row[stem + "_ci"] in ("", None):
        return mean if row[stem + "_ci_paper"] in ("", None) and int(row["n"]) > 1 else \
            f"{mean} ± —"
    mark = "" if float(row[stem + "_reliable"]) else "?"
    return f"{mean} ± {float(row[stem + '_ci']):.2g}{mark}"


def sokal_tau(x, c=5.0):
    """tau_int by Sokal's automatic window, floored at 1/2 (as libs/core mean_estimate)."""
    n = len(x)
    m = sum(x) / n
    d = [v - m for v in x]
    c0 = sum(v * v for v in d) / n
    tau, largest = 0.5, 0.5
    for w in range(1, n // 2 + 1):
        tau += sum(d[i] * d[i + w] for i in range(n - w)) / n / c0
        largest = max(largest, tau)
        if w >= c * tau:
            return max(tau, 0.5)
    return largest


def table_rows(page, title):
    """The cells of each row of the report's table headed `title`."""
    m = re.search(f"<h2>{title}</h2><table>(.*?)</table>", page, re.S)
    if not m:
        fail(f"report.html has no table '{title}'")
        return []
    rows = re.findall(r"<tr>(.*?)</tr>", m.group(1), re.S)[1:]
    return [[html.unescape(c) for c in re.findall(r"<td>(.*?)</td>", r, re.S)] for r in rows]


def main(out, discard, n_seeds):
    data = os.path.join(out, "data")
    con = sqlite3.connect(f"file:{os.path.join(out, 'results.db')}?mode=ro", uri=True)
    stems = [q for (q,) in con.execute("SELECT quantity FROM quantities WHERE x_kind IS NULL "
                                       "ORDER BY position")]
    netan = {(r["state_kind"], r["state_run"], r["state_seq"]): r
             for r in read(os.path.join(data, "summary_all.csv"))}
    sql = {kind: read(os.path.join(data, f"{kind}.csv")) for kind in ("tapped", "compressed")}
    # netan summary against the SQL data files, per state.
    for kind, rows in sql.items():
        for r in rows:
            key = (r["state_kind"], r["state_run"], r["state_seq"])
            if key not in netan:
                fail(f"{kind}.csv state {key} is not in netan summary")
                continue
            for col in ["n", "runs", "first_seq", "last_seq"] + [f"{s}_{x}" for s in stems
                                                                  for x in COLUMNS]:
                if not close(r[col], netan[key][col]):
                    fail(f"state {key} {col}: {kind}.csv {r[col]}, netan {netan[key][col]}")
    # A fresh analysis measures every quantity of every state: none is missing (NULL).
    for key, row in netan.items():
        for stem in stems:
            if row[stem + "_mean"] in ("", None):
                fail(f"state {key}: no {stem}_mean in netan summary")
    # Pooling: each compressed state pools one packing per seed, in every consumer.
    for r in sql["compressed"]:
        if (int(r["n"]), int(r["runs"])) != (n_seeds, n_seeds):
            fail(f"compressed state {r['state_seq']}: n {r['n']} from {r['runs']} runs, want "
                 f"{n_seeds} seeds")
    by_role_k = {(r["role"], r["k"]): r for kind in sql for r in sql[kind]}
    for name in ("force_histograms", "force_networks"):
        for r in read(os.path.join(data, f"{name}.csv")):
            if name == "force_networks" and r["q"] != "l":
                continue
            # Both CIs in every figure data file, the correlation-aware one never narrower.
            if r["ci"] not in ("", None) and float(r["ci"]) < float(r["ci_paper"]) * (1 - 1e-12):
                fail(f"{name}.csv {r['role']} {r['k']} x {r['x']}: ci {r['ci']} < paper's "
                     f"{r['ci_paper']}")
            if r["n"] != by_role_k[(r["role"], r["k"])]["n"]:
                fail(f"{name}.csv {r['role']} {r['k']}: n {r['n']}, the state has "
                     f"{by_role_k[(r['role'], r['k'])]['n']}")
    # The report's tables, as displayed, against netan summary.
    with open(os.path.join(out, "report.html")) as f:
        page = f.read()
    for title, kind, key_col in (("Tapped states", "tapped", "gamma"),
                                 ("Compressed states", "compressed", "state_seq")):
        cells = table_rows(page, title)
        if len(cells) != len(sql[kind]):
            fail(f"report.html '{title}' has {len(cells)} rows for {len(sql[kind])} states")
        for row, r in zip(cells, sql[kind]):
            s = netan[(r["state_kind"], r["state_run"], r["state_seq"])]
            if float(row[0]) != float(s[key_col]) or int(row[1]) != int(s["n"]):
                fail(f"report.html '{title}' row {row[:2]}: want {s[key_col]}, n {s['n']}")
            # Columns: key, n, phi, phi's paper CI, phi's n_eff, then the other quantities, each
            # "mean ± ci<br><small>paper ± ci_paper</small>".
            paper = "—" if s["phi_ci_paper"] in ("", None) else f"{float(s['phi_ci_paper']):.2g}"
            n_eff = "—" if s["phi_n_eff"] in ("", None) else f"{float(s['phi_n_eff']):.0f}"
            if row[2:5] != [displayed(s, "phi", 5), paper, n_eff]:
                fail(f"report.html '{title}' {row[0]} phi: {row[2:5]}, netan "
                     f"{[displayed(s, 'phi', 5), paper, n_eff]}")
            for stem, cell in zip(stems[1:], row[5:]):
                paper = ("—" if s[stem + "_ci_paper"] in ("", None)
                         else f"{float(s[stem + '_ci_paper']):.2g}")
                want = f"{displayed(s, stem, 4)}<br><small>paper ± {paper}</small>"
                if cell != want:
                    fail(f"report.html '{title}' {row[0]} {stem}: {cell}, netan {want}")
    # phi of each tapped state from the raw snapshots, by hand: seq > DISCARD, in tap order.
    for row, r in zip(table_rows(page, "Tapped states"), sql["tapped"]):
        phis = [p for (p,) in con.execute("SELECT phi FROM snapshots WHERE run_id = ? AND seq > ? "
                                          "ORDER BY seq", (int(r["state_run"]), discard))]
        n = len(phis)
        mean = sum(phis) / n
        paper = 1.96 * math.sqrt(sum((p - mean) ** 2 for p in phis) / (n - 1) / n)
        ci = paper * math.sqrt(2 * sokal_tau(phis))
        mark = "?" if n / (2 * sokal_tau(phis)) < 40 else ""
        if row[2:4] != [f"{mean:.5g} ± {ci:.2g}{mark}", f"{paper:.2g}"] or int(row[1]) != n:
            fail(f"report.html Gamma {row[0]}: phi {row[2:4]} (n {row[1]}), from the snapshots "
                 f"{mean:.5g} ± {ci:.2g}{mark}, paper {paper:.2g} (n {n})")
    con.close()
    for msg in failures:
        print(f"tiny_states_check: {msg}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3])))
