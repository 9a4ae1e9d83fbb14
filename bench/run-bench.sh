#!/usr/bin/env bash
# Side-by-side speed on the reference block (bench/in.block, 25,215 particles, one MPI rank):
# tribo/sph with stress and conduction on, and each off, against MACHDYN smd/ulsph and the SPH
# package's sph/taitwater + sph/heatconduction, in alternating rounds of one run each; the
# same tribo/sph input also with the plugin built for AVX2 (-D TRIBO_SPH_ARCH=x86-64-v3, in
# build-avx2/, configured here when missing) and with the scalar pair loop of the default
# build; the median of the rounds and the ratios go to doc/performance.md.
# Then scaling: blocks of about 1e4, 1e5 and 1e6 particles (time per particle-step and memory
# per particle, tribo/sph against smd/ulsph), and the reference block on 1 and 2 MPI ranks and
# on 1 rank x 2 OpenMP threads; then the knob studies (bench/knobs: heat and wave, and the
# paper's scene), then the main job (README command 1, timed, and its accuracy over the
# whole slide against a reference run: bench/main_job_accuracy.py).
# The hand-written notes at the end of doc/performance.md (below its marker line) are kept
# there, below the regenerated tables.
#   bench/run-bench.sh [rounds (3)] [steps per run (50)]
#   BENCH_SCALING=0 BENCH_KNOBS=0 bench/run-bench.sh ...   side by side only
#   BENCH_SIDE=0 BENCH_SCALING=0 bench/run-bench.sh          append the knob studies only
#   BENCH_SCENE=0 bench/run-bench.sh ...  without the knob study on the paper's scene (14 min)
#   BENCH_SCENE_DIR=DIR bench/run-bench.sh ...  scene runs in DIR (complete ones are kept)
#   BENCH_SIZES="26 82" bench/run-bench.sh ...  other block sizes (nx = ny sites; nz = 15)
#   BENCH_MAIN=0 bench/run-bench.sh ...   without the main job and its accuracy
#   (a section not run is carried over from the file as it was, marked so)
#   BENCH_MAIN_REF_DIR=DIR bench/run-bench.sh ...  the whole-slide reference run in DIR (SPH,
#       dt 15 ps: about 40 min on 2 cores; a complete one is kept)
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$top/build/env.sh"
rounds=${1:-3}
nsteps=${2:-50}
# LAMMPS's speed line in katom-step/s (it switches to Matom-step/s above 1000)
speed_of() {
  grep -oE '[0-9.]+ [kM]atom-step/s' <<<"$1" | awk '{print ($2 ~ /^M/) ? $1 * 1000 : $1; exit}'
}
cd "$top/bench"
# the hand-written notes: taken out of doc/performance.md now (the sections below append to it)
# and put back below them at the end, or when the script stops early
notes_start='^<!-- The notes below are hand-written'
notes=$(mktemp)
sed -n "/$notes_start/,\$p" "$top/doc/performance.md" > "$notes"
if [ ! -s "$notes" ]; then
  echo "run-bench: doc/performance.md has no notes marker line ('<!-- The notes below are hand-written ...'); stopping so as not to lose them" >&2
  exit 1
