#!/usr/bin/python3
"""Analysis of the friction-iron runs (Le Van Sang et al., friction of micronscale iron).

Reads the run directories that in.friction-iron writes (mu.dat, temps.dat) and writes the
paper's figures (PNG) and a machine-readable results.json.

    analyze.py [STUDY_DIR]            a study laid out by run-study (default: runs)
    analyze.py --single RUN_DIR       one run: mu statistics, stick-slip spacing, layer rises

Files of a run (fix ave/time):
    mu.dat     TimeStep v_dist mu F_fri F_nor F_fri_spring F_fri_interface F_nor_spring F_nor_interface
    temps.dat  TimeStep v_dist T_L1..T_L5 T_G1..T_G8
v_dist is the sliding distance in um (= time * V, time in us, V in m/s = um/us).

Sign convention: mu = F_fri / F_nor with F_fri the sum of the x forces on L4. Friction resists
the +x sliding, so mu comes out negative; the paper's friction coefficient is |mu|. Both are
reported; the figures show the friction coefficient with the paper's sign (-mu when the mean
is negative, as labelled on the axes).

The work is done by the package tribo_sph (python/tribo_sph in the repository: loading,
statistics, fits, figures, tables; source build/env.sh to put it on PYTHONPATH), which
unittest/test_analysis.py tests.  Needs numpy, scipy and matplotlib (Debian: /usr/bin/python3).
"""

import argparse
import os
import sys

try:
    from tribo_sph import DOC_BEGIN, DOC_END, SIGN_NOTE, analyze_single, analyze_study, update_doc
except ImportError as e:
    raise SystemExit("analyze.py: %s; source build/env.sh (it puts the repository's python/ on "
                     "PYTHONPATH)" % e)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Sign: " + SIGN_NOTE)
    ap.add_argument("study", nargs="?", default="runs",
                    help="study directory written by run-study (default: runs)")
    ap.add_argument("--single", metavar="DIR", help="analyze one run directory instead")
    ap.add_argument("--outdir", help="where figures and results.json go "
                    "(default: STUDY/analysis or DIR/analysis)")
    ap.add_argument("--start-fraction", type=float, default=0.2,
                    help="leave out this fraction of the slide as the transient (default 0.2)")
    ap.add_argument("--complete-only", action="store_true",
                    help="study: use only runs that wrote final.restart")
    ap.add_argument("--update-doc", metavar="MD",
                    help="study: also put the tables into this markdown file, between its "
                    "'%s' and '%s' lines" % (DOC_BEGIN, DOC_END))
    a = ap.parse_args(argv)
    if a.single:
        if not os.path.isdir(a.single):
            ap.error("no directory %s" % a.single)
        analyze_single(a.single, a.outdir or os.path.join(a.single, "analysis"),
                       a.start_fraction)
    else:
        if not os.path.isdir(a.study):
            ap.error("no study directory %s (run run-study, or use --single DIR)" % a.study)
        summary = analyze_study(a.study, a.outdir or os.path.join(a.study, "analysis"),
                                a.start_fraction, a.complete_only)
        if a.update_doc:
            update_doc(a.update_doc, summary["markdown"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
