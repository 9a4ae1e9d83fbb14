/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The local physics of the interface between two bodies, one small stateless function each:
// the anisotropic springs of the paper (no potential), the conservative anisotropic springs
// derived from a potential, the dashpot and its fluctuation-dissipation partner (the noise of
// dissipative particle dynamics with a transverse part).  dx = x_i - x_j, r = |dx| < r0; each
// function returns the force on atom i (atom j gets its negative).

#ifndef LMP_TRIBO_SPH_CONTACT_H
#define LMP_TRIBO_SPH_CONTACT_H

#include "tribo_sph_kernel.h"
#include "tribo_sph_physics.h"

#include <cmath>

namespace LAMMPS_NS {
namespace TriboSPH {

// eq. (6) of Le Van Sang et al.: F_a = k_a (r0 - r) x_a / r.  Its curl is
// (k_b - k_a) (r0/r^3) (x_a e_b - x_b e_a) per pair of axes: not a gradient unless kx = ky = kz
inline void interface_force_paper(const double *k, double r0, const double *dx, double r,
                                  double *f)
{
  const double s = (r0 - r) / r;
  for (int a = 0; a < 3; a++) f[a] = k[a] * s * dx[a];
}

// U = 1/2 (r0 - r)^2 g(n), g = sum_a k_a x_a^2 / r^2: a spring whose stiffness depends on the
// direction of the pair; F = -grad_i U = (r0 - r) g x / r - (r0 - r)^2 (k_a - g) x_a / r^2.
// Returns U.  With kx = ky = kz it is eq. (6).
inline double interface_force_conservative(const double *k, double r0, const double *dx,
                                           double r, double *f)
{
  const double rsq = r * r;
  const double g = (k[0] * dx[0] * dx[0] + k[1] * dx[1] * dx[1] + k[2] * dx[2] * dx[2]) / rsq;
  const double s = r0 - r;
  for (int a = 0; a < 3; a++) f[a] = (s * g / r - s * s * (k[a] - g) / rsq) * dx[a];
  return 0.5 * s * s * g;
}

// the dashpot: F = -c_n (v.n) n - c_t (v - (v.n) n) on the relative velocity v = v_i - v_j.
// Returns its dissipated power -F.v = c_n (v.n)^2 + c_t |v_t|^2 >= 0
inline double dashpot_force(double cn, double ct, const double *dx, double rsq, const double *dv,
                            double *f)
{
  const double vn = (dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2]) / rsq;
  for (int a = 0; a < 3; a++) {
    const double dvn = vn * dx[a];
    f[a] = -cn * dvn - ct * (dv[a] - dvn);
  }
  return -(f[0] * dv[0] + f[1] * dv[1] + f[2] * dv[2]);
}

// the dashpot's random partner at temperature T (fluctuation-dissipation, B B^T = 2 kT C / dt):
// F = sqrt(2 kT / dt) (sqrt(c_n) (w.n) n + sqrt(c_t) (w - (w.n) n)), w three unit normals
inline void dashpot_noise(double cn, double ct, double kT, double dt, const double *dx,
                          double rsq, const double *w, double *f)
{
  const double amp = sqrt(2.0 * kT / dt);
  const double an = amp * sqrt(cn), at = amp * sqrt(ct);
  const double wn = (w[0] * dx[0] + w[1] * dx[1] + w[2] * dx[2]) / rsq;
  for (int a = 0; a < 3; a++) {
    const double wna = wn * dx[a];
    f[a] = an * wna + at * (w[a] - wna);
  }
}

// the energy a random force F puts into the relative motion in one step, as power: F.v at the
// force's time plus the part of the step's own kick, F.F dt / (2 m_red) (the Ito term: the
// velocity after the step carries dt F / (2 m); its mean is the whole injected energy)
inline double noise_power(const double *f, const double *v, double dt, double inv_mass)
{
  const double fv = f[0] * v[0] + f[1] * v[1] + f[2] * v[2];
  const double ff = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  return fv + 0.5 * dt * inv_mass * ff;
}


// heat power into atom i from atom j by conduction across a contact: the Cleary-Monaghan
// term of the solid, m_i m_j kk (T_i - T_j) F / (rho_i rho_j (1 + eps h^2/r^2)), for the
// pairs where the kernel's gradient points inwards (F < 0: r < sqrt(7/2) h_ij for the
// paper's kernel) and 0 beyond.  The paper's kernel has a negative lobe: its F > 0 from
// r = sqrt(7/2) h to the cutoff, where the term would carry heat from the colder atom to
// the hotter.  Inside a body the near pairs outweigh them for a smooth field; across a gap
// they can be the only pairs, and faces a spacing or two apart ran away from the held
// temperatures (examples/contact-mechanics/in.conduct -var gap 1)
inline double contact_conduction(double rsq, double hij, double kcut, double eps, double mi,
                                 double mj, double ki, double kj, double ti, double tj,
                                 double rhoi, double rhoj)
{
  if (!(rsq < kcut * kcut * hij * hij)) return 0.0;
  const double fk = kernel_f(rsq, hij);
  if (!(fk < 0.0)) return 0.0;
  const double kk = pair_conductivity(ki, kj);
  return mi * mj * conduction_rate(kk, ti - tj, fk, rsq, hij, rhoi, rhoj, eps);
}

// heat power into atom i from atom j through a touching junction: the series conductance of
// the two half-prisms of cross-section A_ij and length d / 2 between the particles' centres,
// 2 k_i k_j / (k_i + k_j) A_ij / d (the analogue of kn = E A / d), times T_j - T_i
inline double junction_conduction(double ki, double kj, double aij, double d, double ti,
                                  double tj)
{
  const double sum = ki + kj;
  if (!(sum > 0.0)) return 0.0;
  return 2.0 * ki * kj / sum * aij / d * (tj - ti);
}

// The contact law of pair tribo/contact for a pair that touches (r < d, or an adhesive
// junction stretched beyond d that has not broken), dx = x_i - x_j:
// - normal: U_n = 1/2 kn (d - r)^2, F_i = kn (d - r) dx / r (a repulsion; a tension for an
//   adhesive junction beyond d);
// - tangential: a stick spring on the elastic tangential displacement xi (the history),
//   F_i = -kt xi, U_t = 1/2 kt |xi|^2, capped at the junction strength fmax = tau A: beyond
//   it the pair slips and xi is returned to |xi| = fmax/kt.
// With update, xi is first turned into the plane normal to dx with its length kept (a rigid
// rotation of the pair neither stores nor releases energy), then grows by the tangential
// part of du, the change of dx since the last step (the trial), then is returned.  The heat of the step is the
// slip work of the trapezoidal rule, the mean of the spring's force before the step and
// after the return times the slip length: 1/2 kt (|xi_old| + |xi|) (|xi_trial| - |xi|) >= 0.
// With the elastic work of the same rule it closes the spring's account (work = stored
// energy + heat) to round-off on a straight path, as the integrator's own trapezoidal
// velocity update counts the work.  Without update (a setup or a minimizer's evaluation) xi
// is left as it is and only the force is capped.
// the stick displacement's update of a step: xi turned into the plane normal to the pair's
// normal n (|n|^2 = nsq) with its length kept (a rigid rotation of the pair neither stores
// nor releases energy), then grown by the tangential part of du, the change of dx over the
// step (the trial).  Returns |xi| before the step
inline double advance_stick(double *xi, const double *n, double nsq, const double *du)
{
  const double len2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  const double xn = (xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2]) / nsq;
  for (int a = 0; a < 3; a++) xi[a] -= xn * n[a];
  const double left2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  if (left2 > 0.0) {
    const double keep = std::sqrt(len2 / left2);
    for (int a = 0; a < 3; a++) xi[a] *= keep;
  }
  const double un = (du[0] * n[0] + du[1] * n[1] + du[2] * n[2]) / nsq;
  for (int a = 0; a < 3; a++) xi[a] += du[a] - un * n[a];
  return std::sqrt(len2);
}

