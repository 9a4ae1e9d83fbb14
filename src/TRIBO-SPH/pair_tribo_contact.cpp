/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   The contact of two solid bodies, particle pair by particle pair (dx = x_i - x_j, r < d):
   - normal: U_n = 1/2 kn (d - r)^2, repulsion against interpenetration; an adhesive
     junction (adhesion S > 0) also holds in tension beyond d, up to S A_ij, and breaks there;
   - tangential: a stick spring kt on the elastic tangential displacement (its history in
     fix neigh/history) up to the junction strength tau A_ij; beyond it the pair slips.
     A_ij = 2 A / (n_i + n_j): a particle's face A shared by its n touching pairs.
   kn = E A / d and kt = G A / d by default: a prism of cross-section A and length d between
   the particles' centres, half in each body (E, G the series means of the two materials).
   tau is given, or a fraction m (the friction factor) of the shear yield stress
   sigma_y / sqrt(3) of the weaker atom of the pair at its plastic strain, rate and
   temperature.  The slip heat of a step is the stored energy
   the return to the junction strength takes out, and a contact that opens gives its stored
   tangential energy (and a broken adhesive junction its tension's) up as heat: >= 0 in
   every pair and step.  The fraction f of it goes to
   the atom of the lower type of the pair, 1 - f to the other.
------------------------------------------------------------------------- */

#include "pair_tribo_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "tribo_sph_contact.h"
#include "tribo_sph_dispatch.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using TriboSPH::atom_mass;

// (the last step's output, not state: data files do not carry them, so that read_data needs
// no section for them)
static constexpr char ATOM_PROPS[] =
    "d_tribo_qslip d_tribo_ncontact d_tribo_pcontact ghost no writedata no";
// the history of a pair: the stick displacement xi and dx = x_i - x_j at the last step (the
// exact relative displacement of a step is their change: no velocities needed), and with
// normal surface the axis the touching pair formed on (sign (axis + 1); 0: none)
static constexpr int NHISTORY = 7;

// the face law's reach: the farthest pair whose faces can overlap (|dx_u|, |dx_v| < s) with a
// gap 0 < dx_k < d along the lattice axis k of its normal.  Pairs farther apart do not
// touch, whatever the skin
static double face_reach(double d, double area)
{
  return std::sqrt(d * d + 2.0 * area);
}

/* ---------------------------------------------------------------------- */

PairTriboContact::PairTriboContact(LAMMPS *lmp) :
    Pair(lmp), conduction_flag(0), normal_flag(NORMAL_CENTRES), dist(nullptr), area(nullptr), kn_set(nullptr),
    kt_set(nullptr), tau_set(nullptr), factor_set(nullptr), adh_set(nullptr), part(nullptr),
    kn(nullptr), kt(nullptr), cut(nullptr), cond_on(0), tau_yield(0), adh_on(0), face_on(0),
    body_normals(false),
    fix_sph(nullptr), fix_history(nullptr), iqslip(-1), incontact(-1), ipress(-1),
    comm_stage(STAGE_COUNT)
{
  restartinfo = 1;
  writedata = 1;
  // the tangential springs are not pairwise functions of the positions
  no_virial_fdotr_compute = 1;
  // (the default transfer, the partner's history negated: xi is x_i - x_j's)
  nondefault_history_transfer = 0;
  // fix neigh/history keeps the history of every pair of the list, not only of the pairs a
  // finite-size list marks as touching (this list does not mark them)
  beyond_contact = 1;
  // the touching pairs of each atom (forward and reverse), then the heat power and the
  // contact pressure (reverse)
  comm_forward = 1;
  comm_reverse = 3;
  // (refused before anything is allocated: a constructor that throws runs no destructor)
  if (modify->get_fix_by_id(HISTORY_ID) || modify->get_fix_by_id(dummy_id()))
    error->all(FLERR, "Pair style tribo/contact may be defined once per simulation (its history "
                      "fix has the fixed ID {})", HISTORY_ID);
  // a placeholder, so that the history fix keeps this place in the list of fixes
  modify->add_fix(dummy_id() + " all DUMMY");
  props.ensure(lmp, "Pair style tribo/contact", ATOM_ID, {ATOM_PROPS});
  find_atom_props();
  // compute pair tribo/contact: [1] slip heat power, [2] slip heat so far, [3] touching
  // pairs, [4] pairs at the junction strength, [5-7] the force of the touching pairs on the
  // atoms of the higher type along the line of centres (x, y, z), [8-10] the rest of it,
  // the junctions' (tangential) part: what carries the friction, [11] the contact area of
  // the touching pairs, [12] touching pairs whose normal fell back to the line of centres,
  // [13] the tension the adhesive junctions carry (their pull, >= 0), [14] their number
  nextra = 8 + 2 * NSPLIT;
  pvector = new double[nextra];
  single_extra = 0;
}

/* ---------------------------------------------------------------------- */

PairTriboContact::~PairTriboContact()
{
  if (copymode) return;
  if (fix_sph) fix_sph->detach(this);
  delete[] pvector;
  // (none while LAMMPS deletes everything: modify deletes its fixes itself)
  if (lmp->update) {
    for (const auto &id : {std::string(HISTORY_ID), dummy_id()})
      if (modify->get_fix_by_id(id)) modify->delete_fix(id);
    // (plugin_clear deletes a pair_style hybrid when it unloads the first of its sub-styles,
    // so that a package's pair style missing from the map means it is being unloaded)
    bool unloading = false;
    for (const char *style : {"tribo/sph", "tribo/interface", "tribo/contact"})
      if (!force->pair_map->count(style)) unloading = true;
    props.release(lmp, "Pair style tribo/contact", unloading);
  }
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(dist);
    memory->destroy(area);
    memory->destroy(kn_set);
    memory->destroy(kt_set);
    memory->destroy(tau_set);
    memory->destroy(factor_set);
    memory->destroy(adh_set);
    memory->destroy(part);
    memory->destroy(kn);
    memory->destroy(kt);
    memory->destroy(cut);
  }
}

