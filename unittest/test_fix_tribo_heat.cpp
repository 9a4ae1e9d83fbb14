// Heat conduction: 1-D profile against the erf solution and its convergence with resolution,
// the contact temperature of two materials from their effusivities, and the iron table.

#include "tribo_test.h"

#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <fstream>

using TriboTest::LammpsTest;

namespace {
const double RHO0 = 7.86, KAPPA = 80.0, CP = 450.0;    // SI kappa; micro kappa = 1e3 x

void write_constant_table(const std::string &name)
{
  std::ofstream out(name);
  out << "# DATE: 2026-12-12 UNITS: si CONTRIBUTOR: test CITATION: constant iron-like values\n"
      << "100 " << KAPPA << " " << CP << "\n1000 " << KAPPA << " " << CP << "\n";
}
}    // namespace

class HeatTest : public LammpsTest {
 protected:
  // periodic bar of nx sites (spacing a) along x, hot slab [L/4, 3L/4) of type 2 at 400 K,
  // the rest type 1 at 300 K; the solid is frozen (fix tribo/sph on an empty group)
  void bar(int nx, double a, double rho2, const std::string &table,
           const std::string &pair_args = "")
  {
    const double m1 = RHO0 * a * a * a, m2 = rho2 * a * a * a;
    cmds({"units micro", "atom_style atomic", "boundary p p p", fmt::format("lattice sc {}", a),
          fmt::format("region box block 0 {} 0 4 0 4", nx), "create_box 2 box",
          "create_atoms 1 box", fmt::format("region hot block {} {} INF INF INF INF", nx / 4 - 0.25, 3 * nx / 4 - 0.25),
          "group hot region hot", "set group hot type 2", fmt::format("mass 1 {:.17g}", m1),
          fmt::format("mass 2 {:.17g}", m2), "comm_modify vel yes", "pair_style tribo/sph " + pair_args,
          fmt::format("pair_coeff 1 1 {} 1.075e8 5.25e7", RHO0),
          fmt::format("pair_coeff 2 2 {} 1.075e8 5.25e7", rho2), "pair_coeff 1 2",
          "group frozen empty", "fix sph frozen tribo/sph", "fix heat all tribo/heat " + table,
          "set type 1 temperature 300", "set type 2 temperature 400"});
  }
  // du/dt of atom 1 of a pair of particles 0.9 um apart at temperatures t1 and t2, with the
  // fix tribo/heat arguments given; leaves a fresh instance behind
  double pair_rate(const std::string &heatargs, double t1, double t2)
  {
    cmds({"units micro", "atom_style atomic", "boundary f f f", "region box block -5 5 -5 5 -5 5",
          "create_box 1 box", "create_atoms 1 single 0 0 0 units box",
          "create_atoms 1 single 0.9 0 0 units box", "mass 1 5.0", "comm_modify vel yes",
          "pair_style tribo/sph", "pair_coeff 1 1 7.86 1.075e8 5.25e7", "fix sph all tribo/sph",
          "fix heat all tribo/heat " + heatargs, fmt::format("set atom 1 temperature {}", t1),
          fmt::format("set atom 2 temperature {}", t2), "run 0 post no"});
    const double *de = dvec("tribo_de_prev");
    double mine = 0.0, all;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->tag[i] == 1) mine = de[i];
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    close();
    open();
    return all;
  }
  // L2 error of T against the two-interface erf solution, relative to the 100 K step
  double erf_error(double len, double a, double time)
  {
    const double alpha = KAPPA * 1e3 / (RHO0 * CP);    // um^2/us
    const double s = 2.0 * std::sqrt(alpha * time);
    auto *atom = lmp->atom;
    double n = sum_atoms([](int) { return 1.0; });
    // interfaces halfway between the last cold and the first hot site
    const double xa = 0.25 * len - 0.5 * a, xb = 0.75 * len - 0.5 * a;
    const double sq = sum_atoms([&](int i) {
      const double x = atom->x[i][0];
      double t = 300.0;
      for (int image = -1; image <= 1; image++)
        t += 50.0 * (std::erf((x - xa + image * len) / s) - std::erf((x - xb + image * len) / s));
      return (atom->temperature[i] - t) * (atom->temperature[i] - t);
    });
    return std::sqrt(sq / n) / 100.0;
  }
};