// the return of the trial stick displacement xi to |xi| <= xmax.  With update xi is returned
// (scale 1: the force follows the returned xi); without, xi is left and the force capped
// (scale xmax / |xi|).  trial is |xi| before the return
struct StickReturn {
  bool slip;
  double trial, scale;
};

inline StickReturn return_stick(double *xi, double xmax, bool update)
{
  StickReturn r{false, 0.0, 1.0};
  const double trial2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  if (!(trial2 > xmax * xmax)) return r;
  r.slip = true;
  r.trial = std::sqrt(trial2);
  r.scale = xmax / r.trial;
  if (update) {
    for (int a = 0; a < 3; a++) xi[a] *= r.scale;
    r.scale = 1.0;
  }
  return r;
}

struct ContactForce {
  double f[3];      // the force on atom i
  double normal;    // kn (d - r), the pair's normal load (force; < 0 in tension)
  double energy;    // U_n + U_t (U_t: what the spring stores)
  double heat;      // the slip heat of the step (energy, >= 0)
  bool slip;        // the pair is at the junction strength
};

inline ContactForce contact_force(const double *dx, double rsq, const double *du, double d,
                                  double kn, double kt, double fmax, double *xi, bool update)
{
  ContactForce c{{0.0, 0.0, 0.0}, 0.0, 0.0, 0.0, false};
  const double r = std::sqrt(rsq);
  c.normal = kn * (d - r);
  const double fn = c.normal / r;
  const double len_old = update ? advance_stick(xi, dx, rsq, du) : 0.0;
  const double xmax = fmax / kt;
  const auto ret = return_stick(xi, xmax, update);
  c.slip = ret.slip;
  if (ret.slip && update) c.heat = 0.5 * kt * (len_old + xmax) * (ret.trial - xmax);
  const double scale = ret.scale;
  // (after a setup's cap the spring stores more than it pushes with: the next step's return
  // books the excess as heat)
  const double stored2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  for (int a = 0; a < 3; a++) c.f[a] = fn * dx[a] - kt * scale * xi[a];
  c.energy = 0.5 * kn * (d - r) * (d - r) + 0.5 * kt * stored2;
  return c;
}

