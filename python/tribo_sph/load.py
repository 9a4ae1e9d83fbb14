"""Reading a run directory: fix ave/time files, the run's parameters, the friction heat of
its LAMMPS log, whether it completed; run-study's wall times."""

import os
import re

import numpy as np


def read_ave_time(path, dedupe=True):
    """Rows of a fix ave/time file as a 2-D numpy array ('#' lines skipped).

    A resumed run appends to the file from its restart step, which lies before the step at
    which the earlier segment was killed; with dedupe the later rows replace the earlier ones
    from that step on, so the time steps come out strictly increasing."""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            try:
                vals = [float(x) for x in s.split()]
            except ValueError:
                continue                    # a line cut short by a killed run
            if rows and len(vals) != len(rows[0]):
                continue
            rows.append(vals)
    if not rows:
        return np.zeros((0, 0))
    data = np.array(rows, dtype=float)
    if dedupe and len(data) > 1:
        keep = []
        for i, step in enumerate(data[:, 0]):
            while keep and data[keep[-1], 0] >= step:
                keep.pop()
            keep.append(i)
        data = data[keep]
    return data


RUN_NAME = re.compile(r"^(?:case(?P<case>[123])|hold(?P<hold>\d+(?:\.\d+)?))_V(?P<V>\d+(?:\.\d+)?)"
                      r"(?:_(?P<rule>slip))?$")


def run_sort_key(name):
    """case1_V50 < case2_V10 < case2_V20 < ... < hold200_V10 < hold250_V10 ..."""
    m = RUN_NAME.match(name)
    if not m:
        return (2, 0, 0, name)
    if m.group("case"):
        return (0, int(m.group("case")), float(m.group("V")) + (0.5 if m.group("rule") else 0),
                name)
    return (1, float(m.group("V")), float(m.group("hold")), name)


def _num(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return int(v) if v == int(v) else v


def run_params(run_dir):
    """case, V, hold, quick, rule, length, dt of a run: from run.vars (written by run-study),
    else the directory's name (case2_V50, hold250_V10, case2_V50_slip), else its LAMMPS log."""
    p = {"case": None, "V": None, "hold": 0, "quick": 0, "dt": None, "rule": None,
         "length": 0}
    vars_file = os.path.join(run_dir, "run.vars")
    if os.path.isfile(vars_file):
        with open(vars_file) as f:
            for line in f:
                if "=" in line:
                    k, v = line.strip().split("=", 1)
                    if k in p:
                        p[k] = v if k == "rule" else _num(v)
    m = RUN_NAME.match(os.path.basename(os.path.normpath(run_dir)))
    if m:
        if p["V"] is None:
            p["V"] = _num(m.group("V"))
        if m.group("hold") and not p["hold"]:
            p["hold"] = _num(m.group("hold"))
        if p["case"] is None:
            p["case"] = int(m.group("case")) if m.group("case") else 2
        if p["rule"] is None:
            p["rule"] = m.group("rule") or "work"
    if p["V"] is None or p["case"] is None:
        logs = sorted(f for f in os.listdir(run_dir) if f.startswith("log"))
        for name in logs:
            try:
                text = open(os.path.join(run_dir, name), errors="replace").read()
            except OSError:
                continue
            m = re.search(r"round\(v_slide/\(([-+\d.eE]+)\*([-+\d.eE]+)\)\)", text)
            if m and p["V"] is None:
                p["V"], p["dt"] = _num(m.group(1)), _num(m.group(2))
            if p["case"] is None and "conduction" in text:
                hold = re.search(r"tribo/heat \S+ hold L2 ([-+\d.eE]+)", text)
                tsub = re.findall(r"set\s+group substrate temperature ([-+\d.eE]+)", text)
                if hold:
                    p["hold"], p["case"] = _num(hold.group(1)), 2
                elif re.search(r"conduction no", text):
                    p["case"] = 1
                elif tsub and _num(tsub[-1]) == 305:
                    p["case"] = 3
                elif tsub:
                    p["case"] = 2
                # the echo of the command the quick branch executes (not the if line itself)
                if re.search(r"^\s*variable\s+slide\s+equal\s+2\*[0-9.]+\s*$", text, re.M):
                    p["quick"] = 1
    if p["rule"] is None:
        p["rule"] = "work"
    return p


def friction_heat_from_log(run_dir):
    """The last friction-heat total (fix tribo/heat vector 3, thermo column f_heat[3], fJ) in
    the run's LAMMPS logs (the newest segment wins), or None."""
    value = None
    logs = sorted((f for f in os.listdir(run_dir) if re.match(r"^log\.(lammps|resume\d+)$", f)),
                  key=lambda f: (f != "log.lammps", f))
    for name in logs:
        col = None
        with open(os.path.join(run_dir, name), errors="replace") as f:
            for line in f:
                w = line.split()
                if "f_heat[3]" in w and w[0] == "Step":
                    col = w.index("f_heat[3]")
                elif col is not None and len(w) > col and w[0].isdigit():
                    try:
                        value = float(w[col])
                    except ValueError:
                        col = None
                elif w[:1] == ["Loop"]:
                    col = None
    return value


def last_segment_ok(run_dir):
    """True when run-study's walltime file ends with a segment of exit status 0."""
    path = os.path.join(run_dir, "walltime")
    if not os.path.isfile(path):
        return False
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    return bool(rows) and len(rows[-1]) >= 5 and rows[-1][4] == "0"


def load_run(run_dir):
    """A run's data and parameters as a dict (mu, temps: arrays or None)."""
    run = {"dir": run_dir, "name": os.path.basename(os.path.normpath(run_dir))}
    run.update(run_params(run_dir))
    # finished: final.restart is there, or (a copy of the run without its restart files)
    # run-study's walltime file says its last segment ended with exit status 0
    run["complete"] = (os.path.isfile(os.path.join(run_dir, "final.restart"))
                       or last_segment_ok(run_dir))
    run["friction_heat_fJ"] = friction_heat_from_log(run_dir)
    for key, fname in (("mu", "mu.dat"), ("temps", "temps.dat")):
        path = os.path.join(run_dir, fname)
        data = read_ave_time(path) if os.path.isfile(path) else None
        run[key] = data if data is not None and data.size else None
    return run


def run_time(run, data):
    """Sliding time in ns (when V is known) and the axis label; else the distance in um."""
    if run.get("V"):
        return data[:, 1] / run["V"] * 1e3, "sliding time (ns)"
    return data[:, 1], "sliding distance (um)"


def read_walltimes(study_dir):
    """{run: wall seconds} from run-study's walltimes.txt (empty when there is none)."""
    path = os.path.join(study_dir, "walltimes.txt")
    out = {}
    if os.path.isfile(path):
        with open(path) as f:
            for line in f:
                w = line.split()
                if len(w) >= 7 and not line.startswith("#"):
                    out[w[0]] = int(w[6])
    return out
