#!/usr/bin/python3
"""Thermally activated Prandtl-Tomlinson friction of a tip in a substrate channel
(bench/thermal-pt/in.thermal-pt) against Sang, Dube and Grant, PRL 87, 174301 (2001).

    thermal_pt_study.py theory                   the landscape's numbers (F_c, lambda, c, V_c)
    thermal_pt_study.py vars V T [nwin]          the -var arguments of a window run (V in m/s)
    thermal_pt_study.py analyse RUNROOT [--no-reference]
                                                 all runs under RUNROOT (one directory each),
                                                 the numpy 1-D Langevin reference, the fit;
                                                 writes doc/results/thermal_pt.dat and .png

The landscape is computed (tribo_sph.thermal_pt_scene) from the channel's geometry and the springs' potential
U = 1/2 kc (r0 - r)^2 (r < r0), independently of the plugin: U(x) on the axis (four rows at
rho, rings of four atoms at x = (j + 1/2) a, x from the midpoint between two rings) and its
derivatives in closed form, and the transverse stiffness U_yy = U_zz on the axis (the y-z
Hessian is diagonal there by the mirror symmetries; its square root of the determinant is
U_yy), for Langer's multidimensional prefactor.  tribo_sph.thermal_pt then gives F_c, x_c,
lambda = 4/(3 sqrt(b)) with b = -U'''(x_c)/2 (checked against a fit of the barrier
dE = lambda (F_c - F)^(3/2) near the fold), the Kramers rates and the slip distribution.

Units inside: LAMMPS nano (nm, ns, attogram, zJ = 1e-21 J, pN, K); the tables give forces in
nN, speeds in m/s (= nm/ns), energies in eV.

The measured friction is SDG's F: the load force at the slip, F = F_c - K (X_c - X_slip) =
K (X_slip - x_c), X_slip the anchor position relative to the well when the tip crosses the top
of U (x = a/2, past the saddle, committed) (tribo_sph.thermal_pt, module doc).  The cycles run
also gives the time-averaged spring force, against tribo_sph.thermal_pt's free-energy form.
"""

import glob
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.abspath(os.path.join(HERE, "..", ".."))
try:
    from tribo_sph import thermal_pt as tp
    from tribo_sph.thermal_pt_scene import (
        DEFAULT, KB, PN_PER_NN, U_FIT, ZJ_PER_EV, analyse_cycles_run, analyse_window_run,
        cpu_model, fold_delay, lammps_vars, landscape_checks, model, numpy_reference,
        read_params, theory_at, window_plan)
except ImportError as e:
    raise SystemExit("thermal_pt_study.py: %s; source build/env.sh (it puts the repository's "
                     "python/ on PYTHONPATH)" % e)