// the heat of a contact that opens in this step (r >= d), du the change of dx over the step:
// its stored energy, less what the spring's force, which acted at the step's start and is 0
// at its end, took back over the step by the trapezoidal rule:
// 1/2 kt |xi|^2 + 1/2 kt xi . du (>= 0: a spring that would give back more than it stored
// books none)
inline double contact_release(double kt, double *xi, const double *du)
{
  const double q = 0.5 * kt * (xi[0] * (xi[0] + du[0]) + xi[1] * (xi[1] + du[1]) +
                               xi[2] * (xi[2] + du[2]));
  xi[0] = xi[1] = xi[2] = 0.0;
  return q > 0.0 ? q : 0.0;
}

// whether an adhesive junction that touched in the last step holds at r > d: its tension
// kn (r - d) at most its tensile strength fadh = S A_ij (a linear cohesive law: it follows
// the contact's own normal spring and breaks at fadh)
inline bool adhesion_holds(double rsq, double d, double kn, double fadh)
{
  const double r = std::sqrt(rsq);
  return kn * (r - d) <= fadh;
}

// the normal heat of an adhesive junction that breaks in this step: the energy it stored in
// tension at the step's start, less what its force, which acted at the step's start and is 0
// at its end, gave back over the step by the trapezoidal rule (dxlast the pair's dx at the
// step's start, du its change):  1/2 kn (r0 - d) ((r0 - d) + n0 . du) for r0 = |dxlast| > d,
// else 0 (a junction in compression at the step's start stored no tension); never < 0
inline double adhesion_release(double kn, double d, const double *dxlast, const double *du)
{
  const double r0 = std::sqrt(dxlast[0] * dxlast[0] + dxlast[1] * dxlast[1] +
                              dxlast[2] * dxlast[2]);
  if (!(r0 > d)) return 0.0;
  const double un = (dxlast[0] * du[0] + dxlast[1] * du[1] + dxlast[2] * du[2]) / r0;
  const double q = 0.5 * kn * (r0 - d) * ((r0 - d) + un);
  return q > 0.0 ? q : 0.0;
}