/* ---------------------------------------------------------------------- */

void PairTriboContact::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(dist, np1, np1, "pair:dist");
  memory->create(area, np1, np1, "pair:area");
  memory->create(kn_set, np1, np1, "pair:kn_set");
  memory->create(kt_set, np1, np1, "pair:kt_set");
  memory->create(tau_set, np1, np1, "pair:tau_set");
  memory->create(factor_set, np1, np1, "pair:factor_set");
  memory->create(adh_set, np1, np1, "pair:adh_set");
  memory->create(part, np1, np1, "pair:part");
  memory->create(kn, np1, np1, "pair:kn");
  memory->create(kt, np1, np1, "pair:kt");
  memory->create(cut, np1, np1, "pair:cut");
}

void PairTriboContact::find_atom_props()
{
  iqslip = TriboSPH::custom_index(lmp, "tribo_qslip", 0);
  incontact = TriboSPH::custom_index(lmp, "tribo_ncontact", 0);
  ipress = TriboSPH::custom_index(lmp, "tribo_pcontact", 0);
}

/* ----------------------------------------------------------------------
   pair_style tribo/contact [conduction yes|kernel|junction|no] [normal centres|surface]
------------------------------------------------------------------------- */

void PairTriboContact::settings(int narg, char **arg)
{
  conduction_flag = 0;
  normal_flag = NORMAL_CENTRES;
  single_enable = 1;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "normal") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style tribo/contact normal", error);
      const std::string mode = arg[iarg + 1];
      if (mode == "centres")
        normal_flag = NORMAL_CENTRES;
      else if (mode == "surface")
        normal_flag = NORMAL_SURFACE;
      else if (mode == "cells")
        normal_flag = NORMAL_CELLS;
      else
        error->all(FLERR, "Pair style tribo/contact normal must be 'centres' (the line of centres "
                          "of each pair), 'cells' (the face of the particles' lattice cells "
                          "with the least penetration) or 'surface' (the bodies' surface "
                          "normals), got '{}'", mode);
      // the face law's force depends on the bodies' normals, not on the distance alone
      single_enable = normal_flag == NORMAL_CENTRES ? 1 : 0;
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "conduction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style tribo/contact conduction", error);
      const std::string mode = arg[iarg + 1];
      if (mode == "junction")
        conduction_flag = COND_JUNCTION;
      else if (mode == "kernel")
        conduction_flag = COND_KERNEL;
      else
        conduction_flag = utils::logical(FLERR, mode, false, lmp) ? COND_KERNEL : COND_NONE;
      iarg += 2;
    } else
      error->all(FLERR, "Unknown pair style tribo/contact keyword '{}'", arg[iarg]);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J d A tau TAU|yield [factor m] [kn K|auto] [kt K|auto] [adhesion S]
              [partition f]
------------------------------------------------------------------------- */

