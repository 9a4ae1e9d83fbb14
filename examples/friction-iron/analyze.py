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

The functions are importable (nothing runs at import); unittest/test_analysis.py tests them.
Needs numpy, scipy and matplotlib (Debian: /usr/bin/python3).
"""

import argparse
import json
import math
import os
import re
import sys

import numpy as np

A_CG = 0.855                        # lattice constant, um
SLIDE = 55.575                      # full sliding distance, um
PAPER_TANH = dict(a=0.1492, b=0.0781, c=0.0398, d=0.0931)
LAYERS = ["L1", "L2", "L3", "L4", "L5"]
REGIONS = ["G%d" % i for i in range(1, 9)]
TEMP_COLUMNS = LAYERS + REGIONS
MU_COLUMNS = ["step", "dist", "mu", "F_fri", "F_nor", "F_fri_spring", "F_fri_interface",
              "F_nor_spring", "F_nor_interface"]
# the paper's numbers (MODEL.md, "The paper's results to hold ourselves to")
PAPER = {
    "abs_mu_50": 0.3,
    "rise_L4": {2: 12.7, 3: 15.7},
    "rise_L2": {2: 2.7, 3: 5.7},
    "case3_minus_case2_plateau": 3.0,
}
# the paper's own load: 0.1 MPa on (20 a_CG)^2 = 29.2 uN; mu = 0.3 over 55.575 um of slide
# does 0.3 * 29240 nN * 55.575 um of frictional work (fJ) ...
PAPER_WORK_FJ = 0.3 * 100.0 * (20 * A_CG) ** 2 * SLIDE
# ... while heating L4 alone by 12.7 K takes 400 particles * 5.01 pg * 450 J/(kg K) * 12.7 K
# (the particle heat capacity in fJ/K also gives "frictional work alone would heat L4 by")
L4_PARTICLES = 400
PARTICLE_HEAT_CAPACITY = 5.01e-15 * 450.0 * 1e15
PAPER_L4_HEAT_FJ = L4_PARTICLES * PARTICLE_HEAT_CAPACITY * 12.7
SIGN_NOTE = ("mu = F_fri/F_nor with F_fri = sum of x forces on L4; friction resists the +x "
             "sliding, so mu is negative; the paper's friction coefficient is |mu| (figures "
             "show -mu when the mean is negative)")


# ----------------------------------------------------------------------------------------
# reading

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


# ----------------------------------------------------------------------------------------
# statistics of mu(x)

def steady_mask(x, start_fraction=0.2):
    """True for the samples after start_fraction of the span of x."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return np.zeros(0, dtype=bool)
    lo, hi = np.nanmin(x), np.nanmax(x)
    return x >= lo + start_fraction * (hi - lo)


def steady_stats(dist, mu, start_fraction=0.2):
    """(mean, standard deviation) of mu over the part of the slide after start_fraction."""
    mu = np.asarray(mu, dtype=float)
    m = steady_mask(dist, start_fraction)
    if not m.any():
        return float("nan"), float("nan")
    return float(np.mean(mu[m])), float(np.std(mu[m]))


def orientation(mu):
    """-1 when the mean of mu is negative (friction against +x), else +1."""
    mu = np.asarray(mu, dtype=float)
    return -1.0 if mu.size and np.nanmean(mu) < 0 else 1.0


def find_stick_slip_peaks(dist, mu, prominence_frac=0.3, start_fraction=0.0, orient=None):
    """Positions (sub-sample, by a parabola through each peak and its neighbours) of the
    stick-slip peaks of the friction magnitude orient*mu (orient: +1, -1, None = by the sign
    of the mean). A peak must stand out by prominence_frac times the signal's spread (the
    5-95 % percentile range), so noise is ignored."""
    from scipy.signal import find_peaks
    x = np.asarray(dist, dtype=float)
    y = np.asarray(mu, dtype=float)
    m = steady_mask(x, start_fraction)
    x, y = x[m], y[m]
    if x.size < 3:
        return np.zeros(0)
    if orient is None:
        orient = orientation(y)
    y = orient * y
    spread = np.percentile(y, 95) - np.percentile(y, 5)
    if not spread > 0:
        return np.zeros(0)
    idx, _ = find_peaks(y, prominence=prominence_frac * spread)
    pos = []
    for i in idx:
        xi = x[i]
        if 0 < i < len(y) - 1:
            y0, y1, y2 = y[i - 1], y[i], y[i + 1]
            den = y0 - 2 * y1 + y2
            h1, h2 = x[i] - x[i - 1], x[i + 1] - x[i]
            if den < 0 and abs(h1 - h2) <= 1e-6 * max(h1, h2):
                xi = x[i] + 0.5 * h1 * (y0 - y2) / den
        pos.append(xi)
    return np.array(pos)


def peak_spacing(dist, mu, prominence_frac=0.3, start_fraction=0.0, orient=None):
    """Stick-slip peak spacing of mu(x): (median spacing, list of spacings); the paper finds
    the spacing equal to a_CG = 0.855 um. (nan, []) with fewer than two peaks."""
    pos = find_stick_slip_peaks(dist, mu, prominence_frac, start_fraction, orient)
    sp = np.diff(pos)
    if sp.size == 0:
        return float("nan"), []
    return float(np.median(sp)), [float(s) for s in sp]


# ----------------------------------------------------------------------------------------
# temperatures

