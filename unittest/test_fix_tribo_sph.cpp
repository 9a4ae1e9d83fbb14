// The SPH solid in time: conservation, time-step convergence, wave speeds, restart.
// Numbers asserted are the issue's; each test prints what it measured.

#include "tribo_test.h"

#include "comm.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>

using TriboTest::LammpsTest;

namespace {
const double RHO0 = 7.86, BULK = 1.075e8, SHEAR = 5.25e7, A = 0.855;
const double MASS = RHO0 * A * A * A;    // consistent with the lattice

// an nx x ny x nz simple-cubic iron block; periodic ("p p p") or free in a larger box
std::vector<std::string> block(int nx, int ny, int nz, const std::string &bnd,
                               const std::string &pair_extra = "")
{
  std::vector<std::string> c = {"units micro", "atom_style atomic", "atom_modify map array",
                                "boundary " + bnd, "lattice sc 0.855"};
  if (bnd == "p p p") {
    c.push_back(fmt::format("region box block 0 {} 0 {} 0 {}", nx, ny, nz));
    c.push_back("create_box 1 box");
    c.push_back("create_atoms 1 box");
  } else {
    c.push_back(fmt::format("region box block -4 {} -4 {} -4 {}", nx + 4, ny + 4, nz + 4));
    c.push_back(fmt::format("region solid block -0.5 {} -0.5 {} -0.5 {}", nx - 0.5, ny - 0.5,
                            nz - 0.5));
    c.push_back("create_box 1 box");
    c.push_back("create_atoms 1 region solid");
  }
  c.push_back(fmt::format("mass 1 {:.17g}", MASS));
  c.push_back("comm_modify vel yes");
  c.push_back("pair_style tribo/sph " + pair_extra);
  c.push_back(fmt::format("pair_coeff 1 1 {} {} {}", RHO0, BULK, SHEAR));
  c.push_back("fix sph all tribo/sph");
  return c;
}
}    // namespace

class SolidTest : public LammpsTest {
 protected:
  double kinetic()
  {
    auto *atom = lmp->atom;
    return sum_atoms([&](int i) {
      const double *v = atom->v[i];
      return 0.5 * mass_of(i) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    });
  }
  double internal()
  {
    const double *e = dvec("tribo_e");
    return sum_atoms([&](int i) { return mass_of(i) * e[i]; });
  }
};

// momentum to round-off and energy (kinetic + internal) to 1e-4 of a free, undamped,
// vibrating elastic block over 2000 steps
TEST_F(SolidTest, IsolatedBlockConservesMomentumAndEnergy)
{
  cmds(block(8, 8, 8, "f f f", "viscosity 0 0"));
  // a smooth breathing mode plus a shear mode; dt = 5e-6 us = 0.023 h/c (at 1e-5 us the
  // deviation is 2e-4: the energy error of the predictor-corrector falls as dt^3)
  cmds({"variable vx atom 2.0*sin(PI*(x-3.5*0.855)/(7*0.855))",
        "variable vy atom 1.0*sin(PI*(z-3.5*0.855)/(7*0.855))", "velocity all set v_vx v_vy 0",
        "timestep 5e-6", "run 0 post no"});
  const double e0 = kinetic() + internal();
  auto *atom = lmp->atom;
  double p0[3], pscale = sum_atoms([&](int i) {
    return mass_of(i) * std::sqrt(atom->v[i][0] * atom->v[i][0] + atom->v[i][1] * atom->v[i][1] +
                                  atom->v[i][2] * atom->v[i][2]);
  });
  for (int k = 0; k < 3; k++) p0[k] = sum_atoms([&](int i) { return mass_of(i) * atom->v[i][k]; });
  double maxdev = 0.0;
  for (int chunk = 0; chunk < 20; chunk++) {
    cmd("run 100 pre no post no");
    maxdev = std::max(maxdev, std::fabs(kinetic() + internal() - e0) / e0);
  }
  for (int k = 0; k < 3; k++) {
    const double p = sum_atoms([&](int i) { return mass_of(i) * atom->v[i][k]; });
    EXPECT_NEAR(p, p0[k], 1e-12 * pscale);
  }
  EXPECT_LT(maxdev, 1.0e-4);
  EXPECT_GT(internal(), 1e-3 * e0);    // the block really vibrated: energy went into u and back
  if (lmp->comm->me == 0) std::printf("[ measured ] energy deviation over 2000 steps: %.3e\n", maxdev);
}

