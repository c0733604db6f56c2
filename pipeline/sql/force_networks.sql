-- Fig. 5: the force networks F_n > f* <F_n> of every steady state, per f*: giant component (as
-- a fraction of the grains of the force region's network at f* = 0), <l>, and polygons 3..7.
-- Long form: one row per state, f* (x) and quantity q, with n, mean, the correlation-aware 95% CI
-- (ci; reliable: n_eff >= 40) and the paper's (ci_paper), from state_statistics (schemas/views.sql
-- defines each quantity, the fn_* of `quantities`).
SELECT st.role, st.k, st.label, s.x,
       CASE s.quantity WHEN 'fn_giant' THEN 'gc' WHEN 'fn_mean_path' THEN 'l'
         ELSE substr(s.quantity, 4) END AS q,
       s.n, s.mean, s.ci, s.ci_paper, s.n_eff, s.reliable
FROM states st
JOIN state_statistics s ON s.analysis_id = st.analysis_id AND s.state_kind = st.state_kind
  AND s.state_run = st.state_run AND s.state_seq = st.state_seq AND s.part = 0
WHERE s.quantity IN ('fn_giant', 'fn_mean_path', 'fn_n3', 'fn_n4', 'fn_n5', 'fn_n6', 'fn_n7')
ORDER BY st.role, st.k, q, s.x;
