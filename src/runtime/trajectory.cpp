// Trajectory queries: time → s through the timeline, s → u through the arc-length map, then
// the path and the frame track at u and s.
#include "flightpath/runtime/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/lanes.hpp"

namespace flightpath {
namespace {

constexpr int kBlock = 64;  // Samples a batch stage computes at once.

// Positions and, unless `tangent` is null, the frame's unit tangents and the speeds' norms at
// w ≤ kBlock points local[k] of one cubic segment c, into x[k], tangent[k] and norm[k]: the
// position is CubicSegment::position(), the tangent the hodograph over its norm, by one
// reciprocal instead of three divisions (the same direction to an ulp; where the norm vanishes
// or overflows the caller patches it). Plain loops over arrays with c's coefficients hoisted,
// computed in SIMD lanes at the width simd_width() chooses (lanes.hpp).
template <int kPad>
FLIGHTPATH_INLINE_KERNEL void cubic_points_kernel(const CubicSegment* segment, int w,
                                                  const double* local, Vec3* x, Vec3* tangent,
                                                  double* norm, bool* vanishes) noexcept {
  double tl[kBlock], px[kBlock], py[kBlock], pz[kBlock], dx[kBlock], dy[kBlock], dz[kBlock];
  // The run padded to whole vectors with copies of its last point (lanes.hpp).
  const int lanes = detail::padded(w, kPad);
  for (int r = 0; r < w; ++r) tl[r] = local[r];
  for (int r = w; r < lanes; ++r) tl[r] = local[w - 1];
  const CubicSegment& c = *segment;
  const Vec3 a = c.a(), b = c.b(), cc = c.c();
  const auto& p = c.control_points();
  const double ax = a.x(), ay = a.y(), az = a.z(), bx = b.x(), by = b.y(), bz = b.z();
  const double cx = cc.x(), cy = cc.y(), cz = cc.z();
  const double ex = p[3].x(), ey = p[3].y(), ez = p[3].z();
  const double ox = p[0].x(), oy = p[0].y(), oz = p[0].z();
  for (int r = 0; r < lanes; ++r) {
    const double t = tl[r];
    px[r] = detail::cubic_horner(ax, bx, cx, ox, t);
    py[r] = detail::cubic_horner(ay, by, cy, oy, t);
    pz[r] = detail::cubic_horner(az, bz, cz, oz, t);
  }
  for (int r = 0; r < w; ++r) {
    double* o = x[r].data();
    o[0] = px[r];
    o[1] = py[r];
    o[2] = pz[r];
  }
  for (int r = 0; r < w; ++r)  // CubicSegment::position(): the end point itself at t = 1.
    if (tl[r] >= 1.0) x[r] = Vec3(ex, ey, ez);
  if (!tangent) return;
  const Vec3 d0 = p[1] - p[0], d1 = p[2] - p[1], d2 = p[3] - p[2];
  // CubicSegment::norm_vanishes(n, 1), or an overflow: the caller patches those points.
  const double limit = 1e-12 * c.extent() * 3.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int any = 0;
  const double d0x = d0.x(), d0y = d0.y(), d0z = d0.z(), d1x = d1.x(), d1y = d1.y(), d1z = d1.z(),
               d2x = d2.x(), d2y = d2.y(), d2z = d2.z();
  for (int r = 0; r < lanes; ++r) {
    const double t = tl[r];
    const double vx = detail::cubic_hodograph(d0x, d1x, d2x, t);
    const double vy = detail::cubic_hodograph(d0y, d1y, d2y, t);
    const double vz = detail::cubic_hodograph(d0z, d1z, d2z, t);
    const double n = std::sqrt(vx * vx + vy * vy + vz * vz);
    const double inv = 1.0 / n;
    norm[r] = n;
    any |= (n == 0.0) | !(n > limit) | !(n < kInf);
    dx[r] = vx * inv;
    dy[r] = vy * inv;
    dz[r] = vz * inv;
  }
  for (int r = 0; r < w; ++r) {
    double* o = tangent[r].data();
    o[0] = dx[r];
    o[1] = dy[r];
    o[2] = dz[r];
  }
  *vanishes = any != 0;
}

FLIGHTPATH_SIMD_VARIANTS(cubic_points, cubic_points_kernel)

// Path::locate() at m parameters u[k] of a path of n ≥ 1 segments, by blends (lanes.hpp): the
// same segment and t for every u, NaN included.
template <int>
FLIGHTPATH_INLINE_KERNEL void locate_kernel(int n, std::size_t m, const double* u, int* segment,
                                            double* local) noexcept {
  const double last = n;
  for (std::size_t k = 0; k < m; ++k) {
    const double uk = u[k];
    const bool low = !(uk > 0.0), high = !low & (uk >= last);
    const double inside = (low | high) ? 0.0 : uk;
    const int i = static_cast<int>(inside);  // 0 < u < n: truncation is the floor.
    const double t = uk - i;
    const double t_low = low ? 0.0 : t;
    segment[k] = high ? n - 1 : i;
    local[k] = high ? 1.0 : t_low;
  }
}

FLIGHTPATH_SIMD_VARIANTS(locate_points, locate_kernel)

// Positions and the frame's unit tangents at m ≤ kBlock located points (segment[k], local[k]),
// into x[k] and, unless `tangent` is null, tangent[k]: on cubic segments cubic_points() over each
// run of points on one segment; everywhere else (and where the speed vanishes or overflows)
// position_on() and tangent_on() with their limits. Every position and orientation a Trajectory
// answers is computed here, a single query as a run of one, so single queries and batches agree
// bit for bit.
void located_points(const Path& path, int m, const int* segment, const double* local, Vec3* x,
                    Vec3* tangent) noexcept {
  double norm[kBlock];
  for (int k = 0; k < m;) {
    const int i = segment[k];
    int e = k + 1;
    while (e < m && segment[e] == i) ++e;
    if (!path.is_cubic(i)) {
      for (int r = k; r < e; ++r) {
        x[r] = path.position_on(i, local[r]);
        if (tangent) tangent[r] = path.tangent_on(i, local[r]);
      }
      k = e;
      continue;
    }
    const CubicSegment& c = path.cubic(i);
    bool vanishes = false;
    cubic_points(&c, e - k, local + k, x + k, tangent ? tangent + k : nullptr, norm, &vanishes);
    if (vanishes) {
      for (int r = k; r < e; ++r)
        if (c.norm_vanishes(norm[r - k], 1) ||
            !(norm[r - k] < std::numeric_limits<double>::infinity()))
          tangent[r] = path.tangent_on(i, local[r]);
    }
    k = e;
  }
}

}  // namespace

Trajectory::Trajectory() : Trajectory(std::make_shared<const ArcLengthMap>(), {}, {}, {}) {}

Trajectory::Trajectory(std::shared_ptr<const ArcLengthMap> map, Timeline timeline,
                       FrameTrack frames, std::vector<Key> keys,
                       std::shared_ptr<const CameraTrack> camera)
    : map_(map ? std::move(map) : std::make_shared<const ArcLengthMap>()),
      timeline_(std::move(timeline)),
      frames_(std::move(frames)),
      keys_(std::move(keys)),
      camera_(std::move(camera)) {}

int Trajectory::key_interval_at_distance(double s) const noexcept {
  if (keys_.size() < 2) return 0;
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), s,
                                   [](double x, const Key& k) { return x < k.s; });
  const std::ptrdiff_t i = (it - keys_.begin()) - 1;
  return static_cast<int>(std::clamp<std::ptrdiff_t>(i, 0, keys_.size() - 2));
}

