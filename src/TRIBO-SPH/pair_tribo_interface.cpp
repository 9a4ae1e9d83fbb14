/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Anisotropic interface springs between slider and substrate, for r < r0:
   - form paper, eq. (6) of Le Van Sang et al.: F_i^a = -k_a (r - r0) r^a / r.  It has no
     potential (its curl is not zero unless kx = ky = kz): over a closed path it does work.
   - form conservative: U = 1/2 (r0 - r)^2 sum_a k_a (r^a)^2 / r^2, F = -grad U, tallied as
     energy; a state function, so its work is stored and given back, never heat.
   An optional dashpot, F_i = -c_n (v_ij . n) n - c_t (v_ij - (v_ij . n) n) within r0, damps
   the relative motion of the pair; its work is >= 0.  With noise, its random partner (the
   fluctuation-dissipation theorem at the pair's temperature) acts beside it.
   Friction heat, shared half and half by the two atoms of a pair:
   - work: all the work of the springs and the dashpot on the relative motion, -F . v_ij (of
     either sign with the paper's springs; the paper's rule);
   - slip: the positive part of the springs' tangential power, plus the dashpot's work;
   - dissipation: the dashpot's work (and the energy its noise puts in, taken out): >= 0 in
     every pair and step without noise; the second law with the conservative springs.
------------------------------------------------------------------------- */

#include "pair_tribo_interface.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "tribo_sph_contact.h"
#include "tribo_sph_dispatch.h"
#include "tribo_sph_kernel.h"
#include "tribo_sph_physics.h"
#include "tribo_sph_random.h"
#include "tribo_sph_util.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using TriboSPH::atom_mass;

/* ---------------------------------------------------------------------- */

PairTriboInterface::PairTriboInterface(LAMMPS *lmp) :
    Pair(lmp), form(FORM_PAPER), heat_rule(HEAT_WORK), conduction_flag(0), dash_n(0.0),
    dash_t(0.0), noise_seed(0), kx(nullptr), ky(nullptr), kz(nullptr), r0(nullptr), cut(nullptr),
    nmax(0), fint(nullptr), qint(nullptr), ncontact(nullptr), nnegative(0.0), cond_on(0),
    dash_dtmax(1.0e300), single_warned(false), fix_sph(nullptr)
{
  restartinfo = 1;
  writedata = 1;
  // the dashpot and its noise are not pairwise functions of the positions: the virial is tallied
  // pair by pair
  no_virial_fdotr_compute = 1;
  comm_reverse = 0;
  for (int w : SUM_WIDTH) comm_reverse += w;
  // compute pair tribo/interface: [1] friction power, [2] friction heat so far, [3] pair-steps
  // that booked negative heat so far
  nextra = 3;
  pvector = new double[nextra];
  // single(): the three components of the springs' force
  single_extra = 3;
  svector = new double[single_extra];
}

/* ---------------------------------------------------------------------- */

PairTriboInterface::~PairTriboInterface()
{
  if (copymode) return;
  if (fix_sph) fix_sph->detach(this);
  delete[] pvector;
  delete[] svector;
  memory->destroy(fint);
  memory->destroy(qint);
  memory->destroy(ncontact);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kx);
    memory->destroy(ky);
    memory->destroy(kz);
    memory->destroy(r0);
    memory->destroy(cut);
  }
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(kx, np1, np1, "pair:kx");
  memory->create(ky, np1, np1, "pair:ky");
  memory->create(kz, np1, np1, "pair:kz");
  memory->create(r0, np1, np1, "pair:r0");
  memory->create(cut, np1, np1, "pair:cut");
}

/* ----------------------------------------------------------------------
   pair_style tribo/interface [form paper|conservative] [heat work|slip|dissipation|none]
                              [conduction yes|no] [dashpot cn ct] [noise seed]
------------------------------------------------------------------------- */

