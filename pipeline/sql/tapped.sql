-- Figs. 1, 3, 4 and sigma_trace: the sweep's tapped states by increasing Gamma, with n, mean,
-- var and 95% CI of every quantity of state_summary (schemas/004_states.sql).
SELECT * FROM states WHERE role = 'tapped' ORDER BY k;
