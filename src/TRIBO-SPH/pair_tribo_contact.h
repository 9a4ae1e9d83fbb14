/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(tribo/contact,PairTriboContact);
// clang-format on
#else

#ifndef LMP_PAIR_TRIBO_CONTACT_H
#define LMP_PAIR_TRIBO_CONTACT_H

#include "fix_tribo_sph.h"
#include "pair.h"
#include "tribo_sph_util.h"

namespace LAMMPS_NS {

// The contact of two bodies: repulsion against interpenetration and a stick-slip junction
// of strength tau A per particle pair, whose tangential history fix neigh/history keeps.
// The slip heat goes to fix tribo/sph where there is one; the yield stress and the material
// of the automatic stiffnesses are the hub's.
class PairTriboContact : public Pair, public TriboSPH::HubClient {
 public:
  PairTriboContact(class LAMMPS *);
  ~PairTriboContact() override;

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
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  void release_hub() override { fix_sph = nullptr; }
  const char *client_name() const override { return "Pair style tribo/contact"; }
  double spring_frequency_local() const override;

  // the fixed IDs of the fixes this style makes (one tribo/contact per LAMMPS instance)
  static constexpr const char *HISTORY_ID = "TRIBO_CONTACT_HISTORY";
  static constexpr const char *ATOM_ID = "TRIBO_CONTACT_ATOM";
  static constexpr int AUTO = -1;    // a stiffness from the material, tau from the yield stress
  static constexpr int NSPLIT = 3;   // the components of each part of the force split
  // what one pass adds up: slip heat power, touching and slipping pairs, the force split,
  // the contact area, the pairs whose normal fell back, the adhesive junctions' tension and
  // their number
  static constexpr int NSUMS = 7 + 2 * NSPLIT;
  // the pair's normal: the line of centres, or the bodies' surface normals (the face law)
  enum { NORMAL_CENTRES = 0, NORMAL_SURFACE = 1, NORMAL_CELLS = 2 };
  static constexpr int RESTART_NORMAL = 16;    // restart's settings word: conduction + 16 normal
  // conduction across the contact: none, the solid's kernel term, or through the junctions
  enum { COND_NONE = 0, COND_KERNEL = 1, COND_JUNCTION = 2 };
  // the placeholder of the history fix until the first run
  static std::string dummy_id() { return std::string(HISTORY_ID) + "_DUMMY"; }

 protected:
  int conduction_flag, normal_flag;
  // as pair_coeff gave them: tau_set AUTO for tau yield, factor_set its friction factor m,
  // adh_set the junction's tensile strength (0: no adhesion)
  double **dist, **area, **kn_set, **kt_set, **tau_set, **factor_set, **adh_set, **part;
  double **kn, **kt;    // as init_one set them
  std::vector<double> kmax;    // per type: the stiffest kn or kt of its pairs (init_one)
  double **cut;

  TriboSPH::RunningTotal qtotal;    // slip heat so far (all ranks)
  int cond_on;
  int tau_yield;    // some pair of types takes tau from the yield stress
  int adh_on;       // some pair of types is adhesive
  int face_on;          // normal surface or cells: the face law
  bool body_normals;    // normal surface: its axes from the bodies' surface normals
  FixTriboSPH *fix_sph;
  class FixNeighHistory *fix_history;
  TriboSPH::PropertyFixes props;
  // d_tribo_qslip (heat power across the contact), d_tribo_ncontact (touching pairs),
  // d_tribo_pcontact (contact pressure)
  int iqslip, incontact, ipress;
  enum { STAGE_COUNT, STAGE_HEAT };
  int comm_stage;    // what the reverse communication carries

  void allocate();
  void find_atom_props();
  double elastic_modulus(int type, bool shear) const;
  template <int EVFLAG, int NEWTON, int TAU, int COND, int ADH, int FACE> void eval(double *);
  template <int ADH> void count_contacts();
};

}    // namespace LAMMPS_NS

#endif
#endif
