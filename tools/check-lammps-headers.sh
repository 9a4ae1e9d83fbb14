#!/usr/bin/env bash
# Compiles every source file of the plugin (src/TRIBO-SPH/**/*.cpp) with -fsyntax-only against
# the headers of a stock LAMMPS, without building that LAMMPS: catches changes of LAMMPS's API
# (a new argument, a removed member) in seconds.  The source comes from Debian's source package,
# fetched, verified and cached as tools/build-lammps.sh does (its --source-only mode), so a
# second run needs no network and takes seconds.  Prints one line per file and a summary; exits
# 1 if a file does not compile.
#
#   tools/check-lammps-headers.sh [stable|unstable]     (the flavours of build-lammps.sh)
#
# The flags are those of CMakeLists.txt's plugin target at its defaults: C++17 (gnu++17),
# Release (-O3 -DNDEBUG), -fPIC, -Wall -Wextra, -fopenmp, -fopenmp-simd -march=native
# -mprefer-vector-width=512, LAMMPS_SMALLBIG, LAMMPS_OMP_COMPAT=4, TRIBO_SPH_OPENMP and the
# OPENMP variants where the host has the OPENMP package, -march=x86-64 -mtune=generic for
# tribosphplugin.cpp and tribo_sph_cpu.cpp, MPI's include path from mpicxx (as -isystem).
# Environment: CXX (default g++), TRIBO_SPH_ARCH (as the CMake option: a -march value, empty
# for the compiler's default; default native), LAMMPS_SIZES (default smallbig), TRIBO_SPH_JOBS
# (parallel compiles; default nproc).  Headers that LAMMPS generates at build time
# (lmpinstalledpkgs.h, lmpgitversion.h, style_*.h) are not in the source tree: a plugin file
# that needs one fails here, saying so.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
flavour=${1:-stable}
case "$flavour" in
  stable|unstable) ;;
  *) echo "check-lammps-headers: unknown flavour '$flavour' (use stable or unstable)" >&2; exit 2 ;;
esac
cxx=${CXX:-g++}
arch=${TRIBO_SPH_ARCH-native}
sizes=${LAMMPS_SIZES:-smallbig}
jobs=${TRIBO_SPH_JOBS:-$(nproc)}
command -v "$cxx" >/dev/null || { echo "check-lammps-headers: no compiler '$cxx'" >&2; exit 1; }

tree=$("$top/tools/build-lammps.sh" --source-only "$flavour" | tail -n 1)
lmpsrc=$tree/src
[ -f "$lmpsrc/lammpsplugin.h" ] ||
  { echo "check-lammps-headers: $lmpsrc is not a LAMMPS src directory" >&2; exit 1; }
version=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$lmpsrc/version.h")
# a tree that holds generated headers (a make build in place) would hide a need for them
for h in lmpinstalledpkgs.h lmpgitversion.h style_pair.h; do
  if [ -e "$lmpsrc/$h" ]; then
    echo "check-lammps-headers: $lmpsrc holds $h, which LAMMPS generates at build time; not a pristine source tree" >&2
    exit 1
  fi
done

# MPI's include path: Open MPI's wrapper, or pkg-config
if mpi=$(mpicxx --showme:compile 2>/dev/null); then :
elif mpi=$(pkg-config --cflags ompi-cxx 2>/dev/null || pkg-config --cflags mpich 2>/dev/null); then :
else echo "check-lammps-headers: no MPI include path (mpicxx --showme:compile, pkg-config)" >&2; exit 1; fi
# (-isystem, as CMake passes an imported target's include path: no warnings from MPI's headers)
read -r -a mpi_flags <<<"$mpi"
for k in "${!mpi_flags[@]}"; do
  case "${mpi_flags[$k]}" in -I?*) mpi_flags[$k]="-isystem${mpi_flags[$k]#-I}" ;; esac
done

plugin=$top/src/TRIBO-SPH
# (the Release build type's -O3 -DNDEBUG too: they change what the preprocessor keeps)
flags=(-fsyntax-only -std=gnu++17 -O3 -DNDEBUG -fPIC -Wall -Wextra -fopenmp -fopenmp-simd
       "-DLAMMPS_${sizes^^}" -DLAMMPS_OMP_COMPAT=4 -I "$plugin")
