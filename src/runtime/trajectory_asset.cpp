// Loading binary trajectory assets: every size checked before it is read, every table checked
// for the invariants its queries rely on.
#include "flightpath/runtime/trajectory_asset.hpp"

#include <cmath>
#include <cstring>

#include "detail/fpb_format.hpp"

namespace flightpath {
namespace {

using detail::fpb::Reader;

Error bad(const std::string& section, const std::string& what) {
  return Error(ErrorCode::kInvalidInput, section, what);
}

// Coordinates and magnitudes within what the builders produce from accepted documents and far
// from overflow, so that evaluating a loaded table stays finite (trajectory_asset.hpp).
constexpr double kMaxExtent = kMaxAssetMagnitude;
bool finite(const Vec3& v) {
  return v.allFinite() && v.lpNorm<Eigen::Infinity>() <= kMaxAssetCoordinate;
}
// A timeline piece's derivatives d^k s/dt^k = c_k·k!/dt^k stay below this: their squares and
// products with the path's derivatives (lateral acceleration, jerk) stay finite.
constexpr double kMaxDerivative = 1e60;
bool derivatives_bounded(const Timeline::Piece& p) {
  double factorial = 1.0;
  for (std::size_t k = 1; k < p.c.size(); ++k) {
    factorial *= static_cast<double>(k);
    double d = std::abs(p.c[k]) * factorial;  // Divided step by step: dt^k may underflow.
    for (std::size_t j = 0; j < k && d <= kMaxDerivative; ++j) d /= p.dt;
    if (!(d <= kMaxDerivative)) return false;
  }
  return true;
}

Vec3 read_vec3(Reader& r) {
  const double x = r.f64(), y = r.f64(), z = r.f64();
  return Vec3(x, y, z);
}

struct SectionRef {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  bool present = false;
};

}  // namespace

bool is_trajectory_asset(Span<const unsigned char> bytes) noexcept {
  return bytes.size() >= sizeof detail::fpb::kMagic &&
         std::memcmp(bytes.data(), detail::fpb::kMagic, sizeof detail::fpb::kMagic) == 0;
}

TrajectoryTables tables_of(const TrajectoryAsset& asset) {
  const Trajectory& tr = *asset.trajectory;
  TrajectoryTables t;
  t.closed = tr.path().closed();
  for (int i = 0; i < tr.path().segment_count(); ++i)
    t.segments.push_back(tr.path().segment(i).control_points());
  t.length = tr.map().length();
  t.intervals = tr.map().intervals();
  t.pieces = tr.timeline().pieces();
  t.frame_mode = tr.frames().mode();
  t.frame_nodes = tr.frames().nodes();
  t.keys = tr.keys();
  t.strategy = asset.strategy;
  t.sampling = asset.sampling;
  if (tr.camera()) t.camera = tr.camera()->parts();
  return t;
}

namespace {

bool unit(const Vec3& v) { return v.allFinite() && std::abs(v.norm() - 1) < 1e-9; }

bool channel_ok(const CameraChannel& c) {
  if (c.value.size() != c.x.size() || c.slope.size() != c.x.size()) return false;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (!(std::isfinite(c.x[i]) && std::abs(c.x[i]) <= kMaxExtent && std::isfinite(c.value[i]) &&
          std::abs(c.value[i]) <= kMaxExtent && std::isfinite(c.slope[i]) &&
          std::abs(c.slope[i]) <= kMaxDerivative))
      return false;
    if (i > 0 && !(c.x[i] > c.x[i - 1])) return false;
  }
  return true;
}

// The camera's invariants: what its queries rely on to stay finite.
Result<bool> check_camera(CameraTrack::Parts* c, const Path& path, bool timed) {
  if (static_cast<unsigned>(c->aim) > 4) return bad("camera", "bad aim");
  if (c->timed != timed) return bad("camera", "the clock does not match the timeline");
  if (!unit(c->world_up) || !finite(c->point) ||
      !(std::isfinite(c->near_radius) && c->near_radius >= 0 && c->near_radius <= kMaxExtent) ||
      !(std::isfinite(c->look_ahead) && c->look_ahead >= 0 && c->look_ahead <= kMaxExtent))
    return bad("camera", "up, point, radius or look-ahead not finite or out of range");
  if (c->aim != CameraTrack::Aim::kNone && c->nodes.empty())
    return bad("camera", "an aim without a grid");
  for (std::size_t j = 0; j < c->nodes.size(); ++j) {
    const CameraTrack::Node& n = c->nodes[j];
    if (!(std::isfinite(n.x) && std::abs(n.x) <= kMaxExtent && unit(n.direction) &&
          unit(n.carried) && std::abs(n.carried.dot(n.direction)) < 1e-9 &&
          std::isfinite(n.level) && std::abs(n.level) <= 1e9 && std::isfinite(n.twist) &&
          std::abs(n.twist) <= 1e9 && n.orientation.coeffs().allFinite() &&
          std::abs(n.orientation.norm() - 1) < 1e-9 && (j == 0 || n.x >= c->nodes[j - 1].x)))
      return bad("camera", "node " + std::to_string(j) + ": not finite, not unit or out of order");
  }
  for (std::size_t j = 0; j < c->holds.size(); ++j) {
    const CameraTrack::Hold& h = c->holds[j];
    if (!(std::isfinite(h.x0) && std::isfinite(h.x1) && std::abs(h.x0) <= kMaxExtent &&
          std::abs(h.x1) <= kMaxExtent && h.x0 <= h.x1 && unit(h.d0) && unit(h.d1) &&
          (j == 0 || h.x0 > c->holds[j - 1].x1)))
      return bad("camera", "hold " + std::to_string(j) + ": not finite, not unit or out of order");
  }
  if (!channel_ok(c->roll) || !channel_ok(c->fov) || !channel_ok(c->focus))
    return bad("camera", "a channel is not finite or not increasing");
  for (double f : c->fov.value)
    if (!(f > 0 && f < 180)) return bad("camera", "a field of view outside (0, 180) degrees");
  if (c->aim == CameraTrack::Aim::kKeys &&
      !(c->key_path && c->key_path->segment_count() == path.segment_count()))
    return bad("camera", "the look_at curve does not match the path's segments");
  if (c->aim == CameraTrack::Aim::kTarget && !c->follow) return bad("camera", "no target");
  if ((c->aim == CameraTrack::Aim::kTarget || c->aim == CameraTrack::Aim::kLookAhead) && !timed)
    return bad("camera", "a target or look-ahead on an untimed path");
  return true;
}

}  // namespace

