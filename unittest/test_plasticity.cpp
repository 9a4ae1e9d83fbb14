// Thermo-plasticity of pair tribo/sph (tribo_sph_material.h): the yield stresses against
// their formulas typed out here, the radial return against its closed form (linear
// hardening) and its defining equation (Johnson-Cook), melting approached, the elastic
// table's thermal strain against a hand trapezoid; in LAMMPS the clamped and free thermal
// expansion of a periodic lattice, the booking of the plastic heat, and bad input.

#include "tribo_test.h"

#include "tribo_elastic_table.h"
#include "tribo_sph_material.h"
#include "tribo_thermal_table.h"

#include "input.h"
#include "modify.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

using namespace LAMMPS_NS::TriboSPH;
using TriboTest::LammpsTest;

namespace {

// Armco iron as Johnson and Cook (1983) give it, in Pa and 1/s
Yield armco()
{
  Yield y;
  y.kind = Yield::JOHNSON_COOK;
  y.a = 175e6;
  y.b = 380e6;
  y.n = 0.32;
  y.c = 0.06;
  y.rate0 = 1.0;
  y.m = 0.55;
  y.tmelt = 1811.0;
  return y;
}

// a deviator (trace 0) of von Mises stress sigma, in a random direction
void random_deviator(std::mt19937 &gen, double sigma, double *s)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 6; k++) s[k] = u(gen);
  const double tr = (s[0] + s[1] + s[2]) / 3.0;
  for (int k = 0; k < 3; k++) s[k] -= tr;
  const double vm = von_mises(s);
  for (int k = 0; k < 6; k++) s[k] *= sigma / vm;
}

}    // namespace

TEST(Yield, JohnsonCookAgainstItsFormula)
{
  const Yield y = armco();
  const double tref = 300.0;
  for (double t : {200.0, 300.0, 450.0, 900.0, 1500.0, 1800.0}) {
    for (double eps : {0.0, 0.05, 0.5}) {
      for (double rate : {0.0, 0.5, 1.0, 1.0e3, 1.0e5}) {
        const double hard = 175e6 + 380e6 * std::pow(eps, 0.32);
        const double rfac = 1.0 + 0.06 * std::log(std::max(rate, 1.0));
        const double tstar = (t - 300.0) / (1811.0 - 300.0);
        const double soft = (t <= 300.0) ? 1.0 : 1.0 - std::pow(tstar, 0.55);
        EXPECT_NEAR(yield_stress(y, eps, rate, t, tref), hard * rfac * soft, 1e-12 * hard * rfac)
            << "T " << t << " eps " << eps << " rate " << rate;
      }
    }
  }
  // T* -> 1: the yield stress goes to zero, and stays there above the melting point
  EXPECT_GT(yield_stress(y, 0.1, 0.0, 1810.0, tref), 0.0);
  EXPECT_LT(yield_stress(y, 0.1, 0.0, 1810.0, tref), 0.01 * yield_stress(y, 0.1, 0.0, tref, tref));
  EXPECT_EQ(yield_stress(y, 0.1, 0.0, 1811.0, tref), 0.0);
  EXPECT_EQ(yield_stress(y, 0.1, 0.0, 2500.0, tref), 0.0);
}

TEST(Yield, LinearHardening)
{
  Yield y;
  y.kind = Yield::LINEAR;
  y.a = 2.0e8;
  y.b = 5.0e8;
  for (double eps : {0.0, 0.01, 0.3})
    EXPECT_DOUBLE_EQ(yield_stress(y, eps, 1e6, 1500.0, 300.0), 2.0e8 + 5.0e8 * eps);
}

