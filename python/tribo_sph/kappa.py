"""A rigid face pressed on the elastic half-space of fix tribo/halfspace (examples/halfspace/
in.kappa): the contact of a wavy face against Westergaard's solution, and the real contact
area and the mean gap of a self-affine face against the published numerical solutions.

The face is rigid and the half-space's surface flat (for frictionless, linear elastic contact
only the sum of the two faces' heights counts, so this is also the contact of two rough
elastic bodies with the sum as the face and E* = 1 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)).
The data file holds one atom per surface cell (atom_style charge) at z = 0, its charge q <= 0
minus the gap between it and the undeformed face (0 under the face's lowest point): the atom
touches where its displacement u_z > -q.

Westergaard's wavy contact (Johnson, Contact Mechanics, 1985, sec. 13.2; plane strain): the
face h(x) = A (1 - cos(2 pi x / lambda)) under the mean pressure p < p_W = pi E* A / lambda
touches over |x| < c with

    sin^2(pi c / lambda) = p / p_W,
    p(x) = 2 p cos(pi x / lambda) / sin^2(pi c / lambda)
           * sqrt(sin^2(pi c / lambda) - sin^2(pi x / lambda)).

A self-affine face (tribo_sph.rough's spectrum, H, long and short cut-offs): at small reduced
pressure p* = p / (E* g), g the face's rms gradient, the real contact area is A_r / A =
kappa p*, with kappa slightly above 2 and weakly dependent on H in the numerical solutions
(Hyun, Pei, Molinari and Robbins, Phys. Rev. E 70 (2004) 026117; Prodanov, Dapp and Muser,
Tribol. Lett. 53 (2014) 433), and kappa = sqrt(8/pi) = 1.60 in Persson's theory; a grid
too coarse for the short cut-off counts too much area (Yastrebov, Anciaux and Molinari,
Tribol. Int. 114 (2017) 161).  The mean gap falls about exponentially with the pressure,
p ~ exp(-u / (gamma h_rms)) (Almqvist, Campana, Prodanov and Persson, J. Mech. Phys. Solids
59 (2011) 2355).

Command line:
    python3 -m tribo_sph.kappa wavy OUT.data --n 256 --ny 2 --a 0.5 --amplitude 0.05
    python3 -m tribo_sph.kappa rough OUT.data --n 256 --a 0.5 --hurst 0.8 --long 0.5
        --short 0.03125 --gradient 0.1 --seed 1 [--base 128]
    python3 -m tribo_sph.kappa analyze RUNDIR [RUNDIR ...]   (one line per run)

--long and --short are the cut-off wavelengths as fractions of the face's side; --base N
draws the face on an N x N grid and resamples it (exactly, the face being band-limited) on
the n x n grid, so that one face can be run at several resolutions.  The data file's header
names the face's rms gradient (by its spectrum) and its rms height; in.kappa reads them
from the -var options the command prints.
"""

import argparse
import math
import os
import re
import sys

import numpy as np

from . import rough
from .hertz import NUM, cell_mean, read_atoms

USAGE = ("usage: python3 -m tribo_sph.kappa wavy|rough OUT.data [options] | "
         "analyze RUNDIR [RUNDIR ...]")


def rms_gradient(h, spacing):
    """The rms gradient of a periodic face on a square grid, by its spectrum (exact for a
    band-limited face; finite differences would lose up to 10 % at 8 points a wavelength)."""
    n = h.shape[0]
    if h.ndim == 1:
        q = 2.0 * np.pi * np.fft.fftfreq(n, d=spacing)
        return math.sqrt(np.sum(q ** 2 * np.abs(np.fft.fft(h)) ** 2) / n ** 2)
    q = 2.0 * np.pi * np.fft.fftfreq(n, d=spacing)
    q2 = q[:, None] ** 2 + q[None, :] ** 2
    return math.sqrt(np.sum(q2 * np.abs(np.fft.fft2(h)) ** 2) / n ** 4)


