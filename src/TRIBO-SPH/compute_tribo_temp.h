/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(tribo/temp,ComputeTriboTemp);
// clang-format on
#else

#ifndef LMP_COMPUTE_TRIBO_TEMP_H
#define LMP_COMPUTE_TRIBO_TEMP_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class TriboThermalTable;

class ComputeTriboTemp : public Compute {
 public:
  ComputeTriboTemp(class LAMMPS *, int, char **);
  ~ComputeTriboTemp() override;
  void init() override;
  void compute_vector() override;

  enum { NONE, MASS, HEAT };

 protected:
  std::vector<std::string> names;
  std::vector<int> bits;
  int weight;
  const TriboThermalTable *table;    // fix tribo/heat's, for weight heat
};

}    // namespace LAMMPS_NS

#endif
#endif
