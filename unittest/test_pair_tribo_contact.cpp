// Pair tribo/contact: the contact law by hand and its history.
// - The law alone (contact_force, contact_release): the normal force and energy against their
//   closed forms; stick below tau A, slip at it; on a straight path the work of the
//   trapezoidal rule equals the stored energy plus the slip heat to round-off (an
//   independent account: the work is summed from the forces, the heat comes from the
//   return); the heat is >= 0 and |F_t| <= tau A on a random path in 3-D.
// - In LAMMPS, two atoms: the normal force by hand, the stiffnesses from the material, the
//   tangential force against the tangential displacement accumulated by hand from the
//   positions, the slip at tau A, the heat of each step and its partition.
// - A slider row over a substrate moved by fix move: its forces are the same whether the
//   neighbour list is rebuilt at every step or never, across a restart (bit for bit on one
//   rank) and, on 2 ranks, with atoms migrating, as on one rank (to round-off).
// - Free slider atoms sliding over a substrate: energy + slip heat conserved to second order
//   in dt, also with two images of a partner in an atom's list.
// - The face law (normal surface) alone: over a flat square lattice the faces' overlaps sum
//   to the face at any lateral offset and the lateral forces cancel to round-off; its force
//   is minus the gradient of its energy (central differences); the work of the trapezoidal
//   rule on a path that slides, sticks and slips is the stored energy plus the heat to second
//   order in the step; the line of centres stands in where the normals do not face.
// - In LAMMPS, two flat SPH bodies on lattices shifted against each other: with normal
//   surface the contact area is the face's and the pressure uniform to round-off, and while
//   the upper body slides the normal forces carry no friction (to round-off) and the
//   junctions carry tau A; with normal centres the tilted pairs of the same faces carry it.
// - Bad input.
// Bookkeeping checks (they hold by construction): the running total against the sum of the
// steps' heat, the partition of the per-atom heat.

#include "tribo_test.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "pair.h"
#include "tribo_sph_contact.h"
#include "update.h"
#include "variable.h"

#include <typeinfo>
#include <cmath>
#include <map>
#include <random>

using namespace TriboTest;
using LAMMPS_NS::TriboSPH::contact_force;
using LAMMPS_NS::TriboSPH::adhesion_holds;
using LAMMPS_NS::TriboSPH::adhesion_release;
using LAMMPS_NS::TriboSPH::contact_release;
using LAMMPS_NS::TriboSPH::face_axis_code;
using LAMMPS_NS::TriboSPH::face_contact_force;
using LAMMPS_NS::TriboSPH::face_geometry_kept;
using LAMMPS_NS::TriboSPH::face_geometry;
using LAMMPS_NS::TriboSPH::face_overlap;

namespace {

TEST(ContactLaw, NormalForceAndEnergy)
{
  const double dx[3] = {0.0, 0.0, 0.9}, du[3] = {0.0, 0.0, 0.0};
  double xi[3] = {0.0, 0.0, 0.0};
  const auto c = contact_force(dx, 0.81, du, 1.0, 100.0, 40.0, 2.0, xi, true);
  EXPECT_DOUBLE_EQ(c.f[2], 100.0 * 0.1);
  EXPECT_EQ(c.f[0], 0.0);
  EXPECT_DOUBLE_EQ(c.energy, 0.5 * 100.0 * 0.01);
  EXPECT_EQ(c.heat, 0.0);
  EXPECT_FALSE(c.slip);
}

TEST(ContactLaw, SticksBelowTheStrengthAndSlipsAtIt)
{
  const double dx[3] = {0.0, 0.0, 1.0}, kt = 40.0, fmax = 2.0;
  double xi[3] = {0.0, 0.0, 0.0};
  // 0.02 per step: stick up to xi = fmax / kt = 0.05, then slip
  const double du[3] = {0.02, 0.0, 0.0};
  auto c = contact_force(dx, 1.0, du, 1.0, 0.0, kt, fmax, xi, true);
  EXPECT_DOUBLE_EQ(c.f[0], -kt * 0.02);
  EXPECT_FALSE(c.slip);
  c = contact_force(dx, 1.0, du, 1.0, 0.0, kt, fmax, xi, true);
  EXPECT_DOUBLE_EQ(c.f[0], -kt * 0.04);
  EXPECT_EQ(c.heat, 0.0);
  c = contact_force(dx, 1.0, du, 1.0, 0.0, kt, fmax, xi, true);
  EXPECT_TRUE(c.slip);
  EXPECT_DOUBLE_EQ(c.f[0], -fmax);
  EXPECT_DOUBLE_EQ(xi[0], fmax / kt);
  // by hand: the mean force of the step's start (kt 0.04) and end (fmax) over the slip 0.01
  EXPECT_NEAR(c.heat, 0.5 * (kt * 0.04 + fmax) * (0.06 - 0.05), 1e-15);
  c = contact_force(dx, 1.0, du, 1.0, 0.0, kt, fmax, xi, true);
  EXPECT_NEAR(c.heat, fmax * 0.02, 1e-15) << "steady slip: tau A times the slip";
  // back: elastic unloading, no heat
  const double back[3] = {-0.03, 0.0, 0.0};
  c = contact_force(dx, 1.0, back, 1.0, 0.0, kt, fmax, xi, true);
  EXPECT_FALSE(c.slip);
  EXPECT_EQ(c.heat, 0.0);
  EXPECT_NEAR(c.f[0], -kt * 0.02, 1e-14);
}

// On a straight path (dx fixed, du along x, back and forth) the work put into the spring by
// the trapezoidal rule, sum 1/2 (F_n + F_n+1) du, equals the stored energy plus the heat.
TEST(ContactLaw, TrapezoidalWorkIsStoredEnergyPlusHeat)
{
  const double dx[3] = {0.0, 0.0, 1.0}, kt = 40.0, fmax = 2.0;
  double xi[3] = {0.0, 0.0, 0.0};
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> step(-0.012, 0.02);
  double work = 0.0, heat = 0.0, force = 0.0;
  int slips = 0;
  for (int n = 0; n < 2000; n++) {
    const double du[3] = {step(gen), 0.0, 0.0};
    const auto c = contact_force(dx, 1.0, du, 1.0, 0.0, kt, fmax, xi, true);
    const double fnew = -c.f[0];    // the force the spring resists with
    work += 0.5 * (force + fnew) * du[0];
    force = fnew;
    heat += c.heat;
    slips += c.slip;
  }
  const double stored = 0.5 * kt * xi[0] * xi[0];
  EXPECT_GT(slips, 100);
  EXPECT_GT(heat, 10.0 * fmax * fmax / kt);
  EXPECT_NEAR(work, stored + heat, 1e-12 * work);
}

TEST(ContactLaw, HeatIsNeverNegativeAndTheForceNeverAboveTheStrength)
{
  std::mt19937_64 gen(4711);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double kt = 40.0, fmax = 2.0;
  double xi[3] = {0.0, 0.0, 0.0};
  double dx[3] = {0.1, -0.2, 0.9};
  for (int n = 0; n < 5000; n++) {
    double du[3];
    for (int a = 0; a < 3; a++) du[a] = 0.01 * n01(gen);
    for (int a = 0; a < 3; a++) dx[a] += du[a];
    const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    const auto c = contact_force(dx, rsq, du, 2.0, 0.0, kt, fmax, xi, true);
    ASSERT_GE(c.heat, 0.0) << "step " << n;
    const double ft = std::sqrt(c.f[0] * c.f[0] + c.f[1] * c.f[1] + c.f[2] * c.f[2]);
    ASSERT_LE(ft, fmax * (1.0 + 1e-14)) << "step " << n;
    // the stick displacement lies in the tangent plane
    const double xn = (xi[0] * dx[0] + xi[1] * dx[1] + xi[2] * dx[2]) / std::sqrt(rsq);
    ASSERT_NEAR(xn, 0.0, 1e-15);
  }
}

TEST(ContactLaw, TurningIntoTheNewTangentPlaneKeepsTheLength)
{
  double xi[3] = {0.03, 0.0, 0.0};
  const double dx[3] = {0.3, 0.0, 1.0}, du[3] = {0.0, 0.0, 0.0};
  contact_force(dx, 1.09, du, 2.0, 0.0, 40.0, 1e3, xi, true);
  EXPECT_NEAR(std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]), 0.03, 1e-16);
  EXPECT_NEAR(xi[0] * dx[0] + xi[2] * dx[2], 0.0, 1e-16);
  // without update nothing moves, and the force is capped at the strength
  double held[3] = {0.1, 0.0, 0.0};
  const double flat[3] = {0.0, 0.0, 1.0};
  const auto c = contact_force(flat, 1.0, du, 2.0, 0.0, 40.0, 2.0, held, false);
  EXPECT_EQ(held[0], 0.1);
  EXPECT_DOUBLE_EQ(c.f[0], -2.0);
  EXPECT_EQ(c.heat, 0.0);
  EXPECT_DOUBLE_EQ(c.energy, 0.5 * 40.0 * 0.01) << "what the spring stores";
}

