// fix tribo/halfspace: the surface stiffness of an elastic half-space on a grid of atoms.
// Physics, against closed forms that do not come from the fix's own Fourier formulas: the
// static response to a point load (minimize) against Boussinesq's and Cerruti's real-space
// solution (Johnson 1985, eqs. 3.19 and 3.86), and the normal compliance of a sinusoidal
// pressure, 2 (1 - nu^2) / (E q), with the tangential forces relaxed.  Bookkeeping: a
// prescribed mode's forces and energy (K applied through the FFTs and back), the energy of
// the forces conserved in dynamics, and the damping's work closing the budget.  Restart,
// ranks and bad input.

#include "tribo_test.h"

#include "domain.h"
#include "fix.h"
#include "modify.h"
#include "tribo_sph_halfspace.h"
#include "update.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

using namespace TriboTest;
using LAMMPS_NS::TriboSPH::halfspace_stiffness;

namespace {

using cplx = std::complex<double>;

// K as a complex 3 x 3 matrix
void stiffness_matrix(double G, double nu, double qx, double qy, cplx K[3][3])
{
  const auto k = halfspace_stiffness(G, nu, qx, qy);
  const cplx I(0.0, 1.0);
  K[0][0] = k.xx;
  K[1][1] = k.yy;
  K[0][1] = K[1][0] = k.xy;
  K[2][2] = k.zz;
  K[0][2] = I * k.xz;
  K[1][2] = I * k.yz;
  K[2][0] = -I * k.xz;
  K[2][1] = -I * k.yz;
}

// K inverts the Boussinesq-Cerruti compliance (written here from Johnson's real-space
// solution: the Fourier transforms of 1/r, x_a x_b / r^3 and x_a / r^2, with the solid below
// z = 0, so that z points out of it)
TEST(HalfSpace, StiffnessInvertsTheBoussinesqCerrutiCompliance)
{
  const cplx I(0.0, 1.0);
  for (const double nu : {0.0, 0.29, 0.45, -0.3})
    for (const auto &q : std::vector<std::array<double, 2>>{{1.0, 0.0}, {0.3, -2.0}, {-5.0, 4.0}}) {
      const double G = 2.7, qn = std::hypot(q[0], q[1]);
      cplx M[3][3];
      for (int a = 0; a < 2; a++) {
        for (int b = 0; b < 2; b++) M[a][b] = ((a == b) - nu * q[a] * q[b] / (qn * qn)) / (G * qn);
        M[a][2] = -I * (1.0 - 2.0 * nu) * q[a] / (2.0 * G * qn * qn);
        M[2][a] = -M[a][2];
      }
      M[2][2] = (1.0 - nu) / (G * qn);
      cplx K[3][3];
      stiffness_matrix(G, nu, q[0], q[1], K);
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
          cplx s = 0.0;
          for (int c = 0; c < 3; c++) s += K[a][c] * M[c][b];
          EXPECT_NEAR(std::abs(s - cplx(a == b)), 0.0, 1e-13) << nu << " " << a << b;
        }
      // its eigenvalues, G q (in-plane shear), 2 G q / (3 - 4 nu) and 2 G q: the largest
      // sets the time step
      Eigen::Matrix3cd Km;
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) Km(a, b) = K[a][b];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3cd> eig(Km);
      std::vector<double> expect = {G * qn, 2.0 * G * qn / (3.0 - 4.0 * nu), 2.0 * G * qn};
      std::sort(expect.begin(), expect.end());
      for (int e = 0; e < 3; e++) EXPECT_NEAR(eig.eigenvalues()(e), expect[e], 1e-12 * G * qn);
    }
}

// the traction of one mode through halfspace_traction equals K u as complex matrices
TEST(HalfSpace, TractionIsTheMatrixProduct)
{
  cplx K[3][3];
  stiffness_matrix(1.3, 0.31, 0.7, -1.9, K);
  const cplx u[3] = {{0.3, -1.1}, {2.0, 0.4}, {-0.7, 0.9}};
  double ur[3][2], t[3][2];
  for (int k = 0; k < 3; k++) {
    ur[k][0] = u[k].real();
    ur[k][1] = u[k].imag();
  }
  LAMMPS_NS::TriboSPH::halfspace_traction(halfspace_stiffness(1.3, 0.31, 0.7, -1.9), ur, t);
  for (int a = 0; a < 3; a++) {
    cplx s = 0.0;
    for (int b = 0; b < 3; b++) s += K[a][b] * u[b];
    EXPECT_NEAR(t[a][0], s.real(), 1e-14);
    EXPECT_NEAR(t[a][1], s.imag(), 1e-14);
  }
}

