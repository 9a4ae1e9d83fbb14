#!/usr/bin/env bash
# The oscillating plate (examples/correction/in.plate) for every form of pair tribo/sph's
# kernel gradient at three resolutions (4, 6, 8 particles across the thickness), 1.5 periods,
# and 5 periods at the coarse one for the energy; two runs at a time; then the table.
#   ./run-plate.sh                      # writes plate_<form>_<nh>_<periods>.dat here
#   FORMS="gradient" NHS="4" TLSPH=no ./run-plate.sh
set -euo pipefail
cd "$(dirname "$0")"
[ -f ../../build/env.sh ] && source ../../build/env.sh
LMP=${LMP:?set LMP to a LAMMPS binary}
FORMS=${FORMS:-"none gradient full"}
NHS=${NHS:-"4 6 8"}
EXTRA=${EXTRA:-""}    # in.plate's defaults: visc 0.1, astress 0.3
export OMP_NUM_THREADS=1
echo "# CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
jobs_list=()
for f in $FORMS; do
  for nh in $NHS; do jobs_list+=("$f $nh 1.5"); done
  jobs_list+=("$f 4 5")
done
for j in "${jobs_list[@]}"; do
  read -r f nh per <<< "$j"
  out=plate_${f}_${nh}_${per}
  $LMP -in ../../examples/correction/in.plate -var correction "$f" -var nh "$nh" \
       -var periods "$per" $EXTRA -var out "$out.dat" -log "log.$out" -screen none &
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 2; done
done
wait
/usr/bin/python3 ../../examples/correction/plate_period.py plate_*.dat
# smd/tlsph on the same plate (in 2-d plane strain; it reports no potential energy, so its
# energy drift is not measured); TLSPH=no leaves it out
[ "${TLSPH:-yes}" = yes ] || exit 0
for nh in $NHS; do
  $LMP -in in.plate-tlsph -var nh "$nh" -var periods 1.5 -var out "plate_tlsph_$nh.dat" \
       -log "log.plate_tlsph_$nh" -screen none
done
/usr/bin/python3 ../../examples/correction/plate_period.py plate_tlsph_*.dat
