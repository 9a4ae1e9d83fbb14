// YAML-driven style tests in the manner of LAMMPS's unittest/force-styles: each YAML file
// names a system, a pair style with coefficients and the fixes.
// - kind pair (test_pair_style's layout): forces and rates after setup and positions,
//   velocities and rates after a few steps against the references stored in the file, and,
//   where the file asks, single() of a sub-style and Pair::extract() values;
// - kind fix (test_fix_timestep's layout): positions, velocities and rates after the run
//   and the global scalar and vector of the fix with ID "test".
// Each with newton on and off, after a restart (kind fix: in the middle of the run) and
// after a write_data/read_data round trip.
//
//   test_yaml_styles file.yaml          run the comparisons
//   test_yaml_styles -g file.yaml       regenerate the references in file.yaml

#include "test_runner.h"
#include "tribo_test.h"

#include "comm.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "version.h"

#include "yaml-cpp/yaml.h"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>

namespace {

std::string yaml_file;
bool generate = false;

// per-atom table: tag -> values
using AtomTable = std::map<int, std::vector<double>>;

struct Config {
  YAML::Node node;
  std::string dir;
  double epsilon() const { return node["epsilon"].as<double>(); }
  bool fix_kind() const { return node["kind"] && node["kind"].as<std::string>() == "fix"; }
  bool hybrid() const { return node["pair_style"].as<std::string>().rfind("hybrid", 0) == 0; }
  int steps() const { return node["run_steps"].as<int>(); }
  std::vector<std::string> lines(const char *key) const
  {
    std::vector<std::string> out;
    if (!node[key]) return out;
    std::istringstream in(node[key].as<std::string>());
    std::string line;
    while (std::getline(in, line))
      if (!line.empty()) out.push_back(line);
    return out;
  }
};

AtomTable parse_table(const YAML::Node &n)
{
  AtomTable t;
  if (!n) return t;
  std::istringstream in(n.as<std::string>());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int tag;
    if (!(ls >> tag)) continue;
    double v;
    while (ls >> v) t[tag].push_back(v);
  }
  return t;
}

std::string format_table(const AtomTable &t)
{
  std::string s;
  for (const auto &kv : t) {
    s += std::to_string(kv.first);
    for (double v : kv.second) s += fmt::format(" {:.16e}", v);
    s += "\n";
  }
  return s;
}

}    // namespace

class YamlStyle : public TriboTest::LammpsTest {
 protected:
  Config cfg;

  void SetUp() override
  {
    cfg.node = YAML::LoadFile(yaml_file);
    const auto slash = yaml_file.find_last_of('/');
    cfg.dir = (slash == std::string::npos) ? "." : yaml_file.substr(0, slash);
    open();
  }

  // TRIBO_SPH_TEST_OMP=N runs the references through the OPENMP variants with N threads
  void openmp()
  {
    const char *nthreads = std::getenv("TRIBO_SPH_TEST_OMP");
    if (nthreads) cmds({std::string("package omp ") + nthreads, "suffix omp"});
  }

  void build(bool newton)
  {
    openmp();
    cmd("variable newton_pair index " + std::string(newton ? "on" : "off"));
    cmd(std::string("newton ") + (newton ? "on" : "off"));
    cmds(cfg.lines("pre_commands"));
    cmd("variable dir index " + cfg.dir);
    cmd("include " + cfg.dir + "/" + cfg.node["input_file"].as<std::string>());
    cmd("pair_style " + cfg.node["pair_style"].as<std::string>());
    for (const auto &c : cfg.lines("pair_coeff")) cmd("pair_coeff " + c);
    for (const auto &c : cfg.lines("post_commands")) {
      if (c.rfind("include ", 0) == 0)
        cmd("include " + cfg.dir + "/" + c.substr(8));
      else
        cmd(c);
    }
  }