TEST(RadialReturn, LinearHardeningClosedForm)
{
  std::mt19937 gen(7);
  Yield y;
  y.kind = Yield::LINEAR;
  y.a = 175e6;
  y.b = 380e6;
  const double g = 81.8e9;
  for (int trial = 0; trial < 50; trial++) {
    double s[6], s0[6];
    const double eps = 0.01 * trial;
    const double sy = 175e6 + 380e6 * eps;
    const double sigma = sy * (1.0 + 0.05 * (trial % 7) - 0.1);    // some below yield
    random_deviator(gen, sigma, s);
    std::copy(s, s + 6, s0);
    const auto r = radial_return(s, g, eps, 300.0, 1e-8, y, 300.0);
    const double deps = (sigma > sy) ? (sigma - sy) / (3.0 * g + 380e6) : 0.0;
    EXPECT_NEAR(r.deps, deps, 1e-14 + 1e-12 * deps);
    const double expect = (sigma > sy) ? sy + 380e6 * deps : sigma;
    EXPECT_NEAR(von_mises(s), expect, 1e-10 * expect);
    EXPECT_NEAR(r.sigma, expect, 1e-10 * expect);
    // radial: the direction is kept
    for (int k = 0; k < 6; k++) EXPECT_NEAR(s[k] * sigma, s0[k] * expect, 1e-9 * sigma * expect);
  }
}

TEST(RadialReturn, JohnsonCookSolvesItsEquation)
{
  std::mt19937 gen(11);
  const Yield y = armco();
  const double g = 81.8e9;
  int plastic = 0;
  for (double t : {300.0, 700.0, 1400.0}) {
    for (double eps : {0.0, 1e-6, 0.02, 0.4}) {
      for (double dt : {1e-9, 1e-6, 1e-3}) {
        for (double over : {0.9, 1.001, 1.3, 3.0}) {
          double s[6];
          const double sigma = over * yield_stress(y, eps, 0.0, t, 300.0);
          random_deviator(gen, sigma, s);
          const auto r = radial_return(s, g, eps, t, dt, y, 300.0);
          ASSERT_TRUE(std::isfinite(r.deps));
          if (over < 1.0) {
            EXPECT_EQ(r.deps, 0.0);
            continue;
          }
          plastic++;
          EXPECT_GT(r.deps, 0.0);
          // sigma_eq(trial) - 3 G deps = sigma_y(eps + deps, deps/dt, T), both sides
          const double sy = yield_stress(y, eps + r.deps, r.deps / dt, t, 300.0);
          EXPECT_NEAR(sigma - 3.0 * g * r.deps, sy, 1e-12 * sigma)
              << "T " << t << " eps " << eps << " dt " << dt << " over " << over;
          EXPECT_NEAR(von_mises(s), sy, 1e-12 * sigma);
          // the same root from any start of the Newton iteration (the last step's increment)
          for (double guess : {0.3 * r.deps, 0.999 * r.deps, 3.0 * r.deps, 1e6, -1.0, std::nan("")}) {
            double s2[6];
            random_deviator(gen, sigma, s2);
            const auto r2 = radial_return(s2, g, eps, t, dt, y, 300.0, guess);
            EXPECT_NEAR(r2.deps, r.deps, 1e-11 * r.deps) << "guess " << guess;
          }
        }
      }
    }
  }
  EXPECT_EQ(plastic, 3 * 4 * 3 * 3);
}

TEST(RadialReturn, MeltingApproachedEndsAtZeroStress)
{
  std::mt19937 gen(3);
  const Yield y = armco();
  for (double t : {1800.0, 1810.999, 1811.0, 3000.0}) {
    double s[6];
    random_deviator(gen, 2e8, s);
    const auto r = radial_return(s, 81.8e9, 0.1, t, 1e-8, y, 300.0);
    ASSERT_TRUE(std::isfinite(r.deps) && std::isfinite(r.sigma));
    for (int k = 0; k < 6; k++) ASSERT_TRUE(std::isfinite(s[k]));
    EXPECT_NEAR(von_mises(s), yield_stress(y, 0.1 + r.deps, r.deps / 1e-8, t, 300.0), 1e-4);
    if (t >= 1811.0) {
      EXPECT_EQ(von_mises(s), 0.0);
      EXPECT_DOUBLE_EQ(r.deps, 2e8 / (3.0 * 81.8e9));
    }
  }
}

