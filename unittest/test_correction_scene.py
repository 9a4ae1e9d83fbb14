#!/usr/bin/python3
"""pair tribo/sph correction gradient on scenes, against closed forms (about 50 s, 1 and 2 ranks):
- conduction at a free surface (examples/correction/in.surface-conduction): an insulated
  surface and a surface under a flux, the top layer's rise against the closed forms of a
  semi-infinite body at depth a/2, at the diffusion lengths sqrt(kappa t) = 4 a and 8 a:
  within 2 % with the correction (measured, 24 Dec 2026: insulated 1.008, 1.007; flux 0.993,
  0.999); without it the flux case is 2.4 % and 1.7 % low (its bulk conducts with the
  lattice factor 1.027), which the test asserts too, so that it fails if the correction stops
  acting;
- the 10-particle iron cube in compression of examples/plasticity/in.compression (elastic,
  plates held laterally): the slope of the gauge section's stress against its strain within
  2 % of E (measured 0.994 E), against 1.18 E without the correction.
usage: test_correction_scene.py <lmp> <plugin dir> <potentials dir>"""
import os
import sys
import tempfile

import numpy as np

from scene_run import Checks

from tribo_sph import surface_conduction as sc

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "examples")
SCRIPT = os.path.join(EXAMPLES, "correction", "in.surface-conduction")

lmp, plugindir, potentials = sys.argv[1:4]
os.environ.update(LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials)
check = Checks()

with tempfile.TemporaryDirectory() as tmp:
    for case in ("insulated", "flux"):
        got = {}
        for corr, nprocs in (("none", 1), ("gradient", 2)):
            got[corr] = sc.ratios(*sc.run(lmp, SCRIPT, case, corr, tmp, nprocs))
        g4, g8 = got["gradient"][2], got["gradient"][3]
        check(f"{case}: with the correction the rise at l = 4 a and 8 a is within 2 %",
              abs(g4 - 1) < 0.02 and abs(g8 - 1) < 0.02, f"{g4:.4f}, {g8:.4f}")
        if case == "flux":
            n4 = got["none"][2]
            check("flux: without the correction the rise at l = 4 a is more than 2 % low",
                  n4 < 0.98, f"{n4:.4f}")

    def stiffness(corr):
        out = os.path.join(tmp, f"cube_{corr}.dat")
        rc = os.system(f"cd {tmp} && OMP_NUM_THREADS=1 {lmp} -in "
                       f"{EXAMPLES}/plasticity/in.compression -var model elastic -var correction "
                       f"{corr} -var tend 6e-6 -var nrows 60 -var outfile {out} -log none "
                       f"-screen none")
        check(f"the cube with correction {corr} runs", rc == 0, f"rc {rc}")
        d = np.loadtxt(out)
        eps, szz, epsg = d[:, 1], d[:, 2], d[:, 8]
        m = (-eps > 0.001) & (-eps < 0.005)
        return (szz[m] @ epsg[m]) / (epsg[m] @ epsg[m]) / 211e9

    e_corr, e_none = stiffness("gradient"), stiffness("none")
    check("the 10-particle cube's stiffness with the correction is within 2 % of E",
          abs(e_corr - 1) < 0.02, f"{e_corr:.3f} E")
    check("without the correction it is more than 10 % too stiff", e_none > 1.1,
          f"{e_none:.3f} E")
check.finish()
