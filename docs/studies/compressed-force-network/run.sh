#!/bin/sh
# The compressed-force-network study (README.md beside this file): compress runs along each axis,
# one netan analysis with a fine f* grid, then transition.py's table.
#
#   docs/studies/compressed-force-network/run.sh [DB] [GROUP ...]
#
# DB defaults to results/cstudy/study.db (relative to the repository root; created). GROUPs pick
# the axes to run, in the order given (default: all): base friction mono rate10 n1024 relaxed
# n2048 rate01; GROUP:S1,S2 runs only those seeds of it. Re-running resumes: compress finds a
# finished run by its parameters and skips it, netan analyses only new snapshots. At most JOBS
# (default 2) compress runs at once, under nice -n 10. ANALYSE=0 skips netan and the table.
set -eu
root=$(cd "$(dirname "$0")/../../.." && pwd)
bin=${BUILD:-$root/build}/apps
db=${1:-$root/results/cstudy/study.db}
[ $# -gt 0 ] && shift
groups=${*:-base friction mono rate10 n1024 relaxed n2048 rate01}
jobs=${JOBS:-2}
mkdir -p "$(dirname "$db")"

# START:STOP:STEP -> comma-separated phi list (4 decimals, no accumulated rounding).
grid() { python3 -c 'import sys; a, b, s = map(float, sys.argv[1].split(":")); n = round((b - a) / s); print(",".join(f"{a + k * s:.4f}" for k in range(n + 1)))' "$1"; }

# phi grids: frictionless phi_J is 0.835-0.846 at N = 512 (seed to seed), so 0.830-0.880 holds
# phi - phi_J = -0.005 ... +0.03 for every seed; with friction phi_J is lower and not known in
# advance, so the grid starts at 0.780 (mu = 0.5 jams near 0.80). Continuous snapshots cost
# only their writes; relaxed ones a relaxation each, hence the coarser grid.
mu0=$(grid 0.830:0.880:0.001)
wide=$(grid 0.780:0.880:0.002)
mono=$(grid 0.820:0.900:0.002)
coarse=$(grid 0.834:0.876:0.002)
relaxed=$(grid 0.836:0.876:0.002)

# One line per compress run: SEED N OPTIONS...
runs() {
  for spec in $groups; do
    g=${spec%%:*}
    seeds=
    case $spec in *:*) seeds=$(echo "${spec#*:}" | tr , ' ') ;; esac
    case $g in
      base) for s in ${seeds:-1 2 3 4 5}; do echo "$s 512 --mu 0 --mode continuous --phi $mu0"; done ;;
      friction) for mu in 0.1 0.5; do for s in ${seeds:-1 2 3}; do
        echo "$s 512 --mu $mu --mode continuous --phi $wide"; done; done ;;
      mono) for s in ${seeds:-1 2 3}; do
        echo "$s 512 --mu 0 --monodisperse --mode continuous --phi $mono"; done ;;
      rate10) for s in ${seeds:-1 2 3}; do
        echo "$s 512 --mu 0 --rate 0.01 --mode continuous --phi $mu0"; done ;;
      n1024) for s in ${seeds:-1 2 3}; do echo "$s 1024 --mu 0 --mode continuous --phi $coarse"; done ;;
      relaxed) for s in ${seeds:-1 2 3}; do echo "$s 512 --mu 0 --mode relaxed --phi $relaxed"; done ;;
      n2048) for s in ${seeds:-1 2}; do echo "$s 2048 --mu 0 --mode continuous --phi $coarse"; done ;;
      rate01) for s in ${seeds:-1 2}; do
        echo "$s 512 --mu 0 --rate 0.0001 --mode continuous --phi $coarse"; done ;;
      *) echo "run.sh: unknown group '$g'" >&2; exit 2 ;;
    esac
  done
}

# Each run's id, CPU (user) and wall time go to the log beside the database (a finished run
# that is found again logs its near-zero times again).
log=${db%.db}.log
runs | xargs -P "$jobs" -L 1 sh -c '
  seed=$1; n=$2; shift 2
  t=$(mktemp)
  id=$(/usr/bin/time -o "$t" -f "cpu %U s wall %e s" nice -n 10 "$0/compress/compress" \
         --db "'"$db"'" -q --seed "$seed" --n "$n" "$@")
  echo "run $id seed $seed n $n $(echo "$@" | sed "s/--phi [^ ]*/--phi .../") $(cat "$t")" >> "'"$log"'"
  rm -f "$t"
' "$bin"

[ "${ANALYSE:-1}" = 0 ] && exit 0

# f* every 0.02 from 0 to 3: the transition spans 0.9-1.8, so 0.1 would give 3-5 points on it.
fstar=$(python3 -c 'print(",".join(f"{k * 0.02:.2f}" for k in range(151)))')
nice -n 10 "$bin/netan/netan" analyze --db "$db" --fstar "$fstar" -j "$jobs" -q
python3 "$root/docs/studies/compressed-force-network/transition.py" "$db" --markdown
