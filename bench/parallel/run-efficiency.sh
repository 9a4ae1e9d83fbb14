#!/usr/bin/env bash
# Parallel efficiency on this machine: the reference block (bench/in.block, stress and
# conduction) at 25,215 and 100,860 particles, on 1 rank, 2 MPI ranks x 1 thread and 1 rank x
# 2 OpenMP threads, for pair tribo/sph (double and mixed), MACHDYN's smd/ulsph (no OpenMP
# variant) and stock lj/cut at the same neighbour count (parallel/in.lj: LAMMPS's own
# parallel efficiency here, the control).  Alternating rounds; prints katom-step/s per round,
# the medians, the efficiencies (speed-up / 2) and, from the last round's 2-rank runs, the
# share of the loop in Pair, Comm, Modify and Neigh (the styles' own communications are inside
# Pair and Modify; Comm is LAMMPS's x, v and f).  The CPU model is printed first.
#   bench/parallel/run-efficiency.sh [rounds (3)] [steps at 25k (50)]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
rounds=${1:-3} nsteps=${2:-50}
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(getconf _NPROCESSORS_ONLN) cores; $rounds rounds"
root=()
[ "$(id -u)" = 0 ] && root=(--allow-run-as-root)
speed_of() { grep -oE '[0-9.]+ [kM]atom-step/s' <<<"$1" | awk '{print ($2 ~ /^M/) ? $1 * 1000 : $1; exit}'; }
# the %total of a timer row
share_of() { awk -v row="$2" '$1 == row && $2 == "|" {print $NF; exit}' <<<"$1"; }

cases=("tribo -in in.tribo" "tribo-mixed -in in.tribo -var precision mixed"
       "ulsph -in in.ulsph" "lj -in parallel/in.lj")
layouts=(r1 r2 t2)
declare -A speeds profile
cd "$top/bench"
run_case() {    # size layout name args...
  local nx=$1 layout=$2 name=$3; shift 3
  local st=$(( nsteps * 25215 / (nx * nx * 15) )); [ $st -ge 10 ] || st=10
  local args=("$@" -var nx "$nx" -var ny "$nx" -var nsteps "$st" -log none -echo none)
  local out
  case $layout in
    r1) out=$(OMP_NUM_THREADS=1 "$LMP" "${args[@]}" 2>&1) ;;
    r2) out=$(OMP_NUM_THREADS=1 mpirun "${root[@]}" -np 2 "$LMP" "${args[@]}" 2>&1) ;;
    t2) out=$(OMP_NUM_THREADS=2 "$LMP" "${args[@]}" -sf omp -pk omp 2 2>&1) ;;
  esac
  local s
  s=$(speed_of "$out") || true
  [ -n "$s" ] || { echo "run-efficiency: failed: $layout $*" >&2; tail -5 <<<"$out" >&2; exit 1; }
  speeds[$nx/$name/$layout]="${speeds[$nx/$name/$layout]:-} $s"
  if [ "$layout" = r2 ]; then
    profile[$nx/$name]="Pair $(share_of "$out" Pair) %, Comm $(share_of "$out" Comm) %, Modify $(share_of "$out" Modify) %, Neigh $(share_of "$out" Neigh) %"
  fi
  printf ' %s/%s %s' "$name" "$layout" "$s"
}
for r in $(seq "$rounds"); do
  for nx in 41 82; do
    printf 'round %d, %d particles:' "$r" $((nx * nx * 15))
    for c in "${cases[@]}"; do
      read -r name args <<<"$c"
      for layout in "${layouts[@]}"; do
        [ "$name" = ulsph ] && [ "$layout" = t2 ] && continue
        # shellcheck disable=SC2086
        run_case "$nx" "$layout" "$name" $args
      done
    done
    echo
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : 0.5*(v[NR/2]+v[NR/2+1])}'; }
echo
echo "| particles | style | 1 rank | 2 ranks x 1 thread | efficiency | 1 rank x 2 threads | efficiency | 2-rank profile |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for nx in 41 82; do
  for c in "${cases[@]}"; do
    read -r name _ <<<"$c"
    # shellcheck disable=SC2086
    s1=$(median ${speeds[$nx/$name/r1]}) s2=$(median ${speeds[$nx/$name/r2]})
    e2=$(awk -v a="$s2" -v b="$s1" 'BEGIN {printf "%.2f", a / b / 2}')
    if [ -n "${speeds[$nx/$name/t2]:-}" ]; then
      # shellcheck disable=SC2086
      st=$(median ${speeds[$nx/$name/t2]})
      et=$(awk -v a="$st" -v b="$s1" 'BEGIN {printf "%.2f", a / b / 2}')
    else
      st="-" et="-"
    fi
    echo "| $((nx * nx * 15)) | $name | $s1 | $s2 | $e2 | $st | $et | ${profile[$nx/$name]} |"
  done
done