Result<TrajectoryAsset> assemble_trajectory_asset(TrajectoryTables t) {
  // Path: segments sharing end points.
  if (t.segments.empty()) return bad("path", "no segments");
  std::vector<BezierCurve> curves;
  curves.reserve(t.segments.size());
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    std::vector<Vec3>& points = t.segments[i];
    if (points.empty() || points.size() > 256)
      return bad("path", "segment " + std::to_string(i) + ": 1 to 256 points expected");
    for (const Vec3& p : points)
      if (!finite(p))
        return bad("path", "segment " + std::to_string(i) + ": a point is not finite");
    if (i > 0 && points.front() != curves.back().control_points().back())
      return bad("path", "segment " + std::to_string(i) + " does not start where the last ends");
    curves.emplace_back(std::move(points));
  }
  if (t.closed && curves.front().control_points().front() != curves.back().control_points().back())
    return bad("path", "a closed path must end where it starts");
  const auto segment_count = static_cast<std::int32_t>(curves.size());
  auto path = std::make_shared<const Path>(std::move(curves), t.closed);

  // Map: intervals in order, covering [0, L]; within a segment t(x) runs from 0 at its first
  // interval's start through matching values at every join to 1 at its last interval's end.
  const double length = t.length;
  if (!(std::isfinite(length) && length >= 0 && length <= kMaxExtent))
    return bad("map", "bad length");
  std::vector<ArcLengthMap::Interval>& intervals = t.intervals;
  if ((length > 0) != !intervals.empty()) return bad("map", "intervals do not match the length");
  const double tol = 1e-9 * std::max(length, 1e-300);
  constexpr double kJoin = 1e-6;
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    const ArcLengthMap::Interval& iv = intervals[j];
    const std::string at = "interval " + std::to_string(j);
    bool ok = std::isfinite(iv.s_start) && std::isfinite(iv.inv_half_width) &&
              iv.inv_half_width > 0 && std::isfinite(2.0 / iv.inv_half_width) && iv.segment >= 0 &&
              iv.segment < segment_count;
    for (double c : iv.coefficients) ok = ok && std::isfinite(c) && std::abs(c) <= 1e6;
    if (!ok) return bad("map", at + ": not finite or out of range");
    const double expected_start =
        j == 0 ? 0.0 : intervals[j - 1].s_start + 2.0 / intervals[j - 1].inv_half_width;
    if (std::abs(iv.s_start - expected_start) > tol ||
        (j > 0 && iv.segment < intervals[j - 1].segment))
      return bad("map", at + " does not follow the one before");
    double at_start = 0, at_end = 0, sign = 1;
    for (std::size_t k = 0; k < iv.coefficients.size(); ++k, sign = -sign) {
      at_start += sign * iv.coefficients[k];
      at_end += iv.coefficients[k];
    }
    if (!(at_start >= -1e-9 && at_start <= 1 + 1e-9 && at_end >= -1e-9 && at_end <= 1 + 1e-9 &&
          at_end >= at_start - 1e-9))
      return bad("map", at + " leaves its segment");
    const bool first_of_segment = j == 0 || iv.segment != intervals[j - 1].segment;
    if (first_of_segment && std::abs(at_start) > kJoin)
      return bad("map", at + ": t must start at 0 on its segment's first interval");
    const bool last_of_segment =
        j + 1 == intervals.size() || intervals[j + 1].segment != iv.segment;
    if (last_of_segment && std::abs(at_end - 1.0) > kJoin)
      return bad("map", at + ": t must reach 1 at the end of its segment");
    if (!first_of_segment) {
      double prev_end = 0;
      for (double c : intervals[j - 1].coefficients) prev_end += c;
      if (std::abs(at_start - prev_end) > kJoin)
        return bad("map", at + ": t must continue from the previous interval of its segment");
    }
  }
  if (!intervals.empty() &&
      std::abs(intervals.back().s_start + 2.0 / intervals.back().inv_half_width - length) > tol)
    return bad("map", "the intervals do not end at the length");
  auto map = std::make_shared<const ArcLengthMap>(path, length, std::move(intervals));

  // Timeline: contiguous pieces.
  for (std::size_t i = 0; i < t.pieces.size(); ++i) {
    const Timeline::Piece& p = t.pieces[i];
    bool ok = std::isfinite(p.t_start) && std::abs(p.t_start) <= kMaxExtent &&
              std::isfinite(p.dt) && p.dt > 0 && p.dt <= kMaxExtent &&
              std::abs(p.t_start + p.dt) <= kMaxExtent;
    for (double c : p.c) ok = ok && std::isfinite(c) && std::abs(c) <= kMaxExtent;
    ok = ok && derivatives_bounded(p);
    if (!ok) return bad("timeline", "piece " + std::to_string(i) + ": not finite");
    if (i > 0) {
      const Timeline::Piece& q = t.pieces[i - 1];
      const double end = q.t_start + q.dt;
      if (std::abs(p.t_start - end) > 1e-9 * std::max(1.0, std::abs(end)))
        return bad("timeline", "piece " + std::to_string(i) + " does not follow the one before");
    }
    // The distance runs from 0 to L without a break or a step back: each piece starts where
    // the last ended and its speed c1 + 2c2τ + 3c3τ² + 4c4τ³ is nowhere negative on [0, 1]
    // (its least value is at an end or where 2c2 + 6c3τ + 12c4τ² vanishes).
    double scale = length;
    for (double c : p.c) scale = std::max(scale, std::abs(c));
    const double s_tol = 1e-9 * std::max(scale, 1e-300);
    double end = 0.0;
    for (double c : p.c) end += c;
    const double start_expected = i == 0 ? 0.0 : [&] {
      double e = 0.0;
      for (double c : t.pieces[i - 1].c) e += c;
      return e;
    }();
    const auto speed = [&](double x) {
      return p.c[1] + x * (2 * p.c[2] + x * (3 * p.c[3] + x * 4 * p.c[4]));
    };
    double least = std::min(speed(0.0), speed(1.0));
    const double qa = 12 * p.c[4], qb = 6 * p.c[3], qc = 2 * p.c[2];
    if (qa != 0.0) {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc >= 0.0)
        for (double sign : {-1.0, 1.0}) {
          const double x = (-qb + sign * std::sqrt(disc)) / (2 * qa);
          if (x > 0.0 && x < 1.0) least = std::min(least, speed(x));
        }
    } else if (qb != 0.0) {
      const double x = -qc / qb;
      if (x > 0.0 && x < 1.0) least = std::min(least, speed(x));
    }
    if (std::abs(p.c[0] - start_expected) > s_tol || end > length + s_tol || least < -s_tol ||
        (i + 1 == t.pieces.size() && std::abs(end - length) > s_tol))
      return bad("timeline", "piece " + std::to_string(i) +
                                 ": the distance breaks, steps back or leaves [0, L]");
  }
  Timeline timeline = t.pieces.empty() ? Timeline() : Timeline(std::move(t.pieces));

  // Frames: nodes sorted in s within [0, L], unit vectors.
  if (static_cast<unsigned>(t.frame_mode) > 4) return bad("frames", "bad mode");
  for (std::size_t j = 0; j < t.frame_nodes.size(); ++j) {
    const FrameTrack::Node& n = t.frame_nodes[j];
    const bool ok = std::isfinite(n.s) && n.s >= 0 && n.s <= length + tol && finite(n.position) &&
                    finite(n.tangent) && finite(n.normal) && std::isfinite(n.twist) &&
                    std::isfinite(n.twist_slope) && n.orientation.coeffs().allFinite() &&
                    std::abs(n.tangent.norm() - 1) < 1e-9 && std::abs(n.normal.norm() - 1) < 1e-9 &&
                    std::abs(n.orientation.norm() - 1) < 1e-9 &&
                    (j == 0 || n.s >= t.frame_nodes[j - 1].s);
    if (!ok)
      return bad("frames", "node " + std::to_string(j) + ": not finite, not unit or out of order");
  }
  FrameTrack frames =
      t.frame_nodes.empty() ? FrameTrack() : FrameTrack(t.frame_mode, std::move(t.frame_nodes));

  // Keys: on the path (u in [0, segments], s in [0, L]), in order along it, and when timed
  // passed in order within the timeline.
  const double u_max = static_cast<double>(segment_count);
  const double t0 = timeline.empty() ? 0.0 : timeline.start_time();
  const double t1 = timeline.empty() ? 0.0 : timeline.end_time();
  const double time_tol = 1e-9 * std::max({1.0, std::abs(t0), std::abs(t1)});
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    const Trajectory::Key& k = t.keys[i];
    const bool on_path = std::isfinite(k.u) && std::isfinite(k.s) && std::isfinite(k.time) &&
                         k.u >= 0 && k.u <= u_max && k.s >= 0 && k.s <= length + tol;
    const bool in_order = i == 0 || (k.s >= t.keys[i - 1].s && k.u >= t.keys[i - 1].u &&
                                     k.time >= t.keys[i - 1].time);
    const bool in_time =
        timeline.empty() ? k.time == 0.0 : k.time >= t0 - time_tol && k.time <= t1 + time_tol;
    if (!on_path || !in_order || !in_time)
      return bad("keys", "key " + std::to_string(i) +
                             ": not finite, off the path, outside the timeline or out of order");
  }

  // Meta: the strategy's name and the document's sampling.
  const TrajectoryAsset::Sampling& sm = t.sampling;
  if (t.strategy.size() > 64) return bad("meta", "strategy name too long");
  if (sm.mode > 2 || sm.per_segment == 0 || (sm.count && *sm.count < 1) ||
      (sm.spacing && !(*sm.spacing > 0 && std::isfinite(*sm.spacing))) ||
      (sm.fps && !(*sm.fps > 0 && std::isfinite(*sm.fps))))
    return bad("meta", "bad sampling");

  std::shared_ptr<const CameraTrack> camera;
  if (t.camera) {
    if (Result<bool> r = check_camera(&*t.camera, *path, !timeline.empty()); !r) return r.error();
    if (t.camera->aim == CameraTrack::Aim::kLookAhead)
      t.camera->follow = std::make_shared<const Trajectory>(map, timeline, FrameTrack(),
                                                            std::vector<Trajectory::Key>{});
    camera = std::make_shared<const CameraTrack>(std::move(*t.camera));
  }

  TrajectoryAsset asset;
  asset.strategy = std::move(t.strategy);
  asset.sampling = sm;
  asset.trajectory = std::make_shared<const Trajectory>(
      std::move(map), std::move(timeline), std::move(frames), std::move(t.keys), std::move(camera));
  return asset;
}

