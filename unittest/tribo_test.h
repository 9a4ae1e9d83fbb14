// Shared helpers of the TRIBO-SPH tests: a LAMMPS instance with the plugin loaded, commands,
// error assertions and MPI-reduced per-atom sums.

#ifndef TRIBO_TEST_H
#define TRIBO_TEST_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"

#include "gtest/gtest.h"

#include <mpi.h>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#ifndef TRIBO_SPH_PLUGIN
#error "TRIBO_SPH_PLUGIN must name the plugin to load"
#endif

namespace TriboTest {

// the plugin under test: TRIBO_SPH_TEST_PLUGIN overrides the one the test was built with
// (ctest runs the pair tests again against the scalar build of the pair loop)
inline std::string plugin_file()
{
  const char *p = std::getenv("TRIBO_SPH_TEST_PLUGIN");
  return (p && *p) ? p : TRIBO_SPH_PLUGIN;
}

inline std::string source_dir()
{
  return TRIBO_SPH_SOURCE_DIR;
}

class LammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;

  void SetUp() override { open(); }
  void TearDown() override { close(); }

  void open(const std::string &screen = "none")
  {
    std::vector<std::string> args = {"tribotest", "-log", "none", "-nocite", "-screen", screen};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    lmp = new LAMMPS_NS::LAMMPS((int) argv.size(), argv.data(), MPI_COMM_WORLD);
    cmd("plugin load " + plugin_file());
  }
  void close()
  {
    delete lmp;
    lmp = nullptr;
  }
  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }
  int nprocs() const
  {
    int n;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
  // sum over all atoms of a per-local-atom value
  double sum_atoms(const std::function<double(int)> &fn) const
  {
    double mine = 0.0, all = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) mine += fn(i);
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }
  double max_atoms(const std::function<double(int)> &fn) const
  {
    double mine = -1.0e300, all = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) mine = std::max(mine, fn(i));
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return all;
  }
  double *dvec(const char *name) const
  {
    int flag, cols;
    const int idx = lmp->atom->find_custom(name, flag, cols);
    EXPECT_GE(idx, 0) << name;
    return (idx >= 0) ? lmp->atom->dvector[idx] : nullptr;
  }
  double **darr(const char *name) const
  {
    int flag, cols;
    const int idx = lmp->atom->find_custom(name, flag, cols);
    EXPECT_GE(idx, 0) << name;
    return (idx >= 0) ? lmp->atom->darray[idx] : nullptr;
  }
  double mass_of(int i) const
  {
    return lmp->atom->rmass ? lmp->atom->rmass[i] : lmp->atom->mass[lmp->atom->type[i]];
  }
  // what LAMMPS writes to its log file (messages and warnings) while the commands run; the
  // log is rank 0's, so other ranks get an empty string
  std::string logged(const std::vector<std::string> &lines)
  {
    const std::string file = "tribotest_logged.txt";
    cmd("log " + file);
    cmds(lines);
    cmd("log none");
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me != 0) return "";
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
};

}    // namespace TriboTest

// The command (or block) must raise a LAMMPS error whose message matches the regex.
#define EXPECT_LMP_ERROR(code, pattern)                                                  \
  do {                                                                                   \
    bool caught_ = false;                                                                \
    try {                                                                                \
      code;                                                                              \
    } catch (LAMMPS_NS::LAMMPSException & e_) {                                          \
      caught_ = true;                                                                    \
      EXPECT_TRUE(std::regex_search(std::string(e_.what()), std::regex(pattern)))        \
          << "message: " << e_.what() << "\nexpected: " << (pattern);                    \
    }                                                                                    \
    EXPECT_TRUE(caught_) << "no LAMMPS error for: " #code;                               \
  } while (0)

#endif
