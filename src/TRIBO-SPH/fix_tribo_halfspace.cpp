/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   An elastic half-space beneath the atoms of the group: they form a periodic nx x ny grid
   (the bottom layer of an SPH body), and the half-space's surface Green's function gives
   their force from their displacements, in Fourier space (the FFT method of Stanley and Kato
   1997; the coupling of a particle layer to a half-space of Campana and Muser 2006):
     E = 1/2 (A_c / N) sum_q u(q)^H K(q) u(q),   F_n = -dE/du_n,
   A_c the area of a grid cell, K(q) in tribo_sph_halfspace.h.  The transforms are FFTW-MPI's,
   over slabs of rows of x, as LAMMPS distributes its own FFTs over the ranks: each rank sends
   its atoms' values to the owners of their cells' rows and gets their forces back.
------------------------------------------------------------------------- */

#include "fix_tribo_halfspace.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "update.h"

#include <fftw3-mpi.h>

#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_2PI;
using MathConst::MY_PI;

// the restart layout: the grid and the material, the damping's work, then the conduction's
// settings and total, then (with conduct) the columns' temperatures
static constexpr int RESTART_HEAD = 14;
// the columns below each surface mode: beneath the bottom atoms' cells (half a spacing deep,
// the spacing sqrt(A_c)), volumes from a quarter spacing wide, 25 % wider each, down to
// about 5e4 spacings (a semi-infinite body for any run)
static constexpr int HEAT_VOLUMES = 48;
static constexpr double HEAT_FIRST = 0.25;
static constexpr double HEAT_GROWTH = 1.25;

/* ---------------------------------------------------------------------- */

FixTriboHalfspace::FixTriboHalfspace(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nx(0), ny(0), youngs(0.0), poisson(0.0), shear(0.0), depth(-1.0),
    tdamp(0.0), heat_on(0), hkappa(0.0), hrho(0.0), hcp(0.0), htemp(0.0), heat_power(0.0),
    cell{0.0, 0.0}, gridlo{0.0, 0.0}, origin{0.0, 0.0}, energy(0.0), fsum_local{0.0, 0.0, 0.0},
    umean(0.0), ianchor(-1), nmax(0), ilevel_respa(-1), fhs(nullptr),
    nrows(0), first_row(0), mreal(nullptr), treal(nullptr), hreal(nullptr), mspec(nullptr),
    tspec(nullptr), hspec(nullptr),
    plan_forward(nullptr), plan_backward(nullptr), plan_heat_forward(nullptr),
    plan_heat_backward(nullptr), hub(nullptr)
{
  // once per process (FFTW-MPI's planner state), before any plan
  static bool fftw_mpi_ready = false;
  if (!fftw_mpi_ready) {
    fftw_mpi_init();
    fftw_mpi_ready = true;
  }
  if (narg < 7) utils::missing_cmd_args(FLERR, "fix tribo/halfspace", error);
  nx = utils::inumeric(FLERR, arg[3], false, lmp);
  ny = utils::inumeric(FLERR, arg[4], false, lmp);
  if (nx < 1 || ny < 1)
    error->all(FLERR, "Fix tribo/halfspace grid {} x {}: both counts must be >= 1 (the atoms "
                      "of the group along x and along y)", nx, ny);
  youngs = utils::numeric(FLERR, arg[5], false, lmp);
  poisson = utils::numeric(FLERR, arg[6], false, lmp);
  if (!(youngs > 0.0)) error->all(FLERR, "Fix tribo/halfspace E must be > 0, got {}", youngs);
  if (!(poisson > -1.0 && poisson < 0.5))
    error->all(FLERR, "Fix tribo/halfspace nu must lie in (-1, 0.5) (0.5, incompressible, has "
                      "no uniaxial-strain modulus for the mean mode), got {}", poisson);
  shear = youngs / (2.0 * (1.0 + poisson));

  int iarg = 7;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "depth") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/halfspace depth", error);
      depth = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(depth > 0.0)) error->all(FLERR, "Fix tribo/halfspace depth must be > 0, got {}", depth);
      iarg += 2;
    } else if (strcmp(arg[iarg], "damp") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/halfspace damp", error);
      tdamp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tdamp < 0.0)
        error->all(FLERR, "Fix tribo/halfspace damp must be >= 0 (a time; 0: undamped), got {}",
                   tdamp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "conduct") == 0) {
      if (iarg + 5 > narg) utils::missing_cmd_args(FLERR, "fix tribo/halfspace conduct", error);
      hkappa = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      hrho = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      hcp = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      htemp = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
      if (!(hkappa > 0.0) || !(hrho > 0.0) || !(hcp > 0.0) || !(htemp >= 0.0))
        error->all(FLERR, "Fix tribo/halfspace conduct kappa rho cp T: kappa, rho and cp must "
                          "be > 0 and T >= 0, got {} {} {} {}", hkappa, hrho, hcp, htemp);
      heat_on = 1;
      iarg += 5;
    } else
      error->all(FLERR, "Unknown fix tribo/halfspace keyword '{}'", arg[iarg]);
  }
  if ((bigint) nx * ny > MAXSMALLINT / 6)
    error->all(FLERR, "Fix tribo/halfspace grid {} x {} is too large", nx, ny);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  peratom_flag = 1;
  size_peratom_cols = 4;
  peratom_freq = 1;
  restart_global = 1;
  propid = std::string(id) + "_ANCHOR";
  anchorname = std::string("tribo_hs_anchor_") + id;
}

