// Sampling a path at given parameters.
#include "flightpath/runtime/sampling.hpp"

#include <algorithm>

#include "flightpath/runtime/arc_length.hpp"

namespace flightpath {

void fill_samples_at_parameters(const Path& path, Samples* samples) {
  const size_t n = samples->u.size();
  samples->s.resize(n);
  samples->position.resize(n);
  samples->tangent.resize(n);
  samples->curvature.resize(n);
  // s accumulates along the (non-decreasing) parameters: whole segments are added once each.
  int current = 0;
  double current_start = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double u = samples->u[k];
    int i;
    double t;
    path.locate(u, &i, &t);
    while (current < i) current_start += segment_arc_length(path, current++);
    samples->s[k] = current_start + segment_arc_length(path, i, 0.0, t);
    samples->position[k] = path.position(u);
    samples->tangent[k] = path.tangent(u);
    samples->curvature[k] = path.curvature(u);
  }
}

void samples_at_distances(const ArcLengthMap& map, Span<const double> s, Span<double> u,
                          Span<Vec3> position, Span<Vec3> tangent,
                          Span<double> curvature) noexcept {
  const size_t n =
      std::min({s.size(), u.size(), position.size(), tangent.size(), curvature.size()});
  map.parameters_at(Span<const double>(s.data(), n), Span<double>(u.data(), n));
  const Path& path = map.path();
  for (size_t k = 0; k < n; ++k) {
    position[k] = path.position(u[k]);
    tangent[k] = path.tangent(u[k]);
    curvature[k] = path.curvature(u[k]);
  }
}

void fill_samples_at_distances(const ArcLengthMap& map, Samples* samples) {
  const size_t n = samples->s.size();
  samples->u.resize(n);
  samples->position.resize(n);
  samples->tangent.resize(n);
  samples->curvature.resize(n);
  samples_at_distances(map, samples->s, samples->u, samples->position, samples->tangent,
                       samples->curvature);
}

Samples sample_by_parameter(const Path& path, int per_segment) {
  if (per_segment < 1) per_segment = 1;
  Samples out;
  const int segments = path.segment_count();
  out.u.reserve(static_cast<size_t>(segments) * static_cast<size_t>(per_segment) + 1);
  for (int i = 0; i < segments; ++i)
    for (int k = 0; k < per_segment; ++k) out.u.push_back(i + static_cast<double>(k) / per_segment);
  out.u.push_back(path.u_max());
  fill_samples_at_parameters(path, &out);
  return out;
}

}  // namespace flightpath