TEST(ElasticTable, ThermalStrainModuliAndDensity)
{
  LAMMPS_NS::TriboElasticTable tab;
  tab.set({200.0, 300.0, 600.0}, {170e9, 166e9, 155e9}, {84e9, 81e9, 74e9}, {10e-6, 12e-6, 14e-6});
  // alpha linear in T: the integral is the trapezoid of each segment, exactly
  const double e300_450 = 0.5 * (12e-6 + 13e-6) * 150.0;
  EXPECT_NEAR(tab.strain(300.0, 450.0), e300_450, 1e-18);
  EXPECT_NEAR(tab.strain(450.0, 250.0), -(e300_450 + 0.5 * (11e-6 + 12e-6) * 50.0), 1e-18);
  EXPECT_DOUBLE_EQ(tab.bulk(450.0), 160.5e9);
  EXPECT_DOUBLE_EQ(tab.shear_max(), 84e9);

  TypeModel tm;
  tm.moduli = tm.expansion = &tab;
  tm.expands = true;
  tm.tref = 300.0;
  tm.rho0 = 7870.0;
  tm.bulk0 = 150e9;    // the pair's K and G at tref: the table's T dependence, rescaled
  tm.shear0 = 60e9;
  tm.kscale = 150e9 / 166e9;
  tm.gscale = 60e9 / 81e9;
  EXPECT_DOUBLE_EQ(tm.bulk(300.0), 150e9);
  EXPECT_NEAR(tm.shear(450.0), 60e9 * 77.5 / 81.0, 1e-3);
  const double l = 1.0 + e300_450;
  EXPECT_NEAR(tm.reference_density(450.0), 7870.0 / (l * l * l), 1e-12);
  EXPECT_DOUBLE_EQ(tm.reference_density(300.0), 7870.0);
  tm.expansion = nullptr;
  tm.alpha = 11.8e-6;
  const double lc = 1.0 + 11.8e-6 * 400.0;
  EXPECT_NEAR(tm.reference_density(700.0), 7870.0 / (lc * lc * lc), 1e-12);
}

TEST(ThermalTable, TemperatureAtInvertsTheEnthalpy)
{
  for (auto mode : {LAMMPS_NS::TriboThermalTable::LINEAR, LAMMPS_NS::TriboThermalTable::NEAREST}) {
    LAMMPS_NS::TriboThermalTable tab;
    tab.set({100, 300, 1000, 1042, 1100}, {80, 80, 30, 30, 30}, {216, 450, 975, 1498, 831}, mode);
    for (double t = 100.0; t <= 1100.0; t += 7.3) {
      const double back = tab.temperature_at(tab.enthalpy(t));
      EXPECT_NEAR(back, t, 1e-9) << "mode " << mode;
      // a heat q raises the enthalpy by exactly q
      const double q = 1234.5;
      if (t < 1090.0)
        EXPECT_NEAR(tab.enthalpy(tab.temperature_at(tab.enthalpy(t) + q)), tab.enthalpy(t) + q,
                    1e-9 * q);
    }
  }
}

class Thermoplastic : public LammpsTest {
 protected:
  double eval(const std::string &expr) { return lmp->input->variable->compute_equal(expr); }
  // a periodic simple-cubic lattice of iron, units micro (pressure 1e3 Pa)
  void lattice(int n = 6)
  {
    cmds({"units micro", "atom_style atomic", "boundary p p p", "lattice sc 0.855",
          fmt::format("region box block 0 {} 0 {} 0 {}", n, n, n), "create_box 1 box",
          "create_atoms 1 box", "mass 1 4.9128", "comm_modify vel yes"});
  }
};