/* ---------------------------------------------------------------------- */

FixTriboHalfspace::~FixTriboHalfspace()
{
  if (hub) hub->detach(this);
  destroy_plans();
  memory->destroy(fhs);
  TriboSPH::release_anchors(lmp, this, props, anchorname);
}

/* ----------------------------------------------------------------------
   the anchors (the atoms' positions where the half-space is unstrained) live in a fix
   property/atom: they migrate with the atoms and are in restart files
------------------------------------------------------------------------- */

void FixTriboHalfspace::post_constructor()
{
  ianchor = TriboSPH::ensure_anchors(lmp, this, props, "Fix tribo/halfspace", propid, anchorname);
}

/* ---------------------------------------------------------------------- */

int FixTriboHalfspace::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixTriboHalfspace::init()
{
  TriboSPH::require_timestep(lmp, "Fix tribo/halfspace");
  if (domain->triclinic)
    error->all(FLERR, "Fix tribo/halfspace needs an orthogonal box (its grid lies along x and y)");
  if (!domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, "Fix tribo/halfspace needs a box periodic in x and y (the half-space's "
                      "Green's function is that of a periodic surface)");
  ianchor = TriboSPH::custom_index(lmp, anchorname.c_str(), 4);
  ilevel_respa = TriboSPH::outer_respa_level(lmp);
  if (hub) hub->detach(this);
  hub = FixTriboSPH::find(lmp);
  if (hub) hub->attach(this);
  if (heat_on && (!hub || !atom->temperature_flag))
    error->all(FLERR, "Fix tribo/halfspace conduct needs fix tribo/sph and fix tribo/heat (the "
                      "temperatures of the group's atoms, and where their heat goes)");
}

/* ----------------------------------------------------------------------
   the group's anchors must form the grid: one atom per cell, all at the same offset within
   their cells; the modes' stiffness follows from the box
------------------------------------------------------------------------- */

