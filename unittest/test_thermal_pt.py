#!/usr/bin/python3
"""Tests of python/tribo_sph/thermal_pt.py: the thermally activated Prandtl-Tomlinson
friction of Sang, Dube and Grant (PRL 87, 174301, 2001) for the sinusoid + spring model,
against numbers found here independently (the spinodal and barriers by root finding and
quadrature, the friction by brute-force Langevin dynamics) and synthetic fit data.

    PYTHONPATH=python /usr/bin/python3 unittest/test_thermal_pt.py

About 30 s on one core.  Ends with a line 'N passed, N failed' and exits non-zero on any
failure."""

import math
import sys
import unittest

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq, minimize_scalar

from tribo_sph import thermal_pt as tp

# the test model: U0 = a = m = 1, eta = 4 (K = pi^2), gamma = 5 (Kramers' spatial-diffusion
# regime: gamma ~ omega at the slip, far above the energy-diffusion turnover), kB T = 0.01
# (the zero-load barrier 2 U0 is 200 kB T; the slip happens at 4-6 kB T).
ETA = 4.0
GAMMA = 5.0
T_TEST = 0.01


def model(eta=ETA, U0=1.0, a=1.0, m=1.0, gamma=GAMMA):
    K = 4 * math.pi ** 2 * U0 / (eta * a * a)
    return tp.pt_parameters(U0, a, K, m, gamma)


# --- the test's own numerics of W(x; X) = -U0 cos(2 pi x/a) + K/2 (x - X)^2 -------------

def W_num(x, X, p):
    return -p["U0"] * np.cos(2 * np.pi * x / p["a"]) + 0.5 * p["K"] * (x - X) ** 2


def dW_num(x, X, p, h=1e-30):
    """dW/dx by the complex step (exact to rounding; no hand-made derivative)."""
    return float(np.imag(W_num(complex(x, h), X, p)) / h)


def d2W_num(x, p, h=1e-30):
    """d2W/dx2: the complex step of the hand derivative U0 k sin(k x) + K (x - X) (X drops)."""
    k = 2 * np.pi / p["a"]
    z = complex(x, h)
    return float(np.imag(p["U0"] * k * np.sin(k * z) + p["K"] * z) / h)


def spinodal_num(p):
    """The spinodal of well 0 found numerically: x_c where W'' = 0 on (0, a/2), X_c from
    W'(x_c; X_c) = 0, F_c = K (X_c - x_c), the spring force there."""
    x_c = brentq(lambda x: d2W_num(x, p), 1e-9, 0.5 * p["a"] - 1e-9, xtol=1e-16, rtol=1e-15)
    # W'(x; X) = W'(x; 0) - K X
    X_c = dW_num(x_c, 0.0, p) / p["K"]
    return x_c, X_c, p["K"] * (X_c - x_c)


def extrema_num(X, p, x_c):
    """Minimum (left of x_c) and saddle (right of it) of W(.; X) by brentq on W'."""
    f = lambda x: dW_num(x, X, p)                                     # noqa: E731
    x_min = brentq(f, x_c - 0.5 * p["a"], x_c, xtol=1e-16, rtol=1e-15)
    x_sad = brentq(f, x_c, 0.5 * p["a"] + 1e-3, xtol=1e-16, rtol=1e-15)
    return x_min, x_sad


