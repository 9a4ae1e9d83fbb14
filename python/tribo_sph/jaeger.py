"""Jaeger's moving band heat source (J. C. Jaeger, Proc. R. Soc. N.S.W. 76, 203, 1942): closed
forms and quadratures for verifying the temperature rise of a sliding contact in a simulation.

The problem (2-D, quasi-steady, constant properties): a band source of uniform flux q (power
per area), half-width l, infinitely long in y, moves at speed V along +x over the surface z=0
of the half-space z<0 (conductivity k, diffusivity kappa), whose surface outside the band is
insulated.  In the frame of the source, X = x - x_source (X > 0 ahead of the source), the
surface temperature rise is

    dT(X) = (q / (pi k)) int_{-l}^{l} exp(-V (X - X') / (2 kappa)) K0(V |X - X'| / (2 kappa)) dX'

(the half-space line source Q/(pi k) exp(-u) K0(|u|), twice the full-space one, summed over
the band).  With the Peclet number Pe = V l / (2 kappa), x = X / l and s = Pe (x - x'):

    dT = (q l / k) theta(x, Pe),   theta = 1/(pi Pe) int_{Pe (x-1)}^{Pe (x+1)} g(s) ds,
    g(s) = exp(-s) K0(|s|) = k0e(|s|) exp(-s - |s|)

(k0e(t) = exp(t) K0(t), finite for large t).  g has a logarithmic singularity at s = 0 (the
field point itself); the quadratures split there.  All numerics run in these dimensionless
variables, so the results do not depend on the units (SI, um, ...).

High Peclet limit (Pe >> 1): lateral conduction is negligible and each surface point under
the band is the surface of a 1-D semi-infinite solid heated at flux q since it entered the
band at the leading edge X = +l, i.e. for the time t = (l - X) / V:

    dT_1D(X) = 2 q sqrt(kappa t / pi) / k,
    max (trailing edge, t = 2l/V):
          2 sqrt(2/pi) (q/k) sqrt(kappa l / V)       = 1.5958 (q/k) sqrt(kappa l / V)
        = (2 / sqrt(pi)) q l / (k sqrt(Pe))          = 1.1284 q l / (k sqrt(Pe))
    mean over the band (2/3 of the max: the mean of sqrt(t) over [0, 2l/V]):
          (4/3) sqrt(2/pi) (q/k) sqrt(kappa l / V)   = 1.0638 (q/k) sqrt(kappa l / V)
        = (4 / (3 sqrt(pi))) q l / (k sqrt(Pe))      = 0.7523 q l / (k sqrt(Pe))

(the textbooks' 1.596 and 1.064 are the coefficients of (q/k) sqrt(kappa l / V), i.e. of
q l / (k sqrt(V l / kappa)); with Pe = V l / (2 kappa) they become 1.128 and 0.752).

Approach to the limit (from the expansion of k0e(t) ~ sqrt(pi/(2t)) (1 - 1/(8t) + ...), with
int_0^inf (k0e(t) - sqrt(pi/(2t))) dt = -1 and int_0^inf exp(-2t) k0e(t) dt = 1; S = 2 Pe):
- the full maximum lies below the 1-D one by the relative amount
      sigma*/(2S) + T(sigma*)/sqrt(2 pi S) - 1/(8S) + O(1/S^2),  of order ln(Pe)/Pe,
  where l + X_max = sigma* l/Pe, exp(-2 sigma*) k0e(sigma*) = sqrt(pi/(2S)) and
  T(sigma) = int_sigma^inf exp(-2t) k0e(t) dt (0.97 % at Pe = 30, 0.36 % at Pe = 100);
  X_max lies inside the band, behind the centre, and goes to -l roughly like
  -l + l ln(Pe)/(4 Pe);
- the full mean lies ABOVE the 1-D mean by 3/(16 Pe) - 1/(4 sqrt(pi) Pe^1.5) + O(1/Pe^2)
  (0.54 % at Pe = 30, 0.17 % at Pe = 100).

Command line:  python3 -m tribo_sph.jaeger --pe 0.3 1 3 10 30
prints X_max/l, dT_max/(q l/k) full and high-Pe and the means for each Pe.
"""