fi
sed -i "/$notes_start/,\$d" "$top/doc/performance.md"
# the generated sections as they were: a section not run this time is carried over from here
previous=$(mktemp)
cp "$top/doc/performance.md" "$previous"
keep_section() {
  local heading=$1
  awk -v h="$heading" 'index($0, h) == 1 {on = 1; print; next} on && /^## / {exit} on' "$previous" > "$previous.sec"
  if [ -s "$previous.sec" ]; then
    { echo; head -n 1 "$previous.sec"; echo
      echo "(Not run this time: carried over from the previous generation of this file, of $(grep -m1 -oE 'on [0-9]{4}-[0-9]{2}-[0-9]{2}' "$previous" | cut -c4-).)"
      tail -n +2 "$previous.sec"; } >> "$top/doc/performance.md"
  fi
  rm -f "$previous.sec"
}
restore_notes() {
  [ -s "$notes" ] || return 0
  # one blank line between the tables and the notes
  [ -z "$(tail -n 1 "$top/doc/performance.md")" ] || echo >> "$top/doc/performance.md"
  cat "$notes" >> "$top/doc/performance.md"
  rm -f "$notes"
}
trap restore_notes EXIT
declare -A runs=(
  [tribo-stress-cond]="in.tribo -var stress elastic -var cond yes"
  [tribo-stress-cond-mixed]="in.tribo -var stress elastic -var cond yes -var precision mixed"
  [tribo-plastic]="in.tribo -var stress elastic -var cond yes -var plastic yes"
  [tribo-plastic-mixed]="in.tribo -var stress elastic -var cond yes -var plastic yes -var precision mixed"
  [smd-ulsph-plastic]="in.ulsph -var plastic yes"
  [tribo-stress]="in.tribo -var stress elastic -var cond no"
  [tribo-cond]="in.tribo -var stress none -var cond yes"
  [tribo-bare]="in.tribo -var stress none -var cond no"
  [smd-ulsph]="in.ulsph"
  [sph-taitwater-heat]="in.taitwater"
  [rheo-thermal]="in.rheo"
  [tribo-stress-cond-avx2]="in.tribo -var stress elastic -var cond yes"
  [tribo-stress-cond-avx2-mixed]="in.tribo -var stress elastic -var cond yes -var precision mixed"
  [tribo-stress-cond-scalar]="in.tribo -var stress elastic -var cond yes"
)
order=(tribo-stress-cond tribo-stress-cond-mixed smd-ulsph tribo-stress sph-taitwater-heat tribo-cond
       rheo-thermal tribo-bare tribo-stress-cond-avx2 tribo-stress-cond-avx2-mixed
       tribo-stress-cond-scalar tribo-plastic tribo-plastic-mixed smd-ulsph-plastic)
# the other builds of the plugin, each alone in a directory for LAMMPS_PLUGIN_PATH
declare -A plugdir
lammps_root=$(dirname "$(dirname "$LMP")")
if [ "${BENCH_SIDE:-1}" = 1 ]; then
  if [ ! -f "$top/build-avx2/tribosphplugin.so" ]; then
    cmake -S "$top" -B "$top/build-avx2" -G Ninja -D CMAKE_BUILD_TYPE=Release -D ENABLE_TESTING=off \
      -D TRIBO_SPH_ARCH=x86-64-v3 -D LAMMPS_ROOT="$lammps_root" > /dev/null
  fi
  cmake --build "$top/build-avx2" --target tribosphplugin > /dev/null
  plugs=$(mktemp -d)
  mkdir -p "$plugs/avx2" "$plugs/scalar"
  ln -s "$top/build-avx2/tribosphplugin.so" "$plugs/avx2/tribosphplugin.so"
  ln -s "$top/build/tribosph_scalar.so" "$plugs/scalar/tribosphplugin.so"
  plugdir[tribo-stress-cond-avx2]=$plugs/avx2
  plugdir[tribo-stress-cond-avx2-mixed]=$plugs/avx2
  plugdir[tribo-stress-cond-scalar]=$plugs/scalar
