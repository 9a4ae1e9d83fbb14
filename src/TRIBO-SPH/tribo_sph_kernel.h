/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The kernel of Le Van Sang et al. (paper below eq. 3): a normalised, 4th-order Gaussian-type
// kernel in 3-D,  W(r,h) = (5/2 - q^2) exp(-q^2) / (pi^{3/2} h^3),  q = r/h.
// Stateless and inline so that tests can check it alone and the pair loop pays no call.
// With AVX-512 the pair loop runs on SIMD lanes (TRIBO_SPH_SIMD) and the kernel's
// exponential is exp_neg below, which vectorises; elsewhere the loop is scalar, where the
// C library's exp is faster (measured: doc/performance.md).

#ifndef LMP_TRIBO_SPH_KERNEL_H
#define LMP_TRIBO_SPH_KERNEL_H

#include <cmath>
#include <cstdint>
#include <cstring>

// (not with reassociating floating-point flags, which fold exp_neg's rounding to an integer)
#ifndef TRIBO_SPH_SIMD
#if defined(__AVX512F__) && !defined(__FAST_MATH__) && !defined(__INTEL_LLVM_COMPILER)
#define TRIBO_SPH_SIMD 1
#else
#define TRIBO_SPH_SIMD 0
#endif
#endif

namespace LAMMPS_NS {
namespace TriboSPH {

// exp(x) for x <= 0, to about 1 ulp, without a call or a branch so that loops that use it
// vectorise: x = n ln2 + r with |r| <= ln2/2 (Cody-Waite, ln2 split in two), e^r by its
// Taylor series to r^13 (remainder below 5e-18), 2^n built in the exponent bits.  Arguments
// below -708 give exp(-708) (about 3e-308), never a denormal or zero.
inline double exp_neg(double x)
{
  static constexpr double LOG2E = 1.4426950408889634;
  static constexpr double LN2_HI = 6.93147180369123816490e-01;    // ln 2 with 21 trailing zeros
  static constexpr double LN2_LO = 1.90821492927058770002e-10;
  static constexpr double SHIFT = 6755399441055744.0;    // 1.5 * 2^52: rounds to an integer
  x = (x < -708.0) ? -708.0 : x;
  const double t = x * LOG2E + SHIFT;    // n = round(x / ln2) sits in the low mantissa bits
  const double n = t - SHIFT;
  const double r = (x - n * LN2_HI) - n * LN2_LO;
  double p = 1.0 / 6227020800.0;    // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // the low 12 bits of t's mantissa are n mod 4096; n + 1023 shifted into the exponent is 2^n
  uint64_t bits;
  std::memcpy(&bits, &t, sizeof(bits));
  bits = (bits + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof(scale));
  return p * scale;
}

// the kernel's exp(-q^2)
inline double kernel_exp(double x)
{
#if TRIBO_SPH_SIMD
  return exp_neg(x);
#else
  return std::exp(x);
#endif
}

// 1 / pi^{3/2}
static constexpr double INV_PI32 = 0.17958712212516656;

// W from r^2 (no square root, so that loops that use it vectorise)
inline double kernel_w_rsq(double rsq, double h)
{
  const double q2 = rsq / (h * h);
  return (2.5 - q2) * kernel_exp(-q2) * INV_PI32 / (h * h * h);
}

// W(r,h)
inline double kernel_w(double r, double h)
{
  return kernel_w_rsq(r * r, h);
}

// dW/dr = -(2 q / (pi^{3/2} h^4)) (7/2 - q^2) exp(-q^2)
inline double kernel_dwdr(double r, double h)
{
  const double q = r / h;
  const double q2 = q * q;
  const double h2 = h * h;
  return -2.0 * q * (3.5 - q2) * kernel_exp(-q2) * INV_PI32 / (h2 * h2);
}

// (1/r) dW/dr from r^2 and 1/h, so that grad_i W_ij = kernel_f_inv(r_ij^2, 1/h) (x_i - x_j)
// needs neither a sqrt nor a division
inline double kernel_f_inv(double rsq, double hinv)
{
  const double hinv2 = hinv * hinv;
  const double q2 = rsq * hinv2;
  return -2.0 * (3.5 - q2) * kernel_exp(-q2) * INV_PI32 * hinv2 * hinv2 * hinv;
}

// the same from h
inline double kernel_f(double rsq, double h)
{
  return kernel_f_inv(rsq, 1.0 / h);
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
