#!/usr/bin/python3
"""fix tribo/halfspace beneath SPH layers: the quick variants of examples/halfspace/in.layer
and of Hertz's line contact on a thin layer (examples/contact-mechanics/in.hertz -var base
halfspace), on 2 MPI ranks.
usage: test_halfspace_scene.py <lmp> <plugin dir> <potentials dir>

Physics checks, against closed forms (Johnson, Contact Mechanics, 1985):
- an iron layer of 8 spacings on an iron half-space under p cos(q x), wavelength 32 spacings,
  is one half-space: the top face's displacement within 6 % of 2 (1 - nu^2) p / (E q)
  (measured 0.955: the SPH solid's own stiffness; a full-depth SPH layer of 64 spacings on a
  held base gives 0.945, bench/halfspace/run-cost.sh), and sigma_zz below the top layer
  within 10 % of p of -p (1 + q d) exp(-q d) (measured 8.2 %; the full-depth layer 4.6 %);
- newton off gives the same top face's displacement to 1e-8 (measured 6e-13; the pairs' sums
  in another order);
- the control: the same layer on a held base is far stiffer (0.56: the finite layer), so
  the half-space carries the compliance of the deep bulk;
- Hertz's line contact at m 3 on a layer of 6 spacings on the half-space: the half-width and
  the peak pressure within 2 % and the profile within 2 % of p0 (measured +0.4 %, +0.4 %,
  0.6 %); the control, the same layer on a held base, is off by more than 3 % in the peak
  (measured -3.3 %, +5.6 %, 3.7 %).
- heat (examples/halfspace/in.heat, 1 rank): a uniform flux into the face of 8 layers on the
  conducting half-space, at sqrt(alpha t) = 8 a: the face's rise within 3 % of the closed
  form at depth a/2 (measured -1.9 %; full-depth SPH, 80 layers, -1.7 %), and the heat that
  went into the half-space within 5 % of the closed form's share below 8 a (measured 0.2823
  against 0.2775); the control, an insulated bottom, is more than 10 % too hot (+17.7 %).
- the friction-rough scene's quick variant (examples/friction-rough -var base halfspace: the
  substrate's base on the elastic, conducting half-space, 0.6 um at 20 m/s and 100 MPa):
  mu > 0 by more than 3 standard errors, and the energy budget to 1 % of the drive work with
  the half-space's elastic energy and heat in it (measured 2.7e-4).
- a rigid wavy face on the bare half-space (examples/halfspace/in.kappa, 256 x 2 cells, 2
  ranks) at p / p_W = 0.05, 0.2 and 0.5: the sites of a row in contact are those inside
  Westergaard's |x| < c, give or take the one at each edge (measured 0, +2, +2: the penalty
  lets the edge's next site touch; with penalty 100, 0, 0, +2), and the pressure profile is
  within 1 % of its peak (rms) (measured 0.04 %, 0.22 %, 0.05 %).
Bookkeeping (plumbing, not physics): the wavy face carries the applied load to 1e-3 (the
half-space's mean mode is as good as free); the rough scene's heat account (the temperatures plus
the half-space's heat against the heat the sources booked) to 1 % (measured 2.8e-6; it was
-3.8e-3 before the half-space's heat was counted): the heat that leaves the layer arrives,
once.
Bad input: in.layer -var base glue and in.kappa -var face glue end with a non-zero status
and a line naming it.
"""
import math
import os
import sys
import tempfile

from scene_run import Checks, run_input
from tribo_sph import halfspace, hertz, kappa, rough, rough_scene

HERE = os.path.dirname(os.path.abspath(__file__))
LAYER = os.path.join(HERE, "..", "examples", "halfspace", "in.layer")
HERTZ = os.path.join(HERE, "..", "examples", "contact-mechanics", "in.hertz")

lmp, plugindir, potentials = sys.argv[1:4]
check = Checks()


def scene(name, script, analyze, args, nprocs):
    """run script with args, check that it ends, and return analyze(its output) or None"""
    with tempfile.TemporaryDirectory() as out:
        r = run_input(lmp, plugindir, potentials, script, out, args, nprocs=nprocs)
        check(f"{name}: the run ends", r.returncode == 0, r.stderr[-1000:])
        return analyze(out) if r.returncode == 0 else None


def layer(base, newton="on"):
    return scene(f"layer on {base}, newton {newton}", LAYER, halfspace.analyze,
                 ["-var", "base", base, "-var", "newton", newton], 2)


res = layer("halfspace")
if res:
    check("layer on the half-space: the top face's displacement within 6 % of the half-space's",
          abs(res["ratio"] - 1.0) < 0.06, f"{res['ratio']:.4f}")
    check("layer on the half-space: sigma_zz below the top layer within 10 % of p",
          res["szz_err"] < 0.10, f"{res['szz_err']:.4f}")
off = layer("halfspace", "off")
if res and off:
    check("layer on the half-space: newton off gives the same displacement to 1e-8",
          abs(off["u_top"] / res["u_top"] - 1.0) < 1e-8, f"{off['u_top'] / res['u_top'] - 1.0:.3g}")
ctl = layer("rigid")
if ctl:
    check("control, the layer on a held base: stiffer than the half-space by more than 30 %",
          ctl["ratio"] < 0.7, f"{ctl['ratio']:.4f}")


def hertz_errors(out):
    h = hertz.analyze(out)
    return h["b_moment"] / h["b"] - 1.0, h["peak"] / h["p0"] - 1.0, h["profile_rms"]


def hertz_run(base):
    return scene(f"hertz on {base}", HERTZ, hertz_errors,
                 ["-var", "m", "3", "-var", "hl", "2", "-var", "base", base], 2)


