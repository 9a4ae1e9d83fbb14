#!/usr/bin/env bash
# The host LAMMPS: the right version, the PLUGIN package, its own liblammps (RPATH), and
# auto-loading of the plugin from LAMMPS_PLUGIN_PATH.
#   test_host.sh <lmp> <plugin dir> <LAMMPS version the plugin was compiled for>
set -u
lmp=$1 plugindir=$2 version=$3
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

help=$("$lmp" -h)
check "lmp reports LAMMPS $version" 'grep -q "Large-scale Atomic/Molecular Massively Parallel Simulator - $version" <<<"$help"'
check "lmp lists the PLUGIN package" 'sed -n "/Installed packages:/,/^List of individual/p" <<<"$help" | grep -qw PLUGIN'
libdir=$(cd "$(dirname "$lmp")/../lib" && pwd)
check "lmp loads its own liblammps ($libdir)" 'ldd "$lmp" | grep liblammps | grep -q "$libdir"'
out=$(cd "$(mktemp -d)" && printf 'plugin list\n' | LAMMPS_PLUGIN_PATH="$plugindir" "$lmp" -log none -nocite 2>&1)
for style in "pair style plugin tribo/sph" "pair style plugin tribo/interface" "fix style plugin tribo/sph" \
             "fix style plugin tribo/heat" "fix style plugin tribo/pt" "fix style plugin tribo/damp" \
             "compute style plugin tribo/friction" "compute style plugin tribo/temp"; do
  check "LAMMPS_PLUGIN_PATH auto-loads the $style" 'grep -q "$style" <<<"$out"'
done
[ $fail = 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit $fail