void PairTriboContact::coeff(int narg, char **arg)
{
  if (narg < 4)
    error->all(FLERR, "Pair coeff tribo/contact takes 'I J d A tau TAU|yield [factor m] "
                      "[kn K|auto] [kt K|auto] [adhesion S] [partition f]', got {} arguments",
               narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double d_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double a_one = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(d_one > 0.0) || !std::isfinite(d_one))
    error->all(FLERR, "Pair coeff tribo/contact contact distance d must be > 0 (length), got {}",
               d_one);
  if (!(a_one > 0.0) || !std::isfinite(a_one))
    error->all(FLERR, "Pair coeff tribo/contact area A of a particle pair must be > 0 (area; "
                      "a^2 on a lattice of spacing a), got {}", a_one);
  double kn_one = AUTO, kt_one = AUTO, tau_one = AUTO, factor_one = 1.0, adh_one = 0.0;
  double part_one = 0.5;
  bool tau_given = false, factor_given = false;
  // a stiffness or tau: a positive number, or the word that makes it automatic
  auto value_or = [&](const char *key, const char *word, const char *what, int iarg) {
    if (strcmp(arg[iarg], word) == 0) return (double) AUTO;
    const double v = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (!(v > 0.0) || !std::isfinite(v))
      error->all(FLERR, "Pair coeff tribo/contact {} must be > 0 ({}) or '{}', got {}", key, what,
                 word, arg[iarg]);
    return v;
  };
  int iarg = 4;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_coeff tribo/contact ") + arg[iarg], error);
    if (strcmp(arg[iarg], "kn") == 0)
      kn_one = value_or("kn", "auto", "force/length", iarg + 1);
    else if (strcmp(arg[iarg], "kt") == 0)
      kt_one = value_or("kt", "auto", "force/length", iarg + 1);
    else if (strcmp(arg[iarg], "tau") == 0) {
      tau_one = value_or("tau", "yield", "pressure", iarg + 1);
      tau_given = true;
    } else if (strcmp(arg[iarg], "factor") == 0) {
      factor_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(factor_one > 0.0 && factor_one <= 1.0))
        error->all(FLERR, "Pair coeff tribo/contact factor m (tau yield's fraction of the "
                          "shear yield stress) must be in (0, 1], got {}", arg[iarg + 1]);
      factor_given = true;
    } else if (strcmp(arg[iarg], "adhesion") == 0) {
      adh_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(adh_one >= 0.0) || !std::isfinite(adh_one))
        error->all(FLERR, "Pair coeff tribo/contact adhesion S (the junction's tensile "
                          "strength) must be >= 0 (pressure; 0 for none), got {}",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "partition") == 0) {
      part_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(part_one >= 0.0 && part_one <= 1.0))
        error->all(FLERR, "Pair coeff tribo/contact partition f (the share of the slip heat "
                          "that goes to the atom of the lower type) must be in [0, 1], got {}",
                   arg[iarg + 1]);
    } else
      error->all(FLERR, "Unknown pair coeff tribo/contact keyword '{}'", arg[iarg]);
    iarg += 2;
  }
  // the interface's strength decides the friction: there is no default to fall back on
  if (!tau_given)
    error->all(FLERR, "Pair coeff tribo/contact {} {} needs the junction's shear strength: "
                      "'tau TAU' (pressure; a film or oxide's shear strength) or 'tau yield' "
                      "(the weaker atom's sigma_y/sqrt(3), with 'factor m' a fraction of it; "
                      "factor 1, the default, is a clean junction as strong as the metal)",
               arg[0], arg[1]);
  if (factor_given && tau_one != AUTO)
    error->all(FLERR, "Pair coeff tribo/contact factor m is a fraction of 'tau yield'; with "
                      "'tau {}' give the strength itself", tau_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      if (i == j && part_one != 0.5)
        error->all(FLERR, "Pair coeff tribo/contact {} {}: a partition of the slip heat other than "
                          "0.5 needs two different types (it is the share of the lower type)", i, j);
      dist[i][j] = d_one;
      area[i][j] = a_one;
      kn_set[i][j] = kn_one;
      kt_set[i][j] = kt_one;
      tau_set[i][j] = tau_one;
      factor_set[i][j] = factor_one;
      adh_set[i][j] = adh_one;
      // the share of the atom of type i <= j (pair_coeff puts the lower type first)
      part[i][j] = part_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (tribo/contact)");
}

/* ---------------------------------------------------------------------- */

void PairTriboContact::init_style()
{
  fix_sph = FixTriboSPH::find(lmp);
  cond_on = conduction_flag;
  face_on = normal_flag == NORMAL_CENTRES ? 0 : 1;
  body_normals = normal_flag == NORMAL_SURFACE;
  if (cond_on && !fix_sph)
    error->all(FLERR, "Pair style tribo/contact conduction {} needs pair style tribo/sph, "
                      "fix tribo/sph and fix tribo/heat",
               cond_on == COND_JUNCTION ? "junction" : "kernel");
  if (body_normals && !fix_sph)
    error->all(FLERR, "Pair style tribo/contact normal surface reads the bodies' surface "
                      "normals, which need pair style tribo/sph and fix tribo/sph");
  if (fix_sph) {
    fix_sph->attach(this);
    fix_sph->set_contact_conduction(this, cond_on != 0);
    fix_sph->set_normal_reader(this, body_normals);
  }
  neighbor->add_request(this, NeighConst::REQ_HISTORY);
  tau_yield = 0;    // (init_one sets it where a pair of types takes tau from the yield stress)
  adh_on = 0;       // (and this where a pair of types is adhesive)
  kmax.assign(atom->ntypes + 1, 0.0);    // (and this)

  // the history fix takes the placeholder's place at the first run; a history fix that is
  // gone (an unfix) would lose every stick displacement: that is an error, not a fresh start
  Fix *placed = modify->get_fix_by_id(HISTORY_ID);
  if (!placed && modify->get_fix_by_id(dummy_id()))
    placed = modify->replace_fix(dummy_id().c_str(),
                                 fmt::format("{} all NEIGH_HISTORY/TRIBO {}", HISTORY_ID, NHISTORY), 1);
  if (!placed)
    error->all(FLERR, "Pair style tribo/contact: its history fix {} was deleted (unfix), and "
                      "with it the stick displacements of the contacts; define the pair style "
                      "again to start without them", HISTORY_ID);
  fix_history = dynamic_cast<FixNeighHistory *>(placed);
  if (!fix_history)
    error->all(FLERR, "Pair style tribo/contact: fix {} is a fix {}, not its history fix",
               HISTORY_ID, placed->style);
  fix_history->pair = this;
  if (!modify->get_fix_by_id(ATOM_ID))
    error->all(FLERR, "Pair style tribo/contact: its per-atom fix {} (d_tribo_qslip, "
                      "d_tribo_ncontact, d_tribo_pcontact) was deleted; define the pair style "
                      "again", ATOM_ID);
  find_atom_props();
}