def cmd_theory():
    p = model()
    c = landscape_checks(p)
    q = p["model"]
    print("channel: a %.3f nm, rho %.3f nm, r0 %.5f nm, kc %.1f zJ/nm^2 (%.2f eV/A^2), "
          "K %.1f zJ/nm^2 (%.2f N/m), m %.4g ag (%.0f g/mol), gamma %.3g/ns, dt %.3g ns"
          % (q["a"], q["rho"], q["r0"], q["kc"], q["kc"] / ZJ_PER_EV * 0.01, q["K"],
             q["K"] * 1e-3, q["mass"], q["mass"] / 1.66053907e-6, q["gamma"], q["dt"]))
    print("barrier at zero load %.3f eV; F_c %.4f nN at x_c %.4f nm (X_c %.4f nm); eta %.3f; "
          "F_1c %.4f nN; T = 0 mean force %.4f nN"
          % ((p["U"](np.array([q["a"] / 2]))[0] - p["U"](np.array([0.0]))[0]) / ZJ_PER_EV,
             p["F_c"] / PN_PER_NN, p["x_c"], p["X_c"], p["eta"], p["F_1c"] / PN_PER_NN,
             p["F_mean0"] / PN_PER_NN))
    print("lambda 4/(3 sqrt b) %.6g, fit 1e-4..1e-2 F_c %.6g (exponent %.5f), fit 1e-2..0.25 F_c "
          "%.6g (exponent %.4f)  [zJ/pN^1.5]" % (c["lam"], c["lam_fit"], c["exponent"],
                                                c["lam_wide"], c["exponent_wide"]))
    print("curvature jumps of U at |x| = %s nm (the fold at %.4f nm)" % (
        ", ".join("%.4f" % k for k in c["kinks"]), p["x_c"]))
    print("3-D Hessian at the fold: Hxx %.6g (U'' %.6g), Hyy %.6g Hzz %.6g (U_yy %.6g), "
          "Hxy %.2g" % (c["Hxx"], c["d2U"], c["Hyy"], c["Hzz"], c["Uyy"], c["Hxy"]))
    p1d = model(transverse=False)
    for T in (300.0, 1.0):
        kT = KB * T
        cc = (kT / p["lam"]) ** (2.0 / 3.0)
        print("T %g K: c = (kT/lambda)^(2/3) = %.5f nN, V_c %.4g m/s" % (
            T, cc / PN_PER_NN, tp.sdg_vc(kT, p)))
        for V in (0.01, 0.1, 1.0, 3.0):
            th = theory_at(V, T, p, p1d)
            w = window_plan(V, T, p)
            print("  V %6.3g m/s: F exact %.4f (1-D %.4f) sdg %.4f leading %.4f nN, std %.4f, "
                  "u* %.2f, bound %.4f; time average %.4f nN; window %.3f..%.3f nN, %d steps"
                  % (V, th["F_exact"] / PN_PER_NN, th["F_exact_1d"] / PN_PER_NN,
                     th["F_sdg"] / PN_PER_NN, th["F_leading"] / PN_PER_NN,
                     th["std"] / PN_PER_NN, th["u"], th["sys_bound"] / PN_PER_NN,
                     th["F_mean_time"] / PN_PER_NN, w["delta_s"] / PN_PER_NN,
                     w["delta_e"] / PN_PER_NN, w["nsteps"]))


def cmd_analyse(root, reference=True):
    p = model()
    p1d = model(transverse=False)
    runs = sorted(d for d in glob.glob(os.path.join(root, "*")) if
                  os.path.isfile(os.path.join(d, "params.txt")))
    rows = []
    cache_fn = os.path.join(root, "reference.json")
    cache = json.load(open(cache_fn)) if os.path.isfile(cache_fn) else {}
    for run in runs:
        prm = read_params(run)
        r = (analyse_cycles_run(run, p) if prm["mode"] == "cycles"
             else analyse_window_run(run, p))
        F = p["F_c"] - r["deltas"]
        r["F"] = float(F.mean())
        r["F_err"] = float(F.std(ddof=1) / math.sqrt(F.size))
        r["F_std"] = float(F.std(ddof=1))
        r.update(theory_at(r["V"], r["T"], p, p1d))
        r["run"] = os.path.basename(run)
        key = "%s_%g_%g" % (r["mode"], r["V"], r["T"])
        if reference and r["mode"] == "window":
            if key not in cache:
                print("numpy reference V %g T %g ..." % (r["V"], r["T"]), flush=True)
                cache[key] = numpy_reference(r["V"], r["T"], p1d, prm["dt"],
                                             seed=int(1e4 * r["V"]) % 1000 + 7)
                json.dump(cache, open(cache_fn, "w"), indent=1)
            r["ref"] = cache[key]
        del r["deltas"]
        rows.append(r)
    rows.sort(key=lambda r: (r["mode"] != "window", -r["T"], r["V"]))
    dtcheck = []
    if reference:
        # the time step's bias: the numpy reference at dt and dt/2 (2000 walkers each)
        dt = DEFAULT["dt"]
        for V in (0.1, 1.0):
            key = "dt_%g" % V
            if key not in cache:
                print("numpy dt check V %g ..." % V, flush=True)
                cache[key] = [numpy_reference(V, 300.0, p1d, h, n_walkers=2000, seed=31 + i)
                              for i, h in enumerate((dt, 0.5 * dt))]
                json.dump(cache, open(cache_fn, "w"), indent=1)
            dtcheck.append((V, cache[key]))
    report(rows, p, root, dtcheck)


