-- granular-networks results database, schema version 8: the identity of the code that made
-- every run and every analysis (docs/ARCHITECTURE.md, "Provenance"). Applied by gn::store on
-- top of version 7 inside one transaction, with foreign keys off so that rebuilding `analyses`
-- leaves its metric rows alone. Tables, columns and indexes only; no view changes.
--
--   * runs.model_identity: 'dem-' and 12 hex digits, measured at build time from what the
--     tool's gn::dem does to a fixed scene; 'external' for netan import (another simulator);
--   * analyses.analysis_identity: 'net-' and 12 hex digits, likewise from gn::network;
--   * build (both tables): the commit of the build, 12 hex digits, with '+dirty' when the work
--     tree differed from it ('unknown' outside a git checkout).
-- Rows made before this version get 'unknown', which matches no identity: the tools never
-- resume, or reuse the results of, such a run or analysis; they make new ones beside them.

ALTER TABLE runs ADD COLUMN model_identity TEXT NOT NULL DEFAULT 'unknown';
ALTER TABLE runs ADD COLUMN build TEXT NOT NULL DEFAULT 'unknown';
CREATE INDEX runs_by_model ON runs (model_identity);

-- An analysis is one set of parameters with one analysis identity: `params` alone is no longer
-- unique, and SQLite cannot drop a constraint in place, so the table is rebuilt (as in
-- schemas/006_import.sql; legacy_alter_table keeps the rename from re-parsing the views).
PRAGMA legacy_alter_table = ON;
CREATE TABLE analyses_v8 (
  analysis_id       INTEGER PRIMARY KEY,
  params            TEXT    NOT NULL,
  created_at        TEXT    NOT NULL,   -- UTC, ISO 8601
  code_version      TEXT    NOT NULL,   -- of the netan that created the analysis
  analysis_identity TEXT    NOT NULL DEFAULT 'unknown',
  build             TEXT    NOT NULL DEFAULT 'unknown',
  UNIQUE (params, analysis_identity)
) STRICT;
INSERT INTO analyses_v8 (analysis_id, params, created_at, code_version)
  SELECT analysis_id, params, created_at, code_version FROM analyses;
DROP TABLE analyses;
ALTER TABLE analyses_v8 RENAME TO analyses;
PRAGMA legacy_alter_table = OFF;
