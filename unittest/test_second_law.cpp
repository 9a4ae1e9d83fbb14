// The second law at the interface, and the fluctuation-dissipation of the noise, in LAMMPS:
// - the conservative springs conserve kinetic + potential energy along a trajectory that
//   slides over the corrugation; the paper's springs of eq. (6), on the same trajectory, do
//   not (their curl does work);
// - with the dashpot and heat dissipation, kinetic + potential + heat is conserved and no pair
//   books negative heat in any step; the paper's rule (work) books negative heat;
// - Langevin noise (fix tribo/damp) and DPD noise (the dashpot) at a held temperature give
//   equipartition, 1/2 m <v_a^2> = 1/2 k <x_a^2> = 1/2 kT, within a stated statistical error;
//   the energy the noise puts in is taken out of the heat (the budget closes).
// Physics checks: energy conservation and equipartition against the closed forms.  The
// "heat >= 0 in every pair" count holds by construction of the rule (a bookkeeping check).

#include "tribo_test.h"

#include "atom.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include <cmath>

using namespace TriboTest;

namespace {

class SecondLaw : public LammpsTest {
 protected:
  double eval(const std::string &expr) { return lmp->input->variable->compute_equal(expr); }

  // a 4 x 4 substrate (held: not integrated) and a 4 x 4 slider in its hollows, pressed down
  // by 20 nN per atom and sliding along x with a random thermal-like scatter of velocities
  void egg_crate(const std::string &pair_args, const std::string &integrator)
  {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p s",
          "lattice sc 1.0", "region box block 0 4 0 4 -0.5 3", "create_box 2 box",
          "region sub block INF INF INF INF -0.1 0.1", "create_atoms 1 region sub",
          "region sl block INF INF INF INF 0.9 1.1", "create_atoms 2 region sl", "mass * 5.0",
          "group sub type 1", "group slider type 2",
          "displace_atoms slider move 0.5 0.5 -0.15 units box", "comm_modify vel yes",
          "pair_style tribo/interface " + pair_args, "pair_coeff 1 2 400 250 100 1.2",
          "pair_coeff 1 1 0 0 0 0.1", "pair_coeff 2 2 0 0 0 0.1",
          "velocity slider create 1.0 4928 dist gaussian mom no rot no",
          "velocity slider scale 3.6e6", "velocity slider set 2.0 0.5 NULL sum yes",
          "fix add slider addforce 0 0 -20", integrator, "timestep 0.001", "thermo 100",
          "compute p all pair tribo/interface", "compute ke all ke", "compute pe all pe",
          "thermo_style custom step c_ke c_pe f_add c_p[2]", "run 0 post no"});
  }
  double pair_value(int n)
  {
    double v = lmp->force->pair->pvector[n];
    MPI_Bcast(&v, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return v;
  }
  // the largest |E(t) - E(0)| of kinetic + pair + load potential (+ heat) over nblock runs
  double energy_drift(int nblock, int steps, bool heat, double &e0)
  {
    e0 = eval("c_ke+c_pe+f_add") + (heat ? pair_value(1) : 0.0);
    double worst = 0.0;
    for (int b = 0; b < nblock; b++) {
      cmd("run " + std::to_string(steps) + " post no");
      const double e = eval("c_ke+c_pe+f_add") + (heat ? pair_value(1) : 0.0);
      worst = std::max(worst, std::fabs(e - e0));
    }
    return worst;
  }
};

TEST_F(SecondLaw, ConservativeSpringsConserveEnergyThePaperSpringsDoNot)
{
  egg_crate("form conservative heat none", "fix nve slider nve");
  double e0;
  const double ke0 = eval("c_ke");
  const double drift = energy_drift(40, 250, false, e0);
  const double xcm = eval("xcm(slider,x)");
  // slid over several lattice spacings, and energy conserved to the Verlet error
  EXPECT_GT(xcm - 2.5, 5.0) << "slid";
  EXPECT_LT(drift, 1e-4 * ke0) << "E0 " << e0 << " KE0 " << ke0;

  close();
  open();
  egg_crate("form paper heat none", "fix nve slider nve");
  const double ke0p = eval("c_ke");
  const double driftp = energy_drift(40, 250, false, e0);
  EXPECT_GT(driftp, 1e-2 * ke0p) << "the paper's springs on a sliding path";
}

