-- Fig. 6: P(f_n), f_n = F_n / <F_n> in the force region, per steady state: the mean over its
-- snapshots of each bin's density (a bin a snapshot lacks counts as 0: quantity pfn of
-- schemas/views.sql), with the correlation-aware 95% CI (ci) and the paper's (ci_paper). x is the
-- bin centre; bins empty in every snapshot of the state are left out (the plot is logarithmic).
SELECT st.role, st.k, st.label, s.x, s.n, s.mean, s.ci, s.ci_paper, s.n_eff, s.reliable
FROM states st
JOIN state_statistics s ON s.analysis_id = st.analysis_id AND s.state_kind = st.state_kind
  AND s.state_run = st.state_run AND s.state_seq = st.state_seq AND s.part = 0
WHERE s.quantity = 'pfn' AND s.mean > 0
ORDER BY st.role, st.k, s.x;