/* ----------------------------------------------------------------------
   the springs' frequency for the hub's time step, from the touching pairs of the last pass
------------------------------------------------------------------------- */

double PairTriboContact::spring_frequency_local() const
{
  // (before the first run's init no pair of types has a stiffness yet)
  if (incontact < 0 || kmax.empty()) return 0.0;
  return TriboSPH::spring_frequency_local(atom, atom->dvector[incontact], kmax);
}

/* ----------------------------------------------------------------------
   Young's or the shear modulus of a type, from the material pair tribo/sph handed the hub
------------------------------------------------------------------------- */

double PairTriboContact::elastic_modulus(int type, bool shear) const
{
  const auto &m = fix_sph->materials();
  const double k = m.bulk[type], g = m.shear[type];
  return shear ? g : 9.0 * k * g / (3.0 * k + g);
}

/* ---------------------------------------------------------------------- */

double PairTriboContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair style tribo/contact: coefficients for types {} {} are not set (no "
                      "mixing: the contact exists only where you ask for it)", i, j);
  const bool auto_k = kn_set[i][j] == AUTO || kt_set[i][j] == AUTO;
  const bool with_material = fix_sph && fix_sph->has_material(i) && fix_sph->has_material(j);
  if (auto_k && !with_material)
    error->all(FLERR, "Pair style tribo/contact types {} {}: kn and kt from the material need "
                      "pair style tribo/sph with coefficients for both types and fix tribo/sph; "
                      "else give 'kn K kt K'", i, j);
  // a prism of cross-section A and length d, half in each body: the series mean of E (or G)
  auto series = [&](bool shear) {
    const double ei = elastic_modulus(i, shear), ej = elastic_modulus(j, shear);
    return 2.0 * ei * ej / (ei + ej) * area[i][j] / dist[i][j];
  };
  kn[i][j] = (kn_set[i][j] == AUTO) ? series(false) : kn_set[i][j];
  kt[i][j] = (kt_set[i][j] == AUTO) ? series(true) : kt_set[i][j];
  const double kij = MAX(kn[i][j], kt[i][j]);
  kmax[i] = MAX(kmax[i], kij);
  kmax[j] = MAX(kmax[j], kij);
  if (tau_set[i][j] == AUTO) {
    tau_yield = 1;
    const bool plastic = with_material && (fix_sph->materials().model[i].plastic() ||
                                           fix_sph->materials().model[j].plastic());
    if (!plastic)
      error->all(FLERR, "Pair style tribo/contact types {} {}: tau yield is the shear yield "
                        "stress of a plastic type, and neither is plastic (pair_coeff "
                        "tribo/sph ... plastic); give 'tau TAU' (pressure)", i, j);
  }
  // two images of one partner touching one atom would share its history; an image is told
  // from the partner by a jump of dx of half a box length or more (see eval)
  const double shortest = 2.0 * dist[i][j];
  for (int dim = 0; dim < 3; dim++)
    if (domain->periodicity[dim] && domain->prd[dim] <= shortest)
      error->all(FLERR, "Pair style tribo/contact types {} {}: the periodic box length {} "
                        "along {} must exceed 2 d ({}), or two images of a particle could "
                        "touch one atom and share one contact history; make the box longer",
                 i, j, domain->prd[dim], "xyz"[dim], shortest);
  // an adhesive junction holds to d + S A / kn (its stretch at the strength of a whole face)
  if (adh_set[i][j] > 0.0) adh_on = 1;
  if (adh_on && face_on)
    error->all(FLERR, "Pair style tribo/contact types {} {}: adhesion is not implemented for "
                      "normal {}; use normal centres, or adhesion 0", i, j,
               body_normals ? "surface" : "cells");
  cut[i][j] = dist[i][j] + adh_set[i][j] * area[i][j] / kn[i][j];
  if (face_on) cut[i][j] = MAX(cut[i][j], face_reach(dist[i][j], area[i][j]));
  if (cond_on == COND_KERNEL && fix_sph->has_materials()) {
    const double hmax = MAX(fix_sph->hlimit(i), fix_sph->hlimit(j));
    cut[i][j] = MAX(cut[i][j], fix_sph->kernel_cutoff() * hmax);
  }
  for (double **c : {dist, area, kn_set, kt_set, tau_set, factor_set, adh_set, kn, kt, cut})
    c[j][i] = c[i][j];
  part[j][i] = 1.0 - part[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairTriboContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const int nall = atom->nlocal + atom->nghost;
  const int nzero = force->newton_pair ? nall : atom->nlocal;
  double *qslip = atom->dvector[iqslip];
  double *press = atom->dvector[ipress];
  std::fill(qslip, qslip + nzero, 0.0);
  std::fill(press, press + nzero, 0.0);
  if (face_on) {
    // (the face law needs no count: the faces' overlaps are the pairs' areas, and their
    // sum over A per atom, added up in the pass, takes the count's place)
    if (body_normals && !fix_sph->normals_computed())
      error->all(FLERR, "Pair style tribo/contact normal surface: the bodies' surface normals "
                        "were not computed in this force pass (pair style tribo/sph computes "
                        "them; it must be a sub-style of the same pair style hybrid/overlay)");
    double *ncontact = atom->dvector[incontact];
    std::fill(ncontact, ncontact + nall, 0.0);
  } else if (adh_on)
    count_contacts<1>();
  else
    count_contacts<0>();

  const int key = (((((evflag ? 1 : 0) * 2 + (force->newton_pair ? 1 : 0)) * 2 + tau_yield) *
          3 + cond_on) * 2 + adh_on) * 2 + face_on;
  // slip heat power, touching and slipping pairs owned here, the force split, the contact
  // area and the pairs whose normal fell back
  double mine[NSUMS] = {};
  TriboSPH::dispatch<96>(key, [&](auto k) {
    constexpr int K = decltype(k)::value;
    eval<K / 48, (K / 24) % 2, (K / 12) % 2, (K / 4) % 3, (K / 2) % 2, K % 2>(mine);
  });
  if (force->newton_pair) {
    comm_stage = STAGE_HEAT;
    comm->reverse_comm(this);
  }
  if (fix_sph) {
    double *q = fix_sph->heat_power();
    for (int i = 0; i < atom->nlocal; i++) q[i] += qslip[i];
  }

  double all;
  MPI_Allreduce(mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  qtotal.add(all, update->dt, update->setupflag);
  pvector[0] = mine[0];
  pvector[1] = (comm->me == 0) ? qtotal.total : 0.0;
  pvector[2] = mine[1];
  pvector[3] = mine[2];
  for (int k = 0; k < 2 * NSPLIT; k++) pvector[4 + k] = mine[3 + k];
  pvector[4 + 2 * NSPLIT] = mine[3 + 2 * NSPLIT];
  pvector[5 + 2 * NSPLIT] = mine[4 + 2 * NSPLIT];
  pvector[6 + 2 * NSPLIT] = mine[5 + 2 * NSPLIT];
  pvector[7 + 2 * NSPLIT] = mine[6 + 2 * NSPLIT];
}

/* ----------------------------------------------------------------------
   adds to sums the slip heat power of the pairs owned here and their numbers touching and
   at the junction strength; the slip heat and contact conduction go to d_tribo_qslip
   (conduction is not slip heat: it goes there too, as the heat power across the contact,
   but not into the sums), each pair's normal load over the face area A to d_tribo_pcontact
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON, int TAU, int COND, int ADH, int FACE>
void PairTriboContact::eval(double *sums)
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstxi = fix_history->firstvalue;
  double *qslip = atom->dvector[iqslip];
  double *press = atom->dvector[ipress];
  double *ncontact = atom->dvector[incontact];
  double **snormal = FACE && body_normals ? fix_sph->surface_normal() : nullptr;
  const double *temp = atom->temperature;
  constexpr bool KERNEL = COND == COND_KERNEL, JUNCTION = COND == COND_JUNCTION;
  const double *rho = KERNEL ? fix_sph->density() : nullptr;
  const double *kappa = COND ? fix_sph->conductivity() : nullptr;
  const double *hlen = KERNEL ? fix_sph->smoothing_length() : nullptr;
  const double kcut = KERNEL ? fix_sph->kernel_cutoff() : 0.0;
  const double eps = KERNEL ? fix_sph->regulariser() : 0.0;
  const double *epsp = TAU ? fix_sph->plastic_strain() : nullptr;
  const double *epsr = TAU ? fix_sph->plastic_strain_rate() : nullptr;
  const TriboSPH::Materials *mat = TAU ? &fix_sph->materials() : nullptr;
  // the stick displacements grow only in a time step (not at a setup or in a minimization)
  const bool update_xi = !update->setupflag && update->whichflag == 1;
  const double inv_dt = 1.0 / update->dt;
  const double inv_sqrt3 = 1.0 / std::sqrt(3.0);
  // the shear yield stress of atom i, or 1e300 for a type that does not yield
  auto shear_yield = [&](int i) {
    const auto &tm = mat->model[type[i]];
    if (!tm.plastic()) return 1.0e300;
    const double t = temp ? temp[i] : tm.tref;
    return TriboSPH::yield_stress(tm.yield, epsp[i], epsr[i], t, tm.tref) * inv_sqrt3;
  };
  double power = 0.0, touching = 0.0, slipping = 0.0, contact_area = 0.0, fell_back = 0.0;
  double tension = 0.0, tense = 0.0;
  double normal[NSPLIT] = {}, junction[NSPLIT] = {};

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    int *touch = firsttouch[i];
    double *allxi = firstxi[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      double *xi = &allxi[NHISTORY * jj];
      const double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      const bool jown = NEWTON || j < nlocal;
      const double share = jown ? 1.0 : 0.5;
      const double d = dist[itype][jtype];
      double q = 0.0;

      // du: the change of dx since the last step, 0 for a contact that starts in this step
      // (it starts unstrained).  The history is that of this pair: a partner's other
      // periodic image (fix neigh/history matches partners by ID) was a box vector away
      // from dx_last, which no pair moves in one step, whatever the neighbour skin
      double *dxlast = xi + 3;
      double du[3] = {0.0, 0.0, 0.0};
      if (touch[jj]) {
        for (int a = 0; a < 3; a++) du[a] = dx[a] - dxlast[a];
        if (TriboSPH::image_shift(domain, du)) {
          touch[jj] = 0;
          for (int a = 0; a < NHISTORY; a++) xi[a] = 0.0;
          du[0] = du[1] = du[2] = 0.0;
        }
      }
      // the pair's share of the particles' area: A 2 / (n_i + n_j) (only for a pair that
      // was counted: n_i, n_j >= 1)
      auto pair_area = [&]() { return 2.0 * area[itype][jtype] / (ncontact[i] + ncontact[j]); };
      TriboSPH::FaceGeometry geo{};
      const double reach = FACE ? face_reach(d, area[itype][jtype]) : 0.0;
      // (a touching pair keeps its axis: where the normals would turn it, its gap and
      // overlap would jump, and with them its energy)
      const int kept = FACE && body_normals && touch[jj] ? static_cast<int>(xi[6]) : 0;
      const double side = FACE ? std::sqrt(area[itype][jtype]) : 0.0;
      if (kept)
        geo = TriboSPH::face_geometry_kept(dx, kept, side);
      else if (FACE && rsq > 0.0 && rsq < reach * reach)
        geo = body_normals ? TriboSPH::face_geometry(dx, rsq, snormal[i], snormal[j], side)
                           : TriboSPH::face_geometry_cells(dx, side);
      bool touching_now = rsq > 0.0 && (FACE ? geo.overlap > 0.0 && geo.gap < d : rsq < d * d);
      if (ADH && !touching_now && touch[jj] && adh_set[itype][jtype] > 0.0) {
        // counted (within the strength of a whole face), then within that of its share
        const double s = adh_set[itype][jtype], knij = kn[itype][jtype];
        touching_now = TriboSPH::adhesion_holds(rsq, d, knij, s * area[itype][jtype]) &&
            TriboSPH::adhesion_holds(rsq, d, knij, s * pair_area());
      }
      if (touching_now) {
        double tau = tau_set[itype][jtype];
        if (TAU && tau == AUTO)
          tau = factor_set[itype][jtype] * MIN(shear_yield(i), shear_yield(j));
        const double apair = FACE ? geo.overlap : pair_area();
        const double aface = area[itype][jtype];
        const auto c = FACE
            ? TriboSPH::face_contact_force(geo, TriboSPH::face_overlap(dxlast, geo.axis,
                                                                       std::sqrt(aface)),
                                           du, d, kn[itype][jtype] / aface,
                                           kt[itype][jtype] / aface, tau, xi, update_xi)
            : TriboSPH::contact_force(dx, rsq, du, d, kn[itype][jtype], kt[itype][jtype],
                                      tau * apair, xi, update_xi);
        // (at a setup too: the reference of the next step's displacement)
        touch[jj] = 1;
        for (int a = 0; a < 3; a++) dxlast[a] = dx[a];
        if (FACE) xi[6] = TriboSPH::face_axis_code(geo);
        f[i][0] += c.f[0];
        f[i][1] += c.f[1];
        f[i][2] += c.f[2];
        if (jown) {
          f[j][0] -= c.f[0];
          f[j][1] -= c.f[1];
          f[j][2] -= c.f[2];
        }
        // the pressure on each face: its particle's area A carries the pair's normal load
        const double pn = c.normal / area[itype][jtype];
        press[i] += pn;
        if (jown) press[j] += pn;
        q = c.heat;
        if (JUNCTION) {
          const double qc = TriboSPH::junction_conduction(kappa[i], kappa[j], apair, d, temp[i],
                                                          temp[j]);
          qslip[i] += qc;
          if (jown) qslip[j] -= qc;
        }
        touching += share;
        contact_area += share * apair;
        if (FACE) {
          ncontact[i] += apair / aface;
          if (jown) ncontact[j] += apair / aface;
          if (geo.fallback) fell_back += share;
        }
        if (itype != jtype) {
          // the pair's force on the atom of the higher type, split along the pair's normal
          // (the line of centres, or the faces' normal m)
          const double sign = (jtype > itype) ? -share : share;
          double e[3];
          const double inv_r = FACE ? 1.0 : 1.0 / std::sqrt(rsq);
          for (int a = 0; a < 3; a++) e[a] = FACE ? geo.m[a] : dx[a] * inv_r;
          const double along = c.f[0] * e[0] + c.f[1] * e[1] + c.f[2] * e[2];
          for (int a = 0; a < NSPLIT; a++) {
            normal[a] += sign * along * e[a];
            junction[a] += sign * (c.f[a] - along * e[a]);
          }
        }
        if (c.slip) slipping += share;
        // (only an adhesive junction beyond d pulls: c.normal = kn (d - r) < 0)
        if (ADH && c.normal < 0.0) {
          tension -= share * c.normal;
          tense += share;
        }
        if (EVFLAG)
          ev_tally_xyz(i, j, nlocal, NEWTON, c.energy, 0.0, c.f[0], c.f[1], c.f[2], dx[0], dx[1],
                       dx[2]);
      } else if (touch[jj]) {
        // an opening contact gives up its stored tangential energy (a setup keeps it)
        if (update_xi) {
          // (the face law's spring at the step's start: kt A_ov / A with the overlap of then)
          const double aface = area[itype][jtype];
          const double kt_pair = FACE
              ? kt[itype][jtype] * TriboSPH::face_overlap(dxlast, geo.axis, std::sqrt(aface)) /
                  aface
              : kt[itype][jtype];
          q = TriboSPH::contact_release(kt_pair, xi, du);
          xi[6] = 0.0;
          if (ADH) q += TriboSPH::adhesion_release(kn[itype][jtype], d, dxlast, du);
          touch[jj] = 0;
        }
      }
      if (q > 0.0) {
        const double p = q * inv_dt;
        qslip[i] += part[itype][jtype] * p;
        if (jown) qslip[j] += part[jtype][itype] * p;
        power += share * p;
      }

      if (KERNEL) {
        const double hij = 0.5 * (hlen[i] + hlen[j]);
        const double qc = TriboSPH::contact_conduction(
            rsq, hij, kcut, eps, atom_mass(atom, i), atom_mass(atom, j), kappa[i], kappa[j],
            temp[i], temp[j], rho[i], rho[j]);
        qslip[i] += qc;
        if (jown) qslip[j] -= qc;
      }
    }
  }
  sums[0] += power;
  sums[1] += touching;
  sums[2] += slipping;
  for (int a = 0; a < NSPLIT; a++) {
    sums[3 + a] += normal[a];
    sums[3 + NSPLIT + a] += junction[a];
  }
  sums[3 + 2 * NSPLIT] += contact_area;
  sums[4 + 2 * NSPLIT] += fell_back;
  sums[5 + 2 * NSPLIT] += tension;
  sums[6 + 2 * NSPLIT] += tense;
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the number of touching pairs of each atom, owned and ghost, before the forces: the
   junction strength of a pair is its share of the atoms' area.  With adhesion an adhesive
   junction of the last step beyond d counts while its tension is within the strength of a
   whole face, S A (its share, which the count decides, can only be smaller: a junction
   that breaks in this step's forces is still counted in it)
------------------------------------------------------------------------- */

template <int ADH> void PairTriboContact::count_contacts()
{
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const bool newton = force->newton_pair;
  double *ncontact = atom->dvector[incontact];
  std::fill(ncontact, ncontact + nall, 0.0);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int *touch = ADH ? fix_history->firstflag[i] : nullptr;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const int itype = type[i], jtype = type[j];
      const double d = dist[itype][jtype];
      bool counted = rsq < d * d && rsq > 0.0;
      if (ADH && !counted && touch[jj] && adh_set[itype][jtype] > 0.0)
        counted = TriboSPH::adhesion_holds(rsq, d, kn[itype][jtype],
                                           adh_set[itype][jtype] * area[itype][jtype]);
      if (!counted) continue;
      ncontact[i] += 1.0;
      if (newton || j < nlocal) ncontact[j] += 1.0;
    }
  }
  comm_stage = STAGE_COUNT;
  if (newton) comm->reverse_comm(this);
  comm->forward_comm(this);
}

