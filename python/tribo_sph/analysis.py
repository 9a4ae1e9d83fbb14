"""The numbers of one run (analyze_run) and of a study laid out by run-study
(analyze_study: numbers, comparison with the paper, figures, results.json, results.md), and of
one run directory (analyze_single)."""

import json
import math
import os

import numpy as np

from .constants import (A_CG, L4_PARTICLES, LAYERS, PAPER, PAPER_L4_HEAT_FJ, PAPER_WORK_FJ,
                        PARTICLE_HEAT_CAPACITY, SIGN_NOTE, SLIDE, TEMP_COLUMNS)
from .figures import (fig_layers, fig_mu_cases, fig_mu_temperature, fig_mu_velocity,
                      fig_regions, fig_stick_slip)
from .fits import (exponential, fit_exponential, fit_sigmoid, fit_tanh, paper_tanh, sigmoid,
                   tanh_form)
from .load import RUN_NAME, load_run, read_walltimes, run_sort_key, run_time
from .stats import layer_rises, orientation, peak_spacing, plateau, steady_mask, steady_stats
from .tables import markdown_tables, print_run_summary, print_study_summary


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