// the heat column's solver against the continuum: a semi-infinite body whose surface is held
// at 1 from t = 0 draws the flux kappa / sqrt(pi alpha t) (Carslaw and Jaeger 1959, sec. 2.5),
// and a surface mode cos(q x) held at 1 settles to the flux kappa q (T = exp(-q z) cos(q x)).
// On a fine column (top 0, first volume 0.01, growth 1.05) both within 0.5 %; on the fix's
// column (half a spacing a beneath the surface node, a first volume of a/4, growth 1.25) the
// transient at sqrt(alpha t) = 10 a and the steady mode at q a = 0.2 are compared with the
// closed forms for a half-space whose surface lies a/2 below the node (the node's own cell
// above it: a surface resistance a/(2 kappa)), within 1 % (measured -0.31 % and -0.42 %)
namespace heatcol {
using LAMMPS_NS::TriboSPH::heat_column;
using LAMMPS_NS::TriboSPH::heat_column_step;

double transient_flux(const LAMMPS_NS::TriboSPH::HeatColumn &c, double dt, double tend)
{
  std::vector<double> t(2 * c.width.size(), 0.0), scratch(c.width.size());
  const double surf[2] = {1.0, 0.0};
  double flux[2] = {0.0, 0.0};
  for (double time = 0.0; time < tend - 0.5 * dt; time += dt)
    heat_column_step(c, 0.0, dt, surf, reinterpret_cast<double(*)[2]>(t.data()), scratch.data(), flux);
  return flux[0];
}

double steady_flux(const LAMMPS_NS::TriboSPH::HeatColumn &c, double q, double dt, int steps)
{
  std::vector<double> t(2 * c.width.size(), 0.0), scratch(c.width.size());
  const double surf[2] = {0.6, 0.8};
  double flux[2] = {0.0, 0.0};
  for (int n = 0; n < steps; n++)
    heat_column_step(c, q * q, dt, surf, reinterpret_cast<double(*)[2]>(t.data()), scratch.data(), flux);
  // a complex surface value: the flux is proportional, with the same phase
  EXPECT_NEAR(flux[1] / flux[0], 0.8 / 0.6, 1e-12);
  return std::hypot(flux[0], flux[1]);
}
}    // namespace heatcol

TEST(HalfSpaceHeat, FineColumnMatchesTheSemiInfiniteBody)
{
  const double k = 2.0, cap = 3.0, alpha = k / cap;
  const auto c = heatcol::heat_column(k, cap, 0.0, 0.01, 1.05, 220);
  for (const double tend : {0.25, 1.0}) {
    const double f = heatcol::transient_flux(c, 1e-4, tend);
    EXPECT_NEAR(f / (k / sqrt(M_PI * alpha * tend)), 1.0, 5e-3) << "t " << tend;
  }
  const double q = 0.7;
  EXPECT_NEAR(heatcol::steady_flux(c, q, 0.05, 4000) / (k * q), 1.0, 5e-3);
}

TEST(HalfSpaceHeat, TheFixsColumnMatchesItWithinOnePerCent)
{
  const double k = 2.0, cap = 3.0, alpha = k / cap, a = 1.0;
  const auto c = heatcol::heat_column(k, cap, 0.5 * a, 0.25 * a, 1.25, 48);
  // the transient: the link a/2 is a surface resistance R = a/(2k), h = 1/(k R): the flux
  // k h exp(h^2 alpha t) erfc(h sqrt(alpha t)) (Carslaw and Jaeger, sec. 2.7), at
  // sqrt(alpha t) = 10 a 0.9988 of the held surface's
  const double tend = 100.0 * a * a / alpha, h = 2.0 / a, x = h * sqrt(alpha * tend);
  const double expect = k * h * exp(x * x) * std::erfc(x);
  const double f = heatcol::transient_flux(c, 0.01 * a * a / alpha, tend);
  EXPECT_NEAR(f / expect, 1.0, 0.01);
  // the steady mode: kappa q / (1 + q a / 2)
  const double q = 0.2 / a;
  EXPECT_NEAR(heatcol::steady_flux(c, q, 0.5 * a * a / alpha, 4000) / (k * q / (1.0 + 0.5 * q * a)),
              1.0, 0.01);
}