import argparse
import collections
import math
import os
import sys

import numpy as np
from scipy.integrate import quad
from scipy.optimize import minimize_scalar
from scipy.special import k0e

__all__ = ["HIGH_PE_MAX", "HIGH_PE_MEAN", "HIGH_PE_MAX_PE", "HIGH_PE_MEAN_PE", "peclet",
           "band_surface_rise", "band_max_rise", "band_mean_rise", "band_max_rise_high_pe",
           "band_mean_rise_high_pe", "band_surface_rise_high_pe", "slab_band_mean_rise",
           "blok_partition_band", "BlokPartition"]

# coefficients of (q/k) sqrt(kappa l / V)
HIGH_PE_MAX = 2.0 * math.sqrt(2.0 / math.pi)                  # 1.59577
HIGH_PE_MEAN = 4.0 / 3.0 * math.sqrt(2.0 / math.pi)           # 1.06385
# the same as coefficients of q l / (k sqrt(Pe)), Pe = V l / (2 kappa)
HIGH_PE_MAX_PE = 2.0 / math.sqrt(math.pi)                     # 1.12838
HIGH_PE_MEAN_PE = 4.0 / (3.0 * math.sqrt(math.pi))            # 0.75225

_EPSREL = 1e-11
_AHEAD_CUT = 40.0      # sources behind the field point: exp(-2t) k0e(t) drops by > e^-80
                       # over 40 from the near end a, so [a + 40, b] adds < 1e-34 relative


def _check_positive(**kw):
    for name, v in kw.items():
        if not (np.isfinite(v) and v > 0):
            raise ValueError("%s must be positive and finite, got %r" % (name, v))


def peclet(l, V, kappa):
    """Pe = V l / (2 kappa), l the half-width of the band."""
    _check_positive(l=l, V=V, kappa=kappa)
    return V * l / (2.0 * kappa)


def _quad(f, a, b):
    if b <= a:
        return 0.0
    val, _ = quad(f, a, b, epsabs=0.0, epsrel=_EPSREL, limit=400)
    return val


def _behind(a, b, w=None):
    """int_a^b k0e(t) w(t) dt, 0 <= a <= b: sources ahead of the field point (s < 0)."""
    f = k0e if w is None else (lambda t: k0e(t) * w(t))
    return sum(_quad(f, lo, hi) for lo, hi in ((a, min(b, 1.0)), (max(a, 1.0), b)))


def _ahead(a, b, w=None):
    """int_a^b exp(-2t) k0e(t) w(t) dt, 0 <= a <= b: sources behind the field point (s > 0)."""
    b = min(b, a + _AHEAD_CUT)
    if w is None:
        return _quad(lambda t: k0e(t) * math.exp(-2.0 * t), a, b)
    return _quad(lambda t: k0e(t) * math.exp(-2.0 * t) * w(t), a, b)


def _int_g(sa, sb):
    """int_{sa}^{sb} g(s) ds, g(s) = exp(-s) K0(|s|), split at the singularity s = 0."""
    total = 0.0
    if sa < 0.0:                      # the part s in [sa, min(sb, 0)], t = -s
        total += _behind(max(-sb, 0.0), -sa)
    if sb > 0.0:                      # the part s in [max(sa, 0), sb]
        total += _ahead(max(sa, 0.0), sb)
    return total


def _theta(x, pe):
    """dT / (q l / k) at X = x l."""
    return _int_g(pe * (x - 1.0), pe * (x + 1.0)) / (math.pi * pe)


def _theta_mean(pe):
    """mean of theta over the band: 1/(pi Pe) int_{-2Pe}^{2Pe} (1 - |s|/(2 Pe)) g(s) ds (the
    double integral over field point and source reduced to one over s = Pe (x - x'))."""
    S = 2.0 * pe
    w = lambda t: 1.0 - t / S                                   # noqa: E731
    return (_behind(0.0, S, w) + _ahead(0.0, S, w)) / (math.pi * pe)


