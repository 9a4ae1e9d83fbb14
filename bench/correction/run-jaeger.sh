#!/usr/bin/env bash
# The moving source (examples/moving-source/in.moving-source) with and without pair
# tribo/sph's kernel gradient correction, Pe 1-30 at l/a = 4 and 8: the top layer's maximum
# against Jaeger's at depth a/2 and at the surface (tribo_sph.jaeger.compare_scene), two runs
# at a time.
#   bench/correction/run-jaeger.sh [STUDYDIR]          (default /tmp/tribo-jaeger-correction)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
study=${1:-/tmp/tribo-jaeger-correction}
lmp=${LMP:?source build/env.sh first}
mkdir -p "$study"
one() {
  local corr=$1 pe=$2 res=$3 out=$study/$1_Pe$2_res$3
  mkdir -p "$out"
  (cd "$out" && OMP_NUM_THREADS=1 "$lmp" -in "$top/examples/moving-source/in.moving-source" \
      -var Pe "$pe" -var res "$res" -var correction "$corr" -var out "$out" \
      -log "$out/log.lammps" -screen none)
}
export -f one
export study top lmp
for corr in none gradient; do
  for pe in 1 3 10 30; do echo "$corr $pe 4"; done
  for pe in 3 10 30; do echo "$corr $pe 8"; done
done | xargs -P 2 -L 1 bash -c 'one $0 "$@"'
echo "# CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
PYTHONPATH=$top/python /usr/bin/python3 - "$study" <<'PY'
import glob, os, sys
from tribo_sph import jaeger
print("| Pe | l/a | error at a/2, none | gradient | error at the surface, none | gradient |")
print("|---|---|---|---|---|---|")
rows = {}
for d in sorted(glob.glob(os.path.join(sys.argv[1], "*_Pe*_res*"))):
    corr = os.path.basename(d).split("_")[0]
    c = jaeger.compare_scene(jaeger.read_scene(d))
    rows.setdefault((c["Pe"], c["res"]), {})[corr] = c
for (pe, res), r in sorted(rows.items()):
    n, g = r.get("none"), r.get("gradient")
    if n and g:
        print(f"| {pe:g} | {res:g} | {100*n['err_max']:+.2f} % | {100*g['err_max']:+.2f} % | "
              f"{100*n['err_surface']:+.1f} % | {100*g['err_surface']:+.1f} % |")
PY