int PairTriboContact::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                        int * /*pbc*/)
{
  const double *ncontact = atom->dvector[incontact];
  for (int k = 0; k < n; k++) buf[k] = ncontact[list[k]];
  return n;
}

void PairTriboContact::unpack_forward_comm(int n, int first, double *buf)
{
  double *ncontact = atom->dvector[incontact];
  for (int k = 0; k < n; k++) ncontact[first + k] = buf[k];
}

int PairTriboContact::pack_reverse_comm(int n, int first, double *buf)
{
  if (comm_stage == STAGE_COUNT) {
    const double *v = atom->dvector[incontact];
    for (int k = 0; k < n; k++) buf[k] = v[first + k];
    return n;
  }
  const double *q = atom->dvector[iqslip], *p = atom->dvector[ipress];
  const double *c = atom->dvector[incontact];
  int m = 0;
  for (int k = first; k < first + n; k++) {
    buf[m++] = q[k];
    buf[m++] = p[k];
    // (with normal surface the pass adds up the faces' contact share: no count before it)
    if (face_on) buf[m++] = c[k];
  }
  return m;
}

void PairTriboContact::unpack_reverse_comm(int n, int *list, double *buf)
{
  if (comm_stage == STAGE_COUNT) {
    double *v = atom->dvector[incontact];
    for (int k = 0; k < n; k++) v[list[k]] += buf[k];
    return;
  }
  double *q = atom->dvector[iqslip], *p = atom->dvector[ipress];
  double *c = atom->dvector[incontact];
  int m = 0;
  for (int k = 0; k < n; k++) {
    q[list[k]] += buf[m++];
    p[list[k]] += buf[m++];
    if (face_on) c[list[k]] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

static constexpr int NCOEFF = 8;

void PairTriboContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double c[NCOEFF] = {dist[i][j],    area[i][j],       kn_set[i][j],
                                  kt_set[i][j],  tau_set[i][j],    part[i][j],
                                  factor_set[i][j], adh_set[i][j]};
        fwrite(c, sizeof(double), NCOEFF, fp);
      }
    }
}

void PairTriboContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double c[NCOEFF];
      if (me == 0) utils::sfread(FLERR, c, sizeof(double), NCOEFF, fp, nullptr, error);
      MPI_Bcast(c, NCOEFF, MPI_DOUBLE, 0, world);
      dist[i][j] = c[0];
      area[i][j] = c[1];
      kn_set[i][j] = c[2];
      kt_set[i][j] = c[3];
      tau_set[i][j] = c[4];
      part[i][j] = c[5];
      factor_set[i][j] = c[6];
      adh_set[i][j] = c[7];
    }
}

// settings and the slip-heat account, so that a continued run keeps counting
void PairTriboContact::write_restart_settings(FILE *fp)
{
  // (one word: files written before normal existed read as normal centres)
  const int settings_word = conduction_flag + RESTART_NORMAL * normal_flag;
  fwrite(&settings_word, sizeof(int), 1, fp);
  double account[3];
  qtotal.pack(account);
  fwrite(account, sizeof(double), 3, fp);
}

void PairTriboContact::read_restart_settings(FILE *fp)
{
  double account[3] = {0.0, 0.0, 0.0};
  int settings_word = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &settings_word, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, account, sizeof(double), 3, fp, nullptr, error);
  }
  MPI_Bcast(&settings_word, 1, MPI_INT, 0, world);
  conduction_flag = settings_word % RESTART_NORMAL;
  normal_flag = settings_word / RESTART_NORMAL;
  single_enable = normal_flag == NORMAL_CENTRES ? 1 : 0;
  MPI_Bcast(account, 3, MPI_DOUBLE, 0, world);
  qtotal.unpack(account);
}

