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
- the layer temperature rises, the hottest layer, and the slider's share of the heat
  (m C_p dT of its layers over all layers').
With --figures DIR (the runs of run-contact-study) it also draws mu against V and against the
load, the stick-slip of the slowest run and its layer temperatures, and prints the table.
"""
import numpy as np

A_CG = 0.855    # um
COLUMNS = ["dist", "xs", "zs", "fintx", "fintz", "muint", "fdrive", "wdrive", "edrive", "qfri",
           "eint", "kslider", "wload"]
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
    work_in = float(c["wdrive"][-1] - c["wdrive"][0] + c["wload"][-1] - c["wload"][0])
    stored = float(c["kslider"][-1] - c["kslider"][0] + c["edrive"][-1] - c["edrive"][0]
                   + c["eint"][-1] - c["eint"][0])
    rise = temps[-1, 1:6] - temps[0, 1:6]
    # where the heat went: m C_p dT per layer (C_p of iron at 300 K, potentials/Fe.thermal)
    counts = {}
    for line in open(f"{rundir}/log.lammps"):
        w = line.split()
        if len(w) == 5 and w[1:4] == ["atoms", "in", "group"] and w[4] in LAYERS:
            counts[w[4]] = int(w[0])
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
        "heat_over_work": heat / wfric if wfric != 0 else float("nan"),
        "budget_in_fJ": work_in,
        "budget_stored_fJ": stored,
        "budget_rel_error": abs(stored - work_in) / abs(work_in) if work_in else float("nan"),
        "layer_rise_K": dict(zip(LAYERS, [float(r) for r in rise])),
        "hottest": LAYERS[int(np.argmax(rise))],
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
    by = {os.path.basename(r["run"].rstrip("/")): r for r in results}
    base_load = min(r["load_nN"] for r in results)
    temps0 = {r["run"]: read_ave(f"{r['run']}/temps.dat")[0, 1] for r in results}
    # the velocity sweep: the runs at the lowest load and the common start temperature
    t300 = min(temps0.values(), key=lambda t: abs(t - 300.0))
    sweep = sorted(((r["V"], r) for r in results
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
    vload = max((r["V"] for r in results if r["load_nN"] > base_load), default=None)
    loads = sorted(((r["load_nN"], r) for r in results
                    if r["V"] == vload and temps0[r["run"]] == t300), key=lambda p: p[0])
    if len(loads) > 1:
        mu_plot(loads, "load (nN)", f"friction-contact: mu against the load ({vload:g} m/s)",
                "contact_mu_load.png")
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
    rows = ["| run | V (m/s) | load (nN) | mu | slips | advance per slip (a_CG) | rise/drop | heat / frictional work | budget error | L4 rise (K) | L3 rise (K) | slider's heat share |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        name = os.path.basename(r["run"].rstrip("/"))
        v = f"{r['V']:g}"
        adv = "-" if r["slip_advance_aCG"] is None else f"{r['slip_advance_aCG']:.2f}"
        asy = "-" if r["rise_over_drop"] is None else f"{r['rise_over_drop']:.2f}"
        rows.append(f"| {name} | {v} | {r['load_nN']:.0f} | {r['mu']:.3f} +- {r['mu_sem']:.3f} | "
                    f"{r['nslips']} | {adv} | {asy} | {r['heat_over_work']:.4f} | "
                    f"{r['budget_rel_error']:.1e} | {r['layer_rise_K']['L4']:.4f} | "
                    f"{r['layer_rise_K']['L3']:.4f} | {r['heat_in_slider']:.2f} |")
    return "\n".join(rows)
