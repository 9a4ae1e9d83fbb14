// fix tribo/source: the band's power is q times its area wherever it stands on the lattice
// (the partial-cell weights against the closed form), it moves at V and wraps around the
// periodic box, it continues across a restart, and bad input stops with a clear error.  That
// its energy reaches the temperatures (sum of m Cp dT against the energy put in) is a
// bookkeeping check of the heat path.  The physics, against Jaeger's solution, is
// unittest/test_jaeger_scene.py.

#include "tribo_test.h"

#include "comm.h"
#include "fix.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstdio>

using namespace TriboTest;

namespace {

class TriboSource : public LammpsTest {
 protected:
  // a frozen iron plate of 40 x 4 x 3 atoms (a = 1 um, periodic in x and y); its top layer
  // is the surface
  void plate()
  {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "lattice sc 1.0", "region box block 0 40 0 4 -2.5 0.5", "create_box 1 box",
          "create_atoms 1 box", "mass 1 7.86", "region top block INF INF INF INF -0.1 0.1",
          "group top region top", "comm_modify vel yes", "pair_style zero 1.0",
          "pair_coeff * *", "fix hub all tribo/sph move no state no",
          "fix heat all tribo/heat Fe.thermal", "set group all temperature 300",
          "timestep 0.001", "thermo 0"});
  }
  double value(const std::string &fix, int n)
  {
    auto *f = lmp->modify->get_fix_by_id(fix);
    return n < 0 ? f->compute_scalar() : f->compute_vector(n);
  }
};

TEST_F(TriboSource, BandPowerIsExactWhereverItStands)
{
  plate();
  // half-width 2.3: 4.6 cells of the lattice, partly covered ones at both edges; periodic
  // band across y of 4 atoms: the power is q * 2l * Ly at every position of the centre
  cmd("fix src top tribo/source 10.0 1.0 band 2.3 x origin 5.17 0 0 vel 13.1 0 0");
  const double expect = 10.0 * 4.6 * 4.0;
  for (int k = 0; k < 20; k++) {
    cmd("run 37 post no");
    EXPECT_NEAR(value("src", -1), expect, 1e-10 * expect) << "step " << lmp->update->ntimestep;
  }
  // the energy put in: the power times the time of the steps since the start
  const double t = lmp->update->ntimestep * 0.001;
  EXPECT_NEAR(value("src", 1), expect * t, 1e-9 * expect * t);
}

TEST_F(TriboSource, BandMovesAtItsVelocity)
{
  plate();
  // a narrow band (half-width 0.5: one cell) moving at 2 um/us: after 1.5 us its centre is
  // at x = 3 + 3 = 6, where the heated atom is
  cmds({"fix src top tribo/source 10.0 1.0 band 0.5 x origin 3 0 0 vel 2 0 0", "run 1500 post no",
        "compute q top reduce max f_src", "variable xq atom x*(f_src>9.999)",
        "compute xq top reduce max v_xq", "thermo_style custom step c_q c_xq", "run 0 post no"});
  EXPECT_NEAR(lmp->input->variable->compute_equal("c_xq"), 6.0, 1e-12);
  EXPECT_NEAR(lmp->input->variable->compute_equal("c_q"), 10.0, 1e-12);
}

TEST_F(TriboSource, SourceFarAwayIsWrappedIntoTheBox)
{
  plate();
  // 1500 steps at 800 um/us: the centre travels 1200 um, 30 box lengths, and is at 3 + 1200
  // = 3 (mod 40) again (LAMMPS's minimum image stops beyond 16 box lengths)
  cmds({"fix src top tribo/source 10.0 1.0 band 0.5 x origin 3 0 0 vel 800 0 0", "run 1500 post no",
        "variable xq atom x*(f_src>9.999)", "compute xq top reduce max v_xq",
        "thermo_style custom step c_xq", "run 0 post no"});
  EXPECT_NEAR(lmp->input->variable->compute_equal("c_xq"), 3.0, 1e-9);
}

TEST_F(TriboSource, EnergyReachesTheTemperatures)
{
  plate();
  // no conduction (pair zero): the heat stays where it falls, sum m Cp(T) dT = energy in
  // (Cp changes by 0.4 J/(kg K) per K: the rise is kept below 0.05 K)
  cmds({"fix src top tribo/source 5.0 1.0 disc 3.0 z origin 20 2 0 vel 1 0 0",
        "compute t all property/atom temperature", "variable dt atom c_t-300",
        "compute sdt all reduce sum v_dt", "thermo_style custom step c_sdt", "run 1000 post no"});
  // Cp of iron at 300 K, 450.2 J/(kg K), is 450.2 um^2/(us^2 K) in units micro (1 m/s = 1 um/us)
  const double cp = 450.2;
  const double heat_in = value("src", 1);
  const double stored = 7.86 * cp * lmp->input->variable->compute_equal("c_sdt");
  EXPECT_GT(heat_in, 0.0);
  EXPECT_NEAR(stored, heat_in, 2e-3 * heat_in);
}

TEST_F(TriboSource, ContinuesAcrossARestart)
{
  plate();
  cmds({"fix src top tribo/source 10.0 1.0 band 0.5 x origin 3 0 0 vel 2 0 0", "run 700 post no",
        "write_restart tribo_source.restart"});
  const double e700 = value("src", 1);
  cmds({"run 800 post no"});
  const double e1500 = value("src", 1);
  close();
  open();
  cmds({"read_restart tribo_source.restart", "comm_modify vel yes", "pair_style zero 1.0",
        "pair_coeff * *", "region top block INF INF INF INF -0.1 0.1", "group top region top",
        "fix hub all tribo/sph move no state no", "fix heat all tribo/heat Fe.thermal",
        "fix src top tribo/source 10.0 1.0 band 0.5 x origin 3 0 0 vel 2 0 0"});
  EXPECT_NEAR(value("src", 1), e700, 1e-12 * e700);
  cmds({"run 800 post no", "compute q top reduce max f_src", "variable xq atom x*(f_src>9.999)",
        "compute xq top reduce max v_xq", "thermo_style custom step c_xq", "run 0 post no"});
  EXPECT_NEAR(value("src", 1), e1500, 1e-12 * e1500);
  EXPECT_NEAR(lmp->input->variable->compute_equal("c_xq"), 6.0, 1e-12) << "the centre went on";
  if (lmp->comm->me == 0) std::remove("tribo_source.restart");
}

TEST_F(TriboSource, BadInput)
{
  plate();
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 band 1"), "fix tribo/source");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 0 band 1 x"), "area A per atom must be > 0");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1e400 1 band 1 x"), "out of range");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 ring 1 x"), "shape must be 'band' or 'disc'");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 band -1 x"), "band half-width must be > 0");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 disc 0 z"), "disc radius must be > 0");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 band 1 w"), "band axis must be x, y or z");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 band 1 x vel 1 2"), "fix tribo/source vel");
  EXPECT_LMP_ERROR(cmd("fix s top tribo/source 1 1 band 1 x speed 1"),
                   "Unknown fix tribo/source keyword 'speed'");
  cmds({"group none empty", "fix s none tribo/source 1 1 band 1 x"});
  EXPECT_LMP_ERROR(cmd("run 0"), "group none has no atoms");
  cmds({"unfix s", "unfix heat", "unfix hub", "fix s top tribo/source 1 1 band 1 x"});
  EXPECT_LMP_ERROR(cmd("run 0"), "Fix tribo/source needs fix tribo/sph");
}

}    // namespace
