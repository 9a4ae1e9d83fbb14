#!/usr/bin/env bash
# The rough-contact scene over MPI ranks: examples/friction-rough/in.friction-rough on a face
# of 128 x 16 columns (37,936 particles; tribo_sph.rough --a 0.5 --nx 128 --ny 16 --ridged
# --rms 0.5 --seed 1), settled for 0.003 us and slid 0.03 um.  Timed, in alternating rounds:
# 1 rank, 2 ranks on LAMMPS's even grid and 2 ranks with 'balance shift' (-var balance shift);
# speeds from the slide's run alone.  Then the balance on 4 and 8 ranks (oversubscribed here,
# so untimed): the spread max/avg of the particles per rank with and without the shift (the
# Pair timer's spread says nothing here: the pairs' own communications inside it make every
# rank wait for the slowest).  The CPU model is printed first.
#   bench/parallel/run-contact.sh [rounds (3)]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
rounds=${1:-3}
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(getconf _NPROCESSORS_ONLN) cores; $rounds rounds"
root=()
[ "$(id -u)" = 0 ] && root=(--allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 -m tribo_sph.rough rough.data --a 0.5 --nx 128 --ny 16 --ridged --rms 0.5 \
  --seed 1 | tail -1
# the last run's speed (the slide) and the particles' max/avg over the ranks
scene() {    # ranks balance
  local np=$1 bal=$2 out
  out="run$np$bal"
  mkdir -p "$out"
  OMP_NUM_THREADS=1 mpirun "${root[@]}" --oversubscribe -np "$np" "$LMP" \
    -in "$top/examples/friction-rough/in.friction-rough" -var data rough.data -var settle 0.003 \
    -var slide 0.03 -var balance "$bal" -var out "$out" -log "$out/log.lammps" -screen none
  local log="$out/log.lammps"
  local s n
  s=$(grep 'atom-step/s' "$log" | tail -1 | grep -oE '[0-9.]+ [kM]atom-step/s' |
      awk '{print ($2 ~ /^M/) ? $1 * 1000 : $1}')
  n=$(grep -A0 '^Nlocal:' "$log" | tail -1 | awk '{printf "%.3f", $4 / $2}')
  echo "$s $n"
}
declare -A speeds
for r in $(seq "$rounds"); do
  line="round $r:"
  for c in "1 none" "2 none" "2 shift"; do
    read -r np bal <<<"$c"
    read -r s _ < <(scene "$np" "$bal")
    speeds[$np$bal]="${speeds[$np$bal]:-} $s"
    line="$line $np/$bal $s"
  done
  echo "$line katom-step/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : 0.5*(v[NR/2]+v[NR/2+1])}'; }
# shellcheck disable=SC2086
s1=$(median ${speeds[1none]}) s2=$(median ${speeds[2none]}) s3=$(median ${speeds[2shift]})
echo
echo "| layout | katom-step/s | parallel efficiency |"
echo "| --- | --- | --- |"
echo "| 1 rank | $s1 | 1.00 |"
echo "| 2 ranks, even grid | $s2 | $(awk -v a="$s2" -v b="$s1" 'BEGIN {printf "%.2f", a / b / 2}') |"
echo "| 2 ranks, balance shift | $s3 | $(awk -v a="$s3" -v b="$s1" 'BEGIN {printf "%.2f", a / b / 2}') |"
echo
echo "| ranks | balance | particles max/avg |"
echo "| --- | --- | --- |"
for np in 2 4 8; do
  for bal in none shift; do
    read -r _ n < <(scene "$np" "$bal")
    echo "| $np | $bal | $n |"
  done
done
