// The camera rig's build: the aim source, the orientation grid over the camera's clock (refined
// where the view direction or the level angle turns fast), the holds where the aim point meets
// the camera, and the roll and lens channels.
#include "flightpath/build/camera_build.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/number_format.hpp"
#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/build/timeline_build.hpp"

namespace flightpath {
namespace {

constexpr std::size_t kMaxNodes = 1u << 20;

Error invalid(Location at, std::string message) {
  return Error::at(ErrorCode::kInvalidInput, std::move(at), std::move(message));
}

Result<bool> within(const Vec3& p, Location at) {
  if (p.cwiseAbs().maxCoeff() <= kMaxCoordinate) return true;
  return invalid(std::move(at), "expected coordinates within ±" + format_number(kMaxCoordinate) +
                                    " (the documented limit), got " + format_vec(p));
}

Result<bool> positive(const std::optional<double>& v, Location at) {
  if (!v || *v <= kMaxPositive) return true;
  return invalid(std::move(at), "expected a number up to " + format_number(kMaxPositive) +
                                    " (the documented limit), got " + format_number(*v));
}

// A field of view a glTF camera can hold: below 180 degrees, and in radians below π as float32
// (glTF's yfov), which also rounds a tiny focal length's 180 - 1e-300 up to π.
bool below_half_turn(double fov_degrees) {
  return fov_degrees < 180.0 &&
         static_cast<double>(static_cast<float>(fov_degrees * M_PI / 180.0)) < M_PI;
}

Result<bool> lens(const std::optional<double>& fov, const std::optional<double>& focal_length,
                  double sensor, Location fov_at, Location focal_at) {
  if (fov && !below_half_turn(*fov))
    return invalid(std::move(fov_at),
                   "expected a field of view whose float32 radians (glTF's "
                   "yfov) are below π, got " +
                       format_number(*fov) + " degrees");
  if (focal_length && !below_half_turn(CameraTrack::fov_of_focal_length(*focal_length, sensor)))
    return invalid(std::move(focal_at),
                   "expected a focal length whose field of view with the " + format_number(sensor) +
                       " mm sensor is below 180 degrees (as float32 radians, glTF's yfov, "
                       "below π), got " +
                       format_number(*focal_length) + " mm");
  return true;
}

// A location inside the target document, as one inside the camera's.
Error in_target(Error e) {
  const Location& l = e.location;
  switch (l.kind) {
    case Location::Kind::kKey:
      e.location = Location::option("camera.target.keyframes." + std::to_string(l.index) +
                                    (l.name.empty() ? "" : "." + l.name));
      break;
    case Location::Kind::kSegment:
      e.location = Location::option("camera.target.keyframes." + std::to_string(l.index));
      break;
    case Location::Kind::kOption:
      e.location = Location::option("camera.target." + l.name);
      break;
    case Location::Kind::kNone:
      e.location = Location::option("camera.target");
      break;
  }
  return e;
}

Result<std::shared_ptr<const Trajectory>> build_target(const Document& doc) {
  const TargetSpec& t = *doc.camera.target;
  for (std::size_t i = 0; i < t.keyframes.size(); ++i)
    if (Result<bool> r =
            within(t.keyframes[i].position,
                   Location::option("camera.target.keyframes." + std::to_string(i) + ".position"));
        !r)
      return r.error();
  for (Result<bool> r :
       {check_key_intervals(t.keyframes), check_closing_key(t.keyframes, t.closed)})
    if (!r) return in_target(r.error());
  Result<Path> built = build_path(t.keyframes, t.closed, t.tangents);
  if (!built) return in_target(built.error());
  auto path = std::make_shared<const Path>(std::move(built).value());
  Result<ArcLengthMap> map = build_arc_length_map(path);
  if (!map) return in_target(map.error());
  auto shared_map = std::make_shared<const ArcLengthMap>(std::move(map).value());
  const int n = path->segment_count();
  const bool point = t.keyframes.size() == 1;
  const int keys = point ? 1 : n + 1;
  std::vector<double> key_s;
  for (int k = 0; k < keys; ++k)
    key_s.push_back(k < n ? shared_map->distance_at(k) : shared_map->length());
  // The target's own per-key timing limits, as the camera's path takes them.
  std::vector<KeyTiming> key_timing;
  for (std::size_t k = 0; k < static_cast<std::size_t>(keys); ++k) {
    const Keyframe& key = t.keyframes[k % t.keyframes.size()];
    if (k < t.keyframes.size())
      key_timing.push_back({key.max_speed, key.time_min, key.time_max});
    else
      key_timing.push_back({key.max_speed, {}, {}});
  }
  const bool key_times = t.keyframes.front().time.has_value();
  const bool camera_key_times = !doc.keyframes.empty() && doc.keyframes.front().time.has_value();
  Result<Timeline> timeline = Timeline();
  if (key_times) {
    if (point || (path->closed() && t.keyframes.size() != static_cast<std::size_t>(keys)))
      return invalid(Location::option("camera.target.keyframes"),
                     "keyframe times need at least 2 keyframes, and on a closed path a last "
                     "keyframe that repeats the first");
    std::vector<double> key_time;
    for (const Keyframe& k : t.keyframes) key_time.push_back(*k.time);
    timeline = build_timeline(*shared_map, key_s, key_time, t.timing, key_timing);
  } else if (t.timed) {
    timeline = build_timeline(*shared_map, key_s, {}, t.timing, key_timing);
  } else if (camera_key_times) {
    return invalid(Location::option("camera.target"),
                   "needs its own timing (\"timing\" or keyframe times) when the keyframes have "
                   "times");
  } else {
    // The camera's own timing block, on the target's length.
    timeline = build_timeline(*shared_map, key_s, {}, doc.timing, key_timing);
  }
  if (!timeline) return in_target(timeline.error());
  return std::shared_ptr<const Trajectory>(
      std::make_shared<const Trajectory>(std::move(shared_map), std::move(timeline).value(),
                                         FrameTrack{}, std::vector<Trajectory::Key>{}));
}

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// The camera's state at clock x.
struct Probe {
  const Trajectory& camera;
  const CameraTrack& source;  // The aim source (and the holds, once known).
  struct Sample {
    double x = 0.0;
    Vec3 position = Vec3::Zero(), tangent = Vec3::UnitX(), aim = Vec3::Zero(),
         direction = Vec3::UnitX();
    double distance = 0.0;  // From the camera to the aim point.
  };
  Sample at(double x) const {
    const TrajectoryState st =
        camera.timed() ? camera.state_at_time(x) : camera.state_at_distance(x);
    Sample s;
    s.x = x;
    s.position = st.position;
    s.tangent = st.tangent;
    s.aim = source.aim_point(st.u, st.time, st.position);
    s.distance = (s.aim - s.position).norm();
    s.direction = CameraTrack::raw_direction(s.position, s.aim, st.tangent);
    return s;
  }
};

// Halves, round after round, every interval of `samples` that `split` asks for.
template <class Split>
void refine(const Probe& probe, std::vector<Probe::Sample>* samples, Split&& split) {
  for (int round = 0; round < 60 && samples->size() < kMaxNodes; ++round) {
    std::vector<Probe::Sample> next;
    next.reserve(samples->size() * 2);
    bool any = false;
    for (std::size_t j = 0; j < samples->size(); ++j) {
      if (j > 0) {
        const Probe::Sample& a = (*samples)[j - 1];
        const Probe::Sample& b = (*samples)[j];
        const double mid = 0.5 * (a.x + b.x);
        if (mid > a.x && mid < b.x && split(j - 1) && next.size() < kMaxNodes) {
          next.push_back(probe.at(mid));
          any = true;
        }
      }
      next.push_back((*samples)[j]);
    }
    *samples = std::move(next);
    if (!any) break;
  }
}

Result<CameraChannel> key_channel(const Document& doc, const Trajectory& camera,
                                  const std::vector<double>& key_x,
                                  std::optional<double> (*value)(const Document&, const Keyframe&),
                                  const char* name) {
  std::vector<double> xs, vs;
  const std::size_t nk = doc.keyframes.size();
  for (std::size_t k = 0; k < key_x.size() && nk > 0; ++k) {
    const Keyframe& key = doc.keyframes[k % nk];
    const std::optional<double> v = value(doc, key);
    if (!v) continue;
    if (!xs.empty() && !(key_x[k] > xs.back())) {
      if (k == nk && camera.path().closed()) continue;  // The loop's close repeats key 0.
      return invalid(Location::key(static_cast<int>(k % nk), name),
                     "this key is at the same place as the previous one that sets it");
    }
    xs.push_back(key_x[k]);
    vs.push_back(*v);
  }
  return CameraChannel::monotone(std::move(xs), std::move(vs));
}

}  // namespace

Result<std::shared_ptr<const CameraTrack>> build_camera_track(const Document& doc,
                                                              const Trajectory& camera) {
  const CameraSpec& spec = doc.camera;
  bool key_aim = false, key_lens = false;
  for (const Keyframe& k : doc.keyframes) {
    key_aim = key_aim || k.look_at.has_value();
    key_lens = key_lens || k.fov || k.focal_length || k.focus_distance;
  }
  if (!spec.given && !key_aim && !key_lens) return std::shared_ptr<const CameraTrack>();

  // Magnitudes within the documented limits.
  if (spec.look_at)
    if (Result<bool> r = within(*spec.look_at, Location::option("camera.look_at")); !r)
      return r.error();
  for (const auto& [v, option] : {std::pair{&spec.look_ahead, "camera.look_ahead"},
                                  std::pair{&spec.focal_length, "camera.focal_length"},
                                  std::pair{&spec.focus_distance, "camera.focus_distance"}})
    if (Result<bool> r = positive(*v, Location::option(option)); !r) return r.error();
  if (Result<bool> r = positive(spec.sensor, Location::option("camera.sensor")); !r)
    return r.error();
  if (Result<bool> r =
          lens(spec.fov, spec.focal_length, spec.sensor, Location::option("camera.fov"),
               Location::option("camera.focal_length"));
      !r)
    return r.error();
  for (std::size_t i = 0; i < doc.keyframes.size(); ++i) {
    const Keyframe& k = doc.keyframes[i];
    const int at = static_cast<int>(i);
    if (k.look_at)
      if (Result<bool> r = within(*k.look_at, Location::key(at, "look_at")); !r) return r.error();
    if (Result<bool> r = positive(k.focal_length, Location::key(at, "focal_length")); !r)
      return r.error();
    if (Result<bool> r = positive(k.focus_distance, Location::key(at, "focus_distance")); !r)
      return r.error();
    if (Result<bool> r = lens(k.fov, k.focal_length, spec.sensor, Location::key(at, "fov"),
                              Location::key(at, "focal_length"));
        !r)
      return r.error();
    if (key_aim && !k.look_at)
      return invalid(Location::key(at),
                     "missing \"look_at\": when one keyframe has a look_at, every keyframe must");
  }

  CameraTrack::Parts p;
  p.timed = camera.timed();
  p.world_up = doc.frames.up.normalized();
  const bool needs_time = spec.target || spec.look_ahead;
  if (needs_time && !camera.timed())
    return invalid(Location::option(spec.target ? "camera.target" : "camera.look_ahead"),
                   "is followed in time: the path needs timing (\"timing\" or keyframe times)");
  if (spec.look_at) {
    p.aim = CameraTrack::Aim::kPoint;
    p.point = *spec.look_at;
  } else if (key_aim) {
    std::vector<Keyframe> targets;
    for (const Keyframe& k : doc.keyframes) {
      Keyframe t;
      t.position = *k.look_at;
      targets.push_back(t);
    }
    Result<Path> built = build_path(targets, doc.closed, doc.tangents);
    if (!built) return built.error();
    if (built.value().segment_count() != camera.path().segment_count())
      return invalid(Location::key(static_cast<int>(doc.keyframes.size() - 1), "look_at"),
                     "the last key repeats the first: its look_at must repeat the first's too");
    p.aim = CameraTrack::Aim::kKeys;
    p.key_path = std::make_shared<const Path>(std::move(built).value());
  } else if (spec.target) {
    Result<std::shared_ptr<const Trajectory>> target = build_target(doc);
    if (!target) return target.error();
    p.aim = CameraTrack::Aim::kTarget;
    p.follow = std::move(target).value();
  } else if (spec.look_ahead) {
    p.aim = CameraTrack::Aim::kLookAhead;
    p.look_ahead = *spec.look_ahead;
    p.follow = std::make_shared<const Trajectory>(camera.shared_map(), camera.timeline(),
                                                  FrameTrack{}, std::vector<Trajectory::Key>{});
  }
  if (spec.focus_auto && p.aim == CameraTrack::Aim::kNone)
    return invalid(Location::option("camera.focus_distance"),
                   "\"auto\" focuses on the aim point: give look_at, target, look_ahead or the "
                   "keys' look_at");

  // The clock: time when timed, distance otherwise; the keys' places on it.
  std::vector<double> key_x;
  for (const Trajectory::Key& k : camera.keys()) key_x.push_back(camera.timed() ? k.time : k.s);
  const double x0 = camera.timed() ? camera.start_time() : 0.0;
  const double x1 = camera.timed() ? camera.end_time() : camera.length();

  // Key roll, radians, as the frame track has it (degrees in documents).
  bool any_roll = false;
  for (const Keyframe& k : doc.keyframes) any_roll = any_roll || k.roll != 0.0;
  if (any_roll) {
    Result<CameraChannel> roll = key_channel(
        doc, camera, key_x,
        [](const Document&, const Keyframe& k) -> std::optional<double> {
          return k.roll * M_PI / 180.0;
        },
        "roll");
    if (!roll) return roll.error();
    p.roll = std::move(roll).value();
  }
  // Lens: per-key values (fov or focal length as fov), or one value all along.
  if (key_lens) {
    Result<CameraChannel> fov = key_channel(
        doc, camera, key_x,
        [](const Document& d, const Keyframe& k) -> std::optional<double> {
          if (k.focal_length)
            return CameraTrack::fov_of_focal_length(*k.focal_length, d.camera.sensor);
          return k.fov;
        },
        "fov");
    if (!fov) return fov.error();
    p.fov = std::move(fov).value();
    Result<CameraChannel> focus = key_channel(
        doc, camera, key_x, [](const Document&, const Keyframe& k) { return k.focus_distance; },
        "focus_distance");
    if (!focus) return focus.error();
    p.focus = std::move(focus).value();
  }
  if (spec.fov) p.fov = CameraChannel::monotone({x0}, {*spec.fov});
  if (spec.focal_length)
    p.fov = CameraChannel::monotone(
        {x0}, {CameraTrack::fov_of_focal_length(*spec.focal_length, spec.sensor)});
  if (spec.focus_distance) p.focus = CameraChannel::monotone({x0}, {*spec.focus_distance});
  p.focus_auto = spec.focus_auto;

  if (p.aim == CameraTrack::Aim::kNone) return std::make_shared<const CameraTrack>(std::move(p));

  // The scene's size sets the radius within which the aim point counts as at the camera.
  double scale = 1.0;
  for (int i = 0; i < camera.path().segment_count(); ++i)
    for (const Vec3& q : camera.path().segment(i).control_points())
      scale = std::max(scale, q.cwiseAbs().maxCoeff());
  p.near_radius = 1e-6 * scale;

  // The grid: 16 steps a key interval to start, halved where the view direction turns by more
  // than 0.02 rad between nodes.
  const CameraTrack source(p);
  const Probe probe{camera, source};
  std::vector<Probe::Sample> samples;
  std::vector<double> starts = key_x;
  if (starts.empty() || starts.front() > x0) starts.insert(starts.begin(), x0);
  if (starts.back() < x1) starts.push_back(x1);
  // At most about 65 536 nodes to start, whatever the key count (refinement adds where needed).
  const int steps = static_cast<int>(std::clamp<std::size_t>(
      (std::size_t{1} << 16) / std::max<std::size_t>(1, starts.size()), 1, 16));
  for (std::size_t k = 0; k + 1 < starts.size(); ++k)
    for (int i = 0; i < steps; ++i)
      if (starts[k + 1] > starts[k])
        samples.push_back(probe.at(starts[k] + (starts[k + 1] - starts[k]) * i / steps));
  samples.push_back(probe.at(x1));
  const auto near = [&](const Probe::Sample& s) { return !(s.distance > p.near_radius); };
  // The edges of the near regions are found to 1e-9 of the clock's range, so that a hold
  // covers little more than where the aim point is at the camera.
  const double edge = 1e-9 * std::max(1.0, x1 - x0);
  refine(probe, &samples, [&](std::size_t j) {
    const Probe::Sample &a = samples[j], &b = samples[j + 1];
    if (near(a) != near(b)) return b.x - a.x > edge;
    return !near(a) && angle(a.direction, b.direction) > 0.02;
  });

  // Holds: every run of nodes within the radius, and every interval whose direction still
  // swings by more than 0.5 rad (the aim point passing through the camera between nodes), from
  // the node before to the node after; overlapping holds merge.
  const std::size_t n = samples.size();
  std::size_t first_far = 0;
  while (first_far < n && near(samples[first_far])) ++first_far;
  const Vec3 fallback = first_far < n ? samples[first_far].direction : samples[0].tangent;
  for (std::size_t j = 0; j < n;) {
    const bool swing = j + 1 < n && !near(samples[j]) && !near(samples[j + 1]) &&
                       angle(samples[j].direction, samples[j + 1].direction) > 0.5;
    if (!near(samples[j]) && !swing) {
      ++j;
      continue;
    }
    std::size_t a = near(samples[j]) && j > 0 ? j - 1 : j, b = j + 1;
    while (b < n && near(samples[b])) ++b;
    if (b >= n) b = n - 1;
    CameraTrack::Hold h;
    h.x0 = samples[a].x;
    h.x1 = samples[b].x;
    h.d0 = near(samples[a]) ? (near(samples[b]) ? fallback : samples[b].direction)
                            : samples[a].direction;
    h.d1 = near(samples[b]) ? h.d0 : samples[b].direction;
    if (!p.holds.empty() && p.holds.back().x1 >= h.x0) {
      p.holds.back().x1 = h.x1;
      p.holds.back().d1 = h.d1;
    } else {
      p.holds.push_back(h);
    }
    // A run reaching the clock's end is done: going on from its last (near) node would open a
    // hold there from the fallback direction and merge it in, turning the end away from the
    // direction the camera arrives with.
    if (b + 1 >= n) break;
    j = b > j ? b : j + 1;
  }

  // The orientation chain over the grid, with the holds applied, halved where the frame turns
  // by more than 0.1 rad or, near looking along the world up, the level angle does.
  const CameraTrack held(p);
  const auto node_at = [&](const Probe::Sample& s) {
    return held.direction(s.x, s.position, s.aim);
  };
  std::vector<CameraTrack::Node> nodes;
  const auto chain = [&]() {
    nodes.clear();
    nodes.reserve(samples.size());
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const Vec3 d = node_at(samples[j]);
      const double roll = p.roll.at(samples[j].x);
      nodes.push_back(
          j == 0 ? CameraTrack::first_node(samples[j].x, d, p.world_up, roll)
                 : CameraTrack::next_node(nodes.back(), samples[j].x, d, p.world_up, roll));
    }
  };
  chain();
  for (int round = 0; round < 60; ++round) {
    bool any = false;
    std::vector<char> split(nodes.size(), 0);
    for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
      const CameraTrack::Node &a = nodes[j], &b = nodes[j + 1];
      const bool blending = CameraTrack::level_weight(a.direction, p.world_up) < 1.0 ||
                            CameraTrack::level_weight(b.direction, p.world_up) < 1.0;
      if (angle(a.direction, b.direction) > 0.02 || std::abs(b.twist - a.twist) > 0.1 ||
          a.orientation.angularDistance(b.orientation) > 0.1 ||
          (blending && std::abs(b.level - a.level) > 0.1))
        split[j] = 1, any = true;
    }
    if (!any || samples.size() >= kMaxNodes) break;
    std::vector<Probe::Sample> next;
    next.reserve(samples.size() * 2);
    bool added = false;
    for (std::size_t j = 0; j < samples.size(); ++j) {
      next.push_back(samples[j]);
      if (j + 1 < samples.size() && split[j]) {
        const double mid = 0.5 * (samples[j].x + samples[j + 1].x);
        if (mid > samples[j].x && mid < samples[j + 1].x)
          next.push_back(probe.at(mid)), added = true;
      }
    }
    samples = std::move(next);
    if (!added) break;
    chain();
  }
  p.nodes = std::move(nodes);
  return std::make_shared<const CameraTrack>(std::move(p));
}

}  // namespace flightpath