def write_face(path, heights, a, comment):
    """The data file: one atom per cell of the nx x ny grid at z = 0 (heights[i, j] at
    x = i a, y = j a; the face reaches down where they are large), charge = minus its gap to
    the face, heights - max(heights)."""
    nx, ny = heights.shape
    q = heights - heights.max()
    with open(path, "w") as fh:
        fh.write(f"tribo_sph.kappa: {comment}\n\n{nx * ny} atoms\n1 atom types\n\n")
        fh.write(f"{-0.5 * a:.10g} {(nx - 0.5) * a:.10g} xlo xhi\n")
        fh.write(f"{-0.5 * a:.10g} {(ny - 0.5) * a:.10g} ylo yhi\n")
        fh.write(f"{-0.5 * a:.10g} {0.5 * a:.10g} zlo zhi\n\nAtoms # charge\n\n")
        for i in range(nx):
            for j in range(ny):
                fh.write(f"{i * ny + j + 1} 1 {q[i, j]:.12g} {i * a:.10g} {j * a:.10g} 0\n")


def wavy(n, ny, a, amplitude):
    """Heights h(x) = A (1 - cos(2 pi x / (n a))) below the face's plane: the face's lowest
    point, the crest that touches first, at x = 0 (returned as h = -A (1 - cos), so that the
    largest h is the lowest point)."""
    x = np.arange(n) * a
    h = -amplitude * (1.0 - np.cos(2.0 * np.pi * x / (n * a)))
    return np.repeat(h[:, None], ny, axis=1)


def westergaard(p, estar, amplitude, wavelength):
    """The half-width c of Westergaard's contact and its pressure profile p(x)."""
    pw = math.pi * estar * amplitude / wavelength
    if not 0.0 < p < pw:
        raise ValueError(f"mean pressure {p} outside (0, p_W = {pw})")
    s2 = p / pw
    c = wavelength / math.pi * math.asin(math.sqrt(s2))

    def profile(x):
        inner = s2 - np.sin(np.pi * x / wavelength) ** 2
        return (2.0 * p * np.cos(np.pi * x / wavelength) / s2 * np.sqrt(np.clip(inner, 0.0, None))
                * (np.abs(x) < c))
    return c, profile


def read_loads(log):
    """The 'kappa:' lines of in.kappa's log: one dict per load."""
    pat = (rf"kappa: load (\d+), p {NUM} kPa, contact force {NUM} kPa, atoms in contact (\d+) "
           rf"of (\d+), mean gap {NUM} um, mean u_z {NUM} um")
    rows = []
    with open(log) as fh:
        for line in fh:
            g = re.match(pat, line)
            if g:
                rows.append({"load": int(g.group(1)), "p": float(g.group(2)),
                             "force": float(g.group(3)), "contact": int(g.group(4)),
                             "atoms": int(g.group(5)), "gap": float(g.group(6)),
                             "uz": float(g.group(7))})
    if not rows:
        raise ValueError(f"{log}: no 'kappa: load' line (did in.kappa run to its end?)")
    return rows


def read_header(log):
    """in.kappa's 'kappa:' parameter line."""
    pat = (rf"kappa: face (\w+), E\* {NUM} kPa, a {NUM} um, nx (\d+), ny (\d+), gradient {NUM}, "
           rf"h_rms {NUM} um, amplitude {NUM} um, penalty {NUM}")
    with open(log) as fh:
        for line in fh:
            g = re.match(pat, line)
            if g:
                return {"face": g.group(1), "Estar": float(g.group(2)), "a": float(g.group(3)),
                        "nx": int(g.group(4)), "ny": int(g.group(5)),
                        "gradient": float(g.group(6)), "hrms": float(g.group(7)),
                        "amplitude": float(g.group(8)), "penalty": float(g.group(9))}
    raise ValueError(f"{log}: no 'kappa: face' line (not a log of in.kappa?)")


