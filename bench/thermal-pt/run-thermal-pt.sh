#!/usr/bin/env bash
# Thermally activated Prandtl-Tomlinson friction (bench/thermal-pt/in.thermal-pt) against
# Sang, Dube and Grant (PRL 87, 174301, 2001): the speed sweep at 300 K (window runs, 256
# walkers), a T ~ 0 reference (1 K), a second temperature (150 K), one steady-cycle run at
# 300 K (the time-averaged friction, and the window protocol checked against steady sliding),
# then the analysis (thermal_pt_study.py analyse: the numpy 1-D Langevin reference, the fit,
# doc/results/thermal_pt.dat and thermal_pt.png).
# One LAMMPS process at a time, 1 core (OMP_NUM_THREADS=1).  About 5 min of LAMMPS and 2 min
# of numpy on an AMD EPYC core.
#   bench/thermal-pt/run-thermal-pt.sh [RUNROOT (default /tmp/thermal-pt-runs)]
# Complete runs in RUNROOT (a log with 'Total wall time') are kept; remove RUNROOT to redo.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
source "$top/build/env.sh"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
root=${1:-/tmp/thermal-pt-runs}
mkdir -p "$root"
study="/usr/bin/python3 $here/thermal_pt_study.py"

run_lmp() {   # name, then the -var arguments
  local name=$1; shift
  local dir="$root/$name"
  if [ -f "$dir/log.lammps" ] && grep -q '^Total wall time' "$dir/log.lammps"; then
    echo "keep $name"; return 0
  fi
  rm -rf "$dir"; mkdir -p "$dir"
  local t0=$(date +%s.%N)
  (cd "$dir" && "$LMP" -in "$here/in.thermal-pt" "$@" -var out . -log log.lammps -screen none)
  printf "%-22s %6.1f s\n" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)"
}

window() {    # T, V (m/s), number of windows
  run_lmp "w_T$1_V$2" $($study vars "$2" "$1" "$3")
}

# 300 K: 0.01 to 3 m/s (the fit takes the speeds with an SDG slip barrier >= 1.5 kT)
for vw in 0.01:1 0.02:1 0.05:2 0.1:2 0.2:3 0.5:4 1:4 3:4; do
  window 300 "${vw%%:*}" "${vw##*:}"
done
# T ~ 0: 1 K
for vw in 0.01:2 0.1:2 1:2; do
  window 1 "${vw%%:*}" "${vw##*:}"
done
# a second temperature
for vw in 0.01:1 0.1:2 1:4; do
  window 150 "${vw%%:*}" "${vw##*:}"
done
# steady sliding at 300 K, 1 m/s: 5.5 periods of a = 0.25 nm (1.375 ns)
run_lmp c_T300_V1 -var mode cycles -var V 1 -var T 300 -var nsteps 275000 -var nd 250 \
  -var nf 250 -var seed 9137

$study analyse "$root"
