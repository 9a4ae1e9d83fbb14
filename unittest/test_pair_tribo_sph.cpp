// Rates and forces of pair tribo/sph against an independent brute-force O(N^2) evaluation of
// eqs. (1)-(3) of the paper (doc/Howto_tribo_sph.rst), for a random 30-particle cluster of two materials
// with random velocities, densities, stresses and temperatures; newton on and off, fixed and
// adaptive h, with and without stress and conduction, and conduction alone (mechanics no).
// Run on 1 and 2 MPI ranks by ctest.

#include "tribo_test.h"

#include "compute.h"
#include "fix.h"
#include "domain.h"
#include "modify.h"

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

struct Particle {
  int type;
  double mass;
  Vector3d x, v;
  double rho, temp;
  Matrix3d s;
};

struct Material {
  double rho0, bulk, shear;
};

struct Rates {
  Vector3d force;
  double drho, dedt;
  Matrix3d ds;
};

// iron conductivity of potentials/Fe.thermal between 300 and 400 K, in micro units
double iron_kappa(double t)
{
  const double tab[3][2] = {{300.0, 80.2}, {350.0, 74.4}, {400.0, 69.5}};
  const int i = (t < 350.0) ? 0 : 1;
  const double w = (t - tab[i][0]) / (tab[i + 1][0] - tab[i][0]);
  return 1.0e3 * (tab[i][1] + w * (tab[i + 1][1] - tab[i][1]));
}

struct Options {
  bool newton, adaptive, stress, heat;
  double astress;    // Monaghan's artificial stress factor (0: off)
  bool mech = true;  // off: conduction alone (pair_style tribo/sph mechanics no)
  bool mixed = false;  // the pair terms in single precision (pair_style tribo/sph precision mixed)
  int correct = 0;    // pair_style tribo/sph correction: 0 none, 1 gradient, 2 full
};

const double ETA = 1.2, KCUT = 3.0, VA = 0.1, VB = 0.1, EPS = 0.01;