if [ -n "$arch" ]; then
  flags+=("-march=$arch")
  if "$cxx" -mprefer-vector-width=512 -fsyntax-only -x c++ /dev/null 2>/dev/null; then
    flags+=(-mprefer-vector-width=512)
  fi
fi
# the OPENMP variants where the host has the OPENMP package (CMakeLists.txt: TRIBO_SPH_OPENMP)
omp=0
if [ -f "$lmpsrc/OPENMP/thr_omp.h" ]; then
  omp=1
  flags+=(-DTRIBO_SPH_OPENMP -I "$plugin/OPENMP" -I "$lmpsrc/OPENMP")
fi
flags+=(-I "$lmpsrc" "${mpi_flags[@]}")

mapfile -t files < <(cd "$top" && find src/TRIBO-SPH -name '*.cpp' | LC_ALL=C sort)
[ ${#files[@]} -gt 0 ] || { echo "check-lammps-headers: no src/TRIBO-SPH/**/*.cpp" >&2; exit 1; }
echo "check-lammps-headers: ${#files[@]} files of src/TRIBO-SPH against LAMMPS $version ($flavour, $lmpsrc)"
echo "check-lammps-headers: $cxx ${flags[*]}"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() {
  local i=$1 f=$2 extra=() start
  case "$f" in
    src/TRIBO-SPH/tribosphplugin.cpp|src/TRIBO-SPH/tribo_sph_cpu.cpp)
      # compiled for the generic target (CMakeLists.txt), after the target's -march
      [ "$(uname -m)" = x86_64 ] && extra=(-march=x86-64 -mtune=generic) ;;
  esac
  start=$(date +%s.%N)
  if (cd "$top" && "$cxx" "${flags[@]}" "${extra[@]}" "$f") >"$tmp/$i.log" 2>&1; then
    echo 0 >"$tmp/$i.rc"
  else
    echo 1 >"$tmp/$i.rc"
  fi
  echo "$start $(date +%s.%N)" | awk '{printf "%.1f", $2 - $1}' >"$tmp/$i.time"
}
for i in "${!files[@]}"; do
  f=${files[$i]}
  if [[ $f == src/TRIBO-SPH/OPENMP/* ]] && [ $omp = 0 ]; then
    echo skip >"$tmp/$i.rc"
    continue
  fi
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  check "$i" "$f" &
done
wait

ok=0 bad=() skipped=0 generated=()
for i in "${!files[@]}"; do
  f=${files[$i]} rc=$(cat "$tmp/$i.rc")
  if [ "$rc" = skip ]; then
    skipped=$((skipped + 1))
    echo "skipped $f (LAMMPS $version has no OPENMP package)"
    continue
  fi
  warn=$(grep -c ': warning:' "$tmp/$i.log" || true)
  note=""
  [ "$warn" -gt 0 ] && note=", $warn warnings"
  if [ "$rc" = 0 ]; then
    ok=$((ok + 1))
    echo "ok      $f ($(cat "$tmp/$i.time") s$note)"
  else
    bad+=("$f")
    echo "FAILED  $f ($(cat "$tmp/$i.time") s$note)"
    if grep -Eq '(lmpinstalledpkgs|lmpgitversion|style_[a-z_]+)\.h: No such file' "$tmp/$i.log"; then
      generated+=("$f")
      echo "        (it needs a header LAMMPS generates at build time)"
    fi
    sed 's/^/    /' "$tmp/$i.log"
  fi
done
summary="${ok} of $((${#files[@]} - skipped)) files compile against LAMMPS $version ($flavour)"
[ $skipped -gt 0 ] && summary+=", $skipped skipped"
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-lammps-headers: $summary; FAILED: ${bad[*]##*/}"
  [ ${#generated[@]} -gt 0 ] &&
    echo "check-lammps-headers: these need headers LAMMPS generates at build time: ${generated[*]##*/}"
  exit 1
fi
echo "check-lammps-headers: $summary"
