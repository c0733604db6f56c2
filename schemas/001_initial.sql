-- granular-networks results database, schema version 1.
-- Applied by gn::store (Database::open_checked in libs/store/src/database.cpp, from the copy of
-- schemas/*.sql that libs/store/CMakeLists.txt compiles in) inside one transaction; the store
-- then sets PRAGMA user_version = 1. Units: d (grain diameter), m (grain mass), sqrt(d/g).

-- One simulation run of a tool.
CREATE TABLE runs (
  run_id       INTEGER PRIMARY KEY,
  tool         TEXT    NOT NULL CHECK (tool IN ('tapsim', 'compress')),
  uuid         TEXT    NOT NULL UNIQUE,
  seed         INTEGER NOT NULL,
  code_version TEXT    NOT NULL,
  created_at   TEXT    NOT NULL,              -- UTC, ISO 8601
  finished_at  TEXT,                          -- NULL until status = 'finished'
  status       TEXT    NOT NULL CHECK (status IN ('running', 'finished')),
  params_key   TEXT    NOT NULL,              -- canonical 'name=value;...' of run_params
  host         TEXT    NOT NULL,              -- host and pid of the process that last ran it
  pid          INTEGER NOT NULL
) STRICT;
CREATE INDEX runs_by_params ON runs (tool, params_key);

-- Every parameter of a run, defaults included, as text (doubles in shortest round-trip form).
CREATE TABLE run_params (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  name   TEXT    NOT NULL,
  value  TEXT    NOT NULL,
  PRIMARY KEY (run_id, name)
) STRICT, WITHOUT ROWID;

-- One stored packing in mechanical equilibrium. seq 0 is the initial deposit, seq k the
-- packing after tap k (tapsim) or the k-th requested state (compress).
CREATE TABLE snapshots (
  snapshot_id INTEGER PRIMARY KEY,
  run_id      INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  seq         INTEGER NOT NULL CHECK (seq >= 0),
  gamma       REAL    NOT NULL,   -- tap intensity of the tap that produced it (0 for seq 0)
  phi         REAL    NOT NULL,   -- packing fraction (tapsim: slab of height H/2 at the centre of mass)
  sim_time    REAL    NOT NULL,   -- simulated time since the start of the run = steps * dt
  steps       INTEGER NOT NULL,   -- integration steps since the start of the run
  relax_time  REAL    NOT NULL,   -- time from the end of the tap motion to equilibrium
  n_particles INTEGER NOT NULL,
  n_contacts  INTEGER NOT NULL,   -- live contacts, grain-grain and grain-wall
  n_rattlers  INTEGER NOT NULL,   -- free rollers: grains whose only contact is the floor
  flags       INTEGER NOT NULL,   -- bit 0: relaxation reached max_relax (not in equilibrium)
  box_width   REAL    NOT NULL,   -- inner width (walls at x = 0 and x = box_width)
  box_height  REAL,               -- periodic boxes only (compress); NULL for the open walled box
  column_height REAL,             -- tapsim: top of the highest grain minus the floor
  UNIQUE (run_id, seq)
) STRICT;

-- Grain state, enough to resume a run bit-exactly: fx, fy, torque are the forces of the last
-- force evaluation (the velocity-Verlet state).
CREATE TABLE particles (
  snapshot_id INTEGER NOT NULL REFERENCES snapshots (snapshot_id) ON DELETE CASCADE,
  particle_id INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, r REAL NOT NULL, theta REAL NOT NULL,
  vx REAL NOT NULL, vy REAL NOT NULL, omega REAL NOT NULL,
  fx REAL NOT NULL, fy REAL NOT NULL, torque REAL NOT NULL,
  PRIMARY KEY (snapshot_id, particle_id)
) STRICT, WITHOUT ROWID;

-- Live contacts (overlap > 0). j >= 0: grain j, with i < j. j < 0: a wall of the box:
--   -1 floor, -2 left wall (x = 0), -3 right wall (x = box_width).
-- The normal n points from j (or the wall) to i, t = (-n_y, n_x); fn and ft are the force
-- on grain i along n and t (grain j feels the opposite). xi is the Cundall-Strack tangential
-- spring; (cx, cy) the contact point, in the middle of the overlap.
CREATE TABLE contacts (
  snapshot_id INTEGER NOT NULL REFERENCES snapshots (snapshot_id) ON DELETE CASCADE,
  i  INTEGER NOT NULL CHECK (i >= 0),
  j  INTEGER NOT NULL CHECK (j >= -3),
  fn REAL NOT NULL, ft REAL NOT NULL, xi REAL NOT NULL,
  cx REAL NOT NULL, cy REAL NOT NULL,
  PRIMARY KEY (snapshot_id, i, j)
) STRICT, WITHOUT ROWID;

-- Packing fraction per snapshot with the run's tool and Gamma, for quick queries.
CREATE VIEW snapshot_states AS
  SELECT s.snapshot_id, s.run_id, r.tool, s.seq, s.gamma, s.phi, s.n_particles, s.n_contacts,
         s.n_rattlers, s.relax_time, s.flags
  FROM snapshots s JOIN runs r USING (run_id);