// nfallback: where given, the atoms whose correction fell back to the identity
std::vector<Rates> brute_force(const std::vector<Particle> &p, const std::map<int, Material> &mat,
                               const Options &o, int *nfallback = nullptr)
{
  const size_t n = p.size();
  std::vector<double> h(n), c(n);
  std::vector<Matrix3d> sigma(n);
  for (size_t i = 0; i < n; i++) {
    const Material &m = mat.at(p[i].type);
    h[i] = ETA * std::cbrt(p[i].mass / (o.adaptive ? p[i].rho : m.rho0));
    const double g = o.stress ? m.shear : 0.0;
    c[i] = std::sqrt((m.bulk + 4.0 * g / 3.0) / p[i].rho);
    const double pres = m.bulk * (p[i].rho / m.rho0 - 1.0);
    sigma[i] = -pres * Matrix3d::Identity() + (o.stress ? p[i].s : Matrix3d::Zero());
  }
  // artificial stress: -eps times the tensile principal part of sigma/rho^2, and the mean
  // spacing (m/rho0)^(1/3)
  std::vector<Matrix3d> rart(n, Matrix3d::Zero());
  std::vector<double> dp(n);
  for (size_t i = 0; i < n; i++) {
    dp[i] = std::cbrt(p[i].mass / mat.at(p[i].type).rho0);
    Eigen::SelfAdjointEigenSolver<Matrix3d> es(sigma[i] / (p[i].rho * p[i].rho));
    for (int k = 0; k < 3; k++)
      if (es.eigenvalues()(k) > 0.0)
        rart[i] -= o.astress * es.eigenvalues()(k) * es.eigenvectors().col(k) *
            es.eigenvectors().col(k).transpose();
  }
  // correction gradient and full: M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, inverted where
  // its smallest eigenvalue is 0.1 or more (else the identity), corrects the velocity gradient,
  // the density rate and the conductivity; full: also the stress term, where each atom's
  // stress meets its own inverse (the viscosity and the artificial stress are not corrected)
  std::vector<Matrix3d> minv(n, Matrix3d::Identity());
  const auto grad_w = [&](size_t i, size_t j, double hij) {
    const Vector3d rij = p[i].x - p[j].x;
    const double r = rij.norm(), q = r / hij;
    const double dwdr =
        -2.0 * q / (std::pow(M_PI, 1.5) * std::pow(hij, 4)) * (3.5 - q * q) * std::exp(-q * q);
    return Vector3d(dwdr * rij / r);
  };
  if (o.correct)
    for (size_t i = 0; i < n; i++) {
      Matrix3d m = Matrix3d::Zero();
      for (size_t j = 0; j < n; j++) {
        const double hij = 0.5 * (h[i] + h[j]);
        if (j == i || (p[i].x - p[j].x).norm() >= KCUT * hij) continue;
        m += (p[j].mass / p[j].rho) * (p[j].x - p[i].x) * grad_w(i, j, hij).transpose();
      }
      Eigen::SelfAdjointEigenSolver<Matrix3d> es(m);
      if (es.eigenvalues().minCoeff() >= 0.1)
        minv[i] = m.inverse();
      else if (nfallback)
        (*nfallback)++;
    }
  std::vector<Rates> out(n);
  for (size_t i = 0; i < n; i++) {
    Vector3d acc = Vector3d::Zero();
    double drho = 0.0, dedt = 0.0;
    Matrix3d l = Matrix3d::Zero();
    for (size_t j = 0; j < n; j++) {
      if (j == i) continue;
      const Vector3d rij = p[i].x - p[j].x;
      const double r = rij.norm();
      const double hij = 0.5 * (h[i] + h[j]);
      if (r >= KCUT * hij) continue;
      const double q = r / hij;
      const double dwdr =
          -2.0 * q / (std::pow(M_PI, 1.5) * std::pow(hij, 4)) * (3.5 - q * q) * std::exp(-q * q);
      const Vector3d gradw = dwdr * rij / r;
      const Vector3d vij = p[i].v - p[j].v;
      double pi_ij = 0.0;
      if (vij.dot(rij) < 0.0) {
        const double phi = hij * vij.dot(rij) / (r * r + EPS * hij * hij);
        pi_ij = (-VA * 0.5 * (c[i] + c[j]) * phi + VB * phi * phi) / (0.5 * (p[i].rho + p[j].rho));
      }
      const bool full = o.correct == 2;
      Matrix3d t = sigma[i] / (p[i].rho * p[i].rho) * (full ? minv[i] : Matrix3d::Identity()) +
          sigma[j] / (p[j].rho * p[j].rho) * (full ? minv[j] : Matrix3d::Identity()) -
          pi_ij * Matrix3d::Identity();
      if (o.astress > 0.0) {
        const auto w = [&](double rr) {
          const double qq = rr / hij;
          return (2.5 - qq * qq) * std::exp(-qq * qq);
        };
        t += std::pow(w(r) / w(0.5 * (dp[i] + dp[j])), 4) * (rart[i] + rart[j]);
      }
      if (o.mech) {
        acc += p[j].mass * t * gradw;
        drho += p[j].mass * vij.dot(gradw);
        const Matrix3d vjig = (p[j].v - p[i].v) * gradw.transpose();
        dedt += 0.5 * p[j].mass * (t.array() * vjig.array()).sum();
        l += (p[j].mass / p[j].rho) * vjig;
      }
      if (o.heat) {
        // corrected: each atom's kappa renormalised by min(1, tr(M^-1)/3)
        const double ki = iron_kappa(p[i].temp) * std::min(1.0, minv[i].trace() / 3.0),
                     kj = iron_kappa(p[j].temp) * std::min(1.0, minv[j].trace() / 3.0);
        dedt += p[j].mass / (p[i].rho * p[j].rho) * (4.0 * ki * kj / (ki + kj)) *
            (p[i].temp - p[j].temp) * rij.dot(gradw) / (r * r + EPS * hij * hij);
      }
    }
    const double g = mat.at(p[i].type).shear;
    if (o.correct && o.mech) {
      l = l * minv[i];
      drho = -p[i].rho * l.trace();
    }
    const Matrix3d d = 0.5 * (l + l.transpose());
    const Matrix3d w = 0.5 * (l - l.transpose());
    out[i].ds = 2.0 * g * (d - d.trace() / 3.0 * Matrix3d::Identity()) + p[i].s * w.transpose() +
        w * p[i].s;
    out[i].force = p[i].mass * acc;
    out[i].drho = drho;
    out[i].dedt = dedt;
  }
  return out;
}

