#!/usr/bin/env python3
"""Tests of docs_check.py: a made-up page with one dead reference of every kind reports each,
at its line; a page of live references of the same kinds (and the outputs, patterns and
placeholders that look like dead ones) reports none; and a target renamed in a scratch copy of
the pipeline's Makefiles fails a page that names it. Standard library only."""
import dataclasses
import os
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import docs_check  # noqa: E402

DEAD = """\
# A page

```sh
make -C pipeline quik
cmake --build build --target pipeline-quick
build/apps/tapsim/tapsim --db x.db --gama 4 --taps 10
netan summary --db x.db --discard 5 --csv
netan sumary --db x.db
```

The deposit is in `libs/dem/src/deposit_old.cpp`; see [the model](docs/nothere.md), the
[time](docs/pipeline.md#no-such-heading), `docs/pipeline.md`, "No such heading" and
`schemas/004_sigma_sign.sql`. Prose: compress --phi-step 0.01. The jamming point is runs.phi_jam.

```sql
SELECT run_id, phi_mean, phi_spread FROM state_summary WHERE sweep = 'quick'
```

As {history} asked, this branch adds it.
""".replace("{history}", " ".join(("issue", "12")))  # history wording, built here

# What each dead reference of DEAD must produce: (line, a part of the message).
EXPECTED = [
    (4, "make -C pipeline quik: no such target"),
    (5, "--target pipeline-quick: no such target"),
    (6, "tapsim --gama: no such option"),
    (7, "netan summary --discard: no such option"),
    (8, "netan sumary: no such subcommand"),
    (11, "libs/dem/src/deposit_old.cpp: no such file"),
    (11, "link (docs/nothere.md): no such file"),
    (12, "no heading #no-such-heading in docs/pipeline.md"),
    (12, '"No such heading": no such heading in docs/pipeline.md'),
    (13, "schemas/004_sigma_sign.sql: no such file"),
    (13, "compress --phi-step: no such option"),
    (13, "runs.phi_jam: no such column"),
    (16, "run_id: no such column in state_summary"),
    (16, "phi_spread: no such column in state_summary"),
    (19, '"issue": speaks of how the project was made'),
    (19, '"this branch": speaks of how the project was made'),
]

LIVE = """\
# A page

```sh
make -C pipeline quick GAMMAS="2 4 8" TAPS=90   # minutes: results/quick/report.html
make -C pipeline PRESET=quick report BUILD=$PWD/build
make -C pipeline slurm PRESET=quick|paper|tiny SLURM_OPTS="--partition=cpu --time=1:00:00"
make -s -C pipeline PRESET=quick --eval 'cstamps: $$(COMPRESS_STAMP)' cstamps
cmake --build build --target gn_bench make_lammps_bed -j 2
id=$(tapsim --db sp.db --n 64 --width 5 --taps 20 -q)
build/apps/netan/netan analyze --db sp.db --run 3 --fstar 0:3:0.1 -j 2 && netan summary --csv
netan export --db sp.db --snapshot 3 --format csv|extxyz|lammps --table disks -o - | head
netan summary --db results.db [--csv | --json]
compress --db x.db --mu 0.1 --mode continuous --phi 0.82,0.85 --json | python3 -c 'print(1)'
tapsim-relax-check --db x.db --run 2
netan --identity; tapsim --version
sqlite3 "$db" "SELECT gamma, round(phi_mean, 4) AS phi, n FROM state_summary
  WHERE sweep = '$sweep' AND analysis_id = (SELECT max(analysis_id) FROM analyses)
  ORDER BY phi"
```

Files: `libs/dem/src/`, `schemas/*.sql`, `pipeline/plots/*.gp`, `docs/studies/lammps-taps/`,
`results/<preset>/figures/<file>.svg`, `build/bench/gn_bench`, `~/.local/bin`,
`results/quick/{results.db,figures/,report.html}`, `docs/studies/compressed-force-network/…`,
[the pipeline](docs/pipeline.md), [its time](docs/pipeline.md#time), `docs/pipeline.md`,
"Time", `docs/studies/tapping-protocol.md` §8. The run's φ_J is `runs.phi_j`, its sweep
`sweep_runs.sweep`, the data `tapped.csv`; netan analyses snapshots; compress --mu 0.5 is the
paper's; `netan COMMAND --help` lists a command's options.

```sql
SELECT r.run_id, r.tool, l.sweep, count(*) AS n
FROM runs r JOIN sweep_runs l ON l.run_id = r.run_id
WHERE r.status = 'finished' AND r.run_id IN (SELECT run_id FROM snapshots s WHERE s.seq > 0)
GROUP BY r.run_id ORDER BY n;
SELECT state_kind, n3_mean, n3_ci, sigma_trace_reliable,
       (SELECT model_identity FROM runs r WHERE r.run_id = state_run) AS model
FROM state_summary;
WITH t AS (SELECT * FROM runs) SELECT anything FROM t;
```
"""


class DocsCheckTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.repo = docs_check.Repository.load(ROOT)

    def problems(self, text, repo=None):
        return docs_check.check_document("README.md", text, repo or self.repo)

    def test_every_dead_reference_is_reported_at_its_line(self):
        found = self.problems(DEAD)
        for line, part in EXPECTED:
            with self.subTest(line=line, part=part):
                self.assertTrue(any(p.line == line and part in p.message for p in found),
                                f"not reported: {line}: {part}\nfound:\n" +
                                "\n".join(map(str, found)))
        self.assertEqual(len(found), len(EXPECTED), "\n".join(map(str, found)))

    def test_live_references_are_not_reported(self):
        self.assertEqual([], [str(p) for p in self.problems(LIVE)])

    def test_the_sources_give_what_the_tools_declare(self):
        self.assertIn("--init-run", self.repo.tools["tapsim"])  # visit_run_params
        self.assertIn("--identity", self.repo.tools["compress"])  # the shared options
        self.assertIn("--json", self.repo.tools["compress"])  # compress's own
        self.assertIn("--discard", self.repo.netan["label"])  # from RunRecordOptions
        self.assertNotIn("--discard", self.repo.netan["summary"])
        self.assertIn("phi_n_eff", self.repo.tables["state_part_summary"])  # generated
        self.assertIn("role", self.repo.tables["state_summary"])
        self.assertIn("database_cli_test", self.repo.cmake)  # a foreach over names
        self.assertIn("gn_store", self.repo.cmake)  # gn_add_library(store)
        self.assertIn("test-sanitize", self.repo.make)
        self.assertIn("slurm", self.repo.make)  # slurm.mk, included

    def test_a_target_renamed_in_a_scratch_copy_fails_a_page_that_names_it(self):
        page = "Run `make -C pipeline test-sanitize` for the sanitizer build.\n"
        self.assertEqual([], self.problems(page))
        with tempfile.TemporaryDirectory() as scratch:
            shutil.copytree(os.path.join(ROOT, "pipeline"), os.path.join(scratch, "pipeline"),
                            ignore=shutil.ignore_patterns("slurm", "plots", "sql"))
            makefile = os.path.join(scratch, "pipeline", "Makefile")
            with open(makefile, encoding="utf-8") as f:
                text = f.read()
            self.assertIn("\ntest-sanitize:", text)
            with open(makefile, "w", encoding="utf-8") as f:
                f.write(text.replace("\ntest-sanitize:", "\ntest-asan:"))
            repo = dataclasses.replace(self.repo, make=docs_check.make_targets(scratch))
        self.assertEqual(["README.md:1: make -C pipeline test-sanitize: no such target in "
                          "pipeline/Makefile or the files it includes"],
                         [str(p) for p in self.problems(page, repo)])

if __name__ == "__main__":
    unittest.main()