class TestSpinodal(unittest.TestCase):
    def test_Fc_against_numerical_spinodal(self):
        for eta in (1.2, 4.0, 20.0):
            for U0, a in ((1.0, 1.0), (3.7, 0.25)):
                p = model(eta, U0, a)
                x_c, X_c, F_c = spinodal_num(p)
                self.assertLess(abs(p["F_c"] - F_c) / F_c, 1e-8, (eta, U0, a))
                self.assertLess(abs(p["x_c"] - x_c) / a, 1e-10)
                self.assertLess(abs(p["X_c"] - X_c) / a, 1e-10)

    def test_minimum_disappears_at_Xc(self):
        # W' sampled on (0, a/2): two sign changes (minimum and saddle) just before X_c,
        # none just after; and the largest anchor with a minimum is X_c = max (x + U'(x)/K)
        p = model()
        x = np.linspace(0.0, 0.5, 200001)
        for dX, nroots in ((-1e-7, 2), (1e-7, 0)):
            dW = p["U0"] * 2 * np.pi * np.sin(2 * np.pi * x) + p["K"] * (x - p["X_c"] - dX)
            self.assertEqual(int(np.sum(np.diff(np.sign(dW)) != 0)), nroots, dX)
        res = minimize_scalar(lambda y: -dW_num(y, 0.0, p) / p["K"],
                              bounds=(0.0, 0.5), method="bounded", options={"xatol": 1e-10})
        self.assertLess(abs(-res.fun - p["X_c"]), 1e-12)

    def test_no_stick_slip(self):
        with self.assertRaises(ValueError):
            tp.pt_parameters(1.0, 1.0, 4 * math.pi ** 2 * 1.01, 1.0, 1.0)   # eta < 1


class TestBarrier(unittest.TestCase):
    def barrier_num(self, p, delta):
        x_c, X_c, _ = spinodal_num(p)
        X = X_c - delta / p["K"]
        x_min, x_sad = extrema_num(X, p, x_c)
        dE, _ = quad(lambda x: dW_num(x, X, p), x_min, x_sad, epsabs=0.0, epsrel=1e-12,
                     limit=200)
        return dE, x_min, x_sad

    def test_lambda(self):
        # dE = lambda delta^(3/2) at small delta = F_c - F, to 1 %; and the 3/2 exponent
        for eta in (1.5, 4.0, 20.0):
            p = model(eta)
            for frac in (1e-3, 1e-4):
                d = frac * p["F_c"]
                dE, _, _ = self.barrier_num(p, d)
                self.assertLess(abs(dE / (p["lam"] * d ** 1.5) - 1.0), 0.01, (eta, frac))
            e1, _, _ = self.barrier_num(p, 1e-4 * p["F_c"])
            e2, _, _ = self.barrier_num(p, 1e-3 * p["F_c"])
            self.assertAlmostEqual(math.log(e2 / e1) / math.log(10.0), 1.5, delta=1e-3)

    def test_lambda_closed_form(self):
        # lambda = 2 sqrt(2) a / (3 pi sqrt(F_c)) for any eta > 1
        for eta in (1.5, 4.0, 20.0):
            p = model(eta, U0=2.0, a=0.5)
            lam = 2 * math.sqrt(2) * 0.5 / (3 * math.pi * math.sqrt(p["F_c"]))
            self.assertAlmostEqual(p["lam"], lam, places=12)

    def test_frequencies(self):
        # omega_min = omega_b = omega_coef delta^(1/4) near the spinodal (to 1 %)
        p = model()
        x_c, X_c, _ = spinodal_num(p)
        d = 1e-4 * p["F_c"]
        x_min, x_sad = extrema_num(X_c - d / p["K"], p, x_c)
        w_min = math.sqrt(d2W_num(x_min, p) / p["m"])
        w_b = math.sqrt(-d2W_num(x_sad, p) / p["m"])
        w = p["omega_coef"] * d ** 0.25
        self.assertLess(abs(w_min / w - 1), 0.01)
        self.assertLess(abs(w_b / w - 1), 0.01)

    def test_exact_geometry(self):
        # the full-potential barrier and frequencies that kind='exact' uses, at finite load
        p = model()
        for frac in (0.02, 0.1, 0.3):
            d = frac * p["F_c"]
            dE, x_min, x_sad = self.barrier_num(p, d)
            g = tp.well_geometry(np.array([d]), p)
            self.assertLess(abs(g["dE"][0] / dE - 1), 1e-8, frac)
            self.assertAlmostEqual(g["x_min"][0], x_min, places=11)
            self.assertAlmostEqual(g["x_sad"][0], x_sad, places=11)
            self.assertAlmostEqual(g["omega_min"][0], math.sqrt(d2W_num(x_min, p)), places=9)
            self.assertAlmostEqual(g["omega_b"][0], math.sqrt(-d2W_num(x_sad, p)), places=9)