std::vector<Particle> random_cluster(int n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Particle> p;
  while ((int) p.size() < n) {
    Vector3d x(1.6 * u(gen), 1.6 * u(gen), 1.6 * u(gen));
    bool close = false;
    for (const auto &q : p) close = close || (q.x - x).norm() < 0.45;
    if (close) continue;
    Particle a;
    a.type = (p.size() % 3 == 0) ? 2 : 1;
    a.mass = (a.type == 1) ? 5.01 : 6.3;
    a.x = x;
    a.v = Vector3d(u(gen), u(gen), u(gen)) * 20.0;
    a.rho = ((a.type == 1) ? 7.86 : 8.9) * (1.0 + 0.01 * u(gen));
    a.temp = 350.0 + 45.0 * u(gen);
    Matrix3d s;
    s << u(gen), u(gen), u(gen), 0.0, u(gen), u(gen), 0.0, 0.0, 0.0;
    s(1, 0) = s(0, 1);
    s(2, 0) = s(0, 2);
    s(2, 1) = s(1, 2);
    s(2, 2) = -s(0, 0) - s(1, 1);
    a.s = 1.0e5 * s;
    p.push_back(a);
  }
  return p;
}

}    // namespace

class PairBruteForce : public TriboTest::LammpsTest, public ::testing::WithParamInterface<Options> {};

