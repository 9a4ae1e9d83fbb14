// What hostile input found in the options of the friction experiment and the rigid mode: each
// test reproduces one finding (respa, a pair that computes nothing, hmax, the CFL estimate with
// state no, restarts with other drive keywords, empty drives, the log of a scene without a
// time-step limit, the dashpot's stability, fix tribo/heat without pair tribo/sph, time steps
// <= 0, an unfix under a compute property/atom) and checks the behaviour the doc pages state.

#include "tribo_test.h"

#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using TriboTest::LammpsTest;

namespace {

// 27 atoms of iron's mass on a cubic lattice of the paper's spacing, units micro
std::vector<std::string> block(int n = 3, const std::string &boundary = "f f f")
{
  return {"units micro", "atom_style atomic", "atom_modify map array", "boundary " + boundary,
          "lattice sc 0.855", fmt::format("region box block 0 {} 0 {} 0 {}", n, n, n),
          "create_box 2 box", "create_atoms 1 box", "mass * 5.0", "comm_modify vel yes"};
}

double value_of_tag(LAMMPS_NS::LAMMPS *lmp, double **a, int tag, int k)
{
  double mine = 0.0, all;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if (lmp->atom->tag[i] == tag) mine = a[i][k];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

}    // namespace

class HostileInput : public LammpsTest {
 protected:
  LAMMPS_NS::Fix *fix(const char *id) { return lmp->modify->get_fix_by_id(id); }
};

/* ----------------------------------------------------------------------
   1. run_style respa: the drive and the damping act at the outermost level, once per step.
   With every force at that level, r-RESPA is velocity Verlet, so the twin runs agree to
   round-off (before, under respa f_drive[1] and f_drive[5] stayed exactly 0)
------------------------------------------------------------------------- */

class RespaTwin : public HostileInput, public ::testing::WithParamInterface<const char *> {
 protected:
  // the runs may wrap an atom into the periodic box on different steps
  double unwrapped_x(int tag)
  {
    double mine = 0.0, all;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->tag[i] == tag) {
        double xu[3];
        lmp->domain->unmap(lmp->atom->x[i], lmp->atom->image[i], xu);
        mine = xu[0];
      }
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }
  std::vector<double> slide(const std::string &run_style)
  {
    cmds(block(3, "p p p"));
    cmds({"pair_style zero 2.0", "pair_coeff * *", "velocity all set 0.2 0 -0.1 units box",
          "fix nve all nve", std::string("fix drive all tribo/pt kv 5100 v 50 ") + GetParam(),
          "fix damp all tribo/damp 0.5 vel 50 0 0", "timestep 1e-3", "run_style " + run_style,
          "run 200 post no"});
    std::vector<double> out;
    for (int k = 0; k < 5; k++) out.push_back(fix("drive")->compute_vector(k));
    out.push_back(fix("damp")->compute_scalar());
    out.push_back(unwrapped_x(5));
    out.push_back(value_of_tag(lmp, lmp->atom->v, 5, 0));
    return out;
  }
};

TEST_P(RespaTwin, DriveAndDampingMatchVerlet)
{
  const auto verlet = slide("verlet");
  close();
  open();
  const auto respa = slide("respa 2 2");
  const char *name[8] = {"f_drive[1]", "f_drive[2]", "f_drive[3]", "f_drive[4]", "f_drive[5]",
                         "f_damp", "x", "vx"};
  ASSERT_GT(std::fabs(verlet[0]), 1.0);    // the drive pulls
  ASSERT_GT(std::fabs(verlet[4]), 1.0);    // and does work
  ASSERT_GT(std::fabs(verlet[5]), 1.0);    // the damping does work (here it pulls too)
  for (size_t k = 0; k < verlet.size(); k++)
    EXPECT_NEAR(respa[k], verlet[k], 1e-9 * std::fabs(verlet[k]) + 1e-12) << name[k];
}

