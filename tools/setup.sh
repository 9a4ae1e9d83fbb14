#!/usr/bin/env bash
# All the set-up TRIBO-SPH needs on a fresh Debian 12 machine:
#   1. Debian packages (installed when run as root; otherwise the apt-get line is printed),
#   2. stock LAMMPS 4 Feb 2025 with PLUGIN, built once into ~/.cache/tribo-sph (tools/build-lammps.sh),
#   3. the plugin and the tests, built in ./build.
# Writes build/env.sh, which sets LMP, LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

pkgs=(build-essential cmake ninja-build xz-utils ca-certificates
      libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev libyaml-cpp-dev
      liblapack-dev libblas-dev libfftw3-dev libfftw3-mpi-dev libpng-dev libjpeg-dev zlib1g-dev
      python3 python3-numpy python3-scipy python3-matplotlib
      python3-sphinx python3-myst-parser libjs-mathjax chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "setup: these Debian packages are missing; install them as root with:"
    echo "  apt-get install -y --no-install-recommends ${missing[*]}"
    exit 1
  fi
fi

prefix=$("$top/tools/build-lammps.sh" "${TRIBO_SPH_LAMMPS:-stable}" | tail -n 1)

build=$top/build
# configure once per LAMMPS: afterwards cmake --build re-runs it where a CMakeLists.txt changed
if ! grep -qsx "LAMMPS_ROOT:PATH=$prefix" "$build/CMakeCache.txt" || [ ! -f "$build/build.ninja" ]; then
  cmake -S "$top" -B "$build" -G Ninja -D "LAMMPS_ROOT=$prefix" >"$top/build.cmake.log" 2>&1 ||
    { cat "$top/build.cmake.log"; exit 1; }
  rm -f "$top/build.cmake.log"
fi
cmake --build "$build" -j "${TRIBO_SPH_JOBS:-$(nproc)}"

cat > "$build/env.sh" <<ENV
export LMP="$prefix/bin/lmp"
export LAMMPS_PLUGIN_PATH="$build"
export LAMMPS_POTENTIALS="$top/potentials"
export PYTHONPATH="$top/python\${PYTHONPATH:+:\$PYTHONPATH}"
export OMP_NUM_THREADS=\${OMP_NUM_THREADS:-1}
ENV
echo "setup: LAMMPS in $prefix, plugin $build/tribosphplugin.so; source build/env.sh to use them"
