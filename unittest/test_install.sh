#!/usr/bin/env bash
# cmake --install into a temporary prefix, then an example run from there with nothing but the
# installed env script, in a clean environment (env -i: PATH and a fresh HOME) and a directory
# outside the checkout; the env script's paths must point into the prefix, so that nothing of
# the checkout or the build tree can make the run pass.
#   test_install.sh <cmake> <build dir> <source dir> <html dir>
# TRIBO_SPH_TEST_LMP_ENV: 'VAR=value ...' for the lmp run only (the sanitizer runtimes)
set -u
cmake=$1 build=$(cd "$2" && pwd) src=$(cd "$3" && pwd) html=$4
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/tribo-sph-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
mkdir -p "$tmp/home" "$tmp/run"
cd "$tmp"    # nothing below runs in the checkout or the build tree

"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1
rc=$?
check "cmake --install $build --prefix <tmp> exits 0" '[ $rc = 0 ]'
[ $rc = 0 ] || { cat "$tmp/install.log"; echo "0 passed, 1 failed"; exit 1; }

# the tree
data=$prefix/share/tribo-sph
for f in lib/lammps/plugins/tribosphplugin.so share/tribo-sph/env.sh \
         share/tribo-sph/potentials/Fe.thermal share/tribo-sph/potentials/Fe.elastic \
         share/tribo-sph/python/tribo_sph/__init__.py \
         share/tribo-sph/examples/heat-conduction/in.heat-conduction \
         share/tribo-sph/examples/friction-iron/in.friction-iron \
         share/doc/tribo-sph/README.md share/doc/tribo-sph/CHANGELOG.md share/doc/tribo-sph/CITATION.cff; do
  check "installed $f" '[ -f "$prefix/$f" ]'
done
check "the examples' scripts stay executable" '[ -x "$data/examples/friction-iron/run-study" ]'
if [ -f "$html/index.html" ]; then
  check "the HTML manual ($html) installed" '[ -f "$prefix/share/doc/tribo-sph/html/index.html" ]'
else
  check "no HTML manual built, none installed" '[ ! -e "$prefix/share/doc/tribo-sph/html" ]'
fi
outputs=$(cd "$prefix" && find . \( -name 'runs*' -o -name 'snap.*.dump' -o -name 'restart.*' \
            -o -name final.restart -o -name log.cite -o -name log.lammps -o -name __pycache__ \
            -o -name '*.pyc' \) -print)
check "no run outputs or caches installed${outputs:+: $outputs}" '[ -z "$outputs" ]'
if command -v git >/dev/null && [ -e "$src/.git" ]; then
  ignored=$(cd "$data" && find examples -type f | git -C "$src" check-ignore --stdin)
  check "no installed example file is one that .gitignore ignores${ignored:+: $ignored}" '[ -z "$ignored" ]'
fi

# the example from a copy, with only the env script (run dir and HOME outside the checkout)
cp -r "$data/examples/heat-conduction" "$tmp/run/"
run=$tmp/run/heat-conduction
rm -f "$run/profile.dat"
clean() { env -i PATH=/usr/bin:/bin HOME="$tmp/home" "$@"; }
envout=$(clean sh -c '. "$1" && env' sh "$data/env.sh")
get() { sed -n "s/^$1=//p" <<<"$envout"; }
lmp=$(get LMP)
check "env.sh sets LAMMPS_PLUGIN_PATH into the prefix" '[ "$(get LAMMPS_PLUGIN_PATH)" = "$prefix/lib/lammps/plugins" ]'
check "env.sh sets LAMMPS_POTENTIALS into the prefix" '[ "$(get LAMMPS_POTENTIALS)" = "$data/potentials" ]'
check "env.sh sets PYTHONPATH into the prefix" '[ "$(get PYTHONPATH)" = "$data/python" ]'
check "env.sh sets OMP_NUM_THREADS=1" '[ "$(get OMP_NUM_THREADS)" = 1 ]'
check "env.sh sets LMP to an executable ($lmp)" '[ -n "$lmp" ] && [ -x "$lmp" ]'
leak=$(grep -F -e "$src" -e "$build" <<<"$envout")
check "no variable of env.sh names the checkout or the build tree${leak:+: $leak}" '[ -z "$leak" ]'

clean bash -c '. "$1" && cd "$2" && exec env $3 "$LMP" -in in.heat-conduction -log log.install' \
  bash "$data/env.sh" "$run" "${TRIBO_SPH_TEST_LMP_ENV:-}" >"$tmp/screen" 2>&1
rc=$?
check "\$LMP -in in.heat-conduction exits 0" '[ $rc = 0 ]'
check "the plugin auto-loaded from the prefix" 'grep -qxF "Loaded 1 plugins from $prefix/lib/lammps/plugins" "$run/log.install"'
check "the plugin says its version" 'grep -q "^TRIBO-SPH version " "$run/log.install"'
check "Fe.thermal read (from LAMMPS_POTENTIALS: the run directory has none)" \
      '[ ! -e "$run/Fe.thermal" ] && grep -q "^Reading thermal table Fe.thermal" "$run/log.install"'
check "the run completed (500 steps)" 'grep -q "^Loop time of .* for 500 steps with 1280 atoms" "$run/log.install"'
check "fix ave/chunk wrote profile.dat" '[ -s "$run/profile.dat" ]'
# the last thermo row (step 500) against the log shipped beside the input
row() { awk '$1 == 500 && NF == 5 { print }' "$1" | tail -n 1; }
got=$(row "$run/log.install") want=$(row "$run/log.heat-conduction")
check "step 500: T_hot, T_cold as in log.heat-conduction ($got | $want)" \
      'awk -v a="$got" -v b="$want" "BEGIN { n = split(a, x); m = split(b, y); if (n != 5 || m != 5) exit 1;
         for (i = 3; i <= 5; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > 1e-6 * (y[i] < 0 ? -y[i] : y[i])) exit 1 } }"'
[ $fail = 0 ] || { echo "--- screen output:"; tail -n 30 "$tmp/screen"; }

# Debian's python3 imports the analysis package from the prefix
pyout=$(clean bash -c '. "$1" && cd "$2" && python3 -c "import tribo_sph, os; print(os.path.dirname(os.path.realpath(tribo_sph.__file__)))"' \
          bash "$data/env.sh" "$tmp/run" 2>&1)
check "python3 imports tribo_sph from the prefix ($pyout)" \
      '[ "$pyout" = "$(cd "$data/python/tribo_sph" && pwd -P)" ]'

[ $fail = 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit $fail
