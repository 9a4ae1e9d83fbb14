#!/usr/bin/env bash
# Are the quick scenes unchanged?  Runs the friction-iron quick scene (SPH bodies, and rigid
# at dt 4e-4) and the friction-contact quick scene on 2 ranks with another revision's plugin
# and inputs and with this tree's, and compares their output files byte for byte.
#   bench/compare-scenes.sh OTHER_TREE [OTHER_PLUGIN_DIR (OTHER_TREE/build)]
# e.g. git worktree add /tmp/old e6aab9a, build its plugin there (cmake -S /tmp/old -B
# /tmp/old/build -D LAMMPS_ROOT=... -D ENABLE_TESTING=off), then bench/compare-scenes.sh /tmp/old
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$top/build/env.sh"
other=$(realpath "$1") otherplugin=$(realpath "${2:-$1/build}")
out=$(mktemp -d)
mpi=(mpirun --oversubscribe -np 2)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
run() {    # name plugin-dir tree input vars...
  local name=$1 pdir=$2 tree=$3 input=$4; shift 4
  mkdir -p "$out/$name"
  (cd "$out/$name" && LAMMPS_PLUGIN_PATH=$pdir "${mpi[@]}" "$LMP" -in "$tree/examples/$input" \
     -var out "$out/$name" -screen none -log "$out/$name/log.lammps" "$@" >/dev/null 2>&1) ||
    echo "$name: the run failed (see $out/$name/log.lammps)"
}
status=0
for scene in "iron friction-iron/in.friction-iron" "rigid friction-iron/in.friction-iron -var mode rigid -var dt 4e-4" \
             "contact friction-contact/in.friction-contact"; do
  set -- $scene
  name=$1 input=$2; shift 2
  run "${name}_other" "$otherplugin" "$other" "$input" -var quick 1 "$@"
  run "${name}_this" "$top/build" "$top" "$input" -var quick 1 "$@"
  for f in $(cd "$out/${name}_other" && ls *.dat); do
    if cmp -s "$out/${name}_other/$f" "$out/${name}_this/$f"; then echo "$name $f: identical"
    else echo "$name $f: DIFFERS"; status=1; fi
  done
done
rm -rf "$out"
exit $status
