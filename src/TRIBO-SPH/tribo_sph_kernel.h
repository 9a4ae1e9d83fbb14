/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The kernel of Le Van Sang et al. (paper below eq. 3): a normalised, 4th-order Gaussian-type
// kernel in 3-D,  W(r,h) = (5/2 - q^2) exp(-q^2) / (pi^{3/2} h^3),  q = r/h.
// Stateless and inline so that tests can check it alone and the pair loop pays no call.

#ifndef LMP_TRIBO_SPH_KERNEL_H
#define LMP_TRIBO_SPH_KERNEL_H

#include <cmath>

namespace TriboSPH {

// 1 / pi^{3/2}
static constexpr double INV_PI32 = 0.17958712212516656;

// W(r,h)
inline double kernel_w(double r, double h)
{
  const double q2 = (r * r) / (h * h);
  return (2.5 - q2) * std::exp(-q2) * INV_PI32 / (h * h * h);
}

// dW/dr = -(2 q / (pi^{3/2} h^4)) (7/2 - q^2) exp(-q^2)
inline double kernel_dwdr(double r, double h)
{
  const double q = r / h;
  const double q2 = q * q;
  const double h2 = h * h;
  return -2.0 * q * (3.5 - q2) * std::exp(-q2) * INV_PI32 / (h2 * h2);
}

// (1/r) dW/dr from r^2 and 1/h, so that grad_i W_ij = kernel_f_inv(r_ij^2, 1/h) (x_i - x_j)
// needs neither a sqrt nor a division
inline double kernel_f_inv(double rsq, double hinv)
{
  const double hinv2 = hinv * hinv;
  const double q2 = rsq * hinv2;
  return -2.0 * (3.5 - q2) * std::exp(-q2) * INV_PI32 * hinv2 * hinv2 * hinv;
}

// the same from h
inline double kernel_f(double rsq, double h)
{
  return kernel_f_inv(rsq, 1.0 / h);
}

}    // namespace TriboSPH

#endif