INSTANTIATE_TEST_SUITE_P(Drive, RespaTwin, ::testing::Values("", "com yes"),
                         [](const ::testing::TestParamInfo<const char *> &info) {
                           return std::string(info.param).empty() ? "PerAtom" : "CentreOfMass";
                         });

/* ----------------------------------------------------------------------
   2. pair tribo/sph mechanics no without fix tribo/heat would compute nothing
------------------------------------------------------------------------- */

TEST_F(HostileInput, ConductionAloneNeedsFixTriboHeat)
{
  cmds(block());
  cmds({"set type 1 type/fraction 2 0.5 4711",
        "pair_style hybrid/overlay tribo/sph mechanics no tribo/interface",
        "pair_coeff * * tribo/sph 7.86 1.075e8 5.25e7", "pair_coeff * * tribo/interface 1 1 1 0.9",
        "fix hub all tribo/sph state no", "timestep 1e-3"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "Pair style tribo/sph mechanics no conducts heat only, "
                                         "which needs fix tribo/heat");
  cmds({"fix heat all tribo/heat Fe.thermal", "set group all temperature 300", "run 0 post no"});
}

/* ----------------------------------------------------------------------
   3. h adaptive hmax: the bound is the largest box extent seen, kept in restart files, so a
   shrink-wrapped box that shrinks after the first run refuses nothing it accepted
------------------------------------------------------------------------- */

TEST_F(HostileInput, HmaxAcceptedOnceStaysAccepted)
{
  // 8x8x8 atoms in a box created 6.84 wide, shrink-wrapped to the atoms 5.985 wide at the first
  // setup; the neighbour cutoff at hmax 2 is 2 * 3 * 1.2 (5/7.86)^(1/3) = 6.19
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary s s s",
        "lattice sc 0.855", "region box block 0 8 0 8 0 8", "create_box 1 box",
        "region atoms block 0 7 0 7 0 7", "create_atoms 1 region atoms", "mass * 5.0",
        "comm_modify vel yes"});
  cmds({"pair_style tribo/sph h adaptive hmax 2", "pair_coeff * * 7.86 1.075e8 5.25e7",
        "fix sph all tribo/sph", "timestep 1e-6", "run 2 post no"});
  ASSERT_LT(lmp->domain->xprd, 6.0);    // shrink-wrapped now
  cmds({"run 2 post no", "write_restart tribo_hmax.restart"});
  close();
  open();
  cmds({"read_restart tribo_hmax.restart", "comm_modify vel yes", "fix sph all tribo/sph",
        "run 2 post no"});
  // a larger hmax is refused, with the bound of the box it saw first
  cmd("pair_style tribo/sph h adaptive hmax 2.5");
  cmd("pair_coeff * * 7.86 1.075e8 5.25e7");
  EXPECT_LMP_ERROR(cmd("run 2 post no"), "hmax 2.5 lets the neighbour cutoff of type 1 grow to "
                                         "7.7[0-9]+, beyond the largest box extent 6.84[0-9]*; "
                                         "lower hmax to at most 2.20[0-9]*");
  std::remove("tribo_hmax.restart");
}

/* ----------------------------------------------------------------------
   4. state no with SPH forces on: the CFL estimate keeps the acoustic limit
   courant h / (c + |v|), c = sqrt((K + 4G/3)/rho)
------------------------------------------------------------------------- */