fi
# BENCH_SIDE=0 keeps the file and appends the other parts to it
if [ "${BENCH_SIDE:-1}" = 1 ]; then
  declare -A speeds neighs
  for r in $(seq 1 "$rounds"); do
    for name in "${order[@]}"; do
      # shellcheck disable=SC2086
      # (under set -e a failing command substitution would end the script without a word)
      out=$(LAMMPS_PLUGIN_PATH=${plugdir[$name]:-$LAMMPS_PLUGIN_PATH} \
            "$LMP" -in ${runs[$name]} -var nsteps "$nsteps" -log none -echo none 2>&1) || true
      s=$(speed_of "$out") || true
      # half-list neighbours per atom from the "Neighs:" line (RHEO's "Ave neighs/atom"
      # counts its full list)
      n=$(awk '/^Neighs:/ {printf "%.1f", $2 / 25215; exit}' <<<"$out")
      [ -n "$s" ] || { echo "run-bench: $name failed:"; tail -5 <<<"$out"; exit 1; }
      speeds[$name]="${speeds[$name]:-} $s"
      neighs[$name]=$n
      printf 'round %d  %-20s %8s katom-step/s\n' "$r" "$name" "$s"
    done
  done
  median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : 0.5*(a[NR/2]+a[NR/2+1])}'; }
  ulsph=$(median "${speeds[smd-ulsph]}")
  tait=$(median "${speeds[sph-taitwater-heat]}")
  {
    echo "# Performance"
    echo
    echo "Generated by \`bench/run-bench.sh $rounds $nsteps\` on $(date -u +%Y-%m-%d) ($(nproc --all) cores,"
    echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(grep -qw avx512f /proc/cpuinfo && echo with || echo without) AVX-512)."
    echo "Reference block: 41 x 41 x 15 sites, a = 0.855 um, 25,215 particles, units micro, one MPI rank,"
    echo "$nsteps steps per run, $rounds alternating rounds; median of the rounds (all rounds listed)."
    echo
    echo "| style | half-list neighbours / atom | katom-step/s (median) | all rounds | / smd/ulsph | / taitwater+heat |"
    echo "| --- | --- | --- | --- | --- | --- |"
    for name in "${order[@]}"; do
      m=$(median "${speeds[$name]}")
      printf '| %s | %s | %s | %s | %.2f | %.2f |\n' "$name" "${neighs[$name]}" "$m" "${speeds[$name]# }" \
        "$(awk -v a="$m" -v b="$ulsph" 'BEGIN{print a/b}')" "$(awk -v a="$m" -v b="$tait" 'BEGIN{print a/b}')"
    done
    echo
    echo "tribo-stress-cond: pair tribo/sph with deviatoric stress and conduction (fix tribo/heat);"
    echo "tribo-stress: stress, no conduction; tribo-cond: pressure only with conduction; tribo-bare:"
    echo "pressure only.  smd-ulsph: MACHDYN, \`*DENSITY_CONTINUITY *VELOCITY_GRADIENT\`, linear EOS and"
    echo "strength, newton off (its only correct mode).  sph-taitwater-heat: SPH package, Tait EOS with"
    echo "energy diffusion (it models less: no stress, no temperature).  Kernel supports chosen for about"
    echo "the same neighbour count (3h = 3.6 a for tribo/sph; 3.6 a for the others).  rheo-thermal:"
    echo "RHEO, as comparable as it allows: a fluid (no stress tensor for solids in RHEO) with iron's"
    echo "density and sound speed, linear pressure, constant and artificial viscosity and thermal"
    echo "conduction (fix rheo/thermal); quintic kernel of support 3.6 a; it also builds a full list."
    echo "tribo-stress-cond-avx2: the first row's input with the plugin built for AVX2 (-D"
    echo "TRIBO_SPH_ARCH=x86-64-v3: no AVX-512, the double pass in the scalar loop); tribo-stress-cond-scalar:"
    echo "the same with the default build's scalar pair loop (tribosph_scalar.so, TRIBO_SPH_SIMD=0)."
    echo "Rows *-mixed: the same input with \`pair_style tribo/sph precision mixed\` (the pair terms in"
    echo "single precision on 16 AVX-512 or 8 AVX2 lanes; its errors: the section on mixed precision"
    echo "below).  tribo-plastic and smd-ulsph-plastic: linear plasticity (\`plastic linear 0.1 1e2\` and"
    echo "\`*STRENGTH_LINEAR_PLASTIC 5.25e7 0.1 1e2\`: yield stress 100 Pa, hardening 100 kPa, low enough"
    echo "that the block's thermal motion keeps the return mapping of every atom busy)."
    echo "CPU model as /proc/cpuinfo gives it: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
    echo
    echo "![speed side by side](performance-speed.png)"
  } > "$top/doc/performance.md"
  for name in "${order[@]}"; do
    printf '%s %s\n' "$name" "$(median "${speeds[$name]}")"
  done > "$top/doc/performance-speed.dat"
  /usr/bin/python3 "$top/bench/plot-speed.py" "$top/doc/performance-speed.dat" "$top/doc/performance-speed.png"
  ulp=$(median "${speeds[smd-ulsph-plastic]}")
  {
    echo
    printf 'With plasticity: tribo-plastic / smd-ulsph-plastic = %.2f, tribo-plastic-mixed / smd-ulsph-plastic = %.2f.\n' \
      "$(awk -v a="$(median "${speeds[tribo-plastic]}")" -v b="$ulp" 'BEGIN{print a/b}')" \
      "$(awk -v a="$(median "${speeds[tribo-plastic-mixed]}")" -v b="$ulp" 'BEGIN{print a/b}')"
  } >> "$top/doc/performance.md"
