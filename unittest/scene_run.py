"""Shared by the scene tests (test_scene_quick.py, test_hard_cases.py): running
examples/friction-iron/in.friction-iron and counting checks."""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "examples", "friction-iron", "in.friction-iron")


class Checks:
    """check(what, ok, detail) prints one line per check; finish() prints the count and exits
    non-zero on any failure."""

    def __init__(self):
        self.passed = self.failed = 0

    def __call__(self, what, ok, detail=""):
        print(("ok: " if ok else "FAILED: ") + what + (f" ({detail})" if detail else ""))
        if ok:
            self.passed += 1
        else:
            self.failed += 1

    def finish(self):
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)


def run_input(lmp, plugindir, potentials, script, out, args, nprocs=1, timeout=600):
    """Run the LAMMPS input script in the directory out (its log there) with the extra
    command-line arguments args, on nprocs MPI ranks; returns the CompletedProcess."""
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    cmd = [lmp, "-in", script, "-var", "out", out, "-log", os.path.join(out, "log.lammps"),
           "-screen", "none", *args]
    if nprocs > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(nprocs)] + cmd
        if os.geteuid() == 0:
            cmd.insert(1, "--allow-run-as-root")
    return subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL, capture_output=True,
                          text=True, timeout=timeout)


def run_scene(lmp, plugindir, potentials, out, nprocs=1, **var):
    """Run the scene into the directory out with -var name value for each keyword; returns
    the return code and the text of its log."""
    os.makedirs(out, exist_ok=True)
    args = []
    for k, v in var.items():
        args += ["-var", k, str(v)]
    run = run_input(lmp, plugindir, potentials, SCRIPT, out, args, nprocs)
    log = os.path.join(out, "log.lammps")
    text = open(log).read() if os.path.isfile(log) else ""
    return run.returncode, text + run.stderr[-2000:]
