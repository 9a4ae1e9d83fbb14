#!/usr/bin/python3
"""The friction-contact scene, quick variant (a 20 x 4 column slab, 8 a_CG at 0.1 m/s, the
conservative springs with the heat rule 'dissipation'), on 2 MPI ranks: friction and heat that
come out of the model and obey the second law.
usage: test_contact_quick.py <lmp> <plugin dir> <potentials dir>

Physics checks:
- the static friction: the first peak of the drive force over the load in a quasi-static run
  (0.003 m/s, 0.25 um of slide) against its closed form, the Prandtl-Tomlinson fold of one
  column over the substrate's lattice at constant load, computed here from the springs'
  potential (tribo_sph.contact.static_friction, independent of the plugin), within 3 % (the
  dashpot's drag at the creep speed adds about 1.6 %);
- stick-slip with at least 5 whole periods, and the mean friction coefficient over them above
  3 times the spread of its period means;
- the energy budget with state functions and a dissipation only: drive work + work of the
  load = kinetic + drive spring + interface potential + internal energy (all heat), to 1e-3;
- the hottest layer, from the mean of the last third of the slide, is L4 (the slider's contact
  layer: half the heat of each pair, the smaller body).
Bookkeeping checks (they hold by construction of the rule): no pair-step booked negative heat
and the friction heat never falls."""
import os
import sys
import tempfile

from scene_run import Checks, run_input

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "examples", "friction-contact")
from tribo_sph import contact as analyze_contact

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def run(out, *var):
    return run_input(lmp, plugindir, potentials, os.path.join(SCENE, "in.friction-contact"),
                     out, ["-var", "quick", "1", *var], nprocs=2, timeout=900)


with tempfile.TemporaryDirectory() as top:
    static = os.path.join(top, "static")
    slide = os.path.join(top, "slide")
    os.makedirs(static)
    os.makedirs(slide)
    r0 = run(static, "-var", "V", "0.003", "-var", "length", "0.25")
    check("the quasi-static run ends", r0.returncode == 0, r0.stderr[-1000:])
    if r0.returncode == 0:
        s = analyze_contact.analyze(static)
        closed = analyze_contact.static_friction(
            analyze_contact.scene_parameters(os.path.join(static, "log.lammps")))
        check("static friction against its closed form to 3 %",
              abs(s["mu_first_peak"] / closed - 1) < 0.03,
              f"first peak {s['mu_first_peak']:.4f}, closed form {closed:.4f}")
    r1 = run(slide)
    check("the quick contact scene runs", r1.returncode == 0, r1.stderr[-1000:])
    if r1.returncode == 0:
        r = analyze_contact.analyze(slide)
        print(f"measured: {r}")
        check("stick-slip: at least 5 whole periods", r["ncycles"] >= 5 and r["nslips"] >= 6,
              f"{r['nslips']} slips, {r['ncycles']} periods")
        check("mean friction above 3 times its spread over the periods",
              r["mu"] > 3 * r["mu_sem"] and r["mu"] > 0, f"mu {r['mu']:.4f} +- {r['mu_sem']:.4f}")
        check("energy budget with state functions closes to 1e-3", r["budget_rel_error"] < 1e-3,
              f"{r['budget_rel_error']:.2e}")
        check("L4 is the hottest layer over the last third", r["hottest"] == "L4",
              f"{r['layer_rise_late_K']}")
        check("no pair-step booked negative heat (bookkeeping)",
              r["negative_heat_pair_steps"] == 0, f"{r['negative_heat_pair_steps']}")
        check("the friction heat never falls (bookkeeping)", r["heat_never_falls"])
check.finish()
