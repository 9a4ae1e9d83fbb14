#!/usr/bin/env bash
# The friction-rough slab (examples/friction-rough, 64 x 4 columns, 100 MPa, 10 m/s, 2 um of
# slide) without artificial viscosity: the energy budget and mu with fix tribo/sph's
# predictor ab2 at the step 0.175 a/c_L and at half of it, with the viscosity 0.5 as a
# control, and with predictor euler (the default until 24 Dec 2026); two runs at a time.
#   bench/stability/run-friction-step.sh [OUT (runs)]
# then: /usr/bin/python3 bench/stability/summarize.py OUT
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
out=$(realpath -m "${1:-$top/bench/stability/runs}")
mkdir -p "$out"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1)" | tee "$out/cpu.txt"
cd "$out"
# a private copy: LAMMPS reads its input as it goes
cp "$top/examples/friction-rough/in.friction-rough" in.friction-rough
[ -f rough.data ] || /usr/bin/python3 -m tribo_sph.rough rough.data --a 0.5 --nx 64 --ny 4 \
  --ridged --rms 0.4 --long 32 --short 2
export OMP_NUM_THREADS=1
run() {
  local d=$1; shift
  mkdir -p "$d"
  "$LMP" -in in.friction-rough -var data rough.data -var V 10 -var slide 2 -var out "$d" "$@" \
         -log "$d/log.lammps" -screen none
}
run ab2_visc0 -var visc 0 &
run ab2_visc0_halfdt -var visc 0 -var dtf 0.0875 &
wait
run ab2_visc05 -var visc 0.5 &
run euler_visc0 -var visc 0 -var predictor euler &
wait