// The equation of state of a clamped periodic lattice at rest, p = K (rho/rho0(T) - 1): its
// virial pressure is p/rho^2 times a lattice sum, so ratios against a reference state are
// the equation of state's to round-off.  Clamped (rho = rho0(tref)) at T: the pressure
// K ((1 + eps)^3 - 1) ~ 3 K alpha dT; free (rho = rho0(tref)/(1 + eps)^3, what a free body
// relaxes to): none.  eps = alpha (T - tref) is computed here, not by the plugin.
TEST_F(Thermoplastic, ClampedAndFreeThermalExpansion)
{
  lattice();
  const double rho0 = 7.86, kb = 1.075e8, alpha = 11.8e-6;
  cmds({"fix temp all property/atom temperature", "set group all temperature 300",
        "pair_style tribo/sph", fmt::format("pair_coeff 1 1 {} {} 5.25e7 expansion {}", rho0, kb, alpha),
        "fix sph all tribo/sph", "thermo_style custom step press", "thermo_modify format float %.17g"});
  auto pressure = [&](double t, double rho) {
    cmds({fmt::format("set group all temperature {}", t), fmt::format("set group all d_tribo_rho {:.17g}", rho),
          "run 0 post no"});
    return eval("press");
  };
  const double rref = rho0 * 1.001;
  const double pref = pressure(300.0, rref);
  const double pfac = pref / (kb * 0.001 / (rref * rref));    // the lattice sum
  ASSERT_GT(std::fabs(pref), 0.0);
  for (double t : {300.0, 500.0, 900.0}) {
    const double e = alpha * (t - 300.0);
    const double l3 = (1.0 + e) * (1.0 + e) * (1.0 + e);
    const double clamped = pressure(t, rho0);
    const double expect = kb * (l3 - 1.0);
    EXPECT_NEAR(clamped / (pfac / (rho0 * rho0)), expect, 1e-9 * kb * 0.001) << "T " << t;
    // the linear estimate 3 K alpha dT to its second-order term
    EXPECT_NEAR(expect, 3.0 * kb * e, 3.1 * kb * e * e + 1e-300);
    const double free = pressure(t, rho0 / l3);
    EXPECT_NEAR(free, 0.0, 1e-9 * std::fabs(pref)) << "T " << t;
  }
}

// with heat dissipated the temperature of a homogeneously compressed periodic block (no
// viscosity, uniform T: no conduction) rises with the plastic heat alone: per step, the
// thermal energy sum m H(T) rises by beta times the plastic work booked by fix tribo/sph
// (f_sph[3]).  A bookkeeping identity of the two styles' plumbing, not a physics check
TEST_F(Thermoplastic, PlasticHeatIsBetaTimesThePlasticWork)
{
  lattice();
  cmds({"pair_style tribo/sph viscosity 0 0 heat dissipated",
        "pair_coeff 1 1 7.86 1.075e8 5.25e7 plastic johnson/cook 1.75e5 3.8e5 0.32 0.06 1e-6 0.55 "
        "1811 beta 0.85",
        "fix sph all tribo/sph", "fix heat all tribo/heat Fe.thermal",
        "set group all temperature 300", "variable zc equal 0.5*(zlo+zhi)",
        "variable vz atom -0.2*(z-v_zc)", "velocity all set 0 0 v_vz",
        "fix def all deform 1 z erate -0.2 remap v", "timestep 3e-5", "run 400 post no"});
  double h0 = eval("f_heat[1]"), w0 = eval("f_sph[3]");
  const double start_w = w0, start_h = h0;
  int plastic_steps = 0;
  for (int k = 0; k < 40; k++) {
    cmd("run 1 post no");
    const double h = eval("f_heat[1]"), w = eval("f_sph[3]");
    if (w > w0) plastic_steps++;
    EXPECT_NEAR(h - h0, 0.85 * (w - w0), 1e-10 * 0.85 * (w - w0) + 1e-12 * std::fabs(h)) << k;
    h0 = h;
    w0 = w;
  }
  EXPECT_EQ(plastic_steps, 40);
  EXPECT_NEAR(h0 - start_h, 0.85 * (w0 - start_w), 1e-8 * (w0 - start_w));
  // the stored cold work is the rest
  EXPECT_NEAR(eval("f_sph[4]"), 0.15 * eval("f_sph[3]"), 1e-12 * eval("f_sph[3]"));
  EXPECT_GT(eval("f_sph[3]"), 0.0);
}

