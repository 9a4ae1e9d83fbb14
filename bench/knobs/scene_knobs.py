#!/usr/bin/python3
"""Errors of the scene knob study (bench/knobs/run-scene-knobs.sh): mu and the L4 temperature
rise of each setting against the first (the finest), as a markdown table and a Pareto plot.

    scene_knobs.py RUNS_DIR OUT.md OUT.png

RUNS_DIR holds one directory per setting with mu.dat, temps.dat (in.friction-iron's fix
ave/time files), log.lammps and setting.txt (name kcut hmode dt [mode [precision]]); a run that stopped has no
"Loop time" line in its log and is reported as such."""
import os
import re
import sys

import numpy as np

A_CG = 0.855    # um: mu is averaged from the end of the first stick-slip period on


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


def main(runs_dir, out_md, out_png):
    names = sorted(os.listdir(runs_dir))
    runs = [read_run(os.path.join(runs_dir, n)) for n in names
            if os.path.isfile(os.path.join(runs_dir, n, "setting.txt"))]
    ref = next(r for r in runs if r["name"].startswith("finest"))
    if not ref["ok"]:
        raise SystemExit("scene_knobs: the reference run stopped: " + ref["why"])
    end = min(min(r["dist"][-1], r["tdist"][-1]) for r in runs if r["ok"])
    for r in runs:
        if r["ok"]:
            at_common_end(r, end)
    grid = np.linspace(A_CG, end, 400)
    mu_ref = np.interp(grid, ref["dist"], ref["mu"])
    lines = ["| setting | bodies | cutoff / h | h | dt (ps) | loop s (steps) | cost / study | mean mu "
             "| mu - mu_finest | rms of mu(x) - mu_finest(x) | L4 rise (K) | rise - rise_finest (K) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    main = next(r for r in runs if r["name"].startswith("study"))
    for r in sorted(runs, key=lambda r: (not r["name"].startswith("finest"), r["name"])):
        bodies = ("SPH" if r["mode"] == "sph" else "rigid") + (
            ", mixed precision" if r["prec"] == "mixed" else "")
        head = "| %s | %s | %g | %s | %g |" % (r["name"], bodies, r["kcut"], r["hmode"],
                                              r["dt"] * 1e6)
        if not r["ok"]:
            lines.append(head + " stopped: %s | | | | | | |" % r["why"].replace("|", "/"))
            continue
        r["rms"] = float(np.sqrt(np.mean((np.interp(grid, r["dist"], r["mu"]) - mu_ref) ** 2)))
        r["cost"] = r["loop"] / main["loop"]
        lines.append(head + " %.1f (%d) | %.2f | %+.4f | %+.4f | %.4f | %.4f | %+.4f |" % (
            r["loop"], r["steps"], r["cost"], r["mu_mean"], r["mu_mean"] - ref["mu_mean"],
            r["rms"], r["dT_L4"], r["dT_L4"] - ref["dT_L4"]))
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for r in runs:
        if not r["ok"] or r is ref:
            continue
        axes[0].scatter(r["cost"], r["rms"])
        axes[0].annotate(r["name"], (r["cost"], r["rms"]), fontsize=7)
        axes[1].scatter(r["cost"], abs(r["dT_L4"] - ref["dT_L4"]) + 1e-6)
        axes[1].annotate(r["name"], (r["cost"], abs(r["dT_L4"] - ref["dT_L4"]) + 1e-6), fontsize=7)
    axes[0].set_ylabel("rms of mu(x) - mu_finest(x)")
    axes[1].set_ylabel("|L4 rise - L4 rise_finest| (K)")
    for ax in axes:
        ax.set_xlabel("cost / the study's settings (loop time)")
        ax.set_xscale("log")
        ax.set_yscale("log")
    fig.suptitle("Scene knobs: Case 2, 50 m/s, first %.1f um; reference: %s" % (end, ref["name"]),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:4])
