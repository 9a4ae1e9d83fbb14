#!/usr/bin/python3
"""The table and figure of the moving-source check (bench/jaeger/run-jaeger.sh): every run in
STUDYDIR against Jaeger's full solution, with its cost (atom-steps and CPU seconds of the run).
usage: jaeger_study.py STUDYDIR [--out DIR]   (writes DIR/jaeger.dat and DIR/jaeger.png)"""
import argparse
import glob
import os
import platform
import re

import numpy as np
import matplotlib.pyplot as plt
from tribo_sph import jaeger


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown CPU"


def cost(outdir):
    log = open(os.path.join(outdir, "log.lammps")).read()
    m = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", log)
    secs = sum(float(t) for t, _, _ in m)
    return secs, sum(int(s) * int(n) for _, s, n in m)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()
    rows = []
    for d in sorted(glob.glob(os.path.join(args.study, "Pe*_res*"))):
        if not os.path.exists(os.path.join(d, "done")):
            continue
        run = jaeger.read_scene(d)
        c = jaeger.compare_scene(run)
        secs, atomsteps = cost(d)
        rows.append((c["Pe"], c["res"], c["jaeger_surface_max"], c["jaeger_depth_max"],
                     c["sim_max"], c["err_max"], c["err_surface"], c["rms_rel"], atomsteps, secs,
                     run))
    rows.sort(key=lambda r: (r[0], r[1]))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "jaeger.dat"), "w") as f:
        f.write(f"# moving band source against Jaeger (1942); CPU: {cpu_model()}, 1 core per run\n")
        f.write("# dT in K (q set for a 1 K high-Pe maximum); err_max: simulated maximum against "
                "Jaeger at the particles' depth a/2; err_surf: against the surface maximum; "
                "rms: profile over -3l..2l against Jaeger at a/2, relative to its maximum\n")
        f.write("# Pe  l/a  jaeger_surf_max  jaeger_depth_max  sim_max  err_max  err_surf  rms  "
                "atom_steps  cpu_s\n")
        for r in rows:
            f.write(" ".join(f"{v:.6g}" for v in r[:10]) + "\n")
    for r in rows:
        print(f"Pe {r[0]:5g} l/a {r[1]:3g}: max {r[4]:.4f} K, Jaeger {r[3]:.4f} at a/2 "
              f"({r[5]:+.2%}), {r[2]:.4f} at the surface ({r[6]:+.2%}), rms {r[7]:.2%}, "
              f"{r[8]:.3g} atom-steps, {r[9]:.1f} s")

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in rows:
        if r[1] != max(rr[1] for rr in rows if rr[0] == r[0]):
            continue
        run, l = r[10], r[10]["l"]
        X = np.linspace(-3 * l, 2 * l, 200)
        ref = jaeger.band_rise_at_depth(X, 0.5 * run["a"], run["q"], l, run["V"], run["k"],
                                        run["kappa"])
        line, = ax1.plot(X / l, ref, lw=1)
        sel = (run["X"] > -3 * l) & (run["X"] < 2 * l)
        ax1.plot(run["X"][sel] / l, run["dT"][sel], "o", ms=3, color=line.get_color(),
                 label=f"Pe {r[0]:g}, l/a {r[1]:g}")
    ax1.set_xlabel("X / l (source frame, + ahead)")
    ax1.set_ylabel("temperature rise of the top layer (K)")
    ax1.set_title("lines: Jaeger at depth a/2; points: SPH")
    ax1.legend(fontsize=8)
    for pe in sorted({r[0] for r in rows}):
        sub = [r for r in rows if r[0] == pe]
        ax2.loglog([r[9] for r in sub], [abs(r[5]) for r in sub], "o-", label=f"Pe {pe:g}")
    ax2.set_xlabel("CPU seconds of the run (1 core)")
    ax2.set_ylabel("|error of the maximum| against Jaeger at a/2")
    ax2.set_title(cpu_model(), fontsize=8)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "jaeger.png"), dpi=110)


if __name__ == "__main__":
    main()
