#!/usr/bin/env bash
# Slurm job: merges the sweep's shards into results.db (netan merge: one transaction, keyed by
# run uuid, so re-running it adds nothing), then writes the run stamps of pipeline/preset.mk
# (runs/*.run, each holding its run's id in results.db) so that the report job's make finds
# every run done.
# shellcheck source=lib.sh
source "$GN_PIPELINE/slurm/lib.sh" "$1"
shards=()
[ -n "$GN_ANNEAL" ] && shards+=("$SHARDS/anneal.db")
for g in $GN_GAMMAS; do shards+=("$SHARDS/tap-g$g.db"); done
for s in $GN_COMPRESS_SEEDS; do shards+=("$SHARDS/compress-s$s.db"); done
"$NETAN" merge --into "$OUT/results.db" --journal rollback "${shards[@]}"

# stamp <name> <shard> <k>: the merged id of the shard's (k+1)-th run.
mkdir -p "$OUT/runs"
stamp() {
  local uuid id
  uuid=$(uuid_at "$2" "$3")
  id=$(sqlite3 -readonly "$OUT/results.db" ".timeout 60000" "SELECT run_id FROM runs WHERE uuid = '$uuid'")
  [ -n "$id" ] || { echo "merge: run $uuid of $2 is not in results.db" >&2; exit 1; }
  echo "$id" > "$OUT/runs/$1.tmp"
  mv "$OUT/runs/$1.tmp" "$OUT/runs/$1"
}
read -r -a anneal_stamps <<< "$GN_ANNEAL_STAMPS"
read -r -a tap_stamps <<< "$GN_TAP_STAMPS"
read -r -a compress_stamps <<< "$GN_COMPRESS_STAMPS"
read -r -a gammas <<< "$GN_GAMMAS"
read -r -a seeds <<< "$GN_COMPRESS_SEEDS"
# Parents first: make compares the stamps' times (a measurement stamp depends on the anneal's).
for k in "${!anneal_stamps[@]}"; do stamp "${anneal_stamps[$k]}" "$SHARDS/anneal.db" "$k"; done
for k in "${!tap_stamps[@]}"; do stamp "${tap_stamps[$k]}" "$SHARDS/tap-g${gammas[$k]}.db" "${#anneal_stamps[@]}"; done
for k in "${!compress_stamps[@]}"; do stamp "${compress_stamps[$k]}" "$SHARDS/compress-s${seeds[$k]}.db" 0; done
touch "$OUT/slurm/merge.done"
