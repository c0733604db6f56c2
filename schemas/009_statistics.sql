-- granular-networks results database: the statistics of every state in one table, computed by
-- gn::store (libs/core mean_estimate: n, mean, the paper's CI and a correlation-aware CI from the
-- integrated autocorrelation time). Applied inside one transaction on top of the previous
-- version. The state views of versions 4 and 7 are dropped here: from this version on every view
-- of states is defined in schemas/views.sql, which gn::store applies after the migrations.

DROP VIEW state_summary;
DROP VIEW state_part_summary;
DROP VIEW state_snapshots;
DROP VIEW state_runs;
DROP VIEW analysed_states;

-- One row per analysis, state, part and quantity (at x: the f*, bin centre or polygon size of a
-- quantity given per x, 0 for a quantity of the whole packing), over the state's snapshots in
-- order of run and seq (schemas/views.sql, state_values). Part 0 is the whole state, parts 1 and 2
-- its first and second half (with an odd n the second has one more), which take the whole
-- state's tau for their CIs. Every column that is undefined is NULL, never 0: var for n < 2; the
-- CIs, tau and n_eff also for a constant series (a value the protocol sets).
CREATE TABLE state_statistics (
  analysis_id INTEGER NOT NULL REFERENCES analyses (analysis_id) ON DELETE CASCADE,
  state_kind  TEXT    NOT NULL,
  state_run   INTEGER NOT NULL,
  state_seq   INTEGER NOT NULL,
  part        INTEGER NOT NULL CHECK (part IN (0, 1, 2)),
  quantity    TEXT    NOT NULL,
  x           REAL    NOT NULL,
  n           INTEGER NOT NULL CHECK (n >= 1),
  mean        REAL    NOT NULL,
  var         REAL,              -- sample variance (n - 1)
  ci_paper    REAL,              -- the paper's 95% CI: 1.96 sqrt(var / n), taps independent
  tau         REAL,              -- integrated autocorrelation time (taps), Sokal's window, >= 1/2
  n_eff       REAL,              -- n / (2 tau)
  ci          REAL,              -- 95% CI allowing for correlation: 1.96 sqrt(2 tau var / n)
  reliable    INTEGER NOT NULL CHECK (reliable IN (0, 1)),  -- ci defined, n_eff >= 40
  PRIMARY KEY (analysis_id, state_kind, state_run, state_seq, part, quantity, x)
) STRICT, WITHOUT ROWID;
