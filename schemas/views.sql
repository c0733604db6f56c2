-- granular-networks results database: what a state is and which quantities it has, defined once.
-- gn::store applies this file after the migrations (schemas/0*.sql), in the same transaction, and
-- then creates the two wide views at the end of this file from the rows of `quantities`; it
-- computes the table state_statistics (schemas/009_statistics.sql) from `state_values` whenever a
-- tool changes what a state holds (netan analyze, label, transient, merge, statistics). netan
-- summary, the pipeline's SQL, its report, the scripts and users' queries all read these.
-- A change to this file comes with a new migration (it may hold only a comment), so that every
-- database is brought to the new views when a tool opens it.
--
--   * A tapped state is one tapsim run (one Gamma). Its transient is its first `discard`
--     snapshots after the start packing: seq 1..discard are dropped, and seq 0 (the deposit, or
--     the copy of the --init-run packing) never counts. `discard` is the run's sweep_runs row
--     (netan label, netan transient), else the paper's 500; a run shorter than that has no state.
--   * An imported state is one netan import run: its frames pooled, none discarded unless netan
--     label gives it a discard.
--   * A compressed state is the k-th requested phi (seq k) of every compress run with the same
--     parameters but the seed, made by the same model (runs.model_identity): the packings of one
--     phi pooled over the seeds, never over two models.
--   * Statistics of a state's quantity, over its snapshots in order of run and seq: n, mean,
--     sample variance, the paper's 95% CI 1.96 s/sqrt(n) (ci_paper), the integrated
--     autocorrelation time tau (Sokal's automatic window), n_eff = n / (2 tau) and the 95% CI that
--     allows for the correlation of successive taps, 1.96 sqrt(2 tau) s/sqrt(n) (ci), reliable
--     when n_eff >= 40 (below that tau itself is uncertain by more than +-50%). ci decides. The
--     packings of a compressed state come from independent runs: tau = 1/2, both CIs agree.

DROP VIEW IF EXISTS state_summary;
DROP VIEW IF EXISTS state_part_summary;
DROP VIEW IF EXISTS state_parts;
DROP VIEW IF EXISTS state_values;
DROP VIEW IF EXISTS quantities;
DROP VIEW IF EXISTS state_snapshots;
DROP VIEW IF EXISTS state_runs;
DROP VIEW IF EXISTS analysed_states;

-- Every analysed snapshot with the quantities of a state summary. A snapshot without polygons
-- has no polygon_counts rows: its counts are 0 here. The hexatic order (schemas/010_order.sql)
-- is NULL where it is undefined or was not measured (analyses made before schema version 10).
CREATE VIEW analysed_states AS
  SELECT m.analysis_id, s.snapshot_id, s.run_id, r.tool, s.seq, s.gamma, s.phi, s.flags,
         m.mean_degree, m.mean_path, m.diameter, m.sigma_trace, m.mean_fn,
         coalesce(c.n3, 0) AS n3, coalesce(c.n4, 0) AS n4, coalesce(c.n5, 0) AS n5,
         coalesce(c.n6, 0) AS n6, coalesce(c.n7, 0) AS n7, coalesce(c.n8plus, 0) AS n8plus,
         m.psi6_slab, m.crystalline_slab, m.psi6_bed, m.crystalline_bed
  FROM network_metrics m
  JOIN snapshots s USING (snapshot_id)
  JOIN runs r ON r.run_id = s.run_id
  LEFT JOIN polygon_census c
    ON c.snapshot_id = m.snapshot_id AND c.analysis_id = m.analysis_id AND c.fstar = -1;

-- The state of every run: state_kind 'tapped', 'imported' or 'compressed', state_run (the run;
-- for a compressed state the lowest run_id of the runs of the same model it pools with), the
-- transient discard, the run's sweep, role and stage (netan label), its Gamma (0 unless
-- tapsim) and the identity of the model that made it.
CREATE VIEW state_runs AS
  SELECT r.run_id, r.tool,
         CASE r.tool WHEN 'tapsim' THEN 'tapped' WHEN 'import' THEN 'imported'
           ELSE 'compressed' END AS state_kind,
         CASE WHEN r.tool IN ('tapsim', 'import') THEN r.run_id
           ELSE min(r.run_id) OVER (PARTITION BY r.tool, r.model_identity,
                  replace(';' || r.params_key || ';', ';seed=' || r.seed || ';', ';')) END
           AS state_run,
         CASE r.tool WHEN 'tapsim' THEN coalesce(l.discard, 500)
           WHEN 'import' THEN coalesce(l.discard, 0) ELSE 0 END AS discard,
         l.sweep, l.role, l.stage,
         CASE r.tool WHEN 'tapsim' THEN (SELECT CAST(p.value AS REAL) FROM run_params p
                                         WHERE p.run_id = r.run_id AND p.name = 'gamma')
           ELSE 0.0 END AS run_gamma,
         r.model_identity
  FROM runs r LEFT JOIN sweep_runs l ON l.run_id = r.run_id;