void FixTriboHalfspace::check_grid()
{
  const double len[2] = {domain->xprd, domain->yprd};
  cell[0] = len[0] / nx;
  cell[1] = len[1] / ny;
  gridlo[0] = domain->boxlo[0];
  gridlo[1] = domain->boxlo[1];
  const double *lo = gridlo;
  double **anchor = atom->darray[ianchor];
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  // the offset of the anchors within their cells, in (-0.5, 0.5] cells
  double off_local[2] = {1.0, 1.0};
  bigint unset = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (anchor[i][3] == 0.0) {
      unset++;
      continue;
    }
    for (int d = 0; d < 2; d++) {
      const double s = (anchor[i][d] - lo[d]) / cell[d];
      double f = s - floor(s);
      if (f > 0.5) f -= 1.0;
      off_local[d] = MIN(off_local[d], f);
    }
  }
  bigint unset_all;
  MPI_Allreduce(&unset, &unset_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (unset_all > 0)
    error->all(FLERR, "Fix tribo/halfspace {}: {} atoms joined group {} after the fix was "
                      "defined and have no anchor; define the fix after the group is complete",
               id, unset_all, group->names[igroup]);
  double off[2];
  MPI_Allreduce(off_local, off, 2, MPI_DOUBLE, MPI_MIN, world);
  origin[0] = off[0] * cell[0];
  origin[1] = off[1] * cell[1];

  std::vector<int> count(nx * ny, 0);
  int offgrid = 0;
  tagint offtag = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < 2; d++) {
      const double s = (anchor[i][d] - lo[d] - origin[d]) / cell[d];
      if (fabs(s - floor(s + 0.5)) > 1.0e-6 && !offgrid) {
        offgrid = 1;
        offtag = atom->tag[i];
      }
    }
    count[cell_of(anchor[i])]++;
  }
  TriboSPH::check_atoms(lmp, FLERR, offgrid != 0, offtag,
                        fmt::format("fix tribo/halfspace {}: the atom does not lie on the {} x {} "
                                    "grid of cells {} x {} that the group's other atoms lie on",
                                    id, nx, ny, cell[0], cell[1]));
  MPI_Allreduce(MPI_IN_PLACE, count.data(), nx * ny, MPI_INT, MPI_SUM, world);
  int empty = 0, crowded = 0;
  for (const int c : count) {
    if (c == 0) empty++;
    if (c > 1) crowded++;
  }
  if (empty || crowded)
    error->all(FLERR, "Fix tribo/halfspace {}: group {} does not fill the {} x {} grid with one "
                      "atom per cell ({} cells empty, {} with more than one atom; the group has "
                      "{} atoms); give the counts of the group's atoms along x and y",
               id, group->names[igroup], nx, ny, empty, crowded, group->count(igroup));

  // this rank's rows of the transforms, and every row's owner
  const int nyc = ny / 2 + 1;
  const ptrdiff_t dims[2] = {nx, nyc};
  ptrdiff_t n0 = 0, start0 = 0;
  fftw_mpi_local_size_many(2, dims, 1, FFTW_MPI_DEFAULT_BLOCK, world, &n0, &start0);
  nrows = n0;
  first_row = start0;
  std::vector<long> firsts(comm->nprocs), counts(comm->nprocs);
  const long mine[2] = {first_row, nrows};
  std::vector<long> all(2 * comm->nprocs);
  MPI_Allgather(mine, 2, MPI_LONG, all.data(), 2, MPI_LONG, world);
  row_owner.assign(nx, -1);
  for (int r = 0; r < comm->nprocs; r++)
    for (long ix = all[2 * r]; ix < all[2 * r] + all[2 * r + 1]; ix++) row_owner[ix] = r;

  // the stiffness of this rank's modes of the half spectrum (r2c: the last index runs to
  // ny/2)
  kq.assign(nlocal_modes(), TriboSPH::HalfSpaceStiffness());
  const double mean_depth = depth > 0.0 ? depth : MAX(len[0], len[1]);
  for (long ix = first_row; ix < first_row + nrows; ix++) {
    const long kx = ix <= nx / 2 ? ix : ix - nx;
    for (int iy = 0; iy < nyc; iy++) {
      const double qx = MY_2PI * kx / len[0], qy = MY_2PI * iy / len[1];
      kq[(ix - first_row) * nyc + iy] = (kx == 0 && iy == 0)
          ? TriboSPH::halfspace_mean_stiffness(shear, poisson, mean_depth)
          : TriboSPH::halfspace_stiffness(shear, poisson, qx, qy, nx % 2 == 0 && ix == nx / 2,
                                          ny % 2 == 0 && iy == ny / 2);
    }
  }
  if (heat_on) {
    const double spacing = sqrt(cell[0] * cell[1]);
    column = TriboSPH::heat_column(hkappa, hrho * hcp, 0.5 * spacing, HEAT_FIRST * spacing,
                                   HEAT_GROWTH, HEAT_VOLUMES);
    // columns read from a restart file (all modes, in order) give this rank its own; those
    // of an earlier run stay; new ones start at the far field
    const size_t per_mode = (size_t) 2 * HEAT_VOLUMES;
    if (!tcol_file.empty()) {
      const auto begin = tcol_file.begin() + (ptrdiff_t) (first_row * nyc * per_mode);
      tcol.assign(begin, begin + (ptrdiff_t) (nlocal_modes() * per_mode));
      tcol_file.clear();
    } else if (tcol.size() != nlocal_modes() * per_mode) {
      tcol.assign(nlocal_modes() * per_mode, 0.0);
    }
  }
}

