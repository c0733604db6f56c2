-- granular-networks results database, schema version 6: packings imported from other
-- simulators (netan import). Applied by gn::store on top of version 5 inside one transaction
-- (5 -> 6), with foreign keys off so that rebuilding `runs` leaves its children alone.
--
-- An import run (tool = 'import') holds the packings of one set of source files, one snapshot
-- per packing or per timestep of a multi-frame file (seq = 1, 2, ... in frame order). Its run_params name the format, the files, the SHA-256 of their contents and the
-- reading options; importing the same contents with the same options again adds nothing.
-- Coordinates are shifted so that the box starts at x = 0, y = 0 (the floor of a walled box at
-- y = 0, as for tapsim); lengths and forces keep the units of the source files. Particle k of
-- an imported snapshot is the grain with the k-th smallest source id.

-- SQLite cannot change a CHECK constraint in place: rebuild `runs` with 'import' allowed
-- (the procedure of the SQLite ALTER TABLE documentation; legacy_alter_table keeps the rename
-- from re-parsing the views that name `runs`).
PRAGMA legacy_alter_table = ON;
CREATE TABLE runs_v4 (
  run_id       INTEGER PRIMARY KEY,
  tool         TEXT    NOT NULL CHECK (tool IN ('tapsim', 'compress', 'import')),
  uuid         TEXT    NOT NULL UNIQUE,
  seed         INTEGER NOT NULL,              -- 0 for import runs
  code_version TEXT    NOT NULL,
  created_at   TEXT    NOT NULL,              -- UTC, ISO 8601
  finished_at  TEXT,                          -- NULL until status = 'finished'
  status       TEXT    NOT NULL CHECK (status IN ('running', 'finished')),
  params_key   TEXT    NOT NULL,              -- canonical 'name=value;...' of run_params
  host         TEXT    NOT NULL,              -- host and pid of the process that last ran it
  pid          INTEGER NOT NULL,
  phi_j        REAL                           -- compress only (schema version 3)
) STRICT;
INSERT INTO runs_v4 (run_id, tool, uuid, seed, code_version, created_at, finished_at, status,
                     params_key, host, pid, phi_j)
  SELECT run_id, tool, uuid, seed, code_version, created_at, finished_at, status, params_key,
         host, pid, phi_j FROM runs;
DROP TABLE runs;
ALTER TABLE runs_v4 RENAME TO runs;
PRAGMA legacy_alter_table = OFF;
CREATE INDEX runs_by_params ON runs (tool, params_key);