// with heat dissipated the viscous heat of a block with random velocities (elastic, periodic)
// rises the thermal energy sum m H(T) by fix tribo/sph's running total of it (f_sph[5]; the
// conduction the uneven heating starts cancels pair by pair); 0 with the paper's heat rule.
// A bookkeeping identity of the two styles' plumbing, not a physics check
TEST_F(Thermoplastic, ViscousHeatIsItsRunningTotal)
{
  lattice();
  cmds({"pair_style tribo/sph viscosity 1 1 heat dissipated", "pair_coeff 1 1 7.86 1.075e8 5.25e7",
        "fix sph all tribo/sph", "fix heat all tribo/heat Fe.thermal",
        "set group all temperature 300", "velocity all create 1.0 4928 dist gaussian",
        "velocity all scale 3.0e6", "timestep 3e-5", "run 0 post no"});
  const double h0 = eval("f_heat[1]");
  cmd("run 200 post no");
  const double q = eval("f_sph[5]");
  EXPECT_GT(q, 0.0);
  // (fix tribo/heat integrates T with Cp of the step's temperatures, sum m H(T) follows the
  // heat to second order in the step: measured 2.5e-8 over 200 steps)
  EXPECT_NEAR(eval("f_heat[1]") - h0, q, 1e-7 * q);
  // kept in restart files
  cmd("write_restart viscous_heat.restart");
  close();
  open();
  cmds({"read_restart viscous_heat.restart", "fix sph all tribo/sph",
        "fix heat all tribo/heat Fe.thermal", "run 0 post no"});
  EXPECT_EQ(eval("f_sph[5]"), q);
  cmds({"pair_style tribo/sph viscosity 1 1", "pair_coeff 1 1 7.86 1.075e8 5.25e7",
        "run 20 post no"});
  EXPECT_EQ(eval("f_sph[5]"), q) << "the paper's rule: no dissipated total grows";
}

// Johnson-Cook at and past the melting point (T* -> 1): a compressed periodic lattice with a
// stress set far above yield ends its run with the deviatoric stress returned to zero (a
// melted atom carries pressure only), and at T* just below 1 to the tiny yield stress left,
// with every value finite
TEST_F(Thermoplastic, MeltingApproachedEndsCleanly)
{
  lattice(5);
  cmds({"fix temp all property/atom temperature", "pair_style tribo/sph viscosity 0 0",
        "pair_coeff 1 1 7.86 1.075e8 5.25e7 plastic johnson/cook 1.75e5 3.8e5 0.32 0.06 1e-6 0.55 1811",
        "fix sph all tribo/sph", "variable zc equal 0.5*(zlo+zhi)", "variable vz atom -0.2*(z-v_zc)",
        "velocity all set 0 0 v_vz", "fix def all deform 1 z vel $(-0.2*lz) remap v units box",
        "timestep 3e-5"});
  for (double t : {1810.99, 1811.0, 2500.0}) {
    cmds({fmt::format("set group all temperature {}", t), "set group all d2_tribo_s[1] 4e5",
          "set group all d2_tribo_s[2] -4e5", "run 20 post no"});
    double **s = darr("tribo_s");
    const double vm = max_atoms([&](int i) { return von_mises(s[i]); });
    const double *eps = dvec("tribo_epsp");
    EXPECT_TRUE(std::isfinite(vm) && std::isfinite(max_atoms([&](int i) { return eps[i]; })));
    if (t >= 1811.0)
      EXPECT_EQ(vm, 0.0) << "T " << t;
    else
      EXPECT_LT(vm, 1e-3 * 1.75e5) << "T " << t;
  }
}