/* ---------------------------------------------------------------------- */

int FixTriboHalfspace::cell_of(const double *anchor) const
{
  int idx[2];
  const int n[2] = {nx, ny};
  for (int d = 0; d < 2; d++) {
    const double s = (anchor[d] - gridlo[d] - origin[d]) / cell[d];
    const long k = (long) floor(s + 0.5);
    idx[d] = (int) (((k % n[d]) + n[d]) % n[d]);
  }
  return idx[0] * ny + idx[1];
}

/* ----------------------------------------------------------------------
   FFTW-MPI plans over the slabs: the nfields displacement (and velocity) fields forward, the
   three traction fields back, and the temperatures both ways; FFTW_ESTIMATE, so that every
   run on the same ranks uses the same algorithm (and so the same rounding)
------------------------------------------------------------------------- */

void FixTriboHalfspace::make_plans()
{
  destroy_plans();
  const ptrdiff_t n[2] = {nx, ny};
  const ptrdiff_t dims[2] = {nx, ny / 2 + 1};
  auto slabs = [&](int howmany, double *&real, void *&spec) {
    ptrdiff_t n0, start0;
    const ptrdiff_t alloc =
        fftw_mpi_local_size_many(2, dims, howmany, FFTW_MPI_DEFAULT_BLOCK, world, &n0, &start0);
    real = fftw_alloc_real(2 * MAX(alloc, (ptrdiff_t) 1));
    spec = fftw_alloc_complex(MAX(alloc, (ptrdiff_t) 1));
  };
  const int nf = nfields();
  slabs(nf, mreal, mspec);
  slabs(3, treal, tspec);
  plan_forward = fftw_mpi_plan_many_dft_r2c(2, n, nf, FFTW_MPI_DEFAULT_BLOCK,
                                            FFTW_MPI_DEFAULT_BLOCK, mreal,
                                            (fftw_complex *) mspec, world, FFTW_ESTIMATE);
  plan_backward = fftw_mpi_plan_many_dft_c2r(2, n, 3, FFTW_MPI_DEFAULT_BLOCK,
                                             FFTW_MPI_DEFAULT_BLOCK, (fftw_complex *) tspec,
                                             treal, world, FFTW_ESTIMATE);
  if (heat_on) {
    slabs(1, hreal, hspec);
    plan_heat_forward = fftw_mpi_plan_dft_r2c_2d(nx, ny, hreal, (fftw_complex *) hspec, world,
                                                 FFTW_ESTIMATE);
    plan_heat_backward = fftw_mpi_plan_dft_c2r_2d(nx, ny, (fftw_complex *) hspec, hreal, world,
                                                  FFTW_ESTIMATE);
  }
  if (!plan_forward || !plan_backward || (heat_on && (!plan_heat_forward || !plan_heat_backward)))
    error->one(FLERR, "Fix tribo/halfspace {}: FFTW made no plan for the {} x {} grid", id, nx, ny);
}

void FixTriboHalfspace::destroy_plans()
{
  for (void *p : {plan_forward, plan_backward, plan_heat_forward, plan_heat_backward})
    if (p) fftw_destroy_plan((fftw_plan) p);
  plan_forward = plan_backward = plan_heat_forward = plan_heat_backward = nullptr;
  for (double *r : {mreal, treal, hreal})
    if (r) fftw_free(r);
  for (void *c : {mspec, tspec, hspec})
    if (c) fftw_free(c);
  mreal = treal = hreal = nullptr;
  mspec = tspec = hspec = nullptr;
}

/* ----------------------------------------------------------------------
   which rank's slab each of this rank's atoms of the group goes to (atoms migrate: once per
   step), and the cells the owners receive, in the order of the exchange
------------------------------------------------------------------------- */

