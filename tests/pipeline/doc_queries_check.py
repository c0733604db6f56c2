#!/usr/bin/env python3
"""Runs every documented query on a database and checks that each succeeds and returns rows.

A documented query is a command `sqlite3 "$db" "..."` (the SQL in double quotes, possibly over
several lines) inside a ```sh block of a Markdown file; it may use the shell variables db and
sweep, which are set here to the database and sweep under test (the documents set them to the
quick preset's). Standard library only.

Usage: doc_queries_check.py DB SWEEP FILE.md...   (exit 1 and one line per failure otherwise)
"""
import os
import subprocess
import sys

START = 'sqlite3 "$db" "'


def queries(text):
    """The documented queries of one Markdown text, in order: (line number, command)."""
    found, in_sh, current, first = [], False, None, 0
    for number, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if current is None and stripped.startswith("```"):
            in_sh = not in_sh and stripped[3:].strip() in ("sh", "bash")
            continue
        if not in_sh:
            continue
        if current is None and stripped.startswith(START):
            current, first = [], number
        if current is not None:
            current.append(line)
            command = "\n".join(current)
            if command.count('"') % 2 == 0:  # "$db", the opening and the closing quote
                found.append((first, command))
                current = None
    if current is not None:
        found.append((first, "\n".join(current)))  # unterminated: bash will refuse it
    return found


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    db, sweep, files = argv[1], argv[2], argv[3:]
    env = dict(os.environ, db=db, sweep=sweep)
    failures, total = [], 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            found = queries(f.read())
        total += len(found)
        for number, command in found:
            r = subprocess.run(["bash", "-c", command], env=env, capture_output=True, text=True)
            where = f"{path}:{number}"
            if r.returncode != 0 or r.stderr:
                failures.append(f"{where}: exit {r.returncode}: {r.stderr.strip()}")
            elif not r.stdout.strip():
                failures.append(f"{where}: no rows")
        print(f"{path}: {len(found)} queries")
    if total == 0:
        failures.append("no documented query found in " + ", ".join(files))
    for line in failures:
        print(f"doc_queries_check: FAIL: {line}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