// The face law of pair tribo/contact (normal surface): each surface particle of a cubic
// lattice carries a square face of side s (s^2 = A) normal to the lattice axis nearest to
// its body's outward normal, and two particles of the two bodies touch where their faces
// overlap and the gap between their centres along that axis is below d.  The pair's normal
// m is the lattice axis nearest to n_j - n_i, from the bodies' outward unit normals n_i, n_j
// (0 for an interior atom), with its sign; where the two do not face each other
// (|n_j - n_i| < 1: n_i . n_j > 1/2, or both 0) or m is more than 60 degrees from the line
// of centres (dx . m < r / 2: a pair beside a step, or one that m would push into the other
// body) the axis nearest to the line of centres stands in.  (m tilted with the normals
// would measure the gap of a pair beside a face's edge along a tilted line, shorter than its
// faces' distance: spurious overlaps of 20 % at the terraces of a voxel face.)  The overlap
// is that of the two squares in the plane normal to m: A_ov = (s - |dx_u|)(s - |dx_v|),
// which sums to s^2 over the particles of a square lattice of spacing s for any offset, so
// that flat faces on any two such lattices feel no lateral force from it.
struct FaceGeometry {
  double m[3];       // the pair's normal, a lattice axis, from j's face towards i
  double gap;        // dx . m
  double overlap;    // A_ov (0 where the faces do not overlap)
  double dov[3];     // d A_ov / d dx
  int axis;          // m's dominant axis: the faces' squares lie in the plane normal to it
  bool fallback;     // the line of centres stood in for the bodies' normals
};

// the overlap and its gradient on the axis of g (set), for the pair dx
inline void face_overlap_on_axis(const double *dx, double side, FaceGeometry &g)
{
  const int k = g.axis;
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  const double lu = side - std::fabs(dx[u]), lv = side - std::fabs(dx[v]);
  if (lu > 0.0 && lv > 0.0) {
    g.overlap = lu * lv;
    g.dov[u] = dx[u] > 0.0 ? -lv : (dx[u] < 0.0 ? lv : 0.0);
    g.dov[v] = dx[v] > 0.0 ? -lu : (dx[v] < 0.0 ? lu : 0.0);
  }
}

// the overlap of two faces of side s whose centres are dx apart, in the plane normal to axis
inline double face_overlap(const double *dx, int axis, double side)
{
  FaceGeometry g{{0.0, 0.0, 0.0}, 0.0, 0.0, {0.0, 0.0, 0.0}, axis, false};
  face_overlap_on_axis(dx, side, g);
  return g.overlap;
}

// the face law on the particles' lattice cells (normal cells): the pair's normal is the
// axis of the largest component of dx, the face of least penetration of two axis-aligned
// cubes of side s, so that the gap, the overlap and the energy are continuous functions of
// dx (at a tie the two axes give the same overlap and gap)
inline FaceGeometry face_geometry_cells(const double *dx, double side)
{
  FaceGeometry g{{0.0, 0.0, 0.0}, 0.0, 0.0, {0.0, 0.0, 0.0}, 0, false};
  int k = 0;
  for (int a = 1; a < 3; a++)
    if (std::fabs(dx[a]) > std::fabs(dx[k])) k = a;
  g.axis = k;
  g.m[k] = dx[k] < 0.0 ? -1.0 : 1.0;
  g.gap = std::fabs(dx[k]);
  face_overlap_on_axis(dx, side, g);
  return g;
}

// the face law's geometry on a given axis and sign (code = sign (axis + 1), plus sign 3
// where the line of centres gave it): a touching pair keeps the axis it formed on, so that
// its energy has no jump while it lasts
inline FaceGeometry face_geometry_kept(const double *dx, int code, double side)
{
  FaceGeometry g{{0.0, 0.0, 0.0}, 0.0, 0.0, {0.0, 0.0, 0.0}, 0, false};
  const int magnitude = code > 0 ? code : -code;
  g.axis = (magnitude - 1) % 3;
  g.fallback = magnitude > 3;
  g.m[g.axis] = code > 0 ? 1.0 : -1.0;
  g.gap = dx[g.axis] * g.m[g.axis];
  face_overlap_on_axis(dx, side, g);
  return g;
}