TEST_F(HostileInput, StateNoKeepsTheAcousticLimit)
{
  const double rho0 = 7.86, bulk = 1.075e8, shear = 5.25e7, courant = 0.15;
  cmds(block(4, "p p p"));
  // random velocities of about 100 m/s (a "temperature" of 1e12 K for these 5 pg particles)
  cmds({"pair_style tribo/sph", "pair_coeff * * 7.86 1.075e8 5.25e7",
        "fix sph all tribo/sph state no adapt yes", "fix heat all tribo/heat Fe.thermal",
        "set group all temperature 300", "velocity all create 1.0e12 4711 loop geom",
        "timestep 1e-3", "run 0 post no"});
  auto speed = [&](int i) {
    const double *v = lmp->atom->v[i];
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  const double h = 1.2 * std::cbrt(5.0 / rho0);
  const double c = std::sqrt((bulk + 4.0 * shear / 3.0) / rho0);
  const double acoustic = courant * h / (c + max_atoms(speed));
  EXPECT_NEAR(lmp->update->dt, acoustic, 1e-12 * acoustic);
  EXPECT_NEAR(fix("sph")->compute_vector(1), acoustic, 1e-12 * acoustic);
  // with the density and stress frozen at rho0 and 0 only the viscosity acts: kinetic plus
  // internal energy is conserved over 20 steps at that step (before, at the conduction
  // limit, 157 times longer, the kinetic energy tripled)
  auto energy = [&] {
    return sum_atoms([&](int i) { return 0.5 * mass_of(i) * speed(i) * speed(i); }) +
        fix("sph")->compute_vector(0);
  };
  const double e0 = energy();
  cmd("run 20 post no");
  EXPECT_NEAR(energy() / e0, 1.0, 1e-3);
}

/* ----------------------------------------------------------------------
   5. a restart file keeps the drive's mode and path: other com, v or dir are refused
------------------------------------------------------------------------- */

TEST_F(HostileInput, RestartWithOtherDriveKeywordsRefused)
{
  cmds(block());
  cmds({"pair_style zero 2.0", "pair_coeff * *", "group slider id 10:27", "fix nve all nve",
        "fix drive slider tribo/pt kv 5100 v 50", "timestep 1e-3", "run 20 post no"});
  const double fx = fix("drive")->compute_vector(0), work = fix("drive")->compute_vector(4);
  cmd("write_restart tribo_drive.restart");
  const std::vector<std::string> restart = {"read_restart tribo_drive.restart",
                                            "pair_style zero 2.0", "pair_coeff * *",
                                            "fix nve all nve"};
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"kv 5100 v 50 com yes", "holds a drive with com no but this fix has com yes"},
      {"kv 5100 v 25", "anchors move at v 50 along \\(1, 0, 0\\), but this fix has v 25"},
      {"kv 5100 v 50 dir 0 1 0", "but this fix has v 50 along \\(0, 1, 0\\)"}};
  for (const auto &r : refused) {
    close();
    open();
    cmds(restart);
    EXPECT_LMP_ERROR(cmd("fix drive slider tribo/pt " + r.first),
                     "Fix tribo/pt drive: the restart file .*" + r.second);
  }
  // the same keywords continue the drive; another stiffness (k) is allowed
  close();
  open();
  cmds(restart);
  cmds({"fix drive slider tribo/pt kv 5100 v 50", "run 0 post no"});
  EXPECT_NEAR(fix("drive")->compute_vector(0), fx, 1e-12 * std::fabs(fx));
  EXPECT_EQ(fix("drive")->compute_vector(4), work);
  close();
  open();
  cmds(restart);
  cmds({"fix drive slider tribo/pt k 204 v 50", "run 0 post no"});
  EXPECT_NEAR(fix("drive")->compute_vector(0), 2.0 * fx, 1e-12 * std::fabs(fx));
  std::remove("tribo_drive.restart");
}

/* ----------------------------------------------------------------------
   6a. a drive on no atoms is refused at definition and at a later run
------------------------------------------------------------------------- */

TEST_F(HostileInput, EmptyDriveRefused)
{
  auto scene = [&] {
    close();
    open();
    cmds(block());
    cmds({"pair_style zero 2.0", "pair_coeff * *", "group none empty", "group slider id 10:27",
          "fix nve all nve", "timestep 1e-3"});
  };
  for (const std::string com : {"no", "yes"}) {
    scene();
    EXPECT_LMP_ERROR(cmd("fix drive none tribo/pt k 1 v 1 com " + com),
                     "Fix tribo/pt drive: group none has no atoms");
    scene();
    cmds({"fix drive slider tribo/pt k 1 v 1 com " + com, "run 5 post no",
          "delete_atoms group slider"});
    EXPECT_LMP_ERROR(cmd("run 5 post no"), "Fix tribo/pt drive: group slider has no atoms");
  }
}

