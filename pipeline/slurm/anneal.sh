#!/usr/bin/env bash
# Slurm job: the annealing chain, stage after stage, in the shard anneal.db (each stage a tapsim
# run from the last packing of the one before). Re-run (requeued) it skips the finished stages
# and resumes the unfinished one from its last stored tap.
# shellcheck source=lib.sh
source "$GN_PIPELINE/slurm/lib.sh" "$1"
is_done anneal && exit 0
shard=$SHARDS/anneal.db
new_shard "$shard"
k=0
init=()
for stage in $GN_ANNEAL; do
  echo "anneal stage $((k + 1)): Gamma ${stage%%:*}, ${stage##*:} taps" >&2
  "$TAPSIM" --db "$shard" --gamma "${stage%%:*}" --taps "${stage##*:}" $GN_TAPSIM_ARGS "${init[@]}" \
    --progress-every "$GN_PROGRESS_EVERY"
  init=(--init-run "$(run_at "$shard" "$k")")
  k=$((k + 1))
done
mark_done anneal
