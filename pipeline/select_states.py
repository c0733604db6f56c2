#!/usr/bin/env python3
"""Splits netan summary's CSV into this sweep's tapped states (by increasing Gamma) and
compressed states (by seq), keeping only the runs of data/runs.csv (the anneal runs are not
states of the sweep). An empty CI (a state of one snapshot) becomes 0. Usage: select_states.py RUNS.csv SUMMARY.csv TAPPED.csv COMPRESSED.csv"""
import csv
import sys


def main(runs_path, summary_path, tapped_path, compressed_path):
    with open(runs_path, newline="") as f:
        roles = {row["run_id"]: row["role"] for row in csv.DictReader(f)}
    with open(summary_path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = reader.fieldnames
    tapped = sorted((r for r in rows if roles.get(r["run_id"]) == "tapped"),
                    key=lambda r: float(r["gamma"]))
    compressed = sorted((r for r in rows if roles.get(r["run_id"]) == "compressed"),
                        key=lambda r: int(r["state_seq"]))
    for row in rows:  # a state with one snapshot has no CI: plot it without an error bar
        for name in header:
            if name.endswith("_ci") and row[name] == "":
                row[name] = "0"
    for path, selected in ((tapped_path, tapped), (compressed_path, compressed)):
        with open(path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
            writer.writeheader()
            writer.writerows(selected)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