/* ----------------------------------------------------------------------
   the pair_coeff arguments, automatic values by their words
------------------------------------------------------------------------- */

static std::string coeff_words(double d, double a, double kn, double kt, double tau,
                               double factor, double adh, double f)
{
  auto word = [](double v, const char *w) {
    return (v == PairTriboContact::AUTO) ? std::string(w) : fmt::format("{:.15g}", v);
  };
  const std::string strength = (tau == PairTriboContact::AUTO)
      ? fmt::format("yield factor {:.15g}", factor)
      : fmt::format("{:.15g}", tau);
  return fmt::format("{:.15g} {:.15g} tau {} kn {} kt {} adhesion {:.15g} partition {:.15g}", d,
                     a, strength, word(kn, "auto"), word(kt, "auto"), adh, f);
}

void PairTriboContact::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (setflag[i][i])
      fprintf(fp, "%d %s\n", i,
              coeff_words(dist[i][i], area[i][i], kn_set[i][i], kt_set[i][i], tau_set[i][i],
                          factor_set[i][i], adh_set[i][i], part[i][i]).c_str());
}

void PairTriboContact::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j])
        fprintf(fp, "%d %d %s\n", i, j,
                coeff_words(dist[i][j], area[i][j], kn_set[i][j], kt_set[i][j], tau_set[i][j],
                            factor_set[i][j], adh_set[i][j], part[i][j]).c_str());
}

