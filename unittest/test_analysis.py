#!/usr/bin/python3
"""Tests of the friction-iron analysis (python/tribo_sph, the package behind
examples/friction-iron/analyze.py) on synthetic data with known parameters.

    /usr/bin/python3 unittest/test_analysis.py          (or: -m unittest from unittest/)

Ends with a line 'N passed, N failed' and exits non-zero on any failure."""

import os
import shutil
import sys
import tempfile
import unittest

os.environ.setdefault("MPLBACKEND", "Agg")
import numpy as np                       # noqa: E402
import tribo_sph as an                   # noqa: E402

A_CG = 0.855


def stick_slip(x, spacing=A_CG, amp=1.0, mean=-0.3, slip_fraction=0.15):
    """A sawtooth mu(x): a slow linear build-up of |mu| (stick) over 1 - slip_fraction of each
    period, a fast drop (slip); negative like our mu (friction against +x)."""
    ph = np.mod(x / spacing, 1.0)
    up = 1.0 - slip_fraction
    saw = np.where(ph < up, ph / up, (1.0 - ph) / slip_fraction)     # 0 .. 1 .. 0
    return mean - amp * (saw - 0.5)


class TestRead(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_skips_comments(self):
        p = os.path.join(self.dir, "mu.dat")
        with open(p, "w") as f:
            f.write("# Time-averaged data for fix mu\n# TimeStep v_dist c_mu[1]\n"
                    "0 0 0\n10 0.025 0.5\n20 0.05 -0.25\n")
        d = an.read_ave_time(p)
        self.assertEqual(d.shape, (3, 3))
        np.testing.assert_allclose(d[:, 2], [0, 0.5, -0.25])

    def test_resumed_file(self):
        # killed at step 30, resumed from the restart at step 20 and appended
        p = os.path.join(self.dir, "mu.dat")
        with open(p, "w") as f:
            f.write("# h\n0 0 1\n10 1 1\n20 2 1\n30 3 1\n# h\n20 2 2\n30 3 2\n40 4 2\n50 5")
        d = an.read_ave_time(p)
        np.testing.assert_array_equal(d[:, 0], [0, 10, 20, 30, 40])
        np.testing.assert_array_equal(d[:, 2], [1, 1, 2, 2, 2])


class TestSteady(unittest.TestCase):
    def test_known_signal(self):
        x = np.linspace(0, 10, 10001)
        mu = np.where(x < 2, 5.0, -0.3 + 0.1 * np.sin(2 * np.pi * x))   # transient, then steady
        mean, std = an.steady_stats(x, mu, 0.2)
        self.assertAlmostEqual(mean, -0.3, places=3)
        self.assertAlmostEqual(std, 0.1 / np.sqrt(2), places=3)

    def test_start_fraction(self):
        x = np.arange(100.0)
        mu = x.copy()
        mean, std = an.steady_stats(x, mu, 0.5)
        self.assertAlmostEqual(mean, np.mean(np.arange(50.0, 100.0)))
        self.assertAlmostEqual(std, np.std(np.arange(50.0, 100.0)))


class TestPeakSpacing(unittest.TestCase):
    def test_sawtooth(self):
        x = np.arange(0, 55.575, 0.025)           # the 50 m/s sampling (10 steps)
        med, sp = an.peak_spacing(x, stick_slip(x))
        self.assertLess(abs(med - A_CG) / A_CG, 0.01)
        self.assertGreaterEqual(len(sp), 60)

    def test_noisy_sawtooth(self):
        rng = np.random.default_rng(1)
        x = np.arange(0, 30, 0.005)               # 10 m/s sampling
        mu = stick_slip(x, amp=0.4) + 0.02 * rng.standard_normal(x.size)
        med, sp = an.peak_spacing(x, mu)
        self.assertLess(abs(med - A_CG) / A_CG, 0.01)
        npk = len(sp) + 1
        self.assertLessEqual(abs(npk - 30 / A_CG), 2)   # noise gives no extra peaks

    def test_positive_signal(self):
        x = np.arange(0, 20, 0.01)
        med, _ = an.peak_spacing(x, -stick_slip(x))   # the paper's sign
        self.assertLess(abs(med - A_CG) / A_CG, 0.01)

    def test_flat(self):
        med, sp = an.peak_spacing(np.arange(10.0), np.ones(10))
        self.assertTrue(np.isnan(med))
        self.assertEqual(sp, [])


class TestTemperatures(unittest.TestCase):
    def test_layer_rises(self):
        t = np.linspace(0, 100, 101)
        T = np.column_stack([np.full_like(t, 302.0), 300 + 12.7 * (t > 10), 302 + 0.01 * t])
        r = an.layer_rises(t, T)
        np.testing.assert_allclose(r, [0.0, 12.7, 0.01 * np.mean(t[t >= 80])])

    def test_sigmoid_fit(self):
        t = np.linspace(0, 1100, 300)             # ns, a 50 m/s slide
        true = (302.0, 2.7, 150.0, 40.0)
        T = an.sigmoid(t, *true)
        p = an.fit_sigmoid(t, T)
        np.testing.assert_allclose(p, true, rtol=1e-4)

    def test_sigmoid_fit_noise(self):
        rng = np.random.default_rng(2)
        t = np.linspace(0, 1100, 400)
        true = (300.0, 12.7, 80.0, 25.0)
        T = an.sigmoid(t, *true) + 0.01 * rng.standard_normal(t.size)
        p = an.fit_sigmoid(t, T)
        np.testing.assert_allclose(p[:2], true[:2], rtol=2e-3)
        np.testing.assert_allclose(p[2:], true[2:], rtol=3e-2)

    def test_sigmoid_flat(self):
        with self.assertRaises(RuntimeError):
            an.fit_sigmoid(np.arange(10.0), np.full(10, 302.0))


class TestVelocityFits(unittest.TestCase):
    V = np.arange(10.0, 101.0, 10.0)

    def test_exponential(self):
        true = (0.25, 0.06, 0.05)
        p = an.fit_exponential(self.V, an.exponential(self.V, *true))
        np.testing.assert_allclose(p, true, rtol=1e-5)

    def test_exponential_noise(self):
        rng = np.random.default_rng(3)
        true = (0.25, 0.06, 0.05)
        mu = an.exponential(self.V, *true) + 1e-5 * rng.standard_normal(self.V.size)
        p = an.fit_exponential(self.V, mu)
        np.testing.assert_allclose(p, true, rtol=2e-2)

    def test_tanh_paper(self):
        pp = an.PAPER_TANH
        true = (pp["a"], pp["b"], pp["c"], pp["d"])
        p = an.fit_tanh(self.V, an.paper_tanh(self.V))
        np.testing.assert_allclose(p, true, rtol=1e-4)

    def test_tanh_other(self):
        true = (0.2, 0.03, 0.05, 0.02)
        V = np.arange(10.0, 101.0, 5.0)
        p = an.fit_tanh(V, an.tanh_form(V, *true))
        np.testing.assert_allclose(p, true, rtol=1e-4)

    def test_paper_curve(self):
        # mu(50) of the paper's fit is about 0.3
        self.assertAlmostEqual(float(an.paper_tanh(50.0)), 0.30, delta=0.01)


class TestAutocorrelation(unittest.TestCase):
    """stats.mean_se against AR(1) series, x_k = phi x_(k-1) + e_k, whose integrated
    autocorrelation time is (1 + phi) / (2 (1 - phi)) and whose mean's standard error is
    known from many realisations."""

    @staticmethod
    def ar1(rng, phi, n):
        e = rng.standard_normal(n)
        x = np.empty(n)
        x[0] = e[0] / np.sqrt(1.0 - phi * phi)
        for k in range(1, n):
            x[k] = phi * x[k - 1] + e[k]
        return x

    def test_white_noise(self):
        rng = np.random.default_rng(3)
        taus = [an.stats.mean_se(rng.standard_normal(2000))["tau"] for _ in range(50)]
        self.assertAlmostEqual(float(np.mean(taus)), 0.5, delta=0.05)

    def test_correlated_series(self):
        # phi 0.9: tau 9.5; the estimated se within 15 % of the spread of 200 series' means
        # (Sokal's window makes tau a few per cent short)
        rng = np.random.default_rng(4)
        runs = [an.stats.mean_se(self.ar1(rng, 0.9, 2000)) for _ in range(200)]
        tau = float(np.mean([r["tau"] for r in runs]))
        self.assertAlmostEqual(tau / 9.5, 1.0, delta=0.1)
        spread = float(np.std([r["mean"] for r in runs]))
        se = float(np.mean([r["se"] for r in runs]))
        self.assertAlmostEqual(se / spread, 1.0, delta=0.15)
        self.assertTrue(all(r["reliable"] for r in runs))
        # the se of white noise would be sqrt(19) times smaller: the correlation is seen
        self.assertGreater(se, 3.0 * float(np.mean([np.std(self.ar1(rng, 0.9, 2000)) /
                                                     np.sqrt(2000) for _ in range(20)])))

    def test_too_short_a_series_is_flagged(self):
        # phi 0.995 (tau about 200) over 400 samples: about one independent sample
        rng = np.random.default_rng(5)
        r = an.stats.mean_se(self.ar1(rng, 0.995, 400))
        self.assertFalse(r["reliable"])
        self.assertLess(r["neff"], 10.0)


class TestRunDirectory(unittest.TestCase):
    """analyze_single on a small synthetic run directory (figures and results.json)."""

    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_single(self):
        run = os.path.join(self.dir, "case2_V50")
        os.makedirs(run)
        x = np.arange(0, 10.0, 0.025)
        mu = stick_slip(x)
        with open(os.path.join(run, "mu.dat"), "w") as f:
            f.write("# Time-averaged data for fix mu\n# TimeStep v_dist c_mu[1] ...\n")
            for i, (xi, m) in enumerate(zip(x, mu)):
                f.write("%d %g %g %g %g 0 %g 0 %g\n" % (10 * i, xi, m, m * 100, 100, m * 100,
                                                        100))
        t = x[::10] / 50 * 1e3
        with open(os.path.join(run, "temps.dat"), "w") as f:
            f.write("# Time-averaged data for fix temps\n# TimeStep v_dist c_T[1] ...\n")
            for i, ti in enumerate(t):
                T = [302, an.sigmoid(ti, 302, 2.7, 40, 10), an.sigmoid(ti, 302, 5, 40, 10),
                     300 + 12.7 * (1 - np.exp(-ti / 20)), an.sigmoid(ti, 300, 9, 40, 10)]
                T += [302 + k for k in range(8)]
                f.write("%d %g %s\n" % (100 * i, x[::10][i], " ".join("%.6f" % v for v in T)))
        out = os.path.join(self.dir, "an")
        res = an.analyze_single(run, out, log=lambda *a: None)
        r = res["runs"]["case2_V50"]
        self.assertEqual((r["case"], r["V"]), (2, 50))
        self.assertLess(r["mu_mean"], 0)
        self.assertAlmostEqual(r["stick_slip_spacing_um"], A_CG, delta=0.01 * A_CG)
        self.assertAlmostEqual(r["sigmoid_fits"]["L2"]["dT"], 2.7, delta=0.01)
        self.assertEqual(r["hottest_layer"], "L4")
        for name in ("fig2_mu.png", "fig4_layers.png", "fig5_regions.png", "results.json"):
            self.assertTrue(os.path.isfile(os.path.join(out, name)), name)
        # F_fri = 100 mu nN over 10 um: the work is -int F_fri dx = -100 * int mu dx
        self.assertAlmostEqual(r["frictional_work_fJ"], -100 * np.trapz(mu[1:], x[1:]),
                               delta=1e-6 * abs(r["frictional_work_fJ"]))
        self.assertAlmostEqual(r["frictional_work_L4_rise_K"], r["frictional_work_fJ"] / (
            400 * 5.01e-15 * 450 * 1e15), places=9)


def write_run(run, V, mu_mean, length=2.565, rule="work", hold=0, heat=None):
    """A synthetic run directory as run-study writes it, with mu = mu_mean + stick-slip."""
    os.makedirs(run)
    with open(os.path.join(run, "run.vars"), "w") as f:
        f.write("case=2\nV=%s\nhold=%s\nquick=0\nrule=%s\nlength=%s\ndt=5e-5\n" % (
            V, hold, rule, length))
    x = np.linspace(0, length or an.SLIDE, 400)       # length 0: the full slide
    mu = stick_slip(x, mean=-mu_mean, amp=0.2)
    with open(os.path.join(run, "mu.dat"), "w") as f:
        f.write("# TimeStep v_dist c_mu[1] ...\n")
        for i, (xi, m) in enumerate(zip(x, mu)):
            f.write("%d %.10g %.10g %.10g 1000 0 %.10g 0 1000\n" % (i, xi, m, 1000 * m, 1000 * m))
    if heat is not None:
        with open(os.path.join(run, "log.lammps"), "w") as f:
            f.write("   Step Time v_dist c_mu[1] f_heat[3] CPU\n")
            for i in range(3):
                f.write("%d 0 0 0 %g 0\n" % (10 * i, heat * i / 2))
            f.write("Loop time of 1 on 1 procs for 20 steps with 21800 atoms\n")
    open(os.path.join(run, "final.restart"), "w").close()


class TestStudy(unittest.TestCase):
    """analyze_study on a synthetic study: the sweep fits recover the mu(V) they were made of,
    the slip-rule run stays out of the sweep, the friction heat comes from the log."""

    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_study(self):
        true = dict(a=0.15, b=0.08, c=0.04, d=0.09)
        for V in range(10, 101, 10):
            write_run(os.path.join(self.dir, "case2_V%d" % V), V, an.tanh_form(V, **true),
                      length=0 if V == 50 else 2.565)
        write_run(os.path.join(self.dir, "case2_V50_slip"), 50, 0.9, rule="slip", length=0,
                  heat=123.5)
        for T in (200, 300, 400):
            write_run(os.path.join(self.dir, "hold%d_V10" % T), 10, 0.2, hold=T)
        out = os.path.join(self.dir, "an")
        res = an.analyze_study(self.dir, out, start_fraction=0.0, log=lambda *a: None)
        vs = res["velocity_sweep"]
        self.assertEqual(vs["V"], list(range(10, 101, 10)))
        self.assertNotIn("case2_V50_slip", vs["runs"])
        # the full-slide V = 50 run enters the sweep cut to the others' 2.565 um
        self.assertEqual(vs["cut_to_slide"], ["case2_V50"])
        self.assertAlmostEqual(vs["slide_um"], 2.565, places=6)
        np.testing.assert_allclose(vs["abs_mu"], [an.tanh_form(V, **true) for V in vs["V"]],
                                   atol=2e-3)
        slip = res["runs"]["case2_V50_slip"]
        self.assertEqual((slip["rule"], slip["friction_heat_fJ"]), ("slip", 123.5))
        self.assertAlmostEqual(res["runs"]["case2_V10"]["fraction_of_slide"], 1.0, places=6)
        # complete without final.restart when run-study's walltime says exit status 0
        d = os.path.join(self.dir, "case2_V20")
        os.remove(os.path.join(d, "final.restart"))
        self.assertFalse(an.load_run(d)["complete"])
        with open(os.path.join(d, "walltime"), "w") as f:
            f.write("# segment start end wall_s rc log\n1 a b 12 0 log.lammps\n")
        self.assertTrue(an.load_run(d)["complete"])
        with open(os.path.join(d, "walltime"), "a") as f:
            f.write("2 a b 3 1 log.resume1\n")
        self.assertFalse(an.load_run(d)["complete"])
        hs = res["temperature_sweep"][10]
        self.assertEqual(hs["T"], [200, 300, 400])
        self.assertLess(hs["relative_spread"], 1e-6)
        self.assertEqual(an.run_sort_key("case2_V50") < an.run_sort_key("case2_V50_slip") <
                         an.run_sort_key("case2_V60"), True)
        # the markdown tables: one row per run, and update_doc replaces only the marked block
        md = res["markdown"]
        for n in res["runs"]:
            self.assertIn("| %s |" % n, md)
        doc = os.path.join(self.dir, "doc.md")
        with open(doc, "w") as f:
            f.write("before\n%s\nold table\n%s\nafter\n" % (an.DOC_BEGIN, an.DOC_END))
        an.update_doc(doc, md)
        text = open(doc).read()
        self.assertNotIn("old table", text)
        self.assertTrue(text.startswith("before\n") and text.endswith("after\n"))
        self.assertIn(md, text)


if __name__ == "__main__":
    from tribo_sph.testing import main
    sys.exit(main(__name__))
