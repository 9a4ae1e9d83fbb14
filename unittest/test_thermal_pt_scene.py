#!/usr/bin/python3
"""Thermally activated Prandtl-Tomlinson friction with the package's styles (the scene of
bench/thermal-pt/in.thermal-pt: 256 tips, each in its own substrate channel of pair
tribo/interface springs, pulled by fix tribo/pt, in a Langevin bath of fix tribo/damp noise),
on 1 rank, about 30-40 s of LAMMPS: the friction law of Sang, Dube and Grant (PRL 87, 174301,
2001) against its prediction from the landscape, computed here independently of the plugin
(tribo_sph.thermal_pt_scene: the channel's potential in closed form,
tribo_sph.thermal_pt for F_c, lambda and the Kramers-Langer rates).
usage: test_thermal_pt_scene.py <lmp> <plugin dir> <potentials dir>

Runs (window protocol: each tip starts in an equilibrated, loaded well where escape is still
negligible and slides until it slips): 300 K at V1 = 0.05 m/s (1 window, 256 slips) and
V2 = 0.5 m/s (2 windows, 512 slips), a decade apart, and 1 K at V2 (256 slips).
F is SDG's slip force, the load force F_c - K (X_c - X_slip) at the crossing of the top of U.

Checks:
- the runs end, every tip slips once per window and none in the first 2 % of it (the start
  was early enough), and the bath holds the tips' kinetic temperature across the channel at
  T within 2 % (equipartition);
- thermal activation lowers friction: F_c - F > 5 standard errors at both speeds;
- friction falls with decreasing V: F(V2) - F(V1) > 3 combined standard errors;
- SDG's law: F(V2) - F(V1) against c [ln^(2/3)(V_c/V1) - ln^(2/3)(V_c/V2)] with c =
  (kT/lambda)^(2/3) and V_c of the leading law predicted from the landscape (no fit), within
  3 combined standard errors plus the systematic bound S = |dF_SDG - dF_exact| + b(V1) + b(V2):
  the leading law's own error against the Kramers-Langer mean slip force on the exact
  landscape (the slow ln correction and the Gumbel shift it drops), plus at each speed the
  bound b of the rate theory that unittest/test_thermal_pt.py uses (a relative rate error up to
  kT/dE, i.e. (2/3) delta/u^2, plus the anchor travel K V 5/lambda_+ while a tip goes on from
  the saddle to the top of U where its slip is counted);
- each 300 K force against the Kramers-Langer theory on the exact landscape, within 3
  standard errors plus b(V);
- T ~ 0: at 1 K the force is within 2 % of the athermal F_c (the thermal lowering at 300 K is
  10 %) and above the 300 K force at the same speed by more than 10 combined standard errors.
"""
import math
import os
import subprocess
import sys
import tempfile

from scene_run import Checks
from tribo_sph import thermal_pt as tp
from tribo_sph import thermal_pt_scene as study

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bench", "thermal-pt",
                     "in.thermal-pt")
lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()
V1, V2 = 0.05, 0.5
p = study.model()
p1d = study.model(transverse=False)
nN = 1.0 / study.PN_PER_NN


def run(out, V, T, nwin, seed):
    os.makedirs(out)
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=plugindir, LAMMPS_POTENTIALS=potentials,
               OMP_NUM_THREADS="1")
    cmd = [lmp, "-in", SCENE,
           *study.lammps_vars(V, T, nwin, p, seed), "-var", "out", out,
           "-log", os.path.join(out, "log.lammps"), "-screen", "none"]
    r = subprocess.run(cmd, env=env, cwd=out, stdin=subprocess.DEVNULL, capture_output=True,
                       text=True, timeout=600)
    return r