void Trajectory::fill_state(double s, double time, bool with_time, Cursor* cursor,
                            TrajectoryState* out) const noexcept {
  s = std::isnan(s) ? 0.0 : std::clamp(s, 0.0, map_->length());
  fill_at(map_->parameter_at(s, &cursor->interval), s, time, with_time, cursor, out);
}

void Trajectory::fill_state_at_parameter(double u, Cursor* cursor,
                                         TrajectoryState* out) const noexcept {
  u = std::isnan(u) ? 0.0 : std::clamp(u, 0.0, path().u_max());
  fill_at(u, map_->distance_at(u), 0.0, false, cursor, out);
}

void Trajectory::fill_at(double u, double s, double time, bool with_time, Cursor* cursor,
                         TrajectoryState* out) const noexcept {
  const Path& path = map_->path();
  int segment;
  double t;
  path.locate(u, &segment, &t);
  Vec3 frame_tangent;
  located_points(path, 1, &segment, &t, &out->position, &frame_tangent);
  out->u = u;
  out->s = s;
  out->tangent = path.tangent_on(segment, t);
  out->curvature = path.is_cubic(segment) ? path.cubic(segment).curvature(t)
                                          : path.segment(segment).curvature(t);
  if (timed()) {
    if (!with_time) time = timeline_.time_at_distance(s);
    const Timeline::Motion m = timeline_.motion_at(time, &cursor->piece);
    out->time = time;
    out->speed = m.speed;
    out->acceleration = m.acceleration;
    out->jerk = m.jerk;
    out->lateral_accel = out->speed * out->speed * out->curvature;
  } else {
    out->time = out->speed = out->acceleration = out->jerk = out->lateral_accel = 0.0;
  }
  out->orientation = frames_.orientation(s, out->position, frame_tangent, &cursor->node);
  if (keys_.size() >= 2) {
    std::size_t k = std::min(cursor->key, keys_.size() - 2);
    // Sorted queries walk forward a key or two; anything else searches.
    int steps = 0;
    while (k + 2 < keys_.size() && keys_[k + 1].s <= s && steps < 4) ++k, ++steps;
    if (keys_[k].s > s || (k + 2 < keys_.size() && keys_[k + 1].s <= s))
      k = static_cast<std::size_t>(key_interval_at_distance(s));
    cursor->key = k;
    out->key_interval = static_cast<int>(k);
  } else {
    out->key_interval = 0;
  }
  if (camera_) camera_->apply(out, &cursor->camera);
}