class TestSDGForce(unittest.TestCase):
    p = model()

    def test_zero_temperature(self):
        for kind in tp.KINDS:
            # F rises towards F_c as T falls (strictly for the distribution means; the
            # closed forms reach F_c once V >= V_c(T))
            F = [tp.sdg_force(1e-5, T, self.p, kind=kind) for T in (1e-2, 1e-3, 1e-4, 1e-9)]
            if kind in ("mean", "exact"):
                self.assertTrue(np.all(np.diff(F) > 0), kind)
            else:
                self.assertTrue(np.all(np.diff(F) >= 0) and F[1] > F[0], kind)
            self.assertLess(self.p["F_c"] - F[-1], 1e-6 * self.p["F_c"], kind)
            self.assertEqual(tp.sdg_force(1e-5, 0.0, self.p, kind=kind), self.p["F_c"])
            self.assertLess(F[0], self.p["F_c"] - 0.3, kind)      # a real thermal effect

    def test_sdg_equation(self):
        # kind='sdg' solves F = F_c - (kT/lam)^(2/3) ln^(2/3)(Omega kT/(3 pi lam K V sqrt(F_c-F)))
        p = self.p
        for regime, w0 in (("constant", 3.0), ("kramers", None), ("tst", None)):
            for V in (1e-4, 1e-7):
                F = tp.sdg_force(V, T_TEST, p, kind="sdg", regime=regime, omega0=w0)
                d = p["F_c"] - F
                w = p["omega_coef"] * d ** 0.25
                Om = {"constant": w0, "tst": w,
                      "kramers": math.sqrt(p["gamma"] ** 2 / 4 + w * w) - p["gamma"] / 2}[regime]
                L = math.log(Om * T_TEST / (3 * math.pi * p["lam"] * p["K"] * V * math.sqrt(d)))
                rhs = p["F_c"] - (T_TEST / p["lam"]) ** (2 / 3) * L ** (2 / 3)
                self.assertAlmostEqual(F, rhs, places=10, msg=(regime, V))

    def test_leading_law(self):
        p = self.p
        c = (T_TEST / p["lam"]) ** (2 / 3)
        Vc = tp.sdg_vc(T_TEST, p)
        V = np.array([1e-8, 1e-6, 1e-4])
        np.testing.assert_allclose(tp.sdg_force(V, T_TEST, p, kind="leading"),
                                   p["F_c"] - c * np.log(Vc / V) ** (2 / 3), rtol=1e-13)
        self.assertEqual(tp.sdg_force(2 * Vc, T_TEST, p, kind="leading"), p["F_c"])

    def test_gumbel_shift(self):
        # the exact mean of the cusp model's slip distribution lies above SDG's G = 1
        # estimate by Euler's gamma in u = lam delta^(3/2)/kT:
        # (<delta> - delta*)/delta* -> (2/3) gamma_E / u*  as V -> 0 (u* -> infinity)
        p = self.p
        for V, tol in ((1e-9, 0.1), (1e-15, 0.05)):
            ds = p["F_c"] - tp.sdg_force(V, T_TEST, p, kind="sdg")
            dm = p["F_c"] - tp.sdg_force(V, T_TEST, p, kind="mean")
            us = p["lam"] * ds ** 1.5 / T_TEST
            self.assertAlmostEqual(((dm - ds) / ds) / (2 / 3 * tp.EULER_GAMMA / us), 1.0,
                                   delta=tol, msg=V)


