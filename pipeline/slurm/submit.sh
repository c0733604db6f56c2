#!/usr/bin/env bash
# make slurm: submits what is unfinished of a preset to Slurm (called by pipeline/slurm.mk with
# the sweep in GN_* variables). A stage is done when its .done file exists (written by the job
# after its tool succeeded); a stage with a job of its name still in the queue is not submitted
# again (its job id is the dependency instead). Prints the job ids and where the report will be.
set -euo pipefail
out=$GN_SLURM_RESULTS/$GN_PRESET
shards=$out/shards
here=$GN_PIPELINE/slurm
mkdir -p "$out/slurm" "$out/logs" "$shards"
command -v sbatch > /dev/null || { echo "slurm: sbatch not found (is this a Slurm login node?)" >&2; exit 1; }
for tool in tapsim netan; do
  [ -x "$GN_BUILD/apps/$tool/$tool" ] || { echo "slurm: no $GN_BUILD/apps/$tool/$tool (make -C pipeline tools)" >&2; exit 1; }
done

# The configuration every job reads (the jobs see the same sweep as this submission), with the
# identities of the tools' code: a build of another model or analysis is another sweep (its
# tools would refuse or redo the runs of the shards; the .done files would hide that).
GN_IDENTITIES="$("$GN_BUILD/apps/tapsim/tapsim" --identity) $("$GN_BUILD/apps/compress/compress" --identity 2>/dev/null || true) $("$GN_BUILD/apps/netan/netan" --identity)"
{
  for v in GN_PRESET GN_PIPELINE GN_BUILD GN_SLURM_RESULTS GN_ANNEAL GN_GAMMAS GN_TAPS \
           GN_TAPSIM_ARGS GN_PROGRESS_EVERY GN_COMPRESS_SEEDS GN_COMPRESS_ARGS GN_ANNEAL_STAMPS \
           GN_TAP_STAMPS GN_COMPRESS_STAMPS GN_SWEEP_ARGS GN_IDENTITIES; do
    printf '%s=%q\n' "$v" "${!v}"
  done
} > "$out/slurm/config.sh.tmp"
if [ -e "$out/slurm/config.sh" ] && ! cmp -s "$out/slurm/config.sh" "$out/slurm/config.sh.tmp"; then
  # Another sweep in the same folder: its shards and stamps do not belong to this one.
  rm -f "$out/slurm/config.sh.tmp"
  echo "slurm: $out holds another sweep of preset $GN_PRESET (other parameters, or a build of" \
       "another model or analysis identity: $GN_IDENTITIES);" \
       "remove it or set SLURM_RESULTS" >&2
  exit 2
fi
mv "$out/slurm/config.sh.tmp" "$out/slurm/config.sh"

prefix=gn-$GN_PRESET
# shellcheck disable=SC2086
submit() { sbatch --parsable --export=ALL --chdir="$out" --output="$out/logs/%x-%A_%a.log" \
             $GN_SLURM_OPTS "$@" | cut -d';' -f1; }
# The job id of NAME's job in the queue, if it is to be kept: running, or pending on
# dependencies that can still be met. With $2 = replace, a pending job is never kept: the merge
# and the report wait on whatever ran before, and after a task failed and was requeued Slurm
# may already have given up their old dependency (DependencyNeverSatisfied), or do so soon.
queued() {
  local id state reason
  read -r id state reason < <(squeue -h --name="$1" -o '%F %T %r' 2>/dev/null | head -n 1) || true
  if [ -n "${id:-}" ] && [ "$state" = PENDING ] &&
     { [ "$reason" = DependencyNeverSatisfied ] || [ "${2:-}" = replace ]; }; then
    scancel "$id"
    echo "slurm: cancelled the pending $1 (job $id) to submit it again" >&2
    id=""
  fi
  echo "${id:-}"
}
dep_of() { local d=""; for j in "$@"; do [ -n "$j" ] && d+="${d:+:}$j"; done; [ -n "$d" ] && echo "--dependency=afterok:$d"; true; }
# newer_than PATH FILE: FILE exists and no .done file under PATH (or PATH itself) is newer.
newer_than() { [ -e "$2" ] && [ -z "$(find "$1" \( -name "*.done" -o -name "$(basename "$1")" \) -newer "$2" 2>/dev/null | head -n 1)" ]; }
submitted=0