def band_surface_rise(X, q, l, V, k, kappa):
    """Surface temperature rise dT(X) of Jaeger's moving band (full integral, any Pe).

    X: position(s) in the frame of the source (X > 0 ahead); q flux (power/area), l the
    half-width, V > 0 the speed, k the conductivity, kappa the diffusivity (any consistent
    units).  Returns an array shaped like X (a float for a scalar X)."""
    _check_positive(l=l, k=k)
    pe = peclet(l, V, kappa)
    Xa = np.asarray(X, dtype=float)
    out = np.array([_theta(x, pe) for x in (Xa / l).ravel()]).reshape(Xa.shape)
    out = out * (q * l / k)
    return float(out) if out.ndim == 0 else out


def band_rise_at_depth(X, z, q, l, V, k, kappa):
    """Temperature rise at depth z > 0 below the surface of Jaeger's moving band:
    (q/(pi k)) int_{-l}^{l} exp(-V (X - X')/(2 kappa)) K0(V sqrt((X - X')^2 + z^2)/(2 kappa)) dX'.
    Where a simulation samples the temperature at particle centres half a spacing below the
    surface, this is the field to compare with (the surface rise is its z -> 0 limit)."""
    _check_positive(l=l, k=k, z=z)
    pe = peclet(l, V, kappa)
    zeta = pe * z / l

    def one(x):
        f = lambda s: k0e(math.hypot(s, zeta)) * math.exp(-s - math.hypot(s, zeta))  # noqa: E731
        lo, hi = pe * (x - 1.0), pe * (x + 1.0)
        hi = min(hi, max(lo, 0.0) + _AHEAD_CUT)
        pts = [p for p in (0.0,) if lo < p < hi]
        val, _ = quad(f, lo, hi, points=pts or None, epsabs=0.0, epsrel=1e-10, limit=400)
        return val / (math.pi * pe)

    Xa = np.asarray(X, dtype=float)
    out = np.array([one(x) for x in (Xa / l).ravel()]).reshape(Xa.shape) * (q * l / k)
    return float(out) if out.ndim == 0 else out


def band_max_rise(q, l, V, k, kappa):
    """(X_max, dT_max): the maximum of the full surface rise over the band X in [-l, l].

    dT'(X) is proportional to g(Pe(x+1)) - g(Pe(x-1)), strictly decreasing in X, so dT has
    one maximum, strictly inside (the slope is infinite at both edges).  A Chebyshev grid
    (dense at the edges, where X_max goes at high Pe) brackets it; minimize_scalar(bounded)
    refines it."""
    _check_positive(l=l, k=k)
    pe = peclet(l, V, kappa)
    n = 200
    grid = -np.cos(np.pi * np.arange(n + 1) / n)               # -1 .. 1
    vals = np.array([_theta(x, pe) for x in grid])
    i = int(np.argmax(vals))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, n)]
    res = minimize_scalar(lambda x: -_theta(x, pe), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-12})
    x, th = (res.x, -res.fun) if -res.fun >= vals[i] else (grid[i], vals[i])
    return x * l, th * q * l / k


def band_mean_rise(q, l, V, k, kappa):
    """The mean of the full surface rise over the band, (1/2l) int_{-l}^{l} dT(X) dX."""
    _check_positive(l=l, k=k)
    return _theta_mean(peclet(l, V, kappa)) * q * l / k


def band_surface_rise_high_pe(X, q, l, V, k, kappa):
    """The 1-D (high Pe) limit 2 q sqrt(kappa (l - X) / (pi V)) / k inside the band, 0 ahead
    of it (X > l); behind it (X < -l) the cooling 1-D solution
    2 q sqrt(kappa/(pi V)) (sqrt(l - X) - sqrt(-l - X)) / k."""
    _check_positive(l=l, V=V, k=k, kappa=kappa)
    Xa = np.asarray(X, dtype=float)
    c = 2.0 * q / k * np.sqrt(kappa / (math.pi * V))
    t_in = np.sqrt(np.clip(l - Xa, 0.0, None))
    t_out = np.sqrt(np.clip(-l - Xa, 0.0, None))
    out = c * (t_in - t_out)
    return float(out) if out.ndim == 0 else out


