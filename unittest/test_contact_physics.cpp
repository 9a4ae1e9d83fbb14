// The interface's local physics alone (no LAMMPS): the conservative springs against the
// gradient of their potential (central differences) and against a closed path (no work),
// the paper's springs against the closed form of their curl (Stokes), the dashpot's power,
// the covariance of its noise against the fluctuation-dissipation theorem, and the
// counter-based random numbers (moments, independence of keys).

#include "tribo_sph_contact.h"
#include "tribo_sph_random.h"

#include "gtest/gtest.h"

#include <cmath>
#include <random>

using namespace LAMMPS_NS::TriboSPH;

static const double K[3] = {4.0e3, 1.3e3, 0.7e3};
static const double R0 = 1.2;

static double potential(const double *x)
{
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (r >= R0) return 0.0;
  const double g = (K[0] * x[0] * x[0] + K[1] * x[1] * x[1] + K[2] * x[2] * x[2]) / (r * r);
  return 0.5 * (R0 - r) * (R0 - r) * g;
}

template <class F> static void force_at(F form, const double *x, double *f)
{
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  form(K, R0, x, r, f);
}

static void conservative(const double *k, double r0, const double *x, double r, double *f)
{
  interface_force_conservative(k, r0, x, r, f);
}

static void paper(const double *k, double r0, const double *x, double r, double *f)
{
  interface_force_paper(k, r0, x, r, f);
}

TEST(ContactPhysics, ConservativeForceIsMinusGradientOfItsPotential)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  while (tested < 200) {
    const double x[3] = {0.7 * u(gen), 0.7 * u(gen), 0.7 * u(gen)};
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    if (r < 0.2 || r > 1.1) continue;
    double f[3];
    const double e = interface_force_conservative(K, R0, x, r, f);
    EXPECT_NEAR(e, potential(x), 1e-12 * potential(x));
    const double h = 1e-6;
    for (int a = 0; a < 3; a++) {
      double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
      xp[a] += h;
      xm[a] -= h;
      const double grad = (potential(xp) - potential(xm)) / (2 * h);
      EXPECT_NEAR(f[a], -grad, 1e-7 * K[0]) << "component " << a;
    }
    tested++;
  }
}

TEST(ContactPhysics, IsotropicSpringsOfBothFormsAgree)
{
  const double k[3] = {2.5e3, 2.5e3, 2.5e3};
  const double x[3] = {0.3, -0.5, 0.4};
  const double r = std::sqrt(0.5);
  double fc[3], fp[3];
  const double e = interface_force_conservative(k, R0, x, r, fc);
  interface_force_paper(k, R0, x, r, fp);
  for (int a = 0; a < 3; a++) EXPECT_NEAR(fc[a], fp[a], 1e-12 * k[0]);
  EXPECT_NEAR(e, 0.5 * k[0] * (R0 - r) * (R0 - r), 1e-12);
}

// the work of F along the rectangle [x1,x2] x [z1,z2] in the plane y = 0 (counter-clockwise
// seen from +y... the orientation x -> z), by Gauss-Legendre on each side
template <class F> static double loop_work(F form, double x1, double x2, double z1, double z2)
{
  static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                               0.5384693101056831, 0.9061798459386640};
  static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  const int nseg = 200;
  auto side = [&](double ax, double az, double bx, double bz) {
    double w = 0.0;
    for (int s = 0; s < nseg; s++) {
      for (int g = 0; g < 5; g++) {
        const double t = (s + 0.5 + 0.5 * gx[g]) / nseg;
        const double x[3] = {ax + (bx - ax) * t, 0.0, az + (bz - az) * t};
        double f[3];
        force_at(form, x, f);
        w += 0.5 * gw[g] / nseg * (f[0] * (bx - ax) + f[2] * (bz - az));
      }
    }
    return w;
  };
  return side(x1, z1, x2, z1) + side(x2, z1, x2, z2) + side(x2, z2, x1, z2) + side(x1, z2, x1, z1);
}

TEST(ContactPhysics, ClosedPathWork)
{
  const double x1 = 0.1, x2 = 0.5, z1 = 0.6, z2 = 0.9;    // inside r0 everywhere
  // conservative: no work over a closed path
  EXPECT_NEAR(loop_work(conservative, x1, x2, z1, z2), 0.0, 1e-10 * K[0]);
  // the paper's springs: Stokes, the loop work equals the flux of the curl,
  // (curl F)_y = dFx/dz - dFz/dx = (k_z - k_x) r0 x z / r^3, integrated over the rectangle
  double flux = 0.0;
  const int n = 400;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      const double x = x1 + (i + 0.5) * (x2 - x1) / n, z = z1 + (j + 0.5) * (z2 - z1) / n;
      const double r = std::sqrt(x * x + z * z);
      flux += (K[2] - K[0]) * R0 * x * z / (r * r * r) * (x2 - x1) * (z2 - z1) / (n * n);
    }
  const double w = loop_work(paper, x1, x2, z1, z2);
  // the loop x -> z is clockwise seen from +y: its work is minus the flux along +y
  EXPECT_NEAR(w, -flux, 1e-5 * std::fabs(flux));
  EXPECT_GT(std::fabs(w), 1.0);    // and it is not small: the paper's form is an engine
}