// the stored energy, less the work the spring took back over the step (trapezoidal: its
// force at the start, 0 at the end), never below 0
TEST(ContactLaw, AnOpeningContactGivesUpItsStoredEnergy)
{
  double xi[3] = {0.01, -0.02, 0.0};
  const double still[3] = {0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(contact_release(40.0, xi, still), 0.5 * 40.0 * 5e-4);
  EXPECT_EQ(xi[0], 0.0);
  EXPECT_EQ(xi[1], 0.0);
  double xj[3] = {0.01, 0.0, 0.0};
  const double on[3] = {0.004, 0.0, 0.3};
  EXPECT_DOUBLE_EQ(contact_release(40.0, xj, on), 0.5 * 40.0 * 0.01 * 0.014);
  double xk[3] = {0.01, 0.0, 0.0};
  const double back[3] = {-0.03, 0.0, 0.0};
  EXPECT_EQ(contact_release(40.0, xk, back), 0.0);
}

// an adhesive junction holds while its tension kn (r - d) is at most its strength; when it
// breaks it gives up what it stored in tension at the step's start less the work of its
// force over the step (trapezoidal: that force at the start, 0 at the end)
TEST(ContactLaw, AnAdhesiveJunctionHoldsUpToItsStrengthAndGivesUpItsTension)
{
  // kn 100, d 1, strength 2: it holds to r = 1.02
  EXPECT_TRUE(adhesion_holds(1.019 * 1.019, 1.0, 100.0, 2.0));
  EXPECT_FALSE(adhesion_holds(1.021 * 1.021, 1.0, 100.0, 2.0));
  const double stretched[3] = {0.0, 0.0, 1.018}, apart[3] = {0.0, 0.0, 0.004};
  // 1/2 kn (r0 - d) ((r0 - d) + du_n) = 1/2 100 0.018 0.022
  EXPECT_NEAR(adhesion_release(100.0, 1.0, stretched, apart), 0.5 * 100.0 * 0.018 * 0.022,
              1e-14);
  // along the line of centres n0 = (0.6, 0, 0.8) at r0 = 1.03, du = (0.3, 0, 0.004):
  // du_n = 0.18 + 0.0032
  const double tilted[3] = {0.6 * 1.03, 0.0, 0.8 * 1.03}, side[3] = {0.3, 0.0, 0.004};
  EXPECT_NEAR(adhesion_release(100.0, 1.0, tilted, side), 0.5 * 100.0 * 0.03 * (0.03 + 0.1832),
              1e-13);
  // a junction in compression at the step's start stored no tension
  const double pressed[3] = {0.0, 0.0, 0.99};
  EXPECT_EQ(adhesion_release(100.0, 1.0, pressed, apart), 0.0);
  // the work taken back exceeds the store: none
  const double back[3] = {0.0, 0.0, -0.05};
  EXPECT_EQ(adhesion_release(100.0, 1.0, stretched, back), 0.0);
}

// a particle above a flat square lattice of spacing s (its partners at a gap g along z):
// the overlaps of its face with theirs sum to s^2 at any lateral offset, the lateral forces
// of the face law cancel to round-off, and the normal force is cn s^2 (d - g)
TEST(FaceLaw, OverlapsSumToTheFaceAndLateralForcesCancelAtAnyOffset)
{
  const double s = 0.7, d = 0.7, g = 0.66, cn = 300.0, ct = 120.0, tau = 5.0;
  const double ni[3] = {0.0, 0.0, -1.0}, nj[3] = {0.0, 0.0, 1.0};
  std::mt19937_64 gen(4711);
  std::uniform_real_distribution<double> offset(0.0, s);
  for (int trial = 0; trial < 50; trial++) {
    const double ox = offset(gen), oy = offset(gen);
    double area = 0.0, f[3] = {0.0, 0.0, 0.0};
    for (int k = -2; k <= 2; k++)
      for (int l = -2; l <= 2; l++) {
        const double dx[3] = {-(ox + k * s), -(oy + l * s), g};
        const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
        const auto geo = face_geometry(dx, rsq, ni, nj, s);
        // (what pair tribo/contact takes for touching)
        if (!(geo.overlap > 0.0 && geo.gap < d)) continue;
        EXPECT_FALSE(geo.fallback);
        EXPECT_DOUBLE_EQ(geo.gap, g);
        double xi[3] = {0.0, 0.0, 0.0};
        const double du[3] = {0.0, 0.0, 0.0};
        const auto c = face_contact_force(geo, 0.0, du, d, cn, ct, tau, xi, true);
        area += geo.overlap;
        for (int a = 0; a < 3; a++) f[a] += c.f[a];
      }
    EXPECT_NEAR(area, s * s, 1e-15 * s * s) << "offset " << ox << " " << oy;
    const double fz = cn * s * s * (d - g);
    EXPECT_NEAR(f[2], fz, 1e-14 * fz);
    EXPECT_LT(std::fabs(f[0]) + std::fabs(f[1]), 1e-14 * fz) << "offset " << ox << " " << oy;
  }
}

// tilted normals (m: the axis nearest to them), a pair off the lattice axes: F = -dU/d dx
// for the fixed normal (central differences; no stick displacement, whose force is that of
// its history)
TEST(FaceLaw, ForceIsMinusTheGradientOfItsEnergy)
{
  const double s = 1.0, d = 1.0, cn = 200.0, ct = 80.0;
  const double ni[3] = {0.12, -0.2, -0.972}, nj[3] = {-0.05, 0.31, 0.949};
  const double x0[3] = {0.31, -0.43, 0.93};
  auto energy_and_force = [&](const double *dx, double *f) {
    const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    const auto geo = face_geometry(dx, rsq, ni, nj, s);
    double xi[3] = {0.0, 0.0, 0.0};
    const double du[3] = {0.0, 0.0, 0.0};
    const auto c = face_contact_force(geo, 0.0, du, d, cn, ct, 1.0e9, xi, false);
    if (f)
      for (int a = 0; a < 3; a++) f[a] = c.f[a];
    return c.energy;
  };
  double f[3];
  const double u0 = energy_and_force(x0, f);
  EXPECT_GT(u0, 0.1) << "the pair touches";
  const double h = 1.0e-6;
  for (int a = 0; a < 3; a++) {
    double xp[3] = {x0[0], x0[1], x0[2]}, xm[3] = {x0[0], x0[1], x0[2]};
    xp[a] += h;
    xm[a] -= h;
    const double grad = (energy_and_force(xp, nullptr) - energy_and_force(xm, nullptr)) / (2 * h);
    EXPECT_NEAR(f[a], -grad, 1e-7 * std::fabs(u0)) << "component " << a;
  }
}

// a pair that slides along a closed curve in the face's plane over the faces' overlap,
// sticking and slipping (gap fixed): the work of the trapezoidal rule is the stored energy
// plus the slip heat, to second order in the step (the overlap, and so the spring's
// stiffness, changes along the path)
TEST(FaceLaw, TrapezoidalWorkIsStoredEnergyPlusHeatToSecondOrder)
{
  const double s = 1.0, d = 1.0, g = 0.98, cn = 200.0, ct = 80.0, tau = 0.4;
  const double ni[3] = {0.0, 0.0, -1.0}, nj[3] = {0.0, 0.0, 1.0};
  auto account = [&](int n, double &heat) {
    double xi[3] = {0.0, 0.0, 0.0}, fold[3] = {0.0, 0.0, 0.0}, dxold[3] = {0.6, 0.2, g};
    double work = 0.0, energy = 0.0;
    heat = 0.0;
    for (int k = 0; k <= n; k++) {
      const double t = 2.0 * M_PI * k / n;
      // (away from dx_u = 0 and dx_v = 0, where the overlap's gradient jumps)
      const double dx[3] = {0.6 + 0.35 * std::sin(t), 0.2 + 0.15 * std::sin(2.0 * t), g};
      const double du[3] = {dx[0] - dxold[0], dx[1] - dxold[1], 0.0};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      const auto geo = face_geometry(dx, rsq, ni, nj, s);
      const double before = face_overlap(dxold, geo.axis, s);
      const auto c = face_contact_force(geo, before, du, d, cn, ct, tau, xi, k > 0);
      // the work done on the pair against its force: -F . du
      if (k > 0)
        for (int a = 0; a < 2; a++) work -= 0.5 * (fold[a] + c.f[a]) * du[a];
      for (int a = 0; a < 3; a++) {
        fold[a] = c.f[a];
        dxold[a] = dx[a];
      }
      heat += c.heat;
      energy = c.energy;
      if (k == 0) work += energy;    // (what the pair held at the start)
    }
    return std::fabs(work - (energy + heat));
  };
  double heat, heat2;
  const double coarse = account(400, heat), fine = account(1600, heat2);
  EXPECT_GT(heat2, 0.1) << "the pair slipped";
  EXPECT_LT(fine, 1e-4 * heat2);
  EXPECT_GT(coarse, 8.0 * fine) << "16 for second order";
  std::printf("[ measured ] face law account: %.3g (400 steps), %.3g (1600 steps) of the heat "
              "%.3g\n", coarse / heat, fine / heat2, heat2);
}

// where the bodies' normals do not face each other (both 0: interior atoms; parallel: side
// by side) or point more than 60 degrees from the line of centres, the line of centres
// stands in; an interior atom against a face takes the face's.  A touching pair's axis
// survives in its history's code
TEST(FaceLaw, FallsBackToTheLineOfCentresWhereTheNormalsDoNotFace)
{
  const double dx[3] = {0.3, 0.0, 0.9}, rsq = 0.9, zero[3] = {0.0, 0.0, 0.0};
  const double up[3] = {0.0, 0.0, 1.0};
  const auto inside = face_geometry(dx, rsq, zero, zero, 1.0);
  EXPECT_TRUE(inside.fallback);
  EXPECT_EQ(inside.m[2], 1.0) << "the axis nearest to the line of centres";
  EXPECT_EQ(inside.gap, 0.9);
  EXPECT_TRUE(face_geometry(dx, rsq, up, up, 1.0).fallback);
  // facing, but pushing i into j's body (m against dx), or more than 60 degrees from it
  const double down[3] = {0.0, 0.0, -1.0}, side[3] = {1.0, 0.0, 0.0}, back[3] = {-1.0, 0.0, 0.0};
  EXPECT_TRUE(face_geometry(dx, rsq, up, down, 1.0).fallback) << "m against dx";
  EXPECT_TRUE(face_geometry(dx, rsq, back, side, 1.0).fallback) << "m 72 degrees from dx";
  const double flat[3] = {0.9, 0.0, 0.3};
  EXPECT_FALSE(face_geometry(flat, rsq, back, side, 1.0).fallback) << "m 18 degrees from dx";
  const auto face = face_geometry(dx, rsq, zero, up, 1.0);
  EXPECT_FALSE(face.fallback);
  EXPECT_EQ(face.m[2], 1.0);
  EXPECT_EQ(face.gap, 0.9);
  // a touching pair keeps its axis (the history's code), seen from either atom (the
  // partner's history is the negated one)
  for (const auto &g : {face, inside}) {
    const int code = face_axis_code(g);
    const auto kept = face_geometry_kept(dx, code, 1.0);
    const double back_dx[3] = {-dx[0], -dx[1], -dx[2]};
    const auto partner = face_geometry_kept(back_dx, -code, 1.0);
    EXPECT_EQ(kept.axis, g.axis);
    EXPECT_EQ(kept.fallback, g.fallback);
    for (int a = 0; a < 3; a++) {
      EXPECT_EQ(kept.m[a], g.m[a]);
      EXPECT_EQ(partner.m[a], -g.m[a]);
      EXPECT_EQ(kept.dov[a], g.dov[a]);
    }
    EXPECT_EQ(kept.gap, g.gap);
    EXPECT_EQ(partner.gap, g.gap);
    EXPECT_EQ(kept.overlap, g.overlap);
    EXPECT_EQ(partner.overlap, g.overlap);
  }
}

class PairContact : public LammpsTest {
 protected:
  double eval(const std::string &expr) { return lmp->input->variable->compute_equal(expr); }
  double pvec(int n)
  {
    double v = lmp->force->pair_match("tribo/contact", 1, 0)->pvector[n];
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return v;
  }
  // two atoms: type 1 at the origin (held: no integrator), type 2 at height z, moved at
  // (vx, 0, vz) by fix move
  void pair_of_atoms(double z, double vx, const std::string &coeff, double vz = 0.0)
  {
    cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary f f f",
          "region b block -5 5 -5 5 -5 5", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 2 single 0 0 " + std::to_string(z), "mass * 1", "pair_style tribo/contact",
          "pair_coeff 1 2 " + coeff, "pair_coeff 1 1 1.0 1.0 kn 1 kt 1 tau 1",
          "pair_coeff 2 2 1.0 1.0 kn 1 kt 1 tau 1", "group mover type 2",
          "fix m mover move linear " + std::to_string(vx) + " 0 " + std::to_string(vz),
          "timestep 0.01",
          "compute p all pair tribo/contact", "thermo_style custom step pe c_p[1]",
          "run 0 post no"});
  }
  // the force on the atom of tag t (all ranks)
  std::vector<double> force_of(int t)
  {
    std::vector<double> f(3, 0.0);
    const int i = lmp->atom->map(t);
    if (i >= 0 && i < lmp->atom->nlocal)
      for (int a = 0; a < 3; a++) f[a] = lmp->atom->f[i][a];
    MPI_Allreduce(MPI_IN_PLACE, f.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return f;
  }
  double position_of(int t, int a)
  {
    double x = 0.0;
    const int i = lmp->atom->map(t);
    if (i >= 0 && i < lmp->atom->nlocal) x = lmp->atom->x[i][a];
    MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return x;
  }
  double atom_value(const char *name, int t)
  {
    double v = 0.0;
    const int i = lmp->atom->map(t);
    if (i >= 0 && i < lmp->atom->nlocal) v = dvec(name)[i];
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return v;
  }
};