TEST_P(PairBruteForce, RatesMatchIndependentSum)
{
  const Options o = GetParam();
  const std::map<int, Material> mat = {{1, {7.86, 1.075e8, 5.25e7}}, {2, {8.9, 1.4e8, 4.8e7}}};
  const auto p = random_cluster(30, 2024);

  cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f",
        std::string("newton ") + (o.newton ? "on" : "off"), "region box block -6 6 -6 6 -6 6",
        "create_box 2 box", "mass 1 5.01", "mass 2 6.3", "comm_modify vel yes"});
  for (const auto &a : p)
    cmd(fmt::format("create_atoms {} single {:.17g} {:.17g} {:.17g} units box", a.type, a.x[0],
                    a.x[1], a.x[2]));
  cmd(fmt::format("pair_style tribo/sph h {} stress {} conduction {} astress {} mechanics {} "
                  "precision {} correction {}",
                  o.adaptive ? "adaptive hmax 1.2" : "fixed", o.stress ? "elastic" : "none",
                  o.heat ? "yes" : "no", o.astress, o.mech ? "yes" : "no",
                  o.mixed ? "mixed" : "double",
                  o.correct == 0 ? "none" : (o.correct == 1 ? "gradient" : "full")));
  cmds({"pair_coeff 1 1 7.86 1.075e8 5.25e7", "pair_coeff 2 2 8.9 1.4e8 4.8e7", "pair_coeff 1 2",
        "fix sph all tribo/sph"});
  if (o.heat) cmd("fix heat all tribo/heat Fe.thermal");
  const char *sname[6] = {"1", "2", "3", "4", "5", "6"};
  const int sidx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (size_t k = 0; k < p.size(); k++) {
    const auto &a = p[k];
    const int id = (int) k + 1;
    cmd(fmt::format("set atom {} vx {:.17g} vy {:.17g} vz {:.17g} d_tribo_rho {:.17g}", id,
                    a.v[0], a.v[1], a.v[2], a.rho));
    for (int c = 0; c < 6; c++)
      cmd(fmt::format("set atom {} d2_tribo_s[{}] {:.17g}", id, sname[c],
                      a.s(sidx[c][0], sidx[c][1])));
    if (o.heat) cmd(fmt::format("set atom {} temperature {:.17g}", id, a.temp));
  }
  cmd("run 0 post no");

  int nfallback = 0;
  const auto ref = brute_force(p, mat, o, &nfallback);
  if (o.correct) {
    // the hub counts the atoms that fell back; this sparse cluster (about 4 spacings wide) has
    // both kinds (16 of its 30 fall back)
    const double counted = lmp->modify->get_fix_by_id("sph")->compute_vector(7);
    EXPECT_EQ(counted, nfallback);
    EXPECT_GT(nfallback, 0);
    EXPECT_LT(nfallback, 30);
  }
  double fscale = 0.0, rscale = 0.0, escale = 0.0, sscale = 0.0;
  for (const auto &r : ref) {
    fscale = std::max(fscale, r.force.norm());
    rscale = std::max(rscale, std::fabs(r.drho));
    escale = std::max(escale, std::fabs(r.dedt));
    sscale = std::max(sscale, r.ds.norm());
  }
  // without the mechanics the forces and density rates must be exactly zero (tolerance 0)
  ASSERT_EQ(fscale > 0.0, o.mech);
  ASSERT_EQ(rscale > 0.0, o.mech);
  ASSERT_GT(escale, 0.0);

  auto *atom = lmp->atom;
  const double *drho = dvec("tribo_drho_prev");
  const double *dedt = dvec("tribo_de_prev");
  double **ds = darr("tribo_ds_prev");
  // the mixed pass: single-precision pair terms; the largest error of a rate, over its largest
  // value, measured 3.8e-7 (18 Dec 2026, printed below); the bound is 1e-6
  const double tol = o.mixed ? 1.0e-6 : 1.0e-10;
  int checked = 0;
  double worst[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const auto &r = ref[atom->tag[i] - 1];
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(atom->f[i][k], r.force[k], tol * fscale) << i;
      if (o.mech) worst[0] = std::max(worst[0], std::fabs(atom->f[i][k] - r.force[k]) / fscale);
    }
    EXPECT_NEAR(drho[i], r.drho, tol * rscale);
    EXPECT_NEAR(dedt[i], r.dedt, tol * escale);
    if (o.mech) worst[1] = std::max(worst[1], std::fabs(drho[i] - r.drho) / rscale);
    worst[2] = std::max(worst[2], std::fabs(dedt[i] - r.dedt) / escale);
    for (int c = 0; c < 6; c++) {
      const double want = o.stress ? r.ds(sidx[c][0], sidx[c][1]) : 0.0;
      EXPECT_NEAR(ds[i][c], want, tol * sscale + 1e-300);
      if (o.stress) worst[3] = std::max(worst[3], std::fabs(ds[i][c] - want) / sscale);
    }
    checked++;
  }
  if (o.mixed) {
    double all[4];
    MPI_Allreduce(worst, all, 4, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    std::cout << fmt::format("[ mixed    ] largest error / largest value: force {:.2e}, d rho/dt "
                             "{:.2e}, du/dt {:.2e}, dS/dt {:.2e}\n",
                             all[0], all[1], all[2], all[3]);
  }
  int total = 0;
  MPI_Allreduce(&checked, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, 30);

  // linear momentum: the pair forces sum to zero
  for (int k = 0; k < 3; k++)
    EXPECT_NEAR(sum_atoms([&](int i) { return atom->f[i][k]; }), 0.0, 1e-12 * fscale * 30);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, PairBruteForce,
    ::testing::Values(Options{true, false, true, true, 0.0}, Options{false, false, true, true, 0.0},
                      Options{true, true, true, true, 0.0}, Options{false, true, true, false, 0.0},
                      Options{true, false, false, false, 0.0}, Options{false, false, false, true, 0.0},
                      Options{true, true, true, true, 0.3}, Options{false, false, true, false, 0.3},
                      Options{true, false, false, true, 0.0, false},
                      Options{false, true, false, true, 0.0, false},
                      Options{true, false, true, true, 0.0, true, true},
                      Options{false, true, true, true, 0.3, true, true},
                      Options{true, false, false, true, 0.0, false, true},
                      Options{true, false, true, true, 0.0, true, false, 1},
                      Options{false, true, true, true, 0.3, true, false, 1},
                      Options{false, false, true, false, 0.0, true, true, 1},
                      Options{true, false, false, true, 0.0, false, false, 1},
                      Options{true, false, true, true, 0.0, true, false, 2},
                      Options{false, true, true, true, 0.3, true, false, 2},
                      Options{true, false, false, false, 0.0, true, false, 2},
                      Options{false, false, true, false, 0.0, true, true, 2}),
    [](const ::testing::TestParamInfo<Options> &info) {
      const Options &o = info.param;
      return std::string(o.newton ? "NewtonOn" : "NewtonOff") + (o.adaptive ? "Adaptive" : "Fixed") +
          (o.stress ? "Stress" : "NoStress") + (o.heat ? "Heat" : "NoHeat") +
          (o.astress > 0.0 ? "ArtificialStress" : "") + (o.mech ? "" : "ConductionAlone") +
          (o.mixed ? "Mixed" : "") +
          (o.correct == 1 ? "CorrectedGradient" : (o.correct == 2 ? "CorrectedFull" : ""));
    });

