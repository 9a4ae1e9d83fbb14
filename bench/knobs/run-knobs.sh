#!/usr/bin/env bash
# Knob study of pair tribo/sph: error against cost for the kernel cutoff, fixed or adaptive
# h, the particle spacing, the time step (courant factor of fix tribo/sph's CFL estimate) and
# the precision of the pair terms,
# on 1-D heat conduction (erf solution) and the elastic wave speed (theory).  One core.
#   bench/knobs/run-knobs.sh [RUNS_DIR (default /tmp/tribo-knobs)]
# writes RUNS_DIR/knobs.md and doc/performance-knobs.png
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
source "$top/build/env.sh"
export LAMMPS_POTENTIALS="$here:${LAMMPS_POTENTIALS:-}"
runs=${1:-/tmp/tribo-knobs}
mkdir -p "$runs"
# name spacing cutoff h courant [precision of the pair terms: double (default) or mixed]
settings="cut1.4 0.855 1.4 fixed 0.15
cut2 0.855 2 fixed 0.15
cut2.5 0.855 2.5 fixed 0.15
cut3-default 0.855 3 fixed 0.15
cut4 0.855 4 fixed 0.15
h-adaptive 0.855 3 adaptive 0.15
spacing-a/2 0.4275 3 fixed 0.15
spacing-2a 1.71 3 fixed 0.15
courant0.05 0.855 3 fixed 0.05
courant0.3 0.855 3 fixed 0.3
mixed 0.855 3 fixed 0.15 mixed"
while read -r name a cut h c prec; do
  prec=${prec:-double}
  d=$runs/${name//\//_}
  mkdir -p "$d"
  echo "$name $a $cut $h $c $prec" > "$d/setting.txt"
  (cd "$d" && "$LMP" -in "$here/in.knob-heat" -var a "$a" -var cut "$cut" -var hmode "$h" \
     -var precision "$prec" -var out heat.dump -log log.heat -screen none &&
   "$LMP" -in "$here/in.knob-wave" -var a "$a" -var cut "$cut" -var hmode "$h" \
     -var precision "$prec" -var courant "$c" -var out wave.dat -log log.wave -screen none)
  echo "run-knobs: $name done"
done <<< "$settings"
/usr/bin/python3 "$here/knobs.py" "$runs" "$runs/knobs.md" "$top/doc/performance-knobs.png"
