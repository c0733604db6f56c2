-- granular-networks results database: the local hexatic order of every analysed snapshot
-- (docs/network.md, "Hexatic order"), and the state views that carry it (schemas/views.sql,
-- which gn::store applies again after this file). Applied inside one transaction on top of the
-- previous version.
--
--   * psi6_i = |(1/n_i) sum_j exp(6 i theta_ij)| over the n_i grains j whose centres are closer
--     than 1.2 (r_i + r_j) to grain i (geometric neighbours, not contacts; minimum image in a
--     periodic box); a grain is crystalline with exactly 6 neighbours and psi6_i > 0.8.
--   * Per snapshot and analysis, over the grains of a region that have at least one neighbour
--     (a grain with none is left out): the mean psi6 and the crystalline fraction (0 .. 1).
--     _slab: the grains of the phi slab (the slab tapsim measures phi in, as netan's region
--     'phi-slab'); _bed: every grain. A periodic snapshot has no slab: both are the whole box.
--   * NULL, never 0, where there is no value: every row analysed before this version, and a
--     region without a grain that has a neighbour.

ALTER TABLE network_metrics ADD COLUMN psi6_slab REAL CHECK (psi6_slab >= 0);
ALTER TABLE network_metrics ADD COLUMN crystalline_slab REAL
  CHECK (crystalline_slab BETWEEN 0 AND 1);
ALTER TABLE network_metrics ADD COLUMN psi6_bed REAL CHECK (psi6_bed >= 0);
ALTER TABLE network_metrics ADD COLUMN crystalline_bed REAL CHECK (crystalline_bed BETWEEN 0 AND 1);
