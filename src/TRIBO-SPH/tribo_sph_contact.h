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

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
