"""The figures (PNG, matplotlib with the Agg backend): Figs. 2-6 of the paper and the
stick-slip figure."""

import numpy as np

from .constants import A_CG, LAYERS, REGIONS
from .fits import exponential, paper_tanh, sigmoid, tanh_form
from .load import run_time
from .stats import find_stick_slip_peaks, orientation, steady_mask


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
