// The frame track's build: a grid of nodes per segment, the rotation-minimizing frame carried
// along it, and each mode's twist θ(s) with its slope at every node.
#include "flightpath/build/frames.hpp"

#include <algorithm>
#include <cmath>

#include "detail/numerics.hpp"
#include "runtime/rotation_minimizing.hpp"

namespace flightpath {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// An angle wrapped to (−π, π].
double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

Vec3 turn(const Vec3& r, const Vec3& t, double theta) {
  return std::cos(theta) * r + std::sin(theta) * t.cross(r);
}

struct GridPoint {
  int segment = 0;
  double t = 0.0;  // Local parameter on the segment.
};

// Slopes by the derivative of the parabola through each node and its neighbours at other s
// (Bessel), one-sided at the ends; for the nodes where `known` is false.
void fill_slopes(const std::vector<FrameTrack::Node>& nodes, const std::vector<double>& value,
                 const std::vector<bool>& known, std::vector<double>* slope) {
  const std::size_t n = nodes.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (known[j]) continue;
    std::size_t l = j, r = j;
    while (l > 0 && !(nodes[l].s < nodes[j].s)) --l;
    while (r + 1 < n && !(nodes[r].s > nodes[j].s)) ++r;
    const bool has_l = nodes[l].s<nodes[j].s, has_r = nodes[r].s> nodes[j].s;
    if (has_l && has_r) {
      const double hl = nodes[j].s - nodes[l].s, hr = nodes[r].s - nodes[j].s;
      const double dl = (value[j] - value[l]) / hl, dr = (value[r] - value[j]) / hr;
      (*slope)[j] = (dl * hr + dr * hl) / (hl + hr);
    } else if (has_l) {
      (*slope)[j] = (value[j] - value[l]) / (nodes[j].s - nodes[l].s);
    } else if (has_r) {
      (*slope)[j] = (value[r] - value[j]) / (nodes[r].s - nodes[j].s);
    } else {
      (*slope)[j] = 0.0;
    }
  }
}

// Steffen's monotone slopes of values over the nodes (no overshoot of a rate-limited roll).
std::vector<double> monotone_slopes(const std::vector<FrameTrack::Node>& nodes,
                                    const std::vector<double>& value) {
  const std::size_t n = nodes.size();
  std::vector<double> m(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t l = j, r = j;
    while (l > 0 && !(nodes[l].s < nodes[j].s)) --l;
    while (r + 1 < n && !(nodes[r].s > nodes[j].s)) ++r;
    if (!(nodes[l].s < nodes[j].s) || !(nodes[r].s > nodes[j].s)) continue;
    const double hl = nodes[j].s - nodes[l].s, hr = nodes[r].s - nodes[j].s;
    m[j] = detail::steffen_slope(hl, hr, (value[j] - value[l]) / hl, (value[r] - value[j]) / hr);
  }
  return m;
}