class TriboHalfspace : public LammpsTest {
 protected:
  int n = 0;
  // a single layer of n x n atoms, spacing 1, at z = 0, in a box periodic in x and y
  void grid(int nside, const std::string &fix = "fix hs all tribo/halfspace {n} {n} 2.6 0.3")
  {
    n = nside;
    cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "lattice sc 1.0", fmt::format("region box block 0 {} 0 {} -2 2", n, n),
          "create_box 1 box", fmt::format("region layer block 0 {} 0 {} -0.1 0.1", n, n),
          "create_atoms 1 region layer", "mass 1 1.0", "pair_style zero 1.0", "pair_coeff * *",
          "timestep 0.01", "thermo 0"});
    std::string f = fix;
    for (size_t p; (p = f.find("{n}")) != std::string::npos;) f.replace(p, 3, std::to_string(n));
    cmd(f);
    cmd("fix_modify hs energy yes");
  }
  LAMMPS_NS::Fix *fix(const std::string &id) { return lmp->modify->get_fix_by_id(id); }
  // displacement component k of the atom whose lattice site is (i, j), periodic indices
  double disp(int i, int j, int k)
  {
    i = ((i % n) + n) % n;
    j = ((j % n) + n) % n;
    const double site[3] = {(double) i, (double) j, 0.0};
    return sum_atoms([&](int a) {
      const auto *x = lmp->atom->x[a];
      double d[3];
      for (int c = 0; c < 3; c++) d[c] = x[c] - site[c];
      for (int c = 0; c < 2; c++) d[c] -= n * std::round(d[c] / n);
      return (std::fabs(d[0]) < 0.5 && std::fabs(d[1]) < 0.5) ? d[k] : 0.0;
    });
  }
};

// a point-like load P into the surface (a Gaussian of width s = 1.5 spacings: a single
// loaded atom excites the modes up to the grid's Nyquist, whose band-limited response
// alternates by +-50 % between odd and even sites along the axis), against Boussinesq's and
// Cerruti's point-load solution (Johnson 1985, eqs. 3.21): the surface moves towards the
// load, u_x = -(1 - 2 nu) P / (4 pi G r) (harmonic: the Gaussian's spread leaves it as it is;
// the images of the load along x on the periodic grid multiply it by (pi r/L) cot(pi r/L)),
// and u_z(r) - u_z(r') = (1 - nu) P / (2 pi G) (f(r) - f(r')), f = 1/r convolved with the
// Gaussian, 1/r + s^2 / (2 r^3) + 9 s^4 / (8 r^5).  P is of order G a^2: the minimiser
// stops on energy changes below 1e-8; the model is linear, and the atoms' positions enter
// only through their anchors.  A sign error or a wrong factor of the coupling is 100 % or
// tens of per cent off
TEST_F(TriboHalfspace, PointLoadMatchesBoussinesqAndCerruti)
{
  const double E = 2.6, nu = 0.3, G = E / (2.0 * (1.0 + nu)), P = 1.0, s = 1.5, L = 128.0;
  grid(128);
  // the load's weights at the lattice sites (round(): constant forces, so that the
  // minimiser sees a potential), normalised by their sum over the grid
  cmds({"variable w atom exp(-((round(x)-64)^2+(round(y)-64)^2)/(2*1.5^2))",
        "compute wsum all reduce sum v_w", "run 0 post no",
        "variable wtot equal $(c_wsum:%.17g)", "variable fz atom -1.0*v_w/v_wtot",
        "variable ez atom -v_fz*z", "fix load all addforce 0 0 v_fz energy v_ez",
        "fix_modify load energy yes", "min_style cg", "minimize 0 1e-10 5000 10000"});
  const int i0 = 64, j0 = 64;
  auto f = [&](double r) { return 1.0 / r + 0.5 * s * s / pow(r, 3) + 9.0 * pow(s, 4) / (8.0 * pow(r, 5)); };
  const int rref = 24;
  const double uz_ref = disp(i0 + rref, j0, 2);
  for (const int r : {6, 8, 10}) {
    const double images = M_PI * r / L / tan(M_PI * r / L);
    const double expect_x = -(1.0 - 2.0 * nu) * P / (4.0 * M_PI * G * r) * images;
    const double ux = disp(i0 + r, j0, 0);
    EXPECT_NEAR(ux / expect_x, 1.0, 5e-3) << "r " << r << " ux " << ux;
    // along y the same, by the symmetry of the half-space (not of the grid's storage)
    const double uy = disp(i0, j0 - r, 1);
    EXPECT_NEAR(uy / -expect_x, 1.0, 5e-3) << "r " << r << " uy " << uy;
    const double duz = disp(i0 + r, j0, 2) - uz_ref;
    const double expect_z = -(1.0 - nu) * P / (2.0 * M_PI * G) * (f(r) - f(rref));
    EXPECT_NEAR(duz / expect_z, 1.0, 1.5e-2) << "r " << r << " duz " << duz;
  }
  // statics: the half-space carries the load
  EXPECT_NEAR(fix("hs")->compute_vector(2), P, 1e-6 * P);
}

