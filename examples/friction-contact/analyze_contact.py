#!/usr/bin/python3
"""Friction, heat and the energy budget of a run of in.friction-contact: the command line of
tribo_sph.contact (python/tribo_sph in the repository; source build/env.sh to put it on
PYTHONPATH).

usage: analyze_contact.py RUNDIR [RUNDIR ...] [--json FILE] [--figures DIR]
"""
import json
import sys

try:
    from tribo_sph.contact import analyze, figures, table
except ImportError as e:
    raise SystemExit("analyze_contact.py: %s; source build/env.sh (it puts the repository's "
                     "python/ on PYTHONPATH)" % e)


def main(argv):
    out = argv[argv.index("--json") + 1] if "--json" in argv else None
    figdir = argv[argv.index("--figures") + 1] if "--figures" in argv else None
    opts = {"--json", "--figures"}
    dirs = [a for k, a in enumerate(argv) if a not in opts and (k == 0 or argv[k - 1] not in opts)]
    results = [analyze(d) for d in dirs]
    for r in results:
        print(f"{r['run']}: mu {r['mu']:.4f} +- {r['mu_sem']:.4f} over {r['ncycles']} cycles, "
              f"{r['nslips']} slips (advance {r['slip_advance_aCG']} a_CG, rise/drop "
              f"{r['rise_over_drop']}); heat {r['friction_heat_fJ']:.6g} fJ, frictional work "
              f"{r['frictional_work_fJ']:.6g} fJ (ratio {r['heat_over_work']:.4f}); budget "
              f"error {r['budget_rel_error']:.2e}; hottest {r['hottest']} "
              f"(+{r['layer_rise_late_K'][r['hottest']]:.4g} K over the last third); slider's "
              f"share of the heat {r['heat_in_slider']:.3f}; springs' part of mu "
              f"{r['mu_springs']:.4f}, dashpot's {r['mu_dashpot']:.4f}; first peak "
              f"{r['mu_first_peak']:.4f} (quasi-static closed form {r['mu_static_closed']:.4f}); "
              f"pair-steps with negative heat {r['negative_heat_pair_steps']:g}")
    if out:
        json.dump(results, open(out, "w"), indent=1)
    if figdir:
        figures(results, figdir)
        print(table(results))
    return results


if __name__ == "__main__":
    main(sys.argv[1:])