TEST_F(Thermoplastic, BadInput)
{
  lattice(4);
  cmd("pair_style tribo/sph");
  const std::string m = "pair_coeff 1 1 7.86 1.075e8 5.25e7 ";
  EXPECT_LMP_ERROR(cmd(m + "plastic"), "pair_coeff tribo/sph plastic");
  EXPECT_LMP_ERROR(cmd(m + "plastic linear 1e5"), "plastic linear \\(sigma0 H\\)");
  EXPECT_LMP_ERROR(cmd(m + "plastic linear -1e5 0"), "plastic linear sigma0 must be > 0");
  EXPECT_LMP_ERROR(cmd(m + "plastic linear 1e5 -3"), "plastic linear H must be >= 0");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1 2 3"), "\\(A B n C epsdot0 m Tmelt\\)");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1.75e5 3.8e5 0 0.06 1e-6 0.55 1811"),
                   "johnson/cook n must be > 0");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1.75e5 3.8e5 0.32 -0.06 1e-6 0.55 1811"),
                   "johnson/cook C must be >= 0");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1.75e5 3.8e5 0.32 0.06 0 0.55 1811"),
                   "johnson/cook epsdot0 must be > 0");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1.75e5 3.8e5 0.32 0.06 1e-6 0.55 250"),
                   "johnson/cook Tmelt 250 must exceed tref 300");
  EXPECT_LMP_ERROR(cmd(m + "plastic johnson/cook 1.75e5 3.8e5 0.32 0.06 1e-6 0.55 1811 tref 2000"),
                   "Tmelt 1811 must exceed tref 2000");
  EXPECT_LMP_ERROR(cmd(m + "plastic bilinear 1 2"), "plastic must be 'none', 'linear' or 'johnson/cook'");
  EXPECT_LMP_ERROR(cmd(m + "beta 1.5"), "beta .* must be in \\[0,1\\], got 1.5");
  EXPECT_LMP_ERROR(cmd(m + "tref -3"), "tref must be > 0");
  EXPECT_LMP_ERROR(cmd(m + "expansion -1e-5"), "expansion alpha must be >= 0");
  EXPECT_LMP_ERROR(cmd(m + "moduli no_such.elastic"), "cannot open elastic table file no_such.elastic");
  EXPECT_LMP_ERROR(cmd(m + "frobnicate 3"), "Unknown pair coeff tribo/sph keyword 'frobnicate'");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 1 7.86 1.075e8 0 plastic linear 1e5 0"), "plastic needs a shear modulus G > 0");
  EXPECT_LMP_ERROR(cmd("pair_style tribo/sph heat warm"), "heat must be 'total' or 'dissipated'");
  cmd("pair_style tribo/sph");

  // the files are written by rank 0 alone, before any rank reads them
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  auto table = [&](const std::string &name, const std::string &text) {
    if (me == 0) std::ofstream(name) << text;
    MPI_Barrier(MPI_COMM_WORLD);
  };

  table("bad1.elastic", "# UNITS: si\n300 1.6e11 8e10 1.2e-5\n200 1.7e11 8.4e10 1.1e-5\n");
  EXPECT_LMP_ERROR(cmd(m + "moduli bad1.elastic"), "Elastic table bad1.elastic: temperatures must increase");
  table("bad2.elastic", "# UNITS: si\n300 1.6e11 8e10\n400 1.5e11 7.8e10\n");
  EXPECT_LMP_ERROR(cmd(m + "moduli bad2.elastic"), "has 3 values, expected 4 \\(T K G alpha\\)");
  table("bad3.elastic", "# UNITS: si\n300 1.6e11 8e10 1.2e-5\n400 1.5e11 -7.8e10 1.3e-5\n");
  EXPECT_LMP_ERROR(cmd(m + "moduli bad3.elastic"), "must be > 0");
  table("bad4.elastic", "# UNITS: metal\n300 1.6e11 8e10 1.2e-5\n400 1.5e11 7.8e10 1.3e-5\n");
  EXPECT_LMP_ERROR(cmd(m + "moduli bad4.elastic"), "UNITS: metal; supported are si and micro");
  table("ok.elastic", "# UNITS: si\n300 1.6e11 8e10 1.2e-5\n600 1.5e11 7.8e10 1.3e-5\n");
  EXPECT_LMP_ERROR(cmd(m + "moduli ok.elastic tref 250"), "tref 250 is outside elastic table ok.elastic \\(300 to 600\\)");

  // temperature-dependent mechanics need a temperature; heat dissipated needs fix tribo/heat
  cmds({m + "moduli ok.elastic", "fix sph all tribo/sph"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "depend on the temperature, which needs fix tribo/heat");
  cmds({"fix temp all property/atom temperature", "set group all temperature 700"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "temperature 700 of atom .* is outside elastic table ok.elastic \\(300 to 600\\)");
  cmds({"set group all temperature 400", "run 0 post no", "pair_style tribo/sph heat dissipated",
        m + "moduli ok.elastic"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "heat dissipated chooses what the temperature rises with, which needs fix tribo/heat");
  cmds({"pair_style tribo/sph stress none", m + "plastic linear 1e5 0"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "a type is plastic, which needs the deviatoric stress");
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) {
    for (int k = 1; k <= 4; k++) std::remove(fmt::format("bad{}.elastic", k).c_str());
    std::remove("ok.elastic");
  }
}