# job NAME CPUS "DEPENDENCIES" SCRIPT [sbatch options...]: sets job_id to NAME's queued job, or
# to a new one. A queued job is kept only if none of its dependencies was submitted anew (it would
# wait for the old ones); merge and report are never kept pending (see queued).
fresh=" "
job() {
  local stage=$1 name=$prefix-$1 cpus=$2 deps=$3 script=$4 id d
  shift 4
  case $stage in merge | report) id=$(queued "$name" replace) ;; *) id=$(queued "$name") ;; esac
  for d in $deps; do
    if [ -n "$id" ] && [[ $fresh == *" $d "* ]]; then
      scancel "$id"
      echo "slurm: cancelled $name (job $id): it waited for jobs submitted again" >&2
      id=""
    fi
  done
  if [ -n "$id" ]; then
    echo "slurm: $name is queued already: job $id" >&2
  else
    # shellcheck disable=SC2046,SC2086
    id=$(submit --job-name="$name" --cpus-per-task="$cpus" $(dep_of $deps) "$@" "$here/$script" "$out")
    submitted=$((submitted + 1))
    fresh+="$id "
    echo "slurm: submitted $name: job $id" >&2
  fi
  job_id=$id
}

# Array indices (1-based) of the words of $1 whose <prefix>-<word>.done is missing.
pending_tasks() {
  local k=0 list=""
  for w in $1; do k=$((k + 1)); [ -e "$shards/$2$w.done" ] || list+="${list:+,}$k"; done
  echo "$list"
}

anneal_job=""
if [ -n "$GN_ANNEAL" ] && [ ! -e "$shards/anneal.done" ]; then
  job anneal "$GN_CPUS_ANNEAL" "" anneal.sh --requeue
  anneal_job=$job_id
fi
tap_job=""
tasks=$(pending_tasks "$GN_GAMMAS" tap-g)
if [ -n "$tasks" ]; then
  job tap "$GN_CPUS_TAP" "$anneal_job" tap.sh --requeue --array="$tasks"
  tap_job=$job_id
fi
compress_job=""
tasks=$(pending_tasks "$GN_COMPRESS_SEEDS" compress-s)
if [ -n "$tasks" ]; then
  job compress "$GN_CPUS_COMPRESS" "" compress.sh --requeue --array="$tasks"
  compress_job=$job_id
fi

# The merge is due when a run job was submitted or a shard is newer than the last merge.
merge_job=""
if [ -n "$anneal_job$tap_job$compress_job" ] || ! newer_than "$shards" "$out/slurm/merge.done"; then
  job merge "$GN_CPUS_MERGE" "$anneal_job $tap_job $compress_job" merge.sh --requeue
  merge_job=$job_id
fi
report_job=""
if [ -n "$merge_job" ] || ! newer_than "$out/slurm/merge.done" "$out/report.html"; then
  job report "$GN_CPUS_REPORT" "$merge_job" report.sh --requeue
  report_job=$job_id
fi

if [ "$submitted" -eq 0 ] && [ -z "$report_job" ]; then
  echo "slurm: $GN_PRESET is complete, nothing to submit: $out/report.html"
  exit 0
fi
echo "slurm: jobs anneal=${anneal_job:--} tap=${tap_job:--} compress=${compress_job:--} merge=${merge_job:--} report=${report_job:--} ($submitted submitted)"
echo "slurm: shards in $shards, logs in $out/logs, merged database $out/results.db"
echo "slurm: report (when the jobs are done): $out/report.html"
