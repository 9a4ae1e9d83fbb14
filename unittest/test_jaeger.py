#!/usr/bin/python3
"""Tests of python/tribo_sph/jaeger.py, Jaeger's moving band heat source, against checks that
do not share its quadrature: the high-Peclet asymptotics, the far field of a line source, a
brute-force midpoint sum, the shape of dT(X), the 1-D high-Pe constants, Blok's partition.

    cd /work/main && PYTHONPATH=python /usr/bin/python3 unittest/test_jaeger.py

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import math
import sys
import unittest

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import k0, k0e, k1

from tribo_sph import jaeger as jg

# iron-like numbers, SI (any consistent units would do: the module works in x = X/l)
Q = 2.0e9          # W/m^2
L = 5.0e-6         # m, half-width
K = 80.0           # W/(m K)
KAPPA = 2.3e-5     # m^2/s
UNIT = Q * L / K   # q l / k, K


def speed(pe):
    """V for Pe = V l / (2 kappa)."""
    return 2.0 * KAPPA * pe / L


def g(u):
    """exp(-u) K0(|u|), straight from k0 (not k0e): the check of the module's k0e form."""
    return math.exp(-u) * k0(abs(u))


def g2(u):
    """d^2/du^2 of exp(-u) K0(|u|) (K0' = -K1, K1' = -K0 - K1/s), u != 0."""
    if u > 0:
        return math.exp(-u) * (2 * k0(u) + 2 * k1(u) + k1(u) / u)
    s = -u
    return math.exp(s) * (2 * k0(s) - 2 * k1(s) + k1(s) / s)


def max_ratio(pe):
    """1 - dT_max(full) / dT_max(high Pe)."""
    V = speed(pe)
    return 1.0 - jg.band_max_rise(Q, L, V, K, KAPPA)[1] / jg.band_max_rise_high_pe(Q, L, V, K,
                                                                                  KAPPA)


def sigma_star(pe):
    """High-Pe position of the maximum, sigma = Pe (X_max/l + 1), from the leading-order
    stationarity condition exp(-2 s) k0e(s) = sqrt(pi / (2 S)), S = 2 Pe."""
    S = 2.0 * pe
    return brentq(lambda s: math.exp(-2 * s) * k0e(s) - math.sqrt(math.pi / (2 * S)), 1e-9, 30)


class TestHighPe(unittest.TestCase):
    """(1) the full maximum and mean tend to the 1-D (high Pe) ones.

    At the field point X = -l + sigma l/Pe the sources ahead of it contribute
    int_0^{S-sigma} k0e = sqrt(2 pi (S - sigma)) - 1 + sqrt(pi/2)/(4 sqrt S) + O(S^-3/2)
    (int_0^inf (k0e(t) - sqrt(pi/(2t))) dt = -1) and those behind it
    int_0^sigma exp(-2t) k0e = 1 - T(sigma), T(sigma) = int_sigma^inf exp(-2t) k0e dt.
    Maximising over sigma gives the relative shortfall of the maximum
        r = sigma*/(2S) + T(sigma*)/sqrt(2 pi S) - 1/(8S) + O(sigma*^2/S^2),
    of order ln(Pe)/Pe (sigma* ~ ln(S)/4): it falls between Pe = 30 and 100 by more than
    sqrt(100/30) and less than 100/30.  The same expansion of the triangle-weighted integral
    of the mean gives mean/mean_1D - 1 = 3/(16 Pe) - 1/(4 sqrt(pi) Pe^1.5) + O(Pe^-2)
    (int_0^inf t exp(-2t) k0e dt = 1/3 and the regularised int t k0e = 1/3)."""

    def test_max_tends_to_high_pe(self):
        r = {}
        for pe in (30.0, 100.0):
            S = 2.0 * pe
            r[pe] = max_ratio(pe)
            s = sigma_star(pe)
            T = quad(lambda t: math.exp(-2 * t) * k0e(t), s, np.inf, epsrel=1e-12)[0]
            pred = s / (2 * S) + T / math.sqrt(2 * math.pi * S) - 1 / (8 * S)
            # the neglected terms are O(sigma*^2 / S^2), sigma* ~ 1 here (measured: 0.08/S^2
            # at Pe 30, 0.14/S^2 at Pe 100); pred itself is 0.97 % and 0.36 %
            self.assertLess(abs(r[pe] - pred), 0.5 / S ** 2, (pe, r[pe], pred))
            self.assertGreater(r[pe], 0.0)                      # the full one is lower
        self.assertLess(r[30.0], 0.011)
        self.assertLess(r[100.0], 0.004)
        fall = r[30.0] / r[100.0]
        self.assertGreater(fall, math.sqrt(100 / 30.0))         # faster than 1/sqrt(Pe)
        self.assertLess(fall, 100 / 30.0)                       # slower than 1/Pe (the log)

    def test_xmax_high_pe(self):
        for pe in (30.0, 100.0):
            xm = jg.band_max_rise(Q, L, speed(pe), K, KAPPA)[0] / L
            pred = sigma_star(pe) / pe                          # l + X_max, in l
            # the stationarity condition's right side is k0e(S - sigma) = sqrt(pi/(2S))
            # (1 + O(sigma/S)): a relative shift of sigma* of O(1/S)
            self.assertLess(abs((xm + 1) / pred - 1), 1.0 / (2 * pe), (pe, xm, pred))

    def test_mean_tends_to_high_pe(self):
        for pe in (10.0, 30.0, 100.0):
            V = speed(pe)
            m = jg.band_mean_rise(Q, L, V, K, KAPPA) / jg.band_mean_rise_high_pe(Q, L, V, K,
                                                                                 KAPPA) - 1
            pred = 3 / (16 * pe) - 1 / (4 * math.sqrt(math.pi) * pe ** 1.5)
            # next term O(1/Pe^2): measured 0.0176/Pe^2 from Pe 10 to 1000
            self.assertLess(abs(m - pred), 0.05 / pe ** 2, (pe, m, pred))
            self.assertGreater(m, 0.0)                          # the full mean is higher


