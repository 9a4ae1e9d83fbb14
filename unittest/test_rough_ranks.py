#!/usr/bin/python3
"""The friction-rough scene on 1, 4 and 8 MPI ranks (oversubscribed here): the same numbers.
The quick slab of test_rough_quick (32 x 4 columns, 1812 particles), settled 0.003 us and slid
0.05 um at 20 m/s (about 430 steps), its output (rough.dat: friction force, load, mu, contact
area and pairs, every energy of the budget, the temperatures, mu's normal and junction parts,
the slider's momentum), written with 12 digits, on 4 and 8 ranks against 1 rank:
- the line of centres on LAMMPS's even grid, and on 4 ranks with 'balance shift' (the planes
  moved after the settling);
- the face law (normal surface, faces placed by tribo_sph.rough --contact surface), whose
  surface normals take two more communications per step.
Each column must agree to 1e-10 of its largest magnitude over the run (the viscous heat,
zero here (visc 0), to 1e-10 of the drive work).  This is a test of the communication and
of the decomposition (ghosts, reverse sums, the contact's history across rank boundaries),
not of physics: the numbers themselves are test_rough_quick's to check.
usage: test_rough_ranks.py <lmp> <plugin dir> <potentials dir>"""
import os
import sys
import tempfile

import numpy as np

from scene_run import Checks, run_input
from tribo_sph import rough

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "examples", "friction-rough", "in.friction-rough")
TOL = 1e-10

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def run(top, name, data, nprocs, *var):
    """The scene into top/name on nprocs ranks; its rough.dat as an array and its header."""
    out = os.path.join(top, name)
    os.makedirs(out)
    r = run_input(lmp, plugindir, potentials, SCRIPT, out,
                  ["-var", "data", data, "-var", "settle", "0.003", "-var", "slide", "0.05",
                   "-var", "V", "20", "-var", "nout", "200", *var], nprocs=nprocs)
    check(f"{name} ends", r.returncode == 0, r.stderr[-800:])
    path = os.path.join(out, "rough.dat")
    if r.returncode != 0 or not os.path.isfile(path):
        return None, None
    names = open(path).readlines()[1].split()[1:]
    return np.loadtxt(path, ndmin=2), names


def compare(name, ref, names, got):
    if ref is None or got is None:
        check(f"{name}: both runs wrote rough.dat", False)
        return
    if got.shape != ref.shape:
        check(f"{name}: as many rows and columns as on 1 rank", False, f"{got.shape} {ref.shape}")
        return
    scale = np.abs(ref).max(axis=0)
    # a column that is zero but for round-off (the viscous heat without viscosity) is
    # measured against the drive work
    scale[names.index("v_qvisc")] = np.abs(ref[:, names.index("v_wd")]).max()
    dev = np.abs(got - ref).max(axis=0) / np.where(scale > 0, scale, 1.0)
    worst = int(np.argmax(dev))
    check(f"{name}: every column within {TOL:g} of 1 rank's", dev[worst] <= TOL,
          f"worst {names[worst]} {dev[worst]:.1e}, {ref.shape[0]} rows")


with tempfile.TemporaryDirectory() as top:
    common = ["--a", "0.5", "--nx", "32", "--ny", "4", "--ridged", "--rms", "0.4",
              "--sub-layers", "6", "--slider-layers", "6", "--seed", "1"]
    centres = os.path.join(top, "centres.data")
    faces = os.path.join(top, "faces.data")
    check("the generator wrote the data files",
          rough.main([centres, *common]) == 0 and
          rough.main([faces, *common, "--contact", "surface"]) == 0)
    ref, names = run(top, "centres_np1", centres, 1)
    for n in (4, 8):
        compare(f"line of centres, {n} ranks", ref, names, run(top, f"centres_np{n}", centres, n)[0])
    compare("line of centres, 4 ranks, balance shift", ref, names,
            run(top, "centres_np4_shift", centres, 4, "-var", "balance", "shift")[0])
    fref, fnames = run(top, "surface_np1", faces, 1, "-var", "normal", "surface")
    compare("face law (surface), 8 ranks", fref, fnames,
            run(top, "surface_np8", faces, 8, "-var", "normal", "surface")[0])
check.finish()