void PairTriboInterface::settings(int narg, char **arg)
{
  form = FORM_PAPER;
  heat_rule = -1;
  conduction_flag = 0;
  dash_n = dash_t = 0.0;
  noise_seed = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "form") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style tribo/interface form", error);
      if (strcmp(arg[iarg + 1], "paper") == 0)
        form = FORM_PAPER;
      else if (strcmp(arg[iarg + 1], "conservative") == 0)
        form = FORM_CONSERVATIVE;
      else
        error->all(FLERR, "Pair style tribo/interface form must be 'paper' or 'conservative', "
                          "got '{}'", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "heat") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style tribo/interface heat", error);
      if (strcmp(arg[iarg + 1], "work") == 0)
        heat_rule = HEAT_WORK;
      else if (strcmp(arg[iarg + 1], "slip") == 0)
        heat_rule = HEAT_SLIP;
      else if (strcmp(arg[iarg + 1], "dissipation") == 0)
        heat_rule = HEAT_DISSIPATION;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        heat_rule = HEAT_NONE;
      else
        error->all(FLERR, "Pair style tribo/interface heat must be 'work', 'slip', "
                          "'dissipation' or 'none', got '{}'", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "conduction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style tribo/interface conduction", error);
      conduction_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dashpot") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "pair_style tribo/interface dashpot", error);
      dash_n = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      dash_t = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(dash_n >= 0.0 && dash_t >= 0.0 && std::isfinite(dash_n) && std::isfinite(dash_t)))
        error->all(FLERR, "Pair style tribo/interface dashpot cn ct must be finite and >= 0 "
                          "(force/velocity), got {} {}", dash_n, dash_t);
      iarg += 3;
    } else if (strcmp(arg[iarg], "noise") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style tribo/interface noise", error);
      noise_seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (noise_seed <= 0)
        error->all(FLERR, "Pair style tribo/interface noise seed must be a positive integer, "
                          "got {}", noise_seed);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown pair style tribo/interface keyword '{}'", arg[iarg]);
  }
  // the springs of the paper book their work by default (the paper's rule), the conservative
  // ones store it: only dissipation is heat
  if (heat_rule < 0) heat_rule = (form == FORM_PAPER) ? HEAT_WORK : HEAT_DISSIPATION;
  if (form == FORM_CONSERVATIVE && (heat_rule == HEAT_WORK || heat_rule == HEAT_SLIP))
    error->all(FLERR, "Pair style tribo/interface form conservative stores the springs' work as "
                      "potential energy: heat '{}' would book it as heat too; use heat "
                      "dissipation (or none)", heat_rule == HEAT_WORK ? "work" : "slip");
  if (noise_seed && dash_n == 0.0 && dash_t == 0.0)
    error->all(FLERR, "Pair style tribo/interface noise is the random partner of the dashpot: "
                      "give 'dashpot cn ct' with cn or ct > 0");
  if (noise_seed && heat_rule != HEAT_DISSIPATION && heat_rule != HEAT_NONE)
    error->all(FLERR, "Pair style tribo/interface noise needs heat dissipation (or none): the "
                      "energy the noise puts in is taken out of the dissipation's heat");
}

/* ----------------------------------------------------------------------
   pair_coeff I J kx ky kz r0
------------------------------------------------------------------------- */