/* ----------------------------------------------------------------------
   6b. a scene without a time-step limit says why, and an empty group that it is empty
------------------------------------------------------------------------- */

TEST_F(HostileInput, NoTimeStepLimitSaysWhy)
{
  cmds(block());
  cmds({"pair_style zero 2.0", "pair_coeff * *", "fix sph all tribo/sph state no",
        "timestep 1e-3"});
  const std::string log = logged({"run 0 post no"});
  if (lmp->comm->me == 0) {
    EXPECT_NE(log.find("Fix tribo/sph: no time-step limit applies to the 27 atoms of group all "
                       "(no SPH forces act on them and no heat is conducted)"),
              std::string::npos)
        << log;
    EXPECT_EQ(log.find("no atoms"), std::string::npos) << log;
  }
  EXPECT_EQ(fix("sph")->compute_vector(1), 1.0e300);
  cmds({"unfix sph", "group none empty", "fix sph none tribo/sph state no"});
  const std::string log2 = logged({"run 0 post no"});
  if (lmp->comm->me == 0)
    EXPECT_NE(log2.find("Fix tribo/sph: no atoms in group none; no CFL estimate"),
              std::string::npos)
        << log2;
}

/* ----------------------------------------------------------------------
   6c. the dashpot's stable time step: estimated at setup (m / (2 c n)), a warning that names
   the dashpot past it, and the estimate checked against the integrator: two atoms, one
   contact, damping rate 2c/m exactly; stable below the limit, unstable above it
------------------------------------------------------------------------- */

class DashpotLimit : public HostileInput {
 protected:
  // two atoms of mass 5, one above the other, sliding past each other at +-1
  void pair_of_atoms(double c)
  {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary m m m",
          "region box block -2 2 -2 2 -2 2", "create_box 2 box",
          "create_atoms 1 single 0 0 0 units box", "create_atoms 2 single 0 0 0.855 units box",
          "mass * 5.0", "comm_modify vel yes",
          fmt::format("pair_style tribo/interface heat none dashpot {} {}", c, c),
          "pair_coeff * * 0 0 0 1.0", "fix hub all tribo/sph state no", "group top type 2",
          "group bottom type 1", "velocity top set 1 0 0 units box",
          "velocity bottom set -1 0 0 units box"});
  }
  double slip_velocity() const
  {
    double mine = 0.0, all;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      mine += (lmp->atom->type[i] == 2 ? 1.0 : -1.0) * lmp->atom->v[i][0];
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }
  double limit()
  {
    int dim;
    return *(double *) lmp->force->pair->extract("dashpot_dt_limit", dim);
  }
};

TEST_F(DashpotLimit, EstimateWarnedAndChecked)
{
  const double c = 1.0e6, dtmax = 5.0 / (2.0 * c);
  pair_of_atoms(c);
  cmd("timestep 1e-3");
  const std::string log = logged({"run 0 post no"});
  EXPECT_NEAR(limit(), dtmax, 1e-14 * dtmax);
  if (lmp->comm->me == 0)
    EXPECT_NE(log.find("WARNING: Pair style tribo/interface: time step 0.001 exceeds the "
                       "stability limit 2.5e-06 of the dashpot 1000000 1000000; lower the "
                       "dashpot below 2500"),
              std::string::npos)
        << log;
  // the damping rate of this pair is 2c/m: stable for dt < m/(2c), unstable above
  // (the recurrence of the predictor-corrector gives 1e-5 and 300 times the start after
  // 80 steps at 0.9 and 1.1 of the limit)
  for (const double f : {0.9, 1.1}) {
    close();
    open();
    pair_of_atoms(c);
    cmds({fmt::format("timestep {:.17g}", f * dtmax), "run 80 post no"});
    if (f < 1.0)
      EXPECT_LT(std::fabs(slip_velocity()), 1e-4) << "dt " << f << " of the limit";
    else
      EXPECT_GT(std::fabs(slip_velocity()), 1e2) << "dt " << f << " of the limit";
  }
  // a soft dashpot: the limit in the log, no warning
  close();
  open();
  pair_of_atoms(1.0);
  cmd("timestep 1e-3");
  const std::string soft = logged({"run 0 post no"});
  if (lmp->comm->me == 0) {
    EXPECT_NE(soft.find("dashpot 1 1 limits the time step to about 2.5 (time step 0.001)"),
              std::string::npos)
        << soft;
    EXPECT_EQ(soft.find("WARNING"), std::string::npos) << soft;
  }
}

