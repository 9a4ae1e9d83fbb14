#!/usr/bin/env bash
# Two builds of the plugin side by side on the reference block (bench/in.tribo, stress and
# conduction, one rank), in alternating rounds of one run each: the speed of each round and
# the medians, with this machine's CPU model.  For "does this change cost speed": build the
# other revision's plugin in a directory of its own and name both.
#   bench/ab-plugins.sh DIR_A DIR_B [rounds (7)] [steps (50)]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$top/build/env.sh"
a=$1 b=$2 rounds=${3:-7} nsteps=${4:-50}
speed_of() { grep -oE '[0-9.]+ [kM]atom-step/s' <<<"$1" | awk '{print ($2 ~ /^M/) ? $1 * 1000 : $1; exit}'; }
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1); $nsteps steps, $rounds rounds (katom-step/s)"
cd "$top/bench"
sa=() sb=()
for r in $(seq "$rounds"); do
  for side in a b; do
    dir=$a; [ $side = b ] && dir=$b
    out=$(LAMMPS_PLUGIN_PATH=$dir OMP_NUM_THREADS=1 "$LMP" -in in.tribo -var nsteps "$nsteps" -log none -echo none 2>&1)
    s=$(speed_of "$out")
    [ $side = a ] && sa+=("$s") || sb+=("$s")
  done
  echo "round $r: A ${sa[-1]}  B ${sb[-1]}"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : 0.5*(v[NR/2]+v[NR/2+1])}'; }
ma=$(median "${sa[@]}") mb=$(median "${sb[@]}")
echo "median: A $ma  B $mb  B/A $(awk -v a="$ma" -v b="$mb" 'BEGIN {printf "%.4f", b / a}')"
