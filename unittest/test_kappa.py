#!/usr/bin/python3
"""Tests of the rough-contact tools (python/tribo_sph/kappa.py) against closed forms and
against independent evaluations.

    /usr/bin/python3 unittest/test_kappa.py

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import math
import os
import sys
import tempfile
import unittest

import numpy as np
from scipy import integrate
from tribo_sph import kappa, rough


class TestWestergaard(unittest.TestCase):
    """The transcription of Westergaard's solution against properties it must have."""

    E, A, LAM = 2.0e8, 0.05, 100.0

    def test_profile_carries_the_load(self):
        # the contact pressure integrates to the mean pressure times the period
        pw = math.pi * self.E * self.A / self.LAM
        for s in (0.02, 0.3, 0.8):
            c, prof = kappa.westergaard(s * pw, self.E, self.A, self.LAM)
            force, _ = integrate.quad(prof, -c, c, limit=200)
            self.assertAlmostEqual(force / (s * pw * self.LAM), 1.0, delta=1e-6)

    def test_small_loads_are_hertz_line_contacts(self):
        # a crest of curvature 1/R = A (2 pi / lambda)^2 under the load p lambda per length:
        # Hertz's half-width sqrt(4 F R / (pi E*)) as p / p_W -> 0
        pw = math.pi * self.E * self.A / self.LAM
        p = 1e-5 * pw
        c, _ = kappa.westergaard(p, self.E, self.A, self.LAM)
        radius = 1.0 / (self.A * (2.0 * math.pi / self.LAM) ** 2)
        b = math.sqrt(4.0 * p * self.LAM * radius / (math.pi * self.E))
        self.assertAlmostEqual(c / b, 1.0, delta=1e-4)

    def test_full_contact_limit_and_bad_loads(self):
        pw = math.pi * self.E * self.A / self.LAM
        c, _ = kappa.westergaard(0.999999 * pw, self.E, self.A, self.LAM)
        self.assertAlmostEqual(c / (0.5 * self.LAM), 1.0, delta=1e-3)
        for bad in (0.0, -1.0, pw, 2.0 * pw):
            with self.assertRaises(ValueError):
                kappa.westergaard(bad, self.E, self.A, self.LAM)


def read_face(path, n):
    """The data file's rows (id type q x y z) and its charges on the n x n grid."""
    body = open(path).read().split("Atoms # charge\n\n")[1]
    rows = np.array([[float(v) for v in ln.split()] for ln in body.split("\n") if ln.strip()])
    h = np.zeros((n, n))
    ids = rows[:, 0].astype(int) - 1
    h[ids // n, ids % n] = rows[:, 2]
    return rows, h


class TestFaces(unittest.TestCase):
    def test_rms_gradient_of_sinusoids(self):
        # h = A cos(q x) (+ B sin(k y)): g^2 = (A q)^2 / 2 (+ (B k)^2 / 2)
        n, a = 64, 0.5
        x = np.arange(n) * a
        q, k = 2 * math.pi * 3 / (n * a), 2 * math.pi * 5 / (n * a)
        h1 = 0.2 * np.cos(q * x)
        self.assertAlmostEqual(kappa.rms_gradient(h1, a), 0.2 * q / math.sqrt(2), delta=1e-12)
        h2 = 0.2 * np.cos(q * x)[:, None] + 0.1 * np.sin(k * x)[None, :]
        g = math.sqrt((0.2 * q) ** 2 / 2 + (0.1 * k) ** 2 / 2)
        self.assertAlmostEqual(kappa.rms_gradient(h2, a), g, delta=1e-12)

    def test_rms_gradient_against_finite_differences(self):
        # a face of long wavelengths only: central differences converge to the spectral value
        h = rough.self_affine(256, 128.0, 0.8, 1.0, 64.0, 32.0, seed=3)
        dx = (np.roll(h, -1, 0) - np.roll(h, 1, 0)) / 1.0
        dy = (np.roll(h, -1, 1) - np.roll(h, 1, 1)) / 1.0
        g_fd = math.sqrt(np.mean(dx ** 2 + dy ** 2))
        self.assertAlmostEqual(g_fd / kappa.rms_gradient(h, 0.5), 1.0, delta=0.01)

    def test_written_face(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "face.data")
            self.assertEqual(kappa.main(["rough", path, "--n", "32", "--short", "0.125",
                                         "--gradient", "0.2", "--seed", "4"]), 0)
            rows, h = read_face(path, 32)
            self.assertEqual(len(rows), 32 * 32)
            self.assertAlmostEqual(rows[:, 2].max(), 0.0, delta=1e-12)
            # the charges are the face's heights less their maximum: their gradient is g
            ids = rows[:, 0].astype(int) - 1
            self.assertAlmostEqual(kappa.rms_gradient(h - h.mean(), 0.5), 0.2, delta=1e-9)
            self.assertTrue(np.allclose(rows[:, 3], (ids // 32) * 0.5))
            self.assertTrue(np.allclose(rows[:, 4], (ids % 32) * 0.5))

    def test_resampled_face_is_the_same_face(self):
        # drawn on 32^2 and resampled on 64^2: the coarse points are the coarse face
        with tempfile.TemporaryDirectory() as d:
            coarse, fine = os.path.join(d, "c.data"), os.path.join(d, "f.data")
            self.assertEqual(kappa.main(["rough", coarse, "--n", "32", "--short", "0.125"]), 0)
            self.assertEqual(kappa.main(["rough", fine, "--n", "64", "--base", "32",
                                         "--short", "0.125", "--a", "0.25"]), 0)
            hc, hf = read_face(coarse, 32)[1], read_face(fine, 64)[1]
            # the same side (32 x 0.5 = 64 x 0.25) and gradient: equal heights at shared sites
            self.assertTrue(np.allclose(hf[::2, ::2] - hf[::2, ::2].mean(),
                                        hc - hc.mean(), atol=1e-9 * np.abs(hc).max()))

    def test_bad_options_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "x.data")
            for argv in (["wavy", path, "--n", "4"], ["wavy", path, "--amplitude", "-1"],
                         ["rough", path, "--gradient", "0"], ["rough", path, "--n", "32",
                                                               "--base", "64"],
                         ["rough", path, "--n", "32", "--short", "0.01"],
                         ["rough", os.path.join(d, "no", "x.data")], ["glue"], []):
                self.assertEqual(kappa.main(argv), 2, argv)
            self.assertFalse(os.path.exists(path))


if __name__ == "__main__":
    from tribo_sph.testing import main
    sys.exit(main(__name__))