TEST_F(PairContact, NormalForceByHand)
{
  pair_of_atoms(0.85, 0.0, "1.0 1.0 kn 100 kt 40 tau 2");
  EXPECT_NEAR(force_of(2)[2], 100.0 * 0.15, 1e-12);
  EXPECT_NEAR(force_of(1)[2], -100.0 * 0.15, 1e-12);
  // thermo normalises by the 2 atoms (units lj)
  EXPECT_NEAR(2.0 * eval("pe"), 0.5 * 100.0 * 0.15 * 0.15, 1e-12);
  EXPECT_EQ(pvec(2), 1.0) << "one touching pair";
  // the contact pressure of each atom: the pair's normal load over the face area A = 1
  EXPECT_NEAR(atom_value("tribo_pcontact", 1), 100.0 * 0.15, 1e-12);
  EXPECT_NEAR(atom_value("tribo_pcontact", 2), 100.0 * 0.15, 1e-12);
}

// two atoms pulled apart along z by fix move, 0.003 per step from r = 0.9905, kn 100, d 1,
// A 1: an adhesive junction of strength S = 2 holds in tension, kn (d - r), up to r = 1.02
// and breaks there, with the heat of adhesion_release by hand (its tension at the step's
// start less the trapezoidal work of its force); the contact pressures go negative with the
// tension, and compute pair tribo/contact's elements 13 and 14 count it.  Without adhesion the force ends at d and no heat is booked; atoms that come
// within d + S A / kn without having touched feel nothing (a junction forms only at r < d)
TEST_F(PairContact, AnAdhesiveJunctionPulledApartByHand)
{
  for (const double strength : {2.0, 0.0}) {
    pair_of_atoms(0.9905, 0.0, "1.0 1.0 kn 100 kt 40 tau 2 adhesion " + std::to_string(strength),
                  0.3);
    double zlast = position_of(2, 2);
    bool bonded = true;
    int tense = 0, broke = 0;
    for (int n = 0; n < 14; n++) {
      cmd("run 1 pre no post no");
      const double z = position_of(2, 2);
      double heat = 0.0;
      if (bonded && z >= 1.0 && !(100.0 * (z - 1.0) <= strength)) {
        bonded = false;
        if (zlast > 1.0) heat = 0.5 * 100.0 * (zlast - 1.0) * (z - 1.0);
        broke++;
      }
      const double want = (z < 1.0 || bonded) ? 100.0 * (1.0 - z) : 0.0;
      if (want < 0.0) tense++;
      ASSERT_NEAR(force_of(2)[2], want, 1e-12) << "S " << strength << " step " << n;
      ASSERT_NEAR(force_of(1)[2], -want, 1e-12);
      ASSERT_NEAR(atom_value("tribo_pcontact", 2), want, 1e-12) << "the pressure, A = 1";
      ASSERT_NEAR(pvec(0) * 0.01, heat, 1e-15) << "S " << strength << " step " << n;
      // compute pair elements 13 and 14: the junctions' tension and their number
      ASSERT_NEAR(pvec(12), want < 0.0 ? -want : 0.0, 1e-12) << "S " << strength << " step " << n;
      ASSERT_EQ(pvec(13), want < 0.0 ? 1.0 : 0.0) << "S " << strength << " step " << n;
      zlast = z;
    }
    EXPECT_EQ(broke, 1);
    if (strength > 0.0)
      EXPECT_GE(tense, 6) << "the junction held in tension over steps";
    else
      EXPECT_EQ(tense, 0);
    close();
    open();
  }
  // beyond d, never touched: no junction
  pair_of_atoms(1.01, 0.0, "1.0 1.0 kn 100 kt 40 tau 2 adhesion 2");
  EXPECT_EQ(force_of(2)[2], 0.0);
  EXPECT_EQ(pvec(2), 0.0) << "no touching pair";
}