// the code of g's axis and sign for face_geometry_kept
inline int face_axis_code(const FaceGeometry &g)
{
  const int magnitude = g.axis + 1 + (g.fallback ? 3 : 0);
  return g.m[g.axis] > 0.0 ? magnitude : -magnitude;
}

inline FaceGeometry face_geometry(const double *dx, double rsq, const double *ni,
                                  const double *nj, double side)
{
  FaceGeometry g{
      {nj[0] - ni[0], nj[1] - ni[1], nj[2] - ni[2]}, 0.0, 0.0, {0.0, 0.0, 0.0}, 0, false};
  // m becomes the lattice axis nearest to the direction given, with its sign
  auto to_axis = [&g](const double *dir) {
    int k = 0;
    for (int a = 1; a < 3; a++)
      if (std::fabs(dir[a]) > std::fabs(dir[k])) k = a;
    const double sign = dir[k] < 0.0 ? -1.0 : 1.0;
    g.m[0] = g.m[1] = g.m[2] = 0.0;
    g.m[k] = sign;
    g.axis = k;
  };
  const double len2 = g.m[0] * g.m[0] + g.m[1] * g.m[1] + g.m[2] * g.m[2];
  const double r = std::sqrt(rsq);
  if (len2 >= 1.0) {
    const double dir[3] = {g.m[0], g.m[1], g.m[2]};
    to_axis(dir);
    g.gap = dx[g.axis] * g.m[g.axis];
  }
  if (!(len2 >= 1.0) || !(g.gap >= 0.5 * r)) {
    g.fallback = true;
    to_axis(dx);
    g.gap = dx[g.axis] * g.m[g.axis];
  }
  face_overlap_on_axis(dx, side, g);
  return g;
}

// The face law's force for a pair whose faces overlap and whose gap is below d (or, in a
// setup, whatever its history), with cn = kn / A and ct = kt / A the stiffnesses per unit
// area (E / d and G / d by default):
//   U = 1/2 A_ov (cn (d - g)^2 + ct |xi|^2),
//   F_i = cn A_ov (d - g) m - ct A_ov xi - 1/2 (cn (d - g)^2 + ct |xi|^2) grad A_ov,
// the gradient of U in dx for the fixed m, with the stick displacement xi in the plane normal
// to m (its update as in contact_force, with m for the line of centres).  The junction
// strength tau A_ov caps |xi| at tau / ct, whatever the overlap.  The normal part of the
// force (what contact_force's split calls the line of centres) is the one along m.  The
// slip heat of the trapezoidal rule for a spring whose stiffness ct A_ov changes over the
// step, from overlap_old (at the step's start) to A_ov:
// 1/2 ct (A_old |xi_old| + A_ov tau / ct) (|xi_trial| - tau / ct), to second order in the
// step (with the overlap's gradient in the force; for a constant overlap it is
// contact_force's heat)
inline ContactForce face_contact_force(const FaceGeometry &g, double overlap_old,
                                       const double *du, double d, double cn, double ct,
                                       double tau, double *xi, bool update)
{
  ContactForce c{{0.0, 0.0, 0.0}, 0.0, 0.0, 0.0, false};
  const double *m = g.m;
  const double s = d - g.gap;
  c.normal = cn * g.overlap * s;
  const double len_old = update ? advance_stick(xi, m, 1.0, du) : 0.0;
  const double xmax = tau / ct;
  const auto ret = return_stick(xi, xmax, update);
  c.slip = ret.slip;
  if (ret.slip && update)
    c.heat = 0.5 * ct * (overlap_old * len_old + g.overlap * xmax) * (ret.trial - xmax);
  const double scale = ret.scale;
  const double stored2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  const double pushed2 = scale * scale * stored2;
  const double density = 0.5 * (cn * s * s + ct * pushed2);
  for (int a = 0; a < 3; a++)
    c.f[a] = c.normal * m[a] - ct * g.overlap * scale * xi[a] - density * g.dov[a];
  c.energy = 0.5 * g.overlap * (cn * s * s + ct * stored2);
  return c;
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