namespace {

// Decodes segments (u32 closed | u32 count | per segment u32 degree, points) from `r`.
bool read_segments(Reader& r, bool* closed, std::vector<std::vector<Vec3>>* segments,
                   bool allow_empty) {
  *closed = r.u32() != 0;
  const std::uint32_t count = r.u32();
  if (!r.ok() || (count == 0 && !allow_empty) || count > r.left() / 8) return false;
  segments->reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint32_t degree = r.u32();
    if (!r.ok() || degree > 255 || (std::size_t{degree} + 1) * 24 > r.left()) return false;
    std::vector<Vec3> points(degree + 1);
    for (Vec3& p : points) p = read_vec3(r);
    segments->push_back(std::move(points));
  }
  return r.ok();
}

Result<TrajectoryAsset> load(Span<const unsigned char> bytes, bool allow_camera);

Result<bool> read_camera(Reader& r, CameraTrack::Parts* c) {
  c->aim = static_cast<CameraTrack::Aim>(r.u32());
  const std::uint32_t flags = r.u32();
  c->timed = (flags & 1) != 0;
  c->focus_auto = (flags & 2) != 0;
  c->world_up = read_vec3(r);
  c->near_radius = r.f64();
  c->point = read_vec3(r);
  c->look_ahead = r.f64();
  const std::uint64_t nodes = r.u64();
  if (!r.ok() || nodes > r.left() / 104) return bad("camera", "bad node count");
  c->nodes.resize(static_cast<std::size_t>(nodes));
  for (CameraTrack::Node& n : c->nodes) {
    n.x = r.f64();
    n.direction = read_vec3(r);
    n.carried = read_vec3(r);
    n.level = r.f64();
    n.twist = r.f64();
    const double x = r.f64(), y = r.f64(), z = r.f64(), w = r.f64();
    n.orientation = Eigen::Quaterniond(w, x, y, z);
  }
  const std::uint64_t holds = r.u64();
  if (!r.ok() || holds > r.left() / 64) return bad("camera", "bad hold count");
  c->holds.resize(static_cast<std::size_t>(holds));
  for (CameraTrack::Hold& h : c->holds) {
    h.x0 = r.f64();
    h.x1 = r.f64();
    h.d0 = read_vec3(r);
    h.d1 = read_vec3(r);
  }
  for (CameraChannel* ch : {&c->roll, &c->fov, &c->focus}) {
    const std::uint64_t knots = r.u64();
    if (!r.ok() || knots > r.left() / 24) return bad("camera", "bad channel size");
    ch->x.resize(static_cast<std::size_t>(knots));
    ch->value.resize(ch->x.size());
    ch->slope.resize(ch->x.size());
    for (std::size_t i = 0; i < ch->x.size(); ++i) {
      ch->x[i] = r.f64();
      ch->value[i] = r.f64();
      ch->slope[i] = r.f64();
    }
  }
  bool closed = false;
  std::vector<std::vector<Vec3>> segments;
  if (!read_segments(r, &closed, &segments, true)) return bad("camera", "bad look_at curve");
  if (!segments.empty()) {
    std::vector<BezierCurve> curves;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      for (const Vec3& p : segments[i])
        if (!finite(p)) return bad("camera", "a look_at curve point is not finite");
      if (i > 0 && segments[i].front() != curves.back().control_points().back())
        return bad("camera", "the look_at curve's segments do not join");
      curves.emplace_back(std::move(segments[i]));
    }
    c->key_path = std::make_shared<const Path>(std::move(curves), closed);
  }
  const std::uint64_t nested = r.u64();
  if (!r.ok() || nested > r.left()) return bad("camera", "bad target size");
  if (nested > 0) {
    const std::string target = r.bytes(static_cast<std::size_t>(nested));
    // The target is a whole asset of its own, without a camera (so nesting stops at one).
    Result<TrajectoryAsset> loaded =
        load(Span<const unsigned char>(reinterpret_cast<const unsigned char*>(target.data()),
                                       target.size()),
             false);
    if (!loaded) return bad("camera", "target: " + loaded.error().to_string());
    c->follow = loaded.value().trajectory;
  }
  if (!r.ok() || r.left() != 0) return bad("camera", "wrong size");
  return true;
}

}  // namespace

