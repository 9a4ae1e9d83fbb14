/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The first sweep of the pair loop over atom i's neighbours: those inside the kernel
// support, r^2 < kcutsq h_ij^2 with h_ij = (h_i + h_j)/2, compacted in list order together
// with x_i - x_j, r^2 and h_ij (the columns the pair terms read contiguously).  The
// neighbour list holds the skin too (about 12 % of the entries in the reference block),
// which then costs nothing in the pair terms.  A scalar loop without a branch: an AVX-512
// form (gathers, one compare, compress into registers) was slower on AMD EPYC
// (doc/performance.md).

#ifndef LMP_TRIBO_SPH_NEIGH_H
#define LMP_TRIBO_SPH_NEIGH_H

namespace LAMMPS_NS {
namespace TriboSPH {

// where the compacted neighbours go; each array needs room for jnum entries.  R: double, or
// float for the mixed pass (computed in double, then rounded: x_i - x_j keeps its digits)
template <class R> struct Compacted {
  int *j;
  R *dx, *dy, *dz, *rsq, *h;
};

// x: positions (3 per atom); h: smoothing lengths with stride hstride; mask: NEIGHMASK.
// Returns the number of neighbours inside the support.
template <class R, class H>
inline int compact_neighbours(const int *jlist, int jnum, int mask, const double *x,
                              const H *h, int hstride, double xi, double yi, double zi,
                              double hi, double kcutsq, const Compacted<R> &out)
{
  int n = 0;
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & mask;
    const double dx = xi - x[3 * j], dy = yi - x[3 * j + 1], dz = zi - x[3 * j + 2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double hij = 0.5 * (hi + h[(long) hstride * j]);
    // the slot is taken over by the next entry unless this one is inside
    out.j[n] = j;
    out.dx[n] = static_cast<R>(dx);
    out.dy[n] = static_cast<R>(dy);
    out.dz[n] = static_cast<R>(dz);
    out.rsq[n] = static_cast<R>(rsq);
    out.h[n] = static_cast<R>(hij);
    n += (rsq < kcutsq * hij * hij);
  }
  return n;
}

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
