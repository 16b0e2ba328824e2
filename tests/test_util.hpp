// Shared helpers for the test suites.
#pragma once

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath::test {

inline std::string source_path(const std::string& relative) {
  return std::string(FLIGHTPATH_SOURCE_DIR) + "/" + relative;
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

inline std::vector<Vec3> random_points(std::mt19937_64& rng, int count, double scale = 1.0) {
  std::uniform_real_distribution<double> d(-scale, scale);
  std::vector<Vec3> p(static_cast<size_t>(count));
  for (Vec3& x : p) x = Vec3(d(rng), d(rng), d(rng));
  return p;
}

// The seed's BezierBlend(k, mu, n), transcribed: the factorial blending function.
inline double seed_bezier_blend(int k, double mu, int n) {
  int nn = n, kn = k, nkn = n - k;
  double blend = 1;
  while (nn >= 1) {
    blend *= nn;
    nn--;
    if (kn > 1) {
      blend /= static_cast<double>(kn);
      kn--;
    }
    if (nkn > 1) {
      blend /= static_cast<double>(nkn);
      nkn--;
    }
  }
  if (k > 0) blend *= std::pow(mu, static_cast<double>(k));
  if (n - k > 0) blend *= std::pow(1 - mu, static_cast<double>(n - k));
  return blend;
}

}  // namespace flightpath::test
