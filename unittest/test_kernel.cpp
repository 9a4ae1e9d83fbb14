// The kernel and the local physics alone (no LAMMPS): normalisation, derivative, moments,
// Jaumann rate against explicit 3x3 matrix algebra, viscosity and conduction signs; the
// pair loop's neighbour compaction against a brute-force filter.

#include "tribo_sph_kernel.h"
#include "tribo_sph_neigh.h"
#include "tribo_sph_physics.h"

#include "gtest/gtest.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

using namespace LAMMPS_NS::TriboSPH;

// radial integrals over 3-D space, 4 pi int_0^R r^2 r^n W dr, by composite Simpson
static double radial_moment(int n, double h, double rmax)
{
  const int steps = 20000;
  const double dr = rmax / steps;
  double sum = 0.0;
  for (int k = 0; k <= steps; k++) {
    const double r = k * dr;
    const double w = (k == 0 || k == steps) ? 1.0 : ((k % 2) ? 4.0 : 2.0);
    sum += w * r * r * std::pow(r, n) * kernel_w(r, h);
  }
  return 4.0 * M_PI * sum * dr / 3.0;
}

TEST(Kernel, NormalisedToOne)
{
  for (double h : {0.3, 1.0, 2.7}) EXPECT_NEAR(radial_moment(0, h, 12.0 * h), 1.0, 1.0e-8) << h;
}

TEST(Kernel, SecondMomentVanishes)
{
  // 4th-order kernel: int r^2 W dV = 0 (a plain Gaussian would give 1.5 h^2)
  const double h = 1.3;
  EXPECT_NEAR(radial_moment(2, h, 12.0 * h) / (h * h), 0.0, 1.0e-8);
}

TEST(Kernel, DerivativeMatchesFiniteDifference)
{
  const double h = 1.1;
  for (double r : {0.05, 0.4, 1.0, 1.7, 2.5, 3.3}) {
    const double d = 1.0e-5 * h;
    const double fd = (kernel_w(r + d, h) - kernel_w(r - d, h)) / (2.0 * d);
    EXPECT_NEAR(kernel_dwdr(r, h), fd, 1.0e-8 * std::fabs(kernel_w(0.0, h) / h)) << r;
    EXPECT_NEAR(kernel_f(r * r, h), kernel_dwdr(r, h) / r, 1.0e-12 * std::fabs(kernel_f(r * r, h)))
        << r;
  }
}

// the vectorisable exponential of the pair loop against the C library's, over the whole
// range the kernel uses and beyond (the clamp below -708)
TEST(Kernel, ExponentialMatchesTheLibraryToTwoUlp)
{
  std::mt19937_64 gen(2026);
  std::uniform_real_distribution<double> wide(-708.0, 0.0), narrow(-20.0, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const double x = (k % 2) ? wide(gen) : narrow(gen);
    const double ref = std::exp(x);
    worst = std::max(worst, std::fabs(exp_neg(x) - ref) / ref);
  }
  EXPECT_LT(worst, 4.5e-16);
  EXPECT_EQ(exp_neg(0.0), 1.0);
  EXPECT_EQ(exp_neg(-std::log(2.0) * 10.0), std::ldexp(1.0, -10));
  EXPECT_DOUBLE_EQ(exp_neg(-800.0), std::exp(-708.0));    // clamped, never a denormal or 0
  EXPECT_GT(exp_neg(-1.0e300), 0.0);
}

