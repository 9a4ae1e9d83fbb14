#!/usr/bin/env bash
# The cost of pair tribo/sph's kernel gradient correction on the reference block
# (bench/in.tribo: 25,215 particles, stress and conduction, 1 rank), in alternating rounds of
# correction none, gradient and full, in double and mixed precision.  Prints katom-step/s per
# round, the medians and their ratios to none, and the CPU model.
#   bench/correction/run-cost.sh [rounds (5)] [steps (50)]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
rounds=${1:-5} nsteps=${2:-50}
speed_of() { grep -oE '[0-9.]+ [kM]atom-step/s' <<<"$1" | awk '{print ($2 ~ /^M/) ? $1 * 1000 : $1; exit}'; }
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1); $nsteps steps, $rounds rounds (katom-step/s)"
cases=("double none" "double gradient" "double full" "mixed none" "mixed gradient" "mixed full")
declare -A speeds
cd "$top/bench"
for r in $(seq "$rounds"); do
  line="round $r:"
  for k in "${!cases[@]}"; do
    read -r prec corr <<<"${cases[$k]}"
    out=$(OMP_NUM_THREADS=1 "$LMP" -in in.tribo -var nsteps "$nsteps" -var precision "$prec" \
          -var correction "$corr" -log none -echo none 2>&1)
    s=$(speed_of "$out")
    speeds[$k]="${speeds[$k]:-} $s"
    line="$line $prec/$corr $s"
  done
  echo "$line"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : 0.5*(v[NR/2]+v[NR/2+1])}'; }
for k in "${!cases[@]}"; do
  read -r prec corr <<<"${cases[$k]}"
  base=$([ "$prec" = double ] && echo 0 || echo 3)
  m=$(median ${speeds[$k]}) m0=$(median ${speeds[$base]})
  echo "median $prec/$corr: $m katom-step/s, $(awk -v a="$m0" -v b="$m" 'BEGIN {printf "%.3f", b / a}') of $prec/none"
done
