/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(tribo/interface,PairTriboInterface);
// clang-format on
#else

#ifndef LMP_PAIR_TRIBO_INTERFACE_H
#define LMP_PAIR_TRIBO_INTERFACE_H

#include "fix_tribo_sph.h"
#include "pair.h"
#include "tribo_sph_util.h"

namespace LAMMPS_NS {

// its heat goes to fix tribo/sph, where there is one; contact conduction reads the hub's state
class PairTriboInterface : public Pair, public TriboSPH::HubClient {
 public:
  PairTriboInterface(class LAMMPS *);
  ~PairTriboInterface() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  void release_hub() override { fix_sph = nullptr; }
  const char *client_name() const override { return "Pair style tribo/interface"; }
  double spring_frequency_local() const override;

  // the per-atom sums of one pass, declared once (reverse communication follows the list):
  // the interface force, the heat power, the number of spring contacts
  enum { SUM_F, SUM_Q, SUM_N, NSUMS };
  static constexpr int SUM_WIDTH[NSUMS] = {3, 1, 1};
  void sum_arrays(double **sum) const;

  // (the values of the first three are those of old restart files)
  enum { HEAT_WORK, HEAT_SLIP, HEAT_NONE, HEAT_DISSIPATION, NRULES };
  enum { FORM_PAPER, FORM_CONSERVATIVE };

 protected:
  int form;               // the springs: eq. (6) of the paper, or derived from a potential
  int heat_rule;          // friction heat: work, slip (Coulomb-like), dissipation or none
  int conduction_flag;    // conduction across the contact
  double dash_n, dash_t;  // dashpot: normal and tangential damping (force/velocity)
  int noise_seed;         // > 0: the dashpot's random partner at the pairs' temperature
  double **kx, **ky, **kz, **r0, **cut;
  std::vector<double> kmax;    // per type: the stiffest spring of its pairs (init_one)

  int nmax;
  double **fint;       // interface force on each atom (3)
  double *qint;        // heat power into each atom: friction share + contact conduction
  double *ncontact;    // number of spring contacts of each atom
  TriboSPH::RunningTotal qtotal;    // friction heat so far (all ranks)
  double nnegative;                 // pair-steps that booked negative heat so far (all ranks)

  int cond_on;
  double dash_dtmax;       // the dashpot's stable time step at the last setup (1e300: none)
  bool single_warned;      // single()'s warning on anisotropic springs, once
  FixTriboSPH *fix_sph;    // where the heat goes (optional without contact conduction)

  void allocate();
  void grow_scratch();
  template <int EVFLAG, int NEWTON, int RULE, int COND, int FORM> void eval(double *);
  void check_dashpot_step();
};

}    // namespace LAMMPS_NS

#endif
#endif