void Trajectory::fill_state_at_time(double t, Cursor* cursor, TrajectoryState* out) const noexcept {
  if (!timed()) {
    fill_state(0.0, 0.0, false, cursor, out);
    return;
  }
  const double time = std::isnan(t) ? start_time() : std::clamp(t, start_time(), end_time());
  fill_state(timeline_.motion_at(time, &cursor->piece).s, time, true, cursor, out);
}

void Trajectory::pose_at_time(double t, Cursor* cursor, Vec3* position,
                              Eigen::Quaterniond* orientation, double* speed) const noexcept {
  Vec3 x;
  Eigen::Quaterniond q;
  double v;
  poses_at_times(Span<const double>(&t, 1), cursor, Span<Vec3>(&x, 1),
                 Span<Eigen::Quaterniond>(&q, orientation ? 1 : 0), Span<double>(&v, 1));
  *position = x;
  if (orientation) *orientation = q;
  if (speed) *speed = v;
}

void Trajectory::poses_at_times(Span<const double> times, Cursor* cursor, Span<Vec3> positions,
                                Span<Eigen::Quaterniond> orientations,
                                Span<double> speeds) const noexcept {
  // Stage by stage over blocks of samples, each stage over runs of samples sharing its piece,
  // interval, segment or frame node, with that one's data hoisted: the samples of a stage are
  // independent, so the processor overlaps them (and the compiler puts them in SIMD lanes),
  // where one sample at a time waits on its own chain of divisions and square roots (timeline →
  // map → path → frame). Every stage is the code a single query runs, so the bits are the same.
  const std::size_t n = times.size();
  const bool aim = has_aim();
  const bool framed = !orientations.empty() && !aim && !frames_.empty();
  const bool with_speed = !speeds.empty();
  const Path& path = map_->path();
  const double length = map_->length();
  double s[kBlock], u[kBlock], v[kBlock], clamped[kBlock], local[kBlock];
  int segment[kBlock];
  Vec3 x[kBlock], tangent[kBlock];
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t m = std::min<std::size_t>(kBlock, n - b);
    if (timed()) {
      const double start = start_time(), end = end_time();
      const double* tb = times.begin() + b;
      for (std::size_t k = 0; k < m; ++k) {
        const double t = tb[k];
        const bool nan = t != t;  // std::isnan, without a branch.
        const double inside = detail::clamp_value(t, start, end);
        clamped[k] = nan ? start : inside;
      }
      timeline_.distances_at(Span<const double>(clamped, m), &cursor->piece, Span<double>(s, m),
                             with_speed ? Span<double>(v, m) : Span<double>());
      for (std::size_t k = 0; k < m; ++k) s[k] = detail::clamp_value(s[k], 0.0, length);
    } else {
      std::fill(s, s + m, 0.0);
      std::fill(v, v + m, 0.0);
      std::fill(clamped, clamped + m, 0.0);
    }
    map_->parameters_at(Span<const double>(s, m), &cursor->interval, Span<double>(u, m));
    locate_points(path.segment_count(), m, u, segment, local);
    Vec3* xb = positions.empty() ? x : positions.begin() + b;
    located_points(path, static_cast<int>(m), segment, local, xb, framed ? tangent : nullptr);
    if (with_speed) std::copy(v, v + m, speeds.begin() + b);
    if (orientations.empty()) continue;
    Eigen::Quaterniond* q = orientations.begin() + b;
    if (framed) {
      cursor->node_searches += frames_.orientations(
          Span<const double>(s, m), Span<const Vec3>(xb, m), Span<const Vec3>(tangent, m),
          &cursor->node, Span<Eigen::Quaterniond>(q, m));
    } else if (aim) {
      for (std::size_t k = 0; k < m; ++k) {
        TrajectoryState state;
        state.u = u[k];
        state.s = s[k];
        state.time = clamped[k];
        state.position = xb[k];
        camera_->apply(&state, &cursor->camera);
        q[k] = state.orientation;
      }
    } else {
      std::fill(q, q + m, Eigen::Quaterniond::Identity());
    }
  }
}

