/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(tribo/sph/omp,PairTriboSPHOMP);
// clang-format on
#else

#ifndef LMP_PAIR_TRIBO_SPH_OMP_H
#define LMP_PAIR_TRIBO_SPH_OMP_H

#include "pair_tribo_sph.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class PairTriboSPHOMP : public PairTriboSPH, public ThrOMP {
 public:
  PairTriboSPHOMP(class LAMMPS *);
  ~PairTriboSPHOMP() override;
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  int nmax_thr, nthr;
  double *tsum[NSUMS];    // per-thread copies of the pass's sums, nthr x nmax x SUM_WIDTH
  double **tvirial;                   // per-thread global virial
  void grow_thread_scratch();
};

}    // namespace LAMMPS_NS

#endif
#endif