TEST_F(SecondLaw, DissipationHeatIsNeverNegativeAndClosesTheBudget)
{
  egg_crate("form conservative heat dissipation dashpot 2.0 1.0", "fix hub slider tribo/sph state no");
  double e0;
  const double ke0 = eval("c_ke");
  const double drift = energy_drift(40, 250, true, e0);
  const double heat = pair_value(1);
  EXPECT_GT(heat, 0.1 * ke0) << "the dashpot dissipated";
  EXPECT_LT(drift, 1e-4 * ke0);
  EXPECT_EQ(pair_value(2), 0.0) << "pair-steps with negative heat";

  close();
  open();
  egg_crate("form paper heat work dashpot 2.0 1.0", "fix hub slider tribo/sph state no");
  cmd("run 10000 post no");
  EXPECT_GT(pair_value(2), 100.0) << "the paper's rule books the springs' work, of either sign";
}

// equipartition: block averages of 1/2 m v^2 and 1/2 k x^2 per degree of freedom against
// 1/2 kT; the tolerance is 4 standard errors of the block mean plus the integrator's bias,
// bounded by gamma dt + (omega dt)^2 (both below 1e-2 here)
struct Blocks {
  std::vector<double> v;
  double mean() const
  {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
  }
  double sem() const
  {
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1) / v.size());
  }
};

TEST_F(SecondLaw, LangevinNoiseGivesEquipartitionAndItsEnergyLeavesTheHeat)
{
  const double T = 300.0, gamma = 0.5, ktether = 5.0, dt = 0.01;
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "lattice sc 3.0",
        "region box block 0 8 0 8 0 8", "create_box 1 box", "create_atoms 1 box", "mass 1 5.0",
        "pair_style zero 1.0", "pair_coeff * *", "fix hub all tribo/sph state no",
        "fix heat all tribo/heat Fe.thermal hold all 300", "set group all temperature 300",
        "fix tether all spring/self " + std::to_string(ktether),
        "fix d all tribo/damp " + std::to_string(gamma) + " heat yes noise 4711",
        "timestep " + std::to_string(dt), "thermo 0", "compute ke all ke"});
  cmd("run 4000 post no");    // 20 relaxation times 1/gamma; the blocks end on the average's steps
  const double kT = lmp->force->boltz * T;
  const double ndof = 3.0 * lmp->atom->natoms;
  cmds({"fix avg all ave/time 10 400 4000 c_ke f_tether"});
  Blocks kin, pot;
  const double e0 = eval("c_ke+f_tether"), removed0 = eval("f_d"), booked0 = eval("f_d[2]");
  for (int b = 0; b < 10; b++) {
    cmd("run 4000 post no");
    auto *avg = lmp->modify->get_fix_by_id("avg");
    kin.v.push_back(avg->compute_vector(0) / (0.5 * ndof * kT));
    pot.v.push_back(avg->compute_vector(1) / (0.5 * ndof * kT));
  }
  const double bias = gamma * dt + std::pow(std::sqrt(ktether / 5.0) * dt, 2);
  EXPECT_NEAR(kin.mean(), 1.0, 4 * kin.sem() + bias) << "kinetic, sem " << kin.sem();
  EXPECT_NEAR(pot.mean(), 1.0, 4 * pot.sem() + bias) << "potential, sem " << pot.sem();
  EXPECT_LT(kin.sem(), 5e-3);
  // the budget: what the mechanical energy gained is what fix tribo/damp says it removed
  // (negated), to a small part of the energy that flowed through the bath
  const double de = eval("c_ke+f_tether") - e0, removed = eval("f_d") - removed0;
  const double through = eval("f_d[2]") - booked0;
  // (Verlet's energy error on the tether, (omega dt)^2 / 8 of the mechanical energy, is below
  // 1e-4 ndof kT)
  EXPECT_NEAR(de, -removed, 1e-4 * ndof * kT)
      << "dE " << de << " removed " << removed << " heat booked " << through;
}