class TestLineSource(unittest.TestCase):
    """(2) far from the band (|X| >> l) it acts as a line source of strength Q = 2 q l:
    dT_line = (Q / (pi k)) exp(-u) K0(|u|), u = V X / (2 kappa) (the half-space line source,
    twice the full-space Q/(2 pi k) since all the heat goes into z < 0).  Taylor expansion
    of the kernel over X' in [-l, l]: dT/dT_line - 1 = (Pe^2/6) g''(u)/g(u) + O(Pe^4 g''''/g),
    u = Pe X/l.  The remainder, (Pe^4/120) g''''/g, is 3.5 (second-order term)^2 on the
    power-law branch behind (g ~ |u|^-1/2) and 0.3 of it on the exponential branch ahead
    (g ~ exp(-2u)); measured at most 3.94 (u = -0.75, between the two): bound 5."""

    def test_far_field(self):
        for pe in (0.05, 0.1, 0.3):
            V = speed(pe)
            for x in (-40.0, -15.0, 10.0, 15.0):
                u = pe * x
                line = 2 * Q * L / (math.pi * K) * g(u)
                full = jg.band_surface_rise(x * L, Q, L, V, K, KAPPA)
                second = pe ** 2 / 6 * g2(u) / g(u)
                rel = full / line - 1
                self.assertGreater(rel * second, 0.0, (pe, x, rel, second))
                self.assertLess(abs(rel - second), 5 * second ** 2 + 1e-12,
                                (pe, x, rel, second))

    def test_not_twice(self):
        # the full-space strength Q/(2 pi k) would be off by 2: make sure the test can see it
        pe, x = 0.1, -40.0
        full = jg.band_surface_rise(x * L, Q, L, speed(pe), K, KAPPA)
        self.assertGreater(full / (2 * Q * L / (2 * math.pi * K) * g(pe * x)), 1.9)


class TestBruteForce(unittest.TestCase):
    """(3) the integral against a midpoint sum over X' (N cells) of the dimensional kernel
    exp(-V(X-X')/(2 kappa)) K0(V|X-X'|/(2 kappa)), with the singular part -ln|u| subtracted
    and integrated analytically when X is in the band.  The remainder is continuous with a
    u ln|u| term, so the midpoint error is O(h^2 ln h): measured at most 6e-11 at N = 400000
    (Pe 0.3 .. 3), checked to 1e-8."""

    N = 400000

    def brute(self, X, pe):
        V = speed(pe)
        a = V / (2 * KAPPA)
        h = 2 * L / self.N
        Xp = -L + (np.arange(self.N) + 0.5) * h
        u = a * (X - Xp)
        F = np.exp(-u) * k0(np.abs(u))
        if -L < X < L:
            self.assertGreater(np.min(np.abs(u)), 0.0)
            F = F + np.log(np.abs(u))

            def ilog(d):                     # int_0^d ln(a t) dt
                return d * math.log(a * d) - d if d > 0 else 0.0
            sing = -(ilog(X + L) + ilog(L - X))
        else:
            sing = 0.0
        return Q / (math.pi * K) * (np.sum(F) * h + sing)

    def test_midpoint(self):
        for pe in (0.3, 1.0, 3.0):
            for x in (-1.5, -0.73, 0.0, 0.41, 1.2):
                b = self.brute(x * L, pe)
                f = jg.band_surface_rise(x * L, Q, L, speed(pe), K, KAPPA)
                self.assertLess(abs(f / b - 1), 1e-8, (pe, x, f, b))

    def test_array(self):
        X = np.array([[-2.0, 0.0], [0.5, 3.0]]) * L
        out = jg.band_surface_rise(X, Q, L, speed(1.0), K, KAPPA)
        self.assertEqual(out.shape, (2, 2))
        self.assertAlmostEqual(out[1, 0], jg.band_surface_rise(0.5 * L, Q, L, speed(1.0), K,
                                                               KAPPA), delta=1e-12 * UNIT)


