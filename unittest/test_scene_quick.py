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
import sys
import tempfile

import numpy as np

from scene_run import Checks, run_scene
import tribo_sph as analyze

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()

with tempfile.TemporaryDirectory() as out:
    # L1 positions at the end (the dumps), to check that L1 stays where it was created
    rc, log = run_scene(lmp, plugindir, potentials, out, nprocs=2, quick=1, rule="slip")
    check("the quick scene runs", rc == 0, log[-500:] if rc else "")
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

check.finish()