// a 6 x 6 x 6 iron lattice, periodic in x and y, with smooth fields of temperature and density
// and random velocities, evaluated once
class LatticeBlock : public TriboTest::LammpsTest {
 protected:
  void block(const std::string &pair_style, const std::string &newton = "on")
  {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "newton " + newton, "lattice sc 0.855", "region box block 0 6 0 6 -0.5 5.5",
          "create_box 1 box", "create_atoms 1 box", "mass 1 4.9128", "comm_modify vel yes",
          "pair_style " + pair_style, "pair_coeff 1 1 7.86 1.075e8 5.25e7"});
  }
  // the fixes and the state (also after a restart, which keeps neither), then run 0
  void state(const std::vector<std::string> &before_run = {})
  {
    cmds({"fix sph all tribo/sph", "fix heat all tribo/heat Fe.thermal",
          "variable t atom 300+20*sin(x)*cos(y)", "set group all temperature v_t",
          "variable r atom 7.86*(1+0.03*sin(2*x+z))", "set group all d_tribo_rho v_r",
          "velocity all create 300.0 17 loop geom units box"});
    cmds(before_run);
    cmd("run 0 post no");
  }
};

// tribo/sph/omp (package omp 2) equals tribo/sph: forces, rates and virial of one evaluation
// to 1e-12 (only the order of the sums differs)
class PairOMP : public LatticeBlock, public ::testing::WithParamInterface<const char *> {
 protected:
  static constexpr int NV = 7;    // f (3), d rho/dt, du/dt, dS_xx/dt, dS_xy/dt
  std::vector<double> run_block(const std::string &style, const std::string &newton)
  {
    if (style == "tribo/sph/omp") cmd("package omp 2");
    block(style, newton);
    state({"compute p all pressure NULL virial", "thermo_style custom step c_p[*]"});
    const int n = 216;
    std::vector<double> s(NV * n, 0.0), all(s.size());
    const double *drho = dvec("tribo_drho_prev");
    const double *de = dvec("tribo_de_prev");
    double **ds = darr("tribo_ds_prev");
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      double *p = &s[NV * (lmp->atom->tag[i] - 1)];
      for (int k = 0; k < 3; k++) p[k] = lmp->atom->f[i][k];
      p[3] = drho[i];
      p[4] = de[i];
      p[5] = ds[i][0];
      p[6] = ds[i][3];
    }
    MPI_Allreduce(s.data(), all.data(), (int) s.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    auto *c = lmp->modify->get_compute_by_id("p");
    c->compute_vector();
    for (int k = 0; k < 6; k++) all.push_back(c->vector[k]);
    close();
    open();
    return all;
  }
};

