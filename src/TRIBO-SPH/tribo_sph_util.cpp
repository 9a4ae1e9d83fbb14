/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#include "tribo_sph_util.h"

#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "respa.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;

void TriboSPH::check_atoms(LAMMPS *lmp, const char *file, int line, bool bad, tagint tag,
                           const std::string &what)
{
  struct {
    double value;
    int rank;
  } mine, lowest;
  mine.value = bad ? (double) tag : 1.0e300;
  mine.rank = lmp->comm->me;
  MPI_Allreduce(&mine, &lowest, 1, MPI_DOUBLE_INT, MPI_MINLOC, lmp->world);
  if (lowest.value == 1.0e300) return;

  int len = (lmp->comm->me == lowest.rank) ? (int) what.size() : 0;
  MPI_Bcast(&len, 1, MPI_INT, lowest.rank, lmp->world);
  std::vector<char> text(len + 1, '\0');
  if (lmp->comm->me == lowest.rank) what.copy(text.data(), len);
  MPI_Bcast(text.data(), len, MPI_CHAR, lowest.rank, lmp->world);
  lmp->error->all(file, line, std::string(text.data()));
}

void TriboSPH::require_timestep(LAMMPS *lmp, const char *style)
{
  const double dt = lmp->update->dt;
  if (!(dt > 0.0))
    lmp->error->all(FLERR, "{} needs a time step > 0 (time runs forward), got {}; set it with "
                           "the timestep command", style, dt);
}

int TriboSPH::outer_respa_level(LAMMPS *lmp)
{
  if (!utils::strmatch(lmp->update->integrate_style, "^respa")) return -1;
  return dynamic_cast<Respa *>(lmp->update->integrate)->nlevels - 1;
}

void TriboSPH::setup_post_force(LAMMPS *lmp, Fix *fix, int vflag, int ilevel)
{
  if (ilevel < 0) {
    fix->post_force(vflag);
    return;
  }
  auto *respa = dynamic_cast<Respa *>(lmp->update->integrate);
  respa->copy_flevel_f(ilevel);
  fix->post_force_respa(vflag, ilevel, 0);
  respa->copy_f_flevel(ilevel);
}

int TriboSPH::custom_index(LAMMPS *lmp, const char *name, int ncols)
{
  int flag, cols;
  const int index = lmp->atom->find_custom(name, flag, cols);
  if (index < 0 || flag != 1 || cols != ncols)
    lmp->error->all(FLERR, "TRIBO-SPH: per-atom property {} is missing or has the wrong shape",
                    name);
  return index;
}

/* ----------------------------------------------------------------------
   the per-atom columns that a property list names, in its order: a pointer to each value of
   local atom i (temperature, d_name, d2_name N; ghost and writedata are options)
------------------------------------------------------------------------- */

// the name of the custom property a word of a property list declares (d_NAME, d2_NAME), or ""
static std::string custom_name(const std::string &word)
{
  if (utils::strmatch(word, "^d2_")) return word.substr(3);
  if (utils::strmatch(word, "^d_")) return word.substr(2);
  return "";
}

static std::vector<double *> property_columns(LAMMPS *lmp, const std::string &props, int i)
{
  std::vector<double *> colptr;
  Atom *atom = lmp->atom;
  auto words = Tokenizer(props).as_vector();
  for (std::size_t w = 0; w < words.size(); w++) {
    const std::string &word = words[w];
    if (word == "ghost" || word == "writedata") {
      w++;
    } else if (word == "temperature") {
      colptr.push_back(&atom->temperature[i]);
    } else if (utils::strmatch(word, "^d2_")) {
      const int n = std::stoi(words[++w]);
      double **a = atom->darray[TriboSPH::custom_index(lmp, custom_name(word).c_str(), n)];
      for (int k = 0; k < n; k++) colptr.push_back(&a[i][k]);
    } else if (utils::strmatch(word, "^d_")) {
      const int index = TriboSPH::custom_index(lmp, custom_name(word).c_str(), 0);
      colptr.push_back(&atom->dvector[index][i]);
    }
  }
  return colptr;
}