class TestShape(unittest.TestCase):
    """(4) dT(X) rises from far behind to one maximum behind the centre, then falls ahead;
    the maximum moves to the trailing edge -l as Pe grows and to the centre as Pe -> 0."""

    PES = (0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)

    def test_xmax(self):
        xs = [jg.band_max_rise(Q, L, speed(pe), K, KAPPA)[0] / L for pe in self.PES]
        for pe, x in zip(self.PES, xs):
            self.assertTrue(-1.0 < x < 0.0, (pe, x))
        self.assertTrue(all(b < a for a, b in zip(xs, xs[1:])), xs)   # toward -l with Pe
        self.assertGreater(xs[0], -0.1)                    # Pe = 0.01: near the centre
        self.assertLess(xs[-1] + 1, 0.02)                  # Pe = 100: near the trailing edge

    def test_xmax_stationary(self):
        # dT' ~ g(Pe(x+1)) - g(Pe(x-1)): its root, by brentq, is the maximum
        for pe in (0.1, 1.0, 10.0, 100.0):
            V = speed(pe)
            root = brentq(lambda x: g(pe * (x + 1)) - g(pe * (x - 1)), -1 + 1e-12, 1 - 1e-12,
                          xtol=1e-15)
            xm, tm = jg.band_max_rise(Q, L, V, K, KAPPA)
            self.assertLess(abs(xm / L - root), 1e-5, (pe, xm / L, root))
            troot = jg.band_surface_rise(root * L, Q, L, V, K, KAPPA)
            self.assertLess(abs(tm / troot - 1), 1e-9, (pe, tm, troot))

    def test_profile(self):
        for pe in (0.3, 3.0, 30.0):
            V = speed(pe)
            xm = jg.band_max_rise(Q, L, V, K, KAPPA)[0] / L
            behind = np.linspace(-20.0, xm, 60)
            ahead = np.linspace(xm, 20.0, 60)
            tb = jg.band_surface_rise(behind * L, Q, L, V, K, KAPPA)
            ta = jg.band_surface_rise(ahead * L, Q, L, V, K, KAPPA)
            self.assertTrue(np.all(np.diff(tb) > 0), pe)   # rising toward the maximum
            # falling ahead of it, like exp(-2 Pe X/l): at Pe 30 it underflows to 0 beyond
            # X ~ 13 l (exp(-2 * 30 * 12) < 1e-308), so strictly only where representable
            live = ta > 1e-300
            self.assertTrue(np.all(np.diff(ta) <= 0), pe)
            self.assertTrue(np.all(np.diff(ta[live]) < 0), pe)
            self.assertGreater(np.sum(live), 25)
            self.assertTrue(np.all(ta >= 0))
            for d in (0.5, 1.0, 2.0, 5.0):                 # ahead is cooler than behind
                self.assertLess(jg.band_surface_rise(d * L, Q, L, V, K, KAPPA),
                                jg.band_surface_rise(-d * L, Q, L, V, K, KAPPA))
        # far ahead it dies off like exp(-2 u) / sqrt(u): at Pe 3, 10 l ahead, u = 30
        self.assertLess(jg.band_surface_rise(10 * L, Q, L, speed(3.0), K, KAPPA), 1e-20 * UNIT)

    def test_bad_input(self):
        for bad in (0.0, -1.0, float("nan")):
            with self.assertRaises(ValueError):
                jg.band_surface_rise(0.0, Q, L, bad, K, KAPPA)
            with self.assertRaises(ValueError):
                jg.band_max_rise(Q, bad, 1.0, K, KAPPA)


