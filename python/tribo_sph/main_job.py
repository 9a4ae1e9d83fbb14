"""Accuracy of the main job over the whole slide (Case 2, 50 m/s, 55.575 um): each run against
a reference run of in.friction-iron (bench/run-bench.sh: SPH bodies, kernel cutoff 3h, dt 15 ps,
which the scene knob study puts 1e-4 in the rms of mu(x) and 0.0005 K in the L4 rise from its
finest setting).  Per run: the rms of mu(x) - mu_ref(x) on a common grid from a_CG to the
shorter run's end, the stick-slip spacing (median peak distance of the steady part) and the
rise of the L4 temperature (mean over the last 20 % of the slide minus the start), as the
README's analysis computes them; LAMMPS's loop time from the log.  The command line is
bench/main_job_accuracy.py.
"""
import os
import re

import numpy as np

from .stats import layer_rises, orientation, peak_spacing, steady_mask

A_CG = 0.855
L4 = 3    # column of L4 in temps.dat after step and distance: L1 L2 L3 L4 L5


def read(d):
    mu = np.loadtxt(os.path.join(d, "mu.dat"), comments="#", ndmin=2)
    temps = np.loadtxt(os.path.join(d, "temps.dat"), comments="#", ndmin=2)
    mu = mu[mu[:, 0] > mu[0, 0]]    # the step-0 row has no force yet
    log = open(os.path.join(d, "log.lammps")).read()
    m = re.search(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps", log)
    dist, m_x = mu[:, 1], mu[:, 2]
    s = orientation(m_x[steady_mask(dist)])
    spacing, _ = peak_spacing(dist, m_x, start_fraction=0.2, orient=s)
    rise = float(layer_rises(temps[:, 1], temps[:, 2:7])[L4])
    return {"dist": dist, "mu": m_x, "spacing": spacing / A_CG, "rise": rise,
            "loop": float(m.group(1)) if m else float("nan"), "steps": int(m.group(3)) if m else 0}


def accuracy_table(out_md, ref_dir, runs):
    ref = read(ref_dir)
    lines = ["| run | loop s (steps) | rms of mu(x) - mu_ref(x) | stick-slip spacing / a_CG "
             "| L4 rise (K) | rise / rise_ref - 1 |",
             "| --- | --- | --- | --- | --- | --- |",
             "| reference (SPH, 3h, dt 15 ps) | %.1f (%d) | 0 | %.4f | %.4f | 0 |" % (
                 ref["loop"], ref["steps"], ref["spacing"], ref["rise"])]
    for item in runs:
        name, d = item.split("=", 1)
        r = read(d)
        end = min(r["dist"][-1], ref["dist"][-1])
        grid = np.linspace(A_CG, end, 20000)
        rms = float(np.sqrt(np.mean((np.interp(grid, r["dist"], r["mu"]) -
                                     np.interp(grid, ref["dist"], ref["mu"])) ** 2)))
        lines.append("| %s | %.1f (%d) | %.4f | %.4f | %.4f | %+.4f |" % (
            name, r["loop"], r["steps"], rms, r["spacing"], r["rise"], r["rise"] / ref["rise"] - 1))
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
