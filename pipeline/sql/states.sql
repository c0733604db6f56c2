-- Read before every figure query (pipeline/preset.mk) and by report.py: the sweep's states as
-- temp views over the schema's state views (schemas/views.sql defines a state, its transient,
-- its quantities and, with the table state_statistics, its statistics; nothing here redefines
-- them). Input: temp table cfg (sweep, fig2_gamma). The database is opened read-only.
-- Metrics of the most recent analysis, as netan summary uses by default.

-- The runs of the sweep (netan label): role 'anneal' (with its stage), 'measurement' or
-- 'reference', and the run's Gamma (0 for compress).
CREATE TEMP VIEW sel AS
  SELECT role, coalesce(stage, 0) AS stage, run_id, run_gamma AS gamma
  FROM state_runs WHERE sweep = (SELECT sweep FROM cfg);

-- The states of the sweep's measurement runs (tapped) and compressed reference runs: role is the
-- schema's state_kind ('tapped' or 'compressed'), here and in the views below.
CREATE TEMP VIEW sweep_states AS
  SELECT DISTINCT sr.state_kind AS role, sr.state_run
  FROM state_runs sr JOIN sel ON sel.run_id = sr.run_id
  WHERE sel.role IN ('measurement', 'reference');

-- The snapshots of those states, after their transients.
CREATE TEMP VIEW steady AS
  SELECT sd.state_kind AS role, sd.*
  FROM state_snapshots sd
  JOIN sweep_states ss ON ss.role = sd.state_kind AND ss.state_run = sd.state_run
  WHERE sd.analysis_id = (SELECT max(analysis_id) FROM analyses);

-- One row per state with its statistics (state_summary's rows, read from state_part_summary's
-- part 0 so that role here stays the state's kind, not its run's label): k numbers the states of a role by
-- increasing Gamma (compressed: by seq, i.e. increasing phi); label is what the figure legends
-- show (compressed: against the mean jamming point runs.phi_j of its runs, and how many packings
-- it pools; no commas: the plots read labels with awk -F,).
CREATE TEMP VIEW states AS
  SELECT st.state_kind AS role,
         row_number() OVER (PARTITION BY st.state_kind ORDER BY st.gamma, st.state_seq) - 1 AS k,
         CASE WHEN st.state_kind = 'tapped' THEN printf('Γ = %g (φ = %.4f)', st.gamma, st.phi_mean)
              ELSE printf('compressed φ = %.3f (%s φ_J = %.3f%s)', st.phi_mean,
                          CASE WHEN st.phi_mean < j.phi_j THEN 'below' ELSE 'above' END, j.phi_j,
                          CASE WHEN st.n > 1 THEN printf('; %d packings', st.n) ELSE '' END) END
           AS label,
         st.*
  FROM state_part_summary st
  JOIN sweep_states ss ON ss.role = st.state_kind AND ss.state_run = st.state_run
  LEFT JOIN (SELECT sr.state_kind, sr.state_run, avg(r.phi_j) AS phi_j
             FROM state_runs sr JOIN runs r ON r.run_id = sr.run_id
             GROUP BY sr.state_kind, sr.state_run) j
    ON j.state_kind = st.state_kind AND j.state_run = st.state_run
  WHERE st.part = 0 AND st.analysis_id = (SELECT max(analysis_id) FROM analyses);
