#!/usr/bin/python3
"""The figure of doc/results.md, "A thin layer on an elastic half-space": (left) the contact
pressures of Hertz's line contact on the half-space, on the full-depth layer and on the thin
held layer against Hertz's profile for each run's load; (right) the face's rise under a
uniform flux on the conducting half-space, in full-depth SPH and over an insulated bottom,
against the closed form at depth a/2.
usage: bench/halfspace/plot.py OUT.png --hertz RUN ... --heat RUN ...
(runs of examples/contact-mechanics/in.hertz, labelled by their directories' names, as
bench/halfspace/run-cost.sh names them, and of examples/halfspace/in.heat)"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from tribo_sph import halfspace, hertz  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--hertz", nargs="+", default=[])
    p.add_argument("--heat", nargs="+", default=[])
    args = p.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for run in args.hertz:
        par = hertz.parameters(os.path.join(run, "log.lammps"))
        x, y, pr = hertz.read_face(os.path.join(run, "hertz.dump"))
        res = hertz.analyze(run)
        xr = np.round((x - par["x_axis"]) / par["a"]).astype(int)
        cols = np.unique(xr)
        pcol = np.array([pr[xr == c].mean() for c in cols])
        ax1.plot(cols * par["a"] / res["b"], pcol / res["p0"], "o-", ms=4,
                 label=os.path.basename(os.path.normpath(run)))
    s = np.linspace(-1, 1, 201)
    ax1.plot(s, np.sqrt(1 - s * s), "k-", lw=1, label="Hertz")
    ax1.set_xlabel("x / b (each run's Hertz half-width)")
    ax1.set_ylabel("p / p0")
    ax1.set_title("Hertz's line contact, m 4")
    ax1.legend(fontsize=7)
    for run in args.heat:
        par = halfspace.heat_parameters(os.path.join(run, "log.lammps"))
        t = np.loadtxt(os.path.join(run, "heat.dat"))
        ld = np.sqrt(par["alpha"] * t[:, 1]) / par["a"]
        ax2.plot(ld, t[:, 2], label=f"{par['nz']} layers, {par['base']}")
    if args.heat:
        t = np.loadtxt(os.path.join(args.heat[0], "heat.dat"))
        closed = [halfspace.rise_at(0.5 * par["a"], tt, par["q"], par["kappa"], par["alpha"])
                  if tt > 0 else 0.0 for tt in t[:, 1]]
        ax2.plot(np.sqrt(par["alpha"] * t[:, 1]) / par["a"], closed, "k--", lw=1,
                 label="half-space, depth a/2")
    ax2.set_xlabel("sqrt(alpha t) / a")
    ax2.set_ylabel("the face's rise (K)")
    ax2.set_title("a uniform flux into a layer's face")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