// error of a short run against a dt/8 reference falls as dt^2
TEST_F(SolidTest, TimeStepConvergenceIsSecondOrder)
{
  const double dt0 = 2e-5, tend = 160 * dt0;
  std::vector<std::vector<double>> states;
  for (int level = 0; level <= 3; level++) {
    const double dt = dt0 / (1 << level);
    if (level) {
      close();
      open();
    }
    cmds(block(6, 6, 6, "f f f"));
    cmds({"velocity all create 20.0 777 dist gaussian mom yes rot yes units box",
          fmt::format("timestep {:.17g}", dt), fmt::format("run {} post no", (int) std::lround(tend / dt))});
    std::vector<double> s(3 * 216 * 2, 0.0), all(s.size());
    auto *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) {
        s[6 * (atom->tag[i] - 1) + k] = atom->x[i][k];
        s[6 * (atom->tag[i] - 1) + 3 + k] = atom->v[i][k];
      }
    MPI_Allreduce(s.data(), all.data(), (int) s.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    states.push_back(all);
  }
  std::vector<double> err;
  for (int level = 0; level < 3; level++) {
    double e = 0.0;
    for (size_t k = 0; k < states[3].size(); k++)
      if (k % 6 >= 3) e = std::max(e, std::fabs(states[level][k] - states[3][k]));
    err.push_back(e);
  }
  // against a reference at dt/8, errors C (dt^2 - (dt/8)^2) give ratios 63/15 and 15/3
  const double r1 = err[0] / err[1], r2 = err[1] / err[2];
  if (lmp->comm->me == 0)
    std::printf("[ measured ] velocity errors %.3e %.3e %.3e, ratios %.2f %.2f (dt^2: 4.20 5.00)\n",
                err[0], err[1], err[2], r1, r2);
  EXPECT_GT(err[2], 0.0);
  EXPECT_NEAR(r1 / (63.0 / 15.0), 1.0, 0.12);
  EXPECT_NEAR(r2 / 5.0, 1.0, 0.12);
}

// first kinetic-energy minimum of a standing wave comes at a quarter period L/(4c)
static double quarter_period(const std::function<double()> &ke, double dt, int nmax,
                             const std::function<void(const std::string &)> &run)
{
  std::vector<double> k;
  k.push_back(ke());
  for (int n = 0; n < nmax; n++) {
    run("run 1 pre no post no");
    k.push_back(ke());
    const int m = (int) k.size() - 2;
    if (m >= 1 && k[m] < k[m - 1] && k[m] <= k[m + 1]) {
      const double denom = k[m - 1] - 2.0 * k[m] + k[m + 1];
      const double shift = (denom > 0.0) ? 0.5 * (k[m - 1] - k[m + 1]) / denom : 0.0;
      return (m + shift) * dt;
    }
  }
  return -1.0;
}

class WaveTest : public SolidTest, public ::testing::WithParamInterface<int> {};

TEST_P(WaveTest, SpeedMatchesTheory)
{
  const bool shear = GetParam() == 1;
  const double dt = 1e-5;
  cmds(block(40, 3, 3, "p p p"));
  cmds({"variable vv atom 0.1*sin(2*PI*x/lx)",
        shear ? "velocity all set 0 v_vv 0" : "velocity all set v_vv 0 0",
        fmt::format("timestep {}", dt), "run 0 post no"});
  const double tq = quarter_period([&] { return kinetic(); }, dt, 2000,
                                   [&](const std::string &c) { cmd(c); });
  ASSERT_GT(tq, 0.0);
  const double len = 40 * A;
  const double c = len / (4.0 * tq);
  const double theory = shear ? std::sqrt(SHEAR / RHO0) : std::sqrt((BULK + 4.0 * SHEAR / 3.0) / RHO0);
  if (lmp->comm->me == 0)
    std::printf("[ measured ] %s wave speed %.1f um/us, theory %.1f, error %.2f %%\n",
                shear ? "shear" : "longitudinal", c, theory, 100.0 * (c / theory - 1.0));
  EXPECT_NEAR(c / theory, 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Waves, WaveTest, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int> &i) {
                           return std::string(i.param ? "Shear" : "Longitudinal");
                         });

