-- Fig. 7: mean normal force on the contacts of a polygon, by polygon size, relative to <F_n>,
-- in the force region (the force network at f* = 0: every contact with F_n > 0). Per snapshot
-- the value of a size is the mean over its polygons (netan's mean_fn) / the snapshot's <F_n>;
-- mean and 95% CI over the snapshots that have polygons of that size. Sizes 3..9.
WITH per_snapshot AS (
  SELECT st.role, st.k, st.label, p.sides AS x, p.mean_fn / m.mean_fn AS v
  FROM steady sd
  JOIN states st USING (role, state_run, state_seq)
  JOIN network_metrics m USING (snapshot_id, analysis_id)
  JOIN polygon_counts p ON p.snapshot_id = sd.snapshot_id AND p.analysis_id = sd.analysis_id
  WHERE p.fstar = 0 AND p.sides <= 9 AND m.mean_fn > 0)
SELECT role, k, label, x, count(v) AS n, avg(v) AS mean,
       coalesce(1.96 * sqrt(max(total(v * v) - count(v) * avg(v) * avg(v), 0)
                            / (count(v) - 1) / count(v)), 0) AS ci
FROM per_snapshot GROUP BY role, k, x ORDER BY role, k, x;
