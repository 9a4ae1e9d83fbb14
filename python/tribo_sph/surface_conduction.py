"""Conduction at a free surface (examples/correction/in.surface-conduction) against the closed
forms of a semi-infinite body.  The top layer stands for the slab -a/2 < z < a/2 below the
surface at z = -a/2, so the comparison is with the closed form at depth a/2 below the surface:
- insulated, the top d = 4 a hotter by dT0: dT = dT0/2 [erf((d - x)/(2 s)) + erf((d + x)/(2 s))];
- flux q into the surface: dT = (2 q/k) [s/sqrt(pi) exp(-x^2/(4 s^2)) - (x/2) erfc(x/(2 s))],
with s = sqrt(kappa t), x = a/2.  Reports measured/closed form of the rise at sqrt(kappa t) =
l = 1, 2, 4, 8 a (l: the diffusion length).
Used by examples/correction/surface_conduction.py and unittest/test_correction_scene.py."""
import math
import os
import subprocess

from scipy.special import erf, erfc

LENGTHS = (1, 2, 4, 8)


def run(lmp, script, case, correction, cwd, nprocs=1):
    """Run the input script (in.surface-conduction) for the case and the correction; returns
    parse() of its screen output."""
    cmd = [lmp, "-in", script, "-var", "case", case,
           "-var", "correction", correction, "-log", "none", "-echo", "none"]
    if nprocs > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(nprocs)] + cmd
        if os.geteuid() == 0:
            cmd.insert(1, "--allow-run-as-root")
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd,
                         env=dict(os.environ, OMP_NUM_THREADS="1"), check=True).stdout
    return parse(out)


def parse(text):
    """The header values and the rows (time, T of the top layer) of a run's screen output."""
    head, rows, on = {}, [], False
    for line in text.splitlines():
        w = line.split()
        if w[:1] == ["surface:"]:
            head = {w[i]: w[i + 1] for i in range(1, len(w) - 1, 2)}
        elif w[:1] == ["Step"]:
            on = True
        elif on:
            try:
                rows.append((float(w[1]), float(w[2])))
            except (IndexError, ValueError):
                on = False
    return head, rows


def closed_form(head, t):
    a, k, kappa = float(head["a"]), float(head["k"]), float(head["kappa"])
    x, s = 0.5 * a, math.sqrt(kappa * t)
    if head["case"] == "insulated":
        d = 4 * a
        return 0.5 * (erf((d - x) / (2 * s)) + erf((d + x) / (2 * s)))
    q = float(head["q"])
    return (2 * q / k) * (s / math.sqrt(math.pi) * math.exp(-x * x / (4 * s * s))
                          - 0.5 * x * erfc(x / (2 * s)))


def ratios(head, rows):
    """measured/closed-form rise at sqrt(kappa t) = l a for l in LENGTHS"""
    a, kappa = float(head["a"]), float(head["kappa"])
    out = []
    for l in LENGTHS:
        t = (l * a) ** 2 / kappa
        tt, temp = min(rows, key=lambda r: abs(r[0] - t))
        out.append((temp - 300.0) / closed_form(head, tt))
    return out

