"""Readers of the knob studies' runs (bench/knobs): the errors of the heat and wave knob runs
against their closed forms, and mu and the L4 rise of the scene knob runs.  Used by
bench/knobs/knobs.py, bench/knobs/scene_knobs.py and bench/precision_table.py."""
import math
import os
import re

import numpy as np
from scipy.special import erf

from .constants import A_CG

# the heat and wave knobs (bench/knobs/in.knob-heat, in.knob-wave)
L_HEAT, T_END = 68.4, 1.0                  # um, us
ALPHA = 80.2 / (7860.0 * 450.2) * 1e6      # kappa / (rho Cp), um^2/us (Fe-const.thermal)
L_WAVE = 34.2
C_THEORY = math.sqrt((1.075e8 + 4 * 5.25e7 / 3) / 7.86)   # um/us


def erf_profile(x, a, t=T_END, alpha=ALPHA):
    """300 K / 400 K half-bars, interfaces at 17.1 - a/2 and 51.3 - a/2, periodic images."""
    x1, x2 = 17.1 - 0.5 * a, 51.3 - 0.5 * a
    s = 2.0 * math.sqrt(alpha * t)
    T = np.full_like(x, 300.0)
    for k in (-1, 0, 1):
        T += 50.0 * (erf((x - x1 - k * L_HEAT) / s) - erf((x - x2 - k * L_HEAT) / s))
    return T


def heat_error(dump, a):
    """RMS of the SPH temperatures against the erf solution, over the 100 K step."""
    rows = []
    with open(dump) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    for l in lines[start:]:
        w = l.split()
        rows.append((float(w[1]), float(w[2])))
    x, T = np.array(rows).T
    return float(np.sqrt(np.mean((T - erf_profile(x, a)) ** 2)) / 100.0)


def wave_speed(dat):
    """c from the first two kinetic-energy minima (at L/(4c) and 3L/(4c)), each refined by a
    parabola through the minimum sample and its neighbours."""
    d = np.loadtxt(dat)
    t, ke = d[:, 0], d[:, 1]
    mins = [i for i in range(1, len(ke) - 1) if ke[i] <= ke[i - 1] and ke[i] < ke[i + 1]]
    if len(mins) < 2:
        return float("nan")
    tm = []
    for i in mins[:2]:
        y0, y1, y2 = ke[i - 1], ke[i], ke[i + 1]
        h = t[i + 1] - t[i]
        tm.append(t[i] + 0.5 * h * (y0 - y2) / (y0 - 2 * y1 + y2))
    return L_WAVE / (2.0 * (tm[1] - tm[0]))


def loop_time(log):
    m = re.search(r"Loop time of ([\d.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms",
                  open(log).read())
    return (float(m.group(1)), int(m.group(2)), int(m.group(3))) if m else (float("nan"), 0, 0)


# the scene knobs (bench/knobs/run-scene-knobs.sh); mu is averaged from the end of the first
# stick-slip period (A_CG) on
def load(path):
    return np.loadtxt(path, comments="#", ndmin=2)


def read_run(d):
    fields = open(os.path.join(d, "setting.txt")).read().split()
    name, kcut, hmode, dt = fields[:4]
    mode = fields[4] if len(fields) > 4 else "sph"
    prec = fields[5] if len(fields) > 5 else "double"
    run = {"name": name, "kcut": float(kcut), "hmode": hmode, "dt": float(dt), "dir": d,
           "mode": mode, "prec": prec}
    log = open(os.path.join(d, "log.lammps")).read()
    m = re.search(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps", log)
    run["ok"] = m is not None
    if not m:
        err = re.search(r"ERROR: (.*)", log)
        run["why"] = err.group(1)[:120] if err else "no Loop time line"
        return run
    run["loop"], run["steps"] = float(m.group(1)), int(m.group(3))
    mu = load(os.path.join(d, "mu.dat"))
    temps = load(os.path.join(d, "temps.dat"))
    run["dist"], run["mu"] = mu[:, 1], mu[:, 2]
    run["tdist"], run["TL4"] = temps[:, 1], temps[:, 5]    # columns: step dist L1..L5
    return run


def at_common_end(run, end):
    """mean mu over [a_CG, end] and the L4 rise at end, the same distance for every run
    (the output rows of runs with other time steps fall at other distances)"""
    grid = np.linspace(A_CG, end, 400)
    run["mu_mean"] = float(np.mean(np.interp(grid, run["dist"], run["mu"])))
    run["dT_L4"] = float(np.interp(end, run["tdist"], run["TL4"]) - run["TL4"][0])


def mu_rms(run, ref, end):
    """rms of mu(x) of run against ref over [a_CG, end]"""
    grid = np.linspace(A_CG, end, 400)
    return float(np.sqrt(np.mean((np.interp(grid, run["dist"], run["mu"]) -
                                  np.interp(grid, ref["dist"], ref["mu"])) ** 2)))
