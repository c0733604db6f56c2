-- Fig. 7: mean normal force on the contacts of a polygon, by polygon size (x), relative to <F_n>,
-- in the force region (quantity polygon_fn of schemas/views.sql): mean over the snapshots that
-- have polygons of that size, with the correlation-aware 95% CI (ci) and the paper's (ci_paper).
-- Sizes 3..9.
SELECT st.role, st.k, st.label, s.x, s.n, s.mean, s.ci, s.ci_paper, s.n_eff, s.reliable
FROM states st
JOIN state_statistics s ON s.analysis_id = st.analysis_id AND s.state_kind = st.state_kind
  AND s.state_run = st.state_run AND s.state_seq = st.state_seq AND s.part = 0
WHERE s.quantity = 'polygon_fn' AND s.x <= 9
ORDER BY st.role, st.k, s.x;
