"""Friction, heat and the energy budget of a run of examples/friction-contact/in.friction-contact;
its command line is analyze_contact.py beside the example:

    analyze_contact.py RUNDIR [RUNDIR ...] [--json FILE] [--figures DIR]

For each run directory (contact.dat, temps.dat, log.lammps) it prints and returns:
- mu: the mean friction coefficient, mean drive force over the load, over whole stick-slip
  cycles (from the first slip to the last), with the standard error of the mean over the
  cycles; with fewer than 3 slips, over the second half of the slide in 4 parts;
- the stick-slip signature: number of slips, their mean advance in a_CG, and the asymmetry of
  the drive force (time of rise over time of drop: a sawtooth has rise >> drop);
- heat against work: the friction heat booked (the interface's springs and dashpot) against
  the frictional work, the integral of the interface force along the slider's path;
- the energy budget: drive work + work of the load = kinetic + drive-spring + internal energy
  (which holds the heat), its relative error;
- the layer temperature rises, the hottest layer (from the mean over the last third of the
  slide, not the last step's phase), and the slider's share of the heat (m C_p dT of its
  layers over all layers');
- the second law: the pair-steps that booked negative heat (0 with the heat rule
  'dissipation');
- the static friction: the first peak of the drive force over the load, and its closed form
  (static_friction: the quasi-static Prandtl-Tomlinson fold of one rigid column over the
  substrate's square lattice at constant load, from the interface's springs evaluated here,
  independently of the plugin); the friction split into the springs' force and the dashpot's
  (dashpot_share), and the bound c_t n V / L of the dashpot's share (uniform sliding).
With --figures DIR (the runs of run-contact-study) it also draws mu against V and against the
load, the stick-slip of the slowest run and its layer temperatures, and prints the table.
"""
import numpy as np

A_CG = 0.855    # um
COLUMNS = ["dist", "xs", "zs", "fintx", "fintz", "muint", "fdrive", "wdrive", "edrive", "qfri",
           "eint", "kslider", "wload", "espring", "nneg"]
LAYERS = ["L1", "L2", "L3", "L4", "L5"]