// bookkeeping: a prescribed mode u = U cos(q.r) gives F = -A_c Re(K U e^{i q.r}) on every atom
// and the energy A (K U^2) / 4 (the FFTs' normalisation, the half spectrum's weights and the
// grid's index order, on a grid that is not square); the mean mode A K_0 U^2 / 2
TEST_F(TriboHalfspace, PrescribedModeGivesItsForcesAndEnergy)
{
  const double E = 2.6, nu = 0.3, G = E / (2.0 * (1.0 + nu)), U = 1.0e-3, depth = 5.0;
  cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary p p f",
        "lattice sc 1.0", "region box block 0 16 0 8 -2 2", "create_box 1 box",
        "region layer block 0 16 0 8 -0.1 0.1", "create_atoms 1 region layer", "mass 1 1.0",
        "pair_style zero 1.0", "pair_coeff * *", "timestep 0.01", "thermo 0",
        "fix hs all tribo/halfspace 16 8 2.6 0.3 depth 5.0", "fix_modify hs energy yes"});
  const double Lx = 16.0, Ly = 8.0, qx = 2.0 * M_PI * 3.0 / Lx, qy = -2.0 * M_PI * 1.0 / Ly;
  const auto k = halfspace_stiffness(G, nu, qx, qy);
  // a normal mode, then a tangential one along x
  for (int c = 0; c < 2; c++) {
    // of the lattice sites, so that the mode is undone exactly afterwards
    const std::string phase = fmt::format("({:.17g}*round(x)+({:.17g})*round(y))", qx, qy);
    const std::string mode = fmt::format("{}*cos{}", U, phase);
    cmds({"variable dx atom " + std::string(c == 1 ? mode : "0"),
          "variable dz atom " + std::string(c == 0 ? mode : "0"),
          "displace_atoms all move v_dx 0 v_dz units box", "run 0 post no"});
    double **fhs = fix("hs")->array_atom;
    double err = 0.0, fmax = 0.0;
    for (int a = 0; a < lmp->atom->nlocal; a++) {
      const double site[2] = {std::round(lmp->atom->x[a][0]), std::round(lmp->atom->x[a][1])};
      const double ph = qx * site[0] + qy * site[1];
      // K times (U e^{i ph}) e_z or e_x, real part
      double expect[3];
      if (c == 0) {
        expect[0] = -(-k.xz * U * sin(ph));
        expect[1] = -(-k.yz * U * sin(ph));
        expect[2] = -(k.zz * U * cos(ph));
      } else {
        expect[0] = -(k.xx * U * cos(ph));
        expect[1] = -(k.xy * U * cos(ph));
        expect[2] = -(k.xz * U * sin(ph));
      }
      for (int d = 0; d < 3; d++) {
        err = std::max(err, std::fabs(fhs[a][d] - expect[d]));
        fmax = std::max(fmax, std::fabs(expect[d]));
      }
    }
    double all[2] = {err, fmax};
    MPI_Allreduce(MPI_IN_PLACE, all, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_LT(all[0], 1e-12 * all[1]) << "mode " << c;
    const double kk = c == 0 ? k.zz : k.xx;
    EXPECT_NEAR(fix("hs")->compute_scalar(), Lx * Ly * kk * U * U / 4.0, 1e-12 * kk * U * U * Lx * Ly)
        << "mode " << c;
    cmds({"variable mdx atom -v_dx", "variable mdz atom -v_dz",
          "displace_atoms all move v_mdx 0 v_mdz units box"});
  }
  // the mean mode: a layer of the given depth in uniaxial strain
  cmds({"displace_atoms all move 0 0 1e-3 units box", "run 0 post no"});
  const double kz0 = 2.0 * G * (1.0 - nu) / (1.0 - 2.0 * nu) / depth;
  EXPECT_NEAR(fix("hs")->compute_vector(2), -kz0 * U * Lx * Ly, 1e-12 * kz0 * U * Lx * Ly);
  EXPECT_NEAR(fix("hs")->compute_scalar(), 0.5 * kz0 * U * U * Lx * Ly, 1e-12 * kz0 * U * U * Lx * Ly);
  EXPECT_NEAR(fix("hs")->compute_vector(5), U, 1e-14);
}