def band_max_rise_high_pe(q, l, V, k, kappa):
    """High-Pe maximum (at the trailing edge X = -l): 2 sqrt(2/pi) (q/k) sqrt(kappa l/V)
    = 1.5958 (q/k) sqrt(kappa l / V) = 1.1284 q l / (k sqrt(Pe)), Pe = V l / (2 kappa)."""
    _check_positive(l=l, V=V, k=k, kappa=kappa)
    return HIGH_PE_MAX * q / k * math.sqrt(kappa * l / V)


def band_mean_rise_high_pe(q, l, V, k, kappa):
    """High-Pe mean over the band, the mean of 2 q sqrt(kappa t/pi)/k over t = (l - X)/V in
    [0, 2l/V]: (4/3) sqrt(2/pi) (q/k) sqrt(kappa l/V) = 1.0638 (q/k) sqrt(kappa l / V)
    = 4/(3 sqrt(pi)) q l / (k sqrt(Pe)) = 0.7523 q l / (k sqrt(Pe)); 2/3 of the maximum."""
    _check_positive(l=l, V=V, k=k, kappa=kappa)
    return HIGH_PE_MEAN * q / k * math.sqrt(kappa * l / V)


def slab_band_mean_rise(q, l, H, k):
    """Mean rise over a STATIONARY band source (flux q, half-width l) on a slab of thickness H
    whose far face is held at the reference temperature, the rest of the heated face insulated
    (2-D steady conduction, exact, by Fourier transform along x):

        dT_mean = (2 q l / (pi k)) int_0^inf sin^2(u) tanh(u H/l) / u^3 du
                = (q H / k) (1 - (7 zeta(3) / pi^3) H/l + ...)   for H << l

    (7 zeta(3)/pi^3 = 0.27138, from int_0^inf (b - tanh b)/b^3 db = 7 zeta(3)/pi^2; the
    rest is exponentially small in l/H).  The thin-slab
    limit is the 1-D R = H/k; for H >> l it grows like ln(H/l) (no steady state on a
    half-space)."""
    _check_positive(l=l, H=H, k=k)
    h = H / l
    # int_0^inf (1 - cos 2u) tanh(h u) / (2 u^3) du; [0, U] directly, then the tail (U, inf)
    # where the non-oscillating part is done directly and the cosine part by QAWF.
    U = max(50.0, 50.0 / h)
    f = lambda u: (math.sin(u) ** 2 * math.tanh(h * u) / u ** 3) if u > 0 else h  # noqa: E731
    edges = np.linspace(0.0, U, int(U / 2.0) + 2)
    head = sum(quad(f, a, b, epsabs=0.0, epsrel=1e-12, limit=200)[0]
               for a, b in zip(edges[:-1], edges[1:]))
    tail_plain = quad(lambda u: math.tanh(h * u) / (2.0 * u ** 3), U, np.inf,
                      epsabs=1e-16, epsrel=1e-12, limit=200)[0]
    tail_cos = quad(lambda u: math.tanh(h * u) / (2.0 * u ** 3), U, np.inf, weight="cos",
                    wvar=2.0, epsabs=1e-16, limit=200)[0]
    return 2.0 * q * l / (math.pi * k) * (head + tail_plain - tail_cos)


BlokPartition = collections.namedtuple("BlokPartition", "f1 f2 R1 R2 dT_mean_per_flux")