// 200 steps straight = 100 steps, write_restart, read_restart, 100 steps, in every state
TEST_F(SolidTest, RestartContinuesExactly)
{
  auto setup_run = [&](bool) {
    cmds(block(6, 6, 6, "f f f"));
    cmds({"fix heat all tribo/heat Fe.thermal", "variable tx atom 300+8*x",
          "set group all temperature v_tx", "velocity all create 20.0 99 dist gaussian units box",
          "timestep 4e-5"});
  };
  setup_run(true);
  cmd("run 200 post no");
  auto snapshot = [&]() {
    auto *atom = lmp->atom;
    const int nper = 3 + 3 + 1 + 1 + 6 + 1;
    std::vector<double> s(216 * nper, 0.0), all(s.size());
    const double *rho = dvec("tribo_rho");
    const double *e = dvec("tribo_e");
    double **sd = darr("tribo_s");
    for (int i = 0; i < atom->nlocal; i++) {
      double *p = &s[nper * (atom->tag[i] - 1)];
      for (int k = 0; k < 3; k++) p[k] = atom->x[i][k], p[3 + k] = atom->v[i][k];
      p[6] = rho[i];
      p[7] = e[i];
      for (int k = 0; k < 6; k++) p[8 + k] = sd[i][k];
      p[14] = atom->temperature[i];
    }
    MPI_Allreduce(s.data(), all.data(), (int) s.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  };
  const auto straight = snapshot();

  close();
  open();
  setup_run(true);
  cmds({"run 100 post no", "write_restart tribo_restart.bin"});
  close();
  open();
  cmds({"read_restart tribo_restart.bin", "fix sph all tribo/sph",
        "fix heat all tribo/heat Fe.thermal", "run 100 post no"});
  const auto split = snapshot();
  // relative to each quantity's largest magnitude over the atoms
  const int nper = 15;
  std::vector<double> scale(nper, 1e-300);
  for (size_t k = 0; k < straight.size(); k++)
    scale[k % nper] = std::max(scale[k % nper], std::fabs(straight[k]));
  double maxrel = 0.0;
  for (size_t k = 0; k < straight.size(); k++) {
    EXPECT_NEAR(split[k], straight[k], 1e-12 * scale[k % nper])
        << "value " << k % nper << " atom " << k / nper + 1;
    maxrel = std::max(maxrel, std::fabs(split[k] - straight[k]) / scale[k % nper]);
  }
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] largest relative difference after restart: %.3e\n", maxrel);
    std::remove("tribo_restart.bin");
  }
  // the solid must have changed, or the test proves nothing
  EXPECT_GT(std::fabs(straight[7]), 0.0);
  EXPECT_GT(std::fabs(straight[14] - 300.0), 0.0);
}

// adapt yes: a user who sets no time step (micro's default is 2 us, 30,000 x too large) gets
// the CFL estimate at setup and after every step, and the run stays stable
TEST_F(SolidTest, AdaptiveTimeStepFromCFL)
{
  auto cmdsv = block(6, 6, 6, "f f f");
  cmdsv.back() = "fix sph all tribo/sph adapt yes";
  cmds(cmdsv);
  cmds({"velocity all create 20.0 99 dist gaussian units box", "run 0 post no"});
  const double e0 = kinetic() + internal();
  cmd("run 300 post no");
  auto *fix = lmp->modify->get_fix_by_id("sph");
  const double dtcfl = fix->compute_vector(1);
  const double drift = std::fabs(kinetic() + internal() - e0) / e0;
  if (lmp->comm->me == 0)
    std::printf("[ measured ] adaptive dt %.4g (CFL estimate %.4g), energy change %.2e over 300 steps\n",
                lmp->update->dt, dtcfl, drift);
  EXPECT_LT(lmp->update->dt, 1e-4);
  EXPECT_NEAR(lmp->update->dt, dtcfl, 0.05 * dtcfl);
  EXPECT_LT(drift, 1e-2);
}

// the predictor: a free elastic cube with random velocities and no viscosity at the CFL
// estimate.  With Euler's predictor for rho and S the velocity-stress oscillator grows by
// (omega dt)^4 / 4 per step (linear stability analysis of the scheme), so the energy error
// grows exponentially (measured: 1.2 of the energy after 4000 steps, 59 after 8000); with
// Adams-Bashforth's it is damped, and what remains is the scheme's secular O(dt^2) error
// (0.15 and 0.23; 0.008 at a quarter of the step)
TEST_F(SolidTest, UndampedSolidStaysBoundedAtTheCflStep)
{
  auto drift_at = [&](const std::string &predictor) {
    auto c = block(6, 6, 6, "f f f", "viscosity 0 0");
    c.back() = "fix sph all tribo/sph predictor " + predictor;
    cmds(c);
    cmds({"velocity all create 20.0 777 dist gaussian mom yes rot yes units box",
          "timestep 1e-5", "run 0 post no"});
    auto *fix = lmp->modify->get_fix_by_id("sph");
    cmds({fmt::format("timestep {:.17g}", fix->compute_vector(1)), "run 0 post no"});
    const double e0 = kinetic() + internal();
    std::vector<double> dev;
    for (int chunk = 0; chunk < 2; chunk++) {
      cmd("run 4000 pre no post no");
      dev.push_back(std::fabs(kinetic() + internal() - e0) / e0);
    }
    return dev;
  };
  const auto ab2 = drift_at("ab2");
  close();
  open();
  const auto euler = drift_at("euler");
  if (lmp->comm->me == 0)
    std::printf("[ measured ] energy error after 4000 and 8000 steps at the CFL step: ab2 %.3g %.3g, "
                "euler %.3g %.3g\n", ab2[0], ab2[1], euler[0], euler[1]);
  // bounded: no exponential growth between the two halves, and within the secular error
  EXPECT_LT(ab2[1], 2.0 * ab2[0]);
  EXPECT_LT(ab2[1], 0.5);
  // the test can fail: Euler's predictor grows exponentially on the same cube
  EXPECT_GT(euler[1], 10.0 * euler[0]);
}
