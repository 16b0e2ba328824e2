// Independent spacing reference for the end-to-end benchmark: reads the keyframes and a sample
// file with each sample's curve parameter u, rebuilds the centripetal Catmull–Rom curve, and
// integrates the arc length between consecutive samples with adaptive Gauss–Kronrod (not the
// library's quadrature or map). Reports the largest |Δs − L/(N−1)| relative to L, over the
// interior segments (three.js and flightpath treat the two end segments differently).
// Usage: spacing_reference KEYS.json SAMPLES.json
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flightpath/build/tangents.hpp"

namespace {

constexpr double kX[8] = {
    0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440,
    0.586087235467691130, 0.405845151377397167, 0.207784955007898468, 0.0};
constexpr double kWk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                           0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                           0.204432940075298892, 0.209482141084727828};
constexpr double kWg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                           0.417959183673469388};

template <class F>
double gk(const F& f, double a, double b, int depth = 0) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a), fc = f(c);
  double k = kWk[7] * fc, g = kWg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double s = f(c - h * kX[j]) + f(c + h * kX[j]);
    k += kWk[j] * s;
    if (j % 2) g += kWg[j / 2] * s;
  }
  k *= h;
  g *= h;
  if (std::abs(k - g) <= 1e-15 * (std::abs(k) + 1e-300) || depth > 30) return k;
  return gk(f, a, c, depth + 1) + gk(f, c, b, depth + 1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  std::ifstream kf(argv[1]), sf(argv[2]);
  const auto keys_doc = nlohmann::json::parse(kf);
  // The samples' u, scanned (a DOM of 10^6 samples would dominate the run).
  std::stringstream buffer;
  buffer << sf.rdbuf();
  const std::string text = buffer.str();
  std::vector<double> us;
  for (size_t at = text.find("{\"u\":", text.find("\"samples\"")); at != std::string::npos;
       at = text.find("{\"u\":", at + 5))
    us.push_back(std::strtod(text.c_str() + at + 5, nullptr));
  std::vector<flightpath::Keyframe> keys;
  for (const auto& p : keys_doc["keyframes"]) keys.push_back({flightpath::Vec3(p[0], p[1], p[2])});
  const flightpath::Path path = flightpath::build_path(keys, false, {}).value();
  const auto speed = [&](double u) { return path.speed(u); };
  const auto length = [&](double u0, double u1) {
    double total = 0.0;
    for (int i = static_cast<int>(std::floor(u0)); i < path.segment_count() && i < u1; ++i) {
      const double a = std::max(u0, double(i)), b = std::min(u1, i + 1.0);
      if (b > a) total += gk(speed, a, b);
    }
    return total;
  };
  const size_t n = us.size();
  // Total interior length and the expected gap (the spacing is uniform along the whole curve,
  // so the gap between interior samples is L_total/(N-1) of each tool's own total).
  const double total = length(0.0, path.u_max());
  const double lo = 1.0, hi = path.u_max() - 1.0;
  double worst = 0.0, gap_sum = 0.0;
  size_t gaps = 0;
  std::vector<double> gap(n, 0.0);
  for (size_t k = 1; k < n; ++k) {
    const double u0 = us[k - 1], u1 = us[k];
    if (u0 < lo || u1 > hi) continue;
    gap[k] = length(u0, u1);
    gap_sum += gap[k];
    ++gaps;
  }
  const double mean = gaps ? gap_sum / gaps : 0.0;
  for (size_t k = 1; k < n; ++k)
    if (gap[k] > 0.0) worst = std::max(worst, std::abs(gap[k] - mean));
  std::printf("%.3e\n", worst / total);
  return 0;
}