def report(rows, p, root, dtcheck=()):
    nN = 1.0 / PN_PER_NN
    cpu = cpu_model()
    print("CPU: %s (LAMMPS on 1 core, OMP_NUM_THREADS=1)" % cpu)
    hdr = ("mode      T     V(m/s)  slips   F(nN)    err    F_exact  F_1D   F_sdg  F_lead  "
           "numpy    err    u*   (F-Fex)/err bound  T_yz  cpu_s")
    print(hdr)
    for r in rows:
        ref = r.get("ref")
        print("%-7s %5g %9.4g %6d %8.4f %7.4f %7.4f %7.4f %7.4f %7.4f %s %5.2f %6.2f %6.4f "
              "%5.0f %6.1f" % (
                  r["mode"], r["T"], r["V"], r["nslips"], r["F"] * nN, r["F_err"] * nN,
                  r["F_exact"] * nN, r["F_exact_1d"] * nN, r["F_sdg"] * nN,
                  r["F_leading"] * nN,
                  ("%7.4f %6.4f" % (ref["F"] * nN, ref["err"] * nN)) if ref else "   -       -  ",
                  r["u"], (r["F"] - r["F_exact"]) / r["F_err"], r["sys_bound"] * nN,
                  r["T_yz"], r["cpu_s"]))
        if r["mode"] == "window" and (r["n_unslipped"] or r["n_early"]):
            print("      (%d tips did not slip in their window, %d slipped in its first 2 %%)"
                  % (r["n_unslipped"], r["n_early"]))
        if r["mode"] == "cycles":
            print("      time-averaged spring force over %d periods: %.4f +- %.4f nN (file %.4f),"
                  " theory %.4f nN (T = 0: %.4f); slips per tip by period %s; multiple slips %d"
                  % (r["periods"], r["mean_force"] * nN, r["mean_force_err"] * nN,
                     r["mean_force_file"] * nN, r["F_mean_time"] * nN, p["F_mean0"] * nN,
                     r["slips_per_tip"], r["multi_slips"]))
    for V, (r1, r2) in dtcheck:
        # a splitting error of order dt^2: the bias at dt is 4/3 of the change to dt/2
        d = r1["F"] - r2["F"]
        print("time step (numpy 1-D, 300 K, %g m/s, 2000 walkers): F(dt) - F(dt/2) = %.4f +- "
              "%.4f nN, i.e. a bias of %.4f nN at dt" % (
                  V, d * nN, math.hypot(r1["err"], r2["err"]) * nN, 4.0 / 3.0 * d * nN))
    fits = {}
    kT = KB * 300.0
    win = [r for r in rows if r["mode"] == "window" and r["T"] == 300.0]
    sel = [r for r in win if r["u"] >= U_FIT]
    out = {}
    if len(sel) >= 4:
        V = np.array([r["V"] for r in sel])
        F = np.array([r["F"] for r in sel])
        E = np.array([r["F_err"] for r in sel])
        fits["lammps"] = tp.fit_sdg(V, F, T=kT, params=p, sigma=E)
        Fth = np.array([r["F_exact"] for r in sel])
        fits["theory"] = tp.fit_sdg(V, Fth, T=kT, params=p)
        if all("ref" in r for r in sel):
            Fr = np.array([r["ref"]["F"] for r in sel])
            Er = np.array([r["ref"]["err"] for r in sel])
            fits["numpy"] = tp.fit_sdg(V, Fr, T=kT, params=p, sigma=Er)
        c_pred = (kT / p["lam"]) ** (2.0 / 3.0)
        Vc_pred = tp.sdg_vc(kT, p)
        print("fit F = F_c - c ln^(2/3)(V_c/V) over the %d speeds with u* >= %g (%.3g..%.3g m/s):"
              % (len(sel), U_FIT, V.min(), V.max()))
        print("  prediction (SDG, from the landscape): F_c %.4f nN, c %.5f nN, V_c %.4g m/s"
              % (p["F_c"] * nN, c_pred * nN, Vc_pred))
        for k in ("lammps", "numpy", "theory"):
            if k in fits:
                f = fits[k]
                print("  %-7s F_c %.4f +- %.4f nN, c %.5f +- %.5f nN (c/c_pred %.3f +- %.3f), "
                      "V_c %.3g m/s (ln V_c %.2f +- %.2f), chi2/dof %.2f/%d" % (
                          k, f["Fc"] * nN, f["Fc_err"] * nN, f["c"] * nN, f["c_err"] * nN,
                          f["c"] / c_pred, f["c_err"] / c_pred, f["Vc"], f["lnVc"],
                          f["lnVc_err"], f["chi2"], f["dof"]))
        out = dict(c_pred=c_pred, Vc_pred=Vc_pred, Fc_pred=p["F_c"])
    write_dat(rows, fits, out, p, cpu)
    figure(rows, fits, p)
    json.dump(dict(rows=rows, fits={k: {kk: vv for kk, vv in v.items()
                                        if kk not in ("cov", "residuals")}
                                    for k, v in fits.items()}, pred=out),
              open(os.path.join(root, "summary.json"), "w"), indent=1, default=float)


