/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The one dispatch of the package's pair loops: every combination of switches (tallying,
// newton, stress, conduction, ...) is its own instantiation of the loop, so that switched-off
// physics is compiled out; the key of the combination is chosen once per pass.

#ifndef LMP_TRIBO_SPH_DISPATCH_H
#define LMP_TRIBO_SPH_DISPATCH_H

#include <type_traits>
#include <utility>

namespace LAMMPS_NS {
namespace TriboSPH {

  template <class F, int... KEYS>
  inline void dispatch_among(int key, F &f, std::integer_sequence<int, KEYS...>)
  {
    (void) ((key == KEYS ? (f(std::integral_constant<int, KEYS>()), true) : false) || ...);
  }

  // calls f(std::integral_constant<int, KEY>()) for the run-time key, 0 <= key < N
  template <int N, class F> inline void dispatch(int key, F &&f)
  {
    dispatch_among(key, f, std::make_integer_sequence<int, N>());
  }

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
