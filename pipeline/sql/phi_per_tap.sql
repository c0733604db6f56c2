-- The transient: phi after every tap of the annealing chain (x = taps since the chain started)
-- and of every measurement run (x = its own tap count; k by increasing Gamma), with the run's
-- transient (discard, state_runs: the taps before its state).
WITH tapruns AS (
  SELECT sel.role, sel.stage, sel.run_id, sel.gamma,
         (SELECT max(seq) FROM snapshots s WHERE s.run_id = sel.run_id) AS taps,
         (SELECT discard FROM state_runs r WHERE r.run_id = sel.run_id) AS discard
  FROM sel WHERE sel.role IN ('anneal', 'measurement')),
placed AS (
  SELECT *,
         CASE WHEN role = 'anneal' THEN coalesce(sum(taps) OVER (PARTITION BY role ORDER BY stage
             ROWS BETWEEN UNBOUNDED PRECEDING AND 1 PRECEDING), 0) ELSE 0 END AS start,
         row_number() OVER (PARTITION BY role ORDER BY stage, gamma) - 1 AS k
  FROM tapruns)
SELECT p.role, p.k, p.stage, p.gamma, s.seq, p.start + s.seq AS x, s.phi, p.discard
FROM placed p JOIN snapshots s USING (run_id)
ORDER BY p.role, p.k, s.seq;