Result<TrajectoryAsset> load_trajectory_asset(Span<const unsigned char> bytes) {
  return load(bytes, true);
}

namespace {

Result<TrajectoryAsset> load(Span<const unsigned char> bytes, bool allow_camera) {
  namespace fpb = detail::fpb;
  if (!is_trajectory_asset(bytes))
    return bad("header", "not a flightpath asset (no FLIGHTPB magic)");
  if (bytes.size() < fpb::kHeaderSize) return bad("header", "truncated");
  Reader header(bytes.data() + 8, fpb::kHeaderSize - 8);
  const std::uint32_t version = header.u32(), sections = header.u32();
  const std::uint64_t file_size = header.u64(), sum = header.u64();
  if (version < fpb::kPlainVersion || version > fpb::kVersion)
    return bad("header", "version " + std::to_string(version) + " is not supported (expected " +
                             std::to_string(fpb::kPlainVersion) + " to " +
                             std::to_string(fpb::kVersion) + ")");
  if (file_size != bytes.size())
    return bad("header", "the file is " + std::to_string(bytes.size()) +
                             " bytes, its header says " + std::to_string(file_size) +
                             " (truncated or padded)");
  if (fpb::checksum(bytes.data() + fpb::kHeaderSize, bytes.size() - fpb::kHeaderSize) != sum)
    return bad("header", "checksum mismatch (the file is corrupted)");
  if (sections > fpb::kMaxSections ||
      fpb::kHeaderSize + std::size_t{sections} * fpb::kTableEntrySize > bytes.size())
    return bad("header", "section table out of bounds");
  SectionRef table[fpb::kMaxSections + 1];
  Reader entries(bytes.data() + fpb::kHeaderSize, std::size_t{sections} * fpb::kTableEntrySize);
  for (std::uint32_t i = 0; i < sections; ++i) {
    const std::uint32_t id = entries.u32();
    entries.u32();
    const std::uint64_t offset = entries.u64(), size = entries.u64();
    // Unknown sections are skipped (newer writers); a version-1 file has no camera.
    const std::uint32_t known = version >= 2 && allow_camera ? fpb::kCamera : fpb::kMeta;
    if (id == 0 || id > known) continue;
    if (table[id].present) return bad("header", "section " + std::to_string(id) + " twice");
    if (offset > bytes.size() || size > bytes.size() - offset)
      return bad("header", "section " + std::to_string(id) + " out of bounds");
    table[id] = {bytes.data() + offset, static_cast<std::size_t>(size), true};
  }
  for (std::uint32_t id : {fpb::kPath, fpb::kMap, fpb::kKeys})
    if (!table[id].present) return bad("header", "section " + std::to_string(id) + " missing");

  // Each section is decoded with its sizes checked against its bytes before anything is
  // allocated for it; the invariants are assemble_trajectory_asset()'s.
  TrajectoryTables t;
  Reader pr(table[fpb::kPath].data, table[fpb::kPath].size);
  t.closed = pr.u32() != 0;
  const std::uint32_t segment_count = pr.u32();
  if (!pr.ok() || segment_count == 0 || segment_count > pr.left() / 8)
    return bad("path", "bad segment count");
  t.segments.reserve(segment_count);
  for (std::uint32_t i = 0; i < segment_count; ++i) {
    const std::uint32_t degree = pr.u32();
    if (!pr.ok() || degree > 255 || (std::size_t{degree} + 1) * 24 > pr.left())
      return bad("path", "segment " + std::to_string(i) + ": bad degree or truncated");
    std::vector<Vec3> points(degree + 1);
    for (Vec3& p : points) p = read_vec3(pr);
    t.segments.push_back(std::move(points));
  }
  if (!pr.ok() || pr.left() != 0) return bad("path", "wrong size");

  Reader mr(table[fpb::kMap].data, table[fpb::kMap].size);
  t.length = mr.f64();
  const std::uint64_t interval_count = mr.u64();
  constexpr std::size_t kIntervalBytes = 8 * 2 + 8 + 8 * (ArcLengthMap::kDegree + 1);
  if (!mr.ok() || interval_count != mr.left() / kIntervalBytes || mr.left() % kIntervalBytes != 0)
    return bad("map", "bad interval count");
  t.intervals.resize(static_cast<std::size_t>(interval_count));
  for (ArcLengthMap::Interval& iv : t.intervals) {
    iv.s_start = mr.f64();
    iv.inv_half_width = mr.f64();
    iv.segment = mr.i32();
    mr.u32();
    for (double& c : iv.coefficients) c = mr.f64();
  }

  if (table[fpb::kTime].present) {
    Reader tr(table[fpb::kTime].data, table[fpb::kTime].size);
    const std::uint64_t count = tr.u64();
    if (!tr.ok() || count == 0 || count != tr.left() / 56 || tr.left() % 56 != 0)
      return bad("timeline", "bad piece count");
    t.pieces.resize(static_cast<std::size_t>(count));
    for (Timeline::Piece& p : t.pieces) {
      p.t_start = tr.f64();
      p.dt = tr.f64();
      for (double& c : p.c) c = tr.f64();
    }
  }

  if (table[fpb::kFrames].present) {
    Reader fr(table[fpb::kFrames].data, table[fpb::kFrames].size);
    const std::uint32_t mode = fr.u32();
    fr.u32();
    const std::uint64_t count = fr.u64();
    if (!fr.ok() || mode > 4 || count == 0 || count != fr.left() / 128 || fr.left() % 128 != 0)
      return bad("frames", "bad mode or node count");
    t.frame_mode = static_cast<FrameTrack::Mode>(mode);
    t.frame_nodes.resize(static_cast<std::size_t>(count));
    for (FrameTrack::Node& n : t.frame_nodes) {
      n.s = fr.f64();
      n.position = read_vec3(fr);
      n.tangent = read_vec3(fr);
      n.normal = read_vec3(fr);
      n.twist = fr.f64();
      n.twist_slope = fr.f64();
      const double x = fr.f64(), y = fr.f64(), z = fr.f64(), w = fr.f64();
      n.orientation = Eigen::Quaterniond(w, x, y, z);
    }
  }

  Reader kr(table[fpb::kKeys].data, table[fpb::kKeys].size);
  const std::uint64_t key_count = kr.u64();
  if (!kr.ok() || key_count != kr.left() / 24 || kr.left() % 24 != 0)
    return bad("keys", "bad key count");
  t.keys.resize(static_cast<std::size_t>(key_count));
  for (Trajectory::Key& k : t.keys) {
    k.u = kr.f64();
    k.s = kr.f64();
    k.time = kr.f64();
  }

  if (table[fpb::kMeta].present) {
    Reader r(table[fpb::kMeta].data, table[fpb::kMeta].size);
    const std::uint32_t name_length = r.u32();
    if (name_length > 64) return bad("meta", "strategy name too long");
    t.strategy = r.bytes(name_length);
    t.sampling.mode = r.u32();
    t.sampling.per_segment = r.u32();
    const std::uint32_t flags = r.u32();
    r.u32();
    const std::int64_t count = r.i64();
    const double spacing = r.f64(), fps = r.f64();
    if (!r.ok()) return bad("meta", "truncated");
    if (flags & 1) t.sampling.count = count;
    if (flags & 2) t.sampling.spacing = spacing;
    if (flags & 4) t.sampling.fps = fps;
  }

  if (table[fpb::kCamera].present) {
    Reader r(table[fpb::kCamera].data, table[fpb::kCamera].size);
    t.camera.emplace();
    if (Result<bool> read = read_camera(r, &*t.camera); !read) return read.error();
  }
  return assemble_trajectory_asset(std::move(t));
}

}  // namespace

}  // namespace flightpath
