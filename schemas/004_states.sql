-- granular-networks results database, schema version 4: states and their statistics, defined
-- once here and read by netan summary, the pipeline's SQL and report, and users' queries.
-- Applied by gn::store on top of version 3 inside one transaction (3 -> 4).
--
--   * A tapped state is one tapsim run (one Gamma). Its transient is its first `discard`
--     snapshots after the start packing: seq 1..discard are dropped, and seq 0 (the deposit, or
--     the copy of the --init-run packing) never counts. `discard` is the run's row of
--     `transients`, else the paper's 500 (a run shorter than its transient has no state).
--   * A compressed state is the k-th requested phi (seq k) of every compress run with the same
--     parameters but the seed: the packings of one phi pooled over the seeds.
--   * Statistics over the state's snapshots: n, mean, sample variance var (two-pass: each value
--     minus the state's mean, then squared; NULL for n = 1) and the 95% confidence interval
--     ci = 1.96 sqrt(var / n). Successive taps are correlated, so the true uncertainty of a
--     tapped state's mean is larger than this ci.
-- sqrt() is one of SQLite's math functions (built into Debian's SQLite since 3.35).

DROP VIEW state_summary;
DROP VIEW analysed_states;

-- The transient of a tapsim run (netan transient writes it): seq <= discard is not steady.
CREATE TABLE transients (
  run_id  INTEGER PRIMARY KEY REFERENCES runs (run_id) ON DELETE CASCADE,
  discard INTEGER NOT NULL CHECK (discard >= 0)
) STRICT;

-- Every analysed snapshot with the quantities of a state summary. A snapshot without polygons
-- has no polygon_counts rows: its counts are 0 here.
CREATE VIEW analysed_states AS
  SELECT m.analysis_id, s.snapshot_id, s.run_id, r.tool, s.seq, s.gamma, s.phi, s.flags,
         m.mean_degree, m.mean_path, m.diameter, m.sigma_trace, m.mean_fn,
         coalesce(c.n3, 0) AS n3, coalesce(c.n4, 0) AS n4, coalesce(c.n5, 0) AS n5,
         coalesce(c.n6, 0) AS n6, coalesce(c.n7, 0) AS n7, coalesce(c.n8plus, 0) AS n8plus
  FROM network_metrics m
  JOIN snapshots s USING (snapshot_id)
  JOIN runs r ON r.run_id = s.run_id
  LEFT JOIN polygon_census c
    ON c.snapshot_id = m.snapshot_id AND c.analysis_id = m.analysis_id AND c.fstar = -1;