// tau yield factor m: the junction slides at m sigma_y / sqrt(3) A of the weaker atom (linear
// hardening at zero plastic strain: sigma_y0 1.75e5 against 3e5), in the force split
TEST_F(PairContact, TauYieldIsAFractionOfTheWeakerAtomsShearYield)
{
  for (const double m : {1.0, 0.4}) {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f",
          "region b block -5 5 -5 5 -5 5", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 2 single 0 0 0.9", "mass * 1", "comm_modify vel yes",
          "pair_style hybrid/overlay tribo/sph tribo/contact",
          "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7 plastic linear 1.75e5 1e6",
          "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7 plastic linear 3e5 1e6",
          "pair_coeff 1 2 tribo/contact 1.0 0.25 tau yield factor " + std::to_string(m),
          "fix hub all tribo/sph", "group base type 1", "fix hold base setforce 0 0 0",
          "fix flat all setforce NULL NULL 0", "velocity all set 0 0 0",
          "velocity all set 10 0 0 units box", "velocity base set 0 0 0 units box",
          "compute p all pair tribo/contact", "thermo_style custom step c_p[8]",
          "timestep 1e-5", "run 20 post no"});
    const double strength = m * 1.75e5 / std::sqrt(3.0) * 0.25;
    EXPECT_EQ(pvec(3), 1.0) << "m " << m << ": the pair slips";
    // (the junction's force lies in the plane normal to the pair, tilted by the slide)
    EXPECT_NEAR(std::hypot(pvec(7), pvec(9)), strength, 1e-9 * strength) << "m " << m;
    EXPECT_LT(pvec(7), 0.0) << "against the slide";
    close();
    open();
  }
}

// the coefficients come back from a data file and a restart file as pair_coeff gave them
TEST_F(PairContact, CoefficientsThroughDataAndRestartFiles)
{
  pair_of_atoms(0.85, 0.0, "1.0 2.0 kn 100 kt 40 tau 0.5 adhesion 3 partition 0.3");
  const double f0 = force_of(2)[2];
  cmds({"write_data contact_coeff.data pair ij", "write_restart contact_coeff.restart"});
  auto check = [&](const char *how) {
    int dim;
    auto *pair = lmp->force->pair_match("tribo/contact", 1, 0);
    ASSERT_NE(pair, nullptr) << how;
    const auto **adh = (const double **) pair->extract("adhesion", dim);
    const auto **part = (const double **) pair->extract("partition", dim);
    const auto **area = (const double **) pair->extract("area", dim);
    EXPECT_EQ(adh[1][2], 3.0) << how;
    EXPECT_EQ(part[1][2], 0.3) << how;
    EXPECT_EQ(part[2][1], 0.7) << how;
    EXPECT_EQ(area[1][2], 2.0) << how;
    EXPECT_NEAR(force_of(2)[2], f0, 1e-12 * f0) << how;
  };
  close();
  open();
  cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary f f f",
        "pair_style tribo/contact", "read_data contact_coeff.data", "run 0 post no"});
  check("data file");
  close();
  open();
  cmds({"read_restart contact_coeff.restart", "run 0 post no"});
  check("restart file");
}

// conduction junction: a touching pair conducts 2 k_i k_j / (k_i + k_j) A_ij / d (T_j - T_i)
// (iron's 300 K kappa, constant: 80.2 W/(m K) = 8.02e4 nW/(um K) in units micro), by hand
// from the per-atom heat power; a pair apart, within the kernel's range, none (conduction
// kernel gives it some); 'conduction kernel' is 'conduction yes'
TEST_F(PairContact, JunctionConductionByHand)
{
  auto power = [&](const std::string &mode, double z) {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f",
          "region b block -5 5 -5 5 -5 5", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 2 single 0 0 " + std::to_string(z), "mass * 1", "comm_modify vel yes",
          "pair_style hybrid/overlay tribo/sph tribo/contact conduction " + mode,
          "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
          "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7",
          "pair_coeff 1 2 tribo/contact 1.0 0.25 tau 1e5", "group frozen empty",
          "fix hub frozen tribo/sph", "fix heat all tribo/heat Fe-const.thermal",
          "set atom 1 temperature 320", "set atom 2 temperature 380", "run 0 post no"});
    const double q = atom_value("tribo_qslip", 1), q2 = atom_value("tribo_qslip", 2);
    close();
    open();
    EXPECT_NEAR(q, -q2, 1e-12 * std::fabs(q)) << mode << ": what one gains the other loses";
    return q;
  };
  const double junction = power("junction", 0.9);
  EXPECT_NEAR(junction, 8.02e4 * 0.25 / 1.0 * 60.0, 1e-9 * junction);
  EXPECT_EQ(power("junction", 1.05), 0.0) << "apart: no junction, no heat";
  const double kernel = power("kernel", 1.05);
  EXPECT_GT(kernel, 0.0) << "the kernel term reaches across the gap";
  EXPECT_EQ(power("yes", 1.05), kernel);
  cmds({"region b block -5 5 -5 5 -5 5", "create_box 2 b"});
  EXPECT_LMP_ERROR(cmd("pair_style tribo/contact conduction maybe"), "Expected boolean");
}

// kn = E A / d and kt = G A / d with the series mean of the two materials
// two flat elastic iron bodies (units micro, a = 1 um), 3 layers each on a periodic 4 x 4
// column box, the upper one's lattice shifted by (0.3, 0.17) a and its face at gap g above
// the lower's; nothing integrates them (fix tribo/sph move no): the test moves them
class FlatFaces : public PairContact {
 protected:
  void faces(const std::string &normal, double d, double g, const std::string &newton)
  {
    cmds({newton, "units micro", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "lattice sc 1.0", "region box block -0.5 3.5 -0.5 3.5 -0.5 7", "create_box 2 box",
          "region lo block INF INF INF INF -0.1 2.1", "create_atoms 1 region lo",
          "region hi block INF INF INF INF 2.9 5.1", "create_atoms 2 region hi",
          "group upper type 2",
          fmt::format("displace_atoms upper move 0.3 0.17 {} units box", g - 1.0),
          "mass * 7.87", "comm_modify vel yes",
          "pair_style hybrid/overlay tribo/sph tribo/contact normal " + normal,
          "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
          "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7",
          fmt::format("pair_coeff 1 2 tribo/contact {} 1.0 tau 5e4", d),
          "fix hub all tribo/sph move no", "compute pc all pair tribo/contact",
          "timestep 1e-4", "thermo_style custom step c_pc[1]", "run 0 post no"});
  }
};

