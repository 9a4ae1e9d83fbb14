"""A layer on an elastic half-space (examples/halfspace/in.layer) against the closed form.

A half-space of Young's modulus E and Poisson ratio nu under the surface pressure
p cos(q x) (Johnson, Contact Mechanics, Cambridge 1985, sec. 2.9) has the surface
displacement and the stresses at depth d

    u_z = 2 (1 - nu^2) p / (E q) cos(q x)            (into the solid)
    sigma_zz = -p (1 + q d) exp(-q d) cos(q x),   sigma_xx = -p (1 - q d) exp(-q d) cos(q x).

in.layer's layer is of the half-space's material, so layer and half-space together are one
half-space, whatever the layer's depth.  Each field is projected on cos(q x) over the atoms'
sites (the amplitude 2 <f cos(q x)>), layer by layer:

- the top face's u_z amplitude against 2 (1 - nu^2) p / (E q);
- sigma_zz = -p_eos + S_zz and sigma_xx = -p_eos + S_xx of every layer, p_eos = K (rho/rho0 - 1),
  against the closed form at the layer's depth below the face.  The force of the pressure
  acts on the top layer's atoms, which stand for the material half a spacing below the
  face: a layer k spacings below the top one is at depth d = (k + 1/2) a.

The heat scene (examples/halfspace/in.heat, --heat): a uniform flux q into the face of a
layer of the half-space's material from t = 0 (Carslaw and Jaeger, Conduction of Heat in
Solids, Oxford 1959, sec. 2.9): at depth z

    dT(z, t) = (2 q / kappa) (sqrt(alpha t / pi) exp(-z^2 / (4 alpha t))
                              - z/2 erfc(z / (2 sqrt(alpha t)))),

and the share of the heat put in that lies deeper than D is i^2erfc(x) / i^2erfc(0),
x = D / (2 sqrt(alpha t)), i^2erfc(x) = ((1 + 2 x^2) erfc(x) - 2 x exp(-x^2) / sqrt(pi)) / 4.
The face's atoms stand for the material half a spacing below the surface (z = a/2), the
half-space begins nz spacings below it: its share of the heat is that below D = nz a.

Command line:  python3 -m tribo_sph.halfspace [--heat] RUNDIR [RUNDIR ...]   (one line per run)
"""

USAGE = "usage: python3 -m tribo_sph.halfspace [--heat] RUNDIR [RUNDIR ...]"

import math
import os
import sys

import numpy as np

from .hertz import NUM, log_match, read_atoms

RHO0 = 7.87
BULK = 1.662e8


def parameters(log):
    """E, nu, q, p, a, nz and base from in.layer's 'layer:' line."""
    pat = (rf"layer: E {NUM} kPa, nu {NUM}, q {NUM} 1/um, p {NUM} kPa, a {NUM} um, "
           rf"nz (\d+), base (\w+), correction (\w+)")
    g = log_match(log, pat, "in.layer")
    e, nu, q, p, a = (float(v) for v in g.groups()[:5])
    return {"E": e, "nu": nu, "q": q, "p": p, "a": a, "nz": int(g.group(6)), "base": g.group(7),
            "correction": g.group(8)}


def analyze(rundir):
    """The amplitudes of u_z at the top face and of the stresses per layer, with the closed
    forms, of one run of in.layer."""
    par = parameters(os.path.join(rundir, "log.lammps"))
    cols, data = read_atoms(os.path.join(rundir, "layer.dump"))
    col = {c: data[:, k] for k, c in enumerate(cols)}
    x0 = col["x"] - col["c_u[1]"]
    z0 = col["z"] - col["c_u[3]"]
    a, q, p, e, nu = par["a"], par["q"], par["p"], par["E"], par["nu"]
    layer = np.rint(z0 / a).astype(int)
    top = layer.max()
    c = np.cos(q * x0)
    peos = BULK * (col["d_tribo_rho"] / RHO0 - 1.0)
    szz = -peos + col["d2_tribo_s[3]"]
    sxx = -peos + col["d2_tribo_s[1]"]
    rows = []
    for k in range(top, layer.min() - 1, -1):
        sel = layer == k
        d = (top - k + 0.5) * a
        rows.append({"depth": d,
                     "szz": 2.0 * np.mean(szz[sel] * c[sel]),
                     "szz_half": -p * (1.0 + q * d) * math.exp(-q * d),
                     "sxx": 2.0 * np.mean(sxx[sel] * c[sel]),
                     "sxx_half": -p * (1.0 - q * d) * math.exp(-q * d)})
    sel = layer == top
    # u_z into the solid is -c_u[3]
    uq = -2.0 * np.mean(col["c_u[3]"][sel] * c[sel])
    uhalf = 2.0 * (1.0 - nu * nu) * p / (e * q)
    # the stresses' error relative to p, over the layers below the top one (whose SPH sum
    # is cut by the free face)
    inner = rows[1:] if len(rows) > 1 else rows
    szz_err = max(abs(r["szz"] - r["szz_half"]) for r in inner) / p
    sxx_err = max(abs(r["sxx"] - r["sxx_half"]) for r in inner) / p
    return {**par, "u_top": uq, "u_half": uhalf, "ratio": uq / uhalf, "layers": rows,
            "szz_err": szz_err, "sxx_err": sxx_err}