/* ----------------------------------------------------------------------
   6d. fix tribo/heat without pair tribo/sph: the temperature follows the heat that other
   styles book (here fix tribo/damp's), as its doc page says.  The kinetic energy against the
   closed form exp(-2 gamma t) is the physics; that the energy removed reappears as m H(T) is
   a bookkeeping identity of heat yes, checked here through the two integrations (v by fix
   tribo/sph, T by fix tribo/heat) that must carry it
------------------------------------------------------------------------- */

TEST_F(HostileInput, HeatWithoutPairTriboSPH)
{
  cmds(block(3, "p p p"));
  cmds({"pair_style zero 2.0", "pair_coeff * *", "fix hub all tribo/sph state no",
        "fix damp all tribo/damp 2.0 heat yes", "fix heat all tribo/heat Fe.thermal",
        "set group all temperature 300", "velocity all set 100 0 0 units box",
        "timestep 1e-4", "run 0 post no"});
  const double ke0 = sum_atoms([&](int i) { return 0.5 * mass_of(i) * lmp->atom->v[i][0] * lmp->atom->v[i][0]; });
  const double h0 = fix("heat")->compute_vector(0);
  cmd("run 5000 post no");
  const double ke1 = sum_atoms([&](int i) { return 0.5 * mass_of(i) * lmp->atom->v[i][0] * lmp->atom->v[i][0]; });
  const double dh = fix("heat")->compute_vector(0) - h0;
  // the kinetic energy after 0.5 us of damping at rate 2: exp(-2 gamma t)
  EXPECT_NEAR(ke1 / ke0, std::exp(-2.0), 1e-6);
  const double tmax = max_atoms([&](int i) { return lmp->atom->temperature[i]; });
  ASSERT_GT(tmax, 305.0);    // the atoms heat up by about 10 K
  EXPECT_NEAR(dh / (ke0 - ke1), 1.0, 1e-6);
}

/* ----------------------------------------------------------------------
   6e. time steps <= 0 are refused by every fix of the package
------------------------------------------------------------------------- */

TEST_F(HostileInput, TimeStepMustBePositive)
{
  // each fix is the first to be initialised (fix tribo/heat before the fix tribo/sph it needs)
  const std::vector<std::pair<std::vector<std::string>, std::string>> fixes = {
      {{"fix drive all tribo/pt k 1 v 1"}, "Fix tribo/pt"},
      {{"fix damp all tribo/damp 1.0"}, "Fix tribo/damp"},
      {{"fix sph all tribo/sph state no"}, "Fix tribo/sph"},
      {{"fix heat all tribo/heat Fe.thermal", "fix sph all tribo/sph state no",
        "set group all temperature 300"},
       "Fix tribo/heat"}};
  for (const auto &f : fixes)
    for (const char *dt : {"-3e-5", "0"}) {
      close();
      open();
      cmds(block());
      cmds({"pair_style zero 2.0", "pair_coeff * *"});
      cmds(f.first);
      cmd(std::string("timestep ") + dt);
      EXPECT_LMP_ERROR(cmd("run 5 post no"),
                       f.second + " needs a time step > 0 \\(time runs forward\\), got ");
    }
}

/* ----------------------------------------------------------------------
   7. unfix while a compute property/atom reads the style's per-atom properties: LAMMPS's
   compute would read freed memory (a segfault before); the properties stay defined, and a
   drive defined again starts from the atoms' positions then
------------------------------------------------------------------------- */

