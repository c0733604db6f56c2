-- Per-state packing fraction: mean and 95% confidence interval (1.96 s / sqrt(n)) over the
-- snapshots after the transient (seq > :discard), one row per tapsim run.
.mode column
.headers on
SELECT r.run_id,
       s.gamma                                  AS gamma,
       max(s.seq)                               AS taps,
       count(*)                                 AS n,
       printf('%.4f', avg(s.phi))               AS phi,
       printf('%.4f', 1.96 * sqrt((sum(s.phi * s.phi) - count(*) * avg(s.phi) * avg(s.phi))
                                  / (count(*) - 1)) / sqrt(count(*))) AS ci95,
       printf('%.1f', avg(s.relax_time))        AS mean_relax,
       sum(s.flags & 1)                         AS capped
FROM snapshots s JOIN runs r USING (run_id)
WHERE r.tool = 'tapsim' AND s.seq > CAST(coalesce(@discard, 0) AS INTEGER)
GROUP BY r.run_id
HAVING count(*) > 1
ORDER BY s.gamma;