/* ----------------------------------------------------------------------
   a property fix declared by the user (for read_data) must map the data file's columns to
   the properties in the order the styles expect: write a marker into each expected column
   of one local atom, let the fix pack its data-file row, and compare
------------------------------------------------------------------------- */

static bool layout_matches(LAMMPS *lmp, Fix *fix, const std::string &props)
{
  int ok = 1;
  if (lmp->atom->nlocal > 0) {
    auto cols = property_columns(lmp, props, 0);
    int nx, ny;
    fix->write_data_section_size(0, nx, ny);
    if (ny != (int) cols.size() + 1) {
      ok = 0;
    } else {
      std::vector<double> saved;
      for (auto *c : cols) saved.push_back(*c);
      for (std::size_t k = 0; k < cols.size(); k++) *cols[k] = (double) (k + 1);
      double **buf;
      lmp->memory->create(buf, nx, ny, "tribo:layout");
      fix->write_data_section_pack(0, buf);
      for (std::size_t k = 0; k < cols.size(); k++)
        if (buf[0][k + 1] != (double) (k + 1)) ok = 0;
      lmp->memory->destroy(buf);
      for (std::size_t k = 0; k < cols.size(); k++) *cols[k] = saved[k];
    }
  }
  int all;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, lmp->world);
  return all != 0;
}

void TriboSPH::PropertyFixes::ensure(LAMMPS *lmp, const std::string &style,
                                     const std::string &fixid,
                                     const std::vector<std::string> &layouts)
{
  Fix *existing = lmp->modify->get_fix_by_id(fixid);
  if (!existing) {
    // a property of this name held by another fix (one kept after an unfix, see release(),
    // or one declared under another ID) would stop add_fix with LAMMPS's terse message
    for (const auto &word : Tokenizer(layouts[0]).as_vector()) {
      const std::string name = custom_name(word);
      int flag, cols;
      if (!name.empty() && lmp->atom->find_custom(name.c_str(), flag, cols) >= 0)
        lmp->error->all(FLERR, "{}: the per-atom property {} exists already, held by another "
                               "fix property/atom (one kept after an unfix while a compute "
                               "property/atom was defined, or one declared under another ID); "
                               "define this fix with the ID whose property fix that is, or "
                               "unfix that property fix first", style, name);
    }
    lmp->modify->add_fix(fixid + " all property/atom " + layouts[0]);
    created.push_back(fixid);
    return;
  }
  if (strcmp(existing->style, "property/atom") != 0)
    lmp->error->all(FLERR, "{}: fix {} must be a fix property/atom holding {}, but it is a fix {}",
                    style, fixid, layouts[0], existing->style);
  for (const auto &props : layouts)
    if (layout_matches(lmp, existing, props)) return;
  lmp->error->all(FLERR, "{}: fix {} holds other per-atom properties, or the same in another "
                         "order, than this style reads, so data file columns would go to the "
                         "wrong property; declare it as 'fix {} all property/atom {}'",
                  style, fixid, fixid, layouts[0]);
}

bool TriboSPH::PropertyFixes::release(LAMMPS *lmp, Fix *owner)
{
  // After an unfix, LAMMPS's compute property/atom keeps the index of a per-atom property it
  // reads and would read freed memory once the property is gone (it does not look it up
  // again in init, unlike dump custom), so with such a compute defined the fixes stay, with a
  // note in the log.  No note while LAMMPS deletes everything: with update gone (its
  // destructor), or with the owner's style unregistered (plugin_clear, which unloads the
  // plugins first, erases a style before it deletes the style's fixes).
  const bool teardown = !lmp->update;
  const bool unloading = !teardown && !lmp->modify->fix_map->count(owner->style);
  return release(lmp, std::string("Fix ") + owner->style, unloading);
}

