#!/usr/bin/python3
"""The paper's scene, quick variant (the first 2 a_CG of the slide) on 2 MPI ranks: what must
hold now.  usage: test_scene_quick.py <lmp> <plugin dir> <potentials dir>

Checks: 21,800 particles and the group sizes of the paper's layers and regions, L1 immobile,
mu finite, the friction coefficient -<F_fri>/<F_nor> positive, stick-slip with peak spacing
within 5 % of a_CG, L4 the hottest layer.  The run uses the slip friction-heat rule: under the
default work rule the friction heat of this scene is tiny and of either sign (doc/results.md),
so no layer is reliably the hottest there."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "friction-iron"))
import analyze  # noqa: E402

lmp, plugindir, potentials = sys.argv[1:4]
passed = failed = 0


def check(what, ok, detail=""):
    global passed, failed
    print(("ok: " if ok else "FAILED: ") + what + (f" ({detail})" if detail else ""))
    if ok:
        passed += 1
    else:
        failed += 1


with tempfile.TemporaryDirectory() as out:
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    mpirun = ["mpirun", "--oversubscribe", "-np", "2"]
    if os.geteuid() == 0:
        mpirun.insert(1, "--allow-run-as-root")
    script = os.path.join(HERE, "..", "examples", "friction-iron", "in.friction-iron")
    # L1 positions at the end, to check that L1 stays where it was created
    cmd = mpirun + [lmp, "-in", script, "-var", "quick", "1", "-var", "rule", "slip",
                    "-var", "out", out,
                    "-log", os.path.join(out, "log.lammps"), "-screen", "none"]
    run = subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL,
                         capture_output=True, text=True, timeout=600)
    check("the quick scene runs", run.returncode == 0, run.stderr[-500:])
    log = open(os.path.join(out, "log.lammps")).read()
    m = re.search(r"Loop time of [\d.]+ on \d+ procs for \d+ steps with (\d+) atoms", log)
    check("21,800 particles", m is not None and int(m.group(1)) == 21800)
    sizes = {g: n for n, g in re.findall(r"^\s*(\d+) atoms in group (\w+)\s*$", log, re.M)}
    want = {"L1": 1780, "L2": 14240, "L3": 1780, "L4": 400, "L5": 3600, "slider": 4000,
            "substrate": 17800, "G1": 440, "G2": 460, "G3": 460, "G4": 440,
            "G5": 3520, "G6": 3680, "G7": 3680, "G8": 3520}
    for g, n in want.items():
        check(f"group {g} has {n} atoms", int(sizes.get(g, -1)) == n, f"found {sizes.get(g)}")
    # L1 immobile: the dumps of the first and last snapshot give the same L1 positions
    snaps = sorted((f for f in os.listdir(out) if f.startswith("snap.")),
                   key=lambda f: int(f.split(".")[1]))

    def l1_positions(name):
        rows = []
        with open(os.path.join(out, name)) as fh:
            lines = fh.read().splitlines()
        start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS"))) + 1
        for line in lines[start:]:
            v = line.split()
            if float(v[4]) < 0.1 and int(v[1]) == 1:
                rows.append((int(v[0]), float(v[2]), float(v[3]), float(v[4])))
        return np.array(sorted(rows))

    first, last = l1_positions(snaps[0]), l1_positions(snaps[-1])
    check("L1 does not move", len(first) == 1780 and np.array_equal(first, last),
          f"{len(first)} atoms in L1 in the dump")
    mu = analyze.read_ave_time(os.path.join(out, "mu.dat"))
    check("mu is finite", np.all(np.isfinite(mu[:, 2])))
    spacing, spacings = analyze.peak_spacing(mu[:, 1], mu[:, 2])
    check("stick-slip peak spacing within 5 % of a_CG",
          bool(np.isfinite(spacing)) and abs(spacing / 0.855 - 1.0) < 0.05, f"spacing {spacing}")
    # the paper's sign: friction resists the +x sliding, so F_fri on L4 is negative on average
    steady = analyze.steady_mask(mu[:, 1], 0.2)
    cof = -mu[steady, 3].mean() / mu[steady, 4].mean()
    check("friction coefficient -<F_fri>/<F_nor> positive and finite",
          bool(np.isfinite(cof)) and cof > 0, f"{cof:.4f}")
    temps = analyze.read_ave_time(os.path.join(out, "temps.dat"))
    rises = analyze.layer_rises(temps[:, 1], temps[:, 2:7])
    check("L4 is the hottest layer and warms", rises[3] > 0 and
          int(np.argmax(rises)) == 3, "rises L1-L5 " + " ".join(f"{r:.3g}" for r in rises))

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