def write_dat(rows, fits, pred, p, cpu):
    nN = 1.0 / PN_PER_NN
    q = p["model"]
    fn = os.path.join(TOP, "doc", "results", "thermal_pt.dat")
    with open(fn, "w") as f:
        f.write("# thermally activated Prandtl-Tomlinson friction (bench/thermal-pt): a tip in a "
                "substrate channel, Langevin bath (fix tribo/damp noise), %d walkers; CPU: %s, "
                "LAMMPS on 1 core\n" % (int(rows[0]["ntip"]) if rows else 0, cpu))
        f.write("# model: a %.3g nm, rho %.3g nm, r0 %.5g nm, kc %.4g eV/A^2, K %.4g eV/A^2, "
                "m %.4g g/mol, gamma %.3g/ps, dt %.3g fs; F_c %.4f nN, lambda %.5g zJ/pN^1.5, "
                "eta %.3f\n" % (q["a"], q["rho"], q["r0"], q["kc"] / ZJ_PER_EV * 0.01,
                                q["K"] / ZJ_PER_EV * 0.01, q["mass"] / 1.66053907e-6,
                                q["gamma"] * 1e-3, q["dt"] * 1e6, p["F_c"] * nN, p["lam"],
                                p["eta"]))
        if pred:
            f.write("# SDG prediction at 300 K: F_c %.4f nN, c %.5f nN, V_c %.4g m/s\n"
                    % (pred["Fc_pred"] * nN, pred["c_pred"] * nN, pred["Vc_pred"]))
        for k, fi in fits.items():
            f.write("# fit (%s, u* >= %g): F_c %.4f +- %.4f nN, c %.5f +- %.5f nN, V_c %.4g m/s "
                    "(ln %.3f +- %.3f), chi2 %.2f dof %d\n" % (
                        k, U_FIT, fi["Fc"] * nN, fi["Fc_err"] * nN, fi["c"] * nN,
                        fi["c_err"] * nN, fi["Vc"], fi["lnVc"], fi["lnVc_err"], fi["chi2"],
                        fi["dof"]))
        f.write("# F: slip (load) force F_c - K (X_c - X_slip), mean over slips; err: standard "
                "error; F_exact: Kramers-Langer theory on the landscape (exact barrier, "
                "frequencies, transverse factor); F_1d: the same without the transverse factor; "
                "F_sdg: SDG's equation; F_leading: F_c - c ln^(2/3)(V_c/V) predicted; numpy: 1-D "
                "Langevin on the same potential, same splitting and dt (NaN: not run); u: SDG "
                "barrier at the slip / kT; bound: systematic bound of the rate theory; "
                "F_time: time-averaged spring force (cycles) and its theory; cpu_s: LAMMPS loop "
                "time\n")
        f.write("# mode T_K V_m/s slips F_nN err_nN F_exact F_1d F_sdg F_leading numpy_nN "
                "numpy_err u bound_nN F_time_nN F_time_err F_time_theory T_yz_K cpu_s\n")
        for r in rows:
            ref = r.get("ref")
            ft = (r["mean_force"] * nN, r["mean_force_err"] * nN) if r["mode"] == "cycles" \
                else (float("nan"), float("nan"))
            f.write("%s %g %.5g %d %.5f %.5f %.5f %.5f %.5f %.5f %.5f %.5f %.3f %.5f %.5f %.5f "
                    "%.5f %.1f %.1f\n" % (
                        r["mode"], r["T"], r["V"], r["nslips"], r["F"] * nN, r["F_err"] * nN,
                        r["F_exact"] * nN, r["F_exact_1d"] * nN, r["F_sdg"] * nN,
                        r["F_leading"] * nN, ref["F"] * nN if ref else float("nan"),
                        ref["err"] * nN if ref else float("nan"), r["u"], r["sys_bound"] * nN,
                        ft[0], ft[1], r["F_mean_time"] * nN, r["T_yz"], r["cpu_s"]))
    print("wrote", fn)


