#!/usr/bin/env bash
# Slurm array task: one compress run (seed = word $SLURM_ARRAY_TASK_ID of GN_COMPRESS_SEEDS) in
# its shard compress-s<seed>.db. Requeued, compress resumes it.
# shellcheck source=lib.sh
source "$GN_PIPELINE/slurm/lib.sh" "$1"
read -r -a seeds <<< "$GN_COMPRESS_SEEDS"
seed=${seeds[$((SLURM_ARRAY_TASK_ID - 1))]}
is_done "compress-s$seed" && exit 0
shard=$SHARDS/compress-s$seed.db
new_shard "$shard"
"$COMPRESS" --db "$shard" $GN_COMPRESS_ARGS --seed "$seed" --progress-every "$GN_PROGRESS_EVERY"
mark_done "compress-s$seed"