fi

# one run: prints "katom-step/s bytes-per-particle" (memory: LAMMPS's per-rank average times
# the ranks, over the particles)
measure() {
  local np=$1 natoms=$2 out; shift 2
  local launch=()
  if [ "$np" -gt 1 ]; then
    launch=(mpirun -np "$np")
    [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
  fi
  out=$("${launch[@]}" "$LMP" "$@" -log none -echo none 2>&1) || true
  local s m
  s=$(speed_of "$out") || true
  m=$(grep -m1 'Per MPI rank memory' <<<"$out" | awk -F= '{split($2, v, "|"); print v[2]}') || true
  [ -n "$s" ] || { echo "run-bench: failed: $*" >&2; tail -5 <<<"$out" >&2; exit 1; }
  awk -v s="$s" -v m="$m" -v np="$np" -v n="$natoms" 'BEGIN {printf "%s %.0f\n", s, m * np * 1048576 / n}'
}
if [ "${BENCH_SCALING:-1}" = 1 ]; then
  {
    echo
    echo "## Size scaling (one rank)"
    echo
    echo "Blocks of nx x nx x 15 sites; steps chosen for about 1e7 particle-steps per run (at least 10)."
    echo "Memory: LAMMPS's own accounting (atoms, neighbour lists, per-atom arrays) after setup."
    echo
    echo "| particles | steps | tribo/sph katom-step/s | ns / particle-step | bytes / particle | mixed katom-step/s | mixed bytes / particle | smd/ulsph katom-step/s | smd/ulsph bytes / particle | speed ratio | mixed speed ratio |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  } >> "$top/doc/performance.md"
  for nx in ${BENCH_SIZES:-26 82 258}; do
    n=$((nx * nx * 15))
    st=$(( 10000000 / n )); [ $st -ge 10 ] || st=10
    read -r ts tm < <(measure 1 $n -in in.tribo -var nx $nx -var ny $nx -var nsteps $st)
    read -r xs xm < <(measure 1 $n -in in.tribo -var nx $nx -var ny $nx -var nsteps $st -var precision mixed)
    read -r us um < <(measure 1 $n -in in.ulsph -var nx $nx -var ny $nx -var nsteps $st)
    printf 'size %8d  tribo %8s katom-step/s %6s B/atom  mixed %8s %6s B/atom  ulsph %8s katom-step/s %6s B/atom\n' \
      $n "$ts" "$tm" "$xs" "$xm" "$us" "$um"
    printf '| %d | %d | %s | %.2f | %s | %s | %s | %s | %s | %.2f | %.2f |\n' $n $st "$ts" \
      "$(awk -v s="$ts" 'BEGIN {print 1e6 / s}')" "$tm" "$xs" "$xm" "$us" "$um" \
      "$(awk -v a="$ts" -v b="$us" 'BEGIN {print a / b}')" \
      "$(awk -v a="$xs" -v b="$us" 'BEGIN {print a / b}')" >> "$top/doc/performance.md"
  done
  n=25215
  read -r s1 _ < <(measure 1 $n -in in.tribo -var nsteps "$nsteps")
  read -r s2 _ < <(measure 2 $n -in in.tribo -var nsteps "$nsteps")
  read -r so _ < <(measure 1 $n -in in.tribo -var nsteps "$nsteps" -sf omp -pk omp 2)
  printf 'reference block: 1 rank %s, 2 ranks %s, 1 rank x 2 threads %s katom-step/s\n' "$s1" "$s2" "$so"
  {
    echo
    echo "## Ranks and threads (reference block, tribo/sph with stress and conduction)"
    echo
    echo "| layout | katom-step/s | speed-up over 1 rank | parallel efficiency |"
    echo "| --- | --- | --- | --- |"
    printf '| 1 rank | %s | 1.00 | 1.00 |\n' "$s1"
    printf '| 2 MPI ranks x 1 thread | %s | %.2f | %.2f |\n' "$s2" \
      "$(awk -v a="$s2" -v b="$s1" 'BEGIN {print a / b}')" "$(awk -v a="$s2" -v b="$s1" 'BEGIN {print a / b / 2}')"
    printf '| 1 MPI rank x 2 OpenMP threads (-sf omp -pk omp 2) | %s | %.2f | %.2f |\n' "$so" \
      "$(awk -v a="$so" -v b="$s1" 'BEGIN {print a / b}')" "$(awk -v a="$so" -v b="$s1" 'BEGIN {print a / b / 2}')"
  } >> "$top/doc/performance.md"
else
  keep_section "## Size scaling"
  keep_section "## Ranks and threads"
fi
if [ "${BENCH_KNOBS:-1}" = 1 ]; then
  knobs=$(mktemp -d)
  "$top/bench/knobs/run-knobs.sh" "$knobs"
  {
    echo
    echo "## Speed against error: the knobs of pair tribo/sph (bench/knobs/run-knobs.sh)"
    echo
    echo "1-D heat conduction between iron half-bars at 300 K and 400 K (constant kappa and Cp,"
    echo "particles frozen, t = 1 us) against the erf solution, and the speed of a longitudinal"
    echo "standing wave against sqrt((K + 4G/3)/rho); one core; cost = LAMMPS's loop time.  Each row"
    echo "changes one knob from the default (cutoff 3h, h fixed, spacing a = 0.855 um, courant 0.15)."
    echo
    cat "$knobs/knobs.md"
    echo
    echo "![error against cost](performance-knobs.png)"
  } >> "$top/doc/performance.md"
else
  keep_section "## Speed against error: the knobs"
fi
if [ "${BENCH_SCENE:-1}" = 1 ]; then
  # a run already complete in BENCH_SCENE_DIR is kept (run-scene-knobs.sh)
  scene=${BENCH_SCENE_DIR:-$(mktemp -d)}
  "$top/bench/knobs/run-scene-knobs.sh" "$scene"
  {
    echo
    echo "## Speed against error on the paper's scene (bench/knobs/run-scene-knobs.sh)"
    echo
    echo "examples/friction-iron, Case 2 at 50 m/s, the first 5 um of the slide, 2 MPI ranks; each"
    echo "row against the finest setting (kernel cutoff 4h, dt 15 ps): the mean of mu from 1 a_CG on,"
    echo "the rms difference of mu(x) along the slide, and the rise of the L4 temperature, all up to the"
    echo "distance every run reaches (its output rows fall elsewhere for other time steps); cost ="
    echo "LAMMPS's loop time over that of the study's settings (SPH bodies, cutoff 3h, h fixed, dt 50 ps; rows 'rigid': the"
    echo "bodies as rigid bodies with SPH heat conduction, in.friction-iron -var mode rigid).  The particle spacing is"
    echo "the paper's coarse-grained a_CG and is not a knob here (the interface springs are per"
    echo "particle pair).  dt 15, 30, 50 and 70 ps are 0.46, 0.93, 1.55 and 2.2 times fix tribo/sph's CFL"
    echo "estimate of 32.3 ps (courant 0.15)."
    echo
    cat "$scene/scene-knobs.md"
    echo
    echo "![scene knobs](performance-scene-knobs.png)"
  } >> "$top/doc/performance.md"
else
  keep_section "## Speed against error on the paper's scene"
fi
if [ "${BENCH_KNOBS:-1}" = 1 ]; then
  # the mixed pass against the double pass: the knob rows, the drift, the scene rows, the
  # brute-force check of the unit test
  prec=$(mktemp -d)
  for p in double mixed; do
    "$LMP" -in in.drift -var precision $p -log "$prec/drift-$p.log" -screen none
  done
  (cd "$prec" && "$top/build/unittest/test_pair_tribo_sph" --gtest_filter='*Mixed*') > "$prec/test.out" 2>&1 ||
    { echo "run-bench: test_pair_tribo_sph's mixed variants failed:"; tail -5 "$prec/test.out"; exit 1; }
  scene_arg=()
  [ "${BENCH_SCENE:-1}" = 1 ] && scene_arg=("$scene")
  /usr/bin/python3 "$top/bench/precision_table.py" "$prec/precision.md" "$knobs" \
    "$prec/drift-double.log" "$prec/drift-mixed.log" "$prec/test.out" "${scene_arg[@]}"
  {
    echo
    echo "## Mixed precision: its errors against the double pass"
    echo
    echo "\`pair_style tribo/sph precision mixed\` against the default double pass on the items of the"
    echo "error study: the knob study's closed forms (rows cut3-default and mixed above), the energy"
    echo "drift of a free block (bench/in.drift, courant 0.15), the paper's scene (rows study-cut3-dt50ps"
    echo "and mixed-cut3-dt50ps above, when that study ran) and the largest error of the rates of a"
    echo "random two-material cluster against an independent brute-force sum in double"
    echo "(test_pair_tribo_sph, variants *Mixed*, whose bound is 1e-6)."
    echo
    cat "$prec/precision.md"
  } >> "$top/doc/performance.md"
  rm -rf "$knobs" "$prec"
fi
if [ "${BENCH_MAIN:-1}" = 1 ]; then
  # README command 1 from scratch, timed with its set-up check and analysis
  main=$(mktemp -d)
  start=$(date +%s.%N)
  TRIBO_SPH_MAIN_DIR=$main "$top/run-main.sh" > "$main/run-main.out" 2>&1 ||
    { echo "run-bench: run-main.sh failed:"; tail -5 "$main/run-main.out"; exit 1; }
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
  mode=$(grep -m1 '^run-main:' "$main/run-main.out"); mode=${mode%%; output in*}
  echo "run-bench: main job $wall s ($mode)"
  # the reference: SPH bodies, cutoff 3h, dt 15 ps, the whole slide (kept when complete)
  ref=${BENCH_MAIN_REF_DIR:-/tmp/tribo-main-reference}
  mkdir -p "$ref"
  if ! grep -qs "^Loop time" "$ref/log.lammps"; then
    launch=(mpirun -np 2)
    [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
    (cd "$top/examples/friction-iron" && "${launch[@]}" "$LMP" -in in.friction-iron -var case 2 \
       -var V 50 -var dt 1.5e-5 -var out "$ref" -log "$ref/log.lammps" -screen none < /dev/null)
    rm -f "$ref"/snap.*.dump "$ref"/restart.* "$ref"/final.restart
  fi
  accruns=("main job=$main/case2_V50")
  # the study's archived SPH run (doc/results.md: 12 Dec 2026, dt 50 ps)
  study=$(mktemp -d)
  tar -xJf "$top"/doc/results/study-*.tar.xz -C "$study"
  accruns+=("study of doc/results.md (SPH, dt 50 ps; archived run)=$(ls -d "$study"/*/case2_V50)")
  # the other mode of run-main.sh, for comparison (BENCH_MAIN_OTHER=0: not run)
  if [ "${BENCH_MAIN_OTHER:-1}" = 1 ]; then
    other=$(mktemp -d)
    if grep -q "rigid bodies" <<<"$mode"; then flag=--sph; else flag=--rigid; fi
    start=$(date +%s.%N)
    TRIBO_SPH_MAIN_DIR=$other "$top/run-main.sh" "$flag" > "$other/run-main.out" 2>&1 ||
      { echo "run-bench: run-main.sh $flag failed:"; tail -5 "$other/run-main.out"; exit 1; }
    owall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
    omode=$(grep -m1 '^run-main:' "$other/run-main.out"); omode=${omode%%; output in*}
    accruns+=("run-main.sh $flag=$other/case2_V50")
  fi
  /usr/bin/python3 "$top/bench/main_job_accuracy.py" "$main/accuracy.md" "$ref" "${accruns[@]}"
  {
    echo
    echo "## The main job (README command 1), measured by this script"
    echo
    echo "On this machine ($(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')):"
    echo "\`./run-main.sh\` from a fresh output directory took **$wall s** of wall time, set-up check and"
    echo "analysis included (${mode#run-main: })."
    if [ "${BENCH_MAIN_OTHER:-1}" = 1 ]; then
      echo "\`./run-main.sh $flag\` took $owall s (${omode#run-main: })."
    fi
    echo
    echo "Accuracy over the whole slide against the reference run (SPH bodies, kernel cutoff 3h, dt"
    echo "15 ps, 2 MPI ranks; on the first 5 um the scene knob table above puts this setting 0.0001 in"
    echo "the rms of mu(x) and 0.0005 K in the L4 rise from the finest one, cutoff 4h and dt 15 ps):"
    echo
    cat "$main/accuracy.md"
  } >> "$top/doc/performance.md"
  rm -rf "$main" "${other:-}" "$study"
else
  keep_section "## The main job"
fi
rm -f "$previous"
restore_notes
echo "run-bench: wrote doc/performance.md"