def figure(rows, fits, p):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    nN = 1.0 / PN_PER_NN
    fig, ax = plt.subplots(figsize=(10.5, 5.4))
    temps = sorted({r["T"] for r in rows if r["mode"] == "window"}, reverse=True)
    colors = {300.0: "C0", 150.0: "C2", 1.0: "C3"}
    for T in temps:
        ws = [r for r in rows if r["mode"] == "window" and r["T"] == T]
        V = np.array([r["V"] for r in ws])
        col = colors.get(T, "C4")
        ax.errorbar(np.log(V), [r["F"] * nN for r in ws], [r["F_err"] * nN for r in ws],
                    fmt="o", color=col, ms=5, capsize=2, label="LAMMPS, %g K" % T)
        refs = [(r["V"], r["ref"]) for r in ws if "ref" in r]
        if refs:
            ax.errorbar(np.log([v for v, _ in refs]), [x["F"] * nN for _, x in refs],
                        [x["err"] * nN for _, x in refs], fmt="s", mfc="none", color="k",
                        ms=7, capsize=2,
                        label="numpy 1-D Langevin (same U, splitting, dt)" if T == temps[0]
                        else None)
        Vg = np.geomspace(min(V.min(), 0.005), max(V.max(), 5.0), 40)
        kT = KB * T
        ax.plot(np.log(Vg), tp.sdg_force_numeric(Vg, kT, p) * nN, "-", color=col, lw=1,
                label="Kramers-Langer theory (exact landscape), %g K" % T)
        if T < 10.0:
            ax.plot(np.log(Vg), (p["F_c"] + fold_delay(Vg, p)) * nN, "--", color=col, lw=1,
                    label="T = 0: F_c + overdamped fold delay")
        if T == 300.0:
            ax.plot(np.log(Vg), tp.sdg_force(Vg, kT, p, kind="leading") * nN, "--", color="0.4",
                    lw=1, label="SDG predicted: F_c - c ln^(2/3)(V_c/V)")
            if "lammps" in fits:
                f = fits["lammps"]
                ax.plot(np.log(Vg), tp.sdg_law(Vg, f["Fc"], f["c"], f["lnVc"]) * nN, ":",
                        color=col, lw=1.5, label="fit to LAMMPS (u* >= %g)" % U_FIT)
    cyc = [r for r in rows if r["mode"] == "cycles"]
    for r in cyc:
        ax.errorbar([math.log(r["V"])], [r["F"] * nN], [r["F_err"] * nN], fmt="D", mfc="none",
                    color="C1", ms=7, label="LAMMPS steady cycles, %g K" % r["T"])
    ax.axhline(p["F_c"] * nN, color="0.6", lw=0.8)
    ax.text(ax.get_xlim()[0] + 0.1, p["F_c"] * nN + 0.01, "F_c (athermal)", fontsize=8,
            color="0.4")
    ax.set_xlabel("ln V  (V in m/s)")
    ax.set_ylabel("slip force F = F_c - K (X_c - X_slip)  (nN)")
    ax.set_title("Thermally activated Prandtl-Tomlinson friction (Sang, Dube, Grant 2001)",
                 fontsize=10)
    ax.set_ylim(top=max(ax.get_ylim()[1], p["F_c"] * nN + 0.08))
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fn = os.path.join(TOP, "doc", "results", "thermal_pt.png")
    fig.savefig(fn, dpi=120)
    print("wrote", fn)


def main(argv):
    if len(argv) < 2 or argv[1] not in ("theory", "vars", "analyse"):
        print(__doc__)
        return 2
    if argv[1] == "theory":
        cmd_theory()
    elif argv[1] == "vars":
        V, T = float(argv[2]), float(argv[3])
        nwin = int(argv[4]) if len(argv) > 4 else 1
        print(" ".join(lammps_vars(V, T, nwin)))
    else:
        cmd_analyse(argv[2], reference="--no-reference" not in argv)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