// at rest with normal surface: each face atom's overlaps sum to its face (d_tribo_ncontact
// 1), its pressure is E (d - g) / d, the contact area is the box's, no normal fell back, and
// the lateral forces cancel to round-off; newton on and off, on 1 and 2 ranks; the same with
// normal cells (every pair's gap exceeds its lateral offsets: all act along z)
TEST_F(FlatFaces, AtRestTheFaceLawSeesTheFlatFacesNotTheirLattices)
{
  const double E = 9.0 * 1.662e8 * 8.147e7 / (3.0 * 1.662e8 + 8.147e7);
  for (const char *newton : {"newton on", "newton off", "newton on cells"}) {
    close();
    open();
    const bool cells = std::string(newton) == "newton on cells";
    faces(cells ? "cells" : "surface", 1.0, 0.98, cells ? "newton on" : newton);
    const double p = E * 0.02;
    int faced = 0;
    const double *nc = dvec("tribo_ncontact"), *pc = dvec("tribo_pcontact");
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      if (nc[i] == 0.0) continue;
      faced++;
      EXPECT_NEAR(nc[i], 1.0, 1e-14) << newton << " tag " << lmp->atom->tag[i];
      EXPECT_NEAR(pc[i], p, 1e-12 * p) << newton << " tag " << lmp->atom->tag[i];
    }
    MPI_Allreduce(MPI_IN_PLACE, &faced, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(faced, 32) << newton << ": both faces, 16 atoms each";
    EXPECT_NEAR(pvec(10), 16.0, 1e-13) << newton << ": the contact area";
    EXPECT_EQ(pvec(11), 0.0) << newton << ": no normal fell back";
    const double load = pvec(6);
    EXPECT_NEAR(load, 16.0 * p, 1e-12 * 16.0 * p) << newton;
    for (int k : {4, 5, 7, 8})
      EXPECT_LT(std::fabs(pvec(k)), 1e-13 * load) << newton << ": lateral part " << k;
  }
}

// normal surface through a restart file (with the line of centres these faces, 1.04 a apart
// pair by pair, would not touch at d = a)
TEST_F(FlatFaces, TheFaceLawThroughARestartFile)
{
  faces("surface", 1.0, 0.98, "newton on");
  cmd("write_restart flat_faces.restart");
  close();
  open();
  cmds({"read_restart flat_faces.restart", "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 1 2 tribo/contact 1.0 1.0 tau 5e4", "fix hub all tribo/sph move no",
        "run 0 post no"});
  EXPECT_NEAR(pvec(10), 16.0, 1e-13);
}

// the upper body slides 1.3 a along x at 10 m/s (fix move): with normal surface the normal
// forces carry no friction at any step (to round-off) and the junctions, slipping, carry
// tau times the contact area; with normal centres (d 1.2 a, so that the shifted pairs touch)
// the tilted pairs of the same faces carry a part of it through their normal forces
TEST_F(FlatFaces, SlidingTheNormalForcesCarryNoFrictionOnlyWithTheFaceLaw)
{
  const double tau_area = 5.0e4 * 16.0;
  for (const char *normal : {"surface", "centres"}) {
    close();
    open();
    faces(normal, std::string(normal) == "surface" ? 1.0 : 1.2, 0.98, "newton on");
    cmd("fix slide upper move linear 10 0 0");
    double worst_normal = 0.0, worst_junction = 0.0;
    for (int block = 0; block < 13; block++) {
      cmd("run 10 post no");
      const double load = pvec(6);
      worst_normal = std::max(worst_normal, std::fabs(pvec(4)) / load);
      if (std::string(normal) == "surface")
        worst_junction = std::max(worst_junction, std::fabs(pvec(7) + tau_area) / tau_area);
    }
    if (std::string(normal) == "surface") {
      EXPECT_LT(worst_normal, 1e-13);
      EXPECT_LT(worst_junction, 1e-12) << "the junctions at tau A";
    } else {
      EXPECT_GT(worst_normal, 0.05) << "the lattices' tilt (measured 0.33)";
    }
    if (lmp->comm->me == 0)
      std::printf("[ measured ] normal %s: the normal forces' largest share of the friction "
                  "over the load %.3g\n", normal, worst_normal);
  }
}

TEST_F(PairContact, StiffnessesFromTheMaterial)
{
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f",
        "region b block -5 5 -5 5 -5 5", "create_box 2 b", "create_atoms 1 single 0 0 0",
        "create_atoms 2 single 0 0 0.9", "mass * 1", "comm_modify vel yes",
        "pair_style hybrid/overlay tribo/sph tribo/contact",
        "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 2 2 tribo/sph 2.70 7.6e7 2.6e7",
        "pair_coeff 1 2 tribo/contact 1.0 0.25 tau 1e5",
        "fix hub all tribo/sph", "run 0 post no"});
  int dim;
  auto *pair = lmp->force->pair_match("tribo/contact", 1, 0);
  auto **kn = (double **) pair->extract("kn", dim);
  auto **kt = (double **) pair->extract("kt", dim);
  auto young = [](double k, double g) { return 9.0 * k * g / (3.0 * k + g); };
  const double e1 = young(1.662e8, 8.147e7), e2 = young(7.6e7, 2.6e7);
  EXPECT_NEAR(kn[1][2], 2.0 * e1 * e2 / (e1 + e2) * 0.25, 1e-9 * kn[1][2]);
  EXPECT_NEAR(kt[1][2], 2.0 * 8.147e7 * 2.6e7 / (8.147e7 + 2.6e7) * 0.25, 1e-9 * kt[1][2]);
  EXPECT_EQ(kn[2][1], kn[1][2]);
}

// fix tribo/sph's time-step estimate sees the contact's springs: for two touching iron atoms
// (n = 1 pair each, mass 1) with kn 1e12 the estimate is (0.5/0.15) C / omega, omega =
// sqrt(2 n kmax / m), far below the solid's acoustic limit (about 1.5e-5 us); with the
// material's kn = E A / d (4.8e7 here) the acoustic limit is the smaller and stays; the same
// for the springs of pair tribo/interface
TEST_F(PairContact, TimeStepEstimateSeesTheSprings)
{
  auto estimate = [&](const std::string &pair_style, const std::string &coeff) {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f",
          "region b block -5 5 -5 5 -5 5", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 2 single 0 0 0.9", "mass * 1", "comm_modify vel yes",
          "pair_style hybrid/overlay tribo/sph " + pair_style,
          "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
          "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7", "pair_coeff 1 2 " + coeff,
          "fix hub all tribo/sph", "timestep 1e-8", "run 0 post no"});
    const double dt = lmp->modify->get_fix_by_id("hub")->compute_vector(1);
    close();
    open();
    return dt;
  };
  const double stiff = estimate("tribo/contact", "tribo/contact 1.0 0.25 kn 1e12 kt 1e11 tau 1e5");
  const double expect = (0.5 / 0.15) * 0.15 / std::sqrt(2.0 * 1.0 * 1e12 / 1.0);
  EXPECT_NEAR(stiff, expect, 1e-12 * expect);
  const double soft = estimate("tribo/contact", "tribo/contact 1.0 0.25 tau 1e5");
  const double acoustic = estimate("tribo/contact", "tribo/contact 0.5 0.25 tau 1e5");
  EXPECT_GT(soft, 10.0 * stiff);
  EXPECT_EQ(soft, acoustic) << "apart (d 0.5 < 0.9), the contact cannot limit the step";
  // tribo/interface: its stiffest spring k_z = 1e12 within r0 = 1.0
  const double springs = estimate("tribo/interface", "tribo/interface 1e10 1e11 1e12 1.0");
  EXPECT_NEAR(springs, expect, 1e-12 * expect);
  if (lmp->comm->me == 0)
    std::printf("[ measured ] estimate with kn 1e12: %.6g (expected %.6g), with the material's "
                "kn: %.6g, springs: %.6g\n", stiff, expect, soft, springs);
}

