#!/usr/bin/python3
"""The moving band source of examples/moving-source/in.moving-source at Pe = 3 (l/a = 4 and
8, about 3 s) on 2
MPI ranks against Jaeger's full solution (python/tribo_sph/jaeger.py).
usage: test_jaeger_scene.py <lmp> <plugin dir> <potentials dir>

Checks: the maximum of the top layer's temperature rise lies within 3 % of Jaeger's at the
particles' depth a/2 at both resolutions (bench/jaeger's study: -2.6 % and -2.1 %, from the
truncated kernel at the free surface and the cell of the top particles), the error falls
with resolution, the profile over -3l..2l is within 2.5 % rms of the solution's maximum, the
maximum lies behind the centre of the band as Jaeger's does.  A bookkeeping check beside them: the energy the
source put in is found as sum m Cp dT to 0.5 % (the conduction conserves energy pair by pair
by construction; this checks the path from the source through u to T).
And the heat partition of a sliding pad (examples/moving-source/in.blok, Pe 5, l/a 4): the
substrate's share within 5 % of Blok's postulate with the model's own contact resistance
(half a spacing of iron between the pad's heated layer and the substrate's surface; the
conduction at the free surfaces is 2-3 % low at this resolution, as above), and below Blok's
without it; the closure of the energy to 1e-3 is bookkeeping."""
import os
import subprocess
import sys
import tempfile

import numpy as np
from scene_run import Checks
from tribo_sph import jaeger

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "examples", "moving-source", "in.moving-source")

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()
errors = {}
with tempfile.TemporaryDirectory() as top:
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    for res in (4, 8):
        out = os.path.join(top, f"res{res}")
        os.makedirs(out)
        cmd = ["mpirun", "--oversubscribe", "-np", "2", lmp, "-in", SCRIPT, "-var", "Pe", "3",
               "-var", "res", str(res), "-var", "out", out, "-log",
               os.path.join(out, "log.lammps"), "-screen", "none"]
        if os.geteuid() == 0:
            cmd.insert(1, "--allow-run-as-root")
        run = subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL,
                             capture_output=True, text=True, timeout=300)
        check(f"the scene runs at l/a = {res}", run.returncode == 0, run.stderr[-800:])
        if run.returncode:
            continue
        r = jaeger.read_scene(out)
        c = jaeger.compare_scene(r)
        errors[res] = c["err_max"]
        print(f"measured at l/a {res}: {c}")
        check(f"maximum within 3 % of Jaeger's at depth a/2 (l/a {res})", abs(c["err_max"]) < 0.03,
              f"{c['err_max']:+.4f}")
        check(f"profile within 2.5 % rms (l/a {res})", c["rms_rel"] < 0.025, f"{c['rms_rel']:.4f}")
        xmax = r["X"][np.argmax(r["dT"])]
        check(f"the maximum lies behind the centre (l/a {res})", -r["l"] <= xmax < 0,
              f"X_max {xmax:.3f} um, l {r['l']}")
        # the energy put in against the solid's m Cp dT (Cp of iron at 300 K, 450.2 J/(kg K) =
        # um^2/(us^2 K); it changes by 0.1 % over a 1 K rise)
        import re
        m = re.search(r"^jaeger: energy in (\S+) fJ, sum of the rises (\S+) K, particle mass (\S+) pg",
                      open(os.path.join(out, "log.lammps")).read(), re.M)
        energy_in, srise, mass = (float(v) for v in m.groups())
        stored = mass * 450.2 * srise
        check(f"the source's energy is in the solid (l/a {res}, bookkeeping)",
              abs(stored / energy_in - 1) < 5e-3, f"{stored:.6g} / {energy_in:.6g}")
    out = os.path.join(top, "blok")
    os.makedirs(out)
    cmd = ["mpirun", "--oversubscribe", "-np", "2", lmp, "-in",
           os.path.join(HERE, "..", "examples", "moving-source", "in.blok"), "-var", "res", "4",
           "-log", os.path.join(out, "log.lammps"), "-screen", "none"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    run = subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL, capture_output=True,
                         text=True, timeout=300)
    check("the sliding pad runs", run.returncode == 0, run.stderr[-800:])
    if run.returncode == 0:
        b = jaeger.read_blok(out)
        print(f"measured: {b}")
        check("substrate's share within 5 % of Blok's with the model's contact resistance",
              abs(b["f2"] / b["f2_circuit"] - 1) < 0.05, f"{b['f2']:.4f} / {b['f2_circuit']:.4f}")
        check("below Blok's without contact resistance", b["f2"] < b["f2_blok"],
              f"{b['f2']:.4f} < {b['f2_blok']:.4f}")
        check("the heat's energy closes (bookkeeping)", b["closure"] < 1e-3, f"{b['closure']:.2e}")
if len(errors) == 2:
    check("the error falls with resolution", abs(errors[8]) < abs(errors[4]), f"{errors}")
check.finish()
