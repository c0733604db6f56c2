-- granular-networks results database, schema version 2: network analyses (netan analyze).
-- Applied by gn::store on top of version 1 inside one transaction (user_version 1 -> 2).
-- Definitions (docs/network.md has the details):
--   * Nodes are all grains of a region (rattlers included); edges are grain-grain contacts.
--     Wall contacts are never edges: they count neither in degrees nor in <F_n>, but they do
--     enter the force moment tensor (their contact point is stored).
--   * A region keeps the grains whose centres lie in it and the contacts between two of them.
--     Contact metrics (topology, the paper's section 3) are taken over the analysis' contact
--     region, force metrics (force networks, P(f_n), Sigma, <F_n>) over its force region.
--   * <l> (mean_path) = sum_dist / n_pairs over connected unordered pairs of distinct nodes,
--     pooled over components; diameter = the largest such distance (in edges); both 0 with no pair.
--   * f* is a strict threshold relative to <F_n> of the force region's full contact network:
--     the force network at f* keeps the contacts with F_n > f* <F_n>, and the grains with at
--     least one kept contact.
--   * Polygons: bounded faces of the straight-line embedding after bridge removal (size = edges
--     of the boundary walk); Euler's relation is checked for every analysed graph.

-- One set of analysis parameters. params is the canonical key written by netan analyze:
-- 'bin_width=W;contact_region=R;force_region=R;fstar=v1,v2,...' with doubles in shortest
-- round-trip form and regions as 'whole', 'phi-slab', 'force-slab' or 'y0:y1'. Two invocations
-- with the same key are the same analysis (re-running is a no-op); a new key is a new analysis.
CREATE TABLE analyses (
  analysis_id  INTEGER PRIMARY KEY,
  params       TEXT    NOT NULL UNIQUE,
  created_at   TEXT    NOT NULL,   -- UTC, ISO 8601
  code_version TEXT    NOT NULL    -- of the netan that created the analysis
) STRICT;

-- One row per analysed snapshot. The presence of this row marks the snapshot as analysed: it
-- is written in the same transaction as the snapshot's other metric rows.
CREATE TABLE network_metrics (
  snapshot_id  INTEGER NOT NULL REFERENCES snapshots (snapshot_id) ON DELETE CASCADE,
  analysis_id  INTEGER NOT NULL REFERENCES analyses (analysis_id) ON DELETE CASCADE,
  -- contact network of the contact region
  n_nodes      INTEGER NOT NULL,   -- grains in the region
  n_edges      INTEGER NOT NULL,   -- grain-grain contacts between them
  mean_degree  REAL    NOT NULL,   -- <k> = 2 n_edges / n_nodes
  n_components INTEGER NOT NULL,   -- isolated grains count as components
  giant_size   INTEGER NOT NULL,   -- nodes of the largest component
  sum_dist     INTEGER NOT NULL,   -- exact sum of distances over connected unordered pairs
  n_pairs      INTEGER NOT NULL,   -- number of connected unordered pairs
  mean_path    REAL    NOT NULL,   -- <l> = sum_dist / n_pairs (0 if n_pairs = 0)
  diameter     INTEGER NOT NULL,   -- D
  -- force region
  mean_fn      REAL    NOT NULL,   -- <F_n> over its grain-grain contacts (force units m g)
  -- Force moment tensor Sigma_ab = sum over grains g of the region, over the contacts c of g
  -- (walls included), of r_a F_b with r from the centre of g to the contact point and F the
  -- force on g. Repulsive contacts give a negative trace under compression. (Negated from
  -- version 4 on, 004_sigma_sign.sql: compression positive.)
  sigma_xx     REAL    NOT NULL,
  sigma_xy     REAL    NOT NULL,
  sigma_yx     REAL    NOT NULL,
  sigma_yy     REAL    NOT NULL,
  sigma_trace  REAL    NOT NULL,   -- sigma_xx + sigma_yy
  PRIMARY KEY (snapshot_id, analysis_id)
) STRICT, WITHOUT ROWID;
CREATE INDEX network_metrics_by_analysis ON network_metrics (analysis_id, snapshot_id);

-- Polygon census by exact size (only sizes with count > 0 are stored; the paper's class 8+ is
-- sum(count) over sides >= 8). fstar = -1 is the sentinel for the full contact network of the
-- contact region; fstar >= 0 is the force network at that threshold (force region). Sentinel
-- rather than NULL so that fstar can be part of the primary key.
-- mean_fn: mean over the polygons of this size of their mean F_n (each: mean over its edges).
CREATE TABLE polygon_counts (
  snapshot_id INTEGER NOT NULL,
  analysis_id INTEGER NOT NULL,
  fstar       REAL    NOT NULL CHECK (fstar = -1 OR fstar >= 0),
  sides       INTEGER NOT NULL CHECK (sides >= 3),
  count       INTEGER NOT NULL CHECK (count > 0),
  mean_fn     REAL    NOT NULL,
  PRIMARY KEY (snapshot_id, analysis_id, fstar, sides),
  FOREIGN KEY (snapshot_id, analysis_id)
    REFERENCES network_metrics (snapshot_id, analysis_id) ON DELETE CASCADE
) STRICT, WITHOUT ROWID;

-- Force network at each f* of the analysis' grid, in the force region.
CREATE TABLE force_networks (
  snapshot_id INTEGER NOT NULL,
  analysis_id INTEGER NOT NULL,
  fstar       REAL    NOT NULL CHECK (fstar >= 0),
  threshold   REAL    NOT NULL,   -- f* <F_n>
  n_edges     INTEGER NOT NULL,   -- contacts with F_n > threshold
  n_nodes     INTEGER NOT NULL,   -- grains with at least one kept contact
  giant_size  INTEGER NOT NULL,   -- nodes of the largest cluster (0 if no contact is kept)
  n_clusters  INTEGER NOT NULL,   -- connected components with >= 2 nodes
  sum_dist    INTEGER NOT NULL,
  n_pairs     INTEGER NOT NULL,
  mean_path   REAL    NOT NULL,
  diameter    INTEGER NOT NULL,
  PRIMARY KEY (snapshot_id, analysis_id, fstar),
  FOREIGN KEY (snapshot_id, analysis_id)
    REFERENCES network_metrics (snapshot_id, analysis_id) ON DELETE CASCADE
) STRICT, WITHOUT ROWID;

-- P(f_n), f_n = F_n / <F_n> over the force region's grain-grain contacts. Bin k holds
-- lo = k w <= f_n < hi = (k + 1) w; every bin from 0 to the one holding the largest f_n is
-- stored (empty ones too); density = count / (n w).
CREATE TABLE force_histograms (
  snapshot_id INTEGER NOT NULL,
  analysis_id INTEGER NOT NULL,
  bin         INTEGER NOT NULL CHECK (bin >= 0),
  lo          REAL    NOT NULL,
  hi          REAL    NOT NULL,
  count       INTEGER NOT NULL,
  density     REAL    NOT NULL,
  PRIMARY KEY (snapshot_id, analysis_id, bin),
  FOREIGN KEY (snapshot_id, analysis_id)
    REFERENCES network_metrics (snapshot_id, analysis_id) ON DELETE CASCADE
) STRICT, WITHOUT ROWID;

-- The paper's polygon census (classes 3..7 and 8+) per snapshot, analysis and f*
-- (fstar = -1: the full contact network).
CREATE VIEW polygon_census AS
  SELECT snapshot_id, analysis_id, fstar,
         total(CASE WHEN sides = 3 THEN count END) AS n3,
         total(CASE WHEN sides = 4 THEN count END) AS n4,
         total(CASE WHEN sides = 5 THEN count END) AS n5,
         total(CASE WHEN sides = 6 THEN count END) AS n6,
         total(CASE WHEN sides = 7 THEN count END) AS n7,
         total(CASE WHEN sides >= 8 THEN count END) AS n8plus
  FROM polygon_counts GROUP BY snapshot_id, analysis_id, fstar;

-- (Schema 004, 004_states.sql, drops these two views and defines states once; kept here as the
-- history of versions 2 and 3.)
-- Every analysed snapshot with its state and the quantities netan summary averages. A
-- snapshot without polygons has no polygon_counts rows: its counts are 0 here.
-- state_seq: NULL for tapsim (a state is a run and Gamma), seq for compress (one state per
-- snapshot). steady = 1 for the snapshots after the default transient: tapsim runs discard the first half
-- of their taps (seq <= max_seq / 2, the deposit seq 0 always); compress snapshots are all steady.
CREATE VIEW analysed_states AS
  SELECT m.analysis_id, s.snapshot_id, s.run_id, r.tool, s.seq, s.gamma, s.phi,
         m.mean_degree, m.mean_path, m.diameter, m.sigma_trace, m.mean_fn,
         coalesce(c.n3, 0) AS n3, coalesce(c.n4, 0) AS n4, coalesce(c.n5, 0) AS n5,
         coalesce(c.n6, 0) AS n6, coalesce(c.n7, 0) AS n7, coalesce(c.n8plus, 0) AS n8plus,
         (r.tool = 'compress' OR 2 * s.seq > x.max_seq) AS steady,
         CASE WHEN r.tool = 'compress' THEN s.seq END AS state_seq
  FROM network_metrics m
  JOIN snapshots s USING (snapshot_id)
  JOIN runs r ON r.run_id = s.run_id
  JOIN (SELECT run_id, max(seq) AS max_seq FROM snapshots GROUP BY run_id) x
    ON x.run_id = s.run_id
  LEFT JOIN polygon_census c
    ON c.snapshot_id = m.snapshot_id AND c.analysis_id = m.analysis_id AND c.fstar = -1;

-- Per state (analysis, run, Gamma; for compress runs each snapshot, state_seq, is a state) over the steady snapshots: n, and for each quantity the mean
-- and the sample variance var = (sum x^2 - n mean^2) / (n - 1) (NULL for n = 1). The 95%
-- confidence interval is 1.96 sqrt(var / n); netan summary computes it (with a two-pass
-- variance); in the sqlite3 shell use sqrt() where the build has the math functions.
CREATE VIEW state_summary AS
  SELECT analysis_id, run_id, tool, gamma, state_seq, count(*) AS n,
         avg(phi) AS phi_mean,
         (total(phi * phi) - count(*) * avg(phi) * avg(phi)) / (count(*) - 1) AS phi_var,
         avg(mean_degree) AS k_mean,
         (total(mean_degree * mean_degree) - count(*) * avg(mean_degree) * avg(mean_degree))
           / (count(*) - 1) AS k_var,
         avg(mean_path) AS l_mean,
         (total(mean_path * mean_path) - count(*) * avg(mean_path) * avg(mean_path))
           / (count(*) - 1) AS l_var,
         avg(diameter) AS d_mean,
         (total(diameter * diameter) - count(*) * avg(diameter) * avg(diameter))
           / (count(*) - 1) AS d_var,
         avg(n3) AS n3_mean, avg(n4) AS n4_mean, avg(n5) AS n5_mean, avg(n6) AS n6_mean,
         avg(n7) AS n7_mean, avg(n8plus) AS n8plus_mean,
         avg(sigma_trace) AS sigma_trace_mean,
         (total(sigma_trace * sigma_trace) - count(*) * avg(sigma_trace) * avg(sigma_trace))
           / (count(*) - 1) AS sigma_trace_var
  FROM analysed_states WHERE steady
  GROUP BY analysis_id, run_id, gamma, state_seq;