def kramers_bound(p, V, T, F):
    """The stated systematic bound of the rate theory against the Langevin slip force:
    Kramers' rate is the leading term in kT/dE; a neglected relative rate error up to
    kT/dE (1/<u>) shifts <u> by <= 1/<u> and <delta> by <= (2/3) <delta>/<u>^2.  Plus the
    anchor travel while a walker goes on from the saddle to x = a/2 where it is counted:
    K V t with t = 5 / lambda_+ (lambda_+ the unstable rate at the saddle)."""
    d = p["F_c"] - F
    g = tp.well_geometry(np.array([d]), p)
    u = g["dE"][0] / T
    lam_plus = math.sqrt(p["gamma"] ** 2 / 4 + g["omega_b"][0] ** 2) - p["gamma"] / 2
    return 2.0 / 3.0 * d / u ** 2 + p["K"] * V * 5.0 / lam_plus


class TestLangevin(unittest.TestCase):
    """Brute force against the theory at three speeds of the thermally activated regime
    (SDG's G = 1 barrier u* = 3.3, 4.5, 5.6 kB T)."""
    p = model()
    SPEEDS = (1e-4, 3e-5, 1e-5)
    DT = 0.3

    @classmethod
    def setUpClass(cls):
        dt = cls.DT / cls.p["omega_bottom"]
        cls.runs = {V: tp.simulate_pt_langevin(V, T_TEST, cls.p, n_walkers=1000, dt=dt,
                                               seed=11 + i)
                    for i, V in enumerate(cls.SPEEDS)}

    def test_slip_force(self):
        p = self.p
        for V in self.SPEEDS:
            r = self.runs[V]
            self.assertEqual(r["n_slips"], 1000)
            F = tp.sdg_force(V, T_TEST, p, kind="exact")
            sysb = kramers_bound(p, V, T_TEST, F)
            dev = r["slip_force"] - F
            print("\n  V %.0e: Langevin %.4f +- %.4f, exact %.4f (dev %+.4f, 3 sigma + sys %.4f), "
                  "sdg %.4f, leading %.4f, mean %.4f" % (
                      V, r["slip_force"], r["slip_force_err"], F, dev,
                      3 * r["slip_force_err"] + sysb,
                      tp.sdg_force(V, T_TEST, p, kind="sdg"),
                      tp.sdg_force(V, T_TEST, p, kind="leading"),
                      tp.sdg_force(V, T_TEST, p, kind="mean")), end="")
            self.assertLess(abs(dev), 3 * r["slip_force_err"] + sysb, V)
            # the start was early enough: no walker left at its very beginning
            self.assertLess(r["deltas"].max(), 0.9 * r["delta_start"])

    def test_distribution_width(self):
        # the spread of the slip loads: Langevin against the exact slip distribution (10 %)
        for V in self.SPEEDS:
            r = self.runs[V]
            std = tp.slip_distribution(V, T_TEST, self.p)["std"]
            self.assertLess(abs(np.std(r["deltas"]) / std - 1), 0.1, V)

    def test_discriminates_prefactor(self):
        # the comparison resolves the rate prefactor: transition-state theory (Omega =
        # omega, ~2 x Kramers' here) is rejected at every speed
        p = self.p
        for V in self.SPEEDS:
            r = self.runs[V]
            tst = p["F_c"] - tp.slip_distribution(V, T_TEST, p, regime="tst")["mean"]
            F = tp.sdg_force(V, T_TEST, p, kind="exact")
            self.assertGreater(abs(r["slip_force"] - tst),
                               3 * r["slip_force_err"] + kramers_bound(p, V, T_TEST, F), V)

    def test_time_step(self):
        # halving dt moves the slip force by no more than the noise (3 combined sigma)
        V = self.SPEEDS[0]
        r2 = tp.simulate_pt_langevin(V, T_TEST, self.p, n_walkers=1000,
                                     dt=0.5 * self.DT / self.p["omega_bottom"], seed=99)
        r1 = self.runs[V]
        self.assertLess(abs(r2["slip_force"] - r1["slip_force"]),
                        3 * math.hypot(r1["slip_force_err"], r2["slip_force_err"]))

    def test_time_averaged_force(self):
        # full steady cycles: the time average of K (X - x) against <A_0 - A_1>/a over the
        # exact slip distribution (the slip-load bound times its slope (F_c - F_1c)/(K a))
        p = self.p
        V = 1e-4
        r = tp.simulate_pt_langevin(V, T_TEST, p, n_walkers=100, mode="cycles", n_cycles=1,
                                    dt=self.DT / p["omega_bottom"], seed=5)
        self.assertEqual(r["multi_slip_fraction"], 0.0)
        Fm = tp.mean_friction_force(V, T_TEST, p)
        slope = (p["F_c"] - p["F_1c"]) / (p["K"] * p["a"])
        sysb = slope * kramers_bound(p, V, T_TEST, tp.sdg_force(V, T_TEST, p, kind="exact"))
        print("\n  time average: Langevin %.4f +- %.4f, theory %.4f (energies only %.4f), "
              "bound %.4f; T = 0: %.4f" % (
                  r["mean_force"], r["mean_force_err"], Fm,
                  tp.mean_friction_force(V, T_TEST, p, free_energy=False),
                  3 * r["mean_force_err"] + sysb, p["F_mean0"]), end="")
        self.assertLess(abs(r["mean_force"] - Fm), 3 * r["mean_force_err"] + sysb)
        self.assertLess(r["mean_force"], p["F_mean0"] - 0.2)       # thermally lowered too


