#!/usr/bin/env bash
# The real contact area and the mean gap of a rigid self-affine face on the elastic half-space
# of fix tribo/halfspace (examples/halfspace/in.kappa), at p* = 0.005 to 0.05: one face drawn
# once and resampled on grids of 4, 8 and 16 spacings per short cut-off (a/lambda_s -> 0
# extrapolates the area, whose excess over the continuum grows with the contact's perimeter
# times the spacing), two seeds, a face twice as wide at 4 and 8 spacings, and the penalty's
# control (30 against 100 E* a).  Two runs at a time, one rank each (a run already done, its wall
# file there, is kept); wall seconds with the CPU model; python3 -m tribo_sph.kappa analyze
# on every run.
#   bench/halfspace/run-kappa.sh OUT
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
out=${1:?usage: bench/halfspace/run-kappa.sh OUT}
mkdir -p "$out"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
loads="0.005 0.01 0.02 0.03 0.05"
# name n base short seed penalty: the face's side is n spacings, its cut-offs L/2 and
# short L (short 1/16: 16 wavelengths across; 1/32: 32), drawn on base^2 points (one face
# per seed and width, whatever n)
cases=("w16-n256-s1 256 64 0.0625 1 30" "w16-n256-s2 256 64 0.0625 2 30"
       "w16-n128-s1 128 64 0.0625 1 30" "w16-n128-s2 128 64 0.0625 2 30"
       "w16-n64-s1 64 64 0.0625 1 30" "w16-n64-s2 64 64 0.0625 2 30"
       "w16-n128-s1-k100 128 64 0.0625 1 100" "w32-n128-s1 128 128 0.03125 1 30"
       "w32-n256-s1 256 128 0.03125 1 30" "w32-n256-s2 256 128 0.03125 2 30"
       "w32-n128-s2 128 128 0.03125 2 30")
run_case() {
  read -r name n base short seed pen <<<"$1"
  local d=$out/$name
  mkdir -p "$d"
  local v
  v=$(cd "$d" && /usr/bin/python3 -m tribo_sph.kappa rough face.data --n "$n" --base "$base" \
        --short "$short" --seed "$seed")
  local t0 t1
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  (cd "$d" && OMP_NUM_THREADS=1 "$LMP" -in "$top/examples/halfspace/in.kappa" $v \
     -var loads $loads -var penalty "$pen" -var dump no -var out . -screen none)
  t1=$(date +%s.%N)
  echo "$name: $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}') s" > "$d/wall"
}
# two queues, one per core, the longest runs first; a run with its wall file is not redone
queue() {
  for ((k = $1; k < ${#cases[@]}; k += 2)); do
    read -r name _ <<<"${cases[k]}"
    [ -f "$out/$name/wall" ] || run_case "${cases[k]}"
  done
}
queue 0 &
queue 1 &
wait
for c in "${cases[@]}"; do
  read -r name _ <<<"$c"
  cat "$out/$name/wall"
  /usr/bin/python3 -m tribo_sph.kappa analyze "$out/$name"
done