// the mover slides over the held atom: the tangential force follows the tangential
// displacement accumulated by hand from the positions (2-D: the stick displacement lies on
// the tangent of the x-z plane, its length the sum of the steps' tangential parts) up to
// tau A, then stays there; the heat of each step and its partition by hand
TEST_F(PairContact, StickThenSlipAtTauAWithTheHeatByHand)
{
  const double kt = 40.0, tau = 0.5, area = 2.0, f = 0.3, z = 0.9;
  pair_of_atoms(z, 0.1, "1.0 2.0 kn 100 kt 40 tau 0.5 partition 0.3");
  const double xmax = tau * area / kt;
  double s = 0.0, dxl[3] = {-position_of(2, 0), 0.0, -z};
  int slipped = 0;
  for (int n = 0; n < 60; n++) {
    cmd("run 1 pre no post no");
    // dx = x_1 - x_2
    const double dx[3] = {-position_of(2, 0), 0.0, -z};
    const double rsq = dx[0] * dx[0] + dx[2] * dx[2];
    const double du[3] = {dx[0] - dxl[0], 0.0, dx[2] - dxl[2]};
    const double un = (du[0] * dx[0] + du[2] * dx[2]) / rsq;
    const double ut = std::hypot(du[0] - un * dx[0], du[2] - un * dx[2]);
    const double trial = s + ut;
    double heat = 0.0;
    if (trial > xmax) {
      heat = 0.5 * kt * (s + xmax) * (trial - xmax);
      s = xmax;
      slipped++;
    } else
      s = trial;
    for (int a = 0; a < 3; a++) dxl[a] = dx[a];
    // the force on atom 2 without its normal part
    const auto f2 = force_of(2);
    const double fn = (f2[0] * dx[0] + f2[2] * dx[2]) / rsq;
    const double ft = std::hypot(f2[0] - fn * dx[0], f2[2] - fn * dx[2]);
    ASSERT_NEAR(ft, kt * s, 1e-12) << "step " << n;
    // the split of the force on the atom of the higher type (2): along the line of centres
    // (elements 5-7), the junction's rest (8-10), by hand from its force
    for (int a = 0; a < 3; a++) {
      ASSERT_NEAR(pvec(4 + a), fn * dx[a], 1e-12) << "step " << n << " normal " << a;
      ASSERT_NEAR(pvec(7 + a), f2[a] - fn * dx[a], 1e-12) << "step " << n << " junction " << a;
    }
    ASSERT_NEAR(std::hypot(pvec(7), pvec(9)), kt * s, 1e-12);
    ASSERT_NEAR(pvec(0) * 0.01, heat, 1e-14) << "step " << n;
    // type 1 gets f of it, type 2 the rest
    ASSERT_NEAR(atom_value("tribo_qslip", 1), f * pvec(0), 1e-14);
    ASSERT_NEAR(atom_value("tribo_qslip", 2), (1.0 - f) * pvec(0), 1e-14);
  }
  EXPECT_GT(slipped, 20) << "the pair reached tau A";
  EXPECT_NEAR(kt * s, tau * area, 1e-12);
  EXPECT_EQ(pvec(3), 1.0) << "one pair at the strength";
}

// a row of slider atoms in the hollows of a substrate, moved by fix move along x and y so
// that contacts stick, slip, open and close
class ContactHistory : public PairContact {
 protected:
  std::string law = "kn 100 kt 40 tau 0.3";    // the pair_coeff's keywords
  // neigh: the neighbour settings; before: commands before the box (newton, processors)
  void scene(const std::vector<std::string> &neigh, const std::vector<std::string> &before = {})
  {
    cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary p p f"});
    cmds(before);
    cmds({"lattice sc 1.0", "region box block 0 4 0 4 -0.5 3", "create_box 2 box",
          "region sub block INF INF INF INF -0.1 0.1", "create_atoms 1 region sub",
          "region sl block INF INF INF INF 0.9 1.1", "create_atoms 2 region sl", "mass * 1.0",
          "group slider type 2", "displace_atoms slider move 0.5 0.5 -0.25 units box",
          "pair_style hybrid tribo/contact", "pair_coeff 1 2 tribo/contact 1.2 1.0 " + law,
          "pair_coeff 1 1 none", "pair_coeff 2 2 none"});
    cmds(neigh);
    cmds({"fix m slider move wiggle 1.2 0.3 0.05 2.0", "timestep 0.01",
          "compute p all pair tribo/contact", "thermo_style custom step pe c_p[2]"});
  }
  std::map<int, std::vector<double>> forces()
  {
    std::map<int, std::vector<double>> out;
    const int n = (int) lmp->atom->natoms;
    for (int t = 1; t <= n; t++) out[t] = force_of(t);
    return out;
  }
  // the contact pressure of every atom (a 1-vector per tag, to compare as the forces)
  std::map<int, std::vector<double>> pressures()
  {
    std::map<int, std::vector<double>> out;
    const int n = (int) lmp->atom->natoms;
    for (int t = 1; t <= n; t++) out[t] = {atom_value("tribo_pcontact", t)};
    return out;
  }
  static double worst(const std::map<int, std::vector<double>> &a,
                      const std::map<int, std::vector<double>> &b)
  {
    double w = 0.0;
    for (const auto &kv : a)
      for (size_t c = 0; c < kv.second.size(); c++)
        w = std::max(w, std::fabs(kv.second[c] - b.at(kv.first)[c]));
    return w;
  }
  static double largest(const std::map<int, std::vector<double>> &a)
  {
    double w = 0.0;
    for (const auto &kv : a)
      for (double v : kv.second) w = std::max(w, std::fabs(v));
    return w;
  }
  // the slider's forces and pressures on 1 or 2 ranks, newton on and off, against one rank's
  // (and those pressures by hand where by_hand) after steps; returns one rank's forces
  std::map<int, std::vector<double>> one_rank_against_this(bool by_hand, int steps = 300)
  {
  // the reference: each rank alone, in an instance of its own
  std::map<int, std::vector<double>> ref, pref;
  close();
  {
    std::vector<std::string> args = {"ref", "-log", "none", "-nocite", "-screen", "none"};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    lmp = new LAMMPS_NS::LAMMPS((int) argv.size(), argv.data(), MPI_COMM_SELF);
    cmd("plugin load " + plugin_file());
    scene({"neigh_modify every 1 delay 0 check yes"});
    cmd("run " + std::to_string(steps) + " post no");
    int flag, cols;
    const int ip = lmp->atom->find_custom("tribo_pcontact", flag, cols);
    for (int t = 1; t <= (int) lmp->atom->natoms; t++) {
      const int i = lmp->atom->map(t);
      ref[t] = {lmp->atom->f[i][0], lmp->atom->f[i][1], lmp->atom->f[i][2]};
      pref[t] = {lmp->atom->dvector[ip][i]};
    }
    // the pressures by hand: kn (d - r) / A over the pairs within d (d 1.2, kn 100, A 1)
    double **x = lmp->atom->x;
    const int n = by_hand ? lmp->atom->nlocal : 0;
    double loaded = 0.0;
    for (int i = 0; i < n; i++) {
      double p = 0.0;
      for (int j = 0; j < n; j++) {
        if (lmp->atom->type[i] == lmp->atom->type[j]) continue;
        double dx[3];
        for (int a = 0; a < 3; a++) dx[a] = x[i][a] - x[j][a];
        lmp->domain->minimum_image(dx);
        const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
        if (r < 1.2) p += 100.0 * (1.2 - r);
      }
      EXPECT_NEAR(lmp->atom->dvector[ip][i], p, 1e-12 * (1.0 + p)) << "tag " << lmp->atom->tag[i];
      loaded = std::max(loaded, p);
    }
    if (by_hand) EXPECT_GT(loaded, 1.0) << "some atoms touch";
    delete lmp;
    lmp = nullptr;
  }
  open();
  for (const char *newton : {"newton on", "newton off"}) {
    close();
    open();
    std::vector<std::string> before = {newton};
    if (nprocs() == 2) before.emplace_back("processors 2 1 1");
    scene({"neigh_modify every 1 delay 0 check yes"}, before);
    cmd("run " + std::to_string(steps) + " post no");
    const auto got = forces();
    EXPECT_LT(worst(got, ref), 1e-12 * largest(ref)) << newton << " " << law;
    const auto pgot = pressures();
    EXPECT_LT(worst(pgot, pref), 1e-12 * largest(pref)) << newton;
  }    return ref;
  }
};

TEST_F(ContactHistory, SurvivesNeighbourRebuilds)
{
  scene({"neigh_modify every 1 delay 0 check no"});
  cmd("run 300 post no");
  const auto rebuilt = forces();
  const double heat = pvec(1);
  close();
  open();
  scene({"neighbor 3.0 bin", "neigh_modify every 100000 delay 0 check no"});
  cmd("run 300 post no");
  const auto kept = forces();
  EXPECT_GT(heat, 0.0) << "the contacts slipped";
  EXPECT_GT(largest(kept), 1.0);
  EXPECT_LT(worst(rebuilt, kept), 1e-13 * largest(kept));
  EXPECT_NEAR(pvec(1), heat, 1e-12 * heat);
}

