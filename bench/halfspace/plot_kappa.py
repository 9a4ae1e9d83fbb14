#!/usr/bin/python3
"""The figure and the table of doc/results.md, "A rigid face on the bare half-space": (a)
Westergaard's wavy contact, the pressure against the closed form; (b) the relative contact
area of the self-affine faces against p*; (c) kappa (the fit through the origin over p* <=
0.05) against the grid's spacing per short cut-off, a / lambda_s, with the line through the
resolutions of each face and seed extrapolated to a / lambda_s = 0 (the counted area's excess
grows with the contact's perimeter times a: Yastrebov, Anciaux and Molinari 2017); (d) the
mean gap in h_rms against p*.
usage: bench/halfspace/plot_kappa.py OUT.png --wavy RUN --rough RUN ...
(runs of examples/halfspace/in.kappa: the wavy one with its dumps; the rough ones named as
bench/halfspace/run-kappa.sh names them, wW-nN-sS[-kK]: W short cut-offs across, N spacings,
seed S, penalty K)"""
import argparse
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from tribo_sph import kappa  # noqa: E402


def label(run):
    """(spacings per short cut-off, face name, seed, penalty) from the run's directory."""
    name = os.path.basename(os.path.normpath(run))
    g = re.match(r"w(\d+)-n(\d+)-s(\d+)(?:-k(\d+))?$", name)
    if not g:
        raise ValueError(f"{run}: not named wW-nN-sS[-kK]")
    across, n, seed = int(g.group(1)), int(g.group(2)), int(g.group(3))
    return n / across, f"w{across}", seed, int(g.group(4) or 30)


def extrapolations(rough):
    """kappa at a / lambda_s -> 0 for each face and seed run at two or more resolutions with
    the default penalty: the straight line through (a / lambda_s, kappa)."""
    groups = {}
    for run, res in rough:
        per, face, seed, pen = label(run)
        if pen == 30:
            groups.setdefault((face, seed), []).append((1.0 / per, res["kappa"]))
    out = {}
    for key, pts in sorted(groups.items()):
        if len(pts) >= 2:
            x, y = np.array(pts).T
            slope, icpt = np.polyfit(x, y, 1)
            out[key] = (icpt, slope, sorted(pts))
    return out


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--wavy", default=None)
    p.add_argument("--rough", nargs="+", default=[])
    args = p.parse_args(argv)
    rough = [(run, kappa.analyze(run)) for run in args.rough]
    print("run | a/lambda_s | penalty | kappa (fit) | kappa at p* 0.005, 0.01, 0.02, 0.03, 0.05 | "
          "gamma | gap at p* 0.01 (h_rms)")
    for run, res in rough:
        per, face, seed, pen = label(run)
        ks = ", ".join(f"{r['kappa']:.3f}" for r in res["rows"])
        gap = [r["gap"] for r in res["rows"] if abs(r["pstar"] - 0.01) < 1e-4]
        print(f"{os.path.basename(run)} | 1/{per:g} | {pen} | {res['kappa']:.3f} | {ks} | "
              f"{res['gamma']:.3f} | {gap[0]:.3f}" if gap else "")
    ext = extrapolations(rough)
    for (face, seed), (k0, slope, pts) in ext.items():
        print(f"extrapolated {face} seed {seed}: kappa(a/lambda_s -> 0) {k0:.3f} "
              f"(slope {slope:.2f}, from {len(pts)} resolutions)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(17, 4.2))
    ax = axes[0]
    if args.wavy:
        head, rows = kappa.analyze_wavy(args.wavy)
        estar, lam = head["Estar"], head["nx"] * head["a"]
        for r in rows:
            x, pres = kappa.wavy_sites(args.wavy, r["load"], head)
            pw = math.pi * estar * head["amplitude"] / lam
            c, prof = kappa.westergaard(r["p"], estar, head["amplitude"], lam)
            xs = np.linspace(-1.2 * c, 1.2 * c, 400)
            ax.plot(x / lam, pres / pw, "o", ms=2.5, label=f"p/p_W {r['p'] / pw:.2f}")
            ax.plot(xs / lam, prof(xs) / pw, "k-", lw=0.8)
        ax.set_xlim(-0.3, 0.3)
        ax.set_xlabel("x / lambda")
        ax.set_ylabel("p(x) / p_W")
        ax.set_title("wavy face: Westergaard (lines)")
        ax.legend(fontsize=7)
    ax = axes[1]
    for run, res in rough:
        ps = [r["pstar"] for r in res["rows"]]
        ar = [r["arel"] for r in res["rows"]]
        ax.plot(ps, ar, "o-", ms=3, label=os.path.basename(run))
    xs = np.linspace(0, 0.05, 10)
    ax.plot(xs, 2.0 * xs, "k--", lw=1, label="2 p* (published: slightly above 2)")
    ax.plot(xs, math.sqrt(8 / math.pi) * xs, "k:", lw=1, label="Persson: 1.60 p*")
    ax.set_xlabel("p* = p / (E* g)")
    ax.set_ylabel("A_r / A")
    ax.set_title("self-affine face, H 0.8")
    ax.legend(fontsize=6)
    ax = axes[2]
    for (face, seed), (k0, slope, pts) in ext.items():
        x, y = np.array(pts).T
        line = ax.plot(x, y, "o", label=f"{face} seed {seed}: {k0:.2f} at 0")[0]
        xs = np.linspace(0, x.max(), 10)
        ax.plot(xs, k0 + slope * xs, "-", color=line.get_color(), lw=0.8)
    for run, res in rough:
        per, face, seed, pen = label(run)
        if pen != 30:
            ax.plot([1.0 / per], [res["kappa"]], "x", color="k", label=f"{face} seed {seed}, "
                    f"penalty {pen}")
    ax.axhspan(2.0, 2.2, color="0.85", label="published, slightly above 2")
    ax.set_xlabel("a / lambda_s")
    ax.set_ylabel("kappa (fit, p* <= 0.05)")
    ax.set_xlim(left=0)
    ax.set_title("kappa against the grid")
    ax.legend(fontsize=6)
    ax = axes[3]
    for run, res in rough:
        ax.semilogy([r["gap"] for r in res["rows"]], [r["pstar"] for r in res["rows"]], "o-",
                    ms=3, label=f"{os.path.basename(run)}: gamma {res['gamma']:.2f}")
    ax.set_xlabel("mean gap / h_rms")
    ax.set_ylabel("p*")
    ax.set_title("mean gap: p ~ exp(-u / (gamma h_rms))")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
