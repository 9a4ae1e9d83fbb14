/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// Bookkeeping shared by the TRIBO-SPH styles.

#ifndef LMP_TRIBO_SPH_UTIL_H
#define LMP_TRIBO_SPH_UTIL_H

#include "atom.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class Domain;
class Fix;
class LAMMPS;

namespace TriboSPH {

  // mass of local or ghost atom i: per-atom where the atom style has it, else per type
  inline double atom_mass(const Atom *atom, int i)
  {
    return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  }

  // Collective error for a bad per-atom value: every rank passes whether it found one and,
  // if so, the atom ID and a description; the lowest atom ID found anywhere is reported
  // by error->all() on all ranks.  Returns if no rank found anything.
  void check_atoms(LAMMPS *lmp, const char *file, int line, bool bad, tagint tag,
                   const std::string &what);

  // Every fix of the package integrates or counts forward in time: a time step <= 0 (which the
  // timestep command accepts) stops the run with a message that names the style.
  void require_timestep(LAMMPS *lmp, const char *style);

  // The r-RESPA level at which a post_force fix of the package acts: the outermost, once per
  // (outer) step, so that its running totals count each step once; -1 under run_style verlet.
  int outer_respa_level(LAMMPS *lmp);
  // the setup force of such a fix, under verlet (ilevel -1) or at r-RESPA level ilevel
  void setup_post_force(LAMMPS *lmp, Fix *fix, int vflag, int ilevel);

  // Reverse communication of the per-atom sums of a pair pass, by the pair's one list of
  // them: nsum arrays of width[s] values per atom (a null array is off and not sent).
  inline int pack_sums(double *const *sum, const int *width, int nsum, int n, int first,
                       double *buf)
  {
    int m = 0;
    for (int i = first; i < first + n; i++)
      for (int s = 0; s < nsum; s++)
        if (sum[s])
          for (int k = 0; k < width[s]; k++) buf[m++] = sum[s][(bigint) width[s] * i + k];
    return m;
  }
  inline void unpack_sums(double *const *sum, const int *width, int nsum, int n,
                          const int *list, const double *buf)
  {
    int m = 0;
    for (int k = 0; k < n; k++)
      for (int s = 0; s < nsum; s++)
        if (sum[s])
          for (int c = 0; c < width[s]; c++) sum[s][(bigint) width[s] * list[k] + c] += buf[m++];
  }

  // Periodic geometry in O(1), whatever the distance, and independent of the signature of
  // Domain's own helpers (which changed between LAMMPS versions).  In box fractions (lamda
  // coordinates, orthogonal or triclinic) along the periodic dimensions:
  // - wrap_into_box: a point into the primary box, by floor (Domain::remap loops once per
  //   box length, which never ends for a point 1e17 away);
  // - minimum_image: a difference vector to its shortest image;
  // - image_shift: whether a difference vector is half a box length or more away from its
  //   shortest image along some periodic dimension (a jump to another image of a partner).
  void wrap_into_box(const Domain *domain, double *x);
  void minimum_image(const Domain *domain, double *d);
  bool image_shift(const Domain *domain, const double *d);

  // index of a double-valued custom per-atom vector (ncols 0) or array (ncols > 0)
  int custom_index(LAMMPS *lmp, const char *name, int ncols);

  // the largest angular frequency of the contact springs of the owned atoms: atom i with n_i
  // touching pairs, each at most kmax[type i] stiff (force/length), has omega_i^2 <=
  // 2 n_i kmax / m_i (Gershgorin's bound for partners of comparable mass); 0 without contacts
  double spring_frequency_local(const Atom *atom, const double *ncontact,
                                const std::vector<double> &kmax);

  // The fix property/atom instances that hold a style's per-atom state.  A style creates
  // those that do not exist (the user may have declared one before read_data, or a restart
  // file may have restored it) and deletes only the ones it created, when it is deleted.
  class PropertyFixes {
   public:
    // create fix ID all property/atom LAYOUTS[0] unless a fix ID exists; an existing one
    // must hold exactly the properties one of the layouts names, in that order, or this
    // stops with the line to declare instead
    void ensure(LAMMPS *lmp, const std::string &style, const std::string &fixid,
                const std::vector<std::string> &layouts);
    // delete the fixes the style owner created; returns true where they stay defined
    // instead (while a compute property/atom exists, which could read them: see the .cpp).
    // A fix of the owner's ID defined again adopts kept fixes as declared ones: they stay.
    bool release(LAMMPS *lmp, Fix *owner);
    // the same for a style that is not a fix: its name for the log, and whether its style
    // is being unregistered
    bool release(LAMMPS *lmp, const std::string &style, bool unloading);

   private:
    std::vector<std::string> created;
  };

  // Anchors of a fix (fix tribo/pt, fix tribo/halfspace): each atom's unwrapped position
  // when the fix was defined, in a fix property/atom propid holding d2_NAME of 4 columns
  // (x, y, z and a flag that is 1 once set), so that they migrate with the atoms and are in
  // restart files.  ensure_anchors creates the property (see PropertyFixes::ensure) and sets
  // the anchors of the owner's group that are unset (restored ones stay); returns the
  // array's index.  release_anchors deletes the property as PropertyFixes::release does, or
  // where it stays defined marks its anchors unset, so that a fix defined again with the ID
  // starts from the atoms' positions then.
  int ensure_anchors(LAMMPS *lmp, Fix *owner, PropertyFixes &props, const std::string &style,
                     const std::string &propid, const std::string &name);
  void release_anchors(LAMMPS *lmp, Fix *owner, PropertyFixes &props, const std::string &name);

  // The predictor-corrector of fix tribo/sph and fix tribo/heat keeps the rates of the last
  // step.  A new run stores its setup rates at setup (for run 0 and output) and again at its
  // first step, after every fix has added its setup force; a continued run, or one read
  // from a restart file, keeps those of its last step and so continues exactly as one
  // uninterrupted run.
  class RateMemory {
   public:
    template <class Store> void setup(Store store)
    {
      if (!have_prev) {
        store();
        pending = true;
      }
      have_prev = true;
    }
    template <class Store> void first_step(Store store)
    {
      if (pending) {
        store();
        pending = false;
      }
    }
    double flag() const { return have_prev ? 1.0 : 0.0; }
    void restore(double flag) { have_prev = flag != 0.0; }

   private:
    bool have_prev = false;
    bool pending = false;
  };

  // A running total of a global power (friction heat, energy removed, work of the anchors),
  // by the trapezoidal rule once per step.  The setup evaluation of a run gives the power of
  // the first run's start; a continued run keeps the last step's power, which was evaluated at
  // the predicted velocities the step used (the setup sees the corrected ones), so that two
  // runs, or a run continued from a restart file, count exactly as one.
  struct RunningTotal {
    double total = 0.0, prev = 0.0;
    bool have_prev = false;
    void add(double power, double dt, bool setup)
    {
      if (!setup) {
        total += 0.5 * dt * (power + prev);
        prev = power;
      } else if (!have_prev) {
        prev = power;
        have_prev = true;
      }
    }
    // the three values in restart files, and back
    void pack(double *buf) const
    {
      buf[0] = total;
      buf[1] = prev;
      buf[2] = have_prev ? 1.0 : 0.0;
    }
    void unpack(const double *buf)
    {
      total = buf[0];
      prev = buf[1];
      have_prev = buf[2] != 0.0;
    }
  };

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