// Per-key roll along s: Steffen's monotone Hermite through (s_i, roll_i) (periodic on a closed
// path), its value and slope at s.
class KeyRoll {
 public:
  KeyRoll(std::vector<double> s, std::vector<double> roll, bool periodic, double length)
      : s_(std::move(s)), y_(std::move(roll)) {
    if (periodic && !s_.empty() && s_.back() < length) {
      s_.push_back(length);
      y_.push_back(y_.front());
    }
    const std::size_t n = s_.size();
    m_.assign(n, 0.0);
    const auto slope_between = [&](double h0, double d0, double h1, double d1) {
      return h0 > 0 && h1 > 0 ? detail::steffen_slope(h0, h1, d0, d1) : 0.0;
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = s_[i] - s_[i - 1], h1 = s_[i + 1] - s_[i];
      m_[i] = slope_between(h0, h0 > 0 ? (y_[i] - y_[i - 1]) / h0 : 0.0, h1,
                            h1 > 0 ? (y_[i + 1] - y_[i]) / h1 : 0.0);
    }
    if (periodic && n >= 3) {
      // The seam is an interior key of the periodic curve: the last interval precedes the first.
      const double h0 = s_[n - 1] - s_[n - 2], h1 = s_[1] - s_[0];
      m_[0] = m_[n - 1] = slope_between(h0, h0 > 0 ? (y_[n - 1] - y_[n - 2]) / h0 : 0.0, h1,
                                        h1 > 0 ? (y_[1] - y_[0]) / h1 : 0.0);
    }
  }
  bool empty() const { return s_.empty(); }
  void at(double s, double* value, double* slope) const {
    const std::size_t n = s_.size();
    *slope = 0.0;
    if (n == 1 || s <= s_.front()) {
      *value = y_.front();
      return;
    }
    if (s >= s_.back()) {
      *value = y_.back();
      return;
    }
    std::size_t i =
        static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
    const double h = s_[i + 1] - s_[i];
    if (!(h > 0)) {
      *value = y_[i + 1];
      return;
    }
    const double f = (s - s_[i]) / h;
    *value = detail::hermite(y_[i], y_[i + 1], m_[i], m_[i + 1], h, f);
    *slope = detail::hermite_derivative(y_[i], y_[i + 1], m_[i], m_[i + 1], h, f);
  }

 private:
  std::vector<double> s_, y_, m_;
};

// A rate limiter run forwards (and, reversed, backwards): each step may change the value by at
// most rate·dt. Periodic sequences run two laps and keep the second.
std::vector<double> rate_limited(const std::vector<double>& raw, const std::vector<double>& dt,
                                 double rate, bool periodic) {
  const std::size_t n = raw.size();
  std::vector<double> out(n);
  if (n == 0) return out;
  out[0] = raw[0];
  const int laps = periodic ? 2 : 1;
  double prev = raw[0];
  for (int lap = 0; lap < laps; ++lap)
    for (std::size_t j = (lap == 0 ? 1 : 0); j < n; ++j) {
      const double step = rate * dt[j];  // dt[0] is the seam's step (zero: same point).
      prev = std::clamp(raw[j], prev - step, prev + step);
      out[j] = prev;
    }
  return out;
}

