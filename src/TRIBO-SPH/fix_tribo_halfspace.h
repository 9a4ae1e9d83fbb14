/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/halfspace,FixTriboHalfspace);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_HALFSPACE_H
#define LMP_FIX_TRIBO_HALFSPACE_H

#include "fix.h"
#include "fix_tribo_sph.h"
#include "tribo_sph_halfspace.h"
#include "tribo_sph_util.h"

#include <vector>

namespace LAMMPS_NS {

class FixTriboHalfspace : public Fix, public TriboSPH::HubClient {
 public:
  FixTriboHalfspace(class LAMMPS *, int, char **);
  ~FixTriboHalfspace() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  void release_hub() override { hub = nullptr; }
  const char *client_name() const override { return "Fix tribo/halfspace"; }
  double spring_frequency_local() const override;

 protected:
  int nx, ny;                 // the grid of the group's atoms (one atom per cell)
  double youngs, poisson, shear;
  double depth;               // of the layer whose stiffness the mean mode gets
  double tdamp;               // Kelvin-Voigt time of the damped modes (0: undamped)
  int heat_on;                // the half-space conducts heat (keyword conduct)
  double hkappa, hrho, hcp, htemp;    // its conductivity, density, heat capacity, far field
  double heat_power;          // heat into the half-space in the last step (power)
  TriboSPH::RunningTotal heat_total;
  TriboSPH::HeatColumn column;
  std::vector<double> tcol;   // the columns' temperatures below T_far: 2 nz per local mode
  std::vector<double> tcol_file;    // all of them, as a restart file holds them
  double cell[2];             // grid spacing (length)
  double gridlo[2];           // the box's lower corner when the grid was set up
  double origin[2];           // the grid's offset from it, from the atoms' anchors
  double energy, fsum_local[3], umean;    // energy and umean: of the whole grid
  TriboSPH::RunningTotal damp_work;
  int ianchor, nmax, ilevel_respa;
  double **fhs;               // per atom: the half-space's force (elastic and damping), heat power
  std::vector<TriboSPH::HalfSpaceStiffness> kq;    // per local mode of the half spectrum
  // the transforms' slabs (FFTW-MPI): this rank's rows of x, and each row's owner
  long nrows, first_row;
  std::vector<int> row_owner;
  // the exchange of the group's atoms' values with the owners of their cells' rows
  std::vector<int> sendcounts, senddispls, recvcounts, recvdispls, send_atoms, recv_cells;
  std::vector<double> sendbuf, recvbuf;
  // padded real slabs and their half spectra: the displacements (and velocities), the
  // traction, the temperatures; fields interleaved (FFTW-MPI's howmany layout)
  double *mreal, *treal, *hreal;
  void *mspec, *tspec, *hspec;
  void *plan_forward, *plan_backward, *plan_heat_forward, *plan_heat_backward;
  FixTriboSPH *hub;
  std::string propid, anchorname;
  TriboSPH::PropertyFixes props;

  int nfields() const { return tdamp > 0.0 ? 6 : 3; }
  int ncomplex() const { return nx * (ny / 2 + 1); }
  long nlocal_modes() const { return nrows * (ny / 2 + 1); }
  void make_plans();
  void destroy_plans();
  void route();
  void to_slabs(int nval, const double *values, double *slab, int howmany);
  void from_slabs(int nval, const double *slab, int howmany, double *values);
  void check_grid();
  int cell_of(const double *anchor) const;
  void compute_forces();
  void conduct();
};

}    // namespace LAMMPS_NS

#endif
#endif