TEST_P(PairOMP, EqualsSerial)
{
  const auto serial = run_block("tribo/sph", GetParam());
  const auto omp = run_block("tribo/sph/omp", GetParam());
  ASSERT_EQ(serial.size(), omp.size());
  // one scale for the three force components (their sums cancel to different degrees), one
  // for each rate, one for the virial
  const size_t nv = NV, natoms = 216;
  std::vector<double> scale(nv + 1, 1e-300);
  for (size_t k = 0; k < nv * natoms; k++) {
    const size_t c = (k % nv < 3) ? 0 : k % nv;
    scale[c] = std::max(scale[c], std::fabs(serial[k]));
  }
  scale[1] = scale[2] = scale[0];
  for (size_t k = nv * natoms; k < serial.size(); k++) scale[nv] = std::max(scale[nv], std::fabs(serial[k]));
  ASSERT_GT(scale[0], 0.0);
  ASSERT_GT(scale[5], 0.0);
  for (size_t k = 0; k < serial.size(); k++) {
    const double sc = (k < nv * natoms) ? scale[k % nv] : scale[nv];
    EXPECT_NEAR(omp[k], serial[k], 1e-12 * sc) << "value " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Newton, PairOMP, ::testing::Values("on", "off"),
                         [](const ::testing::TestParamInfo<const char *> &i) {
                           return std::string("Newton") + (i.param[1] == 'n' ? "On" : "Off");
                         });

// precision mixed is a setting of the restart file: a restarted run computes the mixed pass's
// forces bit for bit, which differ from the double pass's (by about 1e-7 of the largest)
class PairPrecision : public LatticeBlock {
 protected:
  std::vector<double> forces()
  {
    std::vector<double> f(3 * 216, 0.0), all(f.size());
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int k = 0; k < 3; k++) f[3 * (lmp->atom->tag[i] - 1) + k] = lmp->atom->f[i][k];
    MPI_Allreduce(f.data(), all.data(), (int) f.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }
};

TEST_F(PairPrecision, MixedSurvivesARestart)
{
  block("tribo/sph precision double");
  state();
  const auto fdouble = forces();
  close();
  open();
  block("tribo/sph precision mixed");
  state();
  const auto fmixed = forces();
  cmd("write_restart tribotest_precision.restart");
  close();
  open();
  cmd("read_restart tribotest_precision.restart");
  state();
  const auto frestart = forces();
  double scale = 0.0, differs = 0.0;
  for (size_t k = 0; k < fmixed.size(); k++) {
    scale = std::max(scale, std::fabs(fdouble[k]));
    differs = std::max(differs, std::fabs(fmixed[k] - fdouble[k]));
    EXPECT_EQ(frestart[k], fmixed[k]) << k;
  }
  EXPECT_GT(differs, 1e-9 * scale);    // the two passes are not the same
  EXPECT_LT(differs, 1e-6 * scale);
}

// truncation shifted: the forces differ from the cut kernel's by the shift (small: the
// gradient at 3h is 1.6e-3 of its largest), and a restart keeps the choice, also together
// with precision mixed (both ride in one word of the restart settings)
TEST_F(PairPrecision, ShiftedTruncationSurvivesARestart)
{
  block("tribo/sph");
  state();
  const auto fcut = forces();
  close();
  for (const char *precision : {"double", "mixed"}) {
    open();
    block(fmt::format("tribo/sph truncation shifted precision {}", precision));
    state();
    const auto fshift = forces();
    cmd("write_restart tribotest_truncation.restart");
    close();
    open();
    cmd("read_restart tribotest_truncation.restart");
    state();
    const auto frestart = forces();
    double scale = 0.0, differs = 0.0;
    for (size_t k = 0; k < fshift.size(); k++) {
      scale = std::max(scale, std::fabs(fcut[k]));
      differs = std::max(differs, std::fabs(fshift[k] - fcut[k]));
      EXPECT_EQ(frestart[k], fshift[k]) << precision << " " << k;
    }
    EXPECT_GT(differs, 1e-5 * scale) << precision;
    EXPECT_LT(differs, 1e-1 * scale) << precision;
    close();
  }
  open();
}

// The tensile instability and its remedy: an iron block stretched along x at a constant rate
// (fix deform with remap v, periodic) pairs up its lattice planes at about 1 % strain; with
// Monaghan's artificial stress (astress 0.3) it stays uniform past that.  Measured: at step 500
// (1.2 % strain, about 1.5 GPa tension) the closest pair is 0.90 a without, 1.00 a with it
// (a = 0.855 um, the unstretched spacing; with it the block pairs up too by 1.6 %).
class TensileInstability : public TriboTest::LammpsTest {
 protected:
  double closest_pair_after(double astress, int nsteps)
  {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p p",
          "lattice sc 0.855", "region box block 0 20 0 6 0 6", "create_box 1 box",
          "create_atoms 1 box", "mass 1 4.9128", "comm_modify vel yes",
          fmt::format("pair_style tribo/sph astress {}", astress),
          "pair_coeff 1 1 7.86 1.075e8 5.25e7", "fix sph all tribo/sph",
          "fix pull all deform 1 x erate 0.8 remap v", "variable vx atom 0.8*x",
          "velocity all set v_vx NULL NULL units box",
          "velocity all create 0.01 4711 units box loop geom sum yes", "timestep 3e-5",
          fmt::format("run {} post no", nsteps)});
    auto *atom = lmp->atom;
    const int n = 720;
    std::vector<double> mine(3 * n, 0.0), x(3 * n);
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) mine[3 * (atom->tag[i] - 1) + k] = atom->x[i][k];
    MPI_Allreduce(mine.data(), x.data(), 3 * n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const double *prd = lmp->domain->prd;
    double best = 1e30;
    for (int i = 0; i < n; i++)
      for (int j = i + 1; j < n; j++) {
        double rsq = 0.0;
        for (int k = 0; k < 3; k++) {
          double d = x[3 * i + k] - x[3 * j + k];
          d -= prd[k] * std::round(d / prd[k]);
          rsq += d * d;
        }
        best = std::min(best, rsq);
      }
    return std::sqrt(best);
  }
};

TEST_F(TensileInstability, PlanesPairWithoutArtificialStressNotWithIt)
{
  const double plain = closest_pair_after(0.0, 500);
  close();
  open();
  const double remedied = closest_pair_after(0.3, 500);
  EXPECT_LT(plain, 0.95 * 0.855);
  EXPECT_GT(remedied, 0.99 * 0.855);
}