// the energy is the forces' potential: in dynamics (velocity Verlet, dt well inside the
// modes' stability) kinetic plus half-space energy stays constant to O(dt^2)
TEST_F(TriboHalfspace, EnergyOfTheForcesIsConservedInDynamics)
{
  grid(16);
  cmds({"displace_atoms all random 0.01 0.01 0.01 4821 units box", "fix nve all nve",
        "run 0 post no"});
  auto etot = [&]() { return lmp->modify->get_fix_by_id("hs")->compute_scalar() +
                             sum_atoms([&](int a) {
                               const double *v = lmp->atom->v[a];
                               return 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                             }); };
  const double e0 = etot();
  ASSERT_GT(e0, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 20; k++) {
    cmd("run 100 post no");
    worst = std::max(worst, std::fabs(etot() - e0));
  }
  EXPECT_LT(worst, 2e-3 * e0);
  // the energy moved between the modes and the atoms (not a frozen grid)
  EXPECT_GT(sum_atoms([&](int a) { return std::fabs(lmp->atom->v[a][2]); }), 0.0);
}

// damping: the modes relax (E falls) and kinetic + elastic + dissipated work stays constant
TEST_F(TriboHalfspace, DampingWorkClosesTheBudget)
{
  grid(16, "fix hs all tribo/halfspace {n} {n} 2.6 0.3 damp 0.5");
  cmds({"displace_atoms all random 0.01 0.01 0.01 4821 units box", "fix nve all nve",
        "run 0 post no"});
  auto ke = [&]() { return sum_atoms([&](int a) {
                      const double *v = lmp->atom->v[a];
                      return 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                    }); };
  const double e0 = fix("hs")->compute_scalar();
  cmd("run 2000 post no");
  const double e1 = fix("hs")->compute_scalar(), w = fix("hs")->compute_vector(4);
  EXPECT_LT(e1 + ke(), 0.2 * e0);
  EXPECT_GT(w, 0.5 * e0);
  EXPECT_NEAR(e1 + ke() + w, e0, 5e-3 * e0);
}

// a run continued from a restart file is the uninterrupted one: the anchors come back with
// the atoms, the damping's work with the fix
TEST_F(TriboHalfspace, ContinuesAcrossARestart)
{
  const std::string f = "fix hs all tribo/halfspace {n} {n} 2.6 0.3 damp 0.2";
  grid(12, f);
  cmds({"displace_atoms all random 0.01 0.01 0.01 4821 units box", "fix nve all nve",
        "run 300 post no"});
  const double e_mid = fix("hs")->compute_scalar();
  cmds({"write_restart halfspace.restart", "run 300 post no"});
  const double e_ref = fix("hs")->compute_scalar(), w_ref = fix("hs")->compute_vector(4);
  close();
  open();
  std::string g = f;
  g.replace(g.find("{n}"), 3, "12");
  g.replace(g.find("{n}"), 3, "12");
  cmds({"read_restart halfspace.restart", "pair_style zero 1.0", "pair_coeff * *", g,
        "fix_modify hs energy yes", "fix nve all nve", "run 0 post no"});
  EXPECT_NEAR(fix("hs")->compute_scalar(), e_mid, 1e-14 * e_mid);
  cmd("run 300 post no");
  EXPECT_NEAR(fix("hs")->compute_scalar(), e_ref, 1e-12 * e_ref);
  EXPECT_NEAR(fix("hs")->compute_vector(4), w_ref, 1e-12 * w_ref);
  EXPECT_GT(w_ref, 0.0);
  // a half-space of another grid or material would read the file's state as its own
  close();
  open();
  cmds({"read_restart halfspace.restart", "pair_style zero 1.0", "pair_coeff * *"});
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 12 12 2.6 0.25"), "restart file holds a half-space");
  std::remove("halfspace.restart");
}