// the mixed pass's exponential: single precision, to 2 float ulp (2^-22 relative) of exp in
// double over its whole range; and the kernel gradient in float against the double one
TEST(Kernel, SinglePrecisionExponentialToTwoFloatUlp)
{
  std::mt19937_64 gen(2027);
  std::uniform_real_distribution<float> wide(-87.0f, 0.0f), narrow(-16.0f, 0.0f);
  double worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const float x = (k % 2) ? wide(gen) : narrow(gen);
    const double ref = std::exp(static_cast<double>(x));
    worst = std::max(worst, std::fabs(exp_neg(x) - ref) / ref);
  }
  EXPECT_LT(worst, std::ldexp(1.0, -22));
  EXPECT_EQ(exp_neg(0.0f), 1.0f);
  EXPECT_EQ(exp_neg(-std::log(2.0f) * 10.0f), std::ldexp(1.0f, -10));
  EXPECT_GT(exp_neg(-1.0e30f), 0.0f);    // clamped at exp(-87), never a denormal or 0
  EXPECT_TRUE(std::isnormal(exp_neg(-1.0e30f)));

  // kernel_f_inv in float within 8 float ulp of its largest value (at r = 0), over the
  // support (3h): where (7/2 - q^2) cancels the error is absolute, not relative
  double kworst = 0.0;
  const double h = 1.03, fmax = std::fabs(kernel_f_inv(0.0, 1.0 / h));
  for (int k = 0; k <= 3000; k++) {
    const double r = 1.0e-3 * k * h * 3.0;
    const double ref = kernel_f_inv(r * r, 1.0 / h);
    const float got = kernel_f_inv(static_cast<float>(r * r), 1.0f / static_cast<float>(h));
    kworst = std::max(kworst, std::fabs(got - ref) / fmax);
  }
  EXPECT_LT(kworst, 8.0 * std::ldexp(1.0, -24));
}

// truncation shifted: (1/r) dW/dr minus its value at the cutoff goes to 0 there, continuously
// (the cut kernel jumps by about 1.6e-3 of its largest gradient at 3h); without the shift
// the gradient is the paper's, bit for bit
TEST(Kernel, ShiftedGradientVanishesAtTheCutoff)
{
  const double h = 0.7, hinv = 1.0 / h;
  for (const double qc : {3.0, 3.5}) {
    const double s = kernel_shift(qc);
    const double rc = qc * h;
    EXPECT_NEAR(kernel_f_inv(rc * rc, hinv, s), 0.0, 1e-15 * std::fabs(kernel_f_inv(0.0, hinv)));
    // just inside the cutoff the shifted gradient is small, the cut one is not
    const double r = rc * (1.0 - 1e-6);
    EXPECT_LT(std::fabs(kernel_f_inv(r * r, hinv, s)), 1e-3 * std::fabs(kernel_f_inv(r * r, hinv)));
    // the shift is a constant times h^-5, the same at every r
    for (const double q : {0.1, 1.0, 1.87, 2.5}) {
      const double rr = q * h;
      EXPECT_NEAR(kernel_f_inv(rr * rr, hinv) - kernel_f_inv(rr * rr, hinv, s),
                  -2.0 * s * INV_PI32 * std::pow(hinv, 5), 1e-13 * std::pow(hinv, 5));
    }
  }
  // the jump of the cut kernel's gradient at 3h, relative to its largest value (q = 0)
  EXPECT_NEAR(std::fabs(kernel_f_inv(9.0 * h * h, hinv) / kernel_f_inv(0.0, hinv)),
              5.5 * std::exp(-9.0) / 3.5, 1e-12);
  for (const double q : {0.0, 0.3, 2.9})
    EXPECT_EQ(kernel_f_inv(q * q * h * h, hinv, 0.0), kernel_f_inv(q * q * h * h, hinv));
}

TEST(Kernel, ValuesAtKnownPoints)
{
  EXPECT_NEAR(kernel_w(0.0, 1.0), 2.5 / std::pow(M_PI, 1.5), 1.0e-15);
  // zero crossing of W at q^2 = 5/2, turning point of W at q^2 = 7/2
  EXPECT_NEAR(kernel_w(std::sqrt(2.5), 1.0), 0.0, 1.0e-16);
  EXPECT_NEAR(kernel_dwdr(std::sqrt(3.5), 1.0), 0.0, 1.0e-16);
}