void FixTriboHalfspace::route()
{
  const int nprocs = comm->nprocs;
  const int *mask = atom->mask;
  double **anchor = atom->darray[ianchor];
  std::vector<int> dest, cells;
  sendcounts.assign(nprocs, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int n = cell_of(anchor[i]);
    dest.push_back(row_owner[n / ny]);
    cells.push_back(n);
    sendcounts[dest.back()]++;
  }
  senddispls.assign(nprocs, 0);
  for (int r = 1; r < nprocs; r++) senddispls[r] = senddispls[r - 1] + sendcounts[r - 1];
  // the atoms in the order of their destinations
  send_atoms.assign(dest.size(), 0);
  std::vector<int> sendcells(dest.size()), next(senddispls);
  int k = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int slot = next[dest[k]]++;
    send_atoms[slot] = i;
    sendcells[slot] = cells[k++];
  }
  recvcounts.assign(nprocs, 0);
  MPI_Alltoall(sendcounts.data(), 1, MPI_INT, recvcounts.data(), 1, MPI_INT, world);
  recvdispls.assign(nprocs, 0);
  for (int r = 1; r < nprocs; r++) recvdispls[r] = recvdispls[r - 1] + recvcounts[r - 1];
  recv_cells.assign(recvdispls[nprocs - 1] + recvcounts[nprocs - 1], 0);
  MPI_Alltoallv(sendcells.data(), sendcounts.data(), senddispls.data(), MPI_INT,
                recv_cells.data(), recvcounts.data(), recvdispls.data(), MPI_INT, world);
}

/* ----------------------------------------------------------------------
   nval values per atom, in the order of send_atoms, to the slabs of their cells' owners
   (field f of cell n at the padded row-major place of (ix, iy), howmany fields per point);
   and back: nval fields of the slab at the cells received, to the atoms that sent them
------------------------------------------------------------------------- */

// the exchange's counts and displacements in values, nval per atom: to the slabs (back
// false) or from them (back true, the two sides swapped)
static void value_counts(int nval, bool back, const std::vector<int> &sendcounts,
                         const std::vector<int> &senddispls, const std::vector<int> &recvcounts,
                         const std::vector<int> &recvdispls, std::vector<int> (&out)[4])
{
  const std::vector<int> *in[4] = {&sendcounts, &senddispls, &recvcounts, &recvdispls};
  if (back) {
    std::swap(in[0], in[2]);
    std::swap(in[1], in[3]);
  }
  for (int k = 0; k < 4; k++) {
    out[k].resize(in[k]->size());
    for (size_t r = 0; r < in[k]->size(); r++) out[k][r] = nval * (*in[k])[r];
  }
}

void FixTriboHalfspace::to_slabs(int nval, const double *values, double *slab, int howmany)
{
  std::vector<int> c[4];
  value_counts(nval, false, sendcounts, senddispls, recvcounts, recvdispls, c);
  const auto &sc = c[0], &sd = c[1], &rc = c[2], &rd = c[3];
  recvbuf.resize((size_t) nval * recv_cells.size());
  MPI_Alltoallv(values, sc.data(), sd.data(), MPI_DOUBLE, recvbuf.data(), rc.data(), rd.data(),
                MPI_DOUBLE, world);
  const long nyr = 2 * (ny / 2 + 1);
  for (size_t k = 0; k < recv_cells.size(); k++) {
    const int n = recv_cells[k];
    const long place = ((n / ny - first_row) * nyr + n % ny) * howmany;
    for (int f = 0; f < nval; f++) slab[place + f] = recvbuf[k * nval + f];
  }
}

void FixTriboHalfspace::from_slabs(int nval, const double *slab, int howmany, double *values)
{
  std::vector<int> c[4];
  value_counts(nval, true, sendcounts, senddispls, recvcounts, recvdispls, c);
  const auto &sc = c[0], &sd = c[1], &rc = c[2], &rd = c[3];
  const long nyr = 2 * (ny / 2 + 1);
  recvbuf.resize((size_t) nval * recv_cells.size());
  for (size_t k = 0; k < recv_cells.size(); k++) {
    const int n = recv_cells[k];
    const long place = ((n / ny - first_row) * nyr + n % ny) * howmany;
    for (int f = 0; f < nval; f++) recvbuf[k * nval + f] = slab[place + f];
  }
  MPI_Alltoallv(recvbuf.data(), sc.data(), sd.data(), MPI_DOUBLE, values, rc.data(), rd.data(),
                MPI_DOUBLE, world);
}