TEST_F(TriboHalfspace, BadInputStopsWithAClearError)
{
  cmds({"units lj", "atom_style atomic", "boundary p p f", "lattice sc 1.0",
        "region box block 0 8 0 8 -2 2", "create_box 1 box",
        "region layer block 0 8 0 8 -0.1 0.1", "create_atoms 1 region layer", "mass 1 1.0",
        "pair_style zero 1.0", "pair_coeff * *", "timestep 0.01", "thermo 0"});
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6"), "Illegal fix tribo/halfspace");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 0 8 2.6 0.3"), "both counts must be >= 1");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 -1 0.3"), "E must be > 0");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6 0.5"), "nu must lie in");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6 0.3 depth 0"), "depth must be > 0");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6 0.3 damp -1"), "damp must be >= 0");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6 0.3 stiff 1"), "Unknown fix tribo/halfspace keyword 'stiff'");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 8 8 2.6 0.3 depth"), "Illegal fix tribo/halfspace depth");
  // the grid counts must be the group's: cells of 1 x 2 leave every other row off the grid,
  // cells of 0.5 x 1 every other cell empty
  cmd("fix hs all tribo/halfspace 8 4 2.6 0.3");
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "does not lie on the 8 x 4 grid");
  cmd("unfix hs");
  cmd("fix hs all tribo/halfspace 16 8 2.6 0.3");
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "does not fill the 16 x 8 grid");
  cmd("unfix hs");
  // an atom off the grid
  cmds({"group one id 5", "displace_atoms one move 0.3 0 0 units box",
        "fix hs all tribo/halfspace 8 8 2.6 0.3"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "does not lie on the 8 x 8 grid");
  cmds({"unfix hs", "displace_atoms one move -0.3 0 0 units box"});
  // atoms that join the group after the fix have no anchor
  cmds({"group part id <= 60", "fix hs part tribo/halfspace 8 8 2.6 0.3", "group part id > 60"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "joined group part after the fix was defined");
  cmd("unfix hs");
  cmd("change_box all boundary p f f");
  cmd("fix hs all tribo/halfspace 8 8 2.6 0.3");
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "needs a box periodic in x and y");
}

