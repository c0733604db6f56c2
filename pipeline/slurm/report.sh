#!/usr/bin/env bash
# Slurm job: analysis, data, figures and report of the merged database, by the preset's own
# rules (make PRESET=... report), with the sweep parameters of the submission.
# shellcheck source=lib.sh
source "$GN_PIPELINE/slurm/lib.sh" "$1"
eval "sweep=($GN_SWEEP_ARGS)"
cpus=${SLURM_CPUS_PER_TASK:-1}
make --no-print-directory -C "$GN_PIPELINE" -j "$cpus" PRESET="$GN_PRESET" BUILD="$GN_BUILD" \
  RESULTS="$GN_SLURM_RESULTS" JOBS="$cpus" "${sweep[@]}" report
