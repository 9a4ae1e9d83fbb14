#!/usr/bin/python3
"""The friction-contact scene, quick variant (a 20 x 4 column slab, 8 a_CG at 1 m/s), on 2 MPI
ranks: the friction experiment must give friction and heat that come out of the model.
usage: test_contact_quick.py <lmp> <plugin dir> <potentials dir>

Checks: the run ends; the mean friction coefficient over whole stick-slip cycles is positive by
more than 3 standard errors of its mean; the friction heat equals the frictional work (the
interface force along the slider's path) to 1 %; the energy budget (drive work + work of the
load = kinetic + drive-spring + internal energy, which holds all heat) closes to 1 %; L4, the
slider's contact layer, is the hottest layer (it gets half of the heat of each contact pair
and is the smallest body in contact)."""
import os
import subprocess
import sys
import tempfile

from scene_run import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "examples", "friction-contact")
from tribo_sph import contact as analyze_contact

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()

with tempfile.TemporaryDirectory() as out:
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    cmd = ["mpirun", "--oversubscribe", "-np", "2", lmp, "-in",
           os.path.join(SCENE, "in.friction-contact"), "-var", "quick", "1", "-var", "out", out,
           "-log", os.path.join(out, "log.lammps"), "-screen", "none"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    run = subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL, capture_output=True,
                         text=True, timeout=600)
    check("the quick contact scene runs", run.returncode == 0, run.stderr[-1000:])
    if run.returncode == 0:
        r = analyze_contact.analyze(out)
        print(f"measured: {r}")
        check("stick-slip: at least 3 slips", r["nslips"] >= 3, f"{r['nslips']}")
        check("mean friction positive by more than 3 standard errors",
              r["mu"] > 3 * r["mu_sem"] > 0, f"mu {r['mu']:.4f} +- {r['mu_sem']:.4f}")
        check("friction heat equals frictional work to 1 %", abs(r["heat_over_work"] - 1) < 0.01,
              f"{r['friction_heat_fJ']:.6g} / {r['frictional_work_fJ']:.6g}")
        check("energy budget closes to 1 %", r["budget_rel_error"] < 0.01,
              f"{r['budget_rel_error']:.2e}")
        check("L4 is the hottest layer", r["hottest"] == "L4", f"{r['layer_rise_K']}")
check.finish()
