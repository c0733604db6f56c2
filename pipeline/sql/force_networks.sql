-- Fig. 5: the force networks F_n > f* <F_n> of every steady state, per f*: giant component (as
-- a fraction of the grains of the force region's network at f* = 0), <l>, and polygons 3..7.
-- Long form: one row per state, f* and quantity q; mean and 95% CI over the state's snapshots.
WITH per_snapshot AS (
  SELECT st.role, st.k, st.label, f.fstar AS x,
         1.0 * f.giant_size / nullif(f0.n_nodes, 0) AS gc, f.mean_path AS l,
         coalesce(c.n3, 0) AS n3, coalesce(c.n4, 0) AS n4, coalesce(c.n5, 0) AS n5,
         coalesce(c.n6, 0) AS n6, coalesce(c.n7, 0) AS n7
  FROM steady sd
  JOIN states st USING (role, state_run, state_seq)
  JOIN force_networks f ON f.snapshot_id = sd.snapshot_id AND f.analysis_id = sd.analysis_id
  JOIN force_networks f0
    ON f0.snapshot_id = f.snapshot_id AND f0.analysis_id = f.analysis_id AND f0.fstar = 0
  LEFT JOIN polygon_census c
    ON c.snapshot_id = f.snapshot_id AND c.analysis_id = f.analysis_id AND c.fstar = f.fstar),
long AS (
  SELECT role, k, label, x, 'gc' AS q, gc AS v FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'l', l FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'n3', n3 FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'n4', n4 FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'n5', n5 FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'n6', n6 FROM per_snapshot
  UNION ALL SELECT role, k, label, x, 'n7', n7 FROM per_snapshot)
SELECT role, k, label, x, q, count(v) AS n, avg(v) AS mean,
       coalesce(1.96 * sqrt(max(total(v * v) - count(v) * avg(v) * avg(v), 0)
                            / (count(v) - 1) / count(v)), 0) AS ci
FROM long GROUP BY role, k, x, q ORDER BY role, k, q, x;
