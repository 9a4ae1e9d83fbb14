/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The kernel gradient correction of Bonet and Lok (1999), Randles and Libersky (1996): the
// moment matrix M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, whose inverse makes the SPH
// gradient exact for linear fields, grad~_i W_ij = M_i^-1 grad_i W_ij.  With
// grad_i W_ij = F (x_i - x_j) the matrix is symmetric, -sum_j V_j F (x_i - x_j)(x_i - x_j),
// stored as 6 values in the order xx, yy, zz, xy, xz, yz; M = I in the bulk of a lattice
// whose kernel sums are exact.  Stateless, for the pair loop and the tests alike.

#ifndef LMP_TRIBO_SPH_CORRECTION_H
#define LMP_TRIBO_SPH_CORRECTION_H

#include <cmath>

namespace LAMMPS_NS {
namespace TriboSPH {

// the smallest eigenvalue of M below which the correction falls back to the uncorrected
// kernel (M^-1 = I): a free surface gives about 0.5 along its normal, an edge or a corner
// a little less; a plane or a line of particles, an isolated particle or one that just
// separated give (nearly) 0, where M^-1 would amplify the kernel sums without bound
constexpr double CORRECTION_FLOOR = 0.1;

// adds the pair's share, w = -V F, to a moment matrix: w d (x) d with d = x_i - x_j
inline void moment_add(double *m, double w, double dx, double dy, double dz)
{
  m[0] += w * dx * dx;
  m[1] += w * dy * dy;
  m[2] += w * dz * dz;
  m[3] += w * dx * dy;
  m[4] += w * dx * dz;
  m[5] += w * dy * dz;
}

// whether the symmetric m has every eigenvalue above floor: m - floor I positive definite
// by Sylvester's criterion (its leading principal minors positive); false for NaN too
inline bool eigenvalues_above(const double *m, double floor)
{
  const double a = m[0] - floor, b = m[1] - floor, c = m[2] - floor;
  const double minor2 = a * b - m[3] * m[3];
  const double det = a * (b * c - m[5] * m[5]) - m[3] * (m[3] * c - m[5] * m[4]) +
      m[4] * (m[3] * m[5] - b * m[4]);
  return a > 0.0 && minor2 > 0.0 && det > 0.0;
}

// the inverse of the moment matrix m into inv (both symmetric, 6 values), or the identity
// where an eigenvalue is below floor; returns whether the correction was taken
inline bool correction_inverse(const double *m, double floor, double *inv)
{
  if (!eigenvalues_above(m, floor)) {
    inv[0] = inv[1] = inv[2] = 1.0;
    inv[3] = inv[4] = inv[5] = 0.0;
    return false;
  }
  const double c00 = m[1] * m[2] - m[5] * m[5];
  const double c11 = m[0] * m[2] - m[4] * m[4];
  const double c22 = m[0] * m[1] - m[3] * m[3];
  const double c01 = m[4] * m[5] - m[3] * m[2];
  const double c02 = m[3] * m[5] - m[4] * m[1];
  const double c12 = m[3] * m[4] - m[0] * m[5];
  const double inv_det = 1.0 / (m[0] * c00 + m[3] * c01 + m[4] * c02);
  inv[0] = c00 * inv_det;
  inv[1] = c11 * inv_det;
  inv[2] = c22 * inv_det;
  inv[3] = c01 * inv_det;
  inv[4] = c02 * inv_det;
  inv[5] = c12 * inv_det;
  return true;
}

// out = a s for a general 3x3 a (9, row-major) and a symmetric s (6): the corrected
// velocity gradient L M^-1
inline void times_symmetric(const double *a, const double *s, double *out)
{
  const double s3[9] = {s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2]};
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++)
      out[3 * r + c] = a[3 * r] * s3[c] + a[3 * r + 1] * s3[3 + c] + a[3 * r + 2] * s3[6 + c];
}

// out = a s for symmetric a and s (6 each), a general 3x3 (9): the corrected stress term
// A_i M_i^-1, with A = sigma / rho^2
inline void symmetric_times_symmetric(const double *a, const double *s, double *out)
{
  const double a9[9] = {a[0], a[3], a[4], a[3], a[1], a[5], a[4], a[5], a[2]};
  times_symmetric(a9, s, out);
}

// the factor on an atom's conductivity with the correction: min(1, tr(M^-1)/3).  It removes
// the kernel's second-moment error where the support is full or over-full (the lattice factor
// of the bulk, M = 1.027 I on a simple cubic lattice with h = 1.2 a; 1.06-1.10 one and two
// layers below a free face), so that the conservative pair form, which shares the factor
// between the two atoms through their mean conductivity, conducts at the bulk's rate.  It
// never raises the conductivity where the support is cut by a free surface (tr(M^-1)/3 = 1.42
// on a face): there the pair form already imposes the zero flux of the missing half, and
// the full renormalisation drained the heat of a flux into a face 1-5 % too fast
// (doc/results.md, "The corrected kernel gradient")
inline double conduction_renormalisation(const double *minv)
{
  const double f = (minv[0] + minv[1] + minv[2]) / 3.0;
  return f < 1.0 ? f : 1.0;
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