// the same with a restart file written between runs that long after the last rebuild of the
// neighbour list (a skin that lasts the whole run) that atoms have crossed the periodic
// boundary since: fix neigh/history's own write_restart copies the history from that list
// after write_restart has wrapped the atoms and built their ghosts anew, so that pairs took
// other pairs' history (before FixNeighHistoryTribo the resumed run's slip heat was off by
// 4e-4 on 1 rank and 9e-4 on 2); with a rebuild at every step, too
TEST_F(ContactHistory, SurvivesARestartWrittenLongAfterARebuild)
{
  for (const std::string every : {"100000", "1"}) {
    // the slider moves 1.2 along x in 300 steps, within the skin, and crosses the boundary
    const std::vector<std::string> neigh = {"neighbor 1.6 bin",
                                            "neigh_modify every " + every + " delay 0 check no"};
    const std::string drive = "fix m slider move linear 0.4 0.0 0.0";
    scene(neigh);
    cmds({"unfix m", drive, "run 300 post no"});
    const auto straight = forces();
    const double heat = pvec(1);
    close();
    open();
    scene(neigh);
    cmds({"unfix m", drive, "run 150 post no", "write_restart contact_history.restart"});
    close();
    open();
    cmds({"read_restart contact_history.restart", "group slider type 2",
          "pair_coeff 1 2 tribo/contact 1.2 1.0 kn 100 kt 40 tau 0.3", "pair_coeff 1 1 none",
          "pair_coeff 2 2 none"});
    cmds(neigh);
    cmds({drive, "compute p all pair tribo/contact", "run 150 post no"});
    // the history fix is the plugin's FixNeighHistoryTribo (fix NEIGH_HISTORY/TRIBO,
    // src/TRIBO-SPH/fix_neigh_history_tribo.cpp), not LAMMPS's own class, under fix
    // neigh/history's style name
    auto *history = lmp->modify->get_fix_by_id("TRIBO_CONTACT_HISTORY");
    ASSERT_NE(dynamic_cast<LAMMPS_NS::FixNeighHistory *>(history), nullptr);
    EXPECT_TRUE(typeid(*history) != typeid(LAMMPS_NS::FixNeighHistory));
    EXPECT_STREQ(history->style, "NEIGH_HISTORY");
    EXPECT_GT(heat, 0.0) << "the contacts slipped";
    EXPECT_LT(worst(straight, forces()), 1e-13 * largest(straight)) << "every " << every;
    EXPECT_NEAR(pvec(1), heat, 1e-12 * heat) << "every " << every;
    close();
    open();
  }
}

TEST_F(ContactHistory, SurvivesARestartBitForBit)
{
  scene({"neigh_modify every 1 delay 0 check yes"});
  cmd("run 150 post no");
  cmd("write_restart contact_history.restart");
  cmd("run 150 post no");
  const auto straight = forces();
  const double heat = pvec(1);
  close();
  open();
  // (pair_style hybrid keeps its sub-styles' coefficients, not which type pairs use them)
  cmds({"read_restart contact_history.restart", "group slider type 2",
        "pair_coeff 1 2 tribo/contact 1.2 1.0 kn 100 kt 40 tau 0.3", "pair_coeff 1 1 none",
        "pair_coeff 2 2 none",
        "fix m slider move wiggle 1.2 0.3 0.05 2.0", "compute p all pair tribo/contact",
        "run 150 post no"});
  const auto resumed = forces();
  if (nprocs() == 1) {
    EXPECT_EQ(worst(straight, resumed), 0.0);
    EXPECT_EQ(pvec(1), heat);
  } else {
    EXPECT_LT(worst(straight, resumed), 1e-13 * largest(straight));
    EXPECT_NEAR(pvec(1), heat, 1e-12 * heat);
  }
}

// on 2 ranks the slider crosses the boundary between them (its atoms migrate, and their
// history with them): the forces are those of one rank; newton off alike.  So are the
// contact pressures (their ghosts' parts come back by the reverse communication), and each
// is the sum of the normal loads of the atom's touching pairs by hand over A = 1
TEST_F(ContactHistory, MigrationAndNewtonOffAsOneRank)
{
  one_rank_against_this(true);
}

// with adhesive junctions (S 20: they hold up to 0.2 beyond d) the same; they change the
// forces (against the scene without adhesion; at step 210, where stretched junctions hold:
// the wiggle's period is 200 steps, and at 300 the forces of both coincide)
TEST_F(ContactHistory, AdhesiveJunctionsMigrateAsOnOneRank)
{
  law += " adhesion 20";
  const auto sticky = one_rank_against_this(false, 210);
  close();
  open();
  law = "kn 100 kt 40 tau 0.3";
  scene({"neigh_modify every 1 delay 0 check yes"});
  cmd("run 210 post no");
  EXPECT_GT(worst(forces(), sticky), 1.0) << "a held junction's tension (measured 2.0)";
}

// free slider atoms (fix nve) pressed onto a held substrate and sliding over it in all
// directions: kinetic + potential (contact and load) + slip heat is conserved, and its drift
// falls faster than dt (the slip heat of opening contacts by the trapezoidal rule; with the
// stored energy alone the drift was 10 times larger and fell as dt).  With a skin of 1.6
// and a box of 3 the list's range d + skin = 2.8 holds a touching partner (0.5 away along x)
// and its image (2.5 away): fix neigh/history gives both the partner's history; the same
// conservation
class ContactEnergy : public PairContact {
 protected:
  // the slider in the hollows, 0.008 inside the contact distance; skin the neighbor skin
  double drift(double dt, double skin, int ncell, double &heat,
               const std::string &law = "kn 100 kt 40 tau 0.3",
               const std::string &style = "tribo/contact", const std::string &d = "1.2",
               const std::string &sink = "-0.04")
  {
    cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "lattice sc 1.0", "region box block 0 " + std::to_string(ncell) + " 0 4 -0.5 8",
          "create_box 2 box",
          "region sub block INF INF INF INF -0.1 0.1", "create_atoms 1 region sub",
          "region sl block INF INF INF INF 0.9 1.1", "create_atoms 2 region sl", "mass * 1.0",
          "group slider type 2", "neighbor " + std::to_string(skin) + " bin",
          "displace_atoms slider move 0.5 0.5 " + sink + " units box",
          "pair_style hybrid " + style,
          "pair_coeff 1 2 tribo/contact " + d + " 1.0 " + law, "pair_coeff 1 1 none",
          "pair_coeff 2 2 none", "velocity slider create 1.0 4928 dist gaussian mom no rot no",
          "velocity slider set 2.0 0.5 0.0 sum yes", "velocity slider set NULL NULL 0.0",
          "fix nve slider nve", "fix add slider addforce 0 0 -2.0", "fix_modify add energy yes",
          "timestep " + std::to_string(dt), "compute p all pair tribo/contact",
          "compute ke all ke", "variable etot equal c_ke+pe+c_p[2]",
          "thermo_style custom step c_ke pe c_p[2]", "thermo_modify norm no", "run 0 post no"});
    // the mean deviation at the ends of 40 blocks (the end alone scatters: the slide is
    // chaotic)
    const double e0 = eval("v_etot");
    double mean = 0.0;
    for (int b = 0; b < 40; b++) {
      cmd("run " + std::to_string((int) std::lround(0.1 / dt)) + " post no");
      mean += std::fabs(eval("v_etot") - e0) / e0 / 40.0;
    }
    heat = pvec(1) / e0;
    return mean;
  }
};

TEST_F(ContactEnergy, ConservedToSecondOrderInDt)
{
  for (const auto &[skin, ncell] : {std::pair<double, int>{0.3, 4}, {1.6, 3}}) {
    double heat, heat2;
    const double coarse = drift(0.004, skin, ncell, heat);
    close();
    open();
    const double fine = drift(0.001, skin, ncell, heat2);
    close();
    open();
    EXPECT_GT(heat2, 0.05) << "skin " << skin << ": the contacts slipped";
    EXPECT_LT(fine, 2e-5) << "skin " << skin;
    // 16 for dt^2, 4 for dt (a chaotic slide leaves a floor near 5e-6)
    EXPECT_GT(coarse, 4.0 * fine) << "skin " << skin << ": convergence in dt";
  }
}

