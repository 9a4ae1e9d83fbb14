/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The thermo-mechanics of a material, one small stateless function each: moduli and
// reference density at a temperature (TypeModel), the yield stress of linear hardening and
// of Johnson and Cook (1983), and the radial return of J2 plasticity.  Deviatoric stresses
// are 6 values in LAMMPS's virial order xx, yy, zz, xy, xz, yz.

#ifndef LMP_TRIBO_SPH_MATERIAL_H
#define LMP_TRIBO_SPH_MATERIAL_H

#include "tribo_elastic_table.h"

#include <cmath>

namespace LAMMPS_NS {
namespace TriboSPH {

  // yield stress sigma_y(eps_p, epsdot_p, T):
  //   LINEAR:       a + b eps_p                     (a = sigma_0, b = hardening modulus H)
  //   JOHNSON_COOK: (a + b eps_p^n)(1 + c ln max(epsdot_p/rate0, 1))(1 - T*^m),
  //                 T* = (T - tref)/(tmelt - tref), the last factor 1 below tref, 0 above tmelt
  struct Yield {
    enum Kind { NONE = 0, LINEAR, JOHNSON_COOK };
    int kind = NONE;
    double a = 0.0, b = 0.0, n = 1.0, c = 0.0, rate0 = 1.0, m = 1.0, tmelt = 0.0;
  };

  inline double thermal_softening(double temp, double tref, double tmelt, double m)
  {
    if (temp <= tref) return 1.0;
    if (temp >= tmelt) return 0.0;
    return 1.0 - std::pow((temp - tref) / (tmelt - tref), m);
  }

  inline double yield_stress(const Yield &y, double eps, double rate, double temp, double tref)
  {
    if (y.kind == Yield::LINEAR) return y.a + y.b * eps;
    const double hard = y.a + ((eps > 0.0) ? y.b * std::pow(eps, y.n) : 0.0);
    const double rfac = (rate > y.rate0) ? 1.0 + y.c * std::log(rate / y.rate0) : 1.0;
    return hard * rfac * thermal_softening(temp, tref, y.tmelt, y.m);
  }

  // von Mises equivalent stress sqrt(3/2 S:S)
  inline double von_mises(const double *s)
  {
    const double ss = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
        2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
    return std::sqrt(1.5 * ss);
  }

  struct ReturnResult {
    double deps;     // increment of the equivalent plastic strain (>= 0)
    double sigma;    // the yield stress at the returned state (its von Mises stress)
  };

  // Johnson-Cook's f(deps) = sigma_eq(trial) - 3 G deps - sigma_y(eps + deps, deps/dt, T) and
  // its slope, for deps > 0, with the thermal factor `soft` of the (fixed) temperature: one
  // pow and at most one log per evaluation
  inline double jc_residual(const Yield &y, double trial, double shear, double eps, double deps,
                            double dt, double soft, double &slope)
  {
    const double x = eps + deps;
    const double pn1 = std::pow(x, y.n - 1.0);
    const double hard = y.a + y.b * x * pn1;
    const double rate = deps / dt;
    const bool rated = rate > y.rate0;
    const double rfac = rated ? 1.0 + y.c * std::log(rate / y.rate0) : 1.0;
    const double drfac = rated ? y.c / deps : 0.0;
    slope = -3.0 * shear - (y.b * y.n * pn1 * rfac + hard * drfac) * soft;
    return trial - 3.0 * shear * deps - hard * rfac * soft;
  }

  // Radial return of the trial deviator s onto the yield surface, in place (backward Euler):
  // sigma_eq(trial) - 3 G deps = sigma_y(eps + deps, deps/dt, T).  Linear hardening has the
  // closed form deps = f/(3G + H); Johnson-Cook is solved by Newton's method inside the
  // bracket [0, f/(3G)], f = sigma_eq(trial) - sigma_y(eps, 0, T) (sigma_y grows with deps),
  // with a bisection step wherever Newton would leave the bracket.  Newton starts from
  // `guess` (the last step's increment, where it lies in the bracket) or the bracket's top.
  // The plastic work per unit volume of the step is sigma * deps.
  inline ReturnResult radial_return(double *s, double shear, double eps, double temp, double dt,
                                    const Yield &y, double tref, double guess = 0.0)
  {
    const double trial = von_mises(s);
    const double f0 = trial - yield_stress(y, eps, 0.0, temp, tref);
    if (!(f0 > 0.0) || trial <= 0.0) return {0.0, trial};
    double deps;
    if (y.kind == Yield::LINEAR) {
      deps = f0 / (3.0 * shear + y.b);
    } else {
      const double soft = thermal_softening(temp, tref, y.tmelt, y.m);
      double lo = 0.0, hi = f0 / (3.0 * shear);
      if (soft == 0.0) {
        // melted: no yield stress, the deviator goes to zero
        for (int k = 0; k < 6; k++) s[k] = 0.0;
        return {hi, 0.0};
      }
      deps = (guess > 0.0 && guess < hi) ? guess : hi;
      for (int iter = 0; iter < 100; iter++) {
        double slope;
        const double f = jc_residual(y, trial, shear, eps, deps, dt, soft, slope);
        if (f > 0.0)
          lo = deps;
        else
          hi = deps;
        if (std::fabs(f) <= 1.0e-14 * trial || hi - lo <= 1.0e-16 * (hi + lo)) break;
        double next = (slope < 0.0) ? deps - f / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        deps = next;
      }
    }
    const double sigma = trial - 3.0 * shear * deps;
    const double scale = (sigma > 0.0) ? sigma / trial : 0.0;
    for (int k = 0; k < 6; k++) s[k] *= scale;
    return {deps, (sigma > 0.0) ? sigma : 0.0};
  }