TEST(Physics, EquationOfState)
{
  EXPECT_DOUBLE_EQ(pressure_linear(7.86, 7.86, 1.0e8), 0.0);
  EXPECT_GT(pressure_linear(7.87, 7.86, 1.0e8), 0.0);    // compressed: positive pressure
  EXPECT_NEAR(sound_speed(7.86, 1.075e8, 5.25e7), std::sqrt((1.075e8 + 7.0e7) / 7.86), 1e-9);
  EXPECT_NEAR(smoothing_length(5.01, 7.86, 1.2), 1.2 * std::cbrt(5.01 / 7.86), 1e-14);
}

TEST(Physics, ViscosityOnlyForApproachingPairs)
{
  EXPECT_EQ(monaghan_pi(+1.0, 1.0, 1.0, 10.0, 1.0, 0.1, 0.1, 0.01), 0.0);
  EXPECT_EQ(monaghan_pi(0.0, 1.0, 1.0, 10.0, 1.0, 0.1, 0.1, 0.01), 0.0);
  const double pi = monaghan_pi(-1.0, 1.0, 1.0, 10.0, 2.0, 0.1, 0.1, 0.01);
  const double phi = -1.0 / 1.01;
  EXPECT_NEAR(pi, (-0.1 * 10.0 * phi + 0.1 * phi * phi) / 2.0, 1e-15);
  EXPECT_GT(pi, 0.0);
}

TEST(Physics, ConductionFlowsFromHotToCold)
{
  const double h = 1.0, r = 1.0;
  const double f = kernel_f(r * r, h);
  ASSERT_LT(f, 0.0);
  // i hotter than j: i loses energy
  EXPECT_LT(conduction_rate(pair_conductivity(80.0, 80.0), 10.0, f, r * r, h, 7.86, 7.86, 0.01), 0.0);
  EXPECT_DOUBLE_EQ(pair_conductivity(80.0, 80.0), 160.0);
  EXPECT_DOUBLE_EQ(pair_conductivity(0.0, 0.0), 0.0);
}

TEST(Physics, JaumannRateMatchesMatrixAlgebra)
{
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; trial++) {
    Eigen::Matrix3d l, s;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) l(a, b) = u(gen);
    s << u(gen), u(gen), u(gen), 0, u(gen), u(gen), 0, 0, u(gen);
    s(1, 0) = s(0, 1);
    s(2, 0) = s(0, 2);
    s(2, 1) = s(1, 2);
    const double g = 2.5;
    const Eigen::Matrix3d d = 0.5 * (l + l.transpose());
    const Eigen::Matrix3d w = 0.5 * (l - l.transpose());
    const Eigen::Matrix3d ref =
        2.0 * g * (d - d.trace() / 3.0 * Eigen::Matrix3d::Identity()) + s * w.transpose() + w * s;

    double lv[9], sv[6], ds[6];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) lv[3 * a + b] = l(a, b);
    sv[0] = s(0, 0), sv[1] = s(1, 1), sv[2] = s(2, 2), sv[3] = s(0, 1), sv[4] = s(0, 2),
    sv[5] = s(1, 2);
    jaumann_rate(sv, lv, g, ds);
    EXPECT_NEAR(ds[0], ref(0, 0), 1e-13);
    EXPECT_NEAR(ds[1], ref(1, 1), 1e-13);
    EXPECT_NEAR(ds[2], ref(2, 2), 1e-13);
    EXPECT_NEAR(ds[3], ref(0, 1), 1e-13);
    EXPECT_NEAR(ds[4], ref(0, 2), 1e-13);
    EXPECT_NEAR(ds[5], ref(1, 2), 1e-13);
    EXPECT_NEAR(ds[0] + ds[1] + ds[2], 0.0, 1e-13);    // the deviator stays traceless
  }
}

