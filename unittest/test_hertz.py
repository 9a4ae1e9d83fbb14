#!/usr/bin/python3
"""Tests of the Hertz analysis (python/tribo_sph/hertz.py) on synthetic pressures with known
answers.

    /usr/bin/python3 unittest/test_hertz.py

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import math
import sys
import unittest

import numpy as np
from tribo_sph import hertz


def cell_exact(x, a, b, p0):
    """Hertz's line pressure averaged over [x - a/2, x + a/2] in closed form."""
    def prim(u):
        u = np.clip(u / b, -1.0, 1.0)
        return 0.5 * b * (u * np.sqrt(1.0 - u * u) + np.arcsin(u))
    return p0 * (prim(x + 0.5 * a) - prim(x - 0.5 * a)) / a


PAR = {"R": 40.0, "Estar": 1.0e8, "a": 0.5, "ly": 1.5, "x_axis": 10.0}


def line_face(pressure, ny=3):
    """Atoms of a face with ny rows along y, columns from -20 to 20, the touching ones."""
    cols = np.arange(-20, 21)
    p = pressure(cols * PAR["a"])
    keep = p > 0
    x = np.repeat(PAR["x_axis"] + cols[keep] * PAR["a"], ny)
    return x, np.zeros_like(x), np.repeat(p[keep], ny)


class TestClosedForms(unittest.TestCase):
    def test_line(self):
        # F = integral of p0 sqrt(1 - x^2/b^2) = pi b p0 / 2, and b^2 = 4 F R / (pi E*)
        b, p0 = hertz.hertz_line(2.0e6, 40.0, 1.0e8)
        self.assertAlmostEqual(math.pi * b * p0 / 2.0, 2.0e6, delta=1e-6)
        self.assertAlmostEqual(b * b, 4.0 * 2.0e6 * 40.0 / (math.pi * 1.0e8), delta=1e-12)

    def test_point(self):
        # F = integral over the disc = 2 pi b^2 p0 / 3, and b^3 = 3 F R / (4 E*)
        b, p0 = hertz.hertz_point(3.0e7, 40.0, 1.0e8)
        self.assertAlmostEqual(2.0 * math.pi * b * b * p0 / 3.0, 3.0e7, delta=1e-5)
        self.assertAlmostEqual(b ** 3, 3.0 * 3.0e7 * 40.0 / 4.0e8, delta=1e-9)

    def test_cell_mean(self):
        # 16 midpoints per cell against the closed form, within 1e-3 of p0 (the square-root
        # edge is the worst cell)
        b, p0, a = 2.3, 5.0, 0.5
        x = np.arange(-6, 7) * a
        got = hertz.cell_mean(hertz.hertz_profile(b, p0), x, a, 2)
        self.assertLess(np.abs(got - cell_exact(x, a, b, p0)).max(), 1e-3 * p0)


class TestCompareLine(unittest.TestCase):
    def hertz_for(self, force):
        return hertz.hertz_line(force, PAR["R"], PAR["Estar"])

    def test_exact_hertz_gives_no_error(self):
        # the cells of a Hertz contact of half-width 3.3 a, in closed form
        b = 3.3 * PAR["a"]
        force = math.pi * PAR["Estar"] * b * b / (4.0 * PAR["R"])
        _, p0 = self.hertz_for(force)
        x, y, p = line_face(lambda u: cell_exact(u, PAR["a"], b, p0))
        r = hertz.compare(x, y, p, dict(PAR, dim=2))
        self.assertAlmostEqual(r["F"] / force, 1.0, delta=1e-9)
        self.assertAlmostEqual(r["b_moment"] / r["b"], 1.0, delta=1e-3)
        self.assertAlmostEqual(r["peak"] / r["p0"], 1.0, delta=1e-3)
        self.assertLess(r["profile_rms"], 1e-3)
        self.assertEqual(r["columns"], 7)

    def test_parabolic_profile_is_caught(self):
        # p = p1 (1 - x^2/c^2) with the same load: flatter edges, more peaked; the analysis must
        # see it (second moment c^2/5 against Hertz's b^2/4)
        c = 3.3 * PAR["a"]
        x, y, p = line_face(lambda u: np.clip(1.0 - (u / c) ** 2, 0.0, None) * 1e6)
        r = hertz.compare(x, y, p, dict(PAR, dim=2))
        self.assertGreater(abs(r["b_moment"] / r["b"] - 1.0) + abs(r["peak"] / r["p0"] - 1.0),
                           0.02)
        self.assertGreater(r["profile_rms"], 0.02)


class TestComparePoint(unittest.TestCase):
    def face(self, pressure):
        i, j = np.meshgrid(np.arange(-12, 13), np.arange(-12, 13), indexing="ij")
        a = PAR["a"]
        sites = np.stack([i.ravel(), j.ravel()], axis=1) * a
        p = pressure(sites)
        keep = p > 0
        return (PAR["x_axis"] + sites[keep, 0], PAR["x_axis"] + sites[keep, 1], p[keep])

    def test_fine_hertz_gives_no_error(self):
        # Hertz's cells by 64 points per side: the analysis (16) agrees to its quadrature
        b = 4.2 * PAR["a"]
        force = 4.0 * PAR["Estar"] * b ** 3 / (3.0 * PAR["R"])
        _, p0 = hertz.hertz_point(force, PAR["R"], PAR["Estar"])
        x, y, p = self.face(lambda s: hertz.cell_mean(hertz.hertz_profile(b, p0), s,
                                                      PAR["a"], 3, n=64))
        r = hertz.compare(x, y, p, dict(PAR, dim=3))
        self.assertAlmostEqual(r["F"] / force, 1.0, delta=2e-3)
        self.assertAlmostEqual(r["b_moment"] / r["b"], 1.0, delta=2e-3)
        self.assertAlmostEqual(r["peak"] / r["p0"], 1.0, delta=2e-3)
        self.assertLess(r["profile_rms"], 2e-3)

    def test_uniform_pressure_is_caught(self):
        # a flat punch's uniform pressure over a disc of 4 a: far from Hertz's profile
        x, y, p = self.face(lambda s: np.where(np.hypot(s[:, 0], s[:, 1]) < 2.0, 1e6, 0.0))
        r = hertz.compare(x, y, p, dict(PAR, dim=3))
        self.assertGreater(r["profile_rms"], 0.1)


if __name__ == "__main__":
    from tribo_sph.testing import main
    sys.exit(main(__name__))