// conduct: a layer heated at its face loses heat into the half-space, and a run continued
// from a restart file is the uninterrupted one (the columns' temperatures come back)
TEST_F(TriboHalfspace, ConductionContinuesAcrossARestart)
{
  auto scene = [&]() {
    cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary p p f",
          "comm_modify vel yes", "lattice sc 0.855", "region box block 0 4 0 4 -0.5 3.5",
          "create_box 1 box", "create_atoms 1 box", "mass 1 $(7.86*0.855^3)",
          "pair_style tribo/sph mechanics no", "pair_coeff 1 1 7.86 1.075e8 5.25e7",
          "fix hub all tribo/sph move no state no", "fix heat all tribo/heat Fe-const.thermal",
          "region face block INF INF INF INF -0.1 0.1 units lattice", "group face region face",
          "region last block INF INF INF INF 2.9 3.1 units lattice", "group last region last",
          "timestep 0.002", "thermo 0"});
  };
  const std::string hs = "fix hs last tribo/halfspace 4 4 2.1e8 0.29 conduct 80.2e3 7.86 450.2 300";
  scene();
  cmds({"set group all temperature 300", "fix src face tribo/source 2e4 $(0.855^2) band 1e6 x",
        hs, "run 200 post no", "write_restart halfspace_heat.restart", "run 200 post no"});
  const double q_ref = fix("hs")->compute_vector(6);
  const double t_ref = sum_atoms([&](int a) { return lmp->atom->temperature[a]; });
  // heat went into the half-space, and less than was put in
  EXPECT_GT(q_ref, 0.0);
  EXPECT_LT(q_ref, fix("src")->compute_vector(1));
  close();
  open();
  cmds({"read_restart halfspace_heat.restart", "pair_style tribo/sph mechanics no",
        "pair_coeff 1 1 7.86 1.075e8 5.25e7", "fix hub all tribo/sph move no state no",
        "fix heat all tribo/heat Fe-const.thermal",
        "region face block INF INF INF INF -0.1 0.1 units lattice", "group face region face",
        "region last block INF INF INF INF 2.9 3.1 units lattice", "group last region last",
        "fix src face tribo/source 2e4 $(0.855^2) band 1e6 x", hs, "timestep 0.002", "thermo 0",
        "run 200 post no"});
  EXPECT_NEAR(fix("hs")->compute_vector(6), q_ref, 1e-12 * q_ref);
  EXPECT_NEAR(sum_atoms([&](int a) { return lmp->atom->temperature[a]; }), t_ref, 1e-12 * t_ref);
  close();
  // a file written on several ranks, read on one: the columns are stored in the modes'
  // order, not by the ranks' slabs
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs() > 1 && me == 0) {
    std::vector<std::string> args = {"tribotest", "-log", "none", "-nocite", "-screen", "none"};
    std::vector<char *> argv;
    for (auto &arg : args) argv.push_back(&arg[0]);
    auto *one = new LAMMPS_NS::LAMMPS((int) argv.size(), argv.data(), MPI_COMM_SELF);
    for (const std::string &line :
         {"plugin load " + plugin_file(), std::string("read_restart halfspace_heat.restart"),
          std::string("pair_style tribo/sph mechanics no"),
          std::string("pair_coeff 1 1 7.86 1.075e8 5.25e7"),
          std::string("fix hub all tribo/sph move no state no"),
          std::string("fix heat all tribo/heat Fe-const.thermal"),
          std::string("region face block INF INF INF INF -0.1 0.1 units lattice"),
          std::string("group face region face"),
          std::string("region last block INF INF INF INF 2.9 3.1 units lattice"),
          std::string("group last region last"),
          std::string("fix src face tribo/source 2e4 $(0.855^2) band 1e6 x"), hs,
          std::string("timestep 0.002"), std::string("thermo 0"), std::string("run 200 post no")})
      one->input->one(line);
    const double q_one = one->modify->get_fix_by_id("hs")->compute_vector(6);
    double t_one = 0.0;
    for (int a = 0; a < one->atom->nlocal; a++) t_one += one->atom->temperature[a];
    EXPECT_NEAR(q_one, q_ref, 1e-10 * q_ref);
    EXPECT_NEAR(t_one, t_ref, 1e-12 * t_ref);
    delete one;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  open();
  // the settings must be those it was written with
  cmds({"read_restart halfspace_heat.restart", "pair_style tribo/sph mechanics no",
        "pair_coeff 1 1 7.86 1.075e8 5.25e7",
        "region last block INF INF INF INF 2.9 3.1 units lattice", "group last region last"});
  EXPECT_LMP_ERROR(cmd("fix hs last tribo/halfspace 4 4 2.1e8 0.29 conduct 80.2e3 7.86 450.2 310"),
                   "conducts \\(kappa 80200, rho cp .*, T 300\\) but this fix conducts");
  EXPECT_LMP_ERROR(cmd("fix hs last tribo/halfspace 4 4 2.1e8 0.29"), "but this fix does not conduct");
  std::remove("halfspace_heat.restart");
  close();
  open();
  // conduct needs the hub and the temperatures
  cmds({"units micro", "atom_style atomic", "boundary p p f", "lattice sc 1.0",
        "region box block 0 4 0 4 -0.5 0.5", "create_box 1 box", "create_atoms 1 box",
        "mass 1 1.0", "pair_style zero 1.0", "pair_coeff * *", "timestep 0.01",
        "fix hs all tribo/halfspace 4 4 2.1e8 0.29 conduct 80.2e3 7.86 450.2 300"});
  EXPECT_LMP_ERROR(cmd("run 0 post no"), "conduct needs fix tribo/sph and fix tribo/heat");
  cmd("unfix hs");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 4 4 2.1e8 0.29 conduct 80.2e3 7.86 -1 300"),
                   "kappa, rho and cp must be > 0");
  EXPECT_LMP_ERROR(cmd("fix hs all tribo/halfspace 4 4 2.1e8 0.29 conduct 80.2e3 7.86 450.2"),
                   "Illegal fix tribo/halfspace conduct");
}

}    // namespace