TEST_F(HeatTest, ProfileFollowsErfSolution)
{
  // default settings (kernel cutoff 3h): under 2 % of the 100 K step
  write_constant_table("constant.thermal");
  bar(40, 0.855, RHO0, "constant.thermal");
  cmds({"timestep 0.002", "run 250 post no"});
  const double err = erf_error(40 * 0.855, 0.855, 0.5);
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] L2 error of T vs erf, default settings: %.3f %%\n", 100 * err);
    std::remove("constant.thermal");
  }
  EXPECT_LT(err, 0.02);
}

TEST_F(HeatTest, ProfileErrorFallsWithResolution)
{
  // At fixed h/spacing two biases of the conduction sum do not shrink with the spacing: the
  // regulariser eps h^2 (about -1 % of the diffusivity at eps = 0.01) and the kernel tail cut
  // at 3h (about +1.6 %); together they hold the default error near 0.1 %.  With both made
  // negligible (eps 1e-6, cutoff 4h) refining the spacing converges.
  write_constant_table("constant.thermal");
  std::vector<double> errs;
  const double len = 40 * 0.855, time = 0.5;
  for (int refine : {1, 2}) {
    if (refine > 1) {
      close();
      open();
    }
    const double a = 0.855 / refine;
    bar(40 * refine, a, RHO0, "constant.thermal", "cutoff 4 eps 1e-6");
    const double dt = 0.002 / (refine * refine);
    cmds({fmt::format("timestep {}", dt), fmt::format("run {} post no", (int) std::lround(time / dt))});
    errs.push_back(erf_error(len, a, time));
  }
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] L2 error of T vs erf, cutoff 4h, eps 1e-6: %.4f %% at a, %.4f %% at a/2\n",
                100 * errs[0], 100 * errs[1]);
    std::remove("constant.thermal");
  }
  EXPECT_LT(errs[1], 0.7 * errs[0]);
}

// The explicit conduction limit courant h^2 rho C_p / kappa (courant 0.1) is fix tribo/sph's
// CFL estimate when the particles are frozen; at twice it the bar runs away, and the same
// run with adapt yes stays within the initial temperatures.
TEST_F(HeatTest, ConductionLimitsTheTimeStep)
{
  write_constant_table("constant.thermal");
  const double h = 1.2 * 0.855, alpha = KAPPA * 1e3 / (RHO0 * CP);
  const double limit = 0.1 * h * h / alpha;
  bar(40, 0.855, RHO0, "constant.thermal");
  cmds({"run 0 post no"});
  EXPECT_NEAR(lmp->modify->get_fix_by_id("sph")->compute_vector(1), limit, 1e-12 * limit);
  cmds({fmt::format("timestep {:.17g}", 2.0 * limit)});
  EXPECT_LMP_ERROR(cmd("run 300 post no"), "Fix tribo/heat: temperature .* is outside the thermal table");

  close();
  open();
  bar(40, 0.855, RHO0, "constant.thermal");
  cmds({"unfix sph", "fix sph frozen tribo/sph adapt yes", fmt::format("timestep {:.17g}", 2.0 * limit),
        "run 300 post no"});
  EXPECT_NEAR(lmp->update->dt, limit, 1e-12 * limit);
  const double tmin = -max_atoms([&](int i) { return -lmp->atom->temperature[i]; });
  const double tmax = max_atoms([&](int i) { return lmp->atom->temperature[i]; });
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] conduction limit %.4g us; T after 300 adaptive steps in [%.2f, %.2f] K\n",
                limit, tmin, tmax);
    std::remove("constant.thermal");
  }
  EXPECT_GE(tmin, 300.0);
  EXPECT_LE(tmax, 400.0);
}

TEST_F(HeatTest, ContactTemperatureFromEffusivities)
{
  // same kappa and Cp, the hot block twice as dense: effusivity ratio sqrt(2)
  write_constant_table("constant.thermal");
  bar(80, 0.855, 2.0 * RHO0, "constant.thermal");
  cmds({"timestep 0.002", "run 200 post no"});
  auto *atom = lmp->atom;
  const double a = 0.855, xi = 20 * a - 0.5 * a;    // interface between sites 19 and 20
  const double left = sum_atoms([&](int i) { return std::fabs(atom->x[i][0] - (xi - 0.5 * a)) < 0.1 ? atom->temperature[i] : 0.0; });
  const double right = sum_atoms([&](int i) { return std::fabs(atom->x[i][0] - (xi + 0.5 * a)) < 0.1 ? atom->temperature[i] : 0.0; });
  const double nl = sum_atoms([&](int i) { return std::fabs(atom->x[i][0] - (xi - 0.5 * a)) < 0.1 ? 1.0 : 0.0; });
  const double tc = 0.5 * (left / nl + right / nl);
  const double e1 = std::sqrt(RHO0), e2 = std::sqrt(2.0 * RHO0);
  const double theory = (e1 * 300.0 + e2 * 400.0) / (e1 + e2);
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] contact temperature %.2f K, effusivity theory %.2f K\n", tc, theory);
    std::remove("constant.thermal");
  }
  EXPECT_NEAR(tc, theory, 1.0);
  EXPECT_GT(std::fabs(tc - 350.0), 5.0);    // not simply the mean
}

