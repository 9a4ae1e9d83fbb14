#!/usr/bin/env bash
# The plugin says its version and git commit when it loads, once (rank 0), on the screen and in
# the log, also when it refuses to register (a build for another LAMMPS); CITATION.cff and
# CHANGELOG.md carry the version of project() in CMakeLists.txt.
#   test_version.sh <lmp> <plugin> <wrong-version plugin> <version> <source dir> [mpiexec args ...]
# TRIBO_SPH_TEST_LMP_ENV: 'VAR=value ...' for the lmp runs only (the sanitizer runtimes)
set -u
lmp=$1 plugin=$(realpath "$2") wrong=$(realpath "$3") version=$4 src=$(cd "$5" && pwd)
shift 5
mpiexec=("$@")
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/tribo-sph-version.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

# the commit the build saw: this checkout's HEAD, or unknown (no git, or a tarball)
commit=unknown
if command -v git >/dev/null && [ -e "$src/.git" ] &&
   [ "$(cd "$(git -C "$src" rev-parse --show-toplevel 2>/dev/null)" 2>/dev/null && pwd -P)" = "$(cd "$src" && pwd -P)" ]; then
  commit=$(git -C "$src" rev-parse --short=7 HEAD 2>/dev/null || echo unknown)
fi
v=${version//./\\.}
line="^TRIBO-SPH version $v \\(commit $commit(, modified)?\\)\$"
echo "expected (extended regex): $line"

# without LAMMPS_PLUGIN_PATH: only the plugin loaded here
run() { env -u LAMMPS_PLUGIN_PATH ${TRIBO_SPH_TEST_LMP_ENV:-} "$@"; }
printf 'plugin load %s\n' "$plugin" | run "$lmp" -log log.load -nocite >screen.load 2>&1
rc=$?
check "plugin load exits 0" '[ $rc = 0 ]'
check "the version line on the screen" 'grep -Eq "$line" screen.load'
check "the version line in the log" 'grep -Eq "$line" log.load'
first=$(grep -nE "$line" screen.load | head -n 1 | cut -d: -f1)
styles=$(grep -n "^Loading plugin: " screen.load | head -n 1 | cut -d: -f1)
check "before the styles register (lines ${first:-none} and ${styles:-none})" \
      '[ -n "$first" ] && [ -n "$styles" ] && [ "$first" -lt "$styles" ]'

printf 'plugin load %s\n' "$wrong" | run "$lmp" -log none -nocite >screen.wrong 2>&1
check "a refused plugin says its version too" \
      'grep -Eq "$line" screen.wrong && grep -q "no styles registered" screen.wrong'

if [ ${#mpiexec[@]} -gt 0 ]; then
  printf 'plugin load %s\n' "$plugin" >in.load
  run "${mpiexec[@]}" -np 2 "$lmp" -in in.load -log log.np2 -nocite >screen.np2 2>&1
  rc=$?
  check "on 2 ranks: exits 0, the line once on the screen and once in the log" \
        '[ $rc = 0 ] && [ "$(grep -Ec "$line" screen.np2)" = 1 ] && [ "$(grep -Ec "$line" log.np2)" = 1 ]'
fi

check "CITATION.cff has version \"$version\"" "grep -qx 'version: \"$v\"' '$src/CITATION.cff'"
check "CHANGELOG.md has a section for $version" "grep -Eq '^## $v( |\$)' '$src/CHANGELOG.md'"
[ $fail = 0 ] || { for f in screen.load screen.wrong screen.np2; do [ -f $f ] && { echo "--- $f"; tail -n 20 $f; }; done; }
[ $fail = 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit $fail