-- The snapshots of every state after its transient, per analysis (state_seq: 0 for tapped and
-- imported states, the requested phi's seq for compressed ones).
CREATE VIEW state_snapshots AS
  SELECT a.analysis_id, sr.state_kind, sr.state_run,
         CASE sr.state_kind WHEN 'compressed' THEN a.seq ELSE 0 END AS state_seq,
         sr.discard, a.snapshot_id, a.run_id, a.tool, a.seq, a.gamma, a.phi, a.flags,
         a.mean_degree, a.mean_path, a.diameter, a.sigma_trace, a.mean_fn,
         a.n3, a.n4, a.n5, a.n6, a.n7, a.n8plus,
         a.psi6_slab, a.crystalline_slab, a.psi6_bed, a.crystalline_bed
  FROM analysed_states a JOIN state_runs sr ON sr.run_id = a.run_id
  WHERE a.seq > sr.discard AND a.seq > 0;

-- Every quantity of a state: its name (state_statistics.quantity, and the column stem
-- <quantity>_mean, _ci, ... of state_summary for those of the whole packing), its order, what its
-- x is (NULL: one value per packing), a short label and what it is.
CREATE VIEW quantities (quantity, position, x_kind, label, description) AS VALUES
  ('phi', 1, NULL, 'φ', 'packing fraction (tapped: slab of height H/2 at the centre of mass)'),
  ('mean_degree', 2, NULL, '⟨k⟩', 'mean degree of the contact network, 2E/N'),
  ('mean_path', 3, NULL, '⟨l⟩', 'mean shortest-path length of the contact network'),
  ('diameter', 4, NULL, 'D', 'diameter of the contact network'),
  ('n3', 5, NULL, 'triangles', 'polygons with 3 sides, full contact network'),
  ('n4', 6, NULL, 'squares', 'polygons with 4 sides'),
  ('n5', 7, NULL, 'pentagons', 'polygons with 5 sides'),
  ('n6', 8, NULL, 'hexagons', 'polygons with 6 sides'),
  ('n7', 9, NULL, 'heptagons', 'polygons with 7 sides'),
  ('n8plus', 10, NULL, '8+ polygons', 'polygons with 8 or more sides'),
  ('sigma_trace', 11, NULL, 'Tr Σ', 'trace of the force moment tensor, force region'),
  ('psi6_slab', 12, NULL, 'ψ6 (φ slab)',
   'mean local hexatic order psi6 of the grains of the phi slab (neighbours: centres closer than '
   || '1.2 (r_i + r_j)); tapped: the slab phi is measured in, compressed: the whole box'),
  ('crystalline_slab', 13, NULL, 'crystalline (φ slab)',
   'fraction of the phi slab''s grains in a crystal: 6 neighbours and psi6 > 0.8'),
  ('psi6_bed', 14, NULL, 'ψ6 (bed)', 'mean local hexatic order psi6 of every grain'),
  ('crystalline_bed', 15, NULL, 'crystalline (bed)',
   'fraction of all grains in a crystal: 6 neighbours and psi6 > 0.8'),
  ('fn_giant', 16, 'fstar', 'giant component',
   'force network F_n > f*<F_n>: largest cluster / grains of the force region at f* = 0'),
  ('fn_mean_path', 17, 'fstar', '⟨l⟩', 'force network: mean shortest-path length'),
  ('fn_n3', 18, 'fstar', 'triangles', 'force network: polygons with 3 sides'),
  ('fn_n4', 19, 'fstar', 'squares', 'force network: polygons with 4 sides'),
  ('fn_n5', 20, 'fstar', 'pentagons', 'force network: polygons with 5 sides'),
  ('fn_n6', 21, 'fstar', 'hexagons', 'force network: polygons with 6 sides'),
  ('fn_n7', 22, 'fstar', 'heptagons', 'force network: polygons with 7 sides'),
  ('pfn', 23, 'bin_centre', 'P(f_n)',
   'density of f_n = F_n/<F_n> in the force region (a bin a packing lacks counts as 0)'),
  ('polygon_fn', 24, 'sides', 'polygon F_n',
   'mean F_n on a polygon''s contacts / <F_n>, over the packings that have such polygons');

-- The long form: one row per state, quantity, x and snapshot (in state_snapshots), the one
-- definition of each quantity's per-packing value. A NULL value (a giant component of a force
-- region without grains; the order of an analysis made before schema version 10) does not count:
-- a state without any value of a quantity has no statistics of it, and NULL in state_summary.
CREATE VIEW state_values AS
  WITH fn AS (
    SELECT sd.analysis_id, sd.state_kind, sd.state_run, sd.state_seq, sd.run_id, sd.seq,
           f.fstar, 1.0 * f.giant_size / nullif(f0.n_nodes, 0) AS giant, f.mean_path,
           coalesce(c.n3, 0) AS n3, coalesce(c.n4, 0) AS n4, coalesce(c.n5, 0) AS n5,
           coalesce(c.n6, 0) AS n6, coalesce(c.n7, 0) AS n7
    FROM state_snapshots sd
    JOIN force_networks f ON f.snapshot_id = sd.snapshot_id AND f.analysis_id = sd.analysis_id
    JOIN force_networks f0
      ON f0.snapshot_id = f.snapshot_id AND f0.analysis_id = f.analysis_id AND f0.fstar = 0
    LEFT JOIN polygon_census c
      ON c.snapshot_id = f.snapshot_id AND c.analysis_id = f.analysis_id AND c.fstar = f.fstar),
  bins AS (
    SELECT DISTINCT analysis_id, bin, (lo + hi) / 2 AS centre FROM force_histograms)
  SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'phi' AS quantity,
         0.0 AS x, phi AS value FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'mean_degree', 0.0,
                   mean_degree FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'mean_path', 0.0,
                   mean_path FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'diameter', 0.0,
                   diameter FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n3', 0.0, n3
            FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n4', 0.0, n4
            FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n5', 0.0, n5
            FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n6', 0.0, n6
            FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n7', 0.0, n7
            FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'n8plus', 0.0,
                   n8plus FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'sigma_trace', 0.0,
                   sigma_trace FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'psi6_slab', 0.0,
                   psi6_slab FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'crystalline_slab',
                   0.0, crystalline_slab FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'psi6_bed', 0.0,
                   psi6_bed FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'crystalline_bed',
                   0.0, crystalline_bed FROM state_snapshots
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_giant', fstar,
                   giant FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_mean_path',
                   fstar, mean_path FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_n3', fstar, n3
            FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_n4', fstar, n4
            FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_n5', fstar, n5
            FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_n6', fstar, n6
            FROM fn
  UNION ALL SELECT analysis_id, state_kind, state_run, state_seq, run_id, seq, 'fn_n7', fstar, n7
            FROM fn
  UNION ALL SELECT sd.analysis_id, sd.state_kind, sd.state_run, sd.state_seq, sd.run_id, sd.seq,
                   'pfn', b.centre, coalesce(h.density, 0.0)
            FROM state_snapshots sd JOIN bins b ON b.analysis_id = sd.analysis_id
            LEFT JOIN force_histograms h ON h.snapshot_id = sd.snapshot_id
              AND h.analysis_id = sd.analysis_id AND h.bin = b.bin
  UNION ALL SELECT sd.analysis_id, sd.state_kind, sd.state_run, sd.state_seq, sd.run_id, sd.seq,
                   'polygon_fn', p.sides, p.mean_fn / sd.mean_fn
            FROM state_snapshots sd
            JOIN polygon_counts p ON p.snapshot_id = sd.snapshot_id
              AND p.analysis_id = sd.analysis_id AND p.fstar = 0
            WHERE sd.mean_fn > 0;

