// Per-particle tensor algebra: the hand-written Hooke/Jaumann rate of tribo_sph_physics.h
// against the same formula with Eigen's fixed-size matrices, on the same random inputs.
// Prints ns per call and the largest difference.  Build: see bench/CMakeLists.txt.

#include "tribo_sph_physics.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

static void jaumann_eigen(const double *s6, const double *l9, double g, double *ds)
{
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> l(l9);
  Eigen::Matrix3d s;
  s << s6[0], s6[3], s6[4], s6[3], s6[1], s6[5], s6[4], s6[5], s6[2];
  const Eigen::Matrix3d d = 0.5 * (l + l.transpose());
  const Eigen::Matrix3d w = 0.5 * (l - l.transpose());
  const Eigen::Matrix3d r =
      2.0 * g * (d - d.trace() / 3.0 * Eigen::Matrix3d::Identity()) + s * w.transpose() + w * s;
  ds[0] = r(0, 0), ds[1] = r(1, 1), ds[2] = r(2, 2), ds[3] = r(0, 1), ds[4] = r(0, 2),
  ds[5] = r(1, 2);
}

int main()
{
  const int n = 1 << 16, reps = 200;
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> s(6 * n), l(9 * n), a(6 * n), b(6 * n);
  for (auto &v : s) v = u(gen);
  for (auto &v : l) v = u(gen);
  auto time = [&](auto fn, std::vector<double> &out) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; r++)
      for (int i = 0; i < n; i++) fn(&s[6 * i], &l[9 * i], 5.25e7 + r, &out[6 * i]);
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::nano>(t1 - t0).count() / ((double) n * reps);
  };
  for (int round = 0; round < 3; round++) {
    const double th = time(TriboSPH::jaumann_rate, a);
    const double te = time(jaumann_eigen, b);
    double diff = 0.0;
    for (int k = 0; k < 6 * n; k++) diff = std::max(diff, std::fabs(a[k] - b[k]) / (1.0 + std::fabs(a[k])));
    std::printf("round %d: hand-written %.2f ns/call, Eigen %.2f ns/call, ratio Eigen/hand %.2f, max rel diff %.1e\n",
                round, th, te, te / th, diff);
  }
  return 0;
}