def measure(out, V, T, nwin, seed):
    r = run(out, V, T, nwin, seed)
    check("the run at %g K, %g m/s ends" % (T, V), r.returncode == 0, r.stderr[-1000:])
    if r.returncode != 0:
        return None
    a = study.analyse_window_run(out, p)
    F = p["F_c"] - a["deltas"]
    a["F"] = F.mean()
    a["err"] = F.std(ddof=1) / math.sqrt(F.size)
    ntip = a["ntip"] * nwin
    check("%g K, %g m/s: every tip slips once per window, none in the first 2 %%" % (T, V),
          a["nslips"] == ntip and a["n_unslipped"] == 0 and a["n_early"] == 0,
          "%d slips of %d, %d unslipped, %d early" % (a["nslips"], ntip, a["n_unslipped"],
                                                      a["n_early"]))
    check("%g K, %g m/s: the bath holds the transverse kinetic temperature at T to 2 %%" % (T, V),
          abs(a["T_yz"] / T - 1) < 0.02, "%.2f K" % a["T_yz"])
    print("  %g K, %g m/s: F %.4f +- %.4f nN (%d slips), %.1f s of LAMMPS" % (
        T, V, a["F"] * nN, a["err"] * nN, a["nslips"], a["cpu_s"]))
    return a


with tempfile.TemporaryDirectory() as top:
    r1 = measure(os.path.join(top, "v1"), V1, 300.0, 1, 24681)
    r2 = measure(os.path.join(top, "v2"), V2, 300.0, 2, 13579)
    r0 = measure(os.path.join(top, "cold"), V2, 1.0, 1, 97531)

kT = study.KB * 300.0
if r1 and r2:
    for V, r in ((V1, r1), (V2, r2)):
        check("300 K, %g m/s: friction below F_c by more than 5 standard errors" % V,
              p["F_c"] - r["F"] > 5 * r["err"],
              "F_c - F = %.4f nN, 5 SE = %.4f nN" % ((p["F_c"] - r["F"]) * nN, 5 * r["err"] * nN))
    dF = r2["F"] - r1["F"]
    sig = math.hypot(r1["err"], r2["err"])
    check("friction falls with decreasing V (more than 3 combined standard errors)",
          dF > 3 * sig, "F(%g) - F(%g) = %.4f +- %.4f nN" % (V2, V1, dF * nN, sig * nN))
    c = (kT / p["lam"]) ** (2.0 / 3.0)
    Vc = tp.sdg_vc(kT, p)
    dF_sdg = c * (math.log(Vc / V1) ** (2.0 / 3.0) - math.log(Vc / V2) ** (2.0 / 3.0))
    th1 = study.theory_at(V1, 300.0, p, p1d)
    th2 = study.theory_at(V2, 300.0, p, p1d)
    dF_exact = th2["F_exact"] - th1["F_exact"]
    S = abs(dF_sdg - dF_exact) + th1["sys_bound"] + th2["sys_bound"]
    check("the difference matches SDG's c [ln^(2/3)(V_c/V1) - ln^(2/3)(V_c/V2)] (predicted "
          "c, V_c) within 3 sigma + S",
          abs(dF - dF_sdg) < 3 * sig + S,
          "measured %.4f nN, SDG %.4f nN (c %.4f nN, V_c %.3g m/s), exact theory %.4f nN; "
          "|dev| %.4f < 3 sigma %.4f + S %.4f" % (dF * nN, dF_sdg * nN, c * nN, Vc, dF_exact * nN,
                                                  abs(dF - dF_sdg) * nN, 3 * sig * nN, S * nN))
    for V, r, th in ((V1, r1, th1), (V2, r2, th2)):
        check("300 K, %g m/s: the force against the Kramers-Langer theory within 3 SE + b" % V,
              abs(r["F"] - th["F_exact"]) < 3 * r["err"] + th["sys_bound"],
              "%.4f against %.4f nN: |dev| %.4f < %.4f + %.4f nN (u* %.2f)" % (
                  r["F"] * nN, th["F_exact"] * nN, abs(r["F"] - th["F_exact"]) * nN,
                  3 * r["err"] * nN, th["sys_bound"] * nN, th["u"]))
if r0:
    check("1 K: the force within 2 % of the athermal F_c", abs(r0["F"] / p["F_c"] - 1) < 0.02,
          "F %.4f nN, F_c %.4f nN (%+.2f %%; overdamped fold delay %.4f nN)" % (
              r0["F"] * nN, p["F_c"] * nN, 100 * (r0["F"] / p["F_c"] - 1),
              study.fold_delay(V2, p) * nN))
    if r2:
        s = math.hypot(r0["err"], r2["err"])
        check("1 K above 300 K at %g m/s by more than 10 combined standard errors" % V2,
              r0["F"] - r2["F"] > 10 * s, "%.4f nN, 10 SE %.4f nN" % (
                  (r0["F"] - r2["F"]) * nN, 10 * s * nN))
check.finish()