// units metal, where m v^2 and energy differ (mvv2e) and so do m a and force (ftm2v): the
// damping rate is gamma in any units (a free atom's velocity decays as exp(-gamma t)), and the
// bath's kinetic temperature is T
TEST_F(SecondLaw, DampingAndNoiseInMetalUnits)
{
  const double T = 300.0, gamma = 2.0, dt = 0.002;
  cmds({"units metal", "atom_style atomic", "atom_modify map array", "lattice sc 10.0",
        "region box block 0 8 0 8 0 4", "create_box 1 box", "create_atoms 1 box", "mass 1 55.845",
        "pair_style zero 3.0", "pair_coeff * *", "fix T all property/atom temperature",
        "set group all temperature 300", "velocity all set 1.0 0 0", "fix nve all nve",
        "fix d all tribo/damp " + std::to_string(gamma), "timestep " + std::to_string(dt),
        "thermo 0", "compute ke all ke", "run 250 post no"});
  // t = 0.5 ps, gamma t = 1, from 10 A/ps (velocity set in lattice units): fix nve
  // integrates the drag with the half-step velocity, a local error (gamma dt)^2 / 2 per step,
  // so exp(-1) to gamma t * gamma dt (4e-3); without the conversion of m gamma v to force
  // units the velocity would decay at 9649 times the rate
  EXPECT_NEAR(lmp->atom->v[0][0] / 10.0, std::exp(-1.0), gamma * 0.5 * gamma * dt);
  // the blocks end on the average's steps (4000, 8000, ...)
  cmds({"unfix d", "fix d all tribo/damp " + std::to_string(gamma) + " noise 31", "run 3750 post no",
        "fix avg all ave/time 10 400 4000 c_ke"});
  const double kT = lmp->force->boltz * T;
  const double ndof = 3.0 * lmp->atom->natoms;
  Blocks kin;
  for (int b = 0; b < 8; b++) {
    cmd("run 4000 post no");
    kin.v.push_back(lmp->modify->get_fix_by_id("avg")->compute_scalar() / (0.5 * ndof * kT));
  }
  // free atoms and the exact Ornstein-Uhlenbeck step: no bias but the statistics
  EXPECT_NEAR(kin.mean(), 1.0, 4 * kin.sem() + 1e-3) << "sem " << kin.sem();
  EXPECT_LT(kin.sem(), 0.02);
}

// the noise acts on velocities: atoms that fix tribo/sph does not move (outside its group)
// keep theirs, so they stay where they are
TEST_F(SecondLaw, LangevinNoiseLeavesAtomsTheHubDoesNotMove)
{
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "lattice sc 3.0",
        "region box block 0 4 0 4 0 4", "create_box 1 box", "create_atoms 1 box", "mass 1 5.0",
        "pair_style zero 1.0", "pair_coeff * *", "region half block INF 1.9 INF INF INF INF",
        "group moving region half", "group still subtract all moving",
        "fix hub moving tribo/sph state no", "fix heat all tribo/heat Fe.thermal",
        "set group all temperature 300", "fix d all tribo/damp 0.5 noise 77", "timestep 0.01",
        "run 200 post no"});
  const double vstill = max_atoms([this](int i) {
    return (lmp->atom->mask[i] & lmp->group->bitmask[lmp->group->find("still")])
        ? std::fabs(lmp->atom->v[i][0]) + std::fabs(lmp->atom->v[i][1]) + std::fabs(lmp->atom->v[i][2])
        : 0.0;
  });
  const double vmoving = max_atoms([this](int i) {
    return (lmp->atom->mask[i] & lmp->group->bitmask[lmp->group->find("moving")])
        ? std::fabs(lmp->atom->v[i][0]) : 0.0;
  });
  EXPECT_EQ(vstill, 0.0);
  EXPECT_GT(vmoving, 0.0);
}