/* ---------------------------------------------------------------------- */

void FixTriboHalfspace::setup(int vflag)
{
  check_grid();
  make_plans();
  TriboSPH::setup_post_force(lmp, this, vflag, ilevel_respa);
}

void FixTriboHalfspace::min_setup(int vflag)
{
  check_grid();
  make_plans();
  min_post_force(vflag);
}

void FixTriboHalfspace::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ----------------------------------------------------------------------
   the damping's power is booked as dissipated work, once per step
------------------------------------------------------------------------- */

void FixTriboHalfspace::post_force(int /*vflag*/)
{
  compute_forces();
  if (heat_on) conduct();
}

void FixTriboHalfspace::min_post_force(int /*vflag*/)
{
  compute_forces();
}

/* ----------------------------------------------------------------------
   the atoms' displacements (and velocities) to the slabs, the traction of every local mode,
   and the forces back to the atoms; the energy and the damping's power summed over the ranks
------------------------------------------------------------------------- */

void FixTriboHalfspace::compute_forces()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(fhs);
    memory->create(fhs, nmax, 4, "tribo/halfspace:fhs");
    array_atom = fhs;
  }
  // no damping in a minimisation: its energy must be the gradient's
  const bool damped = tdamp > 0.0 && update->whichflag != 2;
  const int nf = nfields();
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const imageint *image = atom->image;
  double **anchor = atom->darray[ianchor];

  route();
  const size_t nsend = send_atoms.size();
  sendbuf.resize(nsend * nf);
  for (size_t k = 0; k < nsend; k++) {
    const int i = send_atoms[k];
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    for (int c = 0; c < 3; c++) sendbuf[k * nf + c] = xu[c] - anchor[i][c];
    if (nf == 6)
      for (int c = 0; c < 3; c++) sendbuf[k * nf + 3 + c] = damped ? v[i][c] : 0.0;
  }
  to_slabs(nf, sendbuf.data(), mreal, nf);
  fftw_execute((fftw_plan) plan_forward);

  // the traction of each mode, the elastic energy and the damping's dissipation (Parseval:
  // the half spectrum counts its inner columns twice)
  const int nyc = ny / 2 + 1;
  const double nreal = (double) nx * ny;
  const double scale = cell[0] * cell[1] / nreal;    // A_c / N: force per traction per mode
  auto *spec = reinterpret_cast<double(*)[2]>(mspec);
  auto *tr = reinterpret_cast<double(*)[2]>(tspec);
  double sums[3] = {0.0, 0.0, 0.0};    // energy x 2 / scale, dissipation, mean u_z x N
  const long nm = nlocal_modes();
  for (long m = 0; m < nm; m++) {
    const int iy = (int) (m % nyc);
    const double w = (iy == 0 || (ny % 2 == 0 && iy == ny / 2)) ? 1.0 : 2.0;
    double u[3][2], t[3][2];
    for (int k = 0; k < 3; k++)
      for (int c = 0; c < 2; c++) u[k][c] = spec[m * nf + k][c];
    if (first_row == 0 && m == 0) sums[2] = u[2][0];
    TriboSPH::halfspace_traction(kq[m], u, t);
    for (int k = 0; k < 3; k++) sums[0] += w * (u[k][0] * t[k][0] + u[k][1] * t[k][1]);
    if (nf == 6) {
      double ud[3][2], td[3][2];
      for (int k = 0; k < 3; k++)
        for (int c = 0; c < 2; c++) ud[k][c] = spec[m * nf + 3 + k][c];
      TriboSPH::halfspace_traction(kq[m], ud, td);
      for (int k = 0; k < 3; k++) {
        sums[1] += w * (ud[k][0] * td[k][0] + ud[k][1] * td[k][1]);
        for (int c = 0; c < 2; c++) t[k][c] += tdamp * td[k][c];
      }
    }
    for (int k = 0; k < 3; k++)
      for (int c = 0; c < 2; c++) tr[m * 3 + k][c] = -scale * t[k][c];
  }
  fftw_execute((fftw_plan) plan_backward);
  MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  energy = 0.5 * scale * sums[0];
  umean = sums[2] / nreal;
  const double power_dissipated = tdamp * scale * sums[1];

  std::vector<double> force(nsend * 3);
  from_slabs(3, treal, 3, force.data());
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(mask[i] & groupbit)) fhs[i][0] = fhs[i][1] = fhs[i][2] = fhs[i][3] = 0.0;
  fsum_local[0] = fsum_local[1] = fsum_local[2] = 0.0;
  for (size_t k = 0; k < nsend; k++) {
    const int i = send_atoms[k];
    fhs[i][3] = 0.0;
    for (int c = 0; c < 3; c++) {
      fhs[i][c] = force[k * 3 + c];
      f[i][c] += fhs[i][c];
      fsum_local[c] += fhs[i][c];
    }
  }
  if (update->whichflag != 2) damp_work.add(power_dissipated, update->dt, update->setupflag != 0);
}