// The RMF along the grid nodes (positions and tangents set), each mode's twist and its slope,
// the seam correction of a closed path and the node quaternions.
void twist_nodes(const ArcLengthMap& map, const Timeline& timeline,
                 const std::vector<double>& key_s, const std::vector<double>& key_roll_degrees,
                 const FrameOptions& o, const std::vector<GridPoint>& at,
                 std::vector<FrameTrack::Node>* nodes_out, double* seam_out) {
  using Mode = FrameOptions::Mode;
  std::vector<FrameTrack::Node>& nodes = *nodes_out;
  const Path& path = map.path();
  const double L = map.length();
  const bool closed = path.closed() && L > 0;
  const Vec3 world_up = o.up.norm() > 0 ? Vec3(o.up.normalized()) : Vec3::UnitZ();
  *seam_out = 0.0;
  const std::size_t n = nodes.size();

  // The rotation-minimizing frame along the grid, starting level to the world up.
  nodes[0].normal = detail::perpendicular_part(world_up, nodes[0].tangent,
                                               detail::any_perpendicular(nodes[0].tangent));
  for (std::size_t j = 1; j < n; ++j)
    nodes[j].normal =
        detail::double_reflection(nodes[j - 1].position, nodes[j - 1].tangent, nodes[j - 1].normal,
                                  nodes[j].position, nodes[j].tangent);

  // Derivatives with respect to s at a node: the unit tangent's (the curvature vector).
  const auto tangent_rate = [&](std::size_t j, Vec3* d1, Vec3* d2) {
    *d1 = path.derivative_on(at[j].segment, at[j].t, 1);
    *d2 = path.derivative_on(at[j].segment, at[j].t, 2);
    const double v2 = d1->squaredNorm();
    if (!(v2 > 0.0)) return Vec3(Vec3::Zero());
    const Vec3& t = nodes[j].tangent;
    return Vec3((*d2 - d2->dot(t) * t) / v2);
  };

  std::vector<double> theta(n, 0.0), slope(n, 0.0);
  std::vector<bool> known(n, true);
  if (o.mode == Mode::kUp || o.mode == Mode::kBank) {
    // Level: the up axis is the world up projected off the tangent. Its twist from the RMF is
    // θ_level, with dθ/ds = −(up·t)(t′·(t × l))/|P| (P = up − (up·t)t, l = P/|P|). Near a
    // vertical tangent the frame blends into the carried one (weight w), so it never flips.
    for (std::size_t j = 0; j < n; ++j) {
      const Vec3& t = nodes[j].tangent;
      const Vec3 p = world_up - world_up.dot(t) * t;
      const double pn = p.norm();
      const double w = std::clamp((pn - 1e-6) / 0.05, 0.0, 1.0);
      const double prev = j == 0 ? 0.0 : theta[j - 1];
      if (pn > 1e-12) {
        const Vec3 l = p / pn;
        const double level = detail::angle_about(nodes[j].normal, l, t);
        theta[j] = prev + w * wrap(level - prev);
        Vec3 d1, d2;
        const Vec3 tp = tangent_rate(j, &d1, &d2);
        if (w >= 1.0 && d1.squaredNorm() > 0.0)
          slope[j] = -world_up.dot(t) * tp.dot(t.cross(l)) / pn;
        else
          known[j] = false;
      } else {
        theta[j] = prev;
        known[j] = false;
      }
    }
    fill_slopes(nodes, theta, known, &slope);
  } else if (o.mode == Mode::kFrenet) {
    // Up = the binormal, its sign kept from node to node (no flips at inflections); where the
    // curve is straight the carried frame continues. The Frenet frame turns about the tangent
    // at the torsion τ = (B′ × B″)·B‴/|B′ × B″|² relative to the RMF.
    int first_defined = -1;
    for (std::size_t j = 0; j < n; ++j) {
      const Vec3& t = nodes[j].tangent;
      const Vec3 d1 = path.derivative_on(at[j].segment, at[j].t, 1);
      const Vec3 d2 = path.derivative_on(at[j].segment, at[j].t, 2);
      const Vec3 c = d1.cross(d2);
      const double speed3 = std::pow(d1.norm(), 3);
      const double prev = j == 0 ? 0.0 : theta[j - 1];
      if (speed3 > 0 && c.norm() / speed3 * std::max(L, 1e-300) > 1e-6) {
        const double b = detail::angle_about(nodes[j].normal,
                                             detail::perpendicular_part(c, t, nodes[j].normal), t);
        if (first_defined < 0) {
          first_defined = static_cast<int>(j);
          theta[j] = b;
        } else {
          const double d0 = wrap(b - prev), dpi = wrap(b + kPi - prev);
          theta[j] = prev + (std::abs(d0) <= std::abs(dpi) ? d0 : dpi);
        }
        const Vec3 d3 = path.derivative_on(at[j].segment, at[j].t, 3);
        slope[j] = c.dot(d3) / c.squaredNorm();
      } else {
        theta[j] = prev;
        known[j] = false;
      }
    }
    if (first_defined > 0)  // A straight start holds the first binormal (no jump later).
      for (int j = 0; j < first_defined; ++j)
        theta[static_cast<std::size_t>(j)] = theta[static_cast<std::size_t>(first_defined)];
    fill_slopes(nodes, theta, known, &slope);
  }

  if (o.mode == Mode::kBank) {
    // Coordinated turn: tan φ = v² κ_side / g toward the centre of the turn (κ_side the
    // curvature's component along the level frame's right), capped at max_bank, then rate-
    // limited in time both ways and averaged, so a curvature jump becomes a smooth roll.
    std::vector<double> raw(n), dt(n, 0.0), time(n);
    const double cap = o.max_bank_degrees * kDegree;
    for (std::size_t j = 0; j < n; ++j) {
      time[j] = timeline.time_at_distance(nodes[j].s);
      const double v = timeline.speed_at(time[j]);
      Vec3 d1, d2;
      const Vec3 kappa = tangent_rate(j, &d1, &d2);
      const Vec3 up = turn(nodes[j].normal, nodes[j].tangent, theta[j]);
      const double side = kappa.dot(nodes[j].tangent.cross(up));
      raw[j] = std::clamp(std::atan(v * v * side / o.gravity), -cap, cap);
      if (j > 0) dt[j] = std::max(0.0, time[j] - time[j - 1]);
    }
    // The cubic Hermite between nodes may be up to 1.5 times steeper than its data (Steffen's
    // slopes never exceed the larger neighbouring secant): limit the data by rate/1.5.
    const double rate = o.max_roll_rate_degrees * kDegree / 1.5;
    std::vector<double> forward = rate_limited(raw, dt, rate, closed);
    std::vector<double> rraw(raw.rbegin(), raw.rend()), rdt(n, 0.0);
    for (std::size_t j = 1; j < n; ++j) rdt[j] = dt[n - j];
    std::vector<double> backward = rate_limited(rraw, rdt, rate, closed);
    std::vector<double> roll(n);
    for (std::size_t j = 0; j < n; ++j) roll[j] = 0.5 * (forward[j] + backward[n - 1 - j]);
    const std::vector<double> roll_slope = monotone_slopes(nodes, roll);
    for (std::size_t j = 0; j < n; ++j) {
      theta[j] += roll[j];
      slope[j] += roll_slope[j];
    }
  }

  bool any_roll = false;
  for (double r : key_roll_degrees) any_roll = any_roll || r != 0.0;
  if (any_roll && key_s.size() == key_roll_degrees.size()) {
    std::vector<double> radians(key_roll_degrees.size());
    for (std::size_t i = 0; i < radians.size(); ++i) radians[i] = key_roll_degrees[i] * kDegree;
    const KeyRoll roll(key_s, radians, closed, L);
    for (std::size_t j = 0; j < n; ++j) {
      double value, rate;
      roll.at(nodes[j].s, &value, &rate);
      theta[j] += value;
      slope[j] += rate;
    }
  }

  // A closed path: the frame must arrive where it started. Whatever twist is left at the seam
  // (for rmf the holonomy, else rounding), wrapped to (−π, π], is undone linearly along s.
  if (closed && n > 1) {
    const FrameTrack::Node& first = nodes.front();
    const FrameTrack::Node& last = nodes.back();
    const Vec3 arrived = detail::double_reflection(last.position, last.tangent,
                                                   turn(last.normal, last.tangent, theta.back()),
                                                   first.position, first.tangent);
    const double seam = detail::angle_about(
        arrived, turn(first.normal, first.tangent, theta.front()), first.tangent);
    *seam_out = seam;
    for (std::size_t j = 0; j < n; ++j) {
      theta[j] += seam * nodes[j].s / L;
      slope[j] += seam / L;
    }
  }

  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (std::size_t j = 0; j < n; ++j) {
    FrameTrack::Node& node = nodes[j];
    node.twist = theta[j];
    node.twist_slope = std::isfinite(slope[j]) ? slope[j] : 0.0;
    node.orientation = FrameTrack::frame_quaternion(
        node.tangent, turn(node.normal, node.tangent, node.twist), previous);
    previous = node.orientation;
  }
}

