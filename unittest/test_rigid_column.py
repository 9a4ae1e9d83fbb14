#!/usr/bin/python3
"""The paper's scene against its rigid-column reduction (tribo_sph.rigid_column):
the full SPH run of the study (Case 2, 50 m/s, the whole 55.575 um slide: its mu.dat, log and
run.vars from the archive doc/results/study-2026-12-12.tar.xz, in unittest/data/case2_V50.tar.xz)
and the reduction over the same slide must agree, so
that this fails if either the scene's mechanics or the reduction changes.  Also checks the
numbers of the bounds that doc/results.md quotes ("What the paper's model cannot give").

    /usr/bin/python3 unittest/test_rigid_column.py      (about a second)

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import os
import shutil
import sys
import tarfile
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ARCHIVE = os.path.join(HERE, "data", "case2_V50.tar.xz")
RUN = "study-2026-12-12/case2_V50"
import numpy as np
from tribo_sph import load, stats
from tribo_sph import rigid_column as rc


class TestSceneAgainstReduction(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        with tarfile.open(ARCHIVE, "r:xz") as tar:
            members = [m for m in tar.getmembers()
                       if m.name in (RUN + "/mu.dat", RUN + "/log.lammps", RUN + "/run.vars")]
            if hasattr(tarfile, "data_filter"):
                tar.extractall(cls.tmp, members=members, filter="data")
            else:
                tar.extractall(cls.tmp, members=members)
        run = os.path.join(cls.tmp, RUN)
        cls.study = load.read_ave_time(os.path.join(run, "mu.dat"))
        cls.study_heat = load.friction_heat_from_log(run)
        with open(os.path.join(run, "run.vars")) as f:
            cls.vars = dict(line.strip().split("=", 1) for line in f if "=" in line)
        t0 = time.time()
        cls.res = rc.slide()                         # Case 2's mechanics: 50 m/s, full slide
        cls.seconds = time.time() - t0
        cls.red = np.array(cls.res["samples"])
        cls.summary = rc.summary(cls.res)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_same_run(self):
        # the archive's run is the one the reduction stands for: Case 2 at 50 m/s, full
        # slide, the work rule, at the reduction's time step
        self.assertEqual(self.vars["V"], "50")
        self.assertEqual(self.vars["length"], "0")
        self.assertEqual(self.vars["rule"], "work")
        self.assertAlmostEqual(float(self.vars["dt"]), rc.DT)
        self.assertEqual(self.study.shape, self.red.shape)
        np.testing.assert_array_equal(self.study[:, 0], self.red[:, 0])      # steps
        np.testing.assert_allclose(self.study[:, 1], self.red[:, 1], atol=1e-9)  # x
        self.assertLess(self.seconds, 30.0)

    def test_mu_statistics(self):
        mean_s, std_s = stats.steady_stats(self.study[:, 1], self.study[:, 2])
        mean_r, std_r = stats.steady_stats(self.red[:, 1], self.red[:, 2])
        self.assertAlmostEqual(mean_r, self.summary["mu_mean"], places=12)
        # the study: +9.95e-5 +- 0.03578; the mean, 3e-3 of the spread, to 1e-5
        self.assertLess(abs(mean_s), 5e-4)
        self.assertLess(abs(mean_r - mean_s), 1e-5)
        self.assertLess(abs(std_r / std_s - 1.0), 0.01)

    def test_mu_of_x(self):
        # the whole signal, sample by sample, over the steady part and over the whole slide:
        # today 1.2e-4 and 6.6e-4 of the signal's rms; 1 % more interface stiffness, 0.5 %
        # more drive stiffness or 1 % more load in the reduction exceed these tolerances
        m = stats.steady_mask(self.study[:, 1])
        for mask, tol in ((m, 1e-3), (np.ones_like(m), 2e-3)):
            d = self.red[mask, 2] - self.study[mask, 2]
            rms_d = np.sqrt(np.mean(d ** 2))
            rms_s = np.sqrt(np.mean(self.study[mask, 2] ** 2))
            self.assertLess(rms_d, tol * rms_s)
        # the forces: F_fri and its interface part, F_nor and both of its parts
        for col in (3, 4, 6, 7, 8):
            d = self.red[:, col] - self.study[:, col]
            self.assertLess(np.sqrt(np.mean(d ** 2)),
                            0.001 * np.sqrt(np.mean(self.study[:, col] ** 2)), col)

    def test_z_spring_peak(self):
        i = int(np.argmax(self.study[:, 7]))
        self.assertLess(abs(self.summary["fnor_spring_peak"] / self.study[i, 7] - 1), 0.001)
        self.assertLess(abs(self.summary["fnor_spring_peak_at"] - self.study[i, 1]), 0.1)
        # twice L4's static share of the load on the 4000 z springs
        self.assertLess(abs(self.study[i, 7] / (0.2 * rc.PRESSURE * (20 * rc.A_CG) ** 2) - 1),
                        0.01)

    def test_friction_heat(self):
        self.assertLess(abs(self.res["Q_fri"] / self.study_heat - 1.0), 0.01)

    def test_energy_budget_of_the_reduction(self):
        r = self.res
        scale = abs(r["W_load"]) + abs(r["W_anchor"]) + abs(r["dE_mech"])
        self.assertLess(abs(r["budget_residual"]), 1e-6 * scale)

    def test_no_z_springs_falls_through(self):
        # the interface alone cannot hold the load: the slider passes through L3
        with self.assertRaisesRegex(RuntimeError, "passed through"):
            rc.slide(free_z=True)

    def test_first_sample_closed_form(self):
        # 2 steps ... 10 steps in: each L4 particle 0.025 um past its L3 site at height a
        # pushes along x with k_x (r0 - r) dx / r, r = sqrt(dx^2 + a^2)
        dx = 0.025
        r = np.hypot(dx, rc.A_CG)
        self.assertAlmostEqual(self.study[1, 6], 400 * rc.KX * (rc.R0 - r) * dx / r, places=2)
        self.assertAlmostEqual(self.red[1, 6], 400 * rc.KX * (rc.R0 - r) * dx / r, places=2)
        self.assertAlmostEqual(self.study[0, 8], 400 * rc.KZ * (rc.R0 - rc.A_CG), places=2)


class TestBounds(unittest.TestCase):
    """The numbers that doc/results.md derives its bounds from."""

    @classmethod
    def setUpClass(cls):
        cls.b = rc.bounds()
        cls.row = {(round(r["r0"], 2), round(r["gap"], 2)): r for r in cls.b["rows"]}

    def test_load(self):
        self.assertAlmostEqual(self.b["load"], 29241.0, places=0)
        r = self.row[(1.2, 1.0)]
        self.assertAlmostEqual(r["fz_max"], rc.KZ * (rc.R0 - rc.A_CG), places=6)
        self.assertAlmostEqual(self.b["load_per_column"] / r["fz_mean"], 502, delta=1)
        self.assertAlmostEqual(self.b["load_per_column"] / self.row[(1.2, 0.8)]["fz_mean"], 201,
                               delta=1)
        self.assertAlmostEqual(self.b["load_per_column"] / self.row[(2.0, 1.0)]["fz_mean"], 26.2,
                               delta=0.1)
        self.assertLess(self.b["push_any_gap"]["1.20"] / self.b["load_per_column"], 0.015)
        self.assertLess(self.b["push_any_gap"]["2.00"] / self.b["load_per_column"], 0.047)

    def test_barrier_and_lateral_force(self):
        for r in self.b["rows"]:
            # the largest lateral force of the paper's springs is under 3 % of the load
            self.assertLess(400 * r["fx_max"] / self.b["load"], 0.03)
            # the steepest slope is far below the paper's drive at 100 m/s (2.04e5 nN/um)
            self.assertLess(400 * r["slope"] * 25, self.b["drive_total"][100.0])
        r = self.row[(1.2, 1.0)]
        self.assertAlmostEqual(400 * r["barrier"] / rc.A_CG, 46.3, delta=0.1)
        self.assertAlmostEqual(r["barrier"] / (rc.A_CG * r["fz_mean"]), 0.795, delta=0.005)
        self.assertAlmostEqual(r["fx_max"] / r["fz_mean"], 2.77, delta=0.01)

    def test_heat(self):
        h = self.b["heat"]
        self.assertAlmostEqual(h["L4_12_7K"] / 1.146e7, 1.0, delta=0.002)
        self.assertAlmostEqual(h["paper_work"] / 4.875e5, 1.0, delta=0.002)
        self.assertGreater(h["L4_12_7K"] / h["paper_work"], 23)
        self.assertGreater(h["mu_needed_L4"], 7.0)


def main():
    t0 = time.time()
    suite = unittest.defaultTestLoader.loadTestsFromModule(sys.modules[__name__])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    failed = len(result.failures) + len(result.errors)
    passed = result.testsRun - failed - len(result.skipped)
    print("%d passed, %d failed (%.1f s)" % (passed, failed, time.time() - t0))
    return 0 if failed == 0 and result.testsRun > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