h = hertz_run("halfspace")
if h:
    db, dp, rms = h
    check("hertz on the half-space: half-width within 2 % of Hertz's", abs(db) < 0.02, f"{db:+.4f}")
    check("hertz on the half-space: peak pressure within 2 % of p0", abs(dp) < 0.02, f"{dp:+.4f}")
    check("hertz on the half-space: profile within 2 % of p0 (rms)", rms < 0.02, f"{rms:.4f}")
h = hertz_run("rigid")
if h:
    check("control, hertz on the same layer on a held base: peak off by more than 3 %",
          abs(h[1]) > 0.03, f"{h[0]:+.4f}, {h[1]:+.4f}, {h[2]:.4f}")

HEAT = os.path.join(HERE, "..", "examples", "halfspace", "in.heat")


def heat(base):
    return scene(f"heat on {base}", HEAT, halfspace.analyze_heat, ["-var", "base", base], 1)


res = heat("halfspace")
if res:
    check("heat, on the half-space: the face's rise within 3 % of the closed form at depth a/2",
          abs(res["ratio"] - 1.0) < 0.03, f"{res['ratio']:.4f}")
    check("heat, on the half-space: its share of the heat within 5 % of the closed form's",
          abs(res["share"] / res["share_half"] - 1.0) < 0.05,
          f"{res['share']:.4f} against {res['share_half']:.4f}")
res = heat("insulated")
if res:
    check("control, an insulated bottom: the face more than 10 % too hot", res["ratio"] > 1.1,
          f"{res['ratio']:.4f}")

ROUGH = os.path.join(HERE, "..", "examples", "friction-rough", "in.friction-rough")
with tempfile.TemporaryDirectory() as out:
    data = os.path.join(out, "quick.data")
    rc = rough.main([data, "--a", "0.5", "--nx", "32", "--ny", "4", "--ridged", "--rms", "0.4",
                     "--sub-layers", "6", "--slider-layers", "6", "--seed", "1"])
    r = run_input(lmp, plugindir, potentials, ROUGH, out,
                  ["-var", "data", data, "-var", "slide", "0.6", "-var", "V", "20", "-var",
                   "nout", "50", "-var", "base", "halfspace"], nprocs=2)
    check("rough on the half-space: the run ends", rc == 0 and r.returncode == 0, r.stderr[-1000:])
    if r.returncode == 0:
        res = rough_scene.summary(out)
        check("rough on the half-space: mu > 0 by more than 3 standard errors",
              res["mu"] > 3.0 * res["mu_se"], f"mu {res['mu']:.4f} +- {res['mu_se']:.4f}")
        check("rough on the half-space: the energy budget to 1 % of the drive work",
              abs(res["budget"]) < 0.01, f"{res['budget']:.3g}")
        check("rough on the half-space: the heat account to 1 %", abs(res["heat_check"]) < 0.01,
              f"{res['heat_check']:.3g}")

KAPPA = os.path.join(HERE, "..", "examples", "halfspace", "in.kappa")


def wavy_face(out):
    data = os.path.join(out, "wavy.data")
    if kappa.main(["wavy", data, "--n", "256", "--ny", "2"]) != 0:
        return None
    return ["-var", "data", data, "-var", "face", "wavy", "-var", "nx", "256", "-var", "ny", "2",
            "-var", "amplitude", "0.05", "-var", "loads", "0.05", "0.2", "0.5"]


with tempfile.TemporaryDirectory() as out:
    args = wavy_face(out)
    r = run_input(lmp, plugindir, potentials, KAPPA, out, args or [], nprocs=2)
    check("wavy face on the half-space: the run ends", args and r.returncode == 0,
          r.stderr[-1000:])
    if args and r.returncode == 0:
        head, rows = kappa.analyze_wavy(out)
        p_w = math.pi * head["Estar"] * head["amplitude"] / (head["nx"] * head["a"])
        for w in rows:
            name = f"wavy face, p / p_W {w['p'] / p_w:.2f}"
            check(f"{name}: the face carries the load to 1e-3",
                  abs(w["force"] / w["p"] - 1.0) < 1e-3, f"{w['force'] / w['p']:.6f}")
            check(f"{name}: the sites in contact those inside Westergaard's, to one an edge",
                  abs(w["extra_sites"]) <= 2, f"{w['extra_sites']:+g} a row, width "
                  f"{w['width_err']:+.2f} a")
            check(f"{name}: the pressure profile within 1 % of the peak (rms)",
                  w["profile_rms"] < 0.01, f"{w['profile_rms']:.4f}")

with tempfile.TemporaryDirectory() as out:
    args = wavy_face(out)
    r = run_input(lmp, plugindir, potentials, KAPPA, out, args[:5] + ["glue"] + args[6:])
    log = os.path.join(out, "log.lammps")
    text = open(log).read() if os.path.isfile(log) else ""
    check("in.kappa -var face glue: stops, naming the variable",
          r.returncode != 0 and "face must be rough or wavy, got glue" in text + r.stdout,
          (text + r.stdout)[-300:])

with tempfile.TemporaryDirectory() as out:
    r = run_input(lmp, plugindir, potentials, LAYER, out, ["-var", "base", "glue"])
    log = os.path.join(out, "log.lammps")
    text = open(log).read() if os.path.isfile(log) else ""
    check("in.layer -var base glue: stops, naming the variable",
          r.returncode != 0 and "base must be halfspace or rigid, got glue" in text + r.stdout,
          (text + r.stdout)[-300:])

check.finish()