/* ----------------------------------------------------------------------
   heat into the half-space: the surface temperatures (the group's atoms, above the far
   field) to the slabs, one backward-Euler step of every local mode's column (none at the
   setup, whose flux is that of the columns as they are), and each atom's share of the flux
   back; the heat leaves the atoms through the hub's external heat power.  The atoms are
   routed as for the forces of this step
------------------------------------------------------------------------- */

void FixTriboHalfspace::conduct()
{
  const int nyc = ny / 2 + 1;
  const double nreal = (double) nx * ny;
  const double *temp = atom->temperature;
  const size_t nsend = send_atoms.size();
  sendbuf.resize(nsend);
  for (size_t k = 0; k < nsend; k++) sendbuf[k] = temp[send_atoms[k]] - htemp;
  to_slabs(1, sendbuf.data(), hreal, 1);
  fftw_execute((fftw_plan) plan_heat_forward);

  auto *spec = reinterpret_cast<double(*)[2]>(hspec);
  const bool advance = !update->setupflag;
  const double dt = update->dt;
  auto *t = reinterpret_cast<double(*)[2]>(tcol.data());
  std::vector<double> scratch(HEAT_VOLUMES);
  const double len[2] = {cell[0] * nx, cell[1] * ny};
  double power = 0.0;
  const long nm = nlocal_modes();
  for (long m = 0; m < nm; m++) {
    const long ix = first_row + m / nyc;
    const int iy = (int) (m % nyc);
    const long kx = ix <= nx / 2 ? ix : ix - nx;
    const double qx = MY_2PI * kx / len[0], qy = MY_2PI * iy / len[1];
    double(*tm)[2] = t + m * HEAT_VOLUMES;
    double flux[2];
    if (advance) {
      TriboSPH::heat_column_step(column, qx * qx + qy * qy, dt, spec[m], tm, scratch.data(), flux);
    } else {
      for (int r = 0; r < 2; r++) flux[r] = hkappa * (spec[m][r] - tm[0][r]) / column.dist[0];
    }
    // flux per mode back to the sites: the area of a cell over N (c2r is unnormalised)
    for (int r = 0; r < 2; r++) spec[m][r] = flux[r] * cell[0] * cell[1] / nreal;
    if (ix == 0 && iy == 0) power = spec[m][0] * nreal;
  }
  fftw_execute((fftw_plan) plan_heat_backward);
  MPI_Allreduce(&power, &heat_power, 1, MPI_DOUBLE, MPI_SUM, world);

  std::vector<double> p(nsend);
  from_slabs(1, hreal, 1, p.data());
  double *qext = hub->heat_power();
  for (size_t k = 0; k < nsend; k++) {
    const int i = send_atoms[k];
    fhs[i][3] = p[k];
    qext[i] -= p[k];
  }
  heat_total.add(heat_power, dt, update->setupflag != 0);
}

/* ----------------------------------------------------------------------
   the half-space's elastic energy (every rank holds the whole grid, so every rank knows it)
------------------------------------------------------------------------- */

double FixTriboHalfspace::compute_scalar()
{
  return energy;
}

/* ----------------------------------------------------------------------
   1-3: the half-space's total force on the group, 4: its elastic energy, 5: the work the
   damping dissipated, 6: the mean normal displacement of the grid, 7: the heat that went
   into the half-space, 8: its power in the last step
------------------------------------------------------------------------- */

