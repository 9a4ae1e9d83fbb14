"""The scene of bench/thermal-pt/in.thermal-pt, a tip in a substrate channel pulled over it in a
Langevin bath, as the numbers its analysis and its test need: the channel's landscape in closed
form (independently of the plugin), the model and the LAMMPS variables of a run, the reading
and analysis of its output, the theory at a speed (tribo_sph.thermal_pt) and the numpy 1-D
Langevin reference.  The study's command line is bench/thermal-pt/thermal_pt_study.py, the
quick test unittest/test_thermal_pt_scene.py.

The landscape: U = 1/2 kc (r0 - r)^2 (r < r0) to each substrate atom; U(x) on the axis (four
rows at rho, rings of four atoms at x = (j + 1/2) a, x from the midpoint between two rings) and
its derivatives in closed form, and the transverse stiffness U_yy = U_zz on the axis (the y-z
Hessian is diagonal there by the mirror symmetries), for Langer's multidimensional prefactor.

Units inside: LAMMPS nano (nm, ns, attogram, zJ = 1e-21 J, pN, K); forces in nN, speeds in
m/s (= nm/ns), energies in eV in the tables.
"""

import math
import os

import numpy as np

from tribo_sph import thermal_pt as tp

KB = 0.013806504            # LAMMPS units nano: zJ/K
ZJ_PER_EV = 160.2176634     # 1 eV in zJ
PN_PER_NN = 1000.0          # forces: pN inside, nN in the tables
NJ = 2                      # rings j = -NJ .. NJ around the origin enter U (range < a)

# the model of in.thermal-pt (params.txt of a run overrides it)
DEFAULT = dict(a=0.25, rho=0.28, w=0.14, kc=10.0 * ZJ_PER_EV / 0.01, K=1.25 * ZJ_PER_EV / 0.01,
               mass=250.0 * 1.66053907e-6, gamma=1.0e4, dt=5e-6, ntip=256)
DEFAULT["r0"] = math.hypot(DEFAULT["rho"], DEFAULT["w"])

# the selection of the fit, fixed before the runs: speeds whose SDG barrier at the slip is
# at least U_FIT kT (Kramers' rate is an expansion in kT/dE; below ~1.5 kT it is no rate)
U_FIT = 1.5


# --------------------------------------------------------------------------- the landscape

def channel(a, rho, r0, kc, nj=NJ):
    """U(x), U', U'', U''' on the channel axis and the transverse stiffness U_yy(x) (= U_zz),
    x from the midpoint between two rings (four rows at rho; rings at (j + 1/2) a)."""
    js = np.arange(-nj - 1, nj + 1)

    def terms(x):
        x = np.asarray(x, dtype=float)
        s = x[..., None] - (js + 0.5) * a
        d = np.sqrt(s * s + rho * rho)
        on = d < r0
        e = np.where(on, r0 - d, 0.0)
        return s, d, on, e

    def U(x):
        s, d, on, e = terms(x)
        return 2.0 * kc * np.sum(e * e, axis=-1)

    def dU(x):
        s, d, on, e = terms(x)
        return 4.0 * kc * np.sum(np.where(on, -e * s / d, 0.0), axis=-1)

    def d2U(x):
        s, d, on, e = terms(x)
        return 4.0 * kc * np.sum(np.where(on, s * s / d ** 2 - e * rho ** 2 / d ** 3, 0.0),
                                 axis=-1)

    def d3U(x):
        s, d, on, e = terms(x)
        return 4.0 * kc * np.sum(np.where(on, 3.0 * rho ** 2 * s * r0 / d ** 5, 0.0), axis=-1)

    def Uyy(x):
        # per ring: the two rows on the y axis (their direction along y) and the two on z
        s, d, on, e = terms(x)
        t = rho ** 2 / d ** 2 - e * s * s / d ** 3 - e / d
        return 2.0 * kc * np.sum(np.where(on, t, 0.0), axis=-1)

    return U, dU, d2U, d3U, Uyy


def channel_3d(pos, a, rho, r0, kc, nj=NJ):
    """The potential at a 3-D position (x, y, z) (for the check of the axis's Hessian)."""
    x, y, z = pos
    U = 0.0
    for j in range(-nj - 1, nj + 1):
        for (yr, zr) in ((rho, 0.0), (-rho, 0.0), (0.0, rho), (0.0, -rho)):
            r = math.sqrt((x - (j + 0.5) * a) ** 2 + (y - yr) ** 2 + (z - zr) ** 2)
            if r < r0:
                U += 0.5 * kc * (r0 - r) ** 2
    return U


def read_params(run):
    """params.txt of a run (the print line of in.thermal-pt) as a dict of floats/strings."""
    words = open(os.path.join(run, "params.txt")).read().split()
    out = {}
    for k, v in zip(words[::2], words[1::2]):
        try:
            out[k] = float(v)
        except ValueError:
            out[k] = v
    return out