TEST_F(HeatTest, IronTableSetsConductivity)
{
  // one hot and one cold particle: the energy flux is proportional to 4 k_i k_j/(k_i + k_j)
  // with k from potentials/Fe.thermal at each particle's temperature
  write_constant_table("constant.thermal");
  const double iron = pair_rate("Fe.thermal", 350.0, 650.0);
  const double flat = pair_rate("constant.thermal", 350.0, 650.0);
  const double k1 = 74.4, k2 = 54.7 + 0.5 * (48.8 - 54.7);    // table at 350 K and 650 K
  const double expect = (4.0 * k1 * k2 / (k1 + k2)) / (2.0 * KAPPA);
  if (lmp->comm->me == 0) std::remove("constant.thermal");
  EXPECT_GT(iron, 0.0);    // the cold particle gains heat
  EXPECT_NEAR(iron / flat, expect, 1e-12);
}

TEST_F(HeatTest, NearestLookupTakesTheClosestRow)
{
  // the paper's rule: kappa at 640 K is the 600 K row (54.7), linear gives 54.7 - 0.4 * 5.9
  const double nearest = pair_rate("Fe.thermal lookup nearest", 640.0, 640.001);
  const double linear = pair_rate("Fe.thermal lookup linear", 640.0, 640.001);
  EXPECT_NEAR(nearest / linear, 54.7 / (54.7 - 0.4 * 5.9), 1e-6);
}

TEST_F(HeatTest, HeldGroupStaysAndEnergyIsAccounted)
{
  // the hot block is held at 400 K: it stays there, the cold block warms, and the heat the
  // hold puts in equals the rise of the thermal energy (no other source in a frozen solid)
  write_constant_table("constant.thermal");
  bar(40, 0.855, RHO0, "constant.thermal");
  // unfix deletes the temperatures this fix created: set them again
  cmds({"unfix heat", "fix heat all tribo/heat constant.thermal hold hot 400",
        "set type 1 temperature 300", "set type 2 temperature 400", "timestep 0.002",
        "run 0 post no"});
  auto *fix = lmp->modify->get_fix_by_id("heat");
  const double e0 = fix->compute_vector(0);
  cmd("run 200 post no");
  const double e1 = fix->compute_vector(0), held = fix->compute_vector(1);
  auto *atom = lmp->atom;
  const double hotmax = max_atoms([&](int i) { return atom->type[i] == 2 ? std::fabs(atom->temperature[i] - 400.0) : 0.0; });
  const double coldmean = sum_atoms([&](int i) { return atom->type[i] == 1 ? atom->temperature[i] : 0.0; }) /
      sum_atoms([&](int i) { return atom->type[i] == 1 ? 1.0 : 0.0; });
  if (lmp->comm->me == 0) {
    std::printf("[ measured ] held heat %.6g, thermal energy rise %.6g, relative difference %.2e\n",
                held, e1 - e0, std::fabs(held / (e1 - e0) - 1.0));
    std::remove("constant.thermal");
  }
  EXPECT_EQ(hotmax, 0.0);
  EXPECT_GT(coldmean, 301.0);
  EXPECT_GT(held, 0.0);
  EXPECT_NEAR(held / (e1 - e0), 1.0, 1e-3);
}

TEST_F(HeatTest, ThermalEnergyConservedWithIronTable)
{
  // conduction only moves heat: sum m H(T) with the iron table's Cp(T) stays constant
  bar(40, 0.855, RHO0, "Fe.thermal");
  cmds({"timestep 0.002", "run 0 post no"});
  auto *fix = lmp->modify->get_fix_by_id("heat");
  const double e0 = fix->compute_vector(0);
  cmd("run 250 post no");
  const double e1 = fix->compute_vector(0);
  const double moved = sum_atoms([&](int i) { return lmp->atom->type[i] == 1 ? mass_of(i) * CP * (lmp->atom->temperature[i] - 300.0) : 0.0; });
  if (lmp->comm->me == 0)
    std::printf("[ measured ] iron table: thermal energy change %.3e of the heat moved %.3e\n",
                e1 - e0, moved);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(std::fabs(e1 - e0), 1e-3 * moved);
}
