-- Read before every figure query (pipeline/preset.mk): the sweep's states as temp views.
-- Inputs: temp table sel (role 'anneal' | 'tapped' | 'compressed', stage, run_id, gamma) from
-- data/runs.csv, and temp table cfg (discard, fig2_gamma). The database is opened read-only.

-- The analysed snapshots of the steady states: tapped runs after the first `discard` taps,
-- every snapshot of a compressed run. A tapped state is a run (state_run = its run_id); a
-- compressed state is the seq-th requested phi of every compressed run (state_run = 0,
-- state_seq = seq), so the packings of several seeds at one phi pool into one state. Metrics
-- of the most recent analysis, as netan summary uses by default.
CREATE TEMP VIEW steady AS
  SELECT m.snapshot_id, m.analysis_id, sel.role, s.run_id, s.seq, s.gamma, s.phi,
         CASE WHEN sel.role = 'compressed' THEN 0 ELSE s.run_id END AS state_run,
         CASE WHEN sel.role = 'compressed' THEN s.seq ELSE -1 END AS state_seq
  FROM network_metrics m
  JOIN snapshots s USING (snapshot_id)
  JOIN sel ON sel.run_id = s.run_id
  WHERE m.analysis_id = (SELECT max(analysis_id) FROM analyses)
    AND ((sel.role = 'tapped' AND s.seq > (SELECT discard FROM cfg))
         OR (sel.role = 'compressed' AND s.seq > 0));

-- One row per state: k numbers the states of a role by increasing Gamma (compressed: by seq,
-- i.e. increasing phi); label is what the figure legends show (compressed: against the mean
-- jamming point runs.phi_j of its runs, and how many packings it pools; no commas: the plots
-- read labels with awk -F,).
CREATE TEMP VIEW states AS
  SELECT role, state_run, state_seq, gamma, phi, n,
         row_number() OVER (PARTITION BY role ORDER BY gamma, state_seq) - 1 AS k,
         CASE WHEN role = 'tapped' THEN printf('Γ = %g (φ = %.4f)', gamma, phi)
              ELSE printf('compressed φ = %.3f (%s φ_J = %.3f%s)', phi,
                          CASE WHEN phi < phi_j THEN 'below' ELSE 'above' END, phi_j,
                          CASE WHEN n > 1 THEN printf('; %d packings', n) ELSE '' END) END
           AS label
  FROM (SELECT sd.role, sd.state_run, sd.state_seq, max(sd.gamma) AS gamma, avg(sd.phi) AS phi,
               count(*) AS n, avg(r.phi_j) AS phi_j
        FROM steady sd JOIN runs r ON r.run_id = sd.run_id
        GROUP BY sd.role, sd.state_run, sd.state_seq);