  // tag -> per-atom values of what "which" names
  AtomTable collect(const std::string &which)
  {
    auto *atom = lmp->atom;
    const int n = (int) std::lround(sum_atoms([](int) { return 1.0; }));
    const int ncols = (which == "rates") ? 2 : 3;
    std::vector<double> mine((size_t) n * ncols, 0.0), all(mine.size());
    const double *drho = dvec("tribo_drho_prev");
    const double *de = dvec("tribo_de_prev");
    for (int i = 0; i < atom->nlocal; i++) {
      double *p = &mine[(size_t) ncols * (atom->tag[i] - 1)];
      if (which == "forces")
        for (int k = 0; k < 3; k++) p[k] = atom->f[i][k];
      else if (which == "pos")
        for (int k = 0; k < 3; k++) p[k] = atom->x[i][k];
      else if (which == "vel")
        for (int k = 0; k < 3; k++) p[k] = atom->v[i][k];
      else
        p[0] = drho[i], p[1] = de[i];
    }
    MPI_Allreduce(mine.data(), all.data(), (int) all.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    AtomTable t;
    for (int tag = 1; tag <= n; tag++)
      t[tag] = std::vector<double>(all.begin() + (size_t) ncols * (tag - 1),
                                   all.begin() + (size_t) ncols * tag);
    return t;
  }

  // relative to the largest magnitude of each column, as force-styles does per value
  void compare(const AtomTable &got, const char *key, double eps, const std::string &stage)
  {
    const AtomTable ref = parse_table(cfg.node[key]);
    ASSERT_FALSE(ref.empty()) << key << " missing in " << yaml_file << "; regenerate with -g";
    ASSERT_EQ(got.size(), ref.size()) << key;
    const size_t ncols = ref.begin()->second.size();
    std::vector<double> scale(ncols, 1e-300);
    for (const auto &kv : ref)
      for (size_t c = 0; c < ncols; c++) scale[c] = std::max(scale[c], std::fabs(kv.second[c]));
    for (const auto &kv : ref)
      for (size_t c = 0; c < ncols; c++)
        EXPECT_NEAR(got.at(kv.first)[c], kv.second[c], eps * scale[c])
            << stage << ": " << key << " atom " << kv.first << " column " << c;
  }

  // after read_restart or read_data: what those files do not restore (the fixes, the groups
  // and time step of a data file, and the coefficients of a hybrid's sub-styles, which LAMMPS
  // does not store); groups given again by atom ID are the same groups
  void reissue()
  {
    if (cfg.hybrid())
      for (const auto &c : cfg.lines("pair_coeff")) cmd("pair_coeff " + c);
    for (const auto &c : cfg.lines("post_commands"))
      if (c.rfind("fix ", 0) == 0 || c.rfind("group ", 0) == 0 || c.rfind("timestep ", 0) == 0)
        cmd(c);
  }

  // global scalar (if any) and vector of fix "test"
  std::vector<double> fix_globals()
  {
    std::vector<double> out;
    auto *fix = lmp->modify->get_fix_by_id("test");
    EXPECT_NE(fix, nullptr) << "the file defines no fix with ID test";
    if (!fix) return out;
    if (fix->scalar_flag) out.push_back(fix->compute_scalar());
    if (fix->vector_flag)
      for (int k = 0; k < fix->size_vector; k++) out.push_back(fix->compute_vector(k));
    return out;
  }

  void compare_values(const std::vector<double> &got, const char *key, double eps,
                      const std::string &stage)
  {
    ASSERT_TRUE(cfg.node[key]) << key << " missing in " << yaml_file << "; regenerate with -g";
    std::istringstream in(cfg.node[key].as<std::string>());
    std::vector<double> ref;
    double v;
    while (in >> v) ref.push_back(v);
    ASSERT_EQ(got.size(), ref.size()) << stage << ": " << key;
    for (size_t k = 0; k < ref.size(); k++)
      EXPECT_NEAR(got[k], ref[k], eps * std::fabs(ref[k]) + 1e-300)
          << stage << ": " << key << " element " << k + 1;
  }

  // kind fix: the state after the remaining steps, and the fix's globals
  void check_run(const std::string &stage, int steps)
  {
    const double eps = cfg.epsilon();
    cmd(fmt::format("run {} post no", steps));
    compare(collect("pos"), "run_pos", eps, stage);
    compare(collect("vel"), "run_vel", eps, stage);
    compare(collect("rates"), "run_rates", eps, stage);
    compare_values(fix_globals(), "global_values", eps, stage);
  }

  // kind pair, where the file lists them: single() of a sub-style at given distances and
  // Pair::extract() of per-type-pair arrays (dim 2) and scalars (dim 0)
  LAMMPS_NS::Pair *single_style()
  {
    if (!cfg.node["single_style"]) return lmp->force->pair;
    return lmp->force->pair_match(cfg.node["single_style"].as<std::string>(), 1, 0);
  }
  std::vector<double> singles()
  {
    std::vector<double> out;
    auto *pair = single_style();
    EXPECT_NE(pair, nullptr);
    if (!pair) return out;
    for (const auto &line : cfg.lines("single")) {
      std::istringstream in(line);
      int itype, jtype;
      double r, fforce = 0.0;
      in >> itype >> jtype >> r;
      const double e = pair->single(0, 0, itype, jtype, r * r, 1.0, 1.0, fforce);
      out.push_back(fforce);
      out.push_back(e);
    }
    return out;
  }
  std::vector<double> extracts()
  {
    std::vector<double> out;
    auto *pair = single_style();
    if (!pair) return out;
    const int ntypes = lmp->atom->ntypes;
    for (const auto &line : cfg.lines("extract")) {
      std::istringstream in(line);
      std::string name;
      int want;
      in >> name >> want;
      int dim = -1;
      void *ptr = pair->extract(name.c_str(), dim);
      EXPECT_NE(ptr, nullptr) << name;
      EXPECT_EQ(dim, want) << name;
      if (!ptr || dim != want) continue;
      if (dim == 0) {
        out.push_back(*(double *) ptr);
      } else {
        auto **a = (double **) ptr;
        for (int i = 1; i <= ntypes; i++)
          for (int j = i; j <= ntypes; j++) out.push_back(a[i][j]);
      }
    }
    return out;
  }
  void check_extras(const std::string &stage)
  {
    if (cfg.node["single"]) compare_values(singles(), "single_values", cfg.epsilon(), stage);
    if (cfg.node["extract"]) compare_values(extracts(), "extract_values", cfg.epsilon(), stage);
  }

  void check_all(const std::string &stage, bool init_only = false)
  {
    const double eps = cfg.epsilon();
    compare(collect("forces"), "init_forces", eps, stage);
    compare(collect("rates"), "init_rates", eps, stage);
    if (init_only) return;
    cmd(fmt::format("run {} post no", cfg.node["run_steps"].as<int>()));
    compare(collect("pos"), "run_pos", 5 * eps, stage);
    compare(collect("vel"), "run_vel", 5 * eps, stage);
    compare(collect("rates"), "run_rates", 5 * eps, stage);
    check_extras(stage);
  }

  // the full test of each kind for a system built with newton on or off
  void check_kind(const std::string &stage)
  {
    if (cfg.fix_kind()) {
      check_run(stage, cfg.steps());
    } else {
      cmd("run 0 post no");
      check_all(stage);
    }
  }
};

namespace {
std::string format_values(const std::vector<double> &v)
{
  std::string s;
  for (double x : v) s += fmt::format("{}{:.16e}", s.empty() ? "" : " ", x);
  return s;
}
}    // namespace

TEST_F(YamlStyle, Generate)
{
  if (!generate) GTEST_SKIP() << "only with -g";
  build(true);
  if (!cfg.fix_kind()) cmd("run 0 post no");
  YAML::Node out = cfg.node;
  out["lammps_version"] = std::string(LAMMPS_VERSION);
  char date[16];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::localtime(&now));
  out["date_generated"] = std::string(date);
  out["natoms"] = (int) collect("pos").size();
  if (!cfg.fix_kind()) {
    out["init_forces"] = format_table(collect("forces"));
    out["init_rates"] = format_table(collect("rates"));
  }
  cmd(fmt::format("run {} post no", cfg.steps()));
  out["run_pos"] = format_table(collect("pos"));
  out["run_vel"] = format_table(collect("vel"));
  out["run_rates"] = format_table(collect("rates"));
  if (cfg.fix_kind()) out["global_values"] = format_values(fix_globals());
  if (cfg.node["single"]) out["single_values"] = format_values(singles());
  if (cfg.node["extract"]) out["extract_values"] = format_values(extracts());
  if (lmp->comm->me == 0) {
    YAML::Emitter em;
    em << YAML::BeginDoc << YAML::BeginMap;
    for (const auto &kv : out) {
      const std::string value = kv.second.as<std::string>();
      em << YAML::Key << kv.first.as<std::string>() << YAML::Value;
      if (value.find('\n') != std::string::npos)
        em << YAML::Literal << value;
      else
        em << value;
    }
    em << YAML::EndMap << YAML::EndDoc;
    std::ofstream(yaml_file) << em.c_str() << "\n";
  }
}

