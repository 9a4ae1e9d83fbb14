#!/usr/bin/env bash
# The C++ tests (ctest label cpp: the GoogleTest executables, which run LAMMPS in-process with
# the plugin) under AddressSanitizer and UndefinedBehaviorSanitizer, in build-asan/: any report
# (a leak, an overflow, undefined behaviour) fails its test.  test_plugin (loading refused for
# a wrong version or instruction set) is left out.  Needs tools/setup.sh first (the
# LAMMPS it configured in build/ is reused).  CI runs it after the test suite (.ci/run).
#   tools/run-sanitized.sh [ctest arguments ...]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prefix=$(sed -n 's/^LAMMPS_ROOT:PATH=//p' "$top/build/CMakeCache.txt" 2>/dev/null || true)
[ -n "$prefix" ] || { echo "run-sanitized: run tools/setup.sh first (no LAMMPS_ROOT in build/)" >&2; exit 1; }
build=$top/build-asan
if ! grep -qsx "LAMMPS_ROOT:PATH=$prefix" "$build/CMakeCache.txt" || [ ! -f "$build/build.ninja" ]; then
  cmake -S "$top" -B "$build" -G Ninja -D "LAMMPS_ROOT=$prefix" -D TRIBO_SPH_SANITIZE=on \
    >"$top/build-asan.cmake.log" 2>&1 || { cat "$top/build-asan.cmake.log"; exit 1; }
  rm -f "$top/build-asan.cmake.log"
fi
# the plugin, its scalar pair loop and the test executables of label cpp; not test_plugin's
# variants that only refuse to load (a wrong version, a missing instruction set), which would
# double the build under the sanitizers for code that the other tests run anyway
mapfile -t tests < <(ctest --test-dir "$build" -N -L cpp | sed -n 's/^ *Test *#[0-9]*: //p' | grep -v '^test_plugin')
mapfile -t targets < <(printf '%s\n' "${tests[@]}" | sed -e 's/^test_yaml_styles_.*/test_yaml_styles/' \
                         -e 's/_np[0-9]*$//' -e 's/_omp$//' -e 's/_scalar$//' | sort -u)
cmake --build "$build" -j "${TRIBO_SPH_JOBS:-$(nproc)}" --target tribosphplugin tribosph_scalar "${targets[@]}"
ctest --test-dir "$build" -L cpp -E '^test_plugin' --output-on-failure "$@"