def model(prm=None, transverse=True):
    """tribo_sph.thermal_pt parameters of the landscape (pt_parameters_numeric)."""
    q = dict(DEFAULT)
    if prm:
        q.update({k: prm[k] for k in DEFAULT if k in prm})
    U, dU, d2U, d3U, Uyy = channel(q["a"], q["rho"], q["r0"], q["kc"])
    p = tp.pt_parameters_numeric(U, q["a"], q["K"], q["mass"], q["gamma"], dU, d2U, d3U,
                                 transverse=Uyy if transverse else None)
    p["model"] = q
    return p


def landscape_checks(p):
    """Numbers that show the landscape meets the theory's needs: lambda from 4/(3 sqrt(b))
    against the fit of the barrier near the fold, and the exponent; the curvature jumps (where
    an atom enters the range) against the fold; the axis's 3-D Hessian by finite differences
    against U'' and U_yy."""
    q = p["model"]
    lam_fit, expo = tp.barrier_fit_numeric(p, 1e-4, 1e-2)
    lam_wide, expo_wide = tp.barrier_fit_numeric(p, 1e-2, 0.25)
    # an atom of ring j enters the range at |x - (j + 1/2) a| = w: the jumps of U'' in the well
    kinks = sorted({abs(((j + 0.5) * q["a"] + sgn * q["w"])) for j in range(-2, 2)
                    for sgn in (-1, 1)})
    kinks = [k for k in kinks if k < 0.5 * q["a"]]
    # 3-D Hessian on the axis at the fold by central differences of the 3-D potential
    h = 1e-5
    x = p["x_c"]
    f = lambda X, Y, Z: channel_3d((X, Y, Z), q["a"], q["rho"], q["r0"], q["kc"])  # noqa: E731
    Hxx = (f(x + h, 0, 0) - 2 * f(x, 0, 0) + f(x - h, 0, 0)) / h ** 2
    Hyy = (f(x, h, 0) - 2 * f(x, 0, 0) + f(x, -h, 0)) / h ** 2
    Hzz = (f(x, 0, h) - 2 * f(x, 0, 0) + f(x, 0, -h)) / h ** 2
    Hxy = (f(x + h, h, 0) - f(x + h, -h, 0) - f(x - h, h, 0) + f(x - h, -h, 0)) / (4 * h * h)
    return dict(lam=p["lam"], lam_fit=lam_fit, exponent=expo, lam_wide=lam_wide,
                exponent_wide=expo_wide, kinks=kinks,
                Hxx=Hxx, d2U=float(p["d2U"](np.array([x]))[0]), Hyy=Hyy, Hzz=Hzz,
                Uyy=float(p["transverse"](np.array([x]))[0]), Hxy=Hxy)


# --------------------------------------------------------------------------- run planning

def fold_delay(V, p):
    """The athermal (T = 0) load past the spinodal at which an overdamped tip leaves the fold:
    gamma m y' = b y^2 + K V t (y = x - x_c, t from the spinodal) blows up at t = 2.338 t0
    (the first zero of Airy's Ai: y = -t0^-1 Ai'/Ai in units of t0 = (gamma m)^(2/3)
    (b K V)^(-1/3)), i.e. at the load K V 2.338 t0 beyond the fold (> 0: F above F_c)."""
    gm = p["gamma"] * p["m"]
    t0 = gm ** (2.0 / 3.0) * (p["b"] * p["K"] * V) ** (-1.0 / 3.0)
    return p["K"] * V * 2.33810741 * t0


