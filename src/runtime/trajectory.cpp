// Trajectory queries: time → s through the timeline, s → u through the arc-length map, then
// the path and the frame track at u and s.
#include "flightpath/runtime/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace flightpath {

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
  out->u = u;
  out->s = s;
  out->position = path.position_on(segment, t);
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
  out->orientation = frames_.orientation(s, out->position, out->tangent, &cursor->node);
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
  double s = 0.0, v = 0.0;
  if (timed()) {
    const double time = std::isnan(t) ? start_time() : std::clamp(t, start_time(), end_time());
    const Timeline::Motion m = timeline_.motion_at(time, &cursor->piece);
    s = m.s;
    v = m.speed;
  }
  s = std::clamp(s, 0.0, map_->length());
  const double u = map_->parameter_at(s, &cursor->interval);
  const Path& path = map_->path();
  int segment;
  double local;
  path.locate(u, &segment, &local);
  *position = path.position_on(segment, local);
  if (orientation && has_aim()) {
    TrajectoryState state;
    state.u = u;
    state.s = s;
    state.time =
        timed() ? (std::isnan(t) ? start_time() : std::clamp(t, start_time(), end_time())) : 0.0;
    state.position = *position;
    camera_->apply(&state, &cursor->camera);
    *orientation = state.orientation;
  } else if (orientation) {
    *orientation =
        frames_.orientation(s, *position, path.tangent_on(segment, local), &cursor->node);
  }
  if (speed) *speed = v;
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
  return frames_.orientation(s, path().position_on(segment, t), path().tangent_on(segment, t));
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
    Vec3 position;
    Eigen::Quaterniond orientation;
    double speed;
    for (std::size_t k = 0; k < n; ++k) {
      tr.pose_at_time(times[k], &cursor, &position, orientations.empty() ? nullptr : &orientation,
                      &speed);
      if (!positions.empty()) positions[k] = position;
      if (!orientations.empty()) orientations[k] = orientation;
      if (!speeds.empty()) speeds[k] = speed;
    }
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
