#!/usr/bin/python3
"""The main job's mode (in.friction-iron -var mode rigid: slider and substrate as rigid bodies,
pair tribo/sph mechanics no, dt 0.4 ns) against SPH solids (dt 50 ps) on the quick scene (the
first 2 a_CG), both on 2 MPI ranks with the slip friction-heat rule (under the default work
rule the friction heat of this scene is tiny and of either sign, doc/results.md).
usage: test_scene_rigid.py <lmp> <plugin dir> <potentials dir>

Checks: the substrate does not move and the slider moves as a whole (every slider particle
keeps its offset from the first); mu(x) of the two runs within 3 % of its rms of each other
(measured 15 Dec 2026: 0.013 against a signal rms of 1.42, 0.9 %); the friction heat (fix tribo/heat's running total) within
5 %; the L4 rise within 5 % (over the quick scene's 34 ns the conduction out of L4, which
mode rigid leaves to pair tribo/sph mechanics no, is a large part of it: the diffusion time
over one layer is about 30 ns) and L4 the hottest layer in both."""
import os
import re
import sys
import tempfile

import numpy as np

from scene_run import Checks, run_scene
import tribo_sph as analyze

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def positions(path):
    with open(path) as fh:
        lines = fh.read().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS"))) + 1
    rows = sorted((int(v[0]), int(v[1]), float(v[2]), float(v[3]), float(v[4]))
                  for v in (line.split() for line in lines[start:]))
    return np.array(rows)


def friction_heat(log):
    heat = re.findall(r"^\s*\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+(\S+)\s+\S+\s*$",
                      log, re.M)
    return float(heat[-1]) if heat else float("nan")


runs = {}
with tempfile.TemporaryDirectory() as tmp:
    for mode, dt in (("rigid", "4e-4"), ("sph", "5e-5")):
        out = os.path.join(tmp, mode)
        rc, log = run_scene(lmp, plugindir, potentials, out, nprocs=2, quick=1, rule="slip",
                            mode=mode, dt=dt)
        check(f"the quick scene runs in mode {mode}", rc == 0, log[-500:] if rc else "")
        if rc:
            continue
        mu = analyze.read_ave_time(os.path.join(out, "mu.dat"))
        temps = analyze.read_ave_time(os.path.join(out, "temps.dat"))
        snaps = sorted((f for f in os.listdir(out) if f.startswith("snap.")),
                       key=lambda f: int(f.split(".")[1]))
        runs[mode] = {"mu": mu, "rises": analyze.layer_rises(temps[:, 1], temps[:, 2:7]),
                      "heat": friction_heat(log), "first": positions(os.path.join(out, snaps[0])),
                      "last": positions(os.path.join(out, snaps[-1]))}

if len(runs) == 2:
    r, s = runs["rigid"], runs["sph"]
    first, last = r["first"], r["last"]
    sub = first[:, 1] <= 2    # types 1 and 2: the substrate
    check("rigid mode: the substrate does not move", np.array_equal(first[sub], last[sub]))
    off0 = first[~sub, 2:] - first[~sub][0, 2:]
    off1 = last[~sub, 2:] - last[~sub][0, 2:]
    moved = last[~sub][0, 2] - first[~sub][0, 2]
    # the dumps print 6 digits: 1e-4 um at these coordinates
    check("rigid mode: the slider moves as a whole", np.abs(off1 - off0).max() < 3e-4 and
          moved > 1.0, f"largest change of an offset {np.abs(off1 - off0).max():.3g} um, "
          f"moved {moved:.3f} um")
    grid = np.linspace(0.855, min(r["mu"][-1, 1], s["mu"][-1, 1]), 400)
    rms = float(np.sqrt(np.mean((np.interp(grid, r["mu"][:, 1], r["mu"][:, 2]) -
                                 np.interp(grid, s["mu"][:, 1], s["mu"][:, 2])) ** 2)))
    signal = float(np.sqrt(np.mean(np.interp(grid, s["mu"][:, 1], s["mu"][:, 2]) ** 2)))
    check("mu(x) of rigid and SPH bodies within 3 % of its rms", rms < 0.03 * signal,
          f"rms {rms:.4f}, signal rms {signal:.3f}")
    check("friction heat of rigid and SPH bodies within 5 %",
          abs(r["heat"] / s["heat"] - 1.0) < 0.05, f"{r['heat']:.4g} against {s['heat']:.4g} fJ")
    check("L4 rise of rigid and SPH bodies within 5 %",
          abs(r["rises"][3] / s["rises"][3] - 1.0) < 0.05,
          f"{r['rises'][3]:.4g} against {s['rises'][3]:.4g} K")
    for mode, run in runs.items():
        check(f"L4 is the hottest layer in mode {mode}", int(np.argmax(run["rises"])) == 3,
              "rises L1-L5 " + " ".join(f"{x:.3g}" for x in run["rises"]))

check.finish()
