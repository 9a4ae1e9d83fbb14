#!/usr/bin/python3
"""A kill while a restart file is written: run-study resumes from the other, complete one.
usage: test_resume_truncated.py <lmp> <plugin dir> <potentials dir>

A short run of the scene (60 steps, a restart file every 6) goes to its end; then its
final.restart is removed and the newer restart file (step 60) cut to half its size, as a kill
while LAMMPS wrote it leaves it.  run-study must resume from the other one (step 54) and end
with the mu of the uninterrupted run at step 60.  With both restart files cut it must stop
and leave mu.dat as it is, not start the run afresh."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

from scene_run import HERE, Checks
import tribo_sph as analyze

lmp, plugindir, potentials = sys.argv[1:4]
RUN_STUDY = os.path.join(HERE, "..", "examples", "friction-iron", "run-study")
NAME = "case2_V100"
check = Checks()


def run_study(study):
    """run-study for the one short run on 1 rank; returns its return code and output"""
    env = dict(os.environ, LMP=lmp, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               STUDY_DIR=study, NP="1", OMP_NUM_THREADS="1")
    run = subprocess.run([RUN_STUDY, "--only", NAME, "--sweep-length", "0.3", "--dt", "5e-5"],
                         env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                         timeout=600)
    return run.returncode, run.stdout + run.stderr


def cut(path):
    with open(path, "r+b") as f:
        f.truncate(os.path.getsize(path) // 2)


with tempfile.TemporaryDirectory() as study:
    d = os.path.join(study, NAME)
    rc, out = run_study(study)
    ok = rc == 0 and os.path.isfile(os.path.join(d, "final.restart"))
    check("the uninterrupted run ends", ok, "" if ok else out[-1500:])
    if not ok:
        check.finish()
    mu_end = analyze.read_ave_time(os.path.join(d, "mu.dat"))[-1]
    check("it has mu at step 60", mu_end[0] == 60, "" if mu_end[0] == 60 else f"last row {mu_end}")

    # the kill while the newer restart file was written
    os.remove(os.path.join(d, "final.restart"))
    newer, older = sorted(["restart.1", "restart.2"],
                          key=lambda f: os.path.getmtime(os.path.join(d, f)), reverse=True)
    cut(os.path.join(d, newer))
    rows = len(analyze.read_ave_time(os.path.join(d, "mu.dat"), dedupe=False))
    rc, out = run_study(study)
    detail = "" if rc == 0 else out[-1500:]
    check(f"run-study resumes past the cut {newer}", rc == 0, detail)
    check(f"it says that {newer} is not complete", f"{newer} is not a complete restart file" in out)
    check(f"it resumes from {older}", f"resumed from {older}" in out, detail)
    log = open(os.path.join(d, "log.resume1")).read() if os.path.isfile(
        os.path.join(d, "log.resume1")) else ""
    check(f"LAMMPS reads {older}", re.search(rf"^read_restart\s+{older}$", log, re.M) is not None)
    mu = analyze.read_ave_time(os.path.join(d, "mu.dat"), dedupe=False)
    ok = len(mu) > rows and np.allclose(mu[-1], mu_end, rtol=1e-6, atol=0.0)
    check("the resumed run adds to mu.dat and ends with the mu of the uninterrupted run", ok,
          "" if ok else f"{len(mu) - rows} rows added, the last {mu[-1]}, uninterrupted {mu_end}")

    # no complete restart file left: run-study stops, the run's output stays
    if os.path.isfile(os.path.join(d, "final.restart")):
        os.remove(os.path.join(d, "final.restart"))
    for f in ("restart.1", "restart.2"):
        cut(os.path.join(d, f))
    before = open(os.path.join(d, "mu.dat")).read()
    rc, out = run_study(study)
    ok = rc != 0 and "no complete restart file" in out
    check("with both restart files cut run-study stops", ok, "" if ok else out[-1500:])
    check("and leaves mu.dat as it was", open(os.path.join(d, "mu.dat")).read() == before)

check.finish()