// the same with adhesive junctions (S 10: they hold up to 0.1 beyond d and break as the
// slider moves on): the tension they give up when they break is booked as heat, and the
// account closes to second order (measured: 1.9e-4, 4.8e-5, 1.2e-5 at dt 0.002, 0.001,
// 0.0005, then a chaotic floor near 1.4e-5; at dt 0.004 it is not yet asymptotic).  Without
// that heat (adhesion_release returning 0, tried once by hand) the drift is 0.116 at every dt
TEST_F(ContactEnergy, ConservedToSecondOrderInDtWithAdhesion)
{
  double heat, heat2;
  const std::string law = "kn 100 kt 40 tau 0.3 adhesion 10";
  const double coarse = drift(0.002, 0.3, 4, heat, law);
  close();
  open();
  const double fine = drift(0.0005, 0.3, 4, heat2, law);
  EXPECT_GT(heat2, 0.2) << "the contacts slipped and broke (0.096 without adhesion)";
  EXPECT_LT(fine, 3e-5);
  // 16 for dt^2, 4 for dt
  EXPECT_GT(coarse, 8.0 * fine) << "convergence in dt";
  if (lmp->comm->me == 0)
    std::printf("[ measured ] drift with adhesion: %.3g (dt 0.002), %.3g (dt 0.0005); heat "
                "%.3g\n", coarse, fine, heat2);
}

// the face law on the lattice cells (normal cells: a function of dx alone) on the same
// slide, the faces out of register 0.99 apart for d = 1: its energy is conserved and the drift
// falls with dt (measured below; its force jumps where a pair's cell faces change and where
// dx_u crosses 0, so that second order is not expected)
TEST_F(ContactEnergy, ConservedWithTheFaceLawOnCells)
{
  double heat, heat2;
  const double coarse = drift(0.004, 0.3, 4, heat, "kn 100 kt 40 tau 0.3",
                              "tribo/contact normal cells", "1.0", "-0.01");
  close();
  open();
  const double fine = drift(0.001, 0.3, 4, heat2, "kn 100 kt 40 tau 0.3",
                            "tribo/contact normal cells", "1.0", "-0.01");
  EXPECT_GT(heat2, 0.05) << "the contacts slipped";
  EXPECT_LT(fine, 2e-4);
  EXPECT_GT(coarse, 3.0 * fine) << "convergence in dt";
  if (lmp->comm->me == 0)
    std::printf("[ measured ] drift with normal cells: %.3g (dt 0.004), %.3g (dt 0.001); heat "
                "%.3g\n", coarse, fine, heat2);
}

class ContactBadInput : public PairContact {
 protected:
  void box()
  {
    cmds({"units lj", "atom_style atomic", "atom_modify map array", "region b block 0 4 0 4 0 4",
          "create_box 2 b", "create_atoms 1 single 1 1 1", "create_atoms 2 single 1 1 1.9",
          "mass * 1"});
  }
};

TEST_F(ContactBadInput, Coefficients)
{
  box();
  cmd("pair_style tribo/contact");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 0 1.0"), "contact distance d must be > 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 0"), "area A of a particle pair must be > 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 -1"), "area A of a particle pair must be > 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0"), "takes 'I J d A");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 kn -3"), "kn must be > 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau 0"), "tau must be > 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau 1 partition 1.5"), "partition f");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 1 1.0 1.0 tau 1 partition 0.3"),
                   "needs two different types");
  // the interface's strength has no default
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 kn 1 kt 1"),
                   "1 2 needs the junction's shear strength");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau yield factor 0"),
                   "factor m .* must be in \\(0, 1\\]");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau yield factor 1.5"), "factor m");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau 3 factor 0.5"),
                   "with 'tau 3' give the strength");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau 1 adhesion -1"),
                   "adhesion S .* must be >= 0");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 tau 1 adhesion"),
                   "Illegal pair_coeff tribo/contact adhesion");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 kn"), "Illegal pair_coeff tribo/contact kn");
  EXPECT_LMP_ERROR(cmd("pair_coeff 1 2 1.0 1.0 stiff 3"), "Unknown pair coeff tribo/contact");
  EXPECT_LMP_ERROR(cmd("pair_style tribo/contact conduction"), "Illegal pair_style");
  EXPECT_LMP_ERROR(cmd("pair_style tribo/contact heat yes"), "Unknown pair style tribo/contact");
}

TEST_F(ContactBadInput, MissingPartners)
{
  box();
  // the stiffnesses from the material need pair tribo/sph and the hub
  cmds({"pair_style tribo/contact", "pair_coeff * * 1.0 1.0 tau 1"});
  EXPECT_LMP_ERROR(cmd("run 0"), "kn and kt from the material need pair style tribo/sph");
  // tau from the yield stress needs a plastic type
  cmds({"comm_modify vel yes", "pair_style hybrid/overlay tribo/sph tribo/contact",
        "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 1 2 tribo/contact 1.0 1.0 tau yield",
        "fix hub all tribo/sph"});
  EXPECT_LMP_ERROR(cmd("run 0"), "tau yield is the shear yield stress of a plastic type");
  cmd("pair_style tribo/contact conduction yes");
  cmd("pair_coeff * * 1.0 1.0 kn 1 kt 1 tau 1");
  cmd("unfix hub");
  EXPECT_LMP_ERROR(cmd("run 0"), "conduction kernel needs pair style tribo/sph");
  EXPECT_LMP_ERROR(cmd("pair_style hybrid/overlay tribo/contact tribo/contact"),
                   "may be defined once per simulation");
}

TEST_F(ContactBadInput, NormalSurface)
{
  box();
  EXPECT_LMP_ERROR(cmd("pair_style tribo/contact normal faces"),
                   "normal must be 'centres' .* or 'surface'");
  EXPECT_LMP_ERROR(cmd("pair_style tribo/contact normal"), "Illegal pair_style");
  // the normals come from pair tribo/sph through the hub
  cmds({"pair_style tribo/contact normal surface", "pair_coeff * * 1.0 1.0 kn 1 kt 1 tau 1"});
  EXPECT_LMP_ERROR(cmd("run 0"), "normal surface reads the bodies' surface normals, which need "
                                 "pair style tribo/sph and fix tribo/sph");
  cmd("fix hub all tribo/sph state no");
  EXPECT_LMP_ERROR(cmd("run 0"), "normal surface reads the bodies' surface normals, which pair "
                                 "style tribo/sph computes");
  cmds({"comm_modify vel yes", "pair_style hybrid/overlay tribo/sph tribo/contact normal surface",
        "pair_coeff 1 1 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 2 2 tribo/sph 7.87 1.662e8 8.147e7",
        "pair_coeff 1 2 tribo/contact 1.0 1.0 tau 1e3 adhesion 10"});
  EXPECT_LMP_ERROR(cmd("run 0"), "adhesion is not implemented for normal surface");
  // its force depends on the normals: no single() (compute pair/local, group/group)
  EXPECT_EQ(lmp->force->pair_match("tribo/contact", 1, 0)->single_enable, 0);
  cmd("pair_style tribo/contact normal centres");
  EXPECT_EQ(lmp->force->pair_match("tribo/contact", 1, 0)->single_enable, 1);
}

TEST_F(ContactBadInput, BoxBelowTwiceTheContactDistance)
{
  box();
  cmds({"pair_style tribo/contact", "pair_coeff * * 2.5 1.0 kn 1 kt 1 tau 1"});
  EXPECT_LMP_ERROR(cmd("run 0"), "periodic box length 4 along x must exceed 2 d");
}

TEST_F(ContactBadInput, HistoryFixDeleted)
{
  box();
  cmds({"pair_style tribo/contact", "pair_coeff * * 1.0 1.0 kn 1 kt 1 tau 1", "run 0 post no",
        "unfix TRIBO_CONTACT_HISTORY"});
  EXPECT_LMP_ERROR(cmd("run 0"), "its history fix TRIBO_CONTACT_HISTORY was deleted");
}

// the history fix defined by hand has no pair: an error, not a crash
TEST_F(ContactBadInput, HistoryFixByHand)
{
  box();
  cmds({"pair_style tribo/contact", "pair_coeff * * 1.0 1.0 kn 1 kt 1 tau 1",
        "fix own all NEIGH_HISTORY/TRIBO 7"});
  EXPECT_LMP_ERROR(cmd("run 0"), "Fix own NEIGH_HISTORY/TRIBO is the history of pair style "
                                 "tribo/contact");
}

}    // namespace