def layer_rises(time_or_dist, temps):
    """Temperature rise of each column of temps (rows = samples): mean over the last 20 % of
    the time (or distance) axis minus the first value."""
    t = np.asarray(time_or_dist, dtype=float)
    T = np.asarray(temps, dtype=float)
    if T.ndim == 1:
        T = T[:, None]
    if T.shape[0] == 0:
        return np.full(T.shape[1], np.nan)
    last = t >= t.min() + 0.8 * (t.max() - t.min())
    if not last.any():
        last = np.zeros(len(t), dtype=bool)
        last[-1] = True
    return T[last].mean(axis=0) - T[0]


def plateau(time_or_dist, temps):
    """Mean over the last 20 % of the axis for each column."""
    T = np.asarray(temps, dtype=float)
    if T.ndim == 1:
        T = T[:, None]
    return layer_rises(time_or_dist, temps) + T[0]


def sigmoid(t, T0, dT, t0, w):
    z = np.clip(-(np.asarray(t, dtype=float) - t0) / w, -700, 700)
    return T0 + dT / (1.0 + np.exp(z))


def _sigmoid_jac(t, T0, dT, t0, w):
    s = sigmoid(t, 0.0, 1.0, t0, w)
    g = -dT * s * (1.0 - s) / w
    return np.column_stack([np.ones_like(s), s, g, g * (np.asarray(t, dtype=float) - t0) / w])


def fit_sigmoid(t, T):
    """Fit T(t) = T0 + dT / (1 + exp(-(t - t0)/w)); returns numpy array (T0, dT, t0, w).
    Raises RuntimeError where no fit is possible (a flat curve, too few points)."""
    from scipy.optimize import curve_fit
    t = np.asarray(t, dtype=float)
    T = np.asarray(T, dtype=float)
    ok = np.isfinite(t) & np.isfinite(T)
    t, T = t[ok], T[ok]
    if t.size < 5:
        raise RuntimeError("fit_sigmoid: fewer than 5 points")
    order = np.argsort(t)
    t, T = t[order], T[order]
    span = t[-1] - t[0]
    scale = np.ptp(T)
    if not span > 0 or not scale > 1e-9 * max(1.0, abs(T[0])):
        raise RuntimeError("fit_sigmoid: flat curve")
    # initial guesses: start value, plateau, half-rise time, 25-75 % width
    T0 = T[0]
    tail = t >= t[0] + 0.8 * span
    dT = T[tail].mean() - T0
    if abs(dT) < 0.05 * scale:
        dT = (T.max() - T0) if abs(T.max() - T0) > abs(T.min() - T0) else (T.min() - T0)
    frac = (T - T0) / dT

    def crossing(level):
        above = np.nonzero(frac >= level)[0]
        return t[above[0]] if above.size else t[0] + 0.5 * span
    t0 = crossing(0.5)
    w = (crossing(0.75) - crossing(0.25)) / (2 * math.log(3))
    if not w > 0:
        w = span / 20
    wmin = 1e-6 * span
    p0 = [T0, dT, t0, max(w, 2 * wmin)]
    lo = [-np.inf, -np.inf, t[0] - span, wmin]
    hi = [np.inf, np.inf, t[-1] + span, 10 * span]
    try:
        popt, _ = curve_fit(sigmoid, t, T, p0=p0, bounds=(lo, hi), jac=_sigmoid_jac,
                            max_nfev=2000, x_scale=[scale, scale, span, span])
    except (RuntimeError, ValueError) as e:
        raise RuntimeError("fit_sigmoid: %s" % e)
    return popt


# ----------------------------------------------------------------------------------------
# mu(V)

def exponential(V, a, b, c):
    return a * (1.0 - np.exp(-b * np.asarray(V, dtype=float))) + c


def tanh_form(V, a, b, c, d):
    V = np.asarray(V, dtype=float)
    return a * np.tanh(b * V) + c * V ** 0.1 + d


def paper_tanh(V):
    """The paper's fit mu(V) = 0.1492 tanh(0.0781 V) + 0.0398 V^0.1 + 0.0931."""
    p = PAPER_TANH
    return tanh_form(V, p["a"], p["b"], p["c"], p["d"])