TEST(ContactPhysics, DashpotPowerIsItsDissipation)
{
  std::mt19937 gen(5);
  std::normal_distribution<double> n01;
  for (int t = 0; t < 100; t++) {
    const double dx[3] = {n01(gen), n01(gen), n01(gen)}, dv[3] = {n01(gen), n01(gen), n01(gen)};
    const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    double f[3];
    const double q = dashpot_force(3.0, 0.5, dx, rsq, dv, f);
    const double vn = (dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2]) / std::sqrt(rsq);
    const double vt2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2] - vn * vn;
    EXPECT_NEAR(q, 3.0 * vn * vn + 0.5 * vt2, 1e-12 * (1 + q));
    EXPECT_GE(q, 0.0);
  }
}

TEST(ContactPhysics, DashpotNoiseObeysFluctuationDissipation)
{
  // <F F^T> = 2 kT C / dt, C = c_n n n + c_t (1 - n n), from the package's own random numbers
  const double cn = 2.0, ct = 0.5, kT = 1.5, dt = 0.01;
  const double dx[3] = {0.3, -0.4, 1.2};
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  double n[3];
  for (int a = 0; a < 3; a++) n[a] = dx[a] / std::sqrt(rsq);
  const int samples = 400000;
  double cov[3][3] = {};
  for (int s = 0; s < samples; s++) {
    double w[3], f[3];
    random_normal3(random_key(99, STREAM_DASHPOT, 1, 2, s), w);
    dashpot_noise(cn, ct, kT, dt, dx, rsq, w, f);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) cov[a][b] += f[a] * f[b] / samples;
  }
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      const double c = cn * n[a] * n[b] + ct * ((a == b) - n[a] * n[b]);
      const double expect = 2 * kT * c / dt;
      // the sampling error of a covariance: about sqrt(2/N) of the diagonal
      EXPECT_NEAR(cov[a][b], expect, 5 * std::sqrt(2.0 / samples) * 2 * kT * cn / dt)
          << a << b;
    }
}

TEST(ContactPhysics, NoisePowerHasTheItoTerm)
{
  const double f[3] = {1.0, -2.0, 0.5}, v[3] = {0.1, 0.2, -0.3};
  EXPECT_DOUBLE_EQ(noise_power(f, v, 0.1, 4.0), (0.1 - 0.4 - 0.15) + 0.5 * 0.1 * 4.0 * 5.25);
}

TEST(Random, NormalsHaveUnitMomentsAndKeysAreIndependent)
{
  const int n = 300000;
  double m1 = 0, m2 = 0, m4 = 0, c01 = 0, cpair = 0;
  for (int s = 0; s < n; s++) {
    double w[3], w2[3];
    random_normal3(random_key(7, STREAM_DAMP, 5, 5, s), w);
    random_normal3(random_key(7, STREAM_DAMP, 6, 6, s), w2);    // the next atom
    for (double x : w) {
      m1 += x / (3.0 * n);
      m2 += x * x / (3.0 * n);
      m4 += x * x * x * x / (3.0 * n);
    }
    c01 += w[0] * w[1] / n;
    cpair += w[2] * w2[2] / n;
  }
  const double se = 1.0 / std::sqrt(3.0 * n);
  EXPECT_NEAR(m1, 0.0, 5 * se);
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0) * se);
  EXPECT_NEAR(c01, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(cpair, 0.0, 5.0 / std::sqrt(n));
  // the same key, the same numbers; another stream or seed, others
  double a[3], b[3], c[3];
  random_normal3(random_key(7, STREAM_DAMP, 5, 5, 10), a);
  random_normal3(random_key(7, STREAM_DAMP, 5, 5, 10), b);
  random_normal3(random_key(7, STREAM_DASHPOT, 5, 5, 10), c);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_NE(a[0], c[0]);
  for (uint64_t k = 0; k < 100000; k++) {
    const double x = random_uniform(random_key(1, 2, k, k, k), 0);
    ASSERT_GT(x, 0.0);
    ASSERT_LE(x, 1.0);
  }
}