def blok_partition_band(l, V, k2, kappa2, R1=None, k1=None, H=None, high_pe=False):
    """Blok's postulate for the partition of the frictional heat of a sliding band contact.

    Body 1 (the slider pad, length 2l) carries the band source at rest relative to itself;
    body 2 (the half-space, k2, kappa2) sees it moving at V.  The total flux q splits into
    f1 q into body 1 and f2 q = (1 - f1) q into body 2, both taken uniform over the band;
    the postulate sets the two MEAN surface temperature rises over the band equal:

        R1 f1 q = R2 f2 q   =>   f1 = R2 / (R1 + R2),

    R_i the mean surface rise of body i per unit flux (temperature / (power/area)).
    R2 = band_mean_rise(1, l, V, k2, kappa2) (Jaeger's full integral; with high_pe=True its
    1-D limit 1.0638 sqrt(kappa2 l / V) / k2).  A stationary band on a half-space has no
    steady state (the 2-D rise grows like ln t), so R1 must come from body 1's geometry:
    R1 a number, or a callable R1(l); or, with k1 and H, the default: body 1 a slab of
    thickness H whose far face is held at the reference temperature (slab_band_mean_rise,
    exact 2-D steady; H/k1 for H << l).

    Assumed: steady state, constant properties, no contact resistance, both flux shares
    uniform over the band (so the temperatures are equal only on average, not pointwise: at
    high Pe body 2 is hotter at the trailing edge), body 2 a half-space insulated outside the
    band.  Returns BlokPartition(f1, f2, R1, R2, dT_mean_per_flux), dT_mean = R1 f1 = R2 f2
    per unit total flux."""
    if R1 is None:
        if k1 is None or H is None:
            raise ValueError("give R1 (number or callable R1(l)) or k1 and H (slab)")
        R1 = slab_band_mean_rise(1.0, l, H, k1)
    elif callable(R1):
        R1 = float(R1(l))
    R1 = float(R1)
    _check_positive(R1=R1)
    R2 = (band_mean_rise_high_pe if high_pe else band_mean_rise)(1.0, l, V, k2, kappa2)
    f1 = R2 / (R1 + R2)
    return BlokPartition(f1, 1.0 - f1, R1, R2, R1 * R2 / (R1 + R2))


def read_scene(outdir):
    """The run of examples/moving-source/in.moving-source in outdir: its parameters (from the lines it prints
    in log.lammps) and the top layer's temperatures at the end (surface.dat), in the frame of
    the source.  Returns a dict: Pe, l, V, q, kappa, k, a, X (um), dT (K)."""
    import re
    log = open(os.path.join(outdir, "log.lammps")).read()
    m = re.search(r"^jaeger: Pe (\S+), l (\S+) um, V (\S+) m/s, q (\S+) nW/um\^2, "
                  r"kappa (\S+) um\^2/us, a (\S+) um, k (\S+) nW/\(um K\)", log, re.M)
    c = re.search(r"^jaeger: source centre (\S+) at time", log, re.M)
    if not (m and c):
        raise ValueError(f"{outdir}/log.lammps: not a finished run of in.moving-source")
    pe, l, V, q, kappa, a, k = (float(v) for v in m.groups())
    rows, block = [], []
    for line in open(os.path.join(outdir, "surface.dat")):
        if line.startswith("#"):
            continue
        f = line.split()
        if len(f) == 3:              # a block's header: step, chunks, total count
            block = []
            rows.append(block)
        else:
            block.append((float(f[1]), float(f[3])))
    x, T = np.array(rows[-1]).T
    return dict(Pe=pe, l=l, V=V, q=q, kappa=kappa, k=k, a=a, X=x - float(c.group(1)),
                dT=T - 300.0)


def compare_scene(run):
    """The run (read_scene) against Jaeger: the maximum of the top layer against the full
    solution at the particles' depth a/2 (the surface of the half-space lies half a spacing
    above them) and at the surface, and the rms of the profile over -3l..2l, relative to the
    maximum.  Returns a dict."""
    q, l, V, k, kappa, a = (run[n] for n in ("q", "l", "V", "k", "kappa", "a"))
    X, dT = run["X"], run["dT"]
    sel = (X > -3 * l) & (X < 2 * l)
    ref = band_rise_at_depth(X[sel], 0.5 * a, q, l, V, k, kappa)
    depth_max = max(band_rise_at_depth(np.linspace(-l, l, 201), 0.5 * a, q, l, V, k, kappa))
    _, surf_max = band_max_rise(q, l, V, k, kappa)
    sim_max = float(dT.max())
    return dict(Pe=run["Pe"], res=l / a, sim_max=sim_max, jaeger_depth_max=depth_max,
                jaeger_surface_max=surf_max, err_max=sim_max / depth_max - 1.0,
                err_surface=sim_max / surf_max - 1.0,
                rms_rel=float(np.sqrt(np.mean((dT[sel] - ref) ** 2)) / depth_max))


