/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// Counter-based random numbers: each number is a hash of (seed, stream, atom IDs, time step),
// not the next state of a generator.  The noise an atom or a pair receives is then the same on
// any number of ranks, with newton on or off, after a restart and after atoms migrate: no
// state to communicate, store or keep in step.  The hash is splitmix64 (Steele, Lea and
// Flood, OOPSLA 2014), whose output passes BigCrush; normals by Box-Muller.

#ifndef LMP_TRIBO_SPH_RANDOM_H
#define LMP_TRIBO_SPH_RANDOM_H

#include <cmath>
#include <cstdint>

namespace LAMMPS_NS {
namespace TriboSPH {

inline uint64_t splitmix64(uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// the key of one draw: IDs a <= b (a pair) or a = b (an atom), the time step, the stream
inline uint64_t random_key(uint64_t seed, uint64_t stream, uint64_t a, uint64_t b, uint64_t step)
{
  return splitmix64(splitmix64(splitmix64(splitmix64(seed ^ stream) ^ a) ^ b) ^ step);
}

// uniform in (0, 1]: 53 bits
inline double random_uniform(uint64_t key, uint64_t n)
{
  return (double) ((splitmix64(key + n) >> 11) + 1) * 0x1.0p-53;
}

// three independent unit normals for one key
inline void random_normal3(uint64_t key, double *w)
{
  const double twopi = 6.283185307179586;
  const double r1 = sqrt(-2.0 * log(random_uniform(key, 0)));
  const double p1 = twopi * random_uniform(key, 1);
  const double r2 = sqrt(-2.0 * log(random_uniform(key, 2)));
  const double p2 = twopi * random_uniform(key, 3);
  w[0] = r1 * cos(p1);
  w[1] = r1 * sin(p1);
  w[2] = r2 * cos(p2);
}

// the streams of the package's noise sources (the same seed gives independent numbers)
enum : uint64_t { STREAM_DAMP = 0x7d41a3c5ULL, STREAM_DASHPOT = 0x2b6e93f1ULL };

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
