#!/usr/bin/python3
"""Hard cases of the paper's scene that the package must survive, each a short run
of examples/friction-iron/in.friction-iron.  usage: test_hard_cases.py <lmp> <plugin dir>
<potentials dir>

- the paper's dt = 285 ps: without adapt the run is warned at setup and stops with a clear
  error when it runs away (no hang, no crash, no silent garbage); with adapt yes fix tribo/sph
  sets a stable time step and the slide completes;
- V = 200 m/s;
- a hot slider (1110 K, 1000 K hotter) on a cold substrate (110 K): heat flows across the interface, the
  temperatures stay inside the thermal table;
- the slider pulled off the substrate: the interface forces vanish, mu stays finite;
- the contact across a sub-domain boundary from the first step: 2 ranks give the 1-rank
  forces."""
import os
import re
import sys
import tempfile

import numpy as np

from scene_run import Checks, run_scene
import tribo_sph as analyze

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def scene(out, nprocs=1, **var):
    """Run the scene into out with these variables; (return code, log text, mu rows, temps)."""
    rc, log = run_scene(lmp, plugindir, potentials, out, nprocs, **var)
    mu = temps = None
    if os.path.isfile(os.path.join(out, "mu.dat")):
        mu = analyze.read_ave_time(os.path.join(out, "mu.dat"))
    if os.path.isfile(os.path.join(out, "temps.dat")):
        temps = analyze.read_ave_time(os.path.join(out, "temps.dat"))
    return rc, log, mu, temps


with tempfile.TemporaryDirectory() as tmp:
    # the paper's time step, 8.8 x the CFL estimate
    rc, log, mu, _ = scene(os.path.join(tmp, "dt285"), dt=2.85e-4, length=0.855)
    # the run is warned at setup and stops at the first non-finite state or the first
    # temperature the runaway drives out of the thermal table, whichever comes first
    err = re.search(r"ERROR: Fix tribo/(sph|heat).*", log)
    warn = re.search(r"WARNING: Fix tribo/sph: time step 0.000285 exceeds the CFL estimate", log)
    step = re.search(r"at step (\d+)", err.group(0)) if err else None
    check("dt = 285 ps without adapt: warned at setup, stopped with a clear error",
          rc != 0 and warn is not None and err is not None and step is not None,
          err.group(0)[:160] if err else f"exit {rc}, no ERROR line")
    print(f"  dt = 285 ps: stopped at step {step.group(1) if step else '?'}")
    rc, log, mu, _ = scene(os.path.join(tmp, "dt285adapt"), dt=2.85e-4, adapt="yes",
                           length=0.2)
    m = re.search(r"Fix tribo/sph: CFL estimate of the stable time step ([-+\d.eE]+) "
                  r"\(courant [\d.]+\), time step ([-+\d.eE]+)", log)
    check("dt = 285 ps with adapt yes: the run starts at the CFL estimate",
          m is not None and float(m.group(2)) == float(m.group(1)) and float(m.group(2)) < 1e-4,
          m.group(0) if m else "no CFL line in the log")
    check("dt = 285 ps with adapt yes: the slide completes with the CFL time step",
          rc == 0 and mu is not None and abs(mu[-1, 1] - 0.2) < 0.01
          and bool(np.all(np.isfinite(mu[:, 2:]))),
          f"exit {rc}, distance {mu[-1, 1] if mu is not None else None}")

    # V = 200 m/s, 4 x the paper's velocity (K V fixed: softer springs)
    rc, log, mu, _ = scene(os.path.join(tmp, "v200"), V=200, length=0.855, dt=3e-5)
    check("V = 200 m/s: completes, mu finite",
          rc == 0 and mu is not None and abs(mu[-1, 1] - 0.855) < 0.02
          and bool(np.all(np.isfinite(mu[:, 2:]))), f"exit {rc}")

    # a slider 1000 K hotter than the substrate (the table spans 100-1184 K)
    rc, log, mu, T = scene(os.path.join(tmp, "hot"), tslider=1110, tsubstrate=110, length=0.3,
                           dt=5e-5)
    ok = rc == 0 and T is not None and len(T) > 1
    check("hot slider: completes", ok, f"exit {rc}")
    if ok:
        L3, L4 = T[:, 4], T[:, 5]
        check("hot slider: L4 cools and L3 warms across the interface",
              L4[-1] < 1110 - 1 and L3[-1] > 110 + 1, f"L4 {L4[-1]:.2f} K, L3 {L3[-1]:.2f} K")
        check("hot slider: all temperatures inside 110-1110 K",
              bool(np.all((T[:, 2:] >= 110 - 1e-6) & (T[:, 2:] <= 1110 + 1e-6))))

    # the slider pulled off: 100 MPa upwards on its top layer
    rc, log, mu, _ = scene(os.path.join(tmp, "liftoff"), pressure=-1e5, length=0.855,
                           dt=5e-5)
    ok = rc == 0 and mu is not None
    check("lift-off: completes", ok, f"exit {rc}")
    if ok:
        check("lift-off: the interface forces vanish once the slider is off",
              mu[-1, 6] == 0.0 and mu[-1, 8] == 0.0,
              f"F_fri,int {mu[-1, 6]}, F_nor,int {mu[-1, 8]}")
        check("lift-off: mu finite throughout", bool(np.all(np.isfinite(mu[:, 2]))))

    # the contact across the boundary between 2 sub-domains (cut at 15 % of the box along x,
    # through the slider) against 1 rank: the same forces to round-off
    _, _, mu1, _ = scene(os.path.join(tmp, "np1"), length=0.2, dt=5e-5)
    rc, log, mu2, _ = scene(os.path.join(tmp, "np2"), nprocs=2, cut=0.15, length=0.2, dt=5e-5)
    m = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", log)
    check("2 ranks split along x", rc == 0 and m is not None and m.groups() == ("2", "1", "1"),
          m.group(0) if m else f"exit {rc}")
    ok = mu1 is not None and mu2 is not None and mu1.shape == mu2.shape
    check("1 and 2 ranks give the same number of samples", ok)
    if ok:
        scale = np.abs(mu1[:, 3:]).max(axis=0) + 1e-30
        err = (np.abs(mu1[:, 3:] - mu2[:, 3:]) / scale).max()
        check("contact across sub-domains: forces of 2 ranks = 1 rank within 1e-8", err < 1e-8,
              f"max relative difference {err:.2e}")

check.finish()