def _fit_separable(model, columns, V, mu):
    """Least squares of a model that is linear in all its parameters but b: scan b on a log
    grid (the linear ones by lstsq), then refine all of them with curve_fit."""
    from scipy.optimize import curve_fit
    V = np.asarray(V, dtype=float)
    mu = np.asarray(mu, dtype=float)
    ok = np.isfinite(V) & np.isfinite(mu)
    V, mu = V[ok], mu[ok]
    nlin = columns(V, 1.0).shape[1]
    if V.size < nlin + 1:
        raise RuntimeError("too few points (%d) for %d parameters" % (V.size, nlin + 1))
    vmin = max(np.min(np.abs(V[V != 0])) if np.any(V != 0) else 1.0, 1e-12)
    vmax = max(np.max(np.abs(V)), vmin)
    best = None
    for b in np.geomspace(0.01 / vmax, 20.0 / vmin, 300):
        A = columns(V, b)
        coef, *_ = np.linalg.lstsq(A, mu, rcond=None)
        r = float(np.sum((A @ coef - mu) ** 2))
        if best is None or r < best[0]:
            best = (r, b, coef)
    _, b, coef = best
    p0 = [coef[0], b] + list(coef[1:])
    try:
        popt, _ = curve_fit(model, V, mu, p0=p0, maxfev=20000, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    except (RuntimeError, ValueError):
        popt = np.array(p0)
    return np.asarray(popt)


def fit_exponential(V, mu):
    """Fit mu(V) = a (1 - exp(-b V)) + c; returns numpy array (a, b, c)."""
    return _fit_separable(exponential,
                          lambda V, b: np.column_stack([1 - np.exp(-b * V), np.ones_like(V)]),
                          V, mu)


def fit_tanh(V, mu):
    """Fit the paper's form mu(V) = a tanh(b V) + c V^0.1 + d; returns (a, b, c, d)."""
    return _fit_separable(tanh_form,
                          lambda V, b: np.column_stack([np.tanh(b * V), V ** 0.1,
                                                        np.ones_like(V)]),
                          V, mu)


# ----------------------------------------------------------------------------------------
# runs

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


def _fit_dict(names, popt):
    return None if popt is None else {n: float(v) for n, v in zip(names, popt)}


def analyze_run(run, start_fraction=0.2):
    """Numbers of one run (JSON-ready dict)."""
    out = {"name": run["name"], "case": run["case"], "V": run["V"], "hold": run["hold"],
           "quick": run["quick"], "rule": run.get("rule", "work"),
           "length_um": run.get("length") or None, "dt_us": run.get("dt"),
           "complete": run["complete"], "friction_heat_fJ": run.get("friction_heat_fJ")}
    full = 2 * A_CG if run["quick"] else (run.get("length") or SLIDE)
    mu = run["mu"]
    if mu is not None and mu.shape[1] >= 5 and len(mu) > 1:
        d = mu[:, 1]
        # the first row (step 0) has F_fri = 0 and mu = 0 before any force acts: leave it out
        sel = mu[:, 0] > mu[0, 0] if len(mu) > 2 else np.ones(len(mu), dtype=bool)
        d, m = d[sel], mu[sel, 2]
        mean, std = steady_stats(d, m, start_fraction)
        s = orientation(m[steady_mask(d, start_fraction)])
        med, sp = peak_spacing(d, m, start_fraction=start_fraction, orient=s)
        fn = mu[sel, 4][steady_mask(d, start_fraction)]
        ff = mu[sel, 3][steady_mask(d, start_fraction)]
        out.update({
            "distance_um": float(d.max()),
            "fraction_of_slide": float(d.max() / full),
            "mu_mean": mean, "mu_std": std,
            "abs_mu_mean": abs(mean),
            # another reading of the paper's "oscillation around 0.3": the mean of |mu(t)|
            "mean_abs_mu_t": float(np.mean(np.abs(m[steady_mask(d, start_fraction)]))),
            "abs_mu_of_mean_forces":
                float(abs(ff.mean() / fn.mean())) if fn.size and fn.mean() != 0 else None,
            "F_fri_mean": float(ff.mean()) if ff.size else None,
            "F_nor_mean": float(fn.mean()) if fn.size else None,
            "stick_slip_spacing_um": med,
            "stick_slip_spacing_over_aCG": med / A_CG if np.isfinite(med) else None,
            "stick_slip_npeaks": len(sp) + 1 if sp else 0,
            "stick_slip_spacings_um": sp,
        })
        # frictional work -int F_fri dx (nN um = fJ) over the whole run, and the rise of L4
        # it would cause if all of it stayed in L4
        work = float(-np.trapz(mu[sel, 3], d)) if len(d) > 1 else 0.0
        out["frictional_work_fJ"] = work
        out["frictional_work_L4_rise_K"] = work / (L4_PARTICLES * PARTICLE_HEAT_CAPACITY)
    T = run["temps"]
    if T is not None and T.shape[1] >= 2 + len(TEMP_COLUMNS) and len(T) > 1:
        t, _ = run_time(run, T)
        temps = T[:, 2:2 + len(TEMP_COLUMNS)]
        rises = layer_rises(t, temps)
        plat = plateau(t, temps)
        out["T_initial"] = {c: float(v) for c, v in zip(TEMP_COLUMNS, temps[0])}
        out["T_rise"] = {c: float(v) for c, v in zip(TEMP_COLUMNS, rises)}
        out["T_plateau"] = {c: float(v) for c, v in zip(TEMP_COLUMNS, plat)}
        out["T_max"] = {c: float(v) for c, v in zip(TEMP_COLUMNS, temps.max(axis=0))}
        # when each layer/region is hottest (G1..G4 should peak in turn as the slider passes)
        out["T_max_time"] = {c: float(t[i]) for c, i in zip(TEMP_COLUMNS,
                                                            np.argmax(temps, axis=0))}
        # the layer with the highest plateau; none while no layer has warmed (< 1 mK)
        out["hottest_layer"] = (LAYERS[int(np.argmax(plat[:5]))]
                                if np.nanmax(np.abs(rises[:5])) > 1e-3 else None)
        fits = {}
        for j, c in enumerate(LAYERS):
            try:
                p = fit_sigmoid(t, temps[:, j])
                rms = float(np.sqrt(np.mean((sigmoid(t, *p) - temps[:, j]) ** 2)))
                fits[c] = dict(_fit_dict(["T0", "dT", "t0", "w"], p), rms=rms)
            except RuntimeError:
                fits[c] = None
        out["sigmoid_fits"] = fits
        out["sigmoid_time_unit"] = "ns" if run.get("V") else "um"
    return out


# ----------------------------------------------------------------------------------------
# figures

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _mu_plot(ax, run, res, label=None, start_fraction=0.2):
    mu = run["mu"]
    t, xlabel = run_time(run, mu)
    s = -1.0 if (res.get("mu_mean") or 0) < 0 else 1.0
    ax.plot(t, s * mu[:, 2], lw=0.8, color="C0")
    if res.get("mu_mean") is not None and np.isfinite(res["mu_mean"]):
        m = steady_mask(mu[:, 1], start_fraction)
        ax.hlines(s * res["mu_mean"], t[m].min(), t[m].max(), colors="C3", lw=1.5,
                  label=r"mean %.3f $\pm$ %.3f (mu = %+.3f)" % (s * res["mu_mean"],
                                                                  res["mu_std"], res["mu_mean"]))
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(("-mu" if s < 0 else "mu") + " = %sF_fri/F_nor" % ("-" if s < 0 else ""))
    ax.set_title(label or run["name"], fontsize=10)
    if run.get("V"):
        V = run["V"]
        sec = ax.secondary_xaxis("top", functions=(lambda x: x * V / 1e3 / A_CG,
                                                   lambda x: x * A_CG * 1e3 / V))
        sec.set_xlabel("sliding distance / a_CG", fontsize=8)


def fig_mu_cases(runs_by_case, results, path, start_fraction=0.2):
    plt = _plt()
    cases = sorted(runs_by_case)
    fig, axes = plt.subplots(len(cases), 1, figsize=(8, 2.8 * len(cases)), squeeze=False)
    titles = {1: "Case 1: no conduction, 300 K", 2: "Case 2: slider 300 K, substrate 302 K",
              3: "Case 3: slider 300 K, substrate 305 K"}
    for ax, c in zip(axes[:, 0], cases):
        run = runs_by_case[c]
        _mu_plot(ax, run, results[run["name"]],
                 "%s (%s)" % (titles.get(c, "case %s" % c), run["name"]), start_fraction)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig_stick_slip(run, res, path, start_fraction=0.2, window=8):
    """Stick-slip: mu(x) over `window` a_CG of the steady part with its detected peaks, and the
    spacing of consecutive peaks along the whole steady slide against a_CG."""
    plt = _plt()
    mu = run["mu"]
    x, m = mu[:, 1], mu[:, 2]
    s = orientation(m[steady_mask(x, start_fraction)])
    pos = find_stick_slip_peaks(x, m, start_fraction=start_fraction, orient=s)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5.2))
    x0 = x[steady_mask(x, start_fraction)].min()
    w = (x >= x0) & (x <= x0 + window * A_CG)
    a1.plot(x[w] / A_CG, s * m[w], lw=0.8)
    pw = pos[(pos >= x0) & (pos <= x0 + window * A_CG)]
    a1.plot(pw / A_CG, np.interp(pw, x, s * m), "v", color="C3", label="detected peaks")
    a1.set_xlabel("sliding distance / a_CG")
    a1.set_ylabel("-mu" if s < 0 else "mu")
    a1.legend(loc="upper right", fontsize=8)
    a1.set_title("%s: stick-slip over %d a_CG of the steady slide" % (run["name"], window),
                 fontsize=10)
    if pos.size > 1:
        a2.plot(0.5 * (pos[1:] + pos[:-1]) / A_CG, np.diff(pos) / A_CG, "o", ms=3,
                label="median %.4f a_CG, %d peaks" % (np.median(np.diff(pos)) / A_CG, pos.size))
    a2.axhline(1.0, color="k", lw=0.8, ls="--", label="a_CG (the paper)")
    a2.set_xlabel("sliding distance / a_CG")
    a2.set_ylabel("peak spacing / a_CG")
    a2.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig_mu_velocity(sweep, extra, path):
    """sweep: dict with V, abs_mu, std, fits; extra: {case: (V, abs_mu, std)}."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4.2))
    V = np.array(sweep["V"], dtype=float)
    ax.errorbar(V, sweep["abs_mu"], yerr=sweep["std"], fmt="o", color="k", capsize=3,
                label="Case 2 (ours)")
    markers = {1: "^", 3: "v"}
    for c, (v, m, s) in sorted(extra.items()):
        ax.errorbar([v], [m], yerr=[s], fmt=markers.get(c, "s"), capsize=3, label="Case %d" % c)
    Vf = np.linspace(0, max(110.0, V.max() if V.size else 0), 300)
    if sweep.get("fit_exponential"):
        p = sweep["fit_exponential"]
        ax.plot(Vf, exponential(Vf, p["a"], p["b"], p["c"]), "C0-",
                label="exp fit: %.3f(1-exp(-%.4f V))%+.3f" % (p["a"], p["b"], p["c"]))
    if sweep.get("fit_tanh"):
        p = sweep["fit_tanh"]
        ax.plot(Vf, tanh_form(Vf, p["a"], p["b"], p["c"], p["d"]), "C1--",
                label="tanh fit: %.3f tanh(%.4f V)%+.3f V^0.1%+.3f" % (p["a"], p["b"], p["c"],
                                                                      p["d"]))
    ax.plot(Vf, paper_tanh(Vf), "C2:", lw=2, label="paper: 0.1492 tanh(0.0781 V)+...")
    ax.set_xlabel("sliding velocity V (m/s)")
    ax.set_ylabel("friction coefficient |mu|  (bars: std of mu over the slide)")
    ax.set_title("each point: mean over the last 80 %% of the first %.3f um (%.1f a_CG) of "
                 "slide" % (sweep["slide_um"], sweep["slide_um"] / A_CG), fontsize=9)
    ax.set_xlim(0, Vf.max())
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig_layers(run, res, path, title=None):
    plt = _plt()
    T = run["temps"]
    t, xlabel = run_time(run, T)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    fits = res.get("sigmoid_fits") or {}
    for j, c in enumerate(LAYERS):
        ax.plot(t, T[:, 2 + j], "o", ms=3.5, mfc="none", mew=0.7, color="C%d" % j, label=c,
                markevery=max(1, len(t) // 80))
        p = fits.get(c)
        if c != "L4" and p:                 # the paper: sigmoidal except L4
            tf = np.linspace(t.min(), t.max(), 400)
            ax.plot(tf, sigmoid(tf, p["T0"], p["dT"], p["t0"], p["w"]), "-", color="C%d" % j,
                    lw=1.5)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("layer temperature (K)")
    ax.set_title(title or ("%s: layers (lines: sigmoid fits, none for L4)" % run["name"]),
                 fontsize=10)
    ax.legend(fontsize=8, ncol=5)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig_regions(run, path, title=None):
    plt = _plt()
    T = run["temps"]
    t, xlabel = run_time(run, T)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for j, c in enumerate(REGIONS):
        ax.plot(t, T[:, 2 + len(LAYERS) + j], "-" if j < 4 else "--", color="C%d" % (j % 4),
                label=c + (" (L3)" if j < 4 else " (L2)"))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("region temperature (K)")
    ax.set_title(title or ("%s: regions G1-G4 (L3), G5-G8 (L2)" % run["name"]), fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig_mu_temperature(hold, path):
    """hold: {V: {"T": [...], "abs_mu": [...], "std": [...]}}."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, (V, d) in enumerate(sorted(hold.items(), key=lambda kv: float(kv[0]))):
        ax.errorbar(d["T"], d["abs_mu"], yerr=d["std"], fmt="o-", capsize=3, color="C%d" % k,
                    label="V = %s m/s" % V)
    ax.set_xlabel("temperature of L2 (K)")
    ax.set_ylabel("friction coefficient |mu|  (bars: std of mu over the slide)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


# ----------------------------------------------------------------------------------------
# study

def _clean(obj):
    """JSON-ready: numpy to Python, nan/inf to None."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return [_clean(v) for v in obj.tolist()]
    if isinstance(obj, (np.floating, float)):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def _partial(res):
    return "" if res.get("complete") else " (partial %.0f%%)" % (100 * (res.get(
        "fraction_of_slide") or 0))


def sweep_result(run, res, length, start_fraction=0.2):
    """res, or the numbers of the run's first `length` um of slide when it slid farther."""
    if res["distance_um"] <= 1.02 * length:
        return res
    cut = dict(run, mu=run["mu"][run["mu"][:, 1] <= length], temps=None, length=length)
    return analyze_run(cut, start_fraction)


def analyze_study(study_dir, outdir, start_fraction=0.2, complete_only=False, log=print):
    names = sorted((d for d in os.listdir(study_dir)
                    if os.path.isdir(os.path.join(study_dir, d)) and RUN_NAME.match(d)),
                   key=run_sort_key)
    runs, results = {}, {}
    for n in names:
        run = load_run(os.path.join(study_dir, n))
        if run["mu"] is None and run["temps"] is None:
            continue
        if complete_only and not run["complete"]:
            continue
        runs[n] = run
        results[n] = analyze_run(run, start_fraction)
    summary = {"sign_convention": SIGN_NOTE, "a_CG_um": A_CG, "start_fraction": start_fraction,
               "study_dir": os.path.abspath(study_dir), "runs": results, "figures": [],
               "paper_comparison": []}
    cmp_ = summary["paper_comparison"]
    os.makedirs(outdir, exist_ok=True)

    def has_mu(n):
        return n in results and results[n].get("mu_mean") is not None

    # Cases 1-3 at 50 m/s
    by_case = {c: runs["case%d_V50" % c] for c in (1, 2, 3) if has_mu("case%d_V50" % c)}
    if by_case:
        p = os.path.join(outdir, "fig2_mu_cases.png")
        fig_mu_cases(by_case, results, p, start_fraction)
        summary["figures"].append(p)
        for c, run in sorted(by_case.items()):
            r = results[run["name"]]
            cmp_.append({"quantity": "|mu| at 50 m/s, Case %d" % c, "paper": PAPER["abs_mu_50"],
                         "ours": r["abs_mu_mean"], "partial": not r["complete"]})
            cmp_.append({"quantity": "mean of |mu(t)| at 50 m/s, Case %d" % c,
                         "paper": PAPER["abs_mu_50"], "ours": r["mean_abs_mu_t"],
                         "partial": not r["complete"]})
            cmp_.append({"quantity": "stick-slip spacing / a_CG, Case %d" % c, "paper": 1.0,
                         "ours": r.get("stick_slip_spacing_over_aCG"),
                         "partial": not r["complete"]})
    if 2 in by_case:
        p = os.path.join(outdir, "fig_stick_slip_case2.png")
        fig_stick_slip(by_case[2], results["case2_V50"], p, start_fraction)
        summary["figures"].append(p)
    for c in (1, 2, 3):
        n = "case%d_V50" % c
        if n in runs and runs[n]["temps"] is not None and "T_rise" in results[n]:
            p4 = os.path.join(outdir, "fig4_layers_case%d.png" % c)
            p5 = os.path.join(outdir, "fig5_regions_case%d.png" % c)
            fig_layers(runs[n], results[n], p4, "Case %d, V = 50 m/s: layer temperatures "
                       "(lines: sigmoid fits, none for L4)" % c)
            fig_regions(runs[n], p5, "Case %d, V = 50 m/s: regions G1-G4 (L3), G5-G8 (L2)" % c)
            summary["figures"] += [p4, p5]
            r = results[n]
            if c in PAPER["rise_L4"]:
                for layer, key in (("L4", "rise_L4"), ("L2", "rise_L2")):
                    cmp_.append({"quantity": "temperature rise of %s (K), Case %d" % (layer, c),
                                 "paper": PAPER[key][c], "ours": r["T_rise"][layer],
                                 "partial": not r["complete"]})
            cmp_.append({"quantity": "hottest layer, Case %d" % c, "paper": "L4",
                         "ours": r["hottest_layer"], "partial": not r["complete"]})
    # the slip rule (same mechanics, other friction heat) and the energy check: frictional
    # work -int F_fri dx against the friction heat the interface deposited
    for c in (2, 3):
        n = "case%d_V50_slip" % c
        if n in runs and runs[n]["temps"] is not None and "T_rise" in results[n]:
            p4 = os.path.join(outdir, "fig4_layers_case%d_slip.png" % c)
            fig_layers(runs[n], results[n], p4, "Case %d, V = 50 m/s, slip heat rule: layer "
                       "temperatures" % c)
            summary["figures"].append(p4)
            for layer, key in (("L4", "rise_L4"), ("L2", "rise_L2")):
                cmp_.append({"quantity": "temperature rise of %s (K), Case %d, slip rule" % (
                    layer, c), "paper": PAPER[key][c], "ours": results[n]["T_rise"][layer],
                    "partial": not results[n]["complete"]})
    for n in ("case2_V50", "case3_V50", "case2_V50_slip", "case3_V50_slip"):
        r = results.get(n)
        if r and r.get("frictional_work_fJ") is not None:
            cmp_.append({"quantity": "%s: frictional work -int F_fri dx (fJ)" % n,
                         "paper": PAPER_WORK_FJ, "ours": r["frictional_work_fJ"],
                         "partial": not r["complete"]})
            cmp_.append({"quantity": "%s: friction heat deposited (fJ)" % n,
                         "paper": PAPER_L4_HEAT_FJ, "ours": r.get("friction_heat_fJ"),
                         "partial": not r["complete"]})
    if all(n in results and "T_plateau" in results[n] for n in ("case2_V50", "case3_V50")):
        d = {L: results["case3_V50"]["T_plateau"][L] - results["case2_V50"]["T_plateau"][L]
             for L in LAYERS}
        summary["case3_minus_case2_plateau"] = d
        cmp_.append({"quantity": "Case 3 - Case 2 plateau (K), mean over L1-L5",
                     "paper": PAPER["case3_minus_case2_plateau"], "ours": float(np.mean(list(
                         d.values()))), "partial": not (results["case2_V50"]["complete"] and
                                                        results["case3_V50"]["complete"])})

    # velocity sweep, Case 2
    vs = sorted((results[n]["V"], n) for n in results
                if has_mu(n) and results[n]["case"] == 2 and not results[n]["hold"]
                and results[n]["V"] is not None and results[n]["rule"] == "work")
    if vs:
        V = [v for v, _ in vs]
        # runs that slid farther than the shortest sweep run are cut to its length here, so
        # that every point of mu(V) covers the same slide
        length = min(results[n]["distance_um"] for _, n in vs)
        sres = {n: sweep_result(runs[n], results[n], length, start_fraction) for _, n in vs}
        sweep = {"runs": [n for _, n in vs], "V": V, "slide_um": length,
                 "cut_to_slide": [n for _, n in vs if sres[n] is not results[n]],
                 "mu_mean": [sres[n]["mu_mean"] for _, n in vs],
                 "abs_mu": [sres[n]["abs_mu_mean"] for _, n in vs],
                 "std": [sres[n]["mu_std"] for _, n in vs],
                 "complete": [results[n]["complete"] for _, n in vs],
                 "paper_tanh": [float(paper_tanh(v)) for v in V]}
        for key, fn, pn, model in (("fit_exponential", fit_exponential, ["a", "b", "c"],
                                    exponential),
                                   ("fit_tanh", fit_tanh, ["a", "b", "c", "d"], tanh_form)):
            try:
                popt = fn(V, sweep["abs_mu"])
                rms = float(np.sqrt(np.mean((model(V, *popt) - np.array(sweep["abs_mu"])) ** 2)))
                sweep[key] = dict(_fit_dict(pn, popt), rms=rms)
            except RuntimeError:
                sweep[key] = None
        sweep["rms_vs_paper_tanh"] = float(np.sqrt(np.mean(
            (np.array(sweep["abs_mu"]) - np.array(sweep["paper_tanh"])) ** 2)))
        summary["velocity_sweep"] = sweep
        cut = {c: sweep_result(r, results[r["name"]], length, start_fraction)
               for c, r in by_case.items() if c != 2}
        extra = {c: (50, cut[c]["abs_mu_mean"], cut[c]["mu_std"]) for c in cut}
        p = os.path.join(outdir, "fig3_mu_velocity.png")
        fig_mu_velocity(sweep, extra, p)
        summary["figures"].append(p)
        cmp_.append({"quantity": "rms(|mu|(V) - paper tanh curve) over the sweep",
                     "paper": 0.0, "ours": sweep["rms_vs_paper_tanh"],
                     "partial": not all(sweep["complete"])})

    # temperature sweep: L2 held
    hold = {}
    for n in results:
        r = results[n]
        if r["hold"] and has_mu(n) and r["V"] is not None and r["rule"] == "work":
            hold.setdefault(r["V"], []).append((r["hold"], r["abs_mu_mean"], r["mu_std"],
                                                r["mu_mean"], r["complete"]))
    if hold:
        hs = {}
        for V, rows in sorted(hold.items()):
            rows.sort()
            a = np.array([x[1] for x in rows])
            hs[V] = {"T": [x[0] for x in rows], "abs_mu": a.tolist(),
                     "mu_mean": [x[3] for x in rows], "std": [x[2] for x in rows],
                     "complete": [x[4] for x in rows],
                     "relative_spread": float(np.ptp(a) / np.mean(a)) if a.size > 1 else None}
            cmp_.append({"quantity": "(max-min)/mean of |mu| over held T, V = %s" % V,
                         "paper": "~0 (flat)", "ours": hs[V]["relative_spread"],
                         "partial": not all(hs[V]["complete"])})
        summary["temperature_sweep"] = hs
        p = os.path.join(outdir, "fig6_mu_temperature.png")
        fig_mu_temperature(hs, p)
        summary["figures"].append(p)

    path = os.path.join(outdir, "results.json")
    with open(path, "w") as f:
        json.dump(_clean(summary), f, indent=1)
    summary["results_json"] = path
    summary["markdown"] = markdown_tables(summary, read_walltimes(study_dir))
    with open(os.path.join(outdir, "results.md"), "w") as f:
        f.write(summary["markdown"])
    print_study_summary(summary, log)
    return summary


def _fmt(v, f="%.4g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f % v if isinstance(v, (int, float)) else str(v)


def print_run_summary(res, log=print):
    log("run %s: case %s, V = %s m/s, L2 held at %s%s%s" % (
        res["name"], res["case"], res["V"], ("%s K" % res["hold"]) if res["hold"] else "-",
        ", quick" if res.get("quick") else "", _partial(res)))
    if res.get("mu_mean") is not None:
        log("  sliding distance %.3f um (%.2f a_CG)" % (res["distance_um"],
                                                       res["distance_um"] / A_CG))
        log("  steady part (after %s of the slide): mu = %+.4f +- %.4f   |mu| = %.4f" % (
            res.get("start_fraction_str", "20 %"), res["mu_mean"], res["mu_std"],
            res["abs_mu_mean"]))
        log("  mean of |mu(t)| = %.4f" % res["mean_abs_mu_t"])
        log("  frictional work -int F_fri dx = %.4g fJ (would heat L4 alone by %.3g K); "
            "friction heat deposited %s fJ" % (res["frictional_work_fJ"],
                                               res["frictional_work_L4_rise_K"],
                                               _fmt(res.get("friction_heat_fJ"))))
        log("  |mean F_fri / mean F_nor| = %s   (mean F_fri %s nN, F_nor %s nN)" % (
            _fmt(res["abs_mu_of_mean_forces"]), _fmt(res["F_fri_mean"]),
            _fmt(res["F_nor_mean"])))
        sp = res["stick_slip_spacing_um"]
        log("  stick-slip: %d peaks, median spacing %s um = %s a_CG (a_CG = %.3f um)" % (
            res["stick_slip_npeaks"], _fmt(sp), _fmt(res["stick_slip_spacing_over_aCG"]),
            A_CG))
    if res.get("T_rise"):
        log("  temperature rise (mean of the last 20 % minus the first value), K:")
        log("    " + "  ".join("%s %+.2f" % (c, res["T_rise"][c]) for c in LAYERS))
        log("    " + "  ".join("%s %+.2f" % (c, res["T_rise"][c]) for c in REGIONS))
        log("  hottest layer (plateau): %s" % res["hottest_layer"])
        fits = res.get("sigmoid_fits") or {}
        parts = []
        for c in LAYERS:
            p = fits.get(c)
            parts.append("%s %s" % (c, "-" if not p else "dT %.2f t0 %.3g w %.3g rms %.2g" % (
                p["dT"], p["t0"], p["w"], p["rms"])))
        log("  sigmoid fits (t in %s): %s" % (res.get("sigmoid_time_unit"), "; ".join(parts)))


def print_study_summary(summary, log=print):
    log("sign: " + SIGN_NOTE)
    log("%-14s %-5s %-6s %-5s %-9s %-9s %-8s %-9s %-8s %-8s %s" % (
        "run", "case", "V", "hold", "mu", "|mu|", "std", "spacing", "rise L4", "rise L2",
        "status"))
    for n, r in sorted(summary["runs"].items(), key=lambda kv: run_sort_key(kv[0])):
        rise = r.get("T_rise") or {}
        log("%-14s %-5s %-6s %-5s %-9s %-9s %-8s %-9s %-8s %-8s %s" % (
            n, r["case"], r["V"], r["hold"] or "-", _fmt(r.get("mu_mean"), "%+.4f"),
            _fmt(r.get("abs_mu_mean"), "%.4f"), _fmt(r.get("mu_std"), "%.4f"),
            _fmt(r.get("stick_slip_spacing_over_aCG"), "%.3f aCG"),
            _fmt(rise.get("L4"), "%.2f"), _fmt(rise.get("L2"), "%.2f"),
            "done" if r["complete"] else "partial %.0f%%" % (100 * (r.get(
                "fraction_of_slide") or 0))))
    vs = summary.get("velocity_sweep")
    if vs:
        for key in ("fit_exponential", "fit_tanh"):
            p = vs.get(key)
            if p:
                log("%s: %s" % (key, ", ".join("%s = %.4g" % kv for kv in p.items())))
        log("paper tanh: a = 0.1492, b = 0.0781, c = 0.0398, d = 0.0931; rms(ours - paper) = "
            "%.4f" % vs["rms_vs_paper_tanh"])
    if summary["paper_comparison"]:
        log("against the paper:")
        for c in summary["paper_comparison"]:
            log("  %-52s paper %-10s ours %s%s" % (c["quantity"], _fmt(c["paper"]),
                                                   _fmt(c["ours"], "%.4g"),
                                                   " (partial data)" if c["partial"] else ""))
    log("figures: " + (", ".join(os.path.basename(f) for f in summary["figures"]) or "none"))
    log("results: " + summary.get("results_json", "-"))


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


def markdown_tables(summary, walltimes=None):
    """The study's numbers as markdown: the paper comparison, the fits, one row per run."""
    walltimes = walltimes or {}
    md = ["| quantity | paper | ours |", "| --- | --- | --- |"]
    for c in summary["paper_comparison"]:
        md.append("| %s | %s | %s%s |" % (c["quantity"].replace("|", "\\|"), _fmt(c["paper"]),
                                          _fmt(c["ours"], "%.4g"),
                                          " (partial run)" if c["partial"] else ""))
    vs = summary.get("velocity_sweep")
    if vs:
        md += ["", "| fit of the friction coefficient over V | parameters | rms |",
               "| --- | --- | --- |"]
        for key, label in (("fit_exponential", "ours, a (1 - exp(-b V)) + c"),
                           ("fit_tanh", "ours, a tanh(b V) + c V^0.1 + d")):
            p = vs.get(key)
            md.append("| %s | %s | %s |" % (label, ", ".join(
                "%s = %.4g" % (k, v) for k, v in p.items() if k != "rms") if p else "no fit",
                _fmt(p["rms"], "%.3g") if p else "-"))
        md.append("| the paper, a tanh(b V) + c V^0.1 + d | %s | - |" % ", ".join(
            "%s = %s" % kv for kv in PAPER_TANH.items()))
    md += ["", "| run | V (m/s) | L2 held (K) | heat rule | slide (um) | mu (mean +- std) | "
           "mean abs(mu(t)) | stick-slip spacing / a_CG | rise L4 (K) | rise L2 (K) | "
           "friction heat (fJ) | frictional work (fJ) | wall (s) |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for n, r in sorted(summary["runs"].items(), key=lambda kv: run_sort_key(kv[0])):
        rise = r.get("T_rise") or {}
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n + ("" if r["complete"] else " (partial %.0f %%)" % (
                100 * (r.get("fraction_of_slide") or 0))),
            r["V"], r["hold"] or "-", r.get("rule", "work"),
            _fmt(r.get("distance_um"), "%.3f"),
            "%+.4f +- %.4f" % (r["mu_mean"], r["mu_std"]) if r.get("mu_mean") is not None
            else "-", _fmt(r.get("mean_abs_mu_t"), "%.3f"),
            _fmt(r.get("stick_slip_spacing_over_aCG"), "%.3f"),
            _fmt(rise.get("L4"), "%.2e"), _fmt(rise.get("L2"), "%.2e"),
            _fmt(r.get("friction_heat_fJ"), "%.3g"), _fmt(r.get("frictional_work_fJ"), "%.3g"),
            walltimes.get(n, "-")))
    return "\n".join(md) + "\n"


DOC_BEGIN = "<!-- results tables: analyze.py --update-doc; begin -->"
DOC_END = "<!-- results tables: end -->"


def update_doc(path, text):
    """Replace the text between DOC_BEGIN and DOC_END in a markdown file."""
    with open(path) as f:
        doc = f.read()
    i, j = doc.find(DOC_BEGIN), doc.find(DOC_END)
    if i < 0 or j < i:
        raise SystemExit("%s has no '%s' ... '%s' block" % (path, DOC_BEGIN, DOC_END))
    with open(path, "w") as f:
        f.write(doc[:i + len(DOC_BEGIN)] + "\n" + text + doc[j:])


def analyze_single(run_dir, outdir, start_fraction=0.2, log=print):
    run = load_run(run_dir)
    if run["mu"] is None and run["temps"] is None:
        raise SystemExit("no mu.dat or temps.dat in %s" % run_dir)
    res = analyze_run(run, start_fraction)
    res["start_fraction_str"] = "%g %%" % (100 * start_fraction)
    os.makedirs(outdir, exist_ok=True)
    figs = []
    if res.get("mu_mean") is not None:
        p = os.path.join(outdir, "fig2_mu.png")
        fig_mu_cases({run["case"] or 0: run}, {run["name"]: res}, p, start_fraction)
        figs.append(p)
    if res.get("stick_slip_npeaks"):
        p = os.path.join(outdir, "fig_stick_slip.png")
        fig_stick_slip(run, res, p, start_fraction)
        figs.append(p)
    if res.get("T_rise"):
        p4 = os.path.join(outdir, "fig4_layers.png")
        p5 = os.path.join(outdir, "fig5_regions.png")
        fig_layers(run, res, p4)
        fig_regions(run, p5)
        figs += [p4, p5]
    out = {"sign_convention": SIGN_NOTE, "a_CG_um": A_CG, "start_fraction": start_fraction,
           "run_dir": os.path.abspath(run_dir), "runs": {run["name"]: res}, "figures": figs}
    path = os.path.join(outdir, "results.json")
    with open(path, "w") as f:
        json.dump(_clean(out), f, indent=1)
    log("sign: " + SIGN_NOTE)
    print_run_summary(res, log)
    log("figures: " + ", ".join(os.path.basename(f) for f in figs))
    log("results: " + path)
    return out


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
