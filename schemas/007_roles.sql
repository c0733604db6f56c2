-- granular-networks results database: the role of every run in its sweep (netan label writes
-- it), so that SQL selects "the measurement runs of sweep S" from the database alone.
-- Applied by gn::store inside one transaction on top of the previous version. Self-contained:
-- it assumes only the objects of schemas/004_states.sql (the `transients` table and the views
-- state_runs and state_summary) and the tables runs and run_params; it folds `transients` into
-- `sweep_runs`, so a run's transient has one definition, and redefines those two views.
--
--   * sweep: the name of the sweep (the pipeline: the preset, or its SWEEP variable).
--   * role: 'anneal' (a stage of the annealing chain; stage = its order, 1 first),
--     'measurement' (a tapsim run whose state is measured) or 'reference' (a compress run).
--   * discard: the transient of a tapsim run, its first `discard` taps (NULL: the paper's 500).
-- A run belongs to at most one sweep; labelling it again replaces its sweep, role and stage.
-- A row with a NULL sweep and role holds only a transient (netan transient, or a database of
-- version 4 migrated here).

DROP VIEW state_summary;
DROP VIEW state_runs;

CREATE TABLE sweep_runs (
  run_id  INTEGER PRIMARY KEY REFERENCES runs (run_id) ON DELETE CASCADE,
  sweep   TEXT CHECK (sweep <> ''),
  role    TEXT CHECK (role IN ('anneal', 'measurement', 'reference')),
  stage   INTEGER CHECK (stage >= 1),
  discard INTEGER CHECK (discard >= 0),
  CHECK ((sweep IS NULL) = (role IS NULL)),
  CHECK ((role IS 'anneal') = (stage IS NOT NULL))
) STRICT;
CREATE INDEX sweep_runs_by_sweep ON sweep_runs (sweep, role, stage);

INSERT INTO sweep_runs (run_id, discard) SELECT run_id, discard FROM transients;
DROP TABLE transients;

-- The state of every run (as in version 4: state_kind, state_run, the transient discard, the
-- paper's 500 for an unlabelled tapsim run), with the run's sweep, role, stage and Gamma. An
-- imported run (netan import, schema 6) is one state of kind 'imported', like a tapped run: its
-- snapshots (frames) pooled, none discarded unless netan label gives it a discard.
CREATE VIEW state_runs AS
  SELECT r.run_id, r.tool,
         CASE r.tool WHEN 'tapsim' THEN 'tapped' WHEN 'import' THEN 'imported'
           ELSE 'compressed' END AS state_kind,
         CASE WHEN r.tool IN ('tapsim', 'import') THEN r.run_id
           ELSE min(r.run_id) OVER (PARTITION BY r.tool,
                  replace(';' || r.params_key || ';', ';seed=' || r.seed || ';', ';')) END
           AS state_run,
         CASE r.tool WHEN 'tapsim' THEN coalesce(l.discard, 500)
           WHEN 'import' THEN coalesce(l.discard, 0) ELSE 0 END AS discard,
         l.sweep, l.role, l.stage,
         CASE r.tool WHEN 'tapsim' THEN (SELECT CAST(p.value AS REAL) FROM run_params p
                                         WHERE p.run_id = r.run_id AND p.name = 'gamma')
           ELSE 0.0 END AS run_gamma
  FROM runs r LEFT JOIN sweep_runs l ON l.run_id = r.run_id;

-- One row per state and analysis (as in version 4), with the sweep and role of its state_run
-- (a compressed state: of the lowest run id it pools), so that
--   SELECT * FROM state_summary WHERE sweep = 'quick' AND role = 'measurement'
-- is the measurement states of sweep quick.
CREATE VIEW state_summary AS
  SELECT p.*, l.sweep, l.role, l.stage
  FROM state_part_summary p LEFT JOIN sweep_runs l ON l.run_id = p.state_run
  WHERE p.part = 0;