def window_plan(V, T, p, dt=None, nframes=400):
    """The window of a run at V (m/s) and T (K): start load delta_s where the cumulative
    hazard is 1e-3 (escape before the start negligible), end where the survival is 1e-5 (and
    past the spinodal by 5 relaxation times of the loading where the distribution reaches it),
    plus 5 % of the window; the anchor and tip starts Xs, xs (relative to the well's centre)."""
    dt = p["model"]["dt"] if dt is None else dt
    dist = tp.slip_distribution_numeric(V, KB * T, p)
    d, G, S = dist["delta"], dist["G"], dist["S"]
    # G falls with delta (it is the hazard from delta to infinity): interpolate on reversed arrays
    d_s = float(np.interp(np.log(1e-3), np.log(np.maximum(G[::-1], 1e-300)), d[::-1]))
    if S[0] > 1e-5:
        # reaches the spinodal: go three times the overdamped delay of the fold past it, and
        # 5 damping times more
        d_e = -3.0 * fold_delay(V, p) - p["K"] * V * 5.0 / p["gamma"]
    else:
        d_e = float(np.interp(math.log(1e-5), np.log(np.maximum(S, 1e-300)), d))
    d_s = min(d_s, 0.9 * tp._delta_max(p))
    span = d_s - d_e
    d_e -= 0.05 * span
    nsteps = int(math.ceil((d_s - d_e) / (p["K"] * V * dt)))
    nd = max(1, nsteps // nframes)
    nsteps = nd * int(math.ceil(nsteps / nd))
    Xs = p["X_c"] - d_s / p["K"]
    xs = float(tp.well_geometry_numeric(np.array([d_s]), p)["x_min"][0])
    return dict(delta_s=d_s, delta_e=d_e, nsteps=nsteps, nd=nd, Xs=Xs, xs=xs,
                mean=dist["mean"], std=dist["std"])


def lammps_vars(V, T, nwin=1, p=None, seed=None):
    p = model() if p is None else p
    w = window_plan(V, T, p)
    seed = seed if seed is not None else 1000 + int(round(1e3 * math.log10(V) + T)) % 9000 + 17
    return ["-var", "V", "%.6g" % V, "-var", "T", "%.6g" % T, "-var", "mode", "window",
            "-var", "nwin", str(int(nwin)), "-var", "nsteps", str(w["nsteps"]),
            "-var", "nd", str(w["nd"]), "-var", "nf", str(max(1, w["nd"] // 2)),
            "-var", "Xs", "%.9g" % w["Xs"], "-var", "xs", "%.9g" % w["xs"],
            "-var", "seed", str(seed)]


# --------------------------------------------------------------------------- reading runs

def read_dump(fn):
    """Steps and the unwrapped x of every tip (sorted by id) of a dump of in.thermal-pt."""
    steps, frames = [], []
    with open(fn) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            steps.append(int(lines[i + 1]))
            n = int(lines[i + 3])
            body = lines[i + 9:i + 9 + n]
            frames.append(np.array([float(s.split()[1]) for s in body]))
            i += 9 + n
        else:
            i += 1
    return np.array(steps), np.array(frames)


def loop_time(run):
    """Seconds of LAMMPS's run loops of a run (sum of the 'Loop time' lines of its log)."""
    t = 0.0
    log = os.path.join(run, "log.lammps")
    if os.path.isfile(log):
        for line in open(log):
            if line.startswith("Loop time of"):
                t += float(line.split()[3])
    return t


def first_crossings(steps, X, thresholds):
    """For each tip the interpolated step at which x first exceeds its threshold (NaN if
    never); thresholds: one per tip, or (n_thresholds, n_tips) for successive crossings."""
    th = np.atleast_2d(thresholds)
    out = np.full(th.shape, np.nan)
    for k in range(th.shape[0]):
        above = X > th[k][None, :]
        idx = np.argmax(above, axis=0)
        ok = above[idx, np.arange(X.shape[1])] & (idx > 0)
        for i in np.nonzero(ok)[0]:
            j = idx[i]
            x0, x1 = X[j - 1, i], X[j, i]
            f = (th[k][i] - x0) / (x1 - x0)
            out[k, i] = steps[j - 1] + f * (steps[j] - steps[j - 1])
    return out if np.ndim(thresholds) == 2 else out[0]


def analyse_window_run(run, p):
    """Slip loads of all windows of a window run: dict with deltas (pN), n_unslipped,
    n_early (slipped within the first 2 % of the window), nslips, and the kinetic
    temperatures across and along the channel."""
    prm = read_params(run)
    K, a, V, dt = prm["K"], prm["a"], prm["V"], prm["dt"]
    d_s = K * (p["X_c"] - prm["Xs"])
    deltas, unslipped, early, Tyz, Tx = [], 0, 0, [], []
    for w in range(1, int(prm["nwin"]) + 1):
        steps, X = read_dump(os.path.join(run, "x.%d.dump" % w))
        xc = X[0] - prm["xs"]
        cross = first_crossings(steps, X, xc + 0.5 * a)
        tau = (cross - steps[0]) * dt
        ok = np.isfinite(tau)
        unslipped += int(np.sum(~ok))
        early += int(np.sum(tau[ok] < 0.02 * (steps[-1] - steps[0]) * dt))
        deltas.append(d_s - K * V * tau[ok])
        tf = os.path.join(run, "temp.%d.dat" % w)
        if os.path.isfile(tf):
            tt = np.loadtxt(tf)
            Tyz.append(tt[:, 1].mean())
            Tx.append(tt[:, 2].mean())
    deltas = np.concatenate(deltas)
    return dict(deltas=deltas, n_unslipped=unslipped, n_early=early, nslips=int(deltas.size),
                delta_s=d_s, T_yz=float(np.mean(Tyz)) if Tyz else float("nan"),
                T_x=float(np.mean(Tx)) if Tx else float("nan"), V=V, T=prm["T"],
                mode="window", cpu_s=loop_time(run), nwin=int(prm["nwin"]),
                steps=int(prm["nsteps"]) * int(prm["nwin"]), ntip=int(prm["ntip"]))


def analyse_cycles_run(run, p, skip_periods=1.5):
    """Steady sliding from the well's centre: the slip loads of all slips (each slip n of a
    tip: crossing of a/2 + n a, with the anchor taken relative to well n) and the time-averaged
    spring force over whole periods after skip_periods periods of anchor travel, per tip
    (mean and standard error over the tips) and from force.1.dat (mean over tips)."""
    prm = read_params(run)
    K, a, V, dt = prm["K"], prm["a"], prm["V"], prm["dt"]
    steps, X = read_dump(os.path.join(run, "x.1.dump"))
    X = X - X[0][None, :]
    travel = (steps - steps[0]) * dt * V
    nmax = int(travel[-1] / a) + 2
    th = np.array([(0.5 + n) * a * np.ones(X.shape[1]) for n in range(nmax)])
    cross = first_crossings(steps, X, th)
    deltas = []
    for n in range(nmax):
        ok = np.isfinite(cross[n])
        tau = (cross[n][ok] - steps[0]) * dt
        deltas.append(K * (p["X_c"] - (V * tau - n * a)))
    # slips that followed the previous one within a/4 of anchor travel: multiple slips
    dX = np.diff(cross, axis=0) * dt * V
    multi = int(np.sum(dX[np.isfinite(dX)] < 0.25 * a))
    # time average over whole periods of anchor travel
    x_lo = skip_periods * a
    nper = int((travel[-1] - x_lo) / a)
    sel = (travel >= x_lo) & (travel < x_lo + nper * a)
    Fi = K * (travel[sel][:, None] - X[sel])
    per_tip = Fi.mean(axis=0)
    fo = np.loadtxt(os.path.join(run, "force.1.dat"))
    tr = fo[:, 2]
    s2 = (tr >= x_lo) & (tr < x_lo + nper * a)
    tt = np.loadtxt(os.path.join(run, "temp.1.dat"))
    return dict(deltas=np.concatenate(deltas), nslips=int(sum(d.size for d in deltas)),
                slips_per_tip=[int(np.isfinite(cross[n]).sum()) for n in range(nmax)],
                multi_slips=multi, mean_force=float(per_tip.mean()),
                mean_force_err=float(per_tip.std(ddof=1) / math.sqrt(per_tip.size)),
                mean_force_file=float(fo[s2, 3].mean()), periods=nper, V=V, T=prm["T"],
                T_yz=float(tt[:, 1].mean()), T_x=float(tt[:, 2].mean()), mode="cycles",
                cpu_s=loop_time(run), steps=int(prm["nsteps"]), ntip=int(prm["ntip"]))


# --------------------------------------------------------------------------- theory

def theory_at(V, T, p, p1d):
    """Theory numbers at V, T (forces in pN)."""
    kT = KB * T
    d_ex = p["F_c"] - tp.sdg_force_numeric(V, kT, p)
    g = tp.well_geometry_numeric(np.array([d_ex]), p)
    u = float(g["dE"][0] / kT)
    lam_plus = math.sqrt(p["gamma"] ** 2 / 4 + g["omega_b"][0] ** 2) - p["gamma"] / 2
    # the bound of tribo_sph's tests (kramers_bound): a relative rate error up to 1/u shifts
    # <delta> by (2/3) delta/u^2, and the anchor travels K V 5/lambda_+ while the tip goes on
    # from the saddle to x = a/2 where the slip is counted
    sysb = 2.0 / 3.0 * d_ex / u ** 2 + p["K"] * V * 5.0 / lam_plus
    return dict(F_exact=p["F_c"] - d_ex, delay=fold_delay(V, p),
                F_exact_1d=tp.sdg_force_numeric(V, kT, p1d),
                F_sdg=tp.sdg_force(V, kT, p, kind="sdg"),
                F_leading=tp.sdg_force(V, kT, p, kind="leading"),
                F_mean_time=tp.mean_friction_force_numeric(V, kT, p),
                std=tp.slip_distribution_numeric(V, kT, p)["std"], u=u, sys_bound=sysb)


def numpy_reference(V, T, p1d, dt, n_walkers=1000, seed=0):
    """The 1-D Langevin reference on the same potential, the same splitting as LAMMPS
    (velocity Verlet + exact OU step) and time step (window mode)."""
    r = tp.simulate_pt_langevin_numeric(V, KB * T, p1d, n_walkers=n_walkers, dt=dt,
                                        scheme="vvo", seed=seed)
    return dict(F=r["slip_force"], err=r["slip_force_err"], steps=r["steps"])


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


# --------------------------------------------------------------------------- commands