-- The state of every run: state_kind 'tapped' (state_run = the run, state_seq = 0 for every
-- snapshot) or 'compressed' (state_run = the lowest run_id of the runs it pools with, state_seq
-- = the snapshot's seq), and the run's transient.
CREATE VIEW state_runs AS
  SELECT r.run_id, r.tool,
         CASE r.tool WHEN 'tapsim' THEN 'tapped' ELSE 'compressed' END AS state_kind,
         CASE r.tool WHEN 'tapsim' THEN r.run_id
           ELSE min(r.run_id) OVER (PARTITION BY r.tool,
                  replace(';' || r.params_key || ';', ';seed=' || r.seed || ';', ';')) END
           AS state_run,
         CASE r.tool WHEN 'tapsim' THEN coalesce(t.discard, 500) ELSE 0 END AS discard
  FROM runs r LEFT JOIN transients t ON t.run_id = r.run_id;

-- The snapshots of every state (after its transient), per analysis.
CREATE VIEW state_snapshots AS
  SELECT a.analysis_id, sr.state_kind, sr.state_run,
         CASE sr.state_kind WHEN 'compressed' THEN a.seq ELSE 0 END AS state_seq,
         sr.discard, a.snapshot_id, a.run_id, a.tool, a.seq, a.gamma, a.phi, a.flags,
         a.mean_degree, a.mean_path, a.diameter, a.sigma_trace, a.mean_fn,
         a.n3, a.n4, a.n5, a.n6, a.n7, a.n8plus
  FROM analysed_states a JOIN state_runs sr ON sr.run_id = a.run_id
  WHERE a.seq > sr.discard AND a.seq > 0;

-- The statistics of every state (part 0) and of the first and second half of its snapshots
-- (parts 1 and 2, in order of run and seq; with an odd n the second half has one more), for the
-- stationarity check. gamma: the tap intensity of a tapped state (0 for compressed); runs: how
-- many runs a state pools; n_capped: snapshots whose relaxation stopped at max_relax (flags bit
-- 0); phi_min, phi_max: the range of phi.
CREATE VIEW state_part_summary AS
  WITH ranked AS (
    SELECT *, row_number() OVER (PARTITION BY analysis_id, state_kind, state_run, state_seq
                                 ORDER BY run_id, seq) AS pos,
           count(*) OVER (PARTITION BY analysis_id, state_kind, state_run, state_seq) AS size
    FROM state_snapshots),
  parts AS (
    SELECT *, 0 AS part FROM ranked
    UNION ALL
    SELECT *, CASE WHEN pos <= size / 2 THEN 1 ELSE 2 END FROM ranked),
  centred AS (
    SELECT *,
           avg(phi) OVER w AS phi_m, avg(mean_degree) OVER w AS mean_degree_m,
           avg(mean_path) OVER w AS mean_path_m, avg(diameter) OVER w AS diameter_m,
           avg(n3) OVER w AS n3_m, avg(n4) OVER w AS n4_m, avg(n5) OVER w AS n5_m,
           avg(n6) OVER w AS n6_m, avg(n7) OVER w AS n7_m, avg(n8plus) OVER w AS n8plus_m,
           avg(sigma_trace) OVER w AS sigma_trace_m
    FROM parts
    WINDOW w AS (PARTITION BY analysis_id, state_kind, state_run, state_seq, part)),
  moments AS (
    SELECT analysis_id, state_kind, state_run, state_seq, part, max(discard) AS discard,
           max(gamma) AS gamma, count(*) AS n, count(DISTINCT run_id) AS runs,
           min(seq) AS first_seq, max(seq) AS last_seq, total(flags & 1) AS n_capped,
           min(phi) AS phi_min, max(phi) AS phi_max,
           avg(phi) AS phi_mean,
           total((phi - phi_m) * (phi - phi_m)) / (count(*) - 1) AS phi_var,
           avg(mean_degree) AS mean_degree_mean,
           total((mean_degree - mean_degree_m) * (mean_degree - mean_degree_m)) / (count(*) - 1)
             AS mean_degree_var,
           avg(mean_path) AS mean_path_mean,
           total((mean_path - mean_path_m) * (mean_path - mean_path_m)) / (count(*) - 1)
             AS mean_path_var,
           avg(diameter) AS diameter_mean,
           total((diameter - diameter_m) * (diameter - diameter_m)) / (count(*) - 1)
             AS diameter_var,
           avg(n3) AS n3_mean, total((n3 - n3_m) * (n3 - n3_m)) / (count(*) - 1) AS n3_var,
           avg(n4) AS n4_mean, total((n4 - n4_m) * (n4 - n4_m)) / (count(*) - 1) AS n4_var,
           avg(n5) AS n5_mean, total((n5 - n5_m) * (n5 - n5_m)) / (count(*) - 1) AS n5_var,
           avg(n6) AS n6_mean, total((n6 - n6_m) * (n6 - n6_m)) / (count(*) - 1) AS n6_var,
           avg(n7) AS n7_mean, total((n7 - n7_m) * (n7 - n7_m)) / (count(*) - 1) AS n7_var,
           avg(n8plus) AS n8plus_mean,
           total((n8plus - n8plus_m) * (n8plus - n8plus_m)) / (count(*) - 1) AS n8plus_var,
           avg(sigma_trace) AS sigma_trace_mean,
           total((sigma_trace - sigma_trace_m) * (sigma_trace - sigma_trace_m)) / (count(*) - 1)
             AS sigma_trace_var
    FROM centred
    GROUP BY analysis_id, state_kind, state_run, state_seq, part)
  SELECT *,
         1.96 * sqrt(phi_var / n) AS phi_ci,
         1.96 * sqrt(mean_degree_var / n) AS mean_degree_ci,
         1.96 * sqrt(mean_path_var / n) AS mean_path_ci,
         1.96 * sqrt(diameter_var / n) AS diameter_ci,
         1.96 * sqrt(n3_var / n) AS n3_ci, 1.96 * sqrt(n4_var / n) AS n4_ci,
         1.96 * sqrt(n5_var / n) AS n5_ci, 1.96 * sqrt(n6_var / n) AS n6_ci,
         1.96 * sqrt(n7_var / n) AS n7_ci, 1.96 * sqrt(n8plus_var / n) AS n8plus_ci,
         1.96 * sqrt(sigma_trace_var / n) AS sigma_trace_ci
  FROM moments;

-- One row per state and analysis: n, mean, var and ci of phi, <k> (mean_degree), <l>
-- (mean_path), D (diameter), the polygon counts n3..n7, n8plus of the full contact network and
-- the trace of Sigma (force region); with its transient, runs, seq range, n_capped and phi range.
CREATE VIEW state_summary AS
  SELECT * FROM state_part_summary WHERE part = 0;
