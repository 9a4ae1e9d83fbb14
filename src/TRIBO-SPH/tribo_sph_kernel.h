/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The kernel of Le Van Sang et al. (paper below eq. 3): a normalised, 4th-order Gaussian-type
// kernel in 3-D,  W(r,h) = (5/2 - q^2) exp(-q^2) / (pi^{3/2} h^3),  q = r/h.
// Stateless and inline so that tests can check it alone and the pair loop pays no call.
// The pair-loop forms are templates on the real type: double for the double pass, float for
// the mixed pass (pair_style tribo/sph precision mixed).  With AVX-512 the double pass runs
// on SIMD lanes (TRIBO_SPH_SIMD) and the kernel's exponential is exp_neg below, which
// vectorises; elsewhere the double loop is scalar, where the C library's exp is faster
// (measured: doc/performance.md).  The mixed pass runs on SIMD lanes with AVX2 or AVX-512
// (TRIBO_SPH_SIMD_MIXED) and always uses the single-precision exp_neg.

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
#ifndef TRIBO_SPH_SIMD_MIXED
#if (defined(__AVX512F__) || defined(__AVX2__)) && !defined(__FAST_MATH__) && \
    !defined(__INTEL_LLVM_COMPILER)
#define TRIBO_SPH_SIMD_MIXED 1
#else
#define TRIBO_SPH_SIMD_MIXED 0
#endif
#endif

namespace LAMMPS_NS {
namespace TriboSPH {

// the SIMD lanes of the pair loop in real type R (1: a scalar loop); the loop's neighbour
// columns are padded to a multiple of it so that no pair falls into a scalar remainder
template <class R> constexpr int simd_lanes()
{
  constexpr bool on = (sizeof(R) == sizeof(double)) ? TRIBO_SPH_SIMD : TRIBO_SPH_SIMD_MIXED;
#if defined(__AVX512F__)
  constexpr int bytes = 64;
#else
  constexpr int bytes = 32;
#endif
  return on ? bytes / static_cast<int>(sizeof(R)) : 1;
}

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

// exp(x) for x <= 0 in single precision, the same way with fewer terms: e^r by its Taylor
// series to r^7 (remainder below 5.2e-9 for |r| <= ln2/2, under a float's half ulp), ln 2 split
// as in Cephes' expf (the high part has 9 significant bits, so n ln2_hi is exact), 2^n built in
// the exponent bits.  Arguments below -87 give exp(-87) (about 1.6e-38), never a denormal.
// Bound, tested against exp in double over [-87, 0] (test_kernel): 2 ulp.
inline float exp_neg(float x)
{
  static constexpr float LOG2E = 1.44269504088896341f;
  static constexpr float LN2_HI = 0.693359375f;
  static constexpr float LN2_LO = -2.12194440e-4f;
  static constexpr float SHIFT = 12582912.0f;    // 1.5 * 2^23: rounds to an integer
  x = (x < -87.0f) ? -87.0f : x;
  const float t = x * LOG2E + SHIFT;
  const float n = t - SHIFT;
  const float r = (x - n * LN2_HI) - n * LN2_LO;
  float p = 1.0f / 5040.0f;    // 1/7!
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  // the low 9 bits of t's mantissa are n mod 512; n + 127 shifted into the exponent is 2^n
  uint32_t bits;
  std::memcpy(&bits, &t, sizeof(bits));
  bits = (bits + 127) << 23;
  float scale;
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

inline float kernel_exp(float x)
{
  return exp_neg(x);
}

// 1 / pi^{3/2}
static constexpr double INV_PI32 = 0.17958712212516656;

// W from r^2 (no square root, so that loops that use it vectorise)
template <class R> inline R kernel_w_rsq(R rsq, R h)
{
  const R q2 = rsq / (h * h);
  return (R(2.5) - q2) * kernel_exp(-q2) * R(INV_PI32) / (h * h * h);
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
// needs neither a sqrt nor a division.  shift: 0 for the paper's kernel, cut with a jump of
// its gradient at the cutoff; kernel_shift(qc) for the shifted gradient, (1/r) dW/dr minus
// its value at q = qc, which goes to 0 continuously there (x - 0 is x exactly, so the cut
// kernel is unchanged by the term)
template <class R> inline R kernel_f_inv(R rsq, R hinv, R shift = R(0))
{
  const R hinv2 = hinv * hinv;
  const R q2 = rsq * hinv2;
  return R(-2.0) * ((R(3.5) - q2) * kernel_exp(-q2) - shift) * R(INV_PI32) * hinv2 * hinv2 *
      hinv;
}

// the shift that makes (1/r) dW/dr vanish at q = qc: (7/2 - qc^2) exp(-qc^2)
inline double kernel_shift(double qc)
{
  return (3.5 - qc * qc) * std::exp(-qc * qc);
}

// the same from h
inline double kernel_f(double rsq, double h)
{
  return kernel_f_inv(rsq, 1.0 / h);
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
