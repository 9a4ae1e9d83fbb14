#!/bin/bash
# The moving-source check: examples/moving-source/in.moving-source at Peclet numbers 0.3-30
# and resolutions l/a = 4, 8, 16 (the cost grows as (l/a)^4: the finest only where it stays
# under minutes), two runs at a time, then the table and the figure (doc/results/jaeger.dat, jaeger.png).
#   bench/jaeger/run-jaeger.sh [STUDYDIR]          (default /tmp/tribo-jaeger)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
study=${1:-/tmp/tribo-jaeger}
lmp=${LMP:?source build/env.sh first (it sets LMP, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS)}
mkdir -p "$study"
runs=()
for pe in 0.3 1 3 10 30; do runs+=("$pe 4"); done
for pe in 1 3 10 30; do runs+=("$pe 8"); done
for pe in 3 10 30; do runs+=("$pe 16"); done
one() {
  local pe=$1 res=$2 out=$study/Pe$1_res$2
  [ -f "$out/done" ] && return 0
  mkdir -p "$out"
  (cd "$out" && OMP_NUM_THREADS=1 "$lmp" -in "$top/examples/moving-source/in.moving-source" -var Pe "$pe" -var res "$res" \
      -var out "$out" -log "$out/log.lammps" -screen none && touch "$out/done") &&
    echo "run-jaeger: Pe $pe res $res done" || echo "run-jaeger: Pe $pe res $res FAILED"
}
export -f one
export study here lmp
printf '%s\n' "${runs[@]}" | xargs -P 2 -L 1 bash -c 'one $0 "$@"'
MPLBACKEND=Agg /usr/bin/python3 "$here/jaeger_study.py" "$study" --out "$top/doc/results"
