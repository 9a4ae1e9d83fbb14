#!/usr/bin/python3
"""Conduction at a free surface: runs in.surface-conduction (this folder) for both cases with
correction none and gradient and prints the measured/closed-form rise at sqrt(kappa t) = 1, 2,
4, 8 a (the analysis: tribo_sph.surface_conduction; PYTHONPATH from build/env.sh).
usage: surface_conduction.py [lmp]"""
import os
import sys

from tribo_sph import surface_conduction as sc

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "in.surface-conduction")

if __name__ == "__main__":
    lmp = sys.argv[1] if len(sys.argv) > 1 else os.environ["LMP"]
    print("case       correction  " + "  ".join(f"l/a={l}" for l in sc.LENGTHS))
    for case in ("insulated", "flux"):
        for corr in ("none", "gradient"):
            r = sc.ratios(*sc.run(lmp, SCRIPT, case, corr, os.getcwd()))
            print(f"{case:10s} {corr:10s}  " + "  ".join(f"{x:.4f}" for x in r))