bool TriboSPH::PropertyFixes::release(LAMMPS *lmp, const std::string &style, bool unloading)
{
  Modify *modify = lmp->modify;
  const bool teardown = !lmp->update;
  bool reader = false;
  if (!teardown)
    for (auto *c : modify->get_compute_list())
      if (utils::strmatch(c->style, "^property/atom")) reader = true;
  bool kept = false;
  for (const auto &fixid : created) {
    if (!modify->get_fix_by_id(fixid)) continue;
    if (reader) {
      kept = true;
      if (!unloading && lmp->comm->me == 0)
        utils::logmesg(lmp, "{}: fix {} (its per-atom properties) stays defined, since a "
                            "compute property/atom may read them; unfix it once none does\n",
                       style, fixid);
    } else {
      modify->delete_fix(fixid);
    }
  }
  created.clear();
  return kept;
}

/* ----------------------------------------------------------------------
   periodic geometry by box fractions: s = h^-1 d (h^-1 upper triangular in LAMMPS's Voigt
   order 0 xx, 1 yy, 2 zz, 3 yz, 4 xz, 5 xy; for an orthogonal box only the diagonal)
------------------------------------------------------------------------- */

static void box_fractions(const Domain *domain, const double *d, double *s)
{
  const double *hi = domain->h_inv;
  s[0] = hi[0] * d[0] + hi[5] * d[1] + hi[4] * d[2];
  s[1] = hi[1] * d[1] + hi[3] * d[2];
  s[2] = hi[2] * d[2];
}

// d += h n: shifts by n[k] box vectors along each dimension
static void shift_by_boxes(const Domain *domain, double *d, const double *n)
{
  const double *h = domain->h;
  d[0] += h[0] * n[0] + h[5] * n[1] + h[4] * n[2];
  d[1] += h[1] * n[1] + h[3] * n[2];
  d[2] += h[2] * n[2];
}

void TriboSPH::wrap_into_box(const Domain *domain, double *x)
{
  const double rel[3] = {x[0] - domain->boxlo[0], x[1] - domain->boxlo[1],
                         x[2] - domain->boxlo[2]};
  double s[3], n[3];
  box_fractions(domain, rel, s);
  for (int k = 0; k < 3; k++) n[k] = domain->periodicity[k] ? -std::floor(s[k]) : 0.0;
  shift_by_boxes(domain, x, n);
}

void TriboSPH::minimum_image(const Domain *domain, double *d)
{
  double s[3], n[3];
  box_fractions(domain, d, s);
  for (int k = 0; k < 3; k++) n[k] = domain->periodicity[k] ? -std::nearbyint(s[k]) : 0.0;
  shift_by_boxes(domain, d, n);
}

bool TriboSPH::image_shift(const Domain *domain, const double *d)
{
  double s[3];
  box_fractions(domain, d, s);
  for (int k = 0; k < 3; k++)
    if (domain->periodicity[k] && std::fabs(s[k]) >= 0.5) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

double TriboSPH::spring_frequency_local(const Atom *atom, const double *ncontact,
                                        const std::vector<double> &kmax)
{
  double w2 = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (ncontact[i] > 0.0)
      w2 = std::max(w2, 2.0 * ncontact[i] * kmax[atom->type[i]] / atom_mass(atom, i));
  return std::sqrt(w2);
}

/* ---------------------------------------------------------------------- */

int TriboSPH::ensure_anchors(LAMMPS *lmp, Fix *owner, PropertyFixes &props,
                             const std::string &style, const std::string &propid,
                             const std::string &name)
{
  props.ensure(lmp, style, propid, {"d2_" + name + " 4 ghost no"});
  const int index = custom_index(lmp, name.c_str(), 4);
  Atom *atom = lmp->atom;
  double **anchor = atom->darray[index];
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & owner->groupbit) && anchor[i][3] == 0.0) {
      lmp->domain->unmap(atom->x[i], atom->image[i], anchor[i]);
      anchor[i][3] = 1.0;
    }
  return index;
}

void TriboSPH::release_anchors(LAMMPS *lmp, Fix *owner, PropertyFixes &props,
                               const std::string &name)
{
  if (!props.release(lmp, owner)) return;
  Atom *atom = lmp->atom;
  int flag, cols;
  const int index = atom->find_custom(name.c_str(), flag, cols);
  if (index >= 0 && flag == 1 && cols == 4)
    for (int i = 0; i < atom->nlocal; i++) atom->darray[index][i][3] = 0.0;
}
