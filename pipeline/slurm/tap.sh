#!/usr/bin/env bash
# Slurm array task: one measurement run (Gamma = word $SLURM_ARRAY_TASK_ID of GN_GAMMAS) in its
# shard tap-g<Gamma>.db, which starts as a copy of the anneal shard, so that --init-run names
# the anneal's last run as it is. Requeued, it resumes from the shard's last stored tap.
# shellcheck source=lib.sh
source "$GN_PIPELINE/slurm/lib.sh" "$1"
read -r -a gammas <<< "$GN_GAMMAS"
gamma=${gammas[$((SLURM_ARRAY_TASK_ID - 1))]}
is_done "tap-g$gamma" && exit 0
shard=$SHARDS/tap-g$gamma.db
init=()
if [ -n "$GN_ANNEAL" ]; then
  copy_shard "$SHARDS/anneal.db" "$shard"
  n_stages=$(wc -w <<< "$GN_ANNEAL")
  init=(--init-run "$(run_at "$SHARDS/anneal.db" $((n_stages - 1)))")
else
  new_shard "$shard"
fi
echo "measurement run: Gamma $gamma, $GN_TAPS taps, shard $shard" >&2
"$TAPSIM" --db "$shard" --gamma "$gamma" --taps "$GN_TAPS" $GN_TAPSIM_ARGS "${init[@]}" \
  --progress-every "$GN_PROGRESS_EVERY"
mark_done "tap-g$gamma"