def read_blok(outdir):
    """The run of examples/moving-source/in.blok in outdir: the partition of the heat in the
    quasi-steady state (the last third of the run), from the energy the source put in, the
    substrate's m Cp dT and the heat leaving through the pad's held top; and the predictions.
    Returns a dict: Pe, l, H, f2 (measured, into the substrate), f2_blok (Blok's postulate,
    equal mean surface temperatures, no contact resistance: f2 = R1/(R1 + R2), R1 = H/k,
    R2 = band_mean_rise per flux), f2_circuit (the same with the model's own contact: the heat
    enters the pad's bottom layer, half a spacing a/2 of conduction above the substrate's
    surface, whose top layer lies a/2 below it: R2 -> a/(2k) + R2), the closure of the energy
    (source = substrate + held top + the pad's change, relative)."""
    import re
    log = open(os.path.join(outdir, "log.lammps")).read()
    m = re.search(r"^blok: Pe (\S+), l (\S+) um, V (\S+) m/s, q (\S+) nW/um\^2, kappa (\S+) "
                  r"um\^2/us, k (\S+) nW/\(um K\), a (\S+) um, H (\S+) um", log, re.M)
    if not m:
        raise ValueError(f"{outdir}/log.lammps: not a run of in.blok")
    pe, l, V, q, kappa, k, a, H = (float(v) for v in m.groups())
    rows = []
    for line in log[m.end():].splitlines():
        w = line.split()
        if len(w) == 6 and w[0].isdigit():
            rows.append([float(v) for v in w])
    d = np.array(rows)
    part = d[2 * len(d) // 3:]
    src = part[-1, 2] - part[0, 2]
    sub = part[-1, 3] - part[0, 3]
    pad = part[-1, 4] - part[0, 4]
    held = -(part[-1, 5] - part[0, 5])
    R1 = H / k
    R2 = band_mean_rise(1.0, l, V, k, kappa)
    return dict(Pe=pe, l=l, H=H, f2=sub / src, f1_held=held / src,
                f2_blok=R1 / (R1 + R2), f2_circuit=R1 / (R1 + R2 + 0.5 * a / k),
                closure=abs(sub + held + pad - src) / src)


def table(pes):
    """Rows (Pe, X_max/l, max full, max high-Pe, ratio, mean full, mean high-Pe) in q l/k."""
    rows = []
    for pe in pes:
        # l = 1, kappa = 1/2, k = q = 1: V = Pe, the results in units of l and q l / k
        xm, tm = band_max_rise(1.0, 1.0, pe, 1.0, 0.5)
        th = band_max_rise_high_pe(1.0, 1.0, pe, 1.0, 0.5)
        rows.append((pe, xm, tm, th, tm / th, band_mean_rise(1.0, 1.0, pe, 1.0, 0.5),
                     band_mean_rise_high_pe(1.0, 1.0, pe, 1.0, 0.5)))
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--pe", type=float, nargs="+", default=[0.3, 1, 3, 10, 30],
                   help="Peclet numbers V l / (2 kappa) (0.3 1 3 10 30)")
    a = p.parse_args(argv)
    if any(not (pe > 0 and np.isfinite(pe)) for pe in a.pe):
        p.error("--pe must be positive")
    print("Jaeger moving band, half-width l, Pe = V l/(2 kappa); dT in q l / k")
    print("%8s %9s %11s %11s %9s %11s %11s" % ("Pe", "X_max/l", "max full", "max hi-Pe",
                                              "full/hi", "mean full", "mean hi-Pe"))
    for r in table(a.pe):
        print("%8g %9.5f %11.6f %11.6f %9.5f %11.6f %11.6f" % r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