class TestFit(unittest.TestCase):
    V = np.geomspace(1e-9, 1e-4, 12)
    TRUE = (6.0, 0.19, math.log(3e-3))

    def test_noiseless(self):
        F = tp.sdg_law(self.V, *self.TRUE)
        r = tp.fit_sdg(self.V, F, T=T_TEST)
        self.assertAlmostEqual(r["Fc"], self.TRUE[0], places=7)
        self.assertAlmostEqual(r["c"], self.TRUE[1], places=8)
        self.assertAlmostEqual(r["lnVc"], self.TRUE[2], places=5)
        self.assertAlmostEqual(r["lambda_fit"], T_TEST / self.TRUE[1] ** 1.5, places=8)

    def test_noise_and_errors(self):
        # 60 noisy data sets: the estimates are unbiased and their quoted errors right
        rng = np.random.default_rng(7)
        sig = 0.003
        pulls = []
        for _ in range(60):
            F = tp.sdg_law(self.V, *self.TRUE) + sig * rng.standard_normal(self.V.size)
            r = tp.fit_sdg(self.V, F, sigma=sig)
            pulls.append([(r["Fc"] - self.TRUE[0]) / r["Fc_err"],
                          (r["c"] - self.TRUE[1]) / r["c_err"],
                          (r["lnVc"] - self.TRUE[2]) / r["lnVc_err"]])
        pulls = np.array(pulls)
        self.assertTrue(np.all(np.abs(pulls.mean(axis=0)) < 0.5), pulls.mean(axis=0))
        self.assertTrue(np.all((pulls.std(axis=0) > 0.7) & (pulls.std(axis=0) < 1.4)),
                        pulls.std(axis=0))

    def test_fit_of_theory(self):
        # fitting the exact theory over five decades of V gives back c = (kT/lam)^(2/3)
        # and F_c to a few per cent (the ln correction and the Gumbel shift are absorbed)
        p = model()
        F = tp.sdg_force(self.V, T_TEST, p, kind="exact")
        r = tp.fit_sdg(self.V, F, T=T_TEST, params=p)
        self.assertAlmostEqual(r["c"] / r["c_pred"], 1.0, delta=0.05)
        self.assertAlmostEqual(r["Fc"] / p["F_c"], 1.0, delta=0.01)
        self.assertAlmostEqual(r["c_pred"], (T_TEST / p["lam"]) ** (2 / 3), places=14)

    def test_too_few_points(self):
        with self.assertRaises(RuntimeError):
            tp.fit_sdg([1e-5, 1e-4, 1e-3], [1.0, 1.1, 1.2])


if __name__ == "__main__":
    from tribo_sph.testing import main
    sys.exit(main(__name__))
