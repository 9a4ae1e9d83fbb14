#!/usr/bin/python3
"""The friction-rough scene's slide chained over restart files, as jobs of a cluster's
wall-time limit run it: the quick slab of test_rough_quick (32 x 4 columns), settled 0.003 us
and slid 0.05 um at 20 m/s on 2 ranks, once in one run and once in three jobs (-var upto 0.02,
then -var continue yes -var upto 0.035, then -var continue yes), each job a new LAMMPS process
that reads the last job's OUT/slide.restart.  The chained rough.dat (friction force, load, mu,
contact area and pairs, every energy of the budget, the temperatures, mu's parts, the
slider's momentum, 12 digits) against the single run's, every column to 1e-10 of its largest
magnitude (the viscous heat, zero here, to 1e-10 of the drive work): the history of the
junctions, the hub's and the heat's rates, the running totals and the drive's work all cross
the restarts.  (Before FixNeighHistoryTribo the chained run's number of slipping pairs was 10 %
off within 17 steps of the first restart.)  Also: the contact dump holds each frame once, and
bad input stops with a message (continue without a restart file; continue neither yes nor no).
The same chain once more through examples/friction-rough/run-cluster.sbatch, the cluster
recipe, with mpirun for srun and bash for sbatch (each job starts the next): the single run's
rows again.
usage: test_rough_restart.py <lmp> <plugin dir> <potentials dir>"""
import os
import subprocess
import sys
import tempfile

import numpy as np

from scene_run import Checks, run_input
from tribo_sph import rough

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "examples", "friction-rough", "in.friction-rough")
SBATCH = os.path.join(HERE, "..", "examples", "friction-rough", "run-cluster.sbatch")
TOL = 1e-10

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def run(out, data, *var):
    os.makedirs(out, exist_ok=True)
    return run_input(lmp, plugindir, potentials, SCRIPT, out,
                     ["-var", "data", data, "-var", "settle", "0.003", "-var", "slide", "0.05",
                      "-var", "V", "20", "-var", "nout", "200", *var], nprocs=2)


def table(out):
    path = os.path.join(out, "rough.dat")
    names = open(path).readlines()[1].split()[1:]
    return np.loadtxt(path, ndmin=2), names


def deviation(got, ref, names):
    """Each column's largest deviation over its largest magnitude (the viscous heat's over the
    drive work's)."""
    scale = np.abs(ref).max(axis=0)
    scale[names.index("v_qvisc")] = np.abs(ref[:, names.index("v_wd")]).max()
    return np.abs(got - ref).max(axis=0) / np.where(scale > 0, scale, 1.0)


def frames(out):
    steps, lines = [], open(os.path.join(out, "contact.dump")).readlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            steps.append(int(lines[k + 1]))
    return steps


with tempfile.TemporaryDirectory() as top:
    data = os.path.join(top, "quick.data")
    check("the generator wrote the data file",
          rough.main([data, "--a", "0.5", "--nx", "32", "--ny", "4", "--ridged", "--rms", "0.4",
                      "--sub-layers", "6", "--slider-layers", "6", "--seed", "1"]) == 0)
    single, chained = os.path.join(top, "single"), os.path.join(top, "chained")
    r = run(single, data)
    check("the single run ends", r.returncode == 0, r.stderr[-800:])
    jobs = [["-var", "upto", "0.02"], ["-var", "continue", "yes", "-var", "upto", "0.035"],
            ["-var", "continue", "yes"]]
    ok = True
    for n, extra in enumerate(jobs):
        r = run(chained, data, *extra)
        ok = ok and r.returncode == 0
        check(f"job {n + 1} of the chain ends", r.returncode == 0, r.stderr[-800:])
    if ok and r.returncode == 0:
        ref, names = table(single)
        got, _ = table(chained)
        check("the chain wrote the single run's rows", got.shape == ref.shape,
              f"{got.shape} {ref.shape}")
        if got.shape == ref.shape:
            dev = deviation(got, ref, names)
            worst = int(np.argmax(dev))
            check(f"every column of the chain within {TOL:g} of the single run's",
                  dev[worst] <= TOL, f"worst {names[worst]} {dev[worst]:.1e}")
        check("the contact dump holds the single run's frames, each once",
              frames(chained) == frames(single), f"{frames(chained)} {frames(single)}")
        check("the last job wrote the final dump", os.path.isfile(os.path.join(chained,
                                                                               "final.dump")))
    # the cluster recipe: jobs of 0.02 um, each starting the next
    recipe = os.path.join(top, "recipe")
    os.makedirs(recipe)
    os.symlink(data, os.path.join(recipe, "rough.data"))
    srun = "mpirun --oversubscribe -np 2" + (" --allow-run-as-root" if os.geteuid() == 0 else "")
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               SLIDE="0.05", STEP="0.02", OUT="out", V="20", NOUT="200", LMP=lmp, SRUN=srun,
               SBATCH="bash", SCRIPT=SCRIPT, EXTRA="-var settle 0.003")
    r = subprocess.run(["bash", SBATCH], cwd=recipe, env=env, capture_output=True, text=True,
                       timeout=600)
    logs = [f for f in os.listdir(os.path.join(recipe, "out")) if f.startswith("log.")] \
        if os.path.isdir(os.path.join(recipe, "out")) else []
    check("the recipe's chain ends, in three jobs", r.returncode == 0 and len(logs) == 3,
          f"{len(logs)} jobs; " + r.stderr[-600:])
    if r.returncode == 0 and ok:
        got, _ = table(os.path.join(recipe, "out"))
        ref, names = table(single)
        dev = deviation(got, ref, names) if got.shape == ref.shape else [np.inf]
        check(f"the recipe's rows within {TOL:g} of the single run's", max(dev) <= TOL,
              f"{max(dev):.1e}")
    fresh = os.path.join(top, "fresh")
    r = run(fresh, data, "-var", "continue", "yes")
    log = os.path.join(fresh, "log.lammps")
    text = open(log).read() if os.path.isfile(log) else ""
    check("continue yes without a restart file stops with LAMMPS's message",
          r.returncode != 0 and "slide.restart" in text + r.stderr, (text + r.stderr)[-400:])
    r = run(os.path.join(top, "bad"), data, "-var", "continue", "maybe")
    check("continue maybe stops with a message naming it",
          r.returncode != 0 and "continue must be no or yes" in open(
              os.path.join(top, "bad", "log.lammps")).read())
check.finish()