def heat_parameters(log):
    """a, kappa, alpha, q, nz and base from in.heat's 'heat:' line."""
    pat = (rf"heat: a {NUM} um, kappa {NUM} nW/\(um K\), alpha {NUM} um\^2/us, q {NUM} "
           rf"kPa um/us, nz (\d+), base (\w+)")
    g = log_match(log, pat, "in.heat")
    a, k, alpha, q = (float(v) for v in g.groups()[:4])
    return {"a": a, "kappa": k, "alpha": alpha, "q": q, "nz": int(g.group(5)), "base": g.group(6)}


def rise_at(z, t, q, k, alpha):
    """the rise at depth z of a half-space under the flux q from t = 0"""
    s = math.sqrt(alpha * t)
    return (2.0 * q / k) * (s / math.sqrt(math.pi) * math.exp(-z * z / (4.0 * s * s))
                            - 0.5 * z * math.erfc(z / (2.0 * s)))


def i2erfc(x):
    return ((1.0 + 2.0 * x * x) * math.erfc(x) - 2.0 * x * math.exp(-x * x) / math.sqrt(math.pi)) / 4.0


def analyze_heat(rundir):
    """the face's rise against the closed form at depth a/2 at the end of in.heat, and the
    half-space's share of the heat against the closed form's share below nz a"""
    par = heat_parameters(os.path.join(rundir, "log.lammps"))
    t = np.loadtxt(os.path.join(rundir, "heat.dat"))
    time, rise, hs, put = t[-1, 1], t[-1, 2], t[-1, 4], t[-1, 5]
    expect = rise_at(0.5 * par["a"], time, par["q"], par["kappa"], par["alpha"])
    x = par["nz"] * par["a"] / (2.0 * math.sqrt(par["alpha"] * time))
    return {**par, "time": time, "rise": rise, "rise_half": expect, "ratio": rise / expect,
            "share": hs / put, "share_half": i2erfc(x) / i2erfc(0.0)}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    if argv[0] == "--heat":
        for run in argv[1:]:
            r = analyze_heat(run)
            print(f"{run}: base {r['base']}, nz {r['nz']}: the face's rise {r['rise']:.6g} K, the "
                  f"half-space's at depth a/2 {r['rise_half']:.6g} K, ratio {r['ratio']:.4f}; "
                  f"the heat below nz a: {r['share']:.4f} of the heat put in (closed form "
                  f"{r['share_half']:.4f})")
        return 0
    for run in argv:
        r = analyze(run)
        print(f"{run}: base {r['base']}, nz {r['nz']}, correction {r['correction']}, a {r['a']} um: top u_z {r['u_top']:.6g} um, "
              f"half-space {r['u_half']:.6g} um, ratio {r['ratio']:.4f}; largest stress error "
              f"below the top layer / p: sigma_zz {r['szz_err']:.4f}, sigma_xx {r['sxx_err']:.4f}")
        for row in r["layers"]:
            print(f"  depth {row['depth']:.4g} um: sigma_zz {row['szz']:.6g} ({row['szz_half']:.6g}), "
                  f"sigma_xx {row['sxx']:.6g} ({row['sxx_half']:.6g}) kPa")
    return 0


if __name__ == "__main__":
    sys.exit(main())