TrajectoryState Trajectory::state_at_distance(double s) const noexcept {
  TrajectoryState state;
  Cursor cursor;
  fill_state(s, 0.0, false, &cursor, &state);
  return state;
}

TrajectoryState Trajectory::state_at_time(double t) const noexcept {
  TrajectoryState state;
  Cursor cursor;
  fill_state_at_time(t, &cursor, &state);
  return state;
}

Vec3 Trajectory::position_at_time(double t) const noexcept {
  return map_->position_at_distance(timeline_.distance_at(t));
}

Eigen::Quaterniond Trajectory::orientation_at_distance(double s) const noexcept {
  if (has_aim()) return state_at_distance(s).orientation;
  s = std::isnan(s) ? 0.0 : std::clamp(s, 0.0, length());
  const double u = map_->parameter_at(s);
  int segment;
  double t;
  path().locate(u, &segment, &t);
  Vec3 x, tangent;
  located_points(path(), 1, &segment, &t, &x, &tangent);
  return frames_.orientation(s, x, tangent);
}

Eigen::Quaterniond Trajectory::orientation_at_time(double t) const noexcept {
  if (has_aim()) return state_at_time(t).orientation;
  return orientation_at_distance(timeline_.distance_at(t));
}

bool TrajectorySamplingJob::validate() const noexcept {
  if (!trajectory) return false;
  if (!times.empty() == !distances.empty()) return false;  // Exactly one input.
  const std::size_t n = times.empty() ? distances.size() : times.size();
  const auto fits = [n](std::size_t size) { return size == 0 || size == n; };
  return fits(positions.size()) && fits(orientations.size()) && fits(speeds.size()) &&
         fits(states.size());
}

bool TrajectorySamplingJob::run() const noexcept {
  if (!validate()) return false;
  const Trajectory& tr = *trajectory;
  const bool by_time = !times.empty();
  const std::size_t n = by_time ? times.size() : distances.size();
  Trajectory::Cursor cursor;
  if (by_time && states.empty()) {  // The player's fast path: pose and speed only.
    tr.poses_at_times(times, &cursor, positions, orientations, speeds);
    return true;
  }
  TrajectoryState state;
  for (std::size_t k = 0; k < n; ++k) {
    if (by_time)
      tr.fill_state_at_time(times[k], &cursor, &state);
    else
      tr.fill_state(distances[k], 0.0, false, &cursor, &state);
    if (!positions.empty()) positions[k] = state.position;
    if (!orientations.empty()) orientations[k] = state.orientation;
    if (!speeds.empty()) speeds[k] = state.speed;
    if (!states.empty()) states[k] = state;
  }
  return true;
}

}  // namespace flightpath
