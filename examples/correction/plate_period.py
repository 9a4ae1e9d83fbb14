#!/usr/bin/python3
"""The period and the energy drift of an in.plate run: the first period from the tip's
deflection y(t) (two successive upward zero crossings, linearly interpolated; the run starts
at y = 0 moving up), and |E(t) - E(0)| / E(0) at the end.
usage: plate_period.py plate.dat [...]"""
import sys

import numpy as np


def analyse(path):
    head = open(path).readline()
    theory = float(head.split("period(theory)=")[1].split()[0])
    t, y, ke, u, e = np.loadtxt(path, unpack=True)
    y = y - y[0]
    up = [t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
          for i in range(1, len(t) - 1) if y[i] < 0.0 <= y[i + 1]]
    period = up[0] if up else float("nan")
    return theory, period, abs(e[-1] - e[0]) / e[0], y.max()


if __name__ == "__main__":
    for f in sys.argv[1:]:
        th, p, drift, amp = analyse(f)
        print(f"{f}: period {p:.5f} s, theory {th:.5f} s, ratio {p / th:.4f}, energy drift "
              f"{drift:.2e}, amplitude {amp:.3e} m")