TEST(Physics, ArtificialStressIsMinusEpsTimesTheTensilePart)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double eps = 0.3;
  for (int trial = 0; trial < 20; trial++) {
    Eigen::Matrix3d a;
    a << u(gen), u(gen), u(gen), 0, u(gen), u(gen), 0, 0, u(gen);
    a(1, 0) = a(0, 1);
    a(2, 0) = a(0, 2);
    a(2, 1) = a(1, 2);
    // independent reference: Eigen's symmetric eigensolver
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
    Eigen::Matrix3d ref = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; k++)
      if (es.eigenvalues()(k) > 0.0)
        ref -= eps * es.eigenvalues()(k) * es.eigenvectors().col(k) *
            es.eigenvectors().col(k).transpose();
    static constexpr int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
    double av[6], r[6];
    for (int c = 0; c < 6; c++) av[c] = a(ia[c], ib[c]);
    artificial_stress(av, eps, r);
    for (int c = 0; c < 6; c++) EXPECT_NEAR(r[c], ref(ia[c], ib[c]), 1e-12) << c;
  }
  // all principal stresses compressive: no artificial stress at all
  const double comp[6] = {-2.0, -1.0, -3.0, 0.5, 0.1, -0.2};
  double r[6];
  artificial_stress(comp, eps, r);
  for (double c : r) EXPECT_EQ(c, 0.0);
  // uniaxial tension along x: R = -eps sigma_xx along x only
  const double uni[6] = {2.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  artificial_stress(uni, eps, r);
  EXPECT_NEAR(r[0], -0.6, 1e-15);
  for (int c = 1; c < 6; c++) EXPECT_NEAR(r[c], 0.0, 1e-15);
}

// the pair loop's first sweep: the neighbours inside the support, in list order, with their
// separation and h_ij, against a plain filter; special-bond bits in the list are masked off
TEST(Compaction, KeepsTheNeighboursInsideTheSupportInOrder)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> pos(0.0, 4.0), hr(0.9, 1.1);
  const int natoms = 300, hstride = 3, mask = 0x1fffffff;
  std::vector<double> x(3 * natoms), h(hstride * natoms, -1.0);
  for (double &c : x) c = pos(gen);
  for (int k = 0; k < natoms; k++) h[hstride * k] = hr(gen);
  const double xi = 2.0, yi = 2.1, zi = 1.9, hi = 1.0, kcutsq = 1.5 * 1.5;
  for (int jnum : {0, 1, 7, 8, 9, 64, 299}) {
    std::vector<int> jlist(jnum);
    for (int jj = 0; jj < jnum; jj++) jlist[jj] = (jj + 1) | ((jj % 3) << 30);
    const int cap = std::max(jnum, 1);
    std::vector<int> js(cap);
    std::vector<double> c(5 * cap);
    const Compacted<double> out = {js.data(), &c[0], &c[cap], &c[2 * cap], &c[3 * cap], &c[4 * cap]};
    const int n = compact_neighbours(jlist.data(), jnum, mask, x.data(), h.data(), hstride, xi,
                                     yi, zi, hi, kcutsq, out);
    int expect = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & mask;
      const double dx = xi - x[3 * j], dy = yi - x[3 * j + 1], dz = zi - x[3 * j + 2];
      const double hij = 0.5 * (hi + h[hstride * j]);
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= kcutsq * hij * hij) continue;
      ASSERT_LT(expect, n) << jnum;
      EXPECT_EQ(js[expect], j);
      EXPECT_EQ(out.dx[expect], dx);
      EXPECT_EQ(out.dy[expect], dy);
      EXPECT_EQ(out.dz[expect], dz);
      EXPECT_DOUBLE_EQ(out.rsq[expect], rsq);
      EXPECT_EQ(out.h[expect], hij);
      expect++;
    }
    EXPECT_EQ(n, expect) << jnum;
    if (jnum == 299) EXPECT_GT(expect, 10);
  }
}