  // the thermo-mechanics of one type: what pair_coeff gave beyond rho0 K G
  struct TypeModel {
    const TriboElasticTable *moduli = nullptr;       // K(T), G(T) scaled to K, G at tref
    const TriboElasticTable *expansion = nullptr;    // alpha(T)
    double alpha = 0.0;                              // constant alpha without a table
    bool expands = false;
    double tref = 300.0;    // reference temperature of rho0, K, G and of Johnson-Cook's T*
    double rho0 = 0.0, bulk0 = 0.0, shear0 = 0.0;    // at tref
    double kscale = 1.0, gscale = 1.0;               // K / K_table(tref), G / G_table(tref)
    Yield yield;
    double beta = 0.9;    // Taylor-Quinney fraction of the plastic work that is heat

    bool plastic() const { return yield.kind != Yield::NONE; }
    // whether the mechanics read the temperature
    bool thermal() const
    {
      return moduli || expands || (yield.kind == Yield::JOHNSON_COOK);
    }
    double bulk(double temp) const { return moduli ? kscale * moduli->bulk(temp) : bulk0; }
    double shear(double temp) const { return moduli ? gscale * moduli->shear(temp) : shear0; }
    // 1 + eps_th, the length at temp of a unit length at tref (eps_th the linear thermal
    // strain from tref); rho0(T) = rho0(tref) / (1 + eps_th)^3 is a density only where it is > 0
    double thermal_stretch(double temp) const
    {
      if (!expands) return 1.0;
      return 1.0 + (expansion ? expansion->strain(tref, temp) : alpha * (temp - tref));
    }
    double reference_density(double temp) const
    {
      if (!expands) return rho0;
      const double l = thermal_stretch(temp);
      return rho0 / (l * l * l);
    }
    // d(1 + eps_th)/dT
    double expansion_coefficient(double temp) const
    {
      return expansion ? expansion->alpha(temp) : alpha;
    }
    // The thermoelastic (Kelvin) heating per unit mass, T (dp/dT)_rho (drho/dt) / rho^2, of
    // the equation of state p = K (rho/rho0(T) - 1): with d ln rho0/dT = -3 alpha/(1 + eps_th)
    // it is 3 alpha K T (drho/dt) / ((1 + eps_th) rho0(T) rho), near tref -3 alpha K T tr(D) /
    // rho.  A compression heats, an expansion cools.  The moduli's own change with T (dK/dT,
    // dG/dT of a moduli table) is left out: its term is the strain times dK/dT instead of
    // 3 alpha K, a few 1e-3 of it at the strains of an elastic solid.
    double thermoelastic_heating(double temp, double rho, double drho_dt) const
    {
      if (!expands) return 0.0;
      return 3.0 * expansion_coefficient(temp) * bulk(temp) * temp * drho_dt /
          (thermal_stretch(temp) * reference_density(temp) * rho);
    }
    // C_p - C_v per unit mass of the same equation of state, T (dp/dT)_v (dv/dT)_p =
    // 9 alpha^2 K T / ((1 + eps_th)^2 rho0(T)): with the Kelvin heat above the temperature
    // rises with C_v, and a measured (isobaric) C_p holds the work of the free expansion
    // already; 1-2 % of iron's C_p at 300-400 K
    double heat_capacity_difference(double temp) const
    {
      if (!expands) return 0.0;
      const double a = expansion_coefficient(temp), l = thermal_stretch(temp);
      return 9.0 * a * a * bulk(temp) * temp / (l * l * reference_density(temp));
    }
  };

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
