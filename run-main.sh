#!/usr/bin/env bash
# Command 1: all the set-up, then the main job: the paper's Case 2 at 50 m/s over the full
# 55.575 um slide (examples/friction-iron), with LAMMPS's thermo output and a progress line,
# then the run's summary (mu, stick-slip spacing, layer temperature rises) and its figures.
#
#   ./run-main.sh                 slider and substrate as rigid bodies with SPH heat conduction
#                                 inside, dt = 4e-4 us (under a minute; its accuracy against
#                                 SPH bodies over the whole slide: doc/performance.md)
#   ./run-main.sh --sph           the bodies as SPH solids, dt = 5e-5 us (as the study in
#                                 doc/results.md; about 10 minutes on 2 cores)
#   ./run-main.sh --quick         the first 2 a_CG of the slide
#   ./run-main.sh --dt 3e-5       another time step (us)
# A killed run resumes from its last restart file when started again with the same options;
# a finished one is not redone (remove its directory to rerun).
# Output: examples/friction-iron/runs-main[-sph][-quick]/case2_V50/ (TRIBO_SPH_MAIN_DIR moves it).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
quick=() dt="" mode=rigid
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=(--quick) ;;
    --sph) mode=sph ;;
    --rigid) mode=rigid ;;
    --dt) [ $# -ge 2 ] || { echo "run-main: --dt needs a time step (us)" >&2; exit 2; }
          dt=$2; shift ;;
    -h|--help) sed -n '2,/^set -e/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "run-main: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$dt" ]; then
  if [ "$mode" = rigid ]; then dt=4e-4; else dt=5e-5; fi
fi
suffix=""
[ "$mode" = sph ] && suffix=-sph
"$top/tools/setup.sh"
source "$top/build/env.sh"
here=$top/examples/friction-iron
main=${TRIBO_SPH_MAIN_DIR:-$here/runs-main$suffix${quick:+-quick}}
if [ "$mode" = rigid ]; then bodies="rigid bodies"; else bodies="SPH bodies"; fi
echo "run-main: Case 2, V = 50 m/s, $bodies, dt = $dt us${quick:+, quick}; output in $main/case2_V50"
STUDY_DIR=$main "$here/run-study" --only case2_V50 --dt "$dt" --verbose "${quick[@]}" --mode "$mode"
/usr/bin/python3 "$here/analyze.py" --single "$main/case2_V50" --outdir "$main/case2_V50/analysis"
