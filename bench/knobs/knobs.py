#!/usr/bin/python3
"""Errors of the knob study (bench/knobs): reads the runs of run-knobs.sh and writes the table
(markdown) and the Pareto plot (error against cost).

    knobs.py RUNS_DIR OUT.md OUT.png

RUNS_DIR holds one directory per setting with heat.dump, wave.dat, log.heat, log.wave and
setting.txt (name a cut hmode courant [precision])."""
import math
import os
import re
import sys

import numpy as np
from scipy.special import erf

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


def main(runs, out_md, out_png):
    rows = []
    for name in sorted(os.listdir(runs)):
        d = os.path.join(runs, name)
        files = ("setting.txt", "heat.dump", "wave.dat", "log.heat", "log.wave")
        if not all(os.path.isfile(os.path.join(d, f)) for f in files):
            print("knobs.py: %s is incomplete, left out" % d)
            continue
        fields = open(os.path.join(d, "setting.txt")).read().split()
        a, cut, hmode, courant = fields[1:5]
        prec = fields[5] if len(fields) > 5 else "double"
        a, cut, courant = float(a), float(cut), float(courant)
        r = {"name": name, "a": a, "cut": cut, "hmode": hmode, "courant": courant, "prec": prec}
        r["heat_err"] = heat_error(os.path.join(d, "heat.dump"), a)
        r["heat_s"], r["heat_steps"], r["heat_atoms"] = loop_time(os.path.join(d, "log.heat"))
        c = wave_speed(os.path.join(d, "wave.dat"))
        r["wave_err"] = c / C_THEORY - 1.0
        r["wave_s"], r["wave_steps"], r["wave_atoms"] = loop_time(os.path.join(d, "log.wave"))
        rows.append(r)
    md = ["| setting | spacing (um) | cutoff / h | h | courant | precision | heat: rms error / 100 K | "
          "heat: loop s (atoms) | wave: c / c_theory - 1 | wave: loop s (atoms, steps) |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        md.append("| %s | %.4g | %.3g | %s | %.3g | %s | %.2e | %.2f (%d) | %+.2e | %.2f (%d, %d) |" % (
            r["name"], r["a"], r["cut"], r["hmode"], r["courant"], r["prec"], r["heat_err"], r["heat_s"],
            r["heat_atoms"], r["wave_err"], r["wave_s"], r["wave_atoms"], r["wave_steps"]))
    with open(out_md, "w") as f:
        f.write("\n".join(md) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, cost, title in ((axes[0], "heat_err", "heat_s", "1-D heat conduction vs erf"),
                                 (axes[1], "wave_err", "wave_s", "wave speed vs theory")):
        for r in rows:
            ax.loglog(r[cost], abs(r[key]) + 1e-12, "o")
            ax.annotate(r["name"], (r[cost], abs(r[key]) + 1e-12), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("cost: loop time (s, one core)")
        ax.set_ylabel("|error|")
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    print("knobs.py: wrote %s and %s (%d settings)" % (out_md, out_png, len(rows)))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:4])
