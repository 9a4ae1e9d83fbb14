/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// Temperature-dependent bulk modulus K(T), shear modulus G(T) and linear thermal expansion
// coefficient alpha(T) of a material, read from a potential-style file
// (potentials/Fe.elastic; format: doc/tribo_elastic_table.rst).  Linear interpolation; the
// thermal strain, the integral of alpha, is exact for it.

#ifndef LMP_TRIBO_ELASTIC_TABLE_H
#define LMP_TRIBO_ELASTIC_TABLE_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;

class TriboElasticTable {
 public:
  // reads on rank 0, converts to the run's unit style, broadcasts; errors name the file
  void read(LAMMPS *lmp, const std::string &file);
  // from values already in run units (tests, restart files)
  void set(const std::vector<double> &t, const std::vector<double> &bulk,
           const std::vector<double> &shear, const std::vector<double> &alpha);

  double bulk(double temp) const { return lookup(k, temp); }
  double shear(double temp) const { return lookup(g, temp); }
  // the linear expansion coefficient alpha at temp (constant outside the table)
  double alpha(double temp) const { return lookup(a, temp); }
  // thermal strain: the integral of alpha from tfrom to tto
  double strain(double tfrom, double tto) const { return integral(tto) - integral(tfrom); }
  // the largest bulk and shear modulus of the table (the stiffest state, for the CFL limit)
  double bulk_max() const;
  double shear_max() const;

  bool empty() const { return t.empty(); }
  bool contains(double temp) const { return !t.empty() && temp >= t.front() && temp <= t.back(); }
  double tmin() const { return t.front(); }
  double tmax() const { return t.back(); }
  const std::string &file() const { return name; }
  void set_file(const std::string &f) { name = f; }

  // the columns, in run units (for restart files)
  const std::vector<double> &temperatures() const { return t; }
  const std::vector<double> &bulk_moduli() const { return k; }
  const std::vector<double> &shear_moduli() const { return g; }
  const std::vector<double> &alphas() const { return a; }

  // conversion factors of T, K, G and alpha from a unit style to SI; false for unit styles
  // the table does not support
  static bool si_factors(const std::string &units, std::vector<double> &f);

 private:
  std::vector<double> t, k, g, a, acum;
  std::string name;

  int segment(double temp) const;
  double lookup(const std::vector<double> &y, double temp) const;
  double integral(double temp) const;
};

}    // namespace LAMMPS_NS

#endif
