-- granular-networks results database, schema version 3: compressed reference packings
-- (compress). Applied by gn::store on top of version 2 inside one transaction (2 -> 3).
-- compress packings live in a periodic square box: box_width = box_height = its side, centres
-- and contact points in [0, side), contacts grain-grain only (j >= 0), the normal along the
-- minimum-image line of centres. Units: d (small-grain diameter), m (small-grain mass),
-- forces in m g, time in sqrt(d/g) (there is no gravity in the box; g only sets the units).

-- Pressure of the stored state, P = Tr(sigma) / 2 with sigma_ab = (1/A) sum_c l_a F_b over
-- grain-grain contacts (l = r_i - r_j minimum image, F the force on i; repulsion > 0) [m g / d].
-- compress only; NULL for tapsim snapshots.
ALTER TABLE snapshots ADD COLUMN pressure REAL;
-- Mean contact number Z = 2 E / N over grain-grain contacts of all grains (rattlers included).
-- Written by every tool from this version on; NULL for snapshots stored before it.
ALTER TABLE snapshots ADD COLUMN z REAL;

-- The jamming point of a compress run (docs/compress.md): the middle of the final bracket
-- [highest phi found unjammed, lowest phi found jammed] of its jamming probes. NULL for
-- tapsim runs and for compress runs that did not jam below their phi_max.
ALTER TABLE runs ADD COLUMN phi_j REAL;

-- Every relaxed test a compress run made while looking for phi_J: 'grid' probes at fixed
-- phi along the compression, 'bisect' probes narrowing the bracket. A probe is made on a
-- copy of the packing: it never changes the stored trajectory.
CREATE TABLE jamming_probes (
  run_id      INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  kind        TEXT    NOT NULL CHECK (kind IN ('grid', 'bisect')),
  phi         REAL    NOT NULL,
  pressure    REAL    NOT NULL,   -- after relaxation, as snapshots.pressure
  z           REAL    NOT NULL,   -- 2 E / N after relaxation, all grains
  z_backbone  REAL    NOT NULL,   -- mean contacts per grain of the load-bearing backbone
  n_rattlers  INTEGER NOT NULL,   -- grains removed from the backbone
  percolates  INTEGER NOT NULL CHECK (percolates IN (0, 1)),  -- backbone wraps the box
  jammed      INTEGER NOT NULL CHECK (jammed IN (0, 1)),
  relax_time  REAL    NOT NULL,
  capped      INTEGER NOT NULL CHECK (capped IN (0, 1)),      -- relaxation hit max_relax
  PRIMARY KEY (run_id, kind, phi)
) STRICT, WITHOUT ROWID;

-- snapshot_states with the new columns.
DROP VIEW snapshot_states;
CREATE VIEW snapshot_states AS
  SELECT s.snapshot_id, s.run_id, r.tool, s.seq, s.gamma, s.phi, s.n_particles, s.n_contacts,
         s.n_rattlers, s.relax_time, s.flags, s.z, s.pressure
  FROM snapshots s JOIN runs r USING (run_id);
