-- Fig. 6: P(f_n), f_n = F_n / <F_n> in the force region, per steady state: the mean over its
-- snapshots of each bin's density (a snapshot stores bins up to its largest f_n: a bin it does
-- not have counts as 0) and the 95% CI of that mean. x is the bin centre.
SELECT st.role, st.k, st.label, (h.lo + h.hi) / 2 AS x, st.n,
       total(h.density) / st.n AS mean,
       coalesce(1.96 * sqrt(max(total(h.density * h.density)
                                - st.n * (total(h.density) / st.n) * (total(h.density) / st.n), 0)
                            / (st.n - 1) / st.n), 0) AS ci
FROM steady sd
JOIN states st USING (role, state_run, state_seq)
JOIN force_histograms h ON h.snapshot_id = sd.snapshot_id AND h.analysis_id = sd.analysis_id
GROUP BY st.role, st.k, h.bin ORDER BY st.role, st.k, h.bin;
