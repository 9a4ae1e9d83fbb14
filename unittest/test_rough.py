#!/usr/bin/python3
"""Tests of python/tribo_sph/rough.py, the self-affine rough faces and the data file of two
rough bodies: the rms and the spectrum against the requested ones (the power-law exponent
fitted inside the band, no power outside it), the seed, the bodies' gap, bad parameters.

    cd /work/main && PYTHONPATH=python /usr/bin/python3 unittest/test_rough.py

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import io
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
from scipy.spatial import cKDTree

from tribo_sph import rough


class Profile(unittest.TestCase):
    """A ridged face: a profile h(x), C(q) ~ q^-(1 + 2H)."""

    def setUp(self):
        self.n, self.length = 256, 128.0
        self.h = rough.self_affine(self.n, self.length, 0.7, 0.5, 64.0, 4.0, seed=3, ridged=True)

    def test_rms_and_mean(self):
        self.assertAlmostEqual(np.sqrt(np.mean(self.h ** 2)), 0.5, places=12)
        self.assertAlmostEqual(self.h.mean(), 0.0, places=12)

    def test_spectrum_is_the_power_law_in_the_band_and_zero_outside(self):
        q, c = rough.spectrum(self.h, self.length, ridged=True)
        self.assertAlmostEqual(rough.fitted_exponent(q, c, 64.0, 4.0), -(1.0 + 2.0 * 0.7),
                               places=9)
        qlo, qhi = 2 * np.pi / 64.0, 2 * np.pi / 4.0
        outside = (q < qlo * (1 - 1e-9)) | (q > qhi * (1 + 1e-9))
        self.assertTrue(outside.any())
        self.assertLess(c[outside].max(), 1e-20 * c.max())

    def test_the_seed_sets_the_face(self):
        again = rough.self_affine(self.n, self.length, 0.7, 0.5, 64.0, 4.0, seed=3, ridged=True)
        other = rough.self_affine(self.n, self.length, 0.7, 0.5, 64.0, 4.0, seed=4, ridged=True)
        np.testing.assert_array_equal(self.h, again)
        self.assertGreater(np.abs(self.h - other).max(), 0.1)


class Face(unittest.TestCase):
    """A 2-D face, C(q) ~ q^-(2 + 2H), averaged over rings."""

    def test_rms_and_spectrum(self):
        n, length, hurst = 128, 64.0, 0.8
        h = rough.self_affine(n, length, hurst, 0.3, 32.0, 2.0, seed=11)
        self.assertAlmostEqual(np.sqrt(np.mean(h ** 2)), 0.3, places=12)
        q, c = rough.spectrum(h, length)
        # the rings and the real part taken by the inverse transform scatter the ring
        # means: the exponent to 0.1
        self.assertAlmostEqual(rough.fitted_exponent(q, c, 32.0, 2.0), -(2.0 + 2.0 * hurst),
                               delta=0.1)
        qhi = 2 * np.pi / 2.0
        self.assertLess(c[q > 1.2 * qhi].max(), 1e-20 * c.max())


class Resample(unittest.TestCase):
    """The same face on a lattice of half the spacing: equal at the coarse points, with the
    same rms (band-limited: no power at the coarse Nyquist wavelength)."""

    def test_profile_and_face(self):
        for ridged, n in ((True, 64), (False, 32)):
            h = rough.self_affine(n, 32.0, 0.8, 0.4, 32.0, 2.0 * 32.0 / n * 2, seed=1,
                                  ridged=ridged)
            f = rough.resample(h, 2 * n)
            coarse = f[::2] if ridged else f[::2, ::2]
            self.assertLess(np.abs(coarse - h).max(), 1e-14)
            self.assertAlmostEqual(np.sqrt(np.mean(f ** 2)), 0.4, places=12)


class Bodies(unittest.TestCase):
    def test_the_closest_pair_is_the_gap_and_the_types(self):
        a, nx, ny = 0.5, 32, 4
        h = rough.self_affine(nx, nx * a, 0.8, 0.4, nx * a, 4 * a, seed=1, ridged=True)
        h2 = rough.self_affine(nx, nx * a, 0.8, 0.4, nx * a, 4 * a, seed=2, ridged=True)
        hs, hu = np.repeat(h[:, None], ny, 1), np.repeat(h2[:, None], ny, 1)
        pos, typ = rough.bodies(a, nx, ny, 6, 6, hs, -hu, a)
        pos = rough.close_gap(pos, typ, a, nx * a, ny * a)
        sub, sl = pos[typ <= rough.SUBSTRATE], pos[typ >= rough.SLIDER]
        box = [nx * a, ny * a, 1e6]
        tree = cKDTree(np.column_stack([sub[:, 0] % box[0], sub[:, 1] % box[1], sub[:, 2]]),
                       boxsize=box)
        d, _ = tree.query(np.column_stack([sl[:, 0] % box[0], sl[:, 1] % box[1], sl[:, 2]]))
        self.assertAlmostEqual(d.min(), a, places=9)
        # flat bottom and top layers of one type each
        self.assertTrue(np.allclose(pos[typ == rough.BASE, 2], 0.0))
        top = pos[typ == rough.TOP, 2]
        self.assertTrue(np.allclose(top, top[0]))
        self.assertEqual(np.sum(typ == rough.BASE), nx * ny)
        self.assertEqual(np.sum(typ == rough.TOP), nx * ny)

    def test_the_command_writes_a_data_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "r.data")
            with redirect_stdout(io.StringIO()):
                rc = rough.main([out, "--nx", "16", "--ny", "4", "--ridged", "--rms", "0.3"])
            self.assertEqual(rc, 0)
            with open(out) as f:
                text = f.read()
            natoms = int(text.split("\n")[2].split()[0])
            for section in ("Masses", "Atoms # atomic", "hub_STATE", "heat_STATE"):
                self.assertIn("\n" + section + "\n", text)
            rows = text.split("heat_STATE\n\n")[1].strip().split("\n")
            self.assertEqual(len(rows), natoms)
            self.assertEqual(rows[0].split()[1], "300")


class BadParameters(unittest.TestCase):
    def test_impossible_surfaces_are_refused(self):
        cases = [(0.0, 0.5, 16.0, 2.0, "Hurst"), (1.2, 0.5, 16.0, 2.0, "Hurst"),
                 (0.8, 0.0, 16.0, 2.0, "rms"), (0.8, 0.5, 2.0, 4.0, "short"),
                 (0.8, 0.5, 64.0, 4.0, "exceeds the face's period"),
                 (0.8, 0.5, 16.0, 0.5, "Nyquist")]
        for hurst, rms, lam_long, lam_short, word in cases:
            with self.assertRaisesRegex(rough.RoughError, word):
                rough.self_affine(32, 32.0, hurst, rms, lam_long, lam_short, seed=1)

    def test_the_command_says_why(self):
        err = io.StringIO()
        with redirect_stderr(err), redirect_stdout(io.StringIO()):
            rc = rough.main(["x.data", "--nx", "16", "--ny", "4", "--ridged", "--hurst", "1.5"])
        self.assertEqual(rc, 2)
        self.assertIn("Hurst exponent must be in (0, 1)", err.getvalue())
        self.assertFalse(os.path.exists("x.data"))


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=1).result
    failed = len(result.failures) + len(result.errors)
    print(f"{result.testsRun - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