-- What a state is besides its statistics, for the whole state (part 0) and its two halves
-- (parts 1, 2: the first and second half of its snapshots in order of run and seq, with an odd
-- n the second has one more; the stationarity check): discard, gamma (the tap intensity of a
-- tapped state, 0 for compressed), n, runs (how many it pools), the seq range, n_capped
-- (snapshots whose relaxation stopped at max_relax, flags bit 0) and the range of phi.
CREATE VIEW state_parts AS
  WITH ranked AS (
    SELECT *, row_number() OVER (PARTITION BY analysis_id, state_kind, state_run, state_seq
                                 ORDER BY run_id, seq) AS pos,
           count(*) OVER (PARTITION BY analysis_id, state_kind, state_run, state_seq) AS size
    FROM state_snapshots),
  parts AS (
    SELECT *, 0 AS part FROM ranked
    UNION ALL
    SELECT *, CASE WHEN pos <= size / 2 THEN 1 ELSE 2 END FROM ranked)
  SELECT analysis_id, state_kind, state_run, state_seq, part, max(discard) AS discard,
         max(gamma) AS gamma, count(*) AS n, count(DISTINCT run_id) AS runs,
         min(seq) AS first_seq, max(seq) AS last_seq, total(flags & 1) AS n_capped,
         min(phi) AS phi_min, max(phi) AS phi_max
  FROM parts GROUP BY analysis_id, state_kind, state_run, state_seq, part;

-- Created by gn::store after this file, from the quantities with x_kind NULL:
--   state_part_summary: state_parts with, for each such quantity q, the columns q_mean, q_var,
--     q_ci (correlation-aware), q_ci_paper, q_tau, q_n_eff and q_reliable of state_statistics;
--   state_summary: its part 0, with the sweep, role and stage of the state's run (a compressed
--     state: of the lowest run id it pools), so that
--       SELECT * FROM state_summary WHERE sweep = 'quick' AND role = 'measurement'
--     is the measurement states of sweep quick.