TEST_F(YamlStyle, NewtonOn)
{
  if (generate) GTEST_SKIP();
  build(true);
  check_kind("newton on");
}

TEST_F(YamlStyle, NewtonOff)
{
  if (generate) GTEST_SKIP();
  build(false);
  check_kind("newton off");
}

TEST_F(YamlStyle, RestartRoundTrip)
{
  if (generate) GTEST_SKIP();
  // kind fix: half the run, the restart, the other half
  const int first = cfg.fix_kind() ? cfg.steps() / 2 : 0;
  build(true);
  cmds({fmt::format("run {} post no", first), "write_restart yaml_test.restart"});
  close();
  open();
  openmp();
  cmd("read_restart yaml_test.restart");
  reissue();
  if (cfg.fix_kind()) {
    check_run("restart", cfg.steps() - first);
  } else {
    cmd("run 0 post no");
    check_all("restart");
  }
  if (lmp->comm->me == 0) std::remove("yaml_test.restart");
}

TEST_F(YamlStyle, DataFileRoundTrip)
{
  if (generate) GTEST_SKIP();
  build(true);
  cmds({"run 0 post no", "write_data yaml_test.data pair ij"});
  close();
  open();
  openmp();
  // the state fixes are declared before read_data so that their sections are read; fix
  // tribo/sph and fix tribo/heat then adopt them
  // the property fixes are declared before read_data so that their sections are read (the
  // file's data_properties, "ID properties" per line; by default the state of fix sph and
  // fix heat); the styles then adopt them
  std::vector<std::string> props = cfg.lines("data_properties");
  if (props.empty()) {
    bool heat = false;
    for (const auto &c : cfg.lines("post_commands")) heat = heat || c.find("tribo/heat") != std::string::npos;
    props.emplace_back("sph_STATE d_tribo_rho d_tribo_e d2_tribo_s 6 ghost no");
    if (heat) props.emplace_back("heat_STATE temperature d_tribo_dtemp_prev ghost yes");
  }
  cmds({"units micro", "atom_style atomic", "atom_modify map array", "boundary f f f"});
  std::string read = "read_data yaml_test.data";
  for (const auto &p : props) {
    const std::string id = p.substr(0, p.find(' '));
    cmd("fix " + id + " all property/atom" + p.substr(id.size()));
    read += " fix " + id + " NULL " + id;
  }
  cmds({"comm_modify vel yes", "pair_style " + cfg.node["pair_style"].as<std::string>(), read});
  reissue();
  if (cfg.fix_kind()) {
    check_run("data file", cfg.steps());
  } else {
    cmd("run 0 post no");
    check_all("data file", true);
  }
  if (lmp->comm->me == 0) std::remove("yaml_test.data");
}

int main(int argc, char **argv)
{
  return run_tests_with_mpi(argc, argv, [](int n, char **args, int me) {
    for (int i = 1; i < n; i++) {
      if (std::string(args[i]) == "-g")
        generate = true;
      else
        yaml_file = args[i];
    }
    if (yaml_file.empty() && me == 0) std::fprintf(stderr, "usage: test_yaml_styles [-g] file.yaml\n");
    return !yaml_file.empty();
  });
}
