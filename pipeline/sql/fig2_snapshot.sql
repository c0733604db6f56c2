-- Fig. 2: the last snapshot of the tapped run whose Gamma is nearest cfg.fig2_gamma.
SELECT max(snapshot_id) AS snapshot_id FROM snapshots
WHERE run_id = (SELECT run_id FROM sel WHERE role = 'measurement'
                ORDER BY abs(gamma - (SELECT fig2_gamma FROM cfg)), gamma LIMIT 1);
