-- The report's compressed states by increasing phi: the packings of one requested phi pooled
-- over the compress seeds, with the statistics of state_summary (schemas/views.sql).
SELECT * FROM states WHERE role = 'compressed' ORDER BY k;