class TestHighPeConstants(unittest.TestCase):
    """(5) the 1-D constants: max 2 sqrt(2/pi) = 1.5958 and mean (4/3) sqrt(2/pi) = 1.0638
    times (q/k) sqrt(kappa l/V); i.e. 2/sqrt(pi) and 4/(3 sqrt(pi)) times q l/(k sqrt(Pe))."""

    def test_mean_constant(self):
        for pe in (0.5, 7.0, 300.0):
            V = speed(pe)
            one_d = lambda X: 2 * Q * math.sqrt(KAPPA * (L - X) / (math.pi * V)) / K  # noqa
            mean = quad(one_d, -L, L, epsabs=0.0, epsrel=1e-13)[0] / (2 * L)
            self.assertAlmostEqual(jg.band_mean_rise_high_pe(Q, L, V, K, KAPPA) / mean, 1.0,
                                   places=11)
            mx = one_d(-L)                                  # heated for 2l/V
            self.assertAlmostEqual(jg.band_max_rise_high_pe(Q, L, V, K, KAPPA) / mx, 1.0,
                                   places=12)
            hp = jg.band_surface_rise_high_pe(np.array([-L, 0.3 * L]), Q, L, V, K, KAPPA)
            self.assertAlmostEqual(hp[0] / mx, 1.0, places=12)
            self.assertAlmostEqual(hp[1] / one_d(0.3 * L), 1.0, places=12)
            unit_pe = Q * L / (K * math.sqrt(pe))
            self.assertAlmostEqual(jg.band_max_rise_high_pe(Q, L, V, K, KAPPA) / unit_pe,
                                   1.1283792, places=6)
            self.assertAlmostEqual(jg.band_mean_rise_high_pe(Q, L, V, K, KAPPA) / unit_pe,
                                   0.7522528, places=6)
        self.assertAlmostEqual(jg.HIGH_PE_MAX, 1.5957691, places=6)
        self.assertAlmostEqual(jg.HIGH_PE_MEAN, 1.0638461, places=6)
        self.assertAlmostEqual(jg.HIGH_PE_MEAN / jg.HIGH_PE_MAX, 2.0 / 3.0, places=14)

    def test_full_mean_is_mean_of_profile(self):
        # band_mean_rise uses the triangle-weighted single integral; average the profile
        for pe in (0.3, 3.0):
            V = speed(pe)
            f = lambda X: jg.band_surface_rise(X, Q, L, V, K, KAPPA)    # noqa: E731
            avg = quad(f, -L, L, epsabs=0.0, epsrel=1e-10, limit=200)[0] / (2 * L)
            self.assertLess(abs(jg.band_mean_rise(Q, L, V, K, KAPPA) / avg - 1), 1e-8, pe)


class TestBlok(unittest.TestCase):
    def test_partition(self):
        V = speed(5.0)
        R2 = jg.band_mean_rise(1.0, L, V, K, KAPPA)
        p = jg.blok_partition_band(L, V, K, KAPPA, R1=R2 / 3.0)
        self.assertAlmostEqual(p.f1, 0.75, places=12)
        self.assertAlmostEqual(p.f1 + p.f2, 1.0, places=14)
        self.assertAlmostEqual(p.R1 * p.f1 / (p.R2 * p.f2), 1.0, places=12)   # equal means
        self.assertAlmostEqual(p.dT_mean_per_flux / (p.R1 * p.f1), 1.0, places=12)
        pc = jg.blok_partition_band(L, V, K, KAPPA, R1=lambda l: l / K)
        self.assertAlmostEqual(pc.R1, L / K, delta=1e-15 * L / K)
        ph = jg.blok_partition_band(L, V, K, KAPPA, R1=1e-8, high_pe=True)
        self.assertAlmostEqual(ph.R2, jg.HIGH_PE_MEAN / K * math.sqrt(KAPPA * L / V),
                               delta=1e-12 * ph.R2)
        with self.assertRaises(ValueError):
            jg.blok_partition_band(L, V, K, KAPPA)
        with self.assertRaises(ValueError):
            jg.blok_partition_band(L, V, K, KAPPA, R1=0.0)

    def test_slab(self):
        # thin slab: R1 -> H/k1 (1 - (7 zeta(3)/pi^3) H/l), exponentially small rest
        c = 7 * 1.2020569031595942 / math.pi ** 3
        for h in (0.01, 0.1, 0.2):
            R = jg.slab_band_mean_rise(1.0, L, h * L, 30.0)
            self.assertAlmostEqual((1 - R / (h * L / 30.0)) / h, c, places=6)
        p = jg.blok_partition_band(L, speed(5.0), K, KAPPA, k1=30.0, H=0.01 * L)
        self.assertAlmostEqual(p.R1, jg.slab_band_mean_rise(1.0, L, 0.01 * L, 30.0), places=20)
        # thick slab: no steady state on a half-space, the rise keeps growing like
        # (2 l / (pi k1)) ln H (the 1/u range 1/h < u < 1 of the integrand); measured slope
        # over H/l 10 .. 30: 0.9989 of it, 30 .. 100: 0.99988
        r = [jg.slab_band_mean_rise(1.0, L, h * L, 30.0) for h in (10.0, 30.0, 100.0)]
        slope = 2 * L / (math.pi * 30.0)
        self.assertAlmostEqual((r[1] - r[0]) / math.log(3.0) / slope, 1.0, delta=3e-3)
        self.assertAlmostEqual((r[2] - r[1]) / math.log(10 / 3.0) / slope, 1.0, delta=3e-4)


if __name__ == "__main__":
    from tribo_sph.testing import main
    sys.exit(main(__name__))