def wavy_sites(rundir, load, head):
    """The sites' x (the face's crest at x = 0, from the atoms' ids in write_face's
    numbering) and pressures of in.kappa's dump at one load."""
    a, ny, wavelength = head["a"], head["ny"], head["nx"] * head["a"]
    cols, data = read_atoms(os.path.join(rundir, f"kappa.{load}.dump"))
    x = ((data[:, cols.index("id")].astype(int) - 1) // ny) * a
    x = np.where(x > 0.5 * wavelength, x - wavelength, x)
    return x, -data[:, cols.index("v_fz")] / a ** 2


def analyze_wavy(rundir):
    """Each load's contact width and pressure profile against Westergaard's: the width's
    error in spacings, the sites in contact beyond those inside |x| < c, and the profile's
    rms error over the peak pressure."""
    log = os.path.join(rundir, "log.lammps")
    head, loads = read_header(log), read_loads(log)
    a, ny = head["a"], head["ny"]
    out = []
    for row in loads:
        c, profile = westergaard(row["p"], head["Estar"], head["amplitude"], head["nx"] * a)
        x, pres = wavy_sites(rundir, row["load"], head)
        # the analytic profile's mean over each atom's cell (it has a square root edge)
        ref = cell_mean(profile, x, a, 2, n=64)
        peak = float(profile(np.zeros(1))[0])
        width = row["contact"] / ny * a
        # the sites of a row inside Westergaard's contact, |x| < c: what a grid can count
        sites = 2 * math.ceil(c / a - 1e-9) - 1
        out.append({"load": row["load"], "p": row["p"], "force": row["force"],
                    "width": width, "width_ref": 2.0 * c,
                    "width_err": (width - 2.0 * c) / a,
                    "extra_sites": row["contact"] / ny - sites,
                    "profile_rms": math.sqrt(np.mean((pres - ref) ** 2)) / peak})
    return head, out


def analyze_rough(rundir):
    """Each load's reduced pressure, relative area and kappa = (A_r/A) / p*, the mean gap in
    h_rms; and the fits: kappa through the origin over p* <= 0.05, and gamma of
    p ~ exp(-u / (gamma h_rms)) over the loads."""
    log = os.path.join(rundir, "log.lammps")
    head, loads = read_header(log), read_loads(log)
    estar, g, hrms = head["Estar"], head["gradient"], head["hrms"]
    rows = []
    for row in loads:
        pstar = row["force"] / (estar * g)
        arel = row["contact"] / row["atoms"]
        rows.append({"load": row["load"], "pstar": pstar, "arel": arel, "kappa": arel / pstar,
                     "gap": row["gap"] / hrms, "force_ratio": row["force"] / row["p"]})
    small = [r for r in rows if r["pstar"] <= 0.0501]
    ps = np.array([r["pstar"] for r in small])
    ar = np.array([r["arel"] for r in small])
    kappa = float(np.sum(ps * ar) / np.sum(ps * ps)) if small else float("nan")
    gamma = float("nan")
    if len(rows) >= 2:
        u = np.array([r["gap"] for r in rows])
        lp = np.log([r["pstar"] for r in rows])
        slope = np.polyfit(u, lp, 1)[0]
        gamma = -1.0 / slope
    return head, rows, kappa, gamma


def analyze(rundir):
    """The summary of one run of in.kappa (wavy or rough), as a dict."""
    head = read_header(os.path.join(rundir, "log.lammps"))
    if head["face"] == "wavy":
        head, rows = analyze_wavy(rundir)
        return {"face": "wavy", "head": head, "rows": rows}
    head, rows, kappa, gamma = analyze_rough(rundir)
    return {"face": "rough", "head": head, "rows": rows, "kappa": kappa, "gamma": gamma}


def report(rundir):
    res = analyze(rundir)
    head = res["head"]
    lines = [f"{rundir}: {head['face']} face, {head['nx']} x {head['ny']}, "
             f"penalty {head['penalty']:g} E* a"]
    if res["face"] == "wavy":
        for r in res["rows"]:
            lines.append(f"  load {r['load']}: p {r['p']:.6g} kPa, contact force / p "
                         f"{r['force'] / r['p']:.6f}, width {r['width']:.4f} um against "
                         f"Westergaard's {r['width_ref']:.4f} um ({r['width_err']:+.2f} a; "
                         f"{r['extra_sites']:+g} sites a row), "
                         f"profile rms {r['profile_rms']:.4f} of the peak")
    else:
        for r in res["rows"]:
            lines.append(f"  load {r['load']}: p* {r['pstar']:.5f}, A_r/A {r['arel']:.5f}, "
                         f"kappa {r['kappa']:.4f}, mean gap {r['gap']:.4f} h_rms, contact "
                         f"force / p {r['force_ratio']:.6f}")
        lines.append(f"  kappa (fit through 0, p* <= 0.05) {res['kappa']:.4f}; gamma of "
                     f"p ~ exp(-u / (gamma h_rms)) {res['gamma']:.4f}")
    return "\n".join(lines)


def vars_line(path, a, heights, amplitude, face):
    g = rms_gradient(heights if face == "rough" else heights[:, 0], a)
    hrms = float(np.sqrt(np.mean((heights - heights.mean()) ** 2)))
    return (f"-var data {path} -var face {face} -var nx {heights.shape[0]} -var ny "
            f"{heights.shape[1]} -var a {a:.10g} -var gradient {g:.10g} -var hrms {hrms:.10g} "
            f"-var amplitude {amplitude:.10g}")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in ("wavy", "rough", "analyze"):
        print(USAGE, file=sys.stderr)
        return 2
    if argv[0] == "analyze":
        if len(argv) < 2:
            print(USAGE, file=sys.stderr)
            return 2
        try:
            for d in argv[1:]:
                print(report(d))
        except (OSError, ValueError) as exc:
            print(f"tribo_sph.kappa: {exc}", file=sys.stderr)
            return 1
        return 0
    p = argparse.ArgumentParser(prog=f"python3 -m tribo_sph.kappa {argv[0]}")
    p.add_argument("output")
    p.add_argument("--n", type=int, default=256, help="grid points along x (>= 8)")
    p.add_argument("--a", type=float, default=0.5, help="grid spacing, um (> 0)")
    if argv[0] == "wavy":
        p.add_argument("--ny", type=int, default=2, help="grid points along y (>= 1)")
        p.add_argument("--amplitude", type=float, default=0.05,
                       help="A of h = A (1 - cos(2 pi x / lambda)), um (> 0)")
    else:
        p.add_argument("--hurst", type=float, default=0.8)
        p.add_argument("--long", type=float, default=0.5,
                       help="long cut-off wavelength, a fraction of the side (<= 1)")
        p.add_argument("--short", type=float, default=1.0 / 32.0,
                       help="short cut-off wavelength, a fraction of the side")
        p.add_argument("--gradient", type=float, default=0.1, help="rms gradient (> 0)")
        p.add_argument("--seed", type=int, default=1)
        p.add_argument("--base", type=int, default=None,
                       help="draw the face on base x base points and resample it on n x n")
    args = p.parse_args(argv[1:])
    bad = None
    if not (args.n >= 8 and math.isfinite(args.a) and args.a > 0.0):
        bad = f"--n must be >= 8 and --a > 0, got {args.n} and {args.a}"
    elif argv[0] == "wavy" and not (args.ny >= 1 and math.isfinite(args.amplitude)
                                    and args.amplitude > 0.0):
        bad = f"--ny must be >= 1 and --amplitude > 0, got {args.ny} and {args.amplitude}"
    elif argv[0] == "rough" and not (math.isfinite(args.gradient) and args.gradient > 0.0):
        bad = f"--gradient must be > 0, got {args.gradient}"
    elif argv[0] == "rough" and args.base is not None and not 8 <= args.base <= args.n:
        bad = f"--base must lie in [8, n = {args.n}], got {args.base}"
    if bad:
        print(f"tribo_sph.kappa {argv[0]}: {bad}", file=sys.stderr)
        return 2
    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        print(f"tribo_sph.kappa: no directory {out_dir} for {args.output}", file=sys.stderr)
        return 2
    if argv[0] == "wavy":
        h = wavy(args.n, args.ny, args.a, args.amplitude)
        comment = f"wavy face, A {args.amplitude} um, lambda {args.n * args.a} um"
        amplitude = args.amplitude
    else:
        base = args.base or args.n
        side = args.n * args.a
        try:
            h = rough.self_affine(base, side, args.hurst, 1.0, args.long * side,
                                  args.short * side, args.seed)
        except rough.RoughError as exc:
            print(f"tribo_sph.kappa rough: {exc}", file=sys.stderr)
            return 2
        if base != args.n:
            h = rough.resample(h, args.n)
        h *= args.gradient / rms_gradient(h, args.a)
        comment = (f"self-affine face, H {args.hurst}, cut-offs {args.long} and {args.short} "
                   f"of the side, rms gradient {args.gradient}, seed {args.seed}, drawn on "
                   f"{base}^2")
        amplitude = 0.0
    write_face(args.output, h, args.a, comment)
    print(vars_line(args.output, args.a, h, amplitude, argv[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