void PairTriboInterface::coeff(int narg, char **arg)
{
  if (narg != 6)
    error->all(FLERR, "Pair coeff tribo/interface takes 'I J kx ky kz r0', got {} arguments", narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double kx_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double ky_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double kz_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double r0_one = utils::numeric(FLERR, arg[5], false, lmp);
  if (kx_one < 0.0 || ky_one < 0.0 || kz_one < 0.0)
    error->all(FLERR, "Pair coeff tribo/interface stiffnesses kx ky kz must be >= 0, got {} {} {}",
               kx_one, ky_one, kz_one);
  if (r0_one <= 0.0)
    error->all(FLERR, "Pair coeff tribo/interface cutoff r0 must be > 0, got {}", r0_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kx[i][j] = kx_one;
      ky[i][j] = ky_one;
      kz[i][j] = kz_one;
      r0[i][j] = r0_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (tribo/interface)");
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::init_style()
{
  if (!comm->ghost_velocity && heat_rule != HEAT_NONE)
    error->all(FLERR, "Pair style tribo/interface needs the velocities of ghost atoms for the "
                      "friction heat: use 'comm_modify vel yes' (or 'heat none')");
  if (!comm->ghost_velocity && (dash_n > 0.0 || dash_t > 0.0))
    error->all(FLERR, "Pair style tribo/interface dashpot needs the velocities of ghost atoms: "
                      "use 'comm_modify vel yes'");

  // the friction heat and contact conduction go to fix tribo/sph where there is one; without
  // it the springs act alone (forces, and the friction heat's running total).  Contact
  // conduction needs the hub here; its other partners (pair tribo/sph, fix tribo/heat) the hub
  // checks at setup, once every style is initialised
  fix_sph = FixTriboSPH::find(lmp);
  cond_on = conduction_flag;
  if (cond_on && !fix_sph)
    error->all(FLERR, "Pair style tribo/interface conduction yes needs pair style tribo/sph, "
                      "fix tribo/sph and fix tribo/heat");
  if (noise_seed && !fix_sph)
    error->all(FLERR, "Pair style tribo/interface noise needs fix tribo/sph and fix tribo/heat "
                      "(the temperatures of the pairs, and where the heat goes)");
  if (noise_seed && !atom->tag_enable)
    error->all(FLERR, "Pair style tribo/interface noise needs atom IDs (its random numbers are "
                      "keyed by them)");
  if (fix_sph) {
    fix_sph->attach(this);
    fix_sph->set_contact_conduction(this, cond_on != 0);
    fix_sph->set_temperature_reader(this, noise_seed != 0);
  }
  neighbor->add_request(this);
  kmax.assign(atom->ntypes + 1, 0.0);    // (init_one sets it)
}

/* ----------------------------------------------------------------------
   the springs' frequency for the hub's time step, from the contacts of the last force pass
------------------------------------------------------------------------- */

double PairTriboInterface::spring_frequency_local() const
{
  if (!ncontact || kmax.empty()) return 0.0;
  return TriboSPH::spring_frequency_local(atom, ncontact, kmax);
}

/* ----------------------------------------------------------------------
   springs act within r0; contact conduction (optional) within the SPH kernel's range
------------------------------------------------------------------------- */

double PairTriboInterface::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair style tribo/interface: coefficients for types {} {} are not set "
                      "(no mixing: the springs exist only where you ask for them)", i, j);
  cut[i][j] = r0[i][j];
  // every sub-style of a hybrid has run init_style by now: pair tribo/sph has handed the hub
  // its material (without it the hub stops the run at setup)
  if (cond_on && fix_sph->has_materials()) {
    const double hmax = MAX(fix_sph->hlimit(i), fix_sph->hlimit(j));
    cut[i][j] = MAX(cut[i][j], fix_sph->kernel_cutoff() * hmax);
  }
  kx[j][i] = kx[i][j];
  ky[j][i] = ky[i][j];
  kz[j][i] = kz[i][j];
  const double kij = MAX(kx[i][j], MAX(ky[i][j], kz[i][j]));
  kmax[i] = MAX(kmax[i], kij);
  kmax[j] = MAX(kmax[j], kij);
  r0[j][i] = r0[i][j];
  cut[j][i] = cut[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::grow_scratch()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->destroy(fint);
  memory->destroy(qint);
  memory->destroy(ncontact);
  memory->create(fint, nmax, 3, "tribo/interface:fint");
  memory->create(qint, nmax, "tribo/interface:qint");
  memory->create(ncontact, nmax, "tribo/interface:ncontact");
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_scratch();

  const int nall = atom->nlocal + atom->nghost;
  const int nzero = force->newton_pair ? nall : atom->nlocal;
  double *sum[NSUMS];
  sum_arrays(sum);
  for (int s = 0; s < NSUMS; s++) std::fill(sum[s], sum[s] + (bigint) SUM_WIDTH[s] * nzero, 0.0);

  // one instantiation per combination of tallying, newton, heat rule, conduction and form
  const int key =
      ((((evflag ? 1 : 0) * 2 + (force->newton_pair ? 1 : 0)) * NRULES + heat_rule) * 2 +
       (cond_on ? 1 : 0)) * 2 + form;
  double mine[2] = {0.0, 0.0};    // friction power and negative-heat pairs owned here
  TriboSPH::dispatch<16 * NRULES>(key, [&](auto k) {
    constexpr int K = decltype(k)::value;
    eval<K / (8 * NRULES), (K / (4 * NRULES)) % 2, (K / 4) % NRULES, (K / 2) % 2, K % 2>(mine);
  });
  if (force->newton_pair) comm->reverse_comm(this);
  if (update->setupflag && (dash_n > 0.0 || dash_t > 0.0)) check_dashpot_step();
  if (fix_sph) {
    double *q = fix_sph->heat_power();
    for (int i = 0; i < atom->nlocal; i++) q[i] += qint[i];
  }

  // running totals of the friction heat and of the pairs that booked negative heat
  double all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  qtotal.add(all[0], update->dt, update->setupflag);
  if (!update->setupflag) nnegative += all[1];
  // compute pair sums pvector over the ranks
  pvector[0] = mine[0];
  pvector[1] = (comm->me == 0) ? qtotal.total : 0.0;
  pvector[2] = (comm->me == 0) ? nnegative : 0.0;
}

/* ----------------------------------------------------------------------
   the dashpot is an explicit damping: dv/dt = -M^-1 C v, with C summing c (the larger of cn
   and ct) over each atom's contacts.  Its largest rate is at most 2 c n_i / m_i (Gershgorin,
   n_i contacts of atom i), and fix tribo/sph's predictor-corrector damps a rate lambda
   stably for lambda dt < 1 (fix nve: 2).  Checked at the setup of each run, from the contacts
   of that moment: a warning that names the dashpot where the time step exceeds the limit
------------------------------------------------------------------------- */

void PairTriboInterface::check_dashpot_step()
{
  const double c = MAX(dash_n, dash_t);
  double mine = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (ncontact[i] > 0.0) mine = MAX(mine, 2.0 * c * ncontact[i] / atom_mass(atom, i));
  double rate;
  MPI_Allreduce(&mine, &rate, 1, MPI_DOUBLE, MPI_MAX, world);
  dash_dtmax = (rate > 0.0) ? 1.0 / rate : 1.0e300;
  if (comm->me != 0 || rate == 0.0) return;
  utils::logmesg(lmp, "Pair style tribo/interface: dashpot {} {} limits the time step to about "
                      "{:.6g} (time step {:.6g})\n", dash_n, dash_t, dash_dtmax, update->dt);
  if (update->dt > dash_dtmax)
    error->warning(FLERR, "Pair style tribo/interface: time step {:.6g} exceeds the stability "
                          "limit {:.6g} of the dashpot {} {}; lower the dashpot below {:.6g} or "
                          "the time step below {:.6g}", update->dt, dash_dtmax, dash_n, dash_t,
                   c * dash_dtmax / update->dt, dash_dtmax);
}

/* ----------------------------------------------------------------------
   adds to sums[0] the friction power of the pairs owned here, to sums[1] the number of those
   that booked negative heat
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON, int RULE, int COND, int FORM>
void PairTriboInterface::eval(double *sums)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // what fix tribo/sph communicated: density, temperature, conductivity, smoothing length
  const double *rho = COND ? fix_sph->density() : nullptr;
  const double *temp = atom->temperature;
  const double *kappa = COND ? fix_sph->conductivity() : nullptr;
  const double *hlen = COND ? fix_sph->smoothing_length() : nullptr;
  const double kcut = COND ? fix_sph->kernel_cutoff() : 0.0;
  const double eps = COND ? fix_sph->regulariser() : 0.0;
  // loop-invariant, predicted once: the dashpot and its noise
  const bool dashpot = dash_n > 0.0 || dash_t > 0.0;
  // (none while minimizing: a random force would stay fixed over the whole minimization)
  const bool noise = noise_seed != 0 && update->whichflag != 2;
  const double dt = update->dt;
  const double kB = force->boltz;
  const double ftm2v = force->ftm2v;
  const auto step = (uint64_t) update->ntimestep;
  double power = 0.0, negative = 0.0;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double hi = COND ? hlen[i] : 0.0;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      const double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      const bool jown = NEWTON || j < nlocal;
      const double share = jown ? 1.0 : 0.5;

      const double rc = r0[itype][jtype];
      if (rsq < rc * rc && rsq > 0.0) {
        const double r = sqrt(rsq);
        const double k[3] = {kx[itype][jtype], ky[itype][jtype], kz[itype][jtype]};
        double fs[3], energy = 0.0;
        if (FORM == FORM_CONSERVATIVE)
          energy = TriboSPH::interface_force_conservative(k, rc, dx, r, fs);
        else
          TriboSPH::interface_force_paper(k, rc, dx, r, fs);
        double fp[3] = {fs[0], fs[1], fs[2]};
        // relative velocity, for the dashpot and the friction heat
        const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
        double qdash = 0.0;
        if (dashpot) {
          double fd[3];
          qdash = TriboSPH::dashpot_force(dash_n, dash_t, dx, rsq, dv, fd);
          if (noise) {
            // one draw per pair and step, keyed by the pair's IDs: atom i of the lower ID
            // gets +F, the other -F, whichever rank or atom computes it
            const bool lower = tag[i] < tag[j];
            const uint64_t ta = lower ? tag[i] : tag[j], tb = lower ? tag[j] : tag[i];
            double w[3], fr[3];
            TriboSPH::random_normal3(
                TriboSPH::random_key(noise_seed, TriboSPH::STREAM_DASHPOT, ta, tb, step), w);
            if (!lower)
              for (double &wa : w) wa = -wa;
            const double kT = kB * 0.5 * (MAX(temp[i], 0.0) + MAX(temp[j], 0.0));
            TriboSPH::dashpot_noise(dash_n, dash_t, kT, dt, dx, rsq, w, fr);
            // the mobility of the pair under fix tribo/sph (a held partner takes no kick),
            // in velocity per force and time
            const double inv_mass = ftm2v *
                ((fix_sph->moves(i) ? 1.0 / atom_mass(atom, i) : 0.0) +
                 (fix_sph->moves(j) ? 1.0 / atom_mass(atom, j) : 0.0));
            qdash -= TriboSPH::noise_power(fr, dv, dt, inv_mass);
            for (int a = 0; a < 3; a++) fd[a] += fr[a];
          }
          for (int a = 0; a < 3; a++) fp[a] += fd[a];
        }
        f[i][0] += fp[0];
        f[i][1] += fp[1];
        f[i][2] += fp[2];
        fint[i][0] += fp[0];
        fint[i][1] += fp[1];
        fint[i][2] += fp[2];
        ncontact[i] += 1.0;
        if (jown) {
          f[j][0] -= fp[0];
          f[j][1] -= fp[1];
          f[j][2] -= fp[2];
          fint[j][0] -= fp[0];
          fint[j][1] -= fp[1];
          fint[j][2] -= fp[2];
          ncontact[j] += 1.0;
        }
        if (RULE != HEAT_NONE) {
          double q = qdash;
          // the springs' work, or its tangential positive part (the paper's springs only)
          if (RULE == HEAT_WORK)
            q -= fs[0] * dv[0] + fs[1] * dv[1] + fs[2] * dv[2];
          else if (RULE == HEAT_SLIP)
            q += MAX(0.0, -(fs[0] * dv[0] + fs[1] * dv[1]));
          qint[i] += 0.5 * q;
          if (jown) qint[j] += 0.5 * q;
          power += share * q;
          if (q < 0.0) negative += share;
        }
        if (EVFLAG)
          ev_tally_xyz(i, j, nlocal, NEWTON, energy, 0.0, fp[0], fp[1], fp[2], dx[0], dx[1],
                       dx[2]);
      }

      if (COND) {
        const double hij = 0.5 * (hi + hlen[j]);
        const double qc = TriboSPH::contact_conduction(
            rsq, hij, kcut, eps, atom_mass(atom, i), atom_mass(atom, j), kappa[i], kappa[j],
            temp[i], temp[j], rho[i], rho[j]);
        qint[i] += qc;
        if (jown) qint[j] -= qc;
      }
    }
  }
  sums[0] += power;
  sums[1] += negative;
}

/* ---------------------------------------------------------------------- */

int PairTriboInterface::pack_reverse_comm(int n, int first, double *buf)
{
  double *sum[NSUMS];
  sum_arrays(sum);
  return TriboSPH::pack_sums(sum, SUM_WIDTH, NSUMS, n, first, buf);
}

void PairTriboInterface::unpack_reverse_comm(int n, int *list, double *buf)
{
  double *sum[NSUMS];
  sum_arrays(sum);
  TriboSPH::unpack_sums(sum, SUM_WIDTH, NSUMS, n, list, buf);
}

/* ----------------------------------------------------------------------
   the per-atom sums of the pass (SUM_*), where they live
------------------------------------------------------------------------- */

void PairTriboInterface::sum_arrays(double **sum) const
{
  sum[SUM_F] = fint ? fint[0] : nullptr;
  sum[SUM_Q] = qint;
  sum[SUM_N] = ncontact;
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&kx[i][j], sizeof(double), 1, fp);
        fwrite(&ky[i][j], sizeof(double), 1, fp);
        fwrite(&kz[i][j], sizeof(double), 1, fp);
        fwrite(&r0[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairTriboInterface::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) {
          utils::sfread(FLERR, &kx[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &ky[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &kz[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &r0[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&kx[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&ky[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&kz[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&r0[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

/* ----------------------------------------------------------------------
   settings and the friction-heat account (so that a continued run keeps counting).  The
   layout starts with a negative marker; files without it (before form and noise) hold the
   heat rule there, and the paper's springs
------------------------------------------------------------------------- */

static constexpr int RESTART_LAYOUT_2 = -2;

void PairTriboInterface::write_restart_settings(FILE *fp)
{
  const int ints[5] = {RESTART_LAYOUT_2, heat_rule, conduction_flag, form, noise_seed};
  fwrite(ints, sizeof(int), 5, fp);
  double account[6];
  qtotal.pack(account);
  account[3] = dash_n;
  account[4] = dash_t;
  account[5] = nnegative;
  fwrite(account, sizeof(double), 6, fp);
}

void PairTriboInterface::read_restart_settings(FILE *fp)
{
  int ints[5] = {0, 0, 0, FORM_PAPER, 0};
  double account[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (comm->me == 0) {
    utils::sfread(FLERR, ints, sizeof(int), 1, fp, nullptr, error);
    if (ints[0] == RESTART_LAYOUT_2) {
      utils::sfread(FLERR, ints + 1, sizeof(int), 4, fp, nullptr, error);
      utils::sfread(FLERR, account, sizeof(double), 6, fp, nullptr, error);
    } else {
      ints[1] = ints[0];
      utils::sfread(FLERR, ints + 2, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, account, sizeof(double), 5, fp, nullptr, error);
    }
  }
  MPI_Bcast(ints, 5, MPI_INT, 0, world);
  MPI_Bcast(account, 6, MPI_DOUBLE, 0, world);
  heat_rule = ints[1];
  conduction_flag = ints[2];
  form = ints[3];
  noise_seed = ints[4];
  qtotal.unpack(account);
  dash_n = account[3];
  dash_t = account[4];
  nnegative = account[5];
}

/* ---------------------------------------------------------------------- */

void PairTriboInterface::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (setflag[i][i])
      fprintf(fp, "%d %.15g %.15g %.15g %.15g\n", i, kx[i][i], ky[i][i], kz[i][i], r0[i][i]);
}

void PairTriboInterface::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j])
        fprintf(fp, "%d %d %.15g %.15g %.15g %.15g\n", i, j, kx[i][j], ky[i][j], kz[i][j],
                r0[i][j]);
}

/* ----------------------------------------------------------------------
   the springs of the pair i, j (no dashpot: it needs velocities): the energy (0 for the
   paper's springs, which have none), fforce the central part F.r/r^2 and svector the three
   components of the force on i.  Where i = j (pair_write, which has no pair of atoms) the
   pair lies along z: the normal response
------------------------------------------------------------------------- */

double PairTriboInterface::single(int i, int j, int itype, int jtype, double rsq,
                                  double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  const double rc = r0[itype][jtype];
  fforce = 0.0;
  svector[0] = svector[1] = svector[2] = 0.0;
  if (!(rsq < rc * rc && rsq > 0.0)) return 0.0;
  const double r = sqrt(rsq);
  double dx[3] = {0.0, 0.0, r};
  if (i != j) {
    double **x = atom->x;
    for (int a = 0; a < 3; a++) dx[a] = x[i][a] - x[j][a];
  }
  const double k[3] = {kx[itype][jtype], ky[itype][jtype], kz[itype][jtype]};
  if (!single_warned && (k[0] != k[1] || k[1] != k[2])) {
    single_warned = true;
    error->warning(FLERR, "Pair tribo/interface single() with anisotropic springs (types {} {}): "
                          "its force is not central, fforce is only F.r/r^2 (compute "
                          "group/group sees that part); compute pair/local p1 p2 p3 give the "
                          "components", itype, jtype);
  }
  double energy = 0.0;
  if (form == FORM_CONSERVATIVE)
    energy = TriboSPH::interface_force_conservative(k, rc, dx, r, svector);
  else
    TriboSPH::interface_force_paper(k, rc, dx, r, svector);
  fforce = (svector[0] * dx[0] + svector[1] * dx[1] + svector[2] * dx[2]) / rsq;
  return energy;
}

/* ---------------------------------------------------------------------- */

void *PairTriboInterface::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "kx") == 0) return (void *) kx;
  if (strcmp(name, "ky") == 0) return (void *) ky;
  if (strcmp(name, "kz") == 0) return (void *) kz;
  if (strcmp(name, "r0") == 0) return (void *) r0;
  dim = 0;
  if (strcmp(name, "friction_heat") == 0) return (void *) &qtotal.total;
  if (strcmp(name, "dashpot_dt_limit") == 0) return (void *) &dash_dtmax;
  return nullptr;
}

/* ----------------------------------------------------------------------
   per local atom, from the last force evaluation: the interface force (3 columns) and the
   number of spring contacts, for compute tribo/friction
------------------------------------------------------------------------- */

void *PairTriboInterface::extract_peratom(const char *name, int &ncol)
{
  if (strcmp(name, "interface_force") == 0) {
    ncol = 3;
    return (void *) fint;
  }
  if (strcmp(name, "contacts") == 0) {
    ncol = 0;
    return (void *) ncontact;
  }
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairTriboInterface::memory_usage()
{
  return Pair::memory_usage() + (double) nmax * 5 * sizeof(double);
}
