-- Figs. 1, 3, 4 and sigma_trace: the sweep's tapped states by increasing Gamma, with n, mean,
-- var, the correlation-aware 95% CI (_ci, with _tau, _n_eff, _reliable) and the paper's
-- (_ci_paper) of every quantity of state_summary (schemas/views.sql).
SELECT * FROM states WHERE role = 'tapped' ORDER BY k;