def read_ave(path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    return np.array([[float(v) for v in r[1:]] for r in rows])


def load_value(log):
    for line in open(log):
        if line.startswith("friction-contact: load"):
            return float(line.split()[2])
    raise ValueError(f"{log}: no 'friction-contact: load' line")


def velocity(log):
    for line in open(log):
        w = line.split()
        if line.startswith("friction-contact:") and "at" in w and " m/s, k_z" in line:
            return float(w[w.index("at") + 1])
    raise ValueError(f"{log}: no 'friction-contact: ... at V m/s' line")


def scene_parameters(log):
    """what the scene prints of its contact: the springs, the load and drive per column, the
    dashpot's viscous drag at V; and where the slider started (hollow or top, from the
    displacement the log shows)"""
    start = "top"
    for line in open(log):
        if line.startswith("friction-contact: contact"):
            w = line.split()
            p = {w[k]: w[k + 1] for k in range(2, len(w) - 1, 2)}
            p = {k: (v if k == "form" else float(v)) for k, v in p.items()}
            p["start"] = start
            return p
        if line.startswith("displace_atoms slider move 0.5 0.5"):
            start = "hollow"
    raise ValueError(f"{log}: no 'friction-contact: contact' line")


def column_force(x, z, p, y=None):
    """force (Fx, Fz) of the interface springs on one L4 particle at (x, y, z) above an L3
    square lattice of spacing a with particles at (i a, j a, 0); y defaults to the hollow row
    a/2.  Conservative form: minus the central-difference gradient of
    U = sum 1/2 (r0 - r)^2 sum_a k_a d_a^2 / r^2; paper form: eq. (6), k_a (r0 - r) d_a / r."""
    a, r0 = p["a"], p["r0"]
    k = np.array([p["kx"], p["ky"], p["kz"]])
    y = 0.5 * a if y is None else y
    i0, j0 = int(np.floor(x / a)), int(np.floor(y / a))
    sites = [(i * a, j * a) for i in range(i0 - 2, i0 + 4) for j in range(j0 - 2, j0 + 4)]

    def U(x, z):
        tot = 0.0
        for sx, sy in sites:
            d = np.array([x - sx, y - sy, z])
            r = np.sqrt(d @ d)
            if r < r0:
                tot += 0.5 * (r0 - r) ** 2 * (k @ (d * d)) / (r * r)
        return tot

    if p["form"] == "conservative":
        h = 1e-7 * a
        return (-(U(x + h, z) - U(x - h, z)) / (2 * h), -(U(x, z + h) - U(x, z - h)) / (2 * h))
    f = np.zeros(3)
    for sx, sy in sites:
        d = np.array([x - sx, y - sy, z])
        r = np.sqrt(d @ d)
        if r < r0:
            f += k * (r0 - r) * d / r
    return f[0], f[2]


def static_friction(p, npoints=400):
    """The quasi-static static friction coefficient of the rigid commensurate slider: along
    the hollow row from the hollow x = a/2, the height z(x) at which the springs carry the
    load per column, the resisting force G(x) = -Fx(x, z(x)); the drive (kd per column) loses
    the slider where dG/dx falls to kd (the Prandtl-Tomlinson fold), or at the peak of G
    where the slope stays above kd up to it (a kink, as on this lattice).  Returns G there
    over the load per column."""
    from scipy.optimize import brentq
    a, r0, fcol, kd = p["a"], p["r0"], p["fcol"], p["kd"]

    def zeq(x):
        return brentq(lambda z: column_force(x, z, p)[1] - fcol, 0.2 * a, 0.99999 * r0)

    from scipy.optimize import minimize_scalar

    def G(x):
        return -column_force(x, zeq(x), p)[0]

    xs = 0.5 * a + np.linspace(0.0, 0.5 * a, npoints)
    g = np.array([G(x) for x in xs])
    dg = np.gradient(g, xs)
    k = int(np.argmax(g))
    if np.all(dg[:k] > kd):
        # the slope stays above kd up to the peak: the drive loses the slider there (at this
        # lattice the peak is a kink, where the far neighbours leave the range)
        lo, hi = xs[max(k - 1, 0)], xs[min(k + 1, len(xs) - 1)]
        best = minimize_scalar(lambda x: -G(x), bounds=(lo, hi), method="bounded",
                               options={"xatol": 1e-9 * a})
        return float(-best.fun / fcol)
    # a smooth fold: where the slope falls to kd
    fold = int(np.nonzero(dg < kd)[0][0])
    h = 1e-7 * a
    xf = brentq(lambda x: (G(x + h) - G(x - h)) / (2 * h) - kd, xs[fold - 1], xs[fold])
    return float(G(xf) / fcol)


def dashpot_share(c, p, window, load, ncol, every=10):
    """The time-averaged friction split into its two forces, for the rigid commensurate slab
    (quick 1): the springs' part, from column_force at the slider's position (the hollow plus
    its displacement, at the settled height plus its rise), and the rest of the interface
    force, the dashpot's.  Returns (mu_springs, mu_dashpot) over the window, every N-th step."""
    from scipy.optimize import brentq
    a, r0 = p["a"], p["r0"]
    z0 = brentq(lambda z: column_force(0.5 * a, z, p)[1] - p["fcol"], 0.2 * a, 0.99999 * r0)
    idx = np.arange(window.start, window.stop, every)
    fs = np.array([ncol * column_force(0.5 * a + c["xs"][i], z0 + c["zs"][i], p)[0] for i in idx])
    mu_springs = float(-fs.mean() / load)
    mu_int = float(-c["fintx"][idx].mean() / load)
    return mu_springs, mu_int - mu_springs


def slips(xs, fdrive):
    """(start, end) of each slip: the drive force drops by more than 30 % of its range while
    the slider advances by more than 0.3 a_CG (the ringing after a slip is not one)"""
    span = fdrive.max() - fdrive.min()
    if span <= 0:
        return []
    out, i, n = [], 1, len(fdrive)
    while i < n:
        if fdrive[i] < fdrive[i - 1]:
            j = i
            while j + 1 < n and fdrive[j + 1] < fdrive[j]:
                j += 1
            if fdrive[i - 1] - fdrive[j] > 0.3 * span and xs[j] - xs[i - 1] > 0.3 * A_CG:
                out.append((i - 1, j))
            i = j + 1
        else:
            i += 1
    return out


def counts_of(log):
    """the number of particles in each layer, from the log's group lines"""
    counts = {}
    for line in open(log):
        w = line.split()
        if len(w) == 5 and w[1:4] == ["atoms", "in", "group"] and w[4] in LAYERS:
            counts[w[4]] = int(w[0])
    return counts


def analyze(rundir):
    d = read_ave(f"{rundir}/contact.dat")
    c = {name: d[:, k] for k, name in enumerate(COLUMNS)}
    load = load_value(f"{rundir}/log.lammps")
    temps = read_ave(f"{rundir}/temps.dat")
    ss = slips(c["xs"], c["fdrive"])
    mu = c["fdrive"] / load
    if len(ss) >= 3:
        # whole cycles: from the top of one slip's force to the top of the next
        starts = [s for s, _ in ss]
        cycles = [mu[a:b].mean() for a, b in zip(starts[:-1], starts[1:])]
        window = slice(starts[0], starts[-1])
        rises = [starts[k + 1] - ss[k][1] for k in range(len(ss) - 1)]
        drops = [e - s for s, e in ss[:-1]]
        asym = float(np.mean(rises) / max(np.mean(drops), 1))
        advance = float(np.mean([c["xs"][e] - c["xs"][s] for s, e in ss]) / A_CG)
    else:
        half = len(mu) // 2
        window = slice(half, len(mu))
        cycles = [seg.mean() for seg in np.array_split(mu[window], 4)]
        asym, advance = None, None
        if ss:
            advance = float(np.mean([c["xs"][e] - c["xs"][s] for s, e in ss]) / A_CG)
    mean = float(np.mean(cycles))
    sem = float(np.std(cycles, ddof=1) / np.sqrt(len(cycles))) if len(cycles) > 1 else float("nan")

    # frictional work: the interface force (on L4) against the slider's path, trapezoidal
    dx = np.diff(c["xs"])
    dz = np.diff(c["zs"])
    wfric = -float(np.sum(0.5 * (c["fintx"][1:] + c["fintx"][:-1]) * dx
                          + 0.5 * (c["fintz"][1:] + c["fintz"][:-1]) * dz))
    heat = float(c["qfri"][-1] - c["qfri"][0])
    # what the interface's springs stored (0 for the paper's, which have no potential)
    stored_springs = float(c["espring"][-1] - c["espring"][0])
    work_in = float(c["wdrive"][-1] - c["wdrive"][0] + c["wload"][-1] - c["wload"][0])
    stored = float(c["kslider"][-1] - c["kslider"][0] + c["edrive"][-1] - c["edrive"][0]
                   + c["eint"][-1] - c["eint"][0] + c["espring"][-1] - c["espring"][0])
    rise = temps[-1, 1:6] - temps[0, 1:6]
    late = temps[2 * len(temps) // 3:, 1:6].mean(axis=0) - temps[0, 1:6]
    params = scene_parameters(f"{rundir}/log.lammps")
    first = ss[0][0] if ss else len(mu)
    ncol = counts_of(f"{rundir}/log.lammps").get("L4", 0)
    mu_spr, mu_dash = ((dashpot_share(c, params, window, load, ncol))
                       if params["start"] == "hollow" else (float("nan"), float("nan")))
    # where the heat went: m C_p dT per layer (C_p of iron at 300 K, potentials/Fe.thermal)
    counts = counts_of(f"{rundir}/log.lammps")
    layer_heat = {n: 5.01 * 450.2 * counts.get(n, 0) * float(r) for n, r in zip(LAYERS, rise)}
    total = sum(layer_heat.values())
    return {
        "run": rundir,
        "V": velocity(f"{rundir}/log.lammps"),
        "load_nN": load,
        "slide_um": float(c["dist"][-1]),
        "mu": mean,
        "mu_sem": sem,
        "ncycles": len(cycles),
        "nslips": len(ss),
        "slip_advance_aCG": advance,
        "rise_over_drop": asym,
        "friction_heat_fJ": heat,
        "frictional_work_fJ": wfric,
        "heat_over_work": (heat + stored_springs) / wfric if wfric != 0 else float("nan"),
        "budget_in_fJ": work_in,
        "budget_stored_fJ": stored,
        "budget_rel_error": abs(stored - work_in) / abs(work_in) if work_in else float("nan"),
        "layer_rise_K": dict(zip(LAYERS, [float(r) for r in rise])),
        "hottest": LAYERS[int(np.argmax(late))],
        "layer_rise_late_K": dict(zip(LAYERS, [float(r) for r in late])),
        "negative_heat_pair_steps": float(c["nneg"][-1]),
        "heat_never_falls": bool(np.all(np.diff(c["qfri"]) >= 0.0)),
        "mu_first_peak": float(mu[:first + 1].max()),
        "mu_static_closed": (static_friction(params) if params["start"] == "hollow"
                             else float("nan")),
        "mu_viscous_bound": params["visc"] / load,
        "form": params["form"],
        "mu_springs": mu_spr,
        "mu_dashpot": mu_dash,
        "heat_in_slider": (layer_heat["L4"] + layer_heat["L5"]) / total if total else float("nan"),
        "window": [int(window.start), int(window.stop)],
    }


def figures(results, figdir):
    """mu against V, against the load and against the temperature; mu(x) of the slowest run
    (the stick-slip signature); the layer temperatures over the slide of the slowest run"""
    import os

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(figdir, exist_ok=True)
    base_load = min(r["load_nN"] for r in results)
    temps0 = {r["run"]: read_ave(f"{r['run']}/temps.dat")[0, 1] for r in results}
    # the velocity sweep: the runs at the lowest load and the common start temperature
    t300 = min(temps0.values(), key=lambda t: abs(t - 300.0))
    # (by name, where the runs of run-contact-study are named: V*, zeta*, P*, T*)
    def named(r, prefix):
        return os.path.basename(r["run"].rstrip("/")).startswith(prefix)

    plain = [r for r in results if not any(named(r, p) for p in ("zeta", "paper", "conservative",
                                                                  "static"))]
    sweep = sorted(((r["V"], r) for r in plain
                    if r["load_nN"] == base_load and temps0[r["run"]] == t300), key=lambda p: p[0])
    def mu_plot(points, xlabel, title, name):
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.errorbar([x for x, _ in points], [r["mu"] for _, r in points],
                    yerr=[r["mu_sem"] for _, r in points], marker="o", capsize=3)
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("mu (mean drive force / load)")
        ax.set_title(title)
        fig.tight_layout()
        fig.savefig(f"{figdir}/{name}", dpi=120)
        plt.close(fig)

    if sweep:
        mu_plot(sweep, "sliding speed V (m/s)", "friction-contact: mu against V (0.1 MPa)",
                "contact_mu_velocity.png")
    vload = max((r["V"] for r in plain if r["load_nN"] > base_load), default=None)
    loads = sorted(((r["load_nN"], r) for r in plain
                    if r["V"] == vload and temps0[r["run"]] == t300), key=lambda p: p[0])
    if len(loads) > 1:
        mu_plot(loads, "load (nN)", f"friction-contact: mu against the load ({vload:g} m/s)",
                "contact_mu_load.png")
    # the dashpot: the runs named zeta* plus the base run at their speed and load
    zetas = []
    for r in results:
        name = os.path.basename(r["run"].rstrip("/"))
        if name.startswith("zeta"):
            zetas.append((float(name[4:]), r))
    if zetas:
        base = [r for _, r in sweep if r["V"] == zetas[0][1]["V"]]
        zetas += [(0.1, b) for b in base[:1]]
        zetas.sort(key=lambda p: p[0])
        fig, ax = plt.subplots(figsize=(5, 3.5))
        z = [p[0] for p in zetas]
        ax.errorbar(z, [r["mu"] for _, r in zetas], yerr=[r["mu_sem"] for _, r in zetas],
                    marker="o", capsize=3, label="mu (drive force / load)")
        ax.plot(z, [r["mu_springs"] for _, r in zetas], "s--", label="springs' force")
        ax.plot(z, [r["mu_dashpot"] for _, r in zetas], "^--", label="dashpot's force")
        ax.set_xscale("log")
        ax.set_xlabel("dashpot zeta (fraction of one column's critical damping)")
        ax.set_ylabel("mu")
        ax.set_title(f"friction-contact: the limit of a small dashpot ({zetas[0][1]['V']:g} m/s)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{figdir}/contact_mu_dashpot.png", dpi=120)
        plt.close(fig)
    if sweep:
        slow = sweep[0][1]["run"]
        d = read_ave(f"{slow}/contact.dat")
        load = load_value(f"{slow}/log.lammps")
        fig, ax = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
        ax[0].plot(d[:, 0] / A_CG, d[:, 6] / load, lw=0.8, label="drive force / load")
        ax[0].plot(d[:, 0] / A_CG, d[:, 5], lw=0.5, alpha=0.6, label="-F_x/F_z of the interface")
        ax[0].set_ylabel("mu")
        ax[0].legend(fontsize=7)
        ax[1].plot(d[:, 0] / A_CG, d[:, 1] / A_CG, lw=0.8)
        ax[1].set_ylabel("slider x (a_CG)")
        ax[1].set_xlabel("anchor travel (a_CG)")
        ax[0].set_title(f"stick-slip at {sweep[0][0]:g} m/s")
        fig.tight_layout()
        fig.savefig(f"{figdir}/contact_stick_slip.png", dpi=120)
        plt.close(fig)
        t = read_ave(f"{slow}/temps.dat")
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for k, name in enumerate(LAYERS):
            ax.plot(t[:, 0] / A_CG, t[:, 1 + k] - t[0, 1 + k], label=name)
        ax.set_xlabel("anchor travel (a_CG)")
        ax.set_ylabel("temperature rise (K)")
        ax.legend(fontsize=7)
        ax.set_title(f"layer temperatures at {sweep[0][0]:g} m/s")
        fig.tight_layout()
        fig.savefig(f"{figdir}/contact_layers.png", dpi=120)
        plt.close(fig)


def table(results):
    """the markdown table of doc/results.md"""
    import os
    rows = ["| run | V (m/s) | load (nN) | mu | dashpot's share | slips | advance per slip (a_CG) | rise/drop | heat / frictional work | budget error | L4 rise (K) | L3 rise (K) | slider's heat share |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        name = os.path.basename(r["run"].rstrip("/"))
        v = f"{r['V']:g}"
        adv = "-" if r["slip_advance_aCG"] is None else f"{r['slip_advance_aCG']:.2f}"
        asy = "-" if r["rise_over_drop"] is None else f"{r['rise_over_drop']:.2f}"
        rows.append(f"| {name} | {v} | {r['load_nN']:.0f} | {r['mu']:.3f} +- {r['mu_sem']:.3f} | "
                    f"{r['mu_dashpot']:.3f} | {r['nslips']} | {adv} | {asy} | {r['heat_over_work']:.4f} | "
                    f"{r['budget_rel_error']:.1e} | {r['layer_rise_K']['L4']:.4f} | "
                    f"{r['layer_rise_K']['L3']:.4f} | {r['heat_in_slider']:.2f} |")
    return "\n".join(rows)


def compare_modes(rigid, sph):
    """The rigid bodies' error: the run of mode rigid against the same scene with SPH solids
    (mode sph).  mu(x) = drive force / load on the anchor's travel, interpolated onto the SPH
    run's points; returns the rms and the largest difference, the mean mu of each, the friction
    heat and the L4 and L3 rises of each."""
    a, b = read_ave(f"{rigid}/contact.dat"), read_ave(f"{sph}/contact.dat")
    la, lb = load_value(f"{rigid}/log.lammps"), load_value(f"{sph}/log.lammps")
    x = b[:, 0]
    mua = np.interp(x, a[:, 0], a[:, 6] / la)
    mub = b[:, 6] / lb
    ta, tb = read_ave(f"{rigid}/temps.dat"), read_ave(f"{sph}/temps.dat")
    ra, rb = ta[-1, 1:6] - ta[0, 1:6], tb[-1, 1:6] - tb[0, 1:6]
    qa, qb = a[-1, 9] - a[0, 9], b[-1, 9] - b[0, 9]
    return {
        "rms_mu": float(np.sqrt(np.mean((mua - mub) ** 2))),
        "max_mu": float(np.max(np.abs(mua - mub))),
        "mean_mu_rigid": float(mua.mean()), "mean_mu_sph": float(mub.mean()),
        "heat_rigid_fJ": float(qa), "heat_sph_fJ": float(qb),
        "L4_rise_rigid_K": float(ra[3]), "L4_rise_sph_K": float(rb[3]),
        "L3_rise_rigid_K": float(ra[2]), "L3_rise_sph_K": float(rb[2]),
        "x": x, "mu_rigid": mua, "mu_sph": mub,
    }
