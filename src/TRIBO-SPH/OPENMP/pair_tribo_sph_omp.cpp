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
    PairTriboSPH(lmp), ThrOMP(lmp, THR_PAIR), nmax_thr(0), nthr(0), tdrho(nullptr),
    tdedt(nullptr), tlgrad(nullptr), tvirial(nullptr)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

PairTriboSPHOMP::~PairTriboSPHOMP()
{
  memory->destroy(tdrho);
  memory->destroy(tdedt);
  memory->destroy(tlgrad);
  memory->destroy(tvirial);
}

/* ---------------------------------------------------------------------- */

void PairTriboSPHOMP::grow_thread_scratch()
{
  if (atom->nmax <= nmax_thr && comm->nthreads == nthr) return;
  nmax_thr = atom->nmax;
  nthr = comm->nthreads;
  memory->destroy(tdrho);
  memory->destroy(tdedt);
  memory->destroy(tlgrad);
  memory->destroy(tvirial);
  memory->create(tvirial, nthr, 6, "tribo/sph/omp:tvirial");
  memory->create(tdrho, (bigint) nthr * nmax_thr, "tribo/sph/omp:tdrho");
  memory->create(tdedt, (bigint) nthr * nmax_thr, "tribo/sph/omp:tdedt");
  if (stress_flag) memory->create(tlgrad, (bigint) nthr * nmax_thr, 9, "tribo/sph/omp:tlgrad");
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
  const bool stress = stress_flag != 0;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, nall, nzero, inum, stress)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthr);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    double *d = tdrho + (bigint) tid * nmax_thr;
    double *e = tdedt + (bigint) tid * nmax_thr;
    double **l = stress ? tlgrad + (bigint) tid * nmax_thr : nullptr;
    for (int i = 0; i < nzero; i++) d[i] = e[i] = 0.0;
    if (stress)
      for (int i = 0; i < nzero; i++)
        for (int k = 0; k < 9; k++) l[i][k] = 0.0;

    // the global virial into this thread's slot, the per-atom virial into its slice of vatom
    // (laid out per thread by Pair::ev_setup, zeroed by ev_setup_thr, summed by reduce_thr)
    double *vir = tvirial[tid];
    for (int k = 0; k < 6; k++) vir[k] = 0.0;
    double **va = vflag_atom ? vatom + (bigint) tid * nall : nullptr;
    const Accum acc = {thr->get_f(), d, e, l, vir, va};
    eval_range(ifrom, ito, acc);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (vflag_global)
    for (int t = 0; t < nthr; t++)
      for (int k = 0; k < 6; k++) virial[k] += tvirial[t][k];

  // the threads' rates, summed in thread order so that the result does not depend on timing
#if defined(_OPENMP)
#pragma omp parallel for LMP_DEFAULT_NONE LMP_SHARED(nzero, stress) schedule(static)
#endif
  for (int i = 0; i < nzero; i++) {
    double sd = 0.0, se = 0.0, sl[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int t = 0; t < nthr; t++) {
      const bigint k = (bigint) t * nmax_thr + i;
      sd += tdrho[k];
      se += tdedt[k];
      if (stress)
        for (int c = 0; c < 9; c++) sl[c] += tlgrad[k][c];
    }
    drho[i] = sd;
    dedt[i] = se;
    if (stress)
      for (int c = 0; c < 9; c++) lgrad[i][c] = sl[c];
  }

  finish_rates();
}

/* ---------------------------------------------------------------------- */

double PairTriboSPHOMP::memory_usage()
{
  double bytes = PairTriboSPH::memory_usage();
  bytes += (double) nthr * nmax_thr * (2 + (stress_flag ? 9 : 0)) * sizeof(double);
  return bytes;
}
