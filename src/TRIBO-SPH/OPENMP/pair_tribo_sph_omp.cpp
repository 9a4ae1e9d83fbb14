/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   OPENMP variant of pair tribo/sph (-sf omp, package omp N): the same pass, split over
   threads, each accumulating forces (LAMMPS's thread arrays), virial and the rates
   d rho/dt, du/dt, L into arrays of its own, summed afterwards.
------------------------------------------------------------------------- */

#include "pair_tribo_sph_omp.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "suffix.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairTriboSPHOMP::PairTriboSPHOMP(LAMMPS *lmp) :
    PairTriboSPH(lmp), ThrOMP(lmp, THR_PAIR), nmax_thr(0), nthr(0), tsum{}, tvirial(nullptr)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

PairTriboSPHOMP::~PairTriboSPHOMP()
{
  for (auto &t : tsum) memory->destroy(t);
  memory->destroy(tvirial);
}

/* ---------------------------------------------------------------------- */

void PairTriboSPHOMP::grow_thread_scratch()
{
  if (atom->nmax <= nmax_thr && comm->nthreads == nthr) return;
  nmax_thr = atom->nmax;
  nthr = comm->nthreads;
  for (auto &t : tsum) memory->destroy(t);
  memory->destroy(tvirial);
  memory->create(tvirial, nthr, 6, "tribo/sph/omp:tvirial");
  // every sum, also one that is off: the pass's switches may change between runs
  for (int c = 0; c < NSUMS; c++)
    memory->create(tsum[c], (bigint) nthr * nmax_thr * SUM_WIDTH[c], "tribo/sph/omp:tsum");
}

/* ---------------------------------------------------------------------- */

void PairTriboSPHOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  start_pass();
  grow_thread_scratch();

  const int nall = atom->nlocal + atom->nghost;
  const int nzero = force->newton_pair ? nall : atom->nlocal;
  const int inum = list->inum;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, nall, nzero, inum)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthr);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    // this thread's sums, zeroed; the global virial into its slot, the per-atom virial into
    // its slice of vatom (laid out per thread by Pair::ev_setup, zeroed by ev_setup_thr,
    // summed by reduce_thr)
    Accum acc = {thr->get_f(), {}, tvirial[tid], vflag_atom ? vatom + (bigint) tid * nall : nullptr};
    for (int c = 0; c < NSUMS; c++) {
      acc.sum[c] = tsum[c] + (bigint) tid * nmax_thr * SUM_WIDTH[c];
      if (sum_on(c))
        for (bigint k = 0; k < (bigint) nzero * SUM_WIDTH[c]; k++) acc.sum[c][k] = 0.0;
    }
    for (int k = 0; k < 6; k++) acc.virial[k] = 0.0;
    eval_range(ifrom, ito, acc);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (vflag_global)
    for (int t = 0; t < nthr; t++)
      for (int k = 0; k < 6; k++) virial[k] += tvirial[t][k];

  // the threads' sums, in thread order so that the result does not depend on timing
  double *sum[NSUMS];
  sum_arrays(sum);
  for (int c = 0; c < NSUMS; c++) {
    if (!sum_on(c)) continue;
    const int w = SUM_WIDTH[c];
    const double *t = tsum[c];
    double *out = sum[c];
    const bigint stride = (bigint) nmax_thr * w;
#if defined(_OPENMP)
#pragma omp parallel for LMP_DEFAULT_NONE LMP_SHARED(nzero, w, t, out, stride) schedule(static)
#endif
    for (int i = 0; i < nzero; i++)
      for (int k = 0; k < w; k++) {
        double s = 0.0;
        for (int th = 0; th < nthr; th++) s += t[th * stride + (bigint) w * i + k];
        out[(bigint) w * i + k] = s;
      }
  }

  finish_rates();
}

/* ---------------------------------------------------------------------- */

double PairTriboSPHOMP::memory_usage()
{
  double bytes = PairTriboSPH::memory_usage();
  for (int w : SUM_WIDTH) bytes += (double) nthr * nmax_thr * w * sizeof(double);
  return bytes;
}
