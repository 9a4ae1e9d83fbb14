/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The local physics of the solid, one small stateless function each: equation of state,
// sound speed, smoothing length, Monaghan viscosity, Cleary-Monaghan conduction, the
// Hooke/Jaumann stress rate and Monaghan's artificial stress.  Symmetric tensors are stored
// as 6 values in LAMMPS's virial order xx, yy, zz, xy, xz, yz; a full 3x3 tensor as 9 values
// row-major (L[a][b] = dv_a/dx_b).

#ifndef LMP_TRIBO_SPH_PHYSICS_H
#define LMP_TRIBO_SPH_PHYSICS_H

#include "math_eigen.h"

#include <cmath>

namespace LAMMPS_NS {
namespace TriboSPH {

// linear equation of state p = K (rho/rho0 - 1)
inline double pressure_linear(double rho, double rho0, double bulk)
{
  return bulk * (rho / rho0 - 1.0);
}

// longitudinal sound speed sqrt((K + 4G/3)/rho)
inline double sound_speed(double rho, double bulk, double shear)
{
  return std::sqrt((bulk + shear * (4.0 / 3.0)) / rho);
}

// h = eta (m/rho)^{1/3}
inline double smoothing_length(double mass, double rho, double eta)
{
  return eta * std::cbrt(mass / rho);
}

// Monaghan's artificial viscosity Pi_ij for an approaching pair (vdotr < 0), else 0.
// phi = h v_ij.r_ij / (r^2 + eps h^2);  Pi = (-A c phi + B phi^2) / rho_ij.
// (R: double, or float in the mixed pass, as for the pair terms below)
template <class R>
inline R monaghan_pi(R vdotr, R rsq, R h, R c, R rho, R a, R b, R eps)
{
  if (vdotr >= R(0)) return R(0);
  const R phi = h * vdotr / (rsq + eps * h * h);
  return (-a * c * phi + b * phi * phi) / rho;
}

// Harmonic-mean conductivity of a pair, 4 k_i k_j / (k_i + k_j)  (= 2 k for equal k).
template <class R> inline R pair_conductivity(R ki, R kj)
{
  const R sum = ki + kj;
  return (sum > R(0)) ? R(4) * ki * kj / sum : R(0);
}

// Cleary-Monaghan conduction: du_i/dt contribution per unit m_j,
//   (1/(rho_i rho_j)) kk (T_i - T_j) (r.grad_i W) / (r^2 + eps h^2),  with r.grad_i W = F r^2.
template <class R>
inline R conduction_rate(R kk, R dT, R f, R rsq, R h, R rhoi, R rhoj, R eps)
{
  return kk * dT * f * rsq / ((rsq + eps * h * h) * rhoi * rhoj);
}

// Deviatoric stress rate by Hooke's law with the Jaumann rate:
//   dS/dt = 2 G (D - tr(D)/3 I) + Omega S + S Omega^T,  D = (L + L^T)/2, Omega = (L - L^T)/2.
inline void jaumann_rate(const double *s, const double *l, double shear, double *ds)
{
  // Omega (antisymmetric): w01 = Omega_xy, w02 = Omega_xz, w12 = Omega_yz
  const double w01 = 0.5 * (l[1] - l[3]);
  const double w02 = 0.5 * (l[2] - l[6]);
  const double w12 = 0.5 * (l[5] - l[7]);
  const double trace3 = (l[0] + l[4] + l[8]) / 3.0;
  const double dxx = l[0] - trace3, dyy = l[4] - trace3, dzz = l[8] - trace3;
  const double dxy = 0.5 * (l[1] + l[3]), dxz = 0.5 * (l[2] + l[6]), dyz = 0.5 * (l[5] + l[7]);
  const double sxx = s[0], syy = s[1], szz = s[2], sxy = s[3], sxz = s[4], syz = s[5];

  // (Omega S + S Omega^T) = Omega S - S Omega, symmetric; components written out
  ds[0] = 2.0 * shear * dxx + 2.0 * (w01 * sxy + w02 * sxz);
  ds[1] = 2.0 * shear * dyy + 2.0 * (-w01 * sxy + w12 * syz);
  ds[2] = 2.0 * shear * dzz + 2.0 * (-w02 * sxz - w12 * syz);
  ds[3] = 2.0 * shear * dxy + w01 * (syy - sxx) + w02 * syz + w12 * sxz;
  ds[4] = 2.0 * shear * dxz + w02 * (szz - sxx) + w01 * syz - w12 * sxy;
  ds[5] = 2.0 * shear * dyz + w12 * (szz - syy) - w01 * sxz - w02 * sxy;
}

// Artificial stress against the tensile instability (Monaghan 2000; Gray, Monaghan & Swift
// 2001): R = -eps * (the positive principal part of A), A = sigma/rho^2, both 6 values.
// Compressive principal directions get nothing, so a solid in compression is unchanged.
inline void artificial_stress(const double *a, double eps, double *r)
{
  const double m[3][3] = {{a[0], a[3], a[4]}, {a[3], a[1], a[5]}, {a[4], a[5], a[2]}};
  double lam[3], vec[3][3];    // eigenvector k in column k
  MathEigen::jacobi3(m, lam, vec);
  static constexpr int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int c = 0; c < 6; c++) r[c] = 0.0;
  for (int k = 0; k < 3; k++) {
    if (lam[k] <= 0.0) continue;
    for (int c = 0; c < 6; c++) r[c] -= eps * lam[k] * vec[ia[c]][k] * vec[ib[c]][k];
  }
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
