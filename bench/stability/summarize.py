#!/usr/bin/python3
"""The table of bench/stability/run-friction-step.sh: per run the energy budget's error
(relative to the drive's work) at each quarter of the slide and its largest magnitude, mu with
its standard error (5 blocks of the last 3/4 of the slide), the heat split, from
tribo_sph.rough_scene.
usage: summarize.py OUT"""
import os
import sys

import numpy as np
from tribo_sph import rough_scene

RUNS = [("ab2_visc0", "ab2, no viscosity, 0.175 a/c_L"),
        ("ab2_visc0_halfdt", "ab2, no viscosity, 0.0875 a/c_L"),
        ("ab2_visc05", "ab2, viscosity 0.5, 0.175 a/c_L"),
        ("euler_visc0", "euler, no viscosity, 0.175 a/c_L")]


def budget_errors(path):
    d = np.loadtxt(os.path.join(path, "rough.dat"))
    # distance, drive work, load work, dke, dpe, de: columns 1, 8-12
    err = (d[:, 8] + d[:, 9] - d[:, 10] - d[:, 11] - d[:, 12]) / d[:, 8]
    quarters = [err[min(len(err) - 1, int(round(q * len(err))) - 1)] for q in (0.25, 0.5, 0.75, 1.0)]
    # (the first rows divide by a drive work that has barely started)
    return d[-1, 1], quarters, np.max(np.abs(err[d[:, 1] >= 0.1 * d[-1, 1]]))


def main(out):
    print(open(os.path.join(out, "cpu.txt")).read().strip())
    print("| run | slide (um) | budget error at 1/4, 1/2, 3/4, end of the slide | largest after 1/10 | mu +- SE "
          "| plastic share | slip share | viscous share |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, label in RUNS:
        path = os.path.join(out, name)
        if not os.path.exists(os.path.join(path, "rough.dat")):
            continue
        dist, q, largest = budget_errors(path)
        r = rough_scene.summary(path)
        print(f"| {label} | {dist:.2f} | {', '.join(f'{x:.1e}' for x in q)} | {largest:.1e} | "
              f"{r['mu']:.3f} +- {r['mu_se']:.3f} | {r['plastic_share']:.3f} | "
              f"{r['slip_share']:.4f} | {r['viscous_share']:.4f} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "runs"))