double FixTriboHalfspace::compute_vector(int n)
{
  if (n == 6) return heat_total.total;
  if (n == 7) return heat_power;
  if (n == 3) return energy;
  if (n == 4) return damp_work.total;
  if (n == 5) return umean;
  double all;
  MPI_Allreduce(&fsum_local[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   the modes' highest frequency over the owned atoms of the group: the largest eigenvalue of
   K, 2 G q_max, times the cell's area, per atom mass
------------------------------------------------------------------------- */

double FixTriboHalfspace::spring_frequency_local() const
{
  if (cell[0] <= 0.0) return 0.0;
  const double qx = nx > 1 ? MY_PI / cell[0] : 0.0, qy = ny > 1 ? MY_PI / cell[1] : 0.0;
  const double qmax = sqrt(qx * qx + qy * qy);
  const double kmax = 2.0 * shear * qmax * cell[0] * cell[1];
  double mmin = 1.0e300;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mmin = MIN(mmin, TriboSPH::atom_mass(atom, i));
  return mmin < 1.0e300 ? sqrt(kmax / mmin) : 0.0;
}

/* ----------------------------------------------------------------------
   the grid and the half-space go with the damping's running total, so that a fix defined
   with another grid or material does not take them as its own
------------------------------------------------------------------------- */

void FixTriboHalfspace::write_restart(FILE *fp)
{
  std::vector<double> list(RESTART_HEAD, 0.0);
  list[0] = nx;
  list[1] = ny;
  list[2] = youngs;
  list[3] = poisson;
  damp_work.pack(&list[4]);
  list[7] = heat_on;
  list[8] = hkappa;
  list[9] = hrho * hcp;
  list[10] = htemp;
  heat_total.pack(&list[11]);
  if (heat_on) {
    // every rank's columns, in the order of their modes (the ranks' rows ascend with rank)
    const int mine = (int) tcol.size();
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    for (int r = 1; r < comm->nprocs; r++) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<double> all(comm->me == 0 ? displs.back() + counts.back() : 0);
    MPI_Gatherv(tcol.data(), mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                MPI_DOUBLE, 0, world);
    list.insert(list.end(), all.begin(), all.end());
  }
  if (comm->me != 0) return;
  const int size = (int) (list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixTriboHalfspace::restart(char *buf)
{
  const auto *list = (double *) buf;
  if ((int) list[0] != nx || (int) list[1] != ny || list[2] != youngs || list[3] != poisson)
    error->all(FLERR, "Fix tribo/halfspace {}: the restart file holds a half-space on a {} x {} "
                      "grid with E {} and nu {}, but this fix has {} x {}, E {} and nu {}. Define "
                      "the fix as it was written, or under another ID", id, (int) list[0],
               (int) list[1], list[2], list[3], nx, ny, youngs, poisson);
  if ((int) list[7] != heat_on ||
      (heat_on && (list[8] != hkappa || list[9] != hrho * hcp || list[10] != htemp)))
    error->all(FLERR, "Fix tribo/halfspace {}: the restart file holds a half-space {} but this "
                      "fix {}; its temperatures would be read as another body's. Define the fix "
                      "with the conduct settings it was written with", id,
               list[7] != 0.0 ? fmt::format("that conducts (kappa {}, rho cp {}, T {})", list[8],
                                            list[9], list[10])
                              : std::string("that does not conduct"),
               heat_on ? fmt::format("conducts with kappa {}, rho cp {}, T {}", hkappa,
                                     hrho * hcp, htemp)
                       : std::string("does not conduct"));
  damp_work.unpack(list + 4);
  heat_total.unpack(list + 11);
  if (heat_on) {
    // all modes' columns; setup takes this rank's
    const size_t ncol = (size_t) 2 * HEAT_VOLUMES * ncomplex();
    tcol_file.assign(list + RESTART_HEAD, list + RESTART_HEAD + ncol);
  }
}

/* ---------------------------------------------------------------------- */

double FixTriboHalfspace::memory_usage()
{
  const double slab = (double) nlocal_modes() * 2 * (nfields() + 3 + (heat_on ? 1 : 0));
  return (double) nmax * 4 * sizeof(double) + 2.0 * slab * sizeof(double) +
      (double) (tcol.size() + sendbuf.size() + recvbuf.size()) * sizeof(double) +
      (double) kq.size() * sizeof(TriboSPH::HalfSpaceStiffness);
}
