#!/usr/bin/env bash
# The coupled model (a thin SPH layer on fix tribo/halfspace) against a full-depth SPH run of
# the same scene, on one rank: the wall time of the whole run and the error against the
# closed form, in alternating rounds, with the CPU model.
#   Hertz's line contact (examples/contact-mechanics/in.hertz) at m 4 and 6: the layer of
#   hl 6 m spacings on a held base (the full-depth reference) against hl 2 on the half-space
#   (and hl 2 on a held base, the thin layer without it); python3 -m tribo_sph.hertz.
#   The sinusoidal pressure (examples/halfspace/in.layer): 64 layers on a held base against
#   8 on the half-space; python3 -m tribo_sph.halfspace.
#   bench/halfspace/run-cost.sh OUT [rounds (2)]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$top/build/env.sh"
out=${1:?usage: bench/halfspace/run-cost.sh OUT [rounds]}
rounds=${2:-2}
mkdir -p "$out"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1); $rounds rounds, wall seconds of each run"
cases=("hertz m4 rigid 6" "hertz m4 halfspace 2" "hertz m4 rigid 2"
       "hertz m6 rigid 6" "hertz m6 halfspace 2" "hertz m6 rigid 2"
       "layer nz64 rigid" "layer nz8 halfspace")
for r in $(seq "$rounds"); do
  line="round $r:"
  for c in "${cases[@]}"; do
    read -r scene res base hl <<<"$c"
    d=$out/$scene-$res-$base${hl:+-$hl}
    mkdir -p "$d"
    t0=$(date +%s.%N)
    if [ "$scene" = hertz ]; then
      (cd "$d" && OMP_NUM_THREADS=1 "$LMP" -in "$top/examples/contact-mechanics/in.hertz" \
         -var m "${res#m}" -var base "$base" -var hl "$hl" -var out . -screen none)
    else
      (cd "$d" && OMP_NUM_THREADS=1 "$LMP" -in "$top/examples/halfspace/in.layer" \
         -var nz "${res#nz}" -var base "$base" -var out . -screen none)
    fi
    t1=$(date +%s.%N)
    line="$line $scene/$res/$base${hl:+/$hl} $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}')"
  done
  echo "$line"
done
export PYTHONPATH=$top/python
/usr/bin/python3 -m tribo_sph.hertz "$out"/hertz-*
/usr/bin/python3 -m tribo_sph.halfspace "$out"/layer-* | grep -v "^  depth"