TEST_F(HostileInput, UnfixUnderComputePropertyAtom)
{
  cmds(block());
  cmds({"pair_style zero 2.0", "pair_coeff * *", "group slider id 10:27", "fix nve all nve",
        "velocity slider set 1 0 0 units box", "fix drive slider tribo/pt k 100 v 5",
        "fix sph all tribo/sph state no move no",
        "compute an slider property/atom d2_tribo_anchor_drive[1]",
        "compute rho all property/atom d_tribo_rho",
        "dump d all custom 5 tribo_unfix.dump id c_an c_rho", "timestep 1e-3", "run 5 post no"});
  const std::string log = logged({"unfix drive", "unfix sph"});
  if (lmp->comm->me == 0) {
    EXPECT_NE(log.find("Fix tribo/pt: fix drive_ANCHOR (its per-atom properties) stays defined"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("Fix tribo/sph: fix sph_STATE"), std::string::npos) << log;
  }
  cmd("run 5 post no");
  // defined again: new anchors at the atoms' positions, so no force at the first step
  cmds({"fix drive slider tribo/pt k 100 v 5", "run 0 post no"});
  for (int k = 0; k < 3; k++) EXPECT_EQ(fix("drive")->compute_vector(k), 0.0);
  cmds({"undump d", "run 5 post no"});
  EXPECT_GT(std::fabs(fix("drive")->compute_vector(0)), 0.0);
  std::remove("tribo_unfix.dump");
}

/* ----------------------------------------------------------------------
   found in review: a pair_style command to the same style restores the defaults of what it
   leaves out, and may switch the stress on (its scratch was missing: a null dereference);
   a hub defined under another ID while the kept property fixes exist gets a clear error;
   no note about kept property fixes when LAMMPS itself deletes everything (clear, exit)
------------------------------------------------------------------------- */

TEST_F(HostileInput, PairStyleAgainSwitchesStressOnAndRestoresDefaults)
{
  cmds(block(4, "p p p"));
  cmds({"pair_style tribo/sph stress none", "pair_coeff * * 7.86 1.075e8 5.25e7",
        "fix sph all tribo/sph", "velocity all create 1.0e12 4711 loop geom", "timestep 1e-5",
        "run 2 post no", "pair_style tribo/sph", "pair_coeff * * 7.86 1.075e8 5.25e7",
        "run 2 post no"});
  // the stress evolves again: some deviatoric stress rate is non-zero
  double **ds = darr("tribo_ds_prev");
  EXPECT_GT(max_atoms([&](int i) { return std::fabs(ds[i][3]); }), 0.0);
  // mechanics no, then the style again without it: SPH forces act again
  cmds({"fix heat all tribo/heat Fe.thermal", "set group all temperature 300",
        "pair_style tribo/sph mechanics no", "pair_coeff * * 7.86 1.075e8 5.25e7", "run 1 post no",
        "pair_style tribo/sph", "pair_coeff * * 7.86 1.075e8 5.25e7", "run 1 post no"});
  EXPECT_GT(max_atoms([&](int i) { return std::fabs(lmp->atom->f[i][0]); }), 0.0);
}

TEST_F(HostileInput, KeptPropertyFixesAndAnotherHub)
{
  cmds(block());
  cmds({"pair_style zero 2.0", "pair_coeff * *", "fix sph all tribo/sph state no",
        "compute rho all property/atom d_tribo_rho", "timestep 1e-3", "run 0 post no",
        "unfix sph"});
  EXPECT_LMP_ERROR(cmd("fix hub all tribo/sph state no"),
                   "Fix tribo/sph: the per-atom property tribo_rho exists already, held by "
                   "another fix property/atom");
  // (the refused fix stays defined, as a LAMMPS fix whose post_constructor stopped does)
  cmds({"unfix hub", "fix sph all tribo/sph state no", "run 0 post no"});    // same ID: adopted
  const std::string log = logged({"clear"});
  if (lmp->comm->me == 0) EXPECT_EQ(log.find("stays defined"), std::string::npos) << log;
}