TEST_F(SecondLaw, DashpotNoiseGivesEquipartition)
{
  // the slider atoms in the hollows, thermalised by the dashpot and its noise alone
  const double T = 300.0, dt = 0.002;
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p f",
        "lattice sc 1.0", "region box block 0 4 0 4 -0.5 3", "create_box 2 box",
        "region sub block INF INF INF INF -0.1 0.1", "create_atoms 1 region sub",
        "region sl block INF INF INF INF 0.9 1.1", "create_atoms 2 region sl", "mass * 5.0",
        "group sub type 1", "group slider type 2",
        "displace_atoms slider move 0.5 0.5 -0.15 units box", "comm_modify vel yes",
        "pair_style tribo/interface form conservative heat dissipation dashpot 2.0 1.0 noise 99",
        "pair_coeff 1 2 400 250 100 1.2", "pair_coeff 1 1 0 0 0 0.1", "pair_coeff 2 2 0 0 0 0.1",
        "fix add slider addforce 0 0 -20", "fix hub slider tribo/sph state no",
        "fix heat all tribo/heat Fe.thermal hold all 300", "set group all temperature 300",
        "timestep " + std::to_string(dt), "thermo 0", "compute ke slider ke"});
  cmd("run 10000 post no");    // the blocks end on the average's steps
  const double kT = lmp->force->boltz * T;
  const double ndof = 3.0 * 16;
  cmds({"compute pe all pe", "compute p all pair tribo/interface",
        "thermo_style custom step c_ke c_pe f_add c_p[2]", "thermo 10000",
        "fix avg all ave/time 5 2000 10000 c_ke"});
  cmd("run 0 post no");
  auto heat = [this] {
    double v = lmp->force->pair->pvector[1];
    MPI_Bcast(&v, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return v;
  };
  const double e0 = eval("c_ke+c_pe+f_add") + heat();
  Blocks kin;
  for (int b = 0; b < 12; b++) {
    cmd("run 10000 post no");
    kin.v.push_back(lmp->modify->get_fix_by_id("avg")->compute_scalar() / (0.5 * ndof * kT));
  }
  // the dashpot's rate c n / m is about 1.6 per us: dt times it bounds the bias
  EXPECT_NEAR(kin.mean(), 1.0, 4 * kin.sem() + 1.6 * dt * 4) << "sem " << kin.sem();
  EXPECT_LT(kin.sem(), 0.02);
  // the budget: kinetic + potential + heat unchanged, to 1 % of the energy that flowed
  // through the bath, about the dashpot's rate (c_n times 4 contacts over m: 1.6 per us) times
  // the run (240 us) times ndof kT.  The noise's energy is booked as its power plus the Ito
  // term of the atoms fix tribo/sph moves (exact in expectation; the bias is of order the
  // rate times dt, 0.3 %)
  const double de = eval("c_ke+c_pe+f_add") + heat() - e0;
  EXPECT_LT(std::fabs(de), 0.01 * 1.6 * 240 * ndof * kT) << "dE + heat " << de;
}

}    // namespace

namespace {

// A restart file written by the plugin before form and noise (f84bb2a: the paper's springs,
// heat slip, dashpot 2 1; 200 steps of a slider over a 3 x 3 substrate), read by this one: the
// settings and the friction heat so far come back, and 100 more steps give the friction heat
// that the old plugin gave (49.480296684969808 fJ, from 46.413338589340299)
TEST_F(LammpsTest, InterfaceReadsTheRestartLayoutBeforeFormAndNoise)
{
  cmds({"read_restart " + source_dir() + "/unittest/data/interface-old-layout.restart",
        "comm_modify vel yes", "pair_coeff 1 2 400 250 100 1.2", "pair_coeff 1 1 0 0 0 0.1",
        "pair_coeff 2 2 0 0 0 0.1", "group slider type 2", "fix nve slider nve",
        "compute p all pair tribo/interface", "thermo_style custom step c_p[2]",
        "run 0 post no"});
  auto heat = [this] {
    double v = lmp->force->pair->pvector[1];
    MPI_Bcast(&v, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return v;
  };
  EXPECT_DOUBLE_EQ(heat(), 46.413338589340299);
  int dim;
  EXPECT_EQ(*(double *) lmp->force->pair->extract("dashpot_dt_limit", dim) < 1e300, true);
  cmd("run 100 post no");
  EXPECT_NEAR(heat(), 49.480296684969808, 1e-12 * 49.48);
}

}    // namespace
