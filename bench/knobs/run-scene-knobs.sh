#!/usr/bin/env bash
# Knob study on the paper's scene (examples/friction-iron, Case 2 at 50 m/s, the first 5 um
# of the slide, 2 MPI ranks): mu and the L4 temperature rise for each setting against the
# finest (kernel cutoff 4h, dt 15 ps), and the cost (LAMMPS's loop time).
#   bench/knobs/run-scene-knobs.sh [RUNS_DIR (default /tmp/tribo-scene-knobs)] [LENGTH (5 um)]
# writes RUNS_DIR/scene-knobs.md and doc/performance-scene-knobs.png; a run already complete
# in RUNS_DIR (its log has a Loop time line) is kept: delete its directory to redo it
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
source "$top/build/env.sh"
runs=${1:-/tmp/tribo-scene-knobs}
length=${2:-5}
mkdir -p "$runs"
launch=(mpirun -np 2)
[ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
# name kcut hmode dt(us) [mode: sph (default) or rigid, in.friction-iron's -var mode
# [precision of pair tribo/sph's terms: double (default) or mixed]]; the first is the reference
settings="finest-cut4-dt15ps 4 fixed 1.5e-5
study-cut3-dt50ps 3 fixed 5e-5
cut1.4 1.4 fixed 5e-5
cut2.5 2.5 fixed 5e-5
cut4 4 fixed 5e-5
h-adaptive 3 adaptive 5e-5
dt15ps 3 fixed 1.5e-5
dt30ps 3 fixed 3e-5
dt70ps 3 fixed 7e-5
rigid-dt200ps 3 fixed 2e-4 rigid
rigid-dt400ps 3 fixed 4e-4 rigid
rigid-dt600ps 3 fixed 6e-4 rigid
rigid-dt800ps 3 fixed 8e-4 rigid
mixed-cut3-dt50ps 3 fixed 5e-5 sph mixed"
while read -r name kcut hmode dt mode prec; do
  mode=${mode:-sph}
  prec=${prec:-double}
  d=$runs/$name
  mkdir -p "$d"
  # keep a complete run only if it had this setting and this length
  if grep -qs "^Loop time" "$d/log.lammps" &&
     [ "$(cat "$d/setting.txt" 2>/dev/null)" = "$name $kcut $hmode $dt $mode $prec" ] &&
     [ "$(cat "$d/length.txt" 2>/dev/null)" = "$length" ]; then
    echo "run-scene-knobs: $name kept from an earlier run"
    continue
  fi
  echo "$name $kcut $hmode $dt $mode $prec" > "$d/setting.txt"
  echo "$length" > "$d/length.txt"
  # mpirun reads standard input: keep it off the list of settings
  if (cd "$top/examples/friction-iron" && "${launch[@]}" "$LMP" -in in.friction-iron -var case 2 \
        -var V 50 -var length "$length" -var dt "$dt" -var kcut "$kcut" -var hmode "$hmode" \
        -var mode "$mode" -var precision "$prec" \
        -var out "$d" -log "$d/log.lammps" -screen none < /dev/null); then
    echo "run-scene-knobs: $name done"
  else
    echo "run-scene-knobs: $name stopped (see $d/log.lammps)"
  fi
  rm -f "$d"/snap.*.dump "$d"/restart.* "$d"/final.restart
done <<< "$settings"
/usr/bin/python3 "$here/scene_knobs.py" "$runs" "$runs/scene-knobs.md" "$top/doc/performance-scene-knobs.png"
