# Shared by the Slurm job scripts: the sweep's configuration (written by submit.sh) and helpers.
# Sourced with the output folder as $1.
set -euo pipefail
OUT=$1
# shellcheck source=/dev/null
source "$OUT/slurm/config.sh"
SHARDS=$OUT/shards
TAPSIM=$GN_BUILD/apps/tapsim/tapsim
COMPRESS=$GN_BUILD/apps/compress/compress
NETAN=$GN_BUILD/apps/netan/netan

# The id of the (k+1)-th run of a shard (k from 0). A shard only ever gains runs in the order
# its task creates them (resuming a run creates none), so a task's run is found by its position:
# no parsing of the tools' output.
run_at() { sqlite3 -readonly "$1" ".timeout 60000" "SELECT run_id FROM runs ORDER BY run_id LIMIT 1 OFFSET $2"; }
uuid_at() { sqlite3 -readonly "$1" ".timeout 60000" "SELECT uuid FROM runs ORDER BY run_id LIMIT 1 OFFSET $2"; }

# An empty shard of ours with a rollback journal: on the shared folder, written by one task.
new_shard() {
  [ -e "$1" ] && return 0
  rm -f "$1.part" "$1.part-journal"
  "$NETAN" merge --into "$1.part" --journal rollback -q
  mv "$1.part" "$1"
}

# A copy of the finished anneal shard as the start of a measurement shard (VACUUM INTO reads a
# consistent state and writes a new file; renamed only when complete).
copy_shard() {
  [ -e "$2" ] && return 0
  rm -f "$2.part" "$2.part-journal"
  sqlite3 -readonly "$1" ".timeout 60000" "VACUUM INTO '$2.part'"
  sqlite3 "$2.part" "PRAGMA journal_mode = DELETE" > /dev/null
  mv "$2.part" "$2"
}

# A task's .done file: written after its tool exited 0, so the shard is final.
mark_done() { touch "$SHARDS/$1.done"; }
is_done() { [ -e "$SHARDS/$1.done" ]; }