/* ----------------------------------------------------------------------
   the normal part of the contact of types itype, jtype at distance r (the tangential part
   has a history, which a pair of positions does not give): U_n, and fforce = F.r / r^2
------------------------------------------------------------------------- */

double PairTriboContact::single(int /*i*/, int /*j*/, int itype, int jtype, double rsq,
                                double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  const double d = dist[itype][jtype];
  fforce = 0.0;
  if (!(rsq < d * d && rsq > 0.0)) return 0.0;
  const double r = sqrt(rsq);
  fforce = kn[itype][jtype] * (d - r) / r;
  return 0.5 * kn[itype][jtype] * (d - r) * (d - r);
}

/* ---------------------------------------------------------------------- */

void *PairTriboContact::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "d") == 0) return (void *) dist;
  if (strcmp(name, "area") == 0) return (void *) area;
  if (strcmp(name, "kn") == 0) return (void *) kn;
  if (strcmp(name, "kt") == 0) return (void *) kt;
  if (strcmp(name, "partition") == 0) return (void *) part;
  if (strcmp(name, "adhesion") == 0) return (void *) adh_set;
  dim = 0;
  if (strcmp(name, "slip_heat") == 0) return (void *) &qtotal.total;
  return nullptr;
}

/* ----------------------------------------------------------------------
   per local atom, from the last force evaluation: the heat power across the contact (slip
   heat and contact conduction), the number of touching pairs and the contact pressure
------------------------------------------------------------------------- */

void *PairTriboContact::extract_peratom(const char *name, int &ncol)
{
  ncol = 0;
  if (strcmp(name, "contact_heat") == 0) return (void *) atom->dvector[iqslip];
  if (strcmp(name, "contacts") == 0) return (void *) atom->dvector[incontact];
  if (strcmp(name, "contact_pressure") == 0) return (void *) atom->dvector[ipress];
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairTriboContact::memory_usage()
{
  return Pair::memory_usage();
}