FrameTrack::Mode track_mode(FrameOptions::Mode mode) {
  switch (mode) {
    case FrameOptions::Mode::kFrenet:
      return FrameTrack::Mode::kFrenet;
    case FrameOptions::Mode::kUp:
      return FrameTrack::Mode::kUp;
    case FrameOptions::Mode::kBank:
      return FrameTrack::Mode::kBank;
    case FrameOptions::Mode::kRmf:
      return FrameTrack::Mode::kRmf;
    case FrameOptions::Mode::kNone:
      break;
  }
  return FrameTrack::Mode::kNone;
}

}  // namespace

Result<FrameTrack> build_frame_track(const ArcLengthMap& map, const Timeline& timeline,
                                     const std::vector<double>& key_s,
                                     const std::vector<double>& key_roll_degrees,
                                     const FrameOptions& options) {
  return build_frame_track(map, timeline, key_s, key_roll_degrees, options, nullptr);
}

Result<FrameTrack> build_frame_track(const ArcLengthMap& map, const Timeline& timeline,
                                     const std::vector<double>& key_s,
                                     const std::vector<double>& key_roll_degrees,
                                     const FrameOptions& o, FrameTrackReport* report) {
  using Mode = FrameOptions::Mode;
  if (report) *report = {};
  if (o.mode == Mode::kNone) return FrameTrack();
  if (o.mode == Mode::kBank && timeline.empty())
    return Error::at(ErrorCode::kInvalidInput, Location::option("frames.mode"),
                     "\"bank\" needs a timed path (\"timing\" or keyframe times) for its speeds");
  const Path& path = map.path();
  const double L = map.length();
  const int steps = std::max(1, o.steps_per_segment);

  // The grid: steps + 1 nodes in each segment of non-zero length, uniform in s, both ends;
  // then halved wherever the frame turns by more than kMaxTurn between two nodes (a tight turn,
  // a spin near a vertical tangent), so that no query is far from its node and the quaternions
  // keep their hemisphere from node to node.
  struct Cell {
    int segment;
    double s;
    bool end;  // The segment's end: t = 1 (the left side of a join).
  };
  std::vector<Cell> grid;
  for (int i = 0; i < path.segment_count(); ++i) {
    const double s0 = map.distance_at(i);
    const double s1 = i + 1 == path.segment_count() ? L : map.distance_at(i + 1);
    // A segment whose length is at the level of rounding of its coordinates has no direction
    // to frame (its tangent would be noise).
    double extent = 0.0;
    for (const Vec3& p : path.segment(i).control_points())
      extent = std::max(extent, p.lpNorm<Eigen::Infinity>());
    if (!(s1 - s0 > 1e-13 * extent)) continue;
    for (int k = 0; k <= steps; ++k)
      grid.push_back({i, k == steps ? s1 : s0 + (s1 - s0) * k / steps, k == steps});
  }
  if (grid.empty()) grid.push_back({0, 0.0, false});  // A point path: one node.
  constexpr double kMaxTurn = 0.25;                   // Radians between neighbouring nodes.
  const std::size_t max_nodes = 8 * grid.size();      // Refinement is bounded.
  for (int round = 0;; ++round) {
    std::vector<FrameTrack::Node> nodes(grid.size());
    std::vector<GridPoint> at(grid.size());
    for (std::size_t j = 0; j < grid.size(); ++j) {
      const Cell& c = grid[j];
      const double t = c.end ? 1.0 : std::clamp(map.parameter_at(c.s) - c.segment, 0.0, 1.0);
      nodes[j].s = c.s;
      nodes[j].position = path.position_on(c.segment, t);
      nodes[j].tangent = path.tangent_on(c.segment, t);
      at[j] = {c.segment, t};
    }
    double seam = 0.0;
    twist_nodes(map, timeline, key_s, key_roll_degrees, o, at, &nodes, &seam);
    std::vector<Cell> refined;
    refined.reserve(grid.size());
    bool split = false;
    for (std::size_t j = 0; j < grid.size(); ++j) {
      refined.push_back(grid[j]);
      if (j + 1 == grid.size() || grid[j + 1].segment != grid[j].segment) continue;
      const double h = grid[j + 1].s - grid[j].s;
      if (round < 12 && h > 1e-9 * L && refined.size() + (grid.size() - j) < max_nodes &&
          nodes[j].orientation.angularDistance(nodes[j + 1].orientation) > kMaxTurn) {
        refined.push_back({grid[j].segment, grid[j].s + 0.5 * h, false});
        split = true;
      }
    }
    if (!split) {
      if (report) report->seam_twist = seam;
      return FrameTrack(track_mode(o.mode), std::move(nodes));
    }
    grid = std::move(refined);
  }
}

}  // namespace flightpath
